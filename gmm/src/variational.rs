//! Variational Bayesian Gaussian mixtures: the other reading of §V-B, where a prior
//! over the mixture's parameters is updated "by Bayes rule" into a posterior of the
//! same form. The updates, priors and lower bound are scikit-learn's
//! `BayesianGaussianMixture(covariance_type="full")` (Bishop, PRML §10.2, with its
//! stick-breaking weights), so the two compare directly (`tests/peers/vbgmm_vs_sklearn.py`):
//!
//! - priors: weights by a truncated Dirichlet process (or a symmetric Dirichlet) of
//!   concentration α₀ = 1/K unless given; means N(m₀, (β₀Λ)⁻¹) with m₀ the data's mean
//!   and β₀ = 1; precisions Wishart(W₀, ν₀) with W₀⁻¹ the data's covariance (N − 1) and
//!   ν₀ = d;
//! - the same k-means++ or random starts, `reg_covar` on each scatter, `n_init`
//!   restarts keeping the largest lower bound, convergence when the bound (a total over
//!   samples, as scikit-learn's) changes by less than `tol`.
//!
//! The fitted [`Gmm`] is the posterior's point estimate scikit-learn reports (`weights_`,
//! `means_`, `covariances_` = W_k⁻¹/ν_k): what draws are sampled from. Its
//! `log_likelihood` is that mixture's, not the variational bound; components the prior
//! pruned keep a tiny weight, and [`Fit::effective_components`] counts the rest.

use crate::em::{Fit, Gmm, GmmError, Scratch, checked_columns, initial_responsibilities, moments};
use crate::kernels::{self, Columns};
use crate::params::{GmmParams, WeightPrior};
use babble_seeds::StreamRng;

const LN_2PI: f64 = 1.837_877_066_409_345_3;

/// The digamma function ψ(x) for x > 0: the recurrence ψ(x) = ψ(x + 1) − 1/x up to
/// x ≥ 10, then the asymptotic series to x⁻¹² (its next term is below 1e-15 there).
pub fn digamma(mut x: f64) -> f64 {
    let mut shift = 0.0;
    while x < 10.0 {
        shift -= 1.0 / x;
        x += 1.0;
    }
    let f = 1.0 / (x * x);
    let tail = f
        * (1.0 / 12.0
            - f * (1.0 / 120.0 - f * (1.0 / 252.0 - f * (1.0 / 240.0 - f * (1.0 / 132.0 - f * 691.0 / 32760.0)))));
    shift + x.ln() - 0.5 / x - tail
}

fn ln_gamma(x: f64) -> f64 {
    libm::lgamma(x)
}

/// The conjugate priors, from the data as scikit-learn sets them by default.
struct Prior {
    alpha0: f64,
    beta0: f64,
    nu0: f64,
    /// d.
    m0: Vec<f64>,
    /// W₀⁻¹, d × d.
    w0_inv: Vec<f64>,
}

impl Prior {
    fn of(x: &[f64], n: usize, d: usize, params: &GmmParams) -> Prior {
        let mut m0 = vec![0.0; d];
        for row in x.chunks_exact(d) {
            for (m, v) in m0.iter_mut().zip(row) {
                *m += v;
            }
        }
        m0.iter_mut().for_each(|m| *m /= n as f64);
        // numpy's np.cov: the unbiased (N − 1) estimate.
        let mut w0_inv = vec![0.0; d * d];
        for row in x.chunks_exact(d) {
            for a in 0..d {
                for b in 0..=a {
                    w0_inv[a * d + b] += (row[a] - m0[a]) * (row[b] - m0[b]);
                }
            }
        }
        let denom = (n as f64 - 1.0).max(1.0);
        for a in 0..d {
            for b in 0..=a {
                let v = w0_inv[a * d + b] / denom;
                w0_inv[a * d + b] = v;
                w0_inv[b * d + a] = v;
            }
        }
        Prior { alpha0: params.weight_concentration(), beta0: 1.0, nu0: d as f64, m0, w0_inv }
    }
}

