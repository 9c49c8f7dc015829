//! Issue 44: a MuJoCo model as the arm. MyoSuite's myoArm (32 muscles, activations in
//! [0, 1]) runs the paper's pipeline in process: it describes itself (muscles, unit,
//! range, reach), its runs are the same bits on 1 thread or 2, replayed from their logs
//! and resumed after a dropped connection; it has a ground truth of its own (`babble
//! truth --pipeline`, the shipped `datasets/truth-myoarm` rebuilt in part) on which
//! `babble compare` judges its runs, another pipeline's among them by `--set
//! arm=pipelines/myoarm.toml`; another MyoSuite model (the 6-muscle elbow)
//! opens as its own arm; and a machine without MuJoCo is told what to install. The
//! offsets babble reads MuJoCo's structs at are checked against the installed headers.
//! Needs `mujoco==3.17.0` and `myo-sim` in tests/run's venv (it installs them).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common::{babble, peer_python, root, status, statuses, table_hashes};

/// The installed wheel's package directory (libmujoco and `include/`).
fn mujoco_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("MUJOCO_DIR") {
        return PathBuf::from(dir);
    }
    let out = Command::new(peer_python())
        .args(["-c", "import mujoco, os; print(os.path.dirname(mujoco.__file__))"])
        .output()
        .expect("run the peers' Python");
    assert!(
        out.status.success(),
        "MuJoCo is not in the peers' venv: run tests/run (it installs mujoco==3.17.0 and myo-sim): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    PathBuf::from(String::from_utf8_lossy(&out.stdout).trim())
}

/// `babble` with MuJoCo found where tests/run installed it.
fn babble_mj(args: &[&str]) -> crate::common::Out {
    let out = Command::new(env!("CARGO_BIN_EXE_babble"))
        .current_dir(root())
        .env("MUJOCO_DIR", mujoco_dir())
        .args(args)
        .output()
        .expect("run babble");
    crate::common::Out {
        ok: out.status.success(),
        stdout: String::from_utf8_lossy(&out.stdout).into(),
        stderr: String::from_utf8_lossy(&out.stderr).into(),
    }
}

/// The myoArm pipeline at its smallest that runs every stage on one continuing arm: a
/// coarse grid and large prototypes (the workspace is ~170 L), holds of at most 2 s,
/// few samples, goals, trials and draws.
const TINY: [&str; 30] = [
    "--set",
    "arm.mujoco.settle.max_s=2.0",
    "--set",
    "repeatability.postures=3",
    "--set",
    "repeatability.repeats=2",
    "--set",
    "goal-space.n_postures=60",
    "--set",
    "goal-space.grid_spacing=0.15",
    "--set",
    "goal-babbling.samples=200",
    "--set",
    "goal-babbling.eval_every=100",
    "--set",
    "goal-babbling.radius=0.1",
    "--set",
    "cma-babbling.n_goals=2",
    "--set",
    "cma-babbling.trials=1",
    "--set",
    "cma-babbling.max_trial_robot_s=40",
    "--set",
    "gmm-fit.components_max=2",
    "--set",
    "gmm-fit.draws=8",
    "--set",
    "goal-babbling.feedback_steps=3",
    "--set",
    "cma-babbling.feedback_steps=3",
];

fn run_tiny(out: &Path, extra: &[&str]) -> serde_json::Value {
    let out_s = out.display().to_string();
    let mut args = vec!["run", "pipelines/myoarm.toml", "--out", &out_s, "--json", "-q"];
    args.extend_from_slice(&TINY);
    args.extend_from_slice(extra);
    let o = babble_mj(&args);
    assert!(o.ok, "babble {args:?}: {}", o.stderr);
    serde_json::from_str(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", o.stdout))
}

#[test]
fn the_offsets_babble_reads_mujoco_at_are_the_installed_headers() {
    let out =
        Command::new(root().join("mujoco/layout/generate.sh")).arg(mujoco_dir()).output().expect("run generate.sh");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let committed = std::fs::read_to_string(root().join("mujoco/src/layout.rs")).unwrap();
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        committed,
        "mujoco/src/layout.rs is not what the installed MuJoCo's headers give: regenerate it \
         (mujoco/layout/generate.sh DIR > mujoco/src/layout.rs) and pin the wheel to that version"
    );
}

