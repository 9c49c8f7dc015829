//! Pipeline files (`pipelines/*.toml`): the seed, the arm, and each stage's parameters.

use std::collections::BTreeMap;
use std::path::Path;

use babble_schemas::TableSchema;
use babble_stage::{Stage, StageKind};
use serde::Deserialize;

use crate::RunError;
use crate::arm_spec::ArmSpec;
use crate::registry;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PipelineFile {
    /// Pipeline seed; every stage's seed is derived from it and the instance's name.
    seed: u64,
    #[serde(default)]
    arm: ArmSpec,
    /// `[stages.NAME]` tables in file order (ties of the execution order follow it).
    #[serde(default)]
    stages: toml::Table,
}

/// One `[stages.NAME]` of a pipeline: an instance of a stage kind, built from its
/// configuration, with every input contract bound to the instance that produces it.
pub struct Instance {
    pub name: String,
    pub kind: &'static StageKind,
    pub stage: Box<dyn Stage>,
    /// Each input contract and the instance it is read from, in the stage's input order.
    pub bindings: Vec<(&'static TableSchema, String)>,
    /// The live instance whose arm this live instance continues: its end state
    /// (`babble_rundir::ARM_STATE`) is an input like a table, bound as `arm` (see [`ARM_INPUT`]).
    pub arm_from: Option<String>,
    /// For a live instance on a twin (`[arm] preset = "stage:NAME"`): NAME, whose
    /// `calibrate/twin` table is the arm it drives, an input like a table.
    pub twin_from: Option<String>,
}

impl Instance {
    /// The instance an input contract is read from.
    pub fn producer(&self, schema: &TableSchema) -> Option<&str> {
        self.bindings.iter().find(|(s, _)| s.kind == schema.kind && s.name == schema.name).map(|(_, p)| p.as_str())
    }
}

/// A parsed and fully validated pipeline: every instance built from its config, every
/// input bound, the order derived, the arm checked — before anything moves.
pub struct Pipeline {
    pub seed: u64,
    pub arm: ArmSpec,
    /// Instances in execution order (topological over the bindings; ties in file order).
    pub instances: Vec<Instance>,
    /// SHA-256 of the file as given plus the overrides.
    pub source_hash: String,
    /// The unit and range of the arm's commands: every table the run writes is stamped
    /// with them (its command columns checked against that range).
    pub commands: babble_schemas::Commands,
}

/// What is wrong with a pipeline's stage graph; each names the instance and the table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GraphError {
    #[error("[stages.{instance}]: unknown stage kind `{kind}`; valid kinds: {}", known.join(", "))]
    UnknownKind { instance: String, kind: String, known: Vec<&'static str> },
    #[error("[stages.{instance}]: `{name}` is not a valid instance name; use lower-case letters, digits, `-` and `_`")]
    BadName { instance: String, name: String },
    #[error("[stages.{instance}] reads `{table}`, but no instance in the pipeline writes it; add [stages.{kind}]")]
    MissingProducer { instance: String, table: String, kind: String },
    #[error(
        "[stages.{instance}] reads `{table}`, which instances {} produce; bind one with \
         [stages.{instance}.inputs] \"{table}\" = \"NAME\"",
        candidates.iter().map(|c| format!("`{c}`")).collect::<Vec<_>>().join(", ")
    )]
    Ambiguous { instance: String, table: String, candidates: Vec<String> },
    #[error("[stages.{instance}.inputs] \"{table}\" = \"{target}\": {why}")]
    BadBinding { instance: String, table: String, target: String, why: String },
    #[error("the stages form a cycle, each reading the next: {}", instances.join(" → "))]
    Cycle { instances: Vec<String> },
    #[error("[arm] preset = \"stage:{name}\": {why}")]
    TwinSource { name: String, why: String },
}

/// The longest `--set KEY=VALUE` (a value is a number, a name, a path or a short list).
pub const MAX_SET_BYTES: usize = 64 << 10;

impl Pipeline {
    /// Load a pipeline file, or a shipped pipeline by name (`paper`; see [`PipelineSource`]).
    pub fn load(path: &Path, sets: &[String]) -> Result<Self, RunError> {
        let source = crate::PipelineSource::resolve(path)?;
        Self::parse(&source.text()?, &source.origin(), sets)
    }

    /// The checked arm of a pipeline file, or of a file that only describes an arm
    /// (`[arm]`, no seed, no stages), with `--set` overrides applied as `babble run`
    /// applies them: what `babble arm info`, `arm scale`, `sim-arm` and `truth` need, so a
    /// researcher can look at a new arm before writing any stage. Its stages, if any,
    /// are not built; a file without `[arm]` describes the default (paper) arm, as
    /// `babble run` would.
    pub fn load_arm(path: &Path, sets: &[String]) -> Result<ArmSpec, RunError> {
        let source = crate::PipelineSource::resolve(path)?;
        let origin = source.origin();
        let bad = |msg: String| RunError::Pipeline(babble_files::cut(&format!("{origin}: {msg}")));
        let mut table: toml::Table = toml::from_str(&source.text()?).map_err(|e| bad(e.to_string()))?;
        // An arm's file needs no seed: the commands that read it take their own.
        table.entry("seed").or_insert(toml::Value::Integer(0));
        let mut file: PipelineFile = table.try_into().map_err(|e: toml::de::Error| bad(e.to_string()))?;
        apply_sets(&mut file, sets).map_err(|e| bad(e.to_string()))?;
        settle_arm(&mut file.arm, bad)?;
        Ok(file.arm)
    }

