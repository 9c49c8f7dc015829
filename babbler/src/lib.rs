//! # babble-babbler: directed goal babbling
//!
//! The paper's learner (§II, after Rolf & Steil 2014) as a step function over an
//! explicit state ([`Babbler`]), fed by any [`GoalSource`]: the paper's uniform goals
//! from X_C ([`UniformGoals`]) for `goal-babbling`, the competence-progress tree for
//! `active-goal-babbling`. The exploration noise E(x) ([`noise`]), the settings and their
//! one guard ([`BabblingParams::check`]), and the samples as table columns
//! ([`SampleColumns`]) are here too; the stages own the loop's schedule, evaluation and
//! tables.

pub mod babbling;
pub mod noise;
mod samples;

pub use babbling::{Babbler, BabblingParams, GoalSource, ParamError, Phase, Sample, UniformGoals};
pub use samples::SampleColumns;

/// Bytes a run of `samples` samples holds at once on an arm of `muscles` muscles: its
/// sample columns and the model's prototypes (at most one per sample).
pub fn footprint_bytes(samples: usize, muscles: usize) -> f64 {
    samples as f64 * (185.0 + 56.0 * muscles as f64)
}
