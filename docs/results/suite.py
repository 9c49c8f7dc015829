"""docs/results/suite.tsv: the test suite's step times, one column per clean-clone run.

    python3 docs/results/update.py measure suite LOG COMMIT "NOTE"

LOG is the output of `CI=true .ci/run` on a fresh clone of COMMIT; its closing "step
times (wall, s)" block, written by tests/run, is added to the table as a column (a
second run of one commit replaces the first, in its place). The logs themselves are not kept, so the
table is where those runs' times live. Standard library only, as update.py's check.
"""
import re

STEP = re.compile(r"^\s*(\d+)  (.+)$")


def parse(log):
    """The last step-times block of a tests/run log: [(label, seconds)], its total and
    whether every check passed."""
    text = open(log, errors="replace").read()
    at = text.rfind("step times (wall, s):")
    if at < 0:
        raise SystemExit(f"{log}: no 'step times (wall, s):' block (is it tests/run's output?)")
    steps, total = [], None
    for line in text[at:].splitlines()[1:]:
        m = STEP.match(line)
        if not m:
            break
        seconds, label = int(m.group(1)), m.group(2)
        if label == "in all":
            total = seconds
            break
        steps.append((label, seconds))
    if total is None or not steps:
        raise SystemExit(f"{log}: its step-times block has no steps or no 'in all' line")
    return steps, total, "all checks passed" in text


def runs_of(table):
    """The stored runs, in the table's order: [{commit, note, passed, total, steps}]."""
    runs, i = [], 0
    while table and f"run.{i}.commit" in table:
        steps, k = [], 0
        while f"run.{i}.step.{k}.label" in table:
            steps.append((table[f"run.{i}.step.{k}.label"], int(table[f"run.{i}.step.{k}.s"])))
            k += 1
        runs.append({"commit": table[f"run.{i}.commit"], "note": table[f"run.{i}.note"],
                     "passed": table[f"run.{i}.passed"] == "passed", "total": int(table[f"run.{i}.total_s"]),
                     "steps": steps})
        i += 1
    return runs


def measure(log, commit, note, load, write_table):
    steps, total, passed = parse(log)
    run = {"commit": commit, "note": note, "passed": passed, "total": total, "steps": steps}
    runs = runs_of(load("suite"))
    at = next((i for i, r in enumerate(runs) if r["commit"] == commit), None)
    if at is None:
        runs.append(run)
    else:
        runs[at] = run
    rows = []
    for i, r in enumerate(runs):
        rows += [(f"run.{i}.commit", r["commit"], "the commit of a clean-clone `CI=true .ci/run`"),
                 (f"run.{i}.note", r["note"], "what that run measured besides the suite"),
                 (f"run.{i}.passed", "passed" if r["passed"] else "failed", "whether every check passed"),
                 (f"run.{i}.total_s", str(r["total"]), "the whole run (s)"),
                 (f"run.{i}.total_min", f"{r['total'] / 60:.1f}", "the same (min)")]
        for k, (label, seconds) in enumerate(r["steps"]):
            rows += [(f"run.{i}.step.{k}.label", label, "a step of tests/run"),
                     (f"run.{i}.step.{k}.s", str(seconds), "its wall time (s)")]
    rows.append(("last.total_min", f"{runs[-1]['total'] / 60:.1f}", "the newest run (min)"))
    rows.append(("last.commit", runs[-1]["commit"], "the newest run's commit"))
    write_table("suite", rows, {"command": "docs/results/update.py measure suite LOG COMMIT NOTE",
                                "runs": [r["commit"] for r in runs]})


def block_steps(t, _table):
    runs = runs_of(t)
    labels = []
    for r in reversed(runs):  # the newest run's steps first, in its order
        labels += [label for label, _ in r["steps"] if label not in labels]
    rows = ["| step | " + " | ".join(f"{r['commit']} (s)" for r in runs) + " |",
            "|---|" + "---:|" * len(runs)]
    for label in labels:
        cells = [str(dict(r["steps"]).get(label, "—")) for r in runs]
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    rows.append("| **in all** | " + " | ".join(
        f"**{r['total']} ({r['total'] / 60:.1f} min), {'passed' if r['passed'] else 'failed'}**" for r in runs) + " |")
    notes = [f"- {r['commit']}: {r['note']}" for r in runs if r["note"]]
    return "\n".join(rows) + "\n\n" + "\n".join(notes) + "\n"


BLOCKS = {("suite", "steps"): block_steps}
