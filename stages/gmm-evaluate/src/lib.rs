//! # Stage `gmm-evaluate` (live; paper §V-C)
//!
//! Every posture `gmm-fit` drew forwarded on the arm; the reaching error and muscle
//! variance per goal and data set; the covariance comparison of Fig. 7.

use babble_arm::Arm;
use babble_schemas::cma_babbling::{TRIALS, trials as trial};
use babble_schemas::gmm::{CHANGES, COVARIANCES, DRAWS, FITS, REACHES, SUMMARY, draws as drawn, fits as fit};
use babble_schemas::gmm::{changes, covariances, reaches, summary};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use babble_gmm::DATASETS;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GmmEvaluateConfig {
    /// Muscle pairs of largest covariance change reported per goal.
    pub top_pairs: usize,
    /// Forward each (goal, data set) on its own freshly opened simulated arm, in
    /// parallel, instead of one after another (per goal the baseline draws, then the
    /// CMA-ES draws) on the arm the experiment continues.
    pub parallel_arms: bool,
    /// How many highest-variance muscles §V-D's synergy reading lists (the paper names
    /// nine: 3, 7, 8, 10, 11, 15, 18, 19, 20).
    pub synergy_muscles: usize,
    /// How many of the most negative and most positive correlations it lists.
    pub synergy_correlations: usize,
    /// Muscle pairs (1-based) whose correlation is reported on every goal. Default on
    /// the 24-muscle PAM arm: the paper's "muscle 7 and 8, 20 and 8 are highly
    /// negatively correlated"; none on another arm, whose muscle numbers are not the
    /// paper's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub synergy_pairs: Option<Vec<[usize; 2]>>,
}

impl Default for GmmEvaluateConfig {
    fn default() -> Self {
        GmmEvaluateConfig {
            top_pairs: 5,
            parallel_arms: false,
            synergy_muscles: 9,
            synergy_correlations: 3,
            synergy_pairs: None,
        }
    }
}

/// More muscles than any arm babble is meant for: a muscle number above it is a typo.
const MUSCLES_MAX: usize = 1000;

/// The paper's negatively correlated pairs (§V-D), on the PAM arm's numbering.
pub const PAPER_PAIRS: [[usize; 2]; 2] = [[7, 8], [8, 20]];

pub struct GmmEvaluate {
    pub config: GmmEvaluateConfig,
}

pub const KIND: StageKind = StageKind::of::<GmmEvaluate>();

impl Kind for GmmEvaluate {
    const NAME: &'static str = "gmm-evaluate";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::GmmEvaluate;
    type Config = GmmEvaluateConfig;

    fn new(config: GmmEvaluateConfig) -> Result<Self, ConfigError> {
        use babble_stage::check_count;
        check_count("synergy_muscles", config.synergy_muscles, [1, MUSCLES_MAX], "paper: 9")?;
        check_count("synergy_correlations", config.synergy_correlations, [1, 100], "default 3")?;
        for pair in config.synergy_pairs.iter().flatten() {
            if pair[0] == 0 || pair[1] == 0 || pair[0] == pair[1] || pair.iter().any(|&m| m > MUSCLES_MAX) {
                return Err(ConfigError::key(
                    "synergy_pairs",
                    format!("{pair:?}: give two different 1-based muscle numbers"),
                ));
            }
        }
        Ok(GmmEvaluate { config })
    }

    fn config(&self) -> &GmmEvaluateConfig {
        &self.config
    }

    fn arm_defaults(config: &mut GmmEvaluateConfig, arm: &babble_stage::ArmFacts) {
        if config.synergy_pairs.is_none() {
            let paper = arm.muscles == babble_arm::sim::N_MUSCLES && arm.unit == babble_arm::MPA;
            config.synergy_pairs = Some(if paper { PAPER_PAIRS.to_vec() } else { Vec::new() });
        }
    }
}

