#!/usr/bin/env bash
# The cache knows the code: editing one stage's source and rebuilding reruns that
# stage and what its changed tables feed, and nothing else (that adding a table
# contract reruns nothing, tests/new_kind.sh checks with the kind it adds). It edits
# sources in this checkout, rebuilds, and restores them (also on failure or Ctrl-C),
# then rebuilds once more, unless BABBLE_NO_REBUILD=1. BABBLE_UNEDITED_BIN names a
# babble built from this checkout as it is (tests/run passes the test build's), so
# nothing is built before the first edit.
#   tests/code_cache.sh
set -euo pipefail
cd "$(dirname "$0")/.."
babble="${CARGO_TARGET_DIR:-target}/release/babble"
run="$(mktemp -d)"
cut_src=stages/outlier-cut/src/lib.rs
cma_src=cmaes/src/engine.rs
contracts=schemas/src/contracts
cp "$contracts/goal_space.rs" "$run/goal_space.rs"
cp "$cut_src" "$run/cut.rs"
cp "$cma_src" "$run/cma.rs"
if [ -n "${BABBLE_UNEDITED_BIN:-}" ]; then
  unedited="$BABBLE_UNEDITED_BIN"
else
  cargo build --release --quiet --bin babble
  unedited="$run/babble-unedited"
  cp "$babble" "$unedited"
fi
restore() {
  cp "$run/cut.rs" "$cut_src"
  cp "$run/cma.rs" "$cma_src"
  cp "$run/goal_space.rs" "$contracts/goal_space.rs"
  rm -rf "$run"
}
trap restore EXIT

small=(--set goal-space.n_postures=400 --set goal-babbling.samples=2000 --set goal-babbling.eval_every=1000
  --set cma-babbling.n_goals=3 --set cma-babbling.trials=2 --set cma-babbling.max_generations=15
  --set gmm-fit.components_max=3 --set gmm-fit.draws=40)
build() { cargo build --release --quiet --bin babble; }
# §III–IV and the figures of their tables: no stage downstream of outlier-cut uses
# the CMA-ES library, so this pipeline shows outlier-cut's edit alone.
sections="$run/sections.toml"
{ cat pipelines/paper-sections-3-4.toml; printf '\n[stages.figures]\n'; } > "$sections"
sections_small=(--set goal-space.n_postures=400 --set goal-babbling.samples=2000 --set goal-babbling.eval_every=1000)
report_statuses() {
  python3 -c 'import json,sys; print(" ".join(s["stage"] + "=" + s["status"] for s in json.load(sys.stdin)["stages"]))'
}
# "instance status" lines of a run (in the directory $1, by the binary $2), in
# pipeline order.
statuses() {
  "${2:-$babble}" run pipelines/paper.toml --out "$run/${1:-paper}" "${small[@]}" --json | report_statuses
}
sections_statuses() {
  "${1:-$babble}" run "$sections" --out "$run/sections" "${sections_small[@]}" --json | report_statuses
}
expect() {
  local got="$1" want="$2" what="$3"
  if [ "$got" != "$want" ]; then
    printf 'code cache: %s\n  want %s\n  got  %s\n' "$what" "$want" "$got" >&2
    exit 1
  fi
  printf 'code cache: %s: %s\n' "$what" "$got"
}

statuses paper "$unedited" >/dev/null
expect "$(statuses paper "$unedited")" "repeatability=cached goal-space=cached goal-babbling=cached outlier-cut=cached cma-babbling=cached gmm-fit=cached gmm-evaluate=cached stiffness=cached figures=cached" "unchanged code"
# The runs the edits below are measured against, made before any edit, so that one
# build makes both edits of a stage and a library, and one more restores them and
# edits a contract.
statuses contract "$unedited" >/dev/null
sections_statuses "$unedited" >/dev/null

# One build, two edits. A comment in outlier-cut: the stage reruns; its tables come
# out byte-identical, so nothing downstream does (figures, in §III–IV's pipeline, which
# uses no CMA-ES). A constant of the CMA-ES library: cma-babbling reruns with other
# results, and so does everything downstream of it; the stages upstream stay cached.
printf '\n// edited by tests/code_cache.sh\n' >> "$cut_src"
grep -q '^const EIGEN_LAZINESS: f64 = 5.0;' "$cma_src"
sed -i 's/^const EIGEN_LAZINESS: f64 = 5.0;/const EIGEN_LAZINESS: f64 = 2.0;/' "$cma_src"
build
expect "$(sections_statuses)" "repeatability=cached goal-space=cached goal-babbling=cached outlier-cut=ran figures=cached" "outlier-cut edited"
expect "$(statuses)" "repeatability=cached goal-space=cached goal-babbling=cached outlier-cut=ran cma-babbling=ran gmm-fit=ran gmm-evaluate=ran stiffness=ran figures=ran" "cma-babbling's library edited"

# A new contract file, as adding a stage kind brings one, reruns nothing: tests/new_kind.sh
# checks that with the kind it adds (one rebuild of the whole tree for both).

# A contract file edited (its column handles decide what stages read), the two edits
# above undone, against the run made before any edit: the stages that read or write
# goal-space's contracts rerun; their tables keep their bytes, so the stages after them
# that do not use those contracts stay cached.
cp "$run/cut.rs" "$cut_src"
cp "$run/cma.rs" "$cma_src"
printf '\n// edited by tests/code_cache.sh\n' >> "$contracts/goal_space.rs"
build
expect "$(statuses contract)" "repeatability=cached goal-space=ran goal-babbling=ran outlier-cut=ran cma-babbling=ran gmm-fit=cached gmm-evaluate=cached stiffness=cached figures=ran" "a contract file edited"

restore
trap - EXIT
if [ "${BABBLE_NO_REBUILD:-0}" = 1 ]; then
  echo "code cache: checkout restored (not rebuilt: BABBLE_NO_REBUILD=1)"
else
  build
fi
echo "code cache: 4 passed, 0 failed"
