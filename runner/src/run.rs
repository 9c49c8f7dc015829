//! The executor: order, caching, partial reruns, provenance.

use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use babble_arm::Arm;
use babble_schemas::{BABBLE_VERSION, Origin, Table, TableSchema, canonical_json, file_hash, read_table, sha256_hex};
use babble_stage::{Context, Progress, StageError};

use crate::RunError;
use crate::RunLock;
use crate::arm_plan::ArmPlan;
use crate::arm_spec::ArmSpec;
use crate::arms::{ArmMode, Logs, StageArms, load_logs, next_segment, recorded_spec};
use crate::pipeline::{Instance, Pipeline};
use crate::progress;
use babble_rundir::{InputRef, RunDir, RunReport, StageOutcome, StageRecord, Want};

#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    pub out: PathBuf,
    /// Rerun this instance and every instance downstream of it; the others are used as stored.
    pub from: Option<String>,
    /// Rerun only this instance, from stored inputs.
    pub only: Option<String>,
    /// No progress bars.
    pub quiet: bool,
    /// Answer live stages from the logs recorded in this run directory (the same
    /// directory as `out` for an in-place replay) instead of the arm.
    pub replay: Option<PathBuf>,
    /// Continue interrupted live stages: replay what their logs recorded, then go on
    /// on the arm, recording a new log segment.
    pub resume: bool,
    /// With `from`/`only`: keep a rerun instance whose stored result has the same cache
    /// key (configuration, inputs, seed, arm, code) instead of forcing it, so a study
    /// that reruns the analysis of stored data does not redo finished runs.
    pub reuse_matching: bool,
}

struct RunContext {
    stage: String,
    seed: u64,
    /// Input contract id → the table read from the instance it is bound to.
    inputs: BTreeMap<String, Table>,
    /// Input contract id → the file it was read from and its SHA-256.
    files: BTreeMap<String, (PathBuf, String)>,
    arms: StageArms,
    /// Whether the stage declared itself live: only then may it open the arm.
    live: bool,
    /// Whether the stage has opened its (continuing) arm: it has one arm, opened once.
    opened: bool,
    quiet: bool,
}

impl Context for RunContext {
    fn instance(&self) -> &str {
        &self.stage
    }

    fn seed(&self) -> u64 {
        self.seed
    }

    fn input(&self, schema: &'static TableSchema) -> Result<&Table, StageError> {
        self.inputs.get(&schema.id()).ok_or_else(|| StageError::UndeclaredInput { table: schema.id() })
    }

    fn optional_input(&self, schema: &'static TableSchema) -> Option<&Table> {
        self.inputs.get(&schema.id())
    }

    fn input_file(&self, schema: &'static TableSchema) -> Option<(PathBuf, String)> {
        self.files.get(&schema.id()).cloned()
    }

    fn open_arm(&mut self) -> Result<Arm, StageError> {
        if !self.live {
            return Err(StageError::NoArm);
        }
        if self.opened {
            return Err(StageError::Arm(babble_arm::ArmError::State(format!(
                "stage `{}` opened its arm twice; a stage has one arm (it continues where the previous live \
                 stage's arm stopped), so keep the first",
                self.stage
            ))));
        }
        self.opened = true;
        Ok(self.arms.open("arm", babble_seeds::derive(self.seed, &["arm".into()]))?)
    }

    fn arms_are_independent(&self) -> bool {
        // A replay answers as the recorded arm did, streams included.
        self.arms.spec.is_simulated()
    }

    fn open_arm_stream(&mut self, stream: u64) -> Result<Arm, StageError> {
        if !self.live {
            return Err(StageError::NoArm);
        }
        let seed = babble_seeds::derive(self.seed, &["arm".into(), stream.into()]);
        Ok(self.arms.open(&format!("arm-{stream}"), seed)?)
    }

    fn stage_dir(&self) -> PathBuf {
        self.arms.dir.clone()
    }

