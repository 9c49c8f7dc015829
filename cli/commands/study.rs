use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use babble_study::{Exec, Keep, Request, Shard, parse_seeds, parse_variant, parse_vary};
use clap::Args;

#[derive(Args)]
pub struct StudyArgs {
    /// Pipeline: a file (pipelines/paper.toml) or a shipped one by name (`paper`); not
    /// needed with --collect.
    #[arg(required_unless_present = "collect")]
    pipeline: Option<PathBuf>,
    /// Study directory: runs in OUT/runs/<variant>/<seed>/, tables and report in OUT.
    #[arg(long, default_value = "runs/study")]
    out: PathBuf,
    /// Seeds: A..B (inclusive), a list 1,2,5, or both (1..4,9). Default: the pipeline's seed.
    #[arg(long)]
    seeds: Option<String>,
    /// Vary a setting over values: KEY=V1,V2,… (keys as for --set). Repeatable: the
    /// study runs every combination.
    #[arg(long = "vary", value_name = "KEY=V1,V2")]
    vary: Vec<String>,
    /// One variant setting several keys: KEY=V;KEY=V… (`base`: the pipeline as it is).
    /// Repeatable: each is one variant (crossed with --vary), e.g. for an ablation
    /// that switches one setting at a time.
    #[arg(long = "variant", value_name = "KEY=V;KEY=V")]
    variants: Vec<String>,
    /// A fixed override for every run: KEY=VALUE, as `babble run --set`. Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Start every run from a stored run or dataset (see `babble run --data`).
    #[arg(long, value_name = "DIR")]
    data: Option<PathBuf>,
    /// Rerun STAGE and what is downstream of it in every run; the rest as stored.
    #[arg(long, value_name = "STAGE", conflicts_with = "only")]
    from: Option<String>,
    /// Rerun only STAGE in every run, from stored tables.
    #[arg(long, value_name = "STAGE")]
    only: Option<String>,
    /// Runs at a time (default: the machine's cores, each run on cores/jobs threads: the
    /// best throughput `cargo bench --bench study` measures, docs/study.md). Tables do
    /// not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
    /// Run only the K-th of N slices of the study (K = 1..N), e.g. from a Slurm array
    /// job; then `babble study --collect OUT` once all have finished.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// What each finished run keeps: `all`; `tables` (its tables and records, without
    /// the arm logs, the figures' images and Q_cma, which is rebuilt from the evaluations
    /// it is a subset of: a third of a paper run's bytes); or `facts` (its records and
    /// only the tables --collect reads, a few hundred kB: a finished study to carry to
    /// another machine; a run kept so is not rerun by the study). On the simulated arm the
    /// run's seed regenerates what went, bit for bit, so both are refused for a real arm;
    /// the run's record of dropped files says how each comes back. With --collect, the
    /// study's finished runs are trimmed so first (a study kept whole, archived).
    #[arg(long, value_name = "all|tables|facts", default_value = "all")]
    keep: String,
    /// Build the tables, report and figures from the runs in DIR; fails, naming them,
    /// when planned runs are missing (see --partial).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["seeds", "vary", "variants", "sets", "data", "from", "only", "shard"])]
    collect: Option<PathBuf>,
    /// With --collect: collect the runs that are there even when others are missing
    /// (the report names them).
    #[arg(long, requires = "collect")]
    partial: bool,
    /// No progress bar, no summary lines.
    #[arg(long, short)]
    quiet: bool,
    /// Print the study report as JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(args: StudyArgs) -> Result<()> {
    let started = std::time::Instant::now();
    if let Some(dir) = &args.collect {
        let babble = std::env::current_exe().context("finding the babble executable the trimmed runs name")?;
        let report = babble_study::collect(dir, args.partial, Keep::parse(&args.keep)?, &babble)?;
        return print(&report, &[], &args, dir, started, None);
    }
    let pipeline = args.pipeline.clone().expect("clap requires it without --collect");
    let request = Request {
        pipeline,
        seeds: args.seeds.as_deref().map(parse_seeds).transpose()?,
        vary: args.vary.iter().map(|v| parse_vary(v)).collect::<Result<_, _>>()?,
        variants: args.variants.iter().map(|v| parse_variant(v)).collect::<Result<_, _>>()?,
        sets: args.sets.clone(),
        data: args.data.clone(),
        from: args.from.clone(),
        only: args.only.clone(),
    };
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = args.jobs.unwrap_or(cores);
    if jobs == 0 {
        bail!("--jobs 0: give at least 1");
    }
    let exec = Exec {
        babble: std::env::current_exe().context("finding the babble executable to start runs with")?,
        jobs,
        threads: (cores / jobs).max(1),
        quiet: args.quiet || args.json,
        keep: Keep::parse(&args.keep)?,
    };
    let outcome = babble_study::run(&request, &args.out, shard, &exec)?;
    for n in &outcome.notes {
        eprintln!("study: {n}");
    }
    let failed: Vec<String> = outcome
        .runs
        .iter()
        .filter(|r| r.status == "failed")
        .map(|r| format!("{}/{}: {}", r.variant, r.seed, r.error))
        .collect();
    match &outcome.report {
        Some(report) => print(report, &outcome.runs, &args, &args.out, started, Some((jobs, exec.threads)))?,
        None if !args.quiet => {
            let ran = outcome.runs.iter().filter(|r| r.status == "ran").count();
            let cached = outcome.runs.iter().filter(|r| r.status != "ran" && r.status != "failed").count();
            println!(
                "shard {}: {} runs ({ran} ran, {cached} cached or kept, {} failed); collect with `babble study --collect {}`",
                args.shard.as_deref().unwrap_or_default(),
                outcome.runs.len(),
                failed.len(),
                args.out.display()
            );
        }
        None => {}
    }
    if !failed.is_empty() {
        bail!(
            "{} of {} runs failed (rerun the study to retry them):\n  {}",
            failed.len(),
            outcome.runs.len(),
            failed.join("\n  ")
        );
    }
    Ok(())
}

