//! Full-covariance Gaussian mixtures by EM, with scikit-learn's semantics
//! (`GaussianMixture(covariance_type="full")`) so results compare directly:
//! `reg_covar` added to every covariance's diagonal, k-means++ + Lloyd (or random
//! responsibilities) initialisation, `n_init` restarts keeping the best lower bound,
//! convergence when the mean log-likelihood changes by less than `tol`, `max_iter`.
//!
//! Numerics: each covariance is held by its Cholesky factor L (Σ = LLᵀ) and the
//! triangular precision factor U = L⁻¹; densities are
//! log N(x) = −½(d ln 2π + ‖Ux − Uμ‖²) − Σ ln L_ii, responsibilities by log-sum-exp.
//! The two O(N·d²) products per component and iteration — U applied to every sample
//! in the E-step, the weighted scatter in the M-step — are fused, triangular loops
//! over feature-major data ([`crate::kernels`]), whose bits do not depend on the
//! CPU's instruction set.

use rand::RngExt;
use rand_distr::{Distribution, StandardNormal};
use thiserror::Error;

use crate::kernels::{self, Columns};
use crate::kmeans::kmeans_labels;
use crate::params::{GmmParams, Init};
use babble_seeds::StreamRng;

#[derive(Debug, Error, PartialEq)]
pub enum GmmError {
    #[error("{components} components for {samples} samples: a mixture needs at least as many samples as components")]
    TooFewSamples { components: usize, samples: usize },
    #[error(
        "component {component}'s covariance is not positive definite (collapsed on too few samples); \
         decrease the number of components or increase reg_covar"
    )]
    IllDefined { component: usize },
    #[error("the data hold NaN or infinity at row {row}")]
    NotFinite { row: usize },
}

/// A fitted mixture.
#[derive(Debug, Clone, PartialEq)]
pub struct Gmm {
    pub d: usize,
    pub weights: Vec<f64>,
    /// P × d, row-major.
    pub means: Vec<f64>,
    /// P × d × d, row-major.
    pub covariances: Vec<f64>,
    /// Lower Cholesky factors of the covariances, P × d × d.
    chol: Vec<f64>,
    /// Their inverses U = L⁻¹ (lower triangular), P × dp × dp, zero-padded to the
    /// kernels' block size dp ≥ d.
    prec: Vec<f64>,
    dp: usize,
    /// Σ_i ln L_ii per component.
    half_log_det: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub gmm: Gmm,
    /// Mean log-likelihood at the last E-step (scikit-learn's `lower_bound_`).
    pub lower_bound: f64,
    /// Mean log-likelihood of the data under the final parameters (`score(X)`).
    pub log_likelihood: f64,
    pub iterations: usize,
    pub converged: bool,
    /// Lower bound after every iteration of the kept initialisation.
    pub history: Vec<f64>,
    /// Each component's expected number of samples N_k at the last M-step.
    pub counts: Vec<f64>,
}

impl Fit {
    /// Free parameters of a full-covariance mixture: P·d(d+1)/2 + P·d + P − 1.
    pub fn n_parameters(components: usize, d: usize) -> usize {
        components * d * (d + 1) / 2 + components * d + components - 1
    }

    pub fn bic(&self, n: usize) -> f64 {
        -2.0 * self.log_likelihood * n as f64
            + Self::n_parameters(self.gmm.weights.len(), self.gmm.d) as f64 * (n as f64).ln()
    }

    /// Components that hold at least one sample's responsibility (N_k ≥ 1): all of an
    /// EM fit's but a collapsed one, and the ones a variational fit did not prune.
    pub fn effective_components(&self) -> usize {
        self.counts.iter().filter(|&&c| c >= 1.0).count()
    }

    pub fn aic(&self, n: usize) -> f64 {
        -2.0 * self.log_likelihood * n as f64 + 2.0 * Self::n_parameters(self.gmm.weights.len(), self.gmm.d) as f64
    }
}

const LN_2PI: f64 = 1.837_877_066_409_345_3;

impl Gmm {
    pub fn components(&self) -> usize {
        self.weights.len()
    }

