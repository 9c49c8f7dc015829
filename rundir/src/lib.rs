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
//! RUN/study-run.json             which planned run of a study this directory holds
//! RUN/report.md, report.json     `babble report`'s reproduction table and ledger
//! RUN/.babble-run, .babble.lock  whose directory it is, and who writes it now (lock)
//! ```
//!
//! Every one of these but the arm logs (babble-log names and writes their segments) is
//! named and written here and nowhere else. A record's inputs are
//! keyed by [`InputRef`]; [`records`] reads a sealed record; [`trust`] decides whether a
//! stage's result may be trusted; [`RunDir`] finds and writes a run's files, and the
//! canonical instance of a contract.

pub mod dropped;
mod input;
pub mod lock;
mod manifest;
mod record;
pub mod records;
pub mod settings;
mod study_run;
pub mod trust;

use std::path::{Path, PathBuf};

use babble_schemas::{SchemaError, TableSchema, read_provenance, write_atomic, write_json_atomic};

pub use dropped::{DROPPED, Dropped, DroppedFile};
pub use input::InputRef;
pub use lock::{LOCK_FILE, LockError, MARK_FILE, RunLock};
pub use manifest::{RunReport, StageOutcome};
pub use record::StageRecord;
pub use records::{RECORD_FILE, RecordError};
pub use settings::Setting;
pub use study_run::{STUDY_RUN, StudyRun};
pub use trust::{Distrust, RunCheck, Want};

/// The manifest's file name in a run directory.
pub const MANIFEST: &str = "manifest.json";
/// The file a live stage leaves its simulated arm's end state in.
pub const ARM_STATE: &str = "arm_state.json";
/// `babble report`'s reproduction table and fidelity ledger, as Markdown and as JSON.
pub const REPORT_MD: &str = "report.md";
pub const REPORT_JSON: &str = "report.json";
/// Where `babble figures RUN` draws when not told otherwise.
pub const FIGURES_DIR: &str = "figures";

/// Whether `file_name` is one of a stage's arm logs (`arm.mcap`, `arm.1.mcap`,
/// `arm-3.mcap`, …; babble-log names the segments).
pub fn is_arm_log(file_name: &str) -> bool {
    file_name.starts_with("arm") && file_name.ends_with(".mcap")
}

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
    pub fn manifest(&self) -> Result<Option<RunReport>, RecordError> {
        let path = self.manifest_path();
        match babble_files::read_text(&path, babble_files::RECORD_LIMIT, "manifest") {
            Ok(text) => serde_json::from_str(&text)
                .map(Some)
                .map_err(|e| RecordError::Parse { path: path.clone(), message: e.to_string() }),
            Err(babble_files::ReadError::Io { source, .. }) if source.kind() == std::io::ErrorKind::NotFound => {
                Ok(None)
            }
            Err(e) => Err(RecordError::Read { path, message: e.to_string() }),
        }
    }

    /// An instance's record, its seal checked (what it is worth: [`RunDir::trust`]).
    pub fn record(&self, instance: &str) -> Result<StageRecord, RecordError> {
        records::read_record(&self.record_path(instance))
    }

    /// Where `instance` keeps its table of contract `schema`.
    pub fn table_path(&self, instance: &str, schema: &TableSchema) -> PathBuf {
        self.stage_dir(instance).join(schema.file_name())
    }

    /// Where `instance` keeps the table its record names `table`.
    pub fn output_path(&self, instance: &str, table: &str) -> PathBuf {
        self.stage_dir(instance).join(format!("{table}.parquet"))
    }

    /// Where `instance` keeps the arm state it ended with.
    pub fn arm_state_path(&self, instance: &str) -> PathBuf {
        self.stage_dir(instance).join(ARM_STATE)
    }

    /// Write `instance`'s arm end state.
    pub fn write_arm_state(&self, instance: &str, text: &str) -> Result<(), SchemaError> {
        write_atomic(&self.arm_state_path(instance), text.as_bytes())
    }

    /// Write `record`, sealed with the hash of its content, so an edit is detected.
    /// Written last of a stage's files: a stage without one never finished.
    pub fn write_record(&self, record: &StageRecord) -> Result<(), SchemaError> {
        let value = serde_json::to_value(record).expect("a record is plain data");
        write_json_atomic(&self.record_path(&record.stage), &records::seal(value))
    }

    /// Drop a stage's record, its declared tables and its arm logs before rerunning it,
    /// so an interrupted rerun is not mistaken for a finished one and nothing of an older
    /// run is left for a later stage (or a person) to read. With `keep_logs` (a resumed
    /// stage) the logs stay: they are what it continues from.
    pub fn invalidate(&self, instance: &str, outputs: &[&TableSchema], keep_logs: bool) -> Result<(), SchemaError> {
        let mut paths = vec![self.record_path(instance), self.arm_state_path(instance)];
        paths.extend(outputs.iter().map(|s| self.table_path(instance, s)));
        // The arm logs of the previous run of this stage (their number varies with the config).
        if !keep_logs {
            paths.extend(self.arm_logs(instance));
        }
        for path in paths {
            match std::fs::remove_file(&path) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(source) => {
                    return Err(SchemaError::Io { file: path.display().to_string(), action: "remove", source });
                }
            }
        }
        Ok(())
    }

    /// `instance`'s arm logs, in name order.
    pub fn arm_logs(&self, instance: &str) -> Vec<PathBuf> {
        let mut logs: Vec<PathBuf> = std::fs::read_dir(self.stage_dir(instance))
            .into_iter()
            .flatten()
            .flatten()
            .filter(|e| {
                // A link is removed as a link (never followed into its target).
                e.file_type().is_ok_and(|t| t.is_file() || t.is_symlink())
                    && is_arm_log(&e.file_name().to_string_lossy())
            })
            .map(|e| e.path())
            .collect();
        logs.sort();
        logs
    }

    /// Write the manifest (last of a run: a run without one stopped before its end).
    pub fn write_manifest(&self, report: &RunReport) -> Result<(), SchemaError> {
        write_json_atomic(&self.manifest_path(), report)
    }

    /// The run's record of what a tables-only study dropped (empty when none).
    pub fn dropped(&self) -> Dropped {
        Dropped::read(&self.root)
    }

    /// Record what is about to be dropped (written before anything is removed).
    pub fn write_dropped(&self, dropped: &Dropped) -> Result<(), SchemaError> {
        write_json_atomic(&self.root.join(DROPPED), dropped)
    }

    /// `babble report`'s files: the Markdown and the JSON; returns their paths.
    pub fn write_report<T: serde::Serialize>(
        &self,
        markdown: &str,
        report: &T,
    ) -> Result<(PathBuf, PathBuf), SchemaError> {
        let (md, js) = (self.root.join(REPORT_MD), self.root.join(REPORT_JSON));
        write_atomic(&md, markdown.as_bytes())?;
        write_json_atomic(&js, report)?;
        Ok((md, js))
    }

    /// Where `babble figures RUN` draws by default.
    pub fn figures_dir(&self) -> PathBuf {
        self.root.join(FIGURES_DIR)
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
