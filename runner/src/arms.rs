//! How a live stage's arms are opened: on the configured arm (every interaction
//! recorded), answered from a recorded run (replay), or replaying an interrupted
//! run's prefix and then continuing on the configured arm (resume).
//!
//! A stage's logs are `RUN_DIR/<stage>/arm.mcap` (one arm) or `arm-<stream>.mcap`
//! (independent simulated arms, one per stream), each possibly followed by resumed
//! segments `arm.1.mcap`, `arm.2.mcap`, …

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use babble_arm::{Arm, ArmError, ArmInfo, Plant};
use babble_log::recording::{log_bases, segment_path};
use babble_log::{LogMetadata, Recording, RecordingPlant, ReplayPlant, ResumePlant, StageStatus, View};
use babble_schemas::BABBLE_VERSION;

use crate::RunError;
use crate::arm_spec::ArmSpec;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArmMode {
    Live,
    Replay,
    Resume,
}

/// A stage's recorded logs, by base name (`arm`, `arm-3`), each base's segments in order.
pub type Logs = BTreeMap<String, Vec<Recording>>;

/// Shorter than any MCAP header: a segment the process died in before anything
/// reached the disk.
fn is_empty_segment(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| m.len() < 64)
}

/// Where a resumed run of `base` records: the next free segment, or an empty one a
/// crash left behind.
pub fn next_segment(dir: &Path, base: &str) -> usize {
    let on_disk = babble_log::recording::segments(dir, base);
    match on_disk.last() {
        Some(p) if is_empty_segment(p) => on_disk.len() - 1,
        _ => on_disk.len(),
    }
}

/// Read every log of a stage directory (before the stage's rerun deletes them).
/// Torn segments are read up to their last complete message, and each recovery is
/// reported in the returned notes.
pub fn load_logs(dir: &Path) -> Result<(Logs, Vec<String>), RunError> {
    let mut logs = Logs::new();
    let mut notes = Vec::new();
    for base in log_bases(dir) {
        let mut segments = Vec::new();
        for path in babble_log::recording::segments(dir, &base) {
            // A segment the process died in before anything reached the disk says
            // nothing: note it and go on (it is replaced by the next segment).
            if is_empty_segment(&path) {
                notes.push(format!("{}: empty (the process ended before writing it); skipped", path.display()));
                continue;
            }
            let s = babble_log::read_recording(&path).map_err(|e| RunError::Log(e.to_string()))?;
            notes.extend(s.scan.recovery_note(&s.file));
            if s.interactions.is_empty() && s.babble().is_ok_and(|m| m.arm_info.is_none()) {
                notes.push(format!("{}: holds no babble metadata and no interactions; skipped", s.file));
                continue;
            }
            segments.push(s);
        }
        if !segments.is_empty() {
            logs.insert(base, segments);
        }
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
        let meta = segment.babble().map_err(|e| RunError::Log(e.to_string()))?;
        let text = meta.arm_spec.ok_or_else(|| {
            RunError::Log(format!("{}: no `arm_spec` in its babble metadata; it cannot be replayed", segment.file))
        })?;
        let this: ArmSpec = serde_json::from_str(&text)
            .map_err(|e| RunError::Log(format!("{}: its arm_spec metadata does not parse: {e}", segment.file)))?;
        // The step bound is in the recorded arm's unit, bounded by its range.
        let scale = meta.arm_info.as_ref().map_or(1.0, |info| info.command_scale());
        this.safety
            .validate_on(scale)
            .map_err(|e| RunError::Log(format!("{}: its recorded arm_spec: {e}", segment.file)))?;
        if let Some((first, s)) = &spec
            && (s.label() != this.label() || s.safety != this.safety)
        {
            return Err(RunError::Log(format!(
                "{first} and {} were recorded on different arms or safety settings ({} and {})",
                segment.file,
                s.label(),
                this.label()
            )));
        }
        spec = Some((segment.file.clone(), this));
    }
    spec.map(|(_, s)| s).ok_or_else(|| RunError::NoLogs { dir: dir.display().to_string() })
}

impl StageArms {
    /// After a replayed stage: every recorded command must have been asked for, or the
    /// stage did less than the recording (its code or config changed).
    pub fn check_replay_used(&self) -> Result<(), ReplayUnused> {
        let used = self.used.lock().expect("no panics under the lock");
        for (base, total, done) in used.iter() {
            let done = done.load(std::sync::atomic::Ordering::SeqCst);
            if done != *total {
                return Err(ReplayUnused::Short { base: base.clone(), done, total: *total });
            }
        }
        let opened: Vec<&str> = used.iter().map(|(b, ..)| b.as_str()).collect();
        if let Some(missing) = self.logs.keys().find(|b| !opened.contains(&b.as_str())) {
            return Err(ReplayUnused::NeverOpened { base: missing.clone() });
        }
        Ok(())
    }
}

/// A replayed stage that did less than its recording: its code or config changed.
#[derive(Debug, thiserror::Error)]
pub enum ReplayUnused {
    #[error(
        "the stage finished after {done} of the {total} commands recorded in its log `{base}`; the code or config \
         changed since the recording"
    )]
    Short { base: String, done: usize, total: usize },
    #[error("the stage never opened the recorded arm log `{base}`; the code or config changed")]
    NeverOpened { base: String },
}

