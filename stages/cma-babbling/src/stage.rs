use babble_model::{dist2, load_model};
use babble_schemas::cma_babbling::{EVALUATIONS, GENERATIONS, QCMA, QX, TRIALS};
use babble_schemas::cma_babbling::{evaluations, generations, qcma, qx, trials};
use babble_schemas::goal_babbling::{MODEL, SAMPLES, samples as babbled};
use babble_schemas::goal_space::{HOME, home};
use babble_schemas::outlier_cut::{XS, xs as cut};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{SchemaError, Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::algorithm::{Params, Sample, Sigma0Rule, Stopping, Trial, mean_variance, run_goal};

/// Parameters of stage `cma-babbling`; the defaults are Algorithm 1's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CmaBabblingConfig {
    /// Goals to query, by X_C id (each must be in X_S). Default: `n_goals` chosen over X_S.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goals: Option<Vec<u32>>,
    /// Goals to query by coordinates (m), in addition to `goals`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub positions: Option<Vec<[f64; 3]>>,
    /// How many goals the default selection picks (paper: 10).
    pub n_goals: usize,
    pub alpha: f64,
    pub feedback_steps: usize,
    pub trials: usize,
    pub popsize: usize,
    pub radius: f64,
    pub c: f64,
    pub f_target: f64,
    /// A cap on generations per trial; none by default (Algorithm 1 has none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_generations: Option<u64>,
    /// Safety cap on one trial's robot time (s; the paper's trials took 5 min on average).
    pub max_trial_robot_s: f64,
    /// `paper` (a trial ends at f*, or at the robot-time cap) or `pycma` (also pycma's
    /// convergence and stagnation criteria).
    pub stopping: Stopping,
    pub default_sigma: f64,
    /// `variance` (Algorithm 1 as written) or `std` (its square root, in MPa). The
    /// default is `std`, a measured departure: with the literal rule σ0 is about
    /// 0.003 MPa and over 20 seeds no goal's variance widens (docs/fidelity.md).
    pub sigma0_rule: Sigma0Rule,
    /// `paper` (2 goals nearest home, 4 at the edges of X_S, 4 in between, spread
    /// evenly) or `farthest` (farthest-point sampling from the centroid).
    pub goal_selection: GoalSelection,
    /// Run the goals in parallel, each on its own freshly opened simulated arm, instead
    /// of one after another on the arm the experiment continues (the robot's way).
    pub parallel_arms: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

impl Default for CmaBabblingConfig {
    fn default() -> Self {
        CmaBabblingConfig {
            goals: None,
            positions: None,
            n_goals: 10,
            alpha: 0.05,
            feedback_steps: 30,
            trials: 5,
            popsize: 13,
            radius: 0.02,
            c: 10.0,
            f_target: 0.03,
            max_generations: None,
            max_trial_robot_s: 900.0,
            stopping: Stopping::Paper,
            default_sigma: 0.01,
            sigma0_rule: Sigma0Rule::Std,
            goal_selection: GoalSelection::Paper,
            parallel_arms: false,
            seed: None,
        }
    }
}

impl CmaBabblingConfig {
    fn params(&self) -> Params {
        Params {
            alpha: self.alpha,
            feedback_steps: self.feedback_steps,
            trials: self.trials,
            popsize: self.popsize,
            radius: self.radius,
            c: self.c,
            f_target: self.f_target,
            max_generations: self.max_generations,
            max_trial_robot_s: self.max_trial_robot_s,
            stopping: self.stopping,
            default_sigma: self.default_sigma,
            sigma0_rule: self.sigma0_rule,
        }
    }
}

pub struct CmaBabbling {
    pub config: CmaBabblingConfig,
}

pub const KIND: StageKind = StageKind::of::<CmaBabbling>();

impl Kind for CmaBabbling {
    const NAME: &'static str = "cma-babbling";
    const LIVE: bool = true;
    type Config = CmaBabblingConfig;

    fn new(config: CmaBabblingConfig) -> Result<Self, ConfigError> {
        let c = config;
        for (key, v) in [
            ("alpha", c.alpha),
            ("radius", c.radius),
            ("c", c.c),
            ("f_target", c.f_target),
            ("default_sigma", c.default_sigma),
            ("max_trial_robot_s", c.max_trial_robot_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ConfigError::key(key, format!("{v}: must be a positive number")));
            }
        }
        use babble_stage::{check_at_most, check_count, limits};
        check_count("n_goals", c.n_goals, N_GOALS, "paper: 10")?;
        check_count("trials", c.trials, TRIALS_PER_GOAL, "paper: N = 5")?;
        check_count("popsize", c.popsize, POPSIZE, "paper: λ = 13")?;
        check_count("feedback_steps", c.feedback_steps, limits::FEEDBACK_STEPS, "paper: T = 30")?;
        if let Some(g) = c.max_generations {
            let g = usize::try_from(g).unwrap_or(usize::MAX);
            check_count("max_generations", g, MAX_GENERATIONS, "none by default, as in Algorithm 1")?;
        }
        check_at_most("radius", c.radius, limits::RADIUS_MAX, "m")?;
        check_at_most("default_sigma", c.default_sigma, babble_arm::PRESSURE_MAX, "MPa")?;
        check_at_most("max_trial_robot_s", c.max_trial_robot_s, MAX_TRIAL_ROBOT_S, "s")?;
        if c.goals.as_ref().is_some_and(|g| g.len() > N_GOALS[1])
            || c.positions.as_ref().is_some_and(|p| p.len() > N_GOALS[1])
        {
            return Err(ConfigError::key("goals", format!("give at most {} goals", N_GOALS[1])));
        }
        if let Some(p) = c.positions.iter().flatten().find(|p| p.iter().any(|v| !v.is_finite())) {
            return Err(ConfigError::key("positions", format!("{p:?} is not a finite position")));
        }
        Ok(CmaBabbling { config: c })
    }

    fn config(&self) -> &CmaBabblingConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

/// Goals queried: at most 10 000 (paper: 10; each takes N trials of minutes on the robot).
pub const N_GOALS: [usize; 2] = [1, 10_000];
/// CMA-ES trials per goal (paper: N = 5).
pub const TRIALS_PER_GOAL: [usize; 2] = [1, 1000];
/// Population λ: CMA-ES needs two; 10 000 is far past pycma's large-population regime
/// for 24 muscles (paper: 13).
pub const POPSIZE: [usize; 2] = [2, 10_000];
/// A cap on generations, when one is set.
pub const MAX_GENERATIONS: [usize; 2] = [1, 10_000_000];
/// One trial's robot time at most a day (the paper's took 5 minutes).
pub const MAX_TRIAL_ROBOT_S: f64 = 86_400.0;

/// How the queried goals are chosen over X_S.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GoalSelection {
    Paper,
    Farthest,
}

