//! # Stage `gmm-table` (offline)
//!
//! Gaussian mixtures, P by the lowest BIC, fitted to one posture column of any table a
//! pipeline produces — the postures of an ingested real-arm recording, goal babbling's
//! samples, CMA-ES's Q_cma as a whole. `babble gmm FILE` does the same to any Parquet
//! file through the same [`babble_gmm::TableFit`].

use babble_schemas::gmm::{TABLE_COMPONENTS, TABLE_FITS};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::typed::{Posture, find};
use babble_schemas::{Col, ColumnType, TableSchema, all_tables, find_id};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

use babble_gmm::{EmSettings, GmmParams, TableFit};

/// The EM keys (`components_max`, `n_init`, `reg_covar`, `tol`, `max_iter`, `init`)
/// are `babble-gmm`'s settings, embedded flat.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GmmTableConfig {
    /// The contract to read, `kind/table` (e.g. `ingest/samples`).
    pub table: String,
    /// Its posture column.
    pub column: String,
    /// Smallest P reported.
    pub components_min: usize,
    #[serde(flatten)]
    pub em: EmSettings,
    pub seed: Option<u64>,
}

impl Default for GmmTableConfig {
    fn default() -> Self {
        GmmTableConfig {
            table: String::new(),
            column: "q".into(),
            components_min: 1,
            em: EmSettings::default(),
            seed: None,
        }
    }
}

pub struct GmmTable {
    pub config: GmmTableConfig,
    input: &'static TableSchema,
    column: Col<Posture>,
    params: GmmParams,
}

pub const KIND: StageKind = StageKind::of::<GmmTable>();

impl Kind for GmmTable {
    const NAME: &'static str = "gmm-table";
    const LIVE: bool = false;
    type Summary = babble_schemas::summaries::GmmTable;
    type Config = GmmTableConfig;

    fn arm_commands() -> Vec<(&'static str, f64, i32, i32)> {
        // A variance: the command unit squared (as gmm-fit's).
        vec![("reg_covar", EmSettings::default().reg_covar, 2, 0)]
    }

    fn new(config: GmmTableConfig) -> Result<Self, ConfigError> {
        let c = config;
        let with_postures = || {
            all_tables()
                .into_iter()
                .filter(|t| t.columns.iter().any(|c| c.ty == ColumnType::Posture))
                .map(|t| t.id())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let input = find_id(&c.table).ok_or_else(|| {
            ConfigError::key(
                "table",
                format!("`{}` is not a contract; tables with postures: {}", c.table, with_postures()),
            )
        })?;
        let Some(column) = find::<Posture>(input, &c.column) else {
            let columns: Vec<&str> =
                input.columns.iter().filter(|k| k.ty == ColumnType::Posture).map(|k| k.name).collect();
            return Err(ConfigError::key(
                "column",
                format!(
                    "`{}` is not a posture column of `{}`; its posture columns: {}",
                    c.column,
                    c.table,
                    columns.join(", ")
                ),
            ));
        };
        let params = c.em.check_from(c.components_min).map_err(|e| ConfigError::key(e.key, e.message))?;
        Ok(GmmTable { config: c, input, column, params })
    }

    fn config(&self) -> &GmmTableConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

impl Stage for GmmTable {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![self.input]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&TABLE_FITS, &TABLE_COMPONENTS]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let table = ctx.input(self.input)?;
        let q = table.get(self.column)?;
        let (n, d) = (q.count(), q.width());
        if n == 0 {
            return Err(StageError::Insufficient { table: self.input.id(), message: "no rows to fit".into() });
        }
        let bar = ctx.progress(1, "data sets");
        let fit = TableFit::fit(c.table.clone(), q.flat(), n, d, &self.params, ctx.seed());
        bar.inc(1);
        bar.finish();
        let bics = fit
            .selections
            .iter()
            .map(|s| summaries::TableBic { components: s.components, bic: s.fit.as_ref().ok().map(|f| f.bic(n)) })
            .collect();
        let summary =
            summaries::GmmTable { samples: n, dim: d, chosen_components: fit.chosen_components(), fits: bics }
                .to_json();
        Ok(Outputs { tables: fit.tables()?.into(), summary })
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_and_column_are_checked_when_built() {
        let ok = (KIND.build)(serde_json::json!({ "table": "ingest/samples", "column": "q_command" })).unwrap();
        assert_eq!(ok.inputs()[0].id(), "ingest/samples");
        let e = (KIND.build)(serde_json::json!({ "table": "ingest/sample" })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("table"));
        assert!(e.message.contains("ingest/samples"), "{e}");
        let e = (KIND.build)(serde_json::json!({ "table": "ingest/samples", "column": "x" })).err().unwrap();
        assert!(e.message.contains("q_command, q"), "{e}");
        let e = (KIND.build)(serde_json::json!({ "table": "ingest/samples", "components_min": 11 })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("components_min"));
    }
}
