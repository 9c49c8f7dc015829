//! The simulated PAM arm.
//!
//! One command period (0.2 s at 5 Hz) is simulated as:
//! 1. **Regulator**: each muscle's measured pressure relaxes to its command with
//!    time constant τ (first order, exact over the period), plus sensor noise,
//!    always inside [0, 0.4] MPa. The skeleton feels the measured pressure.
//! 2. **Creep** (non-stationarity): each PAM's force gain drifts slowly over robot
//!    time, g_i(t) = 1 + A·sin(2πt/T_i + φ_i), as braided sleeves creep.
//! 3. **Statics**: the frictionless equilibrium θ_eq is found by damped Newton from
//!    the current posture ([`equilibrium`]).
//! 4. **Joint friction**: a joint moves only as far as its Coulomb friction torque
//!    f_j lets it: θ_j ← θ_j + shrink(θ_eq,j − θ_j, f_j / k_j) with k_j the joint's
//!    effective stiffness at θ_eq — the per-joint play operator, the standard
//!    quasi-static model of dry friction (rate-independent hysteresis).
//! 5. **Camera**: the marker position plus tracking noise, larger in depth (x).
//!
//! Nothing reads the wall clock; robot time advances by one period per command,
//! and all noise comes from ChaCha streams derived from the arm's seed.

pub mod equilibrium;
pub mod muscle;
pub mod preset;
pub mod preset_file;
pub mod skeleton;
pub mod stiffness;

use rand::RngExt;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use crate::boundary::{ArmInfo, MuscleInfo, Observation, PRESSURE_MAX, PRESSURE_MIN, Plant};
use crate::error::{ArmError, ParamError};
use equilibrium::Statics;
use skeleton::{Angles, N_JOINTS};

pub const N_MUSCLES: usize = 24;

/// Everything that distinguishes one simulated arm from another, besides its body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimParams {
    /// Commands per second (Hz).
    pub command_rate_hz: f64,
    /// Regulator time constant (s).
    pub regulator_tau: f64,
    /// Regulator pressure noise, standard deviation (MPa).
    pub pressure_noise: f64,
    /// Camera noise standard deviation in depth x, and its bound (m).
    pub camera_noise_depth: f64,
    pub camera_bound_depth: f64,
    /// Camera noise standard deviation in y and z, and its bound (m).
    pub camera_noise_lateral: f64,
    pub camera_bound_lateral: f64,
    /// Scales every joint's friction torque (1 = the body's values).
    pub friction_scale: f64,
    /// Creep amplitude A of the force gain (0 = stationary).
    pub creep_amplitude: f64,
    /// Creep periods are drawn uniformly from this range (s).
    pub creep_period: [f64; 2],
    /// Probability that the camera loses the marker on a command.
    pub marker_dropout: f64,
    /// Scales every joint's passive stiffness (1 = the body's values): springs, tendons.
    pub stiffness_scale: f64,
    /// Scales every muscle's moment arms (1 = the body's values): where the tendons
    /// attach, so both the torque a force makes and how fast a joint stretches the PAM.
    pub moment_scale: f64,
    /// Constant offset (m) of the camera's marker position from the body's: where the
    /// tracker's base frame sits relative to the arm's first joint.
    pub marker_offset: [f64; 3],
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams::paper()
    }
}

impl SimParams {
    /// Calibrated to the paper's arm (see the crate README for the figures reached).
    pub fn paper() -> Self {
        SimParams {
            command_rate_hz: 5.0,
            regulator_tau: 0.04,
            pressure_noise: 0.001,
            camera_noise_depth: 0.004,
            camera_bound_depth: 0.01,
            camera_noise_lateral: 0.0003,
            camera_bound_lateral: 0.001,
            friction_scale: 1.0,
            creep_amplitude: 0.03,
            creep_period: [1800.0, 7200.0],
            marker_dropout: 0.0,
            stiffness_scale: 1.0,
            moment_scale: 1.0,
            marker_offset: [0.0; 3],
        }
    }

    /// `paper` without non-stationarity.
    pub fn stationary() -> Self {
        SimParams { creep_amplitude: 0.0, ..SimParams::paper() }
    }

