"""Where a peer script leaves its figures for the docs (benches/results.rs's twin).

With BABBLE_RESULTS set (by docs/results/update.sh bench), record() appends one JSON
line, {"bench": ..., "fields": {...}}, to that file; docs/results/update.py measure
bench turns the lines into docs/results/bench.tsv, which the pages quote. Without it
nothing is written.
"""

import json
import os


def record(bench, **fields):
    path = os.environ.get("BABBLE_RESULTS")
    if not path:
        return
    with open(path, "a") as f:
        f.write(json.dumps({"bench": bench, "fields": fields}) + "\n")
