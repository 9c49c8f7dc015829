//! # babble-runner
//!
//! Runs a pipeline file: validates every stage's configuration and the arm before
//! anything moves, then runs the stages in pipeline order, each reading its inputs
//! from the run directory, writing its tables atomically with provenance, and
//! recording a cache key. A stage whose key matches what is stored is skipped.

mod arms;
mod pipeline;
mod progress;
pub mod registry;
mod run;
mod store;

pub use pipeline::{ArmSpec, Pipeline};
pub use run::{RunOptions, RunReport, StageOutcome, run};
pub use store::{StageRecord, Store};

use thiserror::Error;

#[derive(Debug, Error)]
pub enum RunError {
    #[error("{0}")]
    Pipeline(String),
    #[error("{0}")]
    Io(String),
    #[error("stage `{stage}` failed: {source}")]
    Stage {
        stage: &'static str,
        #[source]
        source: babble_stage::StageError,
    },
    #[error("{0}")]
    Schema(#[from] babble_schemas::SchemaError),
    #[error("{0}")]
    Options(String),
}
