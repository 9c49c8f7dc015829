//! Where a benchmark leaves its figures for the docs. With `BABBLE_RESULTS` set (by
//! `docs/results/update.sh bench`), each call appends one JSON line, `{"bench": …,
//! "fields": {…}}`, to that file; `docs/results/update.py measure bench` turns the lines
//! into `docs/results/bench.tsv`, which the pages quote. Without it nothing is written:
//! the printed table is the benchmark's output, as in tests/run.

use std::io::Write;

pub fn record(bench: &str, fields: serde_json::Value) {
    let Some(path) = std::env::var_os("BABBLE_RESULTS") else { return };
    let line = serde_json::json!({ "bench": bench, "fields": fields });
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .unwrap_or_else(|e| panic!("BABBLE_RESULTS={}: {e}", path.to_string_lossy()));
    writeln!(file, "{line}").unwrap_or_else(|e| panic!("BABBLE_RESULTS={}: {e}", path.to_string_lossy()));
}
