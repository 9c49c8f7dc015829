//! Evaluating the inverse model on the arm: open loop, and with the target-shifting
//! feedback controller of eq. 8,  x̂_0 = x*,  x̂_{t+1} = x̂_t + α·(x* − x_t).
//!
//! The controller integrates the error, and part of the error of a goal in X_C may
//! be unreachable (X_C is a forced convex hull): integrating it would carry x̂ ever
//! further from where the model was trained. The shift ‖x̂ − x*‖ is therefore bounded
//! (anti-windup), by default to twice the prototype radius.

use babble_arm::{Arm, ArmError};

use crate::llm::{Llm, dist2};

/// One reach of the model for one goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Reach {
    pub x: [f64; 3],
    pub q: Vec<f64>,
    pub error: f64,
    pub t: f64,
}

/// Send g(x*) (through via-points within the step bound) and see where the marker goes.
pub fn reach(arm: &mut Arm, model: &Llm, goal: [f64; 3]) -> Result<Reach, ArmError> {
    let steps = arm.reach(&model.predict(goal))?;
    let o = &steps.last().expect("at least one step").observation;
    Ok(Reach { x: o.x, q: o.q.clone(), error: dist2(goal, o.x).sqrt(), t: o.t })
}

/// The feedback controller's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Feedback {
    /// Gain α.
    pub gain: f64,
    pub steps: usize,
    /// Largest shift ‖x̂ − x*‖ (m).
    pub max_shift: f64,
}

/// Every reach of a feedback run, in order; the last is the controller's result.
/// Aimed at `goal` from the start target `start` (Algorithm 1 starts at a neighbour).
pub fn feedback_from(
    arm: &mut Arm,
    model: &Llm,
    goal: [f64; 3],
    start: [f64; 3],
    fb: Feedback,
) -> Result<Vec<Reach>, ArmError> {
    let mut shifted = start;
    let mut trace = Vec::with_capacity(fb.steps);
    for _ in 0..fb.steps.max(1) {
        let mut r = reach(arm, model, shifted)?;
        // The error that matters is to the goal, not to the shifted target the model was asked for.
        r.error = dist2(goal, r.x).sqrt();
        for k in 0..3 {
            shifted[k] += fb.gain * (goal[k] - r.x[k]);
        }
        let d = dist2(shifted, goal).sqrt();
        if d > fb.max_shift {
            for k in 0..3 {
                shifted[k] = goal[k] + (shifted[k] - goal[k]) * fb.max_shift / d;
            }
        }
        trace.push(r);
    }
    Ok(trace)
}

/// [`feedback_from`] starting at the goal itself (eq. 8).
pub fn feedback(arm: &mut Arm, model: &Llm, goal: [f64; 3], fb: Feedback) -> Result<Vec<Reach>, ArmError> {
    feedback_from(arm, model, goal, goal, fb)
}