    /// The paper's robot: `paper` matched to the paper's published §IV statistics
    /// (arm/presets/paper-robot.toml, written by `babble calibrate --statistics`; §V held out).
    pub fn paper_robot() -> Self {
        preset_file::PresetFile::parse(PAPER_ROBOT).expect("the shipped paper-robot preset parses").params
    }

    /// A built-in preset by name, or a preset file (`file:PATH`, as `babble calibrate`
    /// writes them), each checked against [`SimParams::validate`].
    pub fn preset(name: &str) -> Result<Self, ArmError> {
        let params = match name {
            "paper" => Self::paper(),
            "stationary" => Self::stationary(),
            "paper-robot" => Self::paper_robot(),
            _ => match name.strip_prefix(preset_file::PREFIX) {
                Some(path) => preset_file::PresetFile::read(std::path::Path::new(path))?.params,
                None => {
                    return Err(ArmError::Unknown {
                        kind: "sim preset",
                        name: name.into(),
                        valid: format!("{}, file:PATH (a preset file)", PRESETS.join(", ")),
                    });
                }
            },
        };
        params.validate().map_err(|e| ArmError::Preset(format!("preset `{name}`: {e}")))?;
        Ok(params)
    }

    /// Every parameter inside the range the model is meant for, refused by name before
    /// an arm is opened: a preset file is user input like any pipeline setting.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (key, value, [lo, hi], unit) in self.ranges() {
            if !(value.is_finite() && (lo..=hi).contains(&value)) {
                return Err(ParamError::OutOfRange { key, value, lo, hi, unit });
            }
        }
        if !(self.creep_period[1].is_finite() && self.creep_period[1] >= self.creep_period[0]) {
            return Err(ParamError::CreepPeriod(self.creep_period));
        }
        if let Some(v) = self.marker_offset.iter().find(|v| !(v.is_finite() && v.abs() <= 2.0)) {
            return Err(ParamError::MarkerOffset(*v));
        }
        Ok(())
    }

    /// The unit of a parameter, by its key (`""` for a factor, a fraction or a
    /// probability); None for a key the simulated arm does not have.
    pub fn unit(key: &str) -> Option<&'static str> {
        match key {
            "marker_offset" => Some("m"),
            _ => Self::paper().ranges().into_iter().find(|r| r.0 == key).map(|r| r.3),
        }
    }

    /// Each numeric parameter's key, value, range and unit (`creep_period` by its
    /// shorter end; its order is checked apart).
    fn ranges(&self) -> [(&'static str, f64, [f64; 2], &'static str); 13] {
        [
            ("command_rate_hz", self.command_rate_hz, [0.01, 1000.0], "Hz"),
            ("regulator_tau", self.regulator_tau, [1e-4, 10.0], "s"),
            ("pressure_noise", self.pressure_noise, [0.0, 0.05], "MPa"),
            ("camera_noise_depth", self.camera_noise_depth, [0.0, 0.1], "m"),
            ("camera_bound_depth", self.camera_bound_depth, [0.0, 0.5], "m"),
            ("camera_noise_lateral", self.camera_noise_lateral, [0.0, 0.1], "m"),
            ("camera_bound_lateral", self.camera_bound_lateral, [0.0, 0.5], "m"),
            ("friction_scale", self.friction_scale, [0.0, 20.0], ""),
            ("creep_amplitude", self.creep_amplitude, [0.0, 0.5], ""),
            ("marker_dropout", self.marker_dropout, [0.0, 1.0], ""),
            ("stiffness_scale", self.stiffness_scale, [0.05, 20.0], ""),
            ("moment_scale", self.moment_scale, [0.2, 5.0], ""),
            ("creep_period", self.creep_period[0], [1.0, 1e7], "s"),
        ]
    }

    /// A numeric parameter by its key (as preset files name it).
    pub fn value(&self, key: &str) -> Option<f64> {
        serde_json::to_value(self).expect("plain data").get(key)?.as_f64()
    }

    /// These parameters with numeric keys set, validated: how calibrations vary them.
    pub fn with(&self, values: &[(&str, f64)]) -> Result<Self, ParamError> {
        let mut v = serde_json::to_value(self).expect("plain data");
        for (key, value) in values {
            match v.get_mut(*key) {
                Some(slot @ serde_json::Value::Number(_)) => *slot = serde_json::json!(value),
                _ => return Err(ParamError::NotNumeric(key.to_string())),
            }
        }
        let p: SimParams = serde_json::from_value(v).map_err(|e| ParamError::Shape(e.to_string()))?;
        p.validate()?;
        Ok(p)
    }

    /// The body these parameters scale: the `paper` skeleton and muscles.
    pub fn statics(&self) -> Statics {
        let mut skeleton = preset::paper_skeleton();
        for joint in &mut skeleton.joints {
            joint.stiffness *= self.stiffness_scale;
        }
        let mut muscles = preset::paper_muscles();
        for m in &mut muscles {
            for r in &mut m.moment {
                *r *= self.moment_scale;
            }
        }
        Statics::new(skeleton, muscles)
    }
}

