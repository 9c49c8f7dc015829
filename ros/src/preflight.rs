//! `babble arm check`: what a new arm (or an arm after a change) must offer before any
//! stage moves it, checked against the `[arm.ros]` settings. It **sends no command**: it
//! registers only as a subscriber of the state and pose topics, and reads the master.
//!
//! Each check has a status, what was observed, and what to do when it fails. A failed
//! check makes a live stage fail or misbehave; a warning is something a run survives but
//! a researcher should know (a rate that leaves some observations one pose thin).

use std::time::{Duration, Instant};

use babble_arm::SafetyConfig;
use babble_log::decode;
use babble_log::ros1::{self, MsgType};
use serde::Serialize;

use crate::arm::RosConfig;
use crate::node::Node;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Pass,
    Warn,
    Fail,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    pub check: String,
    pub status: Status,
    pub observed: String,
    /// What to do about it (empty when it passed).
    pub fix: String,
}

pub struct PreflightOptions {
    /// Seconds to listen to the state and pose topics.
    pub listen: f64,
    pub safety: SafetyConfig,
    /// The pipeline has a stage that needs the reach (the active learner).
    pub needs_reach: bool,
    /// A goal box (min, max corners, m) a stage of the pipeline sets.
    pub goal_box: Option<[[f64; 3]; 2]>,
}

/// Every check, in the order a researcher fixes them.
pub fn preflight(config: &RosConfig, options: &PreflightOptions) -> Vec<Check> {
    let mut out = Checks::default();
    match config
        .validate()
        .map_err(|e| e.to_string())
        .and_then(|()| options.safety.validate().map_err(|e| e.to_string()))
    {
        Ok(()) => {
            out.pass("settings", format!("[arm.ros] and [arm.safety] in range; {} muscles", config.muscles.len()))
        }
        Err(e) => {
            out.fail("settings", e, "correct the pipeline's [arm] settings");
            return out.done();
        }
    }
    if config.command_rate_hz > options.safety.max_rate_hz {
        out.warn(
            "command rate",
            format!(
                "command_rate_hz {} above the safety layer's max_rate_hz {}: commands go at {} Hz",
                config.command_rate_hz, options.safety.max_rate_hz, options.safety.max_rate_hz
            ),
            "lower [arm.ros] command_rate_hz or raise [arm.safety] max_rate_hz",
        );
    }
    let mut node_config = config.node_config();
    node_config.name = format!("{}_check_{}", config.node_name, std::process::id());
    let node = match Node::start(&node_config) {
        Ok(n) => n,
        Err(e) => {
            out.fail(
                "master",
                e.to_string(),
                "start the ROS master (roscore) or set [arm.ros] master_uri / ROS_MASTER_URI",
            );
            return out.done();
        }
    };
    out.pass("master", format!("{} answers", config.master_uri));
    let result = listen_and_check(&node, config, options, &mut out);
    node.shutdown();
    if let Err(e) = result {
        out.fail("master", e.to_string(), "the master stopped answering during the check; restart it and check again");
    }
    out.done()
}

