//! The one rule for whether a stage's result may be trusted, and what mends it.
//!
//! Each finished stage leaves `stage.json`, its record, sealed with the SHA-256 of its
//! own content; it lists the tables it wrote with their hashes and the tables (and arm
//! state) it read with theirs. A stage is trusted when
//!
//! 1. its record's seal holds ([`crate::records`]);
//! 2. its tables and arm state are on disk with the recorded hashes (for a reader, a
//!    file `dropped.json` vouches for with that hash counts as held; the runner, which
//!    rebuilds dropped derived tables before it looks, wants them on disk and exactly
//!    the tables the stage declares);
//! 3. everything it read is still the current table (or arm state) of its producer.
//!
//! [`RunDir::trust`] judges one stage against its producers' sealed records (the runner
//! judges producers first, in pipeline order); [`RunDir::check_run`] judges every stage
//! of a run, dropping consumers of untrusted producers until none is left. The cache,
//! `babble report`, `babble figures`, `babble study --collect` and `babble compare` all
//! ask one of the two.

use std::collections::BTreeMap;
use std::path::PathBuf;

use babble_schemas::TableSchema;

use crate::input::InputRef;
use crate::records::{RECORD_FILE, RecordError};
use crate::{ARM_STATE, Dropped, RunDir, StageRecord};

/// What a stage's result is wanted for.
#[derive(Debug, Clone, Copy)]
pub enum Want<'a> {
    /// Read by a report, figures, a study's collect or a comparison: a file that
    /// `dropped.json` vouches for counts as held.
    Read,
    /// Reused by the runner instead of rerunning the stage: exactly the tables `outputs`
    /// names, each on disk.
    Reuse { outputs: &'a [&'a TableSchema] },
}

/// Why a stage's result is not trusted; each says what mends it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Distrust {
    #[error("tables without a record: the stage never finished (it was killed or failed); rerun it")]
    Unfinished,
    #[error(transparent)]
    Record(#[from] RecordError),
    #[error("{} lists tables {listed:?}, not {expected:?} (written by another version); rerun the stage", .path.display())]
    OtherOutputs { path: PathBuf, listed: Vec<String>, expected: Vec<String> },
    #[error("{} is missing or changed since its stage finished; rerun the stage", .path.display())]
    FileChanged { path: PathBuf },
    #[error(
        "it read {input}, but {producer} {}: its result is out of date; rerun from {producer} \
         (`babble run PIPELINE --out RUN --from {producer}`, or `--resume`)",
        if *.rerun { "was rerun since" } else { "is not finished and trusted" }
    )]
    Stale { input: String, producer: String, rerun: bool },
}

/// Every stage directory of a run: the trusted records, and why the others are not.
#[derive(Debug, Default)]
pub struct RunCheck {
    pub trusted: BTreeMap<String, StageRecord>,
    pub problems: BTreeMap<String, Distrust>,
}

impl RunCheck {
    /// Whether every stage of the run is trusted.
    pub fn is_whole(&self) -> bool {
        self.problems.is_empty()
    }

    /// The problems, one line each, for a message.
    pub fn describe(&self) -> String {
        self.problems.iter().map(|(s, p)| format!("  {s}: {p}")).collect::<Vec<_>>().join("\n")
    }
}

impl RunDir {
    /// Whether `instance`'s result may be used as `want` says (the module's rules), its
    /// inputs judged against its producers' sealed records; whether those producers'
    /// own files still hold is theirs to answer (the runner judges them first, in
    /// pipeline order; [`RunDir::check_run`] judges every stage and follows the chain).
    pub fn trust(&self, instance: &str, want: Want) -> Result<StageRecord, Distrust> {
        let record = self.record(instance)?;
        self.own_files_hold(&record, want)?;
        match stale_input(&record, |producer| self.record(producer).ok()) {
            Some(stale) => Err(stale),
            None => Ok(record),
        }
    }

    /// Every stage directory of the run, judged by the same rule for reading.
    pub fn check_run(&self) -> RunCheck {
        let mut check = RunCheck::default();
        let Ok(entries) = std::fs::read_dir(&self.root) else { return check };
        let mut dirs: Vec<_> = entries.flatten().filter(|e| e.path().is_dir()).collect();
        dirs.sort_by_key(|e| e.file_name());
        for dir in dirs {
            let name = dir.file_name().to_string_lossy().into_owned();
            let path = dir.path();
            if !path.join(RECORD_FILE).exists() {
                let has_tables = std::fs::read_dir(&path)
                    .into_iter()
                    .flatten()
                    .flatten()
                    .any(|f| f.path().extension().is_some_and(|x| x == "parquet"));
                if has_tables {
                    check.problems.insert(name, Distrust::Unfinished);
                }
                continue;
            }
            let judged = self.record(&name).map_err(Distrust::from).and_then(|r| {
                self.own_files_hold(&r, Want::Read)?;
                Ok(r)
            });
            match judged {
                Ok(record) => {
                    check.trusted.insert(name, record);
                }
                Err(problem) => {
                    check.problems.insert(name, problem);
                }
            }
        }
        // Producers come before their consumers, but a fixpoint needs no order: drop every
        // record one of whose inputs is not a trusted producer's current table, until none is.
        loop {
            let stale: Vec<(String, Distrust)> = check
                .trusted
                .iter()
                .filter_map(|(name, record)| {
                    stale_input(record, |p| check.trusted.get(p).cloned()).map(|p| (name.clone(), p))
                })
                .collect();
            if stale.is_empty() {
                return check;
            }
            for (name, problem) in stale {
                check.trusted.remove(&name);
                check.problems.insert(name, problem);
            }
        }
    }

