"""docs/results/bench.tsv: the benchmarks' and peer scripts' figures, as the pages quote them.

`docs/results/update.sh bench` runs each documented benchmark command with
BABBLE_RESULTS=FILE; each appends one JSON line per measurement (benches/results.rs,
tests/peers/results.py). `update.py measure bench FILE` turns the lines into this
table, and records the machine, the date and the commit that ran them: a benchmark's
seconds are that machine's, its ratios are against a peer run beside it. Each run
of update.sh bench starts with a `sitting` line (its commit and day), so figures
kept from an earlier sitting keep theirs.
Standard library only, as update.py's check.
"""
import json
import os
import platform
import re


def grouped(n):
    """10 169, as the pages write counts and rates."""
    return f"{round(n):,}".replace(",", " ")


def f1(v):
    return f"{v:.1f}"


def f2(v):
    return f"{v:.2f}"


def machine():
    """The machine a benchmark ran on, in the words of docs/performance.md."""
    model = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = re.sub(r"\s+", " ", line.split(":", 1)[1].strip())
                break
        mem = next(int(line.split()[1]) for line in open("/proc/meminfo") if line.startswith("MemTotal"))
        gib = f"{mem / 2**20:.0f} GiB"
    except (OSError, StopIteration):
        gib = "?"
    return f"{os.cpu_count()} vCPUs of an {model}, {gib}"


def slug(label):
    """A GMM data set's label as a key: `mixture N=1000` -> n1000, `Q_x (run) goal 49 N=…` -> qx."""
    if label.startswith("mixture"):
        return "n" + label.split("N=")[1]
    return "qx" if label.startswith("Q_x") else "qcma"


def records(path):
    out = []
    for n, line in enumerate(open(path), 1):
        line = line.strip()
        if line:
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise SystemExit(f"{path}:{n}: not a benchmark record ({e})")
    return out