    fn progress(&self, len: u64, unit: &'static str) -> Box<dyn Progress> {
        progress::bar(&self.stage, len, unit, self.quiet, self.arms.status.clone(), self.live)
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    /// Use the stored result when its key matches, else run.
    Auto,
    /// Run regardless of what is stored.
    Force,
}

/// What of the run is not a learned model, by `babble_figures::verdict`'s rules, from
/// the summaries of each kind's canonical instance (the one named after its kind,
/// else its first).
fn not_learned(outcomes: &[StageOutcome]) -> Vec<String> {
    use babble_schemas::summaries::{CmaBabbling, GoalBabbling, OutlierCut, Repeatability, Summary};
    fn of<S: Summary>(outcomes: &[StageOutcome]) -> Option<S> {
        let mut of_kind = outcomes.iter().filter(|o| o.kind == S::KIND);
        let first = of_kind.clone().next();
        of_kind.find(|o| o.stage == S::KIND).or(first).and_then(|o| S::from_json(&o.summary))
    }
    babble_figures::verdict::flags(
        of::<Repeatability>(outcomes).as_ref(),
        of::<GoalBabbling>(outcomes).as_ref(),
        of::<OutlierCut>(outcomes).as_ref(),
        of::<CmaBabbling>(outcomes).as_ref(),
        &[],
    )
    .into_iter()
    .map(|f| f.says)
    .collect()
}

pub fn run(pipeline: &Pipeline, options: &RunOptions) -> Result<RunReport, RunError> {
    let names = pipeline.instance_names();
    let check = |flag: &'static str, name: &str| {
        if names.contains(&name) {
            Ok(())
        } else {
            Err(RunError::UnknownInstance {
                flag,
                name: name.to_string(),
                instances: names.iter().map(|n| n.to_string()).collect(),
            })
        }
    };
    if options.from.is_some() && options.only.is_some() {
        return Err(RunError::FromAndOnly);
    }
    let _lock = RunLock::acquire(&options.out, &names)?;
    let store = RunDir::new(&options.out);
    // Tables a tables-only study dropped are built again from the stage's other tables
    // before anything decides what is stored.
    let mut unrestored = std::collections::BTreeMap::new();
    for name in &names {
        let (_, problems) = crate::derived::restore(&store, name);
        if !problems.is_empty() {
            unrestored.insert(*name, problems.join("; "));
        }
    }
    // What --from/--only rerun, and what they take as stored (checked before anything runs,
    // so a missing table is found before a live stage moves the arm).
    let (rerun, stored): (Vec<&str>, Vec<&str>) = match (&options.from, &options.only) {
        (Some(f), _) => {
            check("--from", f)?;
            let rerun = pipeline.downstream(f);
            (rerun.clone(), names.iter().copied().filter(|n| !rerun.contains(n)).collect())
        }
        (_, Some(o)) => {
            check("--only", o)?;
            (vec![o.as_str()], pipeline.upstream(o))
        }
        _ => (names.clone(), Vec::new()),
    };
    let mut needed: Vec<&str> =
        rerun.iter().flat_map(|r| pipeline.upstream(r)).filter(|u| stored.contains(u)).collect();
    needed.sort_unstable();
    needed.dedup();
    for name in &needed {
        let instance = pipeline.instance(name).expect("a pipeline instance");
        let continued = rerun.iter().any(|r| pipeline.arm_predecessor(r) == Some(name));
        let checked = store
            .trust(name, Want::Reuse { outputs: &instance.stage.outputs() })
            .map_err(|e| e.to_string())
            .and_then(|record| {
                if continued && record.arm_state.is_none() && options.replay.is_none() {
                    Err("it has no arm state to continue from (it was recorded before live stages continued one \
                     arm); rerun it, or give --set arm.fresh_per_stage=true"
                        .to_string())
                } else {
                    Ok(record)
                }
            });
        if let Err(problem) = checked {
            let problem = unrestored.get(name).cloned().unwrap_or(problem);
            let flag = if options.from.is_some() { "--from" } else { "--only" };
            let target = options.from.as_deref().or(options.only.as_deref()).unwrap_or_default();
            return Err(RunError::NotStored { flag, target: target.to_string(), instance: name.to_string(), problem });
        }
    }
    // Every interrupted live stage --resume continues must have been recorded on this
    // arm: checked for all of them before any stage moves it.
    if options.resume && options.replay.is_none() {
        for instance in pipeline.instances.iter().filter(|i| i.stage.live() && rerun.contains(&i.name.as_str())) {
            // The state the stage will continue from, if known now: a predecessor that
            // reruns first (it was interrupted too) is checked when the stage runs.
            let start = match pipeline.arm_predecessor(&instance.name) {
                None => Some(String::new()),
                Some(p) => store.record(p).ok().map(|r| r.arm_state.unwrap_or_default()),
            };
            // A twin that is rerun first is known only then: the stage is checked when it runs.
            let spec = match instance.twin_from.as_deref() {
                Some(source) if rerun.contains(&source) => continue,
                Some(source) => twin_arm(pipeline, &instance.name, source, &store)?.spec,
                None => pipeline.arm.clone(),
            };
            resume_prefix(&store, &instance.name, &spec, start.as_deref())?;
        }
    }
    let mut outcomes = Vec::new();
    for instance in &pipeline.instances {
        let name = instance.name.as_str();
        if rerun.contains(&name) {
            let forced = (options.from.is_some() || options.only.is_some()) && !options.reuse_matching;
            let mode = if forced { Mode::Force } else { Mode::Auto };
            outcomes.push(run_stage(pipeline, instance, &store, mode, options)?);
        } else if options.from.is_some()
            && let Ok(record) = store.trust(name, Want::Reuse { outputs: &instance.stage.outputs() })
        {
            outcomes.push(outcome(&record, "kept"));
        }
    }

