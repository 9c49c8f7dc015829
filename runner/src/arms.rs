//! How a live stage's arms are opened: on the configured arm (every interaction
//! recorded), answered from a recorded run (replay), or replaying an interrupted
//! run's prefix and then continuing on the configured arm (resume).
//!
//! A stage's logs are `RUN_DIR/<stage>/arm.mcap` (one arm) or `arm-<stream>.mcap`
//! (independent simulated arms, one per stream), each possibly followed by resumed
//! segments `arm.1.mcap`, `arm.2.mcap`, …

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use babble_arm::{Arm, ArmError, ArmInfo, Plant};
use babble_log::recording::{log_bases, read_segments, segment_path};
use babble_log::{Recording, RecordingPlant, ReplayPlant, ResumePlant};
use babble_schemas::BABBLE_VERSION;

use crate::RunError;
use crate::pipeline::ArmSpec;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArmMode {
    Live,
    Replay,
    Resume,
}

/// A stage's recorded logs, by base name (`arm`, `arm-3`), each base's segments in order.
pub type Logs = BTreeMap<String, Vec<Recording>>;

/// Read every log of a stage directory (before the stage's rerun deletes them).
/// Torn segments are read up to their last complete message, and each recovery is
/// reported in the returned notes.
pub fn load_logs(dir: &Path) -> Result<(Logs, Vec<String>), RunError> {
    let mut logs = Logs::new();
    let mut notes = Vec::new();
    for base in log_bases(dir) {
        let segments = read_segments(dir, &base).map_err(|e| RunError::Io(e.to_string()))?;
        for s in &segments {
            notes.extend(s.scan.recovery_note(&s.file));
        }
        logs.insert(base, segments);
    }
    Ok((logs, notes))
}

/// The arm configuration a stage's logs were recorded with (written into every log).
/// Segments of a resumed stage must agree on the arm and its safety settings; the
/// configuration of the latest segment (the run that finished) is the stage's.
pub fn recorded_spec(logs: &Logs, dir: &Path) -> Result<ArmSpec, RunError> {
    let mut spec: Option<(String, ArmSpec)> = None;
    let mut segments: Vec<(usize, &Recording)> = logs.values().flat_map(|s| s.iter().enumerate()).collect();
    segments.sort_by_key(|(k, _)| *k);
    for (_, segment) in segments {
        let text = segment.metadata.get("arm_spec").ok_or_else(|| {
            RunError::Io(format!("{}: no `arm_spec` in its babble metadata; it cannot be replayed", segment.file))
        })?;
        let this: ArmSpec = serde_json::from_str(text)
            .map_err(|e| RunError::Io(format!("{}: its arm_spec metadata does not parse: {e}", segment.file)))?;
        if let Some((first, s)) = &spec
            && (s.label() != this.label() || s.safety != this.safety)
        {
            return Err(RunError::Io(format!(
                "{first} and {} were recorded on different arms or safety settings ({} and {})",
                segment.file,
                s.label(),
                this.label()
            )));
        }
        spec = Some((segment.file.clone(), this));
    }
    spec.map(|(_, s)| s).ok_or_else(|| {
        RunError::Options(format!(
            "{}: no arm logs (arm*.mcap) to replay; run this stage on an arm first",
            dir.display()
        ))
    })
}

/// Opens the arms of one stage run.
pub struct StageArms {
    pub mode: ArmMode,
    /// The arm the stage talks to: the configured one, or the recorded one when replaying.
    pub spec: ArmSpec,
    pub stage: &'static str,
    /// Where this run's logs go.
    pub dir: PathBuf,
    pub logs: Logs,
}

impl StageArms {
    fn metadata(&self, base: &str, segment: usize, info: &ArmInfo) -> BTreeMap<String, String> {
        BTreeMap::from([
            ("stage".to_string(), self.stage.to_string()),
            ("log".to_string(), base.to_string()),
            ("segment".to_string(), segment.to_string()),
            ("arm_info".to_string(), serde_json::to_string(info).expect("plain data")),
            ("arm_spec".to_string(), serde_json::to_string(&self.spec).expect("plain data")),
            ("version".to_string(), BABBLE_VERSION.to_string()),
        ])
    }

    fn recorded(&self, plant: Box<dyn Plant>, base: &str, segment: usize) -> Result<Box<dyn Plant>, ArmError> {
        let meta = self.metadata(base, segment, plant.info());
        let path = segment_path(&self.dir, base, segment);
        let recorded =
            RecordingPlant::new(plant, &path, self.stage, &meta).map_err(|e| ArmError::Recording(e.to_string()))?;
        Ok(Box::new(recorded))
    }

    /// Open the arm whose log is `base`, with the noise seed `seed` (simulators).
    pub fn open(&self, base: &str, seed: u64) -> Result<Arm, ArmError> {
        let plant: Box<dyn Plant> = match (self.mode, self.logs.get(base)) {
            (ArmMode::Replay, None) => {
                return Err(ArmError::Replay(format!(
                    "the stage opened arm log `{base}`, which the recording does not have (it has {}); \
                     the code or config changed since the recording",
                    self.logs.keys().cloned().collect::<Vec<_>>().join(", ")
                )));
            }
            (ArmMode::Replay, Some(segments)) => self.recorded(Box::new(ReplayPlant::new(segments)?), base, 0)?,
            (ArmMode::Resume, Some(segments)) => {
                let live = self.spec.open_plant(seed)?;
                let meta = self.metadata(base, segments.len(), live.info());
                let path = segment_path(&self.dir, base, segments.len());
                Box::new(ResumePlant::new(segments, live, self.spec.is_simulated(), &path, self.stage, &meta)?)
            }
            (ArmMode::Live | ArmMode::Resume, _) => self.recorded(self.spec.open_plant(seed)?, base, 0)?,
        };
        Ok(Arm::new(plant, self.spec.safety.clone()))
    }
}
