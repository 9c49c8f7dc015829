//! Running the study's runs: each an ordinary `babble run` in its own process, up to
//! `jobs` at a time. A process per run keeps the study's own memory flat however many
//! runs it has (each run streams its tables to disk and exits), isolates a failing
//! run from the others, and is exactly what a single `babble run` with the same
//! settings does, so a study's run and a hand-started one cannot differ.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use serde::{Deserialize, Serialize};

use crate::StudyError;
use crate::plan::{Plan, PlannedRun};

/// How to run: the `babble` executable, parallel runs, threads per run.
#[derive(Debug, Clone)]
pub struct Exec {
    pub babble: PathBuf,
    pub jobs: usize,
    /// Worker threads each run may use (`babble run --threads`).
    pub threads: usize,
    pub quiet: bool,
    /// What a finished run keeps on disk.
    pub keep: Keep,
}

/// What a finished run of a study keeps: everything, (`--keep tables`) its tables
/// without what the simulated arm regenerates exactly (see [`trim`]), or (`--keep
/// facts`) only what `--collect` reads (see [`trim_to_facts`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Keep {
    #[default]
    All,
    Tables,
    Facts,
}

impl Keep {
    pub fn parse(text: &str) -> Result<Keep, StudyError> {
        match text {
            "all" => Ok(Keep::All),
            "tables" => Ok(Keep::Tables),
            "facts" => Ok(Keep::Facts),
            _ => Err(StudyError::Request(format!(
                "--keep {text}: give `all` (tables, logs, figures), `tables` (no arm logs, figure images or \
                 derived tables: on the simulated arm a run's seed regenerates them) or `facts` (only the records and \
                 the tables `--collect` reads)"
            ))),
        }
    }

    /// Whether it drops what only the run's seed brings back (refused for a real arm).
    pub fn trims(self) -> bool {
        self != Keep::All
    }
}

/// The reason `--keep facts` records in a run's record of dropped files; a run it
/// names is not handed to `babble run` again (see [`kept_as_facts`]).
pub const FACTS_WHY: &str = "babble study --keep facts: the run keeps its records, arm states and the tables \
                             `babble study --collect` reads; each other file comes back bit for bit on the simulated \
                             arm by `back`";

/// The tables `--collect` reads (`collect.rs`), by the kind of the instance that wrote
/// them: what `--keep facts` keeps.
const FACT_TABLES: [(&str, &babble_schemas::TableSchema); 3] = [
    ("gmm-fit", &babble_schemas::gmm::FITS),
    ("gmm-evaluate", &babble_schemas::gmm::SUMMARY),
    ("gmm-evaluate", &babble_schemas::gmm::COVARIANCES),
];

/// The name of the study's copy of its pipeline, which every run is started from, so
/// runs on any node and from any working directory read the same text.
pub const PIPELINE_COPY: &str = "pipeline.toml";

/// What one run did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    pub variant: String,
    pub seed: u64,
    /// `ran` (some stage ran), `cached` (every stage was stored), `kept` (kept as
    /// facts, not rerun: [`Keep::Facts`]) or `failed`.
    pub status: String,
    pub wall_seconds: f64,
    /// The run's error, for a failed run.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub error: String,
}

/// Run `selected` (indices into the plan's runs), `exec.jobs` at a time.
pub fn execute(plan: &Plan, dir: &Path, selected: &[usize], exec: &Exec) -> Vec<RunOutcome> {
    let bar = if exec.quiet { ProgressBar::hidden() } else { ProgressBar::new(selected.len() as u64) };
    bar.set_style(
        ProgressStyle::with_template("{prefix:>14} [{bar:32}] {pos}/{len} runs · {per_sec} · ETA {eta} · {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix("study");
    let next = AtomicUsize::new(0);
    let outcomes: Mutex<Vec<(usize, RunOutcome)>> = Mutex::new(Vec::new());
    // Without a terminal (a batch job's log) the bar does not draw: a line per run instead.
    let lines = !exec.quiet && !std::io::IsTerminal::is_terminal(&std::io::stderr());
    let done = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..exec.jobs.max(1).min(selected.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&index) = selected.get(i) else { break };
                    let run = &plan.runs[index];
                    let outcome = run_one(plan, run, dir, exec);
                    bar.set_message(format!("{}/{}: {}", run.variant, run.seed, outcome.status));
                    let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                    if outcome.status == "failed" {
                        bar.suspend(|| eprintln!("study: run {}/{} failed: {}", run.variant, run.seed, outcome.error));
                    } else if lines {
                        eprintln!(
                            "study: [{n}/{}] {}/{} {} in {:.1} s ({})",
                            selected.len(),
                            run.variant,
                            run.seed,
                            outcome.status,
                            outcome.wall_seconds,
                            dir.join(&run.dir).display()
                        );
                    }
                    bar.inc(1);
                    outcomes.lock().expect("no panics while held").push((i, outcome));
                }
            });
        }
    });
    bar.finish_and_clear();
    let mut outcomes = outcomes.into_inner().expect("no panics while held");
    outcomes.sort_by_key(|(i, _)| *i);
    outcomes.into_iter().map(|(_, o)| o).collect()
}

