//! Whether a run's numbers are a learned model, said in words. A learner that ends
//! many times above the arm's own repeatability D, or barely below where it started,
//! a feedback controller that makes errors worse, CMA-ES trials that never reach f*,
//! a mixture fitted to one posture or none: each is a result, and a different one
//! from the paper's, so the report and `babble study` say it instead of showing the
//! number as if it were the paper's kind of result.
//!
//! The rules, with the paper's and the simulated arm's values beside them
//! (docs/fidelity.md, "Is it a learned model?"):
//! - **far above D**: the mean error with feedback on X_C, or on X_S, above
//!   [`FAR_ABOVE_D`] × D. The paper: 3.4 cm on X_C (2.8 D), 1.8 cm on X_S (1.5 D),
//!   D = 1.2 cm.
//! - **did not learn**: the last open-loop error on X_C above [`LEARNED_SHARE`] of the
//!   error at 0 samples, where the model answers every goal with the home posture (the
//!   control no learning beats by nothing).
//! - **feedback made it worse**: the mean error with feedback more than [`WORSE`]
//!   above the open-loop error it started from (X_C after the last sample; X_S's own
//!   open loop).
//! - **CMA-ES never reached f***: trials that ended without reaching f*.
//! - **no mixture**: a goal whose baseline or CMA-ES data set had fewer than two
//!   postures, so no mixture describes it (the per-goal table shows "none").

use crate::summaries::{CmaBabbling, GoalBabbling, OutlierCut, Repeatability};
use serde::Serialize;

/// A final error above this many D is not the paper's kind of result.
pub const FAR_ABOVE_D: f64 = 10.0;
/// A learner whose open-loop error ends above this share of its start learned nothing
/// worth a number.
pub const LEARNED_SHARE: f64 = 0.5;
/// Feedback that ends this share above its open-loop start made the error worse.
pub const WORSE: f64 = 0.05;

/// One finding, with the numbers it rests on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Flag {
    /// Short and stable, for counting: `far-above-d`, `did-not-learn`,
    /// `feedback-worse`, `cma-missed-f-target`, `no-mixture`.
    pub kind: &'static str,
    /// In words, with the numbers.
    pub says: String,
}

impl Flag {
    /// Whether it says the learner's model is not one (far above D, did not learn,
    /// feedback worse); the others say a later step fell short of the paper's.
    pub fn about_the_learner(&self) -> bool {
        matches!(self.kind, "far-above-d" | "did-not-learn" | "feedback-worse")
    }
}

/// The flags a stage's own summary raises (what it can decide without another
/// stage's numbers: D is the repeatability stage's, so "far above D" is the run's),
/// in words, for that summary's `flags`.
pub fn says(flags: Vec<Flag>) -> Vec<String> {
    flags.into_iter().map(|f| f.says).collect()
}

