//! # babble-rundir: the run directory
//!
//! One owner for what a run leaves on disk, below the runner and the stages, so the
//! runner writes it and the study, `babble compare`, the report and the CLI read it
//! through the same types:
//!
//! ```text
//! RUN/manifest.json              what the last `babble run` did (RunReport)
//! RUN/<instance>/stage.json      each finished instance's sealed record (StageRecord)
//! RUN/<instance>/<table>.parquet its tables (contracts in babble-schemas)
//! RUN/<instance>/arm_state.json  a live instance's simulated arm at its end
//! RUN/<instance>/arm*.mcap       its recorded interaction (babble-log)
//! RUN/dropped.json               what a tables-only study removed, and how it comes back
//! ```
//!
//! A record's inputs are keyed by [`InputRef`]; [`records`] decides whether a record
//! can be trusted; [`RunDir`] finds a run's files, and the canonical instance of a
//! contract.

pub mod dropped;
mod input;
mod manifest;
mod record;
pub mod records;
pub mod settings;

use std::path::{Path, PathBuf};

use babble_schemas::{TableSchema, read_provenance};

pub use dropped::{DROPPED, Dropped, DroppedFile};
pub use input::InputRef;
pub use manifest::{RunReport, StageOutcome};
pub use record::StageRecord;
pub use records::{RECORD_FILE, RunCheck, check_run};
pub use settings::Setting;

/// The manifest's file name in a run directory.
pub const MANIFEST: &str = "manifest.json";
/// The file a live stage leaves its simulated arm's end state in.
pub const ARM_STATE: &str = "arm_state.json";

/// A run directory.
#[derive(Debug, Clone, PartialEq)]
pub struct RunDir {
    pub root: PathBuf,
}

impl RunDir {
    pub fn new(root: &Path) -> Self {
        RunDir { root: root.to_path_buf() }
    }

    pub fn stage_dir(&self, instance: &str) -> PathBuf {
        self.root.join(instance)
    }

    pub fn record_path(&self, instance: &str) -> PathBuf {
        self.stage_dir(instance).join(RECORD_FILE)
    }

    pub fn manifest_path(&self) -> PathBuf {
        self.root.join(MANIFEST)
    }

    /// Whether a `babble run` finished here (it writes the manifest last).
    pub fn has_manifest(&self) -> bool {
        self.manifest_path().exists()
    }

    /// The manifest; None when absent (a run stopped before its end), an error when it
    /// does not parse.
    pub fn manifest(&self) -> Result<Option<RunReport>, String> {
        let path = self.manifest_path();
        match std::fs::read_to_string(&path) {
            Ok(text) => serde_json::from_str(&text).map(Some).map_err(|e| format!("{}: {e}", path.display())),
            Err(_) => Ok(None),
        }
    }

    /// An instance's record, its seal checked.
    pub fn record(&self, instance: &str) -> Result<StageRecord, String> {
        records::read_record(&self.record_path(instance))
    }

    /// The file of contract `schema`: `RUN/<kind>/<table>.parquet` when the canonical
    /// instance wrote it, else the one `RUN/<instance>/<table>.parquet` whose provenance
    /// names the contract (another kind may write it: `active-goal-babbling` writes
    /// goal-babbling's). None when absent or ambiguous.
    pub fn find_table(&self, schema: &TableSchema) -> Option<PathBuf> {
        let canonical = self.root.join(schema.kind).join(schema.file_name());
        if canonical.exists() {
            return Some(canonical);
        }
        let mut found: Vec<PathBuf> = std::fs::read_dir(&self.root)
            .ok()?
            .filter_map(|e| e.ok())
            .map(|e| e.path().join(schema.file_name()))
            .filter(|p| {
                p.exists() && read_provenance(p).is_ok_and(|prov| prov.kind == schema.kind && prov.table == schema.name)
            })
            .collect();
        found.sort();
        (found.len() == 1).then(|| found.remove(0))
    }

    /// The instance that wrote contract `schema`'s table (see [`RunDir::find_table`]).
    pub fn instance_of(&self, schema: &TableSchema) -> Option<String> {
        let path = self.find_table(schema)?;
        Some(path.parent()?.file_name()?.to_string_lossy().into_owned())
    }
}