    pub(crate) fn from_parts(
        d: usize,
        weights: Vec<f64>,
        means: Vec<f64>,
        covariances: Vec<f64>,
    ) -> Result<Self, GmmError> {
        let p = weights.len();
        let dp = kernels::padded_dim(d);
        let mut chol = Vec::with_capacity(p * d * d);
        let mut prec = vec![0.0; p * dp * dp];
        let mut half_log_det = Vec::with_capacity(p);
        let (mut l, mut u) = (vec![0.0; d * d], vec![0.0; d * d]);
        for k in 0..p {
            if !kernels::cholesky(&covariances[k * d * d..(k + 1) * d * d], d, &mut l) {
                return Err(GmmError::IllDefined { component: k });
            }
            half_log_det.push((0..d).map(|i| l[i * d + i].ln()).sum());
            kernels::invert_lower(&l, d, &mut u);
            for a in 0..d {
                prec[k * dp * dp + a * dp..][..d].copy_from_slice(&u[a * d..(a + 1) * d]);
            }
            chol.extend_from_slice(&l);
        }
        Ok(Gmm { d, weights, means, covariances, chol, prec, dp, half_log_det })
    }

    /// ln w_k + ln N(x_i | μ_k, Σ_k) for every (padded) sample i and component k, into
    /// `out` (P rows of np).
    fn weighted_log_probs(&self, x: &Columns, out: &mut [f64]) {
        let d = self.d;
        let bases: Vec<f64> = (0..self.components())
            .map(|k| self.weights[k].ln() - 0.5 * d as f64 * LN_2PI - self.half_log_det[k])
            .collect();
        self.log_probs_with_bases(x, &bases, out);
    }

    /// bases_k − ½‖U_k(x_i − μ_k)‖² for every (padded) sample i and component k, into
    /// `out` (P rows of np): EM's and the variational E-step's shared O(N·d²) part.
    pub(crate) fn log_probs_with_bases(&self, x: &Columns, bases: &[f64], out: &mut [f64]) {
        let (d, dp, p) = (self.d, self.dp, self.components());
        let mut means = vec![0.0; p * dp];
        for k in 0..p {
            means[k * dp..k * dp + d].copy_from_slice(&self.means[k * d..(k + 1) * d]);
        }
        kernels::weighted_log_densities(x, &self.prec, &means, bases, out);
    }

    /// Σ_i ln L_ii of component k's covariance: half its log-determinant.
    pub(crate) fn half_log_det(&self, k: usize) -> f64 {
        self.half_log_det[k]
    }

    /// Responsibilities (P rows of np, zero for the padding) and the mean log-likelihood.
    fn e_step(&self, x: &Columns, resp: &mut [f64], lse: &mut [f64]) -> f64 {
        let (n, np) = (x.n, x.np);
        self.weighted_log_probs(x, resp);
        kernels::normalise(resp, self.components(), np, lse);
        for row in resp.chunks_exact_mut(np) {
            row[n..].fill(0.0);
        }
        lse[..n].iter().sum::<f64>() / n as f64
    }

    pub(crate) fn score_columns(&self, x: &Columns) -> Vec<f64> {
        let mut lp = vec![0.0; self.components() * x.np];
        let mut lse = vec![0.0; x.np];
        self.weighted_log_probs(x, &mut lp);
        kernels::normalise(&mut lp, self.components(), x.np, &mut lse);
        lse.truncate(x.n);
        lse
    }

    /// Per-sample log-likelihoods of the `n` rows of `x`.
    pub fn score_samples(&self, x: &[f64], n: usize) -> Vec<f64> {
        self.score_columns(&Columns::from_rows(x, n, self.d))
    }

    /// Mean log-likelihood.
    pub fn score(&self, x: &[f64], n: usize) -> f64 {
        self.score_samples(x, n).iter().sum::<f64>() / n as f64
    }

    /// `count` draws, each clamped into [lo, hi]; returns them (row-major) and, per
    /// draw, how many coordinates were clamped.
    pub fn sample(&self, count: usize, lo: f64, hi: f64, rng: &mut StreamRng) -> (Vec<f64>, Vec<u32>) {
        let d = self.d;
        let mut out = Vec::with_capacity(count * d);
        let mut clamps = Vec::with_capacity(count);
        let mut z = vec![0.0; d];
        for _ in 0..count {
            let u: f64 = rng.random_range(0.0..1.0);
            let mut k = 0;
            let mut acc = self.weights[0];
            while u >= acc && k + 1 < self.components() {
                k += 1;
                acc += self.weights[k];
            }
            for v in z.iter_mut() {
                *v = StandardNormal.sample(rng);
            }
            let l = &self.chol[k * d * d..(k + 1) * d * d];
            let mut clamped = 0;
            for i in 0..d {
                let v = self.means[k * d + i] + (0..=i).map(|j| l[i * d + j] * z[j]).sum::<f64>();
                let c = v.clamp(lo, hi);
                if c != v {
                    clamped += 1;
                }
                out.push(c);
            }
            clamps.push(clamped);
        }
        (out, clamps)
    }
}

