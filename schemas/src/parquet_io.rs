//! Parquet files: atomic, deterministic writes with provenance; validated reads.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;

use arrow_array::{
    Array, ArrayRef, BooleanArray, FixedSizeListArray, Float64Array, Int64Array, RecordBatch, StringArray, UInt32Array,
    UInt64Array,
};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::schema::types::ColumnPath;

use crate::column::{ColumnType, TableSchema};
use crate::error::SchemaError;
use crate::provenance::{Provenance, sha256_hex};
use crate::table::{Table, Values};

fn shown(path: &Path) -> String {
    path.display().to_string()
}

/// Field metadata keys: what pyarrow, polars and DuckDB show of a column's contract
/// (the text `babble inspect` prints), and which role an open column plays.
pub const FIELD_UNIT: &str = "unit";
pub const FIELD_DESCRIPTION: &str = "description";
/// `setting` (a study's varied setting) or `summary` (a summary scalar): how a reader
/// tells an open table's extra columns apart whatever their type.
pub const FIELD_ROLE: &str = "babble.column";

/// `field` with its unit and description (and, for an open column, its role).
fn described(field: Field, unit: &str, description: &str, role: Option<&str>) -> Field {
    let mut m = BTreeMap::from([
        (FIELD_UNIT.to_string(), unit.to_string()),
        (FIELD_DESCRIPTION.to_string(), description.to_string()),
    ]);
    if let Some(role) = role {
        m.insert(FIELD_ROLE.to_string(), role.to_string());
    }
    field.with_metadata(m)
}

fn arrow_schema(table: &Table) -> Arc<Schema> {
    Arc::new(Schema::new(
        table
            .schema
            .columns
            .iter()
            .map(|c| {
                let unit = table.commands().unit_of(c.unit);
                described(Field::new(c.name, c.ty.arrow(table.width), false), &unit, c.meaning, None)
            })
            .collect::<Vec<_>>(),
    ))
}

/// The unit a summary scalar's key names (`_m` metres, `_s` seconds, `_l` litres,
/// `_hz` hertz, `_mpa` MPa), as the summaries' convention has it.
pub fn unit_of_key(key: &str) -> &'static str {
    let last = key.rsplit('.').next().unwrap_or(key);
    [("_m", "m"), ("_s", "s"), ("_l", "L"), ("_hz", "Hz"), ("_mpa", "MPa")]
        .into_iter()
        .find(|(suffix, _)| last.ends_with(suffix))
        .map_or("", |(_, unit)| unit)
}

fn to_arrays(table: &Table) -> Vec<ArrayRef> {
    table
        .values()
        .iter()
        .map(|v| -> ArrayRef {
            match v {
                Values::F64(x) => Arc::new(Float64Array::from(x.clone())),
                Values::U32(x) => Arc::new(UInt32Array::from(x.clone())),
                Values::I64(x) => Arc::new(Int64Array::from(x.clone())),
                Values::U64(x) => Arc::new(UInt64Array::from(x.clone())),
                Values::Bool(x) => Arc::new(BooleanArray::from(x.clone())),
                Values::Utf8(x) => Arc::new(StringArray::from(x.clone())),
                Values::Posture(x) => list(x, table.width),
                Values::Jacobian(x) => list(x, 3 * table.width),
                Values::Matrix(x) => list(x, table.width * table.width),
            }
        })
        .collect()
}

fn list(values: &[f64], len: usize) -> ArrayRef {
    Arc::new(FixedSizeListArray::new(
        Arc::new(Field::new("item", DataType::Float64, false)),
        len as i32,
        Arc::new(Float64Array::from(values.to_vec())),
        None,
    ))
}

/// Write `table` to `path` with `provenance`, atomically: the bytes go to a hidden
/// temporary file beside it, are synced, and only then renamed over `path`, so a
/// reader (or the cache) never sees a partial table, and a failed write leaves the
/// previous file as it was. Returns the SHA-256 of the written file.
pub fn write_table(path: &Path, table: &Table, provenance: &Provenance) -> Result<String, SchemaError> {
    write_open_table(path, table, &OpenColumns::default(), provenance)
}