#[test]
fn the_myoarm_is_described_as_itself() {
    let o = babble_mj(&["arm", "info", "--pipeline", "pipelines/myoarm.toml", "--json"]);
    assert!(o.ok, "{}", o.stderr);
    let info: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(info["name"], "mujoco:myoarm");
    assert_eq!(info["unit"], "activation");
    assert_eq!(info["pressure_range"], serde_json::json!([0.0, 1.0]));
    let muscles: Vec<&str> = info["muscles"].as_array().unwrap().iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(muscles.len(), 32);
    assert_eq!((muscles[0], muscles[15], muscles[31]), ("DELT1", "TRIlong", "PQ"));
    assert_eq!(info["home"], serde_json::json!(vec![0.5; 32]), "home: the middle of the range");
    assert_eq!(info["settles"], true);
    // The links from the sternoclavicular joint to the carpus: a human arm's length.
    let radius = info["reach"]["radius"].as_f64().unwrap();
    assert!((0.6..1.0).contains(&radius), "reach {radius} m");

    // The safety step not given is half the range (0.5, not the PAM arm's 0.2 MPa).
    let o = babble_mj(&["arm", "info", "--pipeline", "pipelines/myoarm.toml"]);
    assert!(o.ok, "{}", o.stderr);
    assert!(o.stdout.contains("max step 0.5 activation per command"), "{}", o.stdout);
    assert!(o.stdout.contains("command range  [0, 1] activation"), "{}", o.stdout);
}

#[test]
fn another_myosuite_model_opens_as_its_own_arm_and_bad_settings_are_named() {
    let elbow = [
        "--set",
        "arm.mujoco.model=\"myo-sim:legacy/elbow/myoelbow_2dof6muscles.xml\"",
        "--set",
        "arm.mujoco.marker=\"wrist\"",
    ];
    let dir = tempfile::tempdir().unwrap();
    let pipeline = dir.path().join("elbow.toml");
    let text = std::fs::read_to_string(root().join("pipelines/myoarm.toml")).unwrap();
    std::fs::write(&pipeline, text.replace("preset = \"myoarm\"", "preset = \"myoelbow\"")).unwrap();
    let p = pipeline.to_str().unwrap();
    let run = dir.path().join("elbow-run");
    let mut args = vec!["run", p, "--out", run.to_str().unwrap(), "--only", "repeatability", "--json", "-q"];
    args.extend_from_slice(&elbow);
    args.extend(["--set", "repeatability.postures=3", "--set", "repeatability.repeats=2"]);
    let o = babble_mj(&args);
    assert!(o.ok, "{}", o.stderr);
    let rec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("repeatability/stage.json")).unwrap()).unwrap();
    assert!(rec.to_string().contains("myoelbow"), "{rec}");

    // Each wrong setting is refused when the pipeline loads, by its key, naming what is there.
    let far = format!("arm.mujoco.home=[{}]", vec!["1.5"; 32].join(", "));
    for (set, expect) in [
        ("arm.mujoco.marker=\"no_such_site\"", "marker = no_such_site"),
        ("arm.mujoco.actuators=[\"DELT*\", \"NOPE\"]", "actuators = NOPE"),
        ("arm.mujoco.base=\"nobody\"", "base = nobody"),
        // A site no joint moves: one fixed to the torso, and the marker seen from its own body.
        ("arm.mujoco.marker=\"torso_root_attach\"", "marker = torso_root_attach: give a site that a joint moves"),
        ("arm.mujoco.base=\"trapezium_r\"", "relative to base `trapezium_r` (no joint lies between them)"),
        ("arm.mujoco.timestep=0.5", "timestep"),
        ("arm.mujoco.model=\"/no/such/model.xml\"", "no such file"),
        ("arm.mujoco.home=[0.5]", "one per commanded actuator (32)"),
        (far.as_str(), "range [0, 1]"),
    ] {
        let o = babble_mj(&[
            "run",
            "pipelines/myoarm.toml",
            "--out",
            dir.path().join("bad").to_str().unwrap(),
            "--set",
            set,
        ]);
        assert!(!o.ok, "{set} was accepted");
        assert!(o.stderr.contains(expect), "{set}: {}", o.stderr);
        assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
        assert!(!dir.path().join("bad").exists(), "{set}: a refused pipeline wrote a run directory");
    }
}

