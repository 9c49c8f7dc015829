//! `babble calibrate` as a researcher runs it: the calibration protocol recorded on a
//! hidden robot (a preset file the calibration never reads), its MCAP logs ingested and
//! fitted, the twin judged on another recording against the robot's own parameters. A
//! short version of tests/calibration/validate.sh (docs/calibration.md).

use crate::common;

use std::path::Path;
use std::process::Command;

fn babble(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_babble")).args(args).output().expect("run babble");
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

fn record(robot: &str, seed: u64, samples: usize, out: &Path) {
    let (ok, _, err) = babble(&[
        "run",
        "pipelines/calibrate.toml",
        "--set",
        &format!("arm.preset=file:{robot}"),
        "--set",
        &format!("seed={seed}"),
        "--set",
        &format!("motor-babbling.samples={samples}"),
        "--set",
        "repeatability.postures=5",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(ok, "{err}");
}

#[test]
fn a_twin_of_a_hidden_stiffer_robot_predicts_it_to_its_noise_floor() {
    let dir = tempfile::tempdir().unwrap();
    let robot = "datasets/robots/stiff.toml";
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    record(robot, 1, 1500, &a);
    record(robot, 2, 600, &b);
    let twin = dir.path().join("twin.toml");
    let train = [a.join("repeatability/arm.mcap"), a.join("motor-babbling/arm.mcap")];
    let holdout = b.join("motor-babbling/arm.mcap");
    let (ok, out, err) = babble(&[
        "calibrate",
        train[0].to_str().unwrap(),
        train[1].to_str().unwrap(),
        "--holdout",
        holdout.to_str().unwrap(),
        "--out",
        twin.to_str().unwrap(),
        "--json",
    ]);
    assert!(ok, "{err}");
    let fitted: serde_json::Value = serde_json::from_str(&out).unwrap();
    let p = &fitted["params"];
    // The hidden values: stiffness ×2, moment arms ×0.8, friction as `paper`.
    assert!((p["stiffness_scale"].as_f64().unwrap() / 2.0 - 1.0).abs() < 0.1, "{p}");
    assert!((p["moment_scale"].as_f64().unwrap() / 0.8 - 1.0).abs() < 0.1, "{p}");
    assert!((p["friction_scale"].as_f64().unwrap() - 1.0).abs() < 0.25, "{p}");
    assert!((p["regulator_tau"].as_f64().unwrap() / 0.04 - 1.0).abs() < 0.1, "{p}");
    assert!(fitted["uncertainty"]["stiffness_scale"].as_f64().unwrap() > 0.0);
    assert_eq!(fitted["recordings"].as_array().unwrap().len(), 3, "every recording is named with its hash");

    // Judged on the held-out recording: the twin is within 1.2× of the robot's own
    // parameters (the best any twin can do), and far better than the default.
    let (ok, out, err) = babble(&[
        "calibrate",
        holdout.to_str().unwrap(),
        "--judge",
        &format!("file:{robot}"),
        "--judge",
        &format!("file:{}", twin.display()),
        "--judge",
        "paper",
        "--json",
    ]);
    assert!(ok, "{err}");
    let judged: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rms = |k: String| judged[&k]["rms_m"].as_f64().unwrap();
    let (floor, twin_rms, paper) =
        (rms(format!("file:{robot}")), rms(format!("file:{}", twin.display())), rms("paper".into()));
    assert!(twin_rms < 1.2 * floor, "twin {twin_rms} against the floor {floor}");
    assert!(paper > 2.0 * twin_rms, "paper {paper} against the twin {twin_rms}");

    // The preset file runs a pipeline; editing it reruns the live stage, a bad value is
    // refused at load naming the key, before anything moves.
    let run = dir.path().join("run");
    let preset = format!("arm.preset=file:{}", twin.display());
    let args = ["run", "pipelines/calibrate.toml", "--set", &preset, "--set", "motor-babbling.samples=50", "-q"];
    let run_dir = run.to_str().unwrap();
    let with_out = |extra: &[&'static str]| -> Vec<&str> {
        args.iter().copied().chain(extra.iter().copied()).chain(["--out", run_dir]).collect()
    };
    let (ok, _, err) = babble(&with_out(&["--set", "repeatability.postures=3"]));
    assert!(ok, "{err}");
    let record = run.join("repeatability/stage.json");
    let first: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
    assert!(first["arm"].as_str().unwrap().starts_with("sim:file:"), "{}", first["arm"]);
    let text = std::fs::read_to_string(&twin).unwrap();
    std::fs::write(&twin, text.replace("friction_scale = ", "friction_scale = 1.5 # was ")).unwrap();
    let (ok, _, err) = babble(&with_out(&["--set", "repeatability.postures=3"]));
    assert!(ok, "{err}");
    let second: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
    assert_ne!(first["key"], second["key"], "an edited preset file reruns the live stage");
    std::fs::write(&twin, "[params]\nstiffness_scale = -3.0\n").unwrap();
    let (ok, _, err) = babble(&with_out(&[]));
    assert!(!ok && err.contains("stiffness_scale") && err.contains("outside"), "{err}");
    let after: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
    assert_eq!(after, second, "a refused preset leaves the run as it was");
}

#[test]
fn too_short_or_unreadable_recordings_are_refused_with_what_to_do() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a");
    record("datasets/robots/stiff.toml", 1, 100, &a);
    let log = a.join("motor-babbling/arm.mcap");
    let out = dir.path().join("twin.toml");
    let (ok, _, err) = babble(&["calibrate", log.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!ok && err.contains("too little recording") && err.contains("pipelines/calibrate.toml"), "{err}");
    assert!(!out.exists());
    let (ok, _, err) = babble(&["calibrate", "no/such.mcap", "--out", out.to_str().unwrap()]);
    assert!(!ok && err.contains("no/such.mcap"), "{err}");
    let (ok, _, err) = babble(&["calibrate", "README.md", "--out", out.to_str().unwrap()]);
    assert!(!ok && err.contains("README.md") && err.contains(".parquet"), "{err}");
}

/// `babble calibrate --statistics`: a match to published numbers moves them towards
/// their values, records what entered, and refuses a pipeline that runs a held-out kind.
#[test]
fn a_statistics_match_moves_towards_the_targets_and_holds_out_what_it_must() {
    let dir = tempfile::tempdir().unwrap();
    let pipeline = dir.path().join("d.toml");
    std::fs::write(&pipeline, "seed = 1\n[stages.repeatability]\npostures = 4\nrepeats = 3\n").unwrap();
    // A D well above `paper`'s (~1.2 cm): only more friction gets there.
    let stats = |pipeline: &Path, held_out: &str| {
        format!(
            "description = \"test\"\npipeline = \"{}\"\nseeds = [1, 3]\nheld_out = [{held_out}]\nevaluations = 24\n\
             [[target]]\nname = \"D\"\nsummary = \"repeatability.d_m\"\nvalue = 0.025\nsource = \"a test\"\n\
             [[parameter]]\nkey = \"friction_scale\"\nrange = [0.5, 6.0]\nlog = true\n",
            pipeline.display()
        )
    };
    let file = dir.path().join("stats.toml");
    std::fs::write(&file, stats(&pipeline, "\"cma-babbling\"")).unwrap();
    let out = dir.path().join("matched.toml");
    let (ok, json, err) =
        babble(&["calibrate", "--statistics", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json", "-q"]);
    assert!(ok, "{err}");
    let preset: serde_json::Value = serde_json::from_str(&json).unwrap();
    let t = &preset["matched"]["targets"][0];
    let (published, matched, start) =
        (t["published"].as_f64().unwrap(), t["matched"].as_f64().unwrap(), t["start"].as_f64().unwrap());
    assert!((matched / published).ln().abs() < 0.5 * (start / published).ln().abs(), "{t}");
    assert!(preset["params"]["friction_scale"].as_f64().unwrap() > 1.2, "{preset}");
    assert_eq!(preset["matched"]["held_out"], serde_json::json!(["cma-babbling"]));
    // The written file runs a pipeline.
    let (ok, _, err) = babble(&[
        "run",
        pipeline.to_str().unwrap(),
        "--set",
        &format!("arm.preset=file:{}", out.display()),
        "--out",
        dir.path().join("run").to_str().unwrap(),
        "-q",
    ]);
    assert!(ok, "{err}");
    // A pipeline that runs a held-out kind is refused before any candidate.
    std::fs::write(&file, stats(Path::new("pipelines/paper.toml"), "\"cma-babbling\"")).unwrap();
    let (ok, _, err) = babble(&["calibrate", "--statistics", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!ok && err.contains("cma-babbling") && err.contains("holds out"), "{err}");
}

/// The pipeline the paper-robot preset was matched on runs exactly paper.toml's §III–IV.
#[test]
fn the_paper_robot_match_measures_the_paper_pipeline_without_section_v() {
    let paper: toml::Table = toml::from_str(&std::fs::read_to_string("pipelines/paper.toml").unwrap()).unwrap();
    let part: toml::Table =
        toml::from_str(&std::fs::read_to_string("pipelines/paper-sections-3-4.toml").unwrap()).unwrap();
    assert_eq!(paper["seed"], part["seed"]);
    assert_eq!(paper["arm"], part["arm"]);
    let stages = part["stages"].as_table().unwrap();
    assert_eq!(stages.keys().collect::<Vec<_>>(), ["repeatability", "goal-space", "goal-babbling", "outlier-cut"]);
    for (name, config) in stages {
        assert_eq!(&paper["stages"][name], config, "{name}");
    }
    let stats: toml::Table =
        toml::from_str(&std::fs::read_to_string("arm/presets/paper-robot.statistics.toml").unwrap()).unwrap();
    assert_eq!(stats["pipeline"].as_str(), Some("pipelines/paper-sections-3-4.toml"));
    let held: Vec<&str> = stats["held_out"].as_array().unwrap().iter().filter_map(|v| v.as_str()).collect();
    for kind in ["cma-babbling", "gmm-fit", "gmm-evaluate"] {
        assert!(held.contains(&kind), "{kind} is held out");
    }
}

/// `ingest → calibrate → …` as one pipeline (pipelines/twin.toml): a recording of a
/// hidden robot is fitted, and every live stage runs on the twin the `calibrate`
/// instance wrote, which is an input of each: cached while it stands, rerun when it
/// changes, replayed and resumed bit-identically, refused when its table was altered.
#[test]
fn a_pipeline_calibrates_a_twin_and_runs_its_live_stages_on_it() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("rec");
    record("datasets/robots/stiff.toml", 3, 1200, &rec);
    let recording = format!("ingest.recording={}", rec.join("motor-babbling/arm.mcap").display());
    let tiny: Vec<&str> = common::tiny_paper()
        .into_iter()
        .chain(["--set", &recording, "--set", "calibrate.blocks=0", "--set", "calibrate.max_evaluations=100"])
        .collect();
    let run = |out: &Path, extra: &[&str]| -> serde_json::Value {
        let args: Vec<&str> = tiny.iter().copied().chain(extra.iter().copied()).collect();
        common::run_json("pipelines/twin.toml", out, &args)
    };
    let read =
        |path: &Path| -> serde_json::Value { serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap() };
    let live = ["repeatability", "goal-space", "goal-babbling", "outlier-cut", "cma-babbling", "gmm-evaluate"];

    let a = dir.path().join("a");
    let report = run(&a, &[]);
    assert!(common::statuses(&report).iter().all(|(_, s)| s == "ran"), "{report}");
    // The twin recovers the hidden body (stiffness ×2, moment arms ×0.8), and its table
    // and preset file hold the same arm.
    let preset = babble_arm::sim::preset_file::PresetFile::read(&a.join("calibrate/preset.toml")).unwrap();
    assert!((preset.params.stiffness_scale / 2.0 - 1.0).abs() < 0.15, "{:?}", preset.params);
    assert!((preset.params.moment_scale / 0.8 - 1.0).abs() < 0.15, "{:?}", preset.params);
    let (table, _) =
        babble_schemas::read_table(&a.join("calibrate/twin.parquet"), &babble_schemas::calibrate::TWIN).unwrap();
    assert_eq!(babble_calibrate::twin::params(&table, "twin").unwrap(), preset.params);
    let twin_hash = babble_schemas::file_hash(&a.join("calibrate/twin.parquet")).unwrap();
    for name in live {
        let record = read(&a.join(name).join("stage.json"));
        assert_eq!(record["arm"], format!("sim:stage:calibrate@{}", &twin_hash[..8]), "{name}");
        assert_eq!(record["inputs"]["calibrate/twin"], twin_hash.as_str(), "{name}");
    }
    let summary = &common::stage(&report, "calibrate")["summary"];
    assert!(summary["holdout_rms_m"].as_f64().unwrap() < 0.5 * summary["start_holdout_rms_m"].as_f64().unwrap());

    // Unchanged, everything is cached; a refit reruns the twin and every live stage on
    // it, and the recording's ingest stays cached.
    let again = run(&a, &[]);
    assert!(common::statuses(&again).iter().all(|(_, s)| s == "cached"), "{again}");
    let refit = ["--set", "calibrate.max_evaluations=120"];
    let report = run(&a, &refit);
    assert_eq!(common::status(&report, "ingest"), "cached");
    for name in live.iter().chain(&["calibrate"]) {
        assert_eq!(common::status(&report, name), "ran", "{name}");
    }
    let reference = common::table_hashes(&a);

    // A replay of the run on the twin is bit-identical: the recordings carry the arm.
    let replayed = dir.path().join("replayed");
    let source = format!("replay:{}", a.display());
    run(&replayed, &[refit[0], refit[1], "--arm", &source]);
    assert_eq!(common::table_hashes(&replayed), reference);

    // A connection lost in goal babbling, resumed on the twin: the uninterrupted tables.
    let dropped = dir.path().join("dropped");
    common::copy_dir(&a, &dropped);
    let out = dropped.display().to_string();
    let cut: Vec<&str> = ["run", "pipelines/twin.toml", "--out", &out, "-q", "--from", "goal-babbling"]
        .into_iter()
        .chain(tiny.iter().copied())
        .chain(refit)
        .chain(["--set", "arm.disconnect_after=700"])
        .collect();
    let o = common::babble(&cut);
    assert!(!o.ok && o.stderr.contains("rehearsed disconnection"), "{}", o.stderr);
    run(&dropped, &[refit[0], refit[1], "--resume"]);
    assert_eq!(common::table_hashes(&dropped), reference);

    // A twin table changed after its stage finished is refused before any stage moves.
    let twin = a.join("calibrate/twin.parquet");
    let mut bytes = std::fs::read(&twin).unwrap();
    let at = bytes.len() / 2;
    bytes[at] ^= 1;
    std::fs::write(&twin, bytes).unwrap();
    let before = std::fs::read(a.join("repeatability/stage.json")).unwrap();
    let out = a.display().to_string();
    let args: Vec<&str> = ["run", "pipelines/twin.toml", "--out", &out, "-q", "--from", "repeatability"]
        .into_iter()
        .chain(tiny.iter().copied())
        .chain(refit)
        .collect();
    let o = common::babble(&args);
    assert!(
        !o.ok && o.stderr.contains("calibrate/twin.parquet") && o.stderr.contains("rerun `calibrate`"),
        "{}",
        o.stderr
    );
    assert_eq!(std::fs::read(a.join("repeatability/stage.json")).unwrap(), before, "nothing ran");
}

/// Issue 43: a fit against an arm the simulator family cannot express ends with "this
/// simulator family does not describe this arm" and the numbers, and writes nothing;
/// `--force` writes it marked as no twin. The mismatch: the calibration protocol
/// recorded on `paper`, ingested with its muscles in reverse order (an arm wired
/// otherwise than the PAM arm: each command moves other muscles than the model's).
/// A fit the family cannot express (a mislabelled PAM arm, an arm of another muscle
/// count) is refused with its numbers; forced, it is marked.
#[test]
fn a_fit_the_family_cannot_express_is_refused_with_its_numbers_and_forced_is_marked() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("rec");
    record("arm/presets/paper-robot.toml", 3, 600, &run);
    let reversed: Vec<String> = (1..=24).rev().map(|i| format!("muscle_{i}")).collect();
    let table = dir.path().join("ingested");
    let (ok, _, err) = babble(&[
        "ingest",
        run.join("motor-babbling/arm.mcap").to_str().unwrap(),
        "--out",
        table.to_str().unwrap(),
        "--muscles",
        &reversed.join(","),
    ]);
    assert!(ok, "{err}");
    let samples = table.join("ingest/samples.parquet");
    let out = dir.path().join("twin.toml");
    let fast = ["--evaluations", "60", "--blocks", "0"];
    let (ok, _, err) =
        babble(&[&["calibrate", samples.to_str().unwrap(), "--out", out.to_str().unwrap()][..], &fast].concat());
    assert!(!ok, "a misfit fit passed: {err}");
    assert!(err.contains("this simulator family does not describe this arm"), "{err}");
    assert!(err.contains("held-out error") && err.contains(" mm") && err.contains("noise floor:"), "{err}");
    println!("the misfit, as babble calibrate says it:\n{err}");
    assert!(!out.exists(), "a misfit wrote its preset");
    // With the arm's own repeatability as the floor, the floor is the arm's.
    let d = {
        let record = std::fs::read_to_string(run.join("repeatability/stage.json")).unwrap();
        serde_json::from_str::<serde_json::Value>(&record).unwrap()["summary"]["d_m"].as_f64().unwrap()
    };
    let floor_out = dir.path().join("floor.toml");
    let with_d = ["calibrate", samples.to_str().unwrap(), "--out", floor_out.to_str().unwrap(), "--force"];
    let (_, _, err) = babble(&[&with_d[..], &["--repeatability", run.to_str().unwrap()], &fast].concat());
    let floor = format!(
        "noise floor: {:.2} mm RMS (1.09 × the arm's repeatability D = {:.2} mm)",
        (3.0 * std::f64::consts::PI / 8.0).sqrt() * d * 1e3,
        d * 1e3
    );
    assert!(err.contains(&floor), "want `{floor}` in:\n{err}");

    let forced = ["calibrate", samples.to_str().unwrap(), "--out", out.to_str().unwrap(), "--force", "--json"];
    let (ok, out_json, err) = babble(&[&forced[..], &fast].concat());
    assert!(ok, "{err}");
    let preset: serde_json::Value = serde_json::from_str(&out_json).unwrap();
    assert!(preset["description"].as_str().unwrap().starts_with("NOT A TWIN"), "{}", preset["description"]);
    assert!(preset["fit"]["misfit"].as_str().unwrap().contains("does not describe this arm"));
    assert!(std::fs::read_to_string(&out).unwrap().contains("NOT A TWIN"));

    // A recording of another muscle count: fitted through the stated map (by position),
    // judged on the floor its own revisited postures give, and refused as no twin.
    let spatial = dir.path().join("spatial");
    let (ok, _, err) = babble(&[
        "run",
        "pipelines/calibrate.toml",
        "--set",
        "arm.plant=\"spatial\"",
        "--set",
        "arm.preset=\"3\"",
        "--set",
        "motor-babbling.samples=300",
        "--set",
        "repeatability.postures=3",
        "--out",
        spatial.to_str().unwrap(),
        "-q",
    ]);
    assert!(ok, "{err}");
    let (ok, _, err) = babble(&[
        "calibrate",
        spatial.join("repeatability/arm.mcap").to_str().unwrap(),
        spatial.join("motor-babbling/arm.mcap").to_str().unwrap(),
        "--out",
        dir.path().join("no.toml").to_str().unwrap(),
        "--evaluations",
        "60",
        "--blocks",
        "0",
    ]);
    println!("an 8-muscle arm, as babble calibrate says it:\n{err}");
    assert!(err.contains("another arm: the recorded arm has 8 muscles commanded in MPa"), "{err}");
    assert!(err.contains("postures the recording revisits"), "{err}");
    assert!(!ok && err.contains("does not describe"), "{err}");
}
