//! [`Arm`]: a plant behind the safety layer. The only handle stages get.

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::boundary::{Annotation, ArmInfo, Clock, Observation, Plant};
use crate::error::ArmError;
use crate::safety::{Clamps, SafetyConfig, SafetyLayer};

/// One command as it went out, and what came back.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// What the stage asked for (q*), before the safety layer.
    pub requested: Vec<f64>,
    /// What was sent to the plant, after clamping.
    pub sent: Vec<f64>,
    pub clamps: Clamps,
    pub observation: Observation,
}

/// Running totals a stage reports in its tables.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ArmStats {
    pub commands: u64,
    pub clamps: Clamps,
    /// Commands that ended in a plant error (lost marker, lost connection).
    pub failures: u64,
    /// Times the arm reported holding something other than the last command sent, and
    /// the step bound was re-based on its report ([`Arm::forward`]).
    #[serde(default)]
    pub rebases: u64,
}

pub struct Arm {
    plant: Box<dyn Plant>,
    safety: SafetyLayer,
    stats: ArmStats,
    last_wall: Option<Instant>,
    /// Robot times of the first and the last observation.
    observed: Option<(f64, f64)>,
}

impl Arm {
    /// Open `plant` behind `safety`. The arm is taken to be where the plant says it is
    /// (its current command) or else at its home posture, and the first command is
    /// step-bounded from there. `safety` must have passed [`SafetyConfig::validate`]
    /// (pipelines check it when they load).
    pub fn new(mut plant: Box<dyn Plant>, safety: SafetyConfig) -> Self {
        let mut layer = SafetyLayer::new(safety, plant.info());
        let start = reported(plant.as_mut()).unwrap_or_else(|| plant.info().home.clone());
        layer.assume_sent(&start);
        Arm { plant, safety: layer, stats: ArmStats::default(), last_wall: None, observed: None }
    }

    pub fn info(&self) -> &ArmInfo {
        self.plant.info()
    }

    pub fn safety(&self) -> &SafetyConfig {
        self.safety.config()
    }

    pub fn stats(&self) -> ArmStats {
        self.stats
    }

    /// Robot time the commands so far took: commands × the command period on an arm
    /// paced at its rate; on one that [`ArmInfo::settles`], from the first observation's
    /// robot time to the last one's, plus the shortest hold for the first command.
    pub fn robot_time(&self) -> f64 {
        match self.observed {
            Some((first, last)) if self.info().settles => last - first + self.info().command_period(),
            _ => self.stats.commands as f64 * self.info().command_period(),
        }
    }

    /// The plant's state, to continue the same arm later ([`Plant::save_state`]).
    pub fn save_state(&self) -> Option<String> {
        self.plant.save_state()
    }

    /// The last command that reached the plant.
    pub fn last_sent(&self) -> &[f64] {
        self.safety.last_sent().expect("set at construction")
    }