def rows_of(recs):
    rows = []

    def put(key, value, what):
        rows.append((key, value, what))

    sitting, sittings = {"commit": "?", "date": "?"}, {}
    for r in recs:
        b, f = r["bench"], r["fields"]
        if b == "sitting":
            sitting = f
            continue
        sittings[b] = sitting
        if b == "ros_adapter":
            for k in ("mean", "p50", "p90", "p99", "max"):
                put(f"adapter.{k}_ms", f2(f[f"{k}_ms"]), f"ROS adapter publish → observation, {k} (ms)")
            put("adapter.commands", str(f["commands"]), "commands timed")
            put("adapter.period_pct", f1(100 * f["mean_ms"] / 200), "mean as % of the paper's 200 ms period")
        elif b == "ros_soak":
            p = f"soak.{f['requested']}"
            first, last = f["first"], f["last"]
            put(f"{p}.commands", grouped(f["commands"]), "commands answered")
            put(f"{p}.wall_s", f"{f['wall_s']:.0f}", "wall time (s)")
            put(f"{p}.rate_hz", f"{f['rate_hz']:.0f}", "commands per second")
            put(f"{p}.robot_h", f2(f["robot_h"]), "robot time at the paper's 5 Hz (h)")
            put(f"{p}.rss", f"{first['rss_mb']:.1f} → {last['rss_mb']:.1f} MB", "RSS at 10 % → 95 %")
            put(f"{p}.threads", f"{first['threads']} → {last['threads']}", "threads at 10 % → 95 %")
            put(f"{p}.threads_max", str(f["threads_max"]), "threads at most")
            put(f"{p}.rss_per_command_b", f"{f['rss_per_command_b']:.0f}", "RSS growth per command (B)")
            put(f"{p}.tables_per_command_b", f"{f['tables_per_command_b']:.0f}", "table bytes per command (B)")
            put(f"{p}.tables_mb", f1(f["tables_mb"]), "the output tables' bytes (MB)")
            put(f"{p}.ratio", f2(f["ratio"]), "RSS growth / table bytes")
            put(f"{p}.unanswered_failed", f"{f['unanswered']} / {f['failed']}", "unanswered / failed commands")
            for at, s in (("first", first), ("last", last)):
                put(f"{p}.{at}.wall_s", f1(s["wall_s"]), f"the {at} sample measured: wall (s)")
                put(f"{p}.{at}.commands", str(s["commands"]), f"the {at} sample: commands answered")
                put(f"{p}.{at}.robot", clock(s["commands"] / 5), f"the {at} sample: robot time at 5 Hz")
                put(f"{p}.{at}.rss_mb", f1(s["rss_mb"]), f"the {at} sample: RSS (MB)")
                put(f"{p}.{at}.threads", str(s["threads"]), f"the {at} sample: threads")
        elif b == "study":
            put("study.seeds", str(f["seeds"]), "seeds of pipelines/paper.toml")
            put("study.cores", str(f["cores"]), "cores")
            put("study.single_wall_s", f2(f["single_wall_s"]), "single runs (--threads 1), wall in all (s)")
            put("study.single_cpu_s", f2(f["single_cpu_s"]), "single runs, CPU in all (s)")
            put("study.single_cores", f2(f["single_cpu_s"] / f["single_wall_s"]), "cores busy per single run")
            put("study.alone_wall_s", f2(f["alone_wall_s"]), "one run alone with every core (s)")
            put("study.alone_per_min", f1(60 / f["alone_wall_s"]), "runs/min one after another")
            for j in f["by_jobs"]:
                put(f"study.jobs{j['jobs']}.wall_s", f2(j["wall_s"]), f"--jobs {j['jobs']}: wall (s)")
                put(f"study.jobs{j['jobs']}.per_min", f1(j["runs_per_min"]), f"--jobs {j['jobs']}: runs/min")
            put("study.default_jobs", str(f["default_jobs"]), "the default --jobs")
            put("study.efficiency", f2(f["efficiency"]), "parallel efficiency (CPU of the single runs)")
            put("study.efficiency_by_wall", f2(f["efficiency_by_wall"]), "parallel efficiency by wall time")
            put("study.rss_2_mb", f1(f["peak_rss_mb_2"]), "study process peak RSS, 2 runs (MB)")
            put("study.rss_all_mb", f1(f["peak_rss_mb_all"]), "study process peak RSS, every seed (MB)")
        elif b == "arm_forward":
            for k, what in (("random", "uniform random postures"), ("steps", "goal-babbling-sized steps")):
                put(f"arm.{k}_per_s", grouped(round(f[f"{k}_per_s"], -3)), f"sim paper forward, {what}: evaluations/s")
                put(f"arm.{k}_iterations", f1(f[f"{k}_iterations"]), f"the same: Newton iterations on average")
            put("arm.repeatability_ms", f"{f['repeatability_ms']:.0f}", "the repeatability protocol's wall time (ms)")
            put("arm.repeatability_commands", str(f["repeatability_commands"]), "its commands")
            put("arm.repeatability_robot_s", f"{f['repeatability_robot_s']:.0f}", "its robot time (s)")
        elif b == "sim_repeatability":
            put("sim.d_cm", f2(100 * f["d_m"]), f"tests/sim_arm_calibration.rs, seed {f['seed']}: D (cm)")
        elif b == "sim_workspace":
            put("sim.seed", str(f["seed"]), "tests/sim_arm_calibration.rs's workspace seed")
            put("sim.goals_xc", str(f["goals"]), "|X_C| of 2000 random postures' hull on the 3 cm grid")
            put("sim.far_pct", f"{100 * f['far_share']:.0f} %", "goals over 2 cm from 20 000 random positions")
            put("sim.home_off_cm", f1(100 * f["home_off_m"]), "home marker to the goal centroid (cm)")
            put("sim.spread_cm", f"{100 * f['spread_m']:.0f}", "mean goal distance to the centroid (cm)")
            put("sim.wide", str(f["wide"]), "muscles varying by at least 0.1 MPa near home")
        elif b == "mujoco_steps":
            p = "mujoco.short" if f["short"] else "mujoco"
            put(f"{p}.commands", str(f["commands"]), "random commands")
            put(f"{p}.steps", grouped(f["steps"]), "physics steps")
            for k, what in (("babble", "babble's MujocoArm"), ("mj_step", "Python mj_step loop"),
                            ("rollout", "mujoco.rollout")):
                put(f"{p}.{k}_steps_per_s", grouped(f[f"{k}_steps_per_s"]), f"{what}: steps/s")
            put(f"{p}.ratio", f2(f["babble_over_rollout"]), "babble / rollout")
            put(f"{p}.commands_per_s", f1(f["commands_per_s"]), "commands per second under the settle rule")
            put(f"{p}.mean_hold_s", f2(f["mean_hold_s"]), "mean hold (s of robot time)")
            put(f"{p}.unsettled", str(f["unsettled"]), "commands at the settle cap")
            put(f"{p}.cap_s", f"{f['cap_s']:g}", "the settle cap (s)")
            if not f["short"]:
                put(f"{p}.gap_median_mm", f2(f["gap_median_mm"]), "settled hand vs a 20 s hold, median (mm)")
                put(f"{p}.gap_p95_mm", f1(f["gap_p95_mm"]), "the same, 95th percentile (mm)")
                put(f"{p}.gap_max_mm", f"{f['gap_max_mm']:.0f}", "the same, at most (mm)")
                put(f"{p}.over_1cm", str(f["over_1cm"]), "commands whose hands are over 1 cm apart")
        elif b == "physics_step":
            put("physics.commands", str(f["commands"]), "random commands held 20 s")
            put("physics.median_mm", f2(f["median_mm"]), "2 ms Euler vs 10 ms implicitfast, median (mm)")
            put("physics.p90_mm", f2(f["p90_mm"]), "the same, 90th percentile (mm)")
            put("physics.max_mm", f2(f["max_mm"]), "the same, at most (mm)")
            put("physics.over_1cm", str(f["over_1cm"]), "commands over 1 cm apart")
            put("physics.own_s", f1(f["own_s"]), "wall time, 2 ms Euler (s)")
            put("physics.fast_s", f1(f["fast_s"]), "wall time, 10 ms implicitfast (s)")
            put("physics.ratio", f1(f["own_s"] / f["fast_s"]), "how much cheaper the 10 ms step is")
        elif b == "compose":
            put("compose.muscles", str(f["muscles"]), "muscles of the written model")
            put("compose.joints", str(f["joints"]), "joints of the written model")
            put("compose.commands", str(f["commands"]), "random commands of the check")
            put("compose.gap_um", f2(f["gap_m"] * 1e6), "written vs composed model's hand, at most (µm)")
            put("compose.kb", f"{f['bytes'] / 1000:.0f}", "the written file (kB)")
        elif b == "ingest":
            p = f"ingest.{f['minutes']:g}min"
            put(f"{p}.mb", f"{f['mb']:.0f}", "the recording (MB)")
            put(f"{p}.messages", grouped(f["messages"]), "messages")
            put(f"{p}.babble_s", f2(f["babble_s"]), "babble ingest, wall (s)")
            put(f"{p}.babble_mb_s", f"{f['mb'] / f['babble_s']:.0f}", "babble MB/s")
            put(f"{p}.babble_msg_s", grouped(f["messages"] / f["babble_s"]), "babble messages/s")
            put(f"{p}.python_s", f2(f["python_s"]), "Python mcap + mcap-ros1-support, wall (s)")
            put(f"{p}.python_mb_s", f"{f['mb'] / f['python_s']:.0f}", "Python MB/s")
            put(f"{p}.ratio", f"{f['ratio']:.0f}", "Python / babble wall time")
            put(f"{p}.ratio1", f1(f["ratio"]), "the same to one decimal")
        elif b == "gmm":
            p = f"gmm.{slug(f['set'])}"
            put(f"{p}.n", grouped(f["n"]), f"{f['set']}: samples")
            put(f"{p}.sklearn_s", f"{f['sklearn_s']:.3f}", "scikit-learn, one thread (s)")
            put(f"{p}.babble_1t_s", f"{f['babble_1t_s']:.3f}", "babble gmm, one thread (s)")
            put(f"{p}.babble_2t_s", f"{f['babble_2t_s']:.3f}", "babble gmm, two threads (s)")
            put(f"{p}.ratio_1t", f1(f["ratio_1t"]), "scikit-learn / babble, one thread")
            put(f"{p}.ratio_2t", f1(f["ratio_2t"]), "scikit-learn / babble, two threads")
            if "p_sklearn" in f:
                digits = 5 if f["set"].startswith("mixture") else 3
                put(f"{p}.p", f"{f['p_sklearn']} / {f['p_babble']}", "BIC-chosen P, scikit-learn / babble")
                put(f"{p}.ll", f"{f['ll_sklearn']:.{digits}f} / {f['ll_babble']:.{digits}f}",
                    "mean log-likelihood at scikit-learn's P, scikit-learn / babble")
                put(f"{p}.n_init", str(f["n_init"]), "k-means restarts on both sides")
        elif b == "versus":
            p = f"versus.{f['workload']}"
            put("versus.before", f["before"], "the previous release compared")
            put("versus.runs", str(f["runs"]), "runs of each workload with each binary")
            for k in ("before_median_s", "after_median_s", "before_fastest_s", "after_fastest_s"):
                put(f"{p}.{k}", f2(f[k]), k.replace("_", " "))
            put(f"{p}.ratio", f2(f["ratio"]), "after / before, medians")
        elif b == "versus_tables":
            put("versus.tables_same", f"{f['same']} of {f['of']}", "tables with the same data")
            put("versus.tables_bytes", str(f["bytes"]), "of them byte-identical")
        else:
            raise SystemExit(f"a benchmark record of unknown kind `{b}`: update docs/results/bench.py")
    # Which sitting (update.sh bench's commit and day) each benchmark's figures come from.
    for b, sit in sittings.items():
        rows.append((f"sitting.{b}", f"{sit['commit']}, {sit['date']}", f"{b}: the commit and day it ran"))
    by = {}
    for b, sit in sittings.items():
        by.setdefault((sit["commit"], sit["date"]), []).append(b)
    order = sorted(by, key=lambda s: -len(by[s]))
    main = order[0]
    rows += [("commit", main[0], "the commit most benchmarks ran at"), ("date", main[1], "the day they ran")]
    others = "; ".join(f"{', '.join(by[s])} at {s[0]} ({s[1]})" for s in order[1:])
    rows.append(("sittings", f"{main[0]} ({main[1]})" + (f"; {others}" if others else ""),
                 "every sitting, with what ran in each but the first"))
    seen = {}
    for key, value, what in rows:
        seen[key] = (value, what)  # a rerun of one benchmark replaces its earlier figures
    return [(k, v, w) for k, (v, w) in seen.items()]


