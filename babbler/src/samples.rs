//! A run's samples as the columns of the `goal-babbling/samples` table.

use babble_schemas::goal_babbling::{SAMPLES, samples};
use babble_schemas::{SchemaError, Table};

use crate::babbling::Sample;

/// The samples of a run as the columns of their table, appended as they come: a run of
/// hours on the robot holds what its table will hold, without an allocation per sample.
#[derive(Debug, Default)]
pub struct SampleColumns {
    t: Vec<f64>,
    /// The phase's label (`goal`, `home`, or `motor` for motor babbling's samples).
    phase: Vec<&'static str>,
    goal: Vec<u32>,
    target: Vec<[f64; 3]>,
    q_cmd: Vec<f64>,
    q_sent: Vec<f64>,
    q: Vec<f64>,
    x: Vec<[f64; 3]>,
    w_dir: Vec<f64>,
    w_eff: Vec<f64>,
    prototypes: Vec<u32>,
    commands: Vec<u32>,
}

impl SampleColumns {
    pub fn with_capacity(samples: usize, width: usize) -> Self {
        let posture = || Vec::with_capacity(samples * width);
        SampleColumns {
            t: Vec::with_capacity(samples),
            phase: Vec::with_capacity(samples),
            goal: Vec::with_capacity(samples),
            target: Vec::with_capacity(samples),
            q_cmd: posture(),
            q_sent: posture(),
            q: posture(),
            x: Vec::with_capacity(samples),
            w_dir: Vec::with_capacity(samples),
            w_eff: Vec::with_capacity(samples),
            prototypes: Vec::with_capacity(samples),
            commands: Vec::with_capacity(samples),
        }
    }

    pub fn push(&mut self, s: &Sample) {
        self.t.push(s.t);
        self.phase.push(s.phase.label());
        self.goal.push(s.goal);
        self.target.push(s.target);
        self.q_cmd.extend_from_slice(&s.q_cmd);
        self.q_sent.extend_from_slice(&s.q_sent);
        self.q.extend_from_slice(&s.q);
        self.x.push(s.x);
        self.w_dir.push(s.w_dir);
        self.w_eff.push(s.w_eff);
        self.prototypes.push(s.prototypes);
        self.commands.push(s.commands);
    }

    /// One command of random motor babbling (stage `motor-babbling`) as a sample: no
    /// goal and no target (the observed position stands for it), learned with weight 1.
    pub fn push_motor(&mut self, step: &babble_arm::Step, posture: u32, prototypes: u32) {
        let o = &step.observation;
        self.t.push(o.t);
        self.phase.push("motor");
        self.goal.push(posture);
        self.target.push(o.x);
        self.q_cmd.extend_from_slice(&step.requested);
        self.q_sent.extend_from_slice(&step.sent);
        self.q.extend_from_slice(&o.q);
        self.x.push(o.x);
        self.w_dir.push(1.0);
        self.w_eff.push(1.0);
        self.prototypes.push(prototypes);
        self.commands.push(1);
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The `goal-babbling/samples` table of these samples (moved, not copied: the peak at
    /// the end of a long run is the run's samples once).
    pub fn into_table(self, width: usize) -> Result<Table, SchemaError> {
        let axis = |v: &[[f64; 3]], k: usize| v.iter().map(|p| p[k]).collect();
        let n = self.len() as u32;
        let w = self.w_dir.iter().zip(&self.w_eff).map(|(d, e)| d * e).collect();
        Table::new(
            &SAMPLES,
            width,
            vec![
                samples::SAMPLE.with((0..n).collect()),
                samples::T.with(self.t),
                samples::PHASE.with(self.phase.iter().map(|p| p.to_string()).collect()),
                samples::GOAL.with(self.goal),
                samples::TX.with(axis(&self.target, 0)),
                samples::TY.with(axis(&self.target, 1)),
                samples::TZ.with(axis(&self.target, 2)),
                samples::Q_CMD.with(self.q_cmd),
                samples::Q_SENT.with(self.q_sent),
                samples::Q.with(self.q),
                samples::X.with(axis(&self.x, 0)),
                samples::Y.with(axis(&self.x, 1)),
                samples::Z.with(axis(&self.x, 2)),
                samples::W_DIR.with(self.w_dir),
                samples::W_EFF.with(self.w_eff),
                samples::W.with(w),
                samples::PROTOTYPES.with(self.prototypes),
                samples::COMMANDS.with(self.commands),
            ],
        )
    }
}
