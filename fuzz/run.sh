#!/usr/bin/env bash
# Runs every fuzz target for a bounded time from the committed seeds, and fails on any
# crash, timeout (an input taking over 10 s) or allocation over the limit:
#   fuzz/run.sh                           # BABBLE_FUZZ_SECONDS per target (default 45)
#   BABBLE_FUZZ_SECONDS=600 fuzz/run.sh   # the 10-minute run reported in fuzz/README.md
#   BABBLE_FUZZ_JOBS=1 fuzz/run.sh        # one target at a time (default: one per core)
#   fuzz/run.sh read_log xmlrpc           # some targets only
# New inputs go to a scratch corpus, never into fuzz/corpus/; a crashing input is kept
# in fuzz/artifacts/<target>/ (add it to fuzz/corpus/<target>/ as regression-… once fixed).
# Needs a nightly toolchain and cargo-fuzz (tests/run installs cargo-fuzz).
set -euo pipefail
cd "$(dirname "$0")"
seconds="${BABBLE_FUZZ_SECONDS:-45}"
limits=(-rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10)
cargo +nightly fuzz build -O
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# Targets run side by side, one per core (BABBLE_FUZZ_JOBS overrides): each is one
# libFuzzer process on one thread, and -max_total_time is its own wall time, so each
# still gets its full BABBLE_FUZZ_SECONDS.
jobs="${BABBLE_FUZZ_JOBS:-$(nproc)}"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || mapfile -t targets < <(cargo +nightly fuzz list)
fuzz_one() {
  local target="$1" log="$scratch/$1.log"
  mkdir -p "$scratch/$target" "artifacts/$target"
  if cargo +nightly fuzz run -O "$target" "$scratch/$target" "corpus/$target" -- \
      -max_total_time="$seconds" -print_final_stats=1 "${limits[@]}" \
      -artifact_prefix="artifacts/$target/" >"$log" 2>&1; then
    echo ok >"$scratch/$target.result"
  else
    echo "FAILED (see below)" >"$scratch/$target.result"
  fi
}
running=0
for target in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  fuzz_one "$target" &
  running=$((running + 1))
done
wait || true
printf '%-28s %12s %10s %8s %8s  %s\n' target executions "exec/s" cov ft result
failed=0
for target in "${targets[@]}"; do
  log="$scratch/$target.log"
  result="$(cat "$scratch/$target.result" 2>/dev/null || echo "FAILED (no result)")"
  [ "$result" = ok ] || failed=1
  runs="$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')"
  rate="$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')"
  cov="$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo '?')"
  ft="$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo '?')"
  printf '%-28s %12s %10s %8s %8s  %s\n' "$target" "$runs" "$rate" "$cov" "$ft" "$result"
  if [ "$result" != ok ]; then
    grep -E 'ERROR|panicked|SUMMARY|Test unit written|out-of-memory|malloc|timeout' "$log" | head -20 || tail -30 "$log"
  fi
done
exit "$failed"
