//! `babble inspect`: what a Parquet file holds, babble's or anyone's.

use std::fmt::Write as _;
use std::path::Path;

use arrow_array::{Array, BooleanArray, FixedSizeListArray, Float64Array, Int64Array, StringArray, UInt32Array};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;

use crate::error::SchemaError;

fn cell(array: &dyn Array, row: usize) -> String {
    if array.is_null(row) {
        return "null".into();
    }
    let any = array.as_any();
    if let Some(a) = any.downcast_ref::<Float64Array>() {
        return format!("{:.6}", a.value(row));
    }
    if let Some(a) = any.downcast_ref::<UInt32Array>() {
        return a.value(row).to_string();
    }
    if let Some(a) = any.downcast_ref::<Int64Array>() {
        return a.value(row).to_string();
    }
    if let Some(a) = any.downcast_ref::<BooleanArray>() {
        return a.value(row).to_string();
    }
    if let Some(a) = any.downcast_ref::<StringArray>() {
        return a.value(row).to_string();
    }
    if let Some(a) = any.downcast_ref::<FixedSizeListArray>() {
        let inner = a.value(row);
        let n = inner.len();
        let shown: Vec<String> = (0..n.min(4)).map(|i| cell(inner.as_ref(), i)).collect();
        return if n > 4 { format!("[{}, … ({n})]", shown.join(", ")) } else { format!("[{}]", shown.join(", ")) };
    }
    format!("<{}>", array.data_type())
}

/// A readable report: schema (with units from the contract when known), row count,
/// provenance metadata, and the first `rows` rows.
pub fn inspect(path: &Path, rows: usize) -> Result<String, SchemaError> {
    let shown = path.display().to_string();
    let (file, _) = babble_files::open(path, crate::parquet_io::TABLE_LIMIT, "table")?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .map_err(|e| SchemaError::Parquet { file: shown.clone(), message: e.to_string() })?;
    let meta = builder.metadata().file_metadata().clone();
    let kv: Vec<(String, String)> = meta
        .key_value_metadata()
        .map(|kv| kv.iter().map(|k| (k.key.clone(), k.value.clone().unwrap_or_default())).collect())
        .unwrap_or_default();
    let get = |k: &str| kv.iter().find(|(key, _)| key == k).map(|(_, v)| v.clone());
    let contract = match (get("babble.kind").or_else(|| get("babble.stage")), get("babble.table")) {
        (Some(s), Some(t)) => crate::find(&s, &t),
        _ => None,
    };
    let schema = builder.schema().clone();
    let mut out = String::new();
    let _ = writeln!(out, "file     {shown}");
    let _ = writeln!(out, "rows     {}", meta.num_rows());
    if let Some(c) = contract {
        let _ = writeln!(out, "table    {}/{} — {}", c.kind, c.name, c.meaning);
    }
    let _ = writeln!(out, "\nschema");
    for f in schema.fields() {
        // What the file says of its column (babble writes the contract's unit and
        // description into the field), else the contract's own text (an older file).
        let doc = contract.and_then(|c| c.column(f.name()));
        let meta = |key: &str| f.metadata().get(key).cloned();
        let unit = meta(crate::FIELD_UNIT).or_else(|| doc.map(|d| d.unit.to_string())).unwrap_or_default();
        let unit = if unit.is_empty() { unit } else { format!("[{unit}]") };
        let meaning = meta(crate::FIELD_DESCRIPTION).or_else(|| doc.map(|d| d.meaning.to_string())).unwrap_or_default();
        let _ = writeln!(out, "  {:<12} {:<34} {:<6} {meaning}", f.name(), f.data_type().to_string(), unit);
    }
    let babble: Vec<&(String, String)> = kv.iter().filter(|(k, _)| k.starts_with("babble.")).collect();
    if !babble.is_empty() {
        let _ = writeln!(out, "\nprovenance");
        for (k, v) in babble {
            let _ = writeln!(out, "  {k:<20} {v}");
        }
    }
    let reader = builder
        .with_batch_size(rows.max(1))
        .build()
        .map_err(|e| SchemaError::Parquet { file: shown.clone(), message: e.to_string() })?;
    let _ = writeln!(out, "\nfirst rows");
    let names: Vec<String> = schema.fields().iter().map(|f| f.name().clone()).collect();
    let _ = writeln!(out, "  {}", names.join(" | "));
    let mut left = rows;
    for batch in reader {
        let batch = batch.map_err(|e| SchemaError::Parquet { file: shown.clone(), message: e.to_string() })?;
        for r in 0..batch.num_rows().min(left) {
            let cells: Vec<String> = batch.columns().iter().map(|c| cell(c.as_ref(), r)).collect();
            let _ = writeln!(out, "  {}", cells.join(" | "));
        }
        left = left.saturating_sub(batch.num_rows());
        if left == 0 {
            break;
        }
    }
    Ok(out)
}
