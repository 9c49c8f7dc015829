//! An in-memory table checked against its contract: what stages build and read.

use crate::column::{ColumnType, TableSchema};
use crate::error::SchemaError;
use crate::typed::{Cell, Col, F64, Kind};

#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    F64(Vec<f64>),
    U32(Vec<u32>),
    I64(Vec<i64>),
    U64(Vec<u64>),
    Bool(Vec<bool>),
    Utf8(Vec<String>),
    /// Row-major: row r is `values[r*width..(r+1)*width]`.
    Posture(Vec<f64>),
    /// Row-major: row r is `values[r*3*width..(r+1)*3*width]`.
    Jacobian(Vec<f64>),
    /// Row-major: row r is `values[r*width²..(r+1)*width²]`.
    Matrix(Vec<f64>),
}

impl Values {
    fn ty(&self) -> ColumnType {
        match self {
            Values::F64(_) => ColumnType::F64,
            Values::U32(_) => ColumnType::U32,
            Values::I64(_) => ColumnType::I64,
            Values::U64(_) => ColumnType::U64,
            Values::Bool(_) => ColumnType::Bool,
            Values::Utf8(_) => ColumnType::Utf8,
            Values::Posture(_) => ColumnType::Posture,
            Values::Jacobian(_) => ColumnType::Jacobian,
            Values::Matrix(_) => ColumnType::Matrix,
        }
    }

    fn rows(&self, width: usize) -> usize {
        match self {
            Values::F64(v) => v.len(),
            Values::U32(v) => v.len(),
            Values::I64(v) => v.len(),
            Values::U64(v) => v.len(),
            Values::Bool(v) => v.len(),
            Values::Utf8(v) => v.len(),
            Values::Posture(v) => v.len() / width.max(1),
            Values::Jacobian(v) => v.len() / (3 * width).max(1),
            Values::Matrix(v) => v.len() / (width * width).max(1),
        }
    }
}

/// Rows of one table kind. Construction checks column names, types, lengths,
/// finiteness and ranges, so a table that exists is a valid table.
#[derive(Debug, Clone)]
pub struct Table {
    pub schema: &'static TableSchema,
    /// Entries per posture (the arm's muscle count); 0 if the table has no posture column.
    pub width: usize,
    columns: Vec<Values>,
    rows: usize,
    /// The unit and range of the command columns (the PAM arm's unless stamped
    /// otherwise by [`Table::on_arm`]).
    commands: crate::Commands,
    /// Set by [`Table::of_recorded_arm`]: the stage that built the table knows which
    /// arm its commands came from (a recording's), so the runner keeps that arm's unit
    /// and range instead of stamping the pipeline's.
    recorded: bool,
}

/// Equal rows on an equal arm (how the commands came to be stamped is not the data).
impl PartialEq for Table {
    fn eq(&self, other: &Self) -> bool {
        self.schema == other.schema
            && self.width == other.width
            && self.rows == other.rows
            && self.commands == other.commands
            && self.columns == other.columns
    }
}

fn out_of_range(origin: &str, column: &'static str, row: usize, value: f64, (lo, hi): (f64, f64)) -> SchemaError {
    SchemaError::OutOfRange { file: origin.into(), column, row, value, lo, hi }
}

impl Table {
    /// `columns` in any order, each made by a typed handle of the contract; every
    /// column must be given once.
    /// The command columns ([`crate::Column::is_command`]) are checked against the
    /// arm's range when the table is stamped with it ([`Self::on_arm`]) or written
    /// (the PAM arm's, unless stamped otherwise), not here: a stage builds its tables
    /// without knowing the arm's range, the runner stamps them.
    pub fn new(schema: &'static TableSchema, width: usize, columns: Vec<Cell>) -> Result<Self, SchemaError> {
        Self::build(schema, width, columns.into_iter().map(|c| (c.name, c.values)).collect(), "<memory>", None)
    }

    /// This table on an arm of `commands`: its command columns checked against their
    /// range (the file or column, row and value named when one is outside).
    pub fn on_arm(mut self, commands: &crate::Commands) -> Result<Self, SchemaError> {
        self.check_commands(commands, "<memory>")?;
        self.commands = commands.clone();
        Ok(self)
    }

    pub fn commands(&self) -> &crate::Commands {
        &self.commands
    }

    /// This table's commands are a recorded arm's (`commands`), not the pipeline's:
    /// [`Self::on_arm`], and [`Self::on_pipeline_arm`] then keeps them.
    pub fn of_recorded_arm(self, commands: &crate::Commands) -> Result<Self, SchemaError> {
        let mut t = self.on_arm(commands)?;
        t.recorded = true;
        Ok(t)
    }

    /// A stage's output on the pipeline's arm `commands` (what the runner stamps),
    /// unless the stage stamped the recorded arm's ([`Self::of_recorded_arm`]).
    pub fn on_pipeline_arm(self, commands: &crate::Commands) -> Result<Self, SchemaError> {
        if self.recorded { Ok(self) } else { self.on_arm(commands) }
    }

