//! `babble study` end to end: per-run tables equal single runs whatever `--jobs`,
//! shards collected equal the whole study, the GMM/BIC variant study on the shipped
//! dataset runs no live stage, a killed study continues, bad requests are clear errors,
//! and the study tables open in polars as they are.

use crate::common;

use std::path::Path;
use std::process::Command;

use babble_schemas::study::{FITS, GOALS, IDENTITY, RUNS};
use common::{babble, root, run_json, statuses, table_hashes};

const PAPER: &str = "pipelines/paper.toml";
const DATASET: &str = "datasets/sim-paper-small";

/// The paper pipeline, small enough for a few seconds per run.
const SMALL: [&str; 20] = [
    "--set",
    "goal-space.n_postures=400",
    "--set",
    "goal-babbling.samples=2000",
    "--set",
    "goal-babbling.eval_every=1000",
    "--set",
    "cma-babbling.n_goals=3",
    "--set",
    "cma-babbling.trials=2",
    "--set",
    "cma-babbling.max_generations=15",
    "--set",
    "gmm-fit.components_max=3",
    "--set",
    "gmm-fit.draws=40",
    "--set",
    "repeatability.postures=5",
    "--set",
    "repeatability.repeats=4",
];

fn study(out: &Path, extra: &[&str]) -> serde_json::Value {
    let out_s = out.display().to_string();
    let mut args = vec!["study", PAPER, "--out", &out_s, "--json"];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    let o = babble(&args);
    assert!(o.ok, "babble {args:?} failed:\n{}", o.stderr);
    serde_json::from_str(&o.stdout).unwrap_or_else(|e| panic!("not JSON ({e}): {}", o.stdout))
}

