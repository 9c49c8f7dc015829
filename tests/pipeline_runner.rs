//! The pipeline runner end to end: determinism, caching, partial reruns, provenance,
//! errors, and the goal-space stage's figures on the simulated `paper` arm.

use crate::common;

use common::{babble, root, run_json, stage, status, statuses, table_hashes};

const PAPER: &str = "pipelines/paper.toml";

#[test]
fn runs_are_bit_identical_across_thread_counts_and_the_second_run_is_cached() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let ra = run_json(PAPER, &a, &["--threads", "1"]);
    let rb = run_json(PAPER, &b, &["--threads", "2"]);
    assert_eq!(stage(&ra, "goal-space")["key"], stage(&rb, "goal-space")["key"]);
    assert!(statuses(&ra).iter().all(|(_, s)| s == "ran"));
    let (ha, hb) = (table_hashes(&a), table_hashes(&b));
    assert_eq!(ha.len(), 25, "{ha:?}");
    assert_eq!(ha, hb, "tables differ between --threads 1 and --threads 2");

    let again = run_json(PAPER, &a, &[]);
    assert!(statuses(&again).iter().all(|(_, s)| s == "cached"), "{:?}", statuses(&again));
    assert_eq!(table_hashes(&a), ha);

    let goals = stage(&ra, "goal-space")["summary"]["goals_xc"].as_u64().unwrap();
    println!("|X_C| = {goals} (paper: 179)");
    assert!((120..=260).contains(&goals), "|X_C| = {goals}");
}

#[test]
fn a_changed_parameter_reruns_and_changes_the_tables() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let tiny = common::tiny_paper();
    run_json(PAPER, &out, &tiny);
    let before = table_hashes(&out);
    let r = run_json(PAPER, &out, &[&tiny[..], &["--set", "goal-space.n_postures=500"]].concat());
    // The goal space changed, so everything downstream of it reruns too (the
    // repeatability test reads nothing and stays).
    let st = statuses(&r);
    assert!(st.iter().all(|(n, s)| s == if n == "repeatability" { "cached" } else { "ran" }), "{st:?}");
    assert_ne!(table_hashes(&out), before);
    assert_eq!(stage(&r, "goal-space")["summary"]["postures"], 500);
    // Back to the first value: recomputed (the store holds the 500 run), same bytes as the first time.
    let r = run_json(PAPER, &out, &tiny);
    assert_eq!(status(&r, "goal-space"), "ran");
    assert_eq!(table_hashes(&out), before);
}

#[test]
fn a_stored_table_from_another_version_config_or_tampered_is_recomputed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let tiny = common::tiny_paper();
    run_json(PAPER, &out, &tiny);
    let hashes = table_hashes(&out);

    // Another babble version wrote the record: its key cannot match.
    let record = out.join("goal-space/stage.json");
    let text = std::fs::read_to_string(&record).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["key"] = serde_json::json!("written-by-babble-0.0.1");
    std::fs::write(&record, serde_json::to_string(&v).unwrap()).unwrap();
    assert_eq!(status(&run_json(PAPER, &out, &tiny), "goal-space"), "ran");

    // A table changed behind the runner's back.
    let goals = out.join("goal-space/goals.parquet");
    let mut bytes = std::fs::read(&goals).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0xff;
    std::fs::write(&goals, bytes).unwrap();
    assert_eq!(status(&run_json(PAPER, &out, &tiny), "goal-space"), "ran");
    assert_eq!(table_hashes(&out), hashes);
}

/// A derived table (Q_cma: the collected rows of the evaluations) that a tables-only
/// study dropped comes back bit for bit before a run decides what is stored, so the run
/// stays cached. Built from evaluations changed since, it would be another table: it is
/// not put back, and `--from` says why.
#[test]
fn a_dropped_derived_table_is_rebuilt_bit_for_bit_or_not_at_all() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let tiny = common::tiny_paper();
    run_json(PAPER, &out, &tiny);
    let hashes = table_hashes(&out);
    let q_cma = out.join("cma-babbling/q_cma.parquet");
    std::fs::remove_file(&q_cma).unwrap();
    let r = run_json(PAPER, &out, &tiny);
    assert!(statuses(&r).iter().all(|(_, s)| s == "cached"), "{:?}", statuses(&r));
    assert_eq!(table_hashes(&out), hashes);

    // Another seed's evaluations: a valid table, but not the one Q_cma came from.
    let other = dir.path().join("other");
    let mut seeded = tiny.clone();
    seeded.extend(["--set", "seed=2"]);
    run_json(PAPER, &other, &seeded);
    std::fs::remove_file(&q_cma).unwrap();
    let evaluations = "cma-babbling/evaluations.parquet";
    std::fs::copy(other.join(evaluations), out.join(evaluations)).unwrap();
    let mut args = vec!["run", PAPER, "--out", out.to_str().unwrap(), "--from", "gmm-fit"];
    args.extend_from_slice(&tiny);
    let o = babble(&args);
    assert!(!o.ok && o.stderr.contains("q_cma.parquet: cannot rebuild it"), "{}", o.stderr);
    assert!(!q_cma.exists());
}