    let flags = not_learned(&outcomes);
    let report = RunReport {
        version: BABBLE_VERSION.into(),
        seed: pipeline.seed,
        pipeline_hash: pipeline.source_hash.clone(),
        out: options.out.display().to_string(),
        arm: pipeline.arm.label(),
        stages: outcomes,
        flags,
    };
    store.write_manifest(&report)?;
    Ok(report)
}

fn outcome(record: &StageRecord, status: &str) -> StageOutcome {
    StageOutcome {
        stage: record.stage.clone(),
        kind: record.kind.clone(),
        status: status.into(),
        key: record.key.clone(),
        outputs: record.outputs.clone(),
        summary: record.summary.clone(),
        wall_seconds: record.wall_seconds,
        notes: Vec::new(),
    }
}

/// One instance through its four phases: [`plan`] (what it reads, its key, the arm it
/// drives, whether the stored result stands), [`prepare`] (resume, the stage directory
/// cleared of what the new result replaces), [`execute`] (the stage itself, its outputs
/// checked, its arm's end state) and [`commit`] (tables, arm state and the sealed
/// record, written last).
fn run_stage(
    pipeline: &Pipeline,
    instance: &Instance,
    store: &RunDir,
    mode: Mode,
    options: &RunOptions,
) -> Result<StageOutcome, RunError> {
    let mut plan = plan(pipeline, instance, store, options)?;
    if mode == Mode::Auto
        && let Ok(record) = store.trust(&instance.name, Want::Reuse { outputs: &instance.stage.outputs() })
        && record.key == plan.keyed.key
    {
        return Ok(outcome(&record, "cached"));
    }
    let arms = prepare(pipeline, instance, store, options, &mut plan)?;
    let Plan { keyed, inputs, arm, notes } = plan;
    let executed = execute(instance, options, &keyed, inputs, arm.as_ref(), arms)?;
    let record = commit(instance, store, keyed, executed, &pipeline.commands)?;
    let mut done = outcome(&record, "ran");
    done.notes = notes;
    Ok(done)
}

/// What an instance reads and what its result is keyed by, decided before anything runs.
struct Plan {
    keyed: Keyed,
    inputs: StageInputs,
    /// The arm a live instance drives; None for an offline one.
    arm: Option<ArmPlan>,
    /// What the runner noticed (recovered logs, resumed prefixes).
    notes: Vec<String>,
}