/// §V-D's reading of one d×d covariance `c` (row-major): its highest-variance
/// muscles, strongest correlations and the `named` pairs, labelled by `label`.
fn synergy(c: &[f64], d: usize, config: &GmmEvaluateConfig, label: &dyn Fn(usize) -> String) -> summaries::Synergy {
    let corr = |a: usize, b: usize| {
        let s = (c[a * d + a] * c[b * d + b]).sqrt();
        if s > 0.0 { c[a * d + b] / s } else { 0.0 }
    };
    let pair = |a: usize, b: usize| summaries::CorrelatedPair {
        muscles: [a + 1, b + 1],
        labels: [label(a), label(b)],
        correlation: corr(a, b),
    };
    let mut muscles: Vec<usize> = (0..d).collect();
    muscles.sort_by(|&x, &y| c[y * d + y].total_cmp(&c[x * d + x]).then(x.cmp(&y)));
    muscles.truncate(config.synergy_muscles.min(d));
    let mut pairs: Vec<(usize, usize, f64)> =
        (0..d).flat_map(|a| (a + 1..d).map(move |b| (a, b))).map(|(a, b)| (a, b, corr(a, b))).collect();
    pairs.sort_by(|x, y| x.2.total_cmp(&y.2).then((x.0, x.1).cmp(&(y.0, y.1))));
    let k = config.synergy_correlations.min(pairs.len());
    let values: Vec<f64> = pairs.iter().map(|p| p.2).collect();
    summaries::Synergy {
        high_variance: muscles.iter().map(|m| m + 1).collect(),
        high_variance_labels: muscles.iter().map(|&m| label(m)).collect(),
        negative: pairs.iter().take(k).filter(|p| p.2 < 0.0).map(|p| pair(p.0, p.1)).collect(),
        positive: pairs.iter().rev().take(k).filter(|p| p.2 > 0.0).map(|p| pair(p.0, p.1)).collect(),
        negative_decile: babble_model::errors::quantile(&values, 0.1).unwrap_or(f64::NAN),
        named: config
            .synergy_pairs
            .iter()
            .flatten()
            .filter(|p| p[0] <= d && p[1] <= d)
            .map(|p| pair(p[0].min(p[1]) - 1, p[0].max(p[1]) - 1))
            .collect(),
    }
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len().max(1) as f64;
    let m = v.iter().sum::<f64>() / n;
    (m, (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n).sqrt())
}

/// Population covariance of `rows` (row-major, `d` wide).
/// Fig. 9's reading of two d×d covariances (row-major): the baseline's and CMA-ES's.
fn structure(base: &[f64], cma: &[f64], d: usize) -> summaries::CovarianceStructure {
    let off: Vec<(f64, f64)> =
        (0..d).flat_map(|a| (a + 1..d).map(move |b| (a, b))).map(|(a, b)| (base[a * d + b], cma[a * d + b])).collect();
    let pearson = {
        let n = off.len() as f64;
        let (mx, my) = (off.iter().map(|p| p.0).sum::<f64>() / n, off.iter().map(|p| p.1).sum::<f64>() / n);
        let cov: f64 = off.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let (vx, vy): (f64, f64) =
            (off.iter().map(|p| (p.0 - mx).powi(2)).sum(), off.iter().map(|p| (p.1 - my).powi(2)).sum());
        if vx > 0.0 && vy > 0.0 { cov / (vx * vy).sqrt() } else { f64::NAN }
    };
    let diag = |c: &[f64]| (0..d).map(|i| c[i * d + i]).sum::<f64>() / d as f64;
    let strong = |c: &[f64]| {
        (0..d)
            .flat_map(|a| (a + 1..d).map(move |b| (a, b)))
            .filter(|&(a, b)| {
                let s = (c[a * d + a] * c[b * d + b]).sqrt();
                s > 0.0 && (c[a * d + b] / s).abs() >= 0.5
            })
            .count()
    };
    let max_std_increase = (0..d)
        .map(|i| cma[i * d + i].max(0.0).sqrt() - base[i * d + i].max(0.0).sqrt())
        .fold(f64::NEG_INFINITY, f64::max);
    let (b, c) = (diag(base), diag(cma));
    summaries::CovarianceStructure {
        off_diagonal_correlation: pearson,
        diagonal_ratio: if b > 0.0 { c / b } else { f64::NAN },
        strong_pairs_baseline: strong(base),
        strong_pairs_cma: strong(cma),
        max_std_increase,
    }
}

fn covariance(rows: &[f64], d: usize) -> Vec<f64> {
    let n = rows.len() / d;
    let mean: Vec<f64> = (0..d).map(|j| rows.chunks_exact(d).map(|r| r[j]).sum::<f64>() / n as f64).collect();
    let mut c = vec![0.0; d * d];
    for r in rows.chunks_exact(d) {
        for a in 0..d {
            for b in 0..d {
                c[a * d + b] += (r[a] - mean[a]) * (r[b] - mean[b]);
            }
        }
    }
    c.iter_mut().for_each(|v| *v /= n.max(1) as f64);
    c
}

