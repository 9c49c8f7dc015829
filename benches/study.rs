//! The study's parallel efficiency on this machine: 8 seeds of the paper pipeline,
//! each first run alone on one thread (`babble run --threads 1`), then all as one
//! `babble study --jobs <cores>`. Efficiency = (sum of the single-run wall times) /
//! (jobs × study wall time); target ≥ 0.8. Also the study process's own peak memory
//! for 2 and for 8 runs: runs stream to disk in their own processes, so it must not
//! grow with the number of runs. Run: `cargo bench --bench study` (BABBLE_STUDY_SEEDS
//! overrides the 8 seeds).

use std::process::Command;
use std::time::Instant;

fn babble(args: &[&str]) -> (f64, serde_json::Value) {
    let root = env!("CARGO_MANIFEST_DIR");
    let start = Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_babble")).current_dir(root).args(args).output().expect("babble runs");
    let wall = start.elapsed().as_secs_f64();
    assert!(o.status.success(), "babble {args:?}:\n{}", String::from_utf8_lossy(&o.stderr));
    (wall, serde_json::from_slice(&o.stdout).unwrap_or(serde_json::Value::Null))
}

fn main() {
    let seeds: u64 = std::env::var("BABBLE_STUDY_SEEDS").ok().and_then(|s| s.parse().ok()).unwrap_or(8);
    let jobs = std::thread::available_parallelism().map_or(1, |n| n.get());
    let dir = std::env::temp_dir().join(format!("babble-bench-study-{}", std::process::id()));
    let mut single = 0.0;
    for seed in 1..=seeds {
        let out = dir.join(format!("single/{seed}")).display().to_string();
        let set = format!("seed={seed}");
        let (wall, _) = babble(&["run", "pipelines/paper.toml", "--out", &out, "--set", &set, "--threads", "1", "-q"]);
        single += wall;
    }
    let study = |n: u64, name: &str| {
        let out = dir.join(name).display().to_string();
        let range = format!("1..{n}");
        let j = jobs.to_string();
        babble(&["study", "pipelines/paper.toml", "--out", &out, "--seeds", &range, "--jobs", &j, "--json"])
    };
    let (wall, report) = study(seeds, "study");
    let (_, small) = study(2, "study-2");
    let efficiency = single / (jobs as f64 * wall);
    let mb = |v: &serde_json::Value| v["peak_rss_bytes"].as_f64().map_or(f64::NAN, |b| b / 1e6);
    println!("study of {seeds} seeds of pipelines/paper.toml, {jobs} jobs:");
    println!("  single runs, one thread each: {single:.2} s in total ({:.2} s per run)", single / seeds as f64);
    println!("  the study: {wall:.2} s wall");
    println!(
        "  parallel efficiency = {single:.2} / ({jobs} × {wall:.2}) = {efficiency:.2} (target ≥ 0.8: {})",
        if efficiency >= 0.8 { "MET" } else { "MISSED" }
    );
    println!(
        "  study process peak RSS: {:.1} MB for 2 runs, {:.1} MB for {seeds} runs (must not grow with the runs: {})",
        mb(&small),
        mb(&report),
        if mb(&report) <= 1.25 * mb(&small) + 5.0 { "MET" } else { "MISSED" }
    );
    let _ = std::fs::remove_dir_all(&dir);
}
