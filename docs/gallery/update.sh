#!/usr/bin/env bash
# Redraw the README's gallery: the figures of a full-size paper run on the simulated
# arm (`babble run paper`, seed 2026), as the figures stage draws them. A test
# (tests/figures.rs) reruns the same run and fails when these files are not current.
#   docs/gallery/update.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --quiet
run="$(mktemp -d)"
trap 'rm -rf "$run"' EXIT
target/release/babble run paper --out "$run/paper" --quiet
rm -f docs/gallery/*.png
cp "$run"/paper/figures/fig*.png "$run"/paper/figures/stiffness.png "$run"/paper/figures/synergy.png docs/gallery/
ls docs/gallery/*.png | wc -l | xargs echo "docs/gallery: figures"
