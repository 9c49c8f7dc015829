//! # babble-runner
//!
//! Runs a pipeline file: builds every stage instance from its configuration, binds
//! each input contract to the instance producing it, derives the order and checks the
//! arm — all before anything moves — then runs the instances in order, each reading
//! its inputs from the run directory, writing its tables atomically with provenance,
//! and recording a cache key (configuration, inputs, seed, arm, and the hash of the
//! kind's code). An instance whose key matches what is stored is skipped.

mod arm_plan;
mod arm_spec;
mod arms;
pub mod derived;
pub mod measured;
mod memory;
mod pipeline;
mod progress;
pub mod registry;
mod run;
mod shipped;

pub use arm_spec::{ArmSettingError, ArmSpec, STAGE_PRESET};
pub use babble_rundir::{LOCK_FILE, MARK_FILE, RunLock};
pub use babble_rundir::{RunReport, StageOutcome, StageRecord};
pub use pipeline::{GraphError, Instance, Pipeline};
pub use run::{RunOptions, run};
pub use shipped::{PipelineSource, SHIPPED, Shipped};

use thiserror::Error;

#[derive(Debug, Error)]
pub enum RunError {
    /// The pipeline file cannot be read or is not a pipeline (TOML, `[arm]`, a table's shape).
    #[error("{0}")]
    Pipeline(String),
    #[error("{origin}: {error}")]
    Graph {
        origin: String,
        #[source]
        error: GraphError,
    },
    /// A stage kind refused an instance's configuration.
    #[error("{origin}: [stages.{instance}] {error}")]
    Config {
        origin: String,
        instance: String,
        #[source]
        error: babble_stage::ConfigError,
    },
    #[error("stage `{stage}` failed: {source}")]
    Stage {
        stage: String,
        #[source]
        source: babble_stage::StageError,
    },
    #[error("{0}")]
    Schema(#[from] babble_schemas::SchemaError),
    #[error("{path}: cannot {action}: {source}")]
    Io {
        path: String,
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
    /// A recorded arm log that cannot be read or replayed.
    #[error("{0}")]
    Log(String),
    #[error("{flag} {name}: not a stage of this pipeline; its stages: {}", instances.join(", "))]
    UnknownInstance { flag: &'static str, name: String, instances: Vec<String> },
    #[error("--from and --only exclude each other")]
    FromAndOnly,
    /// Another process writes the run directory, or it is not babble's to write.
    #[error(transparent)]
    Lock(#[from] babble_rundir::LockError),
    #[error(
        "{flag} {target} uses the stored tables of stage `{instance}`, but {problem}; \
         rerun `{instance}` first (or the pipeline without {flag})"
    )]
    NotStored { flag: &'static str, target: String, instance: String, problem: String },
    #[error(
        "{path}: stage `{instance}` reads `{table}` from `{producer}`, which has not written it; run `{producer}` first"
    )]
    InputMissing { instance: String, table: String, producer: String, path: String },
    #[error(
        "{path}: not the table stage `{producer}` last finished writing (it was interrupted, or the file changed); \
         rerun `{producer}` first"
    )]
    InputChanged { producer: String, path: String },
    #[error(
        "--resume: stage `{instance}` was recorded on {recorded} but the pipeline's arm is {configured}; \
         resume with the arm it was recorded on, or rerun the stage without --resume"
    )]
    ResumeArmChanged { instance: String, recorded: String, configured: String },
    #[error("{dir}: no arm logs (arm*.mcap) to replay; run this stage on an arm first")]
    NoLogs { dir: String },
}
