//! # babble-stage: what a stage is
//!
//! A stage kind is a function from validated parameters and typed input tables to
//! output tables. A pipeline file declares *instances* of kinds (`[stages.NAME]`,
//! `kind = "KIND"`), and the runner owns everything around them — binding each input
//! contract to the instance that produces it, reading and hashing inputs, opening the
//! arm, progress, provenance, writing, caching — so a stage holds only its algorithm
//! and the adaptation of it to tables (the numerics live in plain modules beside it).
//!
//! ## Adding a stage kind
//!
//! A crate under `stages/` whose stage type implements [`Stage`] (what it reads, writes
//! and does) and [`Kind`] (its name, whether it moves the arm, its configuration, the
//! one guard that checks it and the summary it reports), exporting `pub const KIND:
//! StageKind = StageKind::of::<…>()`; and one dependency line in `runner/Cargo.toml`,
//! which registers it (`runner/build.rs` lists every stage crate the runner depends on,
//! with its code hash). The README's "Adding a stage kind" lists every step, and
//! `tests/new_kind.sh` takes them. A whole offline stage, reading a contract through
//! its typed columns and writing another:
//!
//! ```
//! use babble_schemas::goal_space::{GOALS, goals};
//! use babble_schemas::summaries::Summary;
//! use babble_schemas::typed::U32;
//! use babble_schemas::{Cell, Col, Table, TableSchema};
//! use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
//! use serde::{Deserialize, Serialize};
//!
//! #[derive(Debug, Default, Serialize, Deserialize)]
//! #[serde(deny_unknown_fields, default)]
//! pub struct Config {
//!     /// Keep the goals at least this high (m).
//!     z_min: f64,
//! }
//!
//! pub struct HighGoals(Config);
//!
//! // What it reports besides its table: a summary of its own kind's name.
//! #[derive(Serialize, Deserialize)]
//! pub struct Kept {
//!     kept: usize,
//! }
//! impl Summary for Kept {
//!     const KIND: &'static str = "high-goals";
//! }
//!
//! // Its output contract: here the goal table's columns under the new kind; a real
//! // stage declares its contracts in `schemas/src/contracts/`.
//! static HIGH: TableSchema = TableSchema { kind: "high-goals", ..GOALS };
//!
//! impl Kind for HighGoals {
//!     const NAME: &'static str = "high-goals";
//!     const LIVE: bool = false;
//!     type Config = Config;
//!     type Summary = Kept;
//!     fn new(c: Config) -> Result<Self, ConfigError> {
//!         if !c.z_min.is_finite() {
//!             return Err(ConfigError::key("z_min", "give a height in metres"));
//!         }
//!         Ok(HighGoals(c))
//!     }
//!     fn config(&self) -> &Config { &self.0 }
//! }
//!
//! pub const KIND: StageKind = StageKind::of::<HighGoals>();
//!
//! impl Stage for HighGoals {
//!     fn inputs(&self) -> Vec<&'static TableSchema> { vec![&GOALS] }
//!     fn outputs(&self) -> Vec<&'static TableSchema> { vec![&HIGH] }
//!     fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
//!         let t = ctx.input(&GOALS)?;
//!         let p = t.points(goals::X, goals::Y, goals::Z)?;
//!         let keep: Vec<usize> = (0..t.rows()).filter(|&r| p[r][2] >= self.0.z_min).collect();
//!         let axis = |k: usize| keep.iter().map(|&r| p[r][k]).collect();
//!         let ids = |c: Col<U32>| -> Result<Cell, StageError> {
//!             let v = t.get(c)?;
//!             Ok(c.with(keep.iter().map(|&r| v[r]).collect()))
//!         };
//!         // Columns are written through the same typed handles: a typo does not compile.
//!         let table = Table::new(&HIGH, 0, vec![
//!             ids(goals::GOAL)?, ids(goals::I)?, ids(goals::J)?, ids(goals::K)?,
//!             goals::X.with(axis(0)), goals::Y.with(axis(1)), goals::Z.with(axis(2)),
//!         ])?;
//!         Ok(Outputs { tables: vec![table], summary: Kept { kept: keep.len() }.to_json() })
//!     }
//! }
//!
//! let stage = (KIND.build)(serde_json::json!({ "z_min": -0.3 })).unwrap();
//! assert_eq!(stage.inputs()[0].id(), "goal-space/goals");
//! assert!(!stage.live() && stage.config_json() == r#"{"z_min":-0.3}"#);
//! let e = (KIND.build)(serde_json::json!({ "z_mni": 0.1 })).err().unwrap();
//! assert!(e.to_string().contains("unknown field `z_mni`"), "{e}");
//! let e = (KIND.build)(serde_json::json!({ "z_min": f64::NAN })).err().unwrap();
//! assert_eq!(e.key.as_deref(), Some("z_min"));
//! assert!((KIND.fits)(&serde_json::json!({ "kept": 3 })).is_ok());
//! assert!((KIND.fits)(&serde_json::json!({ "kep": 3 })).is_err());
//! ```
//!
//! A kind that declares no summary does not compile:
//!
//! ```compile_fail
//! use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
//! use babble_schemas::TableSchema;
//! struct Quiet;
//! impl Kind for Quiet {
//!     const NAME: &'static str = "quiet";
//!     const LIVE: bool = false;
//!     type Config = ();
//!     fn new(_: ()) -> Result<Self, ConfigError> { Ok(Quiet) }
//!     fn config(&self) -> &() { &() }
//! }
//! impl Stage for Quiet {
//!     fn inputs(&self) -> Vec<&'static TableSchema> { vec![] }
//!     fn outputs(&self) -> Vec<&'static TableSchema> { vec![] }
//!     fn run(&self, _: &mut dyn Context) -> Result<Outputs, StageError> { unreachable!() }
//! }
//! pub const KIND: StageKind = StageKind::of::<Quiet>();
//! ```
//!
//! Nor does one whose summary is another kind's:
//!
//! ```compile_fail
//! use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
//! use babble_schemas::TableSchema;
//! struct Mislabelled;
//! impl Kind for Mislabelled {
//!     const NAME: &'static str = "mislabelled";
//!     const LIVE: bool = false;
//!     type Config = ();
//!     type Summary = babble_schemas::summaries::GoalSpace;
//!     fn new(_: ()) -> Result<Self, ConfigError> { Ok(Mislabelled) }
//!     fn config(&self) -> &() { &() }
//! }
//! impl Stage for Mislabelled {
//!     fn inputs(&self) -> Vec<&'static TableSchema> { vec![] }
//!     fn outputs(&self) -> Vec<&'static TableSchema> { vec![] }
//!     fn run(&self, _: &mut dyn Context) -> Result<Outputs, StageError> { unreachable!() }
//! }
//! pub const KIND: StageKind = StageKind::of::<Mislabelled>();
//! ```