/// A component's responsibilities below this fraction of its total are left out of
/// its scatter (Σ_k). Dropping them perturbs Σ_k by less than n·1e-30 relative (times
/// the dropped samples' squared Mahalanobis distance, which their tiny responsibility
/// bounds), far below double rounding; in 24-D mixtures they are most of the samples,
/// so the scatter, the M-step's O(N·d²) part, does a fraction of the dense work.
const NEGLIGIBLE: f64 = 1e-30;

/// Buffers the M-step reuses across iterations.
pub(crate) struct Scratch {
    /// The fraction of N_k below which a responsibility is left out of Σ_k.
    negligible: f64,
    kept: Vec<u32>,
    w: Vec<f64>,
}

impl Default for Scratch {
    fn default() -> Self {
        Scratch { negligible: NEGLIGIBLE, kept: Vec::new(), w: Vec::new() }
    }
}

/// A component's weighted moments: N_k, the weighted mean x̄_k and scatter S_k + reg·I.
pub(crate) struct Moments {
    pub counts: Vec<f64>,
    /// P × d.
    pub means: Vec<f64>,
    /// P × d × d.
    pub covariances: Vec<f64>,
}

/// M-step from responsibilities (P rows of np, zero for the padding).
fn m_step(x: &Columns, resp: &[f64], p: usize, reg: f64, scratch: &mut Scratch) -> Result<(Gmm, Vec<f64>), GmmError> {
    let m = moments(x, resp, p, reg, scratch);
    let weights = m.counts.iter().map(|v| v / x.n as f64).collect();
    Ok((Gmm::from_parts(x.d, weights, m.means, m.covariances)?, m.counts))
}

/// The responsibilities' weighted moments (scikit-learn's `_estimate_gaussian_parameters`).
pub(crate) fn moments(x: &Columns, resp: &[f64], p: usize, reg: f64, scratch: &mut Scratch) -> Moments {
    let (d, dp) = (x.d, x.dp);
    let mut nk = vec![0.0; p];
    let mut means = vec![0.0; p * d];
    let mut cov = vec![0.0; p * d * d];
    let mut sums = vec![0.0; p * dp];
    let mut scatter = vec![0.0; dp * dp];
    kernels::weighted_sums(x, resp, &mut nk, &mut sums);
    for (k, r) in resp.chunks_exact(x.np).enumerate() {
        nk[k] += 10.0 * f64::EPSILON;
        let mu = &mut sums[k * dp..(k + 1) * dp];
        for s in mu.iter_mut() {
            *s /= nk[k];
        }
        means[k * d..(k + 1) * d].copy_from_slice(&mu[..d]);
        let cutoff = scratch.negligible * nk[k];
        scratch.kept.clear();
        scratch.kept.extend((0..x.n as u32).filter(|&i| r[i as usize] >= cutoff));
        // Σ = Σ_i r_i (x_i − μ)(x_i − μ)ᵀ / N_k + reg·I, from the lower triangle.
        kernels::weighted_scatter(x, r, &scratch.kept, mu, &mut scatter, &mut scratch.w);
        let c = &mut cov[k * d * d..(k + 1) * d * d];
        for a in 0..d {
            for b in 0..=a {
                let v = scatter[a * dp + b] / nk[k] + if a == b { reg } else { 0.0 };
                c[a * d + b] = v;
                c[b * d + a] = v;
            }
        }
    }
    Moments { counts: nk, means, covariances: cov }
}

/// The responsibilities a restart begins from (P rows of np, zero for the padding).
pub(crate) fn initial_responsibilities(cols: &Columns, p: usize, init: Init, rng: &mut StreamRng) -> Vec<f64> {
    let (n, np) = (cols.n, cols.np);
    let mut resp = vec![0.0; p * np];
    match init {
        Init::Kmeans => {
            for (i, l) in kmeans_labels(cols, p, rng).into_iter().enumerate() {
                resp[l * np + i] = 1.0;
            }
        }
        Init::Random => {
            let mut row = vec![0.0; p];
            for i in 0..n {
                for v in row.iter_mut() {
                    *v = rng.random_range(0.0..1.0);
                }
                let s: f64 = row.iter().sum();
                for (k, v) in row.iter().enumerate() {
                    resp[k * np + i] = v / s;
                }
            }
        }
    }
    resp
}

