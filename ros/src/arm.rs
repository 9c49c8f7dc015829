//! The real arm (or `babble sim-arm --ros`) behind the arm boundary: pressure
//! commands out on `/musculature/command`, the measured state and the hand marker
//! back from `/musculature/state` + `/hand_pose` (or `/training/state_data`).
//!
//! One command: publish, wait until the arm reports it (its state's desired pressures
//! are the command's, within `echo_tolerance`), wait the settle time from there, then
//! average the poses and states received over a short window. Without that echo, a
//! loaded machine or a busy stack that takes the command late would have the window
//! average the previous command's posture under this command's pressures.
//!
//! A pose that stops arriving, turns NaN or jumps further than `max_jump` is a lost
//! marker; a publisher or subscriber that goes
//! away is a lost connection. Either way the arm boundary holds the last safe
//! command (re-sent by [`Plant::hold`]) and the stage stops with an error that
//! `babble run --resume` continues from.

use std::sync::Arc;
use std::sync::mpsc::RecvTimeoutError;
use std::time::{Duration, Instant};

use babble_arm::{Annotation, ArmError, ArmInfo, Clock, MuscleInfo, Observation, PRESSURE_MAX, PRESSURE_MIN, Plant};
use babble_log::decode::{self, MuscleField};
use babble_log::ros1;
use serde::{Deserialize, Serialize};

use crate::live::LiveTopics;
use crate::node::{ForeignPublishers, Node, NodeConfig, Publisher, Subscription};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RosConfig {
    pub master_uri: String,
    pub node_name: String,
    /// Address this node binds and advertises; loopback unless the arm is elsewhere.
    pub host: String,
    pub command_topic: String,
    pub state_topic: String,
    pub pose_topic: String,
    pub training_topic: String,
    /// `hand_pose` (state and pose topics) or `training` (the tracker's TrainingData).
    pub pose_source: String,
    /// Muscle names in command order; the paper arm's stack calls them
    /// muscle_1…muscle_24. Not given: the paper arm's, for `preset = "paper"` only
    /// ([`RosConfig::described`]); any other arm names its own.
    #[serde(default)]
    pub muscles: Vec<String>,
    /// What each muscle is (e.g. `rear deltoid`), in command order, for reports and
    /// figures. Not given: the paper's Table I for `preset = "paper"`, the names for
    /// any other arm.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub labels: Vec<String>,
    /// Home posture in MPa (the first command is step-bounded from it). Not given: the
    /// paper arm's, for `preset = "paper"` only.
    #[serde(default)]
    pub home: Vec<f64>,
    /// What a command is: `MPa` (the PAM arm stack's pressures) or another unit (e.g.
    /// `activation`, a MuJoCo model served by `babble sim-arm --ros --pipeline`).
    #[serde(default = "mpa", skip_serializing_if = "is_mpa")]
    pub unit: String,
    /// The actuation range `[min, max]` in `unit`, the same for every muscle: the
    /// safety layer clamps to it. [0, 0.4] (MPa) when not given.
    #[serde(default = "pam_range", skip_serializing_if = "is_pam_range")]
    pub range: [f64; 2],
    /// Seconds between the arm reporting a command (its echo) and starting to observe.
    pub settle: f64,
    /// Seconds of poses and states averaged into one observation.
    pub window: f64,
    /// Seconds without a pose (after settling) before the marker counts as lost;
    /// also the timeout of every master call and handshake.
    pub timeout: f64,
    /// Largest believable move of the marker between two observations, in metres. Not
    /// given: 0.5 m for the paper's robot; for any other arm the diameter of its reach
    /// (a larger move is impossible, so certainly a tracking error; a smaller one may be
    /// the arm's own, as a 0.6 m arm moving 0.4 m in one command; [`RosConfig::described`]).
    #[serde(default = "unset")]
    pub max_jump: f64,
    /// Largest difference, in `unit`, between a command and the desired pressures the
    /// arm reports for it, for the report to count as the command's echo. Not given:
    /// 1 % of `range` (0.004 MPa on a PAM arm: the stack echoes the command's own
    /// float64s; a regulator that rounds its setpoint needs its step here).
    #[serde(default = "unset")]
    pub echo_tolerance: f64,
    /// Commands per second the stages are paced at (the safety layer's max_rate_hz caps it).
    pub command_rate_hz: f64,
    /// A service with an empty request (e.g. the arm stack's `/emergency_stop`) to call
    /// after a failure, besides holding the last safe command. Empty: not called.
    pub emergency_stop: String,
    /// The hand's reach (`{ base = [x, y, z], radius = r }`, m, in the tracker's frame),
    /// which the arm stack does not report. No default: the simulator's would put the
    /// active learner's goal box wherever the simulated base is, not where the tracker
    /// sees this arm's base. Measure it (docs/live-runs.md) or give the stage's `box`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach: Option<babble_arm::Reach>,
    /// The frame the poses must be in (their header's frame_id, e.g. `base_link`);
    /// `babble arm check` refuses another. None: not checked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose_frame: Option<String>,
    /// Publish the live view (markers, events, progress, metrics) beside the commands.
    /// Off: babble advertises the command topic and nothing else.
    pub live_topics: bool,
    /// visualization_msgs/MarkerArray, latched: the goal space, X_C, prototypes, the
    /// current goal and target, the cloud of reached positions.
    pub markers_topic: String,
    /// babble_msgs/Event: the stage's events as recorded.
    pub events_topic: String,
    /// rosgraph_msgs/Log: the events again as the node's log lines (rqt_console,
    /// Foxglove's Log panel).
    pub log_topic: String,
    /// diagnostic_msgs/DiagnosticArray, latched: stage, samples done / total, robot time
    /// spent and left, current mean error.
    pub progress_topic: String,
    /// Prefix of the std_msgs/Float64 metric topics (`<prefix>/error`, `<prefix>/sigma`).
    pub metrics_topic: String,
    /// tf2_msgs/TFMessage, latched: one identity transform from `tf_parent` to
    /// `base_link`, the frame babble's markers are drawn in, so a viewer whose fixed
    /// frame is either has a transform (rviz otherwise warns "No tf data").
    pub tf_static_topic: String,
    /// The parent frame of that transform; empty: publish none (the robot's own TF
    /// tree already has `base_link`).
    pub tf_parent: String,
}

