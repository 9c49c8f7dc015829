use crate::goal_space::{goals, home, postures};
use std::collections::BTreeMap;
use std::sync::Arc;

use arrow_array::{Float64Array, RecordBatch, UInt32Array};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;

use super::*;
use crate::goal_space::{GOALS, HOME, POSTURES};

fn provenance(table: &str, n: usize) -> Provenance {
    Provenance {
        table: table.into(),
        stage: "goal-space".into(),
        kind: "goal-space".into(),
        writer: None,
        config: "{}".into(),
        config_hash: sha256_hex(b"{}"),
        inputs: BTreeMap::new(),
        seed: 7,
        version: BABBLE_VERSION.into(),
        n_muscles: n,
        arm: "sim:paper".into(),
        commands: Commands::pam(),
    }
}

fn goals(n: usize) -> Table {
    let f = |k: f64| (0..n).map(|i| i as f64 * 0.03 + k).collect::<Vec<_>>();
    let u = |m: u32| (0..n as u32).map(|i| i * m).collect::<Vec<_>>();
    Table::new(
        &GOALS,
        0,
        vec![
            goals::GOAL.with(u(1)),
            goals::X.with(f(0.1)),
            goals::Y.with(f(-0.2)),
            goals::Z.with(f(0.3)),
            goals::I.with(u(1)),
            goals::J.with(u(2)),
            goals::K.with(u(3)),
        ],
    )
    .unwrap()
}

fn home(q: Vec<f64>) -> Result<Table, SchemaError> {
    Table::new(
        &HOME,
        q.len(),
        vec![
            home::Q_HOME.with(q.clone()),
            home::Q.with(q),
            home::X.with(vec![0.1]),
            home::Y.with(vec![0.2]),
            home::Z.with(vec![0.3]),
            home::T.with(vec![0.2]),
        ],
    )
}

#[test]
fn round_trip_is_exact_and_bytes_are_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.parquet"), dir.path().join("b.parquet"));
    let t = goals(50);
    let ha = write_table(&a, &t, &provenance("goals", 0)).unwrap();
    let hb = write_table(&b, &t, &provenance("goals", 0)).unwrap();
    assert_eq!(ha, hb);
    assert_eq!(ha, file_hash(&a).unwrap());
    let (back, prov) = read_table(&a, &GOALS).unwrap();
    assert_eq!(back, t);
    assert_eq!(prov, provenance("goals", 0));

    let h = home((0..24).map(|i| i as f64 / 60.0).collect()).unwrap();
    write_table(&a, &h, &provenance("home", 24)).unwrap();
    let (back, _) = read_table(&a, &HOME).unwrap();
    assert_eq!(back.get(crate::goal_space::home::Q).unwrap().row(0), h.get(crate::goal_space::home::Q).unwrap().row(0));
    assert_eq!(back, h);
}

/// Which float encoding a written file uses for column `name`.
fn split_encoded(path: &std::path::Path, name: &str) -> bool {
    use parquet::file::reader::FileReader;
    let reader = parquet::file::reader::SerializedFileReader::new(std::fs::File::open(path).unwrap()).unwrap();
    let rg = reader.metadata().row_group(0);
    let column = rg.columns().iter().find(|c| c.column_path().string().starts_with(name)).unwrap();
    column.encodings().any(|e| e == parquet::basic::Encoding::BYTE_STREAM_SPLIT)
}

