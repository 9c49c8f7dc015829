use std::path::PathBuf;

use anyhow::Result;
use babble_study::compare::CompareRequest;
use clap::Args;

/// Judge methods (studies of different pipelines on one simulated arm) on one ground
/// truth of its task space that none of them decides: error with feedback on it (and
/// on its interior) against the robot commands spent, goal-set precision/recall/F1, the
/// Fig. 7 result, and every pair of methods paired by seed (docs/active.md).
#[derive(Args)]
pub struct CompareArgs {
    /// LABEL=DIR per method: a study directory (its runs/<variant>/<seed>/), a directory
    /// of runs (one variant of a study) or one run. The first method is the reference
    /// whose final error the others must reach.
    #[arg(required_unless_present = "merge", value_name = "LABEL=DIR", value_parser = parse_method)]
    methods: Vec<(String, PathBuf)>,
    /// Instead of methods: a comparison `babble compare --out` wrote, once per part, to
    /// merge into one (parts of other runs, say seeds compared on different machines,
    /// all on the --truth given and with the same settings). The merged tables are
    /// those of comparing every part's runs at once.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["methods", "every", "seed"], requires = "truth")]
    merge: Vec<PathBuf>,
    /// Where the tables, compare.md, compare.json and the figure go.
    #[arg(long, default_value = "runs/compare")]
    out: PathBuf,
    /// The ground truth (a directory `babble truth` wrote); without it one is built in
    /// place from --reaches. Either way no compared run enters it.
    #[arg(long, value_name = "DIR")]
    truth: Option<PathBuf>,
    /// Reaches of the truth built in place (without --truth).
    #[arg(long, default_value_t = 200_000, conflicts_with = "truth")]
    reaches: u64,
    /// Evaluate each run's model every this many samples.
    #[arg(long, default_value_t = 500)]
    every: usize,
    /// Seed of the evaluation arms (and of a truth built in place).
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

fn parse_method(s: &str) -> Result<(String, PathBuf)> {
    match s.split_once('=') {
        Some((label, dir)) if !label.is_empty() && !dir.is_empty() => Ok((label.to_string(), PathBuf::from(dir))),
        _ => anyhow::bail!("{s}: give LABEL=DIR, e.g. paper=runs/study-paper"),
    }
}

pub fn run(args: CompareArgs) -> Result<()> {
    if !args.merge.is_empty() {
        let truth = args.truth.as_deref().expect("clap requires --truth with --merge");
        let (c, md) = babble_study::merge_comparisons(&args.merge, truth, &args.out)?;
        println!("{md}");
        println!("{} runs of {} parts merged into {}", c.runs.len(), args.merge.len(), args.out.display());
        return Ok(());
    }
    let mut request = CompareRequest::new(args.methods);
    request.truth = args.truth;
    request.reaches = args.reaches;
    request.every = args.every;
    request.seed = args.seed;
    let (_, md) = babble_study::run_comparison(&request, &args.out, !args.quiet)?;
    println!("{md}");
    println!("tables, compare.md and compare_curves.png in {}", args.out.display());
    Ok(())
}

/// Build a ground truth of a simulated arm's task space that no learner decides.
#[derive(Args)]
pub struct TruthArgs {
    /// The built-in simulated arm's preset.
    #[arg(long, default_value = "paper", conflicts_with = "pipeline")]
    preset: String,
    /// The arm a pipeline's [arm] describes (any simulated plant, e.g. a MuJoCo model,
    /// pipelines/myoarm.toml): its grid, tolerance and walk step follow the arm's scale
    /// and range as the pipeline's own settings do (docs/active.md, "Another arm").
    #[arg(long, value_name = "PIPELINE")]
    pipeline: Option<PathBuf>,
    /// Overrides of the pipeline, as `babble run --set`.
    #[arg(long = "set", value_name = "KEY=VALUE", requires = "pipeline")]
    sets: Vec<String>,
    /// Reaches of the exploration (each a posture, via-points included).
    #[arg(long, default_value_t = 2_000_000)]
    reaches: u64,
    /// Seed of the exploration.
    #[arg(long, default_value_t = 2026)]
    seed: u64,
    /// Where `points.parquet` and `convergence.parquet` go.
    #[arg(long)]
    out: PathBuf,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

pub fn truth(args: TruthArgs) -> Result<()> {
    let mut request = match &args.pipeline {
        Some(path) => {
            let arm = babble_runner::Pipeline::load_arm(path, &args.sets)?;
            babble_study::truth::TruthRequest::on_arm(arm, args.reaches)?
        }
        None => babble_study::truth::TruthRequest::new(&args.preset, args.reaches),
    };
    request.seed = args.seed;
    let truth = babble_study::truth::build(&request, !args.quiet)?;
    truth.write(&args.out)?;
    let interior = truth.interior.iter().filter(|b| **b).count();
    let r = &truth.request;
    println!(
        "{} points ({interior} interior) of `{}`, on a {:.4} m grid within {:.4} m of a hand position, in {}",
        truth.points.len(),
        r.arm_label(),
        r.spacing,
        r.tolerance,
        args.out.display()
    );
    println!("| reaches | points | added | interior |\n|---|---|---|---|");
    let mut before = 0;
    for (reaches, points, interior) in &truth.convergence {
        println!("| {reaches} | {points} | {} | {interior} |", points - before);
        before = *points;
    }
    Ok(())
}
