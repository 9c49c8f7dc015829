//! What babble writes into every log it records, as the MCAP metadata record `babble`
//! (string keys and values): written by the runner for each segment, read back by
//! replay, resume and the run directory's loader through this one type.

use std::collections::BTreeMap;

use babble_arm::ArmInfo;

/// A log segment's `babble` metadata. Logs of older versions lack some keys: those
/// read as empty (`None`, `""`, `0`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LogMetadata {
    /// The instance that recorded it.
    pub stage: String,
    /// The log's base name (`arm`, or `arm-stream-N` for a parallel arm).
    pub log: String,
    /// Its segment number (0, then one more per `--resume`).
    pub segment: usize,
    /// The arm it was recorded on. A log without it is not babble's.
    pub arm_info: Option<ArmInfo>,
    /// The runner's arm configuration and safety settings, as its JSON (the log does not
    /// know the runner's type; the runner parses it).
    pub arm_spec: Option<String>,
    /// What the arm reported holding when it was opened (None: the home posture).
    pub start_command: Option<Vec<f64>>,
    /// SHA-256 of the simulated arm state the stage's continuing arm started from
    /// (empty: a fresh arm, or not the continuing arm).
    pub arm_start: Option<String>,
    pub version: String,
}

const STAGE: &str = "stage";
const LOG: &str = "log";
const SEGMENT: &str = "segment";
const ARM_INFO: &str = "arm_info";
const ARM_SPEC: &str = "arm_spec";
const START_COMMAND: &str = "start_command";
const ARM_START: &str = "arm_start";
const VERSION: &str = "version";

/// A log's metadata that does not read back, by the key that does not parse.
#[derive(Debug, thiserror::Error)]
pub enum MetadataError {
    #[error("{SEGMENT} `{value}`: {source}")]
    Segment { value: String, source: std::num::ParseIntError },
    #[error("{key}: {source}")]
    Json { key: &'static str, source: serde_json::Error },
}

impl LogMetadata {
    /// As written into the log.
    pub fn to_map(&self) -> BTreeMap<String, String> {
        let mut m = BTreeMap::from([
            (STAGE.to_string(), self.stage.clone()),
            (LOG.to_string(), self.log.clone()),
            (SEGMENT.to_string(), self.segment.to_string()),
            (START_COMMAND.to_string(), serde_json::to_string(&self.start_command).expect("plain data")),
            (VERSION.to_string(), self.version.clone()),
        ]);
        if let Some(info) = &self.arm_info {
            m.insert(ARM_INFO.into(), serde_json::to_string(info).expect("plain data"));
        }
        if let Some(spec) = &self.arm_spec {
            m.insert(ARM_SPEC.into(), spec.clone());
        }
        if let Some(start) = &self.arm_start {
            m.insert(ARM_START.into(), start.clone());
        }
        m
    }

    /// Read back from a log's map; `Err` names the key that does not parse.
    pub fn from_map(m: &BTreeMap<String, String>) -> Result<Self, MetadataError> {
        let text = |k: &str| m.get(k).cloned().unwrap_or_default();
        let segment = match m.get(SEGMENT) {
            Some(s) => s.parse().map_err(|source| MetadataError::Segment { value: s.clone(), source })?,
            None => 0,
        };
        let json = |key: &'static str| move |source| MetadataError::Json { key, source };
        let arm_info = match m.get(ARM_INFO) {
            Some(s) => Some(serde_json::from_str(s).map_err(json(ARM_INFO))?),
            None => None,
        };
        let start_command = match m.get(START_COMMAND) {
            Some(s) => serde_json::from_str(s).map_err(json(START_COMMAND))?,
            None => None,
        };
        Ok(LogMetadata {
            stage: text(STAGE),
            log: text(LOG),
            segment,
            arm_info,
            arm_spec: m.get(ARM_SPEC).cloned(),
            start_command,
            arm_start: m.get(ARM_START).cloned(),
            version: text(VERSION),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::Plant;

    #[test]
    fn metadata_round_trips_and_an_older_log_reads_as_empty() {
        let m = LogMetadata {
            stage: "goal-babbling".into(),
            log: "arm".into(),
            segment: 2,
            arm_info: Some(babble_arm::PlanarArm::new(3, 0.5).info().clone()),
            arm_spec: Some("{\"backend\":\"sim\"}".into()),
            start_command: Some(vec![0.1, 0.2]),
            arm_start: Some(String::new()),
            version: "0.1.0".into(),
        };
        assert_eq!(LogMetadata::from_map(&m.to_map()).unwrap(), m);
        let old = BTreeMap::from([(ARM_INFO.to_string(), m.to_map()[ARM_INFO].clone())]);
        let read = LogMetadata::from_map(&old).unwrap();
        assert_eq!((read.arm_info, read.arm_spec, read.start_command, read.segment), (m.arm_info, None, None, 0));
        let bad = BTreeMap::from([(SEGMENT.to_string(), "two".to_string())]);
        assert!(LogMetadata::from_map(&bad).unwrap_err().to_string().contains("segment"));
    }
}
