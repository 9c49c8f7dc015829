//! How a recorded arm's commands drive the simulator family's 24 PAMs. The family is
//! the paper's arm; a recording of another arm (another muscle count, another unit)
//! is fitted through a stated map, so that the misfit rules can say how far the
//! family is from it, instead of refusing the recording. The rule (docs/calibration.md,
//! "Another arm"): family muscle j takes recorded muscle ⌊j·m/24⌋ of the m recorded
//! (the identity for 24 muscles), or the muscles given by index; each command is
//! scaled linearly from the recorded arm's range onto 0–0.4 MPa.

use babble_arm::boundary::{PRESSURE_MAX, PRESSURE_MIN};
use babble_arm::sim::N_MUSCLES;
use babble_schemas::Commands;

/// A map that cannot be made, by what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    #[error("the recording has no muscles")]
    NoMuscles,
    #[error(
        "{0} muscle indices given: the simulator family has {N_MUSCLES} muscles, give one recorded muscle (0-based \
         index) for each"
    )]
    Count(usize),
    #[error("muscle index {index} given: the recording has {recorded} muscles (0 to {})", recorded - 1)]
    Index { index: usize, recorded: usize },
}

#[derive(Debug, Clone, PartialEq)]
pub struct MuscleMap {
    /// The recorded muscle each of the family's muscles takes, in the family's order.
    pub from: [usize; N_MUSCLES],
    /// How many muscles the recorded arm has, and its command unit and range.
    pub recorded: usize,
    pub commands: Commands,
    /// True when the map was given (by index), false for the positional rule.
    pub given: bool,
}

impl MuscleMap {
    /// The positional rule for an arm of `recorded` muscles in `commands`.
    pub fn by_position(recorded: usize, commands: &Commands) -> Result<Self, MapError> {
        if recorded == 0 {
            return Err(MapError::NoMuscles);
        }
        Ok(MuscleMap {
            from: std::array::from_fn(|j| j * recorded / N_MUSCLES),
            recorded,
            commands: commands.clone(),
            given: false,
        })
    }

    /// The map `from` (one recorded muscle index per family muscle, 24 of them).
    pub fn given(from: &[usize], recorded: usize, commands: &Commands) -> Result<Self, MapError> {
        if from.len() != N_MUSCLES {
            return Err(MapError::Count(from.len()));
        }
        if let Some(&index) = from.iter().find(|&&i| i >= recorded) {
            return Err(MapError::Index { index, recorded });
        }
        Ok(MuscleMap { from: std::array::from_fn(|j| from[j]), recorded, commands: commands.clone(), given: true })
    }

    /// The recorded arm is the family's own: 24 PAMs in MPa, mapped one to one.
    pub fn is_identity(&self) -> bool {
        self.commands.is_pam() && self.recorded == N_MUSCLES && self.from.iter().enumerate().all(|(j, &i)| i == j)
    }

    /// A recorded row in the family's muscles and MPa. The PAM arm's rows are taken as
    /// they are (no arithmetic: the same bits as before any map existed).
    pub fn map(&self, row: &[f64]) -> [f64; N_MUSCLES] {
        if self.commands.is_pam() {
            return std::array::from_fn(|j| row[self.from[j]]);
        }
        let [lo, hi] = self.commands.range;
        let span = PRESSURE_MAX - PRESSURE_MIN;
        std::array::from_fn(|j| PRESSURE_MIN + span * (row[self.from[j]] - lo) / (hi - lo))
    }

    /// The map in words, for the fit's report; None for the identity.
    pub fn describe(&self) -> Option<String> {
        if self.is_identity() {
            return None;
        }
        let [lo, hi] = self.commands.range;
        let used = {
            let mut u = self.from.to_vec();
            u.sort_unstable();
            u.dedup();
            u.len()
        };
        Some(format!(
            "the recorded arm has {} muscles commanded in {} [{lo}, {hi}]; the family's {N_MUSCLES} PAMs take recorded \
             muscles {:?} ({}; {used} of the {} drive the twin), each scaled linearly onto 0–0.4 MPa",
            self.recorded,
            self.commands.unit,
            self.from,
            if self.given { "as given" } else { "by position, ⌊j·m/24⌋" },
            self.recorded
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pam_arm_maps_to_itself_and_another_arm_by_position_and_scale() {
        let pam = MuscleMap::by_position(N_MUSCLES, &Commands::pam()).unwrap();
        assert!(pam.is_identity() && pam.describe().is_none());
        let row: Vec<f64> = (0..N_MUSCLES).map(|i| 0.4 * i as f64 / 23.0).collect();
        assert_eq!(pam.map(&row).to_vec(), row);
        let activation = Commands { unit: "activation".into(), range: [0.0, 1.0] };
        let m = MuscleMap::by_position(32, &activation).unwrap();
        assert_eq!(&m.from[..5], &[0, 1, 2, 4, 5]);
        assert_eq!(m.from[23], 30);
        let row: Vec<f64> = (0..32).map(|i| i as f64 / 31.0).collect();
        let mapped = m.map(&row);
        assert!((mapped[3] - 0.4 * 4.0 / 31.0).abs() < 1e-15);
        let d = m.describe().unwrap();
        assert!(d.contains("32 muscles") && d.contains("by position") && d.contains("24 of the 32"), "{d}");
        let short = MuscleMap::by_position(7, &activation).unwrap();
        assert!(short.from.iter().all(|&i| i < 7) && short.from[23] == 6);
    }

    #[test]
    fn a_given_map_must_name_24_muscles_of_the_recording() {
        let a = Commands { unit: "activation".into(), range: [0.0, 1.0] };
        assert!(MuscleMap::given(&[0; 23], 32, &a).unwrap_err().to_string().contains("24 muscles"));
        let e = MuscleMap::given(&[32; 24], 32, &a).unwrap_err().to_string();
        assert!(e.contains("index 32") && e.contains("0 to 31"), "{e}");
        let m = MuscleMap::given(&[3; 24], 32, &a).unwrap();
        assert!(m.describe().unwrap().contains("as given") && m.describe().unwrap().contains("1 of the 32"));
    }
}