def measure(path, write_table):
    rows = rows_of(records(path))
    rows.append(("machine", machine(), "the machine the benchmarks ran on"))
    write_table("bench", rows, {"command": "docs/results/update.sh bench", "machine": machine(),
                                "python": platform.python_version()})


# ---------------------------------------------------------------- blocks ----------------

def block_versus(t, _table):
    rows = [f"babble side by side, {t['versus.runs']} runs each, alternating (before: {t['versus.before']}, "
            "after: target/release/babble)",
            f"{'workload':<16}{'before s':>10}{'after s':>10}{'fastest b':>11}{'fastest a':>11}{'after/before':>14}"]
    for w in ("paper", "goal-babbling", "cma-babbling", "ingest"):
        if f"versus.{w}.ratio" in t:
            v = lambda k: t[f"versus.{w}.{k}"]  # noqa: E731
            rows.append(f"{w:<16}{v('before_median_s'):>10}{v('after_median_s'):>10}{v('before_fastest_s'):>11}"
                        f"{v('after_fastest_s'):>11}{v('ratio'):>14}")
    rows.append(f"tables the same: {t['versus.tables_same']} ({t['versus.tables_bytes']} byte-identical)")
    return "```\n" + "\n".join(rows) + "\n```\n"


def block_soak(t, _table):
    rows = ["| commands | robot time at 5 Hz | rate | RSS at 10 % → 95 % | threads | RSS growth per command "
            "| tables per command | ratio | unanswered / failed |",
            "|---:|---:|---:|---|---|---:|---:|---:|---|"]
    sizes = sorted({int(k.split(".")[1]) for k in t if k.startswith("soak.")})
    for n in sizes:
        v = lambda k: t[f"soak.{n}.{k}"]  # noqa: E731
        ci = " (CI)" if n == 10000 else ""
        rows.append(f"| {v('commands')}{ci} | {v('robot_h')} h | {v('rate_hz')} Hz | {v('rss')} | {v('threads')} "
                    f"| {v('rss_per_command_b')} B | {v('tables_per_command_b')} B | {v('ratio')} "
                    f"| {v('unanswered_failed')} |")
    return "\n".join(rows) + "\n"


