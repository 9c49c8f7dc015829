//! The view of a live stage: what an operator watches in rviz or Foxglove while the
//! arm moves, and what a recording shows afterwards — the same annotations in both.
//!
//! [`View`] sits in a stage's plant chain above the recorder and turns arm traffic and
//! the stage's hints into annotations: the cloud of reached positions (one point per
//! 1 cm voxel, sent in chunks), the current goal and target, the stage's progress and
//! its mean error. Everything is paced by the arm's own command count, never by the
//! wall clock, so a log holds the same messages run after run, replayed or resumed.

use std::collections::HashSet;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use babble_arm::{Annotation, ArmError, Observation, Plant, ProgressReport};

/// Markers (goal, target, cloud) go out at most every this many commands (1 s at the
/// paper's 5 Hz: rviz stays smooth), and at once when the goal changes.
pub const MARKERS_EVERY: u64 = 5;
/// A progress report every this many commands (2 s at 5 Hz).
pub const PROGRESS_EVERY: u64 = 10;
/// Edge of the voxels the reached-position cloud keeps one point of (m).
pub const CLOUD_VOXEL: f64 = 0.01;
/// Points per cloud chunk: each chunk is one marker, re-sent while it grows, then kept.
/// Small enough that re-sending the growing chunk costs little (6 kB), large enough
/// that a whole paper run's cloud is a few dozen markers for rviz.
pub const CLOUD_CHUNK: usize = 250;

/// Namespaces of the markers the view draws.
pub const GOAL_NS: &str = "focus/goal";
pub const TARGET_NS: &str = "focus/target";
pub const CLOUD_NS: &str = "reached";

/// A stage's progress, shared by its progress bar (steps, error) and its arms (commands).
#[derive(Debug)]
pub struct StageStatus {
    commands: AtomicU64,
    period_ns: AtomicU64,
    done: AtomicU64,
    total: AtomicU64,
    /// f64 bits of the mean error; NaN: none reported.
    error_bits: AtomicU64,
    unit: Mutex<String>,
}

impl Default for StageStatus {
    fn default() -> Self {
        StageStatus {
            commands: AtomicU64::new(0),
            period_ns: AtomicU64::new(0),
            done: AtomicU64::new(0),
            total: AtomicU64::new(0),
            error_bits: AtomicU64::new(f64::NAN.to_bits()),
            unit: Mutex::new(String::new()),
        }
    }
}

impl StageStatus {
    pub fn new() -> Self {
        Self::default()
    }

    /// Commands the stage's arms have answered.
    pub fn commands(&self) -> u64 {
        self.commands.load(Ordering::Relaxed)
    }

    pub fn count_command(&self) {
        self.commands.fetch_add(1, Ordering::Relaxed);
    }

    /// Seconds per command (0 before an arm is opened).
    pub fn period(&self) -> f64 {
        self.period_ns.load(Ordering::Relaxed) as f64 * 1e-9
    }

    pub fn set_period(&self, seconds: f64) {
        self.period_ns.store(babble_arm::nanos(seconds), Ordering::Relaxed);
    }

    /// A new count of `total` `unit`s starts (a stage's progress bar).
    pub fn start(&self, total: u64, unit: &str) {
        *self.unit.lock().expect("no panics under the lock") = unit.to_string();
        self.done.store(0, Ordering::Relaxed);
        self.total.store(total, Ordering::Relaxed);
    }

    pub fn advance(&self, n: u64) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }

    pub fn set_error(&self, mean_m: f64) {
        self.error_bits.store(mean_m.to_bits(), Ordering::Relaxed);
    }

    pub fn error(&self) -> Option<f64> {
        Some(f64::from_bits(self.error_bits.load(Ordering::Relaxed))).filter(|e| e.is_finite())
    }

    /// The report as of now; None before the stage started counting.
    pub fn report(&self, stage: &str) -> Option<ProgressReport> {
        let total = self.total.load(Ordering::Relaxed);
        (total > 0).then(|| {
            let unit = self.unit.lock().expect("no panics under the lock").clone();
            let done = self.done.load(Ordering::Relaxed);
            ProgressReport::new(stage, done, total, &unit, self.commands(), self.period(), self.error())
        })
    }
}

/// The view plant (see the module doc). `status` is given for the stage's own arm only:
/// its progress is the stage's, which parallel streams would report out of order.
pub struct View {
    inner: Box<dyn Plant>,
    stage: String,
    status: Option<Arc<StageStatus>>,
    commands: u64,
    voxels: HashSet<[i64; 3]>,
    chunk_id: u32,
    chunk: Vec<[f64; 3]>,
    chunk_sent: usize,
    focus: Option<([f64; 3], [f64; 3])>,
    focus_sent: Option<([f64; 3], [f64; 3])>,
    error_sent: Option<f64>,
    last_progress: Option<ProgressReport>,
}

