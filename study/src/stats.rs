//! The few statistics a study reports: hold-rates with Wilson intervals, medians and
//! quartiles, and bootstrap intervals of paired differences.

/// The 95 % Wilson score interval of `k` successes in `n` trials (Wilson 1927): unlike
/// the normal approximation it stays inside [0, 1] and is honest for k = 0 or k = n,
/// which is where claims over a few seeds sit.
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    const Z: f64 = 1.959_963_984_540_054;
    let (n, p) = (n as f64, k as f64 / n as f64);
    let z2 = Z * Z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = Z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

pub use babble_model::errors::quantile;

/// The median of `values` with its 95 % percentile-bootstrap interval (Efron 1979):
/// 4000 resamples from a seeded ChaCha stream, so the interval is reproducible. For
/// paired differences over seeds, where no distribution can be assumed. None when empty.
pub fn bootstrap_median(values: &[f64], seed: u64) -> Option<(f64, f64, f64)> {
    use rand::RngExt;
    const RESAMPLES: usize = 4000;
    let v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let median = quantile(&v, 0.5)?;
    let mut rng = babble_seeds::stream!(seed, "bootstrap");
    let mut medians = Vec::with_capacity(RESAMPLES);
    let mut draw = vec![0.0; v.len()];
    for _ in 0..RESAMPLES {
        for d in draw.iter_mut() {
            *d = v[rng.random_range(0..v.len())];
        }
        medians.push(quantile(&draw, 0.5).expect("non-empty"));
    }
    Some((median, quantile(&medians, 0.025)?, quantile(&medians, 0.975)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn wilson_matches_published_values() {
        // Newcombe (1998), Table I: 81/263 → 0.2553–0.3662; 15/148 → 0.0624–0.1605.
        let (lo, hi) = wilson(81, 263);
        assert!((lo - 0.2553).abs() < 5e-4 && (hi - 0.3662).abs() < 5e-4, "{lo} {hi}");
        let (lo, hi) = wilson(15, 148);
        assert!((lo - 0.0624).abs() < 5e-4 && (hi - 0.1605).abs() < 5e-4, "{lo} {hi}");
        // All of 20: the interval does not reach down to 1 − 3/n naively, but to 0.839.
        let (lo, hi) = wilson(20, 20);
        assert!((lo - 0.8389).abs() < 5e-4 && hi == 1.0, "{lo} {hi}");
        assert_eq!(wilson(0, 0), (0.0, 1.0));
    }

    #[test]
    fn quantiles_interpolate_like_numpy() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(quantile(&v, 0.5), Some(2.5));
        assert_eq!(quantile(&v, 0.25), Some(1.75));
        assert_eq!(quantile(&v, 0.75), Some(3.25));
        assert_eq!(quantile(&[], 0.5), None);
        assert_eq!(quantile(&[7.0], 0.9), Some(7.0));
    }

    #[test]
    fn the_bootstrap_interval_brackets_the_median_and_shrinks_with_more_seeds() {
        let few: Vec<f64> = (0..6).map(|i| f64::from(i) - 2.0).collect();
        let many: Vec<f64> = (0..60).map(|i| f64::from(i % 6) - 2.0).collect();
        let (m, lo, hi) = bootstrap_median(&few, 1).unwrap();
        assert!(lo <= m && m <= hi && lo < hi, "{lo} {m} {hi}");
        let (m2, lo2, hi2) = bootstrap_median(&many, 1).unwrap();
        assert_eq!(m, m2);
        assert!(hi2 - lo2 < hi - lo, "{lo2}..{hi2} against {lo}..{hi}");
        assert_eq!(bootstrap_median(&few, 1), bootstrap_median(&few, 1));
        assert_eq!(bootstrap_median(&[], 1), None);
        // All positive differences: the interval excludes zero.
        let (_, lo, _) = bootstrap_median(&[0.5, 0.7, 0.9, 1.1, 0.6, 0.8, 1.0, 0.4], 3).unwrap();
        assert!(lo > 0.0);
    }

    proptest! {
        #[test]
        fn wilson_brackets_the_observed_rate(n in 1usize..500, frac in 0.0f64..=1.0) {
            let k = ((n as f64) * frac).round() as usize;
            let (lo, hi) = wilson(k, n);
            let p = k as f64 / n as f64;
            prop_assert!(0.0 <= lo && lo <= p + 1e-12 && p <= hi + 1e-12 && hi <= 1.0);
        }

        #[test]
        fn quantiles_are_monotone_and_within_range(v in proptest::collection::vec(-1e6f64..1e6, 1..50), a in 0.0f64..1.0, b in 0.0f64..1.0) {
            let (qa, qb) = (quantile(&v, a.min(b)).unwrap(), quantile(&v, a.max(b)).unwrap());
            let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(*x), h.max(*x)));
            prop_assert!(qa <= qb + 1e-9 && lo <= qa && qb <= hi);
        }
    }
}