pub const PRESETS: [&str; 3] = ["paper", "stationary", "paper-robot"];

/// The shipped `paper-robot` preset file.
pub const PAPER_ROBOT: &str = include_str!("../../presets/paper-robot.toml");

/// Diagnostics of the solver, for benchmarks and tests.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SolverStats {
    pub solves: u64,
    pub iterations: u64,
    pub unconverged: u64,
}

pub struct SimArm {
    preset: String,
    info: ArmInfo,
    params: SimParams,
    statics: Statics,
    theta: Angles,
    measured: [f64; N_MUSCLES],
    creep: [(f64, f64); N_MUSCLES],
    /// The last command applied (None until the first): where a continued arm's
    /// safety layer bounds its first step from.
    commanded: Option<Vec<f64>>,
    /// Robot time in nanoseconds.
    t_ns: u64,
    rng: babble_seeds::StreamRng,
    /// Tracker noise of [`Plant::frame`]: its own stream, so serving frames between
    /// commands (a live node) leaves every command's observation as it was.
    frames: babble_seeds::StreamRng,
    stats: SolverStats,
}

impl SimArm {
    pub fn new(preset: &str, params: SimParams, seed: u64) -> Self {
        let statics = params.statics();
        let muscles = statics
            .muscles
            .iter()
            .enumerate()
            .map(|(i, m)| MuscleInfo { name: format!("muscle_{}", i + 1), label: m.label.to_string() })
            .collect();
        let home = preset::paper_home().to_vec();
        let info = ArmInfo {
            name: format!("sim:{preset}"),
            muscles,
            pressure_range: [PRESSURE_MIN, PRESSURE_MAX],
            unit: crate::boundary::MPA.into(),
            settles: false,
            command_rate_hz: params.command_rate_hz,
            home: home.clone(),
            reach: Some(preset::paper_reach()),
        };
        let mut creep_rng = babble_seeds::stream!(seed, "sim", "creep");
        let creep = std::array::from_fn(|_| {
            let period = creep_rng.random_range(params.creep_period[0]..=params.creep_period[1]);
            let phase = creep_rng.random_range(0.0..std::f64::consts::TAU);
            (period, phase)
        });
        let mut arm = SimArm {
            preset: preset.to_string(),
            info,
            params,
            statics,
            theta: Angles::zeros(),
            measured: [0.0; N_MUSCLES],
            creep,
            commanded: None,
            t_ns: 0,
            rng: babble_seeds::stream!(seed, "sim", "noise"),
            frames: babble_seeds::stream!(seed, "sim", "frames"),
            stats: SolverStats::default(),
        };
        arm.settle_home();
        arm
    }

