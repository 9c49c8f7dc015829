//! `babble sim-arm --ros`: the simulated arm as a ROS node, so the whole live path
//! (adapter, safety, recording, resume) runs without the robot. It subscribes to
//! `/musculature/command` and publishes `/musculature/state`, `/hand_pose` and
//! `/training/state_data` at a fixed rate (100 Hz, as the arm stack does), each
//! command moving the simulated plant to its next equilibrium.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use babble_arm::{Observation, Plant};
use babble_log::decode::{self, MuscleField};
use babble_log::ros1;

use crate::arm::RosConfig;
use crate::node::{Node, RosError};

pub struct SimNodeOptions {
    /// Topics and master as the adapter uses them (its node_name is replaced).
    pub ros: RosConfig,
    pub node_name: String,
    /// Publications per second of state, pose and training data.
    pub rate_hz: f64,
    /// Pressures the arm holds when it comes up (MPa); None: its home posture. A
    /// deflated arm (all zero) rehearses a regulator that lost its air.
    pub start: Option<Vec<f64>>,
    /// A fault of the arm stack to rehearse (and to test `babble arm check` against).
    pub fault: Option<Fault>,
}

/// What a broken arm stack does, one at a time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fault {
    /// The tracker is not running: no pose, no training data.
    NoPose,
    /// The state publisher is not running.
    NoState,
    /// The pose topic carries geometry_msgs/Point instead of PoseStamped.
    WrongPoseType,
    /// The tracker lost the ball: every position is NaN.
    NanMarker,
    /// The tracker repeats its first position whatever the arm does.
    FrozenMarker,
}

impl Fault {
    pub const NAMES: [&'static str; 5] = ["no-pose", "no-state", "wrong-pose-type", "nan-marker", "frozen-marker"];

    pub fn parse(name: &str) -> Option<Fault> {
        Some(match name {
            "no-pose" => Fault::NoPose,
            "no-state" => Fault::NoState,
            "wrong-pose-type" => Fault::WrongPoseType,
            "nan-marker" => Fault::NanMarker,
            "frozen-marker" => Fault::FrozenMarker,
            _ => return None,
        })
    }
}

/// Run until `stop` is set or Ctrl-C is pressed (or the process ends). `on_ready` is called once the node
/// is registered and publishing.
pub fn run(
    mut plant: Box<dyn Plant>,
    options: &SimNodeOptions,
    stop: &AtomicBool,
    on_ready: &mut dyn FnMut(&Node),
) -> Result<u64, RosError> {
    let mut config = options.ros.node_config();
    config.name = options.node_name.clone();
    let node = Node::start(&config)?;
    let r = &options.ros;
    let fault = options.fault;
    let state_pub = match fault {
        Some(Fault::NoState) => None,
        _ => Some(node.advertise(&r.state_topic, &ros1::MUSCULATURE_STATE, false)?),
    };
    let (pose_pub, training_pub) = match fault {
        Some(Fault::NoPose) => (None, None),
        Some(Fault::WrongPoseType) => (Some(node.advertise(&r.pose_topic, &ros1::POINT, false)?), None),
        _ => (
            Some(node.advertise(&r.pose_topic, &ros1::POSE_STAMPED, false)?),
            Some(node.advertise(&r.training_topic, &ros1::TRAINING_DATA, false)?),
        ),
    };
    let commands = node.subscribe(&r.command_topic, &ros1::MUSCULATURE_COMMAND)?;
    let names: Vec<String> = plant.info().muscles.iter().map(|m| m.name.clone()).collect();
    let start = options.start.clone().unwrap_or_else(|| plant.info().home.clone());
    let mut desired = start.clone();
    let mut obs: Observation = plant.apply(&start).map_err(|e| RosError::Io(e.to_string()))?;
    let first_x = obs.x;
    on_ready(&node);
    let period = Duration::from_secs_f64(1.0 / options.rate_hz);
    let mut next = Instant::now();
    let mut seq = 0u32;
    let mut applied = 0u64;
    while !stop.load(Ordering::SeqCst) && !babble_arm::interrupt::requested() {
        while let Ok(m) = commands.rx.try_recv() {
            let mut q = vec![f64::NAN; names.len()];
            let mut k = 0;
            let ok = decode::visit_muscles(&m.data, MuscleField::CommandPressure, &mut |name, v, mode| {
                let i = if names.get(k).is_some_and(|n| n.as_bytes() == name) {
                    Some(k)
                } else {
                    names.iter().position(|n| n.as_bytes() == name)
                };
                if let (Some(i), 0) = (i, mode) {
                    q[i] = v;
                }
                k += 1;
            });
            if ok.is_err() || q.iter().any(|v| !v.is_finite()) {
                eprintln!("sim-arm: ignoring a command that is not a full pressure command");
                continue;
            }
            match plant.apply(&q) {
                Ok(o) => {
                    obs = o;
                    desired = q;
                    applied += 1;
                }
                Err(e) => eprintln!("sim-arm: {e}"),
            }
        }
        seq = seq.wrapping_add(1);
        let t = crate::node::ros_now();
        // A tracker measures every frame anew; a frozen one repeats itself.
        let x = match fault {
            Some(Fault::NanMarker) => [f64::NAN; 3],
            Some(Fault::FrozenMarker) => first_x,
            _ => plant.frame().unwrap_or(obs.x),
        };
        if let Some(p) = &state_pub {
            p.publish(&ros1::musculature_state(seq, t, &names, &desired, &obs.q));
        }
        if let Some(p) = &pose_pub {
            if fault == Some(Fault::WrongPoseType) {
                p.publish(&x.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>());
            } else {
                p.publish(&ros1::pose_stamped(seq, t, x));
            }
        }
        if let Some(p) = &training_pub {
            p.publish(&ros1::training_data(seq, t, &names, &desired, &obs.q, x));
        }
        next += period;
        let now = Instant::now();
        if next > now {
            std::thread::sleep(next - now);
        } else {
            next = now;
        }
    }
    node.shutdown();
    Ok(applied)
}
