//! The stored tables a figure is drawn from.

use std::collections::BTreeMap;
use std::path::Path;

use babble_rundir::Setting;
use babble_schemas::{Provenance, Table, TableSchema, read_table};

use crate::{Built, Unbuilt};

/// Every table found in a run directory (or handed over by the runner), by contract.
#[derive(Default)]
pub struct RunTables {
    tables: BTreeMap<(&'static str, &'static str), (Table, Option<Provenance>)>,
}

/// The directory under a run that holds what stage kind `kind` produced: the instance
/// `instances` names for it, else the canonical instance (named after the kind).
pub(crate) fn instance_dir<'a>(instances: &'a BTreeMap<String, String>, kind: &'a str) -> &'a str {
    instances.get(kind).map_or(kind, String::as_str)
}

impl RunTables {
    /// Read every table of `schemas` present under `run` (`RUN/<instance>/<table>.parquet`,
    /// the instance being `instances[kind]`, or the kind itself when it has no entry);
    /// absent ones are left out (their figures are skipped), unreadable ones are errors.
    pub fn load(
        run: &Path,
        schemas: &[&'static TableSchema],
        instances: &BTreeMap<String, String>,
    ) -> Result<Self, crate::FiguresError> {
        let mut t = RunTables::default();
        for s in schemas {
            let path = match instances.get(s.kind) {
                Some(instance) => run.join(instance).join(s.file_name()),
                // Another kind may write the contract (active-goal-babbling writes
                // goal-babbling's): find_table takes the one instance whose file follows it.
                None => match babble_rundir::RunDir::new(run).find_table(s) {
                    Some(p) => p,
                    None => continue,
                },
            };
            if !path.exists() {
                continue;
            }
            let (table, provenance) = read_table(&path, s)?;
            t.tables.insert((s.kind, s.name), (table, Some(provenance)));
        }
        Ok(t)
    }

    /// The unit and range of the run's commands (its tables' stamp) when they are not
    /// the PAM arm's.
    pub fn commands(&self) -> Option<&babble_schemas::Commands> {
        self.tables.values().map(|(t, _)| t.commands()).find(|c| !c.is_pam())
    }

    /// The unit the run's commands are in (its tables' stamp): `MPa` on a PAM arm.
    pub fn command_unit(&self) -> String {
        self.tables
            .values()
            .find_map(|(t, _)| (!t.commands().is_pam()).then(|| t.commands().unit.clone()))
            .unwrap_or_else(|| "MPa".into())
    }

    /// What a muscle's command is called in a caption: its pressure on a PAM arm.
    pub fn command_word(&self) -> &'static str {
        if self.command_unit() == "MPa" { "pressure" } else { "command" }
    }

    pub fn insert(&mut self, schema: &'static TableSchema, table: Table, provenance: Option<Provenance>) {
        self.tables.insert((schema.kind, schema.name), (table, provenance));
    }

    pub fn get(&self, schema: &TableSchema) -> Option<&Table> {
        self.tables.get(&(schema.kind, schema.name)).map(|(t, _)| t)
    }

    /// A table a figure cannot do without: its absence skips the figure.
    pub(crate) fn need(&self, schema: &TableSchema) -> Built<&Table> {
        self.get(schema).ok_or(Unbuilt::Missing)
    }

    /// A setting of the stage that wrote `schema`'s table, from the table's provenance:
    /// None unless that stage is of the setting's kind and gives it as a `T`.
    pub fn setting<T: serde::de::DeserializeOwned>(&self, schema: &TableSchema, setting: Setting) -> Option<T> {
        let (_, p) = self.tables.get(&(schema.kind, schema.name))?;
        let p = p.as_ref()?;
        let config: serde_json::Value = serde_json::from_str(&p.config).ok()?;
        setting.read(p.writer.as_deref().unwrap_or(&p.kind), &config)
    }

    pub fn is_empty(&self) -> bool {
        self.tables.is_empty()
    }
}
