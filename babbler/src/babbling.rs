//! Directed goal babbling (paper §II, after Rolf & Steil 2014) as a step function over
//! an explicit state: the stage owns the loop, the arm and the tables.
//!
//! Each trial aims at one goal from a [`GoalSource`] (the paper: uniformly from X_C);
//! targets move towards it by δx per sample (eq. 2) and the next goal is drawn once the
//! target is within δx. Instead of a new goal, with probability p_home the arm returns
//! to q_home through postures δq apart (eq. 7). Every command is q* = g(x*) + E(x*)
//! (eq. 1), every observed (x, q) is learned with weight w = w_dir·w_eff (eqs. 3–5).

use babble_arm::{Arm, ArmError};
use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::noise::ExplorationNoise;
use babble_model::{Llm, LlmParams, dist2};

/// Where goals come from, and who hears how each attempt ended.
pub trait GoalSource {
    /// The next goal, drawn after `sample` samples with the hand at `hand`: an id (the
    /// samples table's `goal`) and its position. `rng` is babbling's own stream; a
    /// source with a stream of its own leaves it untouched.
    fn next_goal(&mut self, rng: &mut babble_seeds::StreamRng, sample: usize, hand: [f64; 3]) -> (u32, [f64; 3]);

    /// The attempt at goal `id` ended at sample `sample` (samples learned so far) with
    /// the hand at `x`: `reached` when the targets arrived at the goal, otherwise it
    /// was abandoned (see [`BabblingParams::abandon_after`]).
    fn attempt_ended(&mut self, _id: u32, _x: [f64; 3], _sample: usize, _reached: bool) {}
}

/// The paper's goals: a fixed set (X_C), drawn uniformly, ids their indices.
pub struct UniformGoals(pub Vec<[f64; 3]>);

impl GoalSource for UniformGoals {
    fn next_goal(&mut self, rng: &mut babble_seeds::StreamRng, _sample: usize, _hand: [f64; 3]) -> (u32, [f64; 3]) {
        assert!(!self.0.is_empty(), "goal babbling needs goals (the stage refuses an empty X_C)");
        let i = rng.random_range(0..self.0.len());
        (i as u32, self.0[i])
    }
}

/// Goal babbling's settings, embedded in the stage configurations that babble
/// (`#[serde(flatten)]`), whose keys they keep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BabblingParams {
    /// Target step δx (m per sample; paper: 0.02 at 5 Hz).
    pub step_x: f64,
    /// Home-return step δq (MPa, Euclidean over all muscles).
    pub step_q: f64,
    /// Probability of returning home instead of drawing the next goal.
    pub p_home: f64,
    /// σ of the noise entries (MPa for b, MPa/m for A).
    pub sigma: f64,
    /// σ_Δ of the noise random walk.
    pub sigma_delta: f64,
    /// Upper bound of w_eff (m/MPa).
    pub w_eff_cap: f64,
    #[serde(flatten)]
    pub llm: LlmParams,
    /// Abandon an attempt whose hand has not come δx/4 closer to the goal for this many
    /// samples, and start the next path from the hand instead of the goal. None: the
    /// paper's directed goal babbling, where every path runs to its goal. Not a key of
    /// the embedded settings: a stage that offers it has a key of its own (the paper's
    /// `goal-babbling` does not).
    #[serde(skip)]
    pub abandon_after: Option<usize>,
}

impl BabblingParams {
    /// The settings in the arm's command unit, with their defaults in `d` and the
    /// powers of (command unit, length) they carry, for a stage's `Kind::arm_commands`.
    /// σ and σ_Δ scale as b's entries (MPa); A's entries (MPa/m) share the key and so
    /// the command scale, not the length one.
    pub fn command_settings(d: &BabblingParams) -> Vec<(&'static str, f64, i32, i32)> {
        vec![
            ("step_q", d.step_q, 1, 0),
            ("sigma", d.sigma, 1, 0),
            ("sigma_delta", d.sigma_delta, 1, 0),
            ("w_eff_cap", d.w_eff_cap, -1, 1),
        ]
    }
}