    pub fn parse(text: &str, origin: &str, sets: &[String]) -> Result<Self, RunError> {
        // A parser echoes the offending line, and a --set its value: cut to a readable length.
        let bad = |msg: String| RunError::Pipeline(babble_files::cut(&format!("{origin}: {msg}")));
        let graph = |error: GraphError| RunError::Graph { origin: origin.to_string(), error };
        let mut file: PipelineFile = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
        apply_sets(&mut file, sets).map_err(|e| bad(e.to_string()))?;
        // Check the arm now, before any stage moves it.
        let facts = settle_arm(&mut file.arm, bad)?;
        let muscles = facts.muscles;
        if file.stages.is_empty() {
            return Err(bad(format!(
                "no stages; add a table such as [stages.goal-space] (valid kinds: {})",
                registry::names().join(", ")
            )));
        }
        let mut declared = Vec::new();
        for (name, value) in &file.stages {
            declared.push(declare(name, value, &facts).map_err(|e| match e {
                Declare::Graph(error) => graph(error),
                Declare::Config(error) => RunError::Config { origin: origin.into(), instance: name.clone(), error },
                Declare::Bad(msg) => bad(msg),
            })?);
        }
        // Settings that would need more memory than the machine has fail now, not hours
        // into a run by aborting.
        if let Some(available) = crate::memory::available_bytes() {
            for d in &declared {
                if let Some(f) =
                    d.stage.footprint(muscles).into_iter().find(|f| f.bytes.is_nan() || f.bytes > available)
                {
                    let error = babble_stage::ConfigError::key(
                        f.keys,
                        format!(
                            "these settings need about {} at once on an arm of {muscles} muscles, more than the {} \
                             this machine has available; lower them, or run on a larger machine",
                            crate::memory::describe(f.bytes),
                            crate::memory::describe(available)
                        ),
                    );
                    return Err(RunError::Config { origin: origin.into(), instance: d.name.clone(), error });
                }
            }
        }
        let producers: Vec<Producer> = declared
            .iter()
            .map(|d| Producer {
                name: &d.name,
                kind: d.kind.name,
                writes: d.stage.outputs().iter().map(|s| s.id()).collect(),
            })
            .collect();
        let bound: Vec<Bindings> =
            declared.iter().map(|d| bind(d, &producers)).collect::<Result<_, _>>().map_err(graph)?;
        let index = |name: &str| declared.iter().position(|d| d.name == name).expect("bound to a declared instance");
        let mut deps: Vec<Vec<usize>> = bound.iter().map(|b| b.iter().map(|(_, p)| index(p)).collect()).collect();
        let names: Vec<String> = declared.iter().map(|d| d.name.clone()).collect();
        // The arm's continuity is bound after the tables: by default along their order.
        let by_tables = order(&deps, &names).map_err(graph)?;
        let continues = file.arm.continues();
        let arms: Vec<Option<String>> = (0..declared.len())
            .map(|i| bind_arm(i, &declared, &by_tables, continues))
            .collect::<Result<_, _>>()
            .map_err(graph)?;
        for (d, arm) in deps.iter_mut().zip(&arms) {
            d.extend(arm.as_deref().map(index));
        }
        // A twin is an input of every live instance: each runs after the instance that
        // writes it, and reruns when it changes.
        let twin = file.arm.twin_source().map(|name| twin_source(name, &declared)).transpose().map_err(graph)?;
        let twins: Vec<Option<String>> = declared.iter().map(|d| twin.clone().filter(|_| d.stage.live())).collect();
        for (d, t) in deps.iter_mut().zip(&twins) {
            d.extend(t.as_deref().map(index));
        }
        let order = order(&deps, &names).map_err(graph)?;
        let bound: Vec<Bound> = bound.into_iter().zip(arms).zip(twins).map(|((b, a), t)| (b, a, t)).collect();
        let mut slots: Vec<Option<(Declared, Bound)>> = declared.into_iter().zip(bound).map(Some).collect();
        let instances = order
            .into_iter()
            .map(|i| {
                let (d, (bindings, arm_from, twin_from)) = slots[i].take().expect("each placed once");
                Instance { name: d.name, kind: d.kind, stage: d.stage, bindings, arm_from, twin_from }
            })
            .collect();

        let mut hashed = text.to_string();
        for s in sets {
            hashed.push('\n');
            hashed.push_str(s);
        }
        Ok(Pipeline {
            seed: file.seed,
            arm: file.arm,
            instances,
            source_hash: babble_schemas::sha256_hex(hashed.as_bytes()),
            commands: babble_schemas::Commands { unit: facts.unit.clone(), range: facts.range },
        })
    }

    pub fn instance_names(&self) -> Vec<&str> {
        self.instances.iter().map(|s| s.name.as_str()).collect()
    }

    pub fn instance(&self, name: &str) -> Option<&Instance> {
        self.instances.iter().find(|i| i.name == name)
    }

    /// Whether live stages continue one simulated arm ([`ArmSpec::continues`]).
    pub fn arm_continues(&self) -> bool {
        self.arm.continues()
    }

    /// The live instance whose arm `name` continues (its bound `arm` input), if any.
    pub fn arm_predecessor(&self, name: &str) -> Option<&str> {
        self.instance(name)?.arm_from.as_deref()
    }

    /// What `instance` depends on: the producers of its inputs, the arm it continues
    /// and the twin it runs on.
    fn reads<'a>(&'a self, instance: &'a Instance) -> impl Iterator<Item = &'a str> {
        instance
            .bindings
            .iter()
            .map(|(_, p)| p.as_str())
            .chain(instance.arm_from.as_deref())
            .chain(instance.twin_from.as_deref())
    }

    /// `name` and every instance that reads, directly or not, what it writes (its
    /// tables, or the arm state it left).
    pub fn downstream<'a>(&'a self, name: &'a str) -> Vec<&'a str> {
        let mut out = vec![name];
        for i in &self.instances {
            if self.reads(i).any(|p| out.contains(&p)) && !out.contains(&i.name.as_str()) {
                out.push(&i.name);
            }
        }
        out
    }

    /// Every instance `name` reads from, directly or not.
    pub fn upstream<'a>(&'a self, name: &'a str) -> Vec<&'a str> {
        let mut out: Vec<&str> = Vec::new();
        let mut todo = vec![name];
        while let Some(n) = todo.pop() {
            if let Some(i) = self.instance(n) {
                for p in self.reads(i) {
                    if !out.contains(&p) {
                        out.push(p);
                        todo.push(p);
                    }
                }
            }
        }
        out
    }
}

type Bindings = Vec<(&'static TableSchema, String)>;
/// An instance's table bindings, the instance whose arm it continues and the one whose
/// twin it runs on.
type Bound = (Bindings, Option<String>, Option<String>);

/// A `[stages.NAME]` table built into its stage, before its inputs are bound.
struct Declared {
    name: String,
    kind: &'static StageKind,
    stage: Box<dyn Stage>,
    /// `[stages.NAME.inputs]`: contract id → instance.
    explicit: BTreeMap<String, String>,
}

enum Declare {
    Graph(GraphError),
    Config(babble_stage::ConfigError),
    Bad(String),
}

fn declare(name: &str, value: &toml::Value, arm: &babble_stage::ArmFacts) -> Result<Declared, Declare> {
    let bad = |msg: String| Declare::Bad(msg);
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_') {
        return Err(Declare::Graph(GraphError::BadName { instance: name.into(), name: name.into() }));
    }
    let mut table = value
        .as_table()
        .cloned()
        .ok_or_else(|| bad(format!("[stages.{name}] must be a table of the stage's settings")))?;
    let kind_name = match table.remove("kind") {
        None => name.to_string(),
        Some(toml::Value::String(k)) => k,
        Some(other) => return Err(bad(format!("[stages.{name}] kind = {other}: give the kind as a string"))),
    };
    let kind = registry::find(&kind_name).ok_or_else(|| {
        Declare::Graph(GraphError::UnknownKind {
            instance: name.into(),
            kind: kind_name.clone(),
            known: registry::names(),
        })
    })?;
    let mut explicit = BTreeMap::new();
    if let Some(inputs) = table.remove("inputs") {
        let inputs = inputs.as_table().ok_or_else(|| {
            bad(format!(
                "[stages.{name}.inputs] must map contracts to instances, e.g. \"gmm-fit/fits\" = \"gmm-fit-b\""
            ))
        })?;
        for (contract, target) in inputs {
            let target = target.as_str().ok_or_else(|| {
                bad(format!("[stages.{name}.inputs] \"{contract}\" = {target}: give an instance name as a string"))
            })?;
            explicit.insert(contract.clone(), target.to_string());
        }
    }
    let json = serde_json::to_value(toml::Value::Table(table)).map_err(|e| bad(e.to_string()))?;
    let stage = (kind.build_on)(json, arm).map_err(Declare::Config)?;
    // Each output is a file `RUN/<instance>/<table>.parquet`: two contracts of one name
    // (say `goal-babbling/evaluation` and `outlier-cut/evaluation`) cannot share it.
    let outputs = stage.outputs();
    for (i, out) in outputs.iter().enumerate() {
        if let Some(other) = outputs[..i].iter().find(|o| o.file_name() == out.file_name()) {
            return Err(bad(format!(
                "[stages.{name}]: kind `{}` declares outputs `{}` and `{}`, which would share one file (a bug in the stage kind)",
                kind.name,
                other.id(),
                out.id()
            )));
        }
    }
    Ok(Declared { name: name.into(), kind, stage, explicit })
}

