//! `babble compare`: methods (the runs of studies of different pipelines, say the
//! paper's and the active learner's) judged on one ground truth of the simulated arm's
//! task space, at the robot commands each spent (docs/active.md).
//!
//! - **Common set.** The 3 cm grid points (anchored at the origin) within 2 cm of some
//!   observed hand position: every learning sample and random posture of every run
//!   compared, plus `postures` random postures on fresh simulated arms.
//! - **Curves.** Each run's model is rebuilt from its stored samples (the local linear
//!   map learns only from (x, q, w), so replaying them gives the stored model bit for
//!   bit, which is checked), every `every` samples, and reaches the common set with
//!   the feedback controller of eq. 8 on a fresh simulated arm seeded by (compare seed,
//!   run seed, checkpoint): both methods meet the same arms.
//! - **Cost.** Robot commands: goal-space's random postures with their via-points plus
//!   the learning samples' commands. Evaluations are not counted for either method.
//! - **Sets.** Each run's goal-space/goals, outlier-cut X_S and S (the union of its
//!   model's prototype spheres on the common grid: what the model reaches at all)
//!   against the common set, cell by cell (a goal's cell is the grid point nearest to it).

use babble_schemas::summaries::{ActiveGoalBabbling, GmmEvaluate, GoalBabbling, Summary};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use babble_arm::SafetyConfig;
use babble_model::{Evaluation, Feedback, Llm, load_model};
use babble_rundir::{RunDir, check_run};
use babble_runner::ArmSpec;
use babble_schemas::compare::{CURVES, RUNS, SETS, TRUTH, curves, runs, sets, truth};
use babble_schemas::goal_babbling::{MODEL, SAMPLES, samples};
use babble_schemas::goal_space::{GOALS, HOME, POSTURES, goals, home, postures};
use babble_schemas::outlier_cut::{XS, xs};
use babble_schemas::{Origin, Table, TableSchema, read_table};
use rand::RngExt;
use rayon::prelude::*;
use serde::Serialize;

use crate::StudyError;
use crate::stats::quantile;

/// What to compare and how.
#[derive(Debug, Clone, Serialize)]
pub struct CompareRequest {
    /// (label, directory): a run, a study (its `runs/*/*/`) or a directory of runs.
    pub methods: Vec<(String, PathBuf)>,
    /// Random postures added to the ground truth (the issue: 200 000).
    pub postures: usize,
    /// Evaluate every this many samples.
    pub every: usize,
    /// Seed of the ground truth's postures and of the evaluation arms.
    pub seed: u64,
    /// Grid spacing (m) and the reach tolerance (m) of the common set.
    pub spacing: f64,
    pub tolerance: f64,
    /// Feedback controller of the evaluation (the paper's α = 0.05, T = 30).
    pub gain: f64,
    pub steps: usize,
}

impl CompareRequest {
    pub fn new(methods: Vec<(String, PathBuf)>) -> Self {
        CompareRequest {
            methods,
            postures: 200_000,
            every: 2000,
            seed: 2026,
            spacing: 0.03,
            tolerance: 0.02,
            gain: 0.05,
            steps: 30,
        }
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
    /// Every observed hand position of the run's learning: postures and samples.
    positions: Vec<[f64; 3]>,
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
        .or_else(|| ActiveGoalBabbling::from_json(&learned).map(|s| (s.robot_time_s, s.commands)));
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
    let mut positions = xs_.clone();
    let mut before = 0u64;
    if let Some(p) = table(dir, &POSTURES)? {
        before = p.get(postures::COMMANDS)?.iter().map(|&c| u64::from(c)).sum();
        positions.extend(p.points(postures::X, postures::Y, postures::Z)?);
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
        positions,
        sets,
        fig7,
    })
}

type Cell = [i64; 3];

fn cell(p: [f64; 3], spacing: f64) -> Cell {
    p.map(|v| (v / spacing).round() as i64)
}

/// The grid points within `tolerance` of `p` (tolerance below the spacing: a handful).
fn cells_near(p: [f64; 3], spacing: f64, tolerance: f64, into: &mut BTreeSet<Cell>) {
    let lo = p.map(|v| ((v - tolerance) / spacing).ceil() as i64);
    let hi = p.map(|v| ((v + tolerance) / spacing).floor() as i64);
    for i in lo[0]..=hi[0] {
        for j in lo[1]..=hi[1] {
            for k in lo[2]..=hi[2] {
                let g = [i as f64 * spacing, j as f64 * spacing, k as f64 * spacing];
                if (0..3).map(|a| (g[a] - p[a]).powi(2)).sum::<f64>() <= tolerance * tolerance {
                    into.insert([k, j, i]);
                }
            }
        }
    }
}

