"""babble's Gaussian-mixture sweep against scikit-learn's GaussianMixture.

Usage: python tests/peers/gmm_vs_sklearn.py path/to/babble [RUN_DIR] [--short]
Installs scikit-learn when missing. Data sets: 24-D three-component mixtures in
[0, 0.4] with N = 200, 1000, 5000, and (with RUN_DIR) the largest Q_x and Q_cma of a
run's cma-babbling stage. For each: P = 1..10, full covariances, sklearn single-threaded
against `babble gmm` with 1 and 2 threads (best of three runs each on the N = 200 and
1000 sets, where the speed targets apply; babble must give the same fits every run and on
either thread count); prints the chosen P, BIC per P, the chosen
fit's mean log-likelihood and the wall times with ratios. Exits non-zero when babble's
results disagree on a synthetic data set: a different chosen P, or a log-likelihood
more than 1e-3 below sklearn's. On a run's real Q_x/Q_cma the same comparison is
printed: there the larger P have more parameters than samples (24-D full covariances:
324 per component), EM's optimum depends on the k-means seeds, and the two libraries'
seeds differ; to show how much, each library's chosen P is also printed for seeds 1
and 2 (scikit-learn's own choice moves between seeds there). The speed targets (at N = 200 and 1000: 5x faster on one thread, 8x on two)
are printed as met or missed; speed is measured here, not asserted. --short (CI's
version, tests/run) leaves scikit-learn out on the run's Q_cma (the largest set, where
the comparison is printed, not asserted) and shows the seed-to-seed choice on the run's
Q_x only; babble still fits Q_cma on 1 and 2 threads, which must agree.
"""
import json
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
# Installs scikit-learn when missing, before it is imported below.
from mixtures import largest_goal, peer_args, synthetic, write  # noqa: E402
from results import record  # noqa: E402

import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from sklearn.mixture import GaussianMixture  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

babble, run_dir, short = peer_args()
P_MAX = 10


# Real local postures have a flat BIC beyond a few components, where single k-means
# initialisations land in different local optima; both sides restart 10 times there.
datasets = [(f"mixture N={n}", write(f"mixture_{n}", synthetic(n, n)), 1) for n in (200, 1000, 5000)]
if run_dir is not None:
    for table, label in (("q_local", "Q_x (run)"), ("q_cma", "Q_cma (run)")):
        biggest, x = largest_goal(run_dir / "cma-babbling" / f"{table}.parquet")
        datasets.append((f"{label} goal {biggest} N={len(x)}", write(f"{table}_{biggest}", x), 10))


def sklearn_sweep(x, n_init, repeats, seed=0):
    """The sweep's results and its best wall time over `repeats` runs."""
    best = float("inf")
    for _ in range(repeats):
        out = []
        with threadpool_limits(1):
            start = time.perf_counter()
            for p in range(1, P_MAX + 1):
                if p > len(x):
                    out.append(None)
                    continue
                g = GaussianMixture(p, covariance_type="full", random_state=seed, n_init=n_init).fit(x)
                out.append((g.bic(x), g.score(x)))
            best = min(best, time.perf_counter() - start)
    return out, best


def babble_sweep(path, threads, n_init, repeats, seed=0):
    """As sklearn_sweep; every repeat must give the same fits (babble is deterministic)."""
    best, first = float("inf"), None
    for _ in range(repeats):
        r = json.loads(subprocess.run([babble, "gmm", str(path), "--column", "q", "--components", f"1..{P_MAX}",
                                       "--n-init", str(n_init), "--threads", str(threads), "--seed", str(seed),
                                       "--json"],
                                      check=True, capture_output=True, text=True).stdout)
        if first is not None and r["fits"] != first["fits"]:
            sys.exit(f"{path}: babble gmm gave different fits on a rerun with {threads} threads")
        first = first or r
        best = min(best, r["seconds"])
    fits = {f["components"]: f for f in first["fits"]}
    return fits, first["chosen"], best


def best_p(sweep):
    """The lowest-BIC P of an sklearn sweep (None where P > N)."""
    return int(np.argmin([s[0] if s else np.inf for s in sweep])) + 1