fn print(
    report: &babble_study::StudyReport,
    runs: &[babble_study::RunOutcome],
    args: &StudyArgs,
    dir: &std::path::Path,
    started: std::time::Instant,
    jobs_threads: Option<(usize, usize)>,
) -> Result<()> {
    if args.json {
        let value = serde_json::json!({
            "report": report,
            "runs": runs,
            "jobs": jobs_threads.map(|j| j.0),
            "threads": jobs_threads.map(|j| j.1),
            "wall_seconds": started.elapsed().as_secs_f64(),
            "peak_rss_bytes": peak_rss_bytes(),
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    if args.quiet {
        return Ok(());
    }
    let ran = runs.iter().filter(|r| r.status == "ran").count();
    let cached = runs.iter().filter(|r| r.status == "cached").count();
    let kept = runs.iter().filter(|r| r.status == "kept").count();
    if !runs.is_empty() {
        let kept = if kept > 0 { format!(", {kept} kept as facts") } else { String::new() };
        println!(
            "study: {} runs ({ran} ran, {cached} cached{kept}) in {:.1} s",
            runs.len(),
            started.elapsed().as_secs_f64()
        );
    }
    for m in &report.missing {
        println!("missing  {m}");
    }
    for v in &report.variants {
        let holds: Vec<String> =
            v.claims.iter().filter(|c| c.of > 0).map(|c| format!("{}={}/{}", c.id, c.holds, c.of)).collect();
        println!("{:<24} n={:<3} {}", v.variant, v.runs, holds.join("  "));
    }
    for f in ["study.md", "study.json", "study.parquet", "study_goals.parquet"] {
        println!("{}", dir.join(f).display());
    }
    Ok(())
}

/// The study process's own peak resident memory (Linux: VmHWM), not its runs'.
fn peak_rss_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
