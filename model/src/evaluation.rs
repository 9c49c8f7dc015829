//! Reaching errors of the model on a goal set, as the rows of an evaluation table:
//! what goal babbling records on X_C and outlier cutting on X_S.

use babble_arm::{Arm, ArmError};
use babble_schemas::goal_babbling::evaluation;
use babble_schemas::{SchemaError, Table, TableSchema};

use crate::feedback::{Feedback, feedback, reach};
use crate::llm::Llm;

/// Rows of an evaluation table, built up as a stage reaches for goals with the model.
#[derive(Debug, Default)]
pub struct Evaluation {
    checkpoint: Vec<u32>,
    goal_set: Vec<String>,
    feedback: Vec<bool>,
    goal: Vec<u32>,
    g: [Vec<f64>; 3],
    x: [Vec<f64>; 3],
    error: Vec<f64>,
    steps: Vec<u32>,
    t: Vec<f64>,
}

impl Evaluation {
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        checkpoint: usize,
        set: &str,
        fb: bool,
        id: u32,
        goal: [f64; 3],
        x: [f64; 3],
        error: f64,
        steps: usize,
        t: f64,
    ) {
        self.checkpoint.push(checkpoint as u32);
        self.goal_set.push(set.into());
        self.feedback.push(fb);
        self.goal.push(id);
        for k in 0..3 {
            self.g[k].push(goal[k]);
            self.x[k].push(x[k]);
        }
        self.error.push(error);
        self.steps.push(steps as u32);
        self.t.push(t);
    }

    /// Evaluate every goal of `set`; returns the errors.
    pub fn run(
        &mut self,
        arm: &mut Arm,
        model: &Llm,
        checkpoint: usize,
        set: &str,
        goals: &[(u32, [f64; 3])],
        fb: Option<Feedback>,
    ) -> Result<Vec<f64>, ArmError> {
        let mut errors = Vec::with_capacity(goals.len());
        for &(id, goal) in goals {
            arm.annotate(&babble_arm::Annotation::Focus { goal, target: goal })?;
            let (last, steps) = match fb {
                None => (reach(arm, model, goal)?, 1),
                Some(fb) => {
                    let trace = feedback(arm, model, goal, fb)?;
                    (trace.last().expect("at least one step").clone(), trace.len())
                }
            };
            self.push(checkpoint, set, fb.is_some(), id, goal, last.x, last.error, steps, last.t);
            errors.push(last.error);
        }
        Ok(errors)
    }

    /// The rows as `schema` (`goal-babbling/evaluation` or `outlier-cut/evaluation`, one set of columns).
    pub fn table(self, schema: &'static TableSchema) -> Result<Table, SchemaError> {
        let [gx, gy, gz] = self.g;
        let [x, y, z] = self.x;
        Table::new(
            schema,
            0,
            vec![
                evaluation::CHECKPOINT.with(self.checkpoint),
                evaluation::GOAL_SET.with(self.goal_set),
                evaluation::FEEDBACK.with(self.feedback),
                evaluation::GOAL.with(self.goal),
                evaluation::GX.with(gx),
                evaluation::GY.with(gy),
                evaluation::GZ.with(gz),
                evaluation::X.with(x),
                evaluation::Y.with(y),
                evaluation::Z.with(z),
                evaluation::ERROR.with(self.error),
                evaluation::STEPS.with(self.steps),
                evaluation::T.with(self.t),
            ],
        )
    }
}
