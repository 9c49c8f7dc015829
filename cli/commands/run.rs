use std::path::PathBuf;

use anyhow::{Context, Result};
use babble_runner::{Pipeline, RunOptions};
use clap::Args;

#[derive(Args)]
pub struct RunArgs {
    /// Pipeline: a file (pipelines/paper.toml) or a shipped pipeline by name (`paper`;
    /// `babble pipelines` lists them).
    pipeline: PathBuf,
    /// Run directory: each instance's tables land in OUT/<instance>/.
    #[arg(long, default_value = "runs/paper")]
    out: PathBuf,
    /// Rerun STAGE (an instance name) and everything downstream of it; the others are taken from OUT as stored.
    #[arg(long, value_name = "STAGE", conflicts_with = "only")]
    from: Option<String>,
    /// Rerun only STAGE, from the tables stored in OUT.
    #[arg(long, value_name = "STAGE")]
    only: Option<String>,
    /// Override a parameter: stage.key=value (also arm.key=value, seed=value; arm=PIPELINE
    /// takes that pipeline's whole [arm]). Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Which arm live stages talk to: a plant name (`sim`, `planar`) overrides the
    /// pipeline's [arm] plant; `replay` answers them from the logs recorded in OUT,
    /// `replay:DIR` from those of another run directory (no robot needed).
    #[arg(long, value_name = "ARM")]
    arm: Option<String>,
    /// Continue interrupted live stages: replay their recorded logs, then go on on the
    /// arm, appending a new log segment. Finished stages are kept as they are.
    #[arg(long, conflicts_with_all = ["from", "only"])]
    resume: bool,
    /// With --from/--only: keep a stage whose stored result has the same cache key
    /// (configuration, inputs, seed, arm, code) instead of forcing it to rerun.
    #[arg(long)]
    reuse_matching: bool,
    /// Start from a stored run or dataset: its tables, records and logs are copied into
    /// OUT (nothing already in OUT is overwritten), so e.g. `--data datasets/sim-paper-small
    /// --from gmm-fit` reruns the analysis on shipped data without any live stage.
    #[arg(long, value_name = "DIR")]
    data: Option<PathBuf>,
    /// Worker threads for parallel stages (default: all cores). Results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// No progress bars, no per-stage lines.
    #[arg(long, short)]
    quiet: bool,
    /// Print the run report as JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(args: RunArgs) -> Result<()> {
    if let Some(n) = args.threads {
        rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build_global().context("setting up the thread pool")?;
    }
    let mut sets = args.sets.clone();
    let replay = match args.arm.as_deref() {
        None => None,
        Some("replay") => Some(args.out.clone()),
        Some(a) if a.starts_with("replay:") => Some(PathBuf::from(&a["replay:".len()..])),
        Some(plant) => {
            sets.insert(0, format!("arm.plant={plant}"));
            None
        }
    };
    if replay.is_some() && args.resume {
        anyhow::bail!("--arm replay and --resume exclude each other: a replay never talks to an arm");
    }
    let pipeline = Pipeline::load(&args.pipeline, &sets)?;
    if let Some(data) = &args.data {
        // Under the run directory's lock, as the run itself (which takes it again).
        let _lock = babble_runner::RunLock::acquire(&args.out, &[])?;
        seed_from(data, &args.out)?;
    }
    let options = RunOptions {
        out: args.out.clone(),
        from: args.from,
        only: args.only,
        quiet: args.quiet || args.json,
        replay,
        resume: args.resume,
        reuse_matching: args.reuse_matching,
    };
    let report = babble_runner::run(&pipeline, &options)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else if !args.quiet {
        for s in &report.stages {
            println!("{:<14} {:<7} {:>7.2} s   {}", s.stage, s.status, s.wall_seconds, headline(&s.summary));

            for table in s.outputs.keys() {
                println!("{:<14}   {}", "", args.out.join(&s.stage).join(format!("{table}.parquet")).display());
            }
        }
        for flag in &report.flags {
            println!("flagged: {flag}");
        }
    }
    Ok(())
}

/// Copy DATA's stage directories into OUT, keeping whatever OUT already has.
fn seed_from(data: &std::path::Path, out: &std::path::Path) -> Result<()> {
    if !data.is_dir() {
        anyhow::bail!("--data {}: not a directory; give a run directory or a dataset under datasets/", data.display());
    }
    let mut copied = 0;
    for stage in std::fs::read_dir(data).with_context(|| format!("--data {}", data.display()))?.flatten() {
        if !stage.path().is_dir() {
            continue;
        }
        let target = out.join(stage.file_name());
        std::fs::create_dir_all(&target).with_context(|| format!("{}", target.display()))?;
        for f in std::fs::read_dir(stage.path())?.flatten() {
            let to = target.join(f.file_name());
            if f.path().is_file() && !to.exists() {
                std::fs::copy(f.path(), &to)
                    .with_context(|| format!("copying {} to {}", f.path().display(), to.display()))?;
                copied += 1;
            }
        }
    }
    if copied == 0 && !out.exists() {
        anyhow::bail!("--data {}: no stage directories in it", data.display());
    }
    Ok(())
}

/// The stage's headline numbers on one line: numbers as they are, nested objects with
/// dotted keys, arrays of objects as lists per key (the error curve); per-item detail
/// (`per_goal`, `fits`) stays in the JSON report and the tables.
fn headline(summary: &serde_json::Value) -> String {
    fn num(v: &serde_json::Value) -> Option<String> {
        match v.as_f64() {
            Some(f) if v.is_f64() => Some(format!("{f:.4}")),
            Some(_) => Some(v.to_string()),
            None => None,
        }
    }
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
        match v {
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    if k == "per_goal" || k == "fits" {
                        continue;
                    }
                    let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                    walk(&key, v, out);
                }
            }
            serde_json::Value::Array(items) if items.iter().all(|i| i.is_object()) && !items.is_empty() => {
                let keys: Vec<String> = items[0].as_object().map(|m| m.keys().cloned().collect()).unwrap_or_default();
                for k in keys {
                    let vals: Vec<String> = items.iter().filter_map(|i| num(&i[&k])).collect();
                    if vals.len() == items.len() {
                        out.push(format!("{prefix}.{k}=[{}]", vals.join(", ")));
                    }
                }
            }
            other => {
                if let Some(n) = num(other) {
                    out.push(format!("{prefix}={n}"));
                }
            }
        }
    }
    let mut out = Vec::new();
    walk("", summary, &mut out);
    out.join("  ")
}