fn bytes(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn study_runs_equal_single_runs_and_shards_collect_to_the_whole_study() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    let report = study(&whole, &["--seeds", "1..3", "--jobs", "2"]);
    assert_eq!(report["report"]["runs_present"], 3);
    assert!(report["runs"].as_array().unwrap().iter().all(|r| r["status"] == "ran"), "{report}");

    // Seed 2's run directory holds exactly what `babble run --set seed=2` writes.
    let single = dir.path().join("single");
    let mut args: Vec<&str> = SMALL.to_vec();
    args.extend(["--set", "seed=2", "--threads", "1"]);
    let manifest = run_json(PAPER, &single, &args);
    let in_study = whole.join("runs/base/2");
    assert_eq!(table_hashes(&in_study), table_hashes(&single), "a study run differs from the single run");

    // …and study.parquet carries that run's summary numbers, one column per scalar in
    // its own type: counts Int64, flags Boolean, measures Float64.
    let (table, open, prov) = babble_schemas::read_open_table(&whole.join("study.parquet"), &RUNS, IDENTITY).unwrap();
    assert_eq!(prov.kind, "study");
    assert_eq!(table.get(babble_schemas::study::runs::SEED).unwrap(), &[1, 2, 3]);
    assert!(open.scalars.len() > 30, "{:?}", open.scalars.iter().map(|s| &s.0).collect::<Vec<_>>());
    let mut checked = 0;
    for stage in manifest["stages"].as_array().unwrap() {
        let name = stage["stage"].as_str().unwrap();
        for (key, value) in stage["summary"].as_object().unwrap() {
            let Some(v) = value.as_f64() else { continue };
            let column = format!("{name}.{key}");
            let (_, values) = open.scalars.iter().find(|(c, _)| *c == column).unwrap_or_else(|| panic!("no {column}"));
            assert_eq!(values.number(1), Some(v), "{column}");
            let integer = value.is_u64() || value.is_i64();
            assert_eq!(matches!(values, babble_schemas::OpenValues::I64(_)), integer, "{column}: {value}");
            checked += 1;
        }
    }
    assert!(checked >= 25, "{checked} scalars compared");
    assert!(open.scalars.iter().any(|(c, _)| c == "goal-babbling.curve.1.mean_m"), "array items by index");
    let (goals, _, _) = babble_schemas::read_open_table(&whole.join("study_goals.parquet"), &GOALS, IDENTITY).unwrap();
    assert_eq!(goals.rows(), 3 * 3 * 2, "3 runs × 3 goals × 2 data sets");
    let (fits, _, _) = babble_schemas::read_open_table(&whole.join("study_fits.parquet"), &FITS, IDENTITY).unwrap();
    assert_eq!(fits.rows(), 3 * 3 * 2 * 3, "… × 3 values of P");
    let md = std::fs::read_to_string(whole.join("study.md")).unwrap();
    assert!(md.contains("| `fig7_all` |") && md.contains("base (n=3)"), "{md}");
    for f in ["study_fig7_goals", "study_xs_feedback", "study_d"] {
        assert!(whole.join(format!("figures/{f}.png")).exists() && whole.join(format!("figures/{f}.svg")).exists());
    }

    // Two shards as separate processes at once, with another --jobs, then --collect.
    let sharded = dir.path().join("sharded");
    let out_s = sharded.display().to_string();
    let children: Vec<_> = ["1/2", "2/2"]
        .iter()
        .map(|shard| {
            let mut cmd = Command::new(env!("CARGO_BIN_EXE_babble"));
            cmd.current_dir(root()).args(["study", PAPER, "--out", &out_s, "--seeds", "1..3", "-q", "--jobs", "1"]);
            cmd.args(SMALL).args(["--shard", shard]);
            cmd.spawn().unwrap()
        })
        .collect();
    for mut c in children {
        assert!(c.wait().unwrap().success());
    }
    assert!(!sharded.join("study.parquet").exists(), "a shard leaves collecting to --collect");
    let o = babble(&["study", "--collect", &out_s]);
    assert!(o.ok, "{}", o.stderr);
    for t in ["study.parquet", "study_goals.parquet", "study_fits.parquet", "study.md", "study.json"] {
        assert!(bytes(&whole.join(t)) == bytes(&sharded.join(t)), "{t} differs between the shards and the whole study");
    }

    // With a shard missing, --collect fails naming the missing runs and writes
    // nothing; --partial collects what is there and names what is missing.
    let part = dir.path().join("part");
    let part_s = part.display().to_string();
    let shard = |k: &str, seeds: &str| {
        let mut args = vec!["study", PAPER, "--out", &part_s, "--seeds", seeds, "-q", "--shard", k];
        args.extend_from_slice(&SMALL);
        babble(&args)
    };
    assert!(shard("2/3", "1..3").ok);
    let o = babble(&["study", "--collect", &part_s]);
    assert!(!o.ok, "an incomplete study collected:\n{}", o.stdout);
    assert!(o.stderr.contains("2 of 3 planned runs are missing") && o.stderr.contains("--partial"), "{}", o.stderr);
    assert!(o.stderr.contains("base/1 (runs/base/1): not run") && !o.stderr.contains("base/2"), "{}", o.stderr);
    assert!(!part.join("study.parquet").exists() && !part.join("study.md").exists());
    let o = babble(&["study", "--collect", &part_s, "--partial"]);
    assert!(o.ok, "{}", o.stderr);
    assert!(o.stdout.contains("missing  base/1") && o.stdout.contains("missing  base/3"), "{}", o.stdout);
    assert!(!o.stdout.contains("missing  base/2"), "{}", o.stdout);
    // The study is cut into 3: a shard saying /1 (a Slurm rerun once made --array=1
    // the whole study) or of another plan is refused; a rerun of 2/3 is not.
    let o = shard("1/1", "1..3");
    assert!(!o.ok && o.stderr.contains("is cut into 3 shards") && o.stderr.contains("K/3"), "{}", o.stderr);
    let o = shard("1/3", "1..4");
    assert!(!o.ok && o.stderr.contains("holds shards of another plan"), "{}", o.stderr);
    assert!(!part.join("runs/base/1").exists(), "a refused shard ran");
    assert!(shard("2/3", "1..3").ok);
    // Every run starts from the study's copy of the pipeline, wherever it is submitted.
    assert_eq!(bytes(&part.join("pipeline.toml")), bytes(&root().join(PAPER)));

    // Tables only: no arm logs, no figure images, no Q_cma (the collected rows of the
    // evaluations); every other table as in the full run; the same study, cached when
    // run again.
    let lean = dir.path().join("lean");
    study(&lean, &["--seeds", "1..3", "--keep", "tables"]);
    let again = study(&lean, &["--seeds", "1..3", "--keep", "tables"]);
    assert!(again["runs"].as_array().unwrap().iter().all(|r| r["status"] == "cached"), "{again}");
    let size = |dir: &Path| -> u64 { walk(dir).iter().map(|p| std::fs::metadata(p).unwrap().len()).sum() };
    for seed in 1..=3 {
        let (full, kept) = (whole.join(format!("runs/base/{seed}")), lean.join(format!("runs/base/{seed}")));
        let (mut full_tables, kept_tables) = (table_hashes(&full), table_hashes(&kept));
        let q_cma = full_tables.remove("cma-babbling/q_cma.parquet").unwrap();
        assert_eq!(kept_tables, full_tables, "seed {seed}");
        let files = walk(&kept);
        let dropped = |e: &str| files.iter().all(|p| p.extension().is_none_or(|x| x != e));
        assert!(dropped("mcap") && dropped("png") && dropped("svg"), "seed {seed} kept a log or an image");
        // What went is listed with the full run's hashes, and comes back bit for bit.
        let listed: serde_json::Value = serde_json::from_slice(&bytes(&kept.join("dropped.json"))).unwrap();
        assert_eq!(listed["files"]["cma-babbling/q_cma.parquet"]["sha256"], q_cma.as_str(), "seed {seed}");
        let figure = full.join("figures/fig08_cma_trial.png");
        let hash = babble_schemas::file_hash(&figure).unwrap();
        assert_eq!(listed["files"]["figures/fig08_cma_trial.png"]["sha256"], hash.as_str(), "seed {seed}");
        println!("seed {seed}: {} bytes with logs, {} tables only", size(&full), size(&kept));
    }
    for t in ["study.parquet", "study_goals.parquet", "study_fits.parquet"] {
        assert!(bytes(&whole.join(t)) == bytes(&lean.join(t)), "{t} differs with --keep tables");
    }
    // Facts only: the records and the three tables --collect reads, the same study
    // collected; a run kept so is not rerun (it would start over), a missing one is.
    let facts = dir.path().join("facts");
    study(&facts, &["--seeds", "1..3", "--keep", "facts"]);
    for t in ["study.parquet", "study_goals.parquet", "study_fits.parquet"] {
        assert!(bytes(&whole.join(t)) == bytes(&facts.join(t)), "{t} differs with --keep facts");
    }
    let kept_run = facts.join("runs/base/1");
    let mut tables: Vec<String> = walk(&kept_run)
        .iter()
        .filter(|p| p.extension().is_some_and(|x| x == "parquet"))
        .map(|p| p.strip_prefix(&kept_run).unwrap().display().to_string())
        .collect();
    tables.sort();
    assert_eq!(tables, ["gmm-evaluate/covariances.parquet", "gmm-evaluate/summary.parquet", "gmm-fit/fits.parquet"]);
    let listed: serde_json::Value = serde_json::from_slice(&bytes(&kept_run.join("dropped.json"))).unwrap();
    let samples = &listed["files"]["goal-babbling/samples.parquet"];
    assert_eq!(samples["sha256"], table_hashes(&whole.join("runs/base/1"))["goal-babbling/samples.parquet"].as_str());
    // Every file comes back by the whole run only: no table is left to rerun a stage from.
    let files = listed["files"].as_object().unwrap();
    assert!(files.contains_key("cma-babbling/arm.mcap") && files.contains_key("cma-babbling/q_cma.parquet"));
    assert!(files.values().all(|f| f["back"] == samples["back"] && !f["back"].as_str().unwrap().contains("--only")));
    println!("seed 1: {} bytes as facts, {} tables only", size(&kept_run), size(&lean.join("runs/base/1")));
    std::fs::remove_dir_all(facts.join("runs/base/2")).unwrap();
    let again = study(&facts, &["--seeds", "1..3", "--keep", "facts"]);
    let statuses: Vec<&str> = again["runs"].as_array().unwrap().iter().map(|r| r["status"].as_str().unwrap()).collect();
    assert_eq!(statuses, ["kept", "ran", "kept"], "{again}");
    assert!(bytes(&whole.join("study.parquet")) == bytes(&facts.join("study.parquet")));
    // A run made by other code (a study continued with another build) is named.
    let record = kept_run.join("goal-space/stage.json");
    let mut value = babble_rundir::records::read_sealed(&record).unwrap();
    value["code"] = "0123456789abcdef".into();
    std::fs::write(&record, serde_json::to_vec_pretty(&babble_rundir::records::seal(value)).unwrap()).unwrap();
    let o = babble(&["study", "--collect", facts.to_str().unwrap(), "--quiet"]);
    assert!(o.ok, "{}", o.stderr);
    let md = std::fs::read_to_string(facts.join("study.md")).unwrap();
    assert!(md.contains("runs made by different code**, stage `goal-space`: `0123456789abcdef` in 1 (base/1)"), "{md}");

    // What `dropped.json` says brings an image back does, and any `babble run` of a
    // trimmed run first rebuilds Q_cma from the evaluations.
    let (kept, full) = (lean.join("runs/base/2"), whole.join("runs/base/2"));
    let listed: serde_json::Value = serde_json::from_slice(&bytes(&kept.join("dropped.json"))).unwrap();
    let back = listed["files"]["figures/fig08_cma_trial.png"]["back"].as_str().unwrap().to_string();
    let words: Vec<&str> = back.split(' ').collect();
    let o = Command::new(words[0]).args(&words[1..]).output().unwrap();
    assert!(o.status.success(), "{back}: {}", String::from_utf8_lossy(&o.stderr));
    let figure = "figures/fig08_cma_trial.png";
    assert!(bytes(&kept.join(figure)) == bytes(&full.join(figure)), "{back} drew another {figure}");
    assert_eq!(table_hashes(&kept), table_hashes(&full), "Q_cma rebuilt");
    // The analysis reruns on a trimmed run as on a full one.
    std::fs::remove_file(kept.join("cma-babbling/q_cma.parquet")).unwrap();
    let mut args = vec!["run", "pipelines/paper.toml", "--out", kept.to_str().unwrap(), "--from", "gmm-fit"];
    args.extend_from_slice(&SMALL);
    args.extend(["--set", "seed=2", "--set", "gmm-fit.components_max=2"]);
    let o = babble(&args);
    assert!(o.ok, "{}", o.stderr);
    assert_eq!(table_hashes(&kept)["cma-babbling/q_cma.parquet"], table_hashes(&full)["cma-babbling/q_cma.parquet"]);
    // A study kept whole is archived as facts once done: --collect trims its finished
    // runs first, and collects the same tables.
    let o = babble(&["study", "--collect", whole.to_str().unwrap(), "--keep", "facts", "--quiet"]);
    assert!(o.ok, "{}", o.stderr);
    let parquet =
        walk(&whole.join("runs/base/3")).iter().filter(|p| p.extension().is_some_and(|x| x == "parquet")).count();
    assert_eq!(parquet, 3);
    assert!(bytes(&whole.join("study.parquet")) == bytes(&lean.join("study.parquet")));
}