/// What the result is keyed by, and what its record and provenance say made it.
struct Keyed {
    /// Input key ([`InputRef`]) → SHA-256: tables, files, the arm state continued from.
    input_hashes: BTreeMap<String, String>,
    seed: u64,
    /// The configuration as canonical JSON.
    config: String,
    /// The arm's label (live stages only).
    arm: String,
    key: String,
}

/// The tables and files the stage reads, by input contract id.
struct StageInputs {
    tables: BTreeMap<String, Table>,
    /// The file each table was read from, and its SHA-256.
    files: BTreeMap<String, (PathBuf, String)>,
}

fn stage_error(name: &str) -> impl Fn(StageError) -> RunError + '_ {
    move |source| RunError::Stage { stage: name.to_string(), source }
}

fn plan(pipeline: &Pipeline, instance: &Instance, store: &RunDir, options: &RunOptions) -> Result<Plan, RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    let Inputs { mut input_hashes, tables, files, start_state } = read_inputs(instance, store, options)?;
    for file in stage.files() {
        let hash = file_hash(&file).map_err(|e| {
            stage_error(name)(StageError::File { file: file.display().to_string(), message: e.to_string() })
        })?;
        input_hashes.insert(InputRef::File(file.clone()).key(), hash);
    }

    // A replay stands in for the recorded arm, so its key and provenance are the
    // recording's and the replayed tables are byte-identical to the recorded run's.
    let mut notes = Vec::new();
    let arm = if stage.live() {
        // A live stage on a twin reads the twin like a table: its hash keys the stage.
        let twin = match instance.twin_from.as_deref() {
            Some(source) => {
                let twin = twin_arm(pipeline, name, source, store)?;
                input_hashes.insert(twin.key.clone(), twin.hash.clone());
                Some(twin.spec)
            }
            None => None,
        };
        let (mode, logs, spec) = match &options.replay {
            Some(source) => {
                let dir = source.join(name);
                let (logs, recovered) = load_logs(&dir)?;
                notes.extend(recovered);
                let spec = recorded_spec(&logs, &dir)?;
                (ArmMode::Replay, logs, spec)
            }
            None => (ArmMode::Live, Logs::new(), twin.unwrap_or_else(|| pipeline.arm.clone())),
        };
        Some(ArmPlan {
            spec,
            mode,
            start_state,
            logs,
            continues: pipeline.arm_continues(),
            handover: None,
            replayed_end: None,
            record: true,
        })
    } else {
        None
    };
    let seed =
        stage.seed_override().unwrap_or_else(|| babble_seeds::derive(pipeline.seed, &["stage".into(), name.into()]));
    let config = stage.config_json();
    let arm_label = arm.as_ref().map(|a| a.spec.label()).unwrap_or_default();
    let arm_config = match &arm {
        Some(a) => serde_json::to_value(&a.spec).expect("plain data"),
        None => serde_json::Value::Null,
    };
    // The contracts' declarations are not in the kind's code hash: what the stage reads
    // and writes is keyed by their fingerprints, so a change to another contract, or a
    // new one, leaves this stage cached.
    let contracts: BTreeMap<String, String> = stage
        .inputs()
        .into_iter()
        .chain(stage.optional_inputs())
        .chain(stage.outputs())
        .map(|t| (t.id(), t.fingerprint()))
        .collect();
    let key = sha256_hex(
        canonical_json(&serde_json::json!({
            "kind": instance.kind.name,
            "config": serde_json::from_str::<serde_json::Value>(&config).expect("canonical JSON"),
            "inputs": input_hashes,
            "seed": seed,
            "version": BABBLE_VERSION,
            "code": instance.kind.code,
            "contracts": contracts,
            "arm": arm_config,
        }))
        .as_bytes(),
    );
    Ok(Plan {
        keyed: Keyed { input_hashes, seed, config, arm: arm_label, key },
        inputs: StageInputs { tables, files },
        arm,
        notes,
    })
}

