//! The pipeline as a graph of stage instances: a second GMM fit and evaluation beside
//! the paper's, ambiguity caught before any arm moves, reruns by instance name, and a
//! pipeline that begins from a recording.

use crate::common;

use std::path::Path;

use common::{babble, copy_dir, root, run_json, statuses, table_hashes};

const PAPER: &str = "pipelines/paper.toml";

/// The paper pipeline plus `extra` TOML, written to `dir/pipeline.toml`.
fn paper_plus(dir: &Path, extra: &str) -> String {
    let text = std::fs::read_to_string(root().join(PAPER)).unwrap() + extra;
    let path = dir.join("pipeline.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

const VARIANT: &str = r#"
[stages.gmm-fit-b]
kind = "gmm-fit"
components_max = 4

[stages.gmm-evaluate-b]
kind = "gmm-evaluate"

[stages.gmm-evaluate-b.inputs]
"gmm-fit/samples" = "gmm-fit-b"
"gmm-fit/fits" = "gmm-fit-b"
"#;

/// The tiny paper pipeline's settings, then `extra`.
fn tiny_and<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut args: Vec<&'a str> = common::tiny_paper();
    args.extend_from_slice(extra);
    args
}

#[test]
fn a_second_gmm_fit_and_evaluation_run_beside_the_paper_ones() {
    let dir = tempfile::tempdir().unwrap();
    let pipeline = paper_plus(dir.path(), VARIANT);
    let (plain, both) = (dir.path().join("plain"), dir.path().join("both"));
    run_json(PAPER, &plain, &tiny_and(&[]));
    let report = run_json(&pipeline, &both, &tiny_and(&[]));
    let names: Vec<String> = statuses(&report).into_iter().map(|(n, _)| n).collect();
    // Ordered by the bindings: each after what it reads; ties in file order.
    let at = |n: &str| names.iter().position(|x| x == n).unwrap_or_else(|| panic!("{n} ran: {names:?}"));
    assert!(at("gmm-fit-b") > at("cma-babbling") && at("gmm-evaluate-b") > at("gmm-fit-b"), "{names:?}");
    assert!(at("figures") < at("gmm-fit-b"), "figures reads only canonical instances, so file order holds: {names:?}");

    // The canonical instances' tables are those of the plain paper pipeline.
    let (p, b) = (table_hashes(&plain), table_hashes(&both));
    for (table, hash) in &p {
        assert_eq!(b.get(table), Some(hash), "{table} differs with the variant instances added");
    }
    for t in ["gmm-fit-b/fits.parquet", "gmm-fit-b/components.parquet", "gmm-fit-b/samples.parquet"] {
        assert!(b.contains_key(t), "{t} missing: {:?}", b.keys());
    }
    for t in ["reaches", "summary", "covariances", "changes"] {
        assert!(b.contains_key(&format!("gmm-evaluate-b/{t}.parquet")), "gmm-evaluate-b/{t}");
    }
    // The variant's own settings, and its provenance names the instance and its kind.
    let (fits, prov) =
        babble_schemas::read_table(&both.join("gmm-fit-b/fits.parquet"), &babble_schemas::gmm::FITS).unwrap();
    assert_eq!((prov.stage.as_str(), prov.kind.as_str()), ("gmm-fit-b", "gmm-fit"));
    assert!(fits.get(babble_schemas::gmm::fits::COMPONENTS).unwrap().iter().all(|p| *p <= 4));
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(both.join("gmm-evaluate-b/stage.json")).unwrap()).unwrap();
    let inputs: Vec<&String> = record["inputs"].as_object().unwrap().keys().collect();
    assert!(
        inputs.contains(&&"gmm-fit-b/fits".to_string()) && inputs.contains(&&"gmm-fit-b/samples".to_string()),
        "{inputs:?}"
    );
    assert!(
        inputs.contains(&&"cma-babbling/trials".to_string()),
        "unbound inputs use the canonical instance: {inputs:?}"
    );
    assert_eq!(record["kind"], "gmm-evaluate");

    // Reruns by instance name: --only the variant, --from the variant (downstream only).
    let r = run_json(&pipeline, &both, &tiny_and(&["--only", "gmm-fit-b", "--set", "gmm-fit-b.components_max=3"]));
    assert_eq!(statuses(&r), vec![("gmm-fit-b".to_string(), "ran".to_string())]);
    let r = run_json(&pipeline, &both, &tiny_and(&["--from", "gmm-fit-b", "--set", "gmm-fit-b.components_max=3"]));
    for (name, status) in statuses(&r) {
        let expect = if name == "gmm-fit-b" || name == "gmm-evaluate-b" { "ran" } else { "kept" };
        assert_eq!(status, expect, "{name}");
    }
    assert_eq!(table_hashes(&both).get("gmm-fit/fits.parquet"), p.get("gmm-fit/fits.parquet"));

    // The report and figures of the variant: --instance reads its tables, not the canonical ones.
    let report = |extra: &[&str]| {
        let mut args = vec!["report", both.to_str().unwrap(), "--json"];
        args.extend_from_slice(extra);
        let o = babble(&args);
        assert!(o.ok, "{}", o.stderr);
        let v: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
        v["goals"].clone()
    };
    let variant = ["--instance", "gmm-fit=gmm-fit-b", "--instance", "gmm-evaluate=gmm-evaluate-b"];
    assert_ne!(report(&variant), report(&[]), "--instance had no effect on the per-goal results");
    let figs = dir.path().join("figs-b");
    let mut args = vec!["figures", both.to_str().unwrap(), "--out", figs.to_str().unwrap()];
    args.extend_from_slice(&variant);
    let o = babble(&args);
    assert!(o.ok && figs.join("fig07_error_variance.png").exists(), "{}", o.stderr);

    // Replay answers every live instance, the variant's too, from its own logs.
    let replayed = dir.path().join("replayed");
    let source = format!("replay:{}", both.display());
    let r = run_json(&pipeline, &replayed, &tiny_and(&["--arm", &source, "--set", "gmm-fit-b.components_max=3"]));
    assert!(statuses(&r).iter().all(|(_, s)| s == "ran"), "{r}");
    assert_eq!(table_hashes(&replayed), table_hashes(&both), "a replay of the variant pipeline differs");

    // A crash in the variant's live stage: its logs torn, its record gone. --resume
    // recovers each log's complete prefix and ends with the uninterrupted tables.
    let crashed = dir.path().join("crashed");
    copy_dir(&both, &crashed);
    let stage = crashed.join("gmm-evaluate-b");
    let logs: Vec<_> = stage
        .read_dir()
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    assert!(!logs.is_empty(), "gmm-evaluate-b records its arms");
    for log in &logs {
        let len = std::fs::metadata(log).unwrap().len();
        std::fs::OpenOptions::new().write(true).open(log).unwrap().set_len(len * 2 / 3).unwrap();
    }
    std::fs::remove_file(stage.join("stage.json")).unwrap();
    let r = run_json(&pipeline, &crashed, &tiny_and(&["--resume", "--set", "gmm-fit-b.components_max=3"]));
    let resumed = r["stages"].as_array().unwrap().iter().find(|s| s["stage"] == "gmm-evaluate-b").unwrap();
    assert_eq!(resumed["status"], "ran");
    assert!(resumed["notes"].to_string().contains("resumed"), "{resumed}");
    assert_eq!(table_hashes(&crashed), table_hashes(&both), "resumed variant differs");
}

