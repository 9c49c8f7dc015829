//! `babble compare`: methods (the runs of studies of different pipelines, say the
//! paper's and the active learner's) judged on one ground truth of the simulated arm's
//! task space, at the robot commands each spent (docs/active.md).
//!
//! - **Ground truth.** A method-free exploration of the arm ([`crate::truth`]): the one
//!   `--truth DIR` names (built by `babble truth`), else one built in place from
//!   `reaches`. No compared run's hand positions enter it, so adding or removing a
//!   method changes no other method's numbers. Every error is also reported on the
//!   truth's interior (points whose six grid neighbours are all in it).
//! - **Curves.** Each run's model is rebuilt from its stored samples (the local linear
//!   map learns only from (x, q, w), so replaying them gives the stored model bit for
//!   bit, which is checked), every `every` samples, and reaches the truth with the
//!   feedback controller of eq. 8 on a fresh simulated arm seeded by (compare seed,
//!   run seed, checkpoint): every method meets the same arms.
//! - **Cost.** Robot commands: goal-space's random postures with their via-points plus
//!   the learning samples' commands. Evaluations are not counted for either method.
//! - **Sets.** Each run's goal-space/goals, outlier-cut X_S and S (the union of its
//!   model's prototype spheres on the truth's grid: what the model reaches at all)
//!   against the truth, cell by cell (a goal's cell is the grid point nearest to it).

use babble_schemas::summaries::{ActiveGoalBabbling, GmmEvaluate, GoalBabbling, MotorBabbling, Summary};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use babble_model::{Evaluation, Feedback, Llm, load_model};
use babble_rundir::{MANIFEST, RunDir};
use babble_runner::ArmSpec;
use babble_schemas::compare::{CURVES, RUNS, SETS, curves, runs, sets};
use babble_schemas::goal_babbling::{MODEL, SAMPLES, samples};
use babble_schemas::goal_space::{GOALS, HOME, POSTURES, goals, home, postures};
use babble_schemas::outlier_cut::{XS, xs};
use babble_schemas::{Origin, Table, TableSchema, read_table};
use rayon::prelude::*;
use serde::Serialize;

use crate::StudyError;
use crate::stats::quantile;
use crate::truth::{Cell, Truth, TruthRequest, cell, cells_near, position};

mod load;
mod merge;
mod output;

use load::{Run, load_run, run_dirs, run_error};
pub use merge::merge;
pub use output::{Part, commands_to, summary};

/// What to compare and how.
#[derive(Debug, Clone, Serialize)]
pub struct CompareRequest {
    /// (label, directory): a run, a study (its `runs/*/*/`) or a directory of runs.
    pub methods: Vec<(String, PathBuf)>,
    /// The ground truth's directory (`babble truth --out DIR`); None: one built in
    /// place from `reaches` on the runs' arm.
    pub truth: Option<PathBuf>,
    /// Reaches of the truth built in place.
    pub reaches: u64,
    /// Evaluate every this many samples.
    pub every: usize,
    /// Seed of the evaluation arms (and of a truth built in place).
    pub seed: u64,
    /// Feedback controller of the evaluation (the paper's α = 0.05, T = 30).
    pub gain: f64,
    pub steps: usize,
    /// The comparisons a merged one was made of ([`merge`]); empty for one compared
    /// from its runs. Not part of the tables' settings: a merge's tables are those of
    /// comparing all its runs at once.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub merged: Vec<PathBuf>,
}

impl CompareRequest {
    pub fn new(methods: Vec<(String, PathBuf)>) -> Self {
        CompareRequest {
            methods,
            truth: None,
            reaches: 200_000,
            every: 500,
            seed: 2026,
            gain: 0.05,
            steps: 30,
            merged: Vec::new(),
        }
    }
}

/// Precision, recall and F1 of `set` against the truth's cells.
fn judge(set: &[[f64; 3]], truth: &BTreeSet<Cell>, spacing: f64) -> (f64, f64, f64) {
    let cells: Vec<Cell> = set.iter().map(|p| cell(*p, spacing)).collect();
    let hits = cells.iter().filter(|c| truth.contains(*c)).count();
    let recalled = cells.iter().filter(|c| truth.contains(*c)).collect::<BTreeSet<_>>().len();
    let precision = if set.is_empty() { 0.0 } else { hits as f64 / set.len() as f64 };
    let recall = if truth.is_empty() { 0.0 } else { recalled as f64 / truth.len() as f64 };
    let f1 = if precision + recall > 0.0 { 2.0 * precision * recall / (precision + recall) } else { 0.0 };
    (precision, recall, f1)
}

/// One point of a run's curve.
#[derive(Debug, Clone, Serialize)]
pub struct CurvePoint {
    pub samples: usize,
    pub commands: u64,
    pub mean_m: f64,
    pub median_m: f64,
    /// Mean over the truth's interior points.
    pub interior_mean_m: f64,
}

