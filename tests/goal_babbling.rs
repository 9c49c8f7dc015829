//! Goal babbling and the outlier cut on the simulated `paper` arm: the paper's
//! relations (not its exact numbers), and reruns from stored tables.

use crate::common;

use common::{run_json, status, statuses, table_hashes};

fn summary<'a>(report: &'a serde_json::Value, stage: &str) -> &'a serde_json::Value {
    &report["stages"].as_array().unwrap().iter().find(|s| s["stage"] == stage).unwrap()["summary"]
}

#[test]
fn the_paper_relations_hold_on_the_simulated_arm() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let report = run_json("pipelines/paper.toml", &out, &[]);
    let gb = summary(&report, "goal-babbling");
    let cut = summary(&report, "outlier-cut");
    let curve: Vec<f64> = gb["curve"].as_array().unwrap().iter().map(|c| c["mean_m"].as_f64().unwrap()).collect();
    let (xc, xs) = (gb["goals_xc"].as_u64().unwrap(), cut["goals_xs"].as_u64().unwrap());
    let xc_fb = gb["xc_feedback"]["mean_m"].as_f64().unwrap();
    let xs_fb = cut["xs_feedback"]["mean_m"].as_f64().unwrap();
    let xs_open = cut["xs_open_loop"]["mean_m"].as_f64().unwrap();
    let robot_h = gb["robot_time_s"].as_f64().unwrap() / 3600.0;
    println!("|X_C| = {xc}, |X_S| = {xs} (paper: 179, 94)");
    println!(
        "open-loop error on X_C by checkpoint (cm): {:?}",
        curve.iter().map(|e| (e * 1000.0).round() / 10.0).collect::<Vec<_>>()
    );
    println!(
        "with feedback: X_C {:.2} cm, X_S {:.2} cm (paper: 3.4, its Fig. 4 caption 3.5; 1.8); robot time {robot_h:.2} h",
        xc_fb * 100.0,
        xs_fb * 100.0
    );

    // The error curve decreases: every checkpoint after the first 4000 samples is
    // far below the untrained model, and the last is below the first checkpoint.
    assert_eq!(curve.len(), 6, "checkpoints 0, 4000, …, 20000");
    assert!(curve[1] < 0.6 * curve[0], "{curve:?}");
    assert!(curve[5] < curve[1], "{curve:?}");
    // The cut removes a large share of X_C (paper: about half).
    assert_eq!(cut["goals_xc"], gb["goals_xc"]);
    let removed = 1.0 - xs as f64 / xc as f64;
    assert!((0.25..=0.75).contains(&removed), "removed share {removed}");
    // X_S with feedback beats X_C with feedback, within a small multiple of D ≈ 1.2 cm.
    assert!(xs_fb < xc_fb, "X_S {xs_fb} vs X_C {xc_fb}");
    assert!(xs_fb < 3.0 * 0.012, "X_S error {xs_fb} m is not within 3 D");
    // The feedback controller improves on the open-loop model where goals are reachable.
    assert!(xs_fb < xs_open, "X_S with feedback {xs_fb} m vs open loop {xs_open} m");
    // Robot time is accounted (20 000 samples at 5 Hz is 1.1 h before evaluation moves).
    assert!(robot_h > 20_000.0 * 0.2 / 3600.0 && robot_h < 3.0, "{robot_h} h");
}

#[test]
fn outlier_cut_alone_reproduces_xs_bit_identically() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let small = [
        "--set",
        "goal-babbling.samples=3000",
        "--set",
        "goal-babbling.eval_every=1500",
        "--set",
        "cma-babbling.trials=1",
    ];
    run_json("pipelines/paper.toml", &out, &small);
    let before = table_hashes(&out);
    let mut args = small.to_vec();
    args.extend(["--from", "outlier-cut"]);
    let r = run_json("pipelines/paper.toml", &out, &args);
    let st = statuses(&r);
    assert_eq!(
        st[..4],
        [
            ("repeatability".into(), "kept".into()),
            ("goal-space".into(), "kept".into()),
            ("goal-babbling".into(), "kept".into()),
            ("outlier-cut".into(), "ran".into())
        ]
    );
    assert!(st[4..].iter().all(|(_, s)| s == "ran"), "everything after the cut reruns: {st:?}");
    assert_eq!(table_hashes(&out), before);
    // Goal babbling rerun from the stored goal space is deterministic too.
    args.truncate(small.len());
    args.extend(["--from", "goal-babbling"]);
    run_json("pipelines/paper.toml", &out, &args);
    assert_eq!(table_hashes(&out), before);
    // A changed goal-babbling parameter reruns it and what follows, not the goal space.
    let r = run_json(
        "pipelines/paper.toml",
        &out,
        &[
            "--set",
            "goal-babbling.samples=2000",
            "--set",
            "goal-babbling.eval_every=1000",
            "--set",
            "cma-babbling.trials=1",
        ],
    );
    let st = statuses(&r);
    assert_eq!(status(&r, "goal-space"), "cached");
    let after: Vec<_> = st.iter().skip_while(|(n, _)| n != "goal-babbling").collect();
    assert!(after.iter().all(|(_, s)| s == "ran"), "{st:?}");
}
