//! What each stage kind reports besides its tables: its summary, one typed struct per
//! kind, stored in the stage's record (babble-rundir's `StageRecord`, key `summary`).
//!
//! Stages build these and readers (the study's claims and tables, the report, the
//! ledger, `babble compare`) read their fields, so a misspelt key does not compile.
//! JSON keys are the field names; units are in the names (`_m`, `_s`, `_l` litres).
//! A number that is undefined (the median of no errors, a NaN that reached a summary)
//! is written as `null` and read back as NaN, so such a summary is still read, and
//! still accepted by the runner.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer, Serialize};

/// A kind's summary type, and the kind it belongs to.
pub trait Summary: Serialize + DeserializeOwned {
    const KIND: &'static str;

    /// This summary as stored in a record.
    fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("a summary is plain data")
    }

    /// A stored summary, None when it is not this kind's (an older record's shape).
    fn from_json(value: &serde_json::Value) -> Option<Self> {
        Self::deserialize(value).ok()
    }
}

/// `null` (how JSON stores NaN and ±∞) read as NaN: for `#[serde(deserialize_with)]`
/// on a summary's number that can be undefined.
pub fn nan_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Mean and median reaching error (m) over `goals` goals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorSummary {
    /// 0 for no goals.
    #[serde(deserialize_with = "nan_if_null")]
    pub mean_m: f64,
    /// NaN (stored as null) for no goals.
    #[serde(deserialize_with = "nan_if_null")]
    pub median_m: f64,
    pub goals: usize,
}

/// `repeatability`: D of §IV (its opening paragraph).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Repeatability {
    /// D: the mean distance of the repeats from their posture's mean position (m).
    #[serde(deserialize_with = "nan_if_null")]
    pub d_m: f64,
    /// The largest per-posture mean distance (m).
    #[serde(deserialize_with = "nan_if_null")]
    pub worst_posture_m: f64,
    pub postures: usize,
    pub repeats: usize,
    pub commands: u64,
    #[serde(deserialize_with = "nan_if_null")]
    pub robot_time_s: f64,
}

impl Summary for Repeatability {
    const KIND: &'static str = "repeatability";
}

/// `calibrate`: how well the twin predicts the recording's marker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Calibrate {
    /// The preset the fit started from.
    pub start: String,
    /// Scored samples: training and held out.
    pub train_samples: usize,
    pub holdout_samples: usize,
    /// RMS 3-D marker prediction error (m): the twin on the training and held-out
    /// samples, and the start preset on the held-out ones.
    #[serde(deserialize_with = "nan_if_null")]
    pub train_rms_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub holdout_rms_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub start_holdout_rms_m: f64,
    /// CMA-ES evaluations of the full fit, and why it stopped.
    pub evaluations: u64,
    pub stop: String,
    /// The twin as a preset file (`[arm] preset = "file:PATH"`).
    pub preset: std::path::PathBuf,
    /// The noise floor the fit was judged against (m RMS; 0: unknown) and its source.
    #[serde(default, deserialize_with = "nan_if_null")]
    pub noise_floor_m: f64,
    #[serde(default)]
    pub noise_floor_from: String,
    /// Fitted parameters at their bounds, in words.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
    /// Why the fit is not a twin (only with `force = true`; otherwise the stage fails).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub misfit: Option<String>,
    /// How another arm's commands drove the family's muscles (unset for the PAM arm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub recorded_arm: Option<String>,
}

impl Summary for Calibrate {
    const KIND: &'static str = "calibrate";
}

/// `goal-space`: X_E, its hull and X_C.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoalSpace {
    pub postures: usize,
    pub goals_xc: usize,
    /// Volume of the hull (litres).
    #[serde(deserialize_with = "nan_if_null")]
    pub hull_volume_l: f64,
    pub hull_vertices: usize,
    /// The hand at home (m).
    pub home: [f64; 3],
    pub commands: u64,
    /// Commands the safety layer clamped (range or step).
    pub clamps: u32,
    #[serde(deserialize_with = "nan_if_null")]
    pub robot_time_s: f64,
}

