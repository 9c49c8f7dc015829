//! # Stage `calibrate`: a twin of the recorded arm
//!
//! Fits the simulated arm to a recording of an arm (`ingest/samples`: commands, the
//! pressures the arm measured, the marker it saw) with `babble_calibrate`, every 4th
//! segment held out, and writes the twin as the table `calibrate/twin` and, beside it,
//! as a preset file (`preset.toml`). With `[arm] preset = "stage:NAME"` the pipeline's
//! live stages run on the twin this instance wrote, so `ingest → calibrate → …` is one
//! pipeline (`pipelines/twin.toml`): the twin's table keys them like any input.
//! `babble calibrate` fits several recordings, with held-out files, outside a pipeline.

use std::path::PathBuf;

use babble_arm::SimParams;
use babble_calibrate::{CalibrateError, FitOptions, Recording};
use babble_schemas::calibrate::TWIN;
use babble_schemas::ingest::SAMPLES;
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{TableSchema, write_atomic};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind, check_count};
use serde::{Deserialize, Serialize};

/// The preset file written beside the twin table.
pub const PRESET_FILE: &str = "preset.toml";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// The preset the fit starts from and keeps what it does not fit (`paper`,
    /// `paper-robot`, `file:PATH`).
    pub start: String,
    /// Samples per segment: the twin restarts settled at each.
    pub segment: usize,
    /// Samples at each segment's start simulated but not scored.
    pub burn_in: usize,
    /// Every n-th segment is held out: it judges the fit and does not enter it.
    pub holdout_every: usize,
    /// CMA-ES evaluations of the fit (each block's refit gets as many).
    pub max_evaluations: u64,
    /// Disjoint blocks of the training segments refitted for the standard errors (0: none).
    pub blocks: usize,
    /// Write the twin even when the fit is not one (babble_calibrate's misfit rules: no
    /// better than the start, or far above the noise floor), marked in its preset file.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub force: bool,
    /// The recorded muscle (0-based index) each of the family's 24 PAMs takes, for a
    /// recording of another arm; unset: by position, ⌊j·m/24⌋ of m (babble_calibrate's
    /// `MuscleMap`), the identity for 24.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub muscles: Option<Vec<usize>>,
}

impl Default for Config {
    fn default() -> Self {
        let o = FitOptions::default();
        Config {
            start: "paper".into(),
            segment: o.segment,
            burn_in: o.burn_in,
            holdout_every: o.holdout_every,
            max_evaluations: o.max_evaluations,
            blocks: o.blocks,
            force: false,
            muscles: None,
        }
    }
}

pub struct Calibrate {
    config: Config,
    start: SimParams,
}

pub const KIND: StageKind = StageKind::of::<Calibrate>();

impl Kind for Calibrate {
    const NAME: &'static str = "calibrate";
    const LIVE: bool = false;
    type Summary = babble_schemas::summaries::Calibrate;
    type Config = Config;

    fn new(config: Config) -> Result<Self, ConfigError> {
        check_count("segment", config.segment, [2, 100_000], "samples the twin simulates from one settled start")?;
        check_count("burn_in", config.burn_in, [1, config.segment - 1], "fewer than a segment's samples")?;
        check_count("holdout_every", config.holdout_every, [2, 1000], "at least every other segment trains")?;
        let evaluations = usize::try_from(config.max_evaluations).unwrap_or(usize::MAX);
        check_count("max_evaluations", evaluations, [20, 1_000_000], "CMA-ES on 3 parameters needs at least 20")?;
        if config.blocks == 1 || config.blocks > 20 {
            return Err(ConfigError::key(
                "blocks",
                format!("{}: give 0 (no standard errors) or 2 to 20 blocks (1 gives no spread)", config.blocks),
            ));
        }
        let start = SimParams::preset(&config.start).map_err(|e| ConfigError::key("start", e.to_string()))?;
        Ok(Calibrate { config, start })
    }

    fn config(&self) -> &Config {
        &self.config
    }
}

