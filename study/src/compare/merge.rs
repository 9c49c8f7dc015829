//! Comparisons on one ground truth merged into one: parts made on different machines or
//! at different times, each of its own runs, read back from their tables. A run's
//! numbers depend only on the truth, the evaluation's settings and the run itself (its
//! evaluation arms are seeded by the compare seed, the run's seed and the checkpoint),
//! so the merge of parts is the comparison of all their runs at once, table for table.

use super::*;
use serde_json::Value;

/// One part, read back.
struct Part {
    dir: PathBuf,
    /// Its request as its tables' provenance holds it (methods by label).
    config: Value,
    runs: Vec<RunResult>,
}

/// The settings every part must share: its request without where its runs and its
/// truth were stored (the truth is checked by the hash of its points instead).
fn shared(config: &Value) -> Value {
    let mut c = config.clone();
    if let Some(map) = c.as_object_mut() {
        map.remove("methods");
        map.remove("truth");
    }
    c
}

fn bad(dir: &Path, message: impl std::fmt::Display) -> StudyError {
    StudyError::Run(format!("{}: {message}", dir.display()))
}

fn read(dir: &Path, schema: &'static TableSchema) -> Result<(Table, babble_schemas::Provenance), StudyError> {
    let path = dir.join(schema.file_name());
    read_table(&path, schema).map_err(|e| {
        bad(dir, format!("{e}; a part is a directory `babble compare --out` wrote (with this version of babble)"))
    })
}

fn read_part(dir: &Path, truth: &Truth) -> Result<Part, StudyError> {
    let (r, provenance) = read(dir, &RUNS)?;
    let (c, curves_provenance) = read(dir, &CURVES)?;
    let (s, sets_provenance) = read(dir, &SETS)?;
    if curves_provenance.config != provenance.config || sets_provenance.config != provenance.config {
        return Err(bad(dir, "its runs, curves and sets tables come from different comparisons; compare it again"));
    }
    let config: Value = serde_json::from_str(&provenance.config)
        .map_err(|e| bad(dir, format!("runs.parquet's provenance holds no comparison's settings ({e})")))?;
    if config.get("truth").is_none_or(Value::is_null) {
        return Err(bad(
            dir,
            "it was compared on a ground truth built in place; a merge needs the one truth every part was judged on: \
             build it once with `babble truth --out DIR` and compare the parts with --truth DIR",
        ));
    }
    match provenance.inputs.get("truth/points") {
        Some(hash) if *hash == truth.hash => {}
        Some(hash) => {
            return Err(bad(
                dir,
                format!(
                    "it was judged on another ground truth (points SHA-256 {hash}, not {} of the --truth given): merge parts of one truth",
                    truth.hash
                ),
            ));
        }
        None => return Err(bad(dir, "its provenance names no ground truth (`truth/points`)")),
    }
    let schema = |e: babble_schemas::SchemaError| bad(dir, e);
    let (method, seed) = (r.get(runs::METHOD).map_err(schema)?, r.get(runs::SEED).map_err(schema)?);
    let (fig7, compared) = (r.get(runs::FIG7_GOALS).map_err(schema)?, r.get(runs::FIG7_COMPARED).map_err(schema)?);
    let period = r.get(runs::PERIOD_S).map_err(schema)?;
    let (cm, cs) = (c.get(curves::METHOD).map_err(schema)?, c.get(curves::SEED).map_err(schema)?);
    let (samples, commands) = (c.get(curves::SAMPLES).map_err(schema)?, c.get(curves::COMMANDS).map_err(schema)?);
    let (mean, median) = (c.get(curves::MEAN_M).map_err(schema)?, c.get(curves::MEDIAN_M).map_err(schema)?);
    let interior = c.get(curves::INTERIOR_MEAN_M).map_err(schema)?;
    let (sm, ss, set) =
        (s.get(sets::METHOD).map_err(schema)?, s.get(sets::SEED).map_err(schema)?, s.get(sets::SET).map_err(schema)?);
    let (goals, precision) = (s.get(sets::GOALS).map_err(schema)?, s.get(sets::PRECISION).map_err(schema)?);
    let (recall, f1) = (s.get(sets::RECALL).map_err(schema)?, s.get(sets::F1).map_err(schema)?);
    let mut out = Vec::new();
    for i in 0..r.rows() {
        let (m, sd) = (&method[i], seed[i]);
        let curve: Vec<CurvePoint> = (0..c.rows())
            .filter(|&k| cm[k] == *m && cs[k] == sd)
            .map(|k| CurvePoint {
                samples: samples[k] as usize,
                commands: commands[k],
                mean_m: mean[k],
                median_m: median[k],
                interior_mean_m: interior[k],
            })
            .collect();
        if curve.is_empty() {
            return Err(bad(dir, format!("run {m}/{sd} has no curve in curves.parquet")));
        }
        let scores = (0..s.rows())
            .filter(|&k| sm[k] == *m && ss[k] == sd)
            .map(|k| SetScore {
                set: set[k].clone(),
                goals: goals[k] as usize,
                precision: precision[k],
                recall: recall[k],
                f1: f1[k],
            })
            .collect();
        let samples_hash = provenance
            .inputs
            .get(&format!("{m}/{sd}/samples"))
            .ok_or_else(|| bad(dir, format!("its provenance names no samples table of run {m}/{sd}")))?
            .clone();
        out.push(RunResult {
            method: m.clone(),
            seed: sd,
            curve,
            sets: scores,
            fig7: (fig7[i], compared[i]),
            period: period[i],
            samples_hash,
        });
    }
    Ok(Part { dir: dir.to_path_buf(), config, runs: out })
}

