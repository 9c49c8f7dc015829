//! `[arm.measured]`: an arm's scale measured on the arm before any learning, by `babble
//! arm scale` (which prints this section): the hand's workspace over random postures,
//! its box, the repeatability D and how long commands were held. The workspace sets
//! the stages' default lengths ([`babble_stage::ArmFacts::scale`]); the rest says what
//! the arm was measured to be, beside it in the pipeline and its stored configuration.

use serde::{Deserialize, Serialize};

/// `[arm] measured`: the section itself, or `"file:PATH"`, the file `babble arm scale
/// --out PATH` wrote (read when the pipeline loads, and kept inline from then on).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Measured {
    Inline(MeasuredScale),
    File(String),
}

/// A string is a file reference, a table the section: a bad key in the table is named
/// (an untagged enum would only say that nothing matched).
impl<'de> Deserialize<'de> for Measured {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Measured;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("the [arm.measured] section, or \"file:PATH\" of `babble arm scale --out`")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Measured, E> {
                Ok(Measured::File(v.to_string()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<Measured, A::Error> {
                MeasuredScale::deserialize(serde::de::value::MapAccessDeserializer::new(map)).map(Measured::Inline)
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// A measured scale that cannot be used, by what is wrong with it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeasuredError {
    #[error("`{0}`: give the section ([arm.measured]) or \"file:PATH\" of `babble arm scale --out`")]
    Reference(String),
    #[error("file:{path}: {message}")]
    File { path: String, message: String },
    #[error("{key} = {value}: {expected}")]
    Value { key: &'static str, value: String, expected: &'static str },
}

impl Measured {
    /// The measurement, reading a `file:` reference (size-limited) into it.
    pub fn resolve(&self) -> Result<MeasuredScale, MeasuredError> {
        let path = match self {
            Measured::Inline(m) => return Ok(m.clone()),
            Measured::File(reference) => {
                reference.strip_prefix("file:").ok_or_else(|| MeasuredError::Reference(reference.clone()))?
            }
        };
        let file_error = |message: String| MeasuredError::File { path: path.to_string(), message };
        let bytes = babble_files::read(std::path::Path::new(path), babble_files::TEXT_LIMIT, "measured scale")
            .map_err(|e| file_error(e.to_string()))?;
        let text = String::from_utf8(bytes).map_err(|_| file_error("not UTF-8 text".into()))?;
        #[derive(Deserialize)]
        struct Arm {
            measured: MeasuredScale,
        }
        #[derive(Deserialize)]
        struct File {
            arm: Arm,
        }
        let file: File = toml::from_str(&text)
            .map_err(|e| file_error(format!("not the [arm.measured] section `babble arm scale` writes: {e}")))?;
        Ok(file.arm.measured)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredScale {
    /// Volume of the convex hull of the hand over `postures` random postures (m³).
    pub workspace_m3: f64,
    /// The random postures reached.
    pub postures: usize,
    /// The hand's extent over them, `[[min x, min y, min z], [max x, max y, max z]]` (m,
    /// in the arm's frame).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub box_m: Option<[[f64; 3]; 2]>,
    /// The repeatability D (m): the paper's protocol, over fewer postures than a run's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub d_m: Option<f64>,
    /// Robot time a command was held, median and longest (s): the arm's settle time on
    /// an arm that settles, its command period on one paced at a rate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_median_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_max_s: Option<f64>,
    /// The command that measured it, and the arm it ran on.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub by: String,
}

impl MeasuredScale {
    /// Every value finite and in a range an arm can have.
    pub fn validate(&self) -> Result<(), MeasuredError> {
        let bad = |key, value: &dyn std::fmt::Debug, expected| {
            Err(MeasuredError::Value { key, value: format!("{value:?}"), expected })
        };
        if !(self.workspace_m3.is_finite() && self.workspace_m3 > 1e-12 && self.workspace_m3 < 1e3) {
            return bad(
                "workspace_m3",
                &self.workspace_m3,
                "give a volume in (0, 1000) m³, as `babble arm scale` prints",
            );
        }
        if self.postures < 4 {
            return bad("postures", &self.postures, "a hull needs at least 4 postures");
        }
        for (key, v) in [("d_m", self.d_m), ("hold_median_s", self.hold_median_s), ("hold_max_s", self.hold_max_s)] {
            if let Some(v) = v
                && !(v.is_finite() && (0.0..1e4).contains(&v))
            {
                return bad(key, &v, "give a finite, non-negative value");
            }
        }
        if let Some([lo, hi]) = self.box_m
            && !(0..3).all(|k| lo[k].is_finite() && hi[k].is_finite() && lo[k] <= hi[k])
        {
            return bad("box_m", &[lo, hi], "give [[min x, min y, min z], [max x, max y, max z]]");
        }
        Ok(())
    }
}

/// How `babble arm scale` measures: `postures` uniform random postures for the
/// workspace, then the repeatability protocol over `repeat_postures` × `repeats`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaleOptions {
    pub postures: usize,
    pub repeat_postures: usize,
    pub repeats: usize,
    pub seed: u64,
}

impl Default for ScaleOptions {
    /// The goal-space stage's 2000 postures (the paper's); D over 10 × 5.
    fn default() -> Self {
        ScaleOptions { postures: 2000, repeat_postures: 10, repeats: 5, seed: 1 }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ScaleError {
    #[error(transparent)]
    Arm(#[from] babble_arm::ArmError),
    #[error("the hand's positions over {postures} postures span no volume: {message}")]
    Hull { postures: usize, message: String },
    #[error("{0}")]
    Setting(String),
    #[error(transparent)]
    Measured(#[from] MeasuredError),
}

/// Measure the scale of `arm` (through its safety layer: every command is one a stage
/// could send). Uniform random postures within the arm's range, each reached by
/// via-points from the last as the goal-space stage reaches them, from seed stream
/// (seed, "arm-scale", "postures"); then D. `by` names the command for the record.
pub fn measure(
    arm: &mut babble_arm::Arm,
    options: &ScaleOptions,
    by: String,
    progress: bool,
) -> Result<MeasuredScale, ScaleError> {
    use rand::RngExt;
    if options.postures < 4 {
        return Err(ScaleError::Setting(format!("--postures {}: a hull needs at least 4", options.postures)));
    }
    if options.repeat_postures > 0 && options.repeats < 2 {
        return Err(ScaleError::Setting("--repeats must be at least 2 (or --repeat-postures 0: no D)".into()));
    }
    let n = arm.info().n_muscles();
    let [lo, hi] = arm.info().pressure_range;
    let mut rng = babble_seeds::stream!(options.seed, "arm-scale", "postures");
    let bar =
        if progress { indicatif::ProgressBar::new(options.postures as u64) } else { indicatif::ProgressBar::hidden() };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} postures, {per_sec}, ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix("arm scale");
    let (mut positions, mut holds, mut last_t) = (Vec::with_capacity(options.postures), Vec::new(), None);
    for _ in 0..options.postures {
        let target: Vec<f64> = (0..n).map(|_| rng.random_range(lo..=hi)).collect();
        let steps = arm.reach(&target)?;
        for s in &steps {
            if let Some(t0) = last_t {
                holds.push(s.observation.t - t0);
            }
            last_t = Some(s.observation.t);
        }
        positions.push(steps.last().expect("reach returns at least one step").observation.x);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let hull = babble_goal_space::hull::ConvexHull::of(&positions)
        .map_err(|e| ScaleError::Hull { postures: positions.len(), message: e.to_string() })?;
    let lo_hi = |f: fn(f64, f64) -> f64, start: f64| -> [f64; 3] {
        std::array::from_fn(|k| positions.iter().map(|p| p[k]).fold(start, f))
    };
    let box_m = [lo_hi(f64::min, f64::INFINITY), lo_hi(f64::max, f64::NEG_INFINITY)];
    let d_m = if options.repeat_postures > 0 {
        Some(babble_arm::repeatability::measure(arm, options.repeat_postures, options.repeats, options.seed)?.d)
    } else {
        None
    };
    holds.sort_by(f64::total_cmp);
    let median = (!holds.is_empty()).then(|| holds[holds.len() / 2]);
    let scale = MeasuredScale {
        workspace_m3: hull.volume(),
        postures: options.postures,
        box_m: Some(box_m),
        d_m,
        hold_median_s: median,
        hold_max_s: holds.last().copied(),
        by,
    };
    scale.validate()?;
    Ok(scale)
}

/// The scale as the TOML section a pipeline's `[arm]` takes, with a header saying what
/// it sets.
pub fn to_toml(scale: &MeasuredScale, arm: &str) -> String {
    #[derive(Serialize)]
    struct Arm<'a> {
        measured: &'a MeasuredScale,
    }
    #[derive(Serialize)]
    struct Wrapper<'a> {
        arm: Arm<'a>,
    }
    let s = (scale.workspace_m3 / babble_arm::sim::preset::PAPER_WORKSPACE_M3).cbrt();
    format!(
        "# The scale of `{arm}`, measured on it by `{}` (babble {}).\n\
         # In a pipeline's [arm], every length a stage does not set is the paper's × (workspace /\n\
         # the paper arm's {:.6} m³)^(1/3) = {s:.4} (docs/fidelity.md, \"Lengths on another arm\").\n{}",
        scale.by,
        env!("CARGO_PKG_VERSION"),
        babble_arm::sim::preset::PAPER_WORKSPACE_M3,
        toml::to_string(&Wrapper { arm: Arm { measured: scale } }).expect("plain data")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_section_a_file_reference_and_a_misspelt_key() {
        #[derive(Deserialize)]
        struct Arm {
            measured: Measured,
        }
        let inline: Arm = toml::from_str("[measured]\nworkspace_m3 = 0.2\npostures = 2000\n").unwrap();
        assert!(matches!(inline.measured, Measured::Inline(ref m) if m.workspace_m3 == 0.2 && m.d_m.is_none()));
        let file: Arm = toml::from_str("measured = \"file:scale.toml\"\n").unwrap();
        assert_eq!(file.measured, Measured::File("file:scale.toml".into()));
        let e = toml::from_str::<Arm>("[measured]\nworkspace_m3 = 0.2\npostures = 2000\nworkspce = 1\n").err().unwrap();
        assert!(e.to_string().contains("unknown field `workspce`"), "{e}");
        let e = Measured::File("scale.toml".into()).resolve().unwrap_err().to_string();
        assert!(e.contains("file:PATH"), "{e}");
        // Stored inline (as a log's arm_spec carries it), it reads back.
        let json = serde_json::to_string(&inline.measured).unwrap();
        assert_eq!(serde_json::from_str::<Measured>(&json).unwrap(), inline.measured);
    }

    #[test]
    fn a_measurement_out_of_range_is_named() {
        let ok = MeasuredScale {
            workspace_m3: 0.166,
            postures: 2000,
            box_m: Some([[-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]]),
            d_m: Some(0.015),
            hold_median_s: Some(3.0),
            hold_max_s: Some(10.0),
            by: String::new(),
        };
        assert!(ok.validate().is_ok());
        let e = MeasuredScale { workspace_m3: f64::NAN, ..ok.clone() }.validate().unwrap_err().to_string();
        assert!(e.contains("workspace_m3"), "{e}");
        let e = MeasuredScale { d_m: Some(-1.0), ..ok.clone() }.validate().unwrap_err().to_string();
        assert!(e.contains("d_m"), "{e}");
        let e = MeasuredScale { box_m: Some([[1.0; 3], [0.0; 3]]), ..ok.clone() }.validate().unwrap_err().to_string();
        assert!(e.contains("box_m"), "{e}");
        let e = MeasuredScale { postures: 2, ..ok }.validate().unwrap_err().to_string();
        assert!(e.contains("postures"), "{e}");
    }
}
