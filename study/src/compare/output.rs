//! A comparison written down (its tables, with provenance) and the queries its
//! report makes of it.

use super::*;

impl Comparison {
    /// The tables: the truth's `points` (a copy, so the comparison stands alone),
    /// `curves`, `sets` and `runs`.
    pub fn tables(&self) -> Result<Vec<Table>, StudyError> {
        let schema = |e: babble_schemas::SchemaError| StudyError::Run(e.to_string());
        let goals = self.truth.points.len() as u32;
        let points: Vec<(&RunResult, &CurvePoint)> =
            self.runs.iter().flat_map(|r| r.curve.iter().map(move |c| (r, c))).collect();
        let curves = Table::new(
            &CURVES,
            0,
            vec![
                curves::METHOD.with(points.iter().map(|(r, _)| r.method.clone()).collect()),
                curves::SEED.with(points.iter().map(|(r, _)| r.seed).collect()),
                curves::SAMPLES.with(points.iter().map(|(_, c)| c.samples as u32).collect()),
                curves::COMMANDS.with(points.iter().map(|(_, c)| c.commands).collect()),
                curves::ROBOT_TIME_S.with(points.iter().map(|(r, c)| c.commands as f64 * r.period).collect()),
                curves::GOALS.with(points.iter().map(|_| goals).collect()),
                curves::MEAN_M.with(points.iter().map(|(_, c)| c.mean_m).collect()),
                curves::MEDIAN_M.with(points.iter().map(|(_, c)| c.median_m).collect()),
                curves::INTERIOR_MEAN_M.with(points.iter().map(|(_, c)| c.interior_mean_m).collect()),
            ],
        )
        .map_err(schema)?;
        let rows: Vec<(&RunResult, &SetScore)> =
            self.runs.iter().flat_map(|r| r.sets.iter().map(move |s| (r, s))).collect();
        let sets = Table::new(
            &SETS,
            0,
            vec![
                sets::METHOD.with(rows.iter().map(|(r, _)| r.method.clone()).collect()),
                sets::SEED.with(rows.iter().map(|(r, _)| r.seed).collect()),
                sets::SET.with(rows.iter().map(|(_, s)| s.set.clone()).collect()),
                sets::GOALS.with(rows.iter().map(|(_, s)| s.goals as u32).collect()),
                sets::PRECISION.with(rows.iter().map(|(_, s)| s.precision).collect()),
                sets::RECALL.with(rows.iter().map(|(_, s)| s.recall).collect()),
                sets::F1.with(rows.iter().map(|(_, s)| s.f1).collect()),
            ],
        )
        .map_err(schema)?;
        let r = &self.runs;
        let runs = Table::new(
            &RUNS,
            0,
            vec![
                runs::METHOD.with(r.iter().map(|r| r.method.clone()).collect()),
                runs::SEED.with(r.iter().map(|r| r.seed).collect()),
                runs::SAMPLES.with(r.iter().map(|r| r.last().samples as u32).collect()),
                runs::COMMANDS.with(r.iter().map(|r| r.last().commands).collect()),
                runs::FINAL_MEAN_M.with(r.iter().map(|r| r.last().mean_m).collect()),
                runs::FINAL_INTERIOR_MEAN_M.with(r.iter().map(|r| r.last().interior_mean_m).collect()),
                runs::FIG7_GOALS.with(r.iter().map(|r| r.fig7.0).collect()),
                runs::FIG7_COMPARED.with(r.iter().map(|r| r.fig7.1).collect()),
                runs::PERIOD_S.with(r.iter().map(|r| r.period).collect()),
            ],
        )
        .map_err(schema)?;
        let mut truth = self.truth.tables()?;
        truth.truncate(1);
        Ok(vec![truth.remove(0), curves, sets, runs])
    }

    /// Write the tables (atomically, with provenance) into `out`.
    pub fn write(&self, out: &Path) -> Result<(), StudyError> {
        babble_rundir::lock::claim(out).map_err(|e| StudyError::Request(e.to_string()))?;
        // The settings without where the runs are stored (so the bytes do not depend on
        // it), and each run's samples table by hash.
        let mut config = serde_json::to_value(&self.request).expect("plain data");
        config["methods"] = self.methods().into();
        if let Some(map) = config.as_object_mut() {
            map.remove("merged");
        }
        let mut origin = Origin::new("compare", "compare", &config);
        origin.seed = self.request.seed;
        for r in &self.runs {
            origin.inputs.insert(format!("{}/{}/samples", r.method, r.seed), r.samples_hash.clone());
        }
        if !self.truth.hash.is_empty() {
            origin.inputs.insert("truth/points".into(), self.truth.hash.clone());
        }
        for t in self.tables()? {
            origin.write(out, &t).map_err(|e| StudyError::Run(e.to_string()))?;
        }
        Ok(())
    }

    /// The methods in the order they were given.
    pub fn methods(&self) -> Vec<&str> {
        let mut m: Vec<&str> = Vec::new();
        for r in &self.runs {
            if !m.contains(&r.method.as_str()) {
                m.push(&r.method);
            }
        }
        m
    }

    pub fn runs_of<'a>(&'a self, method: &'a str) -> impl Iterator<Item = &'a RunResult> + 'a {
        self.runs.iter().filter(move |r| r.method == method)
    }
}

/// Median and quartiles of `v` (None when empty).
pub fn summary(v: &[f64]) -> Option<(f64, f64, f64)> {
    Some((quantile(v, 0.5)?, quantile(v, 0.25)?, quantile(v, 0.75)?))
}

/// Which error of a curve point: on the whole truth, or on its interior.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    All,
    Interior,
}

impl Part {
    pub fn of(self, c: &CurvePoint) -> f64 {
        match self {
            Part::All => c.mean_m,
            Part::Interior => c.interior_mean_m,
        }
    }
}

/// The commands a run spent until its curve first reached `target` (m), if it did:
/// interpolated linearly between the checkpoints before and at the crossing, so the
/// answer does not jump by a checkpoint's worth of commands.
pub fn commands_to(run: &RunResult, target: f64, part: Part) -> Option<f64> {
    let k = run.curve.iter().position(|c| part.of(c) <= target)?;
    let at = &run.curve[k];
    let Some(before) = k.checked_sub(1).map(|b| &run.curve[b]) else { return Some(at.commands as f64) };
    let (e0, e1) = (part.of(before), part.of(at));
    let (c0, c1) = (before.commands as f64, at.commands as f64);
    let f = if e0 > e1 { ((e0 - target) / (e0 - e1)).clamp(0.0, 1.0) } else { 1.0 };
    Some(c0 + f * (c1 - c0))
}