/// Spread `n` goals over X_S: start with the goal nearest the centroid, then keep
/// adding the goal farthest from those chosen (ties: the lower id). Mostly extremes.
pub fn select_goals(xs: &[(u32, [f64; 3])], n: usize) -> Vec<(u32, [f64; 3])> {
    if xs.is_empty() || n == 0 {
        return vec![];
    }
    let centroid = centroid(xs);
    let first =
        xs.iter().min_by(|a, b| dist2(a.1, centroid).total_cmp(&dist2(b.1, centroid))).copied().expect("non-empty");
    spread(xs, vec![first], n)
}

fn centroid(xs: &[(u32, [f64; 3])]) -> [f64; 3] {
    let k = xs.len() as f64;
    xs.iter().fold([0.0; 3], |c, (_, p)| [c[0] + p[0] / k, c[1] + p[1] / k, c[2] + p[2] / k])
}

/// Add goals of `pool` to `chosen` until it has `n` (or `pool` runs out), each the one
/// farthest from those chosen (ties: the lower id): an even spread.
fn spread(pool: &[(u32, [f64; 3])], mut chosen: Vec<(u32, [f64; 3])>, n: usize) -> Vec<(u32, [f64; 3])> {
    while chosen.len() < n {
        let Some(next) = pool
            .iter()
            .filter(|g| !chosen.iter().any(|c| c.0 == g.0))
            .map(|g| (g, chosen.iter().map(|c| dist2(c.1, g.1)).fold(f64::INFINITY, f64::min)))
            .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.0.cmp(&a.0.0)))
            .map(|(g, _)| *g)
        else {
            break;
        };
        chosen.push(next);
    }
    chosen
}