/// Full-precision floats are stored in byte planes (smaller), exactly repeating ones
/// plain (smaller still); either way they read back bit for bit.
#[test]
fn float_columns_take_the_smaller_lossless_encoding() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("postures.parquet");
    let postures = |q: Vec<f64>| {
        let n = q.len() / 24;
        let xs: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
        Table::new(
            &POSTURES,
            24,
            vec![
                postures::SAMPLE.with((0..n as u32).collect()),
                postures::T.with(xs.clone()),
                postures::Q_TARGET.with(q.clone()),
                postures::Q_SENT.with(q.clone()),
                postures::Q.with(q),
                postures::X.with(xs.clone()),
                postures::Y.with(xs.clone()),
                postures::Z.with(xs),
                postures::COMMANDS.with(vec![1; n]),
                postures::CLAMPS.with(vec![0; n]),
            ],
        )
        .unwrap()
    };
    // A pressure sensor's readings: every bit of the mantissa used.
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let noisy: Vec<f64> = (0..24 * 2000)
        .map(|_| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            0.4 * (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect();
    let t = postures(noisy.clone());
    let split_bytes = write_table(&p, &t, &provenance("postures", 24)).map(|_| std::fs::metadata(&p).unwrap().len());
    assert!(split_encoded(&p, "q_target"), "full-precision floats should be split into byte planes");
    assert_eq!(read_table(&p, &POSTURES).unwrap().0, t);
    // Each value twice in a row, at scattered places (as in a symmetric covariance):
    // the plain bytes repeat in 8-byte runs, the byte planes only in single bytes.
    let repeated: Vec<f64> = noisy
        .chunks(24)
        .flat_map(|row| {
            let half = &row[..12];
            half.iter().copied().chain((0..12).map(|i| half[(i * 5 + 3) % 12])).collect::<Vec<_>>()
        })
        .collect();
    let t = postures(repeated);
    write_table(&p, &t, &provenance("postures", 24)).unwrap();
    assert!(!split_encoded(&p, "q_target"), "exactly repeating floats should stay plain");
    assert!(std::fs::metadata(&p).unwrap().len() < split_bytes.unwrap());
    assert_eq!(read_table(&p, &POSTURES).unwrap().0, t);
}

#[test]
fn invalid_tables_cannot_be_built() {
    let mut q = vec![0.2; 24];
    q[5] = f64::NAN;
    assert!(matches!(home(q), Err(SchemaError::NotFinite { column: "q_home", row: 0, .. })));
    // A command outside the arm's range: refused when the table is stamped with the
    // arm's range, and when it is written.
    let mut q = vec![0.2; 24];
    q[5] = 0.41;
    let err = home(q.clone()).unwrap().on_arm(&Commands::pam()).unwrap_err();
    assert!(matches!(err, SchemaError::OutOfRange { column: "q_home", .. }), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let err =
        write_table(&dir.path().join("home.parquet"), &home(q.clone()).unwrap(), &provenance("home", 24)).unwrap_err();
    assert!(matches!(err, SchemaError::OutOfRange { column: "q_home", .. }), "{err}");
    assert!(!dir.path().join("home.parquet").exists());
    // On an arm of activations in [0, 1] the same command is in range, and is read back so.
    let activation = Commands { unit: "activation".into(), range: [0.0, 1.0] };
    let t = home(q).unwrap().on_arm(&activation).unwrap();
    let p = dir.path().join("home.parquet");
    let mut prov = provenance("home", 24);
    prov.commands = activation.clone();
    write_table(&p, &t, &prov).unwrap();
    let (back, prov_back) = read_table(&p, &HOME).unwrap();
    assert_eq!((back.commands(), &prov_back.commands), (&activation, &activation));
    let mut q = vec![0.2; 24];
    q[5] = 1.5;
    assert!(home(q).unwrap().on_arm(&activation).is_err());
    let missing = Table::new(&GOALS, 0, vec![goals::GOAL.with(vec![1])]).unwrap_err();
    assert!(missing.to_string().contains("lacks column `x`"), "{missing}");
}

/// Write a Parquet file by hand, with babble metadata but columns of our choosing.
fn handmade(path: &std::path::Path, fields: Vec<(&str, DataType)>, table: &str) {
    let schema =
        Arc::new(Schema::new(fields.iter().map(|(n, t)| Field::new(*n, t.clone(), false)).collect::<Vec<_>>()));
    let arrays = fields
        .iter()
        .map(|(_, t)| -> arrow_array::ArrayRef {
            match t {
                DataType::UInt32 => Arc::new(UInt32Array::from(vec![1u32])),
                _ => Arc::new(Float64Array::from(vec![1.0])),
            }
        })
        .collect();
    let batch = RecordBatch::try_new(schema.clone(), arrays).unwrap();
    let kv = provenance(table, 0).to_pairs().into_iter().map(|(k, v)| KeyValue::new(k, v)).collect();
    let props = WriterProperties::builder().set_key_value_metadata(Some(kv)).build();
    let mut w = ArrowWriter::try_new(std::fs::File::create(path).unwrap(), schema, Some(props)).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
}

#[test]
fn wrong_missing_or_extra_columns_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("goals.parquet");
    let mut cols = vec![
        ("goal", DataType::UInt32),
        ("x", DataType::Float64),
        ("y", DataType::Float64),
        ("i", DataType::UInt32),
        ("j", DataType::UInt32),
        ("k", DataType::UInt32),
    ];
    handmade(&p, cols.clone(), "goals");
    let e = read_table(&p, &GOALS).unwrap_err().to_string();
    assert!(e.contains("goals.parquet") && e.contains("lacks column `z`"), "{e}");

    cols.push(("z", DataType::UInt32));
    handmade(&p, cols.clone(), "goals");
    let e = read_table(&p, &GOALS).unwrap_err().to_string();
    assert!(e.contains("column `z` should be Float64 but is UInt32"), "{e}");

    cols.pop();
    cols.push(("z", DataType::Float64));
    cols.push(("w", DataType::Float64));
    handmade(&p, cols, "goals");
    let e = read_table(&p, &GOALS).unwrap_err().to_string();
    assert!(e.contains("unexpected column `w`"), "{e}");
}

#[test]
fn other_tables_truncated_files_and_foreign_parquet_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("t.parquet");
    write_table(&p, &goals(3), &provenance("goals", 0)).unwrap();
    let e = read_table(&p, &POSTURES).unwrap_err().to_string();
    assert!(e.contains("holds table `goal-space/goals`, but `goal-space/postures` was expected"), "{e}");

    let bytes = std::fs::read(&p).unwrap();
    std::fs::write(&p, &bytes[..bytes.len() / 2]).unwrap();
    let e = read_table(&p, &GOALS).unwrap_err().to_string();
    assert!(e.contains("not a readable Parquet file"), "{e}");

    std::fs::write(&p, b"definitely not parquet").unwrap();
    assert!(read_table(&p, &GOALS).is_err());

    let e = read_table(&dir.path().join("missing.parquet"), &GOALS).unwrap_err().to_string();
    assert!(e.contains("missing.parquet: cannot open"), "{e}");
}

