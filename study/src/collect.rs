//! Reading a finished run back: the stage records that form a consistent chain (each
//! table as its stage last wrote it, each input the table its producer holds now), the
//! summaries' scalars, and per goal the Fig. 7 numbers from `gmm-evaluate`'s tables.

use std::collections::BTreeMap;
use std::path::Path;

use babble_rundir::{Distrust, InputRef, RunDir, StageRecord};
use babble_schemas::gmm::{COVARIANCES, FITS, SUMMARY, covariances, fits, summary};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{canonical_json, read_table, sha256_hex};
use serde_json::Value;

use crate::StudyError;
use crate::plan::PlannedRun;

/// One run as the study sees it.
#[derive(Debug, Clone)]
pub struct RunFacts {
    pub run: PlannedRun,
    /// The trusted instances ([`RunDir::check_run`]), in pipeline order.
    pub records: Vec<StageRecord>,
    /// The instances of the plan left out, and why.
    pub left_out: BTreeMap<String, Distrust>,
    /// Per `gmm-evaluate` instance, goal and data set.
    pub goals: Vec<GoalFacts>,
    /// Per `gmm-fit` instance, goal, data set and P.
    pub fits: Vec<FitFacts>,
    /// Hash of every table the study read from this run (its provenance input).
    pub hash: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct GoalFacts {
    pub evaluate: String,
    pub goal: u32,
    /// The goal x* (m), why it was queried, its distance from home (m; -1 unknown)
    /// and |Q_x̂|, from the CMA-ES stage's summary.
    pub position: [f64; 3],
    pub role: String,
    pub home_distance: f64,
    pub local_samples: u32,
    pub dataset: String,
    pub components: u32,
    pub draws: u32,
    pub error_mean: f64,
    pub error_std: f64,
    pub variance_mean: f64,
    pub variance_std: f64,
    pub muscles_wider: u32,
    pub muscles: u32,
    pub paper_result: bool,
    pub fitted: u32,
    pub trials: u32,
    pub trials_reached: u32,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FitFacts {
    pub fit: String,
    pub goal: u32,
    pub dataset: String,
    pub components: u32,
    pub samples: u32,
    pub bic: f64,
    pub converged: bool,
    pub chosen: bool,
    pub skipped: String,
}

/// Why a planned run is not part of the study's tables.
#[derive(Debug, Clone, PartialEq)]
pub enum Missing {
    NotRun,
    /// The directory holds a run of other settings (an older plan), or one that was
    /// interrupted: it has no marker of this plan's run.
    Unfinished,
}

impl RunFacts {
    /// The record of the instance of `kind` that claims report on: the one named
    /// after its kind, else the only one of that kind.
    pub fn canonical(&self, kind: &str) -> Option<&StageRecord> {
        self.records.iter().find(|r| r.stage == kind).or_else(|| {
            let of_kind: Vec<&StageRecord> = self.records.iter().filter(|r| r.kind == kind).collect();
            (of_kind.len() == 1).then(|| of_kind[0])
        })
    }

    /// The canonical instance's summary of the kind `S` belongs to; None when the run
    /// lacks the stage or its record holds another shape (an older version's).
    pub fn summary<S: Summary>(&self) -> Option<S> {
        S::from_json(&self.canonical(S::KIND)?.summary)
    }

    /// Every scalar of every summary: `<instance>.<key>` → value.
    pub fn scalars(&self) -> Vec<(String, Scalar)> {
        let mut out = Vec::new();
        for r in &self.records {
            flatten(&r.stage, &r.summary, &mut out);
        }
        out
    }

    /// The chosen fits of the canonical `gmm-fit` instance.
    pub fn chosen_fits(&self) -> Vec<&FitFacts> {
        let Some(fit) = self.canonical("gmm-fit") else { return Vec::new() };
        self.fits.iter().filter(|f| f.fit == fit.stage && f.chosen).collect()
    }

    /// The goals of the canonical `gmm-evaluate` instance.
    pub fn canonical_goals(&self) -> Vec<&GoalFacts> {
        let Some(ev) = self.canonical("gmm-evaluate") else { return Vec::new() };
        self.goals.iter().filter(|g| g.evaluate == ev.stage).collect()
    }
}

/// A summary's scalar as its JSON has it: a count, a measure or a flag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    Int(i64),
    Float(f64),
    Flag(bool),
}

impl Scalar {
    /// As a number (a flag as 0/1).
    pub fn as_f64(self) -> f64 {
        match self {
            Scalar::Int(i) => i as f64,
            Scalar::Float(f) => f,
            Scalar::Flag(b) => f64::from(u8::from(b)),
        }
    }
}

/// Numbers as they are (integers apart from floats), booleans as flags, objects by
/// dotted keys, arrays by index; per-item lists (`per_goal`, `fits`) are left to the
/// goal table.
pub fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, Scalar)>) {
    match v {
        Value::Object(map) => {
            for (k, v) in map {
                if k == "per_goal" || k == "fits" {
                    continue;
                }
                flatten(&format!("{prefix}.{k}"), v, out);
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                flatten(&format!("{prefix}.{i}"), v, out);
            }
        }
        Value::Number(n) => {
            if let Some(i) = n.as_i64().filter(|_| !n.is_f64()) {
                out.push((prefix.to_string(), Scalar::Int(i)));
            } else if let Some(f) = n.as_f64().filter(|f| f.is_finite()) {
                out.push((prefix.to_string(), Scalar::Float(f)));
            }
        }
        Value::Bool(b) => out.push((prefix.to_string(), Scalar::Flag(*b))),
        _ => {}
    }
}