/// Hand positions of `n` random postures on fresh simulated arms, in chunks of their
/// own streams so the result does not depend on the threads.
fn random_postures(preset: &str, n: usize, seed: u64) -> Result<Vec<[f64; 3]>, StudyError> {
    const CHUNKS: usize = 16;
    let chunks: Vec<Result<Vec<[f64; 3]>, StudyError>> = (0..CHUNKS)
        .into_par_iter()
        .map(|c| {
            let count = n / CHUNKS + usize::from(c < n % CHUNKS);
            let spec = ArmSpec { preset: preset.to_string(), ..ArmSpec::default() };
            let arm_seed = babble_seeds::derive(seed, &["ground-truth".into(), (c as u64).into()]);
            let mut arm = spec.open(arm_seed).map_err(|e| StudyError::Run(e.to_string()))?;
            let mut rng = babble_seeds::stream!(seed, "ground-truth", "postures", c as u64);
            let [lo, hi] = arm.info().pressure_range;
            let m = arm.info().n_muscles();
            let mut out = Vec::with_capacity(count * 2);
            for _ in 0..count {
                let q: Vec<f64> = (0..m).map(|_| rng.random_range(lo..=hi)).collect();
                // Every via-point is a position the arm reached too.
                for step in arm.reach(&q).map_err(|e| StudyError::Run(e.to_string()))? {
                    out.push(step.observation.x);
                }
            }
            Ok(out)
        })
        .collect();
    let mut all = Vec::new();
    for c in chunks {
        all.extend(c?);
    }
    Ok(all)
}

/// Precision, recall and F1 of `set` against the common set's cells.
fn judge(set: &[[f64; 3]], truth: &BTreeSet<Cell>, spacing: f64) -> (f64, f64, f64) {
    let cells: Vec<Cell> = set
        .iter()
        .map(|p| {
            let c = cell(*p, spacing);
            [c[2], c[1], c[0]]
        })
        .collect();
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
    /// Mean over the points the random postures reach alone.
    pub postures_mean_m: f64,
}

/// One goal set of a run against the common set.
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

/// What a comparison found: the common set and every run's results.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub request: CompareRequest,
    /// The common set, in grid order.
    pub truth: Vec<[f64; 3]>,
    /// Whether the random postures alone reach each point of it.
    pub truth_by_postures: Vec<bool>,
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
    if request.postures == 0 {
        return Err(StudyError::Request(
            "--postures must be at least 1: the common set's unbiased part comes from random postures".into(),
        ));
    }
    if !(request.tolerance > 0.0 && request.spacing > request.tolerance) {
        return Err(StudyError::Request("the reach tolerance must be positive and below the grid spacing".into()));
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
    let (s, tol) = (request.spacing, request.tolerance);
    let mut by_postures = BTreeSet::new();
    for p in random_postures(&preset, request.postures, request.seed)? {
        cells_near(p, s, tol, &mut by_postures);
    }
    let mut truth = by_postures.clone();
    for r in &runs {
        for p in &r.positions {
            cells_near(*p, s, tol, &mut truth);
        }
    }
    // S: the union of each model's prototype spheres on the common grid, what the
    // model reaches at all (the paper's S, before it is cut with X_C).
    for r in &mut runs {
        let mut cells = BTreeSet::new();
        for c in &r.stored.centres {
            cells_near(*c, s, r.stored.params.radius, &mut cells);
        }
        let points: Vec<[f64; 3]> = cells.iter().map(|c| [c[2] as f64 * s, c[1] as f64 * s, c[0] as f64 * s]).collect();
        if let Some(set) = r.sets.iter_mut().find(|(name, _)| *name == "S") {
            set.1 = points;
        }
    }
    let goals: Vec<(u32, [f64; 3])> = truth
        .iter()
        .enumerate()
        .map(|(i, c)| (i as u32, [c[2] as f64 * s, c[1] as f64 * s, c[0] as f64 * s]))
        .collect();

    let truth_flags: Vec<bool> = truth.iter().map(|c| by_postures.contains(c)).collect();
    if by_postures.is_empty() {
        return Err(StudyError::Request(format!(
            "the {} random postures reach no grid point; raise --postures",
            request.postures
        )));
    }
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
            let by_postures: Vec<f64> = errors.iter().zip(&truth_flags).filter(|(_, b)| **b).map(|(e, _)| *e).collect();
            Ok(CurvePoint {
                samples: *t,
                commands: *commands,
                mean_m: babble_model::errors::mean(&errors),
                median_m: babble_model::errors::median(&errors),
                postures_mean_m: babble_model::errors::mean(&by_postures),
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
                    let (p, rc, f1) = judge(set, &truth, s);
                    SetScore { set: name.to_string(), goals: set.len(), precision: p, recall: rc, f1 }
                })
                .collect(),
            fig7: r.fig7,
            period: r.period,
            samples_hash: r.samples_hash.clone(),
        })
        .collect();
    Ok(Comparison {
        request: request.clone(),
        truth: goals.iter().map(|g| g.1).collect(),
        truth_by_postures: truth_flags,
        runs: results,
    })
}

