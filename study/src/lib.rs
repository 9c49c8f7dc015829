//! # babble-study: one pipeline over many seeds and settings
//!
//! A study is the grid of variants (every combination of the `--vary` values) times
//! the seeds. Each (variant, seed) is an ordinary run directory
//! `DIR/runs/<variant>/<seed>/`, made by an ordinary `babble run` with the same
//! settings, so it is cached like any run and an interrupted study continues where it
//! stopped. Runs go in parallel, `jobs` at a time, or as deterministic shards on a
//! cluster (`--shard K/N`, then `--collect`). Collecting reads every finished run back
//! into `study.parquet` (a row per run, every summary scalar a column) and
//! `study_goals.parquet` (a row per run, goal and data set), checks the paper's claims
//! on each run, and writes `study.md`/`study.json` with hold-rates, Wilson intervals,
//! medians and quartiles, and strip plots of the headline numbers.

pub mod claims;
mod collect;
pub mod compare;
mod compare_report;
mod exec;
mod figures;
pub mod plan;
pub mod report;
pub mod statistics;
pub mod stats;
mod tables;
pub mod truth;

use std::path::{Path, PathBuf};

pub use collect::{GoalFacts, Missing, RunFacts};
pub use exec::{Exec, Keep, RunOutcome};
pub use plan::{Plan, PlannedRun, Request, Settings, Shard, parse_seeds, parse_variant, parse_vary};
pub use report::StudyReport;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum StudyError {
    /// The study asked for is not one (seeds, `--vary`, `--shard`, flags).
    #[error("{0}")]
    Request(String),
    #[error("{0}")]
    Pipeline(#[source] babble_runner::RunError),
    #[error("{path}: {message}")]
    Io { path: String, message: String },
    /// A finished run's tables cannot be read back.
    #[error("{0}")]
    Run(String),
    #[error("{dir}: no finished run of its plan ({planned} planned); run the study first")]
    NoRuns { dir: String, planned: usize },
    #[error(transparent)]
    Figures(#[from] babble_plot::PlotError),
    /// A run of the study could not be started, finished or trimmed.
    #[error("{0}")]
    Child(#[from] exec::RunFailure),

    #[error(
        "{dir}: {} of {planned} planned runs are missing or incomplete, so nothing was collected:\n  {}\nrun them (a shard that \
         failed: rerun it), or collect what is there with --collect {dir} --partial",
        missing.len(),
        missing.join("\n  ")
    )]
    Incomplete { dir: String, planned: usize, missing: Vec<String> },
}

/// Compare the methods of `request` on one ground truth (see [`compare`]) and write
/// its tables, `compare.md`, `compare.json` and the figure into `out`; returns the
/// comparison and the Markdown report.
pub fn run_comparison(
    request: &compare::CompareRequest,
    out: &Path,
    progress: bool,
) -> Result<(compare::Comparison, String), StudyError> {
    let c = compare::compare(request, progress)?;
    c.write(out)?;
    let md = compare_report::write(&c, out)?;
    Ok((c, md))
}

/// Merge the comparisons in `parts`, all judged on the truth in `truth` ([`compare::merge`]),
/// and write the merged tables, `compare.md`, `compare.json` and the figure into `out`.
pub fn merge_comparisons(
    parts: &[PathBuf],
    truth: &Path,
    out: &Path,
) -> Result<(compare::Comparison, String), StudyError> {
    let out_full = std::path::absolute(out).unwrap_or_else(|_| out.to_path_buf());
    if let Some(part) = parts.iter().find(|p| std::path::absolute(p).is_ok_and(|p| p == out_full)) {
        return Err(StudyError::Request(format!(
            "--out {} is a part of the merge; write the merged comparison into a directory of its own",
            part.display()
        )));
    }
    let c = compare::merge(parts, truth)?;
    c.write(out)?;
    let md = compare_report::write(&c, out)?;
    Ok((c, md))
}

impl From<babble_schemas::SchemaError> for StudyError {
    fn from(e: babble_schemas::SchemaError) -> Self {
        StudyError::Run(e.to_string())
    }
}

/// What running (part of) a study did.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub runs: Vec<RunOutcome>,
    /// The collected report; None for a shard (shards leave collecting to `--collect`).
    pub report: Option<StudyReport>,
    /// What the user should know (a replaced plan).
    pub notes: Vec<String>,
}