impl Default for RosConfig {
    fn default() -> Self {
        RosConfig {
            master_uri: "http://127.0.0.1:11311".into(),
            node_name: "/babble".into(),
            host: "127.0.0.1".into(),
            command_topic: "/musculature/command".into(),
            state_topic: "/musculature/state".into(),
            pose_topic: "/hand_pose".into(),
            training_topic: "/training/state_data".into(),
            pose_source: "hand_pose".into(),
            muscles: paper_muscle_names(),
            labels: Vec::new(),
            home: babble_arm::sim::preset::paper_home().to_vec(),
            unit: mpa(),
            range: pam_range(),
            settle: 0.15,
            window: 0.04,
            timeout: 1.0,
            max_jump: PAPER_MAX_JUMP,
            echo_tolerance: ECHO_SHARE * (PRESSURE_MAX - PRESSURE_MIN),
            command_rate_hz: 5.0,
            emergency_stop: String::new(),
            reach: None,
            pose_frame: None,
            live_topics: true,
            markers_topic: "/babble/markers".into(),
            events_topic: "/babble/events".into(),
            log_topic: "/rosout".into(),
            progress_topic: "/babble/progress".into(),
            metrics_topic: "/babble/metrics".into(),
            tf_static_topic: "/tf_static".into(),
            tf_parent: "world".into(),
        }
    }
}

fn mpa() -> String {
    babble_arm::MPA.into()
}

fn is_mpa(unit: &str) -> bool {
    unit == babble_arm::MPA
}

fn pam_range() -> [f64; 2] {
    [PRESSURE_MIN, PRESSURE_MAX]
}

fn is_pam_range(range: &[f64; 2]) -> bool {
    *range == pam_range()
}

/// An `[arm.ros]` setting refused before babble joins the graph, by its key.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RosConfigError {
    #[error("[arm.ros] pose_source `{0}`: use hand_pose or training")]
    PoseSource(String),
    #[error("[arm.ros] home has {home} pressures but muscles names {muscles}")]
    HomeLength { home: usize, muscles: usize },
    #[error(
        "[arm.ros] {key}: not given, and only the paper's robot (preset = \"paper\") has defaults; this arm is \
         preset = \"{preset}\": give its {key} (muscles and home in command order; reach as {{ base = [x, y, z], \
         radius = r }} in metres, which the stages' lengths are derived from)"
    )]
    NotDescribed { key: &'static str, preset: String },
    #[error("[arm.ros] labels has {labels} entries but muscles names {muscles}: give one label per muscle, or none")]
    LabelCount { labels: usize, muscles: usize },
    #[error("[arm.ros] {key} = {value}: give seconds in [0, {max}]")]
    Seconds { key: &'static str, value: f64, max: f64 },
    #[error("[arm.ros] {key} = {value}: give a positive value of at most {max} {unit}")]
    NotPositive { key: &'static str, value: f64, max: f64, unit: &'static str },
    #[error(
        "[arm.ros] echo_tolerance = {value}: give a positive difference of at most the range's width, {width} {unit}"
    )]
    EchoTolerance { value: f64, width: f64, unit: String },
    #[error("[arm.ros] muscles: {0} names; give the arm's muscles in command order (1 to {MAX_MUSCLES})")]
    MuscleCount(usize),
    #[error("[arm.ros] muscles: `{name}` is named twice (at {at} and before)")]
    MuscleTwice { name: String, at: usize },
    #[error("[arm.ros] home: {pressure} {unit} for {muscle}: give commands in [{}, {}] {unit} (`range`)", range[0], range[1])]
    HomePressure { pressure: f64, muscle: String, range: [f64; 2], unit: String },
    #[error(
        "[arm.ros] range = {range:?} {unit}: give an increasing pair of finite commands (a PAM arm's in [0, 0.4] MPa)"
    )]
    Range { range: [f64; 2], unit: String },
    #[error("[arm.ros] reach: base {base:?}, radius {radius}: give a finite base and a positive radius in metres")]
    Reach { base: [f64; 3], radius: f64 },
    #[error("[arm.ros] {key} = `{topic}`: give a global ROS name such as /babble/markers")]
    TopicName { key: &'static str, topic: String },
    #[error("[arm.ros] {key} and {other} are both `{topic}`: give each topic its own name")]
    SameTopic { key: &'static str, other: &'static str, topic: String },
    #[error(
        "[arm.ros] tf_parent = `{0}`: give a frame name other than `{base}` (no leading `/`, no spaces), or \"\" to \
         publish no transform",
        base = babble_log::ros1::BASE_FRAME
    )]
    TfParent(String),
    #[error("[arm.ros] master_uri `{0}`: expected http://host:port")]
    MasterUri(String),
}