struct Group {
    goal: u32,
    dataset: usize,
    x_star: [f64; 3],
    draws: Vec<f64>,
}

struct Reached {
    q: Vec<f64>,
    x: [f64; 3],
    error: f64,
}

fn forward_all(arm: &mut Arm, g: &Group, d: usize) -> Result<Vec<Reached>, StageError> {
    arm.annotate(&babble_arm::Annotation::Focus { goal: g.x_star, target: g.x_star })?;
    g.draws
        .chunks_exact(d)
        .map(|q| {
            let steps = arm.reach(q)?;
            let o = &steps.last().expect("at least one step").observation;
            let e = ((o.x[0] - g.x_star[0]).powi(2) + (o.x[1] - g.x_star[1]).powi(2) + (o.x[2] - g.x_star[2]).powi(2))
                .sqrt();
            Ok(Reached { q: o.q.clone(), x: o.x, error: e })
        })
        .collect()
}

impl Stage for GmmEvaluate {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&DRAWS, &FITS, &TRIALS]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&REACHES, &SUMMARY, &COVARIANCES, &CHANGES]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let fits = ctx.input(&FITS)?;
        let (is_chosen, fit_goal, fit_set, fit_p) =
            (fits.get(fit::CHOSEN)?, fits.get(fit::GOAL)?, fits.get(fit::DATASET)?, fits.get(fit::COMPONENTS)?);
        let chosen: Vec<(u32, String, u32)> =
            (0..fits.rows()).filter(|&i| is_chosen[i]).map(|i| (fit_goal[i], fit_set[i].clone(), fit_p[i])).collect();
        let chosen_p = |g: u32, s: usize| chosen.iter().find(|c| c.0 == g && c.1 == DATASETS[s]).map_or(0, |c| c.2);
        let trials = ctx.input(&TRIALS)?.clone();
        let draws = ctx.input(&DRAWS)?.clone();
        let d = draws.width;
        let (trial_goal, trial_x) = (trials.get(trial::GOAL)?, trials.points(trial::GX, trial::GY, trial::GZ)?);
        let goal_position = |g: u32| Some(trial_x[trial_goal.iter().position(|t| *t == g)?]);
        let (draw_goal, draw_set, draw_q) = (draws.get(drawn::GOAL)?, draws.get(drawn::DATASET)?, draws.get(drawn::Q)?);
        let mut groups: Vec<Group> = Vec::new();
        for i in 0..draws.rows() {
            let g = draw_goal[i];
            let name = &draw_set[i];
            let s = DATASETS.iter().position(|n| n == name).ok_or_else(|| StageError::Insufficient {
                table: DRAWS.id(),
                message: format!("names data set `{name}`; valid: baseline, cma"),
            })?;
            if groups.last().is_none_or(|l| l.goal != g || l.dataset != s) {
                let x_star = goal_position(g).ok_or_else(|| StageError::Insufficient {
                    table: TRIALS.id(),
                    message: format!("goal {g} of {} has no trial here", DRAWS.id()),
                })?;
                groups.push(Group { goal: g, dataset: s, x_star, draws: Vec::new() });
            }
            groups.last_mut().expect("pushed").draws.extend_from_slice(draw_q.row(i));
        }
        let bar = ctx.progress(groups.len() as u64, "mixtures");
        let (reached, arm_info): (Vec<Vec<Reached>>, _) = if self.config.parallel_arms && ctx.arms_are_independent() {
            let mut arms = Vec::with_capacity(groups.len());
            for g in &groups {
                arms.push(ctx.open_arm_stream(u64::from(g.goal) * 2 + g.dataset as u64)?);
            }
            let info = match arms.first() {
                Some(a) => a.info().clone(),
                None => ctx.open_arm()?.info().clone(),
            };
            let r: Vec<Result<Vec<Reached>, StageError>> = groups
                .par_iter()
                .zip(arms.into_par_iter())
                .map(|(g, mut arm)| {
                    let out = forward_all(&mut arm, g, d);
                    bar.inc(1);
                    out
                })
                .collect();
            (r.into_iter().collect::<Result<_, _>>()?, info)
        } else {
            let mut arm = ctx.open_arm()?;
            let mut out = Vec::new();
            for g in &groups {
                out.push(forward_all(&mut arm, g, d)?);
                bar.inc(1);
            }
            (out, arm.info().clone())
        };
        bar.finish();
        // reaches + summary
        let mut rr = ReachCols::default();
        let mut su = SummaryCols::default();
        let mut covs: Vec<(u32, usize, Vec<f64>)> = Vec::new();
        for (g, rs) in groups.iter().zip(&reached) {
            let errors: Vec<f64> = rs.iter().map(|r| r.error).collect();
            let per_muscle: Vec<f64> = {
                let c = covariance(&g.draws, d);
                (0..d).map(|i| c[i * d + i]).collect()
            };
            let (em, es) = mean_std(&errors);
            let (vm, vs) = mean_std(&per_muscle);
            su.push(g.goal, DATASETS[g.dataset], chosen_p(g.goal, g.dataset), rs.len() as u32, em, es, vm, vs);
            for (k, (q, r)) in g.draws.chunks_exact(d).zip(rs).enumerate() {
                rr.push(g.goal, DATASETS[g.dataset], k as u32, q, &r.q, r.x, r.error);
            }
            covs.push((g.goal, g.dataset, covariance(&g.draws, d)));
        }
        // covariances and the largest changes, for goals with both data sets
        let (mut cg, mut cd, mut cm) = (vec![], vec![], vec![]);
        let mut ch = ChangeCols::default();
        let mut goal_results = Vec::new();
        let mut largest: Option<(f64, u32, usize, usize, f64, f64)> = None;
        for (g, s, c) in &covs {
            cg.push(*g);
            cd.push(DATASETS[*s].to_string());
            cm.extend_from_slice(c);
        }
        let goals: Vec<u32> = {
            let mut v: Vec<u32> = covs.iter().map(|c| c.0).collect();
            v.dedup();
            v
        };
        let label = |i: usize| arm_info.muscles.get(i).map(|m| m.label.clone()).unwrap_or_default();
        for g in goals {
            let base = covs.iter().find(|c| c.0 == g && c.1 == 0);
            let cma = covs.iter().find(|c| c.0 == g && c.1 == 1);
            let (Some(b), Some(m)) = (base, cma) else { continue };
            let diff: Vec<f64> = m.2.iter().zip(&b.2).map(|(x, y)| x - y).collect();
            cg.push(g);
            cd.push("difference".into());
            cm.extend_from_slice(&diff);
            let mut pairs: Vec<(usize, usize)> = (0..d).flat_map(|a| (a + 1..d).map(move |b| (a, b))).collect();
            pairs.sort_by(|x, y| diff[y.0 * d + y.1].abs().total_cmp(&diff[x.0 * d + x.1].abs()).then(x.cmp(y)));
            for (rank, &(a, bb)) in pairs.iter().take(self.config.top_pairs).enumerate() {
                ch.push(
                    g,
                    rank as u32 + 1,
                    a,
                    bb,
                    label(a),
                    label(bb),
                    b.2[a * d + bb],
                    m.2[a * d + bb],
                    diff[a * d + bb],
                );
                if rank == 0 && largest.is_none_or(|l| diff[a * d + bb].abs() > l.0.abs()) {
                    largest = Some((diff[a * d + bb], g, a, bb, b.2[a * d + bb], m.2[a * d + bb]));
                }
            }
            let row = |s: usize| su.find(g, DATASETS[s]);
            if let (Some(rb), Some(rc)) = (row(0), row(1)) {
                let set = |r: usize| summaries::DrawnSet {
                    error_m: su.error_mean[r],
                    variance: su.variance_mean[r],
                    components: su.components[r],
                };
                goal_results.push(summaries::EvaluatedGoal {
                    goal: g,
                    baseline: set(rb),
                    cma: set(rc),
                    paper_result: su.variance_mean[rc] > su.variance_mean[rb] && su.error_mean[rc] < su.error_mean[rb],
                    structure: Some(structure(&b.2, &m.2, d)),
                    synergy: Some(synergy(&m.2, d, &self.config, &label)),
                    synergy_baseline: Some(synergy(&b.2, d, &self.config, &label)),
                });
            }
        }
        let summary = summaries::GmmEvaluate {
            goals_compared: goal_results.len(),
            goals_with_paper_result: goal_results.iter().filter(|r| r.paper_result).count(),
            largest_change: largest.map(|(change, goal, a, b, baseline, cma)| summaries::LargestChange {
                goal,
                muscles: [a + 1, b + 1],
                labels: [a, b].map(|i| arm_info.muscles.get(i).map(|m| m.label.clone()).unwrap_or_default()),
                baseline,
                cma,
                change,
            }),
            per_goal: goal_results,
        }
        .to_json();
        let tables = vec![
            rr.table(d)?,
            su.table()?,
            Table::new(
                &COVARIANCES,
                d,
                vec![covariances::GOAL.with(cg), covariances::DATASET.with(cd), covariances::COVARIANCE.with(cm)],
            )?,
            ch.table()?,
        ];
        Ok(Outputs { tables, summary })
    }
}

