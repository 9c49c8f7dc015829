#!/usr/bin/env bash
# Print src/layout.rs for the MuJoCo whose headers are under $1/include (the pip
# wheel's package directory, e.g. ~/.cache/babble/venv/lib/python3.11/site-packages/mujoco).
#   mujoco/layout/generate.sh "$MUJOCO_DIR" > mujoco/src/layout.rs
set -euo pipefail
dir=${1:?usage: generate.sh MUJOCO_DIR (the directory holding include/mujoco/mujoco.h)}
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cc -std=c11 -I"$dir/include" "$here/print_layout.c" -o "$out/print_layout"
"$out/print_layout"