fn run_one(plan: &Plan, run: &PlannedRun, dir: &Path, exec: &Exec) -> RunOutcome {
    let started = Instant::now();
    let out = dir.join(&run.dir);
    let result = (|| -> Result<String, RunFailure> {
        let rundir = babble_rundir::RunDir::new(&out);
        if kept_as_facts(&rundir, run) {
            return Ok("kept".to_string());
        }
        // A run that starts over must not pass for finished if it is killed again.
        rundir.clear_study_run()?;
        let mut cmd = Command::new(&exec.babble);
        cmd.arg("run").arg(dir.join(PIPELINE_COPY)).arg("--out").arg(&out).arg("--json");
        cmd.args(["--threads", &exec.threads.max(1).to_string()]);
        cmd.args(run.args(plan));
        cmd.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped());
        stop_with_this_process(&mut cmd);
        let child =
            cmd.output().map_err(|source| RunFailure::Spawn { babble: exec.babble.display().to_string(), source })?;
        if !child.status.success() {
            let stderr = String::from_utf8_lossy(&child.stderr);
            let last: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
            return Err(RunFailure::Failed(last.last().copied().unwrap_or("exited without a message").to_string()));
        }
        let report: babble_rundir::RunReport = serde_json::from_slice(&child.stdout).map_err(RunFailure::NoReport)?;
        let ran = report.stages.iter().any(|s| s.status == "ran");
        trim_as(exec.keep, plan, run, dir, &exec.babble)?;
        let finished = babble_rundir::StudyRun { variant: run.variant.clone(), seed: run.seed, spec: run.spec.clone() };
        rundir.write_study_run(&finished)?;
        Ok(if ran { "ran" } else { "cached" }.to_string())
    })();
    let wall_seconds = started.elapsed().as_secs_f64();
    match result {
        Ok(status) => {
            RunOutcome { variant: run.variant.clone(), seed: run.seed, status, wall_seconds, error: String::new() }
        }
        Err(error) => RunOutcome {
            variant: run.variant.clone(),
            seed: run.seed,
            status: "failed".into(),
            wall_seconds,
            error: error.to_string(),
        },
    }
}

