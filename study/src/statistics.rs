//! A simulated arm matched to a robot's *published statistics*, when there are no
//! recordings of it: CMA-ES over chosen simulator parameters, each candidate judged by
//! the median over seeds of numbers a pipeline measures on it (D, |X_C|, errors…)
//! against their published values.
//!
//! What may enter is declared, and what must not is enforced: a statistics file names
//! the stage kinds held out, and a pipeline containing one is refused, so none of
//! their numbers can reach the fit (the paper-robot preset holds out all of §V).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use babble_arm::SimParams;
use babble_arm::sim::preset_file::{MatchReport, MatchedTarget, PresetFile};
use babble_cmaes::bounds::Axis;
use babble_cmaes::{Cmaes, Options, StopOptions};
use babble_runner::{Pipeline, RunOptions};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Deserialize;

use crate::StudyError;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatisticsFile {
    pub description: String,
    /// The pipeline measured on each candidate (relative to the working directory).
    pub pipeline: PathBuf,
    /// The preset the fit starts from and keeps what it does not fit.
    #[serde(default = "paper")]
    pub start: String,
    /// Seeds A..=B of the pipeline per candidate; each target is their median.
    pub seeds: [u64; 2],
    /// Stage kinds whose numbers must not enter (refused in the pipeline).
    #[serde(default)]
    pub held_out: Vec<String>,
    /// Candidates CMA-ES may evaluate.
    pub evaluations: u64,
    #[serde(default = "one")]
    pub seed: u64,
    #[serde(rename = "target")]
    pub targets: Vec<Target>,
    #[serde(rename = "parameter")]
    pub parameters: Vec<Parameter>,
}

fn paper() -> String {
    "paper".into()
}

