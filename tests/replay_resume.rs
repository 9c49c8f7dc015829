//! Replay and resume of live stages from their MCAP logs, on the simulated arm:
//! a replayed run is bit-identical, a changed stage is stopped at the first command
//! that differs, and an interrupted run — by a dropped connection or by a crash that
//! tore its log at a random byte — resumes to the tables of an uninterrupted run.

use crate::common;

use std::path::Path;

use common::{babble, copy_dir, run_json, stage, status, statuses, table_hashes};
use rand::{RngExt, SeedableRng};

/// The paper pipeline at a tenth of its size: every live stage, a few seconds. CMA-ES
/// runs its goals on independent arms (`parallel_arms`), so the replay of per-stream
/// logs is covered here; the shipped dataset (tests/dataset.rs) replays the default,
/// one continuing arm.
const SMALL: [&str; 14] = [
    "--set",
    "goal-space.n_postures=400",
    "--set",
    "goal-babbling.samples=3000",
    "--set",
    "goal-babbling.eval_every=1500",
    "--set",
    "cma-babbling.n_goals=3",
    "--set",
    "cma-babbling.trials=2",
    "--set",
    "gmm-fit.components_max=3",
    "--set",
    "cma-babbling.parallel_arms=true",
];

fn run(out: &Path, extra: &[&str]) -> serde_json::Value {
    let mut args: Vec<&str> = SMALL.to_vec();
    args.extend_from_slice(extra);
    run_json("pipelines/paper.toml", out, &args)
}

fn run_fails(out: &Path, extra: &[&str]) -> String {
    let out_s = out.display().to_string();
    let mut args = vec!["run", "pipelines/paper.toml", "--out", &out_s, "-q"];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    let o = babble(&args);
    assert!(!o.ok, "expected babble {args:?} to fail");
    assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    o.stderr
}