#[test]
fn a_failed_write_leaves_the_old_file_and_no_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("goals.parquet");
    write_table(&p, &goals(4), &provenance("goals", 0)).unwrap();
    let before = std::fs::read(&p).unwrap();
    // Renaming over a directory fails after the temporary is written.
    let blocked = dir.path().join("blocked.parquet");
    std::fs::create_dir(&blocked).unwrap();
    std::fs::write(blocked.join("keep"), b"x").unwrap();
    assert!(write_table(&blocked, &goals(4), &provenance("goals", 0)).is_err());
    assert_eq!(std::fs::read(&p).unwrap(), before);
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn catalogue_in_readme_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let want = catalogue_markdown();
    if std::env::var_os("BABBLE_WRITE_CATALOGUE").is_some() {
        std::fs::write(path, &want).unwrap();
    }
    let have = std::fs::read_to_string(path).unwrap_or_default();
    assert!(have == want, "schemas/README.md is stale: run `BABBLE_WRITE_CATALOGUE=1 cargo test -p babble-schemas`");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(32))]
    #[test]
    fn any_valid_postures_round_trip(rows in proptest::collection::vec(proptest::collection::vec(0.0f64..=0.4, 3), 1..40)) {
        let n = rows.len();
        let flat: Vec<f64> = rows.concat();
        let xs: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
        let t = Table::new(&POSTURES, 3, vec![
            postures::SAMPLE.with((0..n as u32).collect()),
            postures::T.with(xs.clone()),
            postures::Q_TARGET.with(flat.clone()),
            postures::Q_SENT.with(flat.clone()),
            postures::Q.with(flat),
            postures::X.with(xs.clone()),
            postures::Y.with(xs.clone()),
            postures::Z.with(xs),
            postures::COMMANDS.with(vec![1; n]),
            postures::CLAMPS.with(vec![0; n]),
        ]).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("postures.parquet");
        write_table(&p, &t, &provenance("postures", 3)).unwrap();
        let (back, _) = read_table(&p, &POSTURES).unwrap();
        proptest::prop_assert_eq!(back, t);
    }
}

