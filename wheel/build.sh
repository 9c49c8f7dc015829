#!/usr/bin/env bash
# Build babble's pip wheel: the command line as a plain binary (maturin, `bindings =
# "bin"` in pyproject.toml), tagged manylinux for the oldest glibc its symbols allow.
# Building needs a Rust toolchain; installing the wheel does not (docs/python.md):
#   wheel/build.sh                  # → target/wheels/babble_arm-VERSION-py3-none-manylinux_*.whl
#   pip install target/wheels/babble_arm-*.whl
# maturin goes into the tests' venv when missing. The binary in the wheel is the one
# `cargo build --release` makes (same profile, same target directory; tests/wheel.sh
# checks). BABBLE_WHEEL_DIR puts the wheel elsewhere; other arguments go to maturin.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${BABBLE_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/babble/venv}"
if ! "$venv/bin/maturin" --version >/dev/null 2>&1; then
  [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check 'maturin>=1.5,<2'
fi
exec "$venv/bin/maturin" build --release --out "${BABBLE_WHEEL_DIR:-${CARGO_TARGET_DIR:-target}/wheels}" "$@"