fn listen_and_check(
    node: &Node,
    config: &RosConfig,
    options: &PreflightOptions,
    out: &mut Checks,
) -> Result<(), crate::RosError> {
    let (pubs, subs) = node.system_state()?;
    let types = node.topic_types()?;
    let of = |map: &crate::node::TopicNodes, t: &str| map.get(t).cloned().unwrap_or_default();

    // The command topic: the arm listens, and nobody else drives it.
    let command = &config.command_topic;
    let drivers = of(&pubs, command);
    if drivers.is_empty() {
        out.pass("one driver", format!("nobody publishes {command}"));
    } else {
        out.fail(
            "one driver",
            format!("{command} is already published by {}", drivers.join(", ")),
            &format!("one arm takes one driver: stop it first (`rosnode kill {}`)", drivers[0]),
        );
    }
    let listeners = of(&subs, command);
    if listeners.is_empty() {
        out.fail(
            &format!("topic {command}"),
            "no node subscribes to it: commands would reach nobody".into(),
            "start the arm stack (or `babble sim-arm --ros`), or set [arm.ros] command_topic to the one it listens to",
        );
    } else {
        out.type_check(command, &ros1::MUSCULATURE_COMMAND, types.get(command.as_str()), &listeners.join(", "));
    }

    // The observed topics, each listened to for a while.
    let training = config.pose_source == "training";
    let wanted: Vec<(&String, &'static MsgType)> = if training {
        vec![(&config.training_topic, &ros1::TRAINING_DATA)]
    } else {
        vec![(&config.state_topic, &ros1::MUSCULATURE_STATE), (&config.pose_topic, &ros1::POSE_STAMPED)]
    };
    let mut listened = Vec::new();
    for (topic, ty) in wanted {
        let publishers = of(&pubs, topic);
        if publishers.is_empty() {
            out.fail(
                &format!("topic {topic}"),
                "no node publishes it".into(),
                &format!(
                    "start the arm stack's {}, or set [arm.ros] {} to the topic it publishes",
                    if ty.name == ros1::POSE_STAMPED.name { "hand tracker" } else { "state publisher" },
                    key_of(config, topic)
                ),
            );
            continue;
        }
        if !out.type_check(topic, ty, types.get(topic.as_str()), &publishers.join(", ")) {
            continue;
        }
        let sub = node.subscribe(topic, ty)?;
        listened.push((topic.clone(), ty, sub, publishers));
    }
    let start = Instant::now();
    let until = start + Duration::from_secs_f64(options.listen.max(0.2));
    let mut received: Vec<Vec<(Instant, Vec<u8>)>> = vec![Vec::new(); listened.len()];
    while Instant::now() < until {
        for (k, (_, _, sub, _)) in listened.iter().enumerate() {
            while let Ok(m) = sub.rx.try_recv() {
                received[k].push((m.at, m.data));
            }
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let seconds = start.elapsed().as_secs_f64();
    let mut state: Option<Vec<u8>> = None;
    let mut poses: Vec<[f64; 3]> = Vec::new();
    let mut frame = None;
    for ((topic, ty, sub, publishers), messages) in listened.iter().zip(received) {
        if sub.publishers() == 0 && messages.is_empty() {
            out.fail(
                &format!("connection {topic}"),
                format!("the master lists {} but no connection came up", publishers.join(", ")),
                "the publisher refused babble's message definition (md5sum: its .msg differs from the arm stack's) \
                 or is unreachable at the address it advertises; check ROS_IP / ROS_HOSTNAME on the arm's machine",
            );
            continue;
        }
        // A connection whose messages do not decode as the type they claim.
        let decodes = |data: &[u8]| match ty.name {
            n if n == ros1::POSE_STAMPED.name => decode::pose_stamped(data).is_ok(),
            n if n == ros1::MUSCULATURE_STATE.name => decode::musculature_state(data).is_ok(),
            _ => decode::training_data(data).is_ok(),
        };
        if let Some((_, bad)) = messages.iter().find(|(_, d)| !decodes(d)) {
            out.fail(
                &format!("messages {topic}"),
                format!("a {}-byte message does not decode as {}", bad.len(), ty.name),
                "the publisher's message layout differs from the arm stack's definition; rebuild its messages",
            );
            continue;
        }
        rate_check(out, topic, messages.len(), seconds, config);
        for (_, data) in &messages {
            if ty.name == ros1::POSE_STAMPED.name {
                if let Ok(p) = decode::pose_stamped(data) {
                    poses.push(p.position);
                    frame = Some(p.header.frame_id);
                }
            } else if ty.name == ros1::TRAINING_DATA.name {
                if let Ok(t) = decode::training_data(data) {
                    poses.push(t.hand.position);
                    frame = Some(t.hand.header.frame_id);
                }
                state = Some(data.clone());
            } else {
                state = Some(data.clone());
            }
        }
    }
    if let Some(data) = state {
        state_check(out, config, &data, training, options);
    }
    if !poses.is_empty() {
        marker_check(out, config, &poses, frame, options);
    }
    Ok(())
}

fn key_of(config: &RosConfig, topic: &str) -> &'static str {
    if topic == config.state_topic {
        "state_topic"
    } else if topic == config.pose_topic {
        "pose_topic"
    } else if topic == config.training_topic {
        "training_topic"
    } else {
        "command_topic"
    }
}

fn rate_check(out: &mut Checks, topic: &str, n: usize, seconds: f64, config: &RosConfig) {
    let rate = n as f64 / seconds;
    // What an observation needs: after a command it waits `settle`, then takes what
    // arrives; the next command is due one period after this one, or once the window
    // has passed when that is later. A publisher slower than one message in that time
    // leaves some commands without a fresh message before the next is due.
    let period = 1.0 / config.command_rate_hz;
    let after_settling = (period.max(config.settle + config.window) - config.settle).max(1e-3);
    let needed = 1.0 / after_settling;
    let full = 1.0 / config.window.max(1e-3);
    let observed = format!("{rate:.1} Hz ({n} messages in {seconds:.1} s)");
    let name = format!("rate {topic}");
    if n == 0 {
        out.fail(&name, observed, "the publisher is connected but sends nothing: is the arm stack's loop running?");
    } else if rate < needed {
        out.fail(
            &name,
            observed,
            &format!(
                "below {needed:.0} Hz, one message in the {:.0} ms an observation has after settling (the \
                 command period, or settle + window when longer, less settle): some commands would have no fresh \
                 message before the next is due; raise the publisher's rate or lower [arm.ros] command_rate_hz",
                after_settling * 1e3
            ),
        );
    } else if rate < full {
        out.warn(
            &name,
            observed,
            &format!(
                "below 1 / window ({full:.0} Hz): some observations average a single message; widen [arm.ros] window"
            ),
        );
    } else {
        out.pass(&name, observed);
    }
}

fn state_check(out: &mut Checks, config: &RosConfig, data: &[u8], training: bool, options: &PreflightOptions) {
    let muscles = if training {
        decode::training_data(data).map(|t| t.state.muscles).ok()
    } else {
        decode::musculature_state(data).map(|s| s.muscles).ok()
    };
    let Some(muscles) = muscles else { return };
    let find = |name: &String| muscles.iter().find(|m| m.name == *name);
    let missing: Vec<&str> = config.muscles.iter().filter(|n| find(n).is_none()).map(String::as_str).collect();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().take(4).copied().collect();
        let reported: Vec<&str> = muscles.iter().take(4).map(|m| m.name.as_str()).collect();
        out.fail(
            "muscles",
            format!(
                "{} of [arm.ros] muscles are not in the state ({}…); it reports {}…",
                missing.len(),
                shown.join(", "),
                reported.join(", ")
            ),
            "give [arm.ros] muscles the arm stack's names, in command order",
        );
        return;
    }
    // A sensor reads a little past its range: 2.5 % of the range's width (10 kPa on
    // the PAM arm's 0.4 MPa).
    let slack = 0.025 * (config.range[1] - config.range[0]);
    let range = config.range[0] - slack..=config.range[1] + slack;
    let bad = config
        .muscles
        .iter()
        .filter_map(find)
        .find(|m| !(range.contains(&m.current_pressure) && range.contains(&m.desired_pressure)));
    if let Some(m) = bad {
        out.fail(
            "pressures",
            format!("{}: measured {} MPa, desired {} MPa", m.name, m.current_pressure, m.desired_pressure),
            "a regulator reports a pressure outside 0–0.4 MPa or not a number: check its sensor before any run",
        );
        return;
    }
    out.pass("pressures", format!("all {} muscles measured and held inside 0–0.4 MPa", config.muscles.len()));
    let held: Vec<f64> = config.muscles.iter().filter_map(find).map(|m| m.desired_pressure).collect();
    let (i, gap) = held
        .iter()
        .zip(&config.home)
        .map(|(h, home)| (h - home).abs())
        .enumerate()
        .fold((0, 0.0f64), |best, (i, g)| if g > best.1 { (i, g) } else { best });
    let steps = (gap / options.safety.max_step).ceil() as u64;
    out.pass(
        "home",
        format!(
            "the arm holds pressures up to {gap:.3} MPa from [arm.ros] home ({}); the first reach home takes {steps} \
             command(s), each bounded by max_step {} MPa from what the arm reports",
            config.muscles[i], options.safety.max_step
        ),
    );
}

