//! # babble-runner
//!
//! Runs a pipeline file: builds every stage instance from its configuration, binds
//! each input contract to the instance producing it, derives the order and checks the
//! arm — all before anything moves — then runs the instances in order, each reading
//! its inputs from the run directory, writing its tables atomically with provenance,
//! and recording a cache key (configuration, inputs, seed, arm, and the hash of the
//! kind's code). An instance whose key matches what is stored is skipped.

mod arms;
mod pipeline;
mod progress;
pub mod registry;
mod run;
mod store;

pub use pipeline::{ArmSpec, GraphError, Instance, Pipeline};
pub use run::{RunOptions, RunReport, StageOutcome, run};
pub use store::{StageRecord, Store};

use thiserror::Error;

#[derive(Debug, Error)]
pub enum RunError {
    #[error("{0}")]
    Pipeline(String),
    #[error("{origin}: {error}")]
    Graph {
        origin: String,
        #[source]
        error: GraphError,
    },
    #[error("{0}")]
    Io(String),
    #[error("stage `{stage}` failed: {source}")]
    Stage {
        stage: String,
        #[source]
        source: babble_stage::StageError,
    },
    #[error("{0}")]
    Schema(#[from] babble_schemas::SchemaError),
    #[error("{0}")]
    Options(String),
}
