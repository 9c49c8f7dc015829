use babble_arm::Annotation;
use babble_schemas::TableSchema;
use babble_schemas::goal_babbling::{EVALUATION, MODEL, SAMPLES};
use babble_schemas::goal_space::{GOALS, HOME, goals, home};
use babble_schemas::summaries::{self, CurvePoint, Summary};
use babble_schemas::verdict;
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

use babble_model::errors::{mean, median, summary as stats};
use babble_model::{Evaluation, Feedback, model_table};

use babble_babbler::{Babbler, BabblingParams, SampleColumns, UniformGoals};

/// Parameters of stage `goal-babbling`. Defaults: the paper where it says (T, δx,
/// 4000-sample evaluation, r = 0.02 m, 5 Hz); elsewhere values in the range of Rolf
/// et al.'s goal-babbling papers, tuned on the simulated `paper` arm (see README). The
/// babbling keys (`step_x`, `step_q`, `p_home`, `sigma`, `sigma_delta`, `w_eff_cap`,
/// `radius`, `width`, `learning_rate`) are the babbler's own settings, embedded flat.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GoalBabblingConfig {
    /// Learning samples T (paper: 20 000).
    pub samples: usize,
    /// Evaluate the open-loop model on X_C every this many samples (paper: 4000).
    pub eval_every: usize,
    #[serde(flatten)]
    pub babbling: BabblingParams,
    /// Feedback controller gain α (eq. 8; paper: 0.05, the α of §V).
    pub feedback_gain: f64,
    /// Feedback controller steps per goal (paper: T = 30).
    pub feedback_steps: usize,
    /// Anti-windup: largest target shift of the feedback controller (m). None: eq. 8
    /// as written, which has no bound.
    pub feedback_max_shift: Option<f64>,
    pub seed: Option<u64>,
}

impl Default for GoalBabblingConfig {
    fn default() -> Self {
        GoalBabblingConfig {
            samples: 20_000,
            eval_every: 4000,
            babbling: BabblingParams::default(),
            feedback_gain: 0.05,
            feedback_steps: 30,
            feedback_max_shift: None,
            seed: None,
        }
    }
}

impl GoalBabblingConfig {
    pub fn params(&self) -> BabblingParams {
        self.babbling.clone()
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        self.params().check().map_err(|e| ConfigError::key(e.key, e.message))?;
        let shift = self.feedback_max_shift.unwrap_or(1.0);
        if !(shift.is_finite() && shift > 0.0) {
            return Err(ConfigError::key("feedback_max_shift", format!("{shift}: must be a positive number")));
        }
        let gain = self.feedback_gain;
        if !(gain.is_finite() && gain >= 0.0) {
            return Err(ConfigError::key("feedback_gain", format!("{gain}: must be a number ≥ 0")));
        }
        use babble_stage::{check_at_most, check_count, limits};
        check_count("samples", self.samples, limits::SAMPLES, "paper: 20 000")?;
        check_count("eval_every", self.eval_every, limits::SAMPLES, "paper: 4000")?;
        check_count("feedback_steps", self.feedback_steps, limits::FEEDBACK_STEPS, "paper: 30")?;
        check_at_most("feedback_max_shift", self.feedback_max_shift.unwrap_or(0.0), limits::DISTANCE_MAX, "m")?;
        Ok(())
    }

    /// The samples' columns and the model's prototypes (at most one per sample).
    pub fn footprint(&self, muscles: usize) -> babble_stage::Footprint {
        babble_stage::Footprint { keys: "samples", bytes: babble_babbler::footprint_bytes(self.samples, muscles) }
    }
}

pub struct GoalBabbling {
    pub config: GoalBabblingConfig,
}

pub const KIND: StageKind = StageKind::of::<GoalBabbling>();

impl Kind for GoalBabbling {
    const NAME: &'static str = "goal-babbling";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::GoalBabbling;
    type Config = GoalBabblingConfig;

    fn arm_lengths() -> Vec<(&'static str, f64)> {
        let d = GoalBabblingConfig::default().babbling;
        vec![("step_x", d.step_x), ("radius", d.llm.radius), ("width", d.llm.width)]
    }

    fn arm_commands() -> Vec<(&'static str, f64, i32, i32)> {
        babble_babbler::BabblingParams::command_settings(&GoalBabblingConfig::default().babbling)
    }

    fn new(config: GoalBabblingConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(GoalBabbling { config })
    }

