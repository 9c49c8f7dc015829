#!/usr/bin/env bash
# Validation of `babble calibrate` without a real arm (docs/calibration.md): for each
# hidden robot in datasets/robots/, record the calibration protocol on it twice (seed 1
# to fit, seed 2 to judge), calibrate from `paper`, judge the twin, the robot's own
# parameters (its noise floor) and `paper` on the held-out recording, measure the error
# against recording length, then run the paper pipeline over seeds 1..SEEDS on the robot
# and on its twin (paired by seed) and compare the headline numbers; last, paper-robot
# fitted as recorded and wired otherwise (its muscles reversed).
#   tests/calibration/validate.sh [OUT=runs/calibration] [SEEDS=10]
# About 7 minutes on 2 cores with the defaults.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:-runs/calibration}
SEEDS=${2:-10}
BABBLE=${BABBLE:-./target/release/babble}
PY=${PY:-$HOME/.cache/babble/venv/bin/python}
[ -x "$BABBLE" ] || cargo build --release -q
mkdir -p "$OUT"
for robot in datasets/robots/*.toml; do
  name=$(basename "$robot" .toml)
  dir="$OUT/$name"
  mkdir -p "$dir"
  for seed in 1 2; do
    "$BABBLE" run pipelines/calibrate.toml --set "arm.preset=file:$robot" --set "seed=$seed" --out "$dir/rec-$seed" -q
  done
  train=("$dir"/rec-1/repeatability/arm.mcap "$dir"/rec-1/motor-babbling/arm.mcap)
  holdout="$dir/rec-2/motor-babbling/arm.mcap"
  # --force: a fit the misfit rules refuse is still written (marked NOT A TWIN in its
  # description) and judged, so the tables show what the refusal was about.
  "$BABBLE" calibrate "${train[@]}" --holdout "$holdout" --out "$dir/twin.toml" --force --json > "$dir/twin.json"
  "$BABBLE" calibrate "$holdout" --judge "file:$robot" --judge "file:$dir/twin.toml" --judge paper --json > "$dir/judge.json"
  for n in 250 500 1000 2000; do
    "$BABBLE" calibrate "$dir/rec-1/motor-babbling/arm.mcap" --first "$n" --holdout "$holdout" --blocks 0 --force \
      --out "$dir/twin-first-$n.toml" --json > "$dir/twin-first-$n.json"
  done
  "$BABBLE" study pipelines/paper.toml --seeds "1..$SEEDS" -q --out "$dir/study" \
    --variant "arm.preset=file:$robot" --variant "arm.preset=file:$dir/twin.toml"
done
# An arm the family cannot express, beside its control: the protocol recorded on
# paper-robot, fitted as recorded and with its 24 muscles ingested in reverse order (an
# arm wired otherwise: each command moves other muscles than the model's). The table
# shows whether the misfit rules refuse the reversed fit and pass the one as recorded
# (recorded, not failed, as every table here). The floor is the
# arm's own D (--repeatability), as on a real arm: paper-robot creeps, so the camera
# noise alone understates what its own parameters miss; judge.json shows how much.
w="$OUT/wired"
mkdir -p "$w"
for seed in 1 2; do
  "$BABBLE" run pipelines/calibrate.toml --set "arm.preset=file:arm/presets/paper-robot.toml" --set "seed=$seed" \
    --out "$w/rec-$seed" -q
done
reversed=$(seq 24 -1 1 | sed 's/^/muscle_/' | paste -sd,)
for wiring in recorded reversed; do
  order=()
  [ "$wiring" = reversed ] && order=(--muscles "$reversed")
  for part in rec-1/repeatability rec-1/motor-babbling rec-2/motor-babbling; do
    "$BABBLE" ingest "$w/$part/arm.mcap" --out "$w/$wiring/${part//\//-}" "${order[@]}" > /dev/null
  done
  t="$w/$wiring"
  "$BABBLE" calibrate "$t/rec-1-repeatability/ingest/samples.parquet" "$t/rec-1-motor-babbling/ingest/samples.parquet" \
    --holdout "$t/rec-2-motor-babbling/ingest/samples.parquet" --out "$t/fit.toml" --force --json \
    --repeatability "$w/rec-1" > "$t/fit.json" 2> "$t/calibrate.err"
  "$BABBLE" calibrate "$t/rec-2-motor-babbling/ingest/samples.parquet" --judge "file:arm/presets/paper-robot.toml" \
    --judge "file:$t/fit.toml" --judge paper --json > "$t/judge.json"
done
# The fit as recorded once more, on the default floor of a PAM arm (the camera noise).
t="$w/recorded" c="$w/camera-floor"
mkdir -p "$c"
"$BABBLE" calibrate "$t/rec-1-repeatability/ingest/samples.parquet" "$t/rec-1-motor-babbling/ingest/samples.parquet" \
  --holdout "$t/rec-2-motor-babbling/ingest/samples.parquet" --out "$c/fit.toml" --force --json \
  > "$c/fit.json" 2> "$c/calibrate.err"
"$BABBLE" calibrate "$t/rec-2-motor-babbling/ingest/samples.parquet" --judge "file:arm/presets/paper-robot.toml" \
  --judge "file:$c/fit.toml" --judge paper --json > "$c/judge.json"
"$PY" tests/calibration/tables.py "$OUT" | tee "$OUT/tables.md"