impl Stage for Calibrate {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&SAMPLES]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&TWIN]
    }

    /// A start preset file is read: its hash keys the stage.
    fn files(&self) -> Vec<PathBuf> {
        self.config.start.strip_prefix(babble_arm::sim::preset_file::PREFIX).map(PathBuf::from).into_iter().collect()
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let options = FitOptions {
            segment: c.segment,
            burn_in: c.burn_in,
            holdout_every: c.holdout_every,
            max_evaluations: c.max_evaluations,
            blocks: c.blocks,
            seed: ctx.seed(),
        };
        let (file, sha256) = ctx.input_file(&SAMPLES).unwrap_or_else(|| (PathBuf::from(SAMPLES.id()), String::new()));
        let recording = Recording::from_table_mapped(
            ctx.input(&SAMPLES)?,
            &file.display().to_string(),
            sha256,
            c.muscles.as_deref(),
        )
        .map_err(|e| insufficient(e.to_string()))?;
        let floor = babble_calibrate::floor_for(std::slice::from_ref(&recording), None);
        let calibration =
            babble_calibrate::calibrate(&c.start, &self.start, &[recording], &[], &options).map_err(|e| match e {
                CalibrateError::Table(e) => StageError::Schema(e),
                e => insufficient(e.to_string()),
            })?;
        // A stage has no repeatability run of the recorded arm to read (`babble
        // calibrate --repeatability`): the floor is the start's camera on a PAM arm, else
        // from the recording's revisited postures.
        let judged = babble_calibrate::assess(&calibration, &self.start, &c.start, floor);
        let mut preset = calibration.preset;
        if let Some(misfit) = &judged.misfit {
            if !c.force {
                return Err(insufficient(format!(
                    "{misfit}. No twin written (force = true writes it, marked){}",
                    judged.warnings.iter().map(|w| format!("; {w}")).collect::<String>()
                )));
            }
            preset.description = format!("NOT A TWIN (written with force = true): {misfit}. {}", preset.description);
        }
        if let Some(fit) = preset.fit.as_mut() {
            fit.warnings = judged.warnings.clone();
            fit.misfit = judged.misfit.clone();
        }
        let path = ctx.stage_dir().join(PRESET_FILE);
        let text = format!(
            "# Written by stage `{}` (kind calibrate) from {}; `[arm] preset = \"file:{}\"` runs a pipeline on it.\n{}",
            ctx.instance(),
            file.display(),
            path.display(),
            preset.to_toml()
        );
        write_atomic(&path, text.as_bytes())?;
        let fit = preset.fit.as_ref().expect("a calibration reports its fit");
        let summary = summaries::Calibrate {
            start: fit.start.clone(),
            train_samples: fit.train_samples,
            holdout_samples: fit.holdout_samples,
            train_rms_m: fit.train_rms_m,
            holdout_rms_m: fit.holdout_rms_m,
            start_holdout_rms_m: fit.start_holdout_rms_m,
            evaluations: fit.evaluations,
            stop: fit.stop.clone(),
            preset: path,
            noise_floor_m: judged.floor_m,
            noise_floor_from: judged.floor_from,
            warnings: judged.warnings,
            misfit: judged.misfit,
            recorded_arm: fit.recorded_arm.clone(),
        };
        Ok(Outputs { tables: vec![babble_calibrate::twin::table(&preset)?], summary: summary.to_json() })
    }
}

fn insufficient(message: String) -> StageError {
    StageError::Insufficient { table: SAMPLES.id(), message }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_setting_is_bounded_and_named() {
        let key = |v: serde_json::Value| (KIND.build)(v).err().unwrap().key;
        assert_eq!(key(serde_json::json!({ "segment": 1 })).as_deref(), Some("segment"));
        assert_eq!(key(serde_json::json!({ "segment": 20, "burn_in": 20 })).as_deref(), Some("burn_in"));
        assert_eq!(key(serde_json::json!({ "holdout_every": 1 })).as_deref(), Some("holdout_every"));
        assert_eq!(key(serde_json::json!({ "max_evaluations": 5 })).as_deref(), Some("max_evaluations"));
        assert_eq!(key(serde_json::json!({ "blocks": 1 })).as_deref(), Some("blocks"));
        assert_eq!(key(serde_json::json!({ "start": "moon" })).as_deref(), Some("start"));
        assert_eq!(key(serde_json::json!({ "start": "file:/nonexistent.toml" })).as_deref(), Some("start"));
        let e = (KIND.build)(serde_json::json!({ "segmnt": 60 })).err().unwrap().to_string();
        assert!(e.contains("unknown field `segmnt`"), "{e}");
        let stage = (KIND.build)(serde_json::json!({})).unwrap();
        assert!(!stage.live() && stage.files().is_empty());
        let stage = (KIND.build)(serde_json::json!({ "start": "paper-robot" })).unwrap();
        assert_eq!(stage.inputs()[0].id(), "ingest/samples");
        assert_eq!(stage.outputs()[0].id(), "calibrate/twin");
    }
}
