//! One simulated arm through the experiment, as one robot runs it: every live stage
//! continues the arm where the previous one stopped (robot time, creep, friction,
//! pressures, noise), each stage stores that state with its tables, and a stage rerun
//! from stored data continues from the stored state and reproduces its tables.

use crate::common;

use std::path::Path;

use babble_schemas::{cma_babbling, goal_babbling, goal_space, read_table, repeatability};
use common::{run_json, status, table_hashes};

const PAPER: &str = "pipelines/paper.toml";
const LIVE: [&str; 6] = ["repeatability", "goal-space", "goal-babbling", "outlier-cut", "cma-babbling", "gmm-evaluate"];

/// Robot time (s) of the arm state a stage ended with.
fn end_time(run: &Path, stage: &str) -> f64 {
    let text = std::fs::read_to_string(run.join(stage).join("arm_state.json"))
        .unwrap_or_else(|e| panic!("{stage}: no arm state ({e})"));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["t_ns"].as_u64().unwrap() as f64 * 1e-9
}

/// Robot times of the observations a stage's arm log holds, in order.
fn log_times(run: &Path, stage: &str) -> Vec<f64> {
    let r = babble_log::read_recording(&run.join(stage).join("arm.mcap")).unwrap();
    r.interactions
        .iter()
        .filter_map(|i| match &i.outcome {
            babble_log::Outcome::Observed(o) => Some(o.t),
            babble_log::Outcome::Failed(_) => None,
        })
        .collect()
}

/// Every robot time a stage's tables hold.
fn table_times(run: &Path, stage: &str) -> Vec<f64> {
    let read = |schema: &'static babble_schemas::TableSchema, col: babble_schemas::Col<babble_schemas::typed::F64>| {
        let (t, _) = read_table(&run.join(stage).join(schema.file_name()), schema).unwrap();
        t.get(col).unwrap().to_vec()
    };
    match stage {
        "repeatability" => read(&repeatability::REACHES, repeatability::reaches::T),
        "goal-space" => read(&goal_space::POSTURES, goal_space::postures::T),
        "goal-babbling" => read(&goal_babbling::EVALUATION, goal_babbling::evaluation::T),
        "outlier-cut" => read(&babble_schemas::outlier_cut::EVALUATION, babble_schemas::outlier_cut::evaluation::T),
        "cma-babbling" => read(&cma_babbling::EVALUATIONS, cma_babbling::evaluations::T),
        _ => Vec::new(),
    }
}

#[test]
fn robot_time_continues_from_stage_to_stage_and_reruns_reproduce_it() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    run_json(PAPER, &run, &common::tiny_paper());
    let period = 0.2;
    for pair in LIVE.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let ended = end_time(&run, a);
        let (ta, tb) = (log_times(&run, a), log_times(&run, b));
        assert!((ta.last().unwrap() - ended).abs() < 1e-9, "{a}'s state is where its log ends");
        assert!(
            (tb[0] - (ended + period)).abs() < 1e-9,
            "{b}'s first command follows {a}'s last: {} after {ended}",
            tb[0]
        );
        // The tables say the same: all of a's times up to its end, all of b's after it.
        assert!(table_times(&run, a).iter().all(|t| *t <= ended + 1e-9), "{a}");
        assert!(table_times(&run, b).iter().all(|t| *t > ended), "{b} restarts its clock");
    }

    // A stage rerun from stored data continues from the stored state: same tables,
    // same state, and what follows it is unchanged.
    let before = table_hashes(&run);
    let state = |s: &str| std::fs::read(run.join(s).join("arm_state.json")).unwrap();
    let states: Vec<Vec<u8>> = LIVE.iter().map(|s| state(s)).collect();
    let mut args: Vec<&str> = common::tiny_paper();
    args.extend(["--only", "cma-babbling"]);
    run_json(PAPER, &run, &args);
    assert_eq!(table_hashes(&run), before);
    args.truncate(common::tiny_paper().len());
    args.extend(["--from", "outlier-cut"]);
    let r = run_json(PAPER, &run, &args);
    assert_eq!(status(&r, "gmm-evaluate"), "ran");
    assert_eq!(table_hashes(&run), before);
    assert_eq!(LIVE.iter().map(|s| state(s)).collect::<Vec<_>>(), states);

    // A changed upstream arm (more repeats) changes where every later stage starts.
    let mut args: Vec<&str> = common::tiny_paper();
    args.extend(["--set", "repeatability.repeats=3"]);
    let r = run_json(PAPER, &run, &args);
    assert_eq!(status(&r, "goal-space"), "ran", "goal-space continues another arm now");
    assert!(end_time(&run, "repeatability") < states_time(&states[0]));
}

