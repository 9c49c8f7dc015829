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
    /// A stored arm state that cannot be continued from.
    #[error("cannot continue the simulated arm from its stored state: {0}")]
    State(String),
    /// A preset file that cannot be read or holds a value outside the model's range.
    #[error("{0}")]
    Preset(String),
    #[error("unknown {kind} `{name}`; valid: {valid}")]
    Unknown { kind: &'static str, name: String, valid: String },
}