    /// Record a stage event or 3-D markers beside the arm traffic (no effect on the arm).
    pub fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        self.plant.annotate(annotation)
    }

    /// [`Self::annotate`] with an event.
    pub fn event(&mut self, name: &str, data: String) -> Result<(), ArmError> {
        self.plant.annotate(&Annotation::Event { name, data })
    }

    /// One command through the safety layer and the plant.
    pub fn forward(&mut self, command: &[f64]) -> Result<Step, ArmError> {
        if crate::interrupt::requested() {
            return Err(self.interrupted());
        }
        self.rebase_on_report()?;
        self.send(command)
    }

    /// [`Self::forward`] once the step bound is where the arm reports it is.
    fn send(&mut self, command: &[f64]) -> Result<Step, ArmError> {
        let (sent, clamps) = self.safety.check(self.plant.info(), command)?;
        self.pace();
        let result = self.plant.apply(&sent);
        self.stats.commands += 1;
        self.stats.clamps.add(clamps);
        match result {
            Ok(observation) => {
                self.safety.commit(sent.clone());
                let first = self.observed.map_or(observation.t, |(first, _)| first);
                self.observed = Some((first, observation.t));
                Ok(Step { requested: command.to_vec(), sent, clamps, observation })
            }
            Err(e) => {
                // The command may or may not have reached the muscles; hold what is
                // known safe and let the stage decide whether to stop.
                self.stats.failures += 1;
                self.safety.commit(sent);
                let _ = self.plant.hold();
                Err(e)
            }
        }
    }

    /// Several commands in order. The PAM arm is path dependent, so a batch is a
    /// sequence, not a set: results come back in command order and stop at the first error.
    pub fn forward_batch(&mut self, commands: &[Vec<f64>]) -> Result<Vec<Step>, ArmError> {
        commands.iter().map(|c| self.forward(c)).collect()
    }

    /// Move to `target` through via-points that never exceed the step bound, and
    /// return every step (the last one observes the target). Range clamps still apply.
    pub fn reach(&mut self, target: &[f64]) -> Result<Vec<Step>, ArmError> {
        if target.len() != self.info().n_muscles() {
            return Err(ArmError::WrongLength { expected: self.info().n_muscles(), got: target.len() });
        }
        let range = self.info().pressure_range;
        let goal: Vec<f64> =
            target.iter().map(|v| if v.is_finite() { v.clamp(range[0], range[1]) } else { *v }).collect();
        // Planned from where the arm reports it is; planned again, once, from its report
        // if it turns out elsewhere on the way (a resumed run handing over to the arm).
        // Later surprises in the same move are left to the step bound, which holds from
        // every report: an arm that never reports what it was sent cannot keep a move
        // replanning forever.
        self.rebase_on_report()?;
        let mut steps = Vec::new();
        let mut replanned = false;
        'plan: loop {
            let from = self.last_sent().to_vec();
            let rebases = self.stats.rebases;
            let largest = goal.iter().zip(&from).map(|(g, f)| (g - f).abs()).fold(0.0, f64::max);
            let n = via_points(largest, self.safety().max_step);
            for k in 1..=n {
                let s = k as f64 / n as f64;
                let mut via: Vec<f64> = from.iter().zip(&goal).map(|(f, g)| f + s * (g - f)).collect();
                if k == n {
                    // Ask for what the caller asked, so a range clamp is visible in the step.
                    via = target.to_vec();
                }
                if crate::interrupt::requested() {
                    return Err(self.interrupted());
                }
                self.rebase_on_report()?;
                if self.stats.rebases != rebases && !replanned {
                    replanned = true;
                    continue 'plan;
                }
                steps.push(self.send(&via)?);
            }
            return Ok(steps);
        }
    }

    fn interrupted(&mut self) -> ArmError {
        // Nothing more goes out; the plant keeps the last command it was sent.
        let _ = self.plant.hold();
        ArmError::Interrupted
    }

    /// Bound the next step from what the arm reports holding, when that differs from the
    /// last command sent, and say so down the chain (a recording logs it, so a replay
    /// re-bases at the same command).
    fn rebase_on_report(&mut self) -> Result<(), ArmError> {
        let Some(held) = reported(self.plant.as_mut()) else { return Ok(()) };
        let same = held.iter().zip(self.last_sent()).all(|(a, b)| a.to_bits() == b.to_bits());
        if !same {
            self.safety.assume_sent(&held);
            self.stats.rebases += 1;
            self.plant.annotate(&Annotation::Rebase { reported: &held })?;
        }
        Ok(())
    }

    fn pace(&mut self) {
        if self.plant.clock() != Clock::Wall {
            return;
        }
        let period = Duration::from_secs_f64(1.0 / self.safety.config().max_rate_hz);
        if let Some(last) = self.last_wall {
            let due = last + period;
            let now = Instant::now();
            if due > now {
                std::thread::sleep(due - now);
            }
        }
        self.last_wall = Some(Instant::now());
    }
}

/// What `plant` reports holding, when it is a full, finite command (anything else says
/// nothing about where the arm is).
fn reported(plant: &mut dyn Plant) -> Option<Vec<f64>> {
    let n = plant.info().n_muscles();
    let [lo, hi] = plant.info().pressure_range;
    // A regulator may report a few kPa past its range: it holds the range's end.
    let held = plant.current_command().filter(|c| c.len() == n && c.iter().all(|v| v.is_finite()))?;
    Some(held.into_iter().map(|v| v.clamp(lo, hi)).collect())
}