/// Every declared instance as binding sees it: its name, its kind and the contracts it writes.
struct Producer<'a> {
    name: &'a str,
    kind: &'a str,
    writes: Vec<String>,
}

impl Producer<'_> {
    fn writes(&self, contract: &str) -> bool {
        self.writes.iter().any(|w| w == contract)
    }
}

/// Bind every input contract of `d` to the instance producing it: the explicit
/// binding, else the instance named after the contract's kind (if it writes it), else
/// the only instance that writes it. A contract belongs to the kind that defines it,
/// but other kinds may write it too (`active-goal-babbling` writes `goal-babbling/model`).
fn bind(d: &Declared, producers: &[Producer]) -> Result<Bindings, GraphError> {
    let required = d.stage.inputs();
    let optional = d.stage.optional_inputs();
    let inputs: Vec<&'static TableSchema> = required.iter().chain(&optional).copied().collect();
    let bad_binding = |table: &str, target: &str, why: String| GraphError::BadBinding {
        instance: d.name.clone(),
        table: table.into(),
        target: target.into(),
        why,
    };
    for (contract, target) in &d.explicit {
        if contract != ARM_INPUT && !inputs.iter().any(|s| &s.id() == contract) {
            let reads: Vec<String> = inputs.iter().map(|s| format!("`{}`", s.id())).collect();
            let why = format!("kind `{}` does not read `{contract}`; it reads {}", d.kind.name, reads.join(", "));
            return Err(bad_binding(contract, target, why));
        }
    }
    let mut bindings = Vec::new();
    for schema in inputs {
        let id = schema.id();
        let producer = if let Some(target) = d.explicit.get(&id) {
            match producers.iter().find(|p| p.name == target) {
                None => {
                    let all: Vec<&str> = producers.iter().map(|p| p.name).collect();
                    let why = format!("no instance `{target}` in the pipeline; its instances: {}", all.join(", "));
                    return Err(bad_binding(&id, target, why));
                }
                Some(p) if !p.writes(&id) => {
                    return Err(bad_binding(
                        &id,
                        target,
                        format!("`{target}` is of kind `{}`, which does not write it", p.kind),
                    ));
                }
                Some(p) => p.name.to_string(),
            }
        } else if producers.iter().any(|p| p.name == schema.kind && p.writes(&id)) {
            schema.kind.to_string()
        } else {
            let candidates: Vec<String> =
                producers.iter().filter(|p| p.writes(&id)).map(|p| p.name.to_string()).collect();
            match candidates.len() {
                // An optional input nothing produces is left unbound.
                0 if optional.iter().any(|o| o.id() == id) => continue,
                0 => {
                    let kind = schema.kind.to_string();
                    return Err(GraphError::MissingProducer { instance: d.name.clone(), table: id, kind });
                }
                1 => candidates[0].clone(),
                _ => return Err(GraphError::Ambiguous { instance: d.name.clone(), table: id, candidates }),
            }
        };
        bindings.push((schema, producer));
    }
    Ok(bindings)
}

/// The binding key of the arm state a live instance continues from, beside the
/// contracts in `[stages.NAME.inputs]`: `"arm" = "goal-babbling"`.
pub const ARM_INPUT: &str = "arm";

/// The live instance whose arm `declared[at]` continues, when live stages continue one
/// simulated arm (`continues`): the explicit `arm` binding, else the previous live
/// instance in the order the table bindings give (`by_tables`, ties in file order), as
/// one robot runs the experiment from stage to stage. The binding is an edge of the
/// graph like a table's, so the order, `--from` and `--only` follow it.
fn bind_arm(
    at: usize,
    declared: &[Declared],
    by_tables: &[usize],
    continues: bool,
) -> Result<Option<String>, GraphError> {
    let d = &declared[at];
    let explicit = d.explicit.get(ARM_INPUT);
    let bad = |target: &str, why: String| GraphError::BadBinding {
        instance: d.name.clone(),
        table: ARM_INPUT.into(),
        target: target.into(),
        why,
    };
    match explicit {
        Some(target) if !d.stage.live() => {
            Err(bad(target, format!("kind `{}` does not drive the arm, so it continues no arm state", d.kind.name)))
        }
        Some(target) if !continues => Err(bad(
            target,
            "live stages do not continue one simulated arm here (a real arm carries its own state; \
             arm.fresh_per_stage opens a fresh one per stage); remove the binding"
                .into(),
        )),
        Some(target) => match declared.iter().find(|o| &o.name == target) {
            None => {
                let live: Vec<&str> = declared.iter().filter(|o| o.stage.live()).map(|o| o.name.as_str()).collect();
                Err(bad(
                    target,
                    format!("no instance `{target}` in the pipeline; its live instances: {}", live.join(", ")),
                ))
            }
            Some(o) if o.name == d.name => Err(bad(target, "an instance cannot continue its own arm".into())),
            Some(o) if !o.stage.live() => {
                Err(bad(target, format!("`{target}` is of kind `{}`, which does not drive the arm", o.kind.name)))
            }
            Some(o) => Ok(Some(o.name.clone())),
        },
        None if !d.stage.live() || !continues => Ok(None),
        None => {
            let pos = by_tables.iter().position(|&i| i == at).expect("every instance is ordered");
            Ok(by_tables[..pos].iter().rev().map(|&i| &declared[i]).find(|o| o.stage.live()).map(|o| o.name.clone()))
        }
    }
}

/// The instance `[arm] preset = "stage:NAME"` names: one that writes `calibrate/twin`.
fn twin_source(name: &str, declared: &[Declared]) -> Result<String, GraphError> {
    let writers: Vec<&str> = declared
        .iter()
        .filter(|d| d.stage.outputs().iter().any(|o| o.id() == ArmSpec::RESOURCE.id()))
        .map(|d| d.name.as_str())
        .collect();
    let why = |why: String| GraphError::TwinSource { name: name.into(), why };
    match declared.iter().find(|d| d.name == name) {
        Some(d) if writers.contains(&name) => Ok(d.name.clone()),
        Some(d) => Err(why(format!(
            "`{name}` is of kind `{}`, which does not write `{}`",
            d.kind.name,
            ArmSpec::RESOURCE.id()
        ))),
        None if writers.is_empty() => Err(why(format!(
            "the pipeline has no instance `{name}`; add [stages.{name}] (kind `calibrate`, which writes `{}`)",
            ArmSpec::RESOURCE.id()
        ))),
        None => Err(why(format!(
            "the pipeline has no instance `{name}`; its instances writing a twin: {}",
            writers.join(", ")
        ))),
    }
}

