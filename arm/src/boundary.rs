//! The boundary every live stage talks through: what an arm is, what it answers.

use serde::{Deserialize, Serialize};

pub use crate::annotation::Annotation;
use crate::error::ArmError;

/// Lowest and highest pressure a PAM regulator accepts, in MPa.
pub const PRESSURE_MIN: f64 = 0.0;
pub const PRESSURE_MAX: f64 = 0.4;

/// The unit of a PAM arm's commands, the paper's and the default of every arm.
pub const MPA: &str = "MPa";

/// The width of the paper arm's actuation range (MPa): what a command-valued default,
/// set for the PAM arm, is scaled against on an arm of another range.
pub const PAPER_SPAN: f64 = PRESSURE_MAX - PRESSURE_MIN;

fn mpa() -> String {
    MPA.into()
}

fn is_mpa(unit: &str) -> bool {
    unit == MPA
}

/// One muscle as the stages and tables name it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MuscleInfo {
    /// Wire name, e.g. `muscle_8` (what the ROS stack calls it).
    pub name: String,
    /// Anatomical label, e.g. `rear deltoid`.
    pub label: String,
}

/// How far the hand can be from where the arm is mounted: it never leaves the ball of
/// `radius` around `base` (the sum of the links, from the arm's geometry). Stages that
/// must bound the task space before any movement (`active-goal-babbling`) start from it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reach {
    /// The arm's first joint, in the base-marker frame (m).
    pub base: [f64; 3],
    /// Upper bound of the marker's distance from `base` (m).
    pub radius: f64,
}

impl Reach {
    /// The axis-aligned box around the ball: `[lo, hi]`.
    pub fn bounding_box(&self) -> [[f64; 3]; 2] {
        [self.base.map(|b| b - self.radius), self.base.map(|b| b + self.radius)]
    }
}

/// What a stage may know about the arm before it moves it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArmInfo {
    /// Backend and preset, e.g. `sim:paper`.
    pub name: String,
    pub muscles: Vec<MuscleInfo>,
    /// Actuation range `[min, max]` in [`Self::unit`], the same for every muscle (the
    /// key keeps the PAM arm's name, so every recording made before reads as it did).
    pub pressure_range: [f64; 2],
    /// What a command is: [`MPA`] (a PAM's pressure, unwritten in JSON) or another unit,
    /// e.g. `activation` (a muscle model's excitation in [0, 1]). The range, the home
    /// posture and every command-valued setting are in it.
    #[serde(default = "mpa", skip_serializing_if = "is_mpa")]
    pub unit: String,
    /// Each command is held until the arm is still, so holds vary: the observations'
    /// robot times say how long each took, and `command_rate_hz` is the fastest rate
    /// (the shortest hold). False (unwritten) for an arm paced at its command rate.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub settles: bool,
    /// Commands per second the arm is driven at (the paper: 5 Hz).
    pub command_rate_hz: f64,
    /// Home posture q_home in MPa, one entry per muscle.
    pub home: Vec<f64>,
    /// The hand's reach, when the arm states one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach: Option<Reach>,
}

impl ArmInfo {
    pub fn n_muscles(&self) -> usize {
        self.muscles.len()
    }

    /// The actuation range's width against the paper arm's 0.4 MPa: what a
    /// command-valued default set for the PAM arm is multiplied by on this arm (1 on
    /// every PAM arm; 2.5 on an arm of activations in [0, 1]).
    pub fn command_scale(&self) -> f64 {
        (self.pressure_range[1] - self.pressure_range[0]) / PAPER_SPAN
    }

    /// Seconds between two commands (on an arm that [`Self::settles`], the shortest).
    pub fn command_period(&self) -> f64 {
        1.0 / self.command_rate_hz
    }
}

/// Robot time is kept in whole nanoseconds, the resolution of ROS stamps and MCAP log
/// times, and converted to seconds by this one function, so an observation read
/// back from a log has the very bits it had when it was recorded.
pub fn seconds(nanos: u64) -> f64 {
    nanos as f64 / 1e9
}

/// [`seconds`] the other way: a period in seconds as whole nanoseconds.
pub fn nanos(seconds: f64) -> u64 {
    (seconds.max(0.0) * 1e9).round() as u64
}

/// `at` as a camera with Gaussian noise of `sd` (m) on each coordinate sees it, drawn
/// from `rng`; exactly `at` when `sd` is 0. What every simulated tracker uses.
pub fn seen_by_camera(rng: &mut babble_seeds::StreamRng, sd: f64, at: [f64; 3]) -> [f64; 3] {
    use rand_distr::Distribution;
    if sd == 0.0 {
        return at;
    }
    let noise = rand_distr::Normal::new(0.0, sd).expect("a finite, positive sd");
    at.map(|v| v + noise.sample(rng))
}

/// What the arm reports after one command has settled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Robot time in seconds since the arm was opened (simulated or wall clock), a
    /// whole number of nanoseconds (see [`seconds`]).
    pub t: f64,
    /// Measured muscle pressures q in MPa: what the regulators reached, not the command q*.
    pub q: Vec<f64>,
    /// Marker position x in metres, relative to the base marker.
    pub x: [f64; 3],
}

/// Whose clock paces the arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Clock {
    /// The backend advances its own time by one command period per command
    /// (the simulator, a replay): no waiting on the wall clock.
    Simulated,
    /// Real hardware: the safety layer waits on the wall clock between commands.
    Wall,
}

/// A backend: the simulator, the ROS 1 arm, a replay.
///
/// Stages never hold a `Plant`: they hold an [`crate::Arm`], which owns one plant
/// behind the safety layer, so no command reaches hardware unchecked.
pub trait Plant: Send {
    fn info(&self) -> &ArmInfo;

    /// Send one command (already clamped and rate limited), wait until it settles,
    /// and observe. Errors are values: a lost marker or connection is reported, not panicked.
    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError>;

    /// Keep the last safe command applied (called after a failure). A plant that
    /// holds by itself (the simulator) does nothing.
    fn hold(&mut self) -> Result<(), ArmError> {
        Ok(())
    }

    fn clock(&self) -> Clock {
        Clock::Simulated
    }

    /// The command the arm reports holding right now, when the backend can tell (a real
    /// arm reports its desired pressures; a simulator its last command). The safety
    /// layer asks before every command and bounds the step from it whenever it differs
    /// from the last command sent; before the first command, without it, from the home
    /// posture. `&mut`: a backend may read what has arrived since the last command.
    fn current_command(&mut self) -> Option<Vec<f64>> {
        None
    }

    /// The plant's state as JSON, so a later stage can continue the same arm: a
    /// simulator's clock, creep, friction state, pressures and noise stream. None for a
    /// physical arm (it carries its own state from stage to stage) and for a replay.
    fn save_state(&self) -> Option<String> {
        None
    }

    /// One more camera frame of the arm as it stands, with fresh tracking noise: what a
    /// tracker publishes between commands (a simulator serving as a ROS node). None for
    /// a backend that only observes per command.
    fn frame(&mut self) -> Option<[f64; 3]> {
        None
    }

    /// Pass a stage's annotation on (a recording plant logs it; the others ignore it).
    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        let _ = annotation;
        Ok(())
    }
}
