use thiserror::Error;

/// What can be wrong with a table; every variant names the file and, where it
/// applies, the column, so the message says where to look.
#[derive(Debug, Error)]
pub enum SchemaError {
    /// Not a regular file, or larger than any table babble reads.
    #[error("{0}")]
    Read(#[from] babble_files::ReadError),
    #[error("{file}: cannot {action}: {source}")]
    Io {
        file: String,
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
    #[error("{file}: not a readable Parquet file ({message}); it may be truncated or not a babble table")]
    Parquet { file: String, message: String },
    #[error("{file}: not a babble table (no `babble.table` metadata); babble reads the tables its stages wrote")]
    NotBabble { file: String },
    #[error("{file}: holds table `{found}`, but `{expected}` was expected here")]
    WrongTable { file: String, expected: String, found: String },
    #[error(
        "{file}: table `{table}` lacks column `{column}`; it was written by another version or tool — rerun its stage"
    )]
    MissingColumn { file: String, table: &'static str, column: &'static str },
    #[error("{file}: table `{table}` has unexpected column `{column}`")]
    UnexpectedColumn { file: String, table: &'static str, column: String },
    #[error("table `{table}` has no column `{column}` of the type asked (a handle of `{asked}`): a bug in the stage")]
    NoColumn { table: String, column: &'static str, asked: String },
    #[error("{file}: column `{column}` should be {expected} but is {found}")]
    WrongType { file: String, column: &'static str, expected: String, found: String },
    #[error("{file}: column `{column}` has {rows} rows where the table has {expected}")]
    Ragged { file: String, column: &'static str, rows: usize, expected: usize },
    #[error("{file}: column `{column}` holds NaN or infinity at row {row}")]
    NotFinite { file: String, column: &'static str, row: usize },
    #[error("{file}: column `{column}` row {row} is {value}, outside [{lo}, {hi}]")]
    OutOfRange { file: String, column: &'static str, row: usize, value: f64, lo: f64, hi: f64 },
    #[error("{file}: column `{column}` has nulls (row {row}); babble tables have none")]
    Null { file: String, column: &'static str, row: usize },
    #[error("{file}: column `{column}`: {message}")]
    BadColumn { file: String, column: String, message: String },
    #[error("{file}: provenance metadata `{key}` is malformed: {message}")]
    BadMetadata { file: String, key: &'static str, message: String },
}