/// Execution order: each instance after its producers (`deps`), ties in file order.
fn order(deps: &[Vec<usize>], names: &[String]) -> Result<Vec<usize>, GraphError> {
    let mut placed = vec![false; deps.len()];
    let mut order = Vec::with_capacity(deps.len());
    while order.len() < deps.len() {
        match (0..deps.len()).find(|&i| !placed[i] && deps[i].iter().all(|&d| placed[d])) {
            Some(i) => {
                placed[i] = true;
                order.push(i);
            }
            None => return Err(GraphError::Cycle { instances: cycle(deps, &placed, names) }),
        }
    }
    Ok(order)
}

/// One cycle among the unplaced instances, for the message: follow unplaced
/// producers until a name repeats.
fn cycle(deps: &[Vec<usize>], placed: &[bool], names: &[String]) -> Vec<String> {
    let start = (0..deps.len()).find(|&i| !placed[i]).expect("something is unplaced");
    let mut path = vec![start];
    loop {
        let at = *path.last().expect("non-empty");
        let next = deps[at].iter().copied().find(|&d| !placed[d]).expect("an unplaced instance waits on another");
        if let Some(pos) = path.iter().position(|&p| p == next) {
            let mut c: Vec<String> = path[pos..].iter().map(|&i| names[i].clone()).collect();
            c.push(names[next].clone());
            return c;
        }
        path.push(next);
    }
}

/// Resolve `arm`'s preset, check every setting and settle those derived from the arm's
/// facts (pipelines and arm-only files alike); `bad` words the error.
fn settle_arm(arm: &mut ArmSpec, bad: impl Fn(String) -> RunError) -> Result<babble_stage::ArmFacts, RunError> {
    arm.resolve_preset().map_err(|e| bad(format!("[arm]: {e}")))?;
    let facts = arm.check().map_err(|e| bad(format!("[arm]: {e}")))?;
    arm.settle_on(&facts);
    Ok(facts)
}

/// Every `--set`, in order, each of a bounded length.
fn apply_sets(file: &mut PipelineFile, sets: &[String]) -> Result<(), SetError> {
    for set in sets {
        if set.len() > MAX_SET_BYTES {
            return Err(SetError::TooLong { bytes: set.len(), set: set.clone() });
        }
        apply_set(file, set)?;
    }
    Ok(())
}

/// `--set NAME.key=value` (or `arm.key=value`, `seed=value`): the value is read as
/// TOML (numbers, booleans, arrays), or taken as a string when it is not TOML. NAME is
/// an instance of the pipeline, or a stage kind, which adds its canonical instance.
/// `arm=PIPELINE` takes another pipeline's whole `[arm]` (a file or a shipped name), so
/// an arm is described once and any pipeline runs on it; later `arm.…` sets apply on top.
fn apply_set(file: &mut PipelineFile, set: &str) -> Result<(), SetError> {
    let (path, raw) = set.split_once('=').ok_or_else(|| SetError::NoValue { set: set.into() })?;
    let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()));
    // The deepest real key is four parts (`arm.ros.reach.radius`); past a few more a
    // key is a mistake, and a nesting of thousands would overflow the stack.
    if path.split('.').nth(MAX_SET_DEPTH).is_some() {
        return Err(SetError::TooDeep { start: set.chars().take(60).collect() });
    }
    let parts: Vec<&str> = path.split('.').collect();
    if let Some(i) = parts.iter().position(|p| p.trim().is_empty()) {
        return Err(SetError::EmptyPart { set: set.into(), part: i + 1 });
    }
    match parts.as_slice() {
        ["seed"] => {
            file.seed = value.as_integer().and_then(|v| u64::try_from(v).ok()).ok_or(SetError::Seed)?;
        }
        ["arm"] => {
            let from = value.as_str().ok_or_else(|| SetError::ArmFrom {
                set: set.into(),
                why: "give a pipeline file or a shipped pipeline's name, e.g. arm=pipelines/myoarm.toml".into(),
            })?;
            file.arm = arm_of(from, set)?;
        }
        ["arm", rest @ ..] if !rest.is_empty() => {
            let mut arm = toml::Value::try_from(&file.arm).map_err(SetError::ArmAsToml)?;
            insert(&mut arm, rest, value)?;
            file.arm = arm.try_into().map_err(|e: toml::de::Error| SetError::Arm { set: set.into(), source: e })?;
        }
        [stage, rest @ ..] if !rest.is_empty() => {
            if !file.stages.contains_key(*stage) && registry::find(stage).is_none() {
                return Err(SetError::UnknownStage {
                    set: set.into(),
                    stage: stage.to_string(),
                    instances: file.stages.keys().cloned().collect(),
                });
            }
            let entry = file.stages.entry(stage.to_string()).or_insert_with(|| toml::Value::Table(Default::default()));
            insert(entry, rest, value)?;
        }
        _ => return Err(SetError::Shape { set: set.into() }),
    }
    Ok(())
}

/// The `[arm]` of pipeline `from`, for `--set arm=PIPELINE` (the whole `set`, which
/// every error names).
fn arm_of(from: &str, set: &str) -> Result<ArmSpec, SetError> {
    #[derive(Deserialize)]
    struct ArmOnly {
        arm: Option<ArmSpec>,
    }
    let fail = |why: String| SetError::ArmFrom { set: set.into(), why };
    let source = crate::PipelineSource::resolve(Path::new(from)).map_err(|e| fail(e.to_string()))?;
    let text = source.text().map_err(|e| fail(e.to_string()))?;
    let file: ArmOnly = toml::from_str(&text).map_err(|e| fail(format!("{}: [arm]: {e}", source.origin())))?;
    file.arm.ok_or_else(|| fail(format!("{} has no [arm] table to take", source.origin())))
}

/// The most dotted parts a `--set` key may have.
pub const MAX_SET_DEPTH: usize = 8;