#[test]
fn streamed_file_hash_equals_the_hash_of_the_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for len in [0usize, 1, 65_535, 65_536, 200_001] {
        let bytes: Vec<u8> = (0..len).map(|i| (i * 31 % 251) as u8).collect();
        let p = dir.path().join(format!("f{len}"));
        std::fs::write(&p, &bytes).unwrap();
        assert_eq!(file_hash(&p).unwrap(), sha256_hex(&bytes), "{len} bytes");
    }
}

fn study_table(seeds: Vec<u64>) -> Table {
    use crate::study::{RUNS, runs};
    let variants = seeds.iter().map(|s| format!("k={}", s % 2)).collect();
    Table::new(&RUNS, 0, vec![runs::VARIANT.with(variants), runs::SEED.with(seeds)]).unwrap()
}

#[test]
fn open_study_tables_round_trip_with_their_extra_columns() {
    use crate::study::{IDENTITY, RUNS};
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("study.parquet");
    let table = study_table(vec![1, 2, 3]);
    let extra = OpenColumns {
        after: IDENTITY,
        varied: vec![("gmm-fit.reg_covar".into(), OpenValues::F64(vec![Some(1e-6), Some(1e-5), Some(1e-6)]))],
        scalars: vec![
            ("goal-space.goals_xc".into(), OpenValues::I64(vec![Some(180), None, Some(171)])),
            ("goal-space.hull_volume_l".into(), OpenValues::F64(vec![Some(20.5), Some(19.0), None])),
            ("cma-babbling.fig7".into(), OpenValues::Bool(vec![Some(true), None, Some(false)])),
        ],
    };
    let mut prov = provenance("study", 0);
    prov.kind = "study".into();
    prov.stage = "study".into();
    write_open_table(&p, &table, &extra, &prov).unwrap();
    let (back, open, _) = read_open_table(&p, &RUNS, IDENTITY).unwrap();
    assert_eq!((back, open), (table.clone(), extra.clone()));
    // The varied columns sit right after the identity columns, as documented.
    let names: Vec<String> =
        parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(std::fs::File::open(&p).unwrap())
            .unwrap()
            .schema()
            .fields()
            .iter()
            .map(|f| f.name().clone())
            .collect();
    assert_eq!(
        names,
        [
            "variant",
            "seed",
            "gmm-fit.reg_covar",
            "goal-space.goals_xc",
            "goal-space.hull_volume_l",
            "cma-babbling.fig7"
        ]
    );
    // Each column says its unit, what it is and (an open one) its role; the schema
    // carries the provenance, as the footer does.
    let arrow =
        parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(std::fs::File::open(&p).unwrap())
            .unwrap()
            .schema()
            .clone();
    let meta = |name: &str, key: &str| arrow.field_with_name(name).unwrap().metadata().get(key).cloned();
    assert_eq!(meta("seed", FIELD_DESCRIPTION).as_deref(), Some("the pipeline seed of the run"));
    assert_eq!(meta("gmm-fit.reg_covar", FIELD_ROLE).as_deref(), Some("setting"));
    assert_eq!(meta("goal-space.hull_volume_l", FIELD_UNIT).as_deref(), Some("L"));
    assert_eq!(meta("goal-space.goals_xc", FIELD_ROLE).as_deref(), Some("summary"));
    assert_eq!(arrow.metadata().get("babble.stage").map(String::as_str), Some("study"));
    // A closed reader refuses the extra columns.
    assert!(matches!(read_table(&p, &RUNS), Err(SchemaError::UnexpectedColumn { .. })));
    // An infinite scalar is refused on write, and on read in a file another tool wrote.
    let mut bad = extra.clone();
    bad.scalars[1].1 = OpenValues::F64(vec![Some(1.0), Some(f64::INFINITY), None]);
    let e = write_open_table(&p, &table, &bad, &prov).unwrap_err().to_string();
    assert!(e.contains("goal-space.hull_volume_l") && e.contains("NaN or infinity"), "{e}");
    let mut bad = extra.clone();
    bad.varied[0].1 = OpenValues::F64(vec![Some(1e-6), None, Some(1e-6)]);
    let e = write_open_table(&p, &table, &bad, &prov).unwrap_err().to_string();
    assert!(e.contains("gmm-fit.reg_covar") && e.contains("null at row 1"), "{e}");
    let foreign = dir.path().join("foreign.parquet");
    let schema = Arc::new(Schema::new(vec![
        Field::new("variant", DataType::Utf8, false),
        Field::new("seed", DataType::UInt64, false),
        Field::new("x.y", DataType::Float64, true),
    ]));
    let batch = RecordBatch::try_new(
        schema.clone(),
        vec![
            Arc::new(arrow_array::StringArray::from(vec!["base"])),
            Arc::new(arrow_array::UInt64Array::from(vec![1u64])),
            Arc::new(Float64Array::from(vec![f64::NAN])),
        ],
    )
    .unwrap();
    let props = WriterProperties::builder()
        .set_key_value_metadata(Some(prov.to_pairs().into_iter().map(|(k, v)| KeyValue::new(k, v)).collect()))
        .build();
    let mut w = ArrowWriter::try_new(std::fs::File::create(&foreign).unwrap(), schema, Some(props)).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
    let e = read_open_table(&foreign, &RUNS, IDENTITY).unwrap_err().to_string();
    assert!(e.contains("x.y") && e.contains("NaN or infinity"), "{e}");
    // One name twice (another tool can write that): refused, not misread.
    let twice = Arc::new(Schema::new(vec![
        Field::new("variant", DataType::Utf8, false),
        Field::new("seed", DataType::UInt64, false),
        Field::new("x.y", DataType::Utf8, false),
        Field::new("x.y", DataType::Float64, true),
    ]));
    let batch = RecordBatch::try_new(
        twice.clone(),
        vec![
            Arc::new(arrow_array::StringArray::from(vec!["base"])),
            Arc::new(arrow_array::UInt64Array::from(vec![1u64])),
            Arc::new(arrow_array::StringArray::from(vec!["a"])),
            Arc::new(Float64Array::from(vec![1.0])),
        ],
    )
    .unwrap();
    let props = WriterProperties::builder()
        .set_key_value_metadata(Some(prov.to_pairs().into_iter().map(|(k, v)| KeyValue::new(k, v)).collect()))
        .build();
    let mut w = ArrowWriter::try_new(std::fs::File::create(&foreign).unwrap(), twice, Some(props)).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
    let e = read_open_table(&foreign, &RUNS, IDENTITY).unwrap_err().to_string();
    assert!(e.contains("x.y") && e.contains("twice"), "{e}");
    let mut clash = extra;
    clash.scalars[0].0 = "gmm-fit.reg_covar".into();
    let e = write_open_table(&p, &table, &clash, &prov).unwrap_err().to_string();
    assert!(e.contains("named twice"), "{e}");
}

