//! A stage's record on disk: `stage.json`, sealed with the SHA-256 of its own content,
//! so an edit is detected ([`crate::trust`] decides what a sealed record is worth).

use std::path::{Path, PathBuf};

use serde_json::Value;

use babble_schemas::{canonical_json, sha256_hex};

use crate::StageRecord;

/// A stage's record in its directory.
pub const RECORD_FILE: &str = "stage.json";
/// The record's key holding its seal.
pub const SEAL_KEY: &str = "record_hash";

/// The seal of `record`: the hash of its canonical JSON without the seal.
pub fn record_seal(record: &Value) -> String {
    let mut unsealed = record.clone();
    if let Some(map) = unsealed.as_object_mut() {
        map.remove(SEAL_KEY);
    }
    sha256_hex(canonical_json(&unsealed).as_bytes())
}

/// `record` with its seal set.
pub fn seal(mut record: Value) -> Value {
    let seal = record_seal(&record);
    if let Some(map) = record.as_object_mut() {
        map.insert(SEAL_KEY.into(), Value::String(seal));
    }
    record
}

/// Why a record cannot be read back as its stage wrote it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordError {
    /// Missing, not a regular file, too large: the reader's own words.
    #[error("{message}")]
    Read { path: PathBuf, message: String },
    #[error("{} does not parse: {message}", .path.display())]
    Parse { path: PathBuf, message: String },
    #[error("{} has no `{SEAL_KEY}` (an older babble wrote it): rerun its stage", .path.display())]
    Unsealed { path: PathBuf },
    #[error(
        "{} was changed after its stage wrote it (its content no longer matches its `{SEAL_KEY}`): rerun the \
         stage rather than edit its record",
        .path.display()
    )]
    Edited { path: PathBuf },
    #[error("{} is not a stage record: {message}", .path.display())]
    NotARecord { path: PathBuf, message: String },
}

impl RecordError {
    /// Whether the record is simply not there (the stage never finished, or never ran).
    pub fn is_missing(&self) -> bool {
        matches!(self, RecordError::Read { path, .. } if !path.exists())
    }
}

/// A record read back, refused when it is missing, does not parse, has no seal (an
/// older babble wrote it) or was changed after it was sealed.
pub fn read_sealed(path: &Path) -> Result<Value, RecordError> {
    let text = babble_files::read_text(path, babble_files::RECORD_LIMIT, "stage record")
        .map_err(|e| RecordError::Read { path: path.to_path_buf(), message: e.to_string() })?;
    let record: Value = serde_json::from_str(&text)
        .map_err(|e| RecordError::Parse { path: path.to_path_buf(), message: e.to_string() })?;
    match record.get(SEAL_KEY).and_then(Value::as_str) {
        None => Err(RecordError::Unsealed { path: path.to_path_buf() }),
        Some(sealed) if sealed != record_seal(&record) => Err(RecordError::Edited { path: path.to_path_buf() }),
        Some(_) => Ok(record),
    }
}

/// A stage record, its seal checked, typed.
pub fn read_record(path: &Path) -> Result<StageRecord, RecordError> {
    let value = read_sealed(path)?;
    serde_json::from_value(value)
        .map_err(|e| RecordError::NotARecord { path: path.to_path_buf(), message: e.to_string() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sealed_record_reads_back_and_an_edited_one_does_not() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RECORD_FILE);
        let record = seal(serde_json::json!({ "stage": "s", "summary": { "mean_m": 0.0474 }, "outputs": {} }));
        std::fs::write(&path, serde_json::to_string_pretty(&record).unwrap()).unwrap();
        assert_eq!(read_sealed(&path).unwrap(), record);
        let edited = std::fs::read_to_string(&path).unwrap().replace("0.0474", "0.0074");
        std::fs::write(&path, edited).unwrap();
        assert!(read_sealed(&path).unwrap_err().to_string().contains("changed after"), "one digit edited");
        std::fs::write(&path, r#"{"stage": "s", "outputs": {}}"#).unwrap();
        assert!(read_sealed(&path).unwrap_err().to_string().contains("no `record_hash`"));
    }
}