/// The paper's choice (§V-C): of `n` goals (10), a fifth nearest the home position
/// (2), two fifths at the edges of X_S (4), the rest in between (4), each group spread
/// evenly. "Edges" are the outer quarter of X_S by distance from its centroid, "in
/// between" the middle half; within each group goals are added farthest-first from
/// those already chosen, so the groups do not bunch.
/// Each goal comes with its role: `near_home`, `edge`, `between`, or `fill` (a small
/// X_S topped up from all of it).
pub fn select_goals_paper(xs: &[(u32, [f64; 3])], home: [f64; 3], n: usize) -> Vec<(u32, [f64; 3], &'static str)> {
    if xs.is_empty() || n == 0 {
        return vec![];
    }
    let n = n.min(xs.len());
    let n_home = ((n as f64) * 0.2).round().max(1.0) as usize;
    let n_edge = ((n as f64) * 0.4).round() as usize;
    let mut by_home = xs.to_vec();
    by_home.sort_by(|a, b| dist2(a.1, home).total_cmp(&dist2(b.1, home)).then(a.0.cmp(&b.0)));
    let mut chosen: Vec<(u32, [f64; 3])> = by_home.into_iter().take(n_home.min(n)).collect();
    let mut ends = vec![(chosen.len(), "near_home")];
    let c = centroid(xs);
    let mut by_centre = xs.to_vec();
    by_centre.sort_by(|a, b| dist2(a.1, c).total_cmp(&dist2(b.1, c)).then(a.0.cmp(&b.0)));
    let k = by_centre.len();
    let outer: Vec<_> = by_centre[k - (k / 4).max(n_edge).min(k)..].to_vec();
    let middle: Vec<_> = by_centre[k / 4..k - k / 4].to_vec();
    // Edges: first the goal farthest from the centroid, then spread from all chosen.
    if let Some(first) = outer.iter().rev().find(|g| !chosen.iter().any(|c| c.0 == g.0)).copied()
        && n_edge > 0
        && chosen.len() < n
    {
        let target = (chosen.len() + n_edge).min(n);
        chosen.push(first);
        chosen = spread(&outer, chosen, target);
    }
    ends.push((chosen.len(), "edge"));
    chosen = spread(&middle, chosen, n);
    ends.push((chosen.len(), "between"));
    // A small X_S: fill from all of it.
    chosen = spread(xs, chosen, n);
    ends.push((chosen.len(), "fill"));
    chosen
        .into_iter()
        .enumerate()
        .map(|(i, (id, x))| (id, x, ends.iter().find(|(end, _)| i < *end).map_or("fill", |(_, role)| *role)))
        .collect()
}

struct GoalRun {
    id: u32,
    x: [f64; 3],
    /// Why it was queried ([`select_goals_paper`]'s roles, `farthest`, `given`, `position`).
    role: &'static str,
    local: Vec<Sample>,
    trials: Vec<Trial>,
}

