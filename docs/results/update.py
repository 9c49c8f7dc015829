#!/usr/bin/env python3
"""Measured numbers the docs quote, as small tables, and the docs rendered from them.

    python3 docs/results/update.py measure study-paper STUDY_DIR   # a study's report -> study-paper.tsv
    python3 docs/results/update.py measure fidelity STUDY_DIR      # the ablation -> fidelity.tsv
    python3 docs/results/update.py measure fidelity-paper-robot STUDY_DIR   # the same on paper-robot
    python3 docs/results/update.py measure run-paper RUN_DIR       # one paper run -> run-paper.tsv
    python3 docs/results/update.py measure myoarm-study STUDY_DIR  # the myoArm study -> myoarm-study.tsv
    python3 docs/results/update.py measure active OUT_DIR          # update.sh active's comparisons -> active.tsv
    python3 docs/results/update.py measure paper-robot OUT_DIR     # update.sh paper-robot's two studies -> paper-robot.tsv
    python3 docs/results/update.py measure calibration OUT_DIR     # tests/calibration/validate.sh OUT_DIR -> calibration.tsv
    python3 docs/results/update.py measure myoarm-truth COMPARE    # datasets/truth-myoarm, a run judged on it -> myoarm-truth.tsv
    python3 docs/results/update.py measure myoarm-why RUN PAPER_RUN VARIANTS   # one myoArm run, why.py, variants
    python3 docs/results/update.py why-variants RUN PIPELINE       # the variants' --set arguments (update.sh)
    python3 docs/results/update.py measure myoarm-compare COMPARE  # the four methods on the myoArm truth
    python3 docs/results/update.py measure disk OUT_DIR            # update.sh disk's two studies -> disk.tsv
    python3 docs/results/update.py measure bench RESULTS.jsonl     # the benchmarks' figures -> bench.tsv (bench.py)
    python3 docs/results/update.py measure suite LOG COMMIT NOTE   # a clean-clone .ci/run's step times -> suite.tsv
    python3 docs/results/update.py measure myoarm-calibration OUT ARM_RUN   # the PAM family fitted to the myoArm
    python3 docs/results/update.py docs                            # write every quoted number
    python3 docs/results/update.py check                           # exit 1 if a quoted number differs

`docs/results/update.sh` runs the studies and all of this. Each table NAME.tsv has the
columns key, value (the text the docs show) and what; NAME.json says which command,
babble version and stage code measured it. A page quotes a number as

    <!--r:NAME/KEY-->value<!--/r-->

and a generated table as a block

    <!--r:NAME/BLOCK:begin-->
    ...
    <!--r:end-->

`check` (run by tests/docs_fresh.rs, standard library only) fails when a quoted value or
a block is not what the table gives, or names a key no table has. `measure` reads Parquet
and needs pyarrow and numpy (the tests' venv).
"""
import csv
import json
import math
import os
import pathlib
import random
import re
import sys

import bench
import suite

# BABBLE_DOCS_ROOT: another tree's pages and tables (tests/docs_fresh.rs checks that a
# wrong number fails).
ROOT = pathlib.Path(os.environ.get("BABBLE_DOCS_ROOT") or pathlib.Path(__file__).resolve().parents[2])
HERE = ROOT / "docs" / "results"
INLINE = re.compile(r"<!--r:([a-z0-9-]+)/([A-Za-z0-9_.:-]+)-->(.*?)<!--/r-->")
# A block's markers and rows take the indentation of its begin marker (a table in a list).
BLOCK = re.compile(r"^([ \t]*)<!--r:([a-z0-9-]+)/([A-Za-z0-9_.-]+):begin-->\n(.*?)^\1<!--r:end-->", re.S | re.M)
RERUN = "docs/results/update.sh (or `python3 docs/results/update.py docs` after editing a table)"


def pages():
    """Every page that may quote a measurement: the READMEs and docs/."""
    skip = {"target", ".git", "runs", "node_modules"}
    for path in sorted(ROOT.rglob("*.md")):
        rel = path.relative_to(ROOT)
        if rel.parts[0] in skip or rel.parts[0].startswith(".") or (rel.parts[0] == "datasets" and len(rel.parts) > 2):
            continue
        yield path


def load(name):
    path = HERE / f"{name}.tsv"
    if not path.exists():
        return None
    with path.open(newline="") as f:
        return {row["key"]: row["value"] for row in csv.DictReader(f, delimiter="\t")}


def num(v):
    """As babble study's report writes a number (study/src/report.rs `num`)."""
    if v is None:
        return "—"
    if abs(v) >= 100.0 or v == round(v):
        return f"{v:.0f}"
    if abs(v) >= 1.0:
        return f"{v:.2f}"
    return f"{v:.3f}"


def signed(v):
    """A paired difference with its sign: −0.44 or +0.10."""
    text = num(v)
    return ("+" + text if v > 0 else text).replace("-", "−")


# ---------------------------------------------------------------- blocks ----------------

def block_fidelity_ablation(t, _table):
    rows = ["| | variant | Fig. 7 goals, median [IQR] | `fig7_most` (≥ 9/10) | per goal: CMA-ES closer / wider / both "
            "| X_S error with feedback | trials reaching f* |", "|---|---|---|---|---|---|---|"]
    i = 1
    while f"V{i}.label" in t:
        v = lambda k: t[f"V{i}.{k}"]  # noqa: E731
        rows.append(f"| V{i} | {v('label')} | {v('fig7_goals')} | {v('fig7_most')} | {v('closer')} / {v('wider')} / "
                    f"{v('both')} | {v('xs_feedback_cm')} cm | {v('f_star')} |")
        i += 1
    return "\n".join(rows) + "\n"


def block_fidelity_mixture(t, _table):
    rows = ["| per run, mean over its goals | EM, P by BIC (V1) | variational (V9) | variational − EM, paired by seed |",
            "|---|---|---|---|"]
    for key, what in [("baseline_error_cm", "baseline draws' error (cm)"), ("cma_error_cm", "CMA-ES draws' error (cm)"),
                      ("baseline_variance", "baseline draws' mean pressure variance (10⁻³ MPa²)"),
                      ("cma_variance", "CMA-ES draws' mean pressure variance (10⁻³ MPa²)"),
                      ("baseline_components", "baseline mixtures' components (EM: chosen P; variational: N_k ≥ 1)"),
                      ("cma_components", "CMA-ES mixtures' components (the same)"),
                      ("fig7_goals", "goals with the Fig. 7 result (of 10)")]:
        rows.append(f"| {what} | {t[f'mix.em.{key}']} | {t[f'mix.vb.{key}']} | {t[f'mix.diff.{key}']} |")
    return "\n".join(rows) + "\n"


MYOARM_ROWS = [
    ("d", "repeatability D (cm)", "1.2"), ("goals_xc", "\\|X_C\\|", "179"), ("xs_share", "\\|X_S\\| / \\|X_C\\|", "0.525"),
    ("xc_feedback", "error on X_C with feedback (cm)", "3.4"), ("xs_feedback", "error on X_S with feedback (cm)", "1.8"),
    ("fig7_goals", "goals with the Fig. 7 result (of 10)", "10"),
    ("cma_error", "CMA-ES draws' mean error (cm)", "—"), ("baseline_error", "baseline draws' mean error (cm)", "—"),
    ("trials_reached", "share of CMA-ES trials reaching f*", "1"),
    ("trial_search_minutes", "robot time of a trial's search (min)", "5"),
]


def block_mujoco_study(t, table):
    """The myoArm study beside the built-in arm's (median [IQR] (range))."""
    paper = table("study-paper")
    if paper is None:
        raise KeyError("study-paper")
    mine = f"{t['runs']} seeds" if t["runs"] == t["planned"] else f"{t['runs']} of {t['planned']} seeds"
    rows = [f"| quantity | paper | built-in PAM arm ({paper['runs']} seeds) | myoArm ({mine}) |",
            "|---|---:|---:|---:|"]
    cell = lambda x, k: f"{x[k]} {x[k + '.iqr']} ({x[k + '.range']})" if k in x else "—"  # noqa: E731
    for key, what, quoted in MYOARM_ROWS:
        rows.append(f"| {what} | {quoted} | {cell(paper, key)} | {cell(t, key)} |")
    return "\n".join(rows) + "\n"


# Why a claim the built-in arm judges cannot be judged on the myoArm (its collect gives "—").
MYOARM_CANNOT_SAY = {
    "fig10_stiffness_range": "needs the hand's stiffness, which babble computes for the PAM model only",
    "synergy_high_variance": "names Table I's muscles, which this arm does not have",
    "synergy_pairs_negative": "names Table I's muscle pairs 7–8 and 8–20",
}


def block_mujoco_claims(t, table):
    """Every claim of `babble study` on both arms, in the built-in study's order."""
    paper = table("study-paper")
    if paper is None:
        raise KeyError("study-paper")
    rows = [f"| claim | built-in PAM arm ({paper['runs']} seeds) | myoArm ({t['runs']} seeds) |", "|---|---:|---:|"]
    for key in (k for k in paper if k.startswith("claim.")):
        claim, mine = key.removeprefix("claim."), t.get(key, "—")
        if mine == "—":
            mine = f"— ({MYOARM_CANNOT_SAY[claim]}; docs/stiffness.md)"
        rows.append(f"| `{claim}` | {paper[key]} | {mine} |")
    return "\n".join(rows) + "\n"


BLOCKS = {
    ("myoarm-study", "claims"): block_mujoco_claims,
    ("fidelity", "ablation"): block_fidelity_ablation,
    ("fidelity", "mixture"): block_fidelity_mixture,
    ("myoarm-study", "side-by-side"): block_mujoco_study,
}


# ---------------------------------------------------------------- docs and check --------

def render(text, tables, problems, where):
    def table(name):
        if name not in tables:
            tables[name] = load(name)
        return tables[name]

    def inline(m):
        name, key, shown = m.groups()
        t = table(name)
        if t is None or key not in t:
            problems.append(f"{where}: quotes {name}/{key}, which docs/results/{name}.tsv does not have")
            return m.group(0)
        if shown != t[key]:
            problems.append(f"{where}: {name}/{key} reads `{shown}`, its table `{t[key]}`")
        return f"<!--r:{name}/{key}-->{t[key]}<!--/r-->"

    def block(m):
        indent, name, key, shown = m.groups()
        t, make = table(name), BLOCKS.get((name, key))
        if t is None or make is None:
            problems.append(f"{where}: block {name}/{key} has no table or renderer in docs/results/update.py")
            return m.group(0)
        try:
            body = "".join(indent + line for line in make(t, table).splitlines(keepends=True))
        except KeyError as e:
            problems.append(f"{where}: block {name}/{key} needs {e}, which docs/results/{name}.tsv does not have")
            return m.group(0)
        if shown != body:
            problems.append(f"{where}: block {name}/{key} is not what docs/results/{name}.tsv renders")
        return f"{indent}<!--r:{name}/{key}:begin-->\n{body}{indent}<!--r:end-->"

    return INLINE.sub(inline, BLOCK.sub(block, text))


def docs(write):
    tables, problems, quoted = {}, [], 0
    for path in pages():
        text = path.read_text()
        where = str(path.relative_to(ROOT))
        new = render(text, tables, problems, where)
        quoted += len(INLINE.findall(text)) + len(BLOCK.findall(text))
        if write and new != text:
            path.write_text(new)
    return problems, quoted


# ---------------------------------------------------------------- measure ---------------

def write_table(name, rows, meta):
    with (HERE / f"{name}.tsv").open("w", newline="") as f:
        w = csv.writer(f, delimiter="\t", lineterminator="\n")
        w.writerow(["key", "value", "what"])
        for key, value, what in rows:
            assert "\t" not in value and "\n" not in value, key
            w.writerow([key, value, what])
    (HERE / f"{name}.json").write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n")


def study_meta(study, command):
    runs = sorted((study / "runs").glob("*/*"))
    if not runs:
        sys.exit(f"{study}: no runs under runs/")
    meta = study_meta_of(runs, command)
    meta["pipeline"] = json.loads((study / "plan.json").read_text()).get("pipeline")
    return meta