fn marker_check(
    out: &mut Checks,
    config: &RosConfig,
    poses: &[[f64; 3]],
    frame: Option<String>,
    options: &PreflightOptions,
) {
    let topic = if config.pose_source == "training" { &config.training_topic } else { &config.pose_topic };
    if let Some(p) = poses.iter().find(|p| p.iter().any(|v| !v.is_finite())) {
        out.fail(
            "marker visible",
            format!("{topic} carries {p:?}"),
            "the tracker does not see the marker: clear the camera's view of the ball, check its lighting and colour \
             thresholds",
        );
        return;
    }
    let n = poses.len();
    let frozen = n >= 5 && poses.iter().all(|p| p == &poses[0]);
    if frozen {
        out.fail(
            "marker live",
            format!("{n} poses, all exactly {:?}", poses[0]),
            "the tracker repeats one position (a frozen camera driver or a stale publisher): restart the tracker",
        );
        return;
    }
    let mean: [f64; 3] = std::array::from_fn(|k| poses.iter().map(|p| p[k]).sum::<f64>() / n as f64);
    let spread = poses.iter().map(|p| dist(p, &mean)).fold(0.0, f64::max);
    let jump = poses.windows(2).map(|w| dist(&w[0], &w[1])).fold(0.0, f64::max);
    if jump > config.max_jump {
        out.warn(
            "marker steady",
            format!("a jump of {jump:.3} m between two poses while the arm holds still"),
            "another object is being tracked at times; mask it, or a run will stop on a lost marker",
        );
    } else {
        out.pass(
            "marker visible",
            format!(
                "{n} finite poses at ({:.3}, {:.3}, {:.3}) m, within {:.1} mm of their mean",
                mean[0],
                mean[1],
                mean[2],
                spread * 1e3
            ),
        );
    }
    let frame = frame.unwrap_or_default();
    match &config.pose_frame {
        Some(want) if *want != frame => out.fail(
            "marker frame",
            format!("poses are in frame `{frame}`"),
            &format!("[arm.ros] pose_frame expects `{want}`: point the tracker at that frame, or change pose_frame"),
        ),
        Some(want) => out.pass("marker frame", format!("`{want}`")),
        None => out.pass("marker frame", format!("`{frame}` (set [arm.ros] pose_frame to require it)")),
    }
    match (&config.reach, options.needs_reach) {
        (None, true) => out.fail(
            "reach",
            "no [arm.ros] reach".into(),
            "the active learner needs the hand's reach in the tracker's frame: measure it (docs/live-runs.md)",
        ),
        (None, false) => {}
        (Some(r), _) => {
            let d = dist(&mean, &r.base);
            if d <= r.radius {
                out.pass("reach", format!("the hand is {d:.3} m from the reach's base, inside its {:.3} m", r.radius));
            } else {
                out.fail(
                    "reach",
                    format!("the hand is {d:.3} m from [arm.ros] reach's base, outside its radius {:.3} m", r.radius),
                    "the reach was measured in another frame or for another mounting: measure it again",
                );
            }
        }
    }
    if let Some([lo, hi]) = options.goal_box {
        let inside = (0..3).all(|k| lo[k] <= mean[k] && mean[k] <= hi[k]);
        if inside {
            out.pass("goal box", format!("the hand at home is inside the box {lo:?}–{hi:?}"));
        } else {
            out.fail(
                "goal box",
                format!("the hand at ({:.3}, {:.3}, {:.3}) m is outside the box {lo:?}–{hi:?}", mean[0], mean[1], mean[2]),
                "the stage's box is in another frame than the tracker's, or misplaced: set it around the hand's workspace",
            );
        }
    }
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

#[derive(Default)]
struct Checks(Vec<Check>);

impl Checks {
    fn push(&mut self, check: &str, status: Status, observed: String, fix: &str) {
        self.0.push(Check { check: check.into(), status, observed, fix: fix.into() });
    }

    fn pass(&mut self, check: &str, observed: String) {
        self.push(check, Status::Pass, observed, "")
    }

    fn warn(&mut self, check: &str, observed: String, fix: &str) {
        self.push(check, Status::Warn, observed, fix)
    }

    fn fail(&mut self, check: &str, observed: String, fix: &str) {
        self.push(check, Status::Fail, observed, fix)
    }

    /// The topic's registered type against babble's; false (and a failed check) on a mismatch.
    fn type_check(&mut self, topic: &str, ty: &MsgType, registered: Option<&String>, nodes: &str) -> bool {
        match registered {
            Some(t) if t == ty.name => {
                self.pass(&format!("topic {topic}"), format!("{t}, by {nodes}"));
                true
            }
            Some(t) => {
                self.fail(
                    &format!("topic {topic}"),
                    format!("{t}, by {nodes}"),
                    &format!(
                        "babble expects {} here: remap the arm stack's topic or set [arm.ros] to the right one",
                        ty.name
                    ),
                );
                false
            }
            None => {
                self.pass(&format!("topic {topic}"), format!("type not registered, by {nodes}"));
                true
            }
        }
    }

    fn done(&mut self) -> Vec<Check> {
        std::mem::take(&mut self.0)
    }
}

/// Whether the arm may be driven: no check failed.
pub fn passed(checks: &[Check]) -> bool {
    checks.iter().all(|c| c.status != Status::Fail)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rate_status(publisher_hz: f64, command_hz: f64, settle: f64, window: f64) -> Status {
        let config = RosConfig { command_rate_hz: command_hz, settle, window, ..RosConfig::default() };
        let mut out = Checks::default();
        rate_check(&mut out, "/hand_pose", (publisher_hz * 10.0) as usize, 10.0, &config);
        out.0[0].status
    }

    #[test]
    fn the_rate_a_publisher_needs_is_what_an_observation_needs() {
        // Issue 43: the real stack's documented 100 Hz against 50 Hz commands passes
        // (with the default settle and window an observation takes 190 ms anyway)...
        assert_eq!(rate_status(99.5, 50.0, 0.15, 0.04), Status::Pass);
        // ...and with short ones: 20 ms periods, 15 ms after settling (a warning only:
        // a 5 ms window averages one message).
        assert_eq!(rate_status(99.5, 50.0, 0.005, 0.005), Status::Warn);
        // live-smoke's 40 Hz with 10 ms settle: 15 ms left, so 20 Hz fails and 200 Hz passes.
        assert_eq!(rate_status(20.0, 40.0, 0.01, 0.01), Status::Fail);
        assert_eq!(rate_status(200.0, 40.0, 0.01, 0.01), Status::Pass);
        // Enough for every command, but some windows average one message.
        assert_eq!(rate_status(22.0, 5.0, 0.15, 0.04), Status::Warn);
    }
}