failures, disagreements, speed = [], [], []
print(f"{'data set':<28} {'P sk':>4} {'P bb':>4} {'ll sklearn':>11} {'ll babble':>11} {'sklearn s':>9} "
      f"{'babble 1t':>9} {'x':>6} {'babble 2t':>9} {'x':>6}")
details = []
for label, path, n_init in datasets:
    x = pq.read_table(path).column("q").combine_chunks().flatten().to_numpy().reshape(-1, 24)
    # Best of three runs where the speed targets apply, so one slow run on a shared
    # machine does not decide the ratio; once elsewhere.
    repeats = 3 if label.startswith("mixture") and "N=5000" not in label else 1
    fits, chosen, b1 = babble_sweep(path, 1, n_init, repeats)
    fits2, chosen2, b2 = babble_sweep(path, 2, n_init, repeats)
    if fits2 != fits or chosen2 != chosen:
        failures.append(f"{label}: babble's fits differ between 1 and 2 threads")
    if short and not label.startswith("mixture") and len(x) > 1000:
        print(f"{label:<28} {'—':>4} {chosen:>4} {'—':>11} {'—':>11} {'—':>9} {b1:>9.3f} {'—':>6} {b2:>9.3f} {'—':>6}"
              "  (--short: scikit-learn not run)")
        continue
    sk, sk_s = sklearn_sweep(x, n_init, repeats)
    sk_bic = [s[0] if s else np.inf for s in sk]
    sk_p = best_p(sk)
    ll_sk, ll_bb = sk[sk_p - 1][1], fits[sk_p]["log_likelihood"]
    r1, r2 = sk_s / b1, sk_s / b2
    print(f"{label:<28} {sk_p:>4} {chosen:>4} {ll_sk:>11.5f} {ll_bb:>11.5f} {sk_s:>9.3f} {b1:>9.3f} {r1:>6.1f} {b2:>9.3f} {r2:>6.1f}")
    record("gmm", set=label, n=len(x), n_init=n_init, p_sklearn=sk_p, p_babble=chosen, ll_sklearn=ll_sk,
           ll_babble=ll_bb, sklearn_s=sk_s, babble_1t_s=b1, babble_2t_s=b2, ratio_1t=r1, ratio_2t=r2, short=short)
    details.append((label, sk_bic, [fits[p].get("bic", float("nan")) for p in range(1, P_MAX + 1)]))
    problems = failures if label.startswith("mixture") else disagreements
    if chosen != sk_p:
        problems.append(f"{label}: babble chose P = {chosen}, sklearn P = {sk_p}")
    if ll_bb < ll_sk - 1e-3:
        problems.append(f"{label}: log-likelihood {ll_bb:.5f} below sklearn's {ll_sk:.5f} at P = {sk_p}")
    if not label.startswith("mixture"):
        # How stable is the choice at all? Each library with two more seeds.
        sk_ps = [sk_p] + [best_p(sklearn_sweep(x, n_init, 1, seed)[0]) for seed in (1, 2)]
        bb_ps = [chosen] + [babble_sweep(path, 2, n_init, 1, seed)[1] for seed in (1, 2)]
        disagreements.append(f"{label}: chosen P with seeds 0, 1, 2: sklearn {sk_ps}, babble {bb_ps}")
    if label.startswith("mixture") and ("N=200" in label or "N=1000" in label):
        speed.append(f"{label}: {r1:.1f}x on one thread (target 5x: {'met' if r1 >= 5 else 'MISSED'}), "
                     f"{r2:.1f}x on two (target 8x: {'met' if r2 >= 8 else 'MISSED'})")
print("\nBIC per P (sklearn / babble):")
for label, a, b in details:
    print(f"  {label}")
    print("    " + "  ".join(f"P{p + 1}: {a[p]:.1f}/{b[p]:.1f}" for p in range(P_MAX)))
print("\nspeed against sklearn single-threaded:\n  " + "\n  ".join(speed))
if disagreements:
    print("on real local postures (different local optima, see the docstring):\n  " + "\n  ".join(disagreements))
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("babble's GMM sweep agrees with scikit-learn on every synthetic data set")