impl Summary for GoalSpace {
    const KIND: &'static str = "goal-space";
}

/// One open-loop evaluation on X_C (Fig. 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Samples learned before it.
    pub samples: usize,
    #[serde(deserialize_with = "nan_if_null")]
    pub mean_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub median_m: f64,
}

/// `goal-babbling`: the learning curve and the feedback evaluation on X_C.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoalBabbling {
    pub goals_xc: usize,
    pub prototypes: usize,
    /// Open-loop error on X_C at samples 0, eval_every, …, T.
    pub curve: Vec<CurvePoint>,
    pub xc_feedback: ErrorSummary,
    /// Robot time of the whole stage, evaluations included.
    #[serde(deserialize_with = "nan_if_null")]
    pub robot_time_s: f64,
    /// Robot time of the learning samples alone.
    #[serde(deserialize_with = "nan_if_null")]
    pub learning_time_s: f64,
    pub commands: u64,
    pub clamps: u32,
    /// What of this stage's result is not the paper's kind (babble_schemas::verdict's
    /// rules that this stage's own numbers can decide), in words; none when no rule is met.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<String>,
}

impl Summary for GoalBabbling {
    const KIND: &'static str = "goal-babbling";
}

/// `active-goal-babbling`: what the learner found and what it cost.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActiveGoalBabbling {
    pub goals_xc: usize,
    pub task_space_found: bool,
    #[serde(deserialize_with = "nan_if_null")]
    pub best_leaf_competence: f64,
    /// Volume of the task space found (litres).
    #[serde(deserialize_with = "nan_if_null")]
    pub task_space_l: f64,
    /// The goal box `[low, high]` corners (m).
    #[serde(rename = "box")]
    pub goal_box: [[f64; 3]; 2],
    #[serde(deserialize_with = "nan_if_null")]
    pub box_l: f64,
    pub prototypes: usize,
    pub regions: usize,
    pub leaves: usize,
    pub competent_leaves: usize,
    pub attempts: usize,
    pub reached: usize,
    pub abandoned: usize,
    pub random_goals: usize,
    /// Open loop on the task space's goals; None when it holds none.
    pub xc_open_loop: Option<ErrorSummary>,
    #[serde(deserialize_with = "nan_if_null")]
    pub robot_time_s: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub learning_time_s: f64,
    pub learning_commands: u64,
    pub commands: u64,
    pub clamps: u32,
}

impl Summary for ActiveGoalBabbling {
    const KIND: &'static str = "active-goal-babbling";
}

/// `motor-babbling`: the model learned from random postures alone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MotorBabbling {
    /// Learning samples: every command answered, via-points included.
    pub samples: usize,
    /// Random postures commanded (the last one perhaps cut short by the budget).
    pub postures: usize,
    pub prototypes: usize,
    pub commands: u64,
    #[serde(deserialize_with = "nan_if_null")]
    pub robot_time_s: f64,
}

impl Summary for MotorBabbling {
    const KIND: &'static str = "motor-babbling";
}

/// `outlier-cut`: X_S and the feedback controller on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OutlierCut {
    pub goals_xc: usize,
    pub goals_xs: usize,
    /// 1 − |X_S| / |X_C| (0 when X_C is empty).
    #[serde(deserialize_with = "nan_if_null")]
    pub removed_share: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub radius_m: f64,
    pub xs_feedback: ErrorSummary,
    pub xs_open_loop: ErrorSummary,
    #[serde(deserialize_with = "nan_if_null")]
    pub robot_time_s: f64,
    /// What of this stage's result is not the paper's kind (babble_schemas::verdict's
    /// rules that this stage's own numbers can decide), in words; none when no rule is met.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<String>,
}

impl Summary for OutlierCut {
    const KIND: &'static str = "outlier-cut";
}

