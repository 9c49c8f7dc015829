//! The executor: order, caching, partial reruns, provenance.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use babble_arm::Arm;
use babble_schemas::{
    BABBLE_VERSION, Provenance, Table, TableSchema, canonical_json, file_hash, read_table, sha256_hex, write_table,
};
use babble_stage::{Context, Progress, Stage, StageError};
use serde::{Deserialize, Serialize};

use crate::RunError;
use crate::arms::{ArmMode, Logs, StageArms, load_logs, next_segment, recorded_spec};
use crate::pipeline::Pipeline;
use crate::progress;
use crate::store::{StageRecord, Store, write_json_atomic};

#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    pub out: PathBuf,
    /// Rerun this stage and every later one; earlier ones are used as stored.
    pub from: Option<String>,
    /// Rerun only this stage, from stored inputs.
    pub only: Option<String>,
    /// No progress bars.
    pub quiet: bool,
    /// Answer live stages from the logs recorded in this run directory (the same
    /// directory as `out` for an in-place replay) instead of the arm.
    pub replay: Option<PathBuf>,
    /// Continue interrupted live stages: replay what their logs recorded, then go on
    /// on the arm, recording a new log segment.
    pub resume: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageOutcome {
    pub stage: String,
    /// `ran`, `cached` (stored result matched), or `kept` (stored result used because of --from/--only).
    pub status: String,
    pub key: String,
    pub outputs: BTreeMap<String, String>,
    pub summary: serde_json::Value,
    pub wall_seconds: f64,
    /// What the runner noticed: logs recovered from torn files, resumed prefixes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunReport {
    pub version: String,
    pub seed: u64,
    pub pipeline_hash: String,
    pub out: String,
    pub arm: String,
    pub stages: Vec<StageOutcome>,
}

struct RunContext {
    stage: &'static str,
    seed: u64,
    inputs: BTreeMap<(&'static str, &'static str), Table>,
    arms: StageArms,
    quiet: bool,
}

impl Context for RunContext {
    fn seed(&self) -> u64 {
        self.seed
    }

    fn input(&self, schema: &'static TableSchema) -> Result<&Table, StageError> {
        self.inputs.get(&(schema.stage, schema.name)).ok_or(StageError::MissingInput {
            stage: self.stage,
            from: schema.stage,
            table: schema.name,
        })
    }

    fn open_arm(&mut self) -> Result<Arm, StageError> {
        Ok(self.arms.open("arm", babble_seeds::derive(self.seed, &["arm".into()]))?)
    }

    fn arms_are_independent(&self) -> bool {
        // A replay answers as the recorded arm did, streams included.
        self.arms.spec.is_simulated()
    }

    fn open_arm_stream(&mut self, stream: u64) -> Result<Arm, StageError> {
        let seed = babble_seeds::derive(self.seed, &["arm".into(), stream.into()]);
        Ok(self.arms.open(&format!("arm-{stream}"), seed)?)
    }

    fn stage_dir(&self) -> PathBuf {
        self.arms.dir.clone()
    }

