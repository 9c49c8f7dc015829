//! k-means++ seeding and Lloyd iterations, as scikit-learn's `KMeans(n_init=1)` that
//! `GaussianMixture(init_params="kmeans")` uses to initialise: greedy k-means++ with
//! 2 + ⌊ln k⌋ candidates per centre, then Lloyd until the centres move less than
//! tol·mean(var(X)) (squared), at most 300 iterations.

use rand::RngExt;

use crate::kernels::{Columns, nearest, sq_dists};
use babble_seeds::StreamRng;

/// Cluster labels of the `n` samples of `x` into `k` clusters.
pub fn kmeans_labels(x: &Columns, k: usize, rng: &mut StreamRng) -> Vec<usize> {
    let (n, d, dp, np) = (x.n, x.d, x.dp, x.np);
    let point = |i: usize| -> Vec<f64> { (0..dp).map(|b| x.data[b * np + i]).collect() };
    // k-means++ (greedy): each new centre is the best of a few D²-weighted candidates.
    let mut centres = point(rng.random_range(0..n));
    let mut dist = vec![0.0; np];
    sq_dists(x, &centres, 1, &mut dist);
    let mut closest = dist[..n].to_vec();
    let trials = 2 + (k as f64).ln().floor() as usize;
    for _ in 1..k {
        let total: f64 = closest.iter().sum();
        let picks: Vec<usize> = (0..trials)
            .map(|_| {
                if total > 0.0 {
                    let mut r = rng.random_range(0.0..total);
                    for (i, c) in closest.iter().enumerate() {
                        if r < *c {
                            return i;
                        }
                        r -= c;
                    }
                    n - 1
                } else {
                    rng.random_range(0..n)
                }
            })
            .collect();
        // All the candidates' distances in one pass over the data.
        let candidates: Vec<f64> = picks.iter().flat_map(|&i| point(i)).collect();
        let mut dists = vec![0.0; trials * np];
        sq_dists(x, &candidates, trials, &mut dists);
        let mut best: Option<(f64, usize)> = None;
        for t in 0..trials {
            let potential: f64 = closest.iter().zip(&dists[t * np..]).map(|(c, v)| c.min(*v)).sum();
            if best.is_none_or(|b| potential < b.0) {
                best = Some((potential, t));
            }
        }
        let (_, t) = best.expect("at least one trial");
        for (c, v) in closest.iter_mut().zip(&dists[t * np..]) {
            *c = c.min(*v);
        }
        centres.extend_from_slice(&candidates[t * dp..(t + 1) * dp]);
    }
    // Lloyd.
    let mean_var = (0..d)
        .map(|b| {
            let row = &x.row(b)[..n];
            let m = row.iter().sum::<f64>() / n as f64;
            row.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n as f64
        })
        .sum::<f64>()
        / d as f64;
    let tol = 1e-4 * mean_var;
    let mut labels = vec![0usize; np];
    let mut sums = vec![0.0; k * dp];
    let mut counts = vec![0usize; k];
    for _ in 0..300 {
        nearest(x, &centres, k, &mut labels, &mut dist);
        sums.fill(0.0);
        counts.fill(0);
        for &l in &labels[..n] {
            counts[l] += 1;
        }
        for b in 0..d {
            for (&l, v) in labels[..n].iter().zip(x.row(b)) {
                sums[l * dp + b] += v;
            }
        }
        let mut shift = 0.0;
        for c in 0..k {
            if counts[c] == 0 {
                continue; // an empty cluster keeps its centre
            }
            for b in 0..d {
                let new = sums[c * dp + b] / counts[c] as f64;
                shift += (new - centres[c * dp + b]).powi(2);
                centres[c * dp + b] = new;
            }
        }
        if shift <= tol {
            break;
        }
    }
    nearest(x, &centres, k, &mut labels, &mut dist);
    labels.truncate(n);
    labels
}
