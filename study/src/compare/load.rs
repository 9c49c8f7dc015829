//! The runs a comparison judges, read back from their directories: the learner's
//! samples and model, the goal space and X_S, the seed and the command period, each
//! only from stages the run directory's trust rule accepts.

use super::*;

/// One run, as far as the comparison needs it.
pub(super) struct Run {
    pub(super) method: String,
    pub(super) seed: u64,
    pub(super) dir: PathBuf,
    /// The arm it learned on, as its tables' provenance names it (`sim:paper`).
    pub(super) arm: String,
    pub(super) period: f64,
    /// SHA-256 of its samples table, for the comparison's provenance.
    pub(super) samples_hash: String,
    pub(super) x_home: [f64; 3],
    pub(super) q_home: Vec<f64>,
    pub(super) stored: Llm,
    /// (x, q, w, commands) of every learning sample, in order.
    pub(super) samples: Vec<([f64; 3], Vec<f64>, f64, u32)>,
    /// Commands spent before learning (goal-space's postures).
    pub(super) before: u64,
    pub(super) sets: Vec<(&'static str, Vec<[f64; 3]>)>,
    pub(super) fig7: (u32, u32),
}

pub(super) fn run_error(dir: &Path, message: impl std::fmt::Display) -> StudyError {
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
pub(super) fn run_dirs(dir: &Path) -> Result<Vec<(PathBuf, Option<u64>)>, StudyError> {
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
            "{}: neither a run (no {MANIFEST}) nor a study or a directory of runs with learned samples",
            dir.display()
        )));
    }
    Ok(found)
}

pub(super) fn load_run(method: &str, dir: &Path, planned_seed: Option<u64>) -> Result<Run, StudyError> {
    // Judged on what the run measured: the learner's tables and a Fig. 7 result are
    // used only from stages whose records can be trusted (sealed, not stale).
    let run = RunDir::new(dir);
    let check = run.check_run();
    // A run that stopped after learning has no manifest: its seed is the plan's, and it
    // has no Fig. 7 result.
    let manifest = run.manifest().map_err(|e| run_error(dir, e))?;
    let seed = manifest
        .as_ref()
        .map(|m| m.seed)
        .or(planned_seed)
        .ok_or_else(|| run_error(dir, format!("no {MANIFEST}, and no study plan gives its seed")))?;
    let samples_path = run.find_table(&SAMPLES).ok_or_else(|| run_error(dir, "no goal-babbling/samples table"))?;
    let learner = run.instance_of(&SAMPLES);
    if let Some(why) = learner.as_ref().and_then(|l| check.problems.get(l)) {
        return Err(run_error(dir, format!("its learner's result cannot be trusted: {why}")));
    }
    let (s, provenance) = read_table(&samples_path, &SAMPLES)?;
    let arm = provenance.arm;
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
    let learned = learner.as_deref().and_then(|l| check.trusted.get(l)).map(|r| r.summary.clone()).unwrap_or_default();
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
        arm,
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
