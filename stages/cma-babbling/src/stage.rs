use babble_model::{dist2, load_model};
use babble_schemas::cma_babbling::{EVALUATIONS, GENERATIONS, QCMA, QX, TRIALS};
use babble_schemas::goal_babbling::{MODEL, SAMPLES, samples as babbled};
use babble_schemas::goal_space::{HOME, home};
use babble_schemas::outlier_cut::{XS, xs as cut};
use babble_schemas::summaries::Summary;
use babble_schemas::{Table, TableSchema};
use babble_stage::{Context, Outputs, Stage, StageError};
use rayon::prelude::*;

use crate::algorithm::{Sample, Trial, run_goal};
use crate::config::*;
use crate::goals::*;
use crate::summary::summarise;
use crate::tables::{q_cma, tables};

pub(crate) struct GoalRun {
    pub(crate) id: u32,
    pub(crate) x: [f64; 3],
    /// Why it was queried ([`select_goals_paper`]'s roles, `farthest`, `given`, `position`).
    pub(crate) role: &'static str,
    pub(crate) local: Vec<Sample>,
    pub(crate) trials: Vec<Trial>,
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

/// The queried goals, drawn in the log as spheres of the collection radius.
fn selected_goals(arm: &mut babble_arm::Arm, goals: &[[f64; 3]], radius: f64) -> Result<(), babble_arm::ArmError> {
    arm.annotate(&babble_arm::Annotation::Spheres {
        ns: "selected_goals",
        centres: goals,
        radii: &vec![radius; goals.len()],
        rgba: [0.9, 0.1, 0.1, 0.5],
    })
}
