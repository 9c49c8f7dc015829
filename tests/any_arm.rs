//! Issue 43: an arm that is not the paper's is described as itself. The paper pipeline
//! on the `spatial` rehearsal arm (8 muscles, a 0.6 m reach, a camera with 1 mm noise)
//! gets CMA-ES's population from its 8 muscles, a report and ledger that do not call it
//! the paper's robot, its own muscle labels, and a goal-space figure that draws no PAM
//! skeleton; and a learner that ends far above D is flagged in the run's summary and in
//! the report, in words. (tests/ros.rs runs the same arm over ROS.)

use crate::common::{babble, run_json, stage, tiny_paper};

fn report(run: &std::path::Path) -> serde_json::Value {
    let o = babble(&["report", run.to_str().unwrap(), "--json"]);
    assert!(o.ok, "babble report: {}", o.stderr);
    serde_json::from_str(&o.stdout).unwrap()
}

/// The tiny paper pipeline on the rehearsal arm `spatial:3`, with the grid that suits
/// its workspace (the paper's 3 cm, even scaled by reach, holds thousands of goals there).
fn tiny_on_spatial() -> Vec<&'static str> {
    let mut args = tiny_paper();
    args.extend([
        "--set",
        "arm.plant=\"spatial\"",
        "--set",
        "arm.preset=\"3\"",
        "--set",
        "goal-space.grid_spacing=0.08",
    ]);
    args
}

fn ledger_row<'a>(report: &'a serde_json::Value, element: &str) -> &'a serde_json::Value {
    report["ledger"].as_array().unwrap().iter().find(|e| e["element"] == element).unwrap()
}

#[test]
fn the_paper_pipeline_on_another_arm_describes_that_arm() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("spatial");
    let args = tiny_on_spatial();
    let run = run_json("pipelines/paper.toml", &out, &args);
    assert_eq!(run["arm"], "spatial:3");

    // CMA-ES's population: pycma's default for 8 muscles, 4 + ⌊3 ln 8⌋ = 10, stored as run.
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("cma-babbling/stage.json")).unwrap()).unwrap();
    assert_eq!(record["config"]["popsize"], 10, "{}", record["config"]);

    // Its mechanics are not the PAM model's: no stiffness is computed, and it says so.
    let stiffness = &stage(&run, "stiffness")["summary"];
    assert!(stiffness["model"].is_null() && stiffness["postures"] == 0, "{stiffness}");
    assert!(stiffness["flags"][0].as_str().unwrap().starts_with("no stiffness measured"), "{stiffness}");

    let r = report(&out);
    assert_eq!(r["arm"], "spatial:3");
    let arm = ledger_row(&r, "the arm");
    assert_eq!(arm["agrees"], false, "{arm}");
    assert_eq!(arm["run"], "spatial:3");
    let lambda = ledger_row(&r, "population λ");
    assert_eq!(
        (&lambda["run"], &lambda["agrees"]),
        (&serde_json::json!("10 candidates"), &serde_json::json!(false)),
        "{lambda}"
    );
    // The grid row says the grid this run used.
    let rows = r["rows"].as_array().unwrap();
    assert!(rows.iter().any(|row| row["quantity"] == "|X_C| (8 cm grid inside X_E)"), "{rows:?}");

    // Muscles are named as this arm names them (the paper's Table I is the PAM arm's).
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    for paper_only in ["serratus", "supinator", "deltoid", "biceps"] {
        assert!(!md.to_lowercase().contains(paper_only), "the report names a PAM muscle ({paper_only}):\n{md}");
    }
    if let Some(pair) = rows.iter().find(|row| row["quantity"] == "largest covariance change: muscle pair") {
        let pair = pair["run"].as_str().unwrap();
        assert!(pair.contains("joint") || pair.contains("turn"), "{pair}");
    }

    // Fig. 1 draws no PAM skeleton for this arm, and its caption says so.
    let svg = std::fs::read_to_string(out.join("figures/fig01_arm_goal_space.svg")).unwrap();
    assert!(svg.contains("no skeleton of this arm is known") && !svg.contains("arm at home"), "Fig. 1 caption");
}

