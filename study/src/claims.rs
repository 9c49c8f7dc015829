//! The paper's claims as predicates over one run, each with the paper's wording and
//! where it stands, and the headline numbers a study shows the spread of. One place,
//! so a claim is stated once and every study report and test reads the same one.
//!
//! A predicate returns None when the run cannot say (its pipeline lacks the stage, or
//! a `--only` rerun left that stage behind its inputs): such runs are not counted.

use babble_schemas::summaries::{
    CmaBabbling, GmmEvaluate, GoalBabbling, GoalSpace, OutlierCut, Repeatability, Stiffness,
};

use crate::collect::RunFacts;

pub struct Claim {
    pub id: &'static str,
    /// Where the paper says it.
    pub section: &'static str,
    /// The paper's words.
    pub wording: &'static str,
    /// What is tested on a run, in words.
    pub test: &'static str,
    pub holds: fn(&RunFacts) -> Option<bool>,
}

pub const CLAIMS: &[Claim] = &[
    Claim {
        id: "xs_share",
        section: "§IV-B",
        wording: "the number of goals has been reduced from 179 in X_C to 94 in X_S",
        test: "|X_S| / |X_C| lies in [0.4, 0.7] (the paper's 94/179 = 0.53)",
        holds: |r| {
            let cut = r.summary::<OutlierCut>()?;
            Some((0.4..=0.7).contains(&(cut.goals_xs as f64 / cut.goals_xc as f64)))
        },
    },
    Claim {
        id: "xs_below_xc",
        section: "§IV-B, Fig. 3",
        wording: "We then evaluate again these 94 goals with the feedback controller, the performance error reduces \
                  further to an average of 1.8 cm",
        test: "mean error with feedback on X_S < mean error with feedback on X_C",
        holds: |r| {
            Some(r.summary::<OutlierCut>()?.xs_feedback.mean_m < r.summary::<GoalBabbling>()?.xc_feedback.mean_m)
        },
    },
    Claim {
        id: "error_falls",
        section: "§IV-B, Fig. 3",
        wording: "the learning bootstraps quite fast in the first 4000 samples, followed by a slow convergence",
        test: "the open-loop mean error on X_C at the last evaluation < at the first (before learning)",
        holds: |r| {
            let curve = r.summary::<GoalBabbling>()?.curve;
            let (first, last) = (curve.first()?.mean_m, curve.last()?.mean_m);
            (curve.len() >= 2).then_some(last < first)
        },
    },
    Claim {
        id: "d_range",
        section: "§IV",
        wording: "By repeating P=20 random postures for R=20 times each, the average Euclidean norm error is computed \
                  to be D=1.2 cm",
        test: "D lies in [0.8, 1.6] cm",
        holds: |r| Some((0.008..=0.016).contains(&r.summary::<Repeatability>()?.d_m)),
    },
    Claim {
        id: "fig7_most",
        section: "§V-C, Fig. 7",
        wording: "CMA-ES outperforms the baseline in terms of both larger muscle pressure variance and smaller goal \
                  reaching error",
        test: "CMA-ES gives a smaller mean error and a larger mean variance on at least 9 of 10 goals (90 %)",
        holds: |r| {
            let e = r.summary::<GmmEvaluate>()?;
            let (k, n) = (e.goals_with_paper_result as f64, e.goals_compared as f64);
            (n > 0.0).then_some(k >= 0.9 * n)
        },
    },
    Claim {
        id: "fig7_all",
        section: "§V-C, Fig. 7",
        wording: "CMA-ES outperforms the baseline in terms of both larger muscle pressure variance and smaller goal \
                  reaching error",
        test: "…on every goal compared",
        holds: |r| {
            let e = r.summary::<GmmEvaluate>()?;
            (e.goals_compared > 0).then_some(e.goals_with_paper_result == e.goals_compared)
        },
    },
    Claim {
        id: "variances_wider",
        section: "Fig. 7 caption",
        wording: "CMA-ES not only increased the means and standard deviations of all 24 muscle variances for the 10 \
                  queried goals",
        test: "on every goal, the mean and the standard deviation over the arm's muscles (the paper's 24) of the \
               command variance are both larger in the CMA-ES draws than in the baseline draws",
        holds: |r| variances_wider(r).map(|(wider, goals)| wider == goals),
    },
    Claim {
        id: "every_muscle_wider",
        section: "Fig. 7 caption, read strictly",
        wording: "CMA-ES not only increased the means and standard deviations of all 24 muscle variances for the 10 \
                  queried goals",
        test: "a stricter reading than the caption's: every one of the arm's muscles' command variance (the paper's \
               24 pressures) is larger in the CMA-ES draws than in the baseline draws, on every goal",
        holds: |r| {
            let goals = r.canonical_goals();
            let cma: Vec<_> = goals.iter().filter(|g| g.dataset == "cma").collect();
            (!cma.is_empty()).then(|| cma.iter().all(|g| g.muscles_wider == g.muscles))
        },
    },
    Claim {
        id: "largest_change_negative",
        section: "§V-C, Fig. 9",
        wording: "the largest change of variance occurs at muscle pair (8,20), changing from 0.003 to -0.01",
        test: "the covariance entry that changes most from baseline to CMA-ES changes downwards (cma − baseline < 0)",
        holds: |r| Some(r.summary::<GmmEvaluate>()?.largest_change?.change < 0.0),
    },
    Claim {
        id: "fig8_sigma_rises",
        section: "§V-C, Fig. 8",
        wording: "the search of the step-size increases until the defined optimum objective function value is found",
        test: "in more than half of the trials that reached f*, the step size σ rose above its start σ0 at some \
               generation",
        holds: |r| {
            let c = r.summary::<CmaBabbling>()?;
            (c.trials_reached_f_target > 0).then_some(2 * c.trials_reached_sigma_rose > c.trials_reached_f_target)
        },
    },
    Claim {
        id: "fig9_structure_kept",
        section: "§V-C, Fig. 9",
        wording: "CMA-ES preserves the structure while enhancing the variance on the diagonal",
        test: "the structure kept: the off-diagonal entries of the CMA-ES draws' covariance correlate with the \
               baseline's, Pearson r ≥ 0.5 on the median goal compared",
        holds: |r| median_structure(r, |s| s.off_diagonal_correlation).map(|m| m >= 0.5),
    },
    Claim {
        id: "fig9_diagonal_enhanced",
        section: "§V-C, Fig. 9",
        wording: "CMA-ES preserves the structure while enhancing the variance on the diagonal",
        test: "the diagonal enhanced: the mean variance on the diagonal is larger in the CMA-ES draws than in the \
               baseline's on the median goal compared (ratio > 1)",
        holds: |r| median_structure(r, |s| s.diagonal_ratio).map(|m| m > 1.0),
    },
    Claim {
        id: "fig9_more_correlations",
        section: "§V-C, Fig. 9",
        wording: "while also discovers more correlation within different groups of muscles",
        test: "more muscle pairs correlated at |ρ| ≥ 0.5 in the CMA-ES draws than in the baseline's, summed over \
               the goals compared",
        holds: |r| {
            let s = structures(r);
            (!s.is_empty()).then(|| {
                s.iter().map(|s| s.strong_pairs_cma).sum::<usize>() > s.iter().map(|s| s.strong_pairs_baseline).sum()
            })
        },
    },
    Claim {
        id: "fig9_change_size",
        section: "§V-C, Fig. 9 caption",
        wording: "the -0.01 covariance corresponds to the standard deviation of 0.1 MPa pressure change, consituting \
                  25% of the PAM actuation range",
        test: "the largest covariance change's CMA-ES entry is at least 0.01 MPa² in magnitude (a standard \
               deviation of 0.1 MPa)",
        holds: |r| Some(r.summary::<GmmEvaluate>()?.largest_change?.cma.abs() >= 0.01),
    },
    Claim {
        id: "home_std_rises",
        section: "§VI (conclusion)",
        wording: "Even in the home position where motor abundance has already been well-explored, local motor \
                  babbling shows a maximum increased standard deviation of 0.1 MPa",
        test: "on the queried goal nearest home, some muscle's standard deviation is at least 0.1 MPa larger in \
               the CMA-ES draws than in the baseline's",
        holds: |r| {
            let nearest = nearest_home(r)?;
            let e = r.summary::<GmmEvaluate>()?;
            let s = e.per_goal.iter().find(|g| g.goal == nearest)?.structure.clone()?;
            Some(s.max_std_increase >= 0.1)
        },
    },
    Claim {
        id: "fig10_stiffness_range",
        section: "§V-D, Fig. 10",
        wording: "A relaxed arm posture with a lowered shoulder can be observed in (a) and (c), whereas a stiffened \
                  arm with pronating hand and a lifted shoulder and can be observed in (b) and (d), while keep the \
                  end effector position fixed",
        test: "on the queried goal nearest home, the CMA-ES draws' hand stiffness spans a wider range than the \
               baseline draws' (p90 / p10 of the endpoint stiffness of the arm settled at each draw, stage \
               `stiffness`; an arm whose mechanics babble does not know cannot say)",
        holds: |r| {
            let g = stiffness_near_home(r)?;
            Some(g.cma?.range_ratio > g.baseline?.range_ratio)
        },
    },
    Claim {
        id: "synergy_high_variance",
        section: "§V-D, Table I",
        wording: "muscles of high variances, namely muscle 3, 7, 8, 10, 11, 15, 18, 19, 20 are of particular interest",
        test: "on the queried goal nearest home, the CMA-ES draws' nine highest-variance muscles include at least 4 \
               of the paper's nine (nine muscles drawn at random share 3.4 with them on average; the PAM arm only, \
               whose muscles are Table I's)",
        holds: |r| Some(paper_overlap(&paper_synergy(r)?.0) >= 4),
    },
    Claim {
        id: "synergy_pairs_negative",
        section: "§V-D",
        wording: "muscle 7 and 8, 20 and 8 are highly negatively correlated",
        test: "on the queried goal nearest home, both pairs' correlations in the CMA-ES draws are among the most \
               negative tenth of all muscle pairs' (the PAM arm only)",
        holds: |r| {
            let (s, _) = paper_synergy(r)?;
            (s.named.len() == 2)
                .then(|| s.named.iter().all(|p| p.correlation < 0.0 && p.correlation <= s.negative_decile))
        },
    },
    Claim {
        id: "edge_errors_reduced",
        section: "§IV-B",
        wording: "the error distribution still shows a few errors larger than 3 cm, which can be further reduced \
                  later by motor babbling using CMA-ES",
        test: "on every goal whose baseline draws err by more than 3 cm on average, the CMA-ES draws err less \
               (no such goal: the run cannot say)",
        holds: |r| {
            let goals = r.canonical_goals();
            let over: Vec<_> = goals.iter().filter(|g| g.dataset == "baseline" && g.error_mean > 0.03).collect();
            let cma = |goal: u32| goals.iter().find(|g| g.goal == goal && g.dataset == "cma").map(|g| g.error_mean);
            let pairs: Vec<(f64, f64)> = over.iter().filter_map(|b| Some((b.error_mean, cma(b.goal)?))).collect();
            (!pairs.is_empty()).then(|| pairs.iter().all(|(b, c)| c < b))
        },
    },
];

