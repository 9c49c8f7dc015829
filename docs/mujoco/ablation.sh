#!/usr/bin/env bash
# Why goal babbling does not learn the myoArm: goal babbling alone (8000 samples,
# evaluated at 4000 and 8000) continued from a stored run's goal-space, the pipeline's
# settings against one change each (docs/mujoco.md, "Why it does not learn").
#   docs/mujoco/ablation.sh RUN OUT      # RUN: a run of pipelines/myoarm.toml
set -euo pipefail
run=${1:?usage: ablation.sh RUN OUT}
out=${2:?usage: ablation.sh RUN OUT}
babble=${BABBLE:-babble}
common=(--data "$run" --only goal-babbling -q --set goal-babbling.samples=8000 --set goal-babbling.eval_every=4000)
# Lengths by the measured workspace, (166.9 L / 4.8 L)^(1/3) = 3.26 × the paper's,
# instead of the reach ratio's 1.08.
workspace=(--set goal-babbling.step_x=0.0652 --set goal-babbling.radius=0.0652 --set goal-babbling.width=0.1304
  --set goal-babbling.w_eff_cap=1.304)
quiet=(--set goal-babbling.sigma=0.02 --set goal-babbling.sigma_delta=0.002)
"$babble" run pipelines/myoarm.toml --out "$out/base" "${common[@]}"
"$babble" run pipelines/myoarm.toml --out "$out/workspace" "${common[@]}" "${workspace[@]}"
"$babble" run pipelines/myoarm.toml --out "$out/sigma" "${common[@]}" "${quiet[@]}"
"$babble" run pipelines/myoarm.toml --out "$out/sigma-workspace" "${common[@]}" "${quiet[@]}" "${workspace[@]}"
for v in base workspace sigma sigma-workspace; do
  python3 -c "import json, sys; s = json.load(open(sys.argv[1]))['summary']; \
print(sys.argv[2], [round(c['mean_m'] * 100, 1) for c in s['curve']], 'cm; with feedback', \
round(s['xc_feedback']['mean_m'] * 100, 1), 'cm')" "$out/$v/goal-babbling/stage.json" "$v"
done