/// Read run `run` of the study in `dir`, or say why it is missing.
pub fn collect(dir: &Path, run: &PlannedRun, instances: &[String]) -> Result<Result<RunFacts, Missing>, StudyError> {
    let root = dir.join(&run.dir);
    if !root.is_dir() {
        return Ok(Err(Missing::NotRun));
    }
    let store = RunDir::new(&root);
    if store.study_run().as_ref().map(|m| &m.spec) != Some(&run.spec) {
        return Ok(Err(Missing::Unfinished));
    }
    let mut check = store.check_run();
    let records: Vec<StageRecord> = instances.iter().filter_map(|name| check.trusted.remove(name)).collect();
    let left_out = check.problems.into_iter().filter(|(s, _)| instances.contains(s)).collect();
    let mut goals = Vec::new();
    for ev in records.iter().filter(|r| r.kind == "gmm-evaluate") {
        goals.extend(goal_facts(&store, ev, &records)?);
    }
    let mut fits = Vec::new();
    for fit in records.iter().filter(|r| r.kind == "gmm-fit") {
        fits.extend(fit_facts(&store, fit)?);
    }
    let tables: BTreeMap<&str, &BTreeMap<String, String>> =
        records.iter().map(|r| (r.stage.as_str(), &r.outputs)).collect();
    let hash = sha256_hex(canonical_json(&tables).as_bytes());
    Ok(Ok(RunFacts { run: run.clone(), records, left_out, goals, fits, hash }))
}

/// The instances whose tables `record` read (`instance/table` inputs; files and arm
/// states lead to no record).
fn producers(record: &StageRecord) -> impl Iterator<Item = String> {
    record.input_refs().filter_map(|(r, _)| match r {
        InputRef::Table { instance, .. } => Some(instance),
        _ => None,
    })
}

/// The records `record` read from, transitively, of kind `kind`.
fn upstream<'a>(record: &'a StageRecord, records: &'a [StageRecord], kind: &str) -> Option<&'a StageRecord> {
    let mut queue: Vec<String> = producers(record).collect();
    let mut seen: Vec<String> = Vec::new();
    while let Some(name) = queue.pop() {
        if seen.contains(&name) {
            continue;
        }
        let Some(r) = records.iter().find(|r| r.stage == name) else { continue };
        seen.push(name);
        if r.kind == kind {
            return Some(r);
        }
        queue.extend(producers(r));
    }
    None
}

fn fit_facts(store: &RunDir, fit: &StageRecord) -> Result<Vec<FitFacts>, StudyError> {
    let schema = |e: babble_schemas::SchemaError| StudyError::Run(e.to_string());
    let (t, _) = read_table(&store.table_path(&fit.stage, &FITS), &FITS).map_err(schema)?;
    let (goal, dataset) = (t.get(fits::GOAL).map_err(schema)?, t.get(fits::DATASET).map_err(schema)?);
    let (p, n) = (t.get(fits::COMPONENTS).map_err(schema)?, t.get(fits::SAMPLES).map_err(schema)?);
    let (bic, converged) = (t.get(fits::BIC).map_err(schema)?, t.get(fits::CONVERGED).map_err(schema)?);
    let (chosen, skipped) = (t.get(fits::CHOSEN).map_err(schema)?, t.get(fits::SKIPPED).map_err(schema)?);
    Ok((0..t.rows())
        .map(|i| FitFacts {
            fit: fit.stage.clone(),
            goal: goal[i],
            dataset: dataset[i].clone(),
            components: p[i],
            samples: n[i],
            bic: bic[i],
            converged: converged[i],
            chosen: chosen[i],
            skipped: skipped[i].clone(),
        })
        .collect())
}