/// Every file under `dir`.
fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        if e.path().is_dir() {
            out.extend(walk(&e.path()));
        } else {
            out.push(e.path());
        }
    }
    out
}

#[test]
fn the_gmm_bic_study_on_the_dataset_reruns_only_the_fits() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("gmm");
    let out_s = out.display().to_string();
    let args = [
        "study",
        PAPER,
        "--data",
        DATASET,
        "--only",
        "gmm-fit",
        "--vary",
        "gmm-fit.reg_covar=1e-6,1e-4",
        "--vary",
        "gmm-fit.n_init=1,2",
        "--out",
        &out_s,
        "--json",
    ];
    let o = babble(&args);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(report["report"]["runs_present"], 4);
    let logs = |run: &Path| -> Vec<(String, String)> {
        let mut logs = Vec::new();
        for stage in std::fs::read_dir(run).unwrap().flatten() {
            for f in std::fs::read_dir(stage.path()).into_iter().flatten().flatten() {
                if f.path().extension().is_some_and(|e| e == "mcap") {
                    let name = format!("{}/{}", stage.file_name().to_string_lossy(), f.file_name().to_string_lossy());
                    logs.push((name, babble_schemas::file_hash(&f.path()).unwrap()));
                }
            }
        }
        logs.sort();
        logs
    };
    let shipped = logs(&root().join(DATASET));
    for variant in ["gmm-fit.reg_covar=1e-6,gmm-fit.n_init=1", "gmm-fit.reg_covar=1e-4,gmm-fit.n_init=2"] {
        let run = out.join("runs").join(variant).join("2026");
        let manifest: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(run.join("manifest.json")).unwrap()).unwrap();
        assert_eq!(statuses(&manifest), vec![("gmm-fit".to_string(), "ran".to_string())]);
        assert_eq!(logs(&run), shipped, "no live stage ran: the arm logs are the dataset's");
    }
    // The fits moved with the settings, and the report shows it per goal.
    let (fits, open, _) = babble_schemas::read_open_table(&out.join("study_fits.parquet"), &FITS, IDENTITY).unwrap();
    assert_eq!(
        open.varied.iter().map(|(k, _)| k.as_str()).collect::<Vec<_>>(),
        ["gmm-fit.reg_covar", "gmm-fit.n_init"]
    );
    assert!(fits.rows() > 0);
    let md = std::fs::read_to_string(out.join("study.md")).unwrap();
    assert!(md.contains("## The BIC-chosen P per goal"), "{md}");
    // A stale downstream stage (gmm-evaluate of the dataset's own fits) is not reported.
    assert!(
        !out.join("study_goals.parquet").exists() || {
            let (g, _, _) =
                babble_schemas::read_open_table(&out.join("study_goals.parquet"), &GOALS, IDENTITY).unwrap();
            g.rows() == 0
        }
    );
    // Rerun: nothing is redone.
    let o = babble(&args);
    let again: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert!(again["runs"].as_array().unwrap().iter().all(|r| r["status"] == "cached"), "{again}");
    // `babble compare` takes one variant as one method, and refuses to pool four.
    let cmp = dir.path().join("cmp").display().to_string();
    let o = babble(&["compare", &format!("all={out_s}"), "--out", &cmp]);
    assert!(!o.ok && o.stderr.contains("a study of 4 variants") && o.stderr.contains("LABEL=DIR"), "{}", o.stderr);
    let variant = out.join("runs").join("gmm-fit.reg_covar=1e-6,gmm-fit.n_init=1").display().to_string();
    let o = babble(&["compare", &format!("one={variant}"), "--out", &cmp, "--reaches", "500", "--quiet"]);
    assert!(o.ok && o.stdout.contains("| one | 1 |"), "{}{}", o.stdout, o.stderr);
}

