#!/usr/bin/env python3
"""Why goal babbling learns one arm and not another: measurements from stored runs.

    python3 docs/mujoco/why.py RUN [RUN ...]

Each RUN is a babble run directory with at least the repeatability, goal-space and
goal-babbling stages (any arm, any plant). Nothing is commanded: every number comes
from the run's own tables, so it is deterministic and costs seconds. Needs numpy and
pyarrow (tests/run's venv has both). Prints one markdown column per run.

What each row measures, and why it bears on learning (docs/mujoco.md, "Why goal
babbling does not learn the myoArm"):
- the hand's repeatability (D and the tail of the per-posture spreads): a command
  whose hand lands in one of two places gives the learner two answers for one input;
- the hold: the share of commands observed at the settle rule's cap, i.e. while the
  hand was still moving, so the sample is not the command's resting place;
- how linear the forward map is: a linear map fitted on 80 % of goal-space's random
  postures, its R² on the rest (global), and along the babbling's own path a ridge
  map fitted on the previous 400 samples predicting the next one (local), in metres,
  in D and in the learner's radius r;
- what the learner made of it: the learning curve's first and last points, the error
  with feedback, and the samples' weights (the efficiency weight decides how much a
  sample teaches; eq. (4)-(6)).
"""
import json
import os
import sys

import numpy as np
import pyarrow.parquet as pq

LOCAL_WINDOW = 400
LOCAL_PROBES = 300


def column(table, name):
    return np.array(table.column(name).to_pylist(), dtype=float)


def stage_summary(run, stage):
    with open(os.path.join(run, stage, "stage.json")) as f:
        record = json.load(f)
    return record["summary"], record.get("config", {})


def hold(samples, config):
    """How long the arm held each command (median, s), and the share held to the
    longest hold, the settle rule's cap (with that cap)."""
    t = column(samples, "t")
    n_cmd = column(samples, "commands")
    index = column(samples, "sample")
    # A sample of one command, not the first after a checkpoint's evaluation: its
    # time since the previous sample is that command's hold.
    single = (n_cmd[1:] == 1) & (index[1:] % config.get("eval_every", len(index) + 1) != 0)
    held = np.diff(t)[single]
    cap = held.max()
    return float(np.median(held)), float(np.mean(held >= cap - 1e-6)), float(cap)


def at_bound(samples):
    """The share of commanded values at a bound of the arm's range: the local maps
    extrapolate past it and the safety layer clamps."""
    meta = samples.schema.metadata or {}
    lo, hi = json.loads(meta.get(b"babble.commands", b'{"unit":"MPa","range":[0.0,0.4]}'))["range"]
    q = column(samples, "q")
    span = hi - lo
    return float(((np.abs(q - lo) <= 1e-9 * span) | (np.abs(q - hi) <= 1e-9 * span)).mean())