/// A number whose spread over seeds a study shows.
pub struct Headline {
    pub id: &'static str,
    pub label: &'static str,
    /// Shown as value × scale with this unit.
    pub unit: &'static str,
    pub scale: f64,
    /// The paper's value, in the shown unit.
    pub paper: Option<f64>,
    pub value: fn(&RunFacts) -> Option<f64>,
}

pub const HEADLINES: &[Headline] = &[
    Headline {
        id: "d",
        label: "repeatability D",
        unit: "cm",
        scale: 100.0,
        paper: Some(1.2),
        value: |r| Some(r.summary::<Repeatability>()?.d_m),
    },
    Headline {
        id: "goals_xc",
        label: "|X_C|",
        unit: "goals",
        scale: 1.0,
        paper: Some(179.0),
        value: |r| Some(r.summary::<GoalSpace>()?.goals_xc as f64),
    },
    Headline {
        id: "goals_xs",
        label: "|X_S|",
        unit: "goals",
        scale: 1.0,
        paper: Some(94.0),
        value: |r| Some(r.summary::<OutlierCut>()?.goals_xs as f64),
    },
    Headline {
        id: "xs_share",
        label: "|X_S| / |X_C|",
        unit: "",
        scale: 1.0,
        paper: Some(94.0 / 179.0),
        value: |r| r.summary::<OutlierCut>().map(|c| c.goals_xs as f64 / c.goals_xc as f64),
    },
    Headline {
        id: "xc_feedback",
        label: "error on X_C with feedback",
        unit: "cm",
        scale: 100.0,
        paper: Some(3.4),
        value: |r| Some(r.summary::<GoalBabbling>()?.xc_feedback.mean_m),
    },
    Headline {
        id: "xs_feedback",
        label: "error on X_S with feedback",
        unit: "cm",
        scale: 100.0,
        paper: Some(1.8),
        value: |r| Some(r.summary::<OutlierCut>()?.xs_feedback.mean_m),
    },
    Headline {
        id: "fig7_goals",
        label: "goals with the Fig. 7 result",
        unit: "goals",
        scale: 1.0,
        paper: Some(10.0),
        value: |r| Some(r.summary::<GmmEvaluate>()?.goals_with_paper_result as f64),
    },
    Headline {
        id: "variances_wider_goals",
        label: "goals whose CMA-ES draws have a larger mean and std of the muscles' variances",
        unit: "goals",
        scale: 1.0,
        paper: Some(10.0),
        value: |r| variances_wider(r).map(|(wider, _)| wider as f64),
    },
    Headline {
        id: "cma_error",
        label: "CMA-ES draws' mean error over goals",
        unit: "cm",
        scale: 100.0,
        paper: None,
        value: |r| mean(r, "cma", |g| g.error_mean),
    },
    Headline {
        id: "baseline_error",
        label: "baseline draws' mean error over goals",
        unit: "cm",
        scale: 100.0,
        paper: None,
        value: |r| mean(r, "baseline", |g| g.error_mean),
    },
    Headline {
        id: "p_baseline",
        label: "BIC-chosen P of the baseline mixtures, mean over goals",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| mean_p(r, "baseline"),
    },
    Headline {
        id: "p_cma",
        label: "BIC-chosen P of the CMA-ES mixtures, mean over goals",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| mean_p(r, "cma"),
    },
    Headline {
        id: "trials_reached",
        label: "share of CMA-ES trials reaching f*",
        unit: "",
        scale: 1.0,
        paper: Some(1.0),
        value: |r| r.summary::<CmaBabbling>().map(|c| c.trials_reached_f_target as f64 / c.trials as f64),
    },
    Headline {
        id: "trial_search_minutes",
        label: "robot time of a CMA-ES trial's search, median (its feedback run not counted)",
        unit: "min",
        scale: 1.0 / 60.0,
        paper: Some(5.0),
        value: |r| r.summary::<CmaBabbling>()?.trial_search_robot_s,
    },
    Headline {
        id: "off_diagonal_correlation",
        label: "Fig. 9: correlation of the CMA-ES and baseline covariances' off-diagonal entries, median goal",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| median_structure(r, |s| s.off_diagonal_correlation),
    },
    Headline {
        id: "diagonal_ratio",
        label: "Fig. 9: mean diagonal variance, CMA-ES / baseline, median goal",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| median_structure(r, |s| s.diagonal_ratio),
    },
    Headline {
        id: "stiffness_pair_ratio",
        label: "Fig. 10: hand stiffness of two CMA-ES draws reaching one point, stiffer / more relaxed, goal \
                nearest home",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| Some(stiffness_near_home(r)?.pair?.ratio),
    },
    Headline {
        id: "stiffness_cma_over_baseline",
        label: "hand stiffness, CMA-ES draws' median / baseline draws', median goal",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| {
            let s = r.summary::<Stiffness>()?;
            let ratios: Vec<f64> =
                s.per_goal.iter().filter_map(|g| Some(g.cma.as_ref()?.median / g.baseline.as_ref()?.median)).collect();
            (!ratios.is_empty()).then(|| babble_model::errors::median(&ratios))
        },
    },
    Headline {
        id: "synergy_overlap",
        label: "§V-D: of the paper's nine high-variance muscles, how many are among the CMA-ES draws' nine, goal \
                nearest home (3.4 by chance)",
        unit: "muscles",
        scale: 1.0,
        paper: Some(9.0),
        value: |r| Some(paper_overlap(&paper_synergy(r)?.0) as f64),
    },
    Headline {
        id: "synergy_overlap_baseline",
        label: "the same, of the baseline draws' nine",
        unit: "muscles",
        scale: 1.0,
        paper: None,
        value: |r| Some(paper_overlap(&paper_synergy(r)?.1) as f64),
    },
    Headline {
        id: "correlation_7_8",
        label: "§V-D: correlation of muscles 7 and 8 in the CMA-ES draws, goal nearest home",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| Some(paper_synergy(r)?.0.named.first()?.correlation),
    },
    Headline {
        id: "correlation_8_20",
        label: "§V-D: correlation of muscles 8 and 20 in the CMA-ES draws, goal nearest home",
        unit: "",
        scale: 1.0,
        paper: None,
        value: |r| Some(paper_synergy(r)?.0.named.get(1)?.correlation),
    },
];

