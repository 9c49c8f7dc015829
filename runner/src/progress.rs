//! Progress bars for stages: rate and ETA on a terminal, nothing when quiet. A live
//! stage's bar also shows the robot time spent and left at the arm's command rate (what
//! the person by the valve waits for), and the stage's current mean error. Quiet or
//! not, a bar feeds the stage's [`StageStatus`], which its arms' view reports on ROS
//! and in the log.

use std::sync::Arc;

use babble_arm::ProgressReport;
use babble_log::StageStatus;
use babble_stage::Progress;
use indicatif::{ProgressBar, ProgressStyle};

pub struct Bar {
    bar: ProgressBar,
    stage: String,
    status: Arc<StageStatus>,
    /// A live stage's bar shows the robot time.
    robot: bool,
}

impl Bar {
    fn refresh(&self) {
        if self.robot && !self.bar.is_hidden() {
            let s = &self.status;
            let len = self.bar.length().unwrap_or(0);
            let report =
                ProgressReport::new(&self.stage, self.bar.position(), len, "", s.commands(), s.period(), s.error());
            self.bar.set_message(report.robot_line());
        }
    }
}

impl Progress for Bar {
    fn inc(&self, n: u64) {
        self.status.advance(n);
        self.bar.inc(n);
        // A message per step would cost more than the step on the simulator.
        let len = self.bar.length().unwrap_or(0);
        if self.bar.position().is_multiple_of((len / 500).max(1)) {
            self.refresh();
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }

    fn set_error(&self, mean_m: f64) {
        self.status.set_error(mean_m);
        self.refresh();
    }
}

/// A bar of `len` `unit`s for `stage`; `robot`: show the robot time (a live stage).
pub fn bar(stage: &str, len: u64, unit: &str, quiet: bool, status: Arc<StageStatus>, robot: bool) -> Box<dyn Progress> {
    status.start(len, unit);
    let pb = if quiet { ProgressBar::hidden() } else { ProgressBar::new(len) };
    let template = format!("{{prefix:>14}} [{{bar:32}}] {{pos}}/{{len}} {unit} · {{per_sec}} · ETA {{eta}} · {{msg}}");
    pb.set_style(ProgressStyle::with_template(&template).expect("valid template").progress_chars("=> "));
    pb.set_prefix(stage.to_string());
    let bar = Bar { bar: pb, stage: stage.into(), status, robot };
    bar.refresh();
    Box::new(bar)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quiet_bar_still_feeds_the_stage_status() {
        let status = Arc::new(StageStatus::new());
        status.set_period(0.2);
        let b = bar("goal-babbling", 10, "samples", true, status.clone(), true);
        b.inc(3);
        b.set_error(0.05);
        let r = status.report("goal-babbling").unwrap();
        assert_eq!((r.done, r.total, r.unit.as_str(), r.error_m), (3, 10, "samples", Some(0.05)));
    }
}
