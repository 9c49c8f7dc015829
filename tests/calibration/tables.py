"""Tables of tests/calibration/validate.sh's measurements, as in docs/calibration.md."""
import json, pathlib, sys, tomllib, random
import polars as pl

out = pathlib.Path(sys.argv[1])
robots = sorted(p for p in out.iterdir() if (p / "twin.json").exists())
PAPER = dict(stiffness_scale=1.0, moment_scale=1.0, friction_scale=1.0, regulator_tau=0.04, pressure_noise=0.001,
             camera_noise_depth=0.004, camera_noise_lateral=0.0003, creep_amplitude=0.03)

def hidden(name):
    params = tomllib.loads(pathlib.Path(f"datasets/robots/{name}.toml").read_text())["params"]
    return {**PAPER, **params}

print("## Held-out prediction error (RMS 3-D marker error, mm)\n")
print("| robot | twin | robot's own parameters (noise floor) | twin / floor | `paper` | CMA-ES evaluations | verdict |")
print("|---|---|---|---|---|---|---|")
for r in robots:
    j = json.loads((r / "judge.json").read_text())
    t = json.loads((r / "twin.json").read_text())
    vals = {k.split("/")[-1].removesuffix(".toml"): v["rms_m"] * 1e3 for k, v in j.items()}
    twin, floor = vals["twin"], vals[r.name]
    # A fit the misfit rules refuse is written only by --force, described as NOT A TWIN.
    verdict = "refused" if t.get("description", "").startswith("NOT A TWIN") else "twin"
    print(f"| {r.name} | {twin:.2f} | {floor:.2f} | {twin / floor:.3f} | {vals['paper']:.2f} | {t['fit']['evaluations']} "
          f"| {verdict} |")

print("\n## Recovered parameters (fitted ± standard error; hidden value)\n")
keys = ["stiffness_scale", "moment_scale", "friction_scale", "regulator_tau", "pressure_noise",
        "camera_noise_depth", "camera_noise_lateral", "creep_amplitude"]
print("| robot | " + " | ".join(f"`{k}`" for k in keys) + " |")
print("|---|" + "---|" * len(keys))
for r in robots:
    t = json.loads((r / "twin.json").read_text())
    h = hidden(r.name)
    cells = []
    for k in keys:
        v, se = t["params"][k], t.get("uncertainty", {}).get(k)
        kept = k in t["fit"]["kept"]
        s = f"{v:.4g}" + (f" ± {se:.2g}" if se is not None else "") + (" (kept)" if kept else "")
        cells.append(f"{s}; {h[k]:.4g}")
    print(f"| {r.name} | " + " | ".join(cells) + " |")

print("\n## Held-out error against recording length (motor babbling only, mm; floor as above)\n")
lengths = sorted({int(p.stem.split("-")[-1]) for r in robots for p in r.glob("twin-first-*.json")})
print("| robot | " + " | ".join(f"{n} commands" for n in lengths) + " | full protocol |")
print("|---|" + "---|" * (len(lengths) + 1))
for r in robots:
    cells = [json.loads((r / f"twin-first-{n}.json").read_text())["fit"]["holdout_rms_m"] * 1e3 for n in lengths]
    full = json.loads((r / "twin.json").read_text())["fit"]["holdout_rms_m"] * 1e3
    print(f"| {r.name} | " + " | ".join(f"{c:.2f}" for c in cells) + f" | {full:.2f} |")

print("\n## Downstream: the paper pipeline on the robot and on its twin, paired by seed\n")
print("Median over seeds of the robot's value and the twin's, and the median paired difference (twin − robot) "
      "with a 95 % bootstrap interval (4000 resamples of the seeds).\n")
cols = {"repeatability.d_m": ("D (cm)", 100), "goal-space.goals_xc": ("\\|X_C\\|", 1),
        "xs_share": ("\\|X_S\\|/\\|X_C\\|", 1), "goal-babbling.xc_feedback.mean_m": ("X_C error, feedback (cm)", 100),
        "outlier-cut.xs_feedback.mean_m": ("X_S error, feedback (cm)", 100),
        "gmm-evaluate.goals_with_paper_result": ("Fig. 7 goals", 1)}
print("| robot | number | robot | twin | twin − robot [95 %] |")
print("|---|---|---|---|---|")
for r in robots:
    s = pl.read_parquet(r / "study" / "study.parquet")
    s = s.with_columns(xs_share=pl.col("outlier-cut.goals_xs") / pl.col("outlier-cut.goals_xc"))
    variants = sorted(s["variant"].unique())
    robot_v = [v for v in variants if "datasets/robots" in v][0]
    twin_v = [v for v in variants if v != robot_v][0]
    for col, (label, scale) in cols.items():
        a = s.filter(pl.col("variant") == robot_v).select("seed", pl.col(col).alias("a"))
        b = s.filter(pl.col("variant") == twin_v).select("seed", pl.col(col).alias("b"))
        j = a.join(b, on="seed").sort("seed")
        d = [(y - x) * scale for x, y in zip(j["a"], j["b"])]
        rng = random.Random(1)
        boots = sorted(sorted(rng.choices(d, k=len(d)))[len(d) // 2] for _ in range(4000))
        med = sorted(d)[len(d) // 2]
        print(f"| {r.name} | {label} | {j['a'].median() * scale:.3g} | {j['b'].median() * scale:.3g} | "
              f"{med:+.3g} [{boots[100]:+.3g}, {boots[3899]:+.3g}] |")

wired = out / "wired"
if (wired / "reversed" / "fit.json").exists():
    import re
    print("\n## An arm wired otherwise (paper-robot's protocol, its muscles as recorded and reversed)\n")
    print("| wiring | held-out error (mm) | `paper` (mm) | noise floor (mm) | held-out / floor | "
          "stiffness, moment, friction scales | at a bound | verdict | paper-robot's own parameters (mm) |")
    print("|---|---|---|---|---|---|---|---|---|")
    # camera-floor: the fit as recorded, judged on a PAM arm's default floor instead of D.
    for wiring in ("recorded", "reversed", "camera-floor"):
        fit = json.loads((wired / wiring / "fit.json").read_text())
        err = (wired / wiring / "calibrate.err").read_text()
        floor = re.search(r"^noise floor: ([0-9.]+) mm RMS", err, re.M)
        if floor is None:
            sys.exit(f"{wired / wiring}/calibrate.err: no `noise floor:` line (is it `babble calibrate`'s output?)")
        f, p = fit["fit"], fit["params"]
        held, floor_mm = 1e3 * f["holdout_rms_m"], float(floor.group(1))
        scales = ", ".join(f"{p[k]:.2f}" for k in ("stiffness_scale", "moment_scale", "friction_scale"))
        bounds = sum("at its bound" in w for w in f.get("warnings", []))
        verdict = "refused" if f.get("misfit") else "twin"
        judge = json.loads((wired / wiring / "judge.json").read_text())
        own = 1e3 * judge["file:arm/presets/paper-robot.toml"]["rms_m"]
        print(f"| {wiring} | {held:.1f} | {1e3 * f['start_holdout_rms_m']:.1f} | {floor_mm:.2f} | "
              f"{held / floor_mm:.1f} | {scales} | {bounds} | {verdict} | {own:.1f} |")