    fn progress(&self, len: u64, unit: &'static str) -> Box<dyn Progress> {
        progress::bar(self.stage, len, unit, self.quiet)
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    /// Use the stored result when its key matches, else run.
    Auto,
    /// Run regardless of what is stored.
    Force,
}

pub fn run(pipeline: &Pipeline, options: &RunOptions) -> Result<RunReport, RunError> {
    let names = pipeline.stage_names();
    let position = |flag: &str, name: &str| {
        names.iter().position(|n| *n == name).ok_or_else(|| {
            RunError::Options(format!("{flag} {name}: not a stage of this pipeline; its stages: {}", names.join(", ")))
        })
    };
    if options.from.is_some() && options.only.is_some() {
        return Err(RunError::Options("--from and --only exclude each other".into()));
    }
    let from = options.from.as_deref().map(|s| position("--from", s)).transpose()?;
    let only = options.only.as_deref().map(|s| position("--only", s)).transpose()?;
    let store = Store::new(&options.out);
    let mut outcomes = Vec::new();

    for (i, stage) in pipeline.stages.iter().enumerate() {
        let name = stage.name();
        let mode = match (from, only) {
            (_, Some(o)) if i != o => {
                continue;
            }
            (_, Some(_)) => Mode::Force,
            (Some(f), _) if i < f => {
                let record = store.intact(name, &stage.outputs()).ok_or_else(|| {
                    RunError::Options(format!(
                        "--from {}: stage `{name}` has no intact stored tables in {}; run the pipeline without --from first",
                        names[f],
                        options.out.display()
                    ))
                })?;
                outcomes.push(outcome(&record, "kept"));
                continue;
            }
            (Some(_), _) => Mode::Force,
            _ => Mode::Auto,
        };
        outcomes.push(run_stage(pipeline, stage.as_ref(), &store, mode, options)?);
    }

    let report = RunReport {
        version: BABBLE_VERSION.into(),
        seed: pipeline.seed,
        pipeline_hash: pipeline.source_hash.clone(),
        out: options.out.display().to_string(),
        arm: pipeline.arm.label(),
        stages: outcomes,
    };
    write_json_atomic(&options.out.join("manifest.json"), &report)?;
    Ok(report)
}

fn outcome(record: &StageRecord, status: &str) -> StageOutcome {
    StageOutcome {
        stage: record.stage.clone(),
        status: status.into(),
        key: record.key.clone(),
        outputs: record.outputs.clone(),
        summary: record.summary.clone(),
        wall_seconds: record.wall_seconds,
        notes: Vec::new(),
    }
}

fn run_stage(
    pipeline: &Pipeline,
    stage: &dyn Stage,
    store: &Store,
    mode: Mode,
    options: &RunOptions,
) -> Result<StageOutcome, RunError> {
    let name = stage.name();
    let fail = |source: StageError| RunError::Stage { stage: name, source };

    // Inputs come from the run directory even when their stage just ran, so a
    // rerun from stored tables takes exactly the path a full run takes.
    let mut input_hashes = BTreeMap::new();
    let mut inputs = BTreeMap::new();
    for schema in stage.inputs() {
        let path = store.table_path(schema);
        let hash = file_hash(&path)
            .map_err(|_| fail(StageError::MissingInput { stage: name, from: schema.stage, table: schema.name }))?;
        // Only tables of a finished run of their stage: never a mix of an interrupted
        // rerun's new and old files, nor a file changed since.
        if store.record(schema.stage).as_ref().and_then(|r| r.outputs.get(schema.name)) != Some(&hash) {
            return Err(RunError::Options(format!(
                "{}: not the table stage `{}` last finished writing (it was interrupted, or the file changed); \
                 rerun `{}` first",
                path.display(),
                schema.stage,
                schema.stage
            )));
        }
        let (table, _) = read_table(&path, schema)?;
        input_hashes.insert(format!("{}/{}", schema.stage, schema.name), hash);
        inputs.insert((schema.stage, schema.name), table);
    }

    // A replay stands in for the recorded arm, so its key and provenance are the
    // recording's and the replayed tables are byte-identical to the recorded run's.
    let mut notes = Vec::new();
    let (mut arm_mode, mut logs, spec) = match &options.replay {
        Some(source) if stage.live() => {
            let dir = source.join(name);
            let (logs, recovered) = load_logs(&dir)?;
            notes.extend(recovered);
            let spec = recorded_spec(&logs, &dir)?;
            (ArmMode::Replay, logs, spec)
        }
        _ => (ArmMode::Live, Logs::new(), pipeline.arm.clone()),
    };
    let seed =
        stage.seed_override().unwrap_or_else(|| babble_seeds::derive(pipeline.seed, &["stage".into(), name.into()]));
    let config = stage.config_json();
    let arm = if stage.live() { spec.label() } else { String::new() };
    let arm_config =
        if stage.live() { serde_json::to_value(&spec).expect("plain data") } else { serde_json::Value::Null };
    let key = sha256_hex(
        canonical_json(&serde_json::json!({
            "stage": name,
            "config": serde_json::from_str::<serde_json::Value>(&config).expect("canonical JSON"),
            "inputs": input_hashes,
            "seed": seed,
            "version": BABBLE_VERSION,
            "arm": arm_config,
        }))
        .as_bytes(),
    );

    if mode == Mode::Auto
        && let Some(record) = store.intact(name, &stage.outputs())
        && record.key == key
    {
        return Ok(outcome(&record, "cached"));
    }

    if options.resume && stage.live() && arm_mode == ArmMode::Live {
        let (recorded, recovered) = load_logs(&store.stage_dir(name))?;
        if !recorded.is_empty() {
            // The prefix must have been recorded on this arm, with these safety settings.
            let was = recorded_spec(&recorded, &store.stage_dir(name))?;
            if was.label() != spec.label() || was.safety != spec.safety {
                return Err(RunError::Options(format!(
                    "--resume: stage `{name}` was recorded on {} (safety {:?}) but the pipeline's arm is {} (safety {:?}); \
                     resume with the arm it was recorded on, or rerun the stage without --resume",
                    was.label(),
                    was.safety,
                    spec.label(),
                    spec.safety
                )));
            }
            notes.extend(recovered);
            for (base, segments) in &recorded {
                let answered = |s: &babble_log::Recording| {
                    s.interactions.iter().filter(|i| matches!(i.outcome, babble_log::Outcome::Observed(_))).count()
                };
                let commands: usize = segments.iter().map(answered).sum();
                notes.push(format!(
                    "resumed {base}: {commands} answered commands in {} segment(s) replayed, continuing on {} in {}",
                    segments.len(),
                    spec.label(),
                    babble_log::segment_path(&store.stage_dir(name), base, next_segment(&store.stage_dir(name), base))
                        .display()
                ));
            }
            arm_mode = ArmMode::Resume;
            logs = recorded;
        }
    }
    if !options.quiet {
        for n in &notes {
            eprintln!("{name}: {n}");
        }
    }
    // A resumed stage keeps its logs: they are the prefix it continues from; so does a
    // replay in place: the logs it answers from are the recording.
    let in_place = arm_mode == ArmMode::Replay
        && options.replay.as_ref().is_some_and(|src| same_dir(&src.join(name), &store.stage_dir(name)));
    store.invalidate(name, &stage.outputs(), arm_mode == ArmMode::Resume || in_place)?;
    let started = Instant::now();
    let arms = StageArms {
        mode: arm_mode,
        spec,
        stage: name,
        dir: store.stage_dir(name),
        logs,
        record: !in_place,
        used: Default::default(),
    };
    let mut ctx = RunContext { stage: name, seed, inputs, arms, quiet: options.quiet };
    let out = stage.run(&mut ctx).map_err(fail)?;
    if ctx.arms.mode == ArmMode::Replay {
        ctx.arms.check_replay_used().map_err(|e| fail(StageError::Arm(babble_arm::ArmError::Replay(e))))?;
    }
    drop(ctx);
    let wall_seconds = started.elapsed().as_secs_f64();

    let mut declared: Vec<&str> = stage.outputs().iter().map(|s| s.name).collect();
    let mut written: Vec<&str> = out.tables.iter().map(|t| t.schema.name).collect();
    declared.sort_unstable();
    written.sort_unstable();
    if declared != written {
        return Err(fail(StageError::Failed(format!(
            "stage `{name}` produced tables {written:?} but declares {declared:?} (a bug in the stage)"
        ))));
    }
    let mut outputs = BTreeMap::new();
    for table in &out.tables {
        let provenance = Provenance {
            table: table.schema.name.into(),
            stage: name.into(),
            config: config.clone(),
            config_hash: sha256_hex(config.as_bytes()),
            inputs: input_hashes.clone(),
            seed,
            version: BABBLE_VERSION.into(),
            n_muscles: table.width,
            arm: arm.clone(),
        };
        let hash = write_table(&store.table_path(table.schema), table, &provenance)?;
        outputs.insert(table.schema.name.to_string(), hash);
    }
    let record = StageRecord {
        stage: name.into(),
        key,
        config: serde_json::from_str(&config).expect("canonical JSON"),
        seed,
        version: BABBLE_VERSION.into(),
        arm,
        inputs: input_hashes,
        outputs,
        summary: out.summary,
        wall_seconds,
    };
    store.write_record(&record)?;
    let mut done = outcome(&record, "ran");
    done.notes = notes;
    Ok(done)
}

/// Whether two paths name the same directory (after resolving links and `..`).
fn same_dir(a: &std::path::Path, b: &std::path::Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}
