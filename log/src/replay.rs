//! Answering a stage from its recorded log. [`ReplayPlant`] plays a log back in
//! full: the stage's code, config and seed issue the same commands, each is checked
//! against the recorded one, and the recorded observation is returned — so a stage
//! reruns bit-identically without the robot. [`ResumePlant`] plays back the prefix an
//! interrupted run left, then hands over to the live arm, recording a new segment.

use std::collections::BTreeMap;
use std::path::Path;

use babble_arm::{Annotation, ArmError, ArmInfo, Clock, Observation, Plant};

use crate::recorder::RecordingPlant;
use crate::recording::{Interaction, Outcome, Recording};

pub struct ReplayPlant {
    info: ArmInfo,
    /// What the recorded arm reported holding when it was opened (the safety layer's start).
    start: Option<Vec<f64>>,
    /// For messages: the first segment's file.
    file: String,
    steps: Vec<Interaction>,
    next: usize,
    /// `next`, shared: the runner checks after the stage that the whole log was used.
    used: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

fn describe(q: &[f64]) -> String {
    let shown: Vec<String> = q.iter().map(|v| format!("{v:.6}")).collect();
    format!("[{}]", shown.join(", "))
}

impl ReplayPlant {
    /// Play back `segments` in order. A failure that ended a segment which was later
    /// resumed is not part of the run's history (the resumed run sent that command
    /// again), so only a failure at the very end is replayed.
    pub fn new(segments: &[Recording]) -> Result<Self, ArmError> {
        let first = segments.first().ok_or_else(|| ArmError::Replay("no log segments to replay".into()))?;
        let info = first.arm_info().map_err(|e| ArmError::Replay(e.to_string()))?;
        for s in &segments[1..] {
            let other = s.arm_info().map_err(|e| ArmError::Replay(e.to_string()))?;
            if other.muscles != info.muscles {
                return Err(ArmError::Replay(format!(
                    "{} was recorded on a different arm ({}) than {} ({})",
                    s.file, other.name, first.file, info.name
                )));
            }
        }
        let mut steps: Vec<Interaction> = Vec::new();
        for s in segments {
            if matches!(steps.last(), Some(Interaction { outcome: Outcome::Failed(_), .. })) {
                steps.pop();
            }
            steps.extend(s.interactions.iter().cloned());
        }
        let start = first.babble().ok().and_then(|m| m.start_command);
        let used = Default::default();
        Ok(ReplayPlant { info, start, file: first.file.clone(), steps, next: 0, used })
    }

    /// Recorded interactions not yet played back.
    pub fn remaining(&self) -> usize {
        self.steps.len() - self.next
    }

    /// How many recorded commands have been played back, as it changes.
    pub fn progress(&self) -> std::sync::Arc<std::sync::atomic::AtomicUsize> {
        self.used.clone()
    }

    /// Time of the last observation played back.
    pub fn last_time(&self) -> Option<f64> {
        self.steps[..self.next].iter().rev().find_map(|s| match &s.outcome {
            Outcome::Observed(o) => Some(o.t),
            Outcome::Failed(_) => None,
        })
    }
}

impl Plant for ReplayPlant {
    fn info(&self) -> &ArmInfo {
        &self.info
    }

    /// Where the recorded arm's safety layer started, then each recorded re-base at the
    /// command it came before: the replayed steps are bounded exactly as they were.
    fn current_command(&mut self) -> Option<Vec<f64>> {
        match self.steps.get(self.next).and_then(|s| s.rebased_from.clone()) {
            Some(reported) => Some(reported),
            None if self.next == 0 => self.start.clone(),
            None => None,
        }
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        let step = self.next + 1;
        let Some(recorded) = self.steps.get(self.next) else {
            return Err(ArmError::Replay(format!(
                "{}: the log ends after {} commands, but the stage sent command {step} {}; \
                 the code or config changed since the recording, or the recording was cut short",
                self.file,
                self.steps.len(),
                describe(command)
            )));
        };
        // Bit-for-bit: the same code, config and seed produce the same floats.
        let same = recorded.command.len() == command.len()
            && recorded.command.iter().zip(command).all(|(a, b)| a.to_bits() == b.to_bits());
        if !same {
            let muscle = recorded
                .command
                .iter()
                .zip(command)
                .position(|(a, b)| a.to_bits() != b.to_bits())
                .map(|i| {
                    // In full: the six-decimal lists below may look the same.
                    let name = self.info.muscles.get(i).map_or("?", |m| &m.name);
                    format!(" (first difference at {name}: {:?} sent, {:?} recorded)", command[i], recorded.command[i])
                })
                .unwrap_or_default();
            return Err(ArmError::Replay(format!(
                "{}: command {step} differs from the recorded one{muscle}: the stage sent {}, the log has {}; \
                 the code or config changed since the recording",
                self.file,
                describe(command),
                describe(&recorded.command)
            )));
        }
        self.next += 1;
        self.used.store(self.next, std::sync::atomic::Ordering::SeqCst);
        match &recorded.outcome {
            Outcome::Observed(o) => Ok(o.clone()),
            Outcome::Failed(e) => Err(ArmError::ConnectionLost(format!("replayed from the log: {e}"))),
        }
    }