#[test]
fn only_and_from_rerun_from_stored_tables() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let tiny = common::tiny_paper();
    let first = run_json(PAPER, &out, &tiny);
    let hashes = table_hashes(&out);
    let r = run_json(PAPER, &out, &[&tiny[..], &["--only", "goal-space"]].concat());
    assert_eq!(statuses(&r), vec![("goal-space".into(), "ran".into())]);
    assert_eq!(table_hashes(&out), hashes, "a forced rerun must reproduce the tables");
    let r = run_json(PAPER, &out, &[&tiny[..], &["--from", "goal-space"]].concat());
    let st = statuses(&r);
    assert!(st.iter().all(|(n, s)| s == if n == "repeatability" { "kept" } else { "ran" }), "{st:?}");
    assert_eq!(stage(&r, "goal-space")["key"], stage(&first, "goal-space")["key"]);
    assert_eq!(table_hashes(&out), hashes);
}

#[test]
fn provenance_is_in_every_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let report = run_json(PAPER, &out, &[]);
    let p = babble_schemas::read_provenance(&out.join("goal-space/postures.parquet")).unwrap();
    assert_eq!(p.stage, "goal-space");
    assert_eq!(p.table, "postures");
    assert_eq!(p.version, babble_schemas::BABBLE_VERSION);
    assert_eq!(p.config, r#"{"grid_spacing":0.03,"n_postures":2000}"#);
    assert_eq!(p.config_hash, babble_schemas::sha256_hex(p.config.as_bytes()));
    assert_eq!(p.n_muscles, 24);
    assert_eq!(p.arm, "sim:paper");
    assert_eq!(p.seed, babble_seeds::derive(2026, &["stage".into(), "goal-space".into()]));
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest, report);
}

#[test]
fn stage_seeds_do_not_depend_on_other_stages() {
    // Changing the pipeline seed changes the stage's seed; a stage-level seed pins it.
    // The arm a stage continues comes from the stages before it, so pinning goal-space
    // also takes pinning repeatability (the first live stage, whose seed seeds the arm).
    let dir = tempfile::tempdir().unwrap();
    let tiny = common::tiny_paper();
    let small = |extra: &[&'static str]| [&tiny[..], &["--set", "goal-space.n_postures=200"], extra].concat();
    let a = run_json(PAPER, &dir.path().join("a"), &small(&["--set", "seed=1"]));
    let b = run_json(PAPER, &dir.path().join("b"), &small(&["--set", "seed=2"]));
    assert_ne!(stage(&a, "goal-space")["key"], stage(&b, "goal-space")["key"]);
    let pinned = |run: &str, seed: &str| {
        let seed = format!("seed={seed}");
        let args = small(&["--set", "goal-space.seed=5", "--set", "repeatability.seed=5"]);
        run_json(PAPER, &dir.path().join(run), &[&args[..], &["--set", &seed]].concat())
    };
    let (c, d) = (pinned("c", "1"), pinned("d", "2"));
    let goal_space = |run: &str| {
        table_hashes(&dir.path().join(run)).into_iter().filter(|(k, _)| k.starts_with("goal-space")).collect::<Vec<_>>()
    };
    assert_eq!(goal_space("c"), goal_space("d"));
    assert_eq!(stage(&c, "goal-space")["key"], stage(&d, "goal-space")["key"]);
    // …while the stages without a pinned seed follow the pipeline seed.
    assert_ne!(stage(&c, "goal-babbling")["key"], stage(&d, "goal-babbling")["key"]);
}

#[test]
fn bad_pipelines_and_options_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run").display().to_string();
    let cases: &[(&[&str], &str)] = &[
        (&["run", PAPER, "--out", &out, "--set", "goal-space.n_posture=3"], "unknown field `n_posture`"),
        (&["run", PAPER, "--out", &out, "--set", "goal-babling.x=1"], "unknown stage `goal-babling`"),
        (&["run", PAPER, "--out", &out, "--only", "gmm"], "not a stage of this pipeline"),
        (&["run", "pipelines/nope.toml", "--out", &out], "pipelines/nope.toml: no such pipeline file"),
        (&["run", "papr", "--out", &out], "no shipped pipeline of that name; give a path, or one of paper,"),
        (&["pipelines", "papr"], "papr: no shipped pipeline of that name; shipped: paper,"),
        (&["run", PAPER, "--out", &out, "--set", "goal-space.grid_spacing=-1"], "grid_spacing"),
        (&["run", PAPER, "--out", &out, "--set", "arm.plant=moon"], "valid: sim, planar"),
    ];
    for (args, expect) in cases {
        let o = babble(args);
        assert!(!o.ok, "{args:?} should fail");
        assert!(o.stderr.contains(expect), "{args:?}: {}", o.stderr);
        assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    }
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "seed = 1\n[stages.goal-space]\nn_postures = \"many\"\n").unwrap();
    let o = babble(&["run", bad.to_str().unwrap(), "--out", &out]);
    assert!(!o.ok && o.stderr.contains("bad.toml") && o.stderr.contains("n_postures"), "{}", o.stderr);
}