fn states_time(state: &[u8]) -> f64 {
    let v: serde_json::Value = serde_json::from_slice(state).unwrap();
    v["t_ns"].as_u64().unwrap() as f64 * 1e-9
}

#[test]
fn a_fresh_arm_per_stage_is_an_explicit_option() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let mut args: Vec<&str> = common::tiny_paper();
    args.extend(["--set", "arm.fresh_per_stage=true", "--only", "goal-space"]);
    run_json(PAPER, &run, &args);
    assert!((log_times(&run, "goal-space")[0] - 0.2).abs() < 1e-9, "robot time restarts at 0");
    assert!(!run.join("goal-space/arm_state.json").exists());
}

#[test]
fn a_run_without_arm_states_or_with_a_changed_start_is_refused_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    run_json(PAPER, &run, &common::tiny_paper());
    let out_s = run.display().to_string();
    let fails = |extra: &[&str]| {
        let mut args = vec!["run", PAPER, "--out", &out_s, "-q"];
        args.extend_from_slice(&common::tiny_paper());
        args.extend_from_slice(extra);
        let o = common::babble(&args);
        assert!(!o.ok, "{args:?} succeeded");
        o.stderr
    };

    // Resuming a stage whose predecessor's arm changed since the prefix was recorded.
    let e = fails(&["--from", "goal-babbling", "--set", "arm.disconnect_after=200"]);
    assert!(e.contains("rehearsed disconnection"), "{e}");
    let e = fails(&["--resume", "--set", "goal-space.n_postures=310"]);
    assert!(e.contains("continued from state") && e.contains("goal-babbling"), "{e}");

    // A record from before arms continued (no arm state): --only names the fix.
    run_json(PAPER, &run, &common::tiny_paper());
    let record = run.join("goal-space/stage.json");
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
    v.as_object_mut().unwrap().remove("arm_state");
    // Sealed as that older babble would have sealed it (an unsealed edit is refused as such).
    std::fs::write(&record, serde_json::to_string(&babble_rundir::records::seal(v)).unwrap()).unwrap();
    let e = fails(&["--only", "goal-babbling"]);
    assert!(e.contains("no arm state") && e.contains("fresh_per_stage"), "{e}");
}

/// The arm state is bound like a table: a variant of CMA-ES babbling bound to continue
/// the arm outlier-cut left starts where cma-babbling starts, not where it ended, and
/// the binding is in its key, its provenance and the graph `--from` follows.
#[test]
fn a_variant_bound_to_an_earlier_arm_continues_that_arm() {
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let pipeline = dir.path().join("branch.toml");
    let text = std::fs::read_to_string(root.join(PAPER)).unwrap()
        + "\n[stages.cma-b]\nkind = \"cma-babbling\"\nn_goals = 2\ntrials = 1\nmax_trial_robot_s = 60\n\
           [stages.cma-b.inputs]\narm = \"outlier-cut\"\n";
    std::fs::write(&pipeline, text).unwrap();
    let pipeline = pipeline.display().to_string();
    let run = dir.path().join("run");
    let r = run_json(&pipeline, &run, &common::tiny_paper());
    assert_eq!(status(&r, "cma-b"), "ran");

    let start = end_time(&run, "outlier-cut") + 0.2;
    assert!((log_times(&run, "cma-b")[0] - start).abs() < 1e-9, "cma-b starts where outlier-cut stopped");
    assert!((log_times(&run, "cma-babbling")[0] - start).abs() < 1e-9, "and so does cma-babbling");
    assert!(end_time(&run, "gmm-evaluate") > end_time(&run, "cma-babbling"), "gmm-evaluate continues cma-babbling");
    let record = babble_rundir::RunDir::new(&run).record("cma-b").unwrap();
    let arm_inputs: Vec<String> = record
        .input_refs()
        .filter(|(i, _)| matches!(i, babble_rundir::InputRef::ArmState { .. }))
        .map(|(i, _)| i.to_string())
        .collect();
    assert_eq!(arm_inputs, vec!["arm:outlier-cut"]);

    // From stored data it reproduces; a rerun of outlier-cut reruns it as a consumer.
    let before = table_hashes(&run);
    let mut args: Vec<&str> = common::tiny_paper();
    args.extend(["--only", "cma-b"]);
    run_json(&pipeline, &run, &args);
    assert_eq!(table_hashes(&run), before);
    args.truncate(common::tiny_paper().len());
    args.extend(["--from", "outlier-cut"]);
    let r = run_json(&pipeline, &run, &args);
    assert_eq!(status(&r, "cma-b"), "ran");
    assert_eq!(table_hashes(&run), before);
}