/// One queried goal of `cma-babbling`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CmaGoal {
    pub goal: u32,
    /// The goal x* (m).
    #[serde(default)]
    pub position: [f64; 3],
    /// Why it was queried (the trials table's `role`).
    #[serde(default)]
    pub role: String,
    /// Its distance from the home position (m); None without a home table.
    #[serde(default)]
    pub home_distance_m: Option<f64>,
    /// |Q_x̂|: goal babbling's samples within r of the goal.
    pub local_samples: usize,
    /// |Q_cma|.
    pub q_cma: usize,
    pub trials_reached: usize,
    /// Mean per-muscle pressure variance of Q_x̂ and of Q_cma (MPa²); None below two postures.
    pub variance_local: Option<f64>,
    pub variance_cma: Option<f64>,
    pub evaluations: usize,
}

/// `cma-babbling`: Algorithm 1 over the queried goals.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CmaBabbling {
    pub goals: usize,
    pub trials: usize,
    pub trials_reached_f_target: usize,
    pub trials_ended_by_robot_time_cap: usize,
    #[serde(deserialize_with = "nan_if_null")]
    pub f_target: f64,
    pub goals_with_wider_variance: usize,
    pub per_goal: Vec<CmaGoal>,
    /// Fig. 8: trials whose step size σ rose above its start σ0 at some generation, of
    /// all trials and of those that reached f* (0 in a summary written before these).
    #[serde(default)]
    pub trials_sigma_rose: usize,
    #[serde(default)]
    pub trials_reached_sigma_rose: usize,
    /// Median robot time of a trial's search (s): from its first candidate's observation
    /// to its last (the feedback run before it not counted); the paper: "on average 5
    /// minutes". None without a trial of two candidates or more.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial_search_robot_s: Option<f64>,
    /// What of this stage's result is not the paper's kind (babble_schemas::verdict's
    /// rules that this stage's own numbers can decide), in words; none when no rule is met.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<String>,
}

impl Summary for CmaBabbling {
    const KIND: &'static str = "cma-babbling";
}

/// Fig. 9 on one goal: the covariance of CMA-ES's draws against the baseline's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CovarianceStructure {
    /// Pearson correlation of the two covariances' off-diagonal entries: the structure
    /// kept when high.
    #[serde(deserialize_with = "nan_if_null")]
    pub off_diagonal_correlation: f64,
    /// Mean variance on the diagonal, CMA-ES's over the baseline's: enhanced above 1.
    #[serde(deserialize_with = "nan_if_null")]
    pub diagonal_ratio: f64,
    /// Muscle pairs whose correlation coefficient is at least 0.5 in magnitude, in each.
    pub strong_pairs_baseline: usize,
    pub strong_pairs_cma: usize,
    /// The largest rise of one muscle's standard deviation, CMA-ES's minus the
    /// baseline's (command unit; the paper: "a maximum increased standard deviation of
    /// 0.1 MPa" even near home).
    #[serde(deserialize_with = "nan_if_null")]
    pub max_std_increase: f64,
}

/// Two muscles' correlation in one goal's draws (1-based numbers, the arm's labels).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CorrelatedPair {
    pub muscles: [usize; 2],
    pub labels: [String; 2],
    #[serde(deserialize_with = "nan_if_null")]
    pub correlation: f64,
}

/// §V-D's static synergies on one goal, read from the covariance of its CMA-ES draws:
/// the muscles of highest variance, the strongest correlations each way, and the pairs
/// the configuration names (the paper's 7–8 and 8–20 on the PAM arm).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Synergy {
    /// The highest-variance muscles, highest first (1-based; as many as the stage's
    /// `synergy_muscles`, the paper's nine on the PAM arm).
    pub high_variance: Vec<usize>,
    pub high_variance_labels: Vec<String>,
    /// The most negative and the most positive correlations, strongest first.
    pub negative: Vec<CorrelatedPair>,
    pub positive: Vec<CorrelatedPair>,
    /// The 10th percentile of every pair's correlation: below it a pair is among the
    /// most negative tenth.
    #[serde(deserialize_with = "nan_if_null")]
    pub negative_decile: f64,
    /// The pairs the stage's `synergy_pairs` names, in its order.
    pub named: Vec<CorrelatedPair>,
}