#[test]
fn replay_resume_and_their_errors() {
    let dir = tempfile::tempdir().unwrap();
    let live = dir.path().join("live");
    run(&live, &[]);
    let reference = table_hashes(&live);
    assert!(live.join("goal-babbling/arm.mcap").exists());
    assert!(live.join("cma-babbling").read_dir().unwrap().flatten().any(|e| {
        let n = e.file_name().to_string_lossy().into_owned();
        n.starts_with("arm-") && n.ends_with(".mcap")
    }));

    // 1. Replay into a fresh directory: every table (provenance included) is identical,
    //    and so is the re-recorded log.
    let replayed = dir.path().join("replayed");
    let source = format!("replay:{}", live.display());
    let report = run(&replayed, &["--arm", &source]);
    assert!(statuses(&report).iter().all(|(_, s)| s == "ran"), "{report}");
    assert_eq!(table_hashes(&replayed), reference);
    assert_eq!(
        std::fs::read(live.join("goal-babbling/arm.mcap")).unwrap(),
        std::fs::read(replayed.join("goal-babbling/arm.mcap")).unwrap()
    );

    // 2. In place, from goal babbling on: the recording is answered from and left as it is.
    let log_before = std::fs::read(replayed.join("goal-babbling/arm.mcap")).unwrap();
    let report = run(&replayed, &["--arm", "replay", "--from", "goal-babbling"]);
    assert_eq!(status(&report, "goal-babbling"), "ran");
    assert_eq!(table_hashes(&replayed), reference);
    assert_eq!(std::fs::read(replayed.join("goal-babbling/arm.mcap")).unwrap(), log_before);

    // A stage that does less than its recording (fewer samples) is stopped too, and an
    // in-place replay that fails leaves the recording intact.
    let e =
        run_fails(&replayed, &["--arm", "replay", "--from", "goal-babbling", "--set", "goal-babbling.samples=2999"]);
    assert!(e.contains("recorded") && e.contains("goal-babbling"), "{e}");
    assert_eq!(std::fs::read(replayed.join("goal-babbling/arm.mcap")).unwrap(), log_before);

    // 3. A changed stage is stopped at the first command that differs, naming both.
    let changed = dir.path().join("changed");
    let e = run_fails(&changed, &["--arm", &source, "--set", "goal-babbling.seed=5"]);
    assert!(e.contains("differs from the recorded one") && e.contains("goal-babbling/arm.mcap"), "{e}");
    assert!(e.contains("the stage sent [") && e.contains("the log has ["), "{e}");

    // 4. A rehearsed disconnection mid goal babbling, then --resume without it.
    let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(7);
    let cut_at: u64 = rng.random_range(100..3000);
    let dropped = dir.path().join("dropped");
    run(&dropped, &["--only", "repeatability"]);
    run(&dropped, &["--only", "goal-space"]);
    let e = run_fails(&dropped, &["--from", "goal-babbling", "--set", &format!("arm.disconnect_after={cut_at}")]);
    assert!(e.contains("rehearsed disconnection"), "{e}");
    assert!(!dropped.join("goal-babbling/stage.json").exists());
    // Resuming on another arm than the prefix was recorded on is refused, before any
    // stage moves the arm (repeatability would rerun on the other arm).
    let first = std::fs::read(dropped.join("repeatability/stage.json")).unwrap();
    let e = run_fails(&dropped, &["--resume", "--set", "arm.preset=stationary"]);
    assert!(e.contains("was recorded on sim:paper") && e.contains("sim:stationary"), "{e}");
    assert_eq!(std::fs::read(dropped.join("repeatability/stage.json")).unwrap(), first, "nothing ran");
    // An empty segment a crash left behind is skipped (and reused).
    std::fs::write(dropped.join("goal-babbling/arm.1.mcap"), b"").unwrap();
    let report = run(&dropped, &["--resume"]);
    assert_eq!(status(&report, "goal-space"), "cached");
    assert_eq!(status(&report, "goal-babbling"), "ran");
    let notes = stage(&report, "goal-babbling")["notes"].to_string();
    assert!(notes.contains(&format!("resumed arm: {cut_at} answered commands")), "{notes}");
    assert!(dropped.join("goal-babbling/arm.1.mcap").exists(), "a new segment");
    assert_eq!(table_hashes(&dropped), reference, "resumed after a dropped connection");

    // The two-segment log replays to the same tables.
    let again = dir.path().join("again");
    run(&again, &["--arm", &format!("replay:{}", dropped.display())]);
    assert_eq!(table_hashes(&again), reference);

    // 5. A crash: the stage's log torn at a random byte and its record gone, as a
    //    killed process leaves them. --resume recovers the complete prefix.
    for trial in 0..2 {
        let crashed = dir.path().join(format!("crashed-{trial}"));
        copy_dir(&live, &crashed);
        let log = crashed.join("goal-babbling/arm.mcap");
        let len = std::fs::metadata(&log).unwrap().len();
        let keep = rng.random_range(64..len);
        std::fs::OpenOptions::new().write(true).open(&log).unwrap().set_len(keep).unwrap();
        for stage in ["goal-babbling", "outlier-cut", "cma-babbling", "gmm-fit", "gmm-evaluate"] {
            std::fs::remove_file(crashed.join(stage).join("stage.json")).unwrap();
        }
        let report = run(&crashed, &["--resume"]);
        let notes = stage(&report, "goal-babbling")["notes"].to_string();
        assert!(notes.contains("the file is incomplete") && notes.contains("recovered"), "{notes}");
        assert_eq!(table_hashes(&crashed), reference, "resumed after a crash at byte {keep} of {len}");
    }

    // 6. Replaying a directory without logs says what to do.
    let empty = dir.path().join("empty");
    std::fs::create_dir_all(empty.join("goal-space")).unwrap();
    let e = run_fails(&dir.path().join("x"), &["--arm", &format!("replay:{}", empty.display())]);
    assert!(e.contains("no arm logs") && e.contains("run this stage on an arm first"), "{e}");
}