const GOAL_RGBA: [f32; 4] = [0.9, 0.1, 0.1, 0.9];
const TARGET_RGBA: [f32; 4] = [1.0, 0.85, 0.0, 0.9];
const CLOUD_RGBA: [f32; 4] = [0.55, 0.55, 0.6, 0.7];

impl View {
    pub fn new(inner: Box<dyn Plant>, stage: &str, status: Option<Arc<StageStatus>>) -> Self {
        View {
            inner,
            stage: stage.into(),
            status,
            commands: 0,
            voxels: HashSet::new(),
            chunk_id: 0,
            chunk: Vec::new(),
            chunk_sent: 0,
            focus: None,
            focus_sent: None,
            error_sent: None,
            last_progress: None,
        }
    }

    fn reached(&mut self, x: [f64; 3]) {
        if x.iter().any(|v| !v.is_finite()) {
            return;
        }
        let voxel = x.map(|v| (v / CLOUD_VOXEL).floor() as i64);
        if self.voxels.insert(voxel) {
            self.chunk.push(x);
        }
    }

    /// The goal, target and cloud chunk, where they changed since they were last sent.
    fn send_markers(&mut self) -> Result<(), ArmError> {
        if let Some(focus @ (goal, target)) = self.focus
            && self.focus_sent != Some(focus)
        {
            if self.focus_sent.map(|f| f.0) != Some(goal) {
                self.inner.annotate(&Annotation::Spheres {
                    ns: GOAL_NS,
                    centres: &[goal],
                    radii: &[0.02],
                    rgba: GOAL_RGBA,
                })?;
            }
            self.inner.annotate(&Annotation::Spheres {
                ns: TARGET_NS,
                centres: &[target],
                radii: &[0.012],
                rgba: TARGET_RGBA,
            })?;
            self.focus_sent = Some(focus);
        }
        if self.chunk.len() > self.chunk_sent {
            self.inner.annotate(&Annotation::Points {
                ns: CLOUD_NS,
                id: self.chunk_id,
                points: &self.chunk,
                size: 0.006,
                rgba: CLOUD_RGBA,
            })?;
            self.chunk_sent = self.chunk.len();
        }
        if self.chunk.len() >= CLOUD_CHUNK {
            self.chunk_id += 1;
            self.chunk.clear();
            self.chunk_sent = 0;
        }
        Ok(())
    }

    fn send_progress(&mut self) -> Result<(), ArmError> {
        let Some(status) = &self.status else { return Ok(()) };
        let error = status.error();
        if let Some(report) = status.report(&self.stage)
            && self.last_progress.as_ref() != Some(&report)
        {
            self.inner.annotate(&Annotation::Progress(&report))?;
            self.last_progress = Some(report);
        }
        if let Some(e) = error
            && self.error_sent != Some(e)
        {
            self.inner.annotate(&Annotation::Metric { name: babble_arm::annotation::metric::ERROR, value: e })?;
            self.error_sent = Some(e);
        }
        Ok(())
    }

    fn goal_changed(&self) -> bool {
        matches!((self.focus, self.focus_sent), (Some(f), s) if s.map(|s| s.0) != Some(f.0))
    }
}

impl babble_arm::PlantLayer for View {
    fn inner(&self) -> &dyn Plant {
        &*self.inner
    }

    fn inner_mut(&mut self) -> &mut dyn Plant {
        &mut *self.inner
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        let o = self.inner.apply(command)?;
        self.commands += 1;
        self.reached(o.x);
        if self.commands.is_multiple_of(MARKERS_EVERY) || self.goal_changed() || self.chunk.len() >= CLOUD_CHUNK {
            self.send_markers()?;
        }
        if self.commands.is_multiple_of(PROGRESS_EVERY) {
            self.send_progress()?;
        }
        Ok(o)
    }

    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        match annotation {
            Annotation::Focus { goal, target } => {
                self.focus = Some((*goal, *target));
                Ok(())
            }
            other => self.inner.annotate(other),
        }
    }
}

