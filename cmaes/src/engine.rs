//! The ask/tell engine. The caller owns evaluation: `ask` returns λ feasible
//! candidates, `tell` takes their f-values in the same order. Between the two the
//! state is plain data (`serde`), so a run can be stored after any `tell` (or `ask`)
//! and resumed bit for bit — on the robot an evaluation is a 0.2 s move that can fail.

use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::bounds::BoxTransform;
use crate::params::StrategyParams;
use crate::stop::{History, StopOptions, StopReason};

#[derive(Debug, Error, PartialEq)]
pub enum CmaesError {
    #[error("x0 is empty; CMA-ES needs at least one coordinate")]
    EmptyStart,
    #[error("sigma0 = {0}: give a positive, finite initial step size")]
    BadSigma(f64),
    #[error("x0[{index}] = {value} is not finite")]
    BadStart { index: usize, value: f64 },
    #[error("bounds must be finite with lower < upper in every coordinate (coordinate {0})")]
    BadBounds(usize),
    #[error("tell got {got} f-values for {expected} candidates")]
    WrongCount { expected: usize, got: usize },
    #[error("tell without a pending ask")]
    NothingAsked,
    #[error("f-value {index} is {value}; CMA-ES ranks finite f-values only (penalise with a large finite value)")]
    NanFitness { index: usize, value: f64 },
    #[error("cannot restore the state: {0}")]
    BadState(String),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Options {
    /// Population size; `4 + ⌊3 ln n⌋` when absent.
    pub lambda: Option<usize>,
    /// Box bounds (lower, upper) per coordinate, handled by [`BoxTransform`].
    pub bounds: Option<(Vec<f64>, Vec<f64>)>,
    pub stop: StopOptions,
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options { lambda: None, bounds: None, stop: StopOptions::default(), seed: 1 }
    }
}

/// The RNG as data: key, stream and position, so it round-trips through JSON exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct RngState {
    seed: [u8; 32],
    stream: u64,
    word_pos: u128,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cmaes {
    pub params: StrategyParams,
    bounds: Option<BoxTransform>,
    stop_options: StopOptions,
    mean: Vec<f64>,
    sigma: f64,
    /// Covariance C (row-major n×n), its eigenbasis B (columns) and the square roots D of its eigenvalues.
    c: Vec<f64>,
    b: Vec<f64>,
    d: Vec<f64>,
    ps: Vec<f64>,
    pc: Vec<f64>,
    generation: u64,
    evaluations: u64,
    eigen_generation: u64,
    /// Candidates asked and not yet told: genotypes.
    pending: Option<Vec<Vec<f64>>>,
    rng: RngState,
    best_x: Vec<f64>,
    /// None until the first `tell` (and so always finite: states must round-trip through JSON).
    best_f: Option<f64>,
    history: History,
    sigma0: f64,
    stopped: Option<StopReason>,
}

/// How many times pycma's lazy gap the eigendecomposition waits (see `tell`).
const EIGEN_LAZINESS: f64 = 5.0;

