//! # Stage `stiffness` (paper §V-D, Fig. 10)
//!
//! The paper reads muscle stiffness off the pressures' variance and shows, in Fig. 10,
//! a relaxed and a stiffened arm holding the hand at the same point. On the simulated
//! PAM arm babble knows the mechanics, so stiffness is a number: each posture that
//! `gmm-evaluate` forwarded is settled on the noiseless PAM model at its measured
//! pressures, from home (the rule Fig. 10's skeletons are drawn by), and the settled
//! arm's hand stiffness K = (J H⁻¹ Jᵀ)⁻¹ is computed (`babble_arm::sim::stiffness`,
//! checked against the model pushed by a force at the hand). Per goal and mixture it
//! reports the median with a 95 % interval, the spread from the most relaxed tenth to
//! the stiffest, and, of the CMA-ES draws, the two that reach the same point with the
//! most different stiffness.
//!
//! Stiffness is the model's, not a measurement of a robot: on an arm that is not the
//! simulated PAM arm (a robot, a MuJoCo model) nothing is computed unless `model` names
//! the PAM preset taken to describe it, and the summary says so.

use babble_arm::sim::SimParams;
use babble_arm::sim::preset::paper_home;
use babble_arm::sim::skeleton::Angles;
use babble_model::dist2;
use babble_model::errors::{median, quantile};
use babble_schemas::gmm::{REACHES, reaches};
use babble_schemas::stiffness::{POSTURES, postures};
use babble_schemas::summaries::{self, StiffnessGoal, StiffnessPair, StiffnessSpread, Summary};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ArmFacts, ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StiffnessConfig {
    /// The PAM simulator preset whose mechanics are used (`paper`, `paper-robot`,
    /// `file:PATH`); the pipeline's arm when it is the simulated PAM arm. None: the
    /// arm's mechanics are not known and nothing is computed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// Two draws reach "the same point" when the hands the arm reached are this close (m).
    pub apart_m: f64,
    /// …and each is this close to the goal (m; the paper's prototype radius r, which
    /// Fig. 7's errors lie close to).
    pub reach_m: f64,
}

impl Default for StiffnessConfig {
    fn default() -> Self {
        StiffnessConfig { model: None, apart_m: 0.01, reach_m: 0.02 }
    }
}

pub struct StiffnessStage {
    pub config: StiffnessConfig,
}

pub const KIND: StageKind = StageKind::of::<StiffnessStage>();

impl Kind for StiffnessStage {
    const NAME: &'static str = "stiffness";
    const LIVE: bool = false;
    type Summary = summaries::Stiffness;
    type Config = StiffnessConfig;

    fn new(config: StiffnessConfig) -> Result<Self, ConfigError> {
        use babble_stage::limits::DISTANCE_MAX;
        for (key, v) in [("apart_m", config.apart_m), ("reach_m", config.reach_m)] {
            if !(v.is_finite() && v > 0.0 && v <= DISTANCE_MAX) {
                return Err(ConfigError::key(key, format!("{v}: give a distance in metres in (0, {DISTANCE_MAX}]")));
            }
        }
        if let Some(model) = &config.model {
            SimParams::preset(model).map_err(|e| ConfigError::key("model", e.to_string()))?;
        }
        Ok(StiffnessStage { config })
    }

    fn config(&self) -> &StiffnessConfig {
        &self.config
    }

    fn arm_defaults(config: &mut StiffnessConfig, arm: &ArmFacts) {
        if config.model.is_none() {
            config.model = arm.pam_model.clone();
        }
    }

    fn arm_lengths() -> Vec<(&'static str, f64)> {
        vec![("apart_m", 0.01), ("reach_m", 0.02)]
    }
}

/// One forwarded posture, settled on the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Settled {
    pub hand: [f64; 3],
    /// None where the model has no stable rest.
    pub stiffness: Option<Hand>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hand {
    pub endpoint: f64,
    pub endpoint_min: f64,
    pub endpoint_max: f64,
    pub joint: f64,
}

