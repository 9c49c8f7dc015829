//! # Stage `motor-babbling`: the inverse model learned from random postures alone
//!
//! The standing control for goal babbling (docs/active.md): the same local linear map
//! as goal babbling's (same prototype radius, kernel width and learning rate), fed not
//! by goal-directed movements but by uniform random postures, the classic motor
//! babbling goal babbling was proposed to beat. Every command the arm answers is one
//! sample (x, q) learned with weight 1 (goal babbling's largest, its `w_eff_cap`),
//! via-points included, so the learning samples are the robot commands and a
//! comparison at equal commands is at equal samples.
//!
//! It writes goal babbling's `samples` and `model` (phase `motor`; the target is the
//! observed position, as there is none) and goal-space's `home`, so `babble compare`
//! and every stage that reads a model can take it in goal babbling's place.

use babble_babbler::SampleColumns;
use babble_model::{Llm, LlmParams, model_table};
use babble_schemas::goal_babbling::{MODEL, SAMPLES};
use babble_schemas::goal_space::HOME;
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{TableSchema, home_table};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use rand::RngExt;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MotorConfig {
    /// Learning samples: robot commands, each one learned.
    pub samples: usize,
    /// The local linear map's `radius` r, kernel `width` and `learning_rate` (m, m, —),
    /// goal babbling's settings and defaults, embedded flat.
    #[serde(flatten)]
    pub llm: LlmParams,
    /// Seed of the postures; derived from the pipeline seed when absent.
    pub seed: Option<u64>,
}

impl Default for MotorConfig {
    fn default() -> Self {
        MotorConfig { samples: 10_000, llm: LlmParams::default(), seed: None }
    }
}

pub struct MotorBabbling {
    pub config: MotorConfig,
}

pub const KIND: StageKind = StageKind::of::<MotorBabbling>();

impl Kind for MotorBabbling {
    const NAME: &'static str = "motor-babbling";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::MotorBabbling;
    type Config = MotorConfig;

    fn arm_lengths() -> Vec<(&'static str, f64)> {
        let d = MotorConfig::default().llm;
        vec![("radius", d.radius), ("width", d.width)]
    }

    fn new(config: MotorConfig) -> Result<Self, ConfigError> {
        use babble_stage::{check_count, check_number, limits};
        check_count("samples", config.samples, [1, limits::SAMPLES[1]], "robot commands to learn from")?;
        let llm = &config.llm;
        check_number("radius", llm.radius, [1e-4, limits::DISTANCE_MAX], "m", "goal babbling's: 0.02")?;
        check_number("width", llm.width, [1e-4, limits::DISTANCE_MAX], "m", "goal babbling's: 0.04")?;
        check_number("learning_rate", llm.rate, [1e-6, 1.0], "", "goal babbling's: 1")?;
        Ok(MotorBabbling { config })
    }

    fn config(&self) -> &MotorConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

impl Stage for MotorBabbling {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&SAMPLES, &MODEL, &HOME]
    }

    fn footprint(&self, muscles: usize) -> Vec<babble_stage::Footprint> {
        let bytes = babble_babbler::footprint_bytes(self.config.samples, muscles);
        vec![babble_stage::Footprint { keys: "samples", bytes }]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let mut arm = ctx.open_arm()?;
        let info = arm.info().clone();
        let [lo, hi] = info.pressure_range;
        let q_home = info.home.clone();
        let home = arm.forward(&q_home)?;
        let mut model = Llm::new(c.llm, home.observation.x, &q_home);
        let mut rng = babble_seeds::stream!(ctx.seed(), "motor-babbling", "postures");
        let bar = ctx.progress(c.samples as u64, "samples");
        let mut samples = SampleColumns::with_capacity(c.samples, info.n_muscles());
        let mut posture = 0u32;
        'learning: while samples.len() < c.samples {
            let q: Vec<f64> = (0..info.n_muscles()).map(|_| rng.random_range(lo..=hi)).collect();
            for step in arm.reach(&q)? {
                let o = &step.observation;
                model.learn(o.x, &o.q, 1.0);
                samples.push_motor(&step, posture, model.len() as u32);
                bar.inc(1);
                if samples.len() == c.samples {
                    break 'learning;
                }
            }
            posture += 1;
        }
        bar.finish();
        let stats = arm.stats();
        let summary = summaries::MotorBabbling {
            samples: samples.len(),
            postures: posture as usize + 1,
            prototypes: model.len(),
            commands: stats.commands,
            robot_time_s: arm.robot_time(),
        }
        .to_json();
        let o = &home.observation;
        Ok(Outputs {
            tables: vec![
                samples.into_table(model.dim)?,
                model_table(&model)?,
                home_table(q_home, o.q.clone(), o.x, o.t)?,
            ],
            summary,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_named() {
        for (key, value) in [
            ("samples", serde_json::json!(0)),
            ("radius", serde_json::json!(-1.0)),
            ("width", serde_json::json!(f64::MAX)),
            ("learning_rate", serde_json::json!(2.0)),
        ] {
            let e = (KIND.build)(serde_json::json!({ key: value })).err().unwrap_or_else(|| panic!("{key} accepted"));
            assert_eq!(e.key.as_deref(), Some(key), "{e}");
        }
        assert!((KIND.build)(serde_json::json!({})).is_ok());
    }
}
