//! pycma 4.6's default termination criteria, with its constants and history lengths.

use serde::{Deserialize, Serialize};

use crate::engine::Cmaes;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StopReason {
    /// The best f-value reached `ftarget`.
    Ftarget,
    Maxfevals,
    Maxiter,
    /// Current and recent best f-values span less than `tolfun`.
    Tolfun,
    /// The best f-values of recent generations span less than `tolfunhist`.
    Tolfunhist,
    /// Every coordinate's standard deviation and σ·p_c are below `tolx`.
    Tolx,
    /// A standard deviation grew 1000-fold beyond σ0.
    Tolfacupx,
    /// σ grew beyond 1e20 times σ0 relative to the largest axis.
    Tolupsigma,
    /// Median and best f-values have not improved over the recent history.
    Tolstagnation,
    /// The mean has not moved for a while.
    Tolxstagnation,
    /// The condition number of C exceeds `tolconditioncov`.
    Tolconditioncov,
    /// Adding 0.1σ along a principal axis does not change the mean.
    Noeffectaxis,
    /// Adding 0.2 standard deviations to a coordinate does not change the mean.
    Noeffectcoord,
    /// A quarter of the population shares the best f-value, two generations running.
    Tolflatfitness,
}

impl StopReason {
    pub fn label(&self) -> &'static str {
        match self {
            StopReason::Ftarget => "ftarget",
            StopReason::Maxfevals => "maxfevals",
            StopReason::Maxiter => "maxiter",
            StopReason::Tolfun => "tolfun",
            StopReason::Tolfunhist => "tolfunhist",
            StopReason::Tolx => "tolx",
            StopReason::Tolfacupx => "tolfacupx",
            StopReason::Tolupsigma => "tolupsigma",
            StopReason::Tolstagnation => "tolstagnation",
            StopReason::Tolxstagnation => "tolxstagnation",
            StopReason::Tolconditioncov => "tolconditioncov",
            StopReason::Noeffectaxis => "noeffectaxis",
            StopReason::Noeffectcoord => "noeffectcoord",
            StopReason::Tolflatfitness => "tolflatfitness",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StopOptions {
    pub ftarget: Option<f64>,
    pub tolfun: f64,
    pub tolfunhist: f64,
    pub tolx: f64,
    pub tolconditioncov: f64,
    /// Generations; pycma's `100 + ⌊150 (n + 3)² / √(4 + 3 ln n)⌋` when absent.
    pub maxiter: Option<u64>,
    pub maxfevals: Option<u64>,
    /// Generations; pycma's `⌊100 + 100 n^1.5 / (4 + 3 ln n)⌋` when absent.
    pub tolstagnation: Option<u64>,
    /// pycma's convergence and stagnation criteria (tolx, tolfun, tolfunhist,
    /// tolstagnation, tolxstagnation, noeffectaxis/coord, tolflatfitness). Off: only
    /// ftarget, maxfevals, maxiter and the guards against numerical breakdown
    /// (tolfacupx, tolupsigma, tolconditioncov) stop the search.
    pub convergence: bool,
}

impl Default for StopOptions {
    fn default() -> Self {
        StopOptions {
            ftarget: None,
            tolfun: 1e-11,
            tolfunhist: 1e-12,
            tolx: 1e-11,
            tolconditioncov: 1e14,
            maxiter: None,
            maxfevals: None,
            tolstagnation: None,
            convergence: true,
        }
    }
}

/// What the criteria look back on (newest first, as pycma keeps them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct History {
    /// Best f-value per generation, at most `hist_len`.
    hist: Vec<f64>,
    hist_len: usize,
    /// Every fifth generation: best and median f-value.
    histbest: Vec<f64>,
    histmedian: Vec<f64>,
    /// This generation's f-values, sorted.
    current: Vec<f64>,
    evals_at_best: u64,
    flat: u32,
    /// tolxstagnation: tells counted, the count when the mean last moved, and where it was.
    count: u64,
    count_x: u64,
    x_ref: Vec<f64>,
}

impl History {
    pub fn new(n: usize, lambda: usize) -> Self {
        History {
            hist: Vec::new(),
            hist_len: (10.0 + 30.0 * n as f64 / lambda as f64).floor() as usize,
            histbest: Vec::new(),
            histmedian: Vec::new(),
            current: Vec::new(),
            evals_at_best: 0,
            flat: 0,
            count: 0,
            count_x: 0,
            x_ref: Vec::new(),
        }
    }

