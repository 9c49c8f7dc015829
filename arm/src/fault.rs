//! Rehearsing failures on the simulator: a connection that drops after a given number
//! of commands, so the stop-and-hold path and `--resume` are exercised without a robot.

use crate::boundary::{Annotation, ArmInfo, Clock, Observation, Plant};
use crate::error::ArmError;

pub struct DropsConnection {
    inner: Box<dyn Plant>,
    after: u64,
    sent: u64,
}

impl DropsConnection {
    /// `inner`, answering the first `after` commands and failing every later one.
    pub fn new(inner: Box<dyn Plant>, after: u64) -> Self {
        DropsConnection { inner, after, sent: 0 }
    }
}

impl Plant for DropsConnection {
    fn info(&self) -> &ArmInfo {
        self.inner.info()
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        self.sent += 1;
        if self.sent > self.after {
            return Err(ArmError::ConnectionLost(format!(
                "rehearsed disconnection after {} commands (arm.disconnect_after)",
                self.after
            )));
        }
        self.inner.apply(command)
    }

    fn hold(&mut self) -> Result<(), ArmError> {
        self.inner.hold()
    }

    fn clock(&self) -> Clock {
        self.inner.clock()
    }

    fn current_command(&mut self) -> Option<Vec<f64>> {
        self.inner.current_command()
    }

    fn save_state(&self) -> Option<String> {
        self.inner.save_state()
    }

    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        self.inner.annotate(annotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PlanarArm;

    #[test]
    fn fails_from_the_command_after_the_limit() {
        let mut p = DropsConnection::new(Box::new(PlanarArm::new(2, 0.5)), 2);
        let q = vec![0.2; p.info().n_muscles()];
        assert!(p.apply(&q).is_ok());
        assert!(p.apply(&q).is_ok());
        assert!(matches!(p.apply(&q), Err(ArmError::ConnectionLost(_))));
    }
}
