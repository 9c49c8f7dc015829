//! Progress bars for stages: rate and ETA on a terminal, nothing when quiet. A live
//! stage's bar also shows the robot time spent and left at the arm's command rate (what
//! the person by the valve waits for), and the stage's current mean error.

use std::sync::{Arc, Mutex};

use babble_stage::Progress;
use indicatif::{ProgressBar, ProgressStyle};

use crate::arms::RobotClock;

pub struct Bar {
    bar: ProgressBar,
    /// The live stage's arms, counting commands.
    clock: Option<Arc<RobotClock>>,
    error: Mutex<Option<f64>>,
}

/// `h:mm:ss`.
fn clock_time(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    format!("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
}

/// The line beside a live stage's bar: robot time so far, the time left if the rest
/// costs what the part done did, and the current mean error.
pub fn robot_time(commands: u64, period: f64, done: u64, len: u64, error_m: Option<f64>) -> String {
    let spent = commands as f64 * period;
    let mut out = format!("robot {}", clock_time(spent));
    if done > 0 && len >= done {
        out.push_str(&format!(" · {} left", clock_time(spent / done as f64 * (len - done) as f64)));
    }
    if let Some(e) = error_m {
        out.push_str(&format!(" · error {:.2} cm", 100.0 * e));
    }
    out
}

impl Bar {
    fn refresh(&self) {
        if let Some(clock) = &self.clock {
            let error = *self.error.lock().expect("no panics under the lock");
            let len = self.bar.length().unwrap_or(0);
            self.bar.set_message(robot_time(clock.commands(), clock.period(), self.bar.position(), len, error));
        }
    }
}

impl Progress for Bar {
    fn inc(&self, n: u64) {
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
        *self.error.lock().expect("no panics under the lock") = mean_m.is_finite().then_some(mean_m);
        self.refresh();
    }
}

pub fn bar(stage: &str, len: u64, unit: &str, quiet: bool, clock: Option<Arc<RobotClock>>) -> Box<dyn Progress> {
    if quiet {
        return Box::new(Bar { bar: ProgressBar::hidden(), clock: None, error: Mutex::new(None) });
    }
    let pb = ProgressBar::new(len);
    let template = format!("{{prefix:>14}} [{{bar:32}}] {{pos}}/{{len}} {unit} · {{per_sec}} · ETA {{eta}} · {{msg}}");
    pb.set_style(ProgressStyle::with_template(&template).expect("valid template").progress_chars("=> "));
    pb.set_prefix(stage.to_string());
    let bar = Bar { bar: pb, clock, error: Mutex::new(None) };
    bar.refresh();
    Box::new(bar)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn robot_time_is_commands_at_the_command_rate_and_the_rest_at_the_same_cost() {
        // 6000 commands at 5 Hz for 2000 of 20 000 samples: 20 min spent, 3 h left.
        assert_eq!(robot_time(6000, 0.2, 2000, 20_000, None), "robot 0:20:00 · 3:00:00 left");
        assert_eq!(robot_time(0, 0.2, 0, 100, Some(0.0234)), "robot 0:00:00 · error 2.34 cm");
        assert_eq!(robot_time(18_001, 0.2, 10, 10, None), "robot 1:00:00 · 0:00:00 left");
    }
}