impl Default for BabblingParams {
    /// The paper where it says (δx, r); elsewhere values in the range of Rolf et al.'s
    /// goal-babbling papers, tuned on the simulated `paper` arm (see the goal-babbling
    /// stage's README).
    fn default() -> Self {
        BabblingParams {
            step_x: 0.02,
            step_q: 0.05,
            p_home: 0.1,
            sigma: 0.08,
            sigma_delta: 0.008,
            w_eff_cap: 1.0,
            llm: LlmParams::default(),
            abandon_after: None,
        }
    }
}

/// A babbling setting [`BabblingParams::check`] refuses, under the key a stage's
/// configuration gives it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("key `{key}`: {message}")]
pub struct ParamError {
    pub key: &'static str,
    pub message: String,
}

/// Largest radius of a prototype sphere (m; paper: 0.02): beyond half a metre it holds
/// the whole reach of an arm.
pub const RADIUS_MAX: f64 = 0.5;
/// Largest kernel width or target step (m): a metre spans the reach.
pub const DISTANCE_MAX: f64 = 1.0;

impl BabblingParams {
    /// The one guard of the babbling settings (the keys as `goal-babbling` and
    /// `active-goal-babbling` name them).
    pub fn check(&self) -> Result<(), ParamError> {
        let err = |key, message| Err(ParamError { key, message });
        let positive = [
            ("step_x", self.step_x),
            ("step_q", self.step_q),
            ("radius", self.llm.radius),
            ("width", self.llm.width),
            ("learning_rate", self.llm.rate),
            ("w_eff_cap", self.w_eff_cap),
        ];
        for (key, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return err(key, format!("{v}: must be a positive number"));
            }
        }
        for (key, v) in [("sigma", self.sigma), ("sigma_delta", self.sigma_delta)] {
            if !(v.is_finite() && v >= 0.0) {
                return err(key, format!("{v}: must be a number ≥ 0"));
            }
        }
        if !(0.0..=1.0).contains(&self.p_home) {
            return err("p_home", format!("{}: a probability in [0, 1]", self.p_home));
        }
        let most = [
            ("radius", self.llm.radius, RADIUS_MAX),
            ("width", self.llm.width, DISTANCE_MAX),
            ("step_x", self.step_x, DISTANCE_MAX),
        ];
        for (key, v, max) in most {
            if v > max {
                return err(key, format!("{v}: give at most {max} m"));
            }
        }
        Ok(())
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Goal,
    Home,
}

impl Phase {
    pub fn label(&self) -> &'static str {
        match self {
            Phase::Goal => "goal",
            Phase::Home => "home",
        }
    }
}

/// One learned sample, as the samples table stores it.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub phase: Phase,
    pub goal: u32,
    pub target: [f64; 3],
    pub q_cmd: Vec<f64>,
    pub q_sent: Vec<f64>,
    pub q: Vec<f64>,
    pub x: [f64; 3],
    pub w_dir: f64,
    pub w_eff: f64,
    pub prototypes: u32,
    /// Commands this sample took (more than one when the step bound split it).
    pub commands: u32,
}

impl Sample {
    pub fn w(&self) -> f64 {
        self.w_dir * self.w_eff
    }
}

struct Previous {
    target: [f64; 3],
    x: [f64; 3],
    q: Vec<f64>,
}

/// How the current attempt is going, for abandoning it.
struct Attempt {
    /// Closest the hand came to the goal so far (m).
    best: f64,
    /// Samples since `best` last improved by δx/4.
    stalled: usize,
}

