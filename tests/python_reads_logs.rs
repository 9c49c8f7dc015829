//! The arm logs are readable by the tools roboticists use: Python's `mcap` with
//! `mcap-ros1-support` (installed by `tests/run`) decodes every message with the arm's
//! ROS 1 types, and the counts match the stage.

use crate::common;

use std::process::Command;

#[test]
fn mcap_ros1_support_decodes_the_goal_space_log() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    // A fresh arm: goal-space alone, without the repeatability stage it would continue.
    let args = ["--set", "goal-space.n_postures=300", "--only", "goal-space", "--set", "arm.fresh_per_stage=true"];
    common::run_json("pipelines/paper.toml", &out, &args);
    let python = common::peer_python();
    let o = Command::new(&python).arg(common::root().join("tests/peers/read_log.py")).arg(&out).output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    println!("{stdout}");
    assert!(o.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("arl_hw_msgs/MusculatureCommand"));
}

#[test]
fn logs_of_a_simulated_run_are_byte_identical() {
    let dir = tempfile::tempdir().unwrap();
    let small = ["--set", "goal-space.n_postures=200", "--only", "goal-space", "--set", "arm.fresh_per_stage=true"];
    common::run_json("pipelines/paper.toml", &dir.path().join("a"), &small);
    common::run_json("pipelines/paper.toml", &dir.path().join("b"), &small);
    let read = |run: &str| std::fs::read(dir.path().join(run).join("goal-space/arm.mcap")).unwrap();
    assert_eq!(read("a"), read("b"));
}
