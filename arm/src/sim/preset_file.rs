//! Preset files: a simulated arm's parameters with where they came from.
//!
//! `babble calibrate` writes one after fitting the simulator to recordings of an arm;
//! `[arm] preset = "file:PATH"` (or `--preset file:PATH`) runs any pipeline on it. A
//! hand-written file may hold `[params]` alone: every parameter it leaves out keeps the
//! `paper` preset's value. The whole file is refused on an unknown key, so a misspelt
//! parameter never silently falls back to its default.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::ArmError;
use crate::sim::SimParams;

/// What marks a preset name as a file path.
pub const PREFIX: &str = "file:";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PresetFile {
    /// What the preset is of, in a sentence.
    #[serde(default)]
    pub description: String,
    /// The parameters of the simulated arm (`SimParams`; missing ones are `paper`'s).
    pub params: SimParams,
    /// Standard error of each fitted parameter, by its key in `params`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub uncertainty: BTreeMap<String, f64>,
    /// How the parameters were obtained: which were fitted, on what, how well.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit: Option<FitReport>,
    /// How the parameters were matched to a robot's published statistics, when they
    /// were (`babble calibrate --statistics`): what entered, what was held out.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub matched: Option<MatchReport>,
    /// The recordings fitted to (training and held out), by content hash.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub recordings: Vec<RecordingRef>,
}

/// The statistics of a calibration, as `babble calibrate` measured them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitReport {
    /// babble version that fitted.
    pub version: String,
    /// Parameters fitted by CMA-ES on the marker's prediction error.
    pub fitted: Vec<String>,
    /// Parameters estimated in closed form from the recording (regulator, noise).
    pub estimated: Vec<String>,
    /// Parameters kept from the starting preset, each with why.
    pub kept: BTreeMap<String, String>,
    /// The preset the fit started from.
    pub start: String,
    /// Scored samples: training and held out.
    pub train_samples: usize,
    pub holdout_samples: usize,
    /// Root-mean-square 3-D marker prediction error (m) on the training and held-out samples.
    pub train_rms_m: f64,
    pub holdout_rms_m: f64,
    /// The same of the starting preset, on the held-out samples (m).
    pub start_holdout_rms_m: f64,
    /// CMA-ES evaluations and why it stopped.
    pub evaluations: u64,
    pub stop: String,
    /// Fitted parameters at their bounds, in words (babble_calibrate's misfit rules).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
    /// Set when the fit is not a twin (written only with `--force`): why, with the numbers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub misfit: Option<String>,
    /// How a recorded arm that is not the family's (another muscle count or unit) drove
    /// the twin's 24 PAMs, in words; unset for the PAM arm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub recorded_arm: Option<String>,
}

/// A match to published statistics: every number that entered, with its source.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MatchReport {
    pub version: String,
    /// The pipeline measured on each candidate, and its seeds (first, last).
    pub pipeline: String,
    pub seeds: [u64; 2],
    pub fitted: Vec<String>,
    /// Stage kinds refused in the pipeline, so none of their numbers entered.
    pub held_out: Vec<String>,
    pub start: String,
    pub targets: Vec<MatchedTarget>,
    /// Mean weighted squared log ratio of the medians to the published values.
    pub loss: f64,
    pub evaluations: u64,
    pub stop: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MatchedTarget {
    pub name: String,
    /// The summary number (or ratio of two) as `babble study` names it.
    pub summary: String,
    pub source: String,
    pub published: f64,
    /// The median over the seeds with the matched parameters, and with the start's.
    pub matched: f64,
    pub start: f64,
}

/// One recording a preset was fitted to or judged on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordingRef {
    pub path: String,
    /// SHA-256 of the file's bytes.
    pub sha256: String,
    /// `train` or `holdout`.
    pub role: String,
    pub samples: usize,
}

impl PresetFile {
    pub fn read(path: &Path) -> Result<Self, ArmError> {
        let text = babble_files::read_text(path, babble_files::TEXT_LIMIT, "preset file")
            .map_err(|e| ArmError::Preset(format!("cannot read the preset file: {e}")))?;
        Self::parse(&text)
            .map_err(|e| ArmError::Preset(babble_files::cut(&format!("preset file {}: {e}", path.display()))))
    }

    pub fn parse(text: &str) -> Result<Self, crate::error::ParamError> {
        let file: PresetFile = toml::from_str(text).map_err(|e| crate::error::ParamError::Toml(e.to_string()))?;
        file.params.validate()?;
        Ok(file)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).expect("plain data")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_partial_file_keeps_the_paper_values_and_round_trips() {
        let f = PresetFile::parse("[params]\nstiffness_scale = 2.0\n").unwrap();
        assert_eq!(f.params, SimParams { stiffness_scale: 2.0, ..SimParams::paper() });
        assert_eq!(PresetFile::parse(&f.to_toml()).unwrap(), f);
    }

    #[test]
    fn unknown_keys_and_out_of_range_values_are_refused_by_name() {
        let e = PresetFile::parse("[params]\nstifness_scale = 2.0\n").unwrap_err().to_string();
        assert!(e.contains("stifness_scale"), "{e}");
        let e = PresetFile::parse("[params]\nfriction_scale = -1.0\n").unwrap_err().to_string();
        assert!(e.contains("friction_scale") && e.contains("outside"), "{e}");
        let e = PresetFile::parse("[params]\nmarker_offset = [0.0, 0.0, nan]\n").unwrap_err().to_string();
        assert!(e.contains("marker_offset"), "{e}");
        let e = SimParams::preset("file:/no/such/preset.toml").unwrap_err().to_string();
        assert!(e.contains("/no/such/preset.toml"), "{e}");
    }
}