    /// The arm as [`Plant::save_state`] left it, continuing its clock, creep, friction
    /// state, pressures and noise stream exactly.
    pub fn restore(preset: &str, params: SimParams, state: &str) -> Result<Self, ArmError> {
        let bad = |m: String| ArmError::State(m);
        let s: SimState = serde_json::from_str(state).map_err(|e| bad(format!("not a simulated arm's state: {e}")))?;
        if s.preset != preset {
            return Err(bad(format!("the state is of preset `{}`, the arm is `{preset}`", s.preset)));
        }
        if s.theta.len() != N_JOINTS || s.measured.len() != N_MUSCLES || s.creep.len() != N_MUSCLES {
            return Err(bad(format!(
                "{} joints, {} muscles and {} creep terms; the arm has {N_JOINTS} joints and {N_MUSCLES} muscles",
                s.theta.len(),
                s.measured.len(),
                s.creep.len()
            )));
        }
        if s.measured.iter().chain(&s.theta).any(|v| !v.is_finite()) {
            return Err(bad("a pressure or joint angle is not finite".into()));
        }
        let position = babble_seeds::Position { seed: s.rng_seed, stream: s.rng_stream, word_pos: s.rng_word_pos };
        let rng = babble_seeds::resume(&position)
            .ok_or_else(|| bad("rng_seed is not 64 hex digits or rng_word_pos not a number".into()))?;
        let mut arm = SimArm::new(preset, params, 0);
        if s.commanded.as_ref().is_some_and(|c| c.len() != N_MUSCLES || c.iter().any(|v| !v.is_finite())) {
            return Err(bad(format!("the last command is not {N_MUSCLES} finite pressures")));
        }
        arm.commanded = s.commanded;
        arm.t_ns = s.t_ns;
        arm.theta = Angles::from_iterator(s.theta.iter().copied());
        arm.measured.copy_from_slice(&s.measured);
        for (c, v) in arm.creep.iter_mut().zip(&s.creep) {
            *c = *v;
        }
        arm.rng = rng;
        Ok(arm)
    }

    fn state(&self) -> SimState {
        let rng = babble_seeds::position(&self.rng);
        SimState {
            preset: self.preset.clone(),
            t_ns: self.t_ns,
            theta: self.theta.iter().copied().collect(),
            measured: self.measured.to_vec(),
            creep: self.creep.to_vec(),
            commanded: self.commanded.clone(),
            rng_seed: rng.seed,
            rng_stream: rng.stream,
            rng_word_pos: rng.word_pos,
        }
    }

    /// The arm at rest at its home posture, as after power-up.
    fn settle_home(&mut self) {
        self.measured = preset::paper_home();
        let p = self.effective_pressures();
        self.theta = self.statics.solve(&Angles::zeros(), &p).theta;
    }

    pub fn params(&self) -> &SimParams {
        &self.params
    }

    pub fn solver_stats(&self) -> SolverStats {
        self.stats
    }

    /// Joint angles now (rad), for rendering.
    pub fn joint_angles(&self) -> [f64; N_JOINTS] {
        self.theta.into()
    }

    /// The noiseless marker position now (m), in the camera's frame.
    pub fn true_marker(&self) -> [f64; 3] {
        let m = self.statics.marker(&self.theta);
        std::array::from_fn(|k| m[k] + self.params.marker_offset[k])
    }

    pub fn statics(&self) -> &Statics {
        &self.statics
    }

    fn effective_pressures(&self) -> [f64; N_MUSCLES] {
        std::array::from_fn(|i| {
            let (period, phase) = self.creep[i];
            let gain = 1.0
                + self.params.creep_amplitude
                    * (std::f64::consts::TAU * crate::boundary::seconds(self.t_ns) / period + phase).sin();
            self.measured[i] * gain
        })
    }

    fn bounded_normal(&mut self, sd: f64, bound: f64) -> f64 {
        bounded_normal(&mut self.rng, sd, bound)
    }
}

fn bounded_normal(rng: &mut babble_seeds::StreamRng, sd: f64, bound: f64) -> f64 {
    if sd <= 0.0 {
        return 0.0;
    }
    let n = Normal::new(0.0, sd).expect("finite positive sd");
    n.sample(rng).clamp(-bound, bound)
}

/// One command period of the skeleton under effective pressures `p`: the frictionless
/// equilibrium from `theta`, then each joint moved only as far as its friction allows.
fn move_with_friction(
    statics: &Statics,
    friction_scale: f64,
    theta: &mut Angles,
    p: &[f64],
) -> equilibrium::Equilibrium {
    let eq = statics.solve(theta, p);
    for j in 0..N_JOINTS {
        let width = friction_scale * statics.skeleton.joints[j].friction / eq.stiffness[j].max(1e-6);
        let d = eq.theta[j] - theta[j];
        theta[j] += d.signum() * (d.abs() - width).max(0.0);
    }
    eq
}

