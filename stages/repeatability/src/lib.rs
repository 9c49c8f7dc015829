//! # Stage `repeatability`: the arm's control accuracy D (paper §III)
//!
//! Before learning, the paper tests how precisely the arm returns to a posture: P = 20
//! random postures, each commanded R = 20 times, every round in a fresh random order,
//! and D = 1/P Σ_p 1/R Σ_r ‖x_p^r − x̄_p‖ (1.2 cm on the robot). D is the floor any
//! reaching error is judged against, so it is measured on the arm the run talks to,
//! through the same boundary and log as every live stage.

use babble_schemas::repeatability::{REACHES, reaches};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Outputs, Stage, StageError, StageKind, config_json, parse_config};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RepeatabilityConfig {
    /// Random postures P (paper: 20).
    pub postures: usize,
    /// Repeats R of each posture (paper: 20).
    pub repeats: usize,
    /// Seed of the postures and orders; derived from the pipeline seed when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

impl Default for RepeatabilityConfig {
    fn default() -> Self {
        RepeatabilityConfig { postures: 20, repeats: 20, seed: None }
    }
}

pub struct Repeatability {
    pub config: RepeatabilityConfig,
}

pub const KIND: StageKind = babble_stage::kind!("repeatability", build);

fn build(value: serde_json::Value) -> Result<Box<dyn Stage>, ConfigError> {
    let config: RepeatabilityConfig = parse_config(value)?;
    if config.postures == 0 {
        return Err(ConfigError::key("postures", "0: give at least one posture (paper: 20)"));
    }
    if config.repeats < 2 {
        return Err(ConfigError::key(
            "repeats",
            format!("{}: a spread needs at least 2 repeats (paper: 20)", config.repeats),
        ));
    }
    Ok(Box::new(Repeatability { config }))
}

impl Stage for Repeatability {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&REACHES]
    }

    fn live(&self) -> bool {
        true
    }

    fn config_json(&self) -> String {
        config_json(&self.config)
    }

    fn seed_override(&self) -> Option<u64> {
        self.config.seed
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let mut arm = ctx.open_arm()?;
        let n = arm.info().n_muscles();
        let (p, r) = (self.config.postures, self.config.repeats);
        let bar = ctx.progress(1, "protocol");
        let measured = babble_arm::repeatability::measure(&mut arm, p, r, ctx.seed())?;
        bar.inc(1);
        bar.finish();

        let rows = &measured.reaches;
        let table = Table::new(
            &REACHES,
            n,
            vec![
                reaches::POSTURE.with(rows.iter().map(|r| r.posture as u32).collect()),
                reaches::REPEAT.with(rows.iter().map(|r| r.repeat as u32).collect()),
                reaches::T.with(rows.iter().map(|r| r.t).collect()),
                reaches::Q_TARGET.with(rows.iter().flat_map(|r| r.q_target.iter().copied()).collect()),
                reaches::Q.with(rows.iter().flat_map(|r| r.q.iter().copied()).collect()),
                reaches::X.with(rows.iter().map(|r| r.x[0]).collect()),
                reaches::Y.with(rows.iter().map(|r| r.x[1]).collect()),
                reaches::Z.with(rows.iter().map(|r| r.x[2]).collect()),
                reaches::SPREAD.with(rows.iter().map(|r| r.spread).collect()),
            ],
        )?;
        let worst = measured.per_posture.iter().copied().fold(0.0, f64::max);
        let summary = serde_json::json!({
            "d_m": measured.d,
            "worst_posture_m": worst,
            "postures": p,
            "repeats": r,
            "commands": measured.commands,
            "robot_time_s": measured.robot_time,
        });
        Ok(Outputs { tables: vec![table], summary })
    }
}
