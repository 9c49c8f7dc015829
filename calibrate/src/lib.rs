//! # babble-calibrate: a twin of an arm from its recordings
//!
//! System identification of the simulated PAM arm ([`babble_arm::SimArm`]): the
//! parameters that make its marker follow a recorded arm's when it feels the pressures
//! that arm measured.
//!
//! ```text
//! recordings (ingest/samples) ──► segments ──► train │ held out
//!   closed form: command rate, regulator τ and noise (commands against measured pressures)
//!   CMA-ES:      stiffness, moment-arm and friction scales (marker prediction error)
//!   residuals:   camera offset (profiled out) and noise
//! ──► preset file (`[arm] preset = "file:PATH"`), with uncertainties and the fit's statistics
//!     and the twin table `calibrate/twin` ([`twin`]; `[arm] preset = "stage:NAME"`)
//! ```
//!
//! The choice of parameters, and why the others are kept, is in `arm/README.md`
//! ("Calibrating a twin"); the measurements of what it recovers are in docs/calibration.md.

mod error;
mod fit;
mod misfit;
mod muscle_map;
mod recording;
mod regulator;
mod split;
pub mod twin;

pub use error::{CalibrateError, RecordingFault, TwinError};
pub use fit::{Calibration, FITTED, FitOptions, calibrate, judge};
pub use misfit::{ABOVE_FLOOR, AT_BOUND, Assessment, BETTER, Floor, NEAR_FLOOR, assess, floor_for, noise_floor};
pub use muscle_map::{MapError, MuscleMap};
pub use recording::Recording;
pub use regulator::{Regulator, regulator};
pub use split::{Segment, Split};
