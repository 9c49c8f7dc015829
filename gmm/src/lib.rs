//! # babble-gmm: Gaussian mixtures by EM, P chosen by BIC
//!
//! Full-covariance mixtures with scikit-learn's semantics ([`em`]), over fused,
//! instruction-set-independent kernels ([`kernels`]) and k-means++ seeding
//! ([`kmeans`]); the BIC sweep over P, every (data set, P, restart) an independent
//! task with its own random stream ([`sweep`]); settings checked by one guard
//! ([`params`]); fits as the mixture contracts' tables ([`tables`]); the variational
//! Bayesian mixture, §V-B's other reading ([`variational`]). The stages
//! `gmm-fit` and `gmm-table`, `babble gmm`, and the studies all fit through here.

pub mod em;
pub mod kernels;
pub mod kmeans;
pub mod params;
pub mod sweep;
pub mod tables;
pub mod variational;

pub use em::{Fit, Gmm, GmmError, fit};
pub use params::{EmSettings, GmmParams, Init, Method, ParamError, WeightPrior, limits};
pub use sweep::{Dataset, Selection, chosen, fit_range, reported_components, sweep};
pub use tables::{DATASETS, FitRow, TableFit, components_table, fits_table};
pub use variational::fit_variational;