/// Every flag the summaries of one run raise; empty when the run is the paper's kind
/// of result (as far as these rules see). `mixtures_missing` lists the goals whose
/// mixture could not be fitted (fewer than two postures).
pub fn flags(
    repeatability: Option<&Repeatability>,
    babbling: Option<&GoalBabbling>,
    cut: Option<&OutlierCut>,
    cma: Option<&CmaBabbling>,
    mixtures_missing: &[u32],
) -> Vec<Flag> {
    let cm = |m: f64| format!("{:.2} cm", m * 100.0);
    let mut out = Vec::new();
    let with_feedback = [
        babbling.filter(|b| b.xc_feedback.goals > 0).map(|b| ("X_C", b.xc_feedback.mean_m)),
        cut.filter(|c| c.xs_feedback.goals > 0).map(|c| ("X_S", c.xs_feedback.mean_m)),
    ];
    let d = repeatability.map(|r| r.d_m).filter(|d| d.is_finite() && *d > 0.0);
    for (set, error) in with_feedback.into_iter().flatten() {
        let Some(d) = d.filter(|d| error > FAR_ABOVE_D * d) else { continue };
        out.push(Flag {
            kind: "far-above-d",
            says: format!(
                "not a learned model: the mean error on {set} with feedback is {} = {:.0} D, the arm's \
                 repeatability D being {} (flagged above {FAR_ABOVE_D} D; the paper: 1.5 D)",
                cm(error),
                error / d,
                cm(d)
            ),
        });
    }
    if let Some(b) = babbling
        && let (Some(first), Some(last)) = (b.curve.first(), b.curve.last())
        && first.samples == 0
        && last.samples > 0
        && first.mean_m.is_finite()
        && last.mean_m > LEARNED_SHARE * first.mean_m
    {
        out.push(Flag {
            kind: "did-not-learn",
            says: format!(
                "goal babbling did not learn: the open-loop error on X_C went from {} at 0 samples (the home \
                 posture for every goal) to {} after {} ({:.0} % of the start; flagged above {:.0} %)",
                cm(first.mean_m),
                cm(last.mean_m),
                last.samples,
                100.0 * last.mean_m / first.mean_m,
                100.0 * LEARNED_SHARE
            ),
        });
    }
    let mut worse = |set: &str, open: f64, feedback: f64| {
        if open.is_finite() && feedback > (1.0 + WORSE) * open {
            out.push(Flag {
                kind: "feedback-worse",
                says: format!(
                    "the feedback controller made the error on {set} worse: {} open loop, {} with feedback \
                     (flagged above {:.0} % worse)",
                    cm(open),
                    cm(feedback),
                    100.0 * WORSE
                ),
            });
        }
    };
    if let Some(b) = babbling
        && let Some(last) = b.curve.last()
        && b.xc_feedback.goals > 0
    {
        worse("X_C", last.mean_m, b.xc_feedback.mean_m);
    }
    if let Some(c) = cut
        && c.xs_feedback.goals > 0
        && c.xs_open_loop.goals > 0
    {
        worse("X_S", c.xs_open_loop.mean_m, c.xs_feedback.mean_m);
    }
    if let Some(c) = cma
        && c.trials_reached_f_target < c.trials
    {
        out.push(Flag {
            kind: "cma-missed-f-target",
            says: format!(
                "{} of {} CMA-ES trials ended without reaching f* = {} ({} by the robot-time cap)",
                c.trials - c.trials_reached_f_target,
                c.trials,
                c.f_target,
                c.trials_ended_by_robot_time_cap
            ),
        });
    }
    if !mixtures_missing.is_empty() {
        let goals: Vec<String> = mixtures_missing.iter().map(u32::to_string).collect();
        out.push(Flag {
            kind: "no-mixture",
            says: format!(
                "no mixture for goal{} {}: fewer than two postures to fit (shown as \"none\", not 0)",
                if goals.len() == 1 { "" } else { "s" },
                goals.join(", ")
            ),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::summaries::{CurvePoint, ErrorSummary};

    fn errors(mean_m: f64) -> ErrorSummary {
        ErrorSummary { mean_m, median_m: mean_m, goals: 10 }
    }

    fn babbling(start: f64, end: f64, feedback: f64) -> GoalBabbling {
        let point = |samples, mean_m| CurvePoint { samples, mean_m, median_m: mean_m };
        GoalBabbling {
            goals_xc: 10,
            prototypes: 5,
            curve: vec![point(0, start), point(1000, end)],
            xc_feedback: errors(feedback),
            robot_time_s: 1.0,
            learning_time_s: 1.0,
            commands: 1,
            clamps: 0,
            flags: Vec::new(),
        }
    }

    fn d(d_m: f64) -> Repeatability {
        Repeatability { d_m, worst_posture_m: d_m, postures: 20, repeats: 20, commands: 400, robot_time_s: 80.0 }
    }

    fn kinds(f: &[Flag]) -> Vec<&str> {
        f.iter().map(|f| f.kind).collect()
    }

    #[test]
    fn the_papers_numbers_raise_nothing() {
        // Fig. 3's shape: 3.4 cm with feedback on X_C, D = 1.2 cm.
        let f = flags(Some(&d(0.012)), Some(&babbling(0.12, 0.045, 0.034)), None, None, &[]);
        assert!(f.is_empty(), "{f:?}");
    }

    #[test]
    fn myoarm_over_ros_raises_all_three() {
        // Issue 43: 34 → 28 cm open loop, 23 cm with feedback... and X_S worse with it.
        let cut = OutlierCut {
            goals_xc: 10,
            goals_xs: 5,
            removed_share: 0.5,
            radius_m: 0.02,
            xs_feedback: errors(0.29),
            xs_open_loop: errors(0.21),
            robot_time_s: 1.0,
            flags: Vec::new(),
        };
        let f = flags(Some(&d(0.0056)), Some(&babbling(0.34, 0.28, 0.23)), Some(&cut), None, &[]);
        assert_eq!(kinds(&f), ["far-above-d", "far-above-d", "did-not-learn", "feedback-worse"]);
        assert!(f[0].says.contains("X_C with feedback is 23.00 cm = 41 D"), "{}", f[0].says);
        assert!(f[1].says.contains("29.00 cm = 52 D"), "{}", f[1].says);
        assert!(f[3].says.contains("X_S worse: 21.00 cm open loop, 29.00 cm"), "{}", f[3].says);
    }

    #[test]
    fn each_rule_at_its_threshold() {
        // Exactly 10 D (and exactly half the start) is not flagged; just above is.
        // D = 2⁻⁶ m so that 10 D is exact.
        let d_exact = 0.015625;
        assert!(flags(Some(&d(d_exact)), Some(&babbling(0.4, 0.2, 0.15625)), None, None, &[]).is_empty());
        let f = flags(Some(&d(d_exact)), Some(&babbling(0.4, 0.2001, 0.1563)), None, None, &[]);
        assert_eq!(kinds(&f), ["far-above-d", "did-not-learn"]);
        // Without D (no repeatability stage) the D rule cannot speak.
        assert!(flags(None, Some(&babbling(0.2, 0.05, 5.0)), None, None, &[]).iter().all(|f| f.kind != "far-above-d"));
        let f = flags(None, None, None, None, &[7, 9]);
        assert_eq!(f[0].says, "no mixture for goals 7, 9: fewer than two postures to fit (shown as \"none\", not 0)");
    }
}
