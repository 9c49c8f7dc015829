//! # An ask/tell CMA-ES
//!
//! The full modern algorithm as in Hansen's tutorial (arXiv:1604.00772) with pycma 4.x's
//! defaults: weighted recombination with negative weights (active CMA), cumulative
//! step-size adaptation, rank-one and rank-μ covariance updates, a lazy
//! eigendecomposition, pycma's termination criteria and its default box-bound
//! handling (a smooth transformation, [`bounds`]). Seeded, deterministic, and its
//! whole state is serde data. Nothing here knows about arms or tables.
//!
//! ```
//! use babble_cmaes::{Options, functions, minimize};
//! let es = minimize(functions::sphere, &[0.1; 10], 0.1, Options::default()).unwrap();
//! assert!(es.best().1 < 1e-6, "{:?}", es.stop());
//! ```

pub mod bounds;
mod engine;
pub mod executor;
pub mod functions;
pub mod params;
pub mod stop;

pub use engine::{Cmaes, CmaesError, Options};
pub use executor::{ExecError, Generations, Outcome, Problem, Stopped, Told, run};
pub use params::StrategyParams;
pub use stop::{StopOptions, StopReason};

/// Run to termination on a function ([`run`] with a plain function).
pub fn minimize(f: impl Fn(&[f64]) -> f64, x0: &[f64], sigma0: f64, options: Options) -> Result<Cmaes, CmaesError> {
    let es = Cmaes::new(x0, sigma0, options)?;
    let mut problem = Generations(|_, xs: &[Vec<f64>]| Ok::<_, CmaesError>(xs.iter().map(|x| f(x)).collect()));
    Ok(run(es, &mut problem).map_err(ExecError::flatten)?.es)
}

#[cfg(test)]
mod tests;