def study_meta_of(runs, command):
    """The command, babble version and stage code of the runs (the first run's records)."""
    codes = {}
    for record in sorted(runs[0].glob("*/stage.json")):
        r = json.loads(record.read_text())
        if r["kind"] != "figures":
            codes[r["kind"]] = r["code"][:16]
    version = json.loads(runs[0].joinpath("manifest.json").read_text()).get("version", "?")
    return {"command": command, "babble": version, "stage_code": codes}


def variant(report, name):
    for v in report["variants"]:
        if v["variant"] == name:
            return v
    sys.exit(f"the study has no variant `{name}`: {[v['variant'] for v in report['variants']]}")


def claim_text(c):
    # No run could say (the claim needs what this arm lacks): as babble study's table, not 0/0.
    if c["of"] == 0:
        return "—"
    return f"{c['holds']}/{c['of']} ({c['low'] * 100:.0f}–{c['high'] * 100:.0f} %)"


def measure_study_paper(study, name="study-paper",
                        command="babble study pipelines/paper.toml --seeds 1..20 --out runs/study-20"):
    report = json.loads((study / "study.json").read_text())
    base = variant(report, "base")
    rows = []
    for c in base["claims"]:
        rows.append((f"claim.{c['id']}", claim_text(c), "runs holding / runs (95 % Wilson interval)"))
    for h in base["headlines"]:
        if h.get("median") is None:
            continue
        rows.append((h["id"], num(h["median"]), "median over runs"))
        rows.append((f"{h['id']}.iqr", f"[{num(h['q1'])}, {num(h['q3'])}]", "interquartile range"))
        rows.append((f"{h['id']}.range", f"{num(h['min'])}–{num(h['max'])}", "min–max"))
    rows.append(("runs", str(base["runs"]), "runs of the study"))
    rows.append(("planned", str(len(json.loads((study / "plan.json").read_text())["runs"])), "runs planned"))
    rows += synergy_consistency(study)
    if name != "study-paper":
        write_table(name, rows, study_meta(study, command))
        return
    # Fig. 8 over the trials of all runs (cma-babbling's summary counts).
    import pyarrow.parquet as pq
    runs = [r for r in pq.read_table(study / "study.parquet").to_pylist() if r["variant"] == "base"]
    total = lambda k: sum(r[f"cma-babbling.{k}"] for r in runs)  # noqa: E731
    reached, rose_reached = total("trials_reached_f_target"), total("trials_reached_sigma_rose")
    capped = total("trials_ended_by_robot_time_cap")
    # σ rose in trials_sigma_rose trials; those not reaching f* are the capped ones
    # only when no other stop ended a trial, which is checked.
    if reached + capped != total("trials"):
        sys.exit(f"{study}: {total('trials') - reached - capped} trials ended neither at f* nor by the cap")
    rows += [("sigma.reached", str(reached), "trials reaching f*, all runs"),
             ("sigma.rose_reached", str(rose_reached), "of those, trials whose σ rose above σ0 at some generation"),
             ("sigma.rose_reached_share", f"{100 * rose_reached / reached:.0f} %", "the same, share"),
             ("sigma.trials", str(total("trials")), "CMA-ES trials, all runs"),
             ("sigma.capped", str(capped), "trials stopped by the robot-time cap, all runs"),
             ("sigma.capped_share", f"{100 * capped / total('trials'):.0f} %", "the same, share"),
             ("sigma.rose_capped", str(total("trials_sigma_rose") - rose_reached),
              "of those, trials whose σ rose above σ0")]
    rows += verdict_ranges(runs)
    # Fig. 7's caption read strictly (`every_muscle_wider`), per goal over all runs.
    goals = [g for g in pq.read_table(study / "study_goals.parquet").to_pylist()
             if g["variant"] == "base" and g["dataset"] == "cma"]
    every = sum(g["muscles_wider"] == g["muscles"] for g in goals)
    wider = sorted(g["muscles_wider"] for g in goals)
    rows += [("strict.goals", str(len(goals)), "queried goals, all runs"),
             ("strict.every_share", f"{100 * every / len(goals):.1f} %",
              "goals where every muscle's variance is larger with CMA-ES"),
             ("strict.muscles_wider_median", num(quantile(wider, 0.5)), "muscles wider with CMA-ES, median over goals"),
             ("strict.muscles", str(goals[0]["muscles"]), "muscles of the arm")]
    write_table(name, rows, study_meta(study, command))


def verdict_ranges(runs):
    """docs/fidelity.md's verdict table: over the study's runs, the range of each
    quantity a "not a learned model" rule compares (stages/figures/src/verdict.rs)."""
    def last_curve(r):
        k = max(int(c.split(".")[2]) for c in r if c.startswith("goal-babbling.curve.") and c.endswith(".mean_m")
                and r[c] is not None)
        return r[f"goal-babbling.curve.{k}.mean_m"]

    def span(values, fmt):
        return f"{fmt(min(values))}–{fmt(max(values))}"

    ratio = lambda v: f"{v:.1f}"  # noqa: E731
    pct = lambda v: f"{100 * v:.0f}"  # noqa: E731
    d = [r["repeatability.d_m"] for r in runs]
    xc = [r["goal-babbling.xc_feedback.mean_m"] for r in runs]
    xs = [r["outlier-cut.xs_feedback.mean_m"] for r in runs]
    last = [last_curve(r) for r in runs]
    start = [r["goal-babbling.curve.0.mean_m"] for r in runs]
    xs_open = [r["outlier-cut.xs_open_loop.mean_m"] for r in runs]
    capped = [r["cma-babbling.trials_ended_by_robot_time_cap"] for r in runs]
    return [
        ("verdict.xc_over_d", span([a / b for a, b in zip(xc, d)], ratio), "X_C error with feedback / D, min–max over runs"),
        ("verdict.xs_over_d", span([a / b for a, b in zip(xs, d)], ratio), "X_S error with feedback / D, min–max"),
        ("verdict.learnt_pct", span([a / b for a, b in zip(last, start)], pct),
         "last open-loop X_C error / the error at 0 samples (%), min–max"),
        ("verdict.xc_feedback_pct", span([a / b for a, b in zip(xc, last)], pct),
         "X_C error with feedback / its open-loop error (%), min–max"),
        ("verdict.xs_feedback_pct", span([a / b for a, b in zip(xs, xs_open)], pct),
         "X_S error with feedback / its open-loop error (%), min–max"),
        ("verdict.capped", span(capped, str), "CMA-ES trials ended by the robot-time cap per run, min–max"),
        ("verdict.trials", str(runs[0]["cma-babbling.trials"]), "CMA-ES trials per run"),
    ]


def synergy_consistency(study):
    """§V-D's synergy read on any arm: do the runs agree on which muscles vary most?

    For each run, the nine highest-variance muscles (gmm-evaluate's `synergy`) of the
    draws at its goal nearest home (cma-babbling's smallest `home_distance_m`), for the
    CMA-ES mixture and the baseline's. Their mean overlap over every pair of runs, beside
    chance: two sets of k muscles drawn at random from M share k²/M on average. The
    paper's own test names Table I's muscles; this one needs no muscle names."""
    import itertools
    import pyarrow.parquet as pq
    sets = {"cma": [], "baseline": []}
    labels, muscles = {}, None
    for run in sorted((study / "runs" / "base").glob("*/")):
        try:
            cma = json.loads((run / "cma-babbling" / "stage.json").read_text())["summary"]["per_goal"]
            evaluated = json.loads((run / "gmm-evaluate" / "stage.json").read_text())["summary"]["per_goal"]
        except FileNotFoundError:
            continue
        near = min(cma, key=lambda g: g["home_distance_m"])["goal"]
        goal = next(g for g in evaluated if g["goal"] == near)
        for kind, key in (("cma", "synergy"), ("baseline", "synergy_baseline")):
            sets[kind].append(set(goal[key]["high_variance"]))
            labels.update(zip(goal[key]["high_variance"], goal[key]["high_variance_labels"]))
        if muscles is None:
            covariance = pq.read_table(run / "gmm-evaluate" / "covariances.parquet").column("covariance")[0]
            muscles = math.isqrt(len(covariance.as_py()))
    if len(sets["cma"]) < 2:
        return []
    k, n = len(sets["cma"][0]), len(sets["cma"])
    mean_shared = lambda runs: sum(len(a & b) for a, b in itertools.combinations(runs, 2)) / math.comb(len(runs), 2)  # noqa: E731
    # Where the same mean falls for studies of n runs whose nine are drawn at random
    # (a fixed-seed simulation: the same interval on every machine).
    rng = random.Random(0)
    null = sorted(mean_shared([set(rng.sample(range(muscles), k)) for _ in range(n)]) for _ in range(2000))
    rows = [("synergy.runs", str(n), "runs read (their goal nearest home)"),
            ("synergy.muscles", str(muscles), "muscles of the arm"),
            ("synergy.chance", f"{k * k / muscles:.2f}", f"muscles two random sets of {k} share on average"),
            ("synergy.chance.interval", f"[{null[49]:.2f}, {null[1949]:.2f}]",
             f"95 % of simulated studies of {n} runs with random sets fall in it")]
    for kind, runs in sets.items():
        counts = {m: sum(m in s for s in runs) for m in set().union(*runs)}
        common = sorted((m for m, c in counts.items() if 2 * c >= len(runs)), key=lambda m: (-counts[m], m))
        rows += [(f"synergy.{kind}", f"{mean_shared(runs):.2f}", f"{kind}: muscles two runs' nine share, mean over pairs"),
                 (f"synergy.{kind}.common", ", ".join(f"{labels[m]} ({counts[m]})" for m in common) or "none",
                  f"{kind}: muscles in at least half the runs' nine (in how many)")]
    return rows


def measure_myoarm_study(study):
    """The myoArm study (docs/mujoco.md), finished or with --partial: recorded, not failed on code."""
    measure_study_paper(study, "myoarm-study", "babble study --collect datasets/study-myoarm --partial --keep facts "
                        "(the stored seeds; `babble study pipelines/myoarm.toml --seeds 1..20 --out COPY` on a copy "
                        "of it runs the seeds it lacks)")


