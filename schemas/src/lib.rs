//! # babble-schemas: the table contracts
//!
//! Every table a stage writes is defined once here: its columns (name, Arrow type,
//! unit, meaning, allowed range), the stage that writes it, and what it means.
//! `schemas/README.md` is generated from these definitions (and a test keeps it so).
//!
//! Conventions, the same in every table:
//! - units are metres, MPa and seconds;
//! - a posture is one `FixedSizeList<Float64, n_muscles>` column in muscle order
//!   (a Jacobian one `FixedSizeList<Float64, 3·n_muscles>`, row-major);
//! - a position is three `Float64` columns `x`, `y`, `z` in the base-marker frame;
//! - ids are `UInt32` and are kept across stages (a goal of X_S keeps its X_C id);
//! - no nulls, no NaN; ranged columns are checked on write and on read;
//! - the file carries its provenance as key-value metadata (`babble.*`, see [`provenance`]).

pub mod cma_babbling;
pub mod column;
mod error;
pub mod figures;
pub mod gmm;
pub mod goal_babbling;
pub mod goal_space;
pub mod ingest;
pub mod inspect;
mod parquet_io;
pub mod provenance;
mod table;

pub use column::{Column, ColumnType, TableSchema};
pub use error::SchemaError;
pub use parquet_io::{file_hash, read_matrix, read_provenance, read_table, temp_suffix, write_table};
pub use provenance::{BABBLE_VERSION, Provenance, canonical_json, sha256_hex};
pub use table::{Table, Values};

/// Every contract, in pipeline order.
pub fn all_tables() -> Vec<&'static TableSchema> {
    goal_space::TABLES
        .iter()
        .chain(goal_babbling::TABLES.iter())
        .chain(cma_babbling::TABLES.iter())
        .chain(gmm::TABLES.iter())
        .chain(figures::TABLES.iter())
        .chain(ingest::TABLES.iter())
        .copied()
        .collect()
}

/// Look a contract up by stage and table name.
pub fn find(stage: &str, table: &str) -> Option<&'static TableSchema> {
    all_tables().into_iter().find(|t| t.stage == stage && t.name == table)
}

/// The Markdown catalogue of every table (the body of `schemas/README.md`).
pub fn catalogue_markdown() -> String {
    let mut out = String::from(
        "# Table contracts\n\n\
         Generated from `schemas/src` by `cargo test -p babble-schemas` (set `BABBLE_WRITE_CATALOGUE=1` to rewrite it).\n\n\
         Conventions: units are metres, MPa and seconds; a posture is one `FixedSizeList<Float64, n_muscles>` column \
         in muscle order (`muscle_1` first); a position is three `Float64` columns `x`, `y`, `z` relative to the base \
         marker (x = camera depth); ids are `UInt32` and keep their meaning across stages; no nulls, no NaN.\n\n\
         Every file carries its provenance as Parquet key-value metadata: `babble.table`, `babble.stage`, \
         `babble.config` (canonical JSON), `babble.config_hash` (SHA-256), `babble.inputs` (JSON map of input table → \
         SHA-256 of its file), `babble.seed`, `babble.version`, `babble.n_muscles`, `babble.arm`.\n\n\
         Files live at `RUN_DIR/<stage>/<table>.parquet`.\n",
    );
    for t in all_tables() {
        out.push_str(&format!(
            "\n## `{}/{}`\n\n{}\n\n| column | type | unit | meaning |\n|---|---|---|---|\n",
            t.stage, t.name, t.meaning
        ));
        for c in t.columns {
            let range = c.range.map(|(lo, hi)| format!(" (in [{lo}, {hi}])")).unwrap_or_default();
            let unit = if c.unit.is_empty() { "—" } else { c.unit };
            out.push_str(&format!("| `{}` | {} | {} | {}{} |\n", c.name, c.ty.describe(), unit, c.meaning, range));
        }
    }
    out
}

#[cfg(test)]
mod tests;