pub struct Babbler<G: GoalSource> {
    pub params: BabblingParams,
    pub model: Llm,
    pub goals: G,
    noise: ExplorationNoise,
    rng: babble_seeds::StreamRng,
    q_home: Vec<f64>,
    x_home: [f64; 3],
    phase: Phase,
    goal: (u32, [f64; 3]),
    target: [f64; 3],
    last_cmd: Vec<f64>,
    previous: Option<Previous>,
    /// The last observed hand position (kept across [`Babbler::interrupt`]).
    last_x: [f64; 3],
    attempt: Attempt,
    learned: usize,
}

impl<G: GoalSource> Babbler<G> {
    /// Start at the home pair (x_home, q_home) with the model g(x_home) = q_home.
    pub fn new(params: BabblingParams, mut goals: G, x_home: [f64; 3], q_home: Vec<f64>, seed: u64) -> Self {
        let mut rng = babble_seeds::stream!(seed, "goal-babbling");
        let noise = ExplorationNoise::new(q_home.len(), params.sigma, params.sigma_delta, &mut rng);
        let model = Llm::new(params.llm, x_home, &q_home);
        let goal = goals.next_goal(&mut rng, 0, x_home);
        Babbler {
            params,
            model,
            goals,
            noise,
            rng,
            last_cmd: q_home.clone(),
            q_home,
            x_home,
            phase: Phase::Goal,
            goal,
            target: x_home,
            previous: None,
            last_x: x_home,
            attempt: Attempt { best: f64::INFINITY, stalled: 0 },
            learned: 0,
        }
    }

    fn new_goal(&mut self) {
        self.goal = self.goals.next_goal(&mut self.rng, self.learned, self.last_x);
        self.attempt = Attempt { best: f64::INFINITY, stalled: 0 };
    }

    /// The hand where it was last observed.
    pub fn hand(&self) -> [f64; 3] {
        self.last_x
    }

    fn abandoned(&self) -> bool {
        self.params.abandon_after.is_some_and(|n| self.attempt.stalled >= n)
    }

    /// Forget the last observation (after the arm was moved for evaluation), so the
    /// next sample's weights are not computed across the jump.
    pub fn interrupt(&mut self) {
        self.previous = None;
    }

    fn next_command(&mut self) -> Vec<f64> {
        let p = self.params.clone();
        if self.phase == Phase::Goal {
            let reached = dist2(self.target, self.goal.1).sqrt() < p.step_x;
            if reached || self.abandoned() {
                self.goals.attempt_ended(self.goal.0, self.last_x, self.learned, reached);
                if !reached {
                    // The next path starts where the hand is, not beyond the reach; the
                    // next sample's Δx* is measured from there, not across the jump.
                    self.target = self.last_x;
                    if let Some(prev) = &mut self.previous {
                        prev.target = self.last_x;
                    }
                }
                if self.rng.random_bool(p.p_home.clamp(0.0, 1.0)) {
                    self.phase = Phase::Home;
                } else {
                    self.new_goal();
                }
            }
        }
        match self.phase {
            Phase::Home => {
                let gap: Vec<f64> = self.q_home.iter().zip(&self.last_cmd).map(|(h, q)| h - q).collect();
                let norm = gap.iter().map(|v| v * v).sum::<f64>().sqrt();
                if norm < p.step_q {
                    // Home: the next trial's targets start from x_home.
                    self.phase = Phase::Goal;
                    self.target = self.x_home;
                    self.new_goal();
                    self.q_home.clone()
                } else {
                    self.last_cmd.iter().zip(&gap).map(|(q, g)| q + p.step_q * g / norm).collect()
                }
            }
            Phase::Goal => {
                let goal = self.goal.1;
                let d = dist2(goal, self.target).sqrt();
                if d > 0.0 {
                    let s = p.step_x.min(d) / d;
                    for (t, g) in self.target.iter_mut().zip(goal) {
                        *t += s * (g - *t);
                    }
                }
                let mut q = self.model.predict(self.target);
                for (qi, e) in q.iter_mut().zip(self.noise.at(self.target)) {
                    *qi += e;
                }
                q
            }
        }
    }