/// How many equal via-points cover `distance` with steps of at most `max_step`.
fn via_points(distance: f64, max_step: f64) -> usize {
    // The small slack keeps exact multiples (0.4 / 0.2) from needing an extra step
    // because of rounding in the interpolation.
    ((distance / max_step) - 1e-9).ceil().max(1.0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn via_point_counts() {
        assert_eq!(via_points(0.0, 0.2), 1);
        assert_eq!(via_points(0.2, 0.2), 1);
        assert_eq!(via_points(0.4, 0.2), 2);
        assert_eq!(via_points(0.41, 0.2), 3);
    }
}

#[cfg(test)]
mod safety_tests {
    use std::sync::{Arc, Mutex};
    use std::time::Instant;

    use super::*;
    use crate::boundary::MuscleInfo;

    /// After this many commands, what the arm holds instead.
    type Jump = (usize, Vec<f64>);

    /// A wall-clock plant that records what reached it and can be made to fail.
    struct Fake {
        info: ArmInfo,
        sent: Arc<Mutex<Vec<Vec<f64>>>>,
        holds: Arc<Mutex<u32>>,
        fail_next: bool,
        /// What the arm reports holding (None: it reports nothing).
        held: Arc<Mutex<Option<Vec<f64>>>>,
        rebases: Arc<Mutex<Vec<Vec<f64>>>>,
        /// After this many commands, the arm holds this instead (moved by someone else).
        jump: Arc<Mutex<Option<Jump>>>,
        /// Whether it comes to hold what it is sent.
        follows: bool,
    }

    impl Plant for Fake {
        fn info(&self) -> &ArmInfo {
            &self.info
        }

        fn current_command(&mut self) -> Option<Vec<f64>> {
            self.held.lock().unwrap().clone()
        }

        fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
            if let Annotation::Rebase { reported } = annotation {
                self.rebases.lock().unwrap().push(reported.to_vec());
            }
            Ok(())
        }

        fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
            self.sent.lock().unwrap().push(command.to_vec());
            if self.follows && self.held.lock().unwrap().is_some() {
                let n = self.sent.lock().unwrap().len();
                let moved = self.jump.lock().unwrap().take_if(|j| j.0 == n).map(|j| j.1);
                *self.held.lock().unwrap() = Some(moved.unwrap_or_else(|| command.to_vec()));
            }
            if std::mem::take(&mut self.fail_next) {
                return Err(ArmError::ConnectionLost("test".into()));
            }
            Ok(Observation { t: 0.0, q: command.to_vec(), x: [0.0; 3] })
        }

        fn hold(&mut self) -> Result<(), ArmError> {
            *self.holds.lock().unwrap() += 1;
            Ok(())
        }

        fn clock(&self) -> Clock {
            Clock::Wall
        }
    }

    type Sent = Arc<Mutex<Vec<Vec<f64>>>>;

    fn two_muscles() -> ArmInfo {
        ArmInfo {
            name: "fake".into(),
            muscles: (1..=2).map(|i| MuscleInfo { name: format!("muscle_{i}"), label: String::new() }).collect(),
            pressure_range: [0.0, 0.4],
            unit: crate::boundary::MPA.into(),
            settles: false,
            command_rate_hz: 50.0,
            home: vec![0.2, 0.2],
            reach: None,
        }
    }

    fn fake(fail_next: bool) -> (Arm, Sent, Arc<Mutex<u32>>) {
        let info = two_muscles();
        let sent = Arc::new(Mutex::new(Vec::new()));
        let holds = Arc::new(Mutex::new(0));
        let plant = Fake {
            info,
            sent: sent.clone(),
            holds: holds.clone(),
            fail_next,
            held: Default::default(),
            rebases: Default::default(),
            jump: Default::default(),
            follows: true,
        };
        (Arm::new(Box::new(plant), SafetyConfig { max_step: 0.1, max_rate_hz: 50.0 }), sent, holds)
    }

    /// An arm that reports what it holds, moved behind the layer's back between commands.
    #[test]
    fn the_step_is_bounded_from_what_the_arm_reports_after_it_was_moved() {
        let info = two_muscles();
        let held = Arc::new(Mutex::new(Some(vec![0.3, 0.3])));
        let rebases = Arc::new(Mutex::new(Vec::new()));
        let sent = Arc::new(Mutex::new(Vec::new()));
        let jump = Arc::new(Mutex::new(None));
        let plant = Fake {
            info,
            sent: sent.clone(),
            holds: Default::default(),
            fail_next: false,
            held: held.clone(),
            rebases: rebases.clone(),
            jump: jump.clone(),
            follows: true,
        };
        let mut arm = Arm::new(Box::new(plant), SafetyConfig { max_step: 0.05, max_rate_hz: 1000.0 });
        // Opened where it reports it is, not at home: no re-base for that.
        assert_eq!(arm.last_sent(), &[0.3, 0.3]);
        let step = arm.forward(&[0.2, 0.2]).unwrap();
        assert_eq!(step.sent, vec![0.25, 0.25]);
        assert_eq!(arm.stats().rebases, 0);
        // Restarted at zero (deflated) behind the layer's back: the next command may
        // move 0.05 MPa from zero, not from 0.25.
        *held.lock().unwrap() = Some(vec![0.0, 0.0]);
        let step = arm.forward(&[0.25, 0.25]).unwrap();
        assert_eq!(step.sent, vec![0.05, 0.05]);
        assert_eq!(arm.stats().rebases, 1);
        assert_eq!(rebases.lock().unwrap().as_slice(), &[vec![0.0, 0.0]]);
        // A reach planned from 0.05 replans when the arm turns out elsewhere on the way:
        // moved to 0.4 after the reach's second via-point.
        *jump.lock().unwrap() = Some((sent.lock().unwrap().len() + 2, vec![0.4, 0.05]));
        let target = [0.3, 0.05];
        let steps = arm.reach(&target).unwrap();
        assert_eq!(arm.stats().rebases, 2);
        let sent = sent.lock().unwrap();
        let n = sent.len();
        // From 0.05: 0.10, 0.15; then from 0.4 (reported) down to 0.3: 0.35, 0.3.
        let firsts: Vec<f64> = sent[n - 4..].iter().map(|c| c[0]).collect();
        for (got, want) in firsts.iter().zip([0.1, 0.15, 0.35, 0.3]) {
            assert!((got - want).abs() < 1e-12, "{firsts:?}");
        }
        assert_eq!(steps.len(), 4);
        assert!(steps.last().unwrap().sent.iter().zip(target).all(|(s, t)| (s - t).abs() < 1e-12));
    }

    /// An arm that always reports the same pressures, whatever it is sent: a reach still
    /// ends, every command within the step bound of that report.
    #[test]
    fn a_reach_ends_on_an_arm_that_ignores_its_commands() {
        let (_, sent, _) = fake(false);
        let plant = Fake {
            info: two_muscles(),
            sent: sent.clone(),
            holds: Default::default(),
            fail_next: false,
            held: Arc::new(Mutex::new(Some(vec![0.2, 0.2]))),
            rebases: Default::default(),
            jump: Default::default(),
            follows: false,
        };
        let mut arm = Arm::new(Box::new(plant), SafetyConfig { max_step: 0.1, max_rate_hz: 1000.0 });
        let steps = arm.reach(&[0.4, 0.4]).unwrap();
        assert!(steps.len() <= 4, "{} steps", steps.len());
        assert!(sent.lock().unwrap().iter().flatten().all(|&p| (p - 0.2).abs() <= 0.1 + 1e-12));
    }

    #[test]
    fn a_wall_clock_arm_is_rate_limited() {
        let (mut arm, sent, _) = fake(false);
        let start = Instant::now();
        for _ in 0..4 {
            arm.forward(&[0.2, 0.2]).unwrap();
        }
        // Four commands at 50 Hz: at least three periods of 20 ms between them.
        assert!(start.elapsed().as_secs_f64() >= 0.058, "{:?}", start.elapsed());
        assert_eq!(sent.lock().unwrap().len(), 4);
    }

    #[test]
    fn nothing_unsafe_reaches_the_plant_and_failures_hold() {
        let (mut arm, sent, holds) = fake(true);
        assert!(matches!(arm.forward(&[0.2, 0.2]), Err(ArmError::ConnectionLost(_))));
        assert_eq!(*holds.lock().unwrap(), 1, "a failed command makes the plant hold");
        assert!(arm.forward(&[f64::NAN, 0.2]).is_err());
        arm.forward(&[0.9, -0.5]).unwrap();
        for c in sent.lock().unwrap().iter() {
            assert!(c.iter().all(|v| (0.0..=0.4).contains(v)));
        }
        // NaN was refused before the plant; the wild command arrived clamped and step-bounded.
        let sent = sent.lock().unwrap();
        assert_eq!(sent.len(), 2);
        assert!((sent[1][0] - 0.3).abs() < 1e-12 && (sent[1][1] - 0.1).abs() < 1e-12, "{:?}", sent[1]);
        assert_eq!(arm.stats().failures, 1);
    }
}
