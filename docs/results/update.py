#!/usr/bin/env python3
"""Measured numbers the docs quote, as small tables, and the docs rendered from them.

    python3 docs/results/update.py measure study-paper STUDY_DIR   # a study's report -> study-paper.tsv
    python3 docs/results/update.py measure fidelity STUDY_DIR      # the ablation -> fidelity.tsv
    python3 docs/results/update.py measure run-paper RUN_DIR       # one paper run -> run-paper.tsv
    python3 docs/results/update.py measure myoarm-study STUDY_DIR  # the myoArm study -> myoarm-study.tsv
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
import os
import pathlib
import re
import sys

# BABBLE_DOCS_ROOT: another tree's pages and tables (tests/docs_fresh.rs checks that a
# wrong number fails).
ROOT = pathlib.Path(os.environ.get("BABBLE_DOCS_ROOT") or pathlib.Path(__file__).resolve().parents[2])
HERE = ROOT / "docs" / "results"
INLINE = re.compile(r"<!--r:([a-z0-9-]+)/([A-Za-z0-9_.:-]+)-->(.*?)<!--/r-->")
BLOCK = re.compile(r"<!--r:([a-z0-9-]+)/([A-Za-z0-9_.-]+):begin-->\n(.*?)<!--r:end-->", re.S)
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
    rows = [f"| quantity | paper | built-in PAM arm ({paper['runs']} seeds) | myoArm ({t['runs']} of {t['planned']} seeds) |",
            "|---|---:|---:|---:|"]
    cell = lambda x, k: f"{x[k]} {x[k + '.iqr']} ({x[k + '.range']})" if k in x else "—"  # noqa: E731
    for key, what, quoted in MYOARM_ROWS:
        rows.append(f"| {what} | {quoted} | {cell(paper, key)} | {cell(t, key)} |")
    for claim in ("xs_below_xc", "error_falls", "d_range", "fig7_most", "fig9_diagonal_enhanced"):
        rows.append(f"| claim `{claim}` (runs) | | {paper.get('claim.' + claim, '—')} | {t.get('claim.' + claim, '—')} |")
    return "\n".join(rows) + "\n"


BLOCKS = {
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
        name, key, shown = m.groups()
        t, make = table(name), BLOCKS.get((name, key))
        if t is None or make is None:
            problems.append(f"{where}: block {name}/{key} has no table or renderer in docs/results/update.py")
            return m.group(0)
        try:
            body = make(t, table)
        except KeyError as e:
            problems.append(f"{where}: block {name}/{key} needs {e}, which docs/results/{name}.tsv does not have")
            return m.group(0)
        if shown != body:
            problems.append(f"{where}: block {name}/{key} is not what docs/results/{name}.tsv renders")
        return f"<!--r:{name}/{key}:begin-->\n{body}<!--r:end-->"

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
             ("sigma.capped", str(capped), "trials stopped by the robot-time cap, all runs"),
             ("sigma.rose_capped", str(total("trials_sigma_rose") - rose_reached),
              "of those, trials whose σ rose above σ0")]
    write_table(name, rows, study_meta(study, command))


def measure_myoarm_study(study):
    """The myoArm study (docs/mujoco.md), finished or with --partial: recorded, not failed on code."""
    measure_study_paper(study, "myoarm-study", "babble study pipelines/myoarm.toml --seeds 1..20 --jobs 1 --out "
                        "runs/myoarm-20 (then --collect, or --collect --partial while it runs)")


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
    seed = json.loads((run / "manifest.json").read_text())["seed"]
    rows.append(("seed", str(seed), "the run's seed"))
    meta = study_meta_of([run], "babble run pipelines/paper.toml --out runs/paper")
    write_table("run-paper", rows, meta)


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


def main(argv):
    if argv[:1] == ["measure"] and len(argv) == 3:
        measures = {"study-paper": measure_study_paper, "fidelity": measure_fidelity, "run-paper": measure_run_paper,
                    "myoarm-study": measure_myoarm_study}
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
