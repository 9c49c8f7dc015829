//! # babble-schemas: the table contracts
//!
//! Every table a stage writes is defined once here: its columns (name, Arrow type,
//! unit, meaning, allowed range), the stage that writes it, and what it means.
//! `schemas/README.md` is generated from these definitions (and a test keeps it so).
//!
//! Conventions, the same in every table:
//! - units are metres, MPa and seconds; a posture is in the arm's command unit (MPa on a
//!   PAM arm; [`Commands`] says what, in the table's metadata, when it is another);
//! - a posture is one `FixedSizeList<Float64, n_muscles>` column in muscle order
//!   (a Jacobian one `FixedSizeList<Float64, 3·n_muscles>`, row-major);
//! - a position is three `Float64` columns `x`, `y`, `z` in the base-marker frame;
//! - ids are `UInt32` and are kept across stages (a goal of X_S keeps its X_C id);
//! - no nulls, no NaN; ranged columns are checked on write and on read;
//! - the file carries its provenance as key-value metadata (`babble.*`, see [`provenance`]).

pub mod column;
pub mod commands;
mod contracts;
mod error;
mod home;
pub mod inspect;
mod parquet_io;
pub mod provenance;
pub mod summaries;
mod table;
pub mod typed;
pub mod verdict;

pub use column::{Column, ColumnType, TableSchema};
pub use commands::{COMMANDS_KEY, Commands};
pub use contracts::*;
pub use error::SchemaError;
pub use home::home_table;
pub use parquet_io::{
    FIELD_DESCRIPTION, FIELD_ROLE, FIELD_UNIT, OpenColumns, OpenValues, file_hash, is_temp_name, read_matrix,
    read_open_table, read_provenance, read_table, temp_suffix, unit_of_key, write_atomic, write_json_atomic,
    write_open_table, write_table,
};
pub use provenance::{BABBLE_VERSION, Origin, Provenance, canonical_json, sha256_hex};
pub use summaries::Summary;
pub use table::{Table, Values};
pub use typed::{Cell, Col, Rows};

include!(concat!(env!("OUT_DIR"), "/contract_files.rs"));

/// Every contract: by kind (the contract files by name), each kind's in declaration
/// order. Generated from the files (`schemas/build.rs`), never listed by hand.
pub fn all_tables() -> Vec<&'static TableSchema> {
    ALL.to_vec()
}

/// Look a contract up by its kind and table name.
pub fn find(kind: &str, table: &str) -> Option<&'static TableSchema> {
    all_tables().into_iter().find(|t| t.kind == kind && t.name == table)
}

/// Look a contract up by its id, `kind/table`.
pub fn find_id(id: &str) -> Option<&'static TableSchema> {
    let (kind, table) = id.split_once('/')?;
    find(kind, table)
}

/// The Markdown catalogue of every table (the body of `schemas/README.md`).
pub fn catalogue_markdown() -> String {
    let mut out = String::from(
        "# Table contracts\n\n\
         Generated from `schemas/src` by `cargo test -p babble-schemas` (set `BABBLE_WRITE_CATALOGUE=1` to rewrite it).\n\n\
         Conventions: units are metres, MPa and seconds; a posture is one `FixedSizeList<Float64, n_muscles>` column \
         in muscle order (`muscle_1` first); a position is three `Float64` columns `x`, `y`, `z` relative to the base \
         marker (x = camera depth); ids are `UInt32` and keep their meaning across stages; no nulls, no NaN.\n\n\
         Every file carries its provenance as Parquet key-value metadata: `babble.table`, `babble.stage` (the instance that wrote it), `babble.kind` (the kind whose contract the table follows), \
         `babble.config` (canonical JSON), `babble.config_hash` (SHA-256), `babble.inputs` (JSON map of input table → \
         SHA-256 of its file), `babble.seed`, `babble.version`, `babble.n_muscles`, `babble.arm`, and `babble.writer` (the writing \
         instance's kind, only when it writes another kind's contract).\n\n\
         On an arm whose commands are not the PAM arm's MPa in [0, 0.4] (a MuJoCo muscle model's activations in \
         [0, 1]), the command columns hold that arm's unit and range: `babble.commands` (JSON: `unit`, `range`) states \
         them, and where a contract below says MPa, the column's `unit` field metadata names the arm's unit \
         (`activation`, `m/activation`, `activation²`). A PAM arm's tables carry neither change.\n\n\
         A contract is named `kind/table`: what the table holds, whichever instance wrote it (its own kind's, or a kind \
         that writes the same contract, such as `active-goal-babbling` writing `goal-babbling/model`). \
         Files live at `RUN_DIR/<instance>/<table>.parquet`; an instance named after its kind (the canonical one) \
         writes to `RUN_DIR/<kind>/`.\n\n\
         The contracts follow by the file declaring them (`schemas/src/contracts/<kind>.rs`, by name).\n\n\
         ## Bytes on disk\n\n\
         Files are zstd-compressed (level 3). Each table is encoded twice, once with its floating-point columns \
         split into byte planes (`BYTE_STREAM_SPLIT`, which pyarrow, polars and DuckDB read) and once plain, and \
         the smaller file is kept: full-precision pressures and positions shrink by about a tenth when split, \
         values that repeat exactly (a symmetric covariance) compress better plain. Both are lossless, and the \
         choice depends on the values alone, so the bytes stay deterministic. A paper run's tables (seed 2026) \
         are 46.4 MB, 53.4 MB before; what is left is 7.4 million float64 at 6.3 bytes each, which no lossless \
         encoding Parquet offers shrinks further.\n",
    );
    for t in all_tables() {
        out.push_str(&format!(
            "\n## `{}/{}`\n\n{}\n\n| column | type | unit | meaning |\n|---|---|---|---|\n",
            t.kind, t.name, t.meaning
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