#[test]
fn a_learner_far_above_d_is_flagged_in_the_summary_and_the_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("unlearned");
    // A learner that barely moves from its start (a learning rate of 10⁻⁶), on an arm
    // whose D (its 1 mm camera) is small against its reach: the spatial arm.
    let mut args = tiny_on_spatial();
    args.extend(["--set", "goal-babbling.learning_rate=0.000001", "--set", "cma-babbling.n_goals=2"]);
    let run = run_json("pipelines/paper.toml", &out, &args);
    let flags: Vec<&str> = run["flags"].as_array().unwrap().iter().map(|f| f.as_str().unwrap()).collect();
    assert!(flags.iter().any(|f| f.starts_with("not a learned model: the mean error on X_C")), "{flags:?}");
    assert!(flags.iter().any(|f| f.starts_with("goal babbling did not learn")), "{flags:?}");
    // The stages' own numbers are what the flags quote.
    let d = stage(&run, "repeatability")["summary"]["d_m"].as_f64().unwrap();
    let xc = stage(&run, "goal-babbling")["summary"]["xc_feedback"]["mean_m"].as_f64().unwrap();
    assert!(xc > 10.0 * d, "D {d}, X_C {xc}");
    // Each stage's own summary flags what its own numbers decide (far above D needs the
    // repeatability stage's D: that one is the run's).
    let own = |name: &str| -> Vec<String> {
        let s = &stage(&run, name)["summary"]["flags"];
        s.as_array().map_or(vec![], |f| f.iter().map(|f| f.as_str().unwrap().to_string()).collect())
    };
    assert!(
        own("goal-babbling").iter().any(|f| f.starts_with("goal babbling did not learn")),
        "{:?}",
        own("goal-babbling")
    );
    let cma = &stage(&run, "cma-babbling")["summary"];
    let missed = cma["trials"].as_u64() != cma["trials_reached_f_target"].as_u64();
    assert_eq!(own("cma-babbling").iter().any(|f| f.contains("without reaching f*")), missed, "{cma}");
    // The terminal summary says it too.
    let out_s = out.display().to_string();
    let mut again = vec!["run", "pipelines/paper.toml", "--out", &out_s];
    again.extend_from_slice(&args);
    let o = babble(&again);
    assert!(o.ok && o.stdout.contains("flagged: not a learned model"), "{}", o.stdout);

    let r = report(&out);
    let kinds: Vec<&str> = r["flags"].as_array().unwrap().iter().map(|f| f["kind"].as_str().unwrap()).collect();
    assert!(kinds.contains(&"far-above-d") && kinds.contains(&"did-not-learn"), "{kinds:?}");
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Is it a learned model?\n\n- **far-above-d**: not a learned model"), "{md}");
    let feedback =
        r["rows"].as_array().unwrap().iter().find(|row| row["quantity"] == "mean error on X_C with feedback");
    assert!(feedback.unwrap()["note"].as_str().unwrap().starts_with("NOT A LEARNED MODEL"), "{feedback:?}");

    // The paper's settings on the PAM arm raise neither flag.
    let fine = dir.path().join("learned");
    let run = run_json("pipelines/paper.toml", &fine, &tiny_paper());
    let flags: Vec<&str> = run["flags"].as_array().map_or(vec![], |f| f.iter().map(|f| f.as_str().unwrap()).collect());
    assert!(!flags.iter().any(|f| f.starts_with("not a learned model") || f.contains("did not learn")), "{flags:?}");
}

/// Issue 43: `babble arm scale` measures an arm before anything learns on it, and the
/// `[arm.measured]` section it writes sets every length a pipeline leaves unset. On
/// `paper` the measurement is `PAPER_WORKSPACE_M3` to the bit (a scale of exactly 1);
/// on the `spatial` arm the goal grid follows that arm's measured workspace.
#[test]
fn the_scale_measured_on_the_arm_sets_the_lengths_and_is_one_on_the_paper_arm() {
    let o = babble(&["arm", "scale", "--plant", "sim", "--preset", "paper", "--json", "-q"]);
    assert!(o.ok, "{}", o.stderr);
    let m: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    let paper = babble_arm::sim::preset::PAPER_WORKSPACE_M3;
    assert_eq!(m["workspace_m3"].as_f64().unwrap().to_bits(), paper.to_bits(), "{m}");
    let d = m["d_m"].as_f64().unwrap();
    assert!((0.005..0.03).contains(&d), "D {d} m on `paper` (a run's: 1.2–1.3 cm)");
    let hold = m["hold_median_s"].as_f64().unwrap();
    assert!((hold - 0.2).abs() < 1e-9, "the PAM arm is paced at 5 Hz: {hold}");

    let dir = tempfile::tempdir().unwrap();
    let section = dir.path().join("spatial-scale.toml");
    let scale_args = ["arm", "scale", "--plant", "spatial", "--preset", "3", "-q", "--out", section.to_str().unwrap()];
    let o = babble(&scale_args);
    assert!(o.ok, "{}", o.stderr);
    let o = babble(&scale_args);
    assert!(!o.ok && o.stderr.contains("exists"), "an existing file is not overwritten: {}", o.stderr);
    let text = std::fs::read_to_string(&section).unwrap();
    assert!(text.contains("[arm.measured]") && text.contains("babble arm scale --plant spatial"), "{text}");
    let parsed: toml::Value = toml::from_str(&text).unwrap();
    let workspace = parsed["arm"]["measured"]["workspace_m3"].as_float().unwrap();

    let pipeline = dir.path().join("paper-on-spatial.toml");
    let paper_text = std::fs::read_to_string("pipelines/paper.toml").unwrap();
    std::fs::write(&pipeline, format!("{paper_text}\n{text}")).unwrap();
    let out = dir.path().join("run");
    let args = [
        "--set",
        "arm.plant=\"spatial\"",
        "--set",
        "arm.preset=\"3\"",
        "--set",
        "goal-space.n_postures=300",
        "--only",
        "goal-space",
        "-q",
    ];
    run_json(pipeline.to_str().unwrap(), &out, &args);
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("goal-space/stage.json")).unwrap()).unwrap();
    let spacing = record["config"]["grid_spacing"].as_f64().unwrap();
    let want = 0.03 * (workspace / paper).cbrt();
    assert_eq!(spacing, want, "the grid is the paper's 3 cm × (workspace / paper's)^(1/3)");

    // The file itself, named in [arm]: the same lengths; a file that is not one is named.
    let by_file = dir.path().join("by-file");
    let measured = format!("arm.measured=\"file:{}\"", section.display());
    let with_file = [&args[..], &["--set", &measured]].concat();
    run_json("pipelines/paper.toml", &by_file, &with_file);
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(by_file.join("goal-space/stage.json")).unwrap()).unwrap();
    assert_eq!(record["config"]["grid_spacing"].as_f64().unwrap(), want);
    let bad = "arm.measured=\"file:pipelines/motor-babbling.toml\"".to_string();
    let bad_out = dir.path().join("bad").display().to_string();
    let o = babble(&[&["run", "pipelines/paper.toml", "--out", &bad_out][..], &args, &["--set", &bad]].concat());
    assert!(!o.ok && o.stderr.contains("[arm.measured]") && o.stderr.contains("motor-babbling.toml"), "{}", o.stderr);
    assert!(workspace > 20.0 * paper, "the spatial arm's workspace {workspace} m³ against paper's {paper}");
}
