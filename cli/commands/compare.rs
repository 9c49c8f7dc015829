use std::path::PathBuf;

use anyhow::Result;
use babble_study::compare::CompareRequest;
use clap::Args;

/// Judge methods (studies of different pipelines on the simulated arm) on one ground
/// truth of its task space: error with feedback on a common set against the robot
/// commands spent, goal-set precision/recall/F1, and the Fig. 7 result (docs/active.md).
#[derive(Args)]
pub struct CompareArgs {
    /// LABEL=DIR per method: a study directory (its runs/<variant>/<seed>/), a directory
    /// of runs (one variant of a study) or one run. The first method is the reference
    /// whose final error the others must reach.
    #[arg(required = true, value_name = "LABEL=DIR", value_parser = parse_method)]
    methods: Vec<(String, PathBuf)>,
    /// Where the tables, compare.md, compare.json and the figure go.
    #[arg(long, default_value = "runs/compare")]
    out: PathBuf,
    /// Random postures added to the ground truth, on fresh simulated arms.
    #[arg(long, default_value_t = 200_000)]
    postures: usize,
    /// Evaluate each run's model every this many samples.
    #[arg(long, default_value_t = 2000)]
    every: usize,
    /// Seed of the ground truth's postures and of the evaluation arms.
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

fn parse_method(s: &str) -> Result<(String, PathBuf), String> {
    let (label, dir) = s.split_once('=').ok_or_else(|| format!("{s}: give LABEL=DIR, e.g. paper=runs/study-paper"))?;
    if label.is_empty() || dir.is_empty() {
        return Err(format!("{s}: give LABEL=DIR, e.g. paper=runs/study-paper"));
    }
    Ok((label.to_string(), PathBuf::from(dir)))
}

pub fn run(args: CompareArgs) -> Result<()> {
    let mut request = CompareRequest::new(args.methods);
    request.postures = args.postures;
    request.every = args.every;
    request.seed = args.seed;
    let (_, md) = babble_study::run_comparison(&request, &args.out, !args.quiet)?;
    println!("{md}");
    println!("tables, compare.md and compare_curves.png in {}", args.out.display());
    Ok(())
}
