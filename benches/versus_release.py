"""Side by side: the previous release's `babble` against this one, on this machine.

    python3 benches/versus_release.py [--before BIN | --before-rev REV] [--after BIN]
                                      [--runs N] [--minutes M] [--only NAME,...] [--no-build]

The previous release is the commit named in `benches/previous-release` (or --before-rev);
it is built once, in a git worktree with its own target directory under
~/.cache/babble/releases/, and reused. --before takes a binary instead.

Each workload runs with the two binaries one after the other, N times, alternating which
goes first, so both see the same machine:
  - paper:         `babble run paper` from an empty directory (every stage, figures too);
  - goal-babbling: `babble run paper --only goal-babbling` on a finished run (its plan,
                   the stage, its tables written);
  - cma-babbling:  the same for cma-babbling;
  - ingest:        `babble ingest` of a synthetic two-hour recording (`babble log synth`).
It prints the median and the fastest wall time of each and the ratio after/before of the
medians, then checks that the two binaries wrote the same tables (every .parquet of the
paper run, and the ingested table): a speed-up that changed a table is no speed-up.
A table is the same when its bytes are, or (with pyarrow) when every column and row is
and only its provenance differs (a stage's new setting or code changes the stored
config, not the data). A table whose data this version changes on purpose is listed in
benches/changed-tables with the commit and why; tables only this version writes are
listed as new. Exits non-zero when any other table differs or a command fails.
"""

import argparse
import filecmp
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "peers"))
from results import record  # noqa: E402


def declared_changes():
    """benches/changed-tables: `RUN/RELATIVE/PATH.parquet: commit and why` per line."""
    changed = {}
    with open(os.path.join(ROOT, "benches", "changed-tables")) as f:
        for line in f.read(64 * 1024).splitlines():
            line = line.strip()
            if line and not line.startswith("#"):
                rel, _, why = line.partition(":")
                changed[rel.strip()] = why.strip()
    return changed


def same_data(before, after):
    """Whether two Parquet files hold the same columns and rows (their metadata aside);
    None without pyarrow."""
    try:
        import pyarrow.parquet as pq
    except ImportError:
        return None
    return pq.read_table(before).equals(pq.read_table(after), check_metadata=False)


def release_binary(rev, build=True):
    cache = os.path.join(os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")), "babble", "releases")
    full = subprocess.run(["git", "-C", ROOT, "rev-parse", "--verify", rev + "^{commit}"], capture_output=True,
                          text=True)
    if full.returncode != 0 and not build:
        return None
    if full.returncode != 0:
        sys.exit(f"previous release {rev}: not a commit of this clone ({full.stderr.strip()}); "
                 "give --before BIN or --before-rev REV")
    full = full.stdout.strip()
    binary = os.path.join(cache, full, "babble")
    if os.path.exists(binary):
        return binary
    if not build:
        return None
    tree = os.path.join(cache, "tree-" + full)
    if not os.path.exists(tree):
        subprocess.run(["git", "-C", ROOT, "worktree", "add", "--detach", tree, full], check=True)
    print(f"building the previous release {full[:12]} in {tree} (once; cached) ...", flush=True)
    env = dict(os.environ, CARGO_TARGET_DIR=os.path.join(cache, "target"))
    subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "babble"], cwd=tree, env=env, check=True)
    os.makedirs(os.path.dirname(binary), exist_ok=True)
    shutil.copy2(os.path.join(cache, "target", "release", "babble"), binary)
    subprocess.run(["git", "-C", ROOT, "worktree", "remove", "--force", tree], check=False)
    return binary


def timed(cmd):
    start = time.perf_counter()
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    secs = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{done.stderr}")
    return secs