/// A `--set` that cannot be applied.
#[derive(Debug, thiserror::Error)]
pub enum SetError {
    #[error("--set {set}: expected stage.key=value")]
    NoValue { set: String },
    #[error("a --set of {bytes} bytes is longer than a setting may be ({MAX_SET_BYTES} bytes): {set}")]
    TooLong { bytes: usize, set: String },
    #[error(
        "--set {start}…: a key of more than {MAX_SET_DEPTH} dotted parts; keys are stage.key, arm.group.key or seed"
    )]
    TooDeep { start: String },
    #[error("--set {set}: part {part} of the key is empty")]
    EmptyPart { set: String, part: usize },
    #[error("--set seed=: give a non-negative integer")]
    Seed,
    #[error("--set {set}: [arm]: {source}")]
    Arm { set: String, source: toml::de::Error },
    #[error(
        "--set {set}: unknown stage `{stage}`; the pipeline's instances: {}; kinds: {}",
        .instances.join(", "),
        registry::names().join(", ")
    )]
    UnknownStage { set: String, stage: String, instances: Vec<String> },
    #[error("--set {set}: expected stage.key=value, arm.key=value, arm=PIPELINE or seed=value")]
    Shape { set: String },
    #[error("--set {set}: {why}")]
    ArmFrom { set: String, why: String },
    #[error("--set: cannot set a key inside a non-table value")]
    NotATable,
    #[error("--set arm.…: the [arm] table does not write back as TOML: {0}")]
    ArmAsToml(toml::ser::Error),
}

