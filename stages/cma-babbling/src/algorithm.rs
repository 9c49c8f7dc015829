//! Algorithm 1 of the paper for one queried goal, over an arm and the learned model.
//! Pure of tables and files: the stage adapts it.

use babble_arm::{Arm, ArmError};
use babble_model::{Feedback, Llm, dist2, feedback_from};
use serde::{Deserialize, Serialize};

use babble_cmaes::{Cmaes, Options, StopOptions, Stopped, Told};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Feedback gain α (paper: 0.05).
    pub alpha: f64,
    /// Feedback steps T (paper: 30).
    pub feedback_steps: usize,
    /// Trials N, one per neighbouring goal (paper: 5).
    pub trials: usize,
    /// CMA-ES population λ (paper: 13); None: the engine's 4 + ⌊3 ln n⌋.
    pub popsize: Option<usize>,
    /// Radius r of "local" (m; paper: 0.02).
    pub radius: f64,
    /// Objective scale c in f = c·‖x* − x‖ (paper: 10).
    pub c: f64,
    /// Target f* (paper: 0.03, i.e. 3 mm).
    pub f_target: f64,
    /// Cap on generations (None: Algorithm 1, which has none).
    pub max_generations: Option<u64>,
    /// Safety cap on a trial's robot time (s), feedback phase included: Algorithm 1
    /// runs a trial until f*, which a goal at the edge of the task space may never give.
    pub max_trial_robot_s: f64,
    /// Which criteria besides f* end a trial.
    pub stopping: Stopping,
    /// σ0 when Q_x̂ ∪ Q_fb has fewer than two postures.
    pub default_sigma: f64,
    /// How σ0 follows from the mean per-muscle variance v of Q_x̂ ∪ Q_fb.
    pub sigma0_rule: Sigma0Rule,
}

/// Algorithm 1 writes σ = mean(var(Q_x̂ ∪ Q_fb)): a variance (MPa²) used as a step
/// size (MPa). `Variance` takes it literally; `Std` takes √v, the step size in the
/// pressures' own unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Sigma0Rule {
    Variance,
    Std,
}

/// `Paper`: Algorithm 1 stops a trial at f* only; besides it, only the robot-time cap
/// and the engine's guards against numerical breakdown (an ill-conditioned covariance,
/// a diverging σ) end a trial. `Pycma`: also pycma's convergence and stagnation
/// criteria (tolfun, tolx, tolstagnation, …) and its default iteration cap.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Stopping {
    Paper,
    Pycma,
}

/// A posture with where it put the marker.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub id: u32,
    pub q: Vec<f64>,
    pub x: [f64; 3],
}

#[derive(Debug, Clone, PartialEq)]
pub struct Generation {
    pub generation: u32,
    pub sigma: f64,
    pub best_f: f64,
    pub mean_f: f64,
    pub min_std: f64,
    pub max_std: f64,
    pub evaluations: u32,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    pub generation: u32,
    pub index: u32,
    pub q_cmd: Vec<f64>,
    pub q: Vec<f64>,
    pub x: [f64; 3],
    pub f: f64,
    pub collected: bool,
    pub t: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    pub trial: u32,
    pub neighbour: u32,
    pub feedback_samples: u32,
    pub feedback_best_error: f64,
    pub sigma0: f64,
    pub init: &'static str,
    pub best_f: f64,
    pub reached: bool,
    pub stop: &'static str,
    pub generations: Vec<Generation>,
    pub evaluations: Vec<Evaluation>,
}

/// Mean over muscles of the per-muscle (population) variance.
pub fn mean_variance(qs: &[&[f64]]) -> Option<f64> {
    if qs.len() < 2 {
        return None;
    }
    let m = qs[0].len();
    let n = qs.len() as f64;
    let mut total = 0.0;
    for i in 0..m {
        let mean = qs.iter().map(|q| q[i]).sum::<f64>() / n;
        total += qs.iter().map(|q| (q[i] - mean).powi(2)).sum::<f64>() / n;
    }
    Some(total / m as f64)
}

/// One trial's CMA-ES on the arm: each candidate reached in ask order (the arm is path
/// dependent), the trial's robot time capped, every generation logged.
struct TrialRun<'a> {
    arm: &'a mut Arm,
    x_star: [f64; 3],
    p: &'a Params,
    trial: usize,
    /// Robot time at the trial's start (None: no feedback step observed).
    t_start: Option<f64>,
    generations: Vec<Generation>,
    evaluations: Vec<Evaluation>,
}

