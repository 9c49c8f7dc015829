//! The settings of a kind that readers of other kinds' records show: the report, its
//! fidelity ledger and the study's per-goal facts quote a run's `n_goals` or
//! `components_max` beside the paper's value.
//!
//! A record's configuration is the kind's own type, which lives in its stage crate,
//! above this one; readers name a setting by one of these constants instead of a
//! string, and the runner's tests check every constant against the key list of the
//! kind's configuration, so a misspelt or renamed setting fails a test instead of
//! showing "none".

use serde::de::DeserializeOwned;
use serde_json::Value;

use crate::StageRecord;

/// One setting of one kind: `key` in the configuration of `kind`'s records.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Setting {
    pub kind: &'static str,
    pub key: &'static str,
}

impl Setting {
    /// The value of this setting in `config`, the configuration of a stage of kind
    /// `writer`, as `T`: None when the stage is of another kind, leaves the setting
    /// out (an unset option), or gives it in another type.
    pub fn read<T: DeserializeOwned>(&self, writer: &str, config: &Value) -> Option<T> {
        if writer != self.kind {
            return None;
        }
        config.get(self.key).filter(|v| !v.is_null()).and_then(|v| T::deserialize(v).ok())
    }
}

impl StageRecord {
    /// The value the record's configuration gives `setting` (None when the record is of
    /// another kind, or the configuration leaves the setting out, as for an unset option).
    pub fn setting(&self, setting: Setting) -> Option<&Value> {
        if self.kind != setting.kind {
            return None;
        }
        self.config.get(setting.key).filter(|v| !v.is_null())
    }
}

macro_rules! settings {
    ($($name:ident = $kind:literal . $key:literal;)*) => {
        $(pub const $name: Setting = Setting { kind: $kind, key: $key };)*
        /// Every setting named here (what the runner's tests check).
        pub const ALL: &[Setting] = &[$($name),*];
    };
}

settings! {
    REPEATABILITY_POSTURES = "repeatability"."postures";
    REPEATABILITY_REPEATS = "repeatability"."repeats";
    GOAL_SPACE_POSTURES = "goal-space"."n_postures";
    GOAL_SPACE_GRID = "goal-space"."grid_spacing";
    BABBLING_SAMPLES = "goal-babbling"."samples";
    BABBLING_STEP = "goal-babbling"."step_x";
    BABBLING_EVAL_EVERY = "goal-babbling"."eval_every";
    BABBLING_RADIUS = "goal-babbling"."radius";
    CMA_GOALS = "cma-babbling"."n_goals";
    CMA_TRIALS = "cma-babbling"."trials";
    CMA_MAX_GENERATIONS = "cma-babbling"."max_generations";
    CMA_MAX_TRIAL_ROBOT_S = "cma-babbling"."max_trial_robot_s";
    CMA_GOAL_SELECTION = "cma-babbling"."goal_selection";
    CMA_PARALLEL_ARMS = "cma-babbling"."parallel_arms";
    CMA_RADIUS = "cma-babbling"."radius";
    CMA_F_TARGET = "cma-babbling"."f_target";
    ACTIVE_BOX = "active-goal-babbling"."box";
    GMM_COMPONENTS_MAX = "gmm-fit"."components_max";
    GMM_METHOD = "gmm-fit"."method";
    GMM_DRAWS = "gmm-fit"."draws";
    EVALUATE_PARALLEL_ARMS = "gmm-evaluate"."parallel_arms";
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(kind: &str, config: Value) -> StageRecord {
        StageRecord {
            stage: kind.into(),
            kind: kind.into(),
            code: String::new(),
            key: String::new(),
            config,
            seed: 0,
            version: String::new(),
            arm: String::new(),
            inputs: Default::default(),
            outputs: Default::default(),
            arm_state: None,
            summary: Value::Null,
            wall_seconds: 0.0,
        }
    }

    #[test]
    fn a_setting_is_read_from_its_own_kind_only_and_null_is_unset() {
        let cma = record("cma-babbling", serde_json::json!({"n_goals": 10, "max_generations": null}));
        assert_eq!(cma.setting(CMA_GOALS), Some(&Value::from(10)));
        assert_eq!(cma.setting(CMA_MAX_GENERATIONS), None);
        assert_eq!(cma.setting(CMA_TRIALS), None);
        assert_eq!(record("gmm-fit", serde_json::json!({"n_goals": 3})).setting(CMA_GOALS), None);
        let config = serde_json::json!({"radius": 0.03, "n_goals": "ten"});
        assert_eq!(CMA_RADIUS.read::<f64>("cma-babbling", &config), Some(0.03));
        assert_eq!(CMA_RADIUS.read::<f64>("outlier-cut", &config), None, "another kind's radius");
        assert_eq!(CMA_GOALS.read::<u64>("cma-babbling", &config), None, "another type");
        let mut seen: Vec<(&str, &str)> = ALL.iter().map(|s| (s.kind, s.key)).collect();
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen.len(), ALL.len(), "a setting named twice");
    }
}