    /// The record's tables and arm state are on disk with the hashes it recorded (and,
    /// for reuse, exactly the declared tables).
    fn own_files_hold(&self, record: &StageRecord, want: Want) -> Result<(), Distrust> {
        let dir = self.stage_dir(&record.stage);
        if let Want::Reuse { outputs } = want {
            let listed: Vec<String> = record.outputs.keys().cloned().collect();
            let mut expected: Vec<String> = outputs.iter().map(|s| s.name.to_string()).collect();
            expected.sort_unstable();
            if listed != expected {
                return Err(Distrust::OtherOutputs { path: self.record_path(&record.stage), listed, expected });
            }
        }
        let mut files: Vec<(String, &String)> =
            record.outputs.iter().map(|(t, h)| (format!("{t}.parquet"), h)).collect();
        if let Some(h) = &record.arm_state {
            files.push((ARM_STATE.into(), h));
        }
        let dropped = match want {
            Want::Read => self.dropped(),
            Want::Reuse { .. } => Dropped::default(),
        };
        for (file, hash) in files {
            let path = dir.join(&file);
            if !dropped.holds(&path, &format!("{}/{file}", record.stage), hash) {
                return Err(Distrust::FileChanged { path });
            }
        }
        Ok(())
    }
}

/// The first input of `record` that is not the current table (or arm state) of its
/// producer as `producer_record` gives it.
fn stale_input(record: &StageRecord, producer_record: impl Fn(&str) -> Option<StageRecord>) -> Option<Distrust> {
    for (input, hash) in record.input_refs() {
        let (producer, current) = match &input {
            // A file outside the run (a recording): hashed in the key, not here.
            InputRef::File(_) => continue,
            InputRef::ArmState { producer } => (producer, producer_record(producer).and_then(|r| r.arm_state)),
            InputRef::Table { instance, table } => {
                (instance, producer_record(instance).and_then(|r| r.outputs.get(table).cloned()))
            }
        };
        if current.as_ref() != Some(hash) {
            let rerun = producer_record(producer).is_some();
            return Some(Distrust::Stale { input: input.to_string(), producer: producer.clone(), rerun });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::records::seal;
    use babble_schemas::file_hash;
    use serde_json::Value;

    #[test]
    fn a_consumer_of_a_rerun_or_unfinished_producer_is_not_trusted() {
        let dir = tempfile::tempdir().unwrap();
        let write = |stage: &str, table: &str, bytes: &[u8], inputs: Value| {
            let d = dir.path().join(stage);
            std::fs::create_dir_all(&d).unwrap();
            std::fs::write(d.join(format!("{table}.parquet")), bytes).unwrap();
            let hash = file_hash(&d.join(format!("{table}.parquet"))).unwrap();
            let record = seal(serde_json::json!({
                "stage": stage, "key": "k", "config": {}, "seed": 1, "version": "0", "arm": "",
                "outputs": { table: hash }, "inputs": inputs, "summary": {}, "wall_seconds": 0.0,
            }));
            std::fs::write(d.join(RECORD_FILE), serde_json::to_string(&record).unwrap()).unwrap();
            hash
        };
        let a = write("a", "t", b"one", serde_json::json!({}));
        write("b", "u", b"two", serde_json::json!({ "a/t": a, "file:/x": "h" }));
        let check = RunDir::new(dir.path()).check_run();
        assert_eq!(check.trusted.keys().collect::<Vec<_>>(), ["a", "b"], "{:?}", check.problems);
        // a reruns and writes another table: b read the old one.
        write("a", "t", b"three", serde_json::json!({}));
        let check = RunDir::new(dir.path()).check_run();
        assert!(check.problems["b"].to_string().contains("a was rerun since"), "{:?}", check.problems);
        // a killed while rerunning: its record gone, a table left.
        std::fs::remove_file(dir.path().join("a").join(RECORD_FILE)).unwrap();
        let check = RunDir::new(dir.path()).check_run();
        assert!(check.problems["a"].to_string().contains("never finished"));
        assert!(check.problems["b"].to_string().contains("a is not finished"));
        assert!(check.trusted.is_empty());
    }

    /// One rule: a whole run trusts what `trust` trusts of each stage alone, dropped and
    /// vouched-for tables count for reading, and reuse wants its declared tables on disk.
    #[test]
    fn trust_and_check_run_agree_and_reuse_wants_the_declared_tables_on_disk() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunDir::new(dir.path());
        let d = dir.path().join("a");
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("t.parquet"), b"one").unwrap();
        let hash = file_hash(&d.join("t.parquet")).unwrap();
        let record = seal(serde_json::json!({
            "stage": "a", "key": "k", "config": {}, "seed": 1, "version": "0", "arm": "",
            "outputs": { "t": hash }, "inputs": {}, "summary": {}, "wall_seconds": 0.0,
        }));
        std::fs::write(d.join(RECORD_FILE), serde_json::to_string(&record).unwrap()).unwrap();
        assert!(run.trust("a", Want::Read).is_ok() && run.check_run().is_whole());
        // Dropped and vouched for: fine to read, not to reuse.
        std::fs::remove_file(d.join("t.parquet")).unwrap();
        let mut dropped = Dropped::default();
        dropped.files.insert("a/t.parquet".into(), crate::DroppedFile { sha256: hash.clone(), back: "x".into() });
        run.write_dropped(&dropped).unwrap();
        assert!(run.trust("a", Want::Read).is_ok() && run.check_run().is_whole());
        let reuse = run.trust("a", Want::Reuse { outputs: &[] }).unwrap_err();
        assert!(matches!(reuse, Distrust::OtherOutputs { .. }), "{reuse}");
        assert!(reuse.to_string().contains("rerun the stage"), "{reuse}");
        let missing = run.trust("b", Want::Read).unwrap_err();
        assert!(matches!(&missing, Distrust::Record(e) if e.is_missing()), "{missing}");
    }
}
