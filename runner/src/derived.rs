//! Derived outputs ([`Stage::derived`]): tables that are a pure function of their
//! stage's other outputs, such as Q_cma, the collected rows of `cma-babbling/evaluations`.
//! `babble study --keep tables` drops them from finished runs ([`droppable`] says which
//! it may); [`restore`] builds them again from the stored tables when a run needs them.
//! Either way a table counts only if its bytes hash to what the stage's sealed record
//! says the stage wrote, so a restored table is the table, not a lookalike.

use std::path::{Path, PathBuf};

use babble_rundir::StageRecord;
use babble_schemas::{Origin, TableSchema, canonical_json, file_hash, read_table};
use babble_stage::{Stage, StageError};

use crate::registry;
use babble_rundir::{RecordError, RunDir};

/// Why a derived table cannot be rebuilt bit for bit.
#[derive(Debug, thiserror::Error)]
pub enum DeriveError {
    #[error("stage kind `{0}` is unknown")]
    UnknownKind(String),
    #[error("[stages.{stage}] {source}")]
    Config { stage: String, source: babble_stage::ConfigError },
    #[error("its record lists no `{0}`")]
    NotListed(&'static str),
    #[error(transparent)]
    Stage(#[from] StageError),
    #[error(transparent)]
    Schema(#[from] babble_schemas::SchemaError),
    #[error(transparent)]
    Record(#[from] RecordError),
    #[error(
        "rebuilt from the stage's other tables it hashes to {hash}, not the recorded {expected} (written by \
         another babble version?)"
    )]
    OtherBytes { hash: String, expected: String },
    #[error("cannot move {} into place: {source}", .from.display())]
    Move { from: PathBuf, source: std::io::Error },
    #[error("{}: {source}", .table.display())]
    At { table: PathBuf, source: Box<DeriveError> },
}

/// The stage `record` describes, built from its recorded configuration.
fn stage_of(record: &StageRecord) -> Result<Box<dyn Stage>, DeriveError> {
    let kind = registry::find(&record.kind).ok_or_else(|| DeriveError::UnknownKind(record.kind.clone()))?;
    (kind.build)(record.config.clone()).map_err(|source| DeriveError::Config { stage: record.stage.clone(), source })
}

/// Build `table` of `record`'s instance from its other stored outputs into a hidden
/// file beside where it belongs; the file only if its hash is the recorded one.
fn rebuild(
    store: &RunDir,
    record: &StageRecord,
    stage: &dyn Stage,
    table: &'static TableSchema,
) -> Result<PathBuf, DeriveError> {
    let expected = record.outputs.get(table.name).ok_or(DeriveError::NotListed(table.name))?;
    let mut commands = None;
    let mut output = |schema: &'static TableSchema| -> Result<babble_schemas::Table, StageError> {
        let (table, provenance) = read_table(&store.table_path(&record.stage, schema), schema)?;
        commands.get_or_insert(provenance.commands);
        Ok(table)
    };
    let built = stage.derive(table, &mut output)?;
    // On the arm the tables it was derived from were written on.
    let built = built.on_arm(&commands.unwrap_or_default())?;
    let origin = Origin {
        stage: record.stage.clone(),
        kind: record.kind.clone(),
        config: canonical_json(&record.config),
        inputs: record.inputs.clone(),
        seed: record.seed,
        arm: record.arm.clone(),
    };
    let target = store.table_path(&record.stage, table);
    let tmp = hidden_beside(&target);
    let hash = babble_schemas::write_table(&tmp, &built, &origin.provenance(&built))?;
    if &hash != expected {
        let _ = std::fs::remove_file(&tmp);
        return Err(DeriveError::OtherBytes { hash, expected: expected.clone() });
    }
    Ok(tmp)
}

fn hidden_beside(target: &Path) -> PathBuf {
    let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    target.with_file_name(format!(".{name}.derived"))
}

/// Rebuild every derived table of `instance` that its sealed record lists and the disk
/// lacks. Returns the tables restored; a table that cannot be rebuilt bit for bit is
/// left missing, with why, and the stage is then not intact (it reruns, or `--from`
/// names the file).
pub fn restore(store: &RunDir, instance: &str) -> (Vec<PathBuf>, Vec<String>) {
    let (mut restored, mut problems) = (Vec::new(), Vec::new());
    let Ok(record) = store.record(instance) else { return (restored, problems) };
    let Ok(stage) = stage_of(&record) else { return (restored, problems) };
    for table in stage.derived() {
        let target = store.table_path(instance, table);
        if target.exists() || !record.outputs.contains_key(table.name) {
            continue;
        }
        match rebuild(store, &record, stage.as_ref(), table).and_then(|tmp| {
            std::fs::rename(&tmp, &target).map_err(|source| DeriveError::Move { from: tmp.clone(), source })
        }) {
            Ok(()) => restored.push(target),
            Err(why) => problems.push(format!("{}: cannot rebuild it: {why}", target.display())),
        }
    }
    (restored, problems)
}

/// The derived tables of `instance` on disk that [`restore`] rebuilds bit for bit
/// (checked by rebuilding each), with their recorded hashes: what a run may drop.
pub fn droppable(store: &RunDir, instance: &str) -> Result<Vec<(PathBuf, String)>, DeriveError> {
    let record = store.record(instance)?;
    let stage = stage_of(&record)?;
    let mut out = Vec::new();
    for table in stage.derived() {
        let target = store.table_path(instance, table);
        let Some(hash) = record.outputs.get(table.name) else { continue };
        if file_hash(&target).ok().as_ref() != Some(hash) {
            continue;
        }
        let tmp = rebuild(store, &record, stage.as_ref(), table)
            .map_err(|e| DeriveError::At { table: target.clone(), source: Box::new(e) })?;
        let _ = std::fs::remove_file(tmp);
        out.push((target, hash.clone()));
    }
    Ok(out)
}