fn insert(target: &mut toml::Value, path: &[&str], value: toml::Value) -> Result<(), SetError> {
    let table = target.as_table_mut().ok_or(SetError::NotATable)?;
    if path.len() == 1 {
        table.insert(path[0].to_string(), value);
        return Ok(());
    }
    let inner = table.entry(path[0].to_string()).or_insert_with(|| toml::Value::Table(Default::default()));
    insert(inner, &path[1..], value)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINI: &str = "seed = 3\n[stages.goal-space]\nn_postures = 100\n";

    #[test]
    fn another_pipelines_arm_is_taken_whole_and_set_on_top() {
        let dir = tempfile::tempdir().unwrap();
        let other = dir.path().join("other.toml");
        std::fs::write(
            &other,
            "seed = 1\n[arm]\nplant = \"planar\"\npreset = \"3\"\n[arm.safety]\nmax_rate_hz = 4.0\n",
        )
        .unwrap();
        let from = format!("arm={}", other.display());
        // This file's own [arm] (the paper arm at 5 Hz) is replaced, not merged.
        let text = format!("{MINI}[arm]\npreset = \"stationary\"\n[arm.safety]\nmax_rate_hz = 5.0\n");
        let p = Pipeline::parse(&text, "mini", std::slice::from_ref(&from)).unwrap();
        assert_eq!((p.arm.plant.as_str(), p.arm.preset.as_str(), p.arm.safety.max_rate_hz), ("planar", "3", 4.0));
        let p = Pipeline::parse(MINI, "mini", &[from.clone(), "arm.preset=\"4\"".into()]).unwrap();
        assert_eq!(p.arm.preset, "4", "a later arm.… set applies on top");
        // A shipped pipeline by name.
        assert_eq!(Pipeline::parse(MINI, "mini", &["arm=paper".into()]).unwrap().arm.preset, "paper");
        let bad = |set: String| Pipeline::parse(MINI, "mini", &[set]).err().unwrap().to_string();
        let bare = dir.path().join("bare.toml");
        std::fs::write(&bare, MINI).unwrap();
        assert!(bad(format!("arm={}", bare.display())).contains("has no [arm] table"), "a pipeline without an arm");
        let e = bad("arm=no/such/pipeline.toml".into());
        assert!(e.contains("--set arm=no/such/pipeline.toml") && e.contains("no/such/pipeline.toml"), "{e}");
        assert!(bad("arm=3".into()).contains("give a pipeline file"), "a number is no pipeline");
    }

    #[test]
    fn an_arm_is_read_from_a_file_with_no_stages_and_a_misspelt_table_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let write = |name: &str, text: &str| {
            let path = dir.path().join(name);
            std::fs::write(&path, text).unwrap();
            path
        };
        let arm_only =
            write("arm.toml", "[arm]\nplant = \"planar\"\npreset = \"3\"\n[arm.safety]\nmax_rate_hz = 4.0\n");
        let arm = Pipeline::load_arm(&arm_only, &[]).unwrap();
        assert_eq!((arm.plant.as_str(), arm.preset.as_str(), arm.safety.max_rate_hz), ("planar", "3", 4.0));
        assert!(arm.safety.max_step.is_finite(), "the step bound is settled on the arm's range, as a pipeline's is");
        assert!(Pipeline::load(&arm_only, &[]).is_err(), "a run still needs stages");
        let set = Pipeline::load_arm(&arm_only, &["arm.preset=\"4\"".into()]).unwrap();
        assert_eq!(set.preset, "4", "a --set applies as on a run");
        // A --set longer than any setting is refused by both, before it is parsed.
        let long = format!("arm.preset=\"{}\"", "4".repeat(MAX_SET_BYTES));
        for e in [
            Pipeline::load_arm(&arm_only, std::slice::from_ref(&long)).err().unwrap().to_string(),
            Pipeline::parse(MINI, "mini", std::slice::from_ref(&long)).err().unwrap().to_string(),
        ] {
            assert!(e.contains("is longer than a setting may be (65536 bytes)"), "{}", &e[..200.min(e.len())]);
        }
        // A pipeline's stages are not built: one a run would refuse does not stop `arm info`.
        let staged =
            write("staged.toml", "seed = 1\n[arm]\nplant = \"planar\"\npreset = \"2\"\n[stages.no-such-kind]\n");
        assert_eq!(Pipeline::load_arm(&staged, &[]).unwrap().plant, "planar");
        let e = Pipeline::load_arm(&write("typo.toml", "[Arm]\nplant = \"planar\"\npreset = \"2\"\n"), &[])
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("typo.toml") && e.contains("Arm"), "a misspelt [arm] is not the default arm: {e}");
        let e = Pipeline::load_arm(&write("bad.toml", "[arm]\nplant = \"nope\"\n"), &[]).err().unwrap().to_string();
        assert!(e.contains("bad.toml") && e.contains("[arm]"), "{e}");
    }

    #[test]
    fn parses_and_overrides() {
        let p = Pipeline::parse(MINI, "mini", &["goal-space.grid_spacing=0.05".into(), "seed=9".into()]).unwrap();
        assert_eq!(p.seed, 9);
        assert!(p.instances[0].stage.config_json().contains("\"grid_spacing\":0.05"));
        assert_eq!(p.arm, ArmSpec::default());
    }

    #[test]
    fn unknown_stage_and_key_list_the_valid_ones() {
        let e = Pipeline::parse("seed = 1\n[stages.goal-spaces]\n", "x", &[]).err().unwrap().to_string();
        assert!(e.contains("unknown stage kind `goal-spaces`") && e.contains("goal-space"), "{e}");
        let e = Pipeline::parse(MINI, "x", &["goal-space.n_posture=3".into()]).err().unwrap().to_string();
        assert!(e.contains("unknown field `n_posture`") && e.contains("n_postures"), "{e}");
        let e = Pipeline::parse(MINI, "x", &["nostage.a=1".into()]).err().unwrap().to_string();
        assert!(e.contains("unknown stage `nostage`"), "{e}");
        let e = Pipeline::parse("seed = 1\ncolour = 2\n", "x", &[]).err().unwrap().to_string();
        assert!(e.contains("unknown field `colour`"), "{e}");
        let e = Pipeline::parse(MINI, "x", &["arm.preset=moon".into()]).err().unwrap().to_string();
        assert!(e.contains("valid: paper, stationary"), "{e}");
    }

    fn graph_error(text: &str) -> GraphError {
        match Pipeline::parse(text, "x", &[]) {
            Err(RunError::Graph { error, .. }) => error,
            Err(e) => panic!("not a graph error: {e}"),
            Ok(_) => panic!("accepted"),
        }
    }

    const TABLE: &str = "[stages.gmm-table]\ntable = \"ingest/samples\"\n";
    const INGEST: &str = "[stages.ingest]\nrecording = \"a.bag\"\n";

    #[test]
    fn unknown_kinds_missing_producers_and_bad_bindings_are_named() {
        let e = graph_error("seed = 1\n[stages.fit-b]\nkind = \"gmm-fits\"\n");
        assert!(
            matches!(&e, GraphError::UnknownKind { instance, kind, .. } if instance == "fit-b" && kind == "gmm-fits")
        );
        assert!(e.to_string().contains("gmm-fit, gmm-evaluate"), "{e}");
        let e = graph_error(&format!("seed = 1\n{TABLE}"));
        assert_eq!(
            e,
            GraphError::MissingProducer {
                instance: "gmm-table".into(),
                table: "ingest/samples".into(),
                kind: "ingest".into()
            }
        );
        let bind = |target: &str| format!("seed = 1\n{INGEST}{TABLE}[stages.gmm-table.inputs]\n{target}\n");
        let e = graph_error(&bind("\"ingest/samples\" = \"nobody\""));
        assert!(matches!(&e, GraphError::BadBinding { target, .. } if target == "nobody"), "{e}");
        let e = graph_error(&bind("\"ingest/samples\" = \"gmm-table\""));
        assert!(e.to_string().contains("is of kind `gmm-table`, which does not write it"), "{e}");
        let e = graph_error(&bind("\"goal-space/goals\" = \"ingest\""));
        assert!(e.to_string().contains("does not read `goal-space/goals`; it reads `ingest/samples`"), "{e}");
        let e = graph_error("seed = 1\n[stages.Fit]\n");
        assert!(matches!(e, GraphError::BadName { .. }));
    }

    /// Every shipped pipeline file loads: each setting bounded, every input bound.
    /// `preset = "stage:NAME"`: every live instance reads the twin NAME writes, runs
    /// after it and is downstream of it; offline ones do not read it.
    #[test]
    fn live_instances_on_a_twin_read_it_like_a_table() {
        let twin = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../pipelines/twin.toml")).unwrap();
        let p = Pipeline::parse(&twin, "twin", &["ingest.recording=a.mcap".into()]).unwrap();
        assert_eq!(&p.instance_names()[..3], ["ingest", "calibrate", "repeatability"]);
        for i in &p.instances {
            let expected = i.stage.live().then_some("calibrate");
            assert_eq!(i.twin_from.as_deref(), expected, "{}", i.name);
        }
        let down = p.downstream("calibrate");
        assert!(down.contains(&"goal-babbling") && down.contains(&"gmm-fit") && !down.contains(&"ingest"), "{down:?}");
        assert!(p.upstream("repeatability").contains(&"ingest"));
        assert_eq!(p.arm.label(), "sim:stage:calibrate");

        let bad = |sets: &[&str]| {
            let sets: Vec<String> =
                std::iter::once("ingest.recording=a.mcap").chain(sets.iter().copied()).map(String::from).collect();
            Pipeline::parse(&twin, "twin", &sets).err().unwrap().to_string()
        };
        let e = bad(&["arm.preset=stage:calibrat"]);
        assert!(e.contains("no instance `calibrat`") && e.contains("calibrate"), "{e}");
        let e = bad(&["arm.preset=stage:goal-space"]);
        assert!(e.contains("`goal-space` is of kind `goal-space`, which does not write `calibrate/twin`"), "{e}");
        let e = bad(&["arm.plant=planar"]);
        assert!(e.contains("twin of the simulated arm") && e.contains("plant = \"sim\""), "{e}");
        let e = bad(&["arm.twin.stiffness_scale=2.0"]);
        assert!(e.contains("`twin` is set by babble"), "{e}");
    }

    fn arms(p: &Pipeline) -> Vec<(&str, Option<&str>)> {
        p.instances.iter().filter(|i| i.stage.live()).map(|i| (i.name.as_str(), i.arm_from.as_deref())).collect()
    }

    #[test]
    fn each_live_instance_continues_the_previous_one_unless_its_arm_is_bound() {
        let paper = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../pipelines/paper.toml")).unwrap();
        let p = Pipeline::parse(&paper, "paper", &[]).unwrap();
        let chain = vec![
            ("repeatability", None),
            ("goal-space", Some("repeatability")),
            ("goal-babbling", Some("goal-space")),
            ("outlier-cut", Some("goal-babbling")),
            ("cma-babbling", Some("outlier-cut")),
            ("gmm-evaluate", Some("cma-babbling")),
        ];
        assert_eq!(arms(&p), chain);
        // Along the tables' order, not the file's: a reversed file keeps the chain the
        // tables impose; repeatability, which reads none of them, goes by file order.
        let mut sections: Vec<&str> = paper.split("\n[stages.").collect();
        let head = sections.remove(0);
        sections.reverse();
        let reversed = format!("{head}\n[stages.{}", sections.join("\n[stages."));
        let mut expected = chain[1..].to_vec();
        expected[0].1 = None;
        expected.push(("repeatability", Some("gmm-evaluate")));
        assert_eq!(arms(&Pipeline::parse(&reversed, "reversed", &[]).unwrap()), expected);

        // A second CMA-ES babbling that continues the arm outlier-cut left, as the first does.
        let branch =
            format!("{paper}\n[stages.cma-b]\nkind = \"cma-babbling\"\n[stages.cma-b.inputs]\narm = \"outlier-cut\"\n");
        let p = Pipeline::parse(&branch, "branch", &[]).unwrap();
        assert_eq!(p.arm_predecessor("cma-b"), Some("outlier-cut"));
        assert_eq!(p.arm_predecessor("cma-babbling"), Some("outlier-cut"));
        assert!(p.downstream("outlier-cut").contains(&"cma-b"));
        assert!(!p.downstream("cma-babbling").contains(&"cma-b"));
        assert!(p.upstream("cma-b").contains(&"goal-babbling"));

        // A fresh arm per stage, or a real one, continues nothing.
        let p = Pipeline::parse(&paper, "paper", &["arm.fresh_per_stage=true".into()]).unwrap();
        assert!(arms(&p).iter().all(|(_, a)| a.is_none()));

        let bad = |binding: &str, sets: &[&str]| {
            let text = format!("{paper}\n[stages.cma-b]\nkind = \"cma-babbling\"\n[stages.cma-b.inputs]\n{binding}\n");
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            match Pipeline::parse(&text, "x", &sets) {
                Err(RunError::Graph { error, .. }) => error.to_string(),
                Err(e) => panic!("not a graph error: {e}"),
                Ok(_) => panic!("accepted {binding}"),
            }
        };
        let e = bad("arm = \"gmm-fit\"", &[]);
        assert!(e.contains("`gmm-fit` is of kind `gmm-fit`, which does not drive the arm"), "{e}");
        let e = bad("arm = \"nobody\"", &[]);
        assert!(e.contains("no instance `nobody`") && e.contains("outlier-cut"), "{e}");
        let e = bad("arm = \"cma-b\"", &[]);
        assert!(e.contains("cannot continue its own arm"), "{e}");
        let e = bad("arm = \"goal-space\"", &["arm.fresh_per_stage=true"]);
        assert!(e.contains("remove the binding"), "{e}");
        let extra = |section: &str| match Pipeline::parse(&format!("{paper}\n{section}"), "x", &[]) {
            Err(RunError::Graph { error, .. }) => error.to_string(),
            _ => panic!("accepted {section}"),
        };
        // A continuation against the tables' direction is a cycle, named.
        let e = extra("[stages.cma-babbling.inputs]\narm = \"gmm-evaluate\"\n");
        assert!(e.contains("cycle") && e.contains("gmm-fit"), "{e}");
        let e = extra("[stages.gmm-fit.inputs]\narm = \"goal-space\"\n");
        assert!(e.contains("kind `gmm-fit` does not drive the arm"), "{e}");
    }

    #[test]
    fn an_input_binds_to_the_instance_named_after_its_kind_else_the_only_one() {
        let b = "[stages.ing-b]\nkind = \"ingest\"\nrecording = \"b.bag\"\n";
        let p = Pipeline::parse(&format!("seed = 1\n{TABLE}{INGEST}{b}"), "x", &[]).unwrap();
        // Order follows the bindings, not the file: the producer first, ties in file order.
        assert_eq!(p.instance_names(), vec!["ingest", "gmm-table", "ing-b"]);
        assert_eq!(p.instance("gmm-table").unwrap().bindings[0].1, "ingest");
        let p = Pipeline::parse(&format!("seed = 1\n{TABLE}{b}"), "x", &[]).unwrap();
        assert_eq!(p.instance("gmm-table").unwrap().bindings[0].1, "ing-b");
        assert_eq!(p.downstream("ing-b"), vec!["ing-b", "gmm-table"]);
        assert_eq!(p.upstream("gmm-table"), vec!["ing-b"]);
        // Two instances of the kind and none named after it: ambiguous, both named.
        let c = "[stages.ing-c]\nkind = \"ingest\"\nrecording = \"c.bag\"\n";
        let e = graph_error(&format!("seed = 1\n{TABLE}{b}{c}"));
        assert_eq!(
            e,
            GraphError::Ambiguous {
                instance: "gmm-table".into(),
                table: "ingest/samples".into(),
                candidates: vec!["ing-b".into(), "ing-c".into()]
            }
        );
    }

    #[test]
    fn optional_inputs_bind_when_produced_and_are_left_out_otherwise() {
        let p = Pipeline::parse("seed = 1\n[stages.figures]\n", "x", &[]).unwrap();
        assert!(p.instances[0].bindings.is_empty());
        let p = Pipeline::parse("seed = 1\n[stages.figures]\n[stages.goal-space]\n", "x", &[]).unwrap();
        assert_eq!(p.instance_names(), vec!["goal-space", "figures"]);
        let bound = &p.instance("figures").unwrap().bindings;
        assert!(!bound.is_empty() && bound.iter().all(|(s, b)| s.kind == "goal-space" && b == "goal-space"));
    }

    #[test]
    fn a_kind_writing_another_kinds_contract_is_bound_like_its_producer() {
        // active-goal-babbling writes goal-babbling's and goal-space's contracts.
        let p = Pipeline::parse("seed = 1\n[stages.outlier-cut]\n[stages.active-goal-babbling]\n", "x", &[]).unwrap();
        assert_eq!(p.instance_names(), vec!["active-goal-babbling", "outlier-cut"]);
        let cut = p.instance("outlier-cut").unwrap();
        assert!(cut.bindings.iter().all(|(_, b)| b == "active-goal-babbling"), "{:?}", cut.bindings);
        // Beside the paper's producers, the instance named after the contract's kind wins…
        let both = "seed = 1\n[stages.goal-space]\n[stages.goal-babbling]\n[stages.active-goal-babbling]\n[stages.outlier-cut]\n";
        let p = Pipeline::parse(both, "x", &[]).unwrap();
        let cut = p.instance("outlier-cut").unwrap();
        assert_eq!(cut.producer(&babble_schemas::goal_babbling::MODEL), Some("goal-babbling"));
        assert_eq!(cut.producer(&babble_schemas::goal_space::GOALS), Some("goal-space"));
        // …an explicit binding picks the other writer…
        let bound = format!("{both}[stages.outlier-cut.inputs]\n\"goal-babbling/model\" = \"active-goal-babbling\"\n");
        let p = Pipeline::parse(&bound, "x", &[]).unwrap();
        let model = babble_schemas::goal_babbling::MODEL;
        assert_eq!(p.instance("outlier-cut").unwrap().producer(&model), Some("active-goal-babbling"));
        // …and without a canonical instance two writers are ambiguous, both named.
        let two = "seed = 1\n[stages.gb]\nkind = \"goal-babbling\"\n[stages.goal-space]\n\
                   [stages.active-goal-babbling]\n[stages.outlier-cut]\n";
        let e = graph_error(two);
        assert!(
            matches!(&e, GraphError::Ambiguous { table, candidates, .. }
                if table == "goal-babbling/model" && candidates == &["gb", "active-goal-babbling"]),
            "{e}"
        );
        // A binding to an instance that does not write the contract says so.
        let e = graph_error(&format!("{both}[stages.outlier-cut.inputs]\n\"goal-babbling/model\" = \"goal-space\"\n"));
        assert!(e.to_string().contains("`goal-space` is of kind `goal-space`, which does not write it"), "{e}");
    }

    #[test]
    fn a_cycle_is_reported_with_its_instances() {
        let e = graph_error(
            "seed = 1\n[stages.g1]\nkind = \"gmm-table\"\ntable = \"gmm-table/components\"\ncolumn = \"mean\"\n\
             [stages.g1.inputs]\n\"gmm-table/components\" = \"g2\"\n\
             [stages.g2]\nkind = \"gmm-table\"\ntable = \"gmm-table/components\"\ncolumn = \"mean\"\n\
             [stages.g2.inputs]\n\"gmm-table/components\" = \"g1\"\n",
        );
        assert_eq!(e, GraphError::Cycle { instances: vec!["g1".into(), "g2".into(), "g1".into()] }, "{e}");
    }
}

