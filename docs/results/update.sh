#!/usr/bin/env bash
# Re-measure what the docs quote, then write every quoted number and block.
#
#   docs/results/update.sh [run-paper] [study-paper] [fidelity] [fidelity-paper-robot] [active]
#     [paper-robot] [calibration] [myoarm-truth] [myoarm-why] [myoarm-compare] [myoarm-calibration] [disk] [bench]
#     (default: all but the myoarm ones, which need MuJoCo, and bench, which wants idle cores)
#
# run-paper: one `babble run pipelines/paper.toml` at its seed (seconds), what the stage
#   READMEs quote; failed on a stage code change like study-paper.
# study-paper: 20 seeds of pipelines/paper.toml (2–4 min on 2 cores); also re-renders
#   docs/study.md. tests/docs_fresh.rs fails once a stage's code differs from the code
#   that measured it.
# fidelity: the 9-variant ablation of docs/fidelity.md, 180 runs (about 15 min on 2
#   idle cores). Its tables record the code that measured them; they are not failed on
#   a code change (see docs/results/README.md).
# active: docs/active.md's comparison, 5 studies of 20 seeds and 2 comparisons on the
#   shipped truth (about 20 min on 2 cores); recorded like fidelity.
# fidelity-paper-robot: the ablation repeated on `paper-robot` (160 runs, about 12 min).
# paper-robot: docs/fidelity.md's match of the `paper-robot` preset (about 2 min).
# calibration: docs/calibration.md's hidden robots (about 7 min).
# myoarm-truth: docs/mujoco.md's run judged on the myoArm's truth (MuJoCo, MUJOCO_DIR).
# myoarm-why: docs/mujoco.md's one-seed run, why it does not learn, and 4 variants (MuJoCo).
# myoarm-compare: docs/active.md's four methods on the myoArm's truth, seed by seed, merged (MuJoCo).
# myoarm-calibration: docs/calibration.md's "Another arm": the PAM family fitted to the myoArm (MuJoCo).
# disk: the README's bytes per run, kept whole, trimmed to its tables and to its facts (about 1.5 min).
# bench: the benchmarks and peers at their documented sizes (see below; BENCH picks some).
# BABBLE (default: target/release/babble, else `babble`) and BABBLE_PYTHON (a Python
# with pyarrow and numpy; default: the tests' venv) may be set; OUT (default runs/)
# holds the studies.
set -euo pipefail
cd "$(dirname "$0")/../.."
babble="${BABBLE:-$( [ -x target/release/babble ] && echo target/release/babble || echo babble )}"
py="${BABBLE_PYTHON:-${XDG_CACHE_HOME:-$HOME/.cache}/babble/venv/bin/python}"
out="${OUT:-runs}"
which=("$@")
[ ${#which[@]} -gt 0 ] || which=(run-paper study-paper fidelity fidelity-paper-robot active paper-robot calibration disk)
# The ablation's former defaults (docs/fidelity.md), shared by fidelity and fidelity-paper-robot.
OLDFB='goal-babbling.feedback_gain=0.3;goal-babbling.feedback_steps=3;goal-babbling.feedback_max_shift=0.02;outlier-cut.feedback_gain=0.3;outlier-cut.feedback_steps=3;outlier-cut.feedback_max_shift=0.02'
FRESH='arm.fresh_per_stage=true;cma-babbling.parallel_arms=true;gmm-evaluate.parallel_arms=true'
STOP='cma-babbling.stopping="pycma";cma-babbling.max_generations=100'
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
      "$babble" study pipelines/paper.toml --seeds 1..20 --out "$out/fidelity" --quiet \
        --variant base --variant 'cma-babbling.sigma0_rule="variance"' --variant "$STOP" \
        --variant 'cma-babbling.goal_selection="farthest"' --variant "$FRESH" --variant "$OLDFB" \
        --variant "$STOP;cma-babbling.goal_selection=\"farthest\";$FRESH;$OLDFB" --variant 'arm.preset="stationary"' \
        --variant 'gmm-fit.method="variational"'
      "$py" docs/results/update.py measure fidelity "$out/fidelity"
      cp "$out/fidelity/figures/study_fig7_goals.png" docs/fidelity_fig7_goals.png
      cp "$out/fidelity/figures/study_xs_feedback.png" docs/fidelity_xs_feedback.png ;;
    fidelity-paper-robot)
      # docs/fidelity.md's §V on `paper-robot`: the ablation's first seven variants and the
      # creep-free control, 160 runs (about 12 min on 2 cores).
      "$babble" study pipelines/paper.toml --seeds 1..20 --out "$out/fidelity-paper-robot" --quiet \
        --set 'arm.preset="paper-robot"' \
        --variant base --variant 'cma-babbling.sigma0_rule="variance"' --variant "$STOP" \
        --variant 'cma-babbling.goal_selection="farthest"' --variant "$FRESH" --variant "$OLDFB" \
        --variant "$STOP;cma-babbling.goal_selection=\"farthest\";$FRESH;$OLDFB" \
        --variant 'arm.preset="file:arm/presets/paper-robot-stationary.toml"'
      "$py" docs/results/update.py measure fidelity-paper-robot "$out/fidelity-paper-robot" ;;
    active)
      # docs/active.md: the paper pipeline, the active learner and the two controls over 20
      # seeds on the shipped truth, and the competence measure's variant (about 20 min).
      a="$out/active"
      "$babble" study pipelines/paper.toml --seeds 1..20 --out "$a/paper" --quiet
      # An active run that finds no task space stops before CMA-ES (seed 14 of the
      # default, more with the normalised measure): the study says so and exits 1, and
      # compare judges what the run learned. Any other failure leaves no study.json.
      "$babble" study pipelines/active.toml --seeds 1..20 --out "$a/active" --quiet || [ -f "$a/active/study.json" ]
      "$babble" study pipelines/active-random-goals.toml --seeds 1..20 --out "$a/random-goals" --quiet
      "$babble" study pipelines/motor-babbling.toml --seeds 1..20 --out "$a/motor" --quiet
      "$babble" study pipelines/active.toml --seeds 1..20 --out "$a/active-normalised" --quiet \
        --set active-goal-babbling.competence=normalised || [ -f "$a/active-normalised/study.json" ]
      "$babble" compare paper="$a/paper" active="$a/active" random-goals="$a/random-goals" motor="$a/motor" \
        --truth datasets/truth-sim-paper --out "$a/compare" --quiet
      "$babble" compare active="$a/active" active-normalised="$a/active-normalised" random-goals="$a/random-goals" \
        --truth datasets/truth-sim-paper --out "$a/compare-competence" --quiet
      "$py" docs/results/update.py measure active "$a"
      cp "$a/compare/compare_curves.png" docs/active_curves.png ;;
    paper-robot)
      # docs/fidelity.md's match of `paper-robot` to the published statistics: the §III–IV
      # stages it was matched on, 20 seeds on it and 10 on `paper` (about 2 min).
      "$babble" study pipelines/paper-sections-3-4.toml --seeds 1..20 --out "$out/paper-robot/paper-robot" --quiet \
        --set 'arm.preset="paper-robot"'
      "$babble" study pipelines/paper-sections-3-4.toml --seeds 1..10 --out "$out/paper-robot/paper" --quiet
      "$py" docs/results/update.py measure paper-robot "$out/paper-robot" ;;
    calibration)
      # docs/calibration.md: the four hidden robots recorded, calibrated, judged and run
      # over 10 seeds beside their twins (tests/calibration/validate.sh, about 7 min).
      BABBLE="$babble" PY="$py" tests/calibration/validate.sh "$out/calibration" 10 >/dev/null
      "$py" docs/results/update.py measure calibration "$out/calibration" ;;
    myoarm-truth)
      # docs/mujoco.md: pipelines/myoarm.toml's seed 1 (the myoArm study's first run; about
      # 25 min of one core unless MYOARM_RUN names a finished one) judged on the shipped
      # myoArm truth at 0 and 20 000 samples (about 2 min).
      run="${MYOARM_RUN:-$out/myoarm-seed1}"
      [ -f "$run/manifest.json" ] || "$babble" run pipelines/myoarm.toml --set seed=1 --out "$run" --quiet
      "$babble" compare paper="$run" --truth datasets/truth-myoarm --every 20000 --out "$out/myoarm-compare" --quiet \
        >/dev/null
      "$py" docs/results/update.py measure myoarm-truth "$out/myoarm-compare" ;;
    myoarm-why)
      # docs/mujoco.md's one-seed and "why" tables: the same seed-1 run as myoarm-truth's,
      # measured from its tables by docs/mujoco/why.py beside pipelines/paper.toml's seed 1
      # (seconds), and its goal babbling continued from its goal space for 8000 samples,
      # the pipeline's settings against one change each (5 runs, about 27 min of one core here).
      run="${MYOARM_RUN:-$out/myoarm-seed1}"
      [ -f "$run/manifest.json" ] || "$babble" run pipelines/myoarm.toml --set seed=1 --out "$run" --quiet
      "$babble" run pipelines/paper.toml --set seed=1 --out "$out/paper-seed1" --quiet >/dev/null
      # One line per variant: its name, the stages it reruns in order, then its --set
      # arguments (derived from the run's own settings).
      "$py" docs/results/update.py why-variants "$run" pipelines/myoarm.toml | while read -r name stages sets; do
        for stage in ${stages//,/ }; do
          # shellcheck disable=SC2086 # the sets are words without spaces
          "$babble" run pipelines/myoarm.toml --data "$run" --only "$stage" --quiet --out "$out/myoarm-why/$name" \
            --set goal-babbling.samples=8000 $sets >/dev/null
        done
      done
      "$py" docs/results/update.py measure myoarm-why "$run" "$out/paper-seed1" "$out/myoarm-why" ;;
    myoarm-compare)
      # docs/mujoco.md: docs/active.md's four methods on the myoArm's truth, in parts of one
      # seed each. For every seed of 1..MYOARM_SEEDS (default 3) without a part in
      # datasets/compare-myoarm/: the paper pipeline's run (MYOARM_STUDY's runs/base/SEED when
      # it is there whole, e.g. the 20-seed study's, else run here), the active learner and
      # its two controls on the same arm (`--set arm=pipelines/myoarm.toml`), then that seed's
      # comparison, whose tables and report become datasets/compare-myoarm/SEED/. All parts
      # are merged (`babble compare --merge`, the same tables as comparing every run at once)
      # into the comparison docs/mujoco.md quotes. About an hour of a core per seed.
      n="${MYOARM_SEEDS:-3}"
      cmp="$out/myoarm-methods"
      parts=datasets/compare-myoarm
      for s in $(seq 1 "$n"); do
        [ -f "$parts/$s/runs.parquet" ] && continue
        paper="${MYOARM_STUDY:-/nonexistent}/runs/base/$s"
        if ! [ -f "$paper/manifest.json" ] || ! [ -f "$paper/goal-babbling/samples.parquet" ]; then
          paper="$cmp/paper/$s"
          [ -f "$paper/manifest.json" ] || "$babble" run pipelines/myoarm.toml --set seed="$s" --out "$paper" --quiet >/dev/null
        fi
        for m in active:active random-goals:active-random-goals motor:motor-babbling; do
          d="$cmp/${m%%:*}/$s"
          [ -f "$d/manifest.json" ] || "$babble" run "pipelines/${m#*:}.toml" --set seed="$s" \
            --set arm=pipelines/myoarm.toml --out "$d" --quiet >/dev/null
        done
        rm -rf "$cmp/part/$s"
        "$babble" compare paper="$paper" active="$cmp/active/$s" random-goals="$cmp/random-goals/$s" \
          motor="$cmp/motor/$s" --truth datasets/truth-myoarm --every 10000 --out "$cmp/part/$s" --quiet >/dev/null
        mkdir -p "$parts/$s"
        cp "$cmp/part/$s"/{points,curves,sets,runs}.parquet "$cmp/part/$s/compare.md" "$parts/$s/"
      done
      merge=()
      for p in "$parts"/*/; do merge+=(--merge "$p"); done
      rm -rf "$cmp/merged"
      "$babble" compare "${merge[@]}" --truth datasets/truth-myoarm --out "$cmp/merged" --quiet >/dev/null
      "$py" docs/results/update.py measure myoarm-compare "$cmp/merged" ;;
    disk)
      # The README's disk figures: pipelines/paper.toml at seeds 2026, 1 and 2, every file
      # kept, `--keep tables` and `--keep facts` (about 1.5 min on 2 cores).
      rm -rf "$out/disk"
      "$babble" study pipelines/paper.toml --seeds 2026,1,2 --keep all --out "$out/disk/all" --quiet
      "$babble" study pipelines/paper.toml --seeds 2026,1,2 --keep tables --out "$out/disk/tables" --quiet
      "$babble" study pipelines/paper.toml --seeds 2026,1,2 --keep facts --out "$out/disk/facts" --quiet
      "$py" docs/results/update.py measure disk "$out/disk" ;;
    myoarm-calibration)
      # docs/calibration.md's "Another arm": the calibration protocol recorded on the myoArm
      # (MuJoCo; about 12 min of one core), the PAM family fitted to it (forced: it is no
      # twin), and pipelines/paper.toml on that forced twin at seed 2026 (about 1 min).
      c="$out/myoarm-calibration"
      [ -f "$c/a/manifest.json" ] || "$babble" run pipelines/calibrate-myoarm.toml --out "$c/a" --quiet >/dev/null
      [ -f "$c/b/manifest.json" ] || "$babble" run pipelines/calibrate-myoarm.toml --set seed=2 \
        --set motor-babbling.samples=1500 --out "$c/b" --quiet >/dev/null
      "$babble" calibrate "$c/a/repeatability/arm.mcap" "$c/a/motor-babbling/arm.mcap" \
        --holdout "$c/b/motor-babbling/arm.mcap" --out "$c/myo.toml" --force 2> "$c/calibrate.err" >/dev/null
      rm -rf "$c/twin"
      "$babble" run pipelines/paper.toml --set "arm.preset=\"file:$c/myo.toml\"" --set seed=2026 --out "$c/twin" \
        --quiet >/dev/null
      # The arm's own numbers beside the twin's: pipelines/myoarm.toml's seed 1, as myoarm-truth's.
      run="${MYOARM_RUN:-$out/myoarm-seed1}"
      [ -f "$run/manifest.json" ] || "$babble" run pipelines/myoarm.toml --set seed=1 --out "$run" --quiet
      "$py" docs/results/update.py measure myoarm-calibration "$c" "$run" ;;
    bench)
      # docs/performance.md's, docs/soak.md's and docs/mujoco.md's speed figures: every
      # benchmark and peer at its documented size, each appending its figures to
      # $out/bench.jsonl (BABBLE_RESULTS). BENCH names a subset (default: all; about 30 min
      # on 2 idle cores, plus one build of the previous release for versus); a later
      # record replaces an earlier one's keys, so a subset rerun keeps the rest. Needs
      # MuJoCo (mujoco, physics, compose), Debian's ROS 1 (adapter, soak) and the venv.
      mkdir -p "$out"
      export BABBLE_RESULTS="$(cd "$out" && pwd)/bench.jsonl" BABBLE_PYTHON="$py"
      export MUJOCO_DIR="${MUJOCO_DIR:-$("$py" -c 'import mujoco, os; print(os.path.dirname(mujoco.__file__))' 2>/dev/null)}"
      # The sitting: the code every record below was measured with (pages and tables
      # being edited do not make it another code).
      code="$(git describe --always --abbrev=7)"
      git diff --quiet HEAD -- . ':!docs' ':!*.md' || code="$code-dirty"
      printf '{"bench": "sitting", "fields": {"commit": "%s", "date": "%s"}}\n' "$code" "$(date +%F)" >> "$BABBLE_RESULTS"
      for b in ${BENCH:-arm adapter soak study mujoco physics compose ingest gmm versus}; do
        echo "update.sh bench: $b" >&2
        case "$b" in
          arm) cargo test --release --bench arm_forward
            cargo test --release --test e2e sim_arm_calibration ;;
          adapter) cargo test --release --bench ros_adapter ;;
          soak) for n in 10000 50000 150000; do BABBLE_SOAK_COMMANDS=$n cargo test --release --bench ros_soak; done ;;
          study) cargo test --release --bench study ;;
          mujoco) cargo test --release --bench mujoco_steps ;;
          physics) "$py" docs/mujoco/physics_step.py 40 ;;
          compose)
            # Also checks that the shipped model is what the script writes.
            tmp="$(mktemp -d)"
            "$py" datasets/myoarm/compose.py "$tmp/myoarm.xml"
            cmp "$tmp/myoarm.xml" datasets/myoarm/myoarm.xml
            rm -r "$tmp" ;;
          ingest) "$py" -W ignore tests/peers/ingest_vs_python.py "$babble" --minutes 120 ;;
          gmm)
            [ -f "$out/results-paper/manifest.json" ] || "$babble" run pipelines/paper.toml --out "$out/results-paper" --quiet
            "$py" -W ignore tests/peers/gmm_vs_sklearn.py "$babble" "$out/results-paper" ;;
          versus) "$py" benches/versus_release.py ;;
          *) echo "update.sh bench: unknown benchmark $b" >&2; exit 2 ;;
        esac
      done
      "$py" docs/results/update.py measure bench "$out/bench.jsonl" ;;
    *) echo "update.sh: unknown table $w (run-paper, study-paper, fidelity, fidelity-paper-robot, active," \
      "paper-robot, calibration, myoarm-truth, myoarm-why, myoarm-compare, myoarm-calibration, disk, bench)" >&2; exit 2 ;;
  esac
done
python3 docs/results/update.py check
