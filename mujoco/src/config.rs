//! `[arm.mujoco]`: which model, which actuators babble commands, where the hand is
//! seen from, and when a command has settled.

use serde::{Deserialize, Serialize};

use crate::MujocoError;

/// A model file path, or `myo-sim:PATH` for a file of MyoSuite's `myo-sim` package
/// (its `models/` directory in the venv where MuJoCo is found), e.g.
/// `myo-sim:legacy/elbow/myoelbow_2dof6muscles.xml`.
pub const MYO_SIM: &str = "myo-sim:";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MujocoConfig {
    /// The MJCF model: the name of one built into babble ([`crate::BUILTIN`]: `myoarm`),
    /// a file's path, or [`MYO_SIM`]`PATH`.
    pub model: String,
    /// SHA-256 of the model file's bytes, filled when the pipeline loads and never
    /// written by hand: it keys the live stages, so an edited model reruns them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model_sha256: Option<String>,
    /// The actuators babble commands, in this order: names, or patterns with one `*`
    /// (`"*"`: every actuator, in the model's order).
    #[serde(default = "every_actuator")]
    pub actuators: Vec<String>,
    /// The control every other actuator holds.
    #[serde(default)]
    pub hold: f64,
    /// The site whose position is the hand marker.
    pub marker: String,
    /// The body whose frame positions are given in (the base marker's); `world` by default.
    #[serde(default = "world")]
    pub base: String,
    /// Physics step (s); the model's own when not given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timestep: Option<f64>,
    /// `euler`, `rk4`, `implicit` or `implicitfast`; the model's own when not given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub integrator: Option<String>,
    #[serde(default)]
    pub settle: Settle,
    /// Standard deviation of the camera's noise on each coordinate of the marker (m).
    #[serde(default = "camera_sd")]
    pub marker_noise_m: f64,
    /// The home posture, one control per commanded actuator; the middle of the range
    /// for every actuator when not given (as the PAM arm's home is the middle of its
    /// regulators' range, 0.2 of 0.4 MPa): goal babbling explores either way from it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home: Option<Vec<f64>>,
    /// What a control is: MuJoCo's muscle actuators take an excitation in [0, 1]
    /// (the activation follows it through the model's own dynamics).
    #[serde(default = "activation")]
    pub unit: String,
}

/// When a command has settled: once the hand has moved less than `still_m` over the
/// last `window_s` of simulated time, and at least `min_s` after the command; at most
/// `max_s` after it (the observation is then taken as it stands, and counted).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settle {
    pub min_s: f64,
    pub max_s: f64,
    pub window_s: f64,
    pub still_m: f64,
}

impl Default for Settle {
    fn default() -> Self {
        Settle { min_s: 0.2, max_s: 10.0, window_s: 0.2, still_m: 0.0002 }
    }
}

fn every_actuator() -> Vec<String> {
    vec!["*".into()]
}
fn world() -> String {
    "world".into()
}
fn camera_sd() -> f64 {
    0.001
}
fn activation() -> String {
    "activation".into()
}

/// Bounds every setting is checked against when the pipeline loads.
pub mod limits {
    /// Physics step (s): MuJoCo's muscle models need small steps; above 50 ms they diverge.
    pub const TIMESTEP: [f64; 2] = [1e-5, 0.05];
    /// Longest hold of one command (s).
    pub const MAX_S: [f64; 2] = [0.0, 120.0];
    /// The stillness distance (m).
    pub const STILL_M: [f64; 2] = [1e-7, 0.1];
    /// The camera's noise (m).
    pub const NOISE_M: [f64; 2] = [0.0, 0.05];
}