    fn clock(&self) -> Clock {
        Clock::Simulated
    }
}

/// Shifts a live plant's clock so a resumed stage's robot time continues the recorded one.
struct Shifted {
    inner: Box<dyn Plant>,
    offset: f64,
}

impl babble_arm::PlantLayer for Shifted {
    fn inner(&self) -> &dyn Plant {
        &*self.inner
    }

    fn inner_mut(&mut self) -> &mut dyn Plant {
        &mut *self.inner
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        let mut o = self.inner.apply(command)?;
        // In whole nanoseconds, as every robot time (a later replay reads it back exactly).
        o.t = babble_arm::seconds(babble_arm::nanos(o.t) + babble_arm::nanos(self.offset));
        Ok(o)
    }
}

pub struct ResumePlant {
    replay: ReplayPlant,
    live: RecordingPlant,
    /// The live plant is a simulator: drive it through the prefix too, so it is in the
    /// state the interrupted run left it in (a real arm simply is where it is).
    catch_up: bool,
    prefix: usize,
}

impl ResumePlant {
    /// Replay `segments`, then continue on `live`, recording to the new segment `log`.
    pub fn new(
        segments: &[Recording],
        live: Box<dyn Plant>,
        catch_up: bool,
        log: &Path,
        stage: &str,
        metadata: &BTreeMap<String, String>,
    ) -> Result<Self, ArmError> {
        let replay = ReplayPlant::new(segments)?;
        if replay.info.muscles != live.info().muscles {
            return Err(ArmError::Replay(format!(
                "cannot resume: the log was recorded on {} but the configured arm is {} (different muscles)",
                replay.info.name,
                live.info().name
            )));
        }
        // A failure that ended the log is where the live arm takes over.
        let mut replay = replay;
        if matches!(replay.steps.last(), Some(Interaction { outcome: Outcome::Failed(_), .. })) {
            replay.steps.pop();
        }
        let last_t = replay.steps.iter().rev().find_map(|s| match &s.outcome {
            Outcome::Observed(o) => Some(o.t),
            Outcome::Failed(_) => None,
        });
        let live: Box<dyn Plant> = if catch_up {
            live
        } else {
            let offset = last_t.unwrap_or(0.0);
            Box::new(Shifted { inner: live, offset })
        };
        let prefix = replay.steps.len();
        let mut live =
            RecordingPlant::new(live, log, stage, metadata).map_err(|e| ArmError::Recording(e.to_string()))?;
        live.set_time(last_t.unwrap_or(0.0));
        Ok(ResumePlant { replay, live, catch_up, prefix })
    }

    /// Commands answered from the recorded prefix.
    pub fn prefix_len(&self) -> usize {
        self.prefix
    }
}

impl Plant for ResumePlant {
    fn info(&self) -> &ArmInfo {
        self.live.info()
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        if self.replay.remaining() == 0 {
            return self.live.apply(command);
        }
        let step = self.replay.next + 1;
        let recorded = self.replay.apply(command)?;
        if self.catch_up {
            let sim = self.live.apply_unlogged(command)?;
            if sim != recorded {
                return Err(ArmError::Replay(format!(
                    "cannot resume: at command {step} the simulated arm answers {:?} but the log recorded {:?}; \
                     the simulator or its preset changed since the recording",
                    sim.x, recorded.x
                )));
            }
        }
        self.live.set_time(recorded.t);
        Ok(recorded)
    }