/// Run the study `request` into `dir` (only the shard's runs with `shard`), then,
/// without a shard, collect it.
pub fn run(request: &Request, dir: &Path, shard: Option<Shard>, exec: &Exec) -> Result<Outcome, StudyError> {
    let source = babble_runner::PipelineSource::resolve(&request.pipeline).map_err(StudyError::Pipeline)?;
    let pipeline_text = source.text().map_err(StudyError::Pipeline)?;
    let plan = Plan::new(request)?;
    if babble_schemas::sha256_hex(pipeline_text.as_bytes()) != plan.pipeline_hash {
        return Err(StudyError::Request(format!("{}: the file changed while the study was planned", source.origin())));
    }
    if exec.keep.trims() {
        simulated_arm(&pipeline_text, &source.origin(), &request.sets)?;
    }
    if let Some(arm) = &plan.hardware
        && (exec.jobs > 1 || shard.is_some())
    {
        return Err(StudyError::Request(format!(
            "the study's live stages move {arm}, which runs at the same time (parallel jobs or shards) cannot \
             share; give --jobs 1 without --shard (or rerun only offline stages with --only/--from on stored --data)"
        )));
    }
    babble_rundir::lock::claim(dir).map_err(|e| StudyError::Request(e.to_string()))?;
    // Shards of one study write its directory side by side by design (each run its own
    // locked run directory); a whole study takes the directory for itself.
    let _lock = if shard.is_none() { Some(lock(dir)?) } else { None };
    if let Some(s) = shard {
        s.claim(&plan, dir)?;
    }
    let notes: Vec<String> = exec::write_plan(&plan, &pipeline_text, dir)?.into_iter().collect();
    let selected: Vec<usize> = (0..plan.runs.len()).filter(|&i| shard.is_none_or(|s| s.takes(i))).collect();
    let runs = exec::execute(&plan, dir, &selected, exec);
    // A whole study collects what it has: its failed runs are named, and fail the command.
    let report = match shard {
        Some(_) => None,
        None => Some(collect_plan(&plan, dir, true)?),
    };
    Ok(Outcome { runs, report, notes })
}

/// Build the study's tables, report and figures from the runs in `dir`. Unless
/// `partial`, every planned run must be there, finished: a missing one fails the
/// collect (naming them all) and nothing is written, so a job that depends on it
/// cannot take an unfinished study for a finished one.
///
/// With `keep` other than [`Keep::All`], the study's finished runs are first trimmed so
/// ([`exec::trim_finished`]; the files that go name `babble` in the command that brings
/// them back): a study run with every file kept, archived once it is done. Refused, as
/// `--keep` is for a study, when the study's arm is not simulated.
pub fn collect(dir: &Path, partial: bool, keep: Keep, babble: &Path) -> Result<StudyReport, StudyError> {
    let _lock = lock(dir)?;
    let plan = Plan::load(dir)?;
    if keep.trims() {
        let copy = dir.join(exec::PIPELINE_COPY);
        let text = babble_files::read_text(&copy, babble_files::TEXT_LIMIT, "pipeline file")
            .map_err(|e| StudyError::Io { path: copy.display().to_string(), message: e.to_string() })?;
        simulated_arm(&text, &copy.display().to_string(), &plan.settings.sets)?;
        exec::trim_finished(&plan, dir, keep, babble)?;
    }
    collect_plan(&plan, dir, partial)
}

/// `--keep tables` and `facts` drop what only a simulated arm's seed brings back:
/// refused unless the study's pipeline (`text`, with `sets`) runs on one.
fn simulated_arm(text: &str, origin: &str, sets: &[String]) -> Result<(), StudyError> {
    let base = babble_runner::Pipeline::parse(text, origin, sets).map_err(StudyError::Pipeline)?;
    if base.arm.is_simulated() {
        return Ok(());
    }
    Err(StudyError::Request(format!(
        "--keep tables or facts: the study's arm is {}, whose logs are the only record of what it did; only a \
         simulated arm's logs regenerate from the seed. Keep them (--keep all)",
        base.arm.label()
    )))
}

fn lock(dir: &Path) -> Result<babble_runner::RunLock, StudyError> {
    babble_runner::RunLock::acquire(dir, &[]).map_err(|e| StudyError::Request(e.to_string()))
}

fn collect_plan(plan: &Plan, dir: &Path, partial: bool) -> Result<StudyReport, StudyError> {
    let mut present = Vec::new();
    let mut missing = Vec::new();
    for run in &plan.runs {
        match collect::collect(dir, run, &plan.instances)? {
            Ok(facts) => {
                // A stage whose record was edited, or whose inputs were rerun since, is
                // left out of the run's facts: say so, rather than let its claims go quiet.
                for (stage, why) in &facts.left_out {
                    missing.push(format!("{}/{} ({}): stage {stage} left out: {why}", run.variant, run.seed, run.dir));
                }
                present.push(facts)
            }
            Err(why) => missing.push(format!(
                "{}/{} ({}): {}",
                run.variant,
                run.seed,
                run.dir,
                match why {
                    Missing::NotRun => "not run",
                    Missing::Unfinished => "not finished with these settings",
                }
            )),
        }
    }
    if present.is_empty() {
        return Err(StudyError::NoRuns { dir: dir.display().to_string(), planned: plan.runs.len() });
    }
    if !partial && !missing.is_empty() {
        return Err(StudyError::Incomplete { dir: dir.display().to_string(), planned: plan.runs.len(), missing });
    }
    tables::write(plan, &present, dir)?;
    let figures = figures::draw_all(plan, &present, &dir.join("figures"))?;
    let report = report::build(plan, &present, missing, figures);
    let io = |path: PathBuf| {
        move |e: babble_schemas::SchemaError| StudyError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        }
    };
    babble_schemas::write_atomic(&dir.join("study.md"), report::markdown(&report).as_bytes())
        .map_err(io(dir.join("study.md")))?;
    babble_schemas::write_json_atomic(&dir.join("study.json"), &report).map_err(io(dir.join("study.json")))?;
    Ok(report)
}
