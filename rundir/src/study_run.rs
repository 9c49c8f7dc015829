//! `RUN/study-run.json`: which planned run of a study a run directory holds, written
//! once the run (and any trimming) finished, removed before it starts over, so a run
//! killed midway never passes for finished.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use babble_schemas::SchemaError;

use crate::RunDir;

/// The file's name in a run directory.
pub const STUDY_RUN: &str = "study-run.json";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyRun {
    pub variant: String,
    pub seed: u64,
    /// The hash of the run's settings in the study's plan.
    pub spec: String,
}

impl RunDir {
    fn study_run_path(&self) -> PathBuf {
        self.root.join(STUDY_RUN)
    }

    /// Which planned run this directory holds; None when it is not finished (or not a
    /// study's run, or the file does not read as one).
    pub fn study_run(&self) -> Option<StudyRun> {
        babble_files::read_text(&self.study_run_path(), babble_files::RECORD_LIMIT, "study run record")
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok())
    }

    pub fn write_study_run(&self, run: &StudyRun) -> Result<(), SchemaError> {
        babble_schemas::write_json_atomic(&self.study_run_path(), run)
    }

    /// The run starts over: it no longer holds a finished planned run.
    pub fn clear_study_run(&self) -> Result<(), SchemaError> {
        let path = self.study_run_path();
        match std::fs::remove_file(&path) {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
            Err(source) => Err(SchemaError::Io { file: path.display().to_string(), action: "remove", source }),
        }
    }
}