/// The paper arm's largest believable marker move in one command (m).
pub const PAPER_MAX_JUMP: f64 = 0.5;

/// The default echo tolerance, as a share of the actuation range.
const ECHO_SHARE: f64 = 0.01;

/// A length not given in the pipeline, derived in [`RosConfig::described`].
fn unset() -> f64 {
    f64::NAN
}

/// The paper arm stack's names of its 24 PAMs, in command order.
fn paper_muscle_names() -> Vec<String> {
    (1..=babble_arm::sim::N_MUSCLES).map(|i| format!("muscle_{i}")).collect()
}

impl RosConfig {
    /// This arm as described once: for the paper's robot (`paper`, the arm's
    /// `preset = "paper"`) what is not given is the paper arm's (its 24 muscle names,
    /// home and Table I's labels); any other arm must name its muscles and home, and
    /// is labelled by its names where it gives no labels.
    pub fn described(mut self, paper: bool, preset: &str) -> Result<RosConfig, RosConfigError> {
        if paper {
            if self.muscles.is_empty() {
                self.muscles = paper_muscle_names();
            }
            if self.home.is_empty() {
                self.home = babble_arm::sim::preset::paper_home().to_vec();
            }
            if self.labels.is_empty() && self.muscles == paper_muscle_names() {
                self.labels = babble_arm::sim::preset::paper_muscles().iter().map(|m| m.label.to_string()).collect();
            }
        } else {
            // The reach: the stages' lengths (grid, steps, radii, f*) are derived from it
            // on an arm other than the paper's (babble_stage::Kind::arm_lengths).
            for (key, missing) in
                [("muscles", self.muscles.is_empty()), ("home", self.home.is_empty()), ("reach", self.reach.is_none())]
            {
                if missing {
                    return Err(RosConfigError::NotDescribed { key, preset: preset.to_string() });
                }
            }
        }
        if self.max_jump.is_nan() {
            self.max_jump = match (paper, self.reach) {
                (false, Some(r)) => 2.0 * r.radius,
                _ => PAPER_MAX_JUMP,
            };
        }
        if self.echo_tolerance.is_nan() {
            self.echo_tolerance = ECHO_SHARE * (self.range[1] - self.range[0]);
        }
        if !self.labels.is_empty() && self.labels.len() != self.muscles.len() {
            return Err(RosConfigError::LabelCount { labels: self.labels.len(), muscles: self.muscles.len() });
        }
        Ok(self)
    }

    /// Each muscle's label, in command order: the given labels, else its name.
    pub fn muscle_labels(&self) -> Vec<String> {
        (0..self.muscles.len()).map(|i| self.labels.get(i).unwrap_or(&self.muscles[i]).clone()).collect()
    }

