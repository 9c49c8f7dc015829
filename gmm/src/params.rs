//! EM settings, unchecked as a user gives them ([`EmSettings`]: a stage's configuration,
//! `babble gmm`'s flags) and checked ([`GmmParams`]), with one guard between them
//! ([`EmSettings::check`]), so a fit never sees a setting outside its range, and every
//! caller refuses the same values with the same words.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// How EM's responsibilities start.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Init {
    /// k-means++ seeding, then Lloyd (scikit-learn's default).
    Kmeans,
    /// Uniform random responsibilities, normalised per sample.
    Random,
}

/// How a mixture is estimated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Maximum-likelihood EM for every P, P by the lowest BIC: the paper's last sentence
    /// of §V-B ("updated using EM to maximize the likelihood", P by BIC).
    #[default]
    Em,
    /// A variational Bayesian mixture of `components_max` components (at most one per
    /// sample) under conjugate priors (scikit-learn's `BayesianGaussianMixture`): the
    /// posterior §V-B's "prior" and "Bayes rule" describe, its weights' prior pruning
    /// the components the data do not need, so no BIC sweep.
    Variational,
}

/// The variational mixture's prior on the weights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WeightPrior {
    /// A stick-breaking (truncated Dirichlet process) prior: scikit-learn's default.
    #[default]
    DirichletProcess,
    /// A symmetric Dirichlet distribution over the weights.
    DirichletDistribution,
}

/// Ceilings of the mixture settings. Each bounds what a setting makes the sweep hold or
/// repeat, so an absurd value is refused when the pipeline loads, not hours into a run.
pub mod limits {
    /// Mixture components tried: the BIC sweep fits every P up to this (paper: 10).
    pub const COMPONENTS: [usize; 2] = [1, 100];
    /// EM restarts per P.
    pub const N_INIT: [usize; 2] = [1, 1000];
    /// EM iterations per restart.
    pub const MAX_ITER: [usize; 2] = [1, 100_000];
    /// Covariance regularisation (MPa²): the whole pressure range squared is 0.16.
    pub const REG_COVAR_MAX: f64 = 1.0;
    /// The variational weights' concentration: from nearly none (prunes hardest) to
    /// a prior worth a million samples per component.
    pub const WEIGHT_CONCENTRATION: [f64; 2] = [1e-12, 1e6];
}

/// A setting [`EmSettings::check`] refuses: its key (as a stage's configuration names
/// it) and why, with the valid range.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("key `{key}`: {message}")]
pub struct ParamError {
    pub key: &'static str,
    pub message: String,
}

/// The settings of a BIC sweep, unchecked. Defaults are scikit-learn's
/// `GaussianMixture` and the paper's P ∈ [1, 10]. Embedded in the stage configurations
/// that fit mixtures (`#[serde(flatten)]`) under these keys.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EmSettings {
    /// Largest P fitted.
    pub components_max: usize,
    pub n_init: usize,
    pub max_iter: usize,
    /// Added to every covariance's diagonal (MPa²).
    pub reg_covar: f64,
    /// Convergence on |Δ mean log-likelihood| < tol.
    pub tol: f64,
    pub init: Init,
    /// `em` (the paper's reading, the default) or `variational`.
    pub method: Method,
    /// `variational` only: `dirichlet-process` (the default) or `dirichlet-distribution`.
    pub weight_prior: WeightPrior,
    /// `variational` only: the weights' concentration; unset: 1 / components_max
    /// (scikit-learn's default).
    pub weight_concentration: Option<f64>,
}

impl Default for EmSettings {
    fn default() -> Self {
        EmSettings {
            components_max: 10,
            n_init: 1,
            max_iter: 100,
            reg_covar: 1e-6,
            tol: 1e-3,
            init: Init::Kmeans,
            method: Method::Em,
            weight_prior: WeightPrior::DirichletProcess,
            weight_concentration: None,
        }
    }
}

impl EmSettings {
    /// The one guard from settings to parameters: every P from 1 reported.
    pub fn check(&self) -> Result<GmmParams, ParamError> {
        self.check_from(1)
    }