#[test]
fn a_killed_study_continues_without_redoing_finished_runs() {
    use std::os::unix::process::CommandExt;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("killed");
    let out_s = out.display().to_string();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_babble"));
    cmd.current_dir(root()).args(["study", PAPER, "--out", &out_s, "--seeds", "1..4", "--jobs", "1", "-q"]).args(SMALL);
    // Its own process group, so the kill takes the running `babble run` with it.
    let mut child = cmd.process_group(0).spawn().unwrap();
    let marker = |seed: u32| out.join(format!("runs/base/{seed}/study-run.json"));
    let started = std::time::Instant::now();
    while !marker(2).exists() {
        assert!(started.elapsed().as_secs() < 120, "two runs did not finish");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let pgid = child.id() as i32;
    let _ = Command::new("kill").args(["-KILL", "--", &format!("-{pgid}")]).status();
    let _ = child.wait();
    let finished: Vec<u32> = (1..=4).filter(|s| marker(*s).exists()).collect();
    assert!(finished.len() < 4, "the study ended before the kill");
    let before: Vec<_> = finished.iter().map(|s| table_hashes(&out.join(format!("runs/base/{s}")))).collect();

    let report = study(&out, &["--seeds", "1..4", "--jobs", "2"]);
    for r in report["runs"].as_array().unwrap() {
        let seed = r["seed"].as_u64().unwrap() as u32;
        let want = if finished.contains(&seed) { "cached" } else { "ran" };
        assert_eq!(r["status"], want, "seed {seed}: {report}");
    }
    for (s, hashes) in finished.iter().zip(before) {
        assert_eq!(table_hashes(&out.join(format!("runs/base/{s}"))), hashes);
    }
    assert_eq!(report["report"]["runs_present"], 4);
}

#[test]
fn bad_requests_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bad");
    let out_s = out.display().to_string();
    let fails = |extra: &[&str], wants: &[&str]| {
        let mut args = vec!["study", PAPER, "--out", &out_s];
        args.extend_from_slice(extra);
        let o = babble(&args);
        assert!(!o.ok, "{args:?} succeeded");
        for w in wants {
            assert!(o.stderr.contains(w), "{args:?}: `{w}` not in:\n{}", o.stderr);
        }
        assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    };
    fails(&["--vary", "gmm-fit.no_such_key=1,2"], &["no_such_key", "gmm-fit"]);
    fails(&["--vary", "gmm-fit.n_init="], &["no values"]);
    fails(&["--vary", "gmm-fit.n_init=1,,2"], &["empty value"]);
    fails(&["--vary", "seed=1,2"], &["--seeds"]);
    fails(&["--vary", "gmm-fit.n_init=1,2", "--set", "gmm-fit.n_init=3"], &["same key"]);
    fails(&["--shard", "3/2"], &["--shard 3/2", "K must be 1..2"]);
    fails(&["--seeds", "5..1"], &["--seeds 5..1", "empty"]);
    fails(&["--only", "no-such-stage"], &["no-such-stage", "not a stage"]);
    assert!(!out.join("runs").exists(), "nothing ran");

    // Runs on the real arm cannot share it: a study moving it goes one run at a time.
    let robot = dir.path().join("robot.toml");
    std::fs::write(&robot, "seed = 1\n[arm]\nplant = \"ros\"\n[stages.goal-space]\nn_postures = 10\n").unwrap();
    let robot_s = robot.display().to_string();
    let o = babble(&["study", &robot_s, "--out", &out_s, "--seeds", "1..2", "--jobs", "2"]);
    assert!(!o.ok && o.stderr.contains("--jobs 1") && o.stderr.contains("ros"), "{}", o.stderr);
    // Its logs are the only record of what the arm did: they are never dropped.
    let o = babble(&["study", &robot_s, "--out", &out_s, "--seeds", "1", "--jobs", "1", "--keep", "tables"]);
    assert!(!o.ok && o.stderr.contains("--keep tables") && o.stderr.contains("--keep all"), "{}", o.stderr);
    fails(&["--keep", "logs"], &["--keep logs", "`tables`"]);
    assert!(!out.join("runs").exists(), "nothing ran");

    let empty = dir.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = babble(&["study", "--collect", &empty.display().to_string()]);
    assert!(!o.ok && o.stderr.contains("plan.json"), "{}", o.stderr);
    // A plan whose runs never ran.
    std::fs::copy(root().join(DATASET).join("pipeline.toml"), dir.path().join("p.toml")).unwrap();
    let planned = dir.path().join("planned");
    let planned_s = planned.display().to_string();
    let p = dir.path().join("p.toml").display().to_string();
    // `--only gmm-fit` without stored tables: the run fails (named), the plan stays.
    let o = babble(&["study", &p, "--out", &planned_s, "--shard", "1/1", "--seeds", "1", "-q", "--only", "gmm-fit"]);
    assert!(!o.ok && o.stderr.contains("1 of 1 runs failed") && o.stderr.contains("base/1"), "{}", o.stderr);
    let o = babble(&["study", "--collect", &planned_s]);
    assert!(!o.ok && o.stderr.contains("no finished run"), "{}", o.stderr);
}

