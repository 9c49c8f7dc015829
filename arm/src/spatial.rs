//! A rehearsal arm that is not the paper's: N links in a vertical plane that turns
//! about the vertical axis, each joint (and the turn) driven by an agonist–antagonist
//! pair, a camera with Gaussian noise on the hand marker. 2N + 2 muscles, a reach of
//! [`REACH`] m: another muscle count and another workspace scale than the PAM arm's,
//! so a pipeline run on it (in process, or served over ROS by `babble sim-arm --ros
//! --plant spatial`) shows whether every report, figure and default describes the arm
//! it ran on. Kinematic (no dynamics, no creep): joint j turns by
//! θ_j = span·(p_{2j+2} − p_{2j+3}) / 0.4 and the plane by φ = span·(p_0 − p_1) / 0.4.

use crate::boundary::{ArmInfo, MuscleInfo, Observation, PRESSURE_MAX, PRESSURE_MIN, Plant, Reach};
use crate::error::ArmError;

/// The arm's length when straight (m): links of REACH / N.
pub const REACH: f64 = 0.6;
/// Each joint's turn over the whole pressure difference (rad).
pub const SPAN: f64 = 0.8;
/// The camera's noise on each coordinate of the marker (m).
pub const CAMERA_SD: f64 = 0.001;

pub struct SpatialArm {
    info: ArmInfo,
    links: usize,
    rng: babble_seeds::StreamRng,
    frames: babble_seeds::StreamRng,
    last: Option<[f64; 3]>,
    /// Robot time in nanoseconds.
    t_ns: u64,
}

impl SpatialArm {
    pub fn new(links: usize, seed: u64) -> Self {
        let links = links.max(1);
        let mut muscles = vec![
            MuscleInfo { name: "muscle_1".into(), label: "turn agonist".into() },
            MuscleInfo { name: "muscle_2".into(), label: "turn antagonist".into() },
        ];
        for i in 0..2 * links {
            muscles.push(MuscleInfo {
                name: format!("muscle_{}", i + 3),
                label: format!("joint {} {}", i / 2 + 1, if i % 2 == 0 { "agonist" } else { "antagonist" }),
            });
        }
        // Home: turned to +x, the shoulder raised and the rest bent back down, away
        // from the straight-arm singularity.
        let mut home = vec![0.2, 0.2];
        for j in 0..links {
            home.extend(if j == 0 { [0.3, 0.1] } else { [0.15, 0.25] });
        }
        SpatialArm {
            info: ArmInfo {
                name: format!("spatial:{links}"),
                muscles,
                pressure_range: [PRESSURE_MIN, PRESSURE_MAX],
                unit: crate::boundary::MPA.into(),
                settles: false,
                command_rate_hz: 5.0,
                home,
                reach: Some(Reach { base: [0.0; 3], radius: REACH }),
            },
            links,
            rng: babble_seeds::stream!(seed, "spatial", "noise"),
            frames: babble_seeds::stream!(seed, "spatial", "frames"),
            last: None,
            t_ns: 0,
        }
    }

    /// Where the hand is under `pressures`, without the camera's noise.
    pub fn hand(&self, pressures: &[f64]) -> [f64; 3] {
        let turn = SPAN * (pressures[0] - pressures[1]) / PRESSURE_MAX;
        let (mut r, mut z, mut angle) = (0.0, 0.0, 0.0);
        let link = REACH / self.links as f64;
        for j in 0..self.links {
            angle += SPAN * (pressures[2 * j + 2] - pressures[2 * j + 3]) / PRESSURE_MAX;
            r += link * angle.cos();
            z += link * angle.sin();
        }
        [r * turn.cos(), r * turn.sin(), z]
    }

    fn seen(rng: &mut babble_seeds::StreamRng, at: [f64; 3]) -> [f64; 3] {
        crate::boundary::seen_by_camera(rng, CAMERA_SD, at)
    }
}

impl Plant for SpatialArm {
    fn info(&self) -> &ArmInfo {
        &self.info
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        let n = self.info.n_muscles();
        if command.len() != n {
            return Err(ArmError::WrongLength { expected: n, got: command.len() });
        }
        self.t_ns += crate::boundary::nanos(1.0 / self.info.command_rate_hz);
        let at = self.hand(command);
        self.last = Some(at);
        Ok(Observation {
            t: crate::boundary::seconds(self.t_ns),
            q: command.to_vec(),
            x: Self::seen(&mut self.rng, at),
        })
    }

    fn frame(&mut self) -> Option<[f64; 3]> {
        let at = self.last?;
        Some(Self::seen(&mut self.frames, at))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_is_another_arm_than_the_papers() {
        let arm = SpatialArm::new(3, 1);
        assert_eq!(arm.info().n_muscles(), 8);
        assert_eq!(arm.info().home.len(), 8);
        // Straight and unturned, the hand is REACH out along +x.
        let tip = arm.hand(&[0.2; 8]);
        assert!((tip[0] - REACH).abs() < 1e-12 && tip[1].abs() < 1e-12 && tip[2].abs() < 1e-12, "{tip:?}");
    }

    #[test]
    fn the_turn_moves_the_hand_out_of_the_plane_and_the_camera_is_seeded() {
        let arm = SpatialArm::new(2, 1);
        let tip = arm.hand(&[0.4, 0.0, 0.3, 0.1, 0.2, 0.2]);
        assert!(tip[1] > 0.1 && tip[2] > 0.1, "{tip:?}");
        let observe = |seed| SpatialArm::new(2, seed).apply(&[0.2; 6]).unwrap().x;
        assert_eq!(observe(4), observe(4));
        assert_ne!(observe(4), observe(5));
        let x = observe(4);
        assert!((x[0] - REACH).abs() < 6.0 * CAMERA_SD, "{x:?}");
    }
}
