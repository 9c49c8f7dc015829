//! # Stage `goal-babbling` (paper §II, §IV)
//!
//! Learns the inverse model g(x) of the arm (`babble-model`) by directed goal babbling
//! (`babble-babbler`),
//! evaluates it open loop on X_C every few thousand samples, then with the
//! target-shifting feedback controller on X_C. Cutting X_C to X_S and evaluating X_S is
//! `outlier-cut`'s.

mod stage;

pub use stage::{GoalBabbling, GoalBabblingConfig, KIND};