/// One goal set of a run against the truth.
#[derive(Debug, Clone, Serialize)]
pub struct SetScore {
    pub set: String,
    pub goals: usize,
    pub precision: f64,
    pub recall: f64,
    pub f1: f64,
}

/// One run's results.
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    pub method: String,
    pub seed: u64,
    pub curve: Vec<CurvePoint>,
    pub sets: Vec<SetScore>,
    /// (goals with the paper's Fig. 7 result, goals compared); (0, 0) without gmm-evaluate.
    pub fig7: (u32, u32),
    /// Seconds per command of the run's arm.
    pub period: f64,
    /// SHA-256 of the run's samples table.
    pub samples_hash: String,
}

impl RunResult {
    pub fn last(&self) -> &CurvePoint {
        self.curve.last().expect("a curve has its checkpoint 0")
    }
}

/// What a comparison found: the truth and every run's results.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub request: CompareRequest,
    pub truth: Truth,
    pub runs: Vec<RunResult>,
}

/// Sort runs by method, in the order given, then by seed: not by where they are stored
/// (a study's `runs/base/10` sorts before `runs/base/2`), so a comparison's rows are the
/// same however its runs were stored or split into parts ([`merge`]). Stable: runs of
/// one method and seed keep their order.
fn in_order<T>(runs: &mut [T], labels: &[String], key: impl Fn(&T) -> (&String, u64)) {
    runs.sort_by_key(|r| {
        let (method, seed) = key(r);
        (labels.iter().position(|l| l == method).unwrap_or(labels.len()), seed)
    });
}

/// Rebuild `run`'s model at every checkpoint (0, every, 2·every, …, the last sample).
fn snapshots(run: &Run, every: usize) -> Result<Vec<(usize, u64, Llm)>, StudyError> {
    let mut model = Llm::new(run.stored.params, run.x_home, &run.q_home);
    let mut commands = run.before;
    let mut out = vec![(0, commands, model.clone())];
    for (i, (x, q, w, c)) in run.samples.iter().enumerate() {
        model.learn(*x, q, *w);
        commands += u64::from(*c);
        let t = i + 1;
        if t % every == 0 || t == run.samples.len() {
            out.push((t, commands, model.clone()));
        }
    }
    if out.last().map(|s| &s.2) != Some(&run.stored) {
        return Err(run_error(
            &run.dir,
            "replaying the stored samples does not give the stored model (tables of another version?)",
        ));
    }
    Ok(out)
}

