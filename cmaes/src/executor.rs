//! The one ask/evaluate/tell loop, as argmin's executor owns its solver's: the engine
//! ([`Cmaes`]) is a step function over explicit state, and this loop owns everything
//! around it — when to stop (the engine's criteria, then the caller's own rules),
//! what to record after each generation, and how long asking, telling and evaluating
//! took. Callers say what a generation costs and what they observe by implementing
//! [`Problem`]; the engine's random draws all happen in `ask`, once per generation, so
//! a run is the same run whoever drives it.

use std::time::{Duration, Instant};

use crate::engine::{Cmaes, CmaesError};
use crate::stop::StopReason;

/// What a generation just told looks like to observers and stop rules.
pub struct Told<'a> {
    /// The engine after `tell`: σ, the standard deviations, the evaluations so far.
    pub es: &'a Cmaes,
    /// 1 for the first generation.
    pub generation: u64,
    pub candidates: &'a [Vec<f64>],
    /// The candidates' f-values, in ask order.
    pub fitness: &'a [f64],
}

/// What a run of CMA-ES is asked to do.
pub trait Problem {
    type Error;

    /// The f-values of one generation's candidates, in the order asked (`generation`
    /// is 1 for the first).
    fn evaluate(&mut self, generation: u64, candidates: &[Vec<f64>]) -> Result<Vec<f64>, Self::Error>;

    /// After every `tell`, the last generation's included: record what is recorded.
    fn observe(&mut self, told: &Told) -> Result<(), Self::Error> {
        let _ = told;
        Ok(())
    }

    /// A stop rule of the caller's (a robot-time budget), judged after each `tell`
    /// while the engine's own criteria hold none: its name, when it stops the run.
    fn stop(&mut self, told: &Told) -> Option<&'static str> {
        let _ = told;
        None
    }
}

/// A [`Problem`] that is only a function of one generation's candidates.
pub struct Generations<F>(pub F);

impl<F, E> Problem for Generations<F>
where
    F: FnMut(u64, &[Vec<f64>]) -> Result<Vec<f64>, E>,
{
    type Error = E;
    fn evaluate(&mut self, generation: u64, candidates: &[Vec<f64>]) -> Result<Vec<f64>, E> {
        (self.0)(generation, candidates)
    }
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stopped {
    /// One of the engine's termination criteria.
    Engine(StopReason),
    /// One of the problem's own rules, by its name.
    Rule(&'static str),
}

/// Where a run's wall time went.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timing {
    /// Asking and telling: the engine itself.
    pub engine: Duration,
    /// Evaluating candidates: the problem.
    pub evaluating: Duration,
}

/// A finished run: the engine as it ended (best, σ, counts), and why it ended.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub es: Cmaes,
    pub stopped: Stopped,
    pub timing: Timing,
}

/// A run that could not go on: the engine refused a generation's f-values, or the
/// problem failed to evaluate or record one (the remaining candidates are not evaluated).
#[derive(Debug, thiserror::Error)]
pub enum ExecError<E> {
    #[error(transparent)]
    Engine(CmaesError),
    #[error(transparent)]
    Problem(E),
}

impl<E: From<CmaesError>> ExecError<E> {
    /// One error type for a caller whose error holds the engine's.
    pub fn flatten(self) -> E {
        match self {
            ExecError::Engine(e) => E::from(e),
            ExecError::Problem(e) => e,
        }
    }
}

/// Run `es` on `problem` until the engine or the problem stops it.
pub fn run<P: Problem>(mut es: Cmaes, problem: &mut P) -> Result<Outcome, ExecError<P::Error>> {
    let mut timing = Timing::default();
    loop {
        if let Some(reason) = es.stop() {
            return Ok(Outcome { es, stopped: Stopped::Engine(reason), timing });
        }
        let t0 = Instant::now();
        let candidates = es.ask();
        let generation = es.generation() + 1;
        let t1 = Instant::now();
        let fitness = problem.evaluate(generation, &candidates).map_err(ExecError::Problem)?;
        let t2 = Instant::now();
        es.tell(&fitness).map_err(ExecError::Engine)?;
        timing.engine += (t1 - t0) + t2.elapsed();
        timing.evaluating += t2 - t1;
        let told = Told { es: &es, generation, candidates: &candidates, fitness: &fitness };
        let rule = if es.stop().is_none() { problem.stop(&told) } else { None };
        problem.observe(&told).map_err(ExecError::Problem)?;
        if let Some(name) = rule {
            return Ok(Outcome { es, stopped: Stopped::Rule(name), timing });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Options, functions};

    /// The executor's run is the hand-written loop's, draw for draw, and a caller's rule
    /// stops it after the generation it fires on, observed.
    #[test]
    fn the_executor_runs_the_hand_written_loop_and_a_rule_stops_it() {
        let es = || Cmaes::new(&[0.5; 6], 0.3, Options { seed: 7, ..Options::default() }).unwrap();
        let mut by_hand = es();
        while by_hand.stop().is_none() {
            let xs = by_hand.ask();
            let fs: Vec<f64> = xs.iter().map(|x| functions::rosen(x)).collect();
            by_hand.tell(&fs).unwrap();
        }
        let mut f = Generations(|_, xs: &[Vec<f64>]| Ok::<_, ()>(xs.iter().map(|x| functions::rosen(x)).collect()));
        let out = run(es(), &mut f).unwrap();
        assert_eq!(out.stopped, Stopped::Engine(by_hand.stop().unwrap()));
        assert_eq!(out.es.best().1.to_bits(), by_hand.best().1.to_bits());
        assert_eq!(out.es.evaluations(), by_hand.evaluations());

        struct Three(Vec<u64>);
        impl Problem for Three {
            type Error = std::convert::Infallible;
            fn evaluate(&mut self, _: u64, xs: &[Vec<f64>]) -> Result<Vec<f64>, Self::Error> {
                Ok(xs.iter().map(|x| functions::sphere(x)).collect())
            }
            fn observe(&mut self, told: &Told) -> Result<(), Self::Error> {
                self.0.push(told.generation);
                Ok(())
            }
            fn stop(&mut self, told: &Told) -> Option<&'static str> {
                (told.generation == 3).then_some("three")
            }
        }
        let mut three = Three(Vec::new());
        let out = run(es(), &mut three).unwrap();
        assert_eq!((out.stopped, three.0), (Stopped::Rule("three"), vec![1, 2, 3]));
        assert_eq!(out.es.generation(), 3);
    }

    #[test]
    fn a_failing_evaluation_stops_the_run_with_its_error() {
        let es = Cmaes::new(&[0.5; 3], 0.3, Options::default()).unwrap();
        let mut f = Generations(
            |g, _: &[Vec<f64>]| if g < 2 { Ok((0..7).map(f64::from).collect()) } else { Err("the arm went away") },
        );
        match run(es, &mut f) {
            Err(ExecError::Problem(e)) => assert_eq!(e, "the arm went away"),
            other => panic!("{:?}", other.map(|o| o.stopped)),
        }
    }
}
