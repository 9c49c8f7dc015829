//! The one safety layer every command passes, whatever the backend.
//!
//! Order matters: non-finite commands are refused outright (there is no safe way to
//! "clamp" a NaN), then each pressure is clamped to the actuation range, then the
//! change from the last sent command is bounded per muscle. Every clamp is counted
//! and returned with the step, never applied silently.

use serde::{Deserialize, Serialize};

use crate::boundary::{ArmInfo, PRESSURE_MAX, PRESSURE_MIN};
use crate::error::ArmError;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SafetyConfig {
    /// Largest change of any muscle's command between two commands, in the arm's unit
    /// (MPa on a PAM arm). Half the range by default: a full-range jump in one 0.2 s
    /// period is what makes a PAM arm whip. [`crate::Arm::reach`] plans via-points
    /// within it. Not given in a pipeline file, it is unset (NaN) until the arm is
    /// known, then half of that arm's range ([`Self::on_arm`]): 0.2 MPa on the PAM arm.
    #[serde(default = "unset", deserialize_with = "given_step", skip_serializing_if = "is_unset")]
    pub max_step: f64,
    /// Highest command rate in Hz; on a wall-clock arm the layer waits to keep it.
    pub max_rate_hz: f64,
}

impl Default for SafetyConfig {
    fn default() -> Self {
        SafetyConfig { max_step: 0.2, max_rate_hz: 5.0 }
    }
}

fn unset() -> f64 {
    f64::NAN
}

fn is_unset(v: &f64) -> bool {
    v.is_nan()
}

/// A `max_step` written in a file is a number: NaN stands for "not given" only.
fn given_step<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    let v = f64::deserialize(d)?;
    if v.is_nan() {
        return Err(serde::de::Error::custom(
            "max_step = nan: give a number in the arm's command unit, or leave it out (half the arm's range)",
        ));
    }
    Ok(v)
}

impl SafetyConfig {
    /// `max_step` on the PAM arm, in MPa: at least 1 kPa (a regulator's resolution; a
    /// full-range move then takes 400 via-points), at most the whole actuation range.
    /// On another arm, the same shares of its range ([`Self::validate_on`]).
    pub const MAX_STEP: [f64; 2] = [0.001, 0.4];
    /// The PAM arm's default step bound (MPa): half its range.
    pub const PAPER_MAX_STEP: f64 = 0.2;
    /// `max_rate_hz`: from one command per 100 s (a wall-clock arm never sleeps longer
    /// between two commands) to 1 kHz (the fastest loopback rehearsal, `benches/ros_soak.rs`).
    /// Above the arm's own command rate the layer simply never waits.
    pub const MAX_RATE_HZ: [f64; 2] = [0.01, 1000.0];

    /// Both limits finite and within their physical ranges. A NaN or an absurd value
    /// would panic in the layer or, worse, switch a limit off; refused before anything moves.
    pub fn validate(&self) -> Result<(), crate::error::ParamError> {
        self.validate_on(1.0)
    }

    /// The configuration on an arm whose range is `command_scale` times the PAM arm's
    /// ([`crate::ArmInfo::command_scale`]): an unset `max_step` becomes half that range.
    pub fn on_arm(&self, command_scale: f64) -> SafetyConfig {
        let mut config = self.clone();
        if config.max_step.is_nan() {
            config.max_step = Self::PAPER_MAX_STEP * command_scale;
        }
        config
    }

    /// [`Self::validate`] on an arm whose range is `command_scale` times the PAM arm's:
    /// `max_step` within the same shares of that range.
    pub fn validate_on(&self, command_scale: f64) -> Result<(), crate::error::ParamError> {
        let step = Self::MAX_STEP.map(|v| v * command_scale);
        let unit = if command_scale == 1.0 { "MPa" } else { "(the arm's command unit)" };
        for (key, v, [lo, hi], unit) in
            [("max_step", self.max_step, step, unit), ("max_rate_hz", self.max_rate_hz, Self::MAX_RATE_HZ, "Hz")]
        {
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(crate::error::ParamError::Safety { key, value: v, lo, hi, unit });
            }
        }
        Ok(())
    }
}

/// What the safety layer changed in one command.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Clamps {
    /// Muscles whose command left [0, 0.4] MPa and was clamped into it.
    pub range: u32,
    /// Muscles whose change exceeded `max_step` and was shortened.
    pub step: u32,
}

impl Clamps {
    pub fn any(&self) -> bool {
        self.range + self.step > 0
    }

    pub fn add(&mut self, other: Clamps) {
        self.range += other.range;
        self.step += other.step;
    }
}

#[derive(Debug, Clone)]
pub struct SafetyLayer {
    config: SafetyConfig,
    range: [f64; 2],
    /// Last command that was actually sent; the step bound is relative to it.
    last_sent: Option<Vec<f64>>,
}

impl SafetyLayer {
    /// The layer for `info`'s arm. A PAM arm's range is also held to the regulators'
    /// [0, 0.4] MPa whatever the arm reports; an arm of another unit is held to its own.
    /// An unset step bound becomes half the arm's range ([`SafetyConfig::on_arm`]).
    pub fn new(config: SafetyConfig, info: &ArmInfo) -> Self {
        let range = if info.unit == crate::boundary::MPA {
            [info.pressure_range[0].max(PRESSURE_MIN), info.pressure_range[1].min(PRESSURE_MAX)]
        } else {
            info.pressure_range
        };
        SafetyLayer { config: config.on_arm(info.command_scale()), range, last_sent: None }
    }

