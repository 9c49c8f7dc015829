//! A study's throughput and parallel efficiency on this machine: 8 seeds of the paper
//! pipeline. Each seed is first run alone on one thread (`babble run --threads 1`), its
//! wall and CPU time taken, and one seed alone with every core (`babble run`); then the
//! whole study runs once with the default `--jobs` and once for every other distinct
//! `--jobs` in {1, cores/2, cores} (each run gets cores/jobs threads, and keeps its arm
//! log's writer thread besides).
//!
//! Throughput = runs per minute of study wall time, beside one run at a time with every
//! core; the default `--jobs` must be within 5 % of the best measured. Efficiency =
//! (CPU time of the single runs, log threads counted) / (cores × study wall time at
//! `--jobs cores`), target ≥ 0.8: a one-thread run keeps more than one core busy (its
//! log writer), so its wall time alone undercounts its work; that figure is printed too.
//! Also the study process's own peak memory for 2 and for 8 runs: runs stream to disk in
//! their own processes, so it must not grow with the number of runs.
//! Run: `cargo bench --bench study` (BABBLE_STUDY_SEEDS overrides the 8 seeds).

use std::process::Command;
use std::time::Instant;

#[path = "results.rs"]
mod results;

fn babble(args: &[&str]) -> (f64, serde_json::Value) {
    let root = env!("CARGO_MANIFEST_DIR");
    let start = Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_babble")).current_dir(root).args(args).output().expect("babble runs");
    let wall = start.elapsed().as_secs_f64();
    assert!(o.status.success(), "babble {args:?}:\n{}", String::from_utf8_lossy(&o.stderr));
    (wall, serde_json::from_slice(&o.stdout).unwrap_or(serde_json::Value::Null))
}

/// CPU seconds (user + system) of every finished child process so far.
fn children_cpu() -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let rc = unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage) };
    assert_eq!(rc, 0, "getrusage(RUSAGE_CHILDREN)");
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    secs(usage.ru_utime) + secs(usage.ru_stime)
}

fn main() {
    let seeds: u64 = std::env::var("BABBLE_STUDY_SEEDS").ok().and_then(|s| s.parse().ok()).unwrap_or(8);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let dir = std::env::temp_dir().join(format!("babble-bench-study-{}", std::process::id()));
    let mut single = 0.0;
    let cpu_before = children_cpu();
    for seed in 1..=seeds {
        let out = dir.join(format!("single/{seed}")).display().to_string();
        let set = format!("seed={seed}");
        let (wall, _) = babble(&["run", "pipelines/paper.toml", "--out", &out, "--set", &set, "--threads", "1", "-q"]);
        single += wall;
    }
    let single_cpu = children_cpu() - cpu_before;
    let alone = dir.join("alone").display().to_string();
    let (alone_wall, _) = babble(&["run", "pipelines/paper.toml", "--out", &alone, "--set", "seed=1", "-q"]);
    let study = |n: u64, name: &str, jobs: Option<usize>| {
        let out = dir.join(name).display().to_string();
        let range = format!("1..{n}");
        let mut args = vec!["study", "pipelines/paper.toml", "--out", &out, "--seeds", &range, "--json"];
        let j = jobs.map(|j| j.to_string());
        if let Some(j) = &j {
            args.extend(["--jobs", j]);
        }
        babble(&args)
    };
    // The default first: its --jobs (from the report) is not run twice.
    let (default_wall, default_report) = study(seeds, "study-default", None);
    let default_jobs = default_report["jobs"].as_u64().map(|j| j as usize);
    let mut tried: Vec<usize> = vec![1, (cores / 2).max(1), cores];
    tried.dedup();
    println!("study of {seeds} seeds of pipelines/paper.toml on {cores} cores:");
    println!(
        "  single runs, one thread each: {single:.2} s wall, {single_cpu:.2} s CPU in total ({:.2} s per run, {:.2} cores busy)",
        single / seeds as f64,
        single_cpu / single
    );
    println!(
        "  one run alone with every core: {alone_wall:.2} s wall, {:.1} runs/min one after another",
        60.0 / alone_wall
    );
    let per_minute = |wall: f64| seeds as f64 * 60.0 / wall;
    let mut best = (0, 0.0);
    let mut by_jobs = Vec::new();
    let mut at_cores = (f64::NAN, serde_json::Value::Null);
    for &jobs in &tried {
        let (wall, report) = if Some(jobs) == default_jobs {
            (default_wall, default_report.clone())
        } else {
            study(seeds, &format!("study-{jobs}"), Some(jobs))
        };
        let rate = per_minute(wall);
        let default = if Some(jobs) == default_jobs { ", the default" } else { "" };
        println!(
            "  --jobs {jobs} ({} threads per run{default}): {wall:.2} s wall, {rate:.1} runs/min ({:.2}× one run at a time)",
            (cores / jobs).max(1),
            rate * alone_wall / 60.0
        );
        by_jobs.push(serde_json::json!({ "jobs": jobs, "wall_s": wall, "runs_per_min": rate }));
        if rate > best.1 {
            best = (jobs, rate);
        }
        if jobs == cores {
            at_cores = (wall, report);
        }
    }
    let (wall, report) = at_cores;
    let default_rate = per_minute(default_wall);
    println!(
        "  default --jobs {}: {default_rate:.1} runs/min; best measured --jobs {}: {:.1} runs/min (default within 5 %: {})",
        default_jobs.map_or("?".to_string(), |j| j.to_string()),
        best.0,
        best.1,
        if default_rate >= 0.95 * best.1 { "MET" } else { "MISSED" }
    );
    let efficiency = single_cpu / (cores as f64 * wall);
    println!(
        "  parallel efficiency at --jobs {cores} = {single_cpu:.2} s CPU / ({cores} × {wall:.2}) = {efficiency:.2} (target ≥ 0.8: {}); by wall time alone {:.2}",
        if efficiency >= 0.8 { "MET" } else { "MISSED" },
        single / (cores as f64 * wall)
    );
    let (_, small) = study(2, "study-2", Some(cores));
    let mb = |v: &serde_json::Value| v["peak_rss_bytes"].as_f64().map_or(f64::NAN, |b| b / 1e6);
    println!(
        "  study process peak RSS: {:.1} MB for 2 runs, {:.1} MB for {seeds} runs (must not grow with the runs: {})",
        mb(&small),
        mb(&report),
        if mb(&report) <= 1.25 * mb(&small) + 5.0 { "MET" } else { "MISSED" }
    );
    results::record(
        "study",
        serde_json::json!({
            "seeds": seeds, "cores": cores, "single_wall_s": single, "single_cpu_s": single_cpu,
            "alone_wall_s": alone_wall, "default_jobs": default_jobs, "by_jobs": by_jobs,
            "efficiency": efficiency, "efficiency_by_wall": single / (cores as f64 * wall),
            "peak_rss_mb_2": mb(&small), "peak_rss_mb_all": mb(&report),
        }),
    );
    let _ = std::fs::remove_dir_all(&dir);
}