    /// The guard with P reported from `components_min` (the sweep fits from 1
    /// regardless, so seeds do not shift).
    pub fn check_from(&self, components_min: usize) -> Result<GmmParams, ParamError> {
        use limits::{COMPONENTS, MAX_ITER, N_INIT, REG_COVAR_MAX};
        count("components_max", self.components_max, COMPONENTS, "paper: P in [1, 10]")?;
        if components_min == 0 || components_min > self.components_max {
            return Err(ParamError {
                key: "components_min",
                message: format!("{components_min}: give 1 ≤ components_min ≤ components_max"),
            });
        }
        count("n_init", self.n_init, N_INIT, "EM restarts per P")?;
        count("max_iter", self.max_iter, MAX_ITER, "EM iterations per restart")?;
        let r = self.reg_covar;
        if !(r.is_finite() && (0.0..=REG_COVAR_MAX).contains(&r)) {
            return Err(ParamError {
                key: "reg_covar",
                message: format!("{r}: give a value in [0, {REG_COVAR_MAX}] MPa² (the whole range squared is 0.16)"),
            });
        }
        if !(self.tol.is_finite() && self.tol > 0.0) {
            return Err(ParamError { key: "tol", message: format!("{}: must be > 0", self.tol) });
        }
        if let Some(a) = self.weight_concentration {
            let [lo, hi] = limits::WEIGHT_CONCENTRATION;
            if !(a.is_finite() && (lo..=hi).contains(&a)) {
                return Err(ParamError {
                    key: "weight_concentration",
                    message: format!("{a}: give a value in [{lo:e}, {hi:e}], or leave it unset for 1 / components_max"),
                });
            }
            if self.method != Method::Variational {
                return Err(ParamError {
                    key: "weight_concentration",
                    message:
                        "only the variational mixture has a weight prior: set method = \"variational\" or remove it"
                            .into(),
                });
            }
        }
        if self.method != Method::Variational && self.weight_prior != WeightPrior::default() {
            return Err(ParamError {
                key: "weight_prior",
                message: "only the variational mixture has a weight prior: set method = \"variational\" or remove it"
                    .into(),
            });
        }
        if self.method == Method::Variational && components_min != 1 {
            return Err(ParamError {
                key: "components_min",
                message: format!(
                    "{components_min}: the variational mixture fits components_max components once (its prior \
                     prunes the unused), so there is no range of P to start from"
                ),
            });
        }
        Ok(GmmParams { settings: *self, components_min })
    }
}

fn count(key: &'static str, value: usize, [min, max]: [usize; 2], why: &str) -> Result<(), ParamError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ParamError { key, message: format!("{value}: give a whole number in [{min}, {max}] ({why})") })
    }
}

/// Checked EM settings: only [`EmSettings::check`] makes them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmmParams {
    settings: EmSettings,
    components_min: usize,
}

impl Default for GmmParams {
    /// scikit-learn's defaults, P in [1, 10].
    fn default() -> Self {
        GmmParams { settings: EmSettings::default(), components_min: 1 }
    }
}

impl GmmParams {
    pub fn settings(&self) -> &EmSettings {
        &self.settings
    }
    pub fn components_min(&self) -> usize {
        self.components_min
    }
    pub fn components_max(&self) -> usize {
        self.settings.components_max
    }
    pub fn n_init(&self) -> usize {
        self.settings.n_init
    }
    pub fn max_iter(&self) -> usize {
        self.settings.max_iter
    }
    pub fn reg_covar(&self) -> f64 {
        self.settings.reg_covar
    }
    pub fn tol(&self) -> f64 {
        self.settings.tol
    }
    pub fn init(&self) -> Init {
        self.settings.init
    }
    pub fn method(&self) -> Method {
        self.settings.method
    }
    pub fn weight_prior(&self) -> WeightPrior {
        self.settings.weight_prior
    }
    /// The variational weights' concentration α₀: given, else 1 / components_max.
    pub fn weight_concentration(&self) -> f64 {
        self.settings.weight_concentration.unwrap_or(1.0 / self.settings.components_max as f64)
    }
    /// The same settings with one restart (the sweep runs each restart as its own task).
    pub(crate) fn one_restart(&self) -> Self {
        GmmParams { settings: EmSettings { n_init: 1, ..self.settings }, ..*self }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_setting_out_of_range_is_named() {
        let bad = [
            ("components_max", EmSettings { components_max: 0, ..Default::default() }),
            ("components_max", EmSettings { components_max: 101, ..Default::default() }),
            ("n_init", EmSettings { n_init: 0, ..Default::default() }),
            ("max_iter", EmSettings { max_iter: 100_001, ..Default::default() }),
            ("reg_covar", EmSettings { reg_covar: f64::NAN, ..Default::default() }),
            ("reg_covar", EmSettings { reg_covar: -1e-9, ..Default::default() }),
            ("tol", EmSettings { tol: 0.0, ..Default::default() }),
            ("weight_concentration", EmSettings { weight_concentration: Some(0.5), ..Default::default() }),
            (
                "weight_concentration",
                EmSettings { method: Method::Variational, weight_concentration: Some(-1.0), ..Default::default() },
            ),
            ("weight_prior", EmSettings { weight_prior: WeightPrior::DirichletDistribution, ..Default::default() }),
        ];
        for (key, s) in bad {
            assert_eq!(s.check().unwrap_err().key, key, "{s:?}");
        }
        for min in [0, 11] {
            assert_eq!(EmSettings::default().check_from(min).unwrap_err().key, "components_min", "{min}");
        }
        assert_eq!(EmSettings::default().check_from(10).unwrap().components_min(), 10);
        assert_eq!(EmSettings::default().check().unwrap(), GmmParams::default());
        let vb = EmSettings { method: Method::Variational, ..Default::default() };
        assert_eq!(vb.check_from(2).unwrap_err().key, "components_min");
        assert_eq!(vb.check().unwrap().weight_concentration(), 0.1, "scikit-learn's 1 / n_components");
    }
}
