//! The inverse model g(x): a local linear map over prototype vectors in goal space
//! (Ritter's LLM as used for goal babbling by Rolf, Steil & Gienger 2010/2011):
//!
//!   g(x) = Σ_k b̄_k(x) · (o_k + W_k (x − c_k)),   b̄_k = b_k / Σ_l b_l,   b_k = exp(−‖x − c_k‖² / 2h²)
//!
//! with centres c_k, offsets o_k (MPa), Jacobians W_k (MPa/m) and kernel width h.
//! A sample (x, q, w) first adds a prototype at x when every centre is farther than
//! the radius r (initialised so that g is unchanged: o = g(x), W = W of the nearest
//! centre), then takes one step of weighted gradient descent on ½·w·‖q − g(x)‖²:
//!   o_k += η·w·b̄_k·e,   W_k += (η/r²)·w·b̄_k·e·(x − c_k)ᵀ,   e = q − g(x).
//! The Jacobian's rate is divided by r² because (x − c_k) is of order r: this makes the
//! step scale-free (the same as learning W·r against (x − c)/r), so one η serves both.

use serde::{Deserialize, Serialize};

/// Embedded in stage configurations (`#[serde(flatten)]`) under their keys `radius`,
/// `width` and `learning_rate`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LlmParams {
    /// Prototype radius r (m): a new prototype when the nearest centre is farther.
    pub radius: f64,
    /// Kernel width h (m) of the responsibilities.
    pub width: f64,
    /// Learning rate η.
    #[serde(rename = "learning_rate")]
    pub rate: f64,
}