/// The paper's high-variance muscles (§V-D, Table I), 1-based on the PAM arm: the
/// synergy figure marks the same list.
pub use babble_figures::synergy::PAPER_HIGH_VARIANCE;

/// How many of the paper's high-variance muscles a synergy reading lists.
fn paper_overlap(s: &babble_schemas::summaries::Synergy) -> usize {
    s.high_variance.iter().filter(|m| PAPER_HIGH_VARIANCE.contains(m)).count()
}

/// The synergy reading (CMA-ES, baseline) of the goal nearest home, when the arm's
/// muscles are Table I's: its named pairs are the paper's 7–8 and 8–20 and carry
/// Table I's names.
fn paper_synergy(r: &RunFacts) -> Option<(babble_schemas::summaries::Synergy, babble_schemas::summaries::Synergy)> {
    let nearest = nearest_home(r)?;
    let g = r.summary::<GmmEvaluate>()?.per_goal.into_iter().find(|g| g.goal == nearest)?;
    let (cma, baseline) = (g.synergy?, g.synergy_baseline?);
    let table_i = |p: &babble_schemas::summaries::CorrelatedPair, m: [usize; 2], names: [&str; 2]| {
        p.muscles == m && p.labels[0] == names[0] && p.labels[1] == names[1]
    };
    let paper = cma.named.len() == 2
        && table_i(&cma.named[0], [7, 8], ["latissimus dorsi", "rear deltoid"])
        && table_i(&cma.named[1], [8, 20], ["rear deltoid", "supinator"]);
    paper.then_some((cma, baseline))
}

