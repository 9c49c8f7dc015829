//! A plant wrapped around another: the recorder, the live view, a rehearsed fault, the
//! runner's command counter, a resumed stage's clock shift. Each overrides what it adds
//! and forwards the rest to the plant inside, so a new method of [`Plant`] is forwarded
//! by every layer at once instead of by hand in each.

use crate::boundary::{Annotation, ArmInfo, Clock, Observation, Plant};
use crate::error::ArmError;

/// A [`Plant`] layer: every method forwards to [`PlantLayer::inner_mut`] unless the
/// layer overrides it. Implementing it implements [`Plant`].
pub trait PlantLayer: Send {
    fn inner(&self) -> &dyn Plant;
    fn inner_mut(&mut self) -> &mut dyn Plant;

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        self.inner_mut().apply(command)
    }
    fn hold(&mut self) -> Result<(), ArmError> {
        self.inner_mut().hold()
    }
    fn clock(&self) -> Clock {
        self.inner().clock()
    }
    fn current_command(&mut self) -> Option<Vec<f64>> {
        self.inner_mut().current_command()
    }
    fn save_state(&self) -> Option<String> {
        self.inner().save_state()
    }
    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        self.inner_mut().annotate(annotation)
    }
}

impl<L: PlantLayer> Plant for L {
    fn info(&self) -> &ArmInfo {
        self.inner().info()
    }
    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        PlantLayer::apply(self, command)
    }
    fn hold(&mut self) -> Result<(), ArmError> {
        PlantLayer::hold(self)
    }
    fn clock(&self) -> Clock {
        PlantLayer::clock(self)
    }
    fn current_command(&mut self) -> Option<Vec<f64>> {
        PlantLayer::current_command(self)
    }
    fn save_state(&self) -> Option<String> {
        PlantLayer::save_state(self)
    }
    fn annotate(&mut self, annotation: &Annotation) -> Result<(), ArmError> {
        PlantLayer::annotate(self, annotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PlanarArm;

    /// Counts commands and forwards everything else.
    struct Counting {
        inner: Box<dyn Plant>,
        applied: u32,
    }

    impl PlantLayer for Counting {
        fn inner(&self) -> &dyn Plant {
            &*self.inner
        }
        fn inner_mut(&mut self) -> &mut dyn Plant {
            &mut *self.inner
        }
        fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
            self.applied += 1;
            self.inner.apply(command)
        }
    }

    #[test]
    fn a_layer_forwards_what_it_does_not_override() {
        let mut layered = Counting { inner: Box::new(PlanarArm::new(4, 0.5)), applied: 0 };
        let mut direct: Box<dyn Plant> = Box::new(PlanarArm::new(4, 0.5));
        let q = vec![0.1; direct.info().n_muscles()];
        assert_eq!(Plant::apply(&mut layered, &q).unwrap().x, direct.apply(&q).unwrap().x);
        assert_eq!(layered.applied, 1);
        assert_eq!(Plant::current_command(&mut layered), direct.current_command());
        assert_eq!(Plant::save_state(&layered), direct.save_state());
        assert_eq!(Plant::clock(&layered), direct.clock());
        assert_eq!(layered.info().n_muscles(), direct.info().n_muscles());
    }
}