use std::path::PathBuf;

use babble_arm::{Arm, ArmError};
use babble_schemas::summaries::{Summary, SummaryError, fits};
use babble_schemas::{SchemaError, Table, TableSchema};
use serde::Serialize;
use serde::de::DeserializeOwned;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum StageError {
    #[error("{0}")]
    Schema(#[from] SchemaError),
    #[error("arm: {0}")]
    Arm(#[from] ArmError),
    /// The runner checks every binding before anything runs, so this means a stage asked
    /// for a table it did not declare among its inputs.
    #[error("the stage read table `{table}`, which it does not declare among its inputs (a bug in the stage)")]
    UndeclaredInput { table: String },
    /// Only stages whose kind declares `live()` may open the arm (offline stages rerun
    /// from stored tables alone, so they must never move it).
    #[error("the stage opened the arm, but its kind is offline (live() is false): a bug in the stage")]
    NoArm,
    /// An input table that is valid but holds too little to work on.
    #[error("input `{table}`: {message}")]
    Insufficient { table: String, message: String },
    /// A file the stage reads or writes besides tables (a recording, a figure).
    #[error("{file}: {message}")]
    File { file: String, message: String },
    /// A configuration value that the input tables cannot satisfy (a goal id X_S lacks).
    #[error("input `{table}`: {message}; change the stage's `{key}`")]
    NotInInput { table: String, key: String, message: String },
    /// Tables recorded on one arm, and another arm to continue on.
    #[error(
        "`{table}` is for an arm of {table_muscles} muscles but the arm {arm} has {arm_muscles}; \
         rerun its stage on this arm"
    )]
    ArmMismatch { table: String, table_muscles: usize, arm: String, arm_muscles: usize },
    /// The arm does not report what the stage needs, and the configuration does not give it.
    #[error("the arm {arm} does not report {what}; set the stage's `{key}`")]
    ArmLacks { arm: String, what: String, key: String },
    /// Drawing a figure failed (the plotting backend's message).
    #[error("drawing {message}")]
    Render { message: String },
    /// [`Stage::derive`] asked for an output the stage does not derive.
    #[error("`{table}` is not derived from the stage's other outputs")]
    NotDerived { table: String },
    /// The stage returned other tables than it declares: a bug in the stage.
    #[error("the stage wrote tables {written:?} but declares {declared:?} (a bug in the stage)")]
    WrongOutputs { written: Vec<String>, declared: Vec<String> },
    /// The stage's summary is not its kind's typed summary: a bug in the stage.
    #[error("{0} (a bug in the stage: build the summary as its kind's `Summary`)")]
    WrongSummary(#[from] SummaryError),
}

/// A configuration the stage kind refuses: the key (when one is to blame) and why.
/// The runner names the instance (`[stages.NAME] key `k`: …`).
#[derive(Debug, Clone, PartialEq, Error)]
pub struct ConfigError {
    pub key: Option<String>,
    pub message: String,
}

impl ConfigError {
    pub fn key(key: &str, message: impl Into<String>) -> Self {
        ConfigError { key: Some(key.into()), message: message.into() }
    }

    pub fn whole(message: impl Into<String>) -> Self {
        ConfigError { key: None, message: message.into() }
    }
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.key {
            Some(k) => write!(f, "key `{k}`: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// Refuse a count outside `[min, max]`, naming the key, the value and the range; `why`
/// says what the ceiling protects (a stage's counts decide its allocations, loops and
/// robot time, and every one is bounded before anything moves).
pub fn check_count(key: &str, value: usize, [min, max]: [usize; 2], why: &str) -> Result<(), ConfigError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::key(key, format!("{value}: give a whole number in [{min}, {max}] ({why})")))
    }
}

/// Refuse a number that is not finite or lies outside `[lo, hi]` (in `unit`).
pub fn check_number(key: &str, value: f64, [lo, hi]: [f64; 2], unit: &str, why: &str) -> Result<(), ConfigError> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::key(key, format!("{value}: give a value in [{lo}, {hi}] {unit} ({why})")))
    }
}

