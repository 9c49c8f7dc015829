#!/usr/bin/env bash
# Re-measure what the docs quote, then write every quoted number and block.
#
#   docs/results/update.sh [run-paper] [study-paper] [fidelity]    (default: all three)
#
# run-paper: one `babble run pipelines/paper.toml` at its seed (seconds), what the stage
#   READMEs quote; failed on a stage code change like study-paper.
# study-paper: 20 seeds of pipelines/paper.toml (2–4 min on 2 cores); also re-renders
#   docs/study.md. tests/docs_fresh.rs fails once a stage's code differs from the code
#   that measured it.
# fidelity: the 9-variant ablation of docs/fidelity.md, 180 runs (about 15 min on 2
#   idle cores). Its tables record the code that measured them; they are not failed on
#   a code change (see docs/results/README.md).
# BABBLE (default: target/release/babble, else `babble`) and BABBLE_PYTHON (a Python
# with pyarrow and numpy; default: the tests' venv) may be set; OUT (default runs/)
# holds the studies.
set -euo pipefail
cd "$(dirname "$0")/../.."
babble="${BABBLE:-$( [ -x target/release/babble ] && echo target/release/babble || echo babble )}"
py="${BABBLE_PYTHON:-${XDG_CACHE_HOME:-$HOME/.cache}/babble/venv/bin/python}"
out="${OUT:-runs}"
which=("$@")
[ ${#which[@]} -gt 0 ] || which=(run-paper study-paper fidelity)
for w in "${which[@]}"; do
  case "$w" in
    run-paper)
      "$babble" run pipelines/paper.toml --out "$out/results-paper" --quiet
      "$py" docs/results/update.py measure run-paper "$out/results-paper" ;;
    study-paper)
      "$babble" study pipelines/paper.toml --seeds 1..20 --out "$out/study-20" --quiet
      python3 docs/study/render.py "$out/study-20"
      "$py" docs/results/update.py measure study-paper "$out/study-20" ;;
    fidelity)
      OLDFB='goal-babbling.feedback_gain=0.3;goal-babbling.feedback_steps=3;goal-babbling.feedback_max_shift=0.02;outlier-cut.feedback_gain=0.3;outlier-cut.feedback_steps=3;outlier-cut.feedback_max_shift=0.02'
      FRESH='arm.fresh_per_stage=true;cma-babbling.parallel_arms=true;gmm-evaluate.parallel_arms=true'
      STOP='cma-babbling.stopping="pycma";cma-babbling.max_generations=100'
      "$babble" study pipelines/paper.toml --seeds 1..20 --out "$out/fidelity" --quiet \
        --variant base --variant 'cma-babbling.sigma0_rule="variance"' --variant "$STOP" \
        --variant 'cma-babbling.goal_selection="farthest"' --variant "$FRESH" --variant "$OLDFB" \
        --variant "$STOP;cma-babbling.goal_selection=\"farthest\";$FRESH;$OLDFB" --variant 'arm.preset="stationary"' \
        --variant 'gmm-fit.method="variational"'
      "$py" docs/results/update.py measure fidelity "$out/fidelity"
      cp "$out/fidelity/figures/study_fig7_goals.png" docs/fidelity_fig7_goals.png
      cp "$out/fidelity/figures/study_xs_feedback.png" docs/fidelity_xs_feedback.png ;;
    *) echo "update.sh: unknown table $w (run-paper, study-paper, fidelity)" >&2; exit 2 ;;
  esac
done
python3 docs/results/update.py check
