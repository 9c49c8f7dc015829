use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{Result, bail};
use babble_figures::{RunTables, inputs, render_all};
use clap::Args;

/// Draw every paper figure from a run directory's stored tables (PNG and SVG).
#[derive(Args)]
pub struct FiguresArgs {
    /// A run directory (from `babble run`) or a dataset under datasets/.
    run: PathBuf,
    /// Where to write the figures (default: RUN/figures).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Draw KIND's tables from instance NAME (e.g. gmm-fit=gmm-fit-b); by default each
    /// kind's canonical instance, RUN/<kind>/. Repeatable.
    #[arg(long = "instance", value_name = "KIND=NAME", value_parser = parse_instance)]
    instances: Vec<(String, String)>,
}

fn parse_instance(s: &str) -> Result<(String, String)> {
    match s.split_once('=') {
        Some((k, n)) if !k.is_empty() && !n.is_empty() => Ok((k.to_string(), n.to_string())),
        _ => bail!("{s}: give KIND=NAME, e.g. gmm-fit=gmm-fit-b"),
    }
}

/// Refuse a run whose records cannot all be trusted: an edited record, a table changed
/// by hand, or a stage downstream of one that was rerun or killed would put numbers the
/// run never measured beside the paper's ([`babble_rundir::trust`]).
fn trusted(run: &std::path::Path) -> Result<()> {
    let check = babble_rundir::RunDir::new(run).check_run();
    if !check.is_whole() {
        bail!(
            "{}: not every stage's result can be trusted, so nothing is drawn from it:\n{}",
            run.display(),
            check.describe()
        );
    }
    Ok(())
}

pub fn run(args: FiguresArgs) -> Result<()> {
    if !args.run.is_dir() {
        bail!("{}: not a run directory; give the --out of a `babble run`, or a dataset", args.run.display());
    }
    trusted(&args.run)?;
    let instances: BTreeMap<String, String> = args.instances.iter().cloned().collect();
    let tables = RunTables::load(&args.run, &inputs(), &instances).map_err(anyhow::Error::msg)?;
    if tables.is_empty() {
        bail!(
            "{}: no stage tables found (expected <stage>/<table>.parquet); run a pipeline into it first",
            args.run.display()
        );
    }
    // Figures go into the run (its figures/) unless --out names a directory elsewhere,
    // which must be babble's to write.
    let out = match args.out {
        Some(out) if !out.starts_with(&args.run) => {
            babble_rundir::lock::claim(&out)?;
            out
        }
        Some(out) => out,
        None => babble_rundir::RunDir::new(&args.run).figures_dir(),
    };
    let (figures, skipped) = render_all(&tables, &out).map_err(anyhow::Error::msg)?;
    for f in &figures {
        println!("{:<8} {:<24} {}  (+ .svg)  {}", f.paper, f.name, f.png.display(), f.title);
    }
    for (name, why) in &skipped {
        println!("skipped  {name}: {why}");
    }
    Ok(())
}

/// Write the run's report (Markdown and JSON, [`babble_rundir::RunDir::write_report`]): the paper's headline numbers beside the
/// run's, per-goal results, and the figures (drawn into RUN/figures when missing).
#[derive(Args)]
pub struct ReportArgs {
    run: PathBuf,
    /// Report KIND from instance NAME (e.g. gmm-fit=gmm-fit-b). Repeatable.
    #[arg(long = "instance", value_name = "KIND=NAME", value_parser = parse_instance)]
    instances: Vec<(String, String)>,
    /// Print the JSON on stdout too.
    #[arg(long)]
    json: bool,
}

pub fn report(args: ReportArgs) -> Result<()> {
    if !args.run.is_dir() {
        bail!("{}: not a run directory; give the --out of a `babble run`, or a dataset", args.run.display());
    }
    trusted(&args.run)?;
    let instances: BTreeMap<String, String> = args.instances.iter().cloned().collect();
    let tables = RunTables::load(&args.run, &inputs(), &instances).map_err(anyhow::Error::msg)?;
    if tables.is_empty() {
        bail!("{}: no stage tables found; run a pipeline into it first", args.run.display());
    }
    let rundir = babble_rundir::RunDir::new(&args.run);
    let (figures, _) = render_all(&tables, &rundir.figures_dir()).map_err(anyhow::Error::msg)?;
    let report = babble_figures::report::build(&args.run, &tables, &figures, &instances)?;
    let (md, js) = rundir.write_report(&babble_figures::report::markdown(&report), &report)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        for r in &report.rows {
            println!("{:<58} paper {:<16} run {}", r.quantity, r.paper, r.run);
        }
        println!("{}\n{}", md.display(), js.display());
    }
    Ok(())
}