/// The simulated arm without noise or creep, driven by *measured* pressures: what a
/// twin predicts the marker does, for fitting the parameters to a recording.
pub struct Predictor {
    statics: Statics,
    friction_scale: f64,
    offset: [f64; 3],
    theta: Angles,
}

impl Predictor {
    /// The arm settled, from the straight posture, under measured pressures `q` (MPa):
    /// a start state that forgets itself after a few moves (friction bounds the memory).
    pub fn new(params: &SimParams, q: &[f64]) -> Self {
        let statics = params.statics();
        let theta = statics.solve(&Angles::zeros(), q).theta;
        Predictor { statics, friction_scale: params.friction_scale, offset: params.marker_offset, theta }
    }

    /// The noiseless marker (m, camera frame) after the arm has felt pressures `q`.
    pub fn step(&mut self, q: &[f64]) -> [f64; 3] {
        move_with_friction(&self.statics, self.friction_scale, &mut self.theta, q);
        let m = self.statics.marker(&self.theta);
        std::array::from_fn(|k| m[k] + self.offset[k])
    }
}

/// What continues a simulated arm: everything [`SimArm::apply`] reads that changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SimState {
    preset: String,
    /// Robot time (ns).
    t_ns: u64,
    /// Joint angles (rad): where friction holds the skeleton.
    theta: Vec<f64>,
    /// Measured pressures (MPa): the regulators' state.
    measured: Vec<f64>,
    /// Per muscle (period s, phase rad) of the creep.
    creep: Vec<(f64, f64)>,
    /// The last command (MPa), None before the first.
    commanded: Option<Vec<f64>>,
    /// The noise stream: ChaCha key, stream and word position (a decimal u128).
    rng_seed: String,
    rng_stream: u64,
    rng_word_pos: String,
}

impl Plant for SimArm {
    fn info(&self) -> &ArmInfo {
        &self.info
    }

    fn save_state(&self) -> Option<String> {
        Some(serde_json::to_string(&self.state()).expect("plain data"))
    }

    fn current_command(&mut self) -> Option<Vec<f64>> {
        self.commanded.clone()
    }

