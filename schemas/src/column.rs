//! Column contracts: name, Arrow type, unit, meaning, and the values allowed.

use arrow_schema::{DataType, Field};
use std::sync::Arc;

/// The Arrow types babble tables use. Postures are `FixedSizeList<Float64, n>` with
/// n the arm's muscle count (24 on the paper arm), which polars reads as `Array`,
/// pyarrow as `fixed_size_list` and DuckDB as `DOUBLE[n]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnType {
    F64,
    U32,
    I64,
    U64,
    Bool,
    Utf8,
    /// One pressure per muscle, in muscle order (`muscle_1` first).
    Posture,
    /// A muscles × 3 matrix, row-major (row i = ∂q_i/∂(x, y, z)).
    Jacobian,
    /// A muscles × muscles matrix, row-major (a covariance).
    Matrix,
}

impl ColumnType {
    /// Entries per row of a list column of a table with `width` muscles.
    pub fn list_len(&self, width: usize) -> Option<usize> {
        match self {
            ColumnType::Posture => Some(width),
            ColumnType::Jacobian => Some(3 * width),
            ColumnType::Matrix => Some(width * width),
            _ => None,
        }
    }

    pub fn arrow(&self, width: usize) -> DataType {
        match self {
            ColumnType::F64 => DataType::Float64,
            ColumnType::U32 => DataType::UInt32,
            ColumnType::I64 => DataType::Int64,
            ColumnType::U64 => DataType::UInt64,
            ColumnType::Bool => DataType::Boolean,
            ColumnType::Utf8 => DataType::Utf8,
            ColumnType::Posture | ColumnType::Jacobian | ColumnType::Matrix => DataType::FixedSizeList(
                Arc::new(Field::new("item", DataType::Float64, false)),
                self.list_len(width).expect("a list type") as i32,
            ),
        }
    }

    pub fn describe(&self) -> &'static str {
        match self {
            ColumnType::F64 => "Float64",
            ColumnType::U32 => "UInt32",
            ColumnType::I64 => "Int64",
            ColumnType::U64 => "UInt64",
            ColumnType::Bool => "Boolean",
            ColumnType::Utf8 => "Utf8",
            ColumnType::Posture => "FixedSizeList<Float64, n_muscles>",
            ColumnType::Jacobian => "FixedSizeList<Float64, 3·n_muscles>",
            ColumnType::Matrix => "FixedSizeList<Float64, n_muscles²>",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    pub name: &'static str,
    pub ty: ColumnType,
    /// SI-derived unit as written in the docs ("m", "MPa", "s", "" for counts and ids).
    pub unit: &'static str,
    pub meaning: &'static str,
    /// Inclusive range every value must lie in (for F64 and Posture entries).
    pub range: Option<(f64, f64)>,
}

impl Column {
    pub const fn new(name: &'static str, ty: ColumnType, unit: &'static str, meaning: &'static str) -> Self {
        Column { name, ty, unit, meaning, range: None }
    }

    pub const fn within(mut self, lo: f64, hi: f64) -> Self {
        self.range = Some((lo, hi));
        self
    }

    /// A column of commands (a posture, a home command): declared in MPa over the PAM
    /// arm's [0, 0.4]. On another arm it holds that arm's unit over its range
    /// ([`crate::Commands`]).
    pub fn is_command(&self) -> bool {
        self.unit == "MPa" && self.range == Some((0.0, crate::commands::PAM_MAX))
    }

    /// The range this column's values must lie in on an arm of `commands`.
    pub fn range_on(&self, commands: &crate::Commands) -> Option<(f64, f64)> {
        if self.is_command() { Some((commands.range[0], commands.range[1])) } else { self.range }
    }
}

/// A table contract: its name (also the file stem) and its columns, in order.
#[derive(Debug, PartialEq)]
pub struct TableSchema {
    pub name: &'static str,
    /// The stage kind whose contract this is (an instance of that kind writes it; which
    /// instance did is provenance, not contract).
    pub kind: &'static str,
    pub meaning: &'static str,
    pub columns: &'static [Column],
}

impl TableSchema {
    pub fn column(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|c| c.name == name)
    }

    /// `kind/table`, how pipeline files and messages name a contract.
    pub fn id(&self) -> String {
        format!("{}/{}", self.kind, self.name)
    }

    pub fn file_name(&self) -> String {
        format!("{}.parquet", self.name)
    }

    /// SHA-256 of everything the contract declares: kind, name, meaning, and every
    /// column's name, type, unit, meaning and range, in order; and of its kind's contract
    /// file, whose typed column handles decide which column a stage reads
    /// (`schemas/build.rs`). The runner's cache key holds the fingerprint of each
    /// contract a stage reads and writes, in place of hashing the contract files as code.
    pub fn fingerprint(&self) -> String {
        let columns: Vec<serde_json::Value> = self
            .columns
            .iter()
            .map(|c| {
                serde_json::json!({
                    "name": c.name, "type": c.ty.describe(), "unit": c.unit, "meaning": c.meaning,
                    "range": c.range.map(|(lo, hi)| [lo, hi]),
                })
            })
            .collect();
        let file = crate::CONTRACT_FILES.iter().find(|(k, _)| *k == self.kind).map(|(_, h)| *h);
        let all = serde_json::json!({
            "kind": self.kind, "name": self.name, "meaning": self.meaning, "columns": columns, "file": file,
        });
        crate::sha256_hex(crate::canonical_json(&all).as_bytes())
    }
}
