"""babble's variational mixture against scikit-learn's BayesianGaussianMixture.

Usage: python tests/peers/vbgmm_vs_sklearn.py path/to/babble [RUN_DIR] [--short]
Installs scikit-learn when missing. The same 24-D three-component mixtures as
gmm_vs_sklearn.py (N = 200, 1000, 5000) and, with RUN_DIR, the largest Q_x and Q_cma of
a run's cma-babbling stage. Each is fitted with K = 10 components, full covariances and
both weight priors (a Dirichlet process, scikit-learn's default, and a Dirichlet
distribution), scikit-learn single-threaded against `babble gmm --method variational`.
Printed per data set and prior: the effective components (N_k >= 1 sample), the
variational lower bound (a total over samples, as both report it), the mean
log-likelihood of the posterior's point mixture (weights_, means_, covariances_: what
babble samples from), the iterations and the wall times with the ratio.

With K = 1 the posterior has one answer whatever the start, so there the two must agree
(bound and log-likelihood to 1e-9 relative): that checks every update and every term
of the bound. With K = 10 they start from different k-means seeds and reach different
optima (24-D components of a few dozen samples each: neither prior prunes them here,
and neither library does better on every set), so those rows are printed, not
asserted. Exits non-zero when a K = 1 fit disagrees or babble's fits differ between
1 and 2 threads. --short (tests/run) runs N = 200 and 1000 and the run's Q_x only.
"""
import json
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
# Installs scikit-learn when missing, before it is imported below.
from mixtures import largest_goal, peer_args, synthetic, write  # noqa: E402

import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from scipy.special import logsumexp  # noqa: E402
from scipy.stats import multivariate_normal  # noqa: E402
from sklearn.mixture import BayesianGaussianMixture  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

babble, run_dir, short = peer_args()
K = 10
PRIORS = {"dirichlet-process": "dirichlet_process", "dirichlet-distribution": "dirichlet_distribution"}

sizes = (200, 1000) if short else (200, 1000, 5000)
datasets = [(f"mixture N={n}", write(f"vb_mixture_{n}", synthetic(n, n))) for n in sizes]
if run_dir is not None:
    for table, label in (("q_local", "Q_x (run)"),) + (() if short else (("q_cma", "Q_cma (run)"),)):
        goal, x = largest_goal(run_dir / "cma-babbling" / f"{table}.parquet")
        datasets.append((f"{label} goal {goal} N={len(x)}", write(f"vb_{table}_{goal}", x)))


def point_ll(x, weights, means, covariances):
    """Mean log-likelihood of the point mixture."""
    logs = [np.log(w) + multivariate_normal(m, c, allow_singular=True).logpdf(x)
            for w, m, c in zip(weights, means, covariances)]
    return float(np.mean(logsumexp(np.vstack(logs), axis=0)))


def sk_fit(x, prior, k=K):
    with threadpool_limits(1):
        start = time.perf_counter()
        g = BayesianGaussianMixture(n_components=k, covariance_type="full", weight_concentration_prior_type=prior,
                                    random_state=0).fit(x)
        seconds = time.perf_counter() - start
    counts = g.predict_proba(x).sum(axis=0)
    return {"effective": int((counts >= 1.0).sum()), "bound": float(g.lower_bound_),
            "ll": point_ll(x, g.weights_, g.means_, g.covariances_), "iterations": int(g.n_iter_),
            "converged": bool(g.converged_), "seconds": seconds}


def bb_fit(path, prior, threads, k=K):
    r = json.loads(subprocess.run([babble, "gmm", str(path), "--column", "q", "--components", str(k), "--method",
                                   "variational", "--weight-prior", prior, "--threads", str(threads), "--json"],
                                  check=True, capture_output=True, text=True).stdout)
    f = r["fits"][0]
    return {"effective": f["effective_components"], "bound": f["lower_bound"], "ll": f["log_likelihood"],
            "iterations": f["iterations"], "converged": f["converged"], "seconds": r["seconds"], "fit": f}


failures, notes = [], []
print(f"{'data set':<28} {'K':>2} {'prior':<23} {'eff sk/bb':>9} {'bound/N sk':>11} {'bound/N bb':>11} {'ll sk':>9} "
      f"{'ll bb':>9} {'it sk/bb':>9} {'sk s':>7} {'bb s':>7} {'x':>6}")
for label, path in datasets:
    x = pq.read_table(path).column("q").combine_chunks().flatten().to_numpy().reshape(-1, 24)
    n = len(x)
    for (ours, theirs), k in [(p, k) for p in PRIORS.items() for k in (1, K)]:
        sk = sk_fit(x, theirs, k)
        bb = bb_fit(path, ours, 1, k)
        if bb_fit(path, ours, 2, k)["fit"] != bb["fit"]:
            failures.append(f"{label} {ours}: babble's fits differ between 1 and 2 threads")
        print(f"{label:<28} {k:>2} {ours:<23} {sk['effective']:>4}/{bb['effective']:<4} {sk['bound'] / n:>11.4f} "
              f"{bb['bound'] / n:>11.4f} {sk['ll']:>9.4f} {bb['ll']:>9.4f} {sk['iterations']:>4}/{bb['iterations']:<4} "
              f"{sk['seconds']:>7.3f} {bb['seconds']:>7.3f} {sk['seconds'] / bb['seconds']:>6.1f}")
        if k == 1:
            for what in ("bound", "ll"):
                if abs(bb[what] - sk[what]) > 1e-9 * abs(sk[what]):
                    failures.append(f"{label} K=1 {ours}: {what} {bb[what]!r} against sklearn's {sk[what]!r}")
        elif bb["bound"] < sk["bound"]:
            notes.append(f"{label} {ours}: bound/N {bb['bound'] / n:.4f} below sklearn's {sk['bound'] / n:.4f}")
if notes:
    print(f"K = {K}, where babble's optimum is below scikit-learn's (other k-means seeds):\n  " + "\n  ".join(notes))
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("babble's variational mixture agrees with scikit-learn on every synthetic data set")
