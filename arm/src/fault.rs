//! Rehearsing failures on the simulator: a connection that drops after a given number
//! of commands, so the stop-and-hold path and `--resume` are exercised without a robot.

use crate::boundary::{Observation, Plant};
use crate::error::ArmError;
use crate::layer::PlantLayer;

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

impl PlantLayer for DropsConnection {
    fn inner(&self) -> &dyn Plant {
        &*self.inner
    }

    fn inner_mut(&mut self) -> &mut dyn Plant {
        &mut *self.inner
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PlanarArm;

    #[test]
    fn fails_from_the_command_after_the_limit() {
        let mut p = DropsConnection::new(Box::new(PlanarArm::new(2, 0.5)), 2);
        let q = vec![0.2; p.info().n_muscles()];
        assert!(Plant::apply(&mut p, &q).is_ok());
        assert!(Plant::apply(&mut p, &q).is_ok());
        assert!(matches!(Plant::apply(&mut p, &q), Err(ArmError::ConnectionLost(_))));
    }
}
