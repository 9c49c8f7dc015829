//! The executor: order, caching, partial reruns, provenance.

use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use babble_arm::Arm;
use babble_schemas::calibrate::TWIN;
use babble_schemas::{BABBLE_VERSION, Origin, Table, TableSchema, canonical_json, file_hash, read_table, sha256_hex};
use babble_stage::{Context, Progress, StageError};

use crate::RunError;
use crate::RunLock;
use crate::arms::{ArmMode, Logs, StageArms, load_logs, next_segment, recorded_spec};
use crate::pipeline::{ArmSpec, Instance, Pipeline};
use crate::progress;
use crate::store::{Store, write_json_atomic};
use babble_rundir::{InputRef, MANIFEST, RunReport, StageOutcome, StageRecord};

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
    let _lock = RunLock::acquire(&options.out)?;
    let store = Store::new(&options.out);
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
        let checked = store.check(name, &instance.stage.outputs()).and_then(|record| {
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
                Some(p) => store.record(p).map(|r| r.arm_state.unwrap_or_default()),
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
            && let Some(record) = store.intact(name, &instance.stage.outputs())
        {
            outcomes.push(outcome(&record, "kept"));
        }
    }

    let report = RunReport {
        version: BABBLE_VERSION.into(),
        seed: pipeline.seed,
        pipeline_hash: pipeline.source_hash.clone(),
        out: options.out.display().to_string(),
        arm: pipeline.arm.label(),
        stages: outcomes,
    };
    write_json_atomic(&options.out.join(MANIFEST), &report)?;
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

/// One instance through its four phases: [`plan`] (what it reads, its key, whether the
/// stored result stands), [`prepare`] (the arm it drives: live, resumed or replayed),
/// [`execute`] (the stage itself, its outputs checked) and [`commit`] (tables, arm
/// state and the sealed record, written last).
fn run_stage(
    pipeline: &Pipeline,
    instance: &Instance,
    store: &Store,
    mode: Mode,
    options: &RunOptions,
) -> Result<StageOutcome, RunError> {
    let plan = plan(pipeline, instance, store, options)?;
    if mode == Mode::Auto
        && let Some(record) = store.intact(&instance.name, &instance.stage.outputs())
        && record.key == plan.key
    {
        return Ok(outcome(&record, "cached"));
    }
    let (mut plan, arms) = prepare(pipeline, instance, store, options, plan)?;
    let executed = execute(instance, options, &mut plan, arms)?;
    let notes = std::mem::take(&mut plan.notes);
    let record = commit(pipeline, instance, store, plan, executed)?;
    let mut done = outcome(&record, "ran");
    done.notes = notes;
    Ok(done)
}

/// What an instance reads and what its result is keyed by, decided before anything runs.
struct Plan {
    /// Input key ([`InputRef`]) → SHA-256: tables, files, the arm state continued from.
    input_hashes: BTreeMap<String, String>,
    /// Input contract id → the table read.
    inputs: BTreeMap<String, Table>,
    /// Input contract id → the file read and its SHA-256.
    files: BTreeMap<String, (PathBuf, String)>,
    /// The simulated arm state this live stage continues from.
    start_state: Option<String>,
    arm_mode: ArmMode,
    logs: Logs,
    spec: ArmSpec,
    notes: Vec<String>,
    seed: u64,
    config: String,
    /// The arm's label (live stages only).
    arm: String,
    key: String,
    /// A replayed stage's recorded end state (set by [`prepare`]).
    replayed_state: Option<String>,
}

fn stage_error(name: &str) -> impl Fn(StageError) -> RunError + '_ {
    move |source| RunError::Stage { stage: name.to_string(), source }
}

