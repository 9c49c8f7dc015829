//! # Stage `outlier-cut` (paper §IV-B)
//!
//! Forcing a convex hull on a non-convex workspace puts unreachable goals into X_C.
//! The learned prototypes show where the arm actually went: with S the union of the
//! prototype spheres (radius r), X_S = S ∩ X_C. This stage is the only place X_S is
//! cut. The cut is a pure function of the stored model and goal tables; the stage then
//! evaluates the model with the feedback controller on X_S, as the paper does with its
//! 94 goals, on the arm.

use babble_arm::Annotation;
use babble_model::errors::summary as stats;
use babble_model::{Evaluation, Feedback, dist2, load_model};
use babble_schemas::goal_babbling::{EVALUATION as XC_EVALUATION, MODEL, evaluation};
use babble_schemas::goal_space::{GOALS, goals};
use babble_schemas::outlier_cut::xs;
use babble_schemas::outlier_cut::{EVALUATION, XS};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutlierCutConfig {
    /// Sphere radius (m); the model's prototype radius r when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Feedback controller gain α (eq. 8) of the evaluation on X_S (paper: 0.05).
    pub feedback_gain: f64,
    /// Feedback controller steps per goal (paper: T = 30).
    pub feedback_steps: usize,
    /// Anti-windup: largest target shift of the feedback controller (m). None: eq. 8
    /// as written, which has no bound.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feedback_max_shift: Option<f64>,
}

impl Default for OutlierCutConfig {
    fn default() -> Self {
        // The settings goal babbling evaluates X_C with, so the two errors compare.
        OutlierCutConfig { radius: None, feedback_gain: 0.05, feedback_steps: 30, feedback_max_shift: None }
    }
}

pub struct OutlierCut {
    pub config: OutlierCutConfig,
}

pub const KIND: StageKind = StageKind::of::<OutlierCut>();

impl Kind for OutlierCut {
    const NAME: &'static str = "outlier-cut";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::OutlierCut;
    type Config = OutlierCutConfig;

    fn new(config: OutlierCutConfig) -> Result<Self, ConfigError> {
        if let Some(r) = config.radius
            && !(r.is_finite() && r > 0.0)
        {
            return Err(ConfigError::key("radius", format!("{r}: give a positive radius in metres")));
        }
        if !(config.feedback_gain.is_finite() && config.feedback_gain >= 0.0) {
            return Err(ConfigError::key("feedback_gain", format!("{}: must be a number ≥ 0", config.feedback_gain)));
        }
        if let Some(m) = config.feedback_max_shift
            && !(m.is_finite() && m > 0.0)
        {
            return Err(ConfigError::key("feedback_max_shift", format!("{m}: must be a positive number")));
        }
        use babble_stage::{check_at_most, limits};
        babble_stage::check_count("feedback_steps", config.feedback_steps, limits::FEEDBACK_STEPS, "paper: 30")?;
        check_at_most("radius", config.radius.unwrap_or(0.0), limits::RADIUS_MAX, "m")?;
        check_at_most("feedback_max_shift", config.feedback_max_shift.unwrap_or(0.0), limits::DISTANCE_MAX, "m")?;
        Ok(OutlierCut { config })
    }

    fn config(&self) -> &OutlierCutConfig {
        &self.config
    }
}

/// X_S: the goals within `radius` of a prototype centre, with that distance.
pub fn cut(goals: &[(u32, [f64; 3])], centres: &[[f64; 3]], radius: f64) -> Vec<(u32, [f64; 3], f64)> {
    goals
        .iter()
        .filter_map(|&(id, p)| {
            let d = centres.iter().map(|c| dist2(p, *c)).fold(f64::INFINITY, f64::min).sqrt();
            (d <= radius).then_some((id, p, d))
        })
        .collect()
}