/// A model nobody wrote a pipeline for, described by a file of only `[arm]`: myo-sim's
/// legacy finger, whose joints sit 0.3 m from its bodies' origins. Its reach is its
/// joints' (0.1 + 0.1 + 0.07 m to the tip), not its bodies' offsets (0.70 m), its name
/// is its model's, not the paper's, a target site fixed to the world is no marker, and
/// `babble truth` explores it from the same file.
#[test]
fn an_arm_only_file_describes_a_finger_by_its_joints() {
    let dir = tempfile::tempdir().unwrap();
    let arm = |marker: &str| {
        let path = dir.path().join(format!("{marker}.toml"));
        let model = "myo-sim:legacy/finger/myofinger_v0.xml";
        std::fs::write(
            &path,
            format!("[arm]\nplant = \"mujoco\"\n[arm.mujoco]\nmodel = \"{model}\"\nmarker = \"{marker}\"\n"),
        )
        .unwrap();
        babble_mj(&["arm", "info", "--json", "--pipeline", path.to_str().unwrap()])
    };
    let o = arm("IFtip");
    assert!(o.ok, "{}", o.stderr);
    let info: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(
        (info["name"].as_str(), info["muscles"].as_array().map(Vec::len)),
        (Some("mujoco:myofinger_v0"), Some(5))
    );
    let radius = info["reach"]["radius"].as_f64().unwrap();
    assert!((radius - 0.27).abs() < 1e-9, "reach {radius} m");
    assert_eq!(info["reach"]["base"], serde_json::json!([0.0, 0.0, 0.3]), "centred on the knuckle's joint");
    let o = arm("IFtip_target");
    assert!(!o.ok && o.stderr.contains("marker = IFtip_target: give a site that a joint moves"), "{}", o.stderr);
    // Its ground truth from the same file, and a --set on it, as on a pipeline.
    let finger = dir.path().join("IFtip.toml");
    let truth = dir.path().join("truth");
    let (f, t) = (finger.to_str().unwrap(), truth.to_str().unwrap());
    let o =
        babble_mj(&["truth", "--pipeline", f, "--set", "arm.preset=\"finger\"", "--reaches", "20", "--out", t, "-q"]);
    assert!(o.ok && o.stdout.contains("`mujoco:finger@"), "{}{}", o.stdout, o.stderr);
}

