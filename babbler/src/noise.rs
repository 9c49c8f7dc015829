//! Exploratory noise E_t(x*) = A_t·x* + b_t (paper eq. 6): every entry of A_t and b_t
//! follows the normalised Gaussian random walk
//!   e_0 ~ N(0, σ²),   e_{t+1} = √(σ²/(σ²+σ_Δ²)) · (e_t + δ_{t+1}),   δ ~ N(0, σ_Δ²),
//! which keeps every entry N(0, σ²)-distributed at all times while it drifts slowly,
//! so the perturbation is smooth along a movement and varies across the goal space.

use rand_distr::{Distribution, Normal};

use babble_seeds::StreamRng;

#[derive(Debug, Clone, PartialEq)]
pub struct ExplorationNoise {
    sigma: f64,
    sigma_delta: f64,
    /// A_t, `dim × 3` row-major (MPa/m), then b_t, `dim` (MPa).
    a: Vec<f64>,
    b: Vec<f64>,
}

impl ExplorationNoise {
    pub fn new(dim: usize, sigma: f64, sigma_delta: f64, rng: &mut StreamRng) -> Self {
        let mut draw = |n: usize| -> Vec<f64> {
            if sigma <= 0.0 {
                return vec![0.0; n];
            }
            let d = Normal::new(0.0, sigma).expect("finite sigma");
            (0..n).map(|_| d.sample(rng)).collect()
        };
        let a = draw(dim * 3);
        let b = draw(dim);
        ExplorationNoise { sigma, sigma_delta, a, b }
    }

    pub fn step(&mut self, rng: &mut StreamRng) {
        if self.sigma <= 0.0 || self.sigma_delta <= 0.0 {
            return;
        }
        let shrink = (self.sigma * self.sigma / (self.sigma * self.sigma + self.sigma_delta * self.sigma_delta)).sqrt();
        let d = Normal::new(0.0, self.sigma_delta).expect("finite sigma");
        for e in self.a.iter_mut().chain(self.b.iter_mut()) {
            *e = shrink * (*e + d.sample(rng));
        }
    }

    /// E_t(x*) in MPa, one entry per muscle.
    pub fn at(&self, x: [f64; 3]) -> Vec<f64> {
        self.b
            .iter()
            .enumerate()
            .map(|(i, b)| b + self.a[3 * i] * x[0] + self.a[3 * i + 1] * x[1] + self.a[3 * i + 2] * x[2])
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_stay_n_0_sigma_while_drifting() {
        let mut rng = babble_seeds::stream!(1, "noise-test");
        let mut n = ExplorationNoise::new(200, 0.05, 0.01, &mut rng);
        for _ in 0..500 {
            n.step(&mut rng);
        }
        let all: Vec<f64> = n.a.iter().chain(&n.b).copied().collect();
        let var = all.iter().map(|e| e * e).sum::<f64>() / all.len() as f64;
        assert!((var.sqrt() - 0.05).abs() < 0.006, "sd {}", var.sqrt());
        let before = n.clone();
        n.step(&mut rng);
        let change = n.b.iter().zip(&before.b).map(|(a, b)| (a - b).abs()).sum::<f64>() / n.b.len() as f64;
        assert!(change < 0.02, "one step should move entries by about σ_Δ, moved {change}");
    }
}