/// [`write_table`] of a table whose contract is open: the contract's columns, with
/// `extra.varied` (one per study setting) inserted after the first
/// `extra.after` columns and `extra.scalars` (nullable) appended, each typed as its
/// values are ([`OpenValues`]) and marked `setting` or `summary` in its field metadata.
pub fn write_open_table(
    path: &Path,
    table: &Table,
    extra: &OpenColumns,
    provenance: &Provenance,
) -> Result<String, SchemaError> {
    let io = |action: &'static str| move |source| SchemaError::Io { file: shown(path), action, source };
    table.check_commands(&provenance.commands, &shown(path))?;
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(io("create its directory"))?;
    let mut fields: Vec<Field> = arrow_schema(table).fields().iter().map(|f| f.as_ref().clone()).collect();
    let mut arrays = to_arrays(table);
    let rows = table.rows();
    let at = extra.after.min(fields.len());
    let bad =
        |column: &str, message: String| SchemaError::BadColumn { file: shown(path), column: column.into(), message };
    for (i, (name, values)) in extra.varied.iter().enumerate() {
        if values.len() != rows {
            return Err(bad(name, "ragged".into()));
        }
        if let Some(row) = values.first_null() {
            return Err(bad(name, format!("null at row {row}; a varied setting has a value in every row")));
        }
        let description = format!("the run's value of the varied setting `{name}`");
        fields
            .insert(at + i, described(Field::new(name, values.data_type(), false), "", &description, Some("setting")));
        arrays.insert(at + i, values.array());
    }
    for (name, values) in &extra.scalars {
        if values.len() != rows {
            return Err(bad(name, "ragged".into()));
        }
        if let Some(row) = values.first_non_finite() {
            return Err(bad(name, format!("NaN or infinity at row {row} (an absent value is null)")));
        }
        let description = format!("`{name}` of the run's stage summaries (null where the run has none)");
        fields.push(described(
            Field::new(name, values.data_type(), true),
            unit_of_key(name),
            &description,
            Some("summary"),
        ));
        arrays.push(values.array());
    }
    let mut names: Vec<&str> = fields.iter().map(|f| f.name().as_str()).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(SchemaError::BadColumn {
            file: shown(path),
            column: w[0].to_string(),
            message: "named twice (a varied key and a summary scalar share the name)".into(),
        });
    }
    // The provenance goes into the Arrow schema as well as the Parquet footer:
    // pyarrow's read_schema/read_table show the embedded schema's metadata only.
    let pairs = provenance.to_pairs();
    let schema = Schema::new(fields).with_metadata(pairs.iter().cloned().collect::<BTreeMap<String, String>>());
    let batch = RecordBatch::try_new(Arc::new(schema), arrays)
        .map_err(|e| SchemaError::Parquet { file: shown(path), message: e.to_string() })?;
    // Pressures and positions are full-precision floats that zstd alone barely shrinks
    // (7.7 of 8 bytes); split into byte planes (BYTE_STREAM_SPLIT), their exponents and
    // high mantissa bytes compress, and a run's tables lose a tenth of their bytes and
    // none of their bits. Where values repeat exactly (a symmetric covariance), the
    // plain bytes compress better: each table is encoded both ways and the smaller kept
    // (schemas/README.md, "Bytes on disk"). Both depend on the values alone.
    let pq = |e: parquet::errors::ParquetError| SchemaError::Parquet { file: shown(path), message: e.to_string() };
    let descriptor = parquet::arrow::ArrowSchemaConverter::new().convert(batch.schema().as_ref()).map_err(pq)?;
    let floats: Vec<ColumnPath> = descriptor
        .columns()
        .iter()
        .filter(|c| matches!(c.physical_type(), parquet::basic::Type::DOUBLE | parquet::basic::Type::FLOAT))
        .map(|c| c.path().clone())
        .collect();
    let encode = |split: &[ColumnPath]| -> Result<Vec<u8>, SchemaError> {
        let mut props = WriterProperties::builder()
            .set_compression(Compression::ZSTD(ZstdLevel::try_new(3).expect("valid level")))
            .set_created_by(format!("babble {}", crate::BABBLE_VERSION))
            .set_key_value_metadata(Some(pairs.iter().map(|(k, v)| KeyValue::new(k.clone(), v.clone())).collect()));
        for column in split {
            props = props
                .set_column_encoding(column.clone(), parquet::basic::Encoding::BYTE_STREAM_SPLIT)
                .set_column_dictionary_enabled(column.clone(), false);
        }
        let mut bytes = Vec::new();
        let mut writer = ArrowWriter::try_new(&mut bytes, batch.schema(), Some(props.build())).map_err(pq)?;
        writer.write(&batch).map_err(pq)?;
        writer.close().map_err(pq)?;
        Ok(bytes)
    };
    // The two encodings are independent: on two cores they take the time of one.
    let bytes = if floats.is_empty() {
        encode(&[])?
    } else {
        let (plain, split) = rayon::join(|| encode(&[]), || encode(&floats));
        let (plain, split) = (plain?, split?);
        if split.len() < plain.len() { split } else { plain }
    };
    write_atomic(path, &bytes)?;
    Ok(sha256_hex(&bytes))
}