/// What an instance's bindings give it, each hashed into its key and provenance.
struct Inputs {
    /// Input key ([`InputRef`]) → SHA-256.
    input_hashes: BTreeMap<String, String>,
    /// Input contract id → the table read.
    tables: BTreeMap<String, Table>,
    /// Input contract id → the file read and its SHA-256.
    files: BTreeMap<String, (PathBuf, String)>,
    /// The arm state bound as `arm`: where the simulated arm this live stage drives starts.
    start_state: Option<String>,
}

/// The bound tables and arm state, read from the run directory even when their stage
/// just ran, so a rerun from stored tables takes exactly the path a full run takes.
fn read_inputs(instance: &Instance, store: &RunDir, options: &RunOptions) -> Result<Inputs, RunError> {
    let name = instance.name.as_str();
    let mut input_hashes = BTreeMap::new();
    let mut inputs = BTreeMap::new();
    let mut files = BTreeMap::new();
    for (schema, producer) in &instance.bindings {
        let (path, hash) = stored_table(store, name, producer, schema)?;
        let (table, _) = read_table(&path, schema)?;
        input_hashes
            .insert(InputRef::Table { instance: producer.clone(), table: schema.name.into() }.key(), hash.clone());
        inputs.insert(schema.id(), table);
        files.insert(schema.id(), (path, hash));
    }
    let start_state = read_arm_state(instance, store, options, &mut input_hashes)?;
    Ok(Inputs { input_hashes, tables: inputs, files, start_state })
}

/// Where `producer`'s table `schema` is and its hash, for `instance` to read: only a
/// table of a finished run of its stage, never a mix of an interrupted rerun's new and
/// old files, nor a file changed since.
fn stored_table(
    store: &RunDir,
    instance: &str,
    producer: &str,
    schema: &'static TableSchema,
) -> Result<(PathBuf, String), RunError> {
    let path = store.table_path(producer, schema);
    let hash = file_hash(&path).map_err(|_| RunError::InputMissing {
        instance: instance.into(),
        table: schema.id(),
        producer: producer.into(),
        path: path.display().to_string(),
    })?;
    if store.record(producer).ok().as_ref().and_then(|r| r.outputs.get(schema.name)) != Some(&hash) {
        return Err(RunError::InputChanged { producer: producer.into(), path: path.display().to_string() });
    }
    Ok((path, hash))
}

/// The arm state bound as the instance's `arm` input: the end state of the live
/// instance whose simulated arm it continues, checked against that instance's record
/// like a table.
fn read_arm_state(
    instance: &Instance,
    store: &RunDir,
    options: &RunOptions,
    input_hashes: &mut BTreeMap<String, String>,
) -> Result<Option<String>, RunError> {
    let name = instance.name.as_str();
    let Some(pred) = instance.arm_from.as_deref() else { return Ok(None) };
    let path = store.arm_state_path(pred);
    match babble_files::read_text(&path, babble_files::RECORD_LIMIT, "arm state") {
        Ok(text) => {
            let hash = babble_schemas::sha256_hex(text.as_bytes());
            if store.record(pred).ok().and_then(|r| r.arm_state).as_ref() != Some(&hash) {
                return Err(RunError::InputChanged { producer: pred.into(), path: path.display().to_string() });
            }
            input_hashes.insert(InputRef::ArmState { producer: pred.to_string() }.key(), hash);
            Ok(Some(text))
        }
        // A recording made before arms continued has no state to replay from.
        Err(_) if options.replay.is_some() && store.record(pred).is_ok_and(|r| r.arm_state.is_none()) => Ok(None),
        Err(_) => Err(RunError::InputMissing {
            instance: name.into(),
            table: format!("the arm state it continues from ({})", babble_rundir::ARM_STATE),
            producer: pred.into(),
            path: path.display().to_string(),
        }),
    }
}

/// The arm a live instance on a twin drives, and the twin table's input key and hash.
struct TwinArm {
    spec: ArmSpec,
    key: String,
    hash: String,
}