/// Ceilings several stage kinds share (each kind's own are beside its configuration).
pub mod limits {
    /// Learning samples of a goal babbler: at most 10 million (23 days at 5 Hz).
    pub const SAMPLES: [usize; 2] = [1, 10_000_000];
    /// Steps of the eq. 8 feedback controller per goal (paper: 30).
    pub const FEEDBACK_STEPS: [usize; 2] = [1, 10_000];
    /// Largest radius of a prototype sphere or a goal's neighbourhood (m; paper: 0.02):
    /// beyond half a metre it holds the whole reach of an arm.
    pub const RADIUS_MAX: f64 = 0.5;
    /// Largest step or distance along the hand's path (m): a metre spans the reach.
    pub const DISTANCE_MAX: f64 = 1.0;
    /// A goal grid's spacing (m): finer than 5 mm is below the arm's repeatability (the
    /// paper's D is 1.2 cm) and the camera's 1 cm depth error, and every goal is
    /// evaluated on the arm; coarser than 1 m leaves no grid.
    pub const GRID_SPACING: [f64; 2] = [0.005, 1.0];
}

/// Refuse a positive size above its ceiling `max` (in `unit`); the caller has
/// refused non-positive and non-finite values already.
pub fn check_at_most(key: &str, value: f64, max: f64, unit: &str) -> Result<(), ConfigError> {
    if value <= max { Ok(()) } else { Err(ConfigError::key(key, format!("{value}: give at most {max} {unit}"))) }
}