    /// Every command column within `commands`' range.
    pub(crate) fn check_commands(&self, commands: &crate::Commands, origin: &str) -> Result<(), SchemaError> {
        for (col, values) in self.schema.columns.iter().zip(&self.columns) {
            let (Some((lo, hi)), Values::F64(v) | Values::Posture(v)) = (col.range_on(commands), values) else {
                continue;
            };
            if !col.is_command() {
                continue;
            }
            let per_row = col.ty.list_len(self.width).unwrap_or(1).max(1);
            if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !(lo..=hi).contains(*x)) {
                return Err(out_of_range(origin, col.name, i / per_row, *x, (lo, hi)));
            }
        }
        Ok(())
    }

    /// `commands`: the range command columns are checked against; None: not checked
    /// (yet: [`Self::new`]).
    pub(crate) fn build(
        schema: &'static TableSchema,
        width: usize,
        mut columns: Vec<(&str, Values)>,
        origin: &str,
        commands: Option<&crate::Commands>,
    ) -> Result<Self, SchemaError> {
        if let Some((name, _)) = columns.iter().find(|(n, _)| schema.column(n).is_none()) {
            return Err(SchemaError::UnexpectedColumn {
                file: origin.into(),
                table: schema.name,
                column: name.to_string(),
            });
        }
        let mut ordered = Vec::with_capacity(schema.columns.len());
        let mut rows = None;
        for col in schema.columns {
            let pos = columns.iter().position(|(n, _)| *n == col.name).ok_or_else(|| SchemaError::MissingColumn {
                file: origin.into(),
                table: schema.name,
                column: col.name,
            })?;
            let (_, values) = columns.swap_remove(pos);
            if values.ty() != col.ty {
                return Err(SchemaError::WrongType {
                    file: origin.into(),
                    column: col.name,
                    expected: col.ty.describe().into(),
                    found: values.ty().describe().into(),
                });
            }
            if let (Some(len), Values::Posture(v) | Values::Jacobian(v) | Values::Matrix(v)) =
                (col.ty.list_len(width), &values)
                && (len == 0 || v.len() % len != 0)
            {
                return Err(SchemaError::WrongType {
                    file: origin.into(),
                    column: col.name,
                    expected: format!("rows of {len} values"),
                    found: format!("{} values", v.len()),
                });
            }
            let n = values.rows(width);
            match rows {
                None => rows = Some(n),
                Some(r) if r != n => {
                    return Err(SchemaError::Ragged { file: origin.into(), column: col.name, rows: n, expected: r });
                }
                _ => {}
            }
            if let Values::F64(v) | Values::Posture(v) | Values::Jacobian(v) | Values::Matrix(v) = &values {
                let per_row = col.ty.list_len(width).unwrap_or(1).max(1);
                for (i, x) in v.iter().enumerate() {
                    if !x.is_finite() {
                        return Err(SchemaError::NotFinite { file: origin.into(), column: col.name, row: i / per_row });
                    }
                    let range = match commands {
                        Some(commands) => col.range_on(commands),
                        None if col.is_command() => None,
                        None => col.range,
                    };
                    if let Some((lo, hi)) = range
                        && !(lo..=hi).contains(x)
                    {
                        return Err(out_of_range(origin, col.name, i / per_row, *x, (lo, hi)));
                    }
                }
            }
            ordered.push(values);
        }
        let commands = commands.cloned().unwrap_or_default();
        Ok(Table { schema, width, columns: ordered, rows: rows.unwrap_or(0), commands, recorded: false })
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Bytes the table's values take in memory (what a stage holds while it builds the
    /// table): a long run's memory may grow by this, and by nothing else.
    pub fn value_bytes(&self) -> usize {
        self.columns
            .iter()
            .map(|v| match v {
                Values::F64(v) | Values::Posture(v) | Values::Jacobian(v) | Values::Matrix(v) => v.len() * 8,
                Values::I64(v) => v.len() * 8,
                Values::U32(v) => v.len() * 4,
                Values::U64(v) => v.len() * 8,
                Values::Bool(v) => v.len(),
                Values::Utf8(v) => v.iter().map(|s| s.len() + std::mem::size_of::<String>()).sum(),
            })
            .sum()
    }

    pub(crate) fn values(&self) -> &[Values] {
        &self.columns
    }

    /// The values of a typed column. A handle of another contract is looked up by name
    /// (contracts can share columns); a column this table lacks is an error naming both.
    pub fn get<T: Kind>(&self, c: Col<T>) -> Result<T::Out<'_>, SchemaError> {
        let index = if c.table.kind == self.schema.kind && c.table.name == self.schema.name {
            Some(c.index)
        } else {
            self.schema.columns.iter().position(|col| col.name == c.name())
        };
        index.and_then(|i| T::view(&self.columns[i], self.width)).ok_or_else(|| SchemaError::NoColumn {
            table: self.schema.id(),
            column: c.name(),
            asked: c.table.id(),
        })
    }

    /// Positions from three typed Float64 columns.
    pub fn points(&self, x: Col<F64>, y: Col<F64>, z: Col<F64>) -> Result<Vec<[f64; 3]>, SchemaError> {
        let (x, y, z) = (self.get(x)?, self.get(y)?, self.get(z)?);
        Ok((0..self.rows).map(|i| [x[i], y[i], z[i]]).collect())
    }
}
