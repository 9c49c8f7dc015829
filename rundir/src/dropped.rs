//! `RUN/dropped.json`: what `babble study --keep tables` removed from a finished run
//! to save disk, each file with its SHA-256 and how it comes back. Written before
//! anything is removed, so a run whose files are missing without it was damaged, not
//! trimmed.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

/// The file's name in a run directory.
pub const DROPPED: &str = "dropped.json";

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Dropped {
    /// Why the files went (the study option that dropped them).
    pub why: String,
    /// Path relative to the run directory (`cma-babbling/q_cma.parquet`) → the file.
    pub files: BTreeMap<String, DroppedFile>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DroppedFile {
    pub sha256: String,
    /// What brings it back, bit for bit.
    pub back: String,
}

impl Dropped {
    /// The run's record of dropped files; empty when it has none (or an unreadable one,
    /// which then vouches for nothing).
    pub fn read(run: &Path) -> Dropped {
        babble_files::read(&run.join(DROPPED), babble_files::RECORD_LIMIT, "dropped-files record")
            .ok()
            .and_then(|b| serde_json::from_slice(&b).ok())
            .unwrap_or_default()
    }

    /// Whether `relative` (`stage/table.parquet`) was dropped with hash `sha256`.
    pub fn vouches(&self, relative: &str, sha256: &str) -> bool {
        self.files.get(relative).is_some_and(|f| f.sha256 == sha256)
    }

    /// Whether the run holds the file `relative` names (at `path`) as written with
    /// `sha256`: there with that hash, or absent and dropped with it.
    pub fn holds(&self, path: &Path, relative: &str, sha256: &str) -> bool {
        match babble_schemas::file_hash(path) {
            Ok(h) => h == sha256,
            Err(_) => !path.exists() && self.vouches(relative, sha256),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vouches_only_for_the_file_and_hash_it_lists() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(Dropped::read(dir.path()), Dropped::default());
        let mut d = Dropped { why: "test".into(), ..Dropped::default() };
        d.files.insert("a/t.parquet".into(), DroppedFile { sha256: "ab".into(), back: "babble run".into() });
        std::fs::write(dir.path().join(DROPPED), serde_json::to_vec(&d).unwrap()).unwrap();
        let read = Dropped::read(dir.path());
        assert!(read.vouches("a/t.parquet", "ab"));
        assert!(!read.vouches("a/t.parquet", "cd") && !read.vouches("b/t.parquet", "ab"));
        let (present, absent) = (dir.path().join("p"), dir.path().join("a/t.parquet"));
        std::fs::write(&present, b"x").unwrap();
        let x = babble_schemas::file_hash(&present).unwrap();
        assert!(read.holds(&present, "p", &x) && !read.holds(&present, "p", "ab"));
        assert!(read.holds(&absent, "a/t.parquet", "ab") && !read.holds(&absent, "a/t.parquet", &x));
        std::fs::write(dir.path().join(DROPPED), b"{ torn").unwrap();
        assert!(!Dropped::read(dir.path()).vouches("a/t.parquet", "ab"));
    }
}
