//! Our own logs read back as the sequence of arm interactions they record: each
//! command with the observation (or failure) that answered it. A stage's logs are
//! segments — `arm.mcap`, then `arm.1.mcap`, … one per resumed run — read in order.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use babble_arm::{ArmInfo, Observation};

use crate::decode;
use crate::read::{self, ScanSummary};
use crate::recorder::{
    COMMAND_TOPIC, EVENT_TOPIC, FAILURE_EVENT, INTRUDER_EVENT, METADATA_NAME, POSE_TOPIC, REBASE_EVENT, STATE_TOPIC,
};
use crate::ros1;

#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error(transparent)]
    Read(#[from] read::ReadError),
    #[error("{file}: {message}")]
    Invalid { file: String, message: String },
}

#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Observed(Observation),
    /// The command failed on the arm (lost marker or connection); the error text.
    Failed(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Interaction {
    pub command: Vec<f64>,
    pub outcome: Outcome,
    /// What the arm reported holding just before this command, when that differed from
    /// the last command sent and the safety layer bounded this one from it.
    pub rebased_from: Option<Vec<f64>>,
}

/// One log segment, read back.
#[derive(Debug, Clone)]
pub struct Recording {
    pub file: String,
    /// The log's `babble` metadata as stored (read it typed with [`Recording::babble`]).
    pub metadata: BTreeMap<String, String>,
    pub interactions: Vec<Interaction>,
    pub events: Vec<decode::Event>,
    /// Commands whose answer never reached the file (the process died in between).
    pub unanswered: usize,
    pub scan: ScanSummary,
}

impl Recording {
    /// The log's `babble` metadata, typed.
    pub fn babble(&self) -> Result<crate::LogMetadata, RecordingError> {
        crate::LogMetadata::from_map(&self.metadata)
            .map_err(|e| RecordingError::Invalid { file: self.file.clone(), message: e.to_string() })
    }

    /// The arm the log was recorded on.
    pub fn arm_info(&self) -> Result<ArmInfo, RecordingError> {
        self.babble()?.arm_info.ok_or_else(|| RecordingError::Invalid {
            file: self.file.clone(),
            message: "no `arm_info` in the log's babble metadata: not a log babble wrote".into(),
        })
    }
}

#[derive(Default)]
struct Pending {
    command: Option<Vec<f64>>,
    state: Option<(f64, Vec<f64>)>,
    pose: Option<[f64; 3]>,
    failure: Option<String>,
    rebased_from: Option<Vec<f64>>,
}

/// Read one segment. A torn file yields its complete prefix (see [`Recording::scan`]).
pub fn read_recording(path: &Path) -> Result<Recording, RecordingError> {
    let file = path.display().to_string();
    let mut by_seq: BTreeMap<u32, Pending> = BTreeMap::new();
    let mut events = Vec::new();
    let expected = [
        (COMMAND_TOPIC, ros1::MUSCULATURE_COMMAND.name),
        (STATE_TOPIC, ros1::MUSCULATURE_STATE.name),
        (POSE_TOPIC, ros1::POSE_STAMPED.name),
        (EVENT_TOPIC, ros1::EVENT.name),
    ];
    let scan = read::scan_file(path, &mut |m| {
        let Some((_, want)) = expected.iter().find(|(t, _)| *t == m.channel.topic) else { return Ok(()) };
        if m.channel.type_name != *want {
            return Err(read::VisitError::NotArmLog {
                topic: m.channel.topic.clone(),
                found: m.channel.type_name.clone(),
                expected: want.to_string(),
            });
        }
        let bad = read::VisitError::decode(&m);
        match m.channel.topic.as_str() {
            COMMAND_TOPIC => {
                let c = decode::musculature_command(m.data).map_err(bad)?;
                by_seq.entry(c.header.seq).or_default().command = Some(c.muscles.iter().map(|x| x.pressure).collect());
            }
            STATE_TOPIC => {
                let s = decode::musculature_state(m.data).map_err(bad)?;
                by_seq.entry(s.header.seq).or_default().state = Some((
                    babble_arm::seconds(s.header.stamp_nanos),
                    s.muscles.iter().map(|x| x.current_pressure).collect(),
                ));
            }
            POSE_TOPIC => {
                let p = decode::pose_stamped(m.data).map_err(bad)?;
                by_seq.entry(p.header.seq).or_default().pose = Some(p.position);
            }
            _ => {
                let e = decode::event(m.data).map_err(bad)?;
                if e.stage == "arm" && (e.event == FAILURE_EVENT || e.event == INTRUDER_EVENT) {
                    let msg = serde_json::from_str::<serde_json::Value>(&e.data)
                        .ok()
                        .and_then(|v| v["error"].as_str().map(String::from))
                        .unwrap_or(e.data.clone());
                    by_seq.entry(e.header.seq).or_default().failure = Some(msg);
                } else if e.stage == "arm" && e.event == REBASE_EVENT {
                    let reported = serde_json::from_str::<serde_json::Value>(&e.data)
                        .ok()
                        .and_then(|v| serde_json::from_value::<Vec<f64>>(v["reported"].clone()).ok())
                        .ok_or(read::VisitError::NoReported { event: REBASE_EVENT, log_time: m.log_time })?;
                    by_seq.entry(e.header.seq).or_default().rebased_from = Some(reported);
                } else {
                    events.push(e);
                }
            }
        }
        Ok(())
    })?;
    let metadata = scan.metadata.iter().find(|(n, _)| n == METADATA_NAME).map(|(_, m)| m.clone()).unwrap_or_default();
    let mut interactions = Vec::with_capacity(by_seq.len());
    let mut unanswered = 0;
    let mut ended = false;
    for (seq, p) in by_seq {
        if p.command.is_none() && p.state.is_none() && p.pose.is_none() && p.failure.is_none() {
            // A re-base logged just before the process died, ahead of its command.
            continue;
        }
        let Some(command) = p.command else {
            return Err(RecordingError::Invalid {
                file,
                message: format!("an answer to command {seq}, which the log does not contain"),
            });
        };
        let outcome = match (p.state, p.pose, p.failure) {
            (Some((t, q)), Some(x), None) => Outcome::Observed(Observation { t, q, x }),
            (_, _, Some(f)) => Outcome::Failed(f),
            _ => {
                unanswered += 1;
                ended = true;
                continue;
            }
        };
        if ended {
            return Err(RecordingError::Invalid {
                file,
                message: format!("command {seq} is answered but an earlier one is not: the log is out of order"),
            });
        }
        interactions.push(Interaction { command, outcome, rebased_from: p.rebased_from });
    }
    Ok(Recording { file, metadata, interactions, events, unanswered, scan })
}

/// The path of segment `k` of the log `base` (`arm` or `arm-<stream>`) in `dir`.
pub fn segment_path(dir: &Path, base: &str, k: usize) -> PathBuf {
    if k == 0 { dir.join(format!("{base}.mcap")) } else { dir.join(format!("{base}.{k}.mcap")) }
}

/// The segments of `base` present in `dir`, in order.
pub fn segments(dir: &Path, base: &str) -> Vec<PathBuf> {
    (0..).map(|k| segment_path(dir, base, k)).take_while(|p| p.exists()).collect()
}

/// Every log base in `dir` (`arm`, `arm-0`, `arm-1`, …), from segment 0 files.
pub fn log_bases(dir: &Path) -> Vec<String> {
    let mut bases: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let base = name.strip_suffix(".mcap")?;
            (base.starts_with("arm") && !base.contains('.')).then(|| base.to_string())
        })
        .collect();
    bases.sort();
    bases
}