#[derive(Default)]
struct ReachCols {
    goal: Vec<u32>,
    dataset: Vec<String>,
    sample: Vec<u32>,
    q_cmd: Vec<f64>,
    q: Vec<f64>,
    x: [Vec<f64>; 3],
    error: Vec<f64>,
}

impl ReachCols {
    #[allow(clippy::too_many_arguments)]
    fn push(&mut self, goal: u32, dataset: &str, sample: u32, q_cmd: &[f64], q: &[f64], x: [f64; 3], error: f64) {
        self.goal.push(goal);
        self.dataset.push(dataset.into());
        self.sample.push(sample);
        self.q_cmd.extend_from_slice(q_cmd);
        self.q.extend_from_slice(q);
        for (col, v) in self.x.iter_mut().zip(x) {
            col.push(v);
        }
        self.error.push(error);
    }

    fn table(self, d: usize) -> Result<Table, babble_schemas::SchemaError> {
        let [x, y, z] = self.x;
        Table::new(
            &REACHES,
            d,
            vec![
                reaches::GOAL.with(self.goal),
                reaches::DATASET.with(self.dataset),
                reaches::SAMPLE.with(self.sample),
                reaches::Q_CMD.with(self.q_cmd),
                reaches::Q.with(self.q),
                reaches::X.with(x),
                reaches::Y.with(y),
                reaches::Z.with(z),
                reaches::ERROR.with(self.error),
            ],
        )
    }
}

