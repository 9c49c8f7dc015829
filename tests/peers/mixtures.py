"""What the mixture peers (gmm_vs_sklearn.py, vbgmm_vs_sklearn.py) share: scikit-learn
installed when missing, their arguments, and their data sets."""
import subprocess
import sys
import tempfile
from pathlib import Path

try:
    import sklearn  # noqa: F401
except ImportError:
    subprocess.check_call([sys.executable, "-m", "pip", "install", "--quiet", "scikit-learn"])
import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

_tmp = Path(tempfile.mkdtemp(prefix="babble-gmm-peer-"))


def write(name, x):
    """`x` as a Parquet table with one FixedSizeList posture column `q`; its path."""
    path = _tmp / f"{name}.parquet"
    flat = pa.array(x.reshape(-1), type=pa.float64())
    col = pa.FixedSizeListArray.from_arrays(flat, x.shape[1])
    pq.write_table(pa.table({"q": col}), path)
    return path


def synthetic(n, seed):
    """A 24-D three-component mixture in [0, 0.4] (MPa), N = n."""
    rng = np.random.default_rng(seed)
    d, k = 24, 3
    means = rng.uniform(0.1, 0.3, size=(k, d))
    x = []
    for i in range(n):
        c = i % k
        a = rng.normal(0, 0.02, size=(d, d)) / np.sqrt(d)
        x.append(rng.multivariate_normal(means[c], a @ a.T + 1e-4 * np.eye(d)))
    return np.clip(np.array(x), 0.0, 0.4)


def largest_goal(path):
    """The goal with the most postures in a posture table (goal, q): (goal, its rows)."""
    t = pq.read_table(path).to_pydict()
    goals = np.array(t["goal"])
    biggest = max(set(goals.tolist()), key=lambda g: int((goals == g).sum()))
    return biggest, np.array([q for q, g in zip(t["q"], goals) if g == biggest])


def peer_args():
    """`BABBLE [RUN_DIR] [--short]`: (babble, run_dir or None, short)."""
    args = [a for a in sys.argv[1:] if a != "--short"]
    if not args:
        sys.exit(f"usage: {sys.argv[0]} path/to/babble [RUN_DIR] [--short]")
    return args[0], (Path(args[1]) if len(args) > 1 else None), len(args) < len(sys.argv) - 1