/// The configured arm on the twin instance `source` wrote (`[arm] preset =
/// "stage:NAME"`): the arm resource's input ([`ArmSpec::RESOURCE`]), checked against
/// `source`'s record like any table and its parameters like a preset file's, before
/// the arm is opened.
fn twin_arm(pipeline: &Pipeline, instance: &str, source: &str, store: &RunDir) -> Result<TwinArm, RunError> {
    let (path, hash) = stored_table(store, instance, source, ArmSpec::RESOURCE)?;
    let (table, _) = read_table(&path, ArmSpec::RESOURCE)?;
    let spec = pipeline.arm.with_resource(&table, &path.display().to_string(), &hash).map_err(|e| {
        stage_error(instance)(StageError::Arm(babble_arm::ArmError::Preset(format!("the twin it runs on: {e}"))))
    })?;
    let key = InputRef::Table { instance: source.into(), table: ArmSpec::RESOURCE.name.into() }.key();
    Ok(TwinArm { spec, key, hash })
}

/// Before the stage runs: a resumed stage continues its recorded prefix, a replay's
/// end state is read, the state a stage that never opens its arm hands on is decided,
/// and the stage's directory is cleared of what the new result replaces. Returns the
/// arms the stage opens.
fn prepare(
    pipeline: &Pipeline,
    instance: &Instance,
    store: &RunDir,
    options: &RunOptions,
    plan: &mut Plan,
) -> Result<StageArms, RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    let mut keep_logs = false;
    if let Some(arm) = &mut plan.arm {
        let start_hash =
            arm.start_state.as_deref().map(|s| babble_schemas::sha256_hex(s.as_bytes())).unwrap_or_default();
        if options.resume
            && arm.mode == ArmMode::Live
            && let Some((recorded, resumed)) = resume_prefix(store, name, &arm.spec, Some(start_hash.as_str()))?
        {
            plan.notes.extend(resumed);
            arm.mode = ArmMode::Resume;
            arm.logs = recorded;
        }
        // A replay in place answers from the logs the directory holds: they stay.
        let in_place = arm.mode == ArmMode::Replay
            && options.replay.as_ref().is_some_and(|src| same_dir(&src.join(name), &store.stage_dir(name)));
        arm.record = !in_place;
        // What a replayed stage's arm ended in is what the recorded one ended in (read
        // before the directory is cleared: a replay in place reads its own).
        if let Some(source) = options.replay.as_ref().filter(|_| arm.mode == ArmMode::Replay && arm.continues) {
            let source = RunDir::new(source);
            let recorded = source.record(name).ok().and_then(|r| r.arm_state);
            let path = source.arm_state_path(name);
            arm.replayed_end = match babble_files::read_text(&path, babble_files::RECORD_LIMIT, "arm state") {
                Ok(text) if recorded.as_deref() == Some(&babble_schemas::sha256_hex(text.as_bytes())) => Some(text),
                Ok(_) | Err(_) if recorded.is_some() => {
                    return Err(RunError::InputChanged { producer: name.into(), path: path.display().to_string() });
                }
                _ => None,
            };
        }
        arm.prepare_handover(plan.keyed.seed);
        // A resumed stage keeps its logs: they are the prefix it continues from.
        keep_logs = arm.mode == ArmMode::Resume || in_place;
    }
    if !options.quiet {
        for n in &plan.notes {
            eprintln!("{name}: {n}");
        }
    }
    store.invalidate(name, &stage.outputs(), keep_logs)?;
    let dir = store.stage_dir(name);
    Ok(match &mut plan.arm {
        Some(arm) => arm.arms(name, &dir),
        // An offline stage cannot open an arm (its context refuses): these are never used.
        None => ArmPlan {
            spec: pipeline.arm.clone(),
            mode: ArmMode::Live,
            start_state: None,
            logs: Logs::new(),
            continues: false,
            handover: None,
            replayed_end: None,
            record: false,
        }
        .arms(name, &dir),
    })
}

/// What a stage returned, and the arm state it hands on.
struct Executed {
    out: babble_stage::Outputs,
    arm_state: Option<String>,
    wall_seconds: f64,
}

