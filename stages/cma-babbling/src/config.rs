//! The kind's configuration, its one guard, and the ceilings it is bounded by.

use babble_stage::{ConfigError, Kind, StageKind};
use serde::{Deserialize, Serialize};

use crate::algorithm::{Params, Sigma0Rule, Stopping};
use crate::goals::GoalSelection;

/// Parameters of stage `cma-babbling`; the defaults are Algorithm 1's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CmaBabblingConfig {
    /// Goals to query, by X_C id (each must be in X_S). Default: `n_goals` chosen over X_S.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goals: Option<Vec<u32>>,
    /// Goals to query by coordinates (m), in addition to `goals`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub positions: Option<Vec<[f64; 3]>>,
    /// How many goals the default selection picks (paper: 10).
    pub n_goals: usize,
    pub alpha: f64,
    pub feedback_steps: usize,
    pub trials: usize,
    /// Population λ. Unset: pycma's default 4 + ⌊3 ln n⌋ for the arm's n muscles (13
    /// for the paper's 24, Algorithm 1's λ), filled in when the pipeline loads.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub popsize: Option<usize>,
    pub radius: f64,
    pub c: f64,
    pub f_target: f64,
    /// A cap on generations per trial; none by default (Algorithm 1 has none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_generations: Option<u64>,
    /// Safety cap on one trial's robot time (s; the paper's trials took 5 min on average).
    pub max_trial_robot_s: f64,
    /// `paper` (a trial ends at f*, or at the robot-time cap) or `pycma` (also pycma's
    /// convergence and stagnation criteria).
    pub stopping: Stopping,
    pub default_sigma: f64,
    /// `variance` (Algorithm 1 as written) or `std` (its square root, in MPa). The
    /// default is `std`, a measured departure: with the literal rule σ0 is about
    /// 0.003 MPa and over 20 seeds no goal's variance widens (docs/fidelity.md).
    pub sigma0_rule: Sigma0Rule,
    /// `paper` (2 goals nearest home, 4 at the edges of X_S, 4 in between, spread
    /// evenly) or `farthest` (farthest-point sampling from the centroid).
    pub goal_selection: GoalSelection,
    /// Run the goals in parallel, each on its own freshly opened simulated arm, instead
    /// of one after another on the arm the experiment continues (the robot's way).
    pub parallel_arms: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The actuation range of the arm the pipeline drives, from the arm when the
    /// pipeline loads (not a key: it is the arm's, and keys nothing).
    #[serde(skip, default = "pam_range")]
    pub range: [f64; 2],
}

fn pam_range() -> [f64; 2] {
    [babble_arm::PRESSURE_MIN, babble_arm::PRESSURE_MAX]
}

impl Default for CmaBabblingConfig {
    fn default() -> Self {
        CmaBabblingConfig {
            goals: None,
            positions: None,
            n_goals: 10,
            alpha: 0.05,
            feedback_steps: 30,
            trials: 5,
            popsize: None,
            radius: 0.02,
            c: 10.0,
            f_target: 0.03,
            max_generations: None,
            max_trial_robot_s: 900.0,
            stopping: Stopping::Paper,
            default_sigma: 0.01,
            sigma0_rule: Sigma0Rule::Std,
            goal_selection: GoalSelection::Paper,
            parallel_arms: false,
            seed: None,
            range: pam_range(),
        }
    }
}

impl CmaBabblingConfig {
    pub(crate) fn params(&self) -> Params {
        Params {
            alpha: self.alpha,
            feedback_steps: self.feedback_steps,
            trials: self.trials,
            popsize: self.popsize,
            radius: self.radius,
            c: self.c,
            f_target: self.f_target,
            max_generations: self.max_generations,
            max_trial_robot_s: self.max_trial_robot_s,
            stopping: self.stopping,
            default_sigma: self.default_sigma,
            sigma0_rule: self.sigma0_rule,
        }
    }
}

pub struct CmaBabbling {
    pub config: CmaBabblingConfig,
}

pub const KIND: StageKind = StageKind::of::<CmaBabbling>();