pub fn compare(request: &CompareRequest, progress: bool) -> Result<Comparison, StudyError> {
    if request.every == 0 {
        return Err(StudyError::Request("--every must be at least 1 sample".into()));
    }
    let mut runs = Vec::new();
    for (label, dir) in &request.methods {
        for (d, seed) in run_dirs(dir)? {
            runs.push(load_run(label, &d, seed)?);
        }
    }
    let labels: Vec<String> = request.methods.iter().map(|(l, _)| l.clone()).collect();
    in_order(&mut runs, &labels, |r| (&r.method, r.seed));
    let arms: BTreeSet<&str> = runs.iter().map(|r| r.arm.as_str()).collect();
    if arms.len() != 1 {
        return Err(StudyError::Request(format!(
            "the runs use different arms ({}); one ground truth needs one arm",
            arms.into_iter().collect::<Vec<_>>().join(", ")
        )));
    }
    let arm = runs[0].arm.clone();
    let truth = match (&request.truth, arm.strip_prefix("sim:")) {
        (Some(dir), _) => Truth::load(dir)?,
        (None, Some(preset)) => {
            let mut t = TruthRequest::new(preset, request.reaches);
            t.seed = request.seed;
            crate::truth::build(&t, progress)?
        }
        // Only a built-in preset's truth can be built from the runs' label; another arm's
        // comes from its pipeline's [arm].
        (None, None) => {
            return Err(StudyError::Request(format!(
                "the runs learned on `{arm}`: build its truth with `babble truth --pipeline PIPELINE --out DIR` (the \
                 pipeline they ran) and give it as --truth DIR"
            )));
        }
    };
    if truth.request.arm_label() != arm {
        let hint = match arm.strip_prefix("sim:") {
            Some(preset) => format!("babble truth --preset {preset}"),
            None => "babble truth --pipeline PIPELINE (the pipeline the runs ran)".into(),
        };
        return Err(StudyError::Request(format!(
            "the truth is of the `{}` arm, the runs of `{arm}`; build one with `{hint}`",
            truth.request.arm_label()
        )));
    }
    if truth.points.is_empty() {
        return Err(StudyError::Request("the ground truth holds no point; explore with more reaches".into()));
    }
    let s = truth.request.spacing;
    let truth_cells = truth.cells();
    // S: the union of each model's prototype spheres on the truth's grid, what the
    // model reaches at all (the paper's S, before it is cut with X_C).
    for r in &mut runs {
        let mut cells = BTreeSet::new();
        for c in &r.stored.centres {
            cells_near(*c, s, r.stored.params.radius, |g| {
                cells.insert(g);
            });
        }
        let points: Vec<[f64; 3]> = cells.iter().map(|c| position(*c, s)).collect();
        if let Some(set) = r.sets.iter_mut().find(|(name, _)| *name == "S") {
            set.1 = points;
        }
    }
    let goals: Vec<(u32, [f64; 3])> = truth.points.iter().enumerate().map(|(i, p)| (i as u32, *p)).collect();
    let interior = &truth.interior;
    let snaps: Vec<Vec<(usize, u64, Llm)>> =
        runs.par_iter().map(|r| snapshots(r, request.every)).collect::<Result<_, _>>()?;
    let jobs: Vec<(usize, usize)> =
        snaps.iter().enumerate().flat_map(|(r, v)| (0..v.len()).map(move |k| (r, k))).collect();
    let bar = if progress { indicatif::ProgressBar::new(jobs.len() as u64) } else { indicatif::ProgressBar::hidden() };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix:>14} [{bar:32}] {pos}/{len} evaluations · {per_sec} · ETA {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar.set_prefix("compare");
    let feedback = Feedback { gain: request.gain, steps: request.steps, max_shift: f64::INFINITY };
    let evaluated: Vec<Result<CurvePoint, StudyError>> = jobs
        .par_iter()
        .map(|&(r, k)| {
            let (t, commands, model) = &snaps[r][k];
            let spec = truth.request.spec();
            let seed =
                babble_seeds::derive(request.seed, &["evaluate".into(), runs[r].seed.into(), (*t as u64).into()]);
            let mut arm = spec.open(seed).map_err(|e| StudyError::Run(e.to_string()))?;
            let errors = Evaluation::default()
                .run(&mut arm, model, *t, "truth", &goals, Some(feedback))
                .map_err(|e| StudyError::Run(e.to_string()))?;
            bar.inc(1);
            let inside: Vec<f64> = errors.iter().zip(interior).filter(|(_, b)| **b).map(|(e, _)| *e).collect();
            Ok(CurvePoint {
                samples: *t,
                commands: *commands,
                mean_m: babble_model::errors::mean(&errors),
                median_m: babble_model::errors::median(&errors),
                interior_mean_m: babble_model::errors::mean(&inside),
            })
        })
        .collect();
    bar.finish_and_clear();
    let mut curves: BTreeMap<usize, Vec<CurvePoint>> = BTreeMap::new();
    for (&(r, _), point) in jobs.iter().zip(evaluated) {
        curves.entry(r).or_default().push(point?);
    }
    let results = runs
        .iter()
        .enumerate()
        .map(|(i, r)| RunResult {
            method: r.method.clone(),
            seed: r.seed,
            curve: curves.remove(&i).unwrap_or_default(),
            sets: r
                .sets
                .iter()
                .map(|(name, set)| {
                    let (p, rc, f1) = judge(set, &truth_cells, s);
                    SetScore { set: name.to_string(), goals: set.len(), precision: p, recall: rc, f1 }
                })
                .collect(),
            fig7: r.fig7,
            period: r.period,
            samples_hash: r.samples_hash.clone(),
        })
        .collect();
    Ok(Comparison { request: request.clone(), truth, runs: results })
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crossing_is_interpolated_between_checkpoints() {
        let point = |commands: u64, mean_m: f64| CurvePoint {
            samples: 0,
            commands,
            mean_m,
            median_m: mean_m,
            interior_mean_m: mean_m,
        };
        let run = RunResult {
            method: "m".into(),
            seed: 1,
            curve: vec![point(0, 0.10), point(1000, 0.06), point(2000, 0.04), point(3000, 0.05)],
            sets: Vec::new(),
            fig7: (0, 0),
            period: 0.2,
            samples_hash: String::new(),
        };
        let at = |target: f64| commands_to(&run, target, Part::All);
        let near = |v: Option<f64>, want: f64| v.is_some_and(|v| (v - want).abs() < 1e-9);
        assert_eq!(at(0.10), Some(0.0));
        assert!(near(at(0.08), 500.0), "{:?}", at(0.08));
        assert!(near(at(0.05), 1500.0), "{:?}", at(0.05));
        assert!(near(at(0.04), 2000.0), "{:?}", at(0.04));
        assert_eq!(at(0.03), None);
    }

    #[test]
    fn sets_are_judged_cell_by_cell() {
        let truth: BTreeSet<Cell> = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]].into_iter().collect();
        // Two goals in true cells (one off-grid by a centimetre), one outside.
        let set = [[0.0, 0.0, 0.0], [0.04, 0.0, 0.0], [0.3, 0.0, 0.0]];
        let (p, r, f1) = judge(&set, &truth, 0.03);
        assert!((p - 2.0 / 3.0).abs() < 1e-12 && (r - 0.5).abs() < 1e-12);
        assert!((f1 - 2.0 * p * r / (p + r)).abs() < 1e-12);
        assert_eq!(judge(&[], &truth, 0.03), (0.0, 0.0, 0.0));
    }
}