/// The variational posterior's parameters.
struct Posterior {
    /// Dirichlet process: the sticks' Beta(α1_k, α2_k); Dirichlet distribution: α_k in
    /// `alpha1`, `alpha2` empty.
    alpha1: Vec<f64>,
    alpha2: Vec<f64>,
    beta: Vec<f64>,
    nu: Vec<f64>,
    counts: Vec<f64>,
    /// Point estimate: expected weights, means m_k, covariances W_k⁻¹/ν_k.
    gmm: Gmm,
}

impl Posterior {
    fn m_step(
        x: &Columns,
        resp: &[f64],
        k: usize,
        prior: &Prior,
        params: &GmmParams,
        scratch: &mut Scratch,
    ) -> Result<Self, GmmError> {
        let d = x.d;
        let m = moments(x, resp, k, params.reg_covar(), scratch);
        let nk = m.counts;
        let (alpha1, alpha2): (Vec<f64>, Vec<f64>) = match params.weight_prior() {
            WeightPrior::DirichletDistribution => (nk.iter().map(|c| prior.alpha0 + c).collect(), Vec::new()),
            WeightPrior::DirichletProcess => {
                let mut after = vec![0.0; k];
                for j in (0..k.saturating_sub(1)).rev() {
                    after[j] = after[j + 1] + nk[j + 1];
                }
                (nk.iter().map(|c| 1.0 + c).collect(), after.iter().map(|a| prior.alpha0 + a).collect())
            }
        };
        let beta: Vec<f64> = nk.iter().map(|c| prior.beta0 + c).collect();
        let nu: Vec<f64> = nk.iter().map(|c| prior.nu0 + c).collect();
        let mut means = vec![0.0; k * d];
        let mut cov = vec![0.0; k * d * d];
        let mut diff = vec![0.0; d];
        for c in 0..k {
            let xk = &m.means[c * d..(c + 1) * d];
            for a in 0..d {
                means[c * d + a] = (prior.beta0 * prior.m0[a] + nk[c] * xk[a]) / beta[c];
                diff[a] = xk[a] - prior.m0[a];
            }
            let shrink = nk[c] * prior.beta0 / beta[c];
            let sk = &m.covariances[c * d * d..(c + 1) * d * d];
            for a in 0..d {
                for b in 0..d {
                    let w = prior.w0_inv[a * d + b] + nk[c] * sk[a * d + b] + shrink * diff[a] * diff[b];
                    cov[c * d * d + a * d + b] = w / nu[c];
                }
            }
        }
        let weights = expected_weights(&alpha1, &alpha2);
        let gmm = Gmm::from_parts(d, weights, means, cov)?;
        Ok(Posterior { alpha1, alpha2, beta, nu, counts: nk, gmm })
    }

    /// E[ln π_k]: the weights' part of every log-responsibility.
    fn expected_log_weights(&self) -> Vec<f64> {
        if self.alpha2.is_empty() {
            let total = digamma(self.alpha1.iter().sum());
            return self.alpha1.iter().map(|a| digamma(*a) - total).collect();
        }
        let mut out = Vec::with_capacity(self.alpha1.len());
        let mut earlier = 0.0;
        for (a1, a2) in self.alpha1.iter().zip(&self.alpha2) {
            let both = digamma(a1 + a2);
            out.push(digamma(*a1) - both + earlier);
            earlier += digamma(*a2) - both;
        }
        out
    }

    /// Responsibilities into `resp` (K rows of np, zero for the padding).
    fn e_step(&self, x: &Columns, resp: &mut [f64], lse: &mut [f64]) {
        let (d, k) = (x.d as f64, self.gmm.components());
        let log_w = self.expected_log_weights();
        let bases: Vec<f64> = (0..k)
            .map(|c| {
                let nu = self.nu[c];
                let log_lambda =
                    d * std::f64::consts::LN_2 + (0..x.d).map(|i| digamma(0.5 * (nu - i as f64))).sum::<f64>();
                log_w[c] - 0.5 * d * LN_2PI - self.gmm.half_log_det(c) - 0.5 * d * nu.ln()
                    + 0.5 * (log_lambda - d / self.beta[c])
            })
            .collect();
        self.gmm.log_probs_with_bases(x, &bases, resp);
        kernels::normalise(resp, k, x.np, lse);
        for row in resp.chunks_exact_mut(x.np) {
            row[x.n..].fill(0.0);
        }
    }