fn execute(
    instance: &Instance,
    options: &RunOptions,
    keyed: &Keyed,
    inputs: StageInputs,
    arm: Option<&ArmPlan>,
    arms: StageArms,
) -> Result<Executed, RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    let fail = stage_error(name);
    let started = Instant::now();
    let end_state = arms.end_state.clone();
    let mut ctx = RunContext {
        stage: name.to_string(),
        seed: keyed.seed,
        inputs: inputs.tables,
        files: inputs.files,
        arms,
        live: stage.live(),
        opened: false,
        quiet: options.quiet,
    };
    let out = stage.run(&mut ctx).map_err(&fail)?;
    if ctx.arms.mode == ArmMode::Replay {
        ctx.arms.check_replay_used().map_err(|e| fail(StageError::Arm(babble_arm::ArmError::Replay(e.to_string()))))?;
    }
    drop(ctx);
    let wall_seconds = started.elapsed().as_secs_f64();

    let mut declared: Vec<String> = stage.outputs().iter().map(|s| s.id()).collect();
    let mut written: Vec<String> = out.tables.iter().map(|t| t.schema.id()).collect();
    declared.sort_unstable();
    written.sort_unstable();
    if declared != written {
        return Err(fail(StageError::WrongOutputs { written, declared }));
    }
    // Readers take a summary by its kind's type: one of another shape would read as
    // "not evaluated" later, so it is refused now, before anything is written.
    (instance.kind.fits)(&out.summary).map_err(|e| fail(StageError::WrongSummary(e)))?;
    // Where this stage's arm stopped (or, if it never opened it, what it hands on).
    let ended = end_state.lock().ok().and_then(|mut s| s.take());
    let arm_state = arm.and_then(|a| a.end_state(ended));
    Ok(Executed { out, arm_state, wall_seconds })
}

/// Write what the stage produced: the arm state the next live stage continues from,
/// the tables with their provenance, and last the sealed record.
fn commit(
    instance: &Instance,
    store: &RunDir,
    keyed: Keyed,
    mut executed: Executed,
    commands: &babble_schemas::Commands,
) -> Result<StageRecord, RunError> {
    let name = instance.name.as_str();
    let arm_state = match &executed.arm_state {
        Some(text) => {
            store.write_arm_state(name, text)?;
            Some(babble_schemas::sha256_hex(text.as_bytes()))
        }
        None => None,
    };
    let origin = Origin {
        stage: name.into(),
        kind: instance.kind.name.into(),
        config: keyed.config.clone(),
        inputs: keyed.input_hashes,
        seed: keyed.seed,
        arm: keyed.arm,
    };
    // Each table is its own file: they are encoded side by side.
    let dir = store.stage_dir(name);
    // Stamped with the arm's command unit and range: a posture outside them is refused
    // here. A recording's table (ingest) keeps the recorded arm's.
    executed.out.tables = std::mem::take(&mut executed.out.tables)
        .into_iter()
        .map(|table| table.on_pipeline_arm(commands))
        .collect::<Result<_, _>>()?;
    let written: Vec<_> = executed.out.tables.par_iter().map(|table| origin.write(&dir, table)).collect();
    let mut outputs = BTreeMap::new();
    for (table, hash) in executed.out.tables.iter().zip(written) {
        outputs.insert(table.schema.name.to_string(), hash?);
    }
    let record = StageRecord {
        stage: name.into(),
        kind: instance.kind.name.into(),
        code: instance.kind.code.into(),
        key: keyed.key,
        config: serde_json::from_str(&keyed.config).expect("canonical JSON"),
        seed: keyed.seed,
        version: BABBLE_VERSION.into(),
        arm: origin.arm,
        inputs: origin.inputs,
        outputs,
        arm_state,
        summary: executed.out.summary,
        wall_seconds: executed.wall_seconds,
    };
    store.write_record(&record)?;
    Ok(record)
}