#[test]
fn polars_reads_the_study_tables_as_they_are() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("gmm");
    let out_s = out.display().to_string();
    let o = babble(&[
        "study",
        PAPER,
        "--data",
        DATASET,
        "--from",
        "gmm-fit",
        "--vary",
        "gmm-fit.reg_covar=1e-6,1e-4",
        "--out",
        &out_s,
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let script = r#"
import sys, polars as pl
d = sys.argv[1]
runs = pl.read_parquet(f"{d}/study.parquet")
goals = pl.read_parquet(f"{d}/study_goals.parquet")
fits = pl.read_parquet(f"{d}/study_fits.parquet")
# Typed for analysis: the float sweep as floats (sorted as numbers), counts as integers.
assert runs.schema["seed"] == pl.UInt64 and runs.schema["gmm-fit.reg_covar"] == pl.Float64, runs.schema
assert runs.sort("gmm-fit.reg_covar")["gmm-fit.reg_covar"].to_list() == [1e-6, 1e-4]
assert runs.schema["gmm-evaluate.goals_with_paper_result"] == pl.Int64, runs.schema
assert runs.schema["goal-space.hull_volume_l"] == pl.Float64, runs.schema
assert runs.height == 2 and goals.height > 0 and fits.height > 0
# Each goal with its position, role, distance from home and local samples.
assert goals.schema["role"] == pl.String and goals.schema["x"] == pl.Float64 and goals.schema["local_samples"] == pl.UInt32
assert set(goals["role"].unique()) <= {"near_home", "edge", "between", "fill"}, goals["role"].unique()
assert goals.filter(pl.col("role") == "near_home")["home_distance"].max() <= goals["home_distance"].max()
assert (goals["home_distance"] >= 0).all() and (goals["local_samples"] > 0).any()
chosen = fits.filter(pl.col("chosen")).group_by("gmm-fit.reg_covar").agg(pl.col("components").mean())
print(chosen.sort("gmm-fit.reg_covar"))
print(goals.group_by("gmm-fit.reg_covar", "dataset").agg(pl.col("error_mean").mean()).sort("gmm-fit.reg_covar", "dataset"))
print("study tables read by polars")
"#;
    let python = common::peer_python();
    let o = Command::new(&python).arg("-c").arg(script).arg(&out).output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    println!("{stdout}");
    assert!(o.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("study tables read by polars"));

    // The analysis in docs/python.md, as written there, on this study.
    let doc = std::fs::read_to_string(common::root().join("docs/python.md")).unwrap();
    let block = doc.split("<!-- tested:").nth(1).and_then(|rest| rest.split("```python\n").nth(1)).unwrap();
    let block = block.split("```").next().unwrap();
    let o = Command::new(&python).arg("-c").arg(block).arg(&out).output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    println!("{stdout}");
    assert!(o.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("the Fig. 7 claims reproduced from study_goals.parquet"));
}

#[test]
fn a_varied_setting_named_like_a_summary_key_keeps_both_columns() {
    let dir = tempfile::tempdir().unwrap();
    let pipeline = dir.path().join("d.toml");
    std::fs::write(&pipeline, "seed = 3\n[stages.repeatability]\npostures = 3\n").unwrap();
    let out = dir.path().join("d");
    let (p, o) = (pipeline.display().to_string(), out.display().to_string());
    let r = babble(&["study", &p, "--out", &o, "--vary", "repeatability.repeats=2,3", "-q"]);
    assert!(r.ok, "{}", r.stderr);
    let (_, open, _) = babble_schemas::read_open_table(&out.join("study.parquet"), &RUNS, IDENTITY).unwrap();
    // The varied setting in its TOML type (an integer), the summary's count an integer too.
    assert_eq!(
        open.varied[0],
        ("repeatability.repeats".to_string(), babble_schemas::OpenValues::I64(vec![Some(2), Some(3)]))
    );
    let (_, values) = open.scalars.iter().find(|(c, _)| c == "summary.repeatability.repeats").unwrap();
    assert_eq!(values, &babble_schemas::OpenValues::I64(vec![Some(2), Some(3)]));
}
