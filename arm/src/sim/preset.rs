//! The `paper` arm: geometry, masses and muscles of a 10-DoF anthropomorphic arm
//! after the upper-limb robot of Hitzmann et al. (2018) used in the paper.
//!
//! Joints (rad; + is the anatomical direction named first):
//!  1 girdle elevation/depression, 2 protraction/retraction, 3 scapular upward/downward
//!  rotation, 4 shoulder flexion/extension, 5 abduction/adduction, 6 external/internal
//!  rotation, 7 elbow flexion, 8 supination/pronation, 9 wrist flexion/extension,
//!  10 radial/ulnar deviation.
//! Muscles 3, 7, 8, 10, 11, 15, 18, 19, 20 carry the names of the paper's Table I.

use nalgebra::Vector3;

use crate::sim::muscle::Muscle;
use crate::sim::skeleton::{Joint, Mass, N_JOINTS, Skeleton};

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

pub fn paper_skeleton() -> Skeleton {
    // Passive stiffness is high on the girdle and shoulder (the robot's PAMs are
    // mounted with elastic tendons and the joints carry springs) and low on the
    // elbow, so random pressures sweep the hand mostly along the elbow's arc: the
    // curved, non-convex workspace of the real arm.
    let joint = |name, offset, axis, limits: [f64; 2], stiffness, rest, friction| Joint {
        stiffness,
        friction,
        name,
        offset,
        axis,
        limits,
        rest,
    };
    Skeleton {
        // Sternoclavicular joint, above and to the right of the red base marker.
        base: v(0.0, -0.04, 0.30),
        joints: vec![
            joint("girdle_elevation", v(0.0, 0.0, 0.0), v(-1.0, 0.0, 0.0), [-0.25, 0.35], 80.0, 0.0, 1.2),
            joint("girdle_protraction", v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), [-0.35, 0.35], 100.0, 0.0, 1.0),
            joint("scapular_rotation", v(0.0, -0.10, 0.0), v(-1.0, 0.0, 0.0), [-0.3, 0.45], 70.0, 0.0, 1.2),
            joint("shoulder_flexion", v(0.0, -0.06, 0.02), v(0.0, -1.0, 0.0), [-0.6, 1.5], 65.0, 0.0, 1.0),
            joint("shoulder_abduction", v(0.0, 0.0, 0.0), v(-1.0, 0.0, 0.0), [-0.15, 1.3], 65.0, 0.0, 1.0),
            joint("shoulder_rotation", v(0.0, 0.0, 0.0), v(0.0, 0.0, -1.0), [-0.9, 0.9], 70.0, 0.0, 1.2),
            joint("elbow_flexion", v(0.0, 0.0, -0.28), v(0.0, -1.0, 0.0), [0.0, 2.3], 1.0, 0.25, 0.4),
            joint("forearm_supination", v(0.0, 0.0, 0.0), v(0.0, 0.0, -1.0), [-1.2, 1.2], 10.0, 0.0, 0.16),
            joint("wrist_flexion", v(0.0, 0.0, -0.25), v(0.0, -1.0, 0.0), [-1.0, 1.0], 15.0, 0.0, 0.2),
            joint("wrist_deviation", v(0.0, 0.0, 0.0), v(-1.0, 0.0, 0.0), [-0.4, 0.4], 10.0, 0.0, 0.12),
        ],
        masses: vec![
            Mass { joint: 2, kg: 0.35, at: v(0.0, -0.03, 0.0) },
            Mass { joint: 5, kg: 0.55, at: v(0.0, 0.0, -0.14) },
            Mass { joint: 7, kg: 0.40, at: v(0.0, 0.0, -0.12) },
            Mass { joint: 9, kg: 0.15, at: v(0.02, 0.0, -0.06) },
        ],
        marker: v(0.02, 0.0, -0.08),
        limit_stiffness: 80.0,
    }
}

/// The reach of the `paper` arm: the ball around its first joint whose radius is the
/// sum of the link offsets and the marker's distance from the last joint.
pub fn paper_reach() -> crate::Reach {
    let s = paper_skeleton();
    let radius = s.joints.iter().map(|j| j.offset.norm()).sum::<f64>() + s.marker.norm();
    crate::Reach { base: [s.base.x, s.base.y, s.base.z], radius }
}