/// Every setting is bounded when the pipeline loads: random values for every key of
/// every kind (and of the arm) are accepted or refused with a message naming the key,
/// never a panic, an abort or a run that starts.
#[cfg(test)]
mod bounds {
    use super::*;
    use proptest::prelude::*;

    /// A kind's keys, from the list an unknown one is refused with ("expected one of …").
    fn keys_of(kind: &str, base: &str) -> Vec<String> {
        let text = format!("seed = 1\n[stages.{kind}]\n{base}__probe__ = 1\n");
        let e = Pipeline::parse(&text, "probe", &[]).err().expect("an unknown key is refused").to_string();
        // "expected one of `a`, `b`", "expected `a` or `b`", "expected `a`", "there are no fields".
        let list = e.split("unknown field `__probe__`").nth(1).unwrap_or_else(|| panic!("{kind}: {e}"));
        list.split('`').skip(1).step_by(2).map(String::from).collect()
    }

    /// Every setting the report, its ledger and the study quote from other kinds'
    /// records is a key of that kind: a misspelt or renamed one fails here instead of
    /// reading "none" in every report.
    #[test]
    fn every_setting_read_from_records_is_a_key_of_its_kind() {
        let named: Vec<babble_rundir::Setting> =
            babble_rundir::settings::ALL.iter().copied().chain(babble_figures::ledger::settings()).collect();
        assert!(named.len() > 30, "the ledger's settings are found: {}", named.len());
        for s in named {
            assert!(registry::find(s.kind).is_some(), "{s:?}: no such kind");
            let keys = keys_of(s.kind, base(s.kind));
            assert!(keys.iter().any(|k| k == s.key), "{s:?}: `{}` has no key `{}`; its keys: {keys:?}", s.kind, s.key);
        }
    }