impl Cmaes {
    pub fn new(x0: &[f64], sigma0: f64, options: Options) -> Result<Self, CmaesError> {
        let n = x0.len();
        if n == 0 {
            return Err(CmaesError::EmptyStart);
        }
        if !(sigma0.is_finite() && sigma0 > 0.0) {
            return Err(CmaesError::BadSigma(sigma0));
        }
        if let Some((index, &value)) = x0.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(CmaesError::BadStart { index, value });
        }
        let bounds = match options.bounds {
            Some((lo, hi)) => {
                if lo.len() != n || hi.len() != n {
                    return Err(CmaesError::BadBounds(lo.len().min(hi.len())));
                }
                // Finite bounds only: leave a side unbounded by not bounding at all.
                if let Some(i) = (0..n).find(|&i| {
                    !(lo[i].is_finite() && hi[i].is_finite())
                        || lo[i].partial_cmp(&hi[i]) != Some(std::cmp::Ordering::Less)
                }) {
                    return Err(CmaesError::BadBounds(i));
                }
                Some(BoxTransform::new(lo, hi))
            }
            None => None,
        };
        let params = StrategyParams::new(n, options.lambda);
        let rng = babble_seeds::stream!(options.seed, "cmaes");
        // pycma starts from C = diag(exp(1e-4·i/n)), not I: the tiny spread breaks ties in the eigenbasis.
        let mut identity = vec![0.0; n * n];
        let mut c0 = vec![0.0; n * n];
        let mut d0 = vec![0.0; n];
        for i in 0..n {
            identity[i * n + i] = 1.0;
            c0[i * n + i] = (1e-4 * i as f64 / n as f64).exp();
            d0[i] = c0[i * n + i].sqrt();
        }
        let mean = match &bounds {
            Some(t) => t.inverse(x0),
            None => x0.to_vec(),
        };
        Ok(Cmaes {
            history: History::new(n, params.lambda),
            sigma0,
            params,
            bounds,
            stop_options: options.stop,
            mean,
            sigma: sigma0,
            c: c0,
            b: identity,
            d: d0,
            ps: vec![0.0; n],
            pc: vec![0.0; n],
            generation: 0,
            evaluations: 0,
            eigen_generation: 0,
            pending: None,
            rng: RngState { seed: rng.get_seed(), stream: rng.get_stream(), word_pos: rng.get_word_pos() },
            best_x: x0.to_vec(),
            best_f: None,
            stopped: None,
        })
    }

    pub fn dim(&self) -> usize {
        self.params.n
    }

    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The distribution mean, as a feasible point.
    pub fn mean(&self) -> Vec<f64> {
        self.phenotype(&self.mean)
    }

    pub fn generation(&self) -> u64 {
        self.generation
    }

    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Best candidate told so far (phenotype) and its f-value (+∞ before the first `tell`).
    pub fn best(&self) -> (&[f64], f64) {
        (&self.best_x, self.best_f.unwrap_or(f64::INFINITY))
    }

    /// Smallest and largest standard deviation of the search distribution, σ·√C_ii.
    pub fn std_range(&self) -> (f64, f64) {
        let n = self.params.n;
        (0..n)
            .map(|i| self.sigma * self.c[i * n + i].sqrt())
            .fold((f64::INFINITY, 0.0), |(lo, hi), s| (lo.min(s), hi.max(s)))
    }

    /// Ratio of the largest to the smallest eigenvalue of C.
    pub fn condition(&self) -> f64 {
        let max = self.d.iter().cloned().fold(0.0, f64::max);
        let min = self.d.iter().cloned().fold(f64::INFINITY, f64::min);
        (max / min).powi(2)
    }

    pub fn stop(&self) -> Option<StopReason> {
        self.stopped
    }

    fn phenotype(&self, x: &[f64]) -> Vec<f64> {
        match &self.bounds {
            Some(t) => t.transform(x),
            None => x.to_vec(),
        }
    }

    fn rng(&self) -> babble_seeds::StreamRng {
        let mut r = babble_seeds::StreamRng::from_seed(self.rng.seed);
        r.set_stream(self.rng.stream);
        r.set_word_pos(self.rng.word_pos);
        r
    }

    /// λ candidates, every one inside the bounds. Asking again before `tell`
    /// returns the same candidates.
    pub fn ask(&mut self) -> Vec<Vec<f64>> {
        if self.pending.is_none() {
            // Lazy eigendecomposition, at the start of a generation as pycma does it (so
            // the stopping tests of the last `tell` saw the previous B, D, as pycma's do).
            // pycma waits 1/((c1 + cμ)·n·10) generations (less than one for n < 60, so it
            // decomposes every generation); we wait EIGEN_LAZINESS times that, which at
            // n = 24 is every second generation. Evaluation counts stay within a few per
            // cent of pycma's (tests/peers/cmaes_vs_pycma.py).
            let p = &self.params;
            let gap = EIGEN_LAZINESS / ((p.c1 + p.cmu + 1e-23) * p.n as f64 * 10.0);
            if self.generation > 0 && (self.generation - self.eigen_generation) as f64 >= gap {
                self.decompose();
            }
            let n = self.params.n;
            let mut rng = self.rng();
            let mut genotypes = Vec::with_capacity(self.params.lambda);
            let mut dz = vec![0.0; n];
            for _ in 0..self.params.lambda {
                for (j, v) in dz.iter_mut().enumerate() {
                    let z: f64 = StandardNormal.sample(&mut rng);
                    *v = self.d[j] * z;
                }
                // x = m + σ·B·(D∘z)
                let x: Vec<f64> = (0..n)
                    .map(|i| {
                        let row = &self.b[i * n..(i + 1) * n];
                        self.mean[i] + self.sigma * row.iter().zip(&dz).map(|(b, v)| b * v).sum::<f64>()
                    })
                    .collect();
                genotypes.push(x);
            }
            self.rng.word_pos = rng.get_word_pos();
            self.pending = Some(genotypes);
        }
        self.pending.as_ref().expect("just set").iter().map(|g| self.phenotype(g)).collect()
    }

    /// D⁻¹·Bᵀ·v: the whitened vector (its norm is ‖C^{-1/2} v‖).
    fn whiten(&self, v: &[f64]) -> Vec<f64> {
        let n = self.params.n;
        (0..n).map(|j| (0..n).map(|i| self.b[i * n + j] * v[i]).sum::<f64>() / self.d[j]).collect()
    }

    /// Update the distribution from the f-values of the last `ask`, in its order.
    pub fn tell(&mut self, fitness: &[f64]) -> Result<(), CmaesError> {
        if self.pending.is_none() {
            return Err(CmaesError::NothingAsked);
        }
        let (n, lambda) = (self.params.n, self.params.lambda);
        if fitness.len() != lambda {
            return Err(CmaesError::WrongCount { expected: lambda, got: fitness.len() });
        }
        if let Some(index) = fitness.iter().position(|f| !f.is_finite()) {
            return Err(CmaesError::NanFitness { index, value: fitness[index] });
        }
        let genotypes = self.pending.take().expect("checked");
        self.generation += 1;
        self.evaluations += lambda as u64;

        // Rank (stable: ties keep ask order, so the result does not depend on sort internals).
        let mut order: Vec<usize> = (0..lambda).collect();
        order.sort_by(|&a, &b| fitness[a].total_cmp(&fitness[b]));
        // Strict improvement, as pycma's BestSolution.
        let improved = self.best_f.is_none_or(|b| fitness[order[0]] < b);
        if improved {
            self.best_f = Some(fitness[order[0]]);
            self.best_x = self.phenotype(&genotypes[order[0]]);
        }
        let p = &self.params;
        let sigma = self.sigma;
        let y: Vec<Vec<f64>> = order
            .iter()
            .map(|&k| genotypes[k].iter().zip(&self.mean).map(|(x, m)| (x - m) / sigma).collect())
            .collect();

        // Mean: m ← m + σ·y_w.
        let mut yw = vec![0.0; n];
        for (w, yi) in p.weights.iter().zip(&y).take(p.mu) {
            for (a, b) in yw.iter_mut().zip(yi) {
                *a += w * b;
            }
        }
        for (m, v) in self.mean.iter_mut().zip(&yw) {
            *m += sigma * v;
        }

        // Step-size path through C^{-1/2} = B·D⁻¹·Bᵀ of the last decomposition, and h_σ by pycma's squared-norm test.
        let white = self.whiten(&yw);
        let csn = (p.cs * (2.0 - p.cs) * p.mueff).sqrt();
        for i in 0..n {
            let row = &self.b[i * n..(i + 1) * n];
            let v: f64 = row.iter().zip(&white).map(|(b, w)| b * w).sum();
            self.ps[i] = (1.0 - p.cs) * self.ps[i] + csn * v;
        }
        let ps_sq: f64 = self.ps.iter().map(|v| v * v).sum();
        let g = self.generation as f64;
        let hsig = ps_sq / (1.0 - (1.0 - p.cs).powf(2.0 * g)) / (n as f64) - 1.0 < 1.0 + 4.0 / (n as f64 + 1.0);
        let hs = if hsig { 1.0 } else { 0.0 };

        // Covariance path.
        let ccn = (p.cc * (2.0 - p.cc) * p.mueff).sqrt();
        for (pc, v) in self.pc.iter_mut().zip(&yw) {
            *pc = (1.0 - p.cc) * *pc + hs * ccn * v;
        }

        // Covariance: decay, rank one, rank μ with active (negative) weights; the
        // negative-weight vectors are rescaled to length √n in the whitened space.
        let wsum: f64 = p.weights.iter().sum();
        let c1a = p.c1 * (1.0 - (1.0 - hs) * p.cc * (2.0 - p.cc));
        let decay = 1.0 - c1a - p.cmu * wsum;
        let mut coef: Vec<f64> = Vec::with_capacity(lambda);
        for (w, yi) in p.weights.iter().zip(&y) {
            let mut a = p.cmu * w;
            if a < 0.0 {
                let norm = self.whiten(yi).iter().map(|v| v * v).sum::<f64>().sqrt();
                a *= n as f64 / (norm + 1e-9).powi(2);
            }
            coef.push(a);
        }
        for i in 0..n {
            for j in 0..=i {
                let mut v = decay * self.c[i * n + j] + p.c1 * self.pc[i] * self.pc[j];
                for (a, yk) in coef.iter().zip(&y) {
                    v += a * yk[i] * yk[j];
                }
                self.c[i * n + j] = v;
                self.c[j * n + i] = v;
            }
        }

        // Step size, with pycma's clipping of the exponent to [−1, 1].
        let s = ((ps_sq.sqrt() / p.chi_n - 1.0) * p.cs / p.damps).clamp(-1.0, 1.0);
        self.sigma *= s.exp();

        // pycma counts the evaluations up to the best candidate itself.
        let at_best = improved.then(|| self.evaluations - lambda as u64 + order[0] as u64 + 1);
        self.history.record(fitness, &order, self.generation, at_best, &self.mean);
        self.stopped = crate::stop::check(self, &self.stop_options, &self.history);
        Ok(())
    }

    /// Eigendecomposition of C; eigenpairs sorted by eigenvalue so the basis does not
    /// depend on the solver's output order.
    fn decompose(&mut self) {
        let n = self.params.n;
        let eig = nalgebra::SymmetricEigen::new(nalgebra::DMatrix::from_row_slice(n, n, &self.c));
        let mut idx: Vec<usize> = (0..n).collect();
        idx.sort_by(|&x, &y| eig.eigenvalues[x].total_cmp(&eig.eigenvalues[y]));
        for (col, &k) in idx.iter().enumerate() {
            self.d[col] = eig.eigenvalues[k].max(1e-300).sqrt();
            for row in 0..n {
                self.b[row * n + col] = eig.eigenvectors[(row, k)];
            }
        }
        self.eigen_generation = self.generation;
    }

    // Accessors for the stop module.
    pub(super) fn raw_parts(&self) -> (&[f64], &[f64], &[f64], &[f64], f64) {
        (&self.c, &self.pc, &self.d, &self.mean, self.sigma)
    }

    pub(super) fn basis(&self) -> &[f64] {
        &self.b
    }

    pub(super) fn sigma0(&self) -> f64 {
        self.sigma0
    }

    /// The state as JSON (after any `ask` or `tell`).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("plain data")
    }

    pub fn from_json(text: &str) -> Result<Self, CmaesError> {
        serde_json::from_str(text).map_err(|e| CmaesError::BadState(e.to_string()))
    }
}