fn goal_facts(store: &RunDir, ev: &StageRecord, records: &[StageRecord]) -> Result<Vec<GoalFacts>, StudyError> {
    let schema = |e: babble_schemas::SchemaError| StudyError::Run(e.to_string());
    let (su, _) = read_table(&store.table_path(&ev.stage, &SUMMARY), &SUMMARY).map_err(schema)?;
    let (cov, _) = read_table(&store.table_path(&ev.stage, &COVARIANCES), &COVARIANCES).map_err(schema)?;
    let n = cov.width;
    let (cg, cd, cm) = (
        cov.get(covariances::GOAL).map_err(schema)?,
        cov.get(covariances::DATASET).map_err(schema)?,
        cov.get(covariances::COVARIANCE).map_err(schema)?,
    );
    let diagonal = |goal: u32, dataset: &str| -> Option<Vec<f64>> {
        let i = (0..cov.rows()).find(|&i| cg[i] == goal && cd[i] == dataset)?;
        let m = cm.row(i);
        Some((0..n).map(|k| m[k * n + k]).collect())
    };
    let fit = upstream(ev, records, "gmm-fit").and_then(|r| summaries::GmmFit::from_json(&r.summary));
    let cma_record = upstream(ev, records, "cma-babbling");
    let cma = cma_record.and_then(|r| summaries::CmaBabbling::from_json(&r.summary));
    let evaluated = summaries::GmmEvaluate::from_json(&ev.summary);
    let trials = cma_record.and_then(|c| c.setting(babble_rundir::settings::CMA_TRIALS)?.as_u64()).unwrap_or(0) as u32;
    let goals = su.get(summary::GOAL).map_err(schema)?;
    let datasets = su.get(summary::DATASET).map_err(schema)?;
    let (components, samples) =
        (su.get(summary::COMPONENTS).map_err(schema)?, su.get(summary::SAMPLES).map_err(schema)?);
    let (em, es) = (su.get(summary::ERROR_MEAN).map_err(schema)?, su.get(summary::ERROR_STD).map_err(schema)?);
    let (vm, vs) = (su.get(summary::VARIANCE_MEAN).map_err(schema)?, su.get(summary::VARIANCE_STD).map_err(schema)?);
    let mut out = Vec::new();
    for i in 0..su.rows() {
        let goal = goals[i];
        let wider = match (diagonal(goal, "baseline"), diagonal(goal, "cma")) {
            (Some(b), Some(c)) => b.iter().zip(&c).filter(|(b, c)| c > b).count() as u32,
            _ => 0,
        };
        let fitted = fit
            .as_ref()
            .and_then(|f| f.fits.iter().find(|x| x.goal == goal && x.dataset == datasets[i]))
            .map_or(0, |x| x.samples) as u32;
        let queried = cma.as_ref().and_then(|c| c.per_goal.iter().find(|g| g.goal == goal));
        let reached = queried.map_or(0, |g| g.trials_reached) as u32;
        out.push(GoalFacts {
            evaluate: ev.stage.clone(),
            goal,
            position: queried.map_or([f64::NAN; 3], |g| g.position),
            role: queried.map(|g| g.role.clone()).filter(|r| !r.is_empty()).unwrap_or_else(|| "unknown".into()),
            home_distance: queried.and_then(|g| g.home_distance_m).unwrap_or(-1.0),
            local_samples: queried.map_or(0, |g| g.local_samples) as u32,
            dataset: datasets[i].clone(),
            components: components[i],
            draws: samples[i],
            error_mean: em[i],
            error_std: es[i],
            variance_mean: vm[i],
            variance_std: vs[i],
            muscles_wider: wider,
            muscles: n as u32,
            paper_result: evaluated
                .as_ref()
                .and_then(|e| e.per_goal.iter().find(|g| g.goal == goal))
                .is_some_and(|g| g.paper_result),
            fitted,
            trials,
            trials_reached: reached,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summaries_flatten_to_dotted_scalars() {
        let v = serde_json::json!({
            "goals": 10, "ok": true, "name": "x",
            "curve": [{"mean_m": 0.1}, {"mean_m": 0.05}],
            "xs": {"mean_m": 0.013}, "per_goal": [{"goal": 1}],
        });
        let mut out = Vec::new();
        flatten("s", &v, &mut out);
        let keys: Vec<&str> = out.iter().map(|(k, _)| k.as_str()).collect();
        assert_eq!(keys, ["s.curve.0.mean_m", "s.curve.1.mean_m", "s.goals", "s.ok", "s.xs.mean_m"]);
        assert_eq!(out[2].1, Scalar::Int(10), "a count stays an integer");
        assert_eq!(out[3].1, Scalar::Flag(true));
        assert_eq!(out[0].1, Scalar::Float(0.1));
        let mut out = Vec::new();
        flatten("s", &serde_json::json!({ "n": 798.0 }), &mut out);
        assert_eq!(out[0].1, Scalar::Float(798.0), "a measure that happens to be whole stays a float");
    }
}
