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

use babble_arm::SafetyConfig;
use babble_model::{Evaluation, Feedback, Llm, load_model};
use babble_rundir::{RunDir, check_run};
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
}

impl CompareRequest {
    pub fn new(methods: Vec<(String, PathBuf)>) -> Self {
        CompareRequest { methods, truth: None, reaches: 200_000, every: 500, seed: 2026, gain: 0.05, steps: 30 }
    }
}

/// One run, as far as the comparison needs it.
struct Run {
    method: String,
    seed: u64,
    dir: PathBuf,
    preset: String,
    period: f64,
    /// SHA-256 of its samples table, for the comparison's provenance.
    samples_hash: String,
    x_home: [f64; 3],
    q_home: Vec<f64>,
    stored: Llm,
    /// (x, q, w, commands) of every learning sample, in order.
    samples: Vec<([f64; 3], Vec<f64>, f64, u32)>,
    /// Commands spent before learning (goal-space's postures).
    before: u64,
    sets: Vec<(&'static str, Vec<[f64; 3]>)>,
    fig7: (u32, u32),
}

fn run_error(dir: &Path, message: impl std::fmt::Display) -> StudyError {
    StudyError::Run(format!("{}: {message}", dir.display()))
}

fn table(dir: &Path, schema: &'static TableSchema) -> Result<Option<Table>, StudyError> {
    match RunDir::new(dir).find_table(schema) {
        None => Ok(None),
        Some(p) => read_table(&p, schema).map(|(t, _)| Some(t)).map_err(|e| StudyError::Run(e.to_string())),
    }
}

fn need(dir: &Path, schema: &'static TableSchema) -> Result<Table, StudyError> {
    table(dir, schema)?.ok_or_else(|| {
        run_error(dir, format!("no `{}` table; compare needs runs of a goal-babbling pipeline", schema.id()))
    })
}

/// The run directories of `dir` with their pipeline seeds: itself when it is a run; a
/// study's runs (from its plan, so a run that stopped after learning, say on an empty
/// task space, still counts); a study's variant directory (its planned runs); else the
/// runs directly in it.
fn run_dirs(dir: &Path) -> Result<Vec<(PathBuf, Option<u64>)>, StudyError> {
    if RunDir::new(dir).has_manifest() {
        return Ok(vec![(dir.to_path_buf(), None)]);
    }
    let learned = |p: &Path| RunDir::new(p).find_table(&SAMPLES).is_some();
    let mut found = Vec::new();
    let study = [dir.to_path_buf(), dir.join("../..")].into_iter().find(|d| crate::plan::Plan::path(d).exists());
    if let Some(study) = study {
        let plan = crate::plan::Plan::load(&study)?;
        let variants = plan.variants();
        if dir.join("runs").is_dir() && variants.len() > 1 {
            // One label, one method: pooling variants would mix methods.
            let dirs: Vec<String> =
                variants.iter().map(|v| format!("{}/runs/{}", dir.display(), crate::plan::dir_name(v))).collect();
            return Err(StudyError::Request(format!(
                "{}: a study of {} variants; give each as its own LABEL=DIR: {}",
                dir.display(),
                variants.len(),
                dirs.join(", ")
            )));
        }
        let inside = dir.canonicalize().ok();
        for run in &plan.runs {
            let p = study.join(&run.dir);
            let under = inside.as_ref().is_none_or(|d| p.canonicalize().is_ok_and(|c| c.starts_with(d)));
            if under && learned(&p) {
                found.push((p, Some(run.seed)));
            }
        }
    } else {
        let io = |e: std::io::Error| StudyError::Io { path: dir.display().to_string(), message: e.to_string() };
        for run in std::fs::read_dir(dir).map_err(io)? {
            let p = run.map_err(io)?.path();
            if RunDir::new(&p).has_manifest() {
                found.push((p, None));
            }
        }
    }
    found.sort();
    if found.is_empty() {
        return Err(StudyError::Request(format!(
            "{}: neither a run (no manifest.json) nor a study or a directory of runs with learned samples",
            dir.display()
        )));
    }
    Ok(found)
}

fn load_run(method: &str, dir: &Path, planned_seed: Option<u64>) -> Result<Run, StudyError> {
    // Judged on what the run measured: the learner's tables and a Fig. 7 result are
    // used only from stages whose records can be trusted (sealed, not stale).
    let run = RunDir::new(dir);
    let check = check_run(dir);
    // A run that stopped after learning has no manifest: its seed is the plan's, and it
    // has no Fig. 7 result.
    let manifest = run.manifest().map_err(|e| run_error(dir, e))?;
    let seed = manifest
        .as_ref()
        .map(|m| m.seed)
        .or(planned_seed)
        .ok_or_else(|| run_error(dir, "no manifest.json, and no study plan gives its seed"))?;
    let samples_path = run.find_table(&SAMPLES).ok_or_else(|| run_error(dir, "no goal-babbling/samples table"))?;
    let learner = run.instance_of(&SAMPLES);
    if let Some(why) = learner.as_ref().and_then(|l| check.problems.get(l)) {
        return Err(run_error(dir, format!("its learner's result cannot be trusted: {why}")));
    }
    let (s, provenance) = read_table(&samples_path, &SAMPLES)?;
    let arm = provenance.arm;
    let preset = arm.strip_prefix("sim:").ok_or_else(|| {
        run_error(
            dir,
            format!("learned on `{arm}`; compare judges runs of the simulated arm (its ground truth is the sim's)"),
        )
    })?;
    // A run that stopped before gmm-evaluate (say on an empty task space) has no
    // Fig. 7 result: (0, 0), left out of the Fig. 7 medians and pairs.
    let fig7 = manifest
        .iter()
        .flat_map(|m| &m.stages)
        .find(|s| s.kind == GmmEvaluate::KIND && check.trusted.contains_key(&s.stage))
        .and_then(|s| GmmEvaluate::from_json(&s.summary))
        .map(|e| (e.goals_with_paper_result as u32, e.goals_compared as u32))
        .unwrap_or((0, 0));
    // The learner's own record says its command period: robot time over commands.
    let learned = learner.as_deref().and_then(|l| run.record(l).ok()).map(|r| r.summary).unwrap_or_default();
    let time_and_commands = GoalBabbling::from_json(&learned)
        .map(|s| (s.robot_time_s, s.commands))
        .or_else(|| ActiveGoalBabbling::from_json(&learned).map(|s| (s.robot_time_s, s.commands)))
        .or_else(|| MotorBabbling::from_json(&learned).map(|s| (s.robot_time_s, s.commands)));
    let period = match time_and_commands {
        Some((t, n)) if n > 0 && t > 0.0 => t / n as f64,
        _ => 1.0 / ArmSpec::default().safety.max_rate_hz,
    };
    let samples_hash = babble_schemas::file_hash(&samples_path)?;

    let xs_ = s.points(samples::X, samples::Y, samples::Z)?;
    let q = s.get(samples::Q)?;
    let (w, commands) = (s.get(samples::W)?, s.get(samples::COMMANDS)?);
    let samples: Vec<_> = (0..s.rows()).map(|i| (xs_[i], q.row(i).to_vec(), w[i], commands[i])).collect();
    let h = need(dir, &HOME)?;
    let x_home = *h.points(home::X, home::Y, home::Z)?.first().ok_or_else(|| run_error(dir, "empty home table"))?;
    let q_home = h.get(home::Q_HOME)?.row(0).to_vec();
    let stored = load_model(&need(dir, &MODEL)?).map_err(|e| run_error(dir, e))?;
    let mut before = 0u64;
    if let Some(p) = table(dir, &POSTURES)? {
        before = p.get(postures::COMMANDS)?.iter().map(|&c| u64::from(c)).sum();
    }
    let mut sets = Vec::new();
    if let Some(g) = table(dir, &GOALS)? {
        sets.push(("goals", g.points(goals::X, goals::Y, goals::Z)?));
    }
    if let Some(x) = table(dir, &XS)? {
        sets.push(("X_S", x.points(xs::X, xs::Y, xs::Z)?));
    }
    sets.push(("S", Vec::new()));
    Ok(Run {
        method: method.to_string(),
        seed,
        dir: dir.to_path_buf(),
        preset: preset.to_string(),
        period,
        samples_hash,
        x_home,
        q_home,
        stored,
        samples,
        before,
        sets,
        fig7,
    })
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
    let presets: BTreeSet<&str> = runs.iter().map(|r| r.preset.as_str()).collect();
    if presets.len() != 1 {
        return Err(StudyError::Request(format!(
            "the runs use different simulated arms ({}); one ground truth needs one arm",
            presets.into_iter().collect::<Vec<_>>().join(", ")
        )));
    }
    let preset = runs[0].preset.clone();
    let truth = match &request.truth {
        Some(dir) => Truth::load(dir)?,
        None => {
            let mut t = TruthRequest::new(&preset, request.reaches);
            t.seed = request.seed;
            crate::truth::build(&t, progress)?
        }
    };
    if truth.request.preset != preset {
        return Err(StudyError::Request(format!(
            "the truth is of the `{}` arm, the runs of `{preset}`; build one with `babble truth --preset {preset}`",
            truth.request.preset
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
            let spec = ArmSpec { preset: preset.clone(), safety: SafetyConfig::default(), ..ArmSpec::default() };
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

impl Comparison {
    /// The tables: the truth's `points` (a copy, so the comparison stands alone),
    /// `curves`, `sets` and `runs`.
    pub fn tables(&self) -> Result<Vec<Table>, StudyError> {
        let schema = |e: babble_schemas::SchemaError| StudyError::Run(e.to_string());
        let goals = self.truth.points.len() as u32;
        let points: Vec<(&RunResult, &CurvePoint)> =
            self.runs.iter().flat_map(|r| r.curve.iter().map(move |c| (r, c))).collect();
        let curves = Table::new(
            &CURVES,
            0,
            vec![
                curves::METHOD.with(points.iter().map(|(r, _)| r.method.clone()).collect()),
                curves::SEED.with(points.iter().map(|(r, _)| r.seed).collect()),
                curves::SAMPLES.with(points.iter().map(|(_, c)| c.samples as u32).collect()),
                curves::COMMANDS.with(points.iter().map(|(_, c)| c.commands).collect()),
                curves::ROBOT_TIME_S.with(points.iter().map(|(r, c)| c.commands as f64 * r.period).collect()),
                curves::GOALS.with(points.iter().map(|_| goals).collect()),
                curves::MEAN_M.with(points.iter().map(|(_, c)| c.mean_m).collect()),
                curves::MEDIAN_M.with(points.iter().map(|(_, c)| c.median_m).collect()),
                curves::INTERIOR_MEAN_M.with(points.iter().map(|(_, c)| c.interior_mean_m).collect()),
            ],
        )
        .map_err(schema)?;
        let rows: Vec<(&RunResult, &SetScore)> =
            self.runs.iter().flat_map(|r| r.sets.iter().map(move |s| (r, s))).collect();
        let sets = Table::new(
            &SETS,
            0,
            vec![
                sets::METHOD.with(rows.iter().map(|(r, _)| r.method.clone()).collect()),
                sets::SEED.with(rows.iter().map(|(r, _)| r.seed).collect()),
                sets::SET.with(rows.iter().map(|(_, s)| s.set.clone()).collect()),
                sets::GOALS.with(rows.iter().map(|(_, s)| s.goals as u32).collect()),
                sets::PRECISION.with(rows.iter().map(|(_, s)| s.precision).collect()),
                sets::RECALL.with(rows.iter().map(|(_, s)| s.recall).collect()),
                sets::F1.with(rows.iter().map(|(_, s)| s.f1).collect()),
            ],
        )
        .map_err(schema)?;
        let r = &self.runs;
        let runs = Table::new(
            &RUNS,
            0,
            vec![
                runs::METHOD.with(r.iter().map(|r| r.method.clone()).collect()),
                runs::SEED.with(r.iter().map(|r| r.seed).collect()),
                runs::SAMPLES.with(r.iter().map(|r| r.last().samples as u32).collect()),
                runs::COMMANDS.with(r.iter().map(|r| r.last().commands).collect()),
                runs::FINAL_MEAN_M.with(r.iter().map(|r| r.last().mean_m).collect()),
                runs::FINAL_INTERIOR_MEAN_M.with(r.iter().map(|r| r.last().interior_mean_m).collect()),
                runs::FIG7_GOALS.with(r.iter().map(|r| r.fig7.0).collect()),
                runs::FIG7_COMPARED.with(r.iter().map(|r| r.fig7.1).collect()),
            ],
        )
        .map_err(schema)?;
        let mut truth = self.truth.tables()?;
        truth.truncate(1);
        Ok(vec![truth.remove(0), curves, sets, runs])
    }

    /// Write the tables (atomically, with provenance) into `out`.
    pub fn write(&self, out: &Path) -> Result<(), StudyError> {
        std::fs::create_dir_all(out)
            .map_err(|e| StudyError::Io { path: out.display().to_string(), message: e.to_string() })?;
        // The settings without where the runs are stored (so the bytes do not depend on
        // it), and each run's samples table by hash.
        let mut config = serde_json::to_value(&self.request).expect("plain data");
        config["methods"] = self.methods().into();
        let mut origin = Origin::new("compare", "compare", &config);
        origin.seed = self.request.seed;
        for r in &self.runs {
            origin.inputs.insert(format!("{}/{}/samples", r.method, r.seed), r.samples_hash.clone());
        }
        if !self.truth.hash.is_empty() {
            origin.inputs.insert("truth/points".into(), self.truth.hash.clone());
        }
        for t in self.tables()? {
            origin.write(out, &t).map_err(|e| StudyError::Run(e.to_string()))?;
        }
        Ok(())
    }

    /// The methods in the order they were given.
    pub fn methods(&self) -> Vec<&str> {
        let mut m: Vec<&str> = Vec::new();
        for r in &self.runs {
            if !m.contains(&r.method.as_str()) {
                m.push(&r.method);
            }
        }
        m
    }

    pub fn runs_of<'a>(&'a self, method: &'a str) -> impl Iterator<Item = &'a RunResult> + 'a {
        self.runs.iter().filter(move |r| r.method == method)
    }
}

/// Median and quartiles of `v` (None when empty).
pub fn summary(v: &[f64]) -> Option<(f64, f64, f64)> {
    Some((quantile(v, 0.5)?, quantile(v, 0.25)?, quantile(v, 0.75)?))
}

/// Which error of a curve point: on the whole truth, or on its interior.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    All,
    Interior,
}

impl Part {
    pub fn of(self, c: &CurvePoint) -> f64 {
        match self {
            Part::All => c.mean_m,
            Part::Interior => c.interior_mean_m,
        }
    }
}

/// The commands a run spent until its curve first reached `target` (m), if it did:
/// interpolated linearly between the checkpoints before and at the crossing, so the
/// answer does not jump by a checkpoint's worth of commands.
pub fn commands_to(run: &RunResult, target: f64, part: Part) -> Option<f64> {
    let k = run.curve.iter().position(|c| part.of(c) <= target)?;
    let at = &run.curve[k];
    let Some(before) = k.checked_sub(1).map(|b| &run.curve[b]) else { return Some(at.commands as f64) };
    let (e0, e1) = (part.of(before), part.of(at));
    let (c0, c1) = (before.commands as f64, at.commands as f64);
    let f = if e0 > e1 { ((e0 - target) / (e0 - e1)).clamp(0.0, 1.0) } else { 1.0 };
    Some(c0 + f * (c1 - c0))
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