/// Why one run of a study did not finish (its outcome's `error`).
#[derive(Debug, thiserror::Error)]
pub enum RunFailure {
    #[error("cannot start {babble}: {source}")]
    Spawn { babble: String, source: std::io::Error },
    /// The run's own last line of error.
    #[error("{0}")]
    Failed(String),
    #[error("`babble run` printed no report ({0})")]
    NoReport(serde_json::Error),
    #[error("{path}: {source}")]
    Trim { path: String, source: std::io::Error },
    #[error(transparent)]
    Derived(#[from] babble_runner::derived::DeriveError),
    #[error(transparent)]
    Schema(#[from] babble_schemas::SchemaError),
}

/// What `--keep tables` removes from a finished run, every one of which comes back bit
/// for bit on the simulated arm: its arm logs (`*/arm*.mcap`, by rerunning the stage),
/// its figures' images (listed with their hashes in `figures.parquet`; by rerunning
/// the figures stage) and its derived tables (rebuilt from their stage's other tables
/// by any `babble run` of it, each checked by rebuilding it before it goes). Its other
/// tables, records and arm states stay, so the run stays cached, `--from`/`--only`
/// work, and the run's record of dropped files (`RunDir::write_dropped`) lists what went (written first).
fn trim(run: &Path, again: &str) -> Result<(), RunFailure> {
    fn io(p: &Path) -> impl Fn(std::io::Error) -> RunFailure + '_ {
        move |source| RunFailure::Trim { path: p.display().to_string(), source }
    }
    let store = babble_rundir::RunDir::new(run);
    // A run trimmed before (and cached since) keeps what it lists.
    let mut dropped = store.dropped();
    dropped.why = "babble study --keep tables: each file comes back bit for bit on the simulated arm by `back`".into();
    let relative = |p: &Path| p.strip_prefix(run).unwrap_or(p).to_string_lossy().into_owned();
    let mut stages: Vec<PathBuf> =
        std::fs::read_dir(run).map_err(io(run))?.flatten().map(|e| e.path()).filter(|p| p.is_dir()).collect();
    stages.sort();
    for stage_dir in &stages {
        let instance = stage_dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if store.record(&instance).is_err() {
            continue;
        }
        let mut files: Vec<PathBuf> =
            std::fs::read_dir(stage_dir).map_err(io(stage_dir))?.flatten().map(|e| e.path()).collect();
        files.sort();
        for file in files {
            let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            let log = babble_rundir::is_arm_log(&name);
            if !(log || name.ends_with(".png") || name.ends_with(".svg")) {
                continue;
            }
            let back = format!("{again} --only {instance}");
            let sha256 = babble_schemas::file_hash(&file)?;
            dropped.files.insert(relative(&file), babble_rundir::DroppedFile { sha256, back });
        }
        for (file, sha256) in babble_runner::derived::droppable(&store, &instance)? {
            let back = format!(
                "any `babble run` of this run directory (e.g. {again}) rebuilds it from {instance}'s other tables"
            );
            dropped.files.insert(relative(&file), babble_rundir::DroppedFile { sha256, back });
        }
    }
    store.write_dropped(&dropped)?;
    for file in dropped.files.keys() {
        let path = run.join(file);
        if path.exists() {
            std::fs::remove_file(&path).map_err(io(&path))?;
        }
    }
    Ok(())
}

/// Trim a finished `run` of the study in `dir` as `keep` says (nothing for `all`); the
/// command each dropped file names to bring it back starts `babble`.
fn trim_as(keep: Keep, plan: &Plan, run: &PlannedRun, dir: &Path, babble: &Path) -> Result<(), RunFailure> {
    if !keep.trims() {
        return Ok(());
    }
    let out = dir.join(&run.dir);
    let again = format!(
        "{} run {} --out {} {}",
        babble.display(),
        dir.join(PIPELINE_COPY).display(),
        out.display(),
        run.args(plan).join(" ")
    );
    trim(&out, &again)?;
    if keep == Keep::Facts {
        trim_to_facts(&out, &again)?;
    }
    Ok(())
}

/// Trim every finished run of the study in `dir` (this plan's run, every stage trusted)
/// as `keep` says, as if the study had been run with it: a study run with `--keep all`,
/// archived once it is done (`babble study --collect DIR --keep facts`). Returns the runs
/// trimmed; unfinished runs are left as they are.
pub fn trim_finished(plan: &Plan, dir: &Path, keep: Keep, babble: &Path) -> Result<usize, StudyError> {
    let mut trimmed = 0;
    for run in &plan.runs {
        let store = babble_rundir::RunDir::new(&dir.join(&run.dir));
        if store.dropped().why == FACTS_WHY || !finished(&store, run) {
            continue;
        }
        trim_as(keep, plan, run, dir, babble)
            .map_err(|e| StudyError::Run(format!("{}/{} ({}): {e}", run.variant, run.seed, run.dir)))?;
        trimmed += 1;
    }
    Ok(trimmed)
}

/// What `--keep facts` removes after [`trim`]: every table but those `--collect` reads
/// ([`FACT_TABLES`]), each listed in the run's record of dropped files with the run's
/// own command, which reruns its stages and writes it again bit for bit on the simulated
/// arm. The records, arm states, manifest and report stay, so `--collect` (which trusts
/// a file the run's record of dropped files vouches for) reads the run as before: a
/// study's finished runs small enough to carry between machines that share no disk.
fn trim_to_facts(run: &Path, again: &str) -> Result<(), RunFailure> {
    let store = babble_rundir::RunDir::new(run);
    let mut dropped = store.dropped();
    dropped.why = FACTS_WHY.into();
    // What [`trim`] listed (a log back by `--only STAGE`, a derived table back from its
    // stage's other tables) now comes back only with the whole run too.
    let back = format!("{again} (reruns every stage: the run keeps no table to resume from)");
    for file in dropped.files.values_mut() {
        file.back = back.clone();
    }
    for (instance, record) in &store.check_run().trusted {
        for table in record.outputs.keys() {
            let kept = FACT_TABLES.iter().any(|(kind, schema)| record.kind == *kind && schema.name == table);
            let file = store.output_path(instance, table);
            if kept || !file.exists() {
                continue;
            }
            let sha256 = babble_schemas::file_hash(&file)?;
            let relative = file.strip_prefix(run).unwrap_or(&file).to_string_lossy().into_owned();
            dropped.files.insert(relative, babble_rundir::DroppedFile { sha256, back: back.clone() });
        }
    }
    store.write_dropped(&dropped)?;
    for file in dropped.files.keys() {
        let path = run.join(file);
        if path.exists() {
            std::fs::remove_file(&path)
                .map_err(|source| RunFailure::Trim { path: path.display().to_string(), source })?;
        }
    }
    Ok(())
}

/// Whether `run`'s directory holds this plan's run trimmed by `--keep facts`, every
/// stage still trusted: `babble run` would have to redo it from the start, so the study
/// keeps it as it is (remove the directory to run it again).
fn kept_as_facts(store: &babble_rundir::RunDir, run: &PlannedRun) -> bool {
    store.dropped().why == FACTS_WHY && finished(store, run)
}

/// Whether `store` holds this plan's `run`, finished, every stage trusted.
fn finished(store: &babble_rundir::RunDir, run: &PlannedRun) -> bool {
    store.study_run().is_some_and(|m| m.spec == run.spec) && store.check_run().is_whole()
}

/// A study killed (even by SIGKILL) takes its runs with it: each child gets SIGTERM when
/// the thread that started it ends, which is when the study ends, so no orphaned run
/// keeps writing while the study is restarted. Linux only; elsewhere the children finish.
fn stop_with_this_process(cmd: &mut Command) {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::process::CommandExt;
        let parent = std::process::id() as libc::pid_t;
        // SAFETY: between fork and exec only async-signal-safe calls (prctl, getppid).
        unsafe {
            cmd.pre_exec(move || {
                if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
                // The study died before the prctl took: do not start at all.
                if libc::getppid() != parent {
                    return Err(std::io::Error::other("the study ended before this run started"));
                }
                Ok(())
            });
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = cmd;
}

/// Write the plan and the pipeline's text (`pipeline.toml`, what every run starts from)
/// into the study directory; a different plan already there is replaced (a study that
/// grows, e.g. more seeds, keeps the runs it shares), and the caller is told.
pub fn write_plan(plan: &Plan, pipeline_text: &str, dir: &Path) -> Result<Option<String>, StudyError> {
    let copy = dir.join(PIPELINE_COPY);
    if babble_files::read_text(&copy, babble_files::TEXT_LIMIT, "pipeline file").ok().as_deref() != Some(pipeline_text)
    {
        babble_schemas::write_atomic(&copy, pipeline_text.as_bytes())
            .map_err(|e| StudyError::Io { path: copy.display().to_string(), message: e.to_string() })?;
    }
    let path = Plan::path(dir);
    let note = match Plan::load(dir) {
        Ok(old) if old == *plan => None,
        Ok(old) => Some(format!(
            "{}: replacing the previous plan ({} runs) with this one ({} runs); runs they share are kept",
            path.display(),
            old.runs.len(),
            plan.runs.len()
        )),
        Err(_) => None,
    };
    babble_schemas::write_json_atomic(&path, plan)
        .map_err(|e| StudyError::Io { path: path.display().to_string(), message: e.to_string() })?;
    Ok(note)
}
