#!/usr/bin/env bash
# Flame graphs of one babble binary on the paper pipeline and on ingest, as
# docs/performance.md shows them:
#   docs/performance/profile.sh BINARY NAME      # writes docs/performance/NAME-{paper,ingest}.svg
# It samples every thread at 999 Hz with DWARF call graphs (perf, from Debian's
# linux-perf), folds the stacks with inferno (installed with cargo when missing) and
# prints where the CPU time went, by component (docs/performance.md).
set -euo pipefail
binary="$(realpath "$1")"
name="$2"
here="$(cd "$(dirname "$0")" && pwd)"
command -v perf >/dev/null || { echo "perf is missing: apt-get install linux-perf" >&2; exit 1; }
command -v inferno-flamegraph >/dev/null || cargo install --locked --quiet inferno
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$binary" log synth --out "$work/synthetic.mcap" --minutes 120 >/dev/null

profile() { # WHAT COMMAND...
  local what="$1"
  shift
  perf record -q -F 999 --call-graph dwarf,16384 -o "$work/$what.data" -- "$@" >/dev/null 2>&1
  perf script -i "$work/$what.data" 2>/dev/null | inferno-collapse-perf --kernel >"$work/$what.folded"
  inferno-flamegraph --title "babble $name: $what" --width 1400 <"$work/$what.folded" >"$here/$name-$what.svg"
  python3 - "$work/$what.folded" "$name: $what" <<'PY'
import sys
# Each sample goes to the innermost frame that names a component, so the shares add up
# (the recording plant wraps the simulated arm: the arm's time is the arm's).
components = [("zstd (compress, decompress)", ("ZSTD_", "zstd::", "HUF_", "FSE_", "HIST_")),
              ("Parquet/Arrow encoding, decoding", ("parquet::", "arrow_")),
              ("SHA-256", ("sha2::",)), ("CRC-32", ("crc32fast::",)),
              ("ROS 1 message encoding", ("babble_log::ros1::",)),
              ("MCAP writing (framing, queue)", ("mcap::write", "babble_log::recorder::")),
              ("MCAP reading, ROS 1 decoding, alignment", ("babble_log::read::", "babble_log::decode::",
                                                           "babble_log::ingest::", "mcap::sans_io")),
              ("simulated arm", ("babble_arm::sim::",)), ("safety layer", ("babble_arm::safety",)),
              ("local linear map", ("babble_model::",)), ("GMM/EM, k-means", ("babble_gmm::",)),
              ("CMA-ES", ("babble_cmaes::",)), ("figures", ("babble_plot::", "plotters")),
              ("live view markers", ("babble_log::view::",))]
total, hits, leaf = 0, {}, {"memcpy/memmove": 0, "malloc/free/realloc": 0, "kernel (page faults, I/O, futex)": 0}
for line in open(sys.argv[1]):
    stack, n = line.rsplit(" ", 1)
    n = int(n)
    total += n
    frames = stack.split(";")
    for f in reversed(frames):
        c = next((c for c, pats in components if any(p in f for p in pats)), None)
        if c:
            break
    hits[c or "other (runner, stages, std)"] = hits.get(c or "other (runner, stages, std)", 0) + n
    last = frames[-1]
    if "__mem" in last:
        leaf["memcpy/memmove"] += n
    elif any(p in last for p in ("malloc", "_int_free", "realloc", "cfree", "unlink_chunk")):
        leaf["malloc/free/realloc"] += n
    elif last.endswith("_[k]"):
        leaf["kernel (page faults, I/O, futex)"] += n
print(f"{sys.argv[2]}: {total / 1e9:.2f} s of CPU on all threads")
for c, n in sorted(hits.items(), key=lambda kv: -kv[1]):
    print(f"  {100 * n / total:5.1f} %  {c}")
print("  of which, wherever they are called from:")
for c, n in leaf.items():
    print(f"  {100 * n / total:5.1f} %  {c}")
PY
}
profile paper "$binary" run paper --out "$work/paper" --quiet
profile ingest "$binary" ingest "$work/synthetic.mcap" --out "$work/ingest" --json