    pub fn config(&self) -> &SafetyConfig {
        &self.config
    }

    pub fn last_sent(&self) -> Option<&[f64]> {
        self.last_sent.as_deref()
    }

    /// Declare what the arm is known to hold: what it reports, or its home posture when
    /// it reports nothing. The next step is bounded from it.
    pub fn assume_sent(&mut self, command: &[f64]) {
        self.last_sent = Some(command.to_vec());
    }

    /// Check and clamp `command` for `info`'s muscles; returns what may be sent.
    pub fn check(&self, info: &ArmInfo, command: &[f64]) -> Result<(Vec<f64>, Clamps), ArmError> {
        if command.len() != info.n_muscles() {
            return Err(ArmError::WrongLength { expected: info.n_muscles(), got: command.len() });
        }
        if let Some((i, &v)) = command.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(ArmError::NotFinite { muscle: info.muscles[i].name.clone(), value: v });
        }
        let mut clamps = Clamps::default();
        let mut out = Vec::with_capacity(command.len());
        for (i, &v) in command.iter().enumerate() {
            let mut p = v.clamp(self.range[0], self.range[1]);
            if p != v {
                clamps.range += 1;
            }
            if let Some(last) = &self.last_sent {
                let lo = last[i] - self.config.max_step;
                let hi = last[i] + self.config.max_step;
                let bounded = p.clamp(lo, hi);
                if bounded != p {
                    clamps.step += 1;
                    p = bounded;
                }
            }
            out.push(p);
        }
        Ok((out, clamps))
    }

    pub fn commit(&mut self, sent: Vec<f64>) {
        self.last_sent = Some(sent);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::MuscleInfo;

    fn info(n: usize) -> ArmInfo {
        ArmInfo {
            name: "test".into(),
            muscles: (1..=n).map(|i| MuscleInfo { name: format!("muscle_{i}"), label: String::new() }).collect(),
            pressure_range: [0.0, 0.4],
            unit: crate::boundary::MPA.into(),
            settles: false,
            command_rate_hz: 5.0,
            home: vec![0.2; n],
            reach: None,
        }
    }

    #[test]
    fn range_clamps_are_counted() {
        let layer = SafetyLayer::new(SafetyConfig::default(), &info(3));
        let (sent, clamps) = layer.check(&info(3), &[-0.1, 0.2, 0.9]).unwrap();
        assert_eq!(sent, vec![0.0, 0.2, 0.4]);
        assert_eq!(clamps, Clamps { range: 2, step: 0 });
    }

    #[test]
    fn step_is_bounded_from_last_sent() {
        let mut layer = SafetyLayer::new(SafetyConfig { max_step: 0.05, max_rate_hz: 5.0 }, &info(2));
        layer.assume_sent(&[0.2, 0.2]);
        let (sent, clamps) = layer.check(&info(2), &[0.4, 0.22]).unwrap();
        assert!((sent[0] - 0.25).abs() < 1e-15);
        assert_eq!(sent[1], 0.22);
        assert_eq!(clamps, Clamps { range: 0, step: 1 });
    }

    #[test]
    fn nan_and_wrong_length_are_refused() {
        let layer = SafetyLayer::new(SafetyConfig::default(), &info(2));
        assert!(matches!(layer.check(&info(2), &[f64::NAN, 0.1]), Err(ArmError::NotFinite { .. })));
        assert!(matches!(layer.check(&info(2), &[0.1]), Err(ArmError::WrongLength { .. })));
    }

    #[test]
    fn limits_outside_their_ranges_are_refused_by_name() {
        for (step, rate) in [
            (-0.1, 5.0),
            (f64::NAN, 5.0),
            (0.0, 5.0),
            (1e-300, 5.0),
            (1e9, 5.0),
            (0.2, 0.0),
            (0.2, -5.0),
            (0.2, f64::NAN),
            (0.2, 1e-9),
            (0.2, 1e9),
            (0.2, f64::INFINITY),
        ] {
            let e = SafetyConfig { max_step: step, max_rate_hz: rate }.validate().unwrap_err();
            let [lo, hi] = SafetyConfig::MAX_STEP;
            let key = if (lo..=hi).contains(&step) { "max_rate_hz" } else { "max_step" };
            let e = e.to_string();
            assert!(e.contains(key) && e.contains("give a value in"), "{step} {rate}: {e}");
        }
        SafetyConfig::default().validate().unwrap();
        SafetyConfig { max_step: 0.4, max_rate_hz: 1000.0 }.validate().unwrap();
        SafetyConfig { max_step: 0.001, max_rate_hz: 0.01 }.validate().unwrap();
    }

    proptest::proptest! {
        #[test]
        fn output_always_in_range_and_within_step(
            cmd in proptest::collection::vec(-1.0f64..1.0, 4),
            last in proptest::collection::vec(0.0f64..0.4, 4),
            step in 0.001f64..0.4,
        ) {
            let mut layer = SafetyLayer::new(SafetyConfig { max_step: step, max_rate_hz: 5.0 }, &info(4));
            layer.assume_sent(&last);
            let (sent, _) = layer.check(&info(4), &cmd).unwrap();
            for (s, l) in sent.iter().zip(&last) {
                proptest::prop_assert!((0.0..=0.4).contains(s));
                proptest::prop_assert!((s - l).abs() <= step + 1e-12);
            }
        }
    }
}
