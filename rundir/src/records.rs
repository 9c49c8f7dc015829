//! Whether a run directory can be trusted. Each finished stage leaves `stage.json`, its
//! record, sealed with the SHA-256 of its own content; it lists the tables it wrote with
//! their hashes and the tables it read with theirs. A record is trusted when its seal
//! holds, its tables are on disk as recorded, and everything it read is still the current
//! table of a trusted producer. An edited summary, a table rewritten by hand, or a stage
//! downstream of one that was rerun (or killed while rerunning) is not trusted.

use std::collections::BTreeMap;
use std::path::Path;

use serde_json::Value;

use babble_schemas::{canonical_json, sha256_hex};

use crate::StageRecord;
use crate::input::InputRef;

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

/// A record read back, refused when it is missing, does not parse, has no seal (an
/// older babble wrote it) or was changed after it was sealed.
pub fn read_sealed(path: &Path) -> Result<Value, String> {
    let shown = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{shown}: {e}"))?;
    let record: Value = serde_json::from_str(&text).map_err(|e| format!("{shown} does not parse: {e}"))?;
    match record.get(SEAL_KEY).and_then(Value::as_str) {
        None => Err(format!("{shown} has no `{SEAL_KEY}` (an older babble wrote it): rerun its stage")),
        Some(sealed) if sealed != record_seal(&record) => Err(format!(
            "{shown} was changed after its stage wrote it (its content no longer matches its `{SEAL_KEY}`): \
             rerun the stage rather than edit its record"
        )),
        Some(_) => Ok(record),
    }
}

/// A stage record, its seal checked, typed.
pub fn read_record(path: &Path) -> Result<StageRecord, String> {
    let value = read_sealed(path)?;
    serde_json::from_value(value).map_err(|e| format!("{} is not a stage record: {e}", path.display()))
}

/// Every stage directory of a run: the trusted records, and why the others are not.
#[derive(Debug, Default)]
pub struct RunCheck {
    pub trusted: BTreeMap<String, StageRecord>,
    pub problems: BTreeMap<String, String>,
}

impl RunCheck {
    /// The problems, one line each, for a message.
    pub fn describe(&self) -> String {
        self.problems.iter().map(|(s, p)| format!("  {s}: {p}")).collect::<Vec<_>>().join("\n")
    }
}

/// Check every stage directory of `run` (see the module's rules).
pub fn check_run(run: &Path) -> RunCheck {
    let mut check = RunCheck::default();
    let Ok(entries) = std::fs::read_dir(run) else { return check };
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
                check
                    .problems
                    .insert(name, "tables without a record: the stage never finished (it was killed or failed)".into());
            }
            continue;
        }
        match read_record(&path.join(RECORD_FILE)).and_then(|r| own_files_hold(&path, &r).map(|()| r)) {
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
        let stale: Vec<(String, String)> = check
            .trusted
            .iter()
            .filter_map(|(name, record)| stale_input(record, &check.trusted).map(|p| (name.clone(), p)))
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

/// The record's tables and arm state are on disk with the hashes it recorded.
fn own_files_hold(dir: &Path, record: &StageRecord) -> Result<(), String> {
    let mut files: Vec<(String, &String)> = record.outputs.iter().map(|(t, h)| (format!("{t}.parquet"), h)).collect();
    if let Some(h) = &record.arm_state {
        files.push((crate::ARM_STATE.into(), h));
    }
    let run = dir.parent().unwrap_or(dir);
    let dropped = crate::Dropped::read(run);
    for (file, hash) in files {
        let path = dir.join(&file);
        if !dropped.holds(&path, &format!("{}/{file}", record.stage), hash) {
            return Err(format!("{} is missing or changed since its stage finished", path.display()));
        }
    }
    Ok(())
}

/// The first input of `record` that is not the current table (or arm state) of a
/// trusted producer, described.
fn stale_input(record: &StageRecord, trusted: &BTreeMap<String, StageRecord>) -> Option<String> {
    for (input, hash) in record.input_refs() {
        let (producer, current) = match &input {
            // A file outside the run (a recording): hashed in the key, not here.
            InputRef::File(_) => continue,
            InputRef::ArmState { producer } => (producer, trusted.get(producer).and_then(|r| r.arm_state.as_ref())),
            InputRef::Table { instance, table } => (instance, trusted.get(instance).and_then(|r| r.outputs.get(table))),
        };
        if current != Some(hash) {
            let why = if trusted.contains_key(producer) { "was rerun since" } else { "is not finished and trusted" };
            return Some(format!(
                "it read {input}, but {producer} {why}: its result is out of date; rerun from {producer} \
                 (`babble run PIPELINE --out RUN --from {producer}`, or `--resume`)"
            ));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_schemas::file_hash;

    #[test]
    fn a_sealed_record_reads_back_and_an_edited_one_does_not() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RECORD_FILE);
        let record = seal(serde_json::json!({ "stage": "s", "summary": { "mean_m": 0.0474 }, "outputs": {} }));
        std::fs::write(&path, serde_json::to_string_pretty(&record).unwrap()).unwrap();
        assert_eq!(read_sealed(&path).unwrap(), record);
        let edited = std::fs::read_to_string(&path).unwrap().replace("0.0474", "0.0074");
        std::fs::write(&path, edited).unwrap();
        assert!(read_sealed(&path).unwrap_err().contains("changed after"), "one digit edited");
        std::fs::write(&path, r#"{"stage": "s", "outputs": {}}"#).unwrap();
        assert!(read_sealed(&path).unwrap_err().contains("no `record_hash`"));
    }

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
        let check = check_run(dir.path());
        assert_eq!(check.trusted.keys().collect::<Vec<_>>(), ["a", "b"], "{:?}", check.problems);
        // a reruns and writes another table: b read the old one.
        write("a", "t", b"three", serde_json::json!({}));
        let check = check_run(dir.path());
        assert!(check.problems["b"].contains("a was rerun since"), "{:?}", check.problems);
        // a killed while rerunning: its record gone, a table left.
        std::fs::remove_file(dir.path().join("a").join(RECORD_FILE)).unwrap();
        let check = check_run(dir.path());
        assert!(check.problems["a"].contains("never finished"));
        assert!(check.problems["b"].contains("a is not finished"));
        assert!(check.trusted.is_empty());
    }
}
