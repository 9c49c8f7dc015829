use thiserror::Error;

/// Everything that can go wrong between a stage and the arm.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ArmError {
    #[error("command has {got} pressures but the arm has {expected} muscles")]
    WrongLength { expected: usize, got: usize },
    #[error("command for {muscle} is {value}, not a finite pressure; nothing was sent")]
    NotFinite { muscle: String, value: f64 },
    #[error("the marker was lost at t = {t:.1} s (tracking returned no position); the arm holds its last command")]
    MarkerLost { t: f64 },
    #[error("connection to the arm lost: {0}; the arm holds its last command")]
    ConnectionLost(String),
    #[error("the arm did not settle: {0}")]
    NotSettled(String),
    #[error("the arm's log could not be written: {0}; the arm holds its last command")]
    Recording(String),
    #[error("interrupted (Ctrl-C): the arm holds its last command; continue with `babble run … --resume`")]
    Interrupted,
    #[error("replay: {0}")]
    Replay(String),
    /// Somebody else drives the arm; nothing was sent.
    #[error("the arm has another driver: {0}")]
    Busy(String),
    /// Another node started commanding the arm while this run drove it: what the arm
    /// does is no longer this run's commands' effect.
    #[error("another driver appeared: {message}")]
    Intruder { nodes: Vec<String>, message: String },
    /// A stored arm state that cannot be continued from.
    #[error("cannot continue the simulated arm from its stored state: {0}")]
    State(String),
    /// A preset file that cannot be read or holds a value outside the model's range.
    #[error("{0}")]
    Preset(String),
    #[error("unknown {kind} `{name}`; valid: {valid}")]
    Unknown { kind: &'static str, name: String, valid: String },
}

/// A setting or model parameter outside what the arm (or its safety layer) is meant for,
/// refused by its key before anything is opened.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("[arm.safety] {key} = {value}: give a value in [{lo}, {hi}] {unit}")]
    Safety { key: &'static str, value: f64, lo: f64, hi: f64, unit: &'static str },
    #[error("`{key}` = {value} is outside [{lo}, {hi}] {unit}")]
    OutOfRange { key: &'static str, value: f64, lo: f64, hi: f64, unit: &'static str },
    #[error("`creep_period` = {0:?} is not an increasing pair of seconds")]
    CreepPeriod([f64; 2]),
    #[error("`marker_offset` has {0}, outside [-2, 2] m")]
    MarkerOffset(f64),
    #[error("`{0}` is not a numeric parameter of the simulated arm")]
    NotNumeric(String),
    /// A value that does not make parameters at all (a NaN read back as null).
    #[error("{0}")]
    Shape(String),
    /// A preset file that is not TOML of the preset's shape: the parser's words.
    #[error("{0}")]
    Toml(String),
}
