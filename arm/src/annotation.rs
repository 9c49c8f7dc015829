//! What a stage adds beside the arm traffic, so a recording explains itself in Foxglove
//! and an operator can watch the run live: where the stage is, the 3-D context of its
//! goals, the scalars it tracks and how far it has come.

/// One annotation, passed down the plant chain ([`crate::Plant::annotate`]): a recording
/// plant logs it, the ROS arm publishes it, the other plants ignore it.
#[derive(Debug, Clone, PartialEq)]
pub enum Annotation<'a> {
    /// A named event with JSON data: `goal` (id, target), `phase`, `generation`…
    Event { name: &'a str, data: String },
    /// Spheres in the base frame: the goal space, the prototype spheres, selected goals.
    /// A later set of the same `ns` replaces the earlier one.
    Spheres { ns: &'a str, centres: &'a [[f64; 3]], radii: &'a [f64], rgba: [f32; 4] },
    /// Where the stage is heading: the goal of the current path and the target of the
    /// next command (m). A hint, sent every command: the view draws it decimated.
    Focus { goal: [f64; 3], target: [f64; 3] },
    /// Chunk `id` of a growing point cloud `ns` (replacing that chunk's earlier version),
    /// drawn as points `size` metres wide.
    Points { ns: &'a str, id: u32, points: &'a [[f64; 3]], size: f64, rgba: [f32; 4] },
    /// A scalar the stage tracks over time, in SI units: `error` (m), `sigma` (MPa).
    Metric { name: &'a str, value: f64 },
    /// How far the stage has come.
    Progress(&'a ProgressReport),
    /// The arm reports holding `reported` (MPa), not the last command sent: it was
    /// restarted, reconnected or moved by someone else, or a resumed run has just handed
    /// over to it. The safety layer bounds the next step from `reported`; a recording
    /// logs it so that a replay bounds the same steps from the same pressures.
    Rebase { reported: &'a [f64] },
}

/// The metrics stages report ([`Annotation::Metric`]); views plot them by these names.
pub mod metric {
    /// The stage's current mean reaching error (m), as its progress bar shows it.
    pub const ERROR: &str = "error";
    /// CMA-ES's step size σ after each generation (MPa).
    pub const SIGMA: &str = "sigma";
    pub const ALL: [&str; 2] = [ERROR, SIGMA];
}

/// A stage's progress as the person by the valve needs it: samples, robot time spent
/// and left at the arm's command rate, and the current mean error.
#[derive(Debug, Clone, PartialEq)]
pub struct ProgressReport {
    pub stage: String,
    /// Steps done of `total` (`unit`s: samples, postures, goals…).
    pub done: u64,
    pub total: u64,
    pub unit: String,
    /// Commands the stage's arms have answered.
    pub commands: u64,
    /// Robot time spent: the commands at the arm's command rate (s).
    pub robot_s: f64,
    /// Robot time left, if the rest costs what the part done did (s); None before the first step.
    pub remaining_s: Option<f64>,
    /// The stage's current mean reaching error (m), when it measures one.
    pub error_m: Option<f64>,
}

/// `h:mm:ss`.
pub fn clock_time(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    format!("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
}

impl ProgressReport {
    /// The report of `done` of `total` steps after `commands` commands of `period` s.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        stage: &str,
        done: u64,
        total: u64,
        unit: &str,
        commands: u64,
        period: f64,
        error_m: Option<f64>,
    ) -> Self {
        let robot_s = commands as f64 * period;
        let remaining_s = (done > 0 && total >= done).then(|| robot_s / done as f64 * (total - done) as f64);
        ProgressReport {
            stage: stage.into(),
            done,
            total,
            unit: unit.into(),
            commands,
            robot_s,
            remaining_s,
            error_m: error_m.filter(|e| e.is_finite()),
        }
    }

    /// `robot 0:20:00 · 3:00:00 left · error 3.05 cm`: what a terminal bar shows beside its count.
    pub fn robot_line(&self) -> String {
        let mut out = format!("robot {}", clock_time(self.robot_s));
        if let Some(left) = self.remaining_s {
            out.push_str(&format!(" · {} left", clock_time(left)));
        }
        if let Some(e) = self.error_m {
            out.push_str(&format!(" · error {:.2} cm", 100.0 * e));
        }
        out
    }

    /// The whole line: `2000/20000 samples · robot 0:20:00 · 3:00:00 left · error 3.05 cm`.
    pub fn line(&self) -> String {
        format!("{}/{} {} · {}", self.done, self.total, self.unit, self.robot_line())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn robot_time_is_commands_at_the_command_rate_and_the_rest_at_the_same_cost() {
        // 6000 commands at 5 Hz for 2000 of 20 000 samples: 20 min spent, 3 h left.
        let r = ProgressReport::new("goal-babbling", 2000, 20_000, "samples", 6000, 0.2, None);
        assert_eq!(r.robot_line(), "robot 0:20:00 · 3:00:00 left");
        assert_eq!(r.line(), "2000/20000 samples · robot 0:20:00 · 3:00:00 left");
        let r = ProgressReport::new("s", 0, 100, "samples", 0, 0.2, Some(0.0234));
        assert_eq!(r.robot_line(), "robot 0:00:00 · error 2.34 cm");
        assert_eq!(
            ProgressReport::new("s", 10, 10, "goals", 18_001, 0.2, None).robot_line(),
            "robot 1:00:00 · 0:00:00 left"
        );
        assert_eq!(ProgressReport::new("s", 1, 2, "goals", 1, 0.2, Some(f64::NAN)).error_m, None);
    }
}