    fn frame(&mut self) -> Option<[f64; 3]> {
        let m = self.true_marker();
        let p = &self.params;
        let (sd, bd, sl, bl) =
            (p.camera_noise_depth, p.camera_bound_depth, p.camera_noise_lateral, p.camera_bound_lateral);
        let noise = [sd, sl, sl];
        let bound = [bd, bl, bl];
        Some(std::array::from_fn(|k| m[k] + bounded_normal(&mut self.frames, noise[k], bound[k])))
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        if command.len() != N_MUSCLES {
            return Err(ArmError::WrongLength { expected: N_MUSCLES, got: command.len() });
        }
        let period = 1.0 / self.params.command_rate_hz;
        self.t_ns += crate::boundary::nanos(period);
        let lag = (-period / self.params.regulator_tau).exp();
        for (i, &c) in command.iter().enumerate() {
            let noise = self.bounded_normal(self.params.pressure_noise, 4.0 * self.params.pressure_noise);
            let c = c.clamp(PRESSURE_MIN, PRESSURE_MAX);
            self.measured[i] = (c + (self.measured[i] - c) * lag + noise).clamp(PRESSURE_MIN, PRESSURE_MAX);
        }
        self.commanded = Some(command.iter().map(|c| c.clamp(PRESSURE_MIN, PRESSURE_MAX)).collect());
        let p = self.effective_pressures();
        let eq = move_with_friction(&self.statics, self.params.friction_scale, &mut self.theta, &p);
        self.stats.solves += 1;
        self.stats.iterations += u64::from(eq.iterations);
        if !eq.converged {
            self.stats.unconverged += 1;
        }
        let marker = self.true_marker();
        let dx = self.bounded_normal(self.params.camera_noise_depth, self.params.camera_bound_depth);
        let dy = self.bounded_normal(self.params.camera_noise_lateral, self.params.camera_bound_lateral);
        let dz = self.bounded_normal(self.params.camera_noise_lateral, self.params.camera_bound_lateral);
        if self.params.marker_dropout > 0.0 && self.rng.random_bool(self.params.marker_dropout.min(1.0)) {
            return Err(ArmError::MarkerLost { t: crate::boundary::seconds(self.t_ns) });
        }
        Ok(Observation {
            t: crate::boundary::seconds(self.t_ns),
            q: self.measured.to_vec(),
            x: [marker[0] + dx, marker[1] + dy, marker[2] + dz],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Arm, SafetyConfig};
    use proptest::prelude::*;

    fn run(seed: u64, params: SimParams, n: usize) -> Vec<Observation> {
        let mut arm = SimArm::new("paper", params, seed);
        let mut rng = babble_seeds::stream!(99, "commands");
        (0..n)
            .map(|_| {
                let q: Vec<f64> = (0..N_MUSCLES).map(|_| rng.random_range(0.0..=0.4)).collect();
                arm.apply(&q).unwrap()
            })
            .collect()
    }

    #[test]
    fn every_parameter_has_a_unit_and_no_other_key_does() {
        let v = serde_json::to_value(SimParams::paper()).unwrap();
        for key in v.as_object().unwrap().keys() {
            assert!(SimParams::unit(key).is_some(), "{key}");
        }
        assert_eq!(SimParams::unit("regulator_tau"), Some("s"));
        assert_eq!(SimParams::unit("creep_period"), Some("s"));
        assert_eq!(SimParams::unit("stiffness_scale"), Some(""));
        assert_eq!(SimParams::unit("stifness_scale"), None);
    }

    #[test]
    fn a_restored_arm_continues_exactly_where_the_saved_one_stopped() {
        let mut rng = babble_seeds::stream!(4, "commands");
        let mut commands = || -> Vec<f64> { (0..N_MUSCLES).map(|_| rng.random_range(0.0..=0.4)).collect() };
        let mut a = SimArm::new("paper", SimParams::paper(), 11);
        for _ in 0..37 {
            a.apply(&commands()).unwrap();
        }
        let state = a.save_state().unwrap();
        let mut b = SimArm::restore("paper", SimParams::paper(), &state).unwrap();
        for _ in 0..50 {
            let q = commands();
            assert_eq!(a.apply(&q).unwrap(), b.apply(&q).unwrap());
        }
        assert_eq!(a.save_state(), b.save_state());
        assert!((b.apply(&commands()).unwrap().t - 88.0 * 0.2).abs() < 1e-9, "robot time carried over");
        // A state of another preset, or garbage, is refused with a reason.
        assert!(SimArm::restore("stationary", SimParams::stationary(), &state).is_err());
        assert!(SimArm::restore("paper", SimParams::paper(), "{}").is_err());
        let mut v: serde_json::Value = serde_json::from_str(&state).unwrap();
        v["measured"] = serde_json::json!([0.1]);
        assert!(SimArm::restore("paper", SimParams::paper(), &v.to_string()).is_err());
    }

    #[test]
    fn same_seed_same_observations_other_seed_other_noise() {
        let a = run(5, SimParams::paper(), 50);
        let b = run(5, SimParams::paper(), 50);
        let c = run(6, SimParams::paper(), 50);
        assert_eq!(a, b);
        assert_ne!(a, c);
        // Robot time is the command count times the period, never the wall clock.
        assert!((a[49].t - 50.0 * 0.2).abs() < 1e-9);
    }

    #[test]
    fn measured_pressure_lags_the_command_and_stays_in_range() {
        let mut arm = SimArm::new("paper", SimParams::paper(), 1);
        let o = arm.apply(&[0.4; N_MUSCLES]).unwrap();
        for q in &o.q {
            assert!((0.0..=0.4).contains(q));
            assert!(*q > 0.39, "regulator did not get near the command: {q}");
        }
        let o = arm.apply(&[0.0; N_MUSCLES]).unwrap();
        assert!(o.q.iter().all(|q| (0.0..0.01).contains(q)));
    }

    #[test]
    fn creep_drifts_the_paper_arm_but_not_the_stationary_one() {
        let hold = |params: SimParams| {
            // Alternate between home and another posture for 30 minutes of robot
            // time (standing still, friction would hold the arm against the creep).
            let mut arm = SimArm::new("paper", params, 3);
            let away = [0.25; N_MUSCLES];
            arm.apply(&away).unwrap();
            let first = arm.apply(&preset::paper_home()).unwrap();
            let mut last = first.clone();
            for _ in 0..4500 {
                arm.apply(&away).unwrap();
                last = arm.apply(&preset::paper_home()).unwrap();
            }
            let noiseless = arm.true_marker();
            (first, last, noiseless)
        };
        let mut quiet = SimParams::paper();
        quiet.camera_noise_depth = 0.0;
        quiet.camera_noise_lateral = 0.0;
        quiet.pressure_noise = 0.0;
        let (a, b, _) = hold(quiet.clone());
        let drift = (0..3).map(|k| (a.x[k] - b.x[k]).powi(2)).sum::<f64>().sqrt();
        assert!(drift > 0.002, "paper preset drifted only {drift} m in 30 min");
        let (a, b, _) = hold(SimParams { creep_amplitude: 0.0, ..quiet });
        let drift = (0..3).map(|k| (a.x[k] - b.x[k]).powi(2)).sum::<f64>().sqrt();
        assert!(drift < 1e-6, "stationary preset drifted {drift} m");
    }

    #[test]
    fn lost_marker_is_an_error_value_and_the_arm_keeps_going() {
        let params = SimParams { marker_dropout: 0.5, ..SimParams::paper() };
        let mut arm = Arm::new(Box::new(SimArm::new("paper", params, 1)), SafetyConfig::default());
        let home = arm.info().home.clone();
        let results: Vec<_> = (0..40).map(|_| arm.forward(&home)).collect();
        assert!(results.iter().any(|r| matches!(r, Err(ArmError::MarkerLost { .. }))));
        assert!(results.iter().any(|r| r.is_ok()));
        assert_eq!(arm.stats().failures as usize, results.iter().filter(|r| r.is_err()).count());
    }

    #[test]
    fn the_arm_records_range_clamps_and_via_points() {
        let mut arm = Arm::new(Box::new(SimArm::new("paper", SimParams::paper(), 1)), SafetyConfig::default());
        let mut wild = vec![0.2; N_MUSCLES];
        wild[0] = 0.7;
        wild[1] = -0.3;
        let steps = arm.reach(&wild).unwrap();
        let last = steps.last().unwrap();
        assert_eq!(last.clamps.range, 2);
        assert_eq!(last.sent[0], 0.4);
        assert_eq!(last.sent[1], 0.0);
        assert_eq!(arm.stats().clamps.step, 0, "reach must stay within the step bound");
        // A direct jump from 0 to 0.4 is shortened by the step bound, and says so.
        let step = arm.forward(&[0.4; N_MUSCLES]).unwrap();
        assert!(step.clamps.step > 0);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        #[test]
        fn no_nan_anywhere_in_the_box(
            cmds in proptest::collection::vec(
                proptest::collection::vec(prop_oneof![Just(0.0), Just(0.4), 0.0f64..=0.4], N_MUSCLES),
                1..6,
            )
        ) {
            let mut arm = SimArm::new("paper", SimParams::paper(), 11);
            for c in &cmds {
                let o = arm.apply(c).unwrap();
                prop_assert!(o.x.iter().all(|v| v.is_finite()));
                prop_assert!(o.q.iter().all(|v| v.is_finite() && (0.0..=0.4).contains(v)));
                prop_assert!(arm.joint_angles().iter().all(|v| v.is_finite()));
            }
        }
    }

    #[test]
    fn corners_of_the_box_converge() {
        let mut arm = SimArm::new("paper", SimParams::paper(), 2);
        for corner in 0..64u32 {
            let c: Vec<f64> = (0..N_MUSCLES).map(|i| if (corner >> (i % 6)) & 1 == 1 { 0.4 } else { 0.0 }).collect();
            let o = arm.apply(&c).unwrap();
            assert!(o.x.iter().all(|v| v.is_finite()));
        }
        assert_eq!(arm.solver_stats().unconverged, 0);
    }
}