    pub fn validate(&self) -> Result<(), RosConfigError> {
        if !["hand_pose", "training"].contains(&self.pose_source.as_str()) {
            return Err(RosConfigError::PoseSource(self.pose_source.clone()));
        }
        if self.home.len() != self.muscles.len() {
            return Err(RosConfigError::HomeLength { home: self.home.len(), muscles: self.muscles.len() });
        }
        for (k, v, max) in
            [("settle", self.settle, 60.0), ("window", self.window, 60.0), ("timeout", self.timeout, 600.0)]
        {
            if !(v.is_finite() && (0.0..=max).contains(&v)) {
                return Err(RosConfigError::Seconds { key: k, value: v, max });
            }
        }
        for (k, v, max, unit) in
            [("max_jump", self.max_jump, 10.0, "m"), ("command_rate_hz", self.command_rate_hz, 1000.0, "Hz")]
        {
            if !(v.is_finite() && v > 0.0 && v <= max) {
                return Err(RosConfigError::NotPositive { key: k, value: v, max, unit });
            }
        }
        if self.muscles.is_empty() || self.muscles.len() > MAX_MUSCLES {
            return Err(RosConfigError::MuscleCount(self.muscles.len()));
        }
        if let Some((i, name)) = self.muscles.iter().enumerate().find(|(i, m)| self.muscles[..*i].contains(m)) {
            return Err(RosConfigError::MuscleTwice { name: name.clone(), at: i + 1 });
        }
        let [lo, hi] = self.range;
        if !(lo.is_finite() && hi.is_finite() && lo < hi)
            || (self.unit == babble_arm::MPA && (lo < PRESSURE_MIN || hi > PRESSURE_MAX))
        {
            return Err(RosConfigError::Range { range: self.range, unit: self.unit.clone() });
        }
        let e = self.echo_tolerance;
        if !(e.is_finite() && e > 0.0 && e <= hi - lo) {
            return Err(RosConfigError::EchoTolerance { value: e, width: hi - lo, unit: self.unit.clone() });
        }
        if let Some((i, p)) = self.home.iter().enumerate().find(|(_, p)| !(p.is_finite() && (lo..=hi).contains(*p))) {
            return Err(RosConfigError::HomePressure {
                pressure: *p,
                muscle: self.muscles[i].clone(),
                range: self.range,
                unit: self.unit.clone(),
            });
        }
        if let Some(r) = &self.reach
            && !(r.radius.is_finite() && r.radius > 0.0 && r.base.iter().all(|b| b.is_finite()))
        {
            return Err(RosConfigError::Reach { base: r.base, radius: r.radius });
        }
        let topics = [
            ("command_topic", &self.command_topic),
            ("state_topic", &self.state_topic),
            ("pose_topic", &self.pose_topic),
            ("training_topic", &self.training_topic),
            ("markers_topic", &self.markers_topic),
            ("events_topic", &self.events_topic),
            ("log_topic", &self.log_topic),
            ("progress_topic", &self.progress_topic),
            ("metrics_topic", &self.metrics_topic),
            ("tf_static_topic", &self.tf_static_topic),
        ];
        for (i, (k, t)) in topics.iter().enumerate() {
            if !t.starts_with('/') || t.len() < 2 || t.contains(char::is_whitespace) {
                return Err(RosConfigError::TopicName { key: k, topic: t.to_string() });
            }
            if let Some((other, _)) = topics[..i].iter().find(|(_, o)| o == t) {
                return Err(RosConfigError::SameTopic { key: k, other, topic: t.to_string() });
            }
        }
        let base = babble_log::ros1::BASE_FRAME;
        if self.tf_parent == base || self.tf_parent.starts_with('/') || self.tf_parent.contains(char::is_whitespace) {
            return Err(RosConfigError::TfParent(self.tf_parent.clone()));
        }
        if !self.master_uri.starts_with("http://") {
            return Err(RosConfigError::MasterUri(self.master_uri.clone()));
        }
        Ok(())
    }

    pub fn node_config(&self) -> NodeConfig {
        NodeConfig {
            master_uri: self.master_uri.clone(),
            name: self.node_name.clone(),
            host: self.host.clone(),
            timeout: Duration::from_secs_f64(self.timeout.max(0.05)),
        }
    }
}

type Measured = (Vec<f64>, Option<[f64; 3]>);

/// The most muscles an `[arm.ros]` arm may name (the paper's has 24).
pub const MAX_MUSCLES: usize = 256;

pub struct RosArm {
    config: RosConfig,
    info: ArmInfo,
    node: Node,
    command: Publisher,
    states: Option<Subscription>,
    poses: Subscription,
    opened: Instant,
    seq: u32,
    last_x: Option<[f64; 3]>,
    /// The last command the arm answered; what hold re-sends (None: nothing known yet).
    last_ok: Option<Vec<f64>>,
    /// The command the arm reports holding (the desired pressures of its latest state).
    held: Vec<f64>,
    /// The view topics (None: `live_topics = false`).
    live: Option<LiveTopics>,
    /// The stage driving the arm, as its events name it.
    stage: String,
    /// Other publishers of the command topic, noticed while this run drives the arm.
    foreign: Arc<ForeignPublishers>,
}

fn lost(e: impl std::fmt::Display) -> ArmError {
    ArmError::ConnectionLost(e.to_string())
}

