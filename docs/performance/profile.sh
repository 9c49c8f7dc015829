#!/usr/bin/env bash
# Flame graphs of one babble binary on the paper pipeline and on ingest, as
# docs/performance.md shows them:
#   docs/performance/profile.sh BINARY NAME      # writes docs/performance/NAME-{paper,ingest}.svg
# It samples every thread at 999 Hz with DWARF call graphs (perf, from Debian's
# linux-perf), folds the stacks with inferno (installed with cargo when missing) and
# prints the share of the samples that the costs docs/performance.md names take.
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
  perf script -i "$work/$what.data" 2>/dev/null | inferno-collapse-perf >"$work/$what.folded"
  inferno-flamegraph --title "babble $name: $what" --width 1400 <"$work/$what.folded" >"$here/$name-$what.svg"
  python3 - "$work/$what.folded" "$name: $what" <<'PY'
import sys
costs = [("zstd (compress and decompress)", "ZSTD_"), ("Parquet encoding and decoding", "parquet::"),
         ("SHA-256", "sha2::"), ("MCAP log writing", "babble_log::recorder::"),
         ("memcpy/memmove", "__mem"), ("malloc/free/realloc", "malloc|_int_free|realloc|cfree"),
         ("simulated arm", "babble_arm::sim::"), ("local linear map", "babble_model::llm::"),
         ("GMM/EM and k-means", "babble_gmm::"), ("CMA-ES", "babble_cmaes::"),
         ("ROS 1 decoding (ingest)", "babble_log::decode::|babble_log::ingest::")]
total, hits = 0, {c: 0 for c, _ in costs}
for line in open(sys.argv[1]):
    stack, n = line.rsplit(" ", 1)
    n = int(n)
    total += n
    for c, pat in costs:
        if any(p in stack for p in pat.split("|")):
            hits[c] += n
print(f"{sys.argv[2]}: {total} samples, all threads (a sample may count under two names)")
for c, _ in costs:
    if hits[c]:
        print(f"  {100 * hits[c] / total:5.1f} %  {c}")
PY
}
profile paper "$binary" run paper --out "$work/paper" --quiet
profile ingest "$binary" ingest "$work/synthetic.mcap" --out "$work/ingest" --json
