//! # Stage `repeatability`: the arm's control accuracy D (paper §IV, its opening paragraph)
//!
//! Before learning, the paper tests how precisely the arm returns to a posture: P = 20
//! random postures, each commanded R = 20 times, every round in a fresh random order,
//! and D = 1/P Σ_p 1/R Σ_r ‖x_p^r − x̄_p‖ (1.2 cm on the robot). D is the floor any
//! reaching error is judged against, so it is measured on the arm the run talks to,
//! through the same boundary and log as every live stage.

use babble_schemas::repeatability::{REACHES, reaches};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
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

pub const KIND: StageKind = StageKind::of::<Repeatability>();

/// Postures P: at least one (paper: 20), at most 100 000 (20 h of reaches at 5 Hz per repeat).
pub const POSTURES: [usize; 2] = [1, 100_000];
/// Repeats R: a spread needs two (paper: 20), at most 10 000.
pub const REPEATS: [usize; 2] = [2, 10_000];

impl Kind for Repeatability {
    const NAME: &'static str = "repeatability";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::Repeatability;
    type Config = RepeatabilityConfig;

    fn new(config: RepeatabilityConfig) -> Result<Self, ConfigError> {
        babble_stage::check_count("postures", config.postures, POSTURES, "paper: 20")?;
        babble_stage::check_count("repeats", config.repeats, REPEATS, "a spread needs 2; paper: 20")?;
        Ok(Repeatability { config })
    }

    fn config(&self) -> &RepeatabilityConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

impl Stage for Repeatability {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&REACHES]
    }

    /// Every reach is kept until D is computed: its target, sent command and observation.
    fn footprint(&self, muscles: usize) -> Vec<babble_stage::Footprint> {
        let reaches = self.config.postures as f64 * self.config.repeats as f64;
        vec![babble_stage::Footprint { keys: "postures × repeats", bytes: reaches * (150.0 + 24.0 * muscles as f64) }]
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
        let summary = summaries::Repeatability {
            d_m: measured.d,
            worst_posture_m: worst,
            postures: p,
            repeats: r,
            commands: measured.commands,
            robot_time_s: measured.robot_time,
        }
        .to_json();
        Ok(Outputs { tables: vec![table], summary })
    }
}
