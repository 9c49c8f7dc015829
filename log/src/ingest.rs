//! A recording of the arm stack (ours, or `rosbag record` of the real arm's topics) as
//! samples: each pressure command aligned with the measured state and marker pose
//! that followed it. The alignment is an as-of join on receive time (or, when asked,
//! on the messages' header stamps): for a command at t, the latest state (pose) in
//! (t, min(t + settle, next command)].
//! Both sides are already in time order, so it is one merge pass, not a join engine.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::decode::{self, MuscleField};
use crate::read::{self, ReadError};
use crate::ros1;

/// How a recording is read (the `ingest` stage's settings besides the recording itself).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IngestConfig {
    pub command_topic: String,
    pub state_topic: String,
    pub pose_topic: String,
    /// `arl_hand_tracker_msgs/TrainingData`: state and hand pose in one message.
    pub training_topic: String,
    /// Seconds after a command within which its answer is taken (the settle time). A
    /// log of an arm that settles (babble's metadata says so: each command is held until
    /// the arm is still) takes the last answer before the next command instead.
    pub settle: f64,
    /// Muscle order of the output; empty: the order of the first command.
    pub muscles: Vec<String>,
    /// The recorded arm's command unit and range, for a recording that does not say
    /// (a rosbag of an arm that is not the PAM arm). Unset: the recording's own (babble
    /// writes its arm into every log), else the PAM arm's, MPa in [0, 0.4].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range: Option<[f64; 2]>,
    /// Which time aligns a command with its answers. Unset: receive time, the
    /// recorder's one clock. Left out of the stored settings when so, so that runs
    /// made before the choice existed keep their config hash.
    #[serde(skip_serializing_if = "Stamps::is_receipt")]
    pub stamps: Stamps,
}

/// The clock a recording is aligned on.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Stamps {
    /// When the recorder received each message (rosbag's and MCAP's log time). One
    /// clock, but a loaded recorder can receive a command before the last frames of
    /// the posture before it, which then fall in the command's window.
    #[default]
    Receipt,
    /// Each message's header stamp, set by its publisher when it measured or sent it.
    /// Immune to the recorder's arrival order, but only as good as the publishers'
    /// clocks agree: one machine, or machines kept in step (NTP, PTP).
    Header,
}

impl Stamps {
    fn is_receipt(&self) -> bool {
        *self == Stamps::Receipt
    }
}

