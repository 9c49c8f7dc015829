//! The kind's tables, and Q_cma as the rows of `evaluations` it is derived from.

use babble_model::dist2;
use babble_schemas::cma_babbling::{EVALUATIONS, GENERATIONS, QCMA, QX, TRIALS};
use babble_schemas::cma_babbling::{evaluations, generations, qcma, qx, trials};
use babble_schemas::{SchemaError, Table};

use crate::stage::GoalRun;

pub(crate) fn tables(runs: &[GoalRun], width: usize) -> Result<Vec<Table>, SchemaError> {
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