impl MujocoConfig {
    /// Every setting finite and within its bounds, before the model is opened.
    pub fn validate(&self) -> Result<(), MujocoError> {
        let check = |key: &'static str, v: f64, [lo, hi]: [f64; 2], unit: &'static str| {
            if v.is_finite() && (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(MujocoError::Setting {
                    key,
                    value: v.to_string(),
                    expected: format!("a value in [{lo}, {hi}] {unit}"),
                })
            }
        };
        if let Some(dt) = self.timestep {
            check("timestep", dt, limits::TIMESTEP, "s")?;
        }
        let s = &self.settle;
        check("settle.max_s", s.max_s, limits::MAX_S, "s")?;
        check("settle.min_s", s.min_s, [0.0, s.max_s], "s (at most settle.max_s)")?;
        check("settle.window_s", s.window_s, [0.0, s.max_s], "s (at most settle.max_s)")?;
        check("settle.still_m", s.still_m, limits::STILL_M, "m")?;
        check("marker_noise_m", self.marker_noise_m, limits::NOISE_M, "m")?;
        if !self.hold.is_finite() {
            return Err(MujocoError::Setting {
                key: "hold",
                value: self.hold.to_string(),
                expected: "a finite control".into(),
            });
        }
        if let Some(name) = &self.integrator {
            integrator_code(name)?;
        }
        if self.actuators.is_empty() {
            return Err(MujocoError::Setting {
                key: "actuators",
                value: "[]".into(),
                expected: "at least one actuator name or pattern (\"*\": all)".into(),
            });
        }
        if let Some(p) = self.actuators.iter().find(|p| p.matches('*').count() > 1) {
            return Err(MujocoError::Setting {
                key: "actuators",
                value: p.clone(),
                expected: "a name or a pattern with one `*`".into(),
            });
        }
        Ok(())
    }
}

/// MuJoCo's code of an integrator name.
pub fn integrator_code(name: &str) -> Result<i32, MujocoError> {
    use crate::layout::*;
    Ok(match name {
        "euler" => INT_EULER,
        "rk4" => INT_RK4,
        "implicit" => INT_IMPLICIT,
        "implicitfast" => INT_IMPLICITFAST,
        _ => {
            return Err(MujocoError::Setting {
                key: "integrator",
                value: name.into(),
                expected: "one of euler, rk4, implicit, implicitfast".into(),
            });
        }
    })
}

/// Whether `name` matches `pattern` (a name, or one `*` standing for any text).
pub fn matches(pattern: &str, name: &str) -> bool {
    match pattern.split_once('*') {
        None => pattern == name,
        Some((head, tail)) => name.len() >= head.len() + tail.len() && name.starts_with(head) && name.ends_with(tail),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> MujocoConfig {
        toml::from_str::<MujocoConfig>("model = \"a.xml\"\nmarker = \"hand\"").unwrap()
    }

    #[test]
    fn patterns_take_one_star() {
        assert!(matches("*", "DELT1"));
        assert!(matches("DELT*", "DELT1") && !matches("DELT*", "TRIlong"));
        assert!(matches("*long", "TRIlong") && matches("BIC*ort", "BICshort"));
        assert!(matches("PQ", "PQ") && !matches("PQ", "PQ2"));
        assert!(!matches("ab*ba", "aba"), "head and tail may not overlap");
    }

    #[test]
    fn defaults_are_valid_and_every_bound_is_named() {
        config().validate().unwrap();
        let mut c = config();
        c.settle.still_m = 0.0;
        assert!(c.validate().unwrap_err().to_string().contains("settle.still_m"));
        let mut c = config();
        c.timestep = Some(f64::NAN);
        assert!(c.validate().unwrap_err().to_string().contains("timestep"));
        let mut c = config();
        c.integrator = Some("verlet".into());
        assert!(c.validate().unwrap_err().to_string().contains("implicitfast"));
        let mut c = config();
        c.actuators = vec!["*a*".into()];
        assert!(c.validate().is_err());
        let e = toml::from_str::<MujocoConfig>("model = \"a.xml\"\nmarker = \"h\"\nsettle = { hold = 1 }").unwrap_err();
        assert!(e.to_string().contains("hold"), "{e}");
    }
}