/// The queried goal nearest home (cma-babbling's summary).
fn nearest_home(r: &RunFacts) -> Option<u32> {
    let cma = r.summary::<CmaBabbling>()?;
    let nearest = cma
        .per_goal
        .iter()
        .filter(|g| g.home_distance_m.is_some())
        .min_by(|a, b| a.home_distance_m.unwrap_or(f64::NAN).total_cmp(&b.home_distance_m.unwrap_or(f64::NAN)))?;
    Some(nearest.goal)
}

/// The stiffness stage's goal nearest home; None when the arm's mechanics were not known.
fn stiffness_near_home(r: &RunFacts) -> Option<babble_schemas::summaries::StiffnessGoal> {
    let nearest = nearest_home(r)?;
    let s = r.summary::<Stiffness>()?;
    s.model.as_ref()?;
    s.per_goal.into_iter().find(|g| g.goal == nearest)
}

/// Fig. 9's covariance comparison of every goal compared (canonical gmm-evaluate).
fn structures(r: &RunFacts) -> Vec<babble_schemas::summaries::CovarianceStructure> {
    r.summary::<GmmEvaluate>().map_or(Vec::new(), |e| e.per_goal.into_iter().filter_map(|g| g.structure).collect())
}

/// The median over the goals compared of one number of Fig. 9's comparison (NaNs left out).
fn median_structure(r: &RunFacts, f: fn(&babble_schemas::summaries::CovarianceStructure) -> f64) -> Option<f64> {
    let v: Vec<f64> = structures(r).iter().map(f).filter(|v| v.is_finite()).collect();
    (!v.is_empty()).then(|| babble_model::errors::median(&v))
}

