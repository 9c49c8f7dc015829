//! Summaries of reaching errors, as every stage that evaluates the model reports them.

pub use babble_schemas::summaries::ErrorSummary;

pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// The median; NaN for no values.
pub fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 { s[n / 2] } else { 0.5 * (s[n / 2 - 1] + s[n / 2]) }
}

/// The `q`-quantile of `values` by linear interpolation between order statistics
/// (R's type 7, numpy's default); None when empty.
pub fn quantile(values: &[f64], q: f64) -> Option<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let h = (v.len() - 1) as f64 * q.clamp(0.0, 1.0);
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    Some(v[lo] + (h - lo as f64) * (v[hi] - v[lo]))
}

pub fn summary(errors: &[f64]) -> ErrorSummary {
    ErrorSummary { mean_m: mean(errors), median_m: median(errors), goals: errors.len() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_median_of_odd_even_and_no_errors() {
        assert_eq!(summary(&[3.0, 1.0, 2.0]), ErrorSummary { mean_m: 2.0, median_m: 2.0, goals: 3 });
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(&[]).is_nan() && mean(&[]) == 0.0);
    }
}