def measure(run):
    rows = {}
    samples = pq.read_table(os.path.join(run, "goal-babbling", "samples.parquet"))
    meta = samples.schema.metadata or {}
    # Absent, the commands are the PAM arm's (schemas/src/commands.rs).
    commands = json.loads(meta.get(b"babble.commands", b'{"unit":"MPa","range":[0.0,0.4]}'))
    lo, hi = commands["range"]
    span = hi - lo
    rows["arm"] = meta.get(b"babble.arm", b"?").decode()
    rows["muscles (unit, range)"] = "%s (%s, %g–%g)" % (
        meta.get(b"babble.n_muscles", b"?").decode(), commands["unit"], lo, hi)

    rep, _ = stage_summary(run, "repeatability")
    d = rep["d_m"]
    reaches = pq.read_table(os.path.join(run, "repeatability", "reaches.parquet"))
    spread = column(reaches, "spread")
    rows["D (§IV)"] = "%.2f cm" % (100 * d)
    rows["repeat spread: median / p90 / max"] = "%.1f / %.1f / %.1f cm" % (
        100 * np.median(spread), 100 * np.percentile(spread, 90), 100 * spread.max())

    _, config = stage_summary(run, "goal-babbling")
    median, at_cap, cap = hold(samples, config)
    if at_cap > 0.5:
        rows["hold: median / share at the cap"] = "%.2f s fixed" % median
    else:
        rows["hold: median / share at the cap"] = "%.2f s / %.1f %% at %.0f s" % (median, 100 * at_cap, cap)

    postures = pq.read_table(os.path.join(run, "goal-space", "postures.parquet"))
    q_rand = column(postures, "q")
    x_rand = np.stack([column(postures, c) for c in "xyz"], 1)
    design = np.c_[q_rand, np.ones(len(q_rand))]
    train = np.arange(len(q_rand)) < 0.8 * len(q_rand)
    coef, *_ = np.linalg.lstsq(design[train], x_rand[train], rcond=None)
    resid = x_rand[~train] - design[~train] @ coef
    centred = x_rand[~train] - x_rand[~train].mean(0)
    rows["forward map, global linear R² (random postures)"] = "%.2f" % (
        1 - (resid ** 2).sum() / (centred ** 2).sum())
    rows["random postures' spread (rms)"] = "%.1f cm" % (
        100 * np.sqrt(((x_rand - x_rand.mean(0)) ** 2).sum(1).mean()))

    radius = config.get("radius", float("nan"))
    q = column(samples, "q")
    x = np.stack([column(samples, c) for c in "xyz"], 1)
    target = np.stack([column(samples, c) for c in ("tx", "ty", "tz")], 1)
    phase = np.array(samples.column("phase").to_pylist())
    goal_rows = np.where(phase == "goal")[0]
    goal_rows = goal_rows[goal_rows > LOCAL_WINDOW]
    rng = np.random.default_rng(1)
    errors = []
    for i in rng.choice(goal_rows, min(LOCAL_PROBES, len(goal_rows)), replace=False):
        window = np.arange(i - LOCAL_WINDOW, i)
        window = window[phase[window] == "goal"]
        qw, xw = q[window], x[window]
        q_mean, x_mean = qw.mean(0), xw.mean(0)
        qc = qw - q_mean
        # A little ridge: along a path the window's commands span few directions.
        ridge = 1e-3 * np.trace(qc.T @ qc) / qc.shape[1]
        b = np.linalg.solve(qc.T @ qc + ridge * np.eye(qc.shape[1]), qc.T @ (xw - x_mean))
        errors.append(np.linalg.norm(x_mean + (q[i] - q_mean) @ b - x[i]))
    local = np.median(errors)
    rows["forward map, local linear error on the path"] = "%.1f cm = %.1f D = %.2f r" % (
        100 * local, local / d, local / radius)

    steps = (phase[1:] == "goal") & (phase[:-1] == "goal")
    dq = np.linalg.norm(np.diff(q, axis=0), axis=1)[steps] / span
    dx = np.linalg.norm(np.diff(x, axis=0), axis=1)[steps]
    rows["a babbling step: |Δq|/range, |Δx|"] = "%.2f, %.1f cm" % (np.median(dq), 100 * np.median(dx))

    rows["commands at a bound of the range"] = "%.1f %%" % (100 * at_bound(samples))

    w = column(samples, "w")
    rows["sample weight w: median, share > 0.1"] = "%.3f, %.0f %%" % (np.median(w), 100 * np.mean(w > 0.1))
    miss = np.linalg.norm(target - x, axis=1)
    quarter = len(miss) // 4
    rows["|target − hand| of samples: first → last quarter"] = "%.1f → %.1f cm" % (
        100 * np.median(miss[:quarter]), 100 * np.median(miss[-quarter:]))

    gb, _ = stage_summary(run, "goal-babbling")
    curve = gb["curve"]
    rows["X_C error: home only → last checkpoint (mean)"] = "%.1f → %.1f cm (%d samples)" % (
        100 * curve[0]["mean_m"], 100 * curve[-1]["mean_m"], curve[-1]["samples"])
    fb = gb.get("xc_feedback")
    if fb:
        rows["X_C error with feedback (mean)"] = "%.1f cm = %.1f D" % (100 * fb["mean_m"], fb["mean_m"] / d)
    return rows


def main(runs):
    if not runs:
        sys.exit(__doc__.split("\n\n")[1])
    columns = []
    for run in runs:
        try:
            columns.append(measure(run))
        except (OSError, KeyError, ValueError) as e:
            sys.exit("%s: cannot measure this run (%s: %s); it needs the repeatability, goal-space "
                     "and goal-babbling stages' tables" % (run, type(e).__name__, e))
    names = list(columns[0].keys())
    print("| measured | " + " | ".join(os.path.basename(os.path.normpath(r)) for r in runs) + " |")
    print("|---|" + "---|" * len(runs))
    for name in names:
        print("| %s | %s |" % (name, " | ".join(c.get(name, "—") for c in columns)))


if __name__ == "__main__":
    main(sys.argv[1:])