/// One (goal, data set) of `gmm-fit`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GmmFitSet {
    pub goal: u32,
    /// `baseline` (Q_x̂) or `cma` (Q_cma).
    pub dataset: String,
    pub samples: usize,
    /// P of the lowest BIC (`method = "variational"`: the components its prior did not
    /// prune, N_k ≥ 1); None when no P could be fitted.
    pub chosen_components: Option<usize>,
}

/// `gmm-fit`: the chosen P of every goal's two data sets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GmmFit {
    pub goals: usize,
    pub fits: Vec<GmmFitSet>,
    /// What of this stage's result is not the paper's kind (babble_schemas::verdict's
    /// rules that this stage's own numbers can decide), in words; none when no rule is met.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<String>,
}

impl Summary for GmmFit {
    const KIND: &'static str = "gmm-fit";
}

/// One data set's draws as `gmm-evaluate` reached them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DrawnSet {
    #[serde(deserialize_with = "nan_if_null")]
    pub error_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub variance: f64,
    pub components: u32,
}

/// One goal of `gmm-evaluate`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvaluatedGoal {
    pub goal: u32,
    pub baseline: DrawnSet,
    pub cma: DrawnSet,
    /// Smaller error and larger variance with CMA-ES's draws (Fig. 7).
    pub paper_result: bool,
    /// Fig. 9's comparison of the two draws' covariances (absent in older summaries).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structure: Option<CovarianceStructure>,
    /// §V-D's synergies in the CMA-ES draws, and the same reading of the baseline
    /// draws beside them (absent in older summaries).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub synergy: Option<Synergy>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub synergy_baseline: Option<Synergy>,
}

/// The covariance entry that changes most from the baseline to CMA-ES (Fig. 9).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LargestChange {
    pub goal: u32,
    /// 1-based muscle numbers.
    pub muscles: [usize; 2],
    pub labels: [String; 2],
    #[serde(deserialize_with = "nan_if_null")]
    pub baseline: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub cma: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub change: f64,
}

/// `gmm-evaluate`: Fig. 7 and Fig. 9 over the goals compared.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GmmEvaluate {
    pub goals_compared: usize,
    pub goals_with_paper_result: usize,
    pub largest_change: Option<LargestChange>,
    pub per_goal: Vec<EvaluatedGoal>,
}

impl Summary for GmmEvaluate {
    const KIND: &'static str = "gmm-evaluate";
}

/// The hand stiffness of one data set's stable draws at one goal (N/m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StiffnessSpread {
    pub draws: usize,
    #[serde(deserialize_with = "nan_if_null")]
    pub median: f64,
    /// A 95 % interval of the median from the order statistics (the extremes when
    /// there are too few draws for one).
    #[serde(deserialize_with = "nan_if_null")]
    pub median_low: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub median_high: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub p10: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub p90: f64,
    /// p90 / p10: how much stiffer the stiffest tenth of the draws is than the most
    /// relaxed tenth, at one goal.
    #[serde(deserialize_with = "nan_if_null")]
    pub range_ratio: f64,
}

/// The two draws of one data set that reach the same point (hands within `apart_m`)
/// with the most different hand stiffness: the paper's relaxed and stiffened arm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StiffnessPair {
    pub relaxed: u32,
    pub stiff: u32,
    #[serde(deserialize_with = "nan_if_null")]
    pub relaxed_n_per_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub stiff_n_per_m: f64,
    #[serde(deserialize_with = "nan_if_null")]
    pub ratio: f64,
    /// How far apart the two hands are (m).
    #[serde(deserialize_with = "nan_if_null")]
    pub apart_m: f64,
}

/// One goal of `stiffness`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StiffnessGoal {
    pub goal: u32,
    pub baseline: Option<StiffnessSpread>,
    pub cma: Option<StiffnessSpread>,
    /// Of the CMA-ES draws (the mixture the paper's Fig. 10 samples).
    pub pair: Option<StiffnessPair>,
}