    /// The evidence lower bound, summed over samples, with `resp` the E-step's.
    fn lower_bound(&self, x: &Columns, resp: &[f64]) -> f64 {
        let d = x.d as f64;
        let entropy: f64 = resp
            .chunks_exact(x.np)
            .map(|row| row[..x.n].iter().filter(|&&r| r > 0.0).map(|r| r * r.ln()).sum::<f64>())
            .sum();
        let log_wishart: f64 = (0..self.gmm.components())
            .map(|c| {
                let nu = self.nu[c];
                let log_det_prec_chol = -self.gmm.half_log_det(c) - 0.5 * d * nu.ln();
                -(nu * log_det_prec_chol
                    + nu * d * 0.5 * std::f64::consts::LN_2
                    + (0..x.d).map(|i| ln_gamma(0.5 * (nu - i as f64))).sum::<f64>())
            })
            .sum();
        let log_norm_weight = if self.alpha2.is_empty() {
            ln_gamma(self.alpha1.iter().sum()) - self.alpha1.iter().map(|a| ln_gamma(*a)).sum::<f64>()
        } else {
            -self
                .alpha1
                .iter()
                .zip(&self.alpha2)
                .map(|(a, b)| ln_gamma(*a) + ln_gamma(*b) - ln_gamma(a + b))
                .sum::<f64>()
        };
        -entropy - log_wishart - log_norm_weight - 0.5 * d * self.beta.iter().map(|b| b.ln()).sum::<f64>()
    }
}

/// The posterior's expected weights (scikit-learn's `weights_`).
fn expected_weights(alpha1: &[f64], alpha2: &[f64]) -> Vec<f64> {
    let mut w: Vec<f64> = if alpha2.is_empty() {
        alpha1.to_vec()
    } else {
        let mut stick = 1.0;
        alpha1
            .iter()
            .zip(alpha2)
            .map(|(a, b)| {
                let here = stick * a / (a + b);
                stick *= b / (a + b);
                here
            })
            .collect()
    };
    let total: f64 = w.iter().sum();
    w.iter_mut().for_each(|v| *v /= total);
    w
}