/// The PAM model of preset `model`, ready to settle postures from its home.
pub struct Model {
    statics: babble_arm::sim::equilibrium::Statics,
    home: Angles,
}

impl Model {
    pub fn new(model: &str) -> Result<Self, babble_arm::ArmError> {
        let statics = SimParams::preset(model)?.statics();
        let home = statics.solve(&Angles::zeros(), &paper_home()).theta;
        Ok(Model { statics, home })
    }

    pub fn muscles(&self) -> usize {
        self.statics.muscles.len()
    }

    /// The model settled at pressures `p` (MPa) from home, and its stiffness there.
    pub fn settle(&self, p: &[f64]) -> Settled {
        let eq = self.statics.solve(&self.home, p);
        let m = self.statics.marker(&eq.theta);
        let stiffness = eq.converged.then(|| self.statics.stiffness(&eq.theta, p)).flatten().map(|k| {
            let [lo, _, hi] = k.principal();
            Hand { endpoint: k.endpoint_mean(), endpoint_min: lo, endpoint_max: hi, joint: k.joint_mean() }
        });
        Settled { hand: [m.x, m.y, m.z], stiffness }
    }
}

/// Median, its 95 % order-statistic interval, p10, p90 and their ratio of `v` (N/m).
pub fn spread(v: &[f64]) -> Option<StiffnessSpread> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    // Ranks n/2 ∓ 1.96·√n/2 bracket the median with 95 % coverage (the binomial's
    // normal approximation); with fewer than 6 draws the extremes are all there is.
    let (lo, hi) = if n < 6 {
        (0, n - 1)
    } else {
        let half = 0.98 * (n as f64).sqrt();
        let lo = ((n as f64 / 2.0 - half).floor() as usize).min(n - 1);
        let hi = ((n as f64 / 2.0 + half).ceil() as usize).min(n - 1);
        (lo, hi)
    };
    let (p10, p90) = (quantile(&s, 0.1)?, quantile(&s, 0.9)?);
    Some(StiffnessSpread {
        draws: n,
        median: median(&s),
        median_low: s[lo],
        median_high: s[hi],
        p10,
        p90,
        range_ratio: p90 / p10,
    })
}

/// Of `draws` (sample, reached hand, error, stiffness), the two within `apart_m` of
/// each other and `reach_m` of the goal whose stiffness differs most (by ratio).
pub fn pair(draws: &[(u32, [f64; 3], f64, f64)], apart_m: f64, reach_m: f64) -> Option<StiffnessPair> {
    let near: Vec<&(u32, [f64; 3], f64, f64)> = draws.iter().filter(|d| d.2 <= reach_m && d.3 > 0.0).collect();
    let mut best: Option<StiffnessPair> = None;
    for (k, a) in near.iter().enumerate() {
        for b in &near[k + 1..] {
            let apart = dist2(a.1, b.1).sqrt();
            if apart > apart_m {
                continue;
            }
            let (relaxed, stiff) = if a.3 <= b.3 { (a, b) } else { (b, a) };
            let ratio = stiff.3 / relaxed.3;
            if best.as_ref().is_none_or(|p| ratio > p.ratio) {
                best = Some(StiffnessPair {
                    relaxed: relaxed.0,
                    stiff: stiff.0,
                    relaxed_n_per_m: relaxed.3,
                    stiff_n_per_m: stiff.3,
                    ratio,
                    apart_m: apart,
                });
            }
        }
    }
    best
}