fn one() -> u64 {
    1
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Target {
    pub name: String,
    /// A summary number as `babble study` names it (`instance.key.subkey`).
    pub summary: String,
    /// Divide by this summary number (a ratio such as |X_S| / |X_C|).
    #[serde(default)]
    pub over: Option<String>,
    /// The published value, in the summary's units.
    pub value: f64,
    /// Where it is published.
    pub source: String,
    #[serde(default = "unit")]
    pub weight: f64,
}

fn unit() -> f64 {
    1.0
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    /// A numeric key of `SimParams`.
    pub key: String,
    pub range: [f64; 2],
    /// Search on a log axis (scales).
    #[serde(default)]
    pub log: bool,
}

impl StatisticsFile {
    pub fn read(path: &Path) -> Result<Self, StudyError> {
        let io = |message: String| StudyError::Io { path: path.display().to_string(), message };
        let text = babble_files::read_text(path, babble_files::TEXT_LIMIT, "statistics file")
            .map_err(|e| StudyError::Request(e.to_string()))?;
        let file: StatisticsFile = toml::from_str(&text).map_err(|e| io(babble_files::cut(&e.to_string())))?;
        file.validate().map_err(|e| io(e.to_string()))?;
        Ok(file)
    }

    fn validate(&self) -> Result<(), StatisticsError> {
        if self.seeds[1] < self.seeds[0] {
            return Err(StatisticsError::Seeds(self.seeds));
        }
        if self.targets.is_empty() || self.parameters.is_empty() {
            return Err(StatisticsError::Nothing);
        }
        if let Some(t) = self.targets.iter().find(|t| !(t.value.is_finite() && t.value > 0.0 && t.weight > 0.0)) {
            return Err(StatisticsError::Target(t.name.clone()));
        }
        let start = SimParams::preset(&self.start).map_err(StatisticsError::Start)?;
        for p in &self.parameters {
            let [lo, hi] = p.range;
            if !(lo.is_finite() && hi.is_finite() && lo < hi && (!p.log || lo > 0.0)) {
                return Err(StatisticsError::Range { key: p.key.clone(), range: p.range });
            }
            for end in [lo, hi] {
                start
                    .with(&[(p.key.as_str(), end)])
                    .map_err(|source| StatisticsError::Parameter { key: p.key.clone(), source })?;
            }
        }
        if self.evaluations < 10 {
            return Err(StatisticsError::Evaluations(self.evaluations));
        }
        Ok(())
    }
}

/// A statistics file that cannot be fitted, by what is wrong in it.
#[derive(Debug, thiserror::Error)]
pub enum StatisticsError {
    #[error("seeds {0:?}: give [first, last]")]
    Seeds([u64; 2]),
    #[error("give at least one [[target]] and one [[parameter]]")]
    Nothing,
    #[error("target `{0}`: value and weight must be positive (the fit compares log ratios)")]
    Target(String),
    #[error(transparent)]
    Start(babble_arm::ArmError),
    #[error("parameter `{key}`: range {range:?} is not an increasing (positive, for log) pair")]
    Range { key: String, range: [f64; 2] },
    #[error("parameter `{key}`: {source}")]
    Parameter { key: String, source: babble_arm::ParamError },
    #[error("evaluations = {0}: CMA-ES needs at least 10")]
    Evaluations(u64),
}

impl Parameter {
    fn axis(&self) -> Axis {
        Axis { range: self.range, log: self.log }
    }
}

/// Medians over the seeds of every target's number on `params`.
fn measure(file: &StatisticsFile, text: &str, params: &SimParams, work: &Path) -> Result<Vec<f64>, StudyError> {
    let preset = work.join("candidate.toml");
    let body = PresetFile {
        description: "a candidate of babble calibrate --statistics".into(),
        params: params.clone(),
        uncertainty: BTreeMap::new(),
        fit: None,
        matched: None,
        recordings: vec![],
    };
    babble_schemas::write_atomic(&preset, body.to_toml().as_bytes()).map_err(|e| StudyError::Run(e.to_string()))?;
    let seeds: Vec<u64> = (file.seeds[0]..=file.seeds[1]).collect();
    let runs: Vec<Result<BTreeMap<String, f64>, StudyError>> = seeds
        .par_iter()
        .map(|&seed| {
            let sets = vec![format!("seed={seed}"), format!("arm.preset=\"file:{}\"", preset.display())];
            let pipeline =
                Pipeline::parse(text, &file.pipeline.display().to_string(), &sets).map_err(StudyError::Pipeline)?;
            let out = work.join(format!("seed-{seed}"));
            let options = RunOptions { out: out.clone(), quiet: true, ..Default::default() };
            let report = babble_runner::run(&pipeline, &options).map_err(StudyError::Pipeline)?;
            let _ = std::fs::remove_dir_all(&out);
            let mut flat = Vec::new();
            for s in &report.stages {
                crate::collect::flatten(&s.stage, &s.summary, &mut flat);
            }
            Ok(flat.into_iter().map(|(k, v)| (k, v.as_f64())).collect())
        })
        .collect();
    let runs: Vec<BTreeMap<String, f64>> = runs.into_iter().collect::<Result<_, _>>()?;
    file.targets
        .iter()
        .map(|t| {
            let get = |key: &str, run: &BTreeMap<String, f64>| {
                run.get(key).copied().ok_or_else(|| {
                    let known: Vec<&String> = run.keys().take(12).collect();
                    StudyError::Request(format!(
                        "target `{}`: the pipeline reports no `{key}` (it has {known:?}…)",
                        t.name
                    ))
                })
            };
            let values: Vec<f64> = runs
                .iter()
                .map(|r| Ok(get(&t.summary, r)? / t.over.as_deref().map_or(Ok(1.0), |o| get(o, r))?))
                .collect::<Result<_, StudyError>>()?;
            Ok(crate::stats::quantile(&values, 0.5).unwrap_or(f64::NAN))
        })
        .collect()
}

fn loss(file: &StatisticsFile, medians: &[f64]) -> f64 {
    let l: f64 = file
        .targets
        .iter()
        .zip(medians)
        .map(|(t, m)| if *m > 0.0 && m.is_finite() { t.weight * (m / t.value).ln().powi(2) } else { t.weight * 25.0 })
        .sum();
    l / file.targets.iter().map(|t| t.weight).sum::<f64>()
}

/// Fit the file's parameters; the preset with what entered and what was held out.
pub fn match_statistics(file: &StatisticsFile, work: &Path, progress: bool) -> Result<PresetFile, StudyError> {
    let source = babble_runner::PipelineSource::resolve(&file.pipeline).map_err(StudyError::Pipeline)?;
    let text = source.text().map_err(StudyError::Pipeline)?;
    let pipeline = Pipeline::parse(&text, &source.origin(), &[]).map_err(StudyError::Pipeline)?;
    if let Some(i) = pipeline.instances.iter().find(|i| file.held_out.iter().any(|k| k == i.kind.name)) {
        return Err(StudyError::Request(format!(
            "{}: stage `{}` is of kind `{}`, which the statistics file holds out; its numbers must not enter the fit, \
             so the pipeline may not run it",
            file.pipeline.display(),
            i.name,
            i.kind.name
        )));
    }
    let start = SimParams::preset(&file.start).map_err(|e| StudyError::Request(e.to_string()))?;
    let params_at = |u: &[f64]| -> SimParams {
        let values: Vec<(&str, f64)> =
            file.parameters.iter().zip(u).map(|(p, &u)| (p.key.as_str(), p.axis().from_unit(u))).collect();
        start.with(&values).expect("validated ranges")
    };
    let u0: Vec<f64> = file
        .parameters
        .iter()
        .map(|p| p.axis().to_unit(start.value(&p.key).unwrap_or(p.range[0])).clamp(0.05, 0.95))
        .collect();
    let n = u0.len();
    let stop = StopOptions { maxfevals: Some(file.evaluations), tolx: 1e-3, tolfun: 1e-4, ..StopOptions::default() };
    let es = Cmaes::new(
        &u0,
        0.2,
        Options { lambda: None, bounds: Some((vec![0.0; n], vec![1.0; n])), stop, seed: file.seed },
    )
    .map_err(|e| StudyError::Request(e.to_string()))?;
    let bar = if progress { ProgressBar::new(file.evaluations) } else { ProgressBar::hidden() };
    bar.set_style(
        ProgressStyle::with_template("{prefix:>12} [{bar:32}] {pos}/{len} candidates · {per_sec} · ETA {eta} · {msg}")
            .expect("a valid template"),
    );
    bar.set_prefix("statistics");
    let mut k = 0usize;
    let mut best: Option<(f64, Vec<f64>, Vec<f64>)> = None;
    // Candidates one at a time: each runs a whole study of seeds (in parallel) itself.
    let mut problem = babble_cmaes::Generations(|_, xs: &[Vec<f64>]| {
        let mut fs = Vec::with_capacity(xs.len());
        for u in xs {
            let dir = work.join(format!("candidate-{k}"));
            k += 1;
            let medians = measure(file, &text, &params_at(u), &dir)?;
            let _ = std::fs::remove_dir_all(&dir);
            let f = loss(file, &medians);
            if best.as_ref().is_none_or(|b| f < b.0) {
                best = Some((f, u.clone(), medians));
            }
            fs.push(f);
            bar.inc(1);
            bar.set_message(format!("best loss {:.4}", best.as_ref().map_or(f64::NAN, |b| b.0)));
        }
        Ok::<_, StudyError>(fs)
    });
    let es = babble_cmaes::run(es, &mut problem)
        .map_err(|e| match e {
            babble_cmaes::ExecError::Engine(e) => StudyError::Request(e.to_string()),
            babble_cmaes::ExecError::Problem(e) => e,
        })?
        .es;
    bar.finish_and_clear();
    let (f, u, medians) = best.expect("CMA-ES evaluated at least one candidate");
    let params = params_at(&u);
    let start_medians = measure(file, &text, &start, &work.join("start"))?;
    let matched = MatchReport {
        version: env!("CARGO_PKG_VERSION").into(),
        pipeline: file.pipeline.display().to_string(),
        seeds: file.seeds,
        fitted: file.parameters.iter().map(|p| p.key.clone()).collect(),
        held_out: file.held_out.clone(),
        start: file.start.clone(),
        targets: file
            .targets
            .iter()
            .zip(medians.iter().zip(&start_medians))
            .map(|(t, (m, s))| MatchedTarget {
                name: t.name.clone(),
                summary: t.over.as_ref().map_or_else(|| t.summary.clone(), |o| format!("{} / {o}", t.summary)),
                source: t.source.clone(),
                published: t.value,
                matched: *m,
                start: *s,
            })
            .collect(),
        loss: f,
        evaluations: es.evaluations(),
        stop: es.stop().map(|s| s.label().to_string()).unwrap_or_default(),
    };
    Ok(PresetFile {
        description: file.description.clone(),
        params,
        uncertainty: BTreeMap::new(),
        fit: None,
        matched: Some(matched),
        recordings: vec![],
    })
}