def clock(seconds):
    s = round(seconds)
    return f"{s // 3600}:{s % 3600 // 60:02}:{s % 60:02}"


def block_soak_output(t, _table):
    """What `BABBLE_SOAK_COMMANDS=50000 cargo test --release --bench ros_soak` printed."""
    v = lambda k: t[f"soak.50000.{k}"]  # noqa: E731
    lines = ["ROS soak: goal babbling over ROS against babble sim-arm --ros (sim node at 1 kHz):",
             f"  {v('commands').replace(' ', '')} commands in {v('wall_s')} s ({v('rate_hz')} Hz) = {v('robot_h')} h "
             "of robot time at the paper's 5 Hz",
             f"  {'wall s':>10} {'commands':>10} {'robot time':>12} {'RSS MB':>10} {'threads':>8}"]
    for at in ("first", "last"):
        lines.append(f"  {v(at + '.wall_s'):>10} {v(at + '.commands'):>10} {v(at + '.robot'):>12} "
                     f"{v(at + '.rss_mb'):>10} {v(at + '.threads'):>8}")
    lines.append(f"  RSS growth {v('rss_per_command_b')} B per command; the output tables hold "
                 f"{v('tables_per_command_b')} B per command ({v('tables_mb')} MB in all): ratio {v('ratio')}")
    lines.append(f"  threads: {v('first.threads')} at start, {v('last.threads')} at end, {v('threads_max')} at most; "
                 f"unanswered commands: {v('unanswered_failed').split(' / ')[0]}, "
                 f"failed: {v('unanswered_failed').split(' / ')[1]}")
    return "```\n" + "\n".join(lines) + "\n```\n"


