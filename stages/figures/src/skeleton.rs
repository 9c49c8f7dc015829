//! The simulated arm's skeleton at a posture, for drawing: joint origins, the marker,
//! and where each muscle acts (the joints its moment arms span).

use babble_arm::sim::skeleton::Angles;
use babble_arm::{Plant, SimArm, SimParams};

pub struct Skeleton {
    /// Base marker, then every joint origin with a distinct position, then the marker.
    pub chain: Vec<[f64; 3]>,
    /// Per muscle: the segment it is drawn on (first and last joint it acts on).
    pub muscles: Vec<([f64; 3], [f64; 3])>,
}

/// The noiseless (`stationary`) simulated arm settled at pressures `q`, from home.
pub fn at(q: &[f64]) -> Option<Skeleton> {
    let mut sim = SimArm::new("stationary", SimParams::stationary(), 0);
    let home = sim.info().home.clone();
    sim.apply(&home).ok()?;
    sim.apply(q).ok()?;
    let theta = Angles::from(sim.joint_angles());
    let statics = sim.statics();
    let pose = statics.skeleton.pose(&theta);
    let mut chain: Vec<[f64; 3]> = vec![[0.0; 3]];
    for o in pose.origin.iter() {
        let p = [o.x, o.y, o.z];
        if chain.last().is_none_or(|l| (0..3).map(|k| (l[k] - p[k]).powi(2)).sum::<f64>() > 1e-8) {
            chain.push(p);
        }
    }
    chain.push([pose.marker.x, pose.marker.y, pose.marker.z]);
    let origin = |j: usize| [pose.origin[j].x, pose.origin[j].y, pose.origin[j].z];
    let muscles = statics
        .muscles
        .iter()
        .map(|m| {
            let acts: Vec<usize> = (0..m.moment.len()).filter(|&j| m.moment[j].abs() > 1e-9).collect();
            let first = acts.first().copied().unwrap_or(0);
            let last = acts.last().copied().unwrap_or(first);
            // A one-joint muscle is drawn along the segment after its joint.
            let end = if last == first { (first + 1).min(pose.origin.len() - 1) } else { last };
            let b = if end == first { [pose.marker.x, pose.marker.y, pose.marker.z] } else { origin(end) };
            (origin(first), b)
        })
        .collect();
    Some(Skeleton { chain, muscles })
}