impl Default for IngestConfig {
    fn default() -> Self {
        IngestConfig {
            command_topic: "/musculature/command".into(),
            state_topic: "/musculature/state".into(),
            pose_topic: "/hand_pose".into(),
            training_topic: "/training/state_data".into(),
            settle: 0.2,
            muscles: Vec::new(),
            unit: None,
            range: None,
            stamps: Stamps::Receipt,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum IngestError {
    #[error(transparent)]
    Read(#[from] ReadError),
    #[error("{file}: {message}")]
    Invalid { file: String, message: String },
}

impl IngestError {
    /// The file and what is wrong with it, for a caller that names the file itself.
    pub fn into_parts(self) -> (String, String) {
        match self {
            IngestError::Invalid { file, message } => (file, message),
            IngestError::Read(ReadError::Io { file, message }) => (file, format!("cannot read: {message}")),
            IngestError::Read(e @ ReadError::Format { .. }) => {
                let text = e.to_string();
                let ReadError::Format { file, .. } = e else { unreachable!("matched above") };
                let message = text.strip_prefix(&format!("{file}: ")).unwrap_or(&text).to_string();
                (file, message)
            }
            IngestError::Read(ReadError::Invalid { file, message } | ReadError::Visit { file, message }) => {
                (file, message)
            }
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub t: f64,
    pub q_command: Vec<f64>,
    pub q: Vec<f64>,
    pub x: [f64; 3],
    pub state_delay: f64,
    pub pose_delay: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TopicCount {
    pub type_name: String,
    pub messages: u64,
}

/// What the ingest did with every message, for the user to check.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct IngestReport {
    pub file: String,
    pub format: String,
    pub bytes: u64,
    pub messages: u64,
    pub topics: BTreeMap<String, TopicCount>,
    /// Topics not used (listed, then skipped).
    pub skipped_topics: Vec<String>,
    pub muscles: Vec<String>,
    /// The recorded arm's command unit and range when it is not the PAM arm's: from the
    /// settings, else from the log's own arm (babble's metadata).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command_unit: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command_range: Option<[f64; 2]>,
    /// Where states and poses came from: the state and pose topics, or the training topic.
    pub pose_source: String,
    pub commands: u64,
    pub rows: u64,
    /// Commands with no state or no pose in their window.
    pub unmatched_commands: u64,
    /// Commands in activation mode, or missing a muscle of the output order.
    pub rejected_commands: u64,
    /// States and poses that answered no command (received between settling and the next command).
    pub unused_states: u64,
    pub unused_poses: u64,
    /// Set when the file was torn: what was recovered.
    pub recovery: Option<String>,
    pub seconds: f64,
}

struct Command {
    t: u64,
    q: Vec<f64>,
}

#[derive(Clone, Copy)]
enum Use {
    Command,
    State,
    Pose,
    Training,
}

/// Ingest a recording held in memory. `file` names it in messages.
pub fn ingest(bytes: &[u8], file: &str, config: &IngestConfig) -> Result<(Vec<Row>, IngestReport), IngestError> {
    let invalid = |message: String| IngestError::Invalid { file: file.into(), message };
    if !(config.settle > 0.0 && config.settle.is_finite()) {
        return Err(invalid(format!("settle time {} s: give a positive number of seconds", config.settle)));
    }
    let mut report = IngestReport { file: file.into(), bytes: bytes.len() as u64, ..Default::default() };
    let mut names: Vec<String> = config.muscles.clone();
    let mut commands: Vec<Command> = Vec::new();
    let mut states: Vec<(u64, Vec<f64>)> = Vec::new();
    let mut poses: Vec<(u64, [f64; 3])> = Vec::new();
    let mut training: Vec<(u64, Vec<f64>, [f64; 3])> = Vec::new();
    let mut rejected = 0u64;
    let mut first_time: Option<u64> = None;
    // Messages stamped 0, per topic: one is robot time's start (babble's own logs begin
    // at 0), more are a publisher that does not stamp.
    let mut unstamped: BTreeMap<String, u64> = BTreeMap::new();
    let mut index: BTreeMap<String, usize> = names.iter().enumerate().map(|(i, n)| (n.clone(), i)).collect();
    let expected = [
        (&config.command_topic, ros1::MUSCULATURE_COMMAND.name, Use::Command),
        (&config.state_topic, ros1::MUSCULATURE_STATE.name, Use::State),
        (&config.pose_topic, ros1::POSE_STAMPED.name, Use::Pose),
        (&config.training_topic, ros1::TRAINING_DATA.name, Use::Training),
    ];

    // Topic → its count and what it is used for, decided on its first message.
    let mut topics: BTreeMap<String, (TopicCount, Option<Use>)> = BTreeMap::new();
    let mut muscles = MuscleOrder { names: &mut names, index: &mut index };

    let scan = read::scan(bytes, file, &mut |m| {
        first_time.get_or_insert(m.log_time);
        let entry = match topics.get_mut(&m.channel.topic) {
            Some(e) => e,
            None => {
                let usage = expected.iter().find(|(t, _, _)| **t == m.channel.topic).map(|(_, want, u)| (*want, *u));
                if let Some((want, _)) = usage
                    && m.channel.type_name != want
                {
                    return Err(read::VisitError::WrongType {
                        topic: m.channel.topic.clone(),
                        found: m.channel.type_name.clone(),
                        expected: want.to_string(),
                    });
                }
                let count = TopicCount { type_name: m.channel.type_name.clone(), messages: 0 };
                topics.entry(m.channel.topic.clone()).or_insert((count, usage.map(|u| u.1)))
            }
        };
        entry.0.messages += 1;
        let Some(usage) = entry.1 else { return Ok(()) };
        let bad = read::VisitError::decode(&m);
        let t = match config.stamps {
            Stamps::Receipt => m.log_time,
            Stamps::Header => {
                let t = decode::header_stamp(m.data).map_err(&bad)?;
                if t == 0 {
                    *unstamped.entry(m.channel.topic.clone()).or_default() += 1;
                }
                t
            }
        };
        match usage {
            Use::Command => {
                let mut pressure_mode = true;
                let q = muscles
                    .read(&mut |f| {
                        decode::visit_muscles(m.data, MuscleField::CommandPressure, &mut |n, v, mode| {
                            pressure_mode &= mode == 0;
                            f(n, v)
                        })
                    })
                    .map_err(bad)?;
                match q.filter(|_| pressure_mode) {
                    Some(q) => commands.push(Command { t, q }),
                    None => rejected += 1,
                }
            }
            Use::State => {
                let q = muscles
                    .read(&mut |f| decode::visit_muscles(m.data, MuscleField::CurrentPressure, &mut |n, v, _| f(n, v)))
                    .map_err(bad)?;
                if let Some(q) = q {
                    states.push((t, q));
                }
            }
            Use::Pose => poses.push((t, decode::pose_position(m.data).map_err(bad)?)),
            Use::Training => {
                let mut hand = [0.0; 3];
                let q = muscles
                    .read(&mut |f| {
                        hand = decode::visit_training(m.data, &mut |n, v, _| f(n, v))?;
                        Ok(())
                    })
                    .map_err(bad)?;
                if let Some(q) = q {
                    training.push((t, q, hand));
                }
            }
        }
        Ok(())
    })?;
    if let Some((topic, n)) = unstamped.iter().find(|(_, n)| **n > 1) {
        return Err(invalid(format!(
            "topic {topic}: {n} messages have header stamp 0 (its publisher does not stamp them), so they cannot \
             be aligned on header stamps; align on receive time instead (--stamps receipt)"
        )));
    }
    report.topics = topics.iter().map(|(t, (c, _))| (t.clone(), c.clone())).collect();
    let uses: BTreeMap<&String, Option<Use>> = topics.iter().map(|(t, (_, u))| (t, *u)).collect();
    report.format = scan.format.into();
    report.messages = scan.messages;
    report.recovery = scan.recovery_note(file);
    report.skipped_topics = uses.iter().filter(|(_, u)| u.is_none()).map(|(t, _)| (*t).clone()).collect();

    // Prefer the separate state and pose topics; the training topic stands in for both.
    if (states.is_empty() || poses.is_empty()) && !training.is_empty() {
        report.pose_source = config.training_topic.clone();
        states = training.iter().map(|(t, q, _)| (*t, q.clone())).collect();
        poses = training.iter().map(|(t, _, x)| (*t, *x)).collect();
    } else {
        report.pose_source = format!("{} + {}", config.state_topic, config.pose_topic);
    }
    // Receive order is time order in a recording, but a bag merged from several can
    // interleave: sort (stable, so equal stamps keep their file order).
    commands.sort_by_key(|c| c.t);
    states.sort_by_key(|s| s.0);
    poses.sort_by_key(|p| p.0);

    // The recorded arm, when the log is babble's (its metadata names it).
    let logged = scan
        .metadata
        .iter()
        .find(|(name, _)| name == crate::recorder::METADATA_NAME)
        .and_then(|(_, m)| crate::LogMetadata::from_map(m).ok())
        .and_then(|m| m.arm_info);
    // An arm that holds each command until it is still (a MuJoCo model) answers when it
    // has settled, however long that took: the answer is the last before the next command.
    let settle = match &logged {
        Some(info) if info.settles => u64::MAX,
        _ => babble_arm::nanos(config.settle),
    };
    // The earliest message, not the first in the file: merged bags interleave. On
    // header stamps, the earliest aligned one (receive times are another clock).
    let first = first_time.filter(|_| config.stamps == Stamps::Receipt);
    let t0 = [commands.first().map(|c| c.t), states.first().map(|s| s.0), poses.first().map(|p| p.0)]
        .into_iter()
        .flatten()
        .chain(first)
        .min()
        .unwrap_or(0);
    let mut rows = Vec::new();
    let (mut si, mut pi) = (0usize, 0usize);
    let (mut used_states, mut used_poses) = (0u64, 0u64);
    for (k, c) in commands.iter().enumerate() {
        let end = commands.get(k + 1).map_or(c.t.saturating_add(settle), |n| n.t.min(c.t.saturating_add(settle)));
        let s = latest_of(&states, &mut si, c.t, end);
        let p = latest_of(&poses, &mut pi, c.t, end);
        match (s, p) {
            (Some(s), Some(p)) => {
                used_states += 1;
                used_poses += 1;
                rows.push(Row {
                    t: c.t.saturating_sub(t0) as f64 / 1e9,
                    q_command: c.q.clone(),
                    q: states[s].1.clone(),
                    x: poses[p].1,
                    state_delay: (states[s].0 - c.t) as f64 / 1e9,
                    pose_delay: (poses[p].0 - c.t) as f64 / 1e9,
                });
            }
            _ => report.unmatched_commands += 1,
        }
    }
    report.muscles = names;
    let (unit, range) = match (&config.unit, config.range, logged.map(|info| (info.unit, info.pressure_range))) {
        (Some(u), Some(r), _) => (u.clone(), r),
        (None, None, Some(logged)) => logged,
        (None, None, None) => {
            (babble_arm::MPA.to_string(), [babble_arm::boundary::PRESSURE_MIN, babble_arm::boundary::PRESSURE_MAX])
        }
        _ => return Err(invalid("give the recorded arm's command unit and range together (or neither)".into())),
    };
    if !(range.iter().all(|v| v.is_finite()) && range[0] < range[1]) || unit.trim().is_empty() {
        return Err(invalid(format!("command unit `{unit}` and range {range:?}: give a unit and an increasing range")));
    }
    if unit != babble_arm::MPA || range != [babble_arm::boundary::PRESSURE_MIN, babble_arm::boundary::PRESSURE_MAX] {
        report.command_unit = Some(unit);
        report.command_range = Some(range);
    }
    report.commands = commands.len() as u64 + rejected;
    report.rejected_commands = rejected;
    report.rows = rows.len() as u64;
    report.unused_states = states.len() as u64 - used_states;
    report.unused_poses = poses.len() as u64 - used_poses;
    report.seconds = commands.last().map_or(0.0, |c| c.t.saturating_sub(t0) as f64 / 1e9);
    if rows.is_empty()
        && let Some(t) = &scan.truncated
    {
        return Err(invalid(format!(
            "the file is corrupt or cut short at byte {} of {} ({}); no command before it could be matched \
             with a state and a pose",
            t.bytes_used, t.bytes_total, t.error
        )));
    }
    if rows.is_empty() {
        let topics: Vec<String> =
            report.topics.iter().map(|(t, c)| format!("{t} ({}, {})", c.type_name, c.messages)).collect();
        return Err(invalid(format!(
            "no command could be matched with a state and a pose; the file has {}. Name the topics with \
             --command-topic/--state-topic/--pose-topic/--training-topic, or lengthen --settle",
            if topics.is_empty() { "no messages".to_string() } else { topics.join(", ") }
        )));
    }
    Ok((rows, report))
}

/// The output's muscle order, learnt from the first message when not given.
struct MuscleOrder<'a> {
    names: &'a mut Vec<String>,
    index: &'a mut BTreeMap<String, usize>,
}

type Visit<'v> = dyn FnMut(&[u8], f64) + 'v;

impl MuscleOrder<'_> {
    /// One message's pressures in the output order, or None when a muscle is missing.
    /// Messages list muscles in one order, so the k-th name is checked first and the
    /// map is only consulted when it differs.
    fn read(
        &mut self,
        decode: &mut dyn FnMut(&mut Visit) -> Result<(), decode::DecodeError>,
    ) -> Result<Option<Vec<f64>>, decode::DecodeError> {
        let learn = self.names.is_empty();
        let mut q = vec![f64::NAN; self.names.len()];
        let mut k = 0usize;
        let (names, index) = (&mut *self.names, &mut *self.index);
        decode(&mut |name, v| {
            if k < names.len() && !learn && names[k].as_bytes() == name {
                q[k] = v;
            } else if let Ok(name) = std::str::from_utf8(name) {
                if learn {
                    index.insert(name.to_string(), names.len());
                    names.push(name.to_string());
                    q.push(v);
                } else if let Some(&i) = index.get(name) {
                    q[i] = v;
                }
            }
            k += 1;
        })?;
        Ok(q.iter().all(|v| v.is_finite()).then_some(q))
    }
}

/// Move `i` past every entry at or before `end`; the last of them answers a command
/// sent at `after` if it was received after it.
fn latest_of<T>(items: &[(u64, T)], i: &mut usize, after: u64, end: u64) -> Option<usize> {
    while *i < items.len() && items[*i].0 <= end {
        *i += 1;
    }
    (*i > 0 && items[*i - 1].0 > after).then(|| *i - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A recording of two commands whose first answer reached the recorder late, after
    /// the second command; `stamped` false: every header stamp 0, as from a publisher
    /// that does not stamp.
    fn late_answer(stamped: bool) -> Vec<u8> {
        let mut out = std::io::Cursor::new(Vec::new());
        let mut w = mcap::WriteOptions::new().profile("ros1").create(&mut out).unwrap();
        let mut add = |t: &ros1::MsgType, topic: &str| {
            let schema = w.add_schema(t.name, "ros1msg", ros1::full_definition(t).as_bytes()).unwrap();
            w.add_channel(schema, topic, "ros1", &BTreeMap::from([("md5sum".to_string(), ros1::md5sum(t))])).unwrap()
        };
        let (command, state, pose) = (
            add(&ros1::MUSCULATURE_COMMAND, "/musculature/command"),
            add(&ros1::MUSCULATURE_STATE, "/musculature/state"),
            add(&ros1::POSE_STAMPED, "/hand_pose"),
        );
        let names = ["m1".to_string()];
        let (a, b) = ([0.1], [0.3]);
        let at = |t: f64| if stamped { t } else { 0.0 };
        let messages: [(u16, f64, Vec<u8>); 6] = [
            (command, 1.00, ros1::musculature_command(1, at(1.00), &names, &a)),
            (command, 1.10, ros1::musculature_command(2, at(1.10), &names, &b)),
            (state, 1.12, ros1::musculature_state(2, at(1.11), &names, &b, &b)),
            (pose, 1.12, ros1::pose_stamped(2, at(1.11), [0.3; 3])),
            (state, 1.20, ros1::musculature_state(1, at(1.01), &names, &a, &a)),
            (pose, 1.20, ros1::pose_stamped(1, at(1.01), [0.1; 3])),
        ];
        for (seq, (channel, received, data)) in messages.iter().enumerate() {
            let nanos = (received * 1e9).round() as u64;
            let header = mcap::records::MessageHeader {
                channel_id: *channel,
                sequence: seq as u32,
                log_time: nanos,
                publish_time: nanos,
            };
            w.write_to_known_channel(&header, data).unwrap();
        }
        w.finish().unwrap();
        drop(w);
        out.into_inner()
    }

    #[test]
    fn header_stamps_pair_an_answer_the_recorder_got_late_with_its_own_command() {
        let bytes = late_answer(true);
        let settle = 1.0;
        // On receive time the first command has no answer in its window, and the second
        // takes the first's late frame: the wrong posture.
        let (rows, report) = ingest(&bytes, "late", &IngestConfig { settle, ..Default::default() }).unwrap();
        assert_eq!((rows.len(), report.unmatched_commands), (1, 1));
        assert_eq!((rows[0].q_command.as_slice(), rows[0].x), (&[0.3][..], [0.1; 3]));
        // On the publishers' stamps each command has its own answer.
        let header = IngestConfig { settle, stamps: Stamps::Header, ..Default::default() };
        let (rows, report) = ingest(&bytes, "late", &header).unwrap();
        assert_eq!(report.unmatched_commands, 0);
        let pairs: Vec<(f64, [f64; 3])> = rows.iter().map(|r| (r.q_command[0], r.x)).collect();
        assert_eq!(pairs, [(0.1, [0.1; 3]), (0.3, [0.3; 3])]);
        assert!((rows[0].pose_delay - 0.01).abs() < 1e-6, "the delay is on the stamps' clock: {}", rows[0].pose_delay);
        // A publisher that does not stamp is named, with the way out; babble's own logs,
        // whose robot time starts at 0, are aligned on their stamps.
        let e = ingest(&late_answer(false), "unstamped", &header).unwrap_err().to_string();
        assert!(e.contains("topic /hand_pose: 2 messages") && e.contains("--stamps receipt"), "{e}");
        let mut ours = std::io::Cursor::new(Vec::new());
        crate::synth::write_arm_stack(&mut ours, 2.0, 3, 1).unwrap();
        let (on_stamps, _) = ingest(ours.get_ref(), "synth", &header).unwrap();
        assert_eq!(on_stamps.len(), 10);
        // The default is left out of the stored settings (earlier runs keep their hash).
        let stored = serde_json::to_value(IngestConfig::default()).unwrap();
        assert!(stored.get("stamps").is_none(), "{stored}");
        assert_eq!(serde_json::to_value(&header).unwrap()["stamps"], "header");
    }

    #[test]
    fn every_command_of_the_arm_stack_is_answered_by_the_state_before_the_next() {
        let mut c = std::io::Cursor::new(Vec::new());
        crate::synth::write_arm_stack(&mut c, 10.0, 4, 3).unwrap();
        let (rows, report) = ingest(c.get_ref(), "synth", &IngestConfig::default()).unwrap();
        assert_eq!(report.commands, 50);
        assert_eq!(rows.len(), 50);
        assert_eq!(report.muscles, ["muscle_1", "muscle_2", "muscle_3", "muscle_4"]);
        // 100 Hz states, commands every 0.2 s: the answer is the state 0.19 s later
        // (the one at 0.2 s is received with the next command, at the same time).
        for r in &rows {
            assert!((r.state_delay - 0.2).abs() < 1e-9 || (r.state_delay - 0.19).abs() < 1e-9, "{}", r.state_delay);
        }
        assert_eq!(report.unused_states, 1000 - 50);
        // A shorter settle time takes an earlier state.
        let (rows, _) = ingest(c.get_ref(), "synth", &IngestConfig { settle: 0.05, ..Default::default() }).unwrap();
        assert!(rows.iter().all(|r| (r.state_delay - 0.05).abs() < 1e-9));
        // The muscle order can be given, and a missing muscle rejects the command.
        let order = IngestConfig { muscles: vec!["muscle_4".into(), "muscle_1".into()], ..Default::default() };
        let (rows2, _) = ingest(c.get_ref(), "synth", &order).unwrap();
        let (rows1, _) = ingest(c.get_ref(), "synth", &IngestConfig::default()).unwrap();
        assert_eq!(rows2[3].q_command, [rows1[3].q_command[3], rows1[3].q_command[0]]);
        let bad = IngestConfig { muscles: vec!["muscle_9".into()], ..Default::default() };
        assert!(ingest(c.get_ref(), "synth", &bad).is_err());
        assert!(ingest(c.get_ref(), "synth", &IngestConfig { settle: f64::NAN, ..Default::default() }).is_err());
    }
}