/// The contract files are left out of stages' code hashes (`src/contracts/mod.rs`), so
/// they must hold data only: a function there could change a table without rerunning
/// the stage that writes it. And a contract the generated list missed would be missing
/// from the catalogue and from every lookup by id.
#[test]
fn the_unhashed_contract_files_hold_data_only_and_all_are_listed() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/contracts");
    let index = std::fs::read_to_string(dir.join("mod.rs")).unwrap();
    let mut files = 0;
    let mut listed_total = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let code: String = text.lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n");
        for word in ["fn ", "impl ", "impl<", "macro_rules!"] {
            assert!(!code.contains(word), "{}: `{word}` in a contract file (they are not code-hashed)", path.display());
        }
        let stem = path.file_stem().unwrap().to_str().unwrap().to_string();
        if stem == "mod" {
            continue;
        }
        files += 1;
        assert!(index.contains(&format!("pub mod {stem};")), "src/contracts/mod.rs lacks `pub mod {stem};`");
        // The generated list (schemas/build.rs) holds every contract the file builds,
        // however its declaration is spelt.
        let built = code.matches("TableSchema {").count();
        let listed = crate::ALL.iter().filter(|t| code.contains(&format!("kind: \"{}\"", t.kind))).count();
        assert_eq!(listed, built, "{}: {built} contracts built, {listed} listed by schemas/build.rs", path.display());
        listed_total += listed;
    }
    assert_eq!(files, index.matches("pub mod ").count());
    let all = crate::all_tables();
    assert_eq!(listed_total, all.len());
    // A contract's fingerprint holds the file declaring its kind: exactly one file.
    for t in &all {
        let files = crate::CONTRACT_FILES.iter().filter(|(k, _)| *k == t.kind).count();
        assert_eq!(files, 1, "{}: its kind is declared in {files} contract files", t.id());
    }
    let mut ids: Vec<String> = all.iter().map(|t| t.id()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), all.len(), "a contract is listed twice");
}