#[test]
fn the_figures_stage_draws_what_a_shorter_pipeline_produces() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("short.toml");
    std::fs::write(
        &path,
        "seed = 3\n[stages.goal-space]\nn_postures = 300\n[stages.goal-babbling]\nsamples = 1000\n\
         eval_every = 500\n[stages.outlier-cut]\n[stages.figures]\n",
    )
    .unwrap();
    let out = dir.path().join("run");
    let r = run_json(path.to_str().unwrap(), &out, &[]);
    let figures = &r["stages"].as_array().unwrap().iter().find(|s| s["stage"] == "figures").unwrap()["summary"];
    let skipped: Vec<&str> =
        figures["skipped"].as_array().unwrap().iter().map(|s| s["figure"].as_str().unwrap()).collect();
    assert!(figures["figures"].as_u64().unwrap() >= 4, "{figures}");
    assert!(skipped.iter().any(|f| f.contains("fig07")), "Fig. 7 needs CMA-ES tables: {skipped:?}");
    assert!(out.join("figures/fig03_error_curve.png").exists());
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("figures/stage.json")).unwrap()).unwrap();
    assert!(record["inputs"].as_object().unwrap().keys().all(|k| !k.starts_with("cma-babbling/")), "{record}");
}

#[test]
fn an_ambiguous_input_fails_at_load_before_any_stage_runs() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(root().join(PAPER))
        .unwrap()
        .replace("[stages.gmm-fit]\n", "[stages.gmm-fit-a]\nkind = \"gmm-fit\"\n")
        + "\n[stages.gmm-fit-b]\nkind = \"gmm-fit\"\n";
    let path = dir.path().join("two.toml");
    std::fs::write(&path, text).unwrap();
    let out = dir.path().join("run");
    let o = babble(&["run", path.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!o.ok);
    for needle in ["gmm-evaluate", "gmm-fit/", "`gmm-fit-a`", "`gmm-fit-b`", "[stages.gmm-evaluate.inputs]"] {
        assert!(o.stderr.contains(needle), "`{needle}` not in: {}", o.stderr);
    }
    assert!(!out.join("goal-space").exists(), "goal-space ran before the pipeline was found invalid");
}