    /// `at_best`: the evaluation count of this generation's best candidate if it improved on all before.
    pub fn record(&mut self, fitness: &[f64], order: &[usize], generation: u64, at_best: Option<u64>, mean: &[f64]) {
        self.current = order.iter().map(|&k| fitness[k]).collect();
        let l = self.current.len();
        self.hist.insert(0, self.current[0]);
        self.hist.truncate(self.hist_len);
        let median =
            if l % 2 == 1 { self.current[l / 2] } else { 0.5 * (self.current[l / 2 - 1] + self.current[l / 2]) };
        if generation.is_multiple_of(5) {
            self.histbest.insert(0, self.current[0]);
            self.histmedian.insert(0, median);
            self.histbest.truncate(20_000);
            self.histmedian.truncate(20_000);
        }
        if let Some(e) = at_best {
            self.evals_at_best = e;
        }
        self.flat = if self.current[0] < self.current[(0.75 * l as f64) as usize] { 0 } else { self.flat + 1 };
        self.count += 1;
        let t = 20.0 + 0.1 * self.count as f64;
        let delta = 1e-9 * (((self.count - self.count_x) as f64 / t).max(1.0)).sqrt();
        let moved = self.x_ref.is_empty()
            || self.x_ref.iter().zip(mean).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt() > delta;
        if moved {
            self.x_ref = mean.to_vec();
            self.count_x = self.count;
        }
    }
}

fn range(v: &[f64]) -> f64 {
    let max = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = v.iter().cloned().fold(f64::INFINITY, f64::min);
    max - min
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 { s[n / 2] } else { 0.5 * (s[n / 2 - 1] + s[n / 2]) }
}

pub fn check(es: &Cmaes, o: &StopOptions, h: &History) -> Option<StopReason> {
    let p = &es.params;
    let (n, nf) = (p.n, p.n as f64);
    let g = es.generation();
    // pycma evaluates these with the unrounded population size 4 + 3 ln n.
    let popsize = 4.0 + 3.0 * nf.ln();
    if let Some(t) = o.ftarget
        && es.best().1 <= t
    {
        return Some(StopReason::Ftarget);
    }
    // As pycma: stop once more than maxfevals evaluations were made.
    if let Some(m) = o.maxfevals
        && es.evaluations() > m
    {
        return Some(StopReason::Maxfevals);
    }
    let maxiter = o.maxiter.unwrap_or(100 + (150.0 * (nf + 3.0).powi(2) / popsize.sqrt()).floor() as u64);
    if g >= maxiter {
        return Some(StopReason::Maxiter);
    }
    let (c, pc, d, mean, sigma) = es.raw_parts();
    let stds: Vec<f64> = (0..n).map(|i| sigma * c[i * n + i].sqrt()).collect();
    if stds.iter().any(|s| *s > es.sigma0() * 1e3) {
        return Some(StopReason::Tolfacupx);
    }
    if !o.convergence {
        let dmax = d.iter().cloned().fold(0.0, f64::max);
        let dmin = d.iter().cloned().fold(f64::INFINITY, f64::min);
        if sigma / es.sigma0() / dmax > 1e20 {
            return Some(StopReason::Tolupsigma);
        }
        if dmax > o.tolconditioncov.sqrt() * dmin {
            return Some(StopReason::Tolconditioncov);
        }
        return None;
    }
    // As pycma: σ·p_c is compared signed.
    if stds.iter().all(|s| *s < o.tolx) && pc.iter().all(|v| sigma * v < o.tolx) {
        return Some(StopReason::Tolx);
    }
    if range(&h.current) < o.tolfun && range(&h.hist) < o.tolfun {
        return Some(StopReason::Tolfun);
    }
    if h.hist.len() > 9 && range(&h.hist) < o.tolfunhist {
        return Some(StopReason::Tolfunhist);
    }
    let dmax = d.iter().cloned().fold(0.0, f64::max);
    let dmin = d.iter().cloned().fold(f64::INFINITY, f64::min);
    if sigma / es.sigma0() / dmax > 1e20 {
        return Some(StopReason::Tolupsigma);
    }
    let tolstag = o.tolstagnation.unwrap_or((100.0 + 100.0 * nf.powf(1.5) / popsize) as u64) as f64;
    let l = (tolstag / 10.0).max(h.histbest.len() as f64 / 10.0);
    if l <= g as f64 {
        let l = l as usize;
        let lambda = p.lambda as f64;
        if g as f64 > nf * (5.0 + 100.0 / lambda)
            && (es.evaluations() - h.evals_at_best) as f64 / lambda > tolstag / 2.0
            && h.histbest.len() > 100
            && 2 * l < h.histbest.len()
            && median(&h.histmedian[..l]) >= median(&h.histmedian[l..2 * l])
            && median(&h.histbest[..l]) >= median(&h.histbest[l..2 * l])
        {
            return Some(StopReason::Tolstagnation);
        }
    }
    if (h.count - h.count_x) as f64 > 20.0 + 0.1 * h.count as f64 {
        return Some(StopReason::Tolxstagnation);
    }
    if (0..n).any(|i| mean[i] == mean[i] + 0.2 * stds[i]) {
        return Some(StopReason::Noeffectcoord);
    }
    let axis = (g as usize) % n;
    let b = es.basis();
    if (0..n).all(|i| mean[i] == mean[i] + 0.1 * sigma * d[axis] * b[i * n + axis]) {
        return Some(StopReason::Noeffectaxis);
    }
    if dmax > o.tolconditioncov.sqrt() * dmin {
        return Some(StopReason::Tolconditioncov);
    }
    if h.flat > 1 {
        return Some(StopReason::Tolflatfitness);
    }
    None
}