def tables(directory):
    found = {}
    for base, _, names in os.walk(directory):
        for n in names:
            if n.endswith(".parquet"):
                p = os.path.join(base, n)
                found[os.path.relpath(p, directory)] = p
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", help="the previous release's babble binary")
    ap.add_argument("--before-rev", help="the commit to build as the previous release")
    ap.add_argument("--after", default=os.path.join(ROOT, "target", "release", "babble"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--minutes", type=float, default=120.0, help="length of the ingested recording")
    ap.add_argument("--only", default="paper,goal-babbling,cma-babbling,ingest")
    ap.add_argument("--no-build", action="store_true",
                    help="if the previous release is not built yet, compare the binary with itself (tests/run: "
                         "checks the benchmark and the tables' determinism without a second cold build)")
    args = ap.parse_args()
    if args.before:
        before = args.before
        label = args.before
    else:
        rev = args.before_rev or open(os.path.join(ROOT, "benches", "previous-release")).read().split()[0]
        before = release_binary(rev, build=not args.no_build)
        label = rev[:12]
        if before is None:
            print(f"the previous release {rev[:12]} is not built here (benches/versus_release.py builds it, once): "
                  "comparing the binary with itself", flush=True)
            before, label = args.after, "this binary again"
    binaries = {"before": before, "after": args.after}
    for b in binaries.values():
        if not os.access(b, os.X_OK):
            sys.exit(f"{b}: not an executable babble")
    wanted = args.only.split(",")
    work = tempfile.mkdtemp(prefix="babble-versus-")
    times = {}
    identical = []
    try:
        # Finished runs, one per binary: the paper workload's outputs, and where the
        # single-stage reruns start from.
        runs = {k: os.path.join(work, k, "paper") for k in binaries}

        def paper(which):
            shutil.rmtree(runs[which], ignore_errors=True)
            return timed([binaries[which], "run", "paper", "--out", runs[which], "--quiet"])

        def stage(name):
            return lambda which: timed([binaries[which], "run", "paper", "--out", runs[which], "--only", name,
                                        "--quiet"])

        log = os.path.join(work, "synthetic.mcap")

        def ingest(which):
            out = os.path.join(work, which, "ingest")
            shutil.rmtree(out, ignore_errors=True)
            return timed([binaries[which], "ingest", log, "--out", out, "--json"])

        workloads = [("paper", paper), ("goal-babbling", stage("goal-babbling")),
                     ("cma-babbling", stage("cma-babbling")), ("ingest", ingest)]
        for which in binaries:
            paper(which)
        if "ingest" in wanted:
            subprocess.run([args.after, "log", "synth", "--out", log, "--minutes", str(args.minutes)], check=True,
                           stdout=subprocess.DEVNULL)
        for name, work_fn in workloads:
            if name not in wanted:
                continue
            times[name] = {"before": [], "after": []}
            for r in range(args.runs):
                order = ["before", "after"] if r % 2 == 0 else ["after", "before"]
                for which in order:
                    times[name][which].append(work_fn(which))
            print(f"  {name}: done", file=sys.stderr, flush=True)
        # The reruns leave each run whole: its tables are what the binary writes.
        pairs = [(rel, p, tables(runs["after"]).get(rel)) for rel, p in sorted(tables(runs["before"]).items())]
        if "ingest" in wanted:
            ib, ia = tables(os.path.join(work, "before", "ingest")), tables(os.path.join(work, "after", "ingest"))
            pairs += [("ingest/" + rel, p, ia.get(rel)) for rel, p in sorted(ib.items())]
        for rel, b, a in pairs:
            if a is None:
                identical.append((rel, "missing"))
            elif filecmp.cmp(b, a, shallow=False):
                identical.append((rel, "bytes"))
            else:
                identical.append((rel, {True: "data", False: "differs", None: "differs"}[same_data(b, a)]))
        new_tables = sorted(set(tables(runs["after"])) - set(tables(runs["before"])))
    finally:
        shutil.rmtree(work, ignore_errors=True)

    print(f"babble side by side on {os.cpu_count()} cores, {args.runs} runs each, alternating "
          f"(before: {label}, after: {args.after})")
    print(f"{'workload':<16}{'before s':>10}{'after s':>10}{'fastest b':>11}{'fastest a':>11}{'after/before':>14}")
    for name, t in times.items():
        mb, ma = statistics.median(t["before"]), statistics.median(t["after"])
        print(f"{name:<16}{mb:>10.2f}{ma:>10.2f}{min(t['before']):>11.2f}{min(t['after']):>11.2f}{ma / mb:>14.2f}")
        record("versus", workload=name, before=label, runs=args.runs, before_median_s=mb, after_median_s=ma,
               before_fastest_s=min(t["before"]), after_fastest_s=min(t["after"]), ratio=ma / mb)
    declared = declared_changes()
    count = lambda how: sum(1 for _, h in identical if h == how)
    print(f"tables the same: {count('bytes') + count('data')} of {len(identical)} "
          f"({count('bytes')} byte-identical, {count('data')} the same data with other provenance)")
    record("versus_tables", before=label, same=count("bytes") + count("data"), of=len(identical),
           bytes=count("bytes"), data=count("data"))
    failed = False
    for rel, how in identical:
        if how == "data":
            print(f"  same data, other provenance: {rel}")
        elif how in ("differs", "missing"):
            why = declared.get(rel)
            print(f"  {how}: {rel}" + (f" (declared: {why})" if why else ""))
            failed |= why is None
    for rel in new_tables:
        print(f"  new in this version: {rel}")
    if failed or not identical:
        sys.exit(1)


if __name__ == "__main__":
    main()