impl RosArm {
    /// Join the ROS graph and wait (up to the timeout) for the arm stack: a subscriber
    /// of the command topic and a publisher of the poses.
    pub fn connect(config: &RosConfig) -> Result<Self, ArmError> {
        config.validate().map_err(lost)?;
        let node = Node::start(&config.node_config()).map_err(lost)?;
        // One driver per arm: asked before this node registers anything, so a second run
        // neither takes over the topic nor, by reusing the name, makes the master shut
        // the first one down.
        if let Err(e) = sole_driver(&node, config, false) {
            node.shutdown();
            return Err(e);
        }
        let command = node.advertise(&config.command_topic, &ros1::MUSCULATURE_COMMAND, false).map_err(lost)?;
        // Two runs that asked at the same moment both see each other now: both stop.
        if let Err(e) = sole_driver(&node, config, true) {
            node.shutdown();
            return Err(e);
        }
        // From here on the master tells this node of every publisher of the command
        // topic that registers; one other than this node stops the run (`intruder`).
        let foreign = match node.watch_publishers(&config.command_topic, &ros1::MUSCULATURE_COMMAND) {
            Ok(f) => f,
            Err(e) => {
                node.shutdown();
                return Err(lost(e));
            }
        };
        let (states, poses) = if config.pose_source == "training" {
            (None, node.subscribe(&config.training_topic, &ros1::TRAINING_DATA).map_err(lost)?)
        } else {
            (
                Some(node.subscribe(&config.state_topic, &ros1::MUSCULATURE_STATE).map_err(lost)?),
                node.subscribe(&config.pose_topic, &ros1::POSE_STAMPED).map_err(lost)?,
            )
        };
        let deadline = Instant::now() + Duration::from_secs_f64(config.timeout.max(0.05) * 5.0);
        while command.subscribers() == 0 || poses.publishers() == 0 {
            if Instant::now() > deadline {
                node.shutdown();
                return Err(lost(format!(
                    "no arm on ROS master {}: {} has {} subscribers and {} {} publishers; start the arm stack \
                     (or `babble sim-arm --ros`) first",
                    config.master_uri,
                    config.command_topic,
                    command.subscribers(),
                    if config.pose_source == "training" { &config.training_topic } else { &config.pose_topic },
                    poses.publishers()
                )));
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        // Every subscriber (the arm, a rosbag recording) connects on the master's
        // publisherUpdate; wait until their number settles so none misses the first command.
        loop {
            let n = command.subscribers();
            std::thread::sleep(Duration::from_millis(300));
            if command.subscribers() == n || Instant::now() > deadline {
                break;
            }
        }
        let wait = Instant::now() + Duration::from_secs_f64(config.timeout.max(0.05));
        let Some(held) = held_command(config, states.as_ref(), &poses, wait) else {
            node.shutdown();
            return Err(lost(format!(
                "the arm published no {} with every muscle's desired pressure in {:.1} s: where it stands is \
                 unknown, so no first step can be bounded from it; check that the arm stack publishes its state",
                if config.pose_source == "training" { &config.training_topic } else { &config.state_topic },
                config.timeout.max(0.05)
            )));
        };
        let live = if config.live_topics {
            match LiveTopics::advertise(&node, config) {
                Ok(l) => Some(l),
                Err(e) => {
                    node.shutdown();
                    return Err(lost(e));
                }
            }
        } else {
            None
        };
        let muscles = config
            .muscles
            .iter()
            .zip(config.muscle_labels())
            .map(|(name, label)| MuscleInfo { name: name.clone(), label })
            .collect();
        let info = ArmInfo {
            name: format!("ros:{}", config.master_uri),
            muscles,
            pressure_range: config.range,
            unit: config.unit.clone(),
            settles: false,
            command_rate_hz: config.command_rate_hz,
            home: config.home.clone(),
            reach: config.reach,
        };
        Ok(RosArm {
            config: config.clone(),
            info,
            node,
            command,
            states,
            poses,
            opened: Instant::now(),
            seq: 0,
            last_x: None,
            last_ok: Some(held.clone()),
            held,
            live,
            stage: String::new(),
            foreign,
        })
    }

    /// Name `stage` in the events this arm publishes (a recording names it the same).
    pub fn for_stage(mut self, stage: &str) -> Self {
        self.stage = stage.to_string();
        self
    }

    /// When the arm first reported `command` as its desired pressures: the moment its
    /// regulators took it, from which the settle time counts. Reports before it are
    /// the previous command's. No echo by `give_up` is a lost connection: another
    /// driver's command (named as such), or an arm that does not echo this one.
    fn echo(&mut self, command: &[f64], training: bool, give_up: Instant) -> Result<Instant, ArmError> {
        let rx = self.states.as_ref().map_or(&self.poses.rx, |s| &s.rx);
        // The largest difference of the last full report, and how many reports came.
        let (mut off, mut reports): (Option<f64>, usize) = (None, 0);
        loop {
            let now = Instant::now();
            if now >= give_up {
                break;
            }
            match rx.recv_timeout(give_up - now) {
                Ok(m) => {
                    reports += 1;
                    if let Some(d) = desired_pressures(&self.config, &m.data, training) {
                        let diff = d.iter().zip(command).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                        if diff <= self.config.echo_tolerance {
                            return Ok(m.at);
                        }
                        off = Some(diff);
                    }
                }
                Err(RecvTimeoutError::Timeout) => break,
                Err(RecvTimeoutError::Disconnected) => return Err(lost("the state subscription closed")),
            }
        }
        if let Some(e) = self.intruder() {
            return Err(e);
        }
        let topic = if training { &self.config.training_topic } else { &self.config.state_topic };
        Err(lost(match off {
            None if reports == 0 => format!("no {topic} after the command for {:.2} s", self.config.timeout),
            None => format!(
                "{reports} {topic} messages after the command, none with a finite desired pressure for every muscle \
                 of [arm.ros] muscles"
            ),
            Some(d) => format!(
                "the arm did not take the command: for {:.2} s {topic} reported desired pressures up to {d:.4} {} \
                 from it (echo_tolerance {}); an arm stack that rounds its setpoints needs its step as \
                 [arm.ros] echo_tolerance",
                self.config.timeout, self.config.unit, self.config.echo_tolerance
            ),
        }))
    }

    fn now(&self) -> f64 {
        babble_arm::seconds(self.opened.elapsed().as_nanos() as u64)
    }

    fn send(&mut self, command: &[f64]) -> Result<(), ArmError> {
        if let Some(e) = self.shut_down() {
            return Err(e);
        }
        self.seq = self.seq.wrapping_add(1);
        // Stamped on the ROS clock, like the arm stack's and the tracker's messages, not on
        // robot time (seconds since this adapter opened): a bag aligned on header stamps
        // compares them.
        let data = ros1::musculature_command(self.seq, crate::node::ros_now(), &self.config.muscles, command);
        if self.command.publish(&data) == 0 {
            return Err(lost(format!(
                "nobody subscribes to {} any more: the arm stack is gone",
                self.config.command_topic
            )));
        }
        Ok(())
    }

    /// Measured pressures in muscle order (None when a muscle is missing), and the
    /// hand position when the message is TrainingData.
    fn pressures(&self, data: &[u8], training: bool) -> Result<Option<Measured>, ArmError> {
        let mut q = vec![f64::NAN; self.config.muscles.len()];
        let mut k = 0;
        let mut visit = |name: &[u8], v: f64, _mode: u8| {
            let i = if self.config.muscles.get(k).is_some_and(|n| n.as_bytes() == name) {
                Some(k)
            } else {
                self.config.muscles.iter().position(|n| n.as_bytes() == name)
            };
            if let Some(i) = i {
                q[i] = v;
            }
            k += 1;
        };
        let hand = if training {
            Some(decode::visit_training(data, &mut visit).map_err(lost)?)
        } else {
            decode::visit_muscles(data, MuscleField::CurrentPressure, &mut visit).map_err(lost)?;
            None
        };
        Ok(q.iter().all(|v| v.is_finite()).then_some((q, hand)))
    }
}

impl Plant for RosArm {
    fn info(&self) -> &ArmInfo {
        &self.info
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        if command.len() != self.config.muscles.len() {
            return Err(ArmError::WrongLength { expected: self.config.muscles.len(), got: command.len() });
        }
        if let Some(e) = self.intruder() {
            return Err(e);
        }
        // What arrived before this command says nothing about it.
        while self.poses.rx.try_recv().is_ok() {}
        if let Some(s) = &self.states {
            while s.rx.try_recv().is_ok() {}
        }
        self.send(command)?;
        let training = self.states.is_none();
        let echoed = self.echo(command, training, Instant::now() + Duration::from_secs_f64(self.config.timeout))?;
        let start = echoed + Duration::from_secs_f64(self.config.settle);
        let end = start + Duration::from_secs_f64(self.config.window);
        let give_up = start + Duration::from_secs_f64(self.config.timeout);
        let (mut xs, mut qs): (Vec<[f64; 3]>, Vec<Vec<f64>>) = (Vec::new(), Vec::new());
        // The last state of the window: the desired pressures the arm now holds.
        let mut last_state: Option<Vec<u8>> = None;
        // Poses (and, from TrainingData, states) in [start, end]; past `end`, wait for the first one.
        loop {
            let now = Instant::now();
            let deadline = if xs.is_empty() { give_up } else { end };
            if now >= deadline {
                break;
            }
            match self.poses.rx.recv_timeout(deadline - now) {
                Ok(m) if m.at >= start => {
                    if training {
                        if let Some((q, Some(x))) = self.pressures(&m.data, true)? {
                            qs.push(q);
                            xs.push(x);
                            last_state = Some(m.data);
                        }
                    } else {
                        xs.push(decode::pose_position(&m.data).map_err(lost)?);
                    }
                }
                Ok(_) => {}
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return Err(lost("the pose subscription closed")),
            }
        }
        if let Some(s) = &self.states {
            // States arrive on their own connection: take those of the window, or wait
            // for the first one after it when the pose came first.
            loop {
                let m = match s.rx.try_recv() {
                    Ok(m) => m,
                    Err(_) if !qs.is_empty() => break,
                    Err(_) => {
                        let now = Instant::now();
                        if now >= give_up {
                            break;
                        }
                        match s.rx.recv_timeout(give_up - now) {
                            Ok(m) => m,
                            Err(_) => break,
                        }
                    }
                };
                if m.at >= start
                    && let Some((q, _)) = self.pressures(&m.data, false)?
                {
                    qs.push(q);
                    last_state = Some(m.data);
                }
            }
        }
        let t = self.now();
        if xs.is_empty() {
            if self.poses.publishers() == 0 {
                return Err(lost(format!(
                    "the pose publisher went away (no {} for {:.2} s)",
                    self.pose_topic(),
                    self.config.timeout
                )));
            }
            return Err(ArmError::MarkerLost { t });
        }
        if xs.iter().flatten().any(|v| !v.is_finite()) {
            return Err(ArmError::MarkerLost { t });
        }
        let n = xs.len() as f64;
        let x = [0, 1, 2].map(|k| xs.iter().map(|p| p[k]).sum::<f64>() / n);
        if let Some(prev) = self.last_x {
            let jump = ((x[0] - prev[0]).powi(2) + (x[1] - prev[1]).powi(2) + (x[2] - prev[2]).powi(2)).sqrt();
            if jump > self.config.max_jump {
                return Err(ArmError::NotSettled(format!(
                    "the marker jumped {jump:.3} m in one command (max_jump {} m): a tracking error",
                    self.config.max_jump
                )));
            }
        }
        if qs.is_empty() {
            return Err(lost(format!("no {} after the command", self.config.state_topic)));
        }
        let m = qs.len() as f64;
        // Averaging 0.4 three times gives 0.4000000000000001, and a regulator's sensor
        // reads a few kPa past its range: the tables hold measured pressures within it.
        let q = (0..self.config.muscles.len())
            .map(|i| (qs.iter().map(|s| s[i]).sum::<f64>() / m).clamp(self.config.range[0], self.config.range[1]))
            .collect();
        // Another driver that appeared during the window moved the arm too: this
        // observation is not this command's.
        if let Some(e) = self.intruder() {
            return Err(e);
        }
        self.last_x = Some(x);
        self.last_ok = Some(command.to_vec());
        if let Some(held) = last_state.and_then(|d| desired_pressures(&self.config, &d, training)) {
            self.held = held;
        }
        Ok(Observation { t, q, x })
    }

    /// Re-send the last command that was answered: the arm stays where it was known
    /// safe; then call the emergency stop, when one is configured.
    fn hold(&mut self) -> Result<(), ArmError> {
        // Told to shut down (another node took this name): the regulators hold the last
        // command by themselves, and this node sends nothing more.
        if let Some(e) = self.shut_down() {
            return Err(e);
        }
        // Without an answered command (or a reported one) there is nothing known safe to send.
        let held = match self.last_ok.clone() {
            Some(last) => self.send(&last),
            None => Ok(()),
        };
        if !self.config.emergency_stop.is_empty() {
            self.node.call_empty_service(&self.config.emergency_stop).map_err(lost)?;
        }
        held
    }

    fn clock(&self) -> Clock {
        Clock::Wall
    }

    /// The desired pressures of the latest state the arm published: after a restart, a
    /// reconnect or another node's command they differ from the last command sent, and
    /// the safety layer bounds the next step from them.
    fn current_command(&mut self) -> Option<Vec<f64>> {
        let rx = self.states.as_ref().map_or(&self.poses.rx, |s| &s.rx);
        let latest = std::iter::from_fn(|| rx.try_recv().ok()).last();
        if let Some(held) = latest.and_then(|m| desired_pressures(&self.config, &m.data, self.states.is_none())) {
            self.held = held;
        }
        Some(self.held.clone())
    }

    /// Publish on the view topics; a viewer's trouble never stops the arm.
    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        if let Some(live) = &self.live {
            live.send(self.seq, self.now(), &self.stage, annotation);
        }
        Ok(())
    }
}

/// The desired pressures of the first state the arm publishes: the command it is
/// holding, so the first command is step-bounded from where the arm really is.
fn held_command(
    config: &RosConfig,
    states: Option<&Subscription>,
    poses: &Subscription,
    deadline: Instant,
) -> Option<Vec<f64>> {
    let rx = states.map_or(&poses.rx, |s| &s.rx);
    loop {
        let m = rx.recv_timeout(deadline.saturating_duration_since(Instant::now())).ok()?;
        if let Some(q) = desired_pressures(config, &m.data, states.is_none()) {
            return Some(q);
        }
    }
}

/// Every muscle's desired pressure in a state (or TrainingData) message, in command
/// order; None when one is missing or not a finite pressure. A regulator's few kPa past
/// the range are its range's end.
fn desired_pressures(config: &RosConfig, data: &[u8], training: bool) -> Option<Vec<f64>> {
    let mut q = vec![f64::NAN; config.muscles.len()];
    let mut put = |name: &[u8], v: f64| {
        if let Some(i) = config.muscles.iter().position(|n| n.as_bytes() == name) {
            q[i] = v;
        }
    };
    if training {
        let t = decode::training_data(data).ok()?;
        for s in &t.state.muscles {
            put(s.name.as_bytes(), s.desired_pressure);
        }
    } else {
        decode::visit_muscles(data, MuscleField::DesiredPressure, &mut |n, v, _| put(n, v)).ok()?;
    }
    let [lo, hi] = config.range;
    q.iter().all(|v| v.is_finite()).then(|| q.iter().map(|v| v.clamp(lo, hi)).collect())
}

/// Refuse to drive an arm someone else drives: the command topic must have no other
/// publisher, and no other node may hold this node's name (`registered`: this node
/// has advertised the topic itself by now).
fn sole_driver(node: &Node, config: &RosConfig, registered: bool) -> Result<(), ArmError> {
    let me = node.name();
    // Before this node registers, a publisher under its own name is another process.
    let others: Vec<String> = node
        .publishers_of(&config.command_topic)
        .map_err(lost)?
        .into_iter()
        .filter(|n| !registered || n != me)
        .collect();
    if !others.is_empty() {
        return Err(ArmError::Busy(format!(
            "{} is already published by {} on {}: another run (or a teleoperation node) drives this arm, and one \
             arm takes one driver; stop it first (`rosnode kill {}`), then start this run",
            config.command_topic,
            others.join(", "),
            config.master_uri,
            others[0]
        )));
    }
    if !registered && let Some(api) = node.lookup_node(me).map_err(lost)? {
        return Err(ArmError::Busy(format!(
            "a node named {me} is already registered on {} (at {api}): starting another would make the master \
             shut it down mid-command; stop it, or give this run another arm.ros.node_name",
            config.master_uri
        )));
    }
    Ok(())
}

impl RosArm {
    /// The master's `shutdown` request, once it came: nothing more is sent.
    fn shut_down(&self) -> Option<ArmError> {
        self.node.shutdown_reason().map(|why| {
            ArmError::ConnectionLost(format!(
                "the ROS master told {} to shut down ({why}); it sends nothing more and the arm keeps its last \
                 command; continue with `babble run … --resume` once the arm has one driver",
                self.node.name()
            ))
        })
    }

