//! The twin as a table (`calibrate/twin`): every parameter of the simulated arm, one
//! row per number, so a pipeline's live stages can run on what its `calibrate` stage
//! wrote (`[arm] preset = "stage:NAME"`), keyed and traced like any table.

use babble_arm::sim::SimParams;
use babble_arm::sim::preset_file::PresetFile;
use babble_schemas::calibrate::{TWIN, twin};
use babble_schemas::{SchemaError, Table};

use crate::error::TwinError;

/// One row of the twin: a parameter's key (`marker_offset[2]` for an array's entry) and value.
fn flatten(params: &SimParams) -> Vec<(String, &'static str, f64)> {
    let value = serde_json::to_value(params).expect("plain data");
    let mut rows = Vec::new();
    for (key, v) in value.as_object().expect("SimParams is a struct") {
        let unit = SimParams::unit(key).expect("every parameter has a unit (arm tests check)");
        match v {
            serde_json::Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    rows.push((format!("{key}[{i}]"), unit, item.as_f64().expect("numeric arrays")));
                }
            }
            v => rows.push((key.clone(), unit, v.as_f64().expect("numeric parameters"))),
        }
    }
    rows
}

/// A preset file (a calibration's) as the twin table: each parameter with where it
/// came from and its standard error.
pub fn table(preset: &PresetFile) -> Result<Table, SchemaError> {
    let rows = flatten(&preset.params);
    let fit = preset.fit.as_ref();
    let base = |key: &str| key.split('[').next().unwrap_or(key).to_string();
    let source = |key: &str| {
        let key = base(key);
        match fit {
            Some(f) if f.fitted.contains(&key) => "fitted",
            Some(f) if f.estimated.contains(&key) => "estimated",
            _ => "kept",
        }
    };
    let note = |key: &str| fit.and_then(|f| f.kept.get(&base(key))).cloned().unwrap_or_default();
    let strings = |f: &dyn Fn(&(String, &'static str, f64)) -> String| rows.iter().map(f).collect::<Vec<String>>();
    Table::new(
        &TWIN,
        0,
        vec![
            twin::PARAMETER.with(strings(&|r| r.0.clone())),
            twin::VALUE.with(rows.iter().map(|r| r.2).collect()),
            twin::UNIT.with(strings(&|r| r.1.to_string())),
            twin::SOURCE.with(strings(&|r| source(&r.0).to_string())),
            twin::STD_ERROR.with(rows.iter().map(|r| preset.uncertainty.get(&r.0).copied().unwrap_or(0.0)).collect()),
            twin::NOTE.with(strings(&|r| note(&r.0))),
        ],
    )
}

/// The simulated arm a twin table defines: every parameter given exactly once, none
/// unknown, each in its range; `origin` names the table in messages.
pub fn params(table: &Table, origin: &str) -> Result<SimParams, TwinError> {
    let origin = origin.to_string();
    let schema = |source| TwinError::Table { origin: origin.clone(), source };
    let keys = table.get(twin::PARAMETER).map_err(schema)?;
    let values = table.get(twin::VALUE).map_err(schema)?;
    let expected = flatten(&SimParams::paper());
    let mut seen = vec![false; expected.len()];
    let mut out = serde_json::to_value(SimParams::paper()).expect("plain data");
    for (row, (key, &value)) in keys.iter().zip(values).enumerate() {
        let Some(at) = expected.iter().position(|e| &e.0 == key) else {
            let known = expected.iter().map(|e| e.0.clone()).collect();
            return Err(TwinError::Unknown { origin, row, key: key.clone(), known });
        };
        if std::mem::replace(&mut seen[at], true) {
            return Err(TwinError::Twice { origin, row, key: key.clone() });
        }
        let slot = match key.split_once('[') {
            Some((name, index)) => {
                let i: usize = index.trim_end_matches(']').parse().expect("a key of `flatten`");
                &mut out[name][i]
            }
            None => &mut out[key.as_str()],
        };
        *slot = serde_json::json!(value);
    }
    if let Some(missing) = expected.iter().zip(&seen).find(|(_, s)| !**s) {
        return Err(TwinError::Missing { origin, key: missing.0.0.clone() });
    }
    let params: SimParams =
        serde_json::from_value(out).map_err(|source| TwinError::Shape { origin: origin.clone(), source })?;
    params.validate().map_err(|source| TwinError::Param { origin, source })?;
    Ok(params)
}

#[cfg(test)]
mod tests {
    use super::*;
    use babble_arm::sim::preset_file::FitReport;
    use std::collections::BTreeMap;

    fn preset() -> PresetFile {
        let params = SimParams { stiffness_scale: 1.7, marker_offset: [0.01, -0.02, 0.03], ..SimParams::paper() };
        let fit = FitReport {
            version: "test".into(),
            fitted: vec!["stiffness_scale".into()],
            estimated: vec!["marker_offset".into()],
            kept: BTreeMap::from([("creep_amplitude".to_string(), "not identifiable".to_string())]),
            start: "paper".into(),
            train_samples: 1,
            holdout_samples: 1,
            train_rms_m: 0.0,
            holdout_rms_m: 0.0,
            start_holdout_rms_m: 0.0,
            evaluations: 1,
            stop: "none".into(),
            warnings: Vec::new(),
            misfit: None,
            recorded_arm: None,
        };
        PresetFile {
            description: String::new(),
            params,
            uncertainty: BTreeMap::from([("stiffness_scale".to_string(), 0.02)]),
            fit: Some(fit),
            matched: None,
            recordings: Vec::new(),
        }
    }

    #[test]
    fn the_table_round_trips_every_parameter_with_its_source() {
        let p = preset();
        let t = table(&p).unwrap();
        assert_eq!(params(&t, "t").unwrap(), p.params);
        let keys = t.get(twin::PARAMETER).unwrap();
        let row = |k: &str| keys.iter().position(|x| x == k).unwrap();
        let (source, se, note) =
            (t.get(twin::SOURCE).unwrap(), t.get(twin::STD_ERROR).unwrap(), t.get(twin::NOTE).unwrap());
        assert_eq!((source[row("stiffness_scale")].as_str(), se[row("stiffness_scale")]), ("fitted", 0.02));
        assert_eq!(source[row("marker_offset[1]")], "estimated");
        assert_eq!(t.get(twin::VALUE).unwrap()[row("marker_offset[1]")], -0.02);
        assert_eq!(
            (source[row("creep_amplitude")].as_str(), note[row("creep_amplitude")].as_str()),
            ("kept", "not identifiable")
        );
        assert_eq!(t.get(twin::UNIT).unwrap()[row("creep_period[1]")], "s");
    }

    #[test]
    fn a_missing_doubled_unknown_or_out_of_range_parameter_is_named() {
        let t = table(&preset()).unwrap();
        let edit = |f: &dyn Fn(&mut Vec<String>, &mut Vec<f64>)| {
            let mut keys = t.get(twin::PARAMETER).unwrap().to_vec();
            let mut values = t.get(twin::VALUE).unwrap().to_vec();
            f(&mut keys, &mut values);
            let n = keys.len();
            let strings = || vec![String::new(); n];
            let t = Table::new(
                &TWIN,
                0,
                vec![
                    twin::PARAMETER.with(keys),
                    twin::VALUE.with(values),
                    twin::UNIT.with(strings()),
                    twin::SOURCE.with(strings()),
                    twin::STD_ERROR.with(vec![0.0; n]),
                    twin::NOTE.with(strings()),
                ],
            )
            .unwrap();
            params(&t, "twin.parquet").unwrap_err().to_string()
        };
        let e = edit(&|k, v| {
            k.pop();
            v.pop();
        });
        assert!(e.contains("is missing") && e.contains("twin.parquet"), "{e}");
        let e = edit(&|k, v| {
            k.push(k[0].clone());
            v.push(v[0]);
        });
        assert!(e.contains("given twice"), "{e}");
        let e = edit(&|k, _| k[0] = "stifness".into());
        assert!(e.contains("unknown parameter `stifness`"), "{e}");
        let e = edit(&|k, v| {
            let at = k.iter().position(|x| x == "friction_scale").unwrap();
            v[at] = -1.0;
        });
        assert!(e.contains("friction_scale") && e.contains("outside"), "{e}");
    }
}
