//! # Stages `gmm-fit` and `gmm-evaluate` (paper §V-B, V-C)
//!
//! Gaussian mixtures fitted by EM ([`em`]) to each goal's local postures — the
//! baseline Q_x̂ of goal babbling and Q_cma of CMA-ES babbling — with the number of
//! components chosen by the lowest BIC ([`sweep`]), sampled (`gmm-fit`, offline, so it
//! reruns in parallel with other settings), then forwarded on the arm and compared
//! (`gmm-evaluate`, live). `gmm-table` fits the same mixtures to one posture column of
//! any table (an ingested recording, say); `babble gmm` does it for any Parquet file.

pub mod em;
mod evaluate;
pub mod kernels;
pub mod kmeans;
mod stage;
pub mod sweep;
mod table_stage;
pub mod tables;

pub use evaluate::{GmmEvaluate, GmmEvaluateConfig, KIND as EVALUATE_KIND};
pub use stage::{GmmFit, GmmFitConfig, KIND as FIT_KIND, check_em};
pub use table_stage::{GmmTable, GmmTableConfig, KIND as TABLE_KIND};
