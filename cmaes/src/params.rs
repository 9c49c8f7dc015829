//! Strategy parameters as pycma 4.x sets them by default (Hansen 2016, arXiv:1604.00772,
//! with pycma's constants where they differ; see `/stages/cma-babbling/README.md`).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StrategyParams {
    pub n: usize,
    pub lambda: usize,
    pub mu: usize,
    /// λ weights: positive for the μ best (summing to 1), negative for the rest (active CMA).
    pub weights: Vec<f64>,
    pub mueff: f64,
    pub cs: f64,
    pub damps: f64,
    pub cc: f64,
    pub c1: f64,
    pub cmu: f64,
    /// E‖N(0, I)‖.
    pub chi_n: f64,
}

impl StrategyParams {
    pub fn default_lambda(n: usize) -> usize {
        4 + (3.0 * (n as f64).ln()).floor() as usize
    }

    pub fn new(n: usize, lambda: Option<usize>) -> Self {
        let nf = n as f64;
        let lambda = lambda.unwrap_or_else(|| Self::default_lambda(n)).max(2);
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=lambda).map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln()).collect();
        let pos_sum: f64 = raw.iter().filter(|w| **w > 0.0).sum();
        let pos_sq: f64 = raw.iter().filter(|w| **w > 0.0).map(|w| w * w).sum();
        let mueff = pos_sum * pos_sum / pos_sq;
        let neg_sum: f64 = raw.iter().filter(|w| **w < 0.0).map(|w| -w).sum();
        let neg_sq: f64 = raw.iter().filter(|w| **w < 0.0).map(|w| w * w).sum();
        let mueff_minus = if neg_sq > 0.0 { neg_sum * neg_sum / neg_sq } else { 0.0 };

        // pycma: cs with N + μ_eff + 3 (the tutorial has + 5), capped at 0.5.
        let cs = ((mueff + 2.0) / (nf + mueff + 3.0)).min(0.5);
        let d = (3.0 * (1.0 - 0.5f64.powf(nf / 9.0))).max(1.0);
        let damps = 1.0 + 2.0 * (d * ((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let alpha_cov = 2.0;
        let c1 = (lambda as f64 / 6.0).min(1.0) * alpha_cov / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1)
            .min(alpha_cov * (0.25 + mueff + 1.0 / mueff - 2.0) / ((nf + 2.0).powi(2) + alpha_cov * mueff / 2.0));

        // Negative weights (active CMA), scaled as in Hansen (2016) eq. 53 / pycma's
        // `finalize_negative_weights`: their sum is the smallest of the three bounds.
        let alpha_mu = 1.0 + c1 / cmu;
        let alpha_mueff = 1.0 + 2.0 * mueff_minus / (mueff + 2.0);
        let alpha_posdef = (1.0 - c1 - cmu) / (nf * cmu);
        let neg_target = alpha_mu.min(alpha_mueff).min(alpha_posdef);
        let weights = raw
            .iter()
            .map(|&w| {
                if w > 0.0 {
                    w / pos_sum
                } else if w < 0.0 {
                    neg_target * w / neg_sum
                } else {
                    0.0
                }
            })
            .collect();
        let chi_n = chi(n);
        StrategyParams { n, lambda, mu, weights, mueff, cs, damps, cc, c1, cmu, chi_n }
    }
}

/// E‖N(0, I_n)‖ = √2·Γ((n+1)/2)/Γ(n/2), exact for n ≤ 100 as pycma uses it (by the
/// recurrence r(n+1) = (n/2)/r(n), r(1) = 1/√π), the usual expansion above.
pub fn chi(n: usize) -> f64 {
    if n <= 100 {
        let mut r = 1.0 / std::f64::consts::PI.sqrt();
        for k in 1..n {
            r = (k as f64 / 2.0) / r;
        }
        std::f64::consts::SQRT_2 * r
    } else {
        let nf = n as f64;
        nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (32.0 * nf * nf))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chi_matches_pycma() {
        assert!((chi(10) - 3.084327759799864).abs() < 1e-12);
        assert!((chi(24) - 4.848227898082544).abs() < 1e-12);
    }

    #[test]
    fn weights_match_pycma_for_10() {
        let p = StrategyParams::new(10, None);
        let want = [
            0.45627264690340597,
            0.2707530970017852,
            0.16223111715866978,
            0.08523354710016448,
            0.02550959183597478,
            -0.08001260758087224,
            -0.22176416099914653,
            -0.34455494178482093,
            -0.45286408637842196,
            -0.5497499176973853,
        ];
        for (a, b) in p.weights.iter().zip(want) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        assert!((p.cs - 0.3196142529106334).abs() < 1e-15);
        assert!((p.c1 - 0.015283824524751714).abs() < 1e-15);
        assert!((p.cmu - 0.02355177665041747).abs() < 1e-15);
    }

    /// The values pycma 4.6 prints for N = 24 (the paper's 24 muscles).
    #[test]
    fn pinned_to_pycma_for_24_muscles() {
        let p = StrategyParams::new(24, None);
        let close = |a: f64, b: f64, tol: f64| assert!((a - b).abs() < tol, "{a} vs {b}");
        assert_eq!(p.lambda, 13);
        assert_eq!(p.mu, 6);
        close(p.mueff, 3.9809, 5e-5);
        close(p.cs, 0.19305, 5e-6);
        close(p.cc, 0.14704, 5e-6);
        close(p.c1, 0.0031052, 5e-8);
        close(p.cmu, 0.0073004, 5e-8);
        close(p.damps, 1.19305, 5e-6);
        let pos: f64 = p.weights.iter().filter(|w| **w > 0.0).sum();
        close(pos, 1.0, 1e-12);
    }
}