impl Default for LlmParams {
    /// The paper's r = 0.02 m; h and η from Rolf et al.'s goal-babbling papers.
    fn default() -> Self {
        LlmParams { radius: 0.02, width: 0.04, rate: 1.0 }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Llm {
    pub params: LlmParams,
    /// Output dimension (muscles).
    pub dim: usize,
    pub centres: Vec<[f64; 3]>,
    /// Offsets, `dim` per prototype.
    pub offsets: Vec<f64>,
    /// Jacobians, `dim × 3` row-major per prototype.
    pub jacobians: Vec<f64>,
}

/// Responsibilities below this are treated as zero: exp(−18) at 6 widths.
const CUTOFF_SQ_WIDTHS: f64 = 36.0;

impl Llm {
    /// A model that maps everything to `q_home`, with its first prototype at `x_home`.
    pub fn new(params: LlmParams, x_home: [f64; 3], q_home: &[f64]) -> Self {
        Llm {
            params,
            dim: q_home.len(),
            centres: vec![x_home],
            offsets: q_home.to_vec(),
            jacobians: vec![0.0; q_home.len() * 3],
        }
    }

    /// Rebuild from stored parts (the model table). Predictions equal the original's bit for bit.
    pub fn from_parts(
        params: LlmParams,
        dim: usize,
        centres: Vec<[f64; 3]>,
        offsets: Vec<f64>,
        jacobians: Vec<f64>,
    ) -> Self {
        assert_eq!(offsets.len(), centres.len() * dim);
        assert_eq!(jacobians.len(), centres.len() * dim * 3);
        Llm { params, dim, centres, offsets, jacobians }
    }

    pub fn len(&self) -> usize {
        self.centres.len()
    }

    pub fn is_empty(&self) -> bool {
        self.centres.is_empty()
    }

    /// Normalised responsibilities of the prototypes that matter at `x`, in index order.
    fn responsibilities(&self, x: [f64; 3], out: &mut Vec<(usize, f64)>) {
        out.clear();
        let inv = 1.0 / (2.0 * self.params.width * self.params.width);
        let mut nearest = (0, f64::INFINITY);
        let mut sum = 0.0;
        for (k, c) in self.centres.iter().enumerate() {
            let d2 = dist2(x, *c);
            if d2 < nearest.1 {
                nearest = (k, d2);
            }
            if d2 * inv * 2.0 < CUTOFF_SQ_WIDTHS {
                let b = (-d2 * inv).exp();
                sum += b;
                out.push((k, b));
            }
        }
        if sum <= 0.0 {
            // Far from every centre: extrapolate with the nearest local model alone.
            out.clear();
            out.push((nearest.0, 1.0));
            return;
        }
        for (_, b) in out.iter_mut() {
            *b /= sum;
        }
    }

    fn predict_with(&self, x: [f64; 3], resp: &[(usize, f64)], out: &mut [f64]) {
        out.iter_mut().for_each(|v| *v = 0.0);
        let m = self.dim;
        for &(k, b) in resp {
            let c = self.centres[k];
            let d = [x[0] - c[0], x[1] - c[1], x[2] - c[2]];
            let o = &self.offsets[k * m..(k + 1) * m];
            let w = &self.jacobians[k * m * 3..(k + 1) * m * 3];
            for i in 0..m {
                out[i] += b * (o[i] + w[3 * i] * d[0] + w[3 * i + 1] * d[1] + w[3 * i + 2] * d[2]);
            }
        }
    }

    /// g(x).
    pub fn predict(&self, x: [f64; 3]) -> Vec<f64> {
        let mut resp = Vec::new();
        self.responsibilities(x, &mut resp);
        let mut out = vec![0.0; self.dim];
        self.predict_with(x, &resp, &mut out);
        out
    }

    /// Distance from `x` to the nearest centre (m).
    pub fn nearest_distance(&self, x: [f64; 3]) -> f64 {
        self.centres.iter().map(|c| dist2(x, *c)).fold(f64::INFINITY, f64::min).sqrt()
    }

    /// Whether `x` lies in S, the union of the prototype spheres of radius r.
    pub fn covers(&self, x: [f64; 3]) -> bool {
        self.nearest_distance(x) <= self.params.radius
    }

    /// Learn one sample with weight `w`; returns whether a prototype was added.
    pub fn learn(&mut self, x: [f64; 3], q: &[f64], w: f64) -> bool {
        let m = self.dim;
        let mut added = false;
        let (nearest, d2) = self
            .centres
            .iter()
            .enumerate()
            .map(|(k, c)| (k, dist2(x, *c)))
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        if d2.sqrt() > self.params.radius {
            let offset = self.predict(x);
            let jac = self.jacobians[nearest * m * 3..(nearest + 1) * m * 3].to_vec();
            self.centres.push(x);
            self.offsets.extend_from_slice(&offset);
            self.jacobians.extend_from_slice(&jac);
            added = true;
        }
        if w <= 0.0 {
            return added;
        }
        let mut resp = Vec::new();
        self.responsibilities(x, &mut resp);
        let mut g = vec![0.0; m];
        self.predict_with(x, &resp, &mut g);
        let eta = self.params.rate * w;
        let eta_w = eta / (self.params.radius * self.params.radius);
        for &(k, b) in &resp {
            let c = self.centres[k];
            let d = [x[0] - c[0], x[1] - c[1], x[2] - c[2]];
            for i in 0..m {
                let e = q[i] - g[i];
                self.offsets[k * m + i] += eta * b * e;
                let row = &mut self.jacobians[(k * m + i) * 3..(k * m + i) * 3 + 3];
                for j in 0..3 {
                    row[j] += eta_w * b * e * d[j];
                }
            }
        }
        added
    }
}

pub fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> LlmParams {
        LlmParams { radius: 0.02, width: 0.02, rate: 0.5 }
    }

    #[test]
    fn starts_as_the_home_pair() {
        let m = Llm::new(params(), [0.1, 0.2, 0.3], &[0.2, 0.3]);
        assert_eq!(m.predict([0.1, 0.2, 0.3]), vec![0.2, 0.3]);
        assert_eq!(m.predict([0.5, -0.2, 0.0]), vec![0.2, 0.3]);
    }

    #[test]
    fn inserting_a_prototype_does_not_change_the_prediction_there() {
        let mut m = Llm::new(params(), [0.0; 3], &[0.2; 4]);
        m.learn([0.01, 0.0, 0.0], &[0.3; 4], 1.0);
        let x = [0.05, 0.01, 0.0];
        let before = m.predict(x);
        let mut copy = m.clone();
        assert!(copy.learn(x, &[0.0; 4], 0.0));
        let after = copy.predict(x);
        for (a, b) in before.iter().zip(&after) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn learns_a_linear_map() {
        // q = A x + q0 over a 10 cm cube: the LLM must get it to well under a mm-equivalent.
        let truth = |x: [f64; 3]| vec![0.2 + 0.5 * x[0] - 0.3 * x[1], 0.2 + 0.2 * x[2], 0.1 + 0.4 * x[0] + 0.4 * x[1]];
        let mut m = Llm::new(params(), [0.0; 3], &truth([0.0; 3]));
        let mut rng = babble_seeds::stream!(1, "llm-test");
        let mut next = || rand::RngExt::random_range(&mut rng, 0.0..1.0);
        for _ in 0..20000 {
            let x = [0.1 * next() - 0.05, 0.1 * next() - 0.05, 0.1 * next() - 0.05];
            m.learn(x, &truth(x), 1.0);
        }
        let mut worst: f64 = 0.0;
        for x in [[0.0, 0.0, 0.0], [0.03, -0.02, 0.01], [-0.04, 0.04, -0.03]] {
            let (p, t) = (m.predict(x), truth(x));
            worst = p.iter().zip(&t).map(|(a, b)| (a - b).abs()).fold(worst, f64::max);
        }
        println!("worst error of a learned linear map: {worst:.2e} MPa");
        assert!(worst < 2e-3, "worst error {worst}");
        assert!(m.len() > 10);
    }

    proptest::proptest! {
        #[test]
        fn predictions_are_finite_convex_blends(xs in proptest::collection::vec((-0.2f64..0.2, -0.2f64..0.2, -0.2f64..0.2), 1..50)) {
            let mut m = Llm::new(params(), [0.0; 3], &[0.2; 2]);
            for (i, &(a, b, c)) in xs.iter().enumerate() {
                m.learn([a, b, c], &[0.1 + 0.002 * i as f64, 0.3], 0.5);
            }
            for &(a, b, c) in &xs {
                let p = m.predict([a * 2.0, b, c]);
                proptest::prop_assert!(p.iter().all(|v| v.is_finite()));
            }
        }
    }
}