impl Stage for CmaBabbling {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&XS, &MODEL, &SAMPLES]
    }

    fn optional_inputs(&self) -> Vec<&'static TableSchema> {
        // The home position, for the paper's goal choice.
        vec![&HOME]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&TRIALS, &GENERATIONS, &EVALUATIONS, &QCMA, &QX]
    }

    fn derived(&self) -> Vec<&'static TableSchema> {
        vec![&QCMA]
    }

    fn derive(
        &self,
        table: &'static TableSchema,
        output: &mut dyn FnMut(&'static TableSchema) -> Result<Table, StageError>,
    ) -> Result<Table, StageError> {
        if table.id() != QCMA.id() {
            return Err(StageError::NotDerived { table: table.id() });
        }
        Ok(q_cma(&output(&EVALUATIONS)?, &output(&TRIALS)?)?)
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let xs_table = ctx.input(&XS)?;
        let xs: Vec<(u32, [f64; 3])> =
            xs_table.get(cut::GOAL)?.iter().copied().zip(xs_table.points(cut::X, cut::Y, cut::Z)?).collect();
        if xs.len() < 2 {
            return Err(StageError::Insufficient {
                table: XS.id(),
                message: format!("X_S has {} goals; Algorithm 1 needs neighbours", xs.len()),
            });
        }
        let model = load_model(ctx.input(&MODEL)?)
            .map_err(|e| StageError::Insufficient { table: MODEL.id(), message: e.to_string() })?;
        let samples = ctx.input(&SAMPLES)?;
        let positions = samples.points(babbled::X, babbled::Y, babbled::Z)?;
        let sample_q = samples.get(babbled::Q)?;

        let mut queried = match &c.goals {
            Some(ids) => ids
                .iter()
                .map(|id| {
                    xs.iter().find(|g| g.0 == *id).map(|g| (g.0, g.1, "given")).ok_or_else(|| StageError::NotInInput {
                        table: XS.id(),
                        key: "goals".into(),
                        message: format!(
                            "goal {id} is not in X_S, which holds {} goals, ids {}…{}",
                            xs.len(),
                            xs[0].0,
                            xs[xs.len() - 1].0
                        ),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?,
            None if c.positions.is_none() => match c.goal_selection {
                GoalSelection::Farthest => {
                    select_goals(&xs, c.n_goals).into_iter().map(|(id, x)| (id, x, "farthest")).collect()
                }
                GoalSelection::Paper => {
                    let home = ctx.optional_input(&HOME).ok_or_else(|| StageError::Insufficient {
                        table: HOME.id(),
                        message: "goal_selection = \"paper\" picks goals near the home position, which no stage \
                                  of this pipeline provides; add goal-space or set goal_selection = \"farthest\""
                            .into(),
                    })?;
                    let at = home.points(home::X, home::Y, home::Z)?;
                    let at = at.first().copied().ok_or_else(|| StageError::Insufficient {
                        table: HOME.id(),
                        message: "the home table has no row; rerun goal-space".into(),
                    })?;
                    select_goals_paper(&xs, at, c.n_goals)
                }
            },
            None => vec![],
        };
        for (i, p) in c.positions.iter().flatten().enumerate() {
            queried.push((u32::MAX - i as u32, *p, "position"));
        }
        // Where each goal lies from home, for the analysis of its role (None without a home table).
        let home_at = match ctx.optional_input(&HOME) {
            Some(h) => h.points(home::X, home::Y, home::Z)?.first().copied(),
            None => None,
        };
        let params = c.params();
        let seed = ctx.seed();
        let prepare = |&(id, x, role): &(u32, [f64; 3], &'static str)| {
            let mut near: Vec<(u32, [f64; 3])> = xs.iter().copied().filter(|g| dist2(g.1, x) > 1e-18).collect();
            near.sort_by(|a, b| dist2(a.1, x).total_cmp(&dist2(b.1, x)).then(a.0.cmp(&b.0)));
            near.truncate(params.trials);
            let local: Vec<Sample> = positions
                .iter()
                .enumerate()
                .filter(|(_, p)| dist2(**p, x).sqrt() < params.radius)
                .map(|(i, p)| Sample { id: i as u32, q: sample_q.row(i).to_vec(), x: *p })
                .collect();
            (id, x, role, near, local)
        };
        let work: Vec<_> = queried.iter().map(prepare).collect();
        let bar = ctx.progress(work.len() as u64, "goals");
        let goal_seed = |id: u32| babble_seeds::derive(seed, &["goal".into(), u64::from(id).into()]);
        let runs: Vec<GoalRun> = if c.parallel_arms && ctx.arms_are_independent() {
            // A simulator: one arm per goal, trials of different goals in parallel;
            // each goal's stream depends only on its id, so threads do not matter.
            let mut arms = Vec::with_capacity(work.len());
            for (id, x, ..) in &work {
                let mut arm = ctx.open_arm_stream(u64::from(*id))?;
                selected_goals(&mut arm, &[*x], params.radius)?;
                arms.push(arm);
            }
            let results: Vec<Result<GoalRun, StageError>> = work
                .into_par_iter()
                .zip(arms.into_par_iter())
                .map(|((id, x, role, near, local), mut arm)| {
                    let trials = run_goal(&mut arm, &model, x, &near, &local, &params, goal_seed(id))?;
                    bar.inc(1);
                    Ok(GoalRun { id, x, role, local, trials })
                })
                .collect();
            results.into_iter().collect::<Result<_, _>>()?
        } else {
            let mut arm = ctx.open_arm()?;
            let xs: Vec<[f64; 3]> = work.iter().map(|w| w.1).collect();
            selected_goals(&mut arm, &xs, params.radius)?;
            let mut out = Vec::with_capacity(work.len());
            for (id, x, role, near, local) in work {
                let trials = run_goal(&mut arm, &model, x, &near, &local, &params, goal_seed(id))?;
                bar.inc(1);
                out.push(GoalRun { id, x, role, local, trials });
            }
            out
        };
        bar.finish();
        let summary = summarise(&runs, &params, home_at);
        Ok(Outputs { tables: tables(&runs, model.dim)?, summary: summary.to_json() })
    }
}

fn summarise(runs: &[GoalRun], p: &Params, home: Option<[f64; 3]>) -> summaries::CmaBabbling {
    let mut per_goal = Vec::new();
    let (mut reached, mut trials, mut wider) = (0, 0, 0);
    for r in runs {
        let qcma: Vec<&[f64]> = r
            .trials
            .iter()
            .flat_map(|t| t.evaluations.iter().filter(|e| e.collected).map(|e| e.q_cmd.as_slice()))
            .collect();
        let qx: Vec<&[f64]> = r.local.iter().map(|s| s.q.as_slice()).collect();
        let (v_cma, v_x) = (mean_variance(&qcma), mean_variance(&qx));
        if let (Some(a), Some(b)) = (v_cma, v_x)
            && a > b
        {
            wider += 1;
        }
        let goal_reached = r.trials.iter().filter(|t| t.reached).count();
        reached += goal_reached;
        trials += r.trials.len();
        per_goal.push(summaries::CmaGoal {
            goal: r.id,
            position: r.x,
            role: r.role.to_string(),
            home_distance_m: home.map(|h| dist2(h, r.x).sqrt()),
            local_samples: r.local.len(),
            q_cma: qcma.len(),
            trials_reached: goal_reached,
            variance_local: v_x,
            variance_cma: v_cma,
            evaluations: r.trials.iter().map(|t| t.evaluations.len()).sum::<usize>(),
        });
    }
    let capped = runs.iter().flat_map(|r| &r.trials).filter(|t| t.stop == "max_trial_robot_s").count();
    summaries::CmaBabbling {
        goals: runs.len(),
        trials,
        trials_reached_f_target: reached,
        trials_ended_by_robot_time_cap: capped,
        f_target: p.f_target,
        goals_with_wider_variance: wider,
        per_goal,
    }
}

fn tables(runs: &[GoalRun], width: usize) -> Result<Vec<Table>, SchemaError> {
    // trials
    let mut t = TrialCols::default();
    let mut g = GenCols::default();
    let mut e = EvalCols::default();
    let mut l = LocalCols::default();
    for r in runs {
        for s in &r.local {
            l.goal.push(r.id);
            l.sample.push(s.id);
            l.q.extend_from_slice(&s.q);
            l.push_x(s.x, dist2(s.x, r.x).sqrt());
        }
        for tr in &r.trials {
            t.goal.push(r.id);
            t.role.push(r.role.to_string());
            t.g.push(r.x);
            t.trial.push(tr.trial);
            t.neighbour.push(tr.neighbour);
            t.local.push(r.local.len() as u32);
            t.fb.push(tr.feedback_samples);
            t.fb_err.push(tr.feedback_best_error);
            t.sigma0.push(tr.sigma0);
            t.init.push(tr.init.to_string());
            t.generations.push(tr.generations.len() as u32);
            t.evaluations.push(tr.evaluations.len() as u32);
            t.best_f.push(tr.best_f);
            t.reached.push(tr.reached);
            t.stop.push(tr.stop.to_string());
            t.collected.push(tr.evaluations.iter().filter(|e| e.collected).count() as u32);
            for gen_row in &tr.generations {
                g.goal.push(r.id);
                g.trial.push(tr.trial);
                g.generation.push(gen_row.generation);
                g.sigma.push(gen_row.sigma);
                g.best_f.push(gen_row.best_f);
                g.mean_f.push(gen_row.mean_f);
                g.min_std.push(gen_row.min_std);
                g.max_std.push(gen_row.max_std);
                g.evaluations.push(gen_row.evaluations);
            }
            for ev in &tr.evaluations {
                e.goal.push(r.id);
                e.trial.push(tr.trial);
                e.generation.push(ev.generation);
                e.index.push(ev.index);
                e.q_cmd.extend_from_slice(&ev.q_cmd);
                e.q.extend_from_slice(&ev.q);
                e.x.push(ev.x);
                e.f.push(ev.f);
                e.collected.push(ev.collected);
                e.t.push(ev.t);
            }
        }
    }
    let xyz = |v: &[[f64; 3]], k: usize| v.iter().map(|p| p[k]).collect();
    let mut out = vec![
        Table::new(
            &TRIALS,
            0,
            vec![
                trials::GOAL.with(t.goal),
                trials::ROLE.with(t.role),
                trials::GX.with(xyz(&t.g, 0)),
                trials::GY.with(xyz(&t.g, 1)),
                trials::GZ.with(xyz(&t.g, 2)),
                trials::TRIAL.with(t.trial),
                trials::NEIGHBOUR.with(t.neighbour),
                trials::LOCAL_SAMPLES.with(t.local),
                trials::FEEDBACK_SAMPLES.with(t.fb),
                trials::FEEDBACK_BEST_ERROR.with(t.fb_err),
                trials::SIGMA0.with(t.sigma0),
                trials::INIT.with(t.init),
                trials::GENERATIONS.with(t.generations),
                trials::EVALUATIONS.with(t.evaluations),
                trials::BEST_F.with(t.best_f),
                trials::REACHED.with(t.reached),
                trials::STOP.with(t.stop),
                trials::COLLECTED.with(t.collected),
            ],
        )?,
        Table::new(
            &GENERATIONS,
            0,
            vec![
                generations::GOAL.with(g.goal),
                generations::TRIAL.with(g.trial),
                generations::GENERATION.with(g.generation),
                generations::SIGMA.with(g.sigma),
                generations::BEST_F.with(g.best_f),
                generations::MEAN_F.with(g.mean_f),
                generations::MIN_STD.with(g.min_std),
                generations::MAX_STD.with(g.max_std),
                generations::EVALUATIONS.with(g.evaluations),
            ],
        )?,
        Table::new(
            &EVALUATIONS,
            width,
            vec![
                evaluations::GOAL.with(e.goal),
                evaluations::TRIAL.with(e.trial),
                evaluations::GENERATION.with(e.generation),
                evaluations::INDEX.with(e.index),
                evaluations::Q_CMD.with(e.q_cmd),
                evaluations::Q.with(e.q),
                evaluations::X.with(xyz(&e.x, 0)),
                evaluations::Y.with(xyz(&e.x, 1)),
                evaluations::Z.with(xyz(&e.x, 2)),
                evaluations::F.with(e.f),
                evaluations::COLLECTED.with(e.collected),
                evaluations::T.with(e.t),
            ],
        )?,
        Table::new(
            &QX,
            width,
            vec![
                qx::GOAL.with(l.goal),
                qx::SAMPLE.with(l.sample),
                qx::Q.with(l.q),
                qx::X.with(xyz(&l.x, 0)),
                qx::Y.with(xyz(&l.x, 1)),
                qx::Z.with(xyz(&l.x, 2)),
                qx::ERROR.with(l.error),
            ],
        )?,
    ];
    // Q_cma is built from the evaluations as a run that dropped it rebuilds it.
    let q = q_cma(&out[2], &out[0])?;
    out.insert(3, q);
    Ok(out)
}

/// Q_cma from a stage's `evaluations` and `trials`: the collected evaluations, in their
/// order, with the distance to their goal. A pure function of the two tables, so
/// `--keep tables` can drop `q_cma` and [`Stage::derive`] rebuild it bit for bit.
pub fn q_cma(evaluations: &Table, trials: &Table) -> Result<Table, SchemaError> {
    let goal_at: std::collections::HashMap<u32, [f64; 3]> =
        trials.get(trials::GOAL)?.iter().copied().zip(trials.points(trials::GX, trials::GY, trials::GZ)?).collect();
    let (goal, trial, collected) = (
        evaluations.get(evaluations::GOAL)?,
        evaluations.get(evaluations::TRIAL)?,
        evaluations.get(evaluations::COLLECTED)?,
    );
    let (q_cmd, q_measured) = (evaluations.get(evaluations::Q_CMD)?, evaluations.get(evaluations::Q)?);
    let x = evaluations.points(evaluations::X, evaluations::Y, evaluations::Z)?;
    let rows: Vec<usize> = (0..evaluations.rows()).filter(|&r| collected[r]).collect();
    let mut error = Vec::with_capacity(rows.len());
    for &r in &rows {
        let at = goal_at.get(&goal[r]).ok_or_else(|| SchemaError::BadColumn {
            file: EVALUATIONS.id(),
            column: "goal".into(),
            message: format!("row {r} is of goal {}, which `{}` lacks", goal[r], TRIALS.id()),
        })?;
        error.push(dist2(x[r], *at).sqrt());
    }
    let postures = |q: babble_schemas::Rows| rows.iter().flat_map(|&r| q.row(r).iter().copied()).collect();
    let column = |k: usize| rows.iter().map(|&r| x[r][k]).collect();
    Table::new(
        &QCMA,
        evaluations.width,
        vec![
            qcma::GOAL.with(rows.iter().map(|&r| goal[r]).collect()),
            qcma::TRIAL.with(rows.iter().map(|&r| trial[r]).collect()),
            qcma::Q.with(postures(q_cmd)),
            qcma::Q_MEASURED.with(postures(q_measured)),
            qcma::X.with(column(0)),
            qcma::Y.with(column(1)),
            qcma::Z.with(column(2)),
            qcma::ERROR.with(error),
        ],
    )
}

#[derive(Default)]
struct TrialCols {
    goal: Vec<u32>,
    role: Vec<String>,
    g: Vec<[f64; 3]>,
    trial: Vec<u32>,
    neighbour: Vec<u32>,
    local: Vec<u32>,
    fb: Vec<u32>,
    fb_err: Vec<f64>,
    sigma0: Vec<f64>,
    init: Vec<String>,
    generations: Vec<u32>,
    evaluations: Vec<u32>,
    best_f: Vec<f64>,
    reached: Vec<bool>,
    stop: Vec<String>,
    collected: Vec<u32>,
}

#[derive(Default)]
struct GenCols {
    goal: Vec<u32>,
    trial: Vec<u32>,
    generation: Vec<u32>,
    sigma: Vec<f64>,
    best_f: Vec<f64>,
    mean_f: Vec<f64>,
    min_std: Vec<f64>,
    max_std: Vec<f64>,
    evaluations: Vec<u32>,
}

#[derive(Default)]
struct EvalCols {
    goal: Vec<u32>,
    trial: Vec<u32>,
    generation: Vec<u32>,
    index: Vec<u32>,
    q_cmd: Vec<f64>,
    q: Vec<f64>,
    x: Vec<[f64; 3]>,
    f: Vec<f64>,
    collected: Vec<bool>,
    t: Vec<f64>,
}

#[derive(Default)]
struct LocalCols {
    goal: Vec<u32>,
    sample: Vec<u32>,
    q: Vec<f64>,
    x: Vec<[f64; 3]>,
    error: Vec<f64>,
}

impl LocalCols {
    fn push_x(&mut self, x: [f64; 3], error: f64) {
        self.x.push(x);
        self.error.push(error);
    }
}

/// The queried goals, drawn in the log as spheres of the collection radius.
fn selected_goals(arm: &mut babble_arm::Arm, goals: &[[f64; 3]], radius: f64) -> Result<(), babble_arm::ArmError> {
    arm.annotate(&babble_arm::Annotation::Spheres {
        ns: "selected_goals",
        centres: goals,
        radii: &vec![radius; goals.len()],
        rgba: [0.9, 0.1, 0.1, 0.5],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn selection_starts_central_and_spreads_out() {
        let xs: Vec<(u32, [f64; 3])> =
            (0..5).flat_map(|i| (0..5).map(move |j| (i * 5 + j, [i as f64, j as f64, 0.0]))).collect();
        let chosen = select_goals(&xs, 5);
        assert_eq!(chosen[0].0, 12, "the centre first");
        let corners: Vec<u32> = chosen[1..].iter().map(|g| g.0).collect();
        for c in [0, 4, 20, 24] {
            assert!(corners.contains(&c), "{corners:?}");
        }
        assert_eq!(select_goals(&xs, 5), chosen, "deterministic");
    }

    #[test]
    fn the_paper_selection_takes_goals_near_home_at_the_edges_and_between() {
        let xs: Vec<(u32, [f64; 3])> =
            (0..9).flat_map(|i| (0..9).map(move |j| (i * 9 + j, [i as f64 * 0.03, j as f64 * 0.03, 0.0]))).collect();
        let home = [0.06, 0.12, 0.0];
        let chosen = select_goals_paper(&xs, home, 10);
        assert_eq!(chosen.len(), 10);
        let ids: Vec<u32> = chosen.iter().map(|g| g.0).collect();
        let mut unique = ids.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), 10, "no goal twice: {ids:?}");
        // The two nearest home first.
        let d = |p: [f64; 3], q: [f64; 3]| dist2(p, q).sqrt();
        assert!(d(chosen[0].1, home) < 1e-9 && d(chosen[1].1, home) <= 0.03 + 1e-9, "{chosen:?}");
        // Four in the outer quarter by distance from the centroid, four in the middle half.
        let c = centroid(&xs);
        let mut r: Vec<f64> = xs.iter().map(|g| d(g.1, c)).collect();
        r.sort_by(f64::total_cmp);
        let (q1, q3) = (r[r.len() / 4], r[r.len() - r.len() / 4]);
        assert!(chosen[2..6].iter().all(|g| d(g.1, c) >= q3 - 1e-9), "edges: {:?}", &chosen[2..6]);
        assert!(
            chosen[6..].iter().all(|g| (q1 - 1e-9..=q3 + 1e-9).contains(&d(g.1, c))),
            "between: {:?}",
            &chosen[6..]
        );
        assert_eq!(select_goals_paper(&xs, home, 10), chosen, "deterministic");
        let roles: Vec<&str> = chosen.iter().map(|g| g.2).collect();
        assert_eq!(roles, [["near_home"; 2].as_slice(), &["edge"; 4], &["between"; 4]].concat());
        // Fewer goals than asked: all of them.
        assert_eq!(select_goals_paper(&xs[..3], home, 10).len(), 3);
    }

    #[test]
    fn bad_parameters_are_named() {
        assert!((KIND.build)(serde_json::json!({ "f_target": -1.0 })).err().unwrap().to_string().contains("f_target"));
        assert!(
            (KIND.build)(serde_json::json!({ "trial": 3 }))
                .err()
                .unwrap()
                .to_string()
                .contains("unknown field `trial`")
        );
    }
}
