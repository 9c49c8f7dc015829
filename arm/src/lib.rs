//! # babble-arm: the one boundary between stages and an arm
//!
//! ```text
//! stage ──► Arm (safety layer: NaN refused, range clamp, step bound, rate limit)
//!              └─► dyn Plant: SimArm | PlanarArm | (ROS 1 arm) | (replay)
//! ```
//!
//! A stage holds an [`Arm`]; the [`Plant`] behind it is chosen by configuration.
//! See `arm/README.md` for the simulated arm's model and calibration.

pub mod annotation;
mod arm;
pub mod boundary;
pub mod error;
pub mod fault;
pub mod interrupt;
pub mod layer;
pub mod planar;
pub mod repeatability;
pub mod safety;
pub mod sim;
pub mod spatial;

pub use annotation::ProgressReport;
pub use arm::{Arm, ArmStats, Step};
pub use boundary::{
    Annotation, ArmInfo, Clock, MPA, MuscleInfo, Observation, PAPER_SPAN, PRESSURE_MAX, PRESSURE_MIN, Plant, Reach,
    nanos, seconds, seen_by_camera,
};
pub use error::{ArmError, ParamError};
pub use fault::DropsConnection;
pub use layer::PlantLayer;
pub use planar::PlanarArm;
pub use safety::{Clamps, SafetyConfig};
pub use sim::{SimArm, SimParams};
pub use spatial::SpatialArm;

/// Plants selectable by name from the command line and pipeline files.
pub const PLANTS: [&str; 3] = ["sim", "planar", "spatial"];

/// Open a plant by name: `sim` with a preset (`paper`, `stationary`), or `planar` or
/// `spatial` (the rehearsal arm that is not the paper's) with its number of links as
/// the preset (e.g. `10`).
pub fn open_plant(plant: &str, preset: &str, seed: u64) -> Result<Box<dyn Plant>, ArmError> {
    open_plant_at(plant, preset, seed, None)
}

/// [`open_plant`], continuing from a state [`Plant::save_state`] returned (the seed is
/// then unused: the noise stream continues). A plant without state ignores it.
pub fn open_plant_at(plant: &str, preset: &str, seed: u64, state: Option<&str>) -> Result<Box<dyn Plant>, ArmError> {
    match plant {
        "sim" => match state {
            Some(state) => Ok(Box::new(SimArm::restore(preset, SimParams::preset(preset)?, state)?)),
            None => Ok(Box::new(SimArm::new(preset, SimParams::preset(preset)?, seed))),
        },
        "planar" => {
            let links = preset.parse::<usize>().ok().filter(|&n| (1..=64).contains(&n)).ok_or_else(|| {
                ArmError::Unknown { kind: "planar link count", name: preset.into(), valid: "1..=64".into() }
            })?;
            Ok(Box::new(PlanarArm::new(links, 0.5)))
        }
        "spatial" => {
            let links = preset.parse::<usize>().ok().filter(|&n| (1..=64).contains(&n)).ok_or_else(|| {
                ArmError::Unknown { kind: "spatial link count", name: preset.into(), valid: "1..=64".into() }
            })?;
            Ok(Box::new(SpatialArm::new(links, seed)))
        }
        _ => Err(ArmError::Unknown { kind: "plant", name: plant.into(), valid: PLANTS.join(", ") }),
    }
}