    /// What a kind needs in its table to build at all (then each key is varied alone).
    fn base(kind: &str) -> &'static str {
        match kind {
            "ingest" => "recording = \"a.bag\"\n",
            "gmm-table" => "table = \"ingest/samples\"\n",
            _ => "",
        }
    }

    fn value() -> impl Strategy<Value = String> {
        prop_oneof![
            any::<i64>().prop_map(|v| v.to_string()),
            (0u32..64).prop_map(|e| (1u64 << e).to_string()),
            Just("1000000000000".to_string()),
            Just("0".to_string()),
            Just("-1".to_string()),
            any::<f64>().prop_map(|v| format!("{v:e}")),
            prop_oneof![Just("nan"), Just("inf"), Just("-inf"), Just("1e-300"), Just("1e300"), Just("0.0011")]
                .prop_map(String::from),
            any::<bool>().prop_map(|b| b.to_string()),
            "[a-z]{0,8}".prop_map(|s| format!("\"{s}\"")),
            Just("[1, 2, 3]".to_string()),
        ]
    }

    fn check(text: &str, set: &str, key: &str) -> Result<(), TestCaseError> {
        match Pipeline::parse(text, "p", &[set.to_string()]) {
            Ok(_) => Ok(()),
            // A well-configured instance whose producers are absent: the keys were fine.
            Err(RunError::Graph { .. }) => Ok(()),
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.contains(key) || msg.contains("--set"), "{set}: {msg}");
                Ok(())
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

        #[test]
        fn every_key_of_every_kind_is_accepted_or_refused_by_name(
            kind in prop::sample::select(registry::names()),
            pick in any::<prop::sample::Index>(),
            value in value(),
        ) {
            let keys = keys_of(kind, base(kind));
            prop_assume!(!keys.is_empty());
            let key = pick.get(&keys);
            let text = format!("seed = 1\n[stages.{kind}]\n{}", base(kind));
            check(&text, &format!("{kind}.{key}={value}"), key)?;
        }

        #[test]
        fn every_arm_key_is_accepted_or_refused_by_name(
            key in prop::sample::select(vec![
                "plant", "preset", "disconnect_after", "fresh_per_stage", "safety.max_step",
                "safety.max_rate_hz", "ros.settle", "ros.window", "ros.timeout", "ros.max_jump", "ros.echo_tolerance",
                "ros.command_rate_hz", "ros.reach.radius", "ros.home", "ros.muscles", "ros.master_uri",
                "ros.command_topic",
            ]),
            value in value(),
        ) {
            let ros = if key.starts_with("ros.") { "[arm]\nplant = \"ros\"\n" } else { "" };
            let text = format!("seed = 1\n{ros}[stages.repeatability]\n");
            let leaf = key.rsplit('.').next().unwrap();
            check(&text, &format!("arm.{key}={value}"), leaf)?;
        }
    }

    /// The cases, each refused at load with the key and its range named.
    #[test]
    fn absurd_settings_are_refused_at_load_by_name() {
        let cases: [(&str, &str, &str); 13] = [
            ("seed = 1\n[stages.repeatability]\n", "repeatability.repeats=1000000000000", "repeats"),
            ("seed = 1\n[stages.goal-space]\n", "goal-space.n_postures=1000000000000", "n_postures"),
            ("seed = 1\n[stages.goal-space]\n", "goal-space.grid_spacing=0.0011", "grid_spacing"),
            ("seed = 1\n[stages.goal-babbling]\n", "goal-babbling.samples=1000000000000", "samples"),
            ("seed = 1\n[stages.goal-babbling]\n", "goal-babbling.feedback_steps=1000000000000", "feedback_steps"),
            ("seed = 1\n[stages.cma-babbling]\n", "cma-babbling.popsize=1000000000000", "popsize"),
            ("seed = 1\n[stages.cma-babbling]\n", "cma-babbling.n_goals=1000000000000", "n_goals"),
            ("seed = 1\n[stages.gmm-fit]\n", "gmm-fit.components_max=1000000000000", "components_max"),
            ("seed = 1\n[stages.gmm-fit]\n", "gmm-fit.draws=1000000000000", "draws"),
            ("seed = 1\n[stages.gmm-fit]\n", "gmm-fit.n_init=1000000000000", "n_init"),
            ("seed = 1\n[stages.repeatability]\n", "arm.safety.max_step=nan", "max_step"),
            ("seed = 1\n[stages.repeatability]\n", "arm.safety.max_rate_hz=1e-9", "max_rate_hz"),
            ("seed = 1\n[arm]\nplant = \"ros\"\n[stages.repeatability]\n", "arm.safety.max_step=1e9", "max_step"),
        ];
        for (text, set, key) in cases {
            let e = match Pipeline::parse(text, "p", &[set.to_string()]) {
                Err(RunError::Graph { .. }) | Ok(_) => panic!("{set} accepted"),
                Err(e) => e.to_string(),
            };
            assert!(e.contains(key), "{set}: {e}");
        }
        let e = Pipeline::parse(
            "seed = 1\n[stages.repeatability]\n",
            "p",
            &["repeatability.postures=100000".into(), "repeatability.repeats=10000".into()],
        )
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("postures × repeats") && e.contains("available"), "{e}");
        let deep = format!("goal-space.{}=1", vec!["a"; 20_000].join("."));
        let e = Pipeline::parse(MINI_BOUNDS, "p", &[deep]).err().unwrap().to_string();
        assert!(e.contains("more than 8 dotted parts"), "{e}");
    }

    const MINI_BOUNDS: &str = "seed = 1\n[stages.goal-space]\n";
}
