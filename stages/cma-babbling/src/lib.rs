//! # Stage `cma-babbling` (paper §V, Algorithm 1)
//!
//! Local online motor babbling: CMA-ES around any goal of X_S, started from a
//! feedback-controlled posture aimed at a neighbouring goal, with its step size from
//! the local samples of goal babbling; every evaluated posture within r of the goal
//! is motor abundance, Q_cma. The CMA-ES engine is the `babble-cmaes` library, which
//! knows nothing of arms.

pub mod algorithm;
mod config;
mod goals;
mod stage;
mod summary;
mod tables;

pub use config::{CmaBabbling, CmaBabblingConfig, KIND};
pub use goals::{GoalSelection, select_goals, select_goals_paper};
