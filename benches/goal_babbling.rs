//! Wall time of stage goal-babbling (20 000 samples, 6 open-loop evaluations of X_C,
//! feedback on X_C and X_S) on the simulated `paper` arm, on one core; target < 10 s.
//! Run: `cargo bench --bench goal_babbling`.

use babble_schemas::summaries::{GoalBabbling, OutlierCut, Summary};
use std::time::Instant;

use babble_runner::{Pipeline, RunOptions, run};

fn main() {
    rayon::ThreadPoolBuilder::new().num_threads(1).build_global().expect("one thread");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("babble-bench-gb-{}", std::process::id()));
    let pipeline = Pipeline::load(&root.join("pipelines/paper.toml"), &[]).expect("pipeline");
    let options = |from: Option<&str>| RunOptions {
        out: dir.clone(),
        from: from.map(String::from),
        quiet: true,
        ..Default::default()
    };
    run(&pipeline, &options(None)).expect("first run");
    let start = Instant::now();
    let report = run(&pipeline, &options(Some("goal-babbling"))).expect("rerun");
    let secs = start.elapsed().as_secs_f64();
    let stage = |name: &str| report.stages.iter().find(|s| s.stage == name).expect("a stage of the paper pipeline");
    let gb = stage("goal-babbling");
    let s = GoalBabbling::from_json(&gb.summary).expect("goal-babbling's summary");
    let cut = OutlierCut::from_json(&stage("outlier-cut").summary).expect("outlier-cut's summary");
    println!(
        "goal-babbling: {:.2} s wall on one core (target < 10 s) for {} arm commands = {:.2} h of robot time; \
         {} prototypes; X_C open loop {:.2} cm -> feedback {:.2} cm; X_S feedback {:.2} cm",
        gb.wall_seconds,
        s.commands,
        s.robot_time_s / 3600.0,
        s.prototypes,
        s.curve.last().expect("a learning curve").mean_m * 100.0,
        s.xc_feedback.mean_m * 100.0,
        cut.xs_feedback.mean_m * 100.0,
    );
    println!("rerun from goal-babbling (it and every stage downstream of it): {secs:.2} s wall");
    let _ = std::fs::remove_dir_all(&dir);
}
