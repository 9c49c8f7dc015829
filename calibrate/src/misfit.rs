//! Whether a fit describes the arm at all, said out loud. A fit always returns the
//! family's best member; on an arm the family cannot express that member is still a
//! preset, and nothing in its numbers says it is not a twin. The rules
//! (docs/calibration.md, "Misfit"):
//! - a fitted parameter within [`AT_BOUND`] of its search range's end (on the axis it
//!   is searched on), or a noise estimate at its cap, is a **warning**: the optimum is
//!   outside the family's range;
//! - the fit is **not a twin** when its held-out error is more than [`ABOVE_FLOOR`] ×
//!   the noise floor (the error a perfect model of the arm would still make, the
//!   camera's), or when it is not at least [`BETTER`] below the starting preset's while
//!   above [`NEAR_FLOOR`] × the floor (the fit found nothing the start lacked, and the
//!   start was no twin either; a start already near the floor has nothing to gain).
//!
//! The floor ([`floor_for`]), in this order: from the arm's repeatability D when it is
//! given (a run's repeatability stage); the starting preset's camera noise when the
//! recorded arm is a PAM arm (the family's own muscles and unit); from D measured on
//! the recording's revisited postures (the calibration protocol's repeatability part)
//! for any other arm; else unknown, and only the comparison with the start judges. For
//! isotropic Gaussian marker noise the mean distance from the mean is σ·√(8/π) and the
//! RMS 3-D error σ·√3, so a floor from D is D·√(3π/8) ≈ 1.09 D.

use babble_arm::SimParams;

use crate::fit::{Calibration, FITTED};

/// A fitted value this close to its range's end (as a share of the searched axis).
pub const AT_BOUND: f64 = 0.01;
/// The held-out error must be at least this share below the start's.
pub const BETTER: f64 = 0.1;
/// A held-out error above this many noise floors is not a twin.
pub const ABOVE_FLOOR: f64 = 5.0;
/// Within this many noise floors a fit no better than its start is still a twin.
pub const NEAR_FLOOR: f64 = 2.0;
/// The caps of the camera noise estimates (m; as the fit caps them).
pub const CAMERA_NOISE_CAP: f64 = 0.1;

/// Where the noise floor comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Floor {
    /// The starting preset's own camera (the recorded arm is that simulated arm).
    Start,
    /// The recorded arm's repeatability D (m), from its repeatability protocol.
    Repeatability(f64),
    /// D (m) measured on the recording's own revisited postures, of `postures` postures.
    Revisits { d: f64, postures: usize },
    /// Nothing measures the arm's noise: no floor (only the start's error judges).
    Unknown,
}

/// The floor of a fit to `recordings`, `d` the arm's repeatability D when a run of
/// its repeatability stage gives it (the rule in this module's documentation).
pub fn floor_for(recordings: &[crate::Recording], d: Option<f64>) -> Floor {
    if let Some(d) = d {
        return Floor::Repeatability(d);
    }
    if recordings.iter().all(|r| r.map.is_identity()) {
        return Floor::Start;
    }
    match crate::Recording::revisit_d(recordings) {
        Some((d, postures)) => Floor::Revisits { d, postures },
        None => Floor::Unknown,
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    /// Parameters at a bound, in words with the bound.
    pub warnings: Vec<String>,
    /// The noise floor (m, RMS 3-D) and where it came from.
    pub floor_m: f64,
    pub floor_from: String,
    /// Why the fit is not a twin, with the numbers; None when it is one.
    pub misfit: Option<String>,
}

/// The noise floor of `floor` (RMS 3-D, m) and its source in words.
pub fn noise_floor(floor: Floor, start: &SimParams, start_name: &str) -> (f64, String) {
    match floor {
        Floor::Start => {
            let (d, l) = (start.camera_noise_depth, start.camera_noise_lateral);
            ((d * d + 2.0 * l * l).sqrt(), format!("the camera noise of `{start_name}`"))
        }
        Floor::Repeatability(d) => (
            (3.0 * std::f64::consts::PI / 8.0).sqrt() * d,
            format!("1.09 × the arm's repeatability D = {:.2} mm", d * 1e3),
        ),
        Floor::Revisits { d, postures } => (
            (3.0 * std::f64::consts::PI / 8.0).sqrt() * d,
            format!("1.09 × D = {:.2} mm, measured on {postures} postures the recording revisits", d * 1e3),
        ),
        Floor::Unknown => (
            0.0,
            "unknown: the recorded arm is not a PAM arm and the recording revisits no posture (record the \
             calibration protocol's repeatability part, or give --repeatability)"
                .into(),
        ),
    }
}

pub fn assess(c: &Calibration, start: &SimParams, start_name: &str, floor: Floor) -> Assessment {
    let p = &c.preset.params;
    let mut warnings = Vec::new();
    for (key, axis) in FITTED {
        let v = p.value(key).unwrap_or(f64::NAN);
        let share = axis.to_unit(v);
        let [lo, hi] = axis.range;
        if share <= AT_BOUND || share >= 1.0 - AT_BOUND {
            let bound = if share <= AT_BOUND { lo } else { hi };
            warnings.push(format!(
                "{key} = {v:.4} is at its bound {bound} (searched in [{lo}, {hi}]): the recorded arm's optimum lies \
                 outside what this simulator family can be"
            ));
        }
    }
    for (key, v) in [("camera_noise_depth", p.camera_noise_depth), ("camera_noise_lateral", p.camera_noise_lateral)] {
        if v >= CAMERA_NOISE_CAP * (1.0 - AT_BOUND) {
            warnings.push(format!(
                "{key} = {:.1} mm is at its cap {:.0} mm: the residual is not camera noise but motion the model \
                 does not make",
                v * 1e3,
                CAMERA_NOISE_CAP * 1e3
            ));
        }
    }
    let (floor_m, floor_from) = noise_floor(floor, start, start_name);
    let fit = c.preset.fit.as_ref().expect("a calibration reports its fit");
    let (held, was) = (fit.holdout_rms_m, fit.start_holdout_rms_m);
    let mut why = Vec::new();
    // NaN (a fit that predicts nothing) is no better either.
    if held.is_nan() || (held > (1.0 - BETTER) * was && held > NEAR_FLOOR * floor_m) {
        let or_floor = if floor_m > 0.0 {
            format!(", or within {NEAR_FLOOR} × the noise floor {:.2} mm", floor_m * 1e3)
        } else {
            "; no noise floor is known".to_string()
        };
        why.push(format!(
            "its held-out error {:.1} mm is not clearly better than the starting preset `{start_name}`'s {:.1} mm \
             (needed: at least {:.0} % lower{or_floor})",
            held * 1e3,
            was * 1e3,
            BETTER * 100.0,
        ));
    }
    if floor_m > 0.0 && (held.is_nan() || held > ABOVE_FLOOR * floor_m) {
        why.push(format!(
            "its held-out error {:.1} mm is {:.0} × the noise floor {:.2} mm ({floor_from}; a twin stays within \
             {ABOVE_FLOOR} ×)",
            held * 1e3,
            held / floor_m,
            floor_m * 1e3
        ));
    }
    let misfit =
        (!why.is_empty()).then(|| format!("this simulator family does not describe this arm: {}", why.join("; and ")));
    Assessment { warnings, floor_m, floor_from, misfit }
}