/// Merge the comparisons in `parts`, all judged on the truth in `truth_dir` with the
/// same settings, into one. A run (method and seed) may be in one part only; methods
/// keep the order in which the parts first name them, so the first part's first method
/// stays the reference.
pub fn merge(parts: &[PathBuf], truth_dir: &Path) -> Result<Comparison, StudyError> {
    if parts.is_empty() {
        return Err(StudyError::Request("--merge: give the comparisons to merge (--merge DIR, once per part)".into()));
    }
    let truth = Truth::load(truth_dir)?;
    let parts: Vec<Part> = parts.iter().map(|d| read_part(d, &truth)).collect::<Result<_, _>>()?;
    let settings = shared(&parts[0].config);
    let mut labels: Vec<String> = Vec::new();
    let mut runs: Vec<(RunResult, &Path)> = Vec::new();
    for part in &parts {
        if shared(&part.config) != settings {
            return Err(bad(
                &part.dir,
                format!(
                    "it was compared with other settings ({}) than {} ({settings}); merge parts of one comparison",
                    shared(&part.config),
                    parts[0].dir.display()
                ),
            ));
        }
        let named = part.config.get("methods").and_then(Value::as_array).into_iter().flatten();
        for label in named.filter_map(Value::as_str) {
            if !labels.iter().any(|l| l == label) {
                labels.push(label.to_string());
            }
        }
        for run in &part.runs {
            if let Some((_, other)) = runs.iter().find(|(r, _)| r.method == run.method && r.seed == run.seed) {
                return Err(StudyError::Request(format!(
                    "run {}/{} is in both {} and {}: merge parts of different runs",
                    run.method,
                    run.seed,
                    other.display(),
                    part.dir.display()
                )));
            }
            runs.push((run.clone(), &part.dir));
        }
    }
    let mut runs: Vec<RunResult> = runs.into_iter().map(|(r, _)| r).collect();
    in_order(&mut runs, &labels, |r| (&r.method, r.seed));
    let number = |key: &str| settings.get(key).and_then(Value::as_u64);
    let (Some(every), Some(seed), Some(steps), Some(reaches), Some(gain)) = (
        number("every"),
        number("seed"),
        number("steps"),
        number("reaches"),
        settings.get("gain").and_then(Value::as_f64),
    ) else {
        return Err(bad(&parts[0].dir, format!("its settings ({settings}) are not a comparison's")));
    };
    let request = CompareRequest {
        methods: labels.iter().map(|l| (l.clone(), PathBuf::new())).collect(),
        truth: Some(truth_dir.to_path_buf()),
        reaches,
        every: every as usize,
        seed,
        gain,
        steps: steps as usize,
        merged: parts.iter().map(|p| p.dir.clone()).collect(),
    };
    Ok(Comparison { request, truth, runs })
}