/// Goals whose CMA-ES draws have both a larger mean and a larger standard deviation
/// (over the muscles) of the per-muscle pressure variance than the baseline's, and
/// the goals with both datasets.
fn variances_wider(r: &RunFacts) -> Option<(usize, usize)> {
    let goals = r.canonical_goals();
    let of = |goal: u32, dataset: &str| goals.iter().find(|g| g.goal == goal && g.dataset == dataset);
    let pairs: Vec<_> =
        goals.iter().filter(|g| g.dataset == "cma").filter_map(|c| Some((of(c.goal, "baseline")?, c))).collect();
    let wider = pairs.iter().filter(|(b, c)| c.variance_mean > b.variance_mean && c.variance_std > b.variance_std);
    (!pairs.is_empty()).then(|| (wider.count(), pairs.len()))
}

fn mean_p(r: &RunFacts, dataset: &str) -> Option<f64> {
    let p: Vec<f64> =
        r.chosen_fits().into_iter().filter(|f| f.dataset == dataset).map(|f| f.components as f64).collect();
    (!p.is_empty()).then(|| p.iter().sum::<f64>() / p.len() as f64)
}

fn mean(r: &RunFacts, dataset: &str, f: fn(&crate::collect::GoalFacts) -> f64) -> Option<f64> {
    let v: Vec<f64> = r.canonical_goals().into_iter().filter(|g| g.dataset == dataset).map(f).collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique() {
        for mut ids in [CLAIMS.iter().map(|c| c.id).collect::<Vec<_>>(), HEADLINES.iter().map(|h| h.id).collect()] {
            ids.sort_unstable();
            let n = ids.len();
            ids.dedup();
            assert_eq!(ids.len(), n);
        }
    }
}