#[derive(Default)]
struct SummaryCols {
    goal: Vec<u32>,
    dataset: Vec<String>,
    components: Vec<u32>,
    samples: Vec<u32>,
    error_mean: Vec<f64>,
    error_std: Vec<f64>,
    variance_mean: Vec<f64>,
    variance_std: Vec<f64>,
}

impl SummaryCols {
    #[allow(clippy::too_many_arguments)]
    fn push(&mut self, goal: u32, dataset: &str, components: u32, samples: u32, em: f64, es: f64, vm: f64, vs: f64) {
        self.goal.push(goal);
        self.dataset.push(dataset.into());
        self.components.push(components);
        self.samples.push(samples);
        self.error_mean.push(em);
        self.error_std.push(es);
        self.variance_mean.push(vm);
        self.variance_std.push(vs);
    }

    fn find(&self, goal: u32, dataset: &str) -> Option<usize> {
        (0..self.goal.len()).find(|&i| self.goal[i] == goal && self.dataset[i] == dataset)
    }

    fn table(self) -> Result<Table, babble_schemas::SchemaError> {
        Table::new(
            &SUMMARY,
            0,
            vec![
                summary::GOAL.with(self.goal),
                summary::DATASET.with(self.dataset),
                summary::COMPONENTS.with(self.components),
                summary::SAMPLES.with(self.samples),
                summary::ERROR_MEAN.with(self.error_mean),
                summary::ERROR_STD.with(self.error_std),
                summary::VARIANCE_MEAN.with(self.variance_mean),
                summary::VARIANCE_STD.with(self.variance_std),
            ],
        )
    }
}

#[derive(Default)]
struct ChangeCols {
    goal: Vec<u32>,
    rank: Vec<u32>,
    a: Vec<u32>,
    b: Vec<u32>,
    la: Vec<String>,
    lb: Vec<String>,
    base: Vec<f64>,
    cma: Vec<f64>,
    change: Vec<f64>,
}

