//! # Stage `ingest`: a recording of the arm stack as samples
//!
//! Reads a recording (ours, or `rosbag record` of the real arm's topics; MCAP or ROS 1
//! bag) and aligns every pressure command with the measured state and marker pose that
//! answered it (`babble_log::ingest`), into `ingest/samples`. A pipeline can begin
//! here, so its offline stages work on what the real arm did
//! (`pipelines/from-recording.toml`). The recording is an input file: its hash joins
//! the cache key and the table's provenance. `babble ingest` runs this stage alone.

use babble_schemas::ingest::samples;
use std::path::PathBuf;

use babble_log::ingest::{IngestConfig, IngestReport, Row, ingest};
use babble_schemas::ingest::SAMPLES;
use babble_schemas::summaries::{Summary, nan_if_null};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind, parse_config};
use serde::{Deserialize, Serialize};

pub struct Ingest {
    pub config: IngestSettings,
}

/// The configuration: the recording beside the reading settings (stored so).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct IngestSettings {
    /// The recording: an MCAP file (ours or any ros1-encoded one) or a ROS 1 bag (format 2.0).
    pub recording: PathBuf,
    /// Topics, settle time and muscle order (see `IngestConfig`).
    #[serde(flatten)]
    pub config: IngestConfig,
}

pub const KIND: StageKind = StageKind::of::<Ingest>();

impl Kind for Ingest {
    const NAME: &'static str = "ingest";
    const LIVE: bool = false;
    type Summary = IngestSummary;
    type Config = IngestSettings;

    /// `recording` is read apart, so that the reading settings keep refusing unknown keys.
    fn parse(mut value: serde_json::Value) -> Result<IngestSettings, ConfigError> {
        let recording = match value.as_object_mut().and_then(|m| m.remove("recording")) {
            Some(serde_json::Value::String(p)) if !p.is_empty() => PathBuf::from(p),
            Some(serde_json::Value::String(_)) | None => {
                return Err(ConfigError::key("recording", "missing: give the .mcap or .bag file to ingest"));
            }
            Some(other) => {
                return Err(ConfigError::key("recording", format!("{other}: give a file path as a string")));
            }
        };
        Ok(IngestSettings { recording, config: parse_config(value)? })
    }

    fn new(config: IngestSettings) -> Result<Self, ConfigError> {
        let settle = config.config.settle;
        if !(settle.is_finite() && settle > 0.0) {
            return Err(ConfigError::key("settle", format!("{settle}: give a positive time in seconds")));
        }
        Ok(Ingest { config })
    }

    fn config(&self) -> &IngestSettings {
        &self.config
    }
}

/// The summary of `ingest`: the reader's report of every message, and how fast it went.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IngestSummary {
    #[serde(flatten)]
    pub report: IngestReport,
    pub wall_seconds: f64,
    /// Recording read per wall second (MB/s; null when too fast to time).
    #[serde(deserialize_with = "nan_if_null")]
    pub mb_per_s: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub messages_per_s: f64,
    /// The `ingest/samples` file written.
    pub table: PathBuf,
}

impl Summary for IngestSummary {
    const KIND: &'static str = "ingest";
}

/// The aligned rows as the `ingest/samples` table.
pub fn samples_table(rows: &[Row], width: usize) -> Result<Table, babble_schemas::SchemaError> {
    let mut q_command = Vec::with_capacity(rows.len() * width);
    let mut q = Vec::with_capacity(rows.len() * width);
    for r in rows {
        q_command.extend_from_slice(&r.q_command);
        q.extend_from_slice(&r.q);
    }
    let col = |f: &dyn Fn(&Row) -> f64| rows.iter().map(f).collect();
    Table::new(
        &SAMPLES,
        width,
        vec![
            samples::SAMPLE.with((0..rows.len() as u32).collect()),
            samples::T.with(col(&|r| r.t)),
            samples::Q_COMMAND.with(q_command),
            samples::Q.with(q),
            samples::X.with(col(&|r| r.x[0])),
            samples::Y.with(col(&|r| r.x[1])),
            samples::Z.with(col(&|r| r.x[2])),
            samples::STATE_DELAY.with(col(&|r| r.state_delay)),
            samples::POSE_DELAY.with(col(&|r| r.pose_delay)),
        ],
    )
}

impl Stage for Ingest {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        Vec::new()
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&SAMPLES]
    }

    fn files(&self) -> Vec<PathBuf> {
        vec![self.config.recording.clone()]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let started = std::time::Instant::now();
        let file = self.config.recording.display().to_string();
        let bytes = babble_files::read(&self.config.recording, babble_files::LOG_LIMIT, "recording")
            .map_err(|e| StageError::File { file: file.clone(), message: format!("cannot read the recording: {e}") })?;
        let (rows, report): (Vec<Row>, IngestReport) = ingest(&bytes, &file, &self.config.config).map_err(|e| {
            let (file, message) = e.into_parts();
            StageError::File { file, message }
        })?;
        // The recorded arm's unit and range, not the pipeline's: a twin pipeline's arm is
        // the simulated one, the recording may be of any arm.
        let recorded = match (&report.command_unit, report.command_range) {
            (Some(unit), Some(range)) => babble_schemas::Commands { unit: unit.clone(), range },
            _ => babble_schemas::Commands::pam(),
        };
        let table = samples_table(&rows, report.muscles.len())?.of_recorded_arm(&recorded).map_err(|e| {
            StageError::File {
                file: file.clone(),
                message: format!("{e}: the recording's commands are outside the recorded arm's range; give its unit and range (`unit`, `range`)"),
            }
        })?;
        let elapsed = started.elapsed().as_secs_f64();
        let messages_per_s = report.messages as f64 / elapsed;
        let summary = IngestSummary {
            report,
            wall_seconds: elapsed,
            mb_per_s: bytes.len() as f64 / 1e6 / elapsed,
            messages_per_s,
            table: ctx.stage_dir().join(SAMPLES.file_name()),
        }
        .to_json();
        Ok(Outputs { tables: vec![table], summary })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_recording_and_a_bad_settle_are_named() {
        let e = (KIND.build)(serde_json::json!({})).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("recording"));
        let e = (KIND.build)(serde_json::json!({ "recording": "a.bag", "settle": -1.0 })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("settle"));
        let e = (KIND.build)(serde_json::json!({ "recording": "a.bag", "setle": 1.0 })).err().unwrap().to_string();
        assert!(e.contains("unknown field `setle`"), "{e}");
    }
}