def measure_run_paper(run):
    """One run of pipelines/paper.toml at its own seed (2026): what the stage READMEs quote."""
    def summary(stage):
        return json.loads((run / stage / "stage.json").read_text())["summary"]
    rep, space, gb, cut, cma = (summary(s) for s in
                                ("repeatability", "goal-space", "goal-babbling", "outlier-cut", "cma-babbling"))
    cm = lambda m: f"{100 * m:.2f}"  # noqa: E731
    rows = [
        ("d_cm", cm(rep["d_m"]), "repeatability D (cm)"),
        ("repeatability.commands", str(rep["commands"]), "commands of the repeatability protocol"),
        ("repeatability.robot_time_s", f"{rep['robot_time_s']:.0f}", "its robot time (s)"),
        ("goals_xc", str(space["goals_xc"]), "|X_C|"),
        ("goals_xs", str(cut["goals_xs"]), "|X_S|"),
        ("curve_cm", " / ".join(f"{100 * c['mean_m']:.1f}" for c in gb["curve"]),
         "open-loop mean error on X_C at each evaluation (cm)"),
        ("curve_samples", " / ".join(f"{c['samples'] // 1000}k" if c["samples"] else "0" for c in gb["curve"]),
         "the evaluations' sample counts"),
        ("xc_feedback_cm", cm(gb["xc_feedback"]["mean_m"]), "mean error on X_C with feedback (cm)"),
        ("xs_feedback_cm", cm(cut["xs_feedback"]["mean_m"]), "mean error on X_S with feedback (cm)"),
        ("xs_open_loop_cm", cm(cut["xs_open_loop"]["mean_m"]), "mean error on X_S open loop (cm)"),
        ("babbling_robot_h", f"{gb['robot_time_s'] / 3600:.2f}", "goal babbling's robot time, evaluations included (h)"),
        ("cma.trials", str(cma["trials"]), "CMA-ES trials"),
        ("cma.reached", str(cma["trials_reached_f_target"]), "of those, reaching f*"),
        ("cma.wider_goals", str(cma["goals_with_wider_variance"]),
         "goals whose Q_cma's mean per-muscle variance exceeds Q_x̂'s"),
    ]
    ev = summary("gmm-evaluate")
    errors = [g[k]["error_m"] for g in ev["per_goal"] for k in ("baseline", "cma") if g.get(k)]
    big = ev["largest_change"]
    rows += [
        ("fig7_goals", str(ev["goals_with_paper_result"]), "goals with the Fig. 7 result"),
        ("goals_compared", str(ev["goals_compared"]), "goals compared"),
        ("draw_errors_cm", f"{100 * min(errors):.1f}–{100 * max(errors):.1f}",
         "the draws' mean reaching error per goal and mixture, min–max (cm)"),
        ("largest.muscles", " and ".join(str(m) for m in big["muscles"]), "the largest covariance change's muscles"),
        ("largest.labels", ", ".join(big["labels"]), "their names"),
        ("largest.baseline", f"{big['baseline']:.4f}", "its baseline entry (MPa²)"),
        ("largest.cma", f"{big['cma']:.4f}", "its CMA-ES entry (MPa²)"),
    ]
    att, removed = attempt_errors(run)
    rows += [
        ("attempts.xs_p25_cm", f"{100 * quantile(att, 0.25):.1f}", "their final error's lower quartile (cm)"),
        ("attempts.removed_median_cm", f"{100 * quantile(removed, 0.5):.1f}",
         "the final error's median at goals the outlier cut removed (cm)"),
        ("attempts.xs", str(len(att)), "goal attempts at goals of X_S in goal babbling"),
        ("attempts.xs_p75_cm", f"{100 * quantile(att, 0.75):.1f}",
         "their final error's upper quartile (cm): active-goal-babbling's competent_error rule"),
        ("attempts.xs_median_cm", f"{100 * quantile(att, 0.5):.1f}", "their final error's median (cm)"),
        ("attempts.xs_p5_p95_cm", f"{100 * quantile(att, 0.05):.0f}–{100 * quantile(att, 0.95):.0f}",
         "their final error's 5th–95th percentile (cm)"),
    ]
    # One arm continues through the stages: the latest clock any stage left is the run's.
    clock = max(json.loads(f.read_text())["t_ns"] for f in run.glob("*/arm_state.json"))
    rows.append(("robot_h", f"{clock / 3600e9:.1f}", "the arm's clock when the run ends: its robot time (h)"))
    seed = json.loads((run / "manifest.json").read_text())["seed"]
    rows.append(("seed", str(seed), "the run's seed"))
    meta = study_meta_of([run], "babble run pipelines/paper.toml --out runs/paper")
    write_table("run-paper", rows, meta)


def quantile(values, q):
    """numpy's linear quantile, q in [0, 1], as a float."""
    import numpy as np
    return float(np.quantile(values, q))


def attempt_errors(run):
    """The final error of every directed attempt at a goal the outlier cut kept (X_S): an
    attempt is a run of `goal` samples after one goal id, its error the hand's distance to
    the target of its last sample, the goal itself. Also those at the goals it removed."""
    import pyarrow.parquet as pq
    t = pq.read_table(run / "goal-babbling" / "samples.parquet",
                      columns=["phase", "goal", "tx", "ty", "tz", "x", "y", "z"]).to_pydict()
    kept = set(pq.read_table(run / "outlier-cut" / "goals.parquet", columns=["goal"]).column("goal").to_pylist())
    out, removed, n, i = [], [], len(t["phase"]), 0
    while i < n:
        if t["phase"][i] != "goal":
            i += 1
            continue
        j = i
        while j + 1 < n and t["phase"][j + 1] == "goal" and t["goal"][j + 1] == t["goal"][i]:
            j += 1
        error = sum((t[a][j] - t["t" + a][j]) ** 2 for a in "xyz") ** 0.5
        (out if t["goal"][i] in kept else removed).append(error)
        i = j + 1
    return out, removed


def bootstrap_median(values, seed=0, resamples=10000):
    """The median and its 95 % percentile-bootstrap interval (as babble's study::stats)."""
    import numpy as np
    x = np.asarray(values, dtype=float)
    rng = np.random.default_rng(seed)
    meds = np.median(x[rng.integers(0, len(x), size=(resamples, len(x)))], axis=1)
    return float(np.median(x)), float(np.quantile(meds, 0.025)), float(np.quantile(meds, 0.975))


FIDELITY_LABELS = [
    ("base", "base (the defaults)"),
    ("cma-babbling.sigma0_rule=", "σ0 = mean variance, as Algorithm 1 writes it"),
    ("cma-babbling.stopping=", "pycma's stopping criteria and a 100-generation cap"),
    ("cma-babbling.goal_selection=", "farthest-point goal choice"),
    ("arm.fresh_per_stage=", "a fresh arm per stage and per goal (parallel)"),
    ("goal-babbling.feedback_gain=", "the former evaluation feedback (α 0.3, 3 steps, 2 cm bound)"),
    ("all", "all former defaults (V3 + V4 + V5 + V6)"),
    ("arm.preset=", "the defaults on the `stationary` arm (no creep)"),
    ("gmm-fit.method=", "the variational mixture (§V-B's prior and posterior), not EM and BIC"),
]


def measure_fidelity(study):
    import pyarrow.parquet as pq
    report = json.loads((study / "study.json").read_text())
    names = [v["variant"] for v in report["variants"]]
    if len(names) != len(FIDELITY_LABELS):
        sys.exit(f"{study}: {len(names)} variants, the ablation has {len(FIDELITY_LABELS)} (docs/results/update.sh)")
    runs = pq.read_table(study / "study.parquet").to_pylist()
    goals = pq.read_table(study / "study_goals.parquet").to_pylist()
    rows = []
    per_run = {}
    # Each run's directory, as the study's plan names it.
    dirs = {(r["variant"], r["seed"]): study / r["dir"] for r in json.loads((study / "plan.json").read_text())["runs"]}
    for i, (name, (prefix, label)) in enumerate(zip(names, FIDELITY_LABELS), 1):
        if not (name.startswith(prefix) or prefix == "all"):
            sys.exit(f"{study}: variant {i} is `{name}`, the ablation's V{i} starts `{prefix}`")
        v = variant(report, name)
        h = {x["id"]: x for x in v["headlines"]}
        c = {x["id"]: x for x in v["claims"]}
        f7 = h["fig7_goals"]
        rows.append((f"V{i}.label", label, "the variant"))
        rows.append((f"V{i}.variant", name, "its settings (babble study --variant)"))
        rows.append((f"V{i}.fig7_goals", f"{num(f7['median'])} [{num(f7['q1'])}, {num(f7['q3'])}]",
                     "goals with the Fig. 7 result per run, median [IQR]"))
        rows.append((f"V{i}.fig7_most", claim_text(c["fig7_most"]), "claim fig7_most"))
        # Pooled over every goal of the variant's runs where both mixtures were evaluated.
        pairs = {}
        for g in goals:
            if g["variant"] == name and g["evaluate"] == "gmm-evaluate" and g["error_mean"] is not None:
                pairs.setdefault((g["seed"], g["goal"]), {})[g["dataset"]] = g
        both = [p for p in pairs.values() if "baseline" in p and "cma" in p]
        closer = sum(p["cma"]["error_mean"] < p["baseline"]["error_mean"] for p in both)
        wider = sum(p["cma"]["variance_mean"] > p["baseline"]["variance_mean"] for p in both)
        paper = sum(bool(p["cma"]["paper_result"]) for p in both)
        spread = sum(p["cma"]["variance_mean"] > p["baseline"]["variance_mean"]
                     and p["cma"]["variance_std"] > p["baseline"]["variance_std"] for p in both)
        pct = lambda k: f"{100 * k / len(both):.0f} %"  # noqa: E731
        rows += [(f"V{i}.closer", pct(closer), "goals where CMA-ES's draws are closer, pooled"),
                 (f"V{i}.wider", pct(wider), "goals where CMA-ES's draws have the larger mean variance, pooled"),
                 (f"V{i}.both", pct(paper), "goals with the Fig. 7 result, pooled"),
                 (f"V{i}.variances_wider", pct(spread),
                  "goals where the mean and the std of the 24 variances are both larger with CMA-ES, pooled"),
                 (f"V{i}.variances_wider_count", str(spread), "the same, goals"),
                 (f"V{i}.goals_pooled", str(len(both)), "goals pooled")]
        xs = h["xs_feedback"]
        rows.append((f"V{i}.xs_feedback_cm", f"{xs['median']:.2f}", "error on X_S with feedback, median (cm)"))
        rows.append((f"V{i}.xc_feedback_cm", f"{h['xc_feedback']['median']:.2f}",
                     "error on X_C with feedback, median (cm)"))
        fs = h["trials_reached"]
        rows.append((f"V{i}.f_star", f"{100 * fs['median']:.0f} %", "share of CMA-ES trials reaching f*, median"))
        # Per run, for the paired comparison of the mixture's two readings.
        for r in (r for r in runs if r["variant"] == name):
            mine = [p for (seed, _), p in pairs.items() if seed == r["seed"] and "baseline" in p and "cma" in p]
            if not mine:
                continue
            mean = lambda xs: sum(xs) / len(xs)  # noqa: E731
            # gmm-fit's own count: EM's chosen P, the variational fit's unpruned components.
            fit = json.loads((dirs[(name, r["seed"])] / "gmm-fit" / "stage.json").read_text())
            counts = {(f["goal"], f["dataset"]): f["chosen_components"] for f in fit["summary"]["fits"]}
            reported = lambda ds: mean([counts[(g, ds)] for (seed, g), p in pairs.items()  # noqa: E731
                                        if seed == r["seed"] and "baseline" in p and "cma" in p])
            per_run[(i, r["seed"])] = {
                "baseline_error_cm": 100 * mean([p["baseline"]["error_mean"] for p in mine]),
                "cma_error_cm": 100 * mean([p["cma"]["error_mean"] for p in mine]),
                "baseline_variance": 1e3 * mean([p["baseline"]["variance_mean"] for p in mine]),
                "cma_variance": 1e3 * mean([p["cma"]["variance_mean"] for p in mine]),
                "baseline_components": reported("baseline"),
                "cma_components": reported("cma"),
                "fig7_goals": r["gmm-evaluate.goals_with_paper_result"],
            }
    em, vb = 1, len(FIDELITY_LABELS)
    seeds = sorted(s for (i, s) in per_run if i == em and (vb, s) in per_run)
    for key in per_run[(em, seeds[0])]:
        a = [per_run[(em, s)][key] for s in seeds]
        b = [per_run[(vb, s)][key] for s in seeds]
        rows.append((f"mix.em.{key}", num(bootstrap_median(a)[0]), "EM: median over runs"))
        rows.append((f"mix.vb.{key}", num(bootstrap_median(b)[0]), "variational: median over runs"))
        m, lo, hi = bootstrap_median([y - x for x, y in zip(a, b)])
        rows.append((f"mix.diff.{key}", f"{signed(m)} [{signed(lo)}, {signed(hi)}]",
                     "variational − EM, median paired difference [95 % bootstrap interval]"))
        below = sum(y < x for x, y in zip(a, b))
        rows.append((f"mix.below.{key}", f"{below} of {len(seeds)}", "runs where the variational value is lower"))
    rows.append(("mix.seeds", str(len(seeds)), "seeds paired"))
    write_table("fidelity", rows, study_meta(study, "docs/results/update.sh fidelity"))


# ---------------------------------------------------------------- the active comparison --

DIFFERENCE = re.compile(r"([+-][\d.]+) \[([+-][\d.]+), ([+-][\d.]+)\]( \*)? \((\d+) of (\d+) < 0\)")
ACTIVE_METHODS = [("paper", "paper"), ("active", "active"), ("random-goals", "random goals"),
                  ("motor", "motor babbling")]