impl Stage for OutlierCut {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&GOALS, &MODEL, &XC_EVALUATION]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&XS, &EVALUATION]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let model = load_model(ctx.input(&MODEL)?)
            .map_err(|e| StageError::Insufficient { table: MODEL.id(), message: e.to_string() })?;
        let radius = c.radius.unwrap_or(model.params.radius);
        let goal_table = ctx.input(&GOALS)?;
        let xc: Vec<(u32, [f64; 3])> = goal_table
            .get(goals::GOAL)?
            .iter()
            .copied()
            .zip(goal_table.points(goals::X, goals::Y, goals::Z)?)
            .collect();
        let xs = cut(&xc, &model.centres, radius);

        // Open loop on X_S, from goal babbling's last checkpoint, to set feedback against.
        let e = ctx.input(&XC_EVALUATION)?;
        let (checkpoint, fb, goal, error) = (
            e.get(evaluation::CHECKPOINT)?,
            e.get(evaluation::FEEDBACK)?,
            e.get(evaluation::GOAL)?,
            e.get(evaluation::ERROR)?,
        );
        let last = checkpoint.iter().copied().max().unwrap_or(0);
        let xs_open: Vec<f64> = (0..e.rows())
            .filter(|&r| checkpoint[r] == last && !fb[r] && xs.iter().any(|g| g.0 == goal[r]))
            .map(|r| error[r])
            .collect();

        let mut arm = ctx.open_arm()?;
        let points: Vec<[f64; 3]> = xs.iter().map(|g| g.1).collect();
        arm.annotate(&Annotation::Spheres {
            ns: "goal_space/X_S",
            centres: &points,
            radii: &vec![0.006; points.len()],
            rgba: [0.1, 0.8, 0.2, 0.9],
        })?;
        arm.event("phase", serde_json::json!({ "phase": "feedback", "set": "X_S", "samples": last }).to_string())?;
        let settings = Feedback {
            gain: c.feedback_gain,
            steps: c.feedback_steps,
            max_shift: c.feedback_max_shift.unwrap_or(f64::INFINITY),
        };
        let goals_xs: Vec<(u32, [f64; 3])> = xs.iter().map(|&(id, p, _)| (id, p)).collect();
        let mut evaluation = Evaluation::default();
        let err = evaluation.run(&mut arm, &model, last as usize, "X_S", &goals_xs, Some(settings))?;
        let n = xs.len();
        let ids: Vec<u32> = xs.iter().map(|g| g.0).collect();
        let mut summary = summaries::OutlierCut {
            goals_xc: xc.len(),
            goals_xs: n,
            removed_share: if xc.is_empty() { 0.0 } else { 1.0 - n as f64 / xc.len() as f64 },
            radius_m: radius,
            xs_feedback: stats(&err),
            xs_open_loop: stats(&xs_open),
            robot_time_s: arm.robot_time(),
            flags: Vec::new(),
        };
        summary.flags =
            babble_schemas::verdict::says(babble_schemas::verdict::flags(None, None, Some(&summary), None, &[]));
        let summary = summary.to_json();
        let xs_table = Table::new(
            &XS,
            0,
            vec![
                xs::GOAL.with(ids),
                xs::X.with(points.iter().map(|p| p[0]).collect()),
                xs::Y.with(points.iter().map(|p| p[1]).collect()),
                xs::Z.with(points.iter().map(|p| p[2]).collect()),
                xs::NEAREST.with(xs.iter().map(|g| g.2).collect()),
            ],
        )?;
        Ok(Outputs { tables: vec![xs_table, evaluation.table(&EVALUATION)?], summary })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cut_keeps_the_goals_inside_some_sphere_with_their_distance() {
        let goals = [(0, [0.0, 0.0, 0.0]), (1, [0.05, 0.0, 0.0]), (7, [0.0, 0.021, 0.0])];
        let centres = [[0.0, 0.0, 0.01], [0.05, 0.0, 0.019]];
        let xs = cut(&goals, &centres, 0.02);
        assert_eq!(xs.iter().map(|g| g.0).collect::<Vec<_>>(), vec![0, 1]);
        assert!((xs[0].2 - 0.01).abs() < 1e-15 && (xs[1].2 - 0.019).abs() < 1e-15);
    }

    #[test]
    fn bad_settings_are_named() {
        for (key, value) in [("radius", -1.0), ("feedback_gain", -0.1), ("feedback_max_shift", 0.0)] {
            let e = (KIND.build)(serde_json::json!({ key: value })).err().unwrap();
            assert_eq!(e.key.as_deref(), Some(key), "{e}");
        }
        let e = (KIND.build)(serde_json::json!({ "feedback_steps": 0 })).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("feedback_steps"));
    }
}
