//! The run directory: `RUN_DIR/<instance>/<table>.parquet`, one `stage.json` per
//! instance (written last, so an instance without one never finished), and `manifest.json`.

use std::path::{Path, PathBuf};

use babble_schemas::{TableSchema, file_hash};
use serde::Serialize;

use babble_rundir::{ARM_STATE, StageRecord};

use crate::RunError;

pub struct Store {
    pub root: PathBuf,
}

impl Store {
    pub fn new(root: &Path) -> Self {
        Store { root: root.to_path_buf() }
    }

    pub fn stage_dir(&self, stage: &str) -> PathBuf {
        self.root.join(stage)
    }

    /// Where `instance` keeps its table of contract `schema`.
    pub fn table_path(&self, instance: &str, schema: &TableSchema) -> PathBuf {
        self.stage_dir(instance).join(schema.file_name())
    }

    /// Where `instance` keeps the arm state it ended with.
    pub fn arm_state_path(&self, instance: &str) -> PathBuf {
        self.stage_dir(instance).join(ARM_STATE)
    }

    fn record_path(&self, stage: &str) -> PathBuf {
        self.stage_dir(stage).join(babble_rundir::RECORD_FILE)
    }

    pub fn record(&self, stage: &str) -> Option<StageRecord> {
        self.sealed_record(stage).ok()
    }

    /// The stage's record, or why it cannot be trusted: missing, unsealed, or edited
    /// since the stage sealed it ([`babble_rundir::records`]).
    pub fn sealed_record(&self, stage: &str) -> Result<StageRecord, String> {
        babble_rundir::records::read_record(&self.record_path(stage))
    }

    /// The stored record if it lists exactly the tables `outputs` names and every one is
    /// present with the recorded hash.
    pub fn intact(&self, stage: &str, outputs: &[&TableSchema]) -> Option<StageRecord> {
        self.check(stage, outputs).ok()
    }

    /// [`Store::intact`], or what is wrong: the file that is missing or changed.
    pub fn check(&self, stage: &str, outputs: &[&TableSchema]) -> Result<StageRecord, String> {
        let record_path = self.record_path(stage);
        let record = self.sealed_record(stage)?;
        let names: Vec<&str> = record.outputs.keys().map(String::as_str).collect();
        let mut expected: Vec<&str> = outputs.iter().map(|s| s.name).collect();
        expected.sort_unstable();
        if names != expected {
            return Err(format!(
                "{} lists tables {names:?}, not {expected:?} (written by another version)",
                record_path.display()
            ));
        }
        for (table, hash) in &record.outputs {
            let path = self.stage_dir(stage).join(format!("{table}.parquet"));
            if file_hash(&path).ok().as_ref() != Some(hash) {
                return Err(format!("{} is missing or changed since the stage finished", path.display()));
            }
        }
        if let Some(hash) = &record.arm_state {
            let path = self.arm_state_path(stage);
            if file_hash(&path).ok().as_ref() != Some(hash) {
                return Err(format!("{} is missing or changed since the stage finished", path.display()));
            }
        }
        Ok(record)
    }

    /// Write `record`, sealed with the hash of its content, so an edit is detected.
    pub fn write_record(&self, record: &StageRecord) -> Result<(), RunError> {
        let path = self.record_path(&record.stage);
        let value = serde_json::to_value(record).expect("a record is plain data");
        write_json_atomic(&path, &babble_rundir::records::seal(value))
    }

    /// Drop a stage's record, its declared tables and its arm logs before rerunning it,
    /// so an interrupted rerun is not mistaken for a finished one and nothing of an older
    /// run is left for a later stage (or a person) to read.
    /// With `keep_logs` (a resumed stage) the logs stay: they are what it continues from.
    pub fn invalidate(&self, stage: &str, outputs: &[&TableSchema], keep_logs: bool) -> Result<(), RunError> {
        let mut paths = vec![self.record_path(stage), self.arm_state_path(stage)];
        paths.extend(outputs.iter().map(|s| self.table_path(stage, s)));
        // The arm logs of the previous run of this stage (their number varies with the config).
        if !keep_logs && let Ok(entries) = std::fs::read_dir(self.stage_dir(stage)) {
            paths.extend(entries.flatten().map(|e| e.path()).filter(|p| {
                p.extension().is_some_and(|x| x == "mcap")
                    && p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("arm"))
            }));
        }
        for path in paths {
            match std::fs::remove_file(&path) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(source) => {
                    return Err(RunError::Io { path: path.display().to_string(), action: "remove", source });
                }
            }
        }
        Ok(())
    }
}

pub fn write_json_atomic<T: Serialize>(path: &Path, value: &T) -> Result<(), RunError> {
    Ok(babble_schemas::write_json_atomic(path, value)?)
}
