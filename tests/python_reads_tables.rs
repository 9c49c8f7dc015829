//! The tables are readable outside Rust: pyarrow and polars (installed by `tests/run`)
//! read every goal-space table with the documented types and row counts.

use crate::common;

use std::process::Command;

#[test]
fn pyarrow_and_polars_read_the_goal_space_tables() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    common::run_json("pipelines/paper.toml", &out, &["--set", "goal-space.n_postures=400"]);
    let python = common::peer_python();
    let o = Command::new(&python)
        .arg(common::root().join("tests/peers/read_tables.py"))
        .arg(&out)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", python.display()));
    let stdout = String::from_utf8_lossy(&o.stdout);
    println!("{stdout}");
    assert!(o.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("all tables read by pyarrow and polars as documented"));
}

/// Every table of a paper run, from Python: pyarrow's `read_schema`/`read_table`,
/// polars and DuckDB show the same `babble.*` provenance, and each column's unit and
/// description (field metadata) are the contract's, as `babble inspect` prints them.
#[test]
fn pyarrow_polars_and_duckdb_see_the_provenance_and_units_babble_inspect_prints() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    common::run_json("pipelines/paper.toml", &out, &common::tiny_paper());
    let mut expected = serde_json::Map::new();
    for stage in std::fs::read_dir(&out).unwrap().flatten().filter(|e| e.path().is_dir()) {
        for file in std::fs::read_dir(stage.path()).unwrap().flatten() {
            let path = file.path();
            if path.extension().is_none_or(|e| e != "parquet") {
                continue;
            }
            let provenance = babble_schemas::read_provenance(&path).unwrap();
            let contract = babble_schemas::find(&provenance.kind, &provenance.table).unwrap();
            let inspected = common::babble(&["inspect", path.to_str().unwrap()]);
            assert!(inspected.ok, "{}", inspected.stderr);
            let mut columns = Vec::new();
            for c in contract.columns {
                let line =
                    inspected.stdout.lines().find(|l| l.trim_start().starts_with(&format!("{} ", c.name))).unwrap();
                assert!(line.contains(c.meaning), "babble inspect: {line}");
                columns.push(serde_json::json!([c.name, c.unit, c.meaning]));
            }
            let pairs: serde_json::Map<String, serde_json::Value> =
                provenance.to_pairs().into_iter().map(|(k, v)| (k, v.into())).collect();
            let entry = serde_json::json!({ "provenance": pairs, "columns": columns });
            expected.insert(path.display().to_string(), entry);
        }
    }
    assert!(expected.len() >= 20, "{} tables", expected.len());
    let file = dir.path().join("expected.json");
    std::fs::write(&file, serde_json::to_string(&expected).unwrap()).unwrap();
    let o = Command::new(common::peer_python())
        .arg(common::root().join("tests/peers/provenance.py"))
        .arg(&file)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    println!("{stdout}");
    assert!(o.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("agree with babble on provenance, units and descriptions"));

    // docs/mujoco/why.py (docs/mujoco.md) measures any run from its tables alone.
    let o =
        Command::new(common::peer_python()).arg(common::root().join("docs/mujoco/why.py")).arg(&out).output().unwrap();
    let why = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{why}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        why.contains("| arm | sim:paper |") && why.contains("| muscles (unit, range) | 24 (MPa, 0–0.4) |"),
        "{why}"
    );
    let r2 = why.lines().find(|l| l.contains("global linear R²")).unwrap();
    let r2: f64 = r2.trim_end_matches(" |").rsplit("| ").next().unwrap().parse().unwrap();
    assert!((0.0..=1.0).contains(&r2), "{why}");
}