impl Drop for View {
    /// The stage is done with the arm: what it reached last and where it ended.
    fn drop(&mut self) {
        let _ = self.send_markers();
        let _ = self.send_progress();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::ArmInfo;
    use std::sync::Mutex as StdMutex;

    /// A plant that reports every annotation it is given, walking the hand along x.
    struct Probe {
        info: ArmInfo,
        t: f64,
        seen: Arc<StdMutex<Vec<String>>>,
    }

    impl Plant for Probe {
        fn info(&self) -> &ArmInfo {
            &self.info
        }

        fn apply(&mut self, _: &[f64]) -> Result<Observation, ArmError> {
            self.t += 1.0;
            Ok(Observation { t: self.t, q: vec![0.0], x: [0.004 * self.t + 0.001, 0.0, 0.0] })
        }

        fn annotate(&mut self, a: &Annotation) -> Result<(), ArmError> {
            let s = match a {
                Annotation::Spheres { ns, centres, .. } => format!("{ns} {:?}", centres[0]),
                Annotation::Points { ns, id, points, .. } => format!("{ns}/{id} {}", points.len()),
                Annotation::Progress(r) => format!("progress {}", r.line()),
                Annotation::Metric { name, value } => format!("{name} {value}"),
                other => format!("{other:?}"),
            };
            self.seen.lock().unwrap().push(s);
            Ok(())
        }
    }

    fn probe() -> (Probe, Arc<StdMutex<Vec<String>>>) {
        let seen = Arc::new(StdMutex::new(Vec::new()));
        let info = ArmInfo {
            name: "probe".into(),
            muscles: vec![],
            pressure_range: [0.0, 0.4],
            unit: babble_arm::MPA.into(),
            settles: false,
            command_rate_hz: 5.0,
            home: vec![0.0],
            reach: None,
        };
        (Probe { info, t: 0.0, seen: seen.clone() }, seen)
    }

    #[test]
    fn markers_are_paced_by_commands_and_the_cloud_keeps_one_point_per_voxel() {
        let (p, seen) = probe();
        let status = Arc::new(StageStatus::new());
        status.set_period(0.2);
        let mut view = View::new(Box::new(p), "goal-babbling", Some(status.clone()));
        view.annotate(&Annotation::Focus { goal: [1.0, 0.0, 0.0], target: [0.5, 0.0, 0.0] }).unwrap();
        status.start(20, "samples");
        for _ in 0..10 {
            // The runner counts a command below the view, the step above it.
            status.count_command();
            view.apply(&[0.0]).unwrap();
            status.advance(1);
        }
        status.set_error(0.03);
        // A new goal goes out with the next command, not at the next multiple of 5.
        view.annotate(&Annotation::Focus { goal: [2.0, 0.0, 0.0], target: [1.5, 0.0, 0.0] }).unwrap();
        status.count_command();
        view.apply(&[0.0]).unwrap();
        let got = seen.lock().unwrap().clone();
        assert_eq!(
            got,
            [
                // The goal changed at the first command (none was sent yet).
                "focus/goal [1.0, 0.0, 0.0]",
                "focus/target [0.5, 0.0, 0.0]",
                "reached/0 1",
                // 4 mm steps from 5 mm, 1 cm voxels: commands 1…5 reach 3 voxels, 1…10 five.
                "reached/0 3",
                "reached/0 5",
                "progress 9/20 samples · robot 0:00:02 · 0:00:02 left",
                "focus/goal [2.0, 0.0, 0.0]",
                "focus/target [1.5, 0.0, 0.0]",
            ]
        );
        drop(view);
        let got = seen.lock().unwrap().clone();
        assert_eq!(got[8..], ["progress 10/20 samples · robot 0:00:02 · 0:00:02 left · error 3.00 cm", "error 0.03"]);
    }

    #[test]
    fn a_stream_arm_reports_no_progress() {
        let (p, seen) = probe();
        let status = Arc::new(StageStatus::new());
        status.start(5, "goals");
        let mut view = View::new(Box::new(p), "cma-babbling", None);
        for _ in 0..PROGRESS_EVERY * 2 {
            view.apply(&[0.0]).unwrap();
        }
        drop(view);
        assert!(seen.lock().unwrap().iter().all(|s| s.starts_with("reached/")));
    }

    #[test]
    fn a_full_chunk_is_kept_and_the_next_one_starts() {
        let (p, seen) = probe();
        let mut view = View::new(Box::new(p), "s", None);
        // 0.004 m per command from 5 mm: 2600 commands reach 1041 voxels.
        for _ in 0..2600 {
            view.apply(&[0.0]).unwrap();
        }
        let got = seen.lock().unwrap().clone();
        for id in 0..1041 / CLOUD_CHUNK {
            assert!(got.contains(&format!("reached/{id} {CLOUD_CHUNK}")), "{:?}", &got[got.len() - 5..]);
        }
        assert!(got.last().unwrap().starts_with(&format!("reached/{} ", 1041 / CLOUD_CHUNK)));
    }
}
