//! # babble-stage: what a stage is
//!
//! A stage is a function from validated parameters and typed input tables to output
//! tables. The runner owns everything around it — reading and hashing inputs,
//! opening the arm, progress, writing, caching — so a stage holds only its algorithm
//! and the adaptation of it to tables (the numerics live in plain modules beside it).

use babble_arm::{Arm, ArmError};
use babble_schemas::{SchemaError, Table, TableSchema};
use serde::Serialize;
use serde::de::DeserializeOwned;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum StageError {
    #[error("{0}")]
    Schema(#[from] SchemaError),
    #[error("arm: {0}")]
    Arm(#[from] ArmError),
    #[error("stage `{stage}` needs table `{table}` of stage `{from}`, which is not available; run `{from}` first")]
    MissingInput { stage: &'static str, from: &'static str, table: &'static str },
    #[error("stage `{0}` talks to the arm, but no arm is configured")]
    NoArm(&'static str),
    #[error("{0}")]
    Failed(String),
}

/// A progress indicator handed to a stage; the runner decides how (or whether) it shows.
pub trait Progress: Send + Sync {
    fn inc(&self, n: u64);
    fn finish(&self);
}

/// What the runner lends a stage while it runs.
pub trait Context {
    /// The stage's seed (derived from the pipeline seed and the stage name unless configured).
    fn seed(&self) -> u64;
    /// An input table, read from the run directory and validated against its contract.
    fn input(&self, schema: &'static TableSchema) -> Result<&Table, StageError>;
    /// Open the configured arm at its home posture. Live stages only.
    fn open_arm(&mut self) -> Result<Arm, StageError>;
    /// Whether the configured arm can be opened many times independently (a simulator):
    /// then a stage may run independent trials in parallel, each on its own arm.
    fn arms_are_independent(&self) -> bool;
    /// Open an independent arm whose noise stream is derived from the stage seed and `stream`.
    fn open_arm_stream(&mut self, stream: u64) -> Result<Arm, StageError>;
    /// The stage's own directory in the run, for files that are not tables (figures).
    fn stage_dir(&self) -> std::path::PathBuf;
    /// A progress bar of `len` steps counting `unit`s.
    fn progress(&self, len: u64, unit: &'static str) -> Box<dyn Progress>;
}

/// What a stage returns: its tables and the headline numbers it reports.
pub struct Outputs {
    pub tables: Vec<Table>,
    pub summary: serde_json::Value,
}

pub trait Stage: Send + Sync {
    fn name(&self) -> &'static str;
    /// Tables this stage reads (each names its writing stage).
    fn inputs(&self) -> Vec<&'static TableSchema>;
    /// Tables this stage writes.
    fn outputs(&self) -> Vec<&'static TableSchema>;
    /// Whether the stage moves the arm (its cache key then includes the arm).
    fn live(&self) -> bool;
    /// The validated configuration as canonical JSON.
    fn config_json(&self) -> String;
    /// A seed given in the stage's own configuration, overriding the derived one.
    fn seed_override(&self) -> Option<u64> {
        None
    }
    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError>;
}

/// How the runner builds a stage from its table in a pipeline file.
pub struct StageKind {
    pub name: &'static str,
    /// Parse and validate a configuration (JSON object); errors name the bad key and list the valid ones.
    pub build: fn(serde_json::Value) -> Result<Box<dyn Stage>, String>,
}

/// Deserialize a stage configuration with a message that names the stage and the key.
pub fn parse_config<T: DeserializeOwned>(stage: &str, value: serde_json::Value) -> Result<T, String> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        if path == "." || path.is_empty() {
            format!("[stages.{stage}]: {}", e.inner())
        } else {
            format!("[stages.{stage}] key `{path}`: {}", e.inner())
        }
    })
}

/// Canonical JSON of a configuration.
pub fn config_json<T: Serialize>(config: &T) -> String {
    babble_schemas::canonical_json(config)
}