    fn config(&self) -> &GoalBabblingConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

impl Stage for GoalBabbling {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&GOALS, &HOME]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&SAMPLES, &MODEL, &EVALUATION]
    }

    fn footprint(&self, muscles: usize) -> Vec<babble_stage::Footprint> {
        vec![self.config.footprint(muscles)]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let goals_table = ctx.input(&GOALS)?;
        let xc: Vec<(u32, [f64; 3])> = goals_table
            .get(goals::GOAL)?
            .iter()
            .copied()
            .zip(goals_table.points(goals::X, goals::Y, goals::Z)?)
            .collect();
        let home_table = ctx.input(&HOME)?;
        if xc.is_empty() || home_table.rows() == 0 {
            return Err(StageError::Insufficient {
                table: "goal-space/goals, goal-space/home".into(),
                message: format!(
                    "{} goals and {} home rows; goal babbling needs goals and a home posture",
                    xc.len(),
                    home_table.rows()
                ),
            });
        }
        let x_home = home_table.points(home::X, home::Y, home::Z)?[0];
        let q_home = home_table.get(home::Q_HOME)?.row(0).to_vec();
        let mut arm = ctx.open_arm()?;
        if arm.info().n_muscles() != q_home.len() {
            return Err(StageError::ArmMismatch {
                table: HOME.id(),
                table_muscles: q_home.len(),
                arm: arm.info().name.clone(),
                arm_muscles: arm.info().n_muscles(),
            });
        }
        let seed = ctx.seed();
        let mut babbler =
            Babbler::new(c.params(), UniformGoals(xc.iter().map(|g| g.1).collect()), x_home, q_home, seed);
        let mut eval = Evaluation::default();
        let mut curve = Vec::new();
        let xc_points: Vec<[f64; 3]> = xc.iter().map(|g| g.1).collect();
        arm.annotate(&Annotation::Spheres {
            ns: "goal_space/X_C",
            centres: &xc_points,
            radii: &vec![0.005; xc_points.len()],
            rgba: [0.2, 0.4, 1.0, 0.8],
        })?;
        let phase = |arm: &mut babble_arm::Arm, phase: &str, set: &str, samples: usize| {
            arm.event("phase", serde_json::json!({ "phase": phase, "set": set, "samples": samples }).to_string())
        };
        phase(&mut arm, "evaluate", "X_C", 0)?;
        let e0 = eval.run(&mut arm, &babbler.model, 0, "X_C", &xc, None)?;
        phase(&mut arm, "babble", "X_C", 0)?;
        curve.push(CurvePoint { samples: 0, mean_m: mean(&e0), median_m: median(&e0) });

        let bar = ctx.progress(c.samples as u64, "samples");
        bar.set_error(mean(&e0));
        let mut samples = SampleColumns::with_capacity(c.samples, arm.info().n_muscles());
        let mut learning_commands = 0u64;
        // On an arm whose holds vary, the robot time the learning steps took, measured.
        let mut learning_robot_s = 0.0;
        for t in 1..=c.samples {
            let before = arm.robot_time();
            let s = babbler.step(&mut arm)?;
            learning_robot_s += arm.robot_time() - before;
            learning_commands += u64::from(s.commands);
            samples.push(&s);
            bar.inc(1);
            if t % c.eval_every == 0 || t == c.samples {
                phase(&mut arm, "evaluate", "X_C", t)?;
                let e = eval.run(&mut arm, &babbler.model, t, "X_C", &xc, None)?;
                phase(&mut arm, "babble", "X_C", t)?;
                curve.push(CurvePoint { samples: t, mean_m: mean(&e), median_m: median(&e) });
                bar.set_error(mean(&e));
                babbler.interrupt();
            }
        }
        bar.finish();

        let model = &babbler.model;
        let fb = Some(Feedback {
            gain: c.feedback_gain,
            steps: c.feedback_steps,
            max_shift: c.feedback_max_shift.unwrap_or(f64::INFINITY),
        });
        arm.annotate(&Annotation::Spheres {
            ns: "prototypes",
            centres: &model.centres,
            radii: &vec![model.params.radius; model.len()],
            rgba: [1.0, 0.6, 0.1, 0.25],
        })?;
        phase(&mut arm, "feedback", "X_C", c.samples)?;
        let xc_fb = eval.run(&mut arm, model, c.samples, "X_C", &xc, fb)?;
        let period = arm.info().command_period();
        let stats_arm = arm.stats();
        let mut summary = summaries::GoalBabbling {
            goals_xc: xc.len(),
            prototypes: model.len(),
            curve,
            xc_feedback: stats(&xc_fb),
            robot_time_s: arm.robot_time(),
            learning_time_s: if arm.info().settles { learning_robot_s } else { learning_commands as f64 * period },
            commands: stats_arm.commands,
            clamps: stats_arm.clamps.range + stats_arm.clamps.step,
            flags: Vec::new(),
        };
        summary.flags = verdict::says(verdict::flags(None, Some(&summary), None, None, &[]));
        let summary = summary.to_json();
        Ok(Outputs {
            tables: vec![samples.into_table(model.dim)?, model_table(model)?, eval.table(&EVALUATION)?],
            summary,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_named() {
        let e = (KIND.build)(serde_json::json!({ "p_home": 1.5 })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("p_home"), "{e}");
        let e = (KIND.build)(serde_json::json!({ "radius": 0.0 })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("radius"), "{e}");
        let e = (KIND.build)(serde_json::json!({ "sigmaa": 0.1 })).err().unwrap().to_string();
        assert!(e.contains("unknown field `sigmaa`") && e.contains("sigma_delta"), "{e}");
        // The embedded babbler's settings keep their flat keys and their names in errors.
        let e = (KIND.build)(serde_json::json!({ "learning_rate": "fast" })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("learning_rate"), "{e}");
        let e = (KIND.build)(serde_json::json!({ "learning_rate": -1.0 })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("learning_rate"), "{e}");
        // Abandoning is active goal babbling's, not the paper's directed goal babbling.
        let e = (KIND.build)(serde_json::json!({ "abandon_after": 5 })).err().unwrap().to_string();
        assert!(e.contains("unknown field `abandon_after`") && e.contains("feedback_max_shift"), "{e}");
        let stage = (KIND.build)(serde_json::json!({ "width": 0.05, "seed": 3 })).unwrap();
        let stored = stage.config_json();
        assert!(stored.contains("\"width\":0.05") && stored.contains("\"learning_rate\":1.0"), "{stored}");
        assert!(!stored.contains("feedback_max_shift") && !stored.contains("llm"), "{stored}");
    }
}