    /// One sample: command, observe, weigh, learn.
    pub fn step(&mut self, arm: &mut Arm) -> Result<Sample, ArmError> {
        let phase_before = self.phase;
        let goal_before = self.goal;
        let mut q_cmd = self.next_command();
        let (goal, target) = match self.phase {
            Phase::Home => (self.x_home, self.x_home),
            Phase::Goal => (self.goal.1, self.target),
        };
        arm.annotate(&babble_arm::Annotation::Focus { goal, target })?;
        if self.phase != phase_before || (self.phase == Phase::Goal && self.goal != goal_before) {
            // Where babbling heads next, for anyone reading the log.
            let data = match self.phase {
                Phase::Home => serde_json::json!({ "phase": "home" }),
                Phase::Goal => {
                    serde_json::json!({ "phase": "goal", "goal_index": self.goal.0, "target": self.goal.1 })
                }
            };
            arm.event("babbling", data.to_string())?;
        }
        // The arm clamps too (and counts it); clamping here keeps the noise from
        // pushing commands ever further outside the range the model can learn.
        let [lo, hi] = arm.info().pressure_range;
        q_cmd.iter_mut().for_each(|v| *v = v.clamp(lo, hi));
        let steps = arm.reach(&q_cmd)?;
        let last = steps.last().expect("at least one step");
        let (x, q) = (last.observation.x, last.observation.q.clone());
        let phase = if phase_before == Phase::Home { Phase::Home } else { self.phase };

        let (w_dir, w_eff) = match &self.previous {
            None => (0.0, 0.0),
            Some(prev) => {
                let dt: Vec<f64> = (0..3).map(|k| self.target[k] - prev.target[k]).collect();
                let dx: Vec<f64> = (0..3).map(|k| x[k] - prev.x[k]).collect();
                let ndt = dt.iter().map(|v| v * v).sum::<f64>().sqrt();
                let ndx = dx.iter().map(|v| v * v).sum::<f64>().sqrt();
                let ndq = q.iter().zip(&prev.q).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
                // Direction is undefined while returning home (the target does not move):
                // those samples are weighed by efficiency alone.
                let w_dir = if phase == Phase::Home {
                    1.0
                } else if ndt > 0.0 && ndx > 0.0 {
                    let cos = dt.iter().zip(&dx).map(|(a, b)| a * b).sum::<f64>() / (ndt * ndx);
                    0.5 * (1.0 + cos)
                } else {
                    0.0
                };
                let w_eff = if ndq > 0.0 { (ndx / ndq).min(self.params.w_eff_cap) } else { 0.0 };
                (w_dir, w_eff)
            }
        };
        self.model.learn(x, &q, w_dir * w_eff);
        self.noise.step(&mut self.rng);
        self.previous = Some(Previous { target: self.target, x, q: q.clone() });
        self.last_cmd = q_cmd.clone();
        self.last_x = x;
        self.learned += 1;
        if phase == Phase::Goal && self.phase == Phase::Goal {
            let d = dist2(x, self.goal.1).sqrt();
            if d < self.attempt.best - self.params.step_x / 4.0 {
                self.attempt = Attempt { best: d, stalled: 0 };
            } else {
                self.attempt.stalled += 1;
            }
        }
        Ok(Sample {
            t: last.observation.t,
            phase,
            goal: self.goal.0,
            target: self.target,
            q_cmd,
            q_sent: last.sent.clone(),
            q,
            x,
            w_dir,
            w_eff,
            prototypes: self.model.len() as u32,
            commands: steps.len() as u32,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::{PlanarArm, Plant, SafetyConfig};
    use babble_model::reach;

    fn planar_goals(arm: &PlanarArm) -> Vec<[f64; 3]> {
        // A 5 cm grid over the region a 10-link arm reaches around its home posture.
        let home = arm.tip(&arm.info().home);
        let mut goals = Vec::new();
        for i in -4..=4 {
            for j in -4..=4 {
                let g = [home[0] - 0.25 + 0.05 * (i + 4) as f64 * 0.5, home[1] + 0.05 * j as f64, 0.0];
                if (g[0] * g[0] + g[1] * g[1]).sqrt() < 0.95 {
                    goals.push(g);
                }
            }
        }
        goals
    }

    fn planar_params() -> BabblingParams {
        // The planar arm is 1 m long and noise-free: larger spheres suit its scale.
        let d = BabblingParams::default();
        BabblingParams { step_x: 0.02, llm: LlmParams { radius: 0.05, width: 0.05, ..d.llm }, ..d }
    }

    #[test]
    fn learns_the_planar_ten_link_arm() {
        let plant = PlanarArm::new(10, 0.5);
        let goals = planar_goals(&plant);
        let home_q = plant.info().home.clone();
        let x_home = plant.tip(&home_q);
        let mut arm = Arm::new(Box::new(plant), SafetyConfig::default());
        let mut b = Babbler::new(planar_params(), UniformGoals(goals.clone()), x_home, home_q, 7);
        let error = |b: &Babbler<UniformGoals>, arm: &mut Arm| {
            goals.iter().map(|g| reach(arm, &b.model, *g).unwrap().error).sum::<f64>() / goals.len() as f64
        };
        let before = error(&b, &mut arm);
        for _ in 0..5000 {
            b.step(&mut arm).unwrap();
        }
        let after = error(&b, &mut arm);
        println!(
            "planar 10-link arm, {} goals: mean error {:.1} cm before, {:.2} cm after 5000 samples",
            goals.len(),
            before * 100.0,
            after * 100.0
        );
        assert!(after < 0.02, "mean error {after} m after 5000 samples");
        assert!(after < before / 5.0);
    }

    #[test]
    fn every_setting_out_of_range_is_named() {
        let d = BabblingParams::default();
        assert_eq!(d.check(), Ok(()));
        let llm = |radius, width, rate| LlmParams { radius, width, rate };
        let bad = [
            ("step_x", BabblingParams { step_x: 0.0, ..d.clone() }),
            ("step_x", BabblingParams { step_x: 1.5, ..d.clone() }),
            ("step_q", BabblingParams { step_q: f64::NAN, ..d.clone() }),
            ("p_home", BabblingParams { p_home: 1.1, ..d.clone() }),
            ("sigma", BabblingParams { sigma: -0.1, ..d.clone() }),
            ("sigma_delta", BabblingParams { sigma_delta: f64::INFINITY, ..d.clone() }),
            ("w_eff_cap", BabblingParams { w_eff_cap: 0.0, ..d.clone() }),
            ("radius", BabblingParams { llm: llm(0.6, 0.04, 1.0), ..d.clone() }),
            ("width", BabblingParams { llm: llm(0.02, -1.0, 1.0), ..d.clone() }),
            ("learning_rate", BabblingParams { llm: llm(0.02, 0.04, 0.0), ..d.clone() }),
        ];
        for (key, p) in bad {
            assert_eq!(p.check().unwrap_err().key, key, "{p:?}");
        }
    }

    #[test]
    fn same_seed_same_samples() {
        let run = |seed| {
            let plant = PlanarArm::new(4, 0.5);
            let goals = planar_goals(&plant);
            let home_q = plant.info().home.clone();
            let x_home = plant.tip(&home_q);
            let mut arm = Arm::new(Box::new(plant), SafetyConfig::default());
            let mut b = Babbler::new(planar_params(), UniformGoals(goals), x_home, home_q, seed);
            (0..300).map(|_| b.step(&mut arm).unwrap()).collect::<Vec<_>>()
        };
        assert_eq!(run(1), run(1));
        assert_ne!(run(1), run(2));
    }
}