impl babble_cmaes::Problem for TrialRun<'_> {
    type Error = ArmError;

    fn evaluate(&mut self, generation: u64, candidates: &[Vec<f64>]) -> Result<Vec<f64>, ArmError> {
        let mut fs = Vec::with_capacity(candidates.len());
        for (k, q) in candidates.iter().enumerate() {
            let steps = self.arm.reach(q)?;
            let o = &steps.last().expect("at least one step").observation;
            let d = dist2(self.x_star, o.x).sqrt();
            let f = self.p.c * d;
            fs.push(f);
            self.evaluations.push(Evaluation {
                generation: generation as u32,
                index: k as u32,
                q_cmd: q.clone(),
                q: o.q.clone(),
                x: o.x,
                f,
                collected: d < self.p.radius,
                t: o.t,
            });
        }
        Ok(fs)
    }

    /// The trial's robot-time budget, once the engine would go on.
    fn stop(&mut self, _: &Told) -> Option<&'static str> {
        let t_now = self.evaluations.last().map_or(0.0, |e| e.t);
        (t_now - self.t_start.unwrap_or(t_now) >= self.p.max_trial_robot_s).then_some("max_trial_robot_s")
    }

    fn observe(&mut self, told: &Told) -> Result<(), ArmError> {
        let es = told.es;
        let (min_std, max_std) = es.std_range();
        let fs = told.fitness;
        let best_f = fs.iter().cloned().fold(f64::INFINITY, f64::min);
        let generation = told.generation as u32;
        self.arm.event(
            "generation",
            serde_json::json!({ "trial": self.trial, "generation": generation, "sigma": es.sigma(), "best_f": best_f })
                .to_string(),
        )?;
        self.arm.annotate(&babble_arm::Annotation::Metric {
            name: babble_arm::annotation::metric::SIGMA,
            value: es.sigma(),
        })?;
        self.generations.push(Generation {
            generation,
            sigma: es.sigma(),
            best_f,
            mean_f: fs.iter().sum::<f64>() / fs.len() as f64,
            min_std,
            max_std,
            evaluations: es.evaluations() as u32,
        });
        Ok(())
    }
}

/// Run the N trials of Algorithm 1 for goal `x_star`.
pub fn run_goal(
    arm: &mut Arm,
    model: &Llm,
    x_star: [f64; 3],
    neighbours: &[(u32, [f64; 3])],
    local: &[Sample],
    p: &Params,
    seed: u64,
) -> Result<Vec<Trial>, ArmError> {
    let n_muscles = arm.info().n_muscles();
    let [lo, hi] = arm.info().pressure_range;
    let mut trials = Vec::with_capacity(neighbours.len());
    for (trial, &(neighbour, start)) in neighbours.iter().enumerate().take(p.trials) {
        // Feedback controller from the neighbour towards x* (no anti-windup: as in Algorithm 1).
        let fb = Feedback { gain: p.alpha, steps: p.feedback_steps, max_shift: f64::INFINITY };
        let trace = feedback_from(arm, model, x_star, start, fb)?;
        // Robot time at the trial's start: its first observation, less one command period.
        let t_start = trace.first().map(|r| r.t - 1.0 / arm.info().command_rate_hz);
        let q_fb: Vec<_> = trace.iter().filter(|r| r.error < p.radius).collect();
        let best_of = |rs: &mut dyn Iterator<Item = &babble_model::Reach>| {
            rs.min_by(|a, b| a.error.total_cmp(&b.error)).cloned().expect("the controller reaches at least once")
        };
        let (start_reach, mut init) = if q_fb.is_empty() {
            (best_of(&mut trace.iter()), "trace")
        } else {
            (best_of(&mut q_fb.iter().copied()), "qfb")
        };
        let pool: Vec<&[f64]> =
            local.iter().map(|s| s.q.as_slice()).chain(q_fb.iter().map(|r| r.q.as_slice())).collect();
        let sigma0 = match mean_variance(&pool) {
            Some(v) if v > 0.0 => match p.sigma0_rule {
                Sigma0Rule::Variance => v,
                Sigma0Rule::Std => v.sqrt(),
            },
            _ => {
                init = "default_sigma";
                p.default_sigma
            }
        };
        let options = Options {
            lambda: p.popsize,
            bounds: Some((vec![lo; n_muscles], vec![hi; n_muscles])),
            stop: StopOptions {
                ftarget: Some(p.f_target),
                maxiter: p.max_generations.or(if p.stopping == Stopping::Paper { Some(u64::MAX) } else { None }),
                convergence: p.stopping == Stopping::Pycma,
                ..StopOptions::default()
            },
            seed: babble_seeds::derive(seed, &["trial".into(), (trial as u64).into()]),
        };
        let es = Cmaes::new(&start_reach.q, sigma0, options).expect("a finite start in range and a positive σ0");
        arm.event(
            "trial",
            serde_json::json!({ "x_star": x_star, "trial": trial, "neighbour": neighbour, "sigma0": sigma0, "init": init })
                .to_string(),
        )?;
        arm.annotate(&babble_arm::Annotation::Focus { goal: x_star, target: x_star })?;
        let mut run =
            TrialRun { arm: &mut *arm, x_star, p, trial, t_start, generations: Vec::new(), evaluations: Vec::new() };
        let outcome = babble_cmaes::run(es, &mut run).map_err(|e| match e {
            babble_cmaes::ExecError::Problem(e) => e,
            babble_cmaes::ExecError::Engine(e) => panic!("λ finite f-values: {e}"),
        })?;
        let TrialRun { generations, evaluations, .. } = run;
        let best_f = outcome.es.best().1;
        let stop = match outcome.stopped {
            Stopped::Rule(rule) => rule,
            Stopped::Engine(babble_cmaes::StopReason::Maxiter) => "max_generations",
            Stopped::Engine(reason) => reason.label(),
        };
        trials.push(Trial {
            trial: trial as u32,
            neighbour,
            feedback_samples: q_fb.len() as u32,
            feedback_best_error: best_of(&mut trace.iter()).error,
            sigma0,
            init,
            best_f,
            reached: best_f <= p.f_target,
            stop,
            generations,
            evaluations,
        });
    }
    Ok(trials)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_variance_is_the_population_variance_averaged() {
        let a = [0.1, 0.2];
        let b = [0.3, 0.2];
        let v = mean_variance(&[&a, &b]).unwrap();
        assert!((v - (0.01 + 0.0) / 2.0).abs() < 1e-15);
        assert_eq!(mean_variance(&[&a]), None);
    }
}