fn plan(pipeline: &Pipeline, instance: &Instance, store: &Store, options: &RunOptions) -> Result<Plan, RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    let Inputs { mut input_hashes, tables: inputs, files, start_state } = read_inputs(instance, store, options)?;
    for file in stage.files() {
        let hash = file_hash(&file).map_err(|e| {
            stage_error(name)(StageError::File { file: file.display().to_string(), message: e.to_string() })
        })?;
        input_hashes.insert(InputRef::File(file.clone()).key(), hash);
    }

    // A replay stands in for the recorded arm, so its key and provenance are the
    // recording's and the replayed tables are byte-identical to the recorded run's.
    let mut notes = Vec::new();
    // A live stage on a twin reads the twin like a table: its hash keys the stage.
    let twin = match instance.twin_from.as_deref() {
        Some(source) if stage.live() => {
            let twin = twin_arm(pipeline, name, source, store)?;
            input_hashes.insert(twin.key.clone(), twin.hash.clone());
            Some(twin.spec)
        }
        _ => None,
    };
    let (arm_mode, logs, spec) = match &options.replay {
        Some(source) if stage.live() => {
            let dir = source.join(name);
            let (logs, recovered) = load_logs(&dir)?;
            notes.extend(recovered);
            let spec = recorded_spec(&logs, &dir)?;
            (ArmMode::Replay, logs, spec)
        }
        _ => (ArmMode::Live, Logs::new(), twin.unwrap_or_else(|| pipeline.arm.clone())),
    };
    let seed =
        stage.seed_override().unwrap_or_else(|| babble_seeds::derive(pipeline.seed, &["stage".into(), name.into()]));
    let config = stage.config_json();
    let arm = if stage.live() { spec.label() } else { String::new() };
    let arm_config =
        if stage.live() { serde_json::to_value(&spec).expect("plain data") } else { serde_json::Value::Null };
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
        input_hashes,
        inputs,
        files,
        start_state,
        arm_mode,
        logs,
        spec,
        notes,
        seed,
        config,
        arm,
        key,
        replayed_state: None,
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
fn read_inputs(instance: &Instance, store: &Store, options: &RunOptions) -> Result<Inputs, RunError> {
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
    store: &Store,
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
    if store.record(producer).as_ref().and_then(|r| r.outputs.get(schema.name)) != Some(&hash) {
        return Err(RunError::InputChanged { producer: producer.into(), path: path.display().to_string() });
    }
    Ok((path, hash))
}

