//! The paper's control-accuracy protocol (after Rolf & Steil 2014): P random
//! postures, each commanded R times. Each round visits the postures in a fresh
//! random order: with a fixed order every posture would always be approached from
//! the same predecessor, and a hysteretic arm would look perfectly repeatable.
//!   D = 1/P Σ_p 1/R Σ_r ‖x_p^r − x̄_p‖.

use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::arm::Arm;
use crate::error::ArmError;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Repeatability {
    pub postures: usize,
    pub repeats: usize,
    /// D (m).
    pub d: f64,
    /// Per posture: mean distance to its mean position (m).
    pub per_posture: Vec<f64>,
    /// Every reach, in the order commanded.
    pub reaches: Vec<Reach>,
    /// Commands sent, via-points included, and the robot time they took (s).
    pub commands: u64,
    pub robot_time: f64,
}

/// One commanded posture and where the marker settled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reach {
    pub posture: usize,
    /// The round, 0..R.
    pub repeat: usize,
    pub q_target: Vec<f64>,
    /// Measured pressures at the end of the reach.
    pub q: Vec<f64>,
    pub x: [f64; 3],
    /// Robot time at the end of the reach (s).
    pub t: f64,
    /// Distance to the mean position of this posture's R reaches (m).
    pub spread: f64,
}

pub fn measure(arm: &mut Arm, postures: usize, repeats: usize, seed: u64) -> Result<Repeatability, ArmError> {
    let n = arm.info().n_muscles();
    let [lo, hi] = arm.info().pressure_range;
    let mut rng = babble_seeds::stream!(seed, "repeatability");
    let targets: Vec<Vec<f64>> = (0..postures).map(|_| (0..n).map(|_| rng.random_range(lo..=hi)).collect()).collect();
    let mut reached = vec![Vec::with_capacity(repeats); postures];
    let start_commands = arm.stats().commands;
    let mut t0 = None;
    let mut t1 = 0.0;
    let mut order: Vec<usize> = (0..postures).collect();
    let mut reaches = Vec::with_capacity(postures * repeats);
    for repeat in 0..repeats {
        shuffle(&mut order, &mut rng);
        for &p in &order {
            let target = &targets[p];
            let steps = arm.reach(target)?;
            let first = &steps[0].observation;
            t0.get_or_insert(first.t - arm.info().command_period());
            let last = &steps[steps.len() - 1].observation;
            t1 = last.t;
            reached[p].push(last.x);
            reaches.push(Reach {
                posture: p,
                repeat,
                q_target: target.clone(),
                q: last.q.clone(),
                x: last.x,
                t: last.t,
                spread: 0.0,
            });
        }
    }
    let means: Vec<[f64; 3]> = reached.iter().map(|xs| mean(xs)).collect();
    for r in &mut reaches {
        r.spread = distance(r.x, means[r.posture]);
    }
    let per_posture: Vec<f64> = reached
        .iter()
        .zip(&means)
        .map(|(xs, m)| xs.iter().map(|x| distance(*x, *m)).sum::<f64>() / xs.len().max(1) as f64)
        .collect();
    let d = per_posture.iter().sum::<f64>() / postures.max(1) as f64;
    Ok(Repeatability {
        postures,
        repeats,
        d,
        per_posture,
        reaches,
        commands: arm.stats().commands - start_commands,
        robot_time: t1 - t0.unwrap_or(t1),
    })
}

/// Fisher–Yates, written out so the order depends only on the stream, not on a
/// library's shuffling algorithm.
fn shuffle(items: &mut [usize], rng: &mut babble_seeds::StreamRng) {
    for i in (1..items.len()).rev() {
        let j = rng.random_range(0..=i);
        items.swap(i, j);
    }
}

fn mean(xs: &[[f64; 3]]) -> [f64; 3] {
    let n = xs.len().max(1) as f64;
    let mut mean = [0.0; 3];
    for x in xs {
        for k in 0..3 {
            mean[k] += x[k] / n;
        }
    }
    mean
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_positions_have_zero_spread() {
        let same = [[1.0, 2.0, 3.0]; 4];
        assert_eq!(distance(same[0], mean(&same)), 0.0);
        let pair = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert!((distance(pair[0], mean(&pair)) - 1.0).abs() < 1e-15);
    }
}