impl Comparison {
    /// The tables `truth`, `curves`, `sets` and `runs`.
    pub fn tables(&self) -> Result<Vec<Table>, StudyError> {
        let schema = |e: babble_schemas::SchemaError| StudyError::Run(e.to_string());
        let t = &self.truth;
        let truth = Table::new(
            &TRUTH,
            0,
            vec![
                truth::GOAL.with((0..t.len() as u32).collect()),
                truth::X.with(t.iter().map(|p| p[0]).collect()),
                truth::Y.with(t.iter().map(|p| p[1]).collect()),
                truth::Z.with(t.iter().map(|p| p[2]).collect()),
                truth::BY_POSTURES.with(self.truth_by_postures.clone()),
            ],
        )
        .map_err(schema)?;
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
                curves::GOALS.with(points.iter().map(|_| t.len() as u32).collect()),
                curves::MEAN_M.with(points.iter().map(|(_, c)| c.mean_m).collect()),
                curves::MEDIAN_M.with(points.iter().map(|(_, c)| c.median_m).collect()),
                curves::POSTURES_MEAN_M.with(points.iter().map(|(_, c)| c.postures_mean_m).collect()),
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
                runs::FINAL_POSTURES_MEAN_M.with(r.iter().map(|r| r.last().postures_mean_m).collect()),
                runs::FIG7_GOALS.with(r.iter().map(|r| r.fig7.0).collect()),
                runs::FIG7_COMPARED.with(r.iter().map(|r| r.fig7.1).collect()),
            ],
        )
        .map_err(schema)?;
        Ok(vec![truth, curves, sets, runs])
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

/// Which error of a curve point: on the whole common set, or on its random postures' part.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    All,
    Postures,
}

impl Part {
    pub fn of(self, c: &CurvePoint) -> f64 {
        match self {
            Part::All => c.mean_m,
            Part::Postures => c.postures_mean_m,
        }
    }
}

/// The commands a run spent until its curve first reached `target` (m), if it did.
pub fn commands_to(run: &RunResult, target: f64, part: Part) -> Option<u64> {
    run.curve.iter().find(|c| part.of(c) <= target).map(|c| c.commands)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_near_a_position_are_the_grid_points_within_the_tolerance() {
        let mut cells = BTreeSet::new();
        cells_near([0.0, 0.0, 0.0], 0.03, 0.02, &mut cells);
        assert_eq!(cells.into_iter().collect::<Vec<_>>(), vec![[0, 0, 0]]);
        let mut cells = BTreeSet::new();
        // Halfway between two points along x: both are 1.5 cm away.
        cells_near([0.015, 0.0, 0.0], 0.03, 0.02, &mut cells);
        assert_eq!(cells.into_iter().collect::<Vec<_>>(), vec![[0, 0, 0], [0, 0, 1]]);
    }

    #[test]
    fn sets_are_judged_cell_by_cell() {
        let truth: BTreeSet<Cell> = [[0, 0, 0], [0, 0, 1], [0, 0, 2], [0, 0, 3]].into_iter().collect();
        // Two goals in true cells (one off-grid by a centimetre), one outside.
        let set = [[0.0, 0.0, 0.0], [0.04, 0.0, 0.0], [0.3, 0.0, 0.0]];
        let (p, r, f1) = judge(&set, &truth, 0.03);
        assert!((p - 2.0 / 3.0).abs() < 1e-12 && (r - 0.5).abs() < 1e-12);
        assert!((f1 - 2.0 * p * r / (p + r)).abs() < 1e-12);
        assert_eq!(judge(&[], &truth, 0.03), (0.0, 0.0, 0.0));
    }
}