# Each method's estimate of the task space: the paper's X_S, the goal babblers' goal set.
ACTIVE_TASK_SET = {"paper": ("X_S", "xs_goals", "f1_xs"), "active": ("goals", "goals", "f1_goals"),
                   "random-goals": ("goals", "goals", "f1_goals")}


def minus(text):
    """babble's ASCII signs as the pages print them: −1.06, +0.17."""
    return re.sub(r"-(?=\d)", "−", text)


def md_cells(row):
    """The cells of a markdown table row (`\\|` inside a cell is a pipe, not a border)."""
    return [c.strip() for c in re.split(r"(?<!\\)\|", row.strip()[1:-1])]


def compare_tables(path):
    """`babble compare`'s compare.md as (the paragraph before it, header, rows) per table."""
    tables, paragraph, lines = [], "", path.read_text().splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("|"):
            header = md_cells(line)
            rows = []
            i += 2  # the header's |---| line
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(md_cells(lines[i]))
                i += 1
            tables.append((paragraph, header, rows))
            continue
        if line.strip():
            paragraph = line
        i += 1
    return tables


def measure_compare(path, prefix):
    """Every cell of one compare.md, as `prefix.…` keys."""
    text = path.read_text()
    m = re.search(r"(\d+) grid points .*? (\d+) of\s+them interior", text, re.S)
    if m is None:
        sys.exit(f"{path}: no ground-truth paragraph (is it babble compare's compare.md?)")
    rows = [(f"{prefix}.truth.points", m.group(1), "truth points"),
            (f"{prefix}.truth.interior", m.group(2), "of them interior")]
    first = lambda cell: cell.split(" ")[0]  # noqa: E731
    for paragraph, header, body in compare_tables(path):
        if header[:2] == ["method", "runs"]:
            cols = ["runs", "samples", "commands", "final", "interior", "f1_goals", "f1_xs", "goals", "xs_goals", "fig7"]
            for r in body:
                for col, cell in zip(cols, r[1:]):
                    rows.append((f"{prefix}.{r[0]}.{col}", minus(cell), f"{r[0]}: {col}, median [IQR] over runs"))
                    rows.append((f"{prefix}.{r[0]}.{col}.median", minus(first(cell)), f"{r[0]}: {col}, median"))
        elif header[:2] == ["method", "set"]:
            for r in body:
                for col, cell in (("precision", r[2]), ("recall", r[3])):
                    rows.append((f"{prefix}.{r[0]}.set.{r[1]}.{col}", first(cell), f"{r[0]}: {r[1]}'s {col}, median"))
        elif header[:2] == ["method", "runs reaching it"]:
            part = "interior" if "interior" in paragraph else "all"
            t = re.search(r"error, ([\d.]+) cm, after a median (\d+) commands; its runs get there after a median "
                          r"(\S+) commands", paragraph)
            rows += [(f"{prefix}.target.{part}", t.group(1), "the reference's median final error (cm)"),
                     (f"{prefix}.target.{part}.budget", t.group(2), "its median commands"),
                     (f"{prefix}.target.{part}.own", t.group(3), "its runs' median commands to that error")]
            for r in body:
                for col, cell in zip(["runs", "commands", "budget", "own"], r[1:]):
                    rows.append((f"{prefix}.reach.{part}.{r[0]}.{col}", cell, f"{r[0]} to the target: {col}"))
        elif header[:1] == ["B − A"]:
            for r in body:
                pair = r[0].replace(" − ", "-")
                for col, cell in zip(["final", "interior", "equal", "f1"], r[2:6]):
                    d = DIFFERENCE.fullmatch(cell)
                    key = f"{prefix}.pair.{pair}.{col}"
                    if d is None:
                        rows.append((key, cell, f"{r[0]}: {col}"))
                        continue
                    med, lo, hi, star, below, n = d.groups()
                    rows += [(key, minus(f"{med} [{lo}, {hi}]"), f"{r[0]}: {col}, median [95 % bootstrap interval]"),
                             (f"{key}.median", minus(med), "its median"),
                             (f"{key}.star", " *" if star else "", "` *` when the interval excludes zero"),
                             (f"{key}.below", below, "seeds on which B − A < 0"),
                             (f"{key}.n", n, "seeds paired")]
                rows += [(f"{prefix}.pair.{pair}.reaches", r[6], f"{r[0]}: runs of B reaching A's final error"),
                         (f"{prefix}.pair.{pair}.share", r[7], "median share of A's commands"),
                         (f"{prefix}.pair.{pair}.fig7", r[8], "seeds with B's Fig. 7 goals ≥ A's")]
    # Runs whose goal space (the active learner's task space) holds no goal.
    runs = json.loads((path.parent / "compare.json").read_text())["runs"]
    for method in sorted({r["method"] for r in runs}):
        mine = [r for r in runs if r["method"] == method]
        empty = sum(not any(s["set"] == "goals" and s["goals"] > 0 for s in r["sets"]) for r in mine)
        rows.append((f"{prefix}.{method}.no_task_space", f"{empty} of {len(mine)}", "runs whose goal set is empty"))
    return rows


def measure_active(out):
    """docs/active.md: compare/ (4 methods) and compare-competence/ under `out` (update.sh active)."""
    import pyarrow.parquet as pq
    rows = measure_compare(out / "compare" / "compare.md", "main")
    rows += measure_compare(out / "compare-competence" / "compare.md", "competence")
    grow = pq.read_table(ROOT / "datasets" / "truth-sim-paper" / "convergence.parquet").to_pylist()
    last = [b for a, b in zip(grow, grow[1:]) if b["reaches"] == 2 * a["reaches"]][-1]
    rows += [("truth.reaches", f"{grow[-1]['reaches'] / 1e6:.0f} million", "the shipped truth's reaches"),
             ("truth.last_doubling", str(last["added"]), "points added in its last doubling of reaches"),
             ("truth.last_doubling_share", f"{100 * last['added'] / last['points']:.0f} %", "the same, share"),
             ("truth.last_doubling_from", f"{last['points'] - last['added']} → {last['points']}",
              "points before and after that doubling"),
             ("truth.last_doubling_reaches", f"{last['reaches'] // 2 / 1e6:.0f} to {last['reaches'] / 1e6:.0f} million",
              "its reaches")]
    rows += measure_near_home(out / "paper")
    runs = [r for r in pq.read_table(out / "active" / "study.parquet").to_pylist() if r["variant"] == "base"]
    competent = [r["active-goal-babbling.competent_leaves"] for r in runs]
    leaves = {r["active-goal-babbling.leaves"] for r in runs}
    rows += [("active.competent_leaves", f"{num(quantile(competent, 0.5))} [{num(quantile(competent, 0.25))}, "
              f"{num(quantile(competent, 0.75))}]", "competent leaves per run, median [IQR]"),
             ("active.leaves", "–".join(str(v) for v in sorted({min(leaves), max(leaves)})),
              "leaves per run (min–max)")]
    meta = study_meta(out / "active", "docs/results/update.sh active")
    write_table("active", rows, meta)


def measure_near_home(study):
    """docs/fidelity.md's goals near home against the others, over the paper study's goals."""
    import numpy as np
    import pyarrow.parquet as pq
    pairs = {}
    for g in pq.read_table(study / "study_goals.parquet").to_pylist():
        if g["evaluate"] == "gmm-evaluate" and g["error_mean"] is not None:
            pairs.setdefault((g["seed"], g["goal"]), {})[g["dataset"]] = g
    per_seed = {}
    for p in (p for p in pairs.values() if "baseline" in p and "cma" in p):
        per_seed.setdefault(p["cma"]["seed"], []).append(p)
    near, other = [], []
    for goals in per_seed.values():
        goals.sort(key=lambda p: p["cma"]["home_distance"])
        near += goals[:2]
        other += goals[2:]
    cut = float(np.quantile([p["cma"]["local_samples"] for p in other], 2 / 3))
    groups = {"near": near, "other": other, "many": [p for p in other if p["cma"]["local_samples"] > cut],
              "few": [p for p in other if p["cma"]["local_samples"] <= cut]}
    rows, means = [("near.cut", f"{cut:.0f}", "the local-sample count above which a goal is in the top third")], {}
    for name, goals in groups.items():
        cma = float(np.mean([100 * p["cma"]["error_mean"] for p in goals]))
        base = float(np.mean([100 * p["baseline"]["error_mean"] for p in goals]))
        # The differences below are of the values shown, so a reader can check them.
        means[name] = (round(cma, 2), round(base, 2))
        share = lambda f: f"{100 * np.mean([f(p) for p in goals]):.0f} %"  # noqa: E731
        ratio = np.median([p["cma"]["variance_mean"] / p["baseline"]["variance_mean"] for p in goals])
        rows += [(f"near.{name}.goals", str(len(goals)), "goals"),
                 (f"near.{name}.local", f"{np.median([p['cma']['local_samples'] for p in goals]):.0f}",
                  "local samples |Q_x̂|, median"),
                 (f"near.{name}.closer", share(lambda p: p["cma"]["error_mean"] < p["baseline"]["error_mean"]),
                  "goals where CMA-ES's draws are closer"),
                 (f"near.{name}.cma", f"{cma:.2f}", "CMA-ES draws' error, mean over goals (cm)"),
                 (f"near.{name}.baseline", f"{base:.2f}", "baseline draws' error, mean over goals (cm)"),
                 (f"near.{name}.ratio", f"{ratio:.2f}", "variance ratio CMA-ES / baseline, median"),
                 (f"near.{name}.fig7", share(lambda p: p["cma"]["paper_result"]), "goals with the Fig. 7 result")]
    rows += [("near.baseline_gain", f"{means['other'][1] - means['near'][1]:.2f}",
              "how much better the baseline is near home than away (cm)"),
             ("near.cma_loss", f"{means['near'][0] - means['other'][0]:.2f}",
              "how much worse CMA-ES is near home than away (cm)"),
             ("near.runs", str(len(per_seed)), "runs")]
    return rows


def block_active_near_home(t, _table):
    v = lambda g, k: t[f"near.{g}.{k}"]  # noqa: E731
    rows = ["| goals | local samples (median) | CMA-ES closer | CMA-ES error | baseline error | variance ratio CMA-ES / "
            "baseline (median) | Fig. 7 result |", "|---|---|---|---|---|---|---|"]
    for g, what, full in (("near", "the 2 nearest home", True), ("other", "the other 8", True),
                          ("many", f"… of those, the third with most local samples (> {t['near.cut']}", False),
                          ("few", "… the other two thirds", False)):
        label = f"{what} ({v(g, 'goals')})" if g != "many" else f"{what}; {v(g, 'goals')})"
        local, fig7 = (v(g, "local"), v(g, "fig7")) if full else ("", "")
        rows.append(f"| {label} | {local} | {v(g, 'closer')} | {v(g, 'cma')} cm | {v(g, 'baseline')} cm | "
                    f"{v(g, 'ratio')} | {fig7} |")
    return "\n".join(rows) + "\n"


def block_active_results(t, _table):
    m = lambda k: [t[f"main.{key}.{k}"] for key, _ in ACTIVE_METHODS]  # noqa: E731
    rows = ["| | " + " | ".join(label for _, label in ACTIVE_METHODS) + " |", "|---|---|---|---|---|"]
    add = lambda what, cells: rows.append(f"| {what} | " + " | ".join(cells) + " |")  # noqa: E731
    add("learning samples", m("samples.median"))
    add("robot commands (postures + samples)", m("commands.median"))
    add(f"final mean error, whole truth ({t['main.truth.points']} points)", [c + " cm" for c in m("final")])
    add(f"the same on the interior ({t['main.truth.interior']} points)", [c + " cm" for c in m("interior")])
    add("S recall (what the model reaches at all)", [t.get(f"main.{k}.set.S.recall", "—") for k, _ in ACTIVE_METHODS])

    def task(k, score=False):
        """The method's task-space estimate: its size, precision and recall, or its F1."""
        if k not in ACTIVE_TASK_SET:
            return "—"
        name, count, f1 = ACTIVE_TASK_SET[k]
        if t[f"main.{k}.{count}.median"] in ("0", "–"):
            return "0" if score else "none"
        shown = "X_S " if name == "X_S" else ""
        if score:
            return shown + t[f"main.{k}.{f1}"]
        return (f"{shown}{t[f'main.{k}.{count}.median']}, {t[f'main.{k}.set.{name}.precision']}, "
                f"{t[f'main.{k}.set.{name}.recall']}")

    add("task space: points, precision, recall", [task(k) for k, _ in ACTIVE_METHODS])
    add("task-space F1", [task(k, score=True) for k, _ in ACTIVE_METHODS])
    add("Fig. 7 goals (of 10)", ["—" if t[f"main.{k}.fig7"].startswith("–") else t[f"main.{k}.fig7"]
                                 for k, _ in ACTIVE_METHODS])
    return "\n".join(rows) + "\n"