/// The `paper` arm's workspace: the volume (m³) of the convex hull of its hand over
/// 2000 uniform random postures, each reached by via-points from the last, as `babble
/// arm scale --plant sim --preset paper` measures it (seed 1). The length rule on
/// another arm compares that arm's measured workspace with this (docs/fidelity.md,
/// "Lengths on another arm"); tests/any_arm.rs measures it again and wants these bits.
pub const PAPER_WORKSPACE_M3: f64 = 0.004313514767327412;

/// Moment arms (m) on the ten joints, in the order of the module docs.
const MOMENTS: [(&str, f64, [f64; N_JOINTS]); 24] = [
    ("upper trapezius", 0.005, [0.030, 0.0, 0.015, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("levator scapulae", 0.004, [0.025, 0.0, -0.010, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("serratus anterior", 0.005, [0.0, 0.030, 0.020, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("rhomboid", 0.004, [0.010, -0.030, -0.015, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("lower trapezius", 0.004, [-0.020, -0.010, 0.015, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("pectoralis minor", 0.004, [-0.020, 0.020, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("latissimus dorsi", 0.005, [0.0, 0.0, -0.020, -0.020, -0.015, -0.010, 0.0, 0.0, 0.0, 0.0]),
    ("rear deltoid", 0.005, [0.0, 0.0, 0.0, -0.025, 0.010, 0.010, 0.0, 0.0, 0.0, 0.0]),
    ("pectoralis major", 0.005, [0.0, 0.010, 0.0, 0.020, -0.020, -0.010, 0.0, 0.0, 0.0, 0.0]),
    ("front deltoid", 0.005, [0.0, 0.0, 0.0, 0.025, 0.010, -0.008, 0.0, 0.0, 0.0, 0.0]),
    ("medial deltoid", 0.005, [0.0, 0.0, 0.0, 0.0, 0.030, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ("teres major", 0.004, [0.0, 0.0, 0.0, -0.015, -0.020, -0.010, 0.0, 0.0, 0.0, 0.0]),
    ("infraspinatus", 0.004, [0.0, 0.0, 0.0, 0.0, 0.0, 0.020, 0.0, 0.0, 0.0, 0.0]),
    ("subscapularis", 0.004, [0.0, 0.0, 0.0, 0.0, 0.0, -0.020, 0.0, 0.0, 0.0, 0.0]),
    ("biceps brachii", 0.005, [0.0, 0.0, 0.0, 0.015, 0.0, 0.0, 0.030, 0.010, 0.0, 0.0]),
    ("triceps long head", 0.005, [0.0, 0.0, 0.0, -0.015, 0.0, 0.0, -0.025, 0.0, 0.0, 0.0]),
    ("triceps lateral head", 0.005, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.025, 0.0, 0.0, 0.0]),
    ("brachialis", 0.005, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.028, 0.0, 0.0, 0.0]),
    ("pronator", 0.0035, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.008, -0.015, 0.0, 0.0]),
    ("supinator", 0.0035, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.015, 0.0, 0.0]),
    ("flexor carpi radialis", 0.003, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.005, 0.0, 0.015, 0.008]),
    ("extensor carpi radialis", 0.003, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.004, 0.0, -0.015, 0.008]),
    ("flexor carpi ulnaris", 0.003, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.015, -0.010]),
    ("extensor carpi ulnaris", 0.003, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.015, -0.010]),
];

/// The home posture q_home (MPa): every muscle at mid-range, elbow flexors (biceps,
/// brachialis) slightly above and extensors (triceps) slightly below, which puts
/// the marker on the reachable arc nearest to the goal space's centroid (the
/// centroid of a curved workspace is itself not reachable).
pub fn paper_home() -> [f64; 24] {
    let mut home = [0.2; 24];
    for m in [15, 18] {
        home[m - 1] += 0.05;
    }
    for m in [16, 17] {
        home[m - 1] -= 0.05;
    }
    home
}

pub fn paper_muscles() -> Vec<Muscle> {
    MOMENTS
        .iter()
        .map(|&(label, r0, moment)| Muscle {
            label,
            r0,
            alpha0: 23f64.to_radians(),
            k: 1.25,
            length: 0.22,
            eps0: 0.06,
            moment,
        })
        .collect()
}