    fn hold(&mut self) -> Result<(), ArmError> {
        // Nothing has gone to the live arm yet while the prefix replays: it holds what
        // the interrupted run left it at, and must not be sent anything else.
        if self.replay.remaining() > 0 { Ok(()) } else { self.live.hold() }
    }

    /// While the prefix replays, what the recording says (its start and re-bases), so
    /// the prefix is step-bounded exactly as it was; then what the live arm reports
    /// holding, so the first live command is bounded from where the arm really is
    /// (restarted at home, deflated or moved while the run was down), not from the log.
    fn current_command(&mut self) -> Option<Vec<f64>> {
        if self.replay.remaining() > 0 { self.replay.current_command() } else { self.live.current_command() }
    }

    fn clock(&self) -> Clock {
        if self.replay.remaining() > 0 { Clock::Simulated } else { self.live.clock() }
    }

    /// The live simulator was driven through the prefix, so its state is the run's.
    fn save_state(&self) -> Option<String> {
        self.live.save_state()
    }

    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        // The prefix's annotations are in the earlier segments already.
        if self.replay.remaining() > 0 { Ok(()) } else { self.live.annotate(annotation) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::{Arm, SafetyConfig, SimArm, SimParams};

    /// The simulator, deflated behind the safety layer's back before command `at`
    /// (as a restarted arm stack comes back): it then reports holding zero.
    struct DeflatedAt {
        inner: SimArm,
        at: usize,
        applied: usize,
    }

    impl Plant for DeflatedAt {
        fn info(&self) -> &ArmInfo {
            self.inner.info()
        }

        fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
            self.applied += 1;
            self.inner.apply(command)
        }

        fn current_command(&mut self) -> Option<Vec<f64>> {
            if self.applied + 1 == self.at {
                self.applied += 1;
                let n = self.inner.info().n_muscles();
                self.inner.apply(&vec![0.0; n]).ok()?;
                self.applied -= 1;
            }
            self.inner.current_command()
        }
    }

    #[test]
    fn a_rebase_is_logged_and_a_replay_bounds_the_same_steps_from_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("arm.mcap");
        let safety = SafetyConfig { max_step: 0.05, max_rate_hz: 5.0 };
        let commands: Vec<Vec<f64>> = (0..6).map(|k| vec![0.2 + 0.02 * k as f64; 24]).collect();
        let sent: Vec<Vec<f64>> = {
            let sim = SimArm::new("paper", SimParams::paper(), 3);
            let meta = BTreeMap::from([("arm_info".to_string(), serde_json::to_string(sim.info()).unwrap())]);
            let plant = DeflatedAt { inner: sim, at: 4, applied: 0 };
            let recorder = RecordingPlant::new(Box::new(plant), &path, "test", &meta).unwrap();
            let mut arm = Arm::new(Box::new(recorder), safety.clone());
            let sent = commands.iter().map(|c| arm.forward(c).unwrap().sent).collect();
            assert_eq!(arm.stats().rebases, 1);
            sent
        };
        // Command 4 went out within 0.05 MPa of the deflated arm, not of command 3.
        assert!(sent[3].iter().all(|&p| (p - 0.05).abs() < 1e-12), "{:?}", sent[3]);
        let rec = crate::read_recording(&path).unwrap();
        assert_eq!(rec.interactions.len(), 6);
        let rebased: Vec<usize> =
            rec.interactions.iter().enumerate().filter(|(_, i)| i.rebased_from.is_some()).map(|(k, _)| k).collect();
        assert_eq!(rebased, vec![3]);
        assert_eq!(rec.interactions[3].rebased_from.as_deref(), Some(&[0.0; 24][..]));
        assert!(rec.events.is_empty(), "a rebase is the arm's record, not a stage event");

        // The replay, commanded the same way, sends the very same steps.
        let mut replayed = Arm::new(Box::new(ReplayPlant::new(&[rec]).unwrap()), safety);
        for (c, s) in commands.iter().zip(&sent) {
            assert_eq!(&replayed.forward(c).unwrap().sent, s);
        }
        assert_eq!(replayed.stats().rebases, 1);
    }
}
