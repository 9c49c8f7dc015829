//! # Stage `active-goal-babbling` (beyond the paper: its conclusion's next step)
//!
//! Directed goal babbling (`babble-babbler`'s loop: interpolated targets,
//! weights, exploratory noise, home returns) whose goals the learner sets itself: the
//! goal box, large enough for the whole task space, is split by a k-d tree as attempts
//! accumulate ([`tree`]), goals are drawn per leaf in proportion to learning progress
//! with a share of random leaves ([`goals`]), and the task space it found is the grid
//! of competent leaves the model reaches ([`task_space`]). It writes goal babbling's and
//! goal-space's contracts, so outlier-cut, CMA-ES babbling and the GMM stages run on it
//! unchanged, plus its attempts, regions and their history.

pub mod goals;
mod stage;
pub mod task_space;
pub mod tree;

pub use stage::{ActiveConfig, ActiveGoalBabbling, KIND};