/// Memory a configuration decides before the stage reads any input: what the settings
/// `keys` make the stage hold at once, in bytes (an estimate; f64 so that absurd
/// settings cannot overflow it). The runner refuses a pipeline whose stage would not
/// fit in the machine's available memory, before any stage runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Footprint {
    /// The settings that decide it, e.g. `postures × repeats`.
    pub keys: &'static str,
    pub bytes: f64,
}

/// A progress indicator handed to a stage; the runner decides how (or whether) it shows.
/// For a live stage it also shows the robot time spent and left at the arm's command rate.
pub trait Progress: Send + Sync {
    fn inc(&self, n: u64);
    fn finish(&self);
    /// The stage's current mean reaching error (m), shown beside the progress.
    fn set_error(&self, mean_m: f64) {
        let _ = mean_m;
    }
}

/// What the runner lends a stage while it runs.
pub trait Context {
    /// The instance's name in the pipeline (for messages).
    fn instance(&self) -> &str;
    /// The stage's seed (derived from the pipeline seed and the instance name unless configured).
    fn seed(&self) -> u64;
    /// An input table, read from the instance it is bound to and validated against its contract.
    fn input(&self, schema: &'static TableSchema) -> Result<&Table, StageError>;
    /// An optional input: `None` when the pipeline has no instance producing it.
    fn optional_input(&self, schema: &'static TableSchema) -> Option<&Table>;
    /// Where an input table was read from and the SHA-256 of its file (for a stage that
    /// names what it was made from in a file of its own); `None` for an unbound input.
    fn input_file(&self, schema: &'static TableSchema) -> Option<(PathBuf, String)>;
    /// Open the configured arm at its home posture. Live stages only.
    fn open_arm(&mut self) -> Result<Arm, StageError>;
    /// Whether the configured arm can be opened many times independently (a simulator):
    /// then a stage may run independent trials in parallel, each on its own arm.
    fn arms_are_independent(&self) -> bool;
    /// Open an independent arm whose noise stream is derived from the stage seed and `stream`.
    fn open_arm_stream(&mut self, stream: u64) -> Result<Arm, StageError>;
    /// The stage's own directory in the run, for files that are not tables (figures).
    fn stage_dir(&self) -> PathBuf;
    /// A progress bar of `len` steps counting `unit`s.
    fn progress(&self, len: u64, unit: &'static str) -> Box<dyn Progress>;
}

/// What a stage returns: its tables and the headline numbers it reports.
pub struct Outputs {
    pub tables: Vec<Table>,
    /// Its kind's [`Kind::Summary`] as JSON; the runner refuses one of another shape.
    pub summary: serde_json::Value,
}

/// What the runner asks of every built stage besides running it; a [`Kind`] has it for
/// free.
pub trait Declared {
    /// Whether the stage moves the arm (its cache key then includes the arm).
    fn live(&self) -> bool;
    /// The validated configuration as canonical JSON.
    fn config_json(&self) -> String;
    /// A seed given in the stage's own configuration, overriding the derived one.
    fn seed_override(&self) -> Option<u64>;
}

/// A stage kind, declared once: its name, whether it moves the arm, its configuration
/// and the one guard that turns a configuration into a stage. Everything the runner
/// needs besides [`Stage`] follows ([`Declared`], [`StageKind::of`]).
pub trait Kind: Stage + Sized + 'static {
    /// As pipeline files name it (`kind = "…"`).
    const NAME: &'static str;
    /// Whether it moves the arm: only live kinds may open it, and their cache key holds the arm.
    const LIVE: bool;
    /// The configuration as a pipeline file gives it (`#[serde(deny_unknown_fields, default)]`).
    type Config: Serialize + DeserializeOwned;
    /// What it reports besides its tables (its [`Summary::KIND`] is [`Kind::NAME`]): the
    /// runner refuses a summary of another shape, and a kind that declares none does
    /// not compile.
    type Summary: Summary;

    /// The one guard: every setting checked (the key named) before anything runs.
    fn new(config: Self::Config) -> Result<Self, ConfigError>;

    /// The configuration it was built from (stored canonically with its tables).
    fn config(&self) -> &Self::Config;

    /// A seed in the configuration, overriding the one derived from the pipeline's.
    fn seed(&self) -> Option<u64> {
        None
    }

    /// A pipeline table's JSON as the configuration, the bad key named; a kind whose
    /// configuration is more than one struct reads it itself.
    fn parse(value: serde_json::Value) -> Result<Self::Config, ConfigError> {
        parse_config(value)
    }

    /// Fill the settings whose default depends on the arm (CMA-ES's population from
    /// the muscle count), when the pipeline loads and the arm is known: the stored
    /// configuration then holds the value the stage runs with, not "the default".
    fn arm_defaults(config: &mut Self::Config, arm: &ArmFacts) {
        let _ = (config, arm);
    }

    /// Settings that are lengths on the arm (m), each with its default (the paper's, set
    /// for the PAM arm): one not given is derived from the arm's reach when the pipeline
    /// loads, the default × [`ArmFacts::scale`] (exactly the default on the PAM arm),
    /// and stored so (docs/fidelity.md, "Lengths on another arm").
    fn arm_lengths() -> Vec<(&'static str, f64)> {
        Vec::new()
    }

    /// Settings in the arm's command unit (MPa on the PAM arm), each with its default
    /// (the paper's, set for the PAM arm) and the powers of the command unit and of
    /// length it carries (`("sigma", 0.08, 1, 0)` is MPa; `w_eff_cap`, m/MPa, is
    /// `(-1, 1)`): one not given is the default × [`ArmFacts::command_scale`]^c ×
    /// [`ArmFacts::scale`]^l when the pipeline loads (exactly the default on the PAM
    /// arm; docs/fidelity.md, "Commands on another arm").
    fn arm_commands() -> Vec<(&'static str, f64, i32, i32)> {
        Vec::new()
    }
}

/// What a pipeline knows of its arm when it loads, before anything moves: what the
/// arm-dependent defaults of [`Kind::arm_defaults`] are derived from.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmFacts {
    /// The arm's muscle count (the motor space's dimension).
    pub muscles: usize,
    /// The radius of the ball the hand never leaves (m), when the arm states one.
    pub reach_m: Option<f64>,
    /// The actuation range `[min, max]`, in the arm's command unit (MPa on a PAM arm).
    pub range: [f64; 2],
    /// The command unit (`MPa` on a PAM arm, `activation` on a MuJoCo muscle model).
    pub unit: String,
    /// The hand's workspace (m³) as `babble arm scale` measured it on this arm, when the
    /// pipeline gives it (`[arm.measured]`).
    pub workspace_m3: Option<f64>,
    /// The built-in PAM simulator preset the arm is (`paper`, `stationary`,
    /// `paper-robot`, `file:PATH`) when the plant is the simulated PAM arm: whose
    /// mechanics a stage may compute from (the hand's stiffness). None on any other arm
    /// (a robot, a MuJoCo model, a twin whose parameters are read when it runs).
    pub pam_model: Option<String>,
}

impl ArmFacts {
    /// The arm's size against the paper's PAM arm. Measured (`[arm.measured]`): the
    /// cube root of its workspace over the `paper` arm's, measured the same way
    /// ([`babble_arm::sim::preset::PAPER_WORKSPACE_M3`]; exactly 1 on `paper` at the
    /// same seed). Else stated: its reach over the PAM arm's (1 on any arm of that
    /// skeleton; None when the arm states no reach, as the paper's robot over ROS,
    /// whose lengths are then the paper's).
    pub fn scale(&self) -> Option<f64> {
        if let Some(v) = self.workspace_m3.filter(|v| v.is_finite() && *v > 0.0) {
            return Some((v / babble_arm::sim::preset::PAPER_WORKSPACE_M3).cbrt());
        }
        let paper = babble_arm::sim::preset::paper_reach().radius;
        self.reach_m.filter(|r| r.is_finite() && *r > 0.0).map(|r| r / paper)
    }

    /// The actuation range against the PAM arm's 0.4 MPa (1 on every PAM arm, 2.5 on an
    /// arm of activations in [0, 1]): what a command-valued default is multiplied by.
    pub fn command_scale(&self) -> f64 {
        (self.range[1] - self.range[0]) / babble_arm::PAPER_SPAN
    }
}

impl<K: Kind> Declared for K {
    fn live(&self) -> bool {
        K::LIVE
    }
    fn config_json(&self) -> String {
        config_json(self.config())
    }
    fn seed_override(&self) -> Option<u64> {
        self.seed()
    }
}

fn build<K: Kind>(value: serde_json::Value) -> Result<Box<dyn Stage>, ConfigError> {
    Ok(Box::new(K::new(K::parse(value)?)?))
}

fn build_on<K: Kind>(mut value: serde_json::Value, arm: &ArmFacts) -> Result<Box<dyn Stage>, ConfigError> {
    if let (Some(scale), Some(given)) = (arm.scale(), value.as_object_mut()) {
        for (key, paper) in K::arm_lengths() {
            given.entry(key.to_string()).or_insert_with(|| serde_json::json!(paper * scale));
        }
    }
    if let Some(given) = value.as_object_mut() {
        let command = arm.command_scale();
        // An arm that states no reach keeps the paper's lengths (as arm_lengths does).
        let length = arm.scale().unwrap_or(1.0);
        for (key, paper, c, l) in K::arm_commands() {
            if command != 1.0 || length != 1.0 {
                let value = paper * command.powi(c) * length.powi(l);
                given.entry(key.to_string()).or_insert_with(|| serde_json::json!(value));
            }
        }
    }
    let mut config = K::parse(value)?;
    K::arm_defaults(&mut config, arm);
    Ok(Box::new(K::new(config)?))
}

pub trait Stage: Declared + Send + Sync {
    /// Contracts this stage reads (`kind/table`); the runner binds each to an instance.
    fn inputs(&self) -> Vec<&'static TableSchema>;
    /// Contracts the stage reads when the pipeline produces them (bound by the same
    /// rules; one that no instance produces is left out, and [`Context::optional_input`]
    /// gives `None`).
    fn optional_inputs(&self) -> Vec<&'static TableSchema> {
        Vec::new()
    }
    /// Contracts this stage writes (of its own kind).
    fn outputs(&self) -> Vec<&'static TableSchema>;
    /// Files outside the run directory the stage reads (a recording): their content
    /// hashes join the cache key and the tables' provenance.
    fn files(&self) -> Vec<PathBuf> {
        Vec::new()
    }
    /// What the configuration makes the stage hold at once on an arm of `muscles`
    /// muscles ([`Footprint`]); empty when no setting decides a large allocation.
    fn footprint(&self, muscles: usize) -> Vec<Footprint> {
        let _ = muscles;
        Vec::new()
    }
    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError>;
    /// Outputs that are a pure function of the stage's other outputs (rows of another
    /// output, reshaped), so a run may drop them to save disk (`babble study --keep
    /// tables`) and [`Stage::derive`] builds them again, bit for bit.
    fn derived(&self) -> Vec<&'static TableSchema> {
        Vec::new()
    }
    /// Build the derived output `table` from the stage's other outputs, which `output`
    /// reads. `run` builds it through the same function, so the two cannot differ.
    fn derive(
        &self,
        table: &'static TableSchema,
        output: &mut dyn FnMut(&'static TableSchema) -> Result<Table, StageError>,
    ) -> Result<Table, StageError> {
        let _ = output;
        Err(StageError::NotDerived { table: table.id() })
    }
}

/// [`StageKind::build_on`]: a configuration and the arm's facts to a stage.
pub type BuildOn = fn(serde_json::Value, &ArmFacts) -> Result<Box<dyn Stage>, ConfigError>;

/// How the runner builds a stage from its table in a pipeline file.
#[derive(Clone, Copy)]
pub struct StageKind {
    pub name: &'static str,
    pub live: bool,
    /// Parse and validate a configuration (JSON object); errors name the bad key and list the valid ones.
    pub build: fn(serde_json::Value) -> Result<Box<dyn Stage>, ConfigError>,
    /// [`Self::build`] for a pipeline whose arm is known: the arm-dependent defaults
    /// filled ([`Kind::arm_defaults`]) before the guard and the stored configuration.
    pub build_on: BuildOn,
    /// SHA-256 of the sources that can change this kind's output: its crate and every
    /// babble crate it uses, hashed at build time by the runner's build script
    /// (`babble_codehash`), which registers every stage crate it depends on. Part of the
    /// cache key.
    pub code: &'static str,
    /// Whether a summary has the shape of the kind's [`Kind::Summary`].
    pub fits: fn(&serde_json::Value) -> Result<(), SummaryError>,
}

impl StageKind {
    /// The kind `K` declares, its code hash not yet known (the registry sets it).
    pub const fn of<K: Kind>() -> StageKind {
        const {
            assert!(
                babble_schemas::summaries::same_name(K::NAME, <K::Summary as Summary>::KIND),
                "a kind's Summary must be its own (Summary::KIND == Kind::NAME)"
            )
        };
        StageKind {
            name: K::NAME,
            live: K::LIVE,
            build: build::<K>,
            build_on: build_on::<K>,
            code: "",
            fits: fits::<K::Summary>,
        }
    }