/// Fit a variational mixture of (at most) `k` components to the `n` rows of `x`
/// (row-major, `d` columns). `lower_bound` and `history` are the variational bound.
pub fn fit_variational(
    x: &[f64],
    n: usize,
    d: usize,
    k: usize,
    params: &GmmParams,
    rng: &mut StreamRng,
) -> Result<Fit, GmmError> {
    let cols = checked_columns(x, n, d, k)?;
    let prior = Prior::of(x, n, d, params);
    let mut scratch = Scratch::default();
    let mut lse = vec![0.0; cols.np];
    let mut best: Option<Fit> = None;
    for _ in 0..params.n_init() {
        let mut resp = initial_responsibilities(&cols, k, params.init(), rng);
        let mut post = Posterior::m_step(&cols, &resp, k, &prior, params, &mut scratch)?;
        let (mut lower, mut converged, mut iterations, mut history) = (f64::NEG_INFINITY, false, 0, Vec::new());
        for it in 1..=params.max_iter() {
            let prev = lower;
            post.e_step(&cols, &mut resp, &mut lse);
            post = Posterior::m_step(&cols, &resp, k, &prior, params, &mut scratch)?;
            lower = post.lower_bound(&cols, &resp);
            history.push(lower);
            iterations = it;
            if (lower - prev).abs() < params.tol() {
                converged = true;
                break;
            }
        }
        let log_likelihood = post.gmm.score_columns(&cols).iter().sum::<f64>() / n as f64;
        let candidate = Fit {
            gmm: post.gmm,
            lower_bound: lower,
            log_likelihood,
            iterations,
            converged,
            history,
            counts: post.counts,
        };
        if best.as_ref().is_none_or(|b| candidate.lower_bound > b.lower_bound) {
            best = Some(candidate);
        }
    }
    Ok(best.expect("n_init ≥ 1"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{EmSettings, Method};
    use rand_distr::{Distribution, StandardNormal};

    fn vb(k: usize) -> GmmParams {
        EmSettings { components_max: k, method: Method::Variational, ..EmSettings::default() }.check().unwrap()
    }

    fn cluster(rng: &mut StreamRng, n: usize, mean: &[f64], sd: f64) -> Vec<f64> {
        (0..n)
            .flat_map(|_| {
                mean.iter()
                    .map(|m| m + sd * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, rng))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    #[test]
    fn digamma_has_its_known_values() {
        let euler = 0.577_215_664_901_532_9;
        assert!((digamma(1.0) + euler).abs() < 1e-14);
        assert!((digamma(0.5) + euler + 2.0 * std::f64::consts::LN_2).abs() < 1e-14);
        // ψ(x + 1) = ψ(x) + 1/x, across the series' switch at 10.
        for x in [0.01, 0.3, 2.5, 9.9, 10.0, 17.0, 1e4] {
            assert!((digamma(x + 1.0) - digamma(x) - 1.0 / x).abs() < 1e-12 * (1.0 + 1.0 / x), "{x}");
        }
    }

    /// One component has a closed-form posterior: N_k = N, m = x̄ (m₀ is the mean),
    /// W⁻¹ = W₀⁻¹ + N·S (+ reg), ν = d + N.
    #[test]
    fn one_component_is_the_conjugate_posterior() {
        let mut rng = babble_seeds::stream!(1, "vb-test");
        let (n, d) = (300, 3);
        let x = cluster(&mut rng, n, &[0.1, 0.2, 0.3], 0.05);
        let f = fit_variational(&x, n, d, 1, &vb(1), &mut rng).unwrap();
        let mean: Vec<f64> = (0..d).map(|j| (0..n).map(|i| x[i * d + j]).sum::<f64>() / n as f64).collect();
        for a in 0..d {
            assert!((f.gmm.means[a] - mean[a]).abs() < 1e-12);
            for b in 0..d {
                let s = (0..n).map(|i| (x[i * d + a] - mean[a]) * (x[i * d + b] - mean[b])).sum::<f64>();
                let reg = if a == b { 1e-6 } else { 0.0 };
                let want = (s / (n as f64 - 1.0) + s + n as f64 * reg) / (d + n) as f64;
                assert!((f.gmm.covariances[a * d + b] - want).abs() < 1e-12, "{a},{b}");
            }
        }
        assert!((f.gmm.weights[0] - 1.0).abs() < 1e-15 && f.effective_components() == 1);
    }

    #[test]
    fn the_bound_never_decreases_and_unused_components_are_pruned() {
        let mut rng = babble_seeds::stream!(2, "vb-test");
        let d = 4;
        let mut x = cluster(&mut rng, 150, &[0.1; 4], 0.01);
        x.extend(cluster(&mut rng, 150, &[0.3; 4], 0.01));
        for prior in [WeightPrior::DirichletProcess, WeightPrior::DirichletDistribution] {
            let params = EmSettings {
                components_max: 6,
                method: Method::Variational,
                weight_prior: prior,
                tol: 1e-9,
                max_iter: 500,
                ..EmSettings::default()
            }
            .check()
            .unwrap();
            let f = fit_variational(&x, 300, d, 6, &params, &mut rng).unwrap();
            for w in f.history.windows(2) {
                assert!(w[1] >= w[0] - 1e-7 * w[0].abs(), "{prior:?}: {} then {}", w[0], w[1]);
            }
            assert_eq!(f.effective_components(), 2, "{prior:?}: counts {:?}", f.counts);
            let big: Vec<f64> = f.gmm.weights.iter().copied().filter(|w| *w > 0.1).collect();
            // A pruned component keeps the responsibility its broad prior-sized covariance
            // and tiny weight give every sample: under one sample in all.
            assert!(big.len() == 2 && big.iter().all(|w| (w - 0.5).abs() < 0.02), "{prior:?}: {:?}", f.gmm.weights);
            assert!((f.gmm.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn too_few_samples_and_non_finite_data_are_errors() {
        let mut rng = babble_seeds::stream!(3, "vb-test");
        let x = cluster(&mut rng, 5, &[0.2; 3], 0.01);
        assert_eq!(
            fit_variational(&x, 5, 3, 10, &vb(10), &mut rng).unwrap_err(),
            GmmError::TooFewSamples { components: 10, samples: 5 }
        );
        let mut bad = x.clone();
        bad[4] = f64::INFINITY;
        assert_eq!(fit_variational(&bad, 5, 3, 2, &vb(2), &mut rng).unwrap_err(), GmmError::NotFinite { row: 1 });
    }
}