/// The columns an open contract (a study's tables) holds beyond its fixed ones.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OpenColumns {
    /// How many of the contract's columns come before `varied`.
    pub after: usize,
    /// One column per varied setting, named by its key, in the values' TOML type; no nulls.
    pub varied: Vec<(String, OpenValues)>,
    /// One column per summary scalar, null where a row has no value.
    pub scalars: Vec<(String, OpenValues)>,
}

/// The values of an open column, typed as analysis wants them: counts as integers,
/// flags as booleans, a float sweep as floats.
#[derive(Debug, Clone, PartialEq)]
pub enum OpenValues {
    Utf8(Vec<Option<String>>),
    I64(Vec<Option<i64>>),
    F64(Vec<Option<f64>>),
    Bool(Vec<Option<bool>>),
}

impl OpenValues {
    pub fn len(&self) -> usize {
        match self {
            OpenValues::Utf8(v) => v.len(),
            OpenValues::I64(v) => v.len(),
            OpenValues::F64(v) => v.len(),
            OpenValues::Bool(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Row `row` as a number (a flag as 0/1); None where null, or for text.
    pub fn number(&self, row: usize) -> Option<f64> {
        match self {
            OpenValues::Utf8(_) => None,
            OpenValues::I64(v) => v.get(row).copied().flatten().map(|x| x as f64),
            OpenValues::F64(v) => v.get(row).copied().flatten(),
            OpenValues::Bool(v) => v.get(row).copied().flatten().map(|b| if b { 1.0 } else { 0.0 }),
        }
    }

    /// Row `row` as text (as the setting was written, for text; numbers formatted).
    pub fn text(&self, row: usize) -> Option<String> {
        match self {
            OpenValues::Utf8(v) => v.get(row).cloned().flatten(),
            OpenValues::I64(v) => v.get(row).copied().flatten().map(|x| x.to_string()),
            OpenValues::F64(v) => v.get(row).copied().flatten().map(|x| x.to_string()),
            OpenValues::Bool(v) => v.get(row).copied().flatten().map(|x| x.to_string()),
        }
    }

    fn data_type(&self) -> DataType {
        match self {
            OpenValues::Utf8(_) => DataType::Utf8,
            OpenValues::I64(_) => DataType::Int64,
            OpenValues::F64(_) => DataType::Float64,
            OpenValues::Bool(_) => DataType::Boolean,
        }
    }

    fn array(&self) -> ArrayRef {
        match self {
            OpenValues::Utf8(v) => Arc::new(StringArray::from(v.clone())),
            OpenValues::I64(v) => Arc::new(Int64Array::from(v.clone())),
            OpenValues::F64(v) => Arc::new(Float64Array::from(v.clone())),
            OpenValues::Bool(v) => Arc::new(BooleanArray::from(v.clone())),
        }
    }

    fn first_null(&self) -> Option<usize> {
        (0..self.len()).find(|&r| match self {
            OpenValues::Utf8(v) => v[r].is_none(),
            OpenValues::I64(v) => v[r].is_none(),
            OpenValues::F64(v) => v[r].is_none(),
            OpenValues::Bool(v) => v[r].is_none(),
        })
    }

    fn first_non_finite(&self) -> Option<usize> {
        match self {
            OpenValues::F64(v) => v.iter().position(|x| x.is_some_and(|x| !x.is_finite())),
            _ => None,
        }
    }

    fn empty_like(ty: &DataType) -> Option<OpenValues> {
        Some(match ty {
            DataType::Utf8 => OpenValues::Utf8(Vec::new()),
            DataType::Int64 => OpenValues::I64(Vec::new()),
            DataType::Float64 => OpenValues::F64(Vec::new()),
            DataType::Boolean => OpenValues::Bool(Vec::new()),
            _ => return None,
        })
    }

    fn extend(&mut self, array: &dyn Array) {
        let any = array.as_any();
        let valid = |i: usize| !array.is_null(i);
        match self {
            OpenValues::Utf8(v) => {
                let a = any.downcast_ref::<StringArray>().expect("type checked");
                v.extend((0..a.len()).map(|i| valid(i).then(|| a.value(i).to_string())));
            }
            OpenValues::I64(v) => {
                let a = any.downcast_ref::<Int64Array>().expect("type checked");
                v.extend((0..a.len()).map(|i| valid(i).then(|| a.value(i))));
            }
            OpenValues::F64(v) => {
                let a = any.downcast_ref::<Float64Array>().expect("type checked");
                v.extend((0..a.len()).map(|i| valid(i).then(|| a.value(i))));
            }
            OpenValues::Bool(v) => {
                let a = any.downcast_ref::<BooleanArray>().expect("type checked");
                v.extend((0..a.len()).map(|i| valid(i).then(|| a.value(i))));
            }
        }
    }
}

/// Write `bytes` to `path` atomically: into a hidden temporary file beside it, synced,
/// then renamed over `path`. A reader never sees a partial file, and a failed write
/// leaves the previous file as it was. Every file babble writes goes through here.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SchemaError> {
    let io = |action: &'static str| move |source| SchemaError::Io { file: shown(path), action, source };
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(io("create its directory"))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}", temp_suffix()));
    let result = (|| {
        let mut f = File::create(&tmp).map_err(io("create a temporary file"))?;
        f.write_all(bytes).map_err(io("write"))?;
        f.sync_all().map_err(io("sync"))?;
        std::fs::rename(&tmp, path).map_err(io("rename the temporary file into place"))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// [`write_atomic`] of a value as pretty JSON (records, reports, manifests).
pub fn write_json_atomic<T: serde::Serialize>(path: &Path, value: &T) -> Result<(), SchemaError> {
    let text = serde_json::to_string_pretty(value).expect("records serialise");
    write_atomic(path, text.as_bytes())
}

/// A suffix for temporary files unique within this process and across processes:
/// `tmp-<pid>-<counter>-<nanoseconds>` (two threads or two runs never share a name).
pub fn temp_suffix() -> String {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.subsec_nanos());
    format!("tmp-{}-{}-{nanos}", std::process::id(), COUNTER.fetch_add(1, Ordering::Relaxed))
}

/// The largest table (or file hashed beside one) babble reads.
pub const TABLE_LIMIT: u64 = babble_files::LOG_LIMIT;

/// Whether `file_name` is one of babble's temporaries: `.<name>.tmp-<pid>-<counter>-<ns>`,
/// as [`write_atomic`] names them. A person's `.profile.tmp-1` or `.notes.tmp` is not.
pub fn is_temp_name(file_name: &str) -> bool {
    let Some(rest) = file_name.strip_prefix('.') else { return false };
    let Some(at) = rest.rfind(".tmp-") else { return false };
    let numbers: Vec<&str> = rest[at + ".tmp-".len()..].split('-').collect();
    at > 0 && numbers.len() == 3 && numbers.iter().all(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
}

/// SHA-256 of a file's bytes: the content hash tables are cached and compared by.
/// Streamed in 64 KiB blocks: hashing a run's tables (the cache, a study collecting
/// hundreds of runs) holds one block in memory, not the largest file.
pub fn file_hash(path: &Path) -> Result<String, SchemaError> {
    use sha2::{Digest, Sha256};
    use std::io::Read;
    let io = |source| SchemaError::Io { file: shown(path), action: "read", source };
    let (mut file, _) = babble_files::open(path, TABLE_LIMIT, "file").map_err(|e| match e {
        babble_files::ReadError::Io { source, .. } => io(source),
        e => SchemaError::Read(e),
    })?;
    let mut hasher = Sha256::new();
    let mut block = vec![0u8; 64 * 1024];
    loop {
        match file.read(&mut block) {
            Ok(0) => break,
            Ok(n) => hasher.update(&block[..n]),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(io(e)),
        }
    }
    Ok(hasher.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// Only the provenance, without reading or validating the data.
pub fn read_provenance(path: &Path) -> Result<Provenance, SchemaError> {
    let (_, provenance, _) = open(path)?;
    Ok(provenance)
}

type Opened = (ParquetRecordBatchReaderBuilder<File>, Provenance, BTreeMap<String, String>);

fn open(path: &Path) -> Result<Opened, SchemaError> {
    let (file, _) = babble_files::open(path, TABLE_LIMIT, "table")?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .map_err(|e| SchemaError::Parquet { file: shown(path), message: e.to_string() })?;
    let pairs: BTreeMap<String, String> = builder
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .map(|kv| kv.iter().filter_map(|k| Some((k.key.clone(), k.value.clone()?))).collect())
        .unwrap_or_default();
    if !pairs.contains_key("babble.table") {
        return Err(SchemaError::NotBabble { file: shown(path) });
    }
    let provenance = Provenance::from_pairs(&pairs).map_err(|(key, message)| SchemaError::BadMetadata {
        file: shown(path),
        key,
        message,
    })?;
    Ok((builder, provenance, pairs))
}

/// Read a table of kind `schema`, validating kind, columns, types, nulls,
/// finiteness and ranges. Every error names the file and the column.
pub fn read_table(path: &Path, schema: &'static TableSchema) -> Result<(Table, Provenance), SchemaError> {
    let (table, _, provenance) = read_columns(path, schema, None)?;
    Ok((table, provenance))
}

/// Read a table of an open contract (see [`write_open_table`]): the contract's
/// columns validated as [`read_table`] does; every other column must be a non-null
/// Utf8 column (a varied setting) or a Float64 column (a scalar, nulls allowed, finite).
pub fn read_open_table(
    path: &Path,
    schema: &'static TableSchema,
    after: usize,
) -> Result<(Table, OpenColumns, Provenance), SchemaError> {
    read_columns(path, schema, Some(after))
}

fn read_columns(
    path: &Path,
    schema: &'static TableSchema,
    open_after: Option<usize>,
) -> Result<(Table, OpenColumns, Provenance), SchemaError> {
    let file = shown(path);
    let (builder, provenance, _) = open(path)?;
    if provenance.table != schema.name || provenance.kind != schema.kind {
        return Err(SchemaError::WrongTable {
            file,
            expected: schema.id(),
            found: format!("{}/{}", provenance.kind, provenance.table),
        });
    }
    let width = provenance.n_muscles;
    let arrow = builder.schema().clone();
    for col in schema.columns {
        let field = arrow.field_with_name(col.name).map_err(|_| SchemaError::MissingColumn {
            file: file.clone(),
            table: schema.name,
            column: col.name,
        })?;
        let expected = col.ty.arrow(width);
        let matches = match (&expected, field.data_type()) {
            (DataType::FixedSizeList(_, a), DataType::FixedSizeList(item, b)) => {
                a == b && item.data_type() == &DataType::Float64
            }
            (a, b) => a == b,
        };
        if !matches {
            return Err(SchemaError::WrongType {
                file: file.clone(),
                column: col.name,
                expected: format!("{expected}"),
                found: format!("{}", field.data_type()),
            });
        }
    }
    let mut names: Vec<&str> = arrow.fields().iter().map(|f| f.name().as_str()).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(SchemaError::BadColumn {
            file,
            column: w[0].to_string(),
            message: "appears twice; a babble table names each column once".into(),
        });
    }
    let extras: Vec<Field> =
        arrow.fields().iter().filter(|f| schema.column(f.name()).is_none()).map(|f| f.as_ref().clone()).collect();
    if let Some(extra) = extras.first()
        && open_after.is_none()
    {
        return Err(SchemaError::UnexpectedColumn { file, table: schema.name, column: extra.name().clone() });
    }
    let mut extra = OpenColumns { after: open_after.unwrap_or(0), ..Default::default() };
    for f in &extras {
        let Some(values) = OpenValues::empty_like(f.data_type()) else {
            return Err(SchemaError::UnexpectedColumn {
                file,
                table: schema.name,
                column: format!("{} ({}; a study column is Utf8, Int64, Float64 or Boolean)", f.name(), f.data_type()),
            });
        };
        // Which role: as the writer marked it; a file without the mark (an older
        // babble's) has its settings as text and its scalars as floats.
        let setting = match f.metadata().get(FIELD_ROLE).map(String::as_str) {
            Some(role) => role == "setting",
            None => f.data_type() == &DataType::Utf8,
        };
        if setting {
            extra.varied.push((f.name().clone(), values))
        } else {
            extra.scalars.push((f.name().clone(), values))
        }
    }
    let reader = builder.build().map_err(|e| SchemaError::Parquet { file: file.clone(), message: e.to_string() })?;
    let mut acc: Vec<Values> = schema
        .columns
        .iter()
        .map(|c| match c.ty {
            ColumnType::F64 => Values::F64(Vec::new()),
            ColumnType::U32 => Values::U32(Vec::new()),
            ColumnType::I64 => Values::I64(Vec::new()),
            ColumnType::U64 => Values::U64(Vec::new()),
            ColumnType::Bool => Values::Bool(Vec::new()),
            ColumnType::Utf8 => Values::Utf8(Vec::new()),
            ColumnType::Posture => Values::Posture(Vec::new()),
            ColumnType::Jacobian => Values::Jacobian(Vec::new()),
            ColumnType::Matrix => Values::Matrix(Vec::new()),
        })
        .collect();
    let mut seen = 0usize;
    for batch in reader {
        let batch = batch.map_err(|e| SchemaError::Parquet { file: file.clone(), message: e.to_string() })?;
        for (i, col) in schema.columns.iter().enumerate() {
            let array = batch.column_by_name(col.name).expect("checked above");
            if array.null_count() > 0 {
                let row = (0..array.len()).find(|r| array.is_null(*r)).unwrap_or(0);
                return Err(SchemaError::Null { file: file.clone(), column: col.name, row: seen + row });
            }
            if let Some(list) = array.as_any().downcast_ref::<FixedSizeListArray>()
                && list.values().null_count() > 0
            {
                let len = list.value_length().max(1) as usize;
                let item = (0..list.values().len()).find(|i| list.values().is_null(*i)).unwrap_or(0);
                return Err(SchemaError::Null { file: file.clone(), column: col.name, row: seen + item / len });
            }
            append(&mut acc[i], array.as_ref());
        }
        for (name, values) in &mut extra.varied {
            let array = batch.column_by_name(name).expect("listed above");
            if array.null_count() > 0 {
                let row = (0..array.len()).find(|r| array.is_null(*r)).unwrap_or(0);
                return Err(SchemaError::BadColumn {
                    file: file.clone(),
                    column: name.clone(),
                    message: format!("null at row {}; a varied setting has a value in every row", seen + row),
                });
            }
            values.extend(array.as_ref());
        }
        for (name, values) in &mut extra.scalars {
            let before = values.len();
            values.extend(batch.column_by_name(name).expect("listed above").as_ref());
            if let Some(row) = values.first_non_finite().filter(|&r| r >= before) {
                return Err(SchemaError::BadColumn {
                    file: file.clone(),
                    column: name.clone(),
                    message: format!("NaN or infinity at row {row} (an absent value is null)"),
                });
            }
        }
        seen += batch.num_rows();
    }
    let columns = schema.columns.iter().map(|c| c.name).zip(acc).collect();
    let table = Table::build(schema, width, columns, &file, Some(&provenance.commands))?;
    Ok((table, extra, provenance))
}

fn append(acc: &mut Values, array: &dyn Array) {
    let any = array.as_any();
    match acc {
        Values::F64(v) => v.extend_from_slice(any.downcast_ref::<Float64Array>().expect("type checked").values()),
        Values::U32(v) => v.extend_from_slice(any.downcast_ref::<UInt32Array>().expect("type checked").values()),
        Values::I64(v) => v.extend_from_slice(any.downcast_ref::<Int64Array>().expect("type checked").values()),
        Values::U64(v) => v.extend_from_slice(any.downcast_ref::<UInt64Array>().expect("type checked").values()),
        Values::Bool(v) => v.extend(any.downcast_ref::<BooleanArray>().expect("type checked").values().iter()),
        Values::Utf8(v) => {
            let s = any.downcast_ref::<StringArray>().expect("type checked");
            v.extend((0..s.len()).map(|i| s.value(i).to_string()));
        }
        Values::Posture(v) | Values::Jacobian(v) | Values::Matrix(v) => {
            let list = any.downcast_ref::<FixedSizeListArray>().expect("type checked");
            let width = list.value_length() as usize;
            let inner = list.values().as_any().downcast_ref::<Float64Array>().expect("type checked");
            let start = list.offset() * width;
            v.extend_from_slice(&inner.values()[start..start + list.len() * width]);
        }
    }
}

/// Rows of float features from any Parquet file (babble's or not): either one
/// `FixedSizeList<Float64>` column, or several `Float64` columns side by side.
/// Returns the values row-major, the row count and the width.
pub fn read_matrix(path: &Path, columns: &[&str]) -> Result<(Vec<f64>, usize, usize), SchemaError> {
    let file = shown(path);
    let (f, _) = babble_files::open(path, TABLE_LIMIT, "table")?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(f)
        .map_err(|e| SchemaError::Parquet { file: file.clone(), message: e.to_string() })?;
    let schema = builder.schema().clone();
    let leak = |s: &str| -> &'static str { Box::leak(s.to_string().into_boxed_str()) };
    for c in columns {
        let field = schema.field_with_name(c).map_err(|_| SchemaError::UnexpectedColumn {
            file: file.clone(),
            table: "input",
            column: format!(
                "{c} (not in the file; it has {})",
                schema.fields().iter().map(|f| f.name().as_str()).collect::<Vec<_>>().join(", ")
            ),
        })?;
        let ok = match field.data_type() {
            DataType::Float64 => true,
            DataType::FixedSizeList(item, _) => columns.len() == 1 && item.data_type() == &DataType::Float64,
            _ => false,
        };
        if !ok {
            return Err(SchemaError::WrongType {
                file: file.clone(),
                column: leak(c),
                expected: "one FixedSizeList<Float64> column or Float64 columns".into(),
                found: field.data_type().to_string(),
            });
        }
    }
    let reader = builder.build().map_err(|e| SchemaError::Parquet { file: file.clone(), message: e.to_string() })?;
    let mut out = Vec::new();
    let mut rows = 0;
    let mut width = 0;
    for batch in reader {
        let batch = batch.map_err(|e| SchemaError::Parquet { file: file.clone(), message: e.to_string() })?;
        let arrays: Vec<&dyn Array> =
            columns.iter().map(|c| batch.column_by_name(c).expect("checked").as_ref()).collect();
        for (c, a) in columns.iter().zip(&arrays) {
            let inner = a.as_any().downcast_ref::<FixedSizeListArray>().map_or(0, |l| l.values().null_count());
            if a.null_count() > 0 || inner > 0 {
                let row = (0..a.len()).find(|r| a.is_null(*r)).unwrap_or(0);
                return Err(SchemaError::Null { file: file.clone(), column: leak(c), row: rows + row });
            }
        }
        if let Some(list) = arrays[0].as_any().downcast_ref::<FixedSizeListArray>() {
            width = list.value_length() as usize;
            let inner = list.values().as_any().downcast_ref::<Float64Array>().expect("type checked");
            let start = list.offset() * width;
            out.extend_from_slice(&inner.values()[start..start + list.len() * width]);
        } else {
            width = columns.len();
            let cols: Vec<&Float64Array> =
                arrays.iter().map(|a| a.as_any().downcast_ref::<Float64Array>().expect("type checked")).collect();
            for r in 0..batch.num_rows() {
                out.extend(cols.iter().map(|c| c.value(r)));
            }
        }
        rows += batch.num_rows();
    }
    if let Some(i) = out.iter().position(|v| !v.is_finite()) {
        let column = if columns.len() > 1 { columns[i % width.max(1)] } else { columns[0] };
        return Err(SchemaError::NotFinite { file, column: leak(column), row: i / width.max(1) });
    }
    Ok((out, rows, width))
}