def block_mujoco_loops(t, _table):
    rows = ["| loop | steps/s |", "|---|---:|",
            f"| babble's MujocoArm (the settle rule's checks included) | {t['mujoco.babble_steps_per_s']} |",
            f"| MuJoCo, Python `mj_step` loop | {t['mujoco.mj_step_steps_per_s']} |",
            f"| MuJoCo, `mujoco.rollout` (C++) | {t['mujoco.rollout_steps_per_s']} |"]
    return "\n".join(rows) + "\n"


def seconds(text):
    """A wall time as the GMM table shows it: two significant digits, at least 0.001."""
    v = float(text)
    if v >= 10:
        return f"{v:.0f}"
    if v >= 1:
        return f"{v:.1f}"
    return f"{v:.2g}" if v >= 0.01 else f"{v:.3f}"


def block_gmm(t, _table):
    """gmm/README.md's table: tests/peers/gmm_vs_sklearn.py's sets, as the script prints them."""
    rows = ["| data set | P sklearn / babble | mean ll sklearn / babble | sklearn s | babble 1 thread (×) "
            "| babble 2 threads (×) |", "|---|---|---|---|---|---|"]
    for s, label in (("n200", "mixture N = 200"), ("n1000", "mixture N = 1000"), ("n5000", "mixture N = 5000"),
                     ("qcma", "real Q_cma"), ("qx", "real Q_x̂")):
        if f"gmm.{s}.p" not in t:
            continue
        v = lambda k: t[f"gmm.{s}.{k}"]  # noqa: E731
        name = label if s.startswith("n") else f"{label}, N = {v('n')} (n_init {v('n_init')})"
        rows.append(f"| {name} | {v('p')} | {v('ll')} | {seconds(v('sklearn_s'))} | {seconds(v('babble_1t_s'))} "
                    f"({v('ratio_1t')}×) | {seconds(v('babble_2t_s'))} ({v('ratio_2t')}×) |")
    return "\n".join(rows) + "\n"


BLOCKS = {
    ("bench", "gmm"): block_gmm,
    ("bench", "versus"): block_versus,
    ("bench", "soak"): block_soak,
    ("bench", "soak-output"): block_soak_output,
    ("bench", "mujoco-loops"): block_mujoco_loops,
}