def block_active_reach(t, _table):
    rows = ["| | runs reaching it | commands | of the budget | of the paper's time to it |", "|---|---|---|---|---|"]
    for part, lead in (("all", ""), ("interior", "*interior:* ")):
        for i, (k, label) in enumerate(ACTIVE_METHODS):
            r = lambda c: t[f"main.reach.{part}.{k}.{c}"]  # noqa: E731
            name = f"{lead}{label}" if i == 0 else label
            rows.append(f"| {name} | {r('runs')} | {r('commands')} | {r('budget')} | {r('own')} |")
    return "\n".join(rows) + "\n"


def block_active_paired(t, _table):
    rows = ["| B − A | final error (cm) | interior (cm) | at equal commands (cm) | task-space F1 |", "|---|---|---|---|---|"]
    labels = dict(ACTIVE_METHODS)
    labels["motor"] = "motor"
    for ai, (a, _) in enumerate(ACTIVE_METHODS):
        for b, _ in ACTIVE_METHODS[ai + 1:]:
            key = f"main.pair.{b}-{a}"
            cell = lambda c: t[f"{key}.{c}"] + t.get(f"{key}.{c}.star", "")  # noqa: E731
            rows.append(f"| {labels[b]} − {labels[a]} | {cell('final')} | {cell('interior')} | {cell('equal')} | "
                        f"{cell('f1')} |")
    return "\n".join(rows) + "\n"


def block_active_competence(t, _table):
    cols = [("active", "exponential (default)"), ("active-normalised", "normalised (SAGG-RIAC)"),
            ("random-goals", "random goals")]
    c = lambda k, f: [t[f"competence.{m}.{k}"] if f is None else f(m) for m, _ in cols]  # noqa: E731
    rows = ["| | " + " | ".join(label for _, label in cols) + " |", "|---|---|---|---|"]
    add = lambda what, cells: rows.append(f"| {what} | " + " | ".join(cells) + " |")  # noqa: E731
    add("final mean error, whole truth", [v + " cm" for v in c("final", None)])
    add("the same on the interior", [v + " cm" for v in c("interior", None)])
    add("task-space points, F1", c(None, lambda m: "none" if t[f"competence.{m}.goals.median"] in ("0", "–") else
                                   f"{t[f'competence.{m}.goals.median']}, {t[f'competence.{m}.f1_goals']}"))
    add("runs that found no task space", c("no_task_space", None))
    return "\n".join(rows) + "\n"


def measure_myoarm_truth(compare):
    """docs/mujoco.md: the shipped myoArm truth, and one run judged on it (update.sh myoarm-truth)."""
    import pyarrow.parquet as pq
    truth = ROOT / "datasets" / "truth-myoarm"
    grow = pq.read_table(truth / "convergence.parquet").to_pylist()
    request = json.loads(pq.read_schema(truth / "points.parquet").metadata[b"babble.config"])
    rows = [("reaches", str(grow[-1]["reaches"]), "reaches of the exploration"),
            ("points", str(grow[-1]["points"]), "grid points in the truth"),
            ("interior", str(grow[-1]["interior"]), "of them interior"),
            ("spacing_cm", f"{100 * request['spacing']:.1f}", "grid spacing (cm)"),
            ("tolerance_cm", f"{100 * request['tolerance']:.1f}", "reach tolerance (cm)"),
            ("walk_step", f"{request['walk_step']:.3f}", "the walk's step (activation)")]
    for i, g in enumerate(grow):
        rows.append((f"conv.{i}", f"{g['reaches']} {g['points']} {g['added']} {g['interior']}",
                     "convergence: reaches, points, added, interior"))
    last = [b for a, b in zip(grow, grow[1:]) if b["reaches"] == 2 * a["reaches"]][-1]
    rows += [("last_doubling", str(last["added"]), "points its last doubling of reaches added"),
             ("last_doubling_share", f"{100 * last['added'] / last['points']:.0f} %", "the same, share"),
             ("last_doubling_reaches", f"{last['reaches'] // 2}–{last['reaches']}", "that doubling's reaches")]
    rows += measure_compare(compare / "compare.md", "one")
    curve = json.loads((compare / "compare.json").read_text())["runs"][0]["curve"]
    rows += [("one.start", f"{100 * curve[0]['mean_m']:.1f}", "mean error on the truth before learning (cm)"),
             ("one.start_interior", f"{100 * curve[0]['interior_mean_m']:.1f}", "the same on its interior (cm)")]
    # The code that made the judged run; the truth's own version is in its provenance.
    run = pathlib.Path(json.loads((compare / "compare.json").read_text())["request"]["methods"][0][1])
    meta = study_meta_of([run], "docs/results/update.sh myoarm-truth")
    meta["truth_babble"] = pq.read_schema(truth / "points.parquet").metadata[b"babble.version"].decode()
    write_table("myoarm-truth", rows, meta)


def measure_myoarm_compare(compare):
    """docs/mujoco.md: docs/active.md's four methods on datasets/truth-myoarm (update.sh myoarm-compare).
    The keys are active.tsv's (`main.…`), so docs/active.md's blocks render it."""
    rows = measure_compare(compare / "compare.md", "main")
    judged = json.loads((compare / "compare.json").read_text())
    request, runs = judged["request"], judged["runs"]
    command = "docs/results/update.sh myoarm-compare"
    if request.get("merged"):
        # Merged from parts (datasets/compare-myoarm): the runs themselves are not here.
        meta = {"command": command, "parts": [pathlib.Path(p).name for p in request["merged"]]}
        seeds = sorted({r["seed"] for r in runs})
        rows += [("parts", ", ".join(map(str, seeds)), "seeds of the parts merged"),
                 ("parts.rest", str(20 - len(seeds)), "seeds of the planned 20 not compared yet"),
                 # about 45 min of a core a seed, and 20 more to remake its paper run
                 ("parts.rest_hours", f"{(20 - len(seeds)) * 65 / 60:.0f}", "their estimated cost (h of a core)")]
    else:
        first = pathlib.Path(request["methods"][0][1])
        run = first if (first / "manifest.json").exists() else next(p for p in sorted(first.glob("*")) if p.is_dir())
        meta = study_meta_of([run], command)
    # The seed on which motor babbling does worst against the paper pipeline: what a median
    # and a count of seeds below zero do not show.
    final = {(r["method"], r["seed"]): 100 * r["curve"][-1]["mean_m"] for r in runs}
    worst = max(final[("motor", s)] - final[("paper", s)] for m, s in final if m == "motor" and ("paper", s) in final)
    rows.append(("motor_worst", minus(f"{worst:+.2f}"), "the largest motor − paper final error over seeds (cm)"))
    # How many of the paired final-error differences the seeds separate from zero.
    stars = [v for k, v, _ in rows if k.startswith("main.pair.") and k.endswith(".final.star")]
    rows.append(("final_separated", f"{sum(s == ' *' for s in stars)} of {len(stars)}",
                 "paired final-error differences whose interval excludes zero"))
    write_table("myoarm-compare", rows, meta)


def block_myoarm_truth(t, _table):
    rows = ["| reaches | points | added | interior |", "|---:|---:|---:|---:|"]
    i = 0
    while f"conv.{i}" in t:
        rows.append("| " + " | ".join(t[f"conv.{i}"].split(" ")) + " |")
        i += 1
    return "\n".join(rows) + "\n"