/// The data as the kernels read them, refused when a mixture of `p` cannot be fitted.
pub(crate) fn checked_columns(x: &[f64], n: usize, d: usize, p: usize) -> Result<Columns, GmmError> {
    if n < p || p == 0 {
        return Err(GmmError::TooFewSamples { components: p, samples: n });
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(GmmError::NotFinite { row: i / d });
    }
    Ok(Columns::from_rows(x, n, d))
}

/// Fit a mixture of `p` components to the `n` rows of `x` (row-major, `d` columns).
pub fn fit(x: &[f64], n: usize, d: usize, p: usize, params: &GmmParams, rng: &mut StreamRng) -> Result<Fit, GmmError> {
    let cols = checked_columns(x, n, d, p)?;
    let np = cols.np;
    let mut best: Option<Fit> = None;
    let mut lse = vec![0.0; np];
    let mut scratch = Scratch::default();
    for _ in 0..params.n_init() {
        let mut resp = initial_responsibilities(&cols, p, params.init(), rng);
        let (mut gmm, mut counts) = m_step(&cols, &resp, p, params.reg_covar(), &mut scratch)?;
        let mut lower = f64::NEG_INFINITY;
        let mut converged = false;
        let mut iterations = 0;
        let mut history = Vec::new();
        for it in 1..=params.max_iter() {
            let prev = lower;
            lower = gmm.e_step(&cols, &mut resp, &mut lse);
            (gmm, counts) = m_step(&cols, &resp, p, params.reg_covar(), &mut scratch)?;
            history.push(lower);
            iterations = it;
            if (lower - prev).abs() < params.tol() {
                converged = true;
                break;
            }
        }
        let log_likelihood = gmm.score_columns(&cols).iter().sum::<f64>() / n as f64;
        let candidate = Fit { gmm, lower_bound: lower, log_likelihood, iterations, converged, history, counts };
        if best.as_ref().is_none_or(|b| candidate.lower_bound > b.lower_bound) {
            best = Some(candidate);
        }
    }
    Ok(best.expect("n_init ≥ 1"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::EmSettings;

    fn gaussian_data(rng: &mut StreamRng, n: usize, mean: &[f64], sd: f64) -> Vec<f64> {
        let mut out = Vec::new();
        for _ in 0..n {
            for m in mean {
                let z: f64 = StandardNormal.sample(rng);
                out.push(m + sd * z);
            }
        }
        out
    }

    #[test]
    fn one_component_is_the_mle_plus_reg_covar() {
        let mut rng = babble_seeds::stream!(1, "gmm-test");
        let (n, d) = (500, 3);
        let x = gaussian_data(&mut rng, n, &[0.1, 0.2, 0.3], 0.05);
        let f = fit(&x, n, d, 1, &GmmParams::default(), &mut rng).unwrap();
        for j in 0..d {
            let m = (0..n).map(|i| x[i * d + j]).sum::<f64>() / n as f64;
            assert!((f.gmm.means[j] - m).abs() < 1e-12);
            for k in 0..d {
                let mk = (0..n).map(|i| x[i * d + k]).sum::<f64>() / n as f64;
                let c = (0..n).map(|i| (x[i * d + j] - m) * (x[i * d + k] - mk)).sum::<f64>() / n as f64;
                let want = c + if j == k { 1e-6 } else { 0.0 };
                assert!((f.gmm.covariances[j * d + k] - want).abs() < 1e-12, "{j},{k}");
            }
        }
        assert!((f.gmm.weights[0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn two_far_clusters_are_recovered_and_bic_prefers_two() {
        let mut rng = babble_seeds::stream!(2, "gmm-test");
        let (n, d) = (300, 4);
        let mut x = gaussian_data(&mut rng, n / 2, &[0.1; 4], 0.01);
        x.extend(gaussian_data(&mut rng, n / 2, &[0.3; 4], 0.01));
        let fits: Vec<Fit> = (1..=4).map(|p| fit(&x, n, d, p, &GmmParams::default(), &mut rng).unwrap()).collect();
        let bics: Vec<f64> = fits.iter().map(|f| f.bic(n)).collect();
        let best = (0..4).min_by(|&a, &b| bics[a].total_cmp(&bics[b])).unwrap();
        assert_eq!(best + 1, 2, "BIC {bics:?}");
        let two = &fits[1].gmm;
        let mut centres: Vec<f64> = (0..2).map(|k| two.means[k * d]).collect();
        centres.sort_by(f64::total_cmp);
        assert!((centres[0] - 0.1).abs() < 0.005 && (centres[1] - 0.3).abs() < 0.005, "{centres:?}");
        assert!((two.weights[0] - 0.5).abs() < 1e-9);
    }

    #[test]
    fn leaving_out_negligible_responsibilities_changes_nothing_measurable() {
        let mut rng = babble_seeds::stream!(6, "gmm-test");
        let (n, d) = (600, 24);
        let mut x = gaussian_data(&mut rng, 200, &[0.1; 24], 0.01);
        x.extend(gaussian_data(&mut rng, 200, &[0.2; 24], 0.02));
        x.extend(gaussian_data(&mut rng, 200, &[0.3; 24], 0.005));
        let cols = Columns::from_rows(&x, n, d);
        // Responsibilities from a three-component fit: most are far below 1e-30·N_k.
        let f = fit(&x, n, d, 3, &GmmParams::default(), &mut rng).unwrap();
        let (mut resp, mut lse) = (vec![0.0; 3 * cols.np], vec![0.0; cols.np]);
        f.gmm.e_step(&cols, &mut resp, &mut lse);
        let tiny = resp.iter().filter(|&&r| r > 0.0 && r < 1e-30).count();
        assert!(tiny > 300, "only {tiny} negligible responsibilities: the test shows nothing");
        let sparse = m_step(&cols, &resp, 3, 1e-6, &mut Scratch::default()).unwrap().0;
        let dense = m_step(&cols, &resp, 3, 1e-6, &mut Scratch { negligible: 0.0, ..Scratch::default() }).unwrap().0;
        assert_eq!(sparse.means, dense.means, "the means use every sample either way");
        for (a, b) in sparse.covariances.iter().zip(&dense.covariances) {
            assert!((a - b).abs() <= 1e-15 * b.abs().max(1e-6), "{a} against {b}");
        }
    }

    #[test]
    fn parameter_count_matches_scikit_learn() {
        assert_eq!(Fit::n_parameters(2, 5), 41);
        assert_eq!(Fit::n_parameters(1, 24), 324);
    }

    #[test]
    fn lower_bound_never_decreases() {
        let mut rng = babble_seeds::stream!(3, "gmm-test");
        let (n, d) = (400, 5);
        let mut x = gaussian_data(&mut rng, 200, &[0.1, 0.2, 0.1, 0.3, 0.2], 0.03);
        x.extend(gaussian_data(&mut rng, 200, &[0.15, 0.25, 0.2, 0.2, 0.25], 0.04));
        let params =
            EmSettings { tol: 1e-12, max_iter: 200, init: Init::Random, ..EmSettings::default() }.check().unwrap();
        let f = fit(&x, n, d, 3, &params, &mut rng).unwrap();
        for w in f.history.windows(2) {
            assert!(w[1] >= w[0] - 1e-10, "{} then {}", w[0], w[1]);
        }
        assert!(f.history.len() > 3);
    }

    #[test]
    fn fewer_samples_than_dimensions_is_regularised_and_too_many_components_an_error() {
        let mut rng = babble_seeds::stream!(4, "gmm-test");
        let (n, d) = (10, 24);
        let x = gaussian_data(&mut rng, n, &[0.2; 24], 0.02);
        let f = fit(&x, n, d, 1, &GmmParams::default(), &mut rng).unwrap();
        assert!(f.log_likelihood.is_finite());
        assert_eq!(
            fit(&x, n, d, 11, &GmmParams::default(), &mut rng).unwrap_err(),
            GmmError::TooFewSamples { components: 11, samples: 10 }
        );
        let mut bad = x.clone();
        bad[30] = f64::NAN;
        assert_eq!(fit(&bad, n, d, 1, &GmmParams::default(), &mut rng).unwrap_err(), GmmError::NotFinite { row: 1 });
    }

    #[test]
    fn samples_are_clamped_and_counted() {
        let mut rng = babble_seeds::stream!(5, "gmm-test");
        let (n, d) = (200, 2);
        let x = gaussian_data(&mut rng, n, &[0.0, 0.2], 0.05);
        let f = fit(&x, n, d, 1, &GmmParams::default(), &mut rng).unwrap();
        let (s, per_draw) = f.gmm.sample(1000, 0.0, 0.4, &mut rng);
        assert!(s.iter().all(|v| (0.0..=0.4).contains(v)));
        let clamps: u32 = per_draw.iter().sum();
        assert!(clamps > 300 && clamps < 700, "{clamps}");
    }
}