/// The arm state bound as the instance's `arm` input: the end state of the live
/// instance whose simulated arm it continues, checked against that instance's record
/// like a table.
fn read_arm_state(
    instance: &Instance,
    store: &Store,
    options: &RunOptions,
    input_hashes: &mut BTreeMap<String, String>,
) -> Result<Option<String>, RunError> {
    let name = instance.name.as_str();
    let Some(pred) = instance.arm_from.as_deref() else { return Ok(None) };
    let path = store.arm_state_path(pred);
    match std::fs::read_to_string(&path) {
        Ok(text) => {
            let hash = babble_schemas::sha256_hex(text.as_bytes());
            if store.record(pred).and_then(|r| r.arm_state).as_ref() != Some(&hash) {
                return Err(RunError::InputChanged { producer: pred.into(), path: path.display().to_string() });
            }
            input_hashes.insert(InputRef::ArmState { producer: pred.to_string() }.key(), hash);
            Ok(Some(text))
        }
        // A recording made before arms continued has no state to replay from.
        Err(_) if options.replay.is_some() && store.record(pred).is_some_and(|r| r.arm_state.is_none()) => Ok(None),
        Err(_) => Err(RunError::InputMissing {
            instance: name.into(),
            table: "the arm state it continues from (arm_state.json)".into(),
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

/// The configured arm with the twin instance `source` wrote (`[arm] preset =
/// "stage:NAME"`), its table checked against `source`'s record like any input and its
/// parameters like a preset file's, before the arm is opened.
fn twin_arm(pipeline: &Pipeline, instance: &str, source: &str, store: &Store) -> Result<TwinArm, RunError> {
    let (path, hash) = stored_table(store, instance, source, &TWIN)?;
    let (table, _) = read_table(&path, &TWIN)?;
    let params = babble_calibrate::twin::params(&table, &path.display().to_string()).map_err(|e| {
        stage_error(instance)(StageError::Arm(babble_arm::ArmError::Preset(format!("the twin it runs on: {e}"))))
    })?;
    let mut spec = pipeline.arm.clone();
    spec.preset_sha256 = Some(hash.clone());
    spec.twin = Some(params);
    Ok(TwinArm { spec, key: InputRef::Table { instance: source.into(), table: TWIN.name.into() }.key(), hash })
}

/// The arm the stage will drive: a resumed stage continues its recorded prefix; the
/// stage's directory is cleared of what the new result replaces.
fn prepare(
    pipeline: &Pipeline,
    instance: &Instance,
    store: &Store,
    options: &RunOptions,
    mut plan: Plan,
) -> Result<(Plan, StageArms), RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    let start_hash = plan.start_state.as_deref().map(|s| babble_schemas::sha256_hex(s.as_bytes())).unwrap_or_default();
    if options.resume
        && stage.live()
        && plan.arm_mode == ArmMode::Live
        && let Some((recorded, resumed)) = resume_prefix(store, name, &plan.spec, Some(start_hash.as_str()))?
    {
        plan.notes.extend(resumed);
        plan.arm_mode = ArmMode::Resume;
        plan.logs = recorded;
    }
    if !options.quiet {
        for n in &plan.notes {
            eprintln!("{name}: {n}");
        }
    }
    // A resumed stage keeps its logs: they are the prefix it continues from; so does a
    // replay in place: the logs it answers from are the recording.
    let in_place = plan.arm_mode == ArmMode::Replay
        && options.replay.as_ref().is_some_and(|src| same_dir(&src.join(name), &store.stage_dir(name)));
    // What a replayed stage's arm ended in is what the recorded one ended in (read
    // before the directory is cleared: a replay in place reads its own).
    plan.replayed_state = match &options.replay {
        Some(source) if plan.arm_mode == ArmMode::Replay && pipeline.arm_continues() => {
            let recorded = Store::new(source).record(name).and_then(|r| r.arm_state);
            let path = source.join(name).join(babble_rundir::ARM_STATE);
            match std::fs::read_to_string(&path) {
                Ok(text) if recorded.as_deref() == Some(&babble_schemas::sha256_hex(text.as_bytes())) => Some(text),
                Ok(_) | Err(_) if recorded.is_some() => {
                    return Err(RunError::InputChanged { producer: name.into(), path: path.display().to_string() });
                }
                _ => None,
            }
        }
        _ => None,
    };
    store.invalidate(name, &stage.outputs(), plan.arm_mode == ArmMode::Resume || in_place)?;
    let arms = StageArms {
        mode: plan.arm_mode,
        spec: plan.spec.clone(),
        stage: name.to_string(),
        dir: store.stage_dir(name),
        logs: std::mem::take(&mut plan.logs),
        record: !in_place,
        used: Default::default(),
        start_state: plan.start_state.clone(),
        end_state: Default::default(),
        status: Default::default(),
    };
    Ok((plan, arms))
}

/// What a stage returned, and where its arm ended.
struct Executed {
    out: babble_stage::Outputs,
    end_state: Option<String>,
    wall_seconds: f64,
}

fn execute(instance: &Instance, options: &RunOptions, plan: &mut Plan, arms: StageArms) -> Result<Executed, RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    let fail = stage_error(name);
    let started = Instant::now();
    let end_state = arms.end_state.clone();
    let mut ctx = RunContext {
        stage: name.to_string(),
        seed: plan.seed,
        inputs: std::mem::take(&mut plan.inputs),
        files: std::mem::take(&mut plan.files),
        arms,
        live: stage.live(),
        opened: false,
        quiet: options.quiet,
    };
    let out = stage.run(&mut ctx).map_err(&fail)?;
    if ctx.arms.mode == ArmMode::Replay {
        ctx.arms.check_replay_used().map_err(|e| fail(StageError::Arm(babble_arm::ArmError::Replay(e))))?;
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
    babble_schemas::summaries::fits_kind(instance.kind.name, &out.summary)
        .map_err(|message| fail(StageError::WrongSummary { message }))?;
    let end_state = end_state.lock().ok().and_then(|mut s| s.take());
    Ok(Executed { out, end_state, wall_seconds })
}

/// Write what the stage produced: the arm state the next live stage continues from,
/// the tables with their provenance, and last the sealed record.
fn commit(
    pipeline: &Pipeline,
    instance: &Instance,
    store: &Store,
    plan: Plan,
    executed: Executed,
) -> Result<StageRecord, RunError> {
    let name = instance.name.as_str();
    let stage = instance.stage.as_ref();
    // Where this stage's arm stopped (or, if it never opened it, where it was handed over).
    let arm_state = if stage.live() && pipeline.arm_continues() {
        let ended = if plan.arm_mode == ArmMode::Replay {
            plan.replayed_state
        } else {
            executed.end_state.or(plan.start_state).or_else(|| {
                // The first live stage left its arm unopened: hand on the fresh arm it
                // would have opened, so the next stage starts where the experiment does.
                let seed = babble_seeds::derive(plan.seed, &["arm".into()]);
                plan.spec.open_plant_at(seed, None).ok().and_then(|p| p.save_state())
            })
        };
        match ended {
            Some(text) => {
                let path = store.arm_state_path(name);
                babble_schemas::write_atomic(&path, text.as_bytes())?;
                Some(babble_schemas::sha256_hex(text.as_bytes()))
            }
            None => None,
        }
    } else {
        None
    };
    let origin = Origin {
        stage: name.into(),
        kind: instance.kind.name.into(),
        config: plan.config.clone(),
        inputs: plan.input_hashes,
        seed: plan.seed,
        arm: plan.arm,
    };
    // Each table is its own file: they are encoded side by side.
    let dir = store.stage_dir(name);
    let written: Vec<_> = executed.out.tables.par_iter().map(|table| origin.write(&dir, table)).collect();
    let mut outputs = BTreeMap::new();
    for (table, hash) in executed.out.tables.iter().zip(written) {
        outputs.insert(table.schema.name.to_string(), hash?);
    }
    let record = StageRecord {
        stage: name.into(),
        kind: instance.kind.name.into(),
        code: instance.kind.code.into(),
        key: plan.key,
        config: serde_json::from_str(&plan.config).expect("canonical JSON"),
        seed: plan.seed,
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
    store: &Store,
    name: &str,
    spec: &ArmSpec,
    start: Option<&str>,
) -> Result<Option<(Logs, Vec<String>)>, RunError> {
    if store.record(name).is_some() {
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
    use crate::pipeline::ArmSpec;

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