impl Stage for StiffnessStage {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&REACHES]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&POSTURES]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let r = ctx.input(&REACHES)?;
        let Some(name) = &c.model else {
            let why = "the arm is not the simulated PAM arm, so babble does not know its mechanics; set the \
                       stage's `model` to the PAM preset that describes it for the model's stiffness";
            let summary = summaries::Stiffness {
                model: None,
                why_not: Some(why.into()),
                postures: 0,
                unstable: 0,
                model_gap_median_m: f64::NAN,
                per_goal: Vec::new(),
                flags: vec![format!("no stiffness measured: {why}")],
            };
            return Ok(Outputs { tables: vec![table(&[], &[], Vec::new())?], summary: summary.to_json() });
        };
        let model = Model::new(name)?;
        let q = r.get(reaches::Q)?;
        if r.rows() > 0 && q.row(0).len() != model.muscles() {
            return Err(StageError::ArmMismatch {
                table: REACHES.id(),
                table_muscles: q.row(0).len(),
                arm: format!("PAM model `{name}`"),
                arm_muscles: model.muscles(),
            });
        }
        let settled: Vec<Settled> = (0..r.rows()).into_par_iter().map(|i| model.settle(q.row(i))).collect();
        let rows: Vec<Row> = {
            let (goal, dataset, sample, error) =
                (r.get(reaches::GOAL)?, r.get(reaches::DATASET)?, r.get(reaches::SAMPLE)?, r.get(reaches::ERROR)?);
            let reached = r.points(reaches::X, reaches::Y, reaches::Z)?;
            (0..r.rows())
                .map(|i| Row {
                    goal: goal[i],
                    dataset: dataset[i].to_string(),
                    sample: sample[i],
                    error: error[i],
                    reached: reached[i],
                })
                .collect()
        };
        let gaps: Vec<f64> = rows.iter().zip(&settled).map(|(row, s)| dist2(row.reached, s.hand).sqrt()).collect();

        let mut goals: Vec<u32> = rows.iter().map(|row| row.goal).collect();
        goals.sort_unstable();
        goals.dedup();
        let per_goal = goals
            .iter()
            .map(|&g| {
                let of = |set: &str| -> Vec<(u32, [f64; 3], f64, f64)> {
                    rows.iter()
                        .zip(&settled)
                        .filter(|(row, _)| row.goal == g && row.dataset == set)
                        .filter_map(|(row, s)| s.stiffness.map(|k| (row.sample, row.reached, row.error, k.endpoint)))
                        .collect()
                };
                let (base, cma) = (of("baseline"), of("cma"));
                let values = |d: &[(u32, [f64; 3], f64, f64)]| d.iter().map(|x| x.3).collect::<Vec<f64>>();
                StiffnessGoal {
                    goal: g,
                    baseline: spread(&values(&base)),
                    cma: spread(&values(&cma)),
                    pair: pair(&cma, c.apart_m, c.reach_m),
                }
            })
            .collect();
        let unstable = settled.iter().filter(|s| s.stiffness.is_none()).count();
        let gap = median(&gaps);
        let mut flags = Vec::new();
        if unstable > 0 {
            flags.push(format!(
                "{unstable} of {} postures have no stable rest on the model: no stiffness there",
                rows.len()
            ));
        }
        if gap > c.reach_m {
            flags.push(format!(
                "the model's settled hand is a median {:.1} cm from where the arm went, more than `reach_m`: the \
                 stiffness is the model's at another posture than the arm's",
                100.0 * gap
            ));
        }
        let summary = summaries::Stiffness {
            model: Some(name.clone()),
            why_not: None,
            postures: rows.len(),
            unstable,
            model_gap_median_m: gap,
            per_goal,
            flags,
        };
        let marks: Vec<String> = rows
            .iter()
            .map(|row| {
                let chosen = summary.per_goal.iter().find(|g| g.goal == row.goal).and_then(|g| g.pair.as_ref());
                match chosen {
                    Some(p) if row.dataset == "cma" && row.sample == p.relaxed => "relaxed".into(),
                    Some(p) if row.dataset == "cma" && row.sample == p.stiff => "stiff".into(),
                    _ => String::new(),
                }
            })
            .collect();
        let tables = vec![table(&rows, &settled.iter().zip(&gaps).collect::<Vec<_>>(), marks)?];
        Ok(Outputs { tables, summary: summary.to_json() })
    }
}

struct Row {
    goal: u32,
    dataset: String,
    sample: u32,
    error: f64,
    reached: [f64; 3],
}