impl ChangeCols {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        goal: u32,
        rank: u32,
        a: usize,
        b: usize,
        la: String,
        lb: String,
        base: f64,
        cma: f64,
        change: f64,
    ) {
        self.goal.push(goal);
        self.rank.push(rank);
        self.a.push(a as u32 + 1);
        self.b.push(b as u32 + 1);
        self.la.push(la);
        self.lb.push(lb);
        self.base.push(base);
        self.cma.push(cma);
        self.change.push(change);
    }

    fn table(self) -> Result<Table, babble_schemas::SchemaError> {
        Table::new(
            &CHANGES,
            0,
            vec![
                changes::GOAL.with(self.goal),
                changes::RANK.with(self.rank),
                changes::MUSCLE_A.with(self.a),
                changes::MUSCLE_B.with(self.b),
                changes::LABEL_A.with(self.la),
                changes::LABEL_B.with(self.lb),
                changes::BASELINE.with(self.base),
                changes::CMA.with(self.cma),
                changes::CHANGE.with(self.change),
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synergy_lists_the_highest_variances_the_strongest_correlations_and_the_named_pairs() {
        // Four muscles: variances 1, 4, 9, 2; muscles 2 and 3 correlate −0.5, 1 and 4 +0.25.
        let sd = [1.0f64, 2.0, 3.0, 2.0_f64.sqrt()];
        let mut c = vec![0.0; 16];
        for i in 0..4 {
            c[i * 4 + i] = sd[i] * sd[i];
        }
        let mut set = |a: usize, b: usize, r: f64| {
            c[a * 4 + b] = r * sd[a] * sd[b];
            c[b * 4 + a] = c[a * 4 + b];
        };
        set(1, 2, -0.5);
        set(0, 3, 0.25);
        let config = GmmEvaluateConfig {
            synergy_muscles: 2,
            synergy_correlations: 1,
            synergy_pairs: Some(vec![[3, 2], [1, 4], [9, 1]]),
            ..GmmEvaluateConfig::default()
        };
        let label = |i: usize| format!("m{}", i + 1);
        let s = synergy(&c, 4, &config, &label);
        assert_eq!(s.high_variance, vec![3, 2]);
        assert_eq!(s.high_variance_labels, vec!["m3", "m2"]);
        assert_eq!(s.negative.len(), 1);
        assert_eq!((s.negative[0].muscles, s.negative[0].labels.clone()), ([2, 3], ["m2".into(), "m3".into()]));
        assert!((s.negative[0].correlation + 0.5).abs() < 1e-12);
        assert_eq!(s.positive[0].muscles, [1, 4]);
        assert!((s.positive[0].correlation - 0.25).abs() < 1e-12);
        // Six pairs: −0.5, four 0, 0.25; a pair beyond the arm's muscles is left out.
        assert_eq!(s.named.iter().map(|p| p.muscles).collect::<Vec<_>>(), vec![[2, 3], [1, 4]]);
        assert!((s.negative_decile - (-0.25)).abs() < 1e-12, "{}", s.negative_decile);
    }

    #[test]
    fn the_paper_pairs_are_the_default_on_the_pam_arm_only() {
        let facts = |muscles: usize, unit: &str| babble_stage::ArmFacts {
            muscles,
            reach_m: None,
            range: [0.0, 1.0],
            unit: unit.into(),
            workspace_m3: None,
            pam_model: None,
        };
        let mut c = GmmEvaluateConfig::default();
        GmmEvaluate::arm_defaults(&mut c, &facts(24, babble_arm::MPA));
        assert_eq!(c.synergy_pairs, Some(PAPER_PAIRS.to_vec()));
        let mut c = GmmEvaluateConfig::default();
        GmmEvaluate::arm_defaults(&mut c, &facts(32, "activation"));
        assert_eq!(c.synergy_pairs, Some(vec![]));
        let e = (KIND.build)(serde_json::json!({ "synergy_pairs": [[3, 3]] })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("synergy_pairs"));
    }

    #[test]
    fn fig9_structure_reads_kept_enhanced_and_new_correlations() {
        // Three muscles: the baseline correlates 1 and 2 (ρ = 0.5); CMA-ES has the same
        // shape at four times the variance (std doubled) and adds ρ = −0.6 on (1, 3).
        let base = [1.0, 0.5, 0.0, 0.5, 1.0, 0.1, 0.0, 0.1, 1.0];
        let scaled: Vec<f64> = base.iter().map(|v| 4.0 * v).collect();
        let s = structure(&base, &scaled, 3);
        assert!((s.off_diagonal_correlation - 1.0).abs() < 1e-12, "{s:?}");
        assert!((s.diagonal_ratio - 4.0).abs() < 1e-12 && (s.max_std_increase - 1.0).abs() < 1e-12, "{s:?}");
        assert_eq!((s.strong_pairs_baseline, s.strong_pairs_cma), (1, 1));
        let mut more = scaled.clone();
        more[2] = -2.4;
        more[6] = -2.4;
        let s = structure(&base, &more, 3);
        assert_eq!(s.strong_pairs_cma, 2);
        assert!(s.off_diagonal_correlation < 1.0 && s.off_diagonal_correlation > 0.0, "{s:?}");
        let same = structure(&base, &base, 3);
        assert_eq!((same.diagonal_ratio, same.max_std_increase), (1.0, 0.0));
    }
}
