//! # babble-mujoco: MuJoCo musculoskeletal models as a babble plant
//!
//! ```text
//! [arm] plant = "mujoco"  ──►  MujocoArm (config: model, actuators, marker, base, settle)
//!                                 └─► libmujoco.so, opened at run time (pip `mujoco`)
//! ```
//!
//! The model is any MJCF file (MyoSuite's arms among them), or one built into babble
//! (`myoarm`: `datasets/myoarm/`, composed from `myo-sim`). Commands are the actuators' controls, in the unit
//! and range the model gives them (a muscle's excitation in [0, 1]); the physics runs
//! in simulated time until the hand is still; the hand is the marker site, seen in the
//! base body's frame through a seeded camera noise. docs/mujoco.md has the measurements.

mod config;
#[allow(non_upper_case_globals, dead_code)]
mod layout;
pub mod library;
mod model;
mod plant;

pub use config::{MYO_SIM, MujocoConfig, Settle, integrator_code, limits, matches};
pub use library::{DIR_VAR, VERSION, describe};
pub use model::{JointKind, Object, Sim};
pub use plant::{BUILTIN, MAX_MODEL_BYTES, MujocoArm, SettleStats, builtin, can_open, model_path};

/// What can go wrong opening MuJoCo, a model, or a setting of `[arm.mujoco]`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MujocoError {
    #[error(
        "MuJoCo is not installed where babble looks ({looked}): `pip install mujoco=={version}` into a venv \
         (tests/run makes ~/.cache/babble/venv), or set MUJOCO_DIR to the directory holding libmujoco.so"
    )]
    NotInstalled { looked: String, version: String },
    #[error("cannot open {path}: {reason}")]
    Library { path: String, reason: String },
    #[error(
        "{path} is MuJoCo {found}; babble reads MuJoCo {expected}'s structs: `pip install mujoco=={expected}` (a new \
         version needs mujoco/layout/generate.sh and a check of tests/mujoco.rs)"
    )]
    Version { path: String, found: String, expected: String },
    #[error("model {path}: {reason}")]
    Model { path: String, reason: String },
    #[error("[arm.mujoco] {key} = {value}: give {expected}")]
    Setting { key: &'static str, value: String, expected: String },
}

/// The offsets this build reads MuJoCo's structs at, as `src/layout.rs` states them
/// (what tests/mujoco.rs compares with the headers of the installed wheel).
pub fn layout_source() -> &'static str {
    include_str!("layout.rs")
}
