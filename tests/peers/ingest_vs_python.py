"""Ingest speed: `babble ingest` against Python's mcap + mcap-ros1-support on the same file.

    python ingest_vs_python.py BABBLE [--minutes 120]

Writes a synthetic arm-stack recording (`babble log synth`: /musculature/state and
/hand_pose at 100 Hz, /musculature/command at 5 Hz, zstd MCAP), then times
  - babble: `babble ingest` (read, decode, align, write the Parquet table), wall clock;
  - Python: make_reader + mcap_ros1's DecoderFactory over every message, pulling out
    the same fields (command pressures, current pressures, marker positions) — less
    work than babble does (no alignment, no table), so the ratio is conservative.
Prints MB/s, messages/s and the ratio (target: at least 25x). Exits non-zero only if
the two disagree on the message count.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from results import record  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("babble")
    ap.add_argument("--minutes", type=float, default=120.0)
    args = ap.parse_args()
    from mcap.reader import make_reader
    from mcap_ros1.decoder import DecoderFactory

    with tempfile.TemporaryDirectory() as d:
        log = os.path.join(d, "synthetic.mcap")
        subprocess.run([args.babble, "log", "synth", "--out", log, "--minutes", str(args.minutes)], check=True,
                       stdout=subprocess.DEVNULL)
        size = os.path.getsize(log)

        t = time.perf_counter()
        out = subprocess.run([args.babble, "ingest", log, "--out", os.path.join(d, "out"), "--json"], check=True,
                             capture_output=True, text=True).stdout
        babble_s = time.perf_counter() - t
        report = json.loads(out)

        t = time.perf_counter()
        n = 0
        commands, states, poses = [], [], []
        with open(log, "rb") as f:
            for _schema, channel, message, msg in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages():
                n += 1
                if channel.topic == "/musculature/state":
                    states.append((message.log_time, [m.current_pressure for m in msg.muscle_states]))
                elif channel.topic == "/hand_pose":
                    p = msg.pose.position
                    poses.append((message.log_time, (p.x, p.y, p.z)))
                elif channel.topic == "/musculature/command":
                    commands.append((message.log_time, [m.pressure for m in msg.muscle_commands]))
        python_s = time.perf_counter() - t

    mb = size / 1e6
    print(f"synthetic recording: {args.minutes:g} min, {mb:.0f} MB, {n} messages "
          f"({len(commands)} commands, {len(states)} states, {len(poses)} poses)")
    print(f"{'':<34}{'wall s':>9}{'MB/s':>9}{'msg/s':>12}")
    print(f"{'babble ingest (whole command)':<34}{babble_s:>9.2f}{mb / babble_s:>9.0f}{n / babble_s:>12.0f}")
    print(f"{'python mcap + mcap-ros1-support':<34}{python_s:>9.2f}{mb / python_s:>9.0f}{n / python_s:>12.0f}")
    ratio = python_s / babble_s
    print(f"ratio: babble is {ratio:.1f}x faster (target >= 25x): {'MET' if ratio >= 25 else 'MISSED'}")
    record("ingest", minutes=args.minutes, mb=mb, messages=n, babble_s=babble_s, python_s=python_s, ratio=ratio)
    if report["messages"] != n:
        print(f"message counts differ: babble {report['messages']}, python {n}")
        sys.exit(1)


if __name__ == "__main__":
    main()
