#!/usr/bin/env bash
# The pip wheel as a Python user without Rust meets it: build it (wheel/build.sh),
# install it into a fresh venv, and in a directory with no clone, with a PATH that
# holds nothing but that venv (no cargo, no rustc), run the shipped paper pipeline by
# name and a two-seed study of it. The installed binary must be byte for byte the one
# `cargo build --release` makes, and its paper run must give the tables a run of the
# clone's pipelines/paper.toml gives. With BABBLE_WHEEL_BUILT=1 (tests/run, after the
# test build) the wheel must compile nothing: one feature set serves the tests, the
# binary and the wheel (Cargo.toml).
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$PWD"
babble="$repo/${CARGO_TARGET_DIR:-target}/release/babble"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "tests/wheel.sh: $*" >&2; exit 1; }

BABBLE_WHEEL_DIR="$tmp/wheels" wheel/build.sh 2>&1 | tee "$tmp/build.log"
if [ "${BABBLE_WHEEL_BUILT:-0}" = 1 ]; then
  compiled="$(grep -E '^ *Compiling ' "$tmp/build.log" || true)"
  [ -z "$compiled" ] || fail "the wheel compiled what the test build had built (the features differ):
$compiled"
  echo "wheel: compiled nothing, the test build's artefacts reused"
fi
wheels=("$tmp"/wheels/*.whl)
[ ${#wheels[@]} -eq 1 ] || fail "expected one wheel, found: ${wheels[*]}"
wheel="${wheels[0]}"
case "$(basename "$wheel")" in
  babble_arm-*-py3-none-manylinux_*_x86_64.whl | babble_arm-*-py3-none-manylinux_*_aarch64.whl) ;;
  *) fail "$(basename "$wheel"): not a manylinux wheel" ;;
esac
echo "wheel: $(basename "$wheel") ($(du -h "$wheel" | cut -f1))"

python3 -m venv "$tmp/venv"
"$tmp/venv/bin/pip" install --quiet --no-index --disable-pip-version-check "$wheel"
cmp "$tmp/venv/bin/babble" "$babble" || fail "the wheel's binary differs from $babble"
echo "the installed babble is byte-identical to cargo build --release's"

mkdir -p "$tmp/work" "$tmp/home"
cd "$tmp/work"
# Nothing but the venv on PATH: no toolchain, no clone, no repository files.
user() { env -i HOME="$tmp/home" PATH="$tmp/venv/bin" LANG=C.UTF-8 "$@"; }
user /bin/sh -c 'command -v cargo rustc' && fail "a Rust toolchain is on the user's PATH"
user babble --version
# Captured first: `grep -q` stops reading at the first match, and under pipefail the
# writer's SIGPIPE would fail the check.
pipelines=$(user babble pipelines)
grep -q '^paper ' <<<"$pipelines" || fail "babble pipelines does not list paper: $pipelines"
user babble run paper --out runs/paper --quiet
for f in goal-babbling/samples.parquet gmm-fit/fits.parquet figures/fig07_error_variance.png figures/fig07_error_variance.svg manifest.json; do
  [ -s "runs/paper/$f" ] || fail "babble run paper wrote no runs/paper/$f"
done
user babble study paper --seeds 1..2 --out runs/study --quiet
for f in study.parquet study_goals.parquet study.md; do
  [ -s "runs/study/$f" ] || fail "babble study paper wrote no runs/study/$f"
done
user babble inspect runs/study/study.parquet | grep -q 'babble.stage' || fail "babble inspect shows no provenance"

# The shipped text is the file's: the same tables as a run of the clone's file.
"$babble" run "$repo/pipelines/paper.toml" --out "$tmp/clone-paper" --quiet
(cd runs/paper && find . -name '*.parquet' | sort | xargs sha256sum) >"$tmp/wheel.sums"
(cd "$tmp/clone-paper" && find . -name '*.parquet' | sort | xargs sha256sum) >"$tmp/clone.sums"
diff "$tmp/wheel.sums" "$tmp/clone.sums" || fail "the shipped paper pipeline's tables differ from pipelines/paper.toml's"
echo "wheel: paper and a two-seed study ran from the installed wheel; $(wc -l <"$tmp/wheel.sums") tables match the clone's"