fn table(rows: &[Row], settled: &[(&Settled, &f64)], pair: Vec<String>) -> Result<Table, StageError> {
    let k = |f: fn(&Hand) -> f64| settled.iter().map(|(s, _)| s.stiffness.as_ref().map_or(0.0, f)).collect();
    let hand = |d: usize| settled.iter().map(|(s, _)| s.hand[d]).collect();
    Ok(Table::new(
        &POSTURES,
        0,
        vec![
            postures::GOAL.with(rows.iter().map(|r| r.goal).collect()),
            postures::DATASET.with(rows.iter().map(|r| r.dataset.clone()).collect()),
            postures::SAMPLE.with(rows.iter().map(|r| r.sample).collect()),
            postures::ERROR.with(rows.iter().map(|r| r.error).collect()),
            postures::X.with(hand(0)),
            postures::Y.with(hand(1)),
            postures::Z.with(hand(2)),
            postures::MODEL_GAP.with(settled.iter().map(|(_, g)| **g).collect()),
            postures::STABLE.with(settled.iter().map(|(s, _)| s.stiffness.is_some()).collect()),
            postures::ENDPOINT.with(k(|h| h.endpoint)),
            postures::ENDPOINT_MIN.with(k(|h| h.endpoint_min)),
            postures::ENDPOINT_MAX.with(k(|h| h.endpoint_max)),
            postures::JOINT.with(k(|h| h.joint)),
            postures::PAIR.with(pair),
        ],
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_interval_brackets_the_median_and_the_spread_is_p90_over_p10() {
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        let s = spread(&v).unwrap();
        assert_eq!((s.draws, s.median), (100, 50.5));
        assert!(s.median_low < 50.5 && s.median_high > 50.5);
        // Ranks 50 ∓ 9.8, rounded outwards: 0-based 40 and 60, the values 41 and 61.
        assert_eq!((s.median_low, s.median_high), (41.0, 61.0));
        assert!((s.range_ratio - quantile(&v, 0.9).unwrap() / quantile(&v, 0.1).unwrap()).abs() < 1e-12);
        let few = spread(&[3.0, 1.0, 2.0]).unwrap();
        assert_eq!((few.median_low, few.median, few.median_high), (1.0, 2.0, 3.0));
        assert!(spread(&[]).is_none());
    }

    #[test]
    fn the_pair_reaches_one_point_and_differs_most() {
        let d = [
            (0, [0.0, 0.0, 0.0], 0.01, 100.0),
            (1, [0.005, 0.0, 0.0], 0.01, 300.0),
            // Stiffer still, but its hand is 2 cm away from both.
            (2, [0.02, 0.0, 0.0], 0.01, 900.0),
            // Within reach of the others but too far from the goal.
            (3, [0.0, 0.001, 0.0], 0.05, 10.0),
        ];
        let p = pair(&d, 0.01, 0.02).unwrap();
        assert_eq!((p.relaxed, p.stiff), (0, 1));
        assert!((p.ratio - 3.0).abs() < 1e-12 && (p.apart_m - 0.005).abs() < 1e-12);
        assert!(pair(&d[2..3], 0.01, 0.02).is_none());
    }

    #[test]
    fn co_contraction_stiffens_the_settled_model() {
        let m = Model::new("paper").unwrap();
        let hard = m.settle(&[0.3; 24]);
        let soft = m.settle(&[0.1; 24]);
        let (h, s) = (hard.stiffness.unwrap().endpoint, soft.stiffness.unwrap().endpoint);
        assert!(h > s, "{h} vs {s}");
    }

    #[test]
    fn bad_settings_are_named() {
        for (key, value) in [("apart_m", serde_json::json!(-1.0)), ("reach_m", serde_json::json!(0.0))] {
            let e = (KIND.build)(serde_json::json!({ key: value })).err().unwrap();
            assert_eq!(e.key.as_deref(), Some(key), "{e}");
        }
        let e = (KIND.build)(serde_json::json!({ "model": "nonesuch" })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("model"));
        assert!(e.to_string().contains("nonesuch"), "{e}");
    }
}