    /// This kind with its code hash.
    pub const fn with_code(self, code: &'static str) -> StageKind {
        StageKind { code, ..self }
    }
}

/// Deserialize a stage configuration with a message that names the key.
///
/// Configurations embed shared parameter structs with `#[serde(flatten)]` (the TOML
/// stays flat), which serde cannot combine with `deny_unknown_fields` and whose errors
/// carry no key. So this does both: a key the configuration never reads is refused
/// with serde's own words and the list of the keys it has, and an error without a path
/// is pinned to the first key whose removal changes it.
pub fn parse_config<T: DeserializeOwned + Serialize>(value: serde_json::Value) -> Result<T, ConfigError> {
    let config: T = deserialize(&value).map_err(|e| pin_to_key::<T>(&value, e))?;
    let serde_json::Value::Object(given) = &value else { return Ok(config) };
    let known = keys_of(&config);
    for key in given.keys() {
        if !known.contains(key) && !reads::<T>(&value, key) {
            let list = known.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ");
            let expected =
                if known.is_empty() { "there are no fields".to_string() } else { format!("expected one of {list}") };
            return Err(ConfigError::key(key, format!("unknown field `{key}`, {expected}")));
        }
    }
    Ok(config)
}

fn deserialize<T: DeserializeOwned>(value: &serde_json::Value) -> Result<T, ConfigError> {
    serde_path_to_error::deserialize(value.clone()).map_err(|e| {
        let path = e.path().to_string();
        if path == "." || path.is_empty() {
            ConfigError::whole(e.inner().to_string())
        } else {
            ConfigError::key(&path, e.inner().to_string())
        }
    })
}

/// The keys a parsed configuration has: its own serialisation, where an unset option is
/// `null` (see [`config_json`]).
fn keys_of<T: Serialize>(config: &T) -> Vec<String> {
    match serde_json::to_value(config) {
        Ok(serde_json::Value::Object(map)) => map.keys().cloned().collect(),
        _ => Vec::new(),
    }
}

/// Whether `T` reads `key`: a value no setting can take there makes it fail.
fn reads<T: DeserializeOwned>(value: &serde_json::Value, key: &str) -> bool {
    let mut probe = value.clone();
    probe[key] = serde_json::json!([[[]], { "": [] }, "", -1.5, true]);
    serde_json::from_value::<T>(probe).is_err()
}

/// An error serde gave without a key (a flattened struct's) named after the first key
/// whose removal changes it.
fn pin_to_key<T: DeserializeOwned>(value: &serde_json::Value, e: ConfigError) -> ConfigError {
    let (None, serde_json::Value::Object(given)) = (&e.key, value) else { return e };
    for key in given.keys() {
        let mut without = given.clone();
        without.remove(key);
        match serde_json::from_value::<T>(serde_json::Value::Object(without)) {
            Err(other) if other.to_string() == e.message => {}
            _ => return ConfigError::key(key, e.message),
        }
    }
    e
}

/// Canonical JSON of a configuration.
///
/// An unset option is left out (as `skip_serializing_if` would), so a configuration
/// can serialise it as `null` for [`parse_config`]'s list of keys and still store the
/// bytes it always has.
pub fn config_json<T: Serialize>(config: &T) -> String {
    let mut value = serde_json::to_value(config).expect("configs are plain data");
    if let serde_json::Value::Object(map) = &mut value {
        map.retain(|_, v| !v.is_null());
    }
    babble_schemas::canonical_json(&value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;
    use serde_json::json;

    /// Shared settings, as `BabblingParams` or `EmSettings` are.
    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    #[serde(default)]
    struct Shared {
        step: f64,
        #[serde(flatten)]
        inner: Inner,
    }
    impl Default for Shared {
        fn default() -> Self {
            Shared { step: 0.02, inner: Inner { rate: 1.0 } }
        }
    }
    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    #[serde(default)]
    struct Inner {
        #[serde(rename = "learning_rate")]
        rate: f64,
    }
    impl Default for Inner {
        fn default() -> Self {
            Inner { rate: 1.0 }
        }
    }
    /// A stage configuration embedding them, with an option and a value left out.
    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    #[serde(default)]
    struct Config {
        samples: usize,
        #[serde(flatten)]
        shared: Shared,
        seed: Option<u64>,
        #[serde(skip_serializing_if = "is_zero")]
        quiet: u8,
    }
    fn is_zero(v: &u8) -> bool {
        *v == 0
    }
    impl Default for Config {
        fn default() -> Self {
            Config { samples: 5, shared: Shared::default(), seed: None, quiet: 0 }
        }
    }

    #[test]
    fn embedded_keys_stay_flat_and_an_unknown_one_is_named_with_the_list() {
        let c: Config = parse_config(json!({ "step": 0.5, "learning_rate": 0.25, "seed": 3 })).unwrap();
        assert_eq!((c.shared.step, c.shared.inner.rate, c.seed), (0.5, 0.25, Some(3)));
        let e = parse_config::<Config>(json!({ "samples": 2, "learning_rat": 1.0 })).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("learning_rat"), "{e}");
        let m = e.to_string();
        assert!(m.contains("unknown field `learning_rat`, expected one of"), "{m}");
        for key in ["samples", "step", "learning_rate", "seed"] {
            assert!(m.contains(&format!("`{key}`")), "{key} listed: {m}");
        }
    }

    #[test]
    fn a_key_whose_value_is_not_stored_is_still_known() {
        // `quiet = 0` is left out of the serialisation, yet it is read.
        let c: Config = parse_config(json!({ "quiet": 0 })).unwrap();
        assert_eq!(c, Config::default());
        assert!(parse_config::<Config>(json!({ "quiet": 1 })).is_ok());
    }

    #[test]
    fn a_bad_value_inside_an_embedded_struct_names_its_key() {
        for (key, value) in [("learning_rate", json!("fast")), ("step", json!([1])), ("samples", json!(-1))] {
            let e = parse_config::<Config>(json!({ "samples": 2, key: value, "seed": 1 })).unwrap_err();
            assert_eq!(e.key.as_deref(), Some(key), "{e}");
        }
    }

    #[test]
    fn an_unset_option_is_not_stored_and_the_bytes_are_canonical() {
        let c: Config = parse_config(json!({ "learning_rate": 0.5 })).unwrap();
        assert_eq!(config_json(&c), r#"{"learning_rate":0.5,"samples":5,"step":0.02}"#);
    }
}
