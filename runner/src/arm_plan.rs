//! The arm one live instance drives, decided whole before it runs: which arm (the
//! pipeline's, its twin, or the recording's when replaying), from which state, what
//! recorded prefix a resume or replay answers from, and what state it hands on when
//! it ends. [`crate::run`] plans it, prepares it (resume, the stage directory), the
//! stage runs on it, and the record takes its end state: nothing opens an arm after
//! the stage has run.

use std::path::Path;

use crate::arm_spec::ArmSpec;
use crate::arms::{ArmMode, Logs, StageArms};

/// Everything about the arm of one live instance.
pub struct ArmPlan {
    /// The arm: the pipeline's, on its twin, or the one the recording was made on.
    pub spec: ArmSpec,
    pub mode: ArmMode,
    /// The simulated arm's state where the previous live instance left it; None: a
    /// fresh arm (or one that keeps its own state).
    pub start_state: Option<String>,
    /// The recorded prefix a resume continues or a replay answers from.
    pub logs: Logs,
    /// Whether the arm's state passes on to the next live instance (one simulated arm
    /// through the experiment, [`ArmSpec::continues`]).
    pub continues: bool,
    /// What the instance hands on when it never opens its arm: the state it was handed,
    /// or a fresh arm's (set by [`ArmPlan::prepare_handover`]).
    pub handover: Option<String>,
    /// A replayed instance's recorded end state.
    pub replayed_end: Option<String>,
    /// Re-record a replay (not when the directory holds the very logs replayed).
    pub record: bool,
}

impl ArmPlan {
    /// The state a stage that never opens its arm hands on: decided now, with the seed
    /// its arm would have been opened with, so the record needs no arm afterwards.
    pub fn prepare_handover(&mut self, seed: u64) {
        if !self.continues || self.mode == ArmMode::Replay {
            return;
        }
        self.handover = self.start_state.clone().or_else(|| {
            let seed = babble_seeds::derive(seed, &["arm".into()]);
            self.spec.open_plant_at(seed, None).ok().and_then(|p| p.save_state())
        });
    }

    /// The arms the stage opens, writing their logs into `dir`.
    pub fn arms(&mut self, stage: &str, dir: &Path) -> StageArms {
        StageArms {
            mode: self.mode,
            spec: self.spec.clone(),
            stage: stage.to_string(),
            dir: dir.to_path_buf(),
            logs: std::mem::take(&mut self.logs),
            record: self.record,
            used: Default::default(),
            start_state: self.start_state.clone(),
            end_state: Default::default(),
            status: Default::default(),
        }
    }

    /// The state to record as the instance's end: None when the arm keeps its own;
    /// a replay's recorded one; else where its arm stopped (`ended`), or the handover.
    pub fn end_state(&self, ended: Option<String>) -> Option<String> {
        if !self.continues {
            return None;
        }
        if self.mode == ArmMode::Replay {
            return self.replayed_end.clone();
        }
        ended.or_else(|| self.handover.clone())
    }
}
