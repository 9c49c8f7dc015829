//! Local online motor babbling on the simulated `paper` arm, end to end, and the
//! `babble cmaes` benchmark entry.

use crate::common;

use common::{babble, run_json, stage, table_hashes};

#[test]
fn cma_babbling_reaches_f_target_and_widens_the_motor_variance() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let report = run_json("pipelines/paper.toml", &out, &["--threads", "2"]);
    let stage = report["stages"].as_array().unwrap().iter().find(|s| s["stage"] == "cma-babbling").unwrap();
    let s = &stage["summary"];
    let (trials, reached) = (s["trials"].as_u64().unwrap(), s["trials_reached_f_target"].as_u64().unwrap());
    let (goals, wider) = (s["goals"].as_u64().unwrap(), s["goals_with_wider_variance"].as_u64().unwrap());
    let wall = stage["wall_seconds"].as_f64().unwrap();
    println!(
        "cma-babbling: {reached}/{trials} trials reach f* = 0.03; Q_cma wider than Q_x̂ on {wider}/{goals} goals; {wall:.2} s"
    );
    assert_eq!((goals, trials), (10, 50));
    assert!(reached * 2 > trials, "f* reached on {reached}/{trials} trials");
    assert!(wider * 2 > goals, "Q_cma wider on {wider}/{goals} goals");
    assert!(wall < 20.0, "{wall} s");

    // Parallel trials are identical to a serial run.
    let serial = dir.path().join("serial");
    run_json("pipelines/paper.toml", &serial, &["--threads", "1"]);
    assert_eq!(table_hashes(&out), table_hashes(&serial));

    // Q_cma holds only postures within r of their goal.
    let (q, _) =
        babble_schemas::read_table(&out.join("cma-babbling/q_cma.parquet"), &babble_schemas::cma_babbling::QCMA)
            .unwrap();
    assert!(q.rows() > 0 && q.get(babble_schemas::cma_babbling::qcma::ERROR).unwrap().iter().all(|e| *e < 0.02));
}

#[test]
fn queries_by_id_and_by_coordinates_and_rejects_unknown_goals() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let small = [
        "--set",
        "goal-babbling.samples=4000",
        "--set",
        "goal-babbling.eval_every=4000",
        "--set",
        "cma-babbling.trials=2",
        "--set",
        "cma-babbling.max_generations=20",
    ];
    let first = run_json("pipelines/paper.toml", &out, &small);
    let xs = stage(&first, "outlier-cut")["summary"]["goals_xs"].as_u64().unwrap();
    assert!(xs > 2);
    let (g, _) =
        babble_schemas::read_table(&out.join("outlier-cut/goals.parquet"), &babble_schemas::outlier_cut::XS).unwrap();
    let id = g.get(babble_schemas::outlier_cut::xs::GOAL).unwrap()[1];
    let mut args = small.to_vec();
    let goals = format!("cma-babbling.goals=[{id}]");
    let positions = "cma-babbling.positions=[[0.15, -0.2, -0.22]]".to_string();
    args.extend(["--set", goals.as_str(), "--set", positions.as_str()]);
    let r = run_json("pipelines/paper.toml", &out, &args);
    let per_goal = stage(&r, "cma-babbling")["summary"]["per_goal"].as_array().unwrap().clone();
    assert_eq!(per_goal.len(), 2);
    assert_eq!(per_goal[0]["goal"], id);
    assert_eq!(per_goal[1]["goal"], u32::MAX);

    let out_s = out.display().to_string();
    let o = babble(&["run", "pipelines/paper.toml", "--out", &out_s, "--set", "cma-babbling.goals=[100000]"]);
    assert!(!o.ok && o.stderr.contains("goal 100000 is not in X_S"), "{}", o.stderr);
}

#[test]
fn the_cmaes_benchmark_entry_prints_json() {
    let o = babble(&["cmaes", "--function", "rosen", "--dim", "10", "--seed", "3", "--ftarget", "1e-8"]);
    assert!(o.ok, "{}", o.stderr);
    let r: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(r["stop"], "ftarget");
    assert!(r["best_f"].as_f64().unwrap() < 1e-8);
    assert!(r["evaluations"].as_u64().unwrap() > 1000);
    let o = babble(&["cmaes", "--function", "sphere", "--dim", "24", "--bounds", "0,0.4", "--x0", "0.3"]);
    assert!(o.ok, "{}", o.stderr);
    let o = babble(&["cmaes", "--function", "spere", "--dim", "3"]);
    assert!(!o.ok && o.stderr.contains("valid: sphere, elli"), "{}", o.stderr);
    let o = babble(&["cmaes", "--function", "sphere", "--dim", "3", "--sigma0", "-1"]);
    assert!(!o.ok && o.stderr.contains("sigma0"), "{}", o.stderr);
}