    /// Another publisher of the command topic, once one is known: its node names (from
    /// its connection, else from the master, else its API) in an error that says how to
    /// go on.
    fn intruder(&self) -> Option<ArmError> {
        if !self.foreign.any() {
            return None;
        }
        let seen = self.foreign.seen();
        let me = self.node.name();
        let listed: Vec<String> = self
            .node
            .publishers_of(&self.config.command_topic)
            .unwrap_or_default()
            .into_iter()
            .filter(|n| n != me)
            .collect();
        let mut nodes: Vec<String> = seen.iter().filter_map(|f| f.callerid.clone()).filter(|n| n != me).collect();
        for n in listed {
            if !nodes.contains(&n) {
                nodes.push(n);
            }
        }
        if nodes.is_empty() {
            nodes = seen.iter().map(|f| f.api.clone()).collect();
        }
        let heard = seen.iter().any(|f| f.heard);
        Some(ArmError::Intruder {
            message: format!(
                "{} also {} {} on {}: another driver commands this arm, so what it does is no longer this run's \
                 commands' effect; babble held its last answered command and stops. Stop that node \
                 (`rosnode kill {}`), then continue with `babble run … --resume` once {} is babble's alone",
                nodes.join(", "),
                if heard { "publishes (its commands arrived)" } else { "advertises" },
                self.config.command_topic,
                self.config.master_uri,
                nodes[0],
                self.config.command_topic,
            ),
            nodes,
        })
    }