/// `stiffness`: the hand's stiffness at the postures drawn from each mixture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stiffness {
    /// The PAM model whose mechanics gave the numbers; None when nothing was measured,
    /// with `why_not` saying why (an arm whose mechanics babble does not know).
    pub model: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub why_not: Option<String>,
    pub postures: usize,
    /// Postures at which the model has no stable rest (no stiffness given).
    pub unstable: usize,
    /// Median distance from the model's settled hand to the hand the arm reached (m):
    /// how far the model's posture is from the arm's.
    #[serde(deserialize_with = "nan_if_null")]
    pub model_gap_median_m: f64,
    pub per_goal: Vec<StiffnessGoal>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<String>,
}

impl Summary for Stiffness {
    const KIND: &'static str = "stiffness";
}

/// One P of `gmm-table`'s sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableBic {
    pub components: usize,
    /// None when the fit failed (the reason is in `gmm-table/fits`).
    pub bic: Option<f64>,
}

/// `gmm-table`: one posture column's mixtures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GmmTable {
    pub samples: usize,
    pub dim: usize,
    pub chosen_components: Option<usize>,
    pub fits: Vec<TableBic>,
}

impl Summary for GmmTable {
    const KIND: &'static str = "gmm-table";
}

/// A figure `figures` did not draw, and why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SkippedFigure {
    pub figure: String,
    pub why: String,
}

/// `figures`: what was drawn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Figures {
    pub figures: usize,
    pub skipped: Vec<SkippedFigure>,
}

impl Summary for Figures {
    const KIND: &'static str = "figures";
}

/// A summary that is not its kind's typed summary: which field does not fit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{kind}` summary: {message}")]
pub struct SummaryError {
    pub kind: &'static str,
    pub message: String,
}

/// Whether `summary` has the shape of `S`, the summary its kind declares
/// (`babble_stage::Kind::Summary`; the registry checks every stage's with it).
pub fn fits<S: Summary>(summary: &serde_json::Value) -> Result<(), SummaryError> {
    S::deserialize(summary).map(|_| ()).map_err(|e| SummaryError { kind: S::KIND, message: e.to_string() })
}

/// Whether two names are the same, at compile time (a kind declares the summary of its
/// own name; a typed column handle names a column of its table).
pub const fn same_name(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_undefined_median_is_stored_as_null_and_read_back_as_nan() {
        let s = OutlierCut {
            goals_xc: 3,
            goals_xs: 0,
            removed_share: 1.0,
            radius_m: 0.02,
            xs_feedback: ErrorSummary { mean_m: 0.0, median_m: f64::NAN, goals: 0 },
            xs_open_loop: ErrorSummary { mean_m: 0.01, median_m: 0.01, goals: 2 },
            robot_time_s: 4.0,
            flags: Vec::new(),
        };
        let json = s.to_json();
        assert!(json["xs_feedback"]["median_m"].is_null(), "{json}");
        let back = OutlierCut::from_json(&json).unwrap();
        assert!(back.xs_feedback.median_m.is_nan());
        assert_eq!(back.xs_open_loop, s.xs_open_loop);
        assert_eq!(fits::<OutlierCut>(&json), Ok(()));
    }

    #[test]
    fn a_nan_anywhere_is_stored_as_null_and_still_read() {
        let s = Repeatability {
            d_m: f64::NAN,
            worst_posture_m: f64::INFINITY,
            postures: 1,
            repeats: 2,
            commands: 2,
            robot_time_s: 0.4,
        };
        let json = s.to_json();
        assert!(json["d_m"].is_null() && json["worst_posture_m"].is_null(), "{json}");
        let back = Repeatability::from_json(&json).unwrap();
        assert!(back.d_m.is_nan() && back.worst_posture_m.is_nan());
        assert_eq!(fits::<Repeatability>(&json), Ok(()));
    }

    #[test]
    fn a_summary_of_another_shape_is_named_not_read() {
        let json = serde_json::json!({ "goals_xc": 3, "goals_xss": 1 });
        assert!(OutlierCut::from_json(&json).is_none());
        let e = fits::<OutlierCut>(&json).unwrap_err().to_string();
        assert!(e.contains("outlier-cut") && e.contains("goals_xs"), "{e}");
        assert!(same_name("outlier-cut", OutlierCut::KIND) && !same_name("outlier-cut", "outlier-cuts"));
    }
}
