//! The whole paper pipeline on the simulated arm — every stage, figures included —
//! from an empty run directory: wall time on this machine's cores (target < 30 s) and
//! the robot time it stands for (every recorded arm command × the 0.2 s period, as the
//! real arm would take them one after another). Run: `cargo bench --bench paper_pipeline`.

use std::time::Instant;

use babble_runner::{Pipeline, RunOptions, run};

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("babble-bench-paper-{}", std::process::id()));
    let pipeline = Pipeline::load(&root.join("pipelines/paper.toml"), &[]).expect("pipeline");
    let start = Instant::now();
    let report = run(&pipeline, &RunOptions { out: dir.clone(), quiet: true, ..Default::default() }).expect("run");
    let wall = start.elapsed().as_secs_f64();
    let mut commands = 0usize;
    for stage in &report.stages {
        let stage_dir = dir.join(&stage.stage);
        for f in std::fs::read_dir(&stage_dir).into_iter().flatten().flatten() {
            let p = f.path();
            if p.extension().is_some_and(|e| e == "mcap") {
                commands += babble_log::read_recording(&p).expect("a finished log").interactions.len();
            }
        }
    }
    let robot_h = commands as f64 * 0.2 / 3600.0;
    println!("paper pipeline on the simulated arm, {} threads:", rayon::current_num_threads());
    for s in &report.stages {
        println!("  {:<14} {:>6.2} s", s.stage, s.wall_seconds);
    }
    println!(
        "  total {wall:.2} s wall (target < 30 s: {}) for {commands} arm commands = {robot_h:.1} h of robot time \
         at 5 Hz ({:.0}x faster than the robot)",
        if wall < 30.0 { "MET" } else { "MISSED" },
        robot_h * 3600.0 / wall
    );
    let _ = std::fs::remove_dir_all(&dir);
}