/// Opens the arms of one stage run.
pub struct StageArms {
    pub mode: ArmMode,
    /// The arm the stage talks to: the configured one, or the recorded one when replaying.
    pub spec: ArmSpec,
    pub stage: String,
    /// Where this run's logs go.
    pub dir: PathBuf,
    pub logs: Logs,
    /// Re-record a replay into `dir` (not when `dir` holds the very logs replayed:
    /// they stay as they are, so a replay that stops early cannot cost a recording).
    pub record: bool,
    /// Per replayed log: its name, recorded commands, and how many the stage used.
    pub used: std::sync::Mutex<Vec<(String, usize, std::sync::Arc<std::sync::atomic::AtomicUsize>)>>,
    /// The simulated arm's state where the previous live stage left it: the stage's
    /// arm (`arm`) continues from it. None: a fresh arm (or one that keeps its own state).
    pub start_state: Option<String>,
    /// The stage's arm's state when the stage let go of it.
    pub end_state: EndState,
    /// The stage's progress: its arms count their commands, its bars its steps; the
    /// stage's own arm reports it ([`View`]).
    pub status: Arc<StageStatus>,
}

/// Where a stage's continuing arm leaves its state when the stage drops it.
pub type EndState = Arc<Mutex<Option<String>>>;

/// Passes everything on to the plant and counts its commands; when the stage drops its
/// own arm, keeps the plant's state for the next live stage.
struct Tracked {
    inner: Box<dyn Plant>,
    /// Only for the stage's own (continuing) arm.
    slot: Option<EndState>,
    status: Arc<StageStatus>,
}

impl Drop for Tracked {
    fn drop(&mut self) {
        if let Some(Ok(mut slot)) = self.slot.as_ref().map(|s| s.lock()) {
            *slot = self.inner.save_state();
        }
    }
}

impl babble_arm::PlantLayer for Tracked {
    fn inner(&self) -> &dyn Plant {
        &*self.inner
    }

    fn inner_mut(&mut self) -> &mut dyn Plant {
        &mut *self.inner
    }

    fn apply(&mut self, command: &[f64]) -> Result<babble_arm::Observation, ArmError> {
        let observation = self.inner.apply(command)?;
        self.status.count_command();
        Ok(observation)
    }
}

impl StageArms {
    /// The log's `babble` metadata. `start` is what the arm reported holding when opened
    /// (the safety layer's first reference; None: the home posture).
    fn metadata(&self, base: &str, segment: usize, info: &ArmInfo, start: Option<Vec<f64>>) -> LogMetadata {
        // The state the stage's continuing arm started from (empty: a fresh arm).
        let arm_start = if base == "arm" {
            self.start_state.as_deref().map(|s| babble_schemas::sha256_hex(s.as_bytes())).unwrap_or_default()
        } else {
            String::new()
        };
        LogMetadata {
            stage: self.stage.to_string(),
            log: base.to_string(),
            segment,
            arm_info: Some(info.clone()),
            arm_spec: Some(serde_json::to_string(&self.spec).expect("plain data")),
            start_command: start,
            arm_start: Some(arm_start),
            version: BABBLE_VERSION.to_string(),
        }
    }

    fn recorded(&self, mut plant: Box<dyn Plant>, base: &str, segment: usize) -> Result<Box<dyn Plant>, ArmError> {
        let start = plant.current_command();
        let meta = self.metadata(base, segment, plant.info(), start).to_map();
        let path = segment_path(&self.dir, base, segment);
        let recorded =
            RecordingPlant::new(plant, &path, &self.stage, &meta).map_err(|e| ArmError::Recording(e.to_string()))?;
        Ok(Box::new(recorded))
    }

    /// Open the arm whose log is `base`, with the noise seed `seed` (simulators). The
    /// stage's own arm (`arm`) continues from [`Self::start_state`]; streams are fresh.
    pub fn open(&self, base: &str, seed: u64) -> Result<Arm, ArmError> {
        let continuing = base == "arm";
        let state = if continuing { self.start_state.as_deref() } else { None };
        let plant: Box<dyn Plant> = match (self.mode, self.logs.get(base)) {
            (ArmMode::Replay, None) => {
                return Err(ArmError::Replay(format!(
                    "the stage opened arm log `{base}`, which the recording does not have (it has {}); \
                     the code or config changed since the recording",
                    self.logs.keys().cloned().collect::<Vec<_>>().join(", ")
                )));
            }
            (ArmMode::Replay, Some(segments)) => {
                let replay = ReplayPlant::new(segments)?;
                self.used.lock().expect("no panics under the lock").push((
                    base.to_string(),
                    replay.remaining(),
                    replay.progress(),
                ));
                if self.record { self.recorded(Box::new(replay), base, 0)? } else { Box::new(replay) }
            }
            (ArmMode::Resume, Some(segments)) => {
                let mut live = self.spec.open_stage_plant(&self.stage, seed, state)?;
                let next = next_segment(&self.dir, base);
                let start = live.current_command();
                let meta = self.metadata(base, next, live.info(), start).to_map();
                let path = segment_path(&self.dir, base, next);
                Box::new(ResumePlant::new(segments, live, self.spec.is_simulated(), &path, &self.stage, &meta)?)
            }
            (ArmMode::Live | ArmMode::Resume, _) => {
                self.recorded(self.spec.open_stage_plant(&self.stage, seed, state)?, base, 0)?
            }
        };
        self.status.set_period(plant.info().command_period());
        let slot = continuing.then(|| self.end_state.clone());
        let tracked = Box::new(Tracked { inner: plant, slot, status: self.status.clone() });
        // Parallel streams would report the stage's progress out of order: the stage's
        // own arm reports it, every arm draws its own reached positions.
        let view = View::new(tracked, &self.stage, continuing.then(|| self.status.clone()));
        Ok(Arm::new(Box::new(view), self.spec.safety.clone()))
    }
}