def why_module():
    """docs/mujoco/why.py, the measurements of why goal babbling learns one arm and not another."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("why", ROOT / "docs" / "mujoco" / "why.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


MYOARM_STAGES = ("repeatability", "goal-space", "goal-babbling", "outlier-cut", "cma-babbling", "gmm-fit",
                 "gmm-evaluate")


def measure_myoarm_why(run, paper_run, variants):
    """docs/mujoco.md: one myoArm run (its numbers, its stages' cost), why.py on it beside
    the built-in arm's run of the same seed, and its goal babbling's variants (update.sh myoarm-why)."""
    import pyarrow.parquet as pq
    why = why_module()

    def record(r, stage):
        return json.loads((r / stage / "stage.json").read_text())

    summary = {s: record(run, s)["summary"] for s in MYOARM_STAGES}
    rep, space, gb, cut, cma, ev = (summary[s] for s in ("repeatability", "goal-space", "goal-babbling",
                                                          "outlier-cut", "cma-babbling", "gmm-evaluate"))
    d = rep["d_m"]
    cm = lambda m: f"{100 * m:.1f}"  # noqa: E731
    rows = [
        ("seed", str(json.loads((run / "manifest.json").read_text())["seed"]), "the run's seed"),
        ("d_cm", f"{100 * d:.2f}", "repeatability D (cm)"),
        ("worst_cm", f"{100 * rep['worst_posture_m']:.1f}", "the repeatability protocol's worst posture (cm)"),
        ("rep_protocol", f"{rep['postures']} postures × {rep['repeats']} repeats", "the protocol"),
        ("grid_cm", cm(record(run, "goal-space")["config"]["grid_spacing"]), "the goal grid's spacing (cm)"),
        ("goals_xc", str(space["goals_xc"]), "|X_C|"),
        ("goals_xs", str(cut["goals_xs"]), "|X_S|"),
        ("xs_share", f"{cut['goals_xs'] / cut['goals_xc']:.2f}", "|X_S| / |X_C|"),
        ("open_loop", f"{cm(gb['curve'][0]['mean_m'])} → {cm(gb['curve'][-1]['mean_m'])}",
         "open-loop mean error on X_C, before → after learning (cm)"),
        ("open_loop_share", f"{100 * gb['curve'][-1]['mean_m'] / gb['curve'][0]['mean_m']:.0f}",
         "the open-loop error after learning, as a share of its start (%)"),
        ("curve", ", ".join(cm(c["mean_m"]) for c in gb["curve"][1:]),
         "open-loop mean error on X_C at each evaluation after the start (cm)"),
        ("xc_feedback", cm(gb["xc_feedback"]["mean_m"]), "mean error on X_C with feedback (cm)"),
        ("xc_feedback_d", f"{gb['xc_feedback']['mean_m'] / d:.0f}", "the same, in D"),
        ("xs_feedback", cm(cut["xs_feedback"]["mean_m"]), "mean error on X_S with feedback (cm)"),
        ("xs_feedback_median", cm(cut["xs_feedback"]["median_m"]), "median error on X_S with feedback (cm)"),
        ("xs_feedback_d", f"{cut['xs_feedback']['mean_m'] / d:.0f}", "the mean, in D"),
        ("cma_trials", str(cma["trials"]), "CMA-ES trials"),
        ("cma_reached", str(cma["trials_reached_f_target"]), "of them reaching f*"),
        ("cma_missed", str(cma["trials"] - cma["trials_reached_f_target"]), "of them not reaching f*"),
        ("fig7_goals", str(ev["goals_with_paper_result"]), "goals with the Fig. 7 result"),
        ("goals_compared", str(ev["goals_compared"]), "goals compared"),
        ("commands", bench.grouped(sum(summary[s].get('commands', 0) for s in MYOARM_STAGES)),
         "commands of the run's live stages"),
        ("babbling_commands", bench.grouped(gb['commands']), "goal babbling's commands"),
    ]
    walls = {s: record(run, s)["wall_seconds"] for s in MYOARM_STAGES}
    rows += [(f"wall.{s}", f"{w:.0f}" if w >= 1 else f"{w:.1f}", f"{s}'s wall time (s)") for s, w in walls.items()]
    rows += [("wall.total", f"{sum(walls.values()):.0f}", "the stages' wall time (s)"),
             ("wall.total_min", f"{sum(walls.values()) / 60:.1f}", "the same (min)")]
    mine, paper = why.measure(str(run)), why.measure(str(paper_run))
    # Keyed by the row's name, so a page's quote cannot move to another row.
    for i, (what, value) in enumerate(mine.items()):
        key = re.sub(r"[^a-z0-9]+", "_", what.lower()).strip("_")
        rows += [(f"why.{key}.what", what, f"row {i} of docs/mujoco/why.py"),
                 (f"why.{key}.myoarm", value, "its value on this run"),
                 (f"why.{key}.paper", paper.get(what, "—"), "its value on pipelines/paper.toml's run of the seed")]
    # The variants: goal babbling alone, 8000 samples from this run's goal space.
    base = None
    for name, sets in why_variants(run, ROOT / "pipelines" / "myoarm.toml"):
        r = record(variants / name, "goal-babbling")
        curve = {c["samples"]: c["mean_m"] for c in r["summary"]["curve"]}
        samples = pq.read_table(variants / name / "goal-babbling" / "samples.parquet")
        _, at_cap, _ = why.hold(samples, r["config"])
        rows += [(f"variant.{name}.sets", " ".join(f"`--set {s}`" for s in sets[1:]), "its changes"),
                 (f"variant.{name}.4000", cm(curve[4000]), "open-loop X_C error at 4000 samples (cm)"),
                 (f"variant.{name}.8000", cm(curve[8000]), "at 8000 (cm)"),
                 (f"variant.{name}.feedback", cm(r["summary"]["xc_feedback"]["mean_m"]), "with feedback (cm)"),
                 (f"variant.{name}.at_cap", f"{100 * at_cap:.1f}", "commands held to the settle cap (%)"),
                 (f"variant.{name}.at_bound", f"{100 * why.at_bound(samples):.1f}",
                  "commanded activations at a bound of the range (%)"),
                 (f"variant.{name}.prototypes", str(r["summary"]["prototypes"]), "prototypes grown"),
                 (f"variant.{name}.wall_min", f"{r['wall_seconds'] / 60:.0f}", "wall time (min)")]
        if name == "base":
            base = curve
    full = {c["samples"]: c["mean_m"] for c in gb["curve"]}
    rows.append(("variant.base.same", "yes" if all(base[k] == full[k] for k in (4000, 8000)) else "no",
                 "the base variant's 4000 and 8000 are the full run's to the bit"))
    settle = why_settle(ROOT / "pipelines" / "myoarm.toml")
    rows.append(("variant.settle.cap_s", f"{WHY_SETTLE_FACTOR * settle:.0f}", "the settle variant's cap (s)"))
    rows.append(("settle_cap_s", f"{settle:.0f}", "the pipeline's cap (s)"))
    meta = study_meta_of([run], "docs/results/update.sh myoarm-why")
    meta["paper_run"] = study_meta_of([paper_run], "")["stage_code"]
    write_table("myoarm-why", rows, meta)


def cell(text):
    """A markdown table cell: a pipe inside it is not a border."""
    return text.replace("|", "\\|")


def block_myoarm_why(t, _table):
    rows = ["| measured | myoArm | built-in `paper` |", "|---|---|---|"]
    # The table's rows in why.py's order (a table keeps its rows' order).
    for key in [k[len("why."):-len(".what")] for k in t if k.startswith("why.") and k.endswith(".what")]:
        if key != "arm":
            w = lambda c: cell(t[f"why.{key}.{c}"])  # noqa: E731
            rows.append(f"| {w('what')} | {w('myoarm')} | {w('paper')} |")
    return "\n".join(rows) + "\n"


WHY_VARIANTS = {"base": "the pipeline as it is", "settle": "the settle cap × 4",
                "sigma": "exploration noise σ halved", "radius": "prototype radius r and width halved",
                "home": "home at half the activation (goal space re-estimated)"}


def block_myoarm_why_variants(t, _table):
    rows = ["| variant | 4000 | 8000 | with feedback | held to the cap | at a bound | prototypes |",
            "|---|---:|---:|---:|---:|---:|---:|"]
    for name, what in WHY_VARIANTS.items():
        v = lambda k: t[f"variant.{name}.{k}"]  # noqa: E731
        rows.append(f"| {what} | {v('4000')} | {v('8000')} | {v('feedback')} cm | {v('at_cap')} % | {v('at_bound')} % "
                    f"| {v('prototypes')} |")
    return "\n".join(rows) + "\n"


def block_myoarm_walls(t, _table):
    rows = ["| stage | wall (s) |", "|---|---:|"]
    rows += [f"| {s} | {t[f'wall.{s}']} |" for s in MYOARM_STAGES]
    return "\n".join(rows) + "\n"


# ---------------------------------------------------------------- paper-robot's match ----

# (key, what, the published value, its value in a run's study.parquet row, digits, unit)
PAPER_ROBOT_ROWS = [
    ("d", "D", 1.2, lambda r: 100 * r["repeatability.d_m"], 2, " cm"),
    ("goals_xc", "\\|X_C\\|", 179, lambda r: r["goal-space.goals_xc"], 0, ""),
    ("xs_share", "\\|X_S\\| / \\|X_C\\|", 0.525, lambda r: r["outlier-cut.goals_xs"] / r["outlier-cut.goals_xc"], 3, ""),
    ("xc_feedback", "X_C error with feedback", 3.4, lambda r: 100 * r["goal-babbling.xc_feedback.mean_m"], 2, " cm"),
    ("xs_feedback", "X_S error with feedback", 1.8, lambda r: 100 * r["outlier-cut.xs_feedback.mean_m"], 2, " cm"),
]


def measure_paper_robot(out):
    """docs/fidelity.md's match of `paper-robot` to the published statistics (update.sh paper-robot)."""
    import numpy as np
    import pyarrow.parquet as pq
    runs = {}
    for name in ("paper", "paper-robot"):
        rows = [r for r in pq.read_table(out / name / "study.parquet").to_pylist() if r["variant"] == "base"]
        runs[name] = {r["seed"]: r for r in rows}
    groups = [("paper", "paper", range(1, 11)), ("fitted", "paper-robot", range(1, 11)),
              ("held_out", "paper-robot", range(11, 21)), ("all", "paper-robot", range(1, 21))]
    rows = []
    for key, what, published, value, digits, _unit in PAPER_ROBOT_ROWS:
        for group, study, seeds in groups:
            missing = [s for s in seeds if s not in runs[study]]
            if missing:
                sys.exit(f"{out / study}: no run of seeds {missing}")
            m = float(np.median([value(runs[study][s]) for s in seeds]))
            shown = f"{m:.{digits}f}"
            rows.append((f"{group}.{key}", shown, f"{what}: median over the group's seeds"))
            dev = 100 * (m / published - 1)
            rows.append((f"{group}.{key}.dev", minus(f"{dev:+.0f} %").replace("+0 %", "0 %").replace("−0 %", "0 %"),
                         "its deviation from the published value"))
            rows.append((f"{group}.{key}.dev1", minus(f"{dev:+.1f} %"), "the same, to a tenth"))
    report = json.loads((out / "paper-robot" / "study.json").read_text())
    falls = next(c for c in variant(report, "base")["claims"] if c["id"] == "error_falls")
    rows.append(("error_falls", f"{falls['holds']} of {falls['of']}", "runs in which claim error_falls holds"))
    write_table("paper-robot", rows, study_meta(out / "paper-robot", "docs/results/update.sh paper-robot"))


def block_paper_robot(t, _table):
    rows = ["| | published | `paper` (seeds 1–10) | `paper-robot`, seeds 1–10 (fitted on) | seeds 11–20 (held out) | "
            "seeds 1–20 |", "|---|---|---|---|---|---|"]
    for key, what, published, _value, _digits, unit in PAPER_ROBOT_ROWS:
        cells = [t[f"paper.{key}"]] + [f"{t[f'{g}.{key}']} ({t[f'{g}.{key}.dev']})" for g in ("fitted", "held_out", "all")]
        rows.append(f"| {what} | {published}{unit} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


FIDELITY_ROBOT_LABELS = ["base", "σ0 = mean variance", "pycma stopping, 100 generations", "farthest-point goals",
                         "a fresh arm per stage and goal", "the former evaluation feedback", "all former defaults",
                         "no creep"]


def measure_fidelity_paper_robot(study):
    """docs/fidelity.md's §V on `paper-robot`: per variant the Fig. 7 count, claims and errors."""
    report = json.loads((study / "study.json").read_text())
    names = [v["variant"] for v in report["variants"]]
    if len(names) != len(FIDELITY_ROBOT_LABELS):
        sys.exit(f"{study}: {len(names)} variants, the ablation on paper-robot has {len(FIDELITY_ROBOT_LABELS)}")
    rows = []
    for i, name in enumerate(names, 1):
        v = variant(report, name)
        h = {x["id"]: x for x in v["headlines"]}
        c = {x["id"]: x for x in v["claims"]}
        iqr = lambda x: f"{num(x['median'])} [{num(x['q1'])}, {num(x['q3'])}]"  # noqa: E731
        rows += [(f"V{i}.variant", name, "its settings (babble study --variant)"),
                 (f"V{i}.fig7_goals", iqr(h["fig7_goals"]), "goals with the Fig. 7 result per run, median [IQR]"),
                 (f"V{i}.fig7_goals.median", num(h["fig7_goals"]["median"]), "the same, median"),
                 (f"V{i}.fig7_most", f"{c['fig7_most']['holds']}/{c['fig7_most']['of']}", "claim fig7_most: runs"),
                 (f"V{i}.variances_wider", f"{c['variances_wider']['holds']}/{c['variances_wider']['of']}",
                  "claim variances_wider: runs"),
                 (f"V{i}.wider_goals", iqr(h["variances_wider_goals"]), "goals with mean and std wider, median [IQR]"),
                 (f"V{i}.errors", f"{h['cma_error']['median']:.2f} / {h['baseline_error']['median']:.2f}",
                  "CMA-ES / baseline draws' mean error, medians (cm)"),
                 (f"V{i}.f_star", f"{100 * h['trials_reached']['median']:.0f} %", "trials reaching f*, median")]
    write_table("fidelity-paper-robot", rows, study_meta(study, "docs/results/update.sh fidelity-paper-robot"))


def block_fidelity_paper_robot(t, table):
    paper = table("fidelity")
    if paper is None:
        raise KeyError("fidelity")
    rows = ["| | variant | `paper`: Fig. 7 goals | `paper-robot`: Fig. 7 goals | `fig7_most` | `variances_wider` (all 10 "
            "goals) | goals with mean and std wider | CMA-ES / baseline error | trials reaching f* |",
            "|---|---|---|---|---|---|---|---|---|"]
    for i, label in enumerate(FIDELITY_ROBOT_LABELS, 1):
        v = lambda k: t[f"V{i}.{k}"]  # noqa: E731
        rows.append(f"| V{i} | {label} | {paper[f'V{i}.fig7_goals']} | {v('fig7_goals')} | {v('fig7_most')} | "
                    f"{v('variances_wider')} | {v('wider_goals')} | {v('errors')} cm | {v('f_star')} |")
    return "\n".join(rows) + "\n"


# ---------------------------------------------------------------- calibration ------------

CAL_NUMBERS = [("D (cm)", "d", "D (cm)"), ("\\|X_C\\|", "goals_xc", "\\|X_C\\|"),
               ("\\|X_S\\|/\\|X_C\\|", "xs_share", "\\|X_S\\| / \\|X_C\\|"),
               ("X_C error, feedback (cm)", "xc_feedback", "X_C error with feedback (cm)"),
               ("X_S error, feedback (cm)", "xs_feedback", "X_S error with feedback (cm)"),
               ("Fig. 7 goals", "fig7", "Fig. 7 goals")]


def markdown_sections(path):
    """A markdown file's tables by the `## ` heading above them: {heading: (header, rows)}."""
    sections, heading, lines = {}, "", path.read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("## "):
            heading = line[3:]
        elif line.startswith("|") and (i == 0 or not lines[i - 1].startswith("|")):
            rows = []
            for row in lines[i + 2:]:
                if not row.startswith("|"):
                    break
                rows.append(md_cells(row))
            sections[heading] = (md_cells(line), rows)
    return sections


def measure_calibration(out):
    """docs/calibration.md: tests/calibration/validate.sh's tables.md and its twins' fits."""
    tables = markdown_sections(out / "tables.md")
    section = lambda start: next(v for k, v in tables.items() if k.startswith(start))  # noqa: E731
    rows, robots = [], []
    header, body = section("Held-out prediction error")
    for r in body:
        robots.append(r[0])
        for key, cell in zip(["twin", "floor", "ratio", "paper", "evaluations", "verdict"], r[1:]):
            rows.append((f"heldout.{r[0]}.{key}", cell, f"held-out RMS error (mm): {key}"))
        rows.append((f"heldout.{r[0]}.ratio2", f"{float(r[3]):.2f}", "twin / floor, to two decimals"))
    evaluations = [int(r[5]) for r in body]
    rows.append(("evaluations", f"{min(evaluations)}–{max(evaluations)}", "CMA-ES evaluations of the fits"))
    header, body = section("Recovered parameters")
    for r in body:
        for name, cell in zip(header[1:], r[1:]):
            rows.append((f"params.{r[0]}.{name.strip('`')}", cell, "fitted ± standard error; hidden value"))
    header, body = section("Held-out error against recording length")
    lengths = [h.split(" ")[0] for h in header[1:-1]]
    rows.append(("length.commands", " ".join(lengths), "recording lengths refitted on"))
    for r in body:
        for n, cell in zip(lengths + ["full"], r[1:]):
            rows.append((f"length.{r[0]}.{n}", cell, "held-out RMS error (mm) of a twin fitted on the first N commands"))
    header, body = section("Downstream")
    labels = {label: key for label, key, _ in CAL_NUMBERS}
    for r in body:
        key = f"down.{r[0]}.{labels[r[1]]}"
        rows += [(f"{key}.robot", r[2], "median over seeds, on the robot"),
                 (f"{key}.twin", r[3], "median over seeds, on its twin"),
                 (f"{key}.diff", minus(r[4]), "twin − robot, median paired difference [95 % bootstrap interval]")]
    for robot in robots:
        twin = json.loads((out / robot / "twin.json").read_text())
        first = json.loads((out / robot / "twin-first-250.json").read_text())
        rows.append((f"first250.{robot}.moment_scale", f"{first['params']['moment_scale']:.3f}",
                     "moment_scale of the twin fitted on the first 250 commands"))
        offset = twin["params"].get("marker_offset")
        if offset:
            rows.append((f"params.{robot}.camera_offset_mm", minus(", ".join(f"{1e3 * v:.1f}" for v in offset)),
                         "the fitted camera offset (mm)"))
    header, body = section("An arm wired otherwise")
    for r in body:
        keys = ["heldout", "paper", "floor", "ratio", "scales", "at_bound", "verdict", "own"]
        for key, name, cell in zip(keys, header[1:], r[1:]):
            rows.append((f"wired.{r[0]}.{key}", cell, f"paper-robot's protocol, muscles {r[0]}: {name}"))
    rows += calibration_readings({k: v for k, v, _ in rows}, robots, out)
    write_table("calibration", rows, study_meta(out / robots[0] / "study", "docs/results/update.sh calibration"))


def calibration_readings(t, robots, out):
    """The page's readings of the recovered-parameters table: how far each fitted value
    is from the hidden one, over the robots."""
    def cell(robot, key):
        fitted, hidden = t[f"params.{robot}.{key}"].split("; ")
        value, _, se = fitted.partition(" ± ")
        return float(value.replace(" (kept)", "")), float(se) if se else None, float(hidden)

    off = lambda robot, key: abs(cell(robot, key)[0] / cell(robot, key)[2] - 1)  # noqa: E731
    body = [off(r, k) for r in robots for k in ("stiffness_scale", "moment_scale", "friction_scale")]
    tau = [off(r, "regulator_tau") for r in robots]
    rows = [("read.body_pct", f"{100 * min(body):.1f}–{100 * max(body):.1f} %",
             "stiffness, moment and friction scales: |fitted / hidden − 1| over the robots"),
            ("read.tau_pct", f"{100 * max(tau):.1f} %", "regulator τ: the largest |fitted / hidden − 1|")]
    sigmas = []
    for r in ("stiff", "creepy"):
        value, se, hidden = cell(r, "moment_scale")
        rows.append((f"read.{r}.moment_pct", f"{100 * (value / hidden - 1):.1f} %", f"{r}: moment_scale's bias"))
        sigmas.append(abs(value - hidden) / se)
    rows.append(("read.moment_sigmas", f"{min(sigmas):.0f}–{max(sigmas):.0f}",
                 "those biases in standard errors, min–max"))
    depth = [cell(r, "camera_noise_depth")[0] / cell(r, "camera_noise_depth")[2] - 1 for r in ("rough", "creepy")]
    lateral = [cell(r, "camera_noise_lateral")[0] / cell(r, "camera_noise_lateral")[2] for r in ("rough", "creepy")]
    rows += [("read.depth_pct", f"{100 * min(depth):.0f}–{100 * max(depth):.0f} %",
              "rough and creepy: the camera's depth noise above the hidden value"),
             ("read.lateral_x", f"{min(lateral):.0f}–{max(lateral):.0f}",
              "rough and creepy: the lateral noise as a multiple of the hidden value"),
             ("read.creepy.depth_mm", f"{1e3 * cell('creepy', 'camera_noise_depth')[0]:.1f}",
              "creepy: the fitted depth noise (mm)"),
             ("read.creepy.hidden_depth_mm", f"{1e3 * cell('creepy', 'camera_noise_depth')[2]:.0f}",
              "creepy: the hidden depth noise (mm)")]
    # The downstream block's readings: paired differences (twin − robot) over the robots.
    first = lambda text: float(text.split(" ")[0].replace("−", "-"))  # noqa: E731
    d_pct = {r: 100 * first(t[f"down.{r}.d.diff"]) / float(t[f"down.{r}.d.robot"]) for r in robots}
    pct = lambda v: minus(f"{v:+.1f}")  # noqa: E731
    identified = ("stiff", "noisy")
    xc = [abs(first(t[f"down.{r}.goals_xc.diff"])) for r in identified]
    share = [first(t[f"down.{r}.xs_share.diff"]) for r in robots]
    floors = [float(t[f"heldout.{r}.floor"]) for r in robots]
    rows += [("read.down.d_pct", f"{pct(min(d_pct.values()))} to {pct(max(d_pct.values()))} %",
              "the twin's D against the robot's, paired median / the robot's median, over the robots"),
             ("read.down.d_pct_identified", f"{min(abs(d_pct[r]) for r in identified):.1f}–"
              f"{max(abs(d_pct[r]) for r in identified):.1f} %", "the same on stiff and noisy, in size"),
             ("read.down.goals_xc_identified", f"{min(xc):.0f}–{max(xc):.0f}",
              "|X_C|'s paired difference on stiff and noisy, in goals"),
             ("read.down.xs_share", minus(f"{min(share):+.2f} to {max(share):+.2f}"),
              "|X_S|/|X_C|'s paired difference over the robots"),
             ("read.down.creepy_d_pct", f"{d_pct['creepy']:.0f} %", "creepy: the twin's D too high by"),
             ("read.floor_mm", f"{min(floors):.1f}–{max(floors):.1f}", "the robots' noise floors (mm)")]
    fit = json.loads((out / robots[0] / "twin.json").read_text())["fit"]
    rows += [("read.train_samples", bench.grouped(fit['train_samples']), "training samples of a fit"),
             ("read.holdout_samples", bench.grouped(fit['holdout_samples']), "scored held-out samples")]
    return rows


def measure_disk(out):
    """The README's disk figures: update.sh disk's two studies of pipelines/paper.toml over
    seeds 2026, 1 and 2, one keeping every file, one `--keep tables` and one `--keep facts`."""
    mb = lambda n: f"{n / 1e6:.1f}"  # noqa: E731

    def sizes(run):
        files = [f for f in run.rglob("*") if f.is_file()]
        size = lambda pred: sum(f.stat().st_size for f in files if pred(f))  # noqa: E731
        return {"all": size(lambda f: True), "logs": size(lambda f: f.suffix == ".mcap"),
                "tables": size(lambda f: f.suffix == ".parquet"),
                "cma_log": size(lambda f: f.relative_to(run).as_posix() == "cma-babbling/arm.mcap"),
                "evaluations": size(lambda f: f.relative_to(run).as_posix() == "cma-babbling/evaluations.parquet")}

    rows, full, trimmed = [], [], []
    seeds = sorted(int(p.name) for p in (out / "all" / "runs" / "base").iterdir())
    for seed in seeds:
        a, t = sizes(out / "all" / "runs" / "base" / str(seed)), sizes(out / "tables" / "runs" / "base" / str(seed))
        f = sizes(out / "facts" / "runs" / "base" / str(seed))
        full.append(a["all"])
        trimmed.append(t["all"])
        rows += [(f"disk.{seed}.all_mb", mb(a["all"]), f"seed {seed}, --keep all (MB)"),
                 (f"disk.{seed}.tables_mb", mb(t["all"]), f"seed {seed}, --keep tables (MB)"),
                 (f"disk.{seed}.tables_share", f"{100 * t['all'] / a['all']:.0f} %", "the same, share of --keep all"),
                 (f"disk.{seed}.kept_tables_mb", mb(t["tables"]), "of it, tables (MB)"),
                 (f"disk.{seed}.kept_records_mb", mb(t["all"] - t["tables"]), "of it, records and arm states (MB)"),
                 (f"disk.{seed}.facts_kb", f"{f['all'] / 1e3:.0f}", f"seed {seed}, --keep facts (kB)"),
                 (f"disk.{seed}.facts_tables_kb", f"{f['tables'] / 1e3:.0f}", "of it, the tables --collect reads (kB)"),
                 (f"disk.{seed}.logs_share", f"{100 * a['logs'] / a['all']:.0f} %", "--keep all: the arm logs' share"),
                 (f"disk.{seed}.logs_mb", f"{a['logs'] / 1e6:.0f}", "--keep all: the arm logs (MB)"),
                 (f"disk.{seed}.cma_log_mb", f"{a['cma_log'] / 1e6:.0f}", "cma-babbling/arm.mcap (MB)"),
                 (f"disk.{seed}.evaluations_mb", f"{a['evaluations'] / 1e6:.0f}",
                  "cma-babbling/evaluations.parquet (MB)")]
    rows += [("disk.seeds", ", ".join(str(s) for s in seeds), "the seeds measured"),
             ("disk.all_range_mb", f"{min(full) / 1e6:.0f}–{max(full) / 1e6:.0f}", "--keep all over the seeds (MB)"),
             ("disk.200_all_gb", f"{200 * sum(full) / len(full) / 1e9:.0f}", "200 runs at the seeds' mean, --keep all (GB)"),
             ("disk.200_tables_gb", f"{200 * sum(trimmed) / len(trimmed) / 1e9:.0f}",
              "200 runs at the seeds' mean, --keep tables (GB)"),
             ("disk.mean_all_mb", f"{sum(full) / len(full) / 1e6:.0f}", "the seeds' mean, --keep all (MB)"),
             ("disk.mean_tables_mb", f"{sum(trimmed) / len(trimmed) / 1e6:.0f}", "the seeds' mean, --keep tables (MB)")]
    write_table("disk", rows, study_meta(out / "all", "docs/results/update.sh disk"))


def measure_myoarm_calibration(out, arm_run):
    """docs/calibration.md's "Another arm": update.sh myoarm-calibration's recordings (a, b),
    the forced fit (myo.toml, calibrate.err) and pipelines/paper.toml on it (twin/), beside
    one run of pipelines/myoarm.toml on the arm itself (ARM_RUN)."""
    import tomllib
    summary = lambda run, stage: json.loads((run / stage / "stage.json").read_text())["summary"]  # noqa: E731
    preset = tomllib.loads((out / "myo.toml").read_text())
    fit, params = preset["fit"], preset["params"]
    err = (out / "calibrate.err").read_text()
    floor = re.search(r"^noise floor: ([0-9.]+) mm RMS \((.*)\)$", err, re.M)
    recorded = re.search(r"^another arm: the recorded arm has (\d+) muscles commanded in (.*?); the family's 24 PAMs "
                         r"take recorded muscles \[([0-9, ]+)\]", err, re.M)
    if floor is None or recorded is None:
        sys.exit(f"{out}/calibrate.err: no noise floor or another-arm line (is it `babble calibrate`'s output?)")
    muscles = recorded.group(3).split(", ")
    floor_mm = float(floor.group(1))
    held, start = 1e3 * fit["holdout_rms_m"], 1e3 * fit["start_holdout_rms_m"]
    rep, motor_a, motor_b = summary(out / "a", "repeatability"), summary(out / "a", "motor-babbling"), \
        summary(out / "b", "motor-babbling")
    twin = {s: summary(out / "twin", s) for s in ("repeatability", "goal-space", "goal-babbling")}
    bounds = sum("at its bound" in w for w in fit.get("warnings", []))
    rows = [
        ("protocol.repeats", f"{rep['postures']} × {rep['repeats']}", "the recording's repeatability protocol"),
        ("protocol.motor", bench.grouped(motor_a['samples']), "its random postures' commands"),
        ("protocol.holdout", bench.grouped(motor_b['samples']), "the held-out recording's commands"),
        ("map.muscles", ", ".join(muscles[:7]) + ", … " + muscles[-1], "recorded muscles the 24 PAMs take"),
        ("map.of", recorded.group(1), "muscles of the recorded arm"),
        ("map.unit", recorded.group(2), "their command unit and range"),
        ("floor_mm", f"{floor_mm:.1f}", "the noise floor (mm RMS)"),
        ("floor_from", floor.group(2).replace(", measured on", " on"), "where the floor comes from"),
        ("heldout_mm", f"{held:.1f}", "held-out RMS error of the fit (mm)"),
        ("start_mm", f"{start:.1f}", "held-out RMS error of `paper` (mm)"),
        ("better_pct", f"{100 * (1 - held / start):.0f} %", "the fit's error below `paper`'s"),
        ("over_floor", f"{held / floor_mm:.0f}", "the fit's error / the noise floor"),
        ("scales", ", ".join(f"{params[k]:.1f}" for k in ("stiffness_scale", "moment_scale", "friction_scale")),
         "stiffness, moment-arm and friction scales"),
        ("scales_at_bound", str(bounds), "of those, at a bound (a warning each)"),
        ("camera_mm", f"{1e3 * params['camera_noise_depth']:.0f} / {1e3 * params['camera_noise_lateral']:.0f}",
         "camera noise, depth / lateral (mm)"),
        ("verdict", "not a twin" if fit.get("misfit") else "a twin", "the misfit rules' verdict"),
        ("twin.d_cm", f"{100 * twin['repeatability']['d_m']:.1f}", "paper.toml on the forced twin, seed 2026: D (cm)"),
        ("twin.hull_l", f"{twin['goal-space']['hull_volume_l']:.0f}", "its goal space's hull (L)"),
        ("twin.goals_xc", bench.grouped(twin['goal-space']['goals_xc']), "its |X_C|"),
        ("twin.xc_feedback_cm", f"{100 * twin['goal-babbling']['xc_feedback']['mean_m']:.1f}",
         "its mean error on X_C with feedback (cm)"),
        ("twin.flags", str(len(json.loads((out / "twin" / "manifest.json").read_text())["flags"])),
         "flags the twin's run raised"),
        ("arm.protocol_d_cm", f"{100 * rep['d_m']:.2f}", "the arm's D under the recording's protocol (cm)"),
        ("arm.hull_l", f"{summary(arm_run, 'goal-space')['hull_volume_l']:.0f}",
         "the arm's goal-space hull, pipelines/myoarm.toml's run (L)"),
        ("arm.seed", str(json.loads((arm_run / "manifest.json").read_text())["seed"]), "that run's seed"),
    ]
    meta = study_meta_of([out / "twin"], "docs/results/update.sh myoarm-calibration")
    meta["arm_run"] = str(arm_run)
    write_table("myoarm-calibration", rows, meta)


def cal_robots(t):
    """The hidden robots of calibration.tsv, in its order."""
    return [k.split(".")[1] for k in t if k.startswith("heldout.") and k.endswith(".twin")]


def block_calibration_heldout(t, _table):
    robots = cal_robots(t)
    rows = ["| robot | twin | noise floor (the robot's own parameters) | twin / floor | `paper` | verdict |",
            "|---|---|---|---|---|---|"]
    for r in robots:
        h = lambda k: t[f"heldout.{r}.{k}"]  # noqa: E731
        verdict = "a twin" if h("verdict") == "twin" else "**refused** (written with `--force`)"
        rows.append(f"| `{r}` | {h('twin')} | {h('floor')} | **{h('ratio2')}** | {h('paper')} | {verdict} |")
    return "\n".join(rows) + "\n"


def block_calibration_params(t, _table):
    robots = cal_robots(t)
    names = []
    for k in t:
        if k.startswith(f"params.{robots[0]}.") and not k.endswith("camera_offset_mm"):
            names.append(k.split(".", 2)[2])
    rows = ["| robot | " + " | ".join(f"`{n}`" for n in names) + " |", "|---|" + "---|" * len(names)]
    for r in robots:
        rows.append(f"| `{r}` | " + " | ".join(t[f"params.{r}.{n}"] for n in names) + " |")
    return "\n".join(rows) + "\n"


def block_calibration_length(t, _table):
    robots = cal_robots(t)
    lengths = t["length.commands"].split(" ")
    shown = [bench.grouped(int(n)) for n in lengths]
    rows = ["| robot | " + " | ".join(shown) + " | whole protocol |", "|---|" + "---|" * (len(lengths) + 1)]
    for r in robots:
        rows.append(f"| `{r}` | " + " | ".join(t[f"length.{r}.{n}"] for n in lengths + ["full"]) + " |")
    return "\n".join(rows) + "\n"


def block_calibration_downstream(t, _table):
    robots = cal_robots(t)
    rows = ["| robot | number | robot | twin | twin − robot [95 %] |", "|---|---|---|---|---|"]
    for r in robots:
        for i, (_label, key, shown) in enumerate(CAL_NUMBERS):
            d = lambda k: t[f"down.{r}.{key}.{k}"]  # noqa: E731
            rows.append(f"| {f'`{r}`' if i == 0 else ''} | {shown} | {d('robot')} | {d('twin')} | {d('diff')} |")
    return "\n".join(rows) + "\n"


# The blocks of the tables measured above (the first ones are registered with BLOCKS).
BLOCKS.update(bench.BLOCKS)
BLOCKS.update(suite.BLOCKS)
BLOCKS.update({
    ("active", "results"): block_active_results,
    ("active", "reach"): block_active_reach,
    ("active", "paired"): block_active_paired,
    ("active", "competence"): block_active_competence,
    ("active", "near-home"): block_active_near_home,
    ("paper-robot", "match"): block_paper_robot,
    ("fidelity-paper-robot", "ablation"): block_fidelity_paper_robot,
    ("calibration", "heldout"): block_calibration_heldout,
    ("calibration", "params"): block_calibration_params,
    ("calibration", "length"): block_calibration_length,
    ("calibration", "downstream"): block_calibration_downstream,
    ("myoarm-truth", "convergence"): block_myoarm_truth,
    ("myoarm-why", "why"): block_myoarm_why,
    ("myoarm-why", "variants"): block_myoarm_why_variants,
    ("myoarm-why", "walls"): block_myoarm_walls,
    ("myoarm-compare", "results"): block_active_results,
    ("myoarm-compare", "paired"): block_active_paired,
})


def why_settle(pipeline):
    """The pipeline's settle cap (s)."""
    import tomllib
    return tomllib.loads(pipeline.read_text())["arm"]["mujoco"]["settle"]["max_s"]


def why_variants(run, pipeline):
    """docs/mujoco.md's variants of a stored myoArm run's goal babbling: its own
    settings (at its seed), then one change each, derived from those settings."""
    import pyarrow.parquet as pq
    config = json.loads((run / "goal-babbling" / "stage.json").read_text())["config"]
    seed = json.loads((run / "manifest.json").read_text())["seed"]
    settle = why_settle(pipeline)
    # The home every learner starts from, at half its co-contraction: each muscle's
    # activation at home (the middle of the range by the pipeline's rule) halved.
    q_home = pq.read_table(run / "goal-space" / "home.parquet").column("q_home")[0].as_py()
    home = "[" + ",".join(repr(q / 2) for q in q_home) + "]"
    base = [f"seed={seed}"]
    return [
        ("base", base),
        ("settle", base + [f"arm.mujoco.settle.max_s={WHY_SETTLE_FACTOR * settle!r}"]),
        ("sigma", base + [f"goal-babbling.sigma={config['sigma'] / 2!r}"]),
        ("radius", base + [f"goal-babbling.radius={config['radius'] / 2!r}",
                           f"goal-babbling.width={config['width'] / 2!r}"]),
        ("home", base + [f"arm.mujoco.home={home}"]),
    ]


def why_stages(name):
    """The stages a variant reruns: goal babbling from the stored goal space, but a
    variant of the home re-estimates the goal space from it (it records the home)."""
    return ["goal-space", "goal-babbling"] if name == "home" else ["goal-babbling"]


# The settle variant's cap, as a multiple of the pipeline's.
WHY_SETTLE_FACTOR = 4


def main(argv):
    if argv[:1] == ["why-variants"] and len(argv) == 3:
        for name, sets in why_variants(pathlib.Path(argv[1]), pathlib.Path(argv[2])):
            print(name, ",".join(why_stages(name)), " ".join(f"--set {s}" for s in sets))
        return 0
    if argv[:2] == ["measure", "myoarm-why"] and len(argv) == 5:
        measure_myoarm_why(*(pathlib.Path(a) for a in argv[2:]))
        argv = ["docs"]
    if argv[:2] == ["measure", "myoarm-calibration"] and len(argv) == 4:
        measure_myoarm_calibration(pathlib.Path(argv[2]), pathlib.Path(argv[3]))
        argv = ["docs"]
    if argv[:2] == ["measure", "suite"] and len(argv) == 5:
        suite.measure(argv[2], argv[3], argv[4], load, write_table)
        argv = ["docs"]
    if argv[:1] == ["measure"] and len(argv) == 3:
        measures = {"study-paper": measure_study_paper, "fidelity": measure_fidelity, "run-paper": measure_run_paper,
                    "myoarm-study": measure_myoarm_study, "active": measure_active,
                    "paper-robot": measure_paper_robot, "calibration": measure_calibration,
                    "myoarm-truth": measure_myoarm_truth, "fidelity-paper-robot": measure_fidelity_paper_robot,
                    "myoarm-compare": measure_myoarm_compare,
                    "bench": lambda path: bench.measure(path, write_table), "disk": measure_disk}
        measures[argv[1]](pathlib.Path(argv[2]))
        argv = ["docs"]
    if argv in (["docs"], ["check"]):
        problems, quoted = docs(write=argv == ["docs"])
        if argv == ["check"] and problems:
            print("\n".join(problems) + f"\nrerun: {RERUN}")
            return 1
        print(f"{quoted} quoted numbers and blocks {'written' if argv == ['docs'] else 'match their tables'}")
        return 0
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
