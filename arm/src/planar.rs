//! A planar N-link arm driven by agonist–antagonist muscle pairs.
//!
//! Kinematic and stateless, for fast tests of the learning stages and comparison
//! with published planar goal babbling (Rolf et al. 2010: links of equal length,
//! total length 1). Joint j turns by θ_j = span·(p_{2j} − p_{2j+1}) / 0.4, so the
//! same 0–0.4 MPa boundary and safety layer apply; the marker is the tip (x, y, 0).
//! 2N muscles for N joints: motor redundancy grows with N.

use crate::boundary::{ArmInfo, MuscleInfo, Observation, PRESSURE_MAX, PRESSURE_MIN, Plant, Reach};
use crate::error::ArmError;

pub struct PlanarArm {
    info: ArmInfo,
    links: usize,
    link_length: f64,
    span: f64,
    /// Robot time in nanoseconds.
    t_ns: u64,
}

impl PlanarArm {
    /// `links` joints, total length 1 m, each joint ±`span` rad over the pressure difference range.
    pub fn new(links: usize, span: f64) -> Self {
        let links = links.max(1);
        let muscles = (0..2 * links)
            .map(|i| MuscleInfo {
                name: format!("muscle_{}", i + 1),
                label: format!("joint {} {}", i / 2 + 1, if i % 2 == 0 { "agonist" } else { "antagonist" }),
            })
            .collect();
        // Home: a slightly bent arm, away from the straight-arm singularity.
        let home = (0..2 * links).map(|i| if i % 2 == 0 { 0.22 } else { 0.18 }).collect();
        PlanarArm {
            info: ArmInfo {
                name: format!("planar:{links}"),
                muscles,
                pressure_range: [PRESSURE_MIN, PRESSURE_MAX],
                unit: crate::boundary::MPA.into(),
                settles: false,
                command_rate_hz: 5.0,
                home,
                // Links of 1/links m from the origin: the arm is 1 m long.
                reach: Some(Reach { base: [0.0; 3], radius: 1.0 }),
            },
            links,
            link_length: 1.0 / links as f64,
            span,
            t_ns: 0,
        }
    }

    pub fn tip(&self, pressures: &[f64]) -> [f64; 3] {
        let (mut x, mut y, mut angle) = (0.0, 0.0, 0.0);
        for j in 0..self.links {
            angle += self.span * (pressures[2 * j] - pressures[2 * j + 1]) / PRESSURE_MAX;
            x += self.link_length * angle.cos();
            y += self.link_length * angle.sin();
        }
        [x, y, 0.0]
    }
}

impl Plant for PlanarArm {
    fn info(&self) -> &ArmInfo {
        &self.info
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        if command.len() != 2 * self.links {
            return Err(ArmError::WrongLength { expected: 2 * self.links, got: command.len() });
        }
        self.t_ns += crate::boundary::nanos(1.0 / self.info.command_rate_hz);
        Ok(Observation { t: crate::boundary::seconds(self.t_ns), q: command.to_vec(), x: self.tip(command) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balanced_pairs_give_a_straight_arm_of_unit_length() {
        let arm = PlanarArm::new(10, 0.5);
        let tip = arm.tip(&[0.2; 20]);
        assert!((tip[0] - 1.0).abs() < 1e-12 && tip[1].abs() < 1e-12);
    }

    #[test]
    fn one_agonist_bends_towards_positive_y() {
        let arm = PlanarArm::new(2, 0.5);
        let tip = arm.tip(&[0.4, 0.0, 0.2, 0.2]);
        assert!(tip[1] > 0.0);
    }
}
