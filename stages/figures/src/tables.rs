//! The stored tables a figure is drawn from.

use std::collections::BTreeMap;
use std::path::Path;

use babble_schemas::{Provenance, Table, TableSchema, read_table};

/// Every table found in a run directory (or handed over by the runner), by contract.
#[derive(Default)]
pub struct RunTables {
    tables: BTreeMap<(&'static str, &'static str), (Table, Option<Provenance>)>,
}

impl RunTables {
    /// Read every table of `schemas` present under `run` (`RUN/<stage>/<table>.parquet`);
    /// absent ones are left out (their figures are skipped), unreadable ones are errors.
    pub fn load(run: &Path, schemas: &[&'static TableSchema]) -> Result<Self, String> {
        let mut t = RunTables::default();
        for s in schemas {
            let path = run.join(s.stage).join(s.file_name());
            if !path.exists() {
                continue;
            }
            let (table, provenance) = read_table(&path, s).map_err(|e| e.to_string())?;
            t.tables.insert((s.stage, s.name), (table, Some(provenance)));
        }
        Ok(t)
    }

    pub fn insert(&mut self, schema: &'static TableSchema, table: Table, provenance: Option<Provenance>) {
        self.tables.insert((schema.stage, schema.name), (table, provenance));
    }

    pub fn get(&self, schema: &TableSchema) -> Option<&Table> {
        self.tables.get(&(schema.stage, schema.name)).map(|(t, _)| t)
    }

    /// A key of the writing stage's configuration, from the table's provenance.
    pub fn config(&self, schema: &TableSchema, key: &str) -> Option<serde_json::Value> {
        let (_, p) = self.tables.get(&(schema.stage, schema.name))?;
        let config: serde_json::Value = serde_json::from_str(&p.as_ref()?.config).ok()?;
        config.get(key).cloned()
    }

    pub fn is_empty(&self) -> bool {
        self.tables.is_empty()
    }
}