/// What `--resume` continues `name` from: its recorded logs, if the stage was
/// interrupted (it has logs but no record; a finished stage reruns afresh when its key
/// changed), after checking they were recorded on this arm with these safety settings,
/// continuing from the arm state whose hash is `start` (`""`: a fresh arm; None: not
/// known yet, as when the predecessor reruns first).
fn resume_prefix(
    store: &RunDir,
    name: &str,
    spec: &ArmSpec,
    start: Option<&str>,
) -> Result<Option<(Logs, Vec<String>)>, RunError> {
    if store.record(name).is_ok() {
        return Ok(None);
    }
    let dir = store.stage_dir(name);
    let (recorded, mut notes) = load_logs(&dir)?;
    if recorded.is_empty() {
        return Ok(None);
    }
    let was = recorded_spec(&recorded, &dir)?;
    if was.label() != spec.label() || was.safety != spec.safety {
        return Err(RunError::ResumeArmChanged {
            instance: name.into(),
            recorded: format!("{} (safety {:?})", was.label(), was.safety),
            configured: format!("{} (safety {:?})", spec.label(), spec.safety),
        });
    }
    // The prefix was recorded on an arm that started from a given state; a rerun
    // predecessor (or a toggled fresh_per_stage) would make the catch-up diverge.
    let recorded_start =
        recorded.get("arm").and_then(|s| s.first()).and_then(|s| s.babble().ok()).and_then(|m| m.arm_start);
    if let (Some(was_start), Some(start)) = (recorded_start, start)
        && was_start.as_str() != start
    {
        return Err(RunError::ResumeArmChanged {
            instance: name.into(),
            recorded: format!("an arm continued from state {}", short(&was_start)),
            configured: format!("an arm continued from state {}", short(start)),
        });
    }
    for (base, segments) in &recorded {
        let answered = |s: &babble_log::Recording| {
            s.interactions.iter().filter(|i| matches!(i.outcome, babble_log::Outcome::Observed(_))).count()
        };
        let commands: usize = segments.iter().map(answered).sum();
        notes.push(format!(
            "resumed {base}: {commands} answered commands in {} segment(s) replayed, continuing on {} in {}",
            segments.len(),
            spec.label(),
            babble_log::segment_path(&dir, base, next_segment(&dir, base)).display()
        ));
    }
    Ok(Some((recorded, notes)))
}

fn short(hash: &str) -> &str {
    if hash.is_empty() { "(a fresh arm)" } else { &hash[..hash.len().min(12)] }
}

/// Whether two paths name the same directory (after resolving links and `..`).
fn same_dir(a: &std::path::Path, b: &std::path::Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arm_spec::ArmSpec;

    #[test]
    fn only_a_live_stage_opens_the_arm() {
        let dir = tempfile::tempdir().unwrap();
        let arms = StageArms {
            mode: ArmMode::Live,
            spec: ArmSpec::default(),
            stage: "x".into(),
            dir: dir.path().into(),
            logs: Logs::new(),
            record: true,
            used: Default::default(),
            start_state: None,
            end_state: Default::default(),
            status: Default::default(),
        };
        let mut ctx = RunContext {
            stage: "x".into(),
            seed: 1,
            inputs: BTreeMap::new(),
            files: BTreeMap::new(),
            arms,
            live: false,
            opened: false,
            quiet: true,
        };
        assert!(matches!(ctx.open_arm(), Err(StageError::NoArm)));
        assert!(matches!(ctx.open_arm_stream(3), Err(StageError::NoArm)));
        ctx.live = true;
        let mut arm = ctx.open_arm().unwrap();
        assert!(matches!(ctx.open_arm(), Err(StageError::Arm(_))), "one arm per stage");
        // Every command of every arm of the stage counts towards its robot time.
        let home = arm.info().home.clone();
        for _ in 0..3 {
            arm.forward(&home).unwrap();
        }
        let mut stream = ctx.open_arm_stream(1).unwrap();
        stream.forward(&home).unwrap();
        assert_eq!(ctx.arms.status.commands(), 4);
        assert!((ctx.arms.status.period() - 0.2).abs() < 1e-12, "the paper arm's 5 Hz");
    }
}
