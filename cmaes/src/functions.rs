//! pycma's test functions (`cma.ff`), for the benchmark entry and the peer check.

use std::f64::consts::PI;

pub const NAMES: [&str; 7] = ["sphere", "elli", "cigar", "tablet", "rosen", "diffpow", "rastrigin"];

pub fn by_name(name: &str) -> Option<fn(&[f64]) -> f64> {
    Some(match name {
        "sphere" => sphere,
        "elli" => elli,
        "cigar" => cigar,
        "tablet" => tablet,
        "rosen" => rosen,
        "diffpow" => diffpow,
        "rastrigin" => rastrigin,
        _ => return None,
    })
}

pub fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

/// Σ 10^{6i/(n−1)} x_i²: condition number 1e6 (pycma's `np.logspace(0, 6, n)` coefficients).
pub fn elli(x: &[f64]) -> f64 {
    let n = x.len();
    if n == 1 {
        return x[0] * x[0];
    }
    x.iter().enumerate().map(|(i, v)| 10f64.powf(6.0 * i as f64 / (n - 1) as f64) * v * v).sum()
}

pub fn cigar(x: &[f64]) -> f64 {
    x[0] * x[0] + 1e6 * x[1..].iter().map(|v| v * v).sum::<f64>()
}

pub fn tablet(x: &[f64]) -> f64 {
    1e6 * x[0] * x[0] + x[1..].iter().map(|v| v * v).sum::<f64>()
}

pub fn rosen(x: &[f64]) -> f64 {
    x.windows(2).map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2)).sum()
}

/// √(Σ |x_i|^{2 + 4i/(n−1)}), as pycma's `cma.ff.diffpow`.
pub fn diffpow(x: &[f64]) -> f64 {
    let n = x.len();
    if n == 1 {
        return x[0].abs();
    }
    x.iter().enumerate().map(|(i, v)| v.abs().powf(2.0 + 4.0 * i as f64 / (n - 1) as f64)).sum::<f64>().sqrt()
}

pub fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64 + x.iter().map(|v| v * v - 10.0 * (2.0 * PI * v).cos()).sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn optima_and_known_values() {
        let zero = [0.0; 5];
        for name in NAMES {
            if name != "rosen" {
                assert_eq!(by_name(name).unwrap()(&zero), 0.0, "{name}");
            }
        }
        assert_eq!(rosen(&[1.0; 5]), 0.0);
        assert_eq!(elli(&[0.0, 0.0, 1.0]), 1e6);
        assert_eq!(cigar(&[1.0, 1.0]), 1.0 + 1e6);
        assert_eq!(tablet(&[1.0, 1.0]), 1e6 + 1.0);
    }
}