    fn pose_topic(&self) -> &str {
        if self.states.is_none() { &self.config.training_topic } else { &self.config.pose_topic }
    }
}

impl Drop for RosArm {
    fn drop(&mut self) {
        // The last markers and progress go out before the node leaves the graph.
        self.live.take();
        self.node.shutdown();
    }
}

#[cfg(test)]
mod tests {
    use super::RosConfig;

    #[test]
    fn the_static_transform_parent_is_a_frame_other_than_base_link_or_none() {
        assert!(RosConfig::default().validate().is_ok());
        for bad in ["base_link", "/world", "my world"] {
            let c = RosConfig { tf_parent: bad.into(), ..RosConfig::default() };
            let e = c.validate().unwrap_err().to_string();
            assert!(e.contains("tf_parent") && e.contains(bad), "{e}");
        }
        assert!(RosConfig { tf_parent: String::new(), ..RosConfig::default() }.validate().is_ok());
        let c = RosConfig { tf_static_topic: "/babble/markers".into(), ..RosConfig::default() };
        assert!(c.validate().unwrap_err().to_string().contains("tf_static_topic"));
    }

    /// Not given, the echo tolerance is 1 % of the arm's own range; given, it is bounded
    /// by that range's width.
    #[test]
    fn the_echo_tolerance_follows_the_range_and_is_bounded_by_it() {
        let pam: RosConfig = toml::from_str("").unwrap();
        assert!(pam.echo_tolerance.is_nan(), "derived when described, not defaulted by serde");
        assert!((pam.described(true, "paper").unwrap().echo_tolerance - 0.004).abs() < 1e-15);
        let other: RosConfig = toml::from_str(
            "muscles = [\"a\", \"b\"]\nhome = [0.5, 0.5]\nrange = [0.0, 1.0]\nunit = \"activation\"\n\
             reach = { base = [0.0, 0.0, 0.0], radius = 0.5 }",
        )
        .unwrap();
        let other = other.described(false, "myoarm").unwrap();
        assert_eq!(other.echo_tolerance, 0.01);
        assert!(other.validate().is_ok());
        for bad in [0.0, -0.1, 1.5, f64::NAN] {
            let e = RosConfig { echo_tolerance: bad, ..other.clone() }.validate().unwrap_err().to_string();
            assert!(e.contains("echo_tolerance") && e.contains("activation"), "{e}");
        }
    }
}