#[test]
fn a_fingerprint_follows_every_declared_property_of_a_contract() {
    use crate::{Column, ColumnType, TableSchema};
    static COLS: [Column; 1] = [Column::new("x", ColumnType::F64, "m", "hand x")];
    static A: TableSchema = TableSchema { name: "t", kind: "k", meaning: "m", columns: &COLS };
    let same = TableSchema { name: "t", kind: "k", meaning: "m", columns: &COLS };
    assert_eq!(A.fingerprint(), same.fingerprint());
    static UNIT: [Column; 1] = [Column::new("x", ColumnType::F64, "mm", "hand x")];
    static RANGE: [Column; 1] = [Column::new("x", ColumnType::F64, "m", "hand x").within(0.0, 1.0)];
    static TYPE: [Column; 1] = [Column::new("x", ColumnType::U32, "m", "hand x")];
    for columns in [&UNIT[..], &RANGE[..], &TYPE[..], &[]] {
        assert_ne!(TableSchema { columns, ..same }.fingerprint(), A.fingerprint(), "{columns:?}");
    }
    assert_ne!(TableSchema { meaning: "other", ..same }.fingerprint(), A.fingerprint());
    assert_ne!(TableSchema { kind: "j", ..same }.fingerprint(), A.fingerprint());
}

/// Only the names babble's own atomic writes give are temporaries: a person's hidden
/// files with `.tmp` in their names are not.
#[test]
fn only_babbles_own_temporary_names_are_temporaries() {
    let ours = format!(".goals.parquet.{}", crate::temp_suffix());
    assert!(crate::is_temp_name(&ours), "{ours}");
    assert!(crate::is_temp_name(".manifest.tmp-4242-4-1"));
    assert!(crate::is_temp_name(".shards.json.host.tmp-1-2-3"));
    for theirs in [
        ".profile.tmp-1",
        ".thesis.tex.tmp-3",
        ".notes.tmp",
        "goals.parquet.tmp-1-2-3",
        "..tmp-1-2-3",
        ".x.tmp-1-2-",
        ".x.tmp-a-2-3",
    ] {
        assert!(!crate::is_temp_name(theirs), "{theirs}");
    }
}