impl Kind for CmaBabbling {
    const NAME: &'static str = "cma-babbling";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::CmaBabbling;
    type Config = CmaBabblingConfig;

    fn arm_lengths() -> Vec<(&'static str, f64)> {
        // f* = c · (a distance to the goal): a length times c.
        let d = CmaBabblingConfig::default();
        vec![("radius", d.radius), ("f_target", d.f_target)]
    }

    fn arm_commands() -> Vec<(&'static str, f64, i32, i32)> {
        vec![("default_sigma", CmaBabblingConfig::default().default_sigma, 1, 0)]
    }

    fn arm_defaults(config: &mut CmaBabblingConfig, arm: &babble_stage::ArmFacts) {
        config.popsize.get_or_insert(babble_cmaes::StrategyParams::default_lambda(arm.muscles));
        config.range = arm.range;
    }

    fn new(config: CmaBabblingConfig) -> Result<Self, ConfigError> {
        let c = config;
        for (key, v) in [
            ("alpha", c.alpha),
            ("radius", c.radius),
            ("c", c.c),
            ("f_target", c.f_target),
            ("default_sigma", c.default_sigma),
            ("max_trial_robot_s", c.max_trial_robot_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ConfigError::key(key, format!("{v}: must be a positive number")));
            }
        }
        use babble_stage::{check_at_most, check_count, limits};
        check_count("n_goals", c.n_goals, N_GOALS, "paper: 10")?;
        check_count("trials", c.trials, TRIALS_PER_GOAL, "paper: N = 5")?;
        if let Some(popsize) = c.popsize {
            check_count("popsize", popsize, POPSIZE, "paper: λ = 13; unset: 4 + ⌊3 ln n⌋ for n muscles")?;
        }
        check_count("feedback_steps", c.feedback_steps, limits::FEEDBACK_STEPS, "paper: T = 30")?;
        if let Some(g) = c.max_generations {
            let g = usize::try_from(g).unwrap_or(usize::MAX);
            check_count("max_generations", g, MAX_GENERATIONS, "none by default, as in Algorithm 1")?;
        }
        check_at_most("radius", c.radius, limits::RADIUS_MAX, "m")?;
        // At most the whole actuation range, of the arm the pipeline drives.
        check_at_most("default_sigma", c.default_sigma, c.range[1] - c.range[0], "(the arm's command unit)")?;
        check_at_most("max_trial_robot_s", c.max_trial_robot_s, MAX_TRIAL_ROBOT_S, "s")?;
        if c.goals.as_ref().is_some_and(|g| g.len() > N_GOALS[1])
            || c.positions.as_ref().is_some_and(|p| p.len() > N_GOALS[1])
        {
            return Err(ConfigError::key("goals", format!("give at most {} goals", N_GOALS[1])));
        }
        if let Some(p) = c.positions.iter().flatten().find(|p| p.iter().any(|v| !v.is_finite())) {
            return Err(ConfigError::key("positions", format!("{p:?} is not a finite position")));
        }
        Ok(CmaBabbling { config: c })
    }

    fn config(&self) -> &CmaBabblingConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

/// Goals queried: at most 10 000 (paper: 10; each takes N trials of minutes on the robot).
pub const N_GOALS: [usize; 2] = [1, 10_000];
/// CMA-ES trials per goal (paper: N = 5).
pub const TRIALS_PER_GOAL: [usize; 2] = [1, 1000];
/// Population λ: CMA-ES needs two; 10 000 is far past pycma's large-population regime
/// for 24 muscles (paper: 13).
pub const POPSIZE: [usize; 2] = [2, 10_000];
/// A cap on generations, when one is set.
pub const MAX_GENERATIONS: [usize; 2] = [1, 10_000_000];
/// One trial's robot time at most a day (the paper's took 5 minutes).
pub const MAX_TRIAL_ROBOT_S: f64 = 86_400.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_named() {
        assert!((KIND.build)(serde_json::json!({ "f_target": -1.0 })).err().unwrap().to_string().contains("f_target"));
        assert!(
            (KIND.build)(serde_json::json!({ "trial": 3 }))
                .err()
                .unwrap()
                .to_string()
                .contains("unknown field `trial`")
        );
    }
}