#[test]
fn without_mujoco_the_arm_says_what_to_install() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_babble"))
        .current_dir(root())
        .env("MUJOCO_DIR", dir.path().join("none"))
        .env("HOME", dir.path())
        .env("XDG_CACHE_HOME", dir.path())
        .env("BABBLE_VENV", dir.path().join("none"))
        .env_remove("VIRTUAL_ENV")
        .args(["run", "pipelines/myoarm.toml", "--out", dir.path().join("run").to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("pip install mujoco==3.17.0") && stderr.contains("MUJOCO_DIR"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    // The built-in arm needs none of it.
    let o = babble(&["arm", "info", "--json"]);
    assert!(o.ok, "{}", o.stderr);
}

#[test]
fn a_myoarm_run_is_the_same_bits_on_two_threads_replayed_and_resumed() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one");
    let report = run_tiny(&one, &["--threads", "1"]);
    assert!(statuses(&report).iter().all(|(_, s)| s == "ran"), "{report}");
    // The arm and its model's hash prefix: an edited model is another arm.
    assert!(report["arm"].as_str().unwrap().starts_with("mujoco:myoarm@"), "{}", report["arm"]);
    let reference = table_hashes(&one);
    assert!(one.join("goal-babbling/arm.mcap").exists());

    // The figures say what a command is on this arm: no pressure in MPa anywhere.
    let svgs: Vec<String> = std::fs::read_dir(one.join("figures"))
        .unwrap()
        .flatten()
        .filter(|e| e.path().extension().is_some_and(|x| x == "svg"))
        .map(|e| std::fs::read_to_string(e.path()).unwrap())
        .collect();
    assert!(!svgs.is_empty());
    assert!(svgs.iter().all(|s| !s.contains("MPa")), "a figure of the myoArm speaks of MPa");
    assert!(svgs.iter().any(|s| s.contains("activation")), "no figure names the command unit");
    // So does the report: its variances are in the arm's unit squared.
    let o = babble_mj(&["report", one.to_str().unwrap(), "--json"]);
    assert!(o.ok, "{}", o.stderr);
    let r: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(r["unit"], "activation");
    let md = std::fs::read_to_string(one.join("report.md")).unwrap();
    let ledger = r["ledger"].as_array().unwrap();
    let run_of = |element: &str| ledger.iter().find(|e| e["element"] == element).unwrap()["run"].as_str().unwrap();
    assert_eq!(run_of("σ0 without local postures"), "0.025 activation", "0.01 MPa × 2.5");
    assert!(run_of("safety layer").starts_with("commands clamped to [0, 1] activation"), "{}", run_of("safety layer"));
    assert!(ledger.iter().all(|e| !e["run"].as_str().unwrap().contains("MPa")), "a run value in MPa: {md}");
    assert!(md.contains("### Fig. 1: the arm's reached positions and goal space (no skeleton"), "{md}");
    // And so do the tables' own column units, which pyarrow, polars and DuckDB show.
    let o = babble_mj(&["inspect", one.join("goal-babbling/samples.parquet").to_str().unwrap()]);
    assert!(o.ok, "{}", o.stderr);
    assert!(o.stdout.contains("[activation]") && o.stdout.contains("[m/activation]"), "{}", o.stdout);
    assert!(!o.stdout.contains("[MPa") && !o.stdout.contains("MPa]"), "a column in MPa: {}", o.stdout);

    let two = dir.path().join("two");
    run_tiny(&two, &["--threads", "2"]);
    assert_eq!(table_hashes(&two), reference, "1 thread and 2 give other tables");

    // A replay of the logs answers every command without MuJoCo's physics.
    let replayed = dir.path().join("replayed");
    let source = format!("replay:{}", one.display());
    run_tiny(&replayed, &["--arm", &source]);
    assert_eq!(table_hashes(&replayed), reference, "the replay differs");

    // A connection dropped mid goal babbling, then --resume: the same tables.
    let dropped = dir.path().join("dropped");
    crate::common::copy_dir(&one, &dropped);
    let out_s = dropped.display().to_string();
    let mut args = vec!["run", "pipelines/myoarm.toml", "--out", &out_s, "-q", "--from", "goal-babbling"];
    args.extend_from_slice(&TINY);
    args.extend(["--set", "arm.disconnect_after=200"]);
    let o = babble_mj(&args);
    assert!(!o.ok && o.stderr.contains("rehearsed disconnection"), "{}", o.stderr);
    let report = run_tiny(&dropped, &["--resume"]);
    assert_eq!(status(&report, "goal-babbling"), "ran");
    assert_eq!(table_hashes(&dropped), reference, "resumed after a dropped connection");

    // Its ground truth: the myoArm explored without a learner, on a grid and a tolerance
    // of the paper's 3 and 2 cm × the arm's measured scale (3.56), and the run judged on it.
    let truth = dir.path().join("truth");
    let o = babble_mj(&[
        "truth",
        "--pipeline",
        "pipelines/myoarm.toml",
        "--set",
        "arm.mujoco.settle.max_s=2.0",
        "--reaches",
        "48",
        "--out",
        truth.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    assert!(o.stdout.contains("of `mujoco:myoarm@"), "{}", o.stdout);
    let spacing: f64 = o.stdout.split(" on a ").nth(1).and_then(|s| s.split(' ').next()).unwrap().parse().unwrap();
    assert!((spacing - 0.03 * 3.5588).abs() < 1e-3, "grid {spacing} m: not 3 cm × the measured scale");
    // Another pipeline on the same arm, described once: motor babbling with the myoArm's [arm].
    let motor = dir.path().join("motor");
    let o = babble_mj(&[
        "run",
        "pipelines/motor-babbling.toml",
        "--set",
        "arm=pipelines/myoarm.toml",
        "--set",
        "arm.mujoco.settle.max_s=2.0",
        "--set",
        "motor-babbling.samples=150",
        "--out",
        motor.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let compared = dir.path().join("compare");
    let o = babble_mj(&[
        "compare",
        &format!("tiny={}", one.display()),
        &format!("motor={}", motor.display()),
        "--truth",
        truth.to_str().unwrap(),
        "--every",
        "200",
        "--out",
        compared.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let c: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(compared.join("compare.json")).unwrap()).unwrap();
    let runs = c["runs"].as_array().unwrap();
    assert_eq!(runs.iter().map(|r| r["method"].as_str().unwrap()).collect::<Vec<_>>(), ["tiny", "motor"]);
    let curve = runs[0]["curve"].as_array().unwrap();
    assert_eq!(curve.len(), 2, "checkpoints at 0 and 200 samples: {curve:?}");
    assert!(
        runs.iter()
            .flat_map(|r| r["curve"].as_array().unwrap())
            .all(|p| p["mean_m"].as_f64().is_some_and(|e| e > 0.0 && e < 2.0)),
        "{runs:?}"
    );
    // The built-in arm's truth is another arm's: refused, saying how to build this one's.
    let o = babble_mj(&["compare", &format!("tiny={}", one.display()), "--truth", "datasets/truth-sim-paper"]);
    assert!(!o.ok && o.stderr.contains("sim:paper") && o.stderr.contains("babble truth --pipeline"), "{}", o.stderr);
}

/// The shipped myoArm truth is this code's: a shorter exploration is a prefix of the
/// long one, so 1 000 reaches give its points at 1 000 reaches, all inside it, and the
/// arm its provenance keeps is the pipeline's.
#[test]
fn the_shipped_myoarm_truth_is_what_babble_truth_builds() {
    use babble_schemas::read_table;
    use babble_schemas::truth::{CONVERGENCE, POINTS, convergence as c, points as p};
    let shipped = root().join("datasets/truth-myoarm");
    let (conv, provenance) = read_table(&shipped.join("convergence.parquet"), &CONVERGENCE).unwrap();
    assert!(provenance.arm.starts_with("mujoco:myoarm@"), "{}", provenance.arm);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t");
    let o = babble_mj(&[
        "truth",
        "--pipeline",
        "pipelines/myoarm.toml",
        "--reaches",
        "1000",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let (short, short_provenance) = read_table(&out.join("points.parquet"), &POINTS).unwrap();
    assert_eq!(short_provenance.arm, provenance.arm, "the pipeline's arm is not the shipped truth's");
    let at = conv.get(c::REACHES).unwrap().iter().position(|r| *r == 1000).expect("a row at 1 000 reaches");
    assert_eq!(short.rows() as u64, conv.get(c::POINTS).unwrap()[at], "the shipped truth is not this code's");
    let (full, _) = read_table(&shipped.join("points.parquet"), &POINTS).unwrap();
    let config: serde_json::Value = serde_json::from_str(&provenance.config).unwrap();
    let spacing = config["spacing"].as_f64().unwrap();
    let key = |t: &babble_schemas::Table| -> std::collections::BTreeSet<[i64; 3]> {
        t.points(p::X, p::Y, p::Z).unwrap().iter().map(|q| q.map(|v| (v / spacing).round() as i64)).collect()
    };
    assert!(key(&short).is_subset(&key(&full)));
}

/// Issue 43/44: `babble calibrate` on recordings of the myoArm. The PAM family takes the
/// 32 activations through the stated map (muscles by position, scaled onto 0–0.4 MPa),
/// the noise floor comes from the postures the recording revisits (the protocol's
/// repeatability part; the arm has no preset), and a fit that is not a twin is refused
/// with its numbers, or written marked with --force.
#[test]
fn the_pam_family_fitted_to_the_myoarm_says_how_far_it_is() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("cal");
    let run_s = run.display().to_string();
    let o = babble_mj(&[
        "run",
        "pipelines/calibrate-myoarm.toml",
        "--out",
        &run_s,
        "-q",
        "--set",
        "arm.mujoco.settle.max_s=2.0",
        "--set",
        "repeatability.postures=4",
        "--set",
        "repeatability.repeats=3",
        "--set",
        "motor-babbling.samples=400",
    ]);
    assert!(o.ok, "{}", o.stderr);
    // The ingested recording keeps the recorded arm's unit and range.
    let table = dir.path().join("ingested");
    let o = babble_mj(&[
        "ingest",
        run.join("motor-babbling/arm.mcap").to_str().unwrap(),
        "--out",
        table.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(
        (report["command_unit"].as_str(), &report["command_range"]),
        (Some("activation"), &serde_json::json!([0.0, 1.0]))
    );
    assert_eq!(report["muscles"].as_array().unwrap().len(), 32);

    let preset = dir.path().join("myo.toml");
    let args = |extra: &[&str]| {
        let mut a = vec![
            "calibrate".to_string(),
            run.join("repeatability/arm.mcap").display().to_string(),
            run.join("motor-babbling/arm.mcap").display().to_string(),
            "--out".into(),
            preset.display().to_string(),
            "--evaluations".into(),
            "60".into(),
            "--blocks".into(),
            "0".into(),
        ];
        a.extend(extra.iter().map(|s| s.to_string()));
        a
    };
    let refused = babble_mj(&args(&[]).iter().map(String::as_str).collect::<Vec<_>>());
    println!("babble calibrate on the myoArm:\n{}{}", refused.stdout, refused.stderr);
    let err = &refused.stderr;
    assert!(
        err.contains("another arm: the recorded arm has 32 muscles commanded in activation [0, 1]")
            && err.contains("by position"),
        "{err}"
    );
    assert!(err.contains("postures the recording revisits"), "the floor is not the recording's D: {err}");
    assert!(!refused.ok && err.contains("this simulator family does not describe this arm"), "{err}");
    assert!(!preset.exists());

    let forced = babble_mj(&args(&["--force", "--json"]).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(forced.ok, "{}", forced.stderr);
    let p: serde_json::Value = serde_json::from_str(&forced.stdout).unwrap();
    assert!(p["description"].as_str().unwrap().starts_with("NOT A TWIN"), "{}", p["description"]);
    assert!(p["fit"]["recorded_arm"].as_str().unwrap().contains("32 muscles"), "{}", p["fit"]);
    // A map that names a muscle the arm does not have is refused, naming it.
    let bad =
        babble_mj(&args(&["--muscles", &vec!["40"; 24].join(",")]).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(!bad.ok && bad.stderr.contains("muscle index 40") && bad.stderr.contains("32 muscles"), "{}", bad.stderr);
}