#[test]
fn a_pipeline_begins_from_a_recording_and_fits_mixtures_to_its_postures() {
    let dir = tempfile::tempdir().unwrap();
    let live = dir.path().join("live");
    let fresh = ["--only", "goal-space", "--set", "goal-space.n_postures=400", "--set", "arm.fresh_per_stage=true"];
    run_json(PAPER, &live, &fresh);
    let recording = live.join("goal-space/arm.mcap");
    let rec = dir.path().join("rec");
    let set = format!("ingest.recording={}", recording.display());
    let report = run_json("pipelines/from-recording.toml", &rec, &["--set", &set]);
    assert_eq!(statuses(&report), vec![("ingest".into(), "ran".into()), ("gmm-table".into(), "ran".into())]);
    let (samples, prov) =
        babble_schemas::read_table(&rec.join("ingest/samples.parquet"), &babble_schemas::ingest::SAMPLES).unwrap();
    assert!(samples.rows() >= 400, "every posture's commands: {}", samples.rows());
    assert!(prov.inputs.keys().any(|k| k.contains("arm.mcap")), "the recording is an input: {:?}", prov.inputs);
    let (fits, prov) =
        babble_schemas::read_table(&rec.join("gmm-table/fits.parquet"), &babble_schemas::gmm::TABLE_FITS).unwrap();
    assert_eq!(prov.kind, "gmm-table");
    assert_eq!(fits.rows(), 10);
    assert_eq!(fits.get(babble_schemas::gmm::fits::CHOSEN).unwrap().iter().filter(|c| **c).count(), 1);
    assert_eq!(report["stages"][1]["summary"]["samples"].as_u64(), Some(samples.rows() as u64));

    // Unchanged recording and settings: cached; the recording changed: ingested again.
    assert!(
        statuses(&run_json("pipelines/from-recording.toml", &rec, &["--set", &set])).iter().all(|(_, s)| s == "cached")
    );
    let mut bytes = std::fs::read(&recording).unwrap();
    bytes.truncate(bytes.len() * 3 / 4);
    std::fs::write(&recording, bytes).unwrap();
    let again = run_json("pipelines/from-recording.toml", &rec, &["--set", &set]);
    assert_eq!(statuses(&again)[0], ("ingest".to_string(), "ran".to_string()));

    // Without a recording the pipeline fails at load, naming the key.
    let o = babble(&["run", "pipelines/from-recording.toml", "--out", rec.to_str().unwrap()]);
    assert!(!o.ok && o.stderr.contains("[stages.ingest] key `recording`"), "{}", o.stderr);
}
