//! The pressure regulators, in closed form from commands against measured pressures.
//!
//! Over one command period T the simulated regulator relaxes the measured pressure to
//! the command, q_t = c_t + (q_{t−1} − c_t)·λ + e_t with λ = exp(−T/τ): a regression
//! through the origin of a_t = q_t − c_t on b_t = q_{t−1} − c_t, per muscle pooled.
//! Pairs near the ends of the range are left out: there the regulator clamps, which
//! the linear model does not describe.

use babble_arm::sim::N_MUSCLES;

use crate::Recording;

#[derive(Debug, Clone, PartialEq)]
pub struct Regulator {
    /// Median time between commands (s).
    pub period: f64,
    /// λ = exp(−T/τ) and its standard error.
    pub lag: f64,
    pub lag_se: f64,
    /// τ (s), or None when λ is not resolved above zero (τ far below the period).
    pub tau: Option<f64>,
    pub tau_se: Option<f64>,
    /// Residual standard deviation (MPa): the regulator's noise.
    pub noise: f64,
    /// Pairs used.
    pub pairs: usize,
}

/// Pressures this close to either end of the range are left out of the regression (MPa).
const EDGE: f64 = 0.01;

pub fn regulator(recordings: &[Recording]) -> Option<Regulator> {
    let mut dts: Vec<f64> = recordings.iter().flat_map(|r| r.t.windows(2).map(|w| w[1] - w[0])).collect();
    if dts.is_empty() {
        return None;
    }
    dts.sort_by(f64::total_cmp);
    let period = dts[dts.len() / 2];
    if period.is_nan() || period <= 0.0 {
        return None;
    }
    let (mut sab, mut sbb, mut pairs) = (0.0, 0.0, 0usize);
    let mut rows: Vec<(f64, f64)> = Vec::new();
    for r in recordings {
        for i in 1..r.len() {
            // A gap (a pause, a dropped sample) breaks the one-period model.
            if (r.t[i] - r.t[i - 1] - period).abs() > 0.25 * period {
                continue;
            }
            for m in 0..N_MUSCLES {
                let (c, q, prev) = (r.command[i][m], r.q[i][m], r.q[i - 1][m]);
                if !(EDGE..=0.4 - EDGE).contains(&c) || !(EDGE..=0.4 - EDGE).contains(&q) {
                    continue;
                }
                let (a, b) = (q - c, prev - c);
                sab += a * b;
                sbb += b * b;
                pairs += 1;
                rows.push((a, b));
            }
        }
    }
    if pairs < 10 || sbb <= 0.0 {
        return None;
    }
    let lag = sab / sbb;
    let sse: f64 = rows.iter().map(|(a, b)| (a - lag * b).powi(2)).sum();
    let noise = (sse / (pairs - 1) as f64).sqrt();
    let lag_se = noise / sbb.sqrt();
    // τ from λ by the delta method, only where λ is two standard errors above zero.
    let (tau, tau_se) = if lag > 2.0 * lag_se && lag < 1.0 {
        let tau = -period / lag.ln();
        (Some(tau), Some(tau * tau / period * lag_se / lag))
    } else {
        (None, None)
    };
    Some(Regulator { period, lag, lag_se, tau, tau_se, noise, pairs })
}