/// `babble pipelines | grep -q paper`: a reader gone before the listing is printed
/// ends babble as it ends `ls` (SIGPIPE), with no panic on stderr.
#[test]
fn a_listing_into_a_closed_pipe_ends_quietly() {
    use std::os::unix::process::ExitStatusExt;
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_babble")).arg("pipelines").stdout(writer).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(o.status.signal(), Some(libc::SIGPIPE), "{:?}: {stderr}", o.status);
}

/// The pipelines in `pipelines/` are built in: listed, printed as they are, and run by
/// name from a directory without them (the pip wheel's case; tests/wheel.sh installs it).
#[test]
fn shipped_pipelines_are_listed_printed_and_run_by_name_anywhere() {
    let list = babble(&["pipelines"]);
    assert!(list.ok, "{}", list.stderr);
    for entry in std::fs::read_dir(root().join("pipelines")).unwrap().flatten() {
        let name = entry.file_name().to_str().unwrap().strip_suffix(".toml").unwrap().to_string();
        assert!(list.stdout.lines().any(|l| l.starts_with(&format!("{name} "))), "{name} not listed:\n{}", list.stdout);
        let shown = babble(&["pipelines", &name]);
        assert_eq!(shown.stdout, std::fs::read_to_string(entry.path()).unwrap(), "{name}");
    }
    let dir = tempfile::tempdir().unwrap();
    let elsewhere = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_babble")).current_dir(dir.path()).args(args).output().unwrap()
    };
    let o = elsewhere(&["run", "paper", "--out", "run", "--quiet"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(table_hashes(&dir.path().join("run")).len(), 25);
    // A file of the name in the working directory wins over the shipped pipeline.
    std::fs::write(dir.path().join("paper"), "seed = 1\n[stages.goal-space]\nn_postures = \"many\"\n").unwrap();
    let o = elsewhere(&["run", "paper", "--out", "run"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.starts_with("error: paper: [stages.goal-space]") && err.contains("n_postures"),
        "{err}"
    );
}

#[test]
fn inspect_shows_schema_units_provenance_and_rows() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    run_json(PAPER, &out, &["--set", "goal-space.n_postures=100"]);
    let o = babble(&["inspect", out.join("goal-space/goals.parquet").to_str().unwrap(), "--rows", "2"]);
    assert!(o.ok, "{}", o.stderr);
    for needle in ["goal-space/goals", "UInt32", "[m]", "babble.config_hash", "first rows"] {
        assert!(o.stdout.contains(needle), "missing {needle}: {}", o.stdout);
    }
    let o = babble(&["inspect", root().join("README.md").to_str().unwrap()]);
    assert!(!o.ok && o.stderr.contains("not a readable Parquet file"), "{}", o.stderr);
}

#[test]
fn a_rerun_never_reads_tables_its_upstream_did_not_finish_writing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let small = ["--set", "goal-babbling.samples=1000", "--set", "goal-babbling.eval_every=1000"];
    run_json(PAPER, &out, &small);
    // An upstream table replaced behind the runner's back (or by an interrupted rerun).
    let goals = out.join("goal-space/goals.parquet");
    let mut bytes = std::fs::read(&goals).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0x55;
    std::fs::write(&goals, bytes).unwrap();
    let out_s = out.display().to_string();
    let mut args = vec!["run", PAPER, "--out", &out_s, "--only", "goal-babbling"];
    args.extend_from_slice(&small);
    let o = babble(&args);
    assert!(!o.ok, "goal-babbling must not run on a changed goal table");
    assert!(o.stderr.contains("goals.parquet") && o.stderr.contains("rerun `goal-space` first"), "{}", o.stderr);
}
