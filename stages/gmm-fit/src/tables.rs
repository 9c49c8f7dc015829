//! Fit results as the `gmm-fit` tables, shared by the stage and `babble gmm`.

use babble_schemas::{SchemaError, Table, TableSchema, Values};

use crate::em::Fit;
use crate::sweep::Selection;

pub struct FitRow<'a> {
    pub goal: u32,
    pub dataset: String,
    pub selection: &'a Selection,
    pub chosen: bool,
    pub samples: usize,
}

/// `schema`: `gmm-fit/fits` or `gmm-table/fits` (the same columns).
pub fn fits_table(schema: &'static TableSchema, rows: &[FitRow<'_>]) -> Result<Table, SchemaError> {
    let num = |f: &dyn Fn(&Fit, usize) -> f64| {
        Values::F64(rows.iter().map(|r| r.selection.fit.as_ref().map_or(0.0, |x| f(x, r.samples))).collect())
    };
    Table::new(
        schema,
        0,
        vec![
            ("goal", Values::U32(rows.iter().map(|r| r.goal).collect())),
            ("dataset", Values::Utf8(rows.iter().map(|r| r.dataset.clone()).collect())),
            ("components", Values::U32(rows.iter().map(|r| r.selection.components as u32).collect())),
            ("samples", Values::U32(rows.iter().map(|r| r.samples as u32).collect())),
            ("bic", num(&|f, n| f.bic(n))),
            ("aic", num(&|f, n| f.aic(n))),
            ("log_likelihood", num(&|f, _| f.log_likelihood)),
            (
                "iterations",
                Values::U32(rows.iter().map(|r| r.selection.fit.as_ref().map_or(0, |f| f.iterations as u32)).collect()),
            ),
            (
                "converged",
                Values::Bool(rows.iter().map(|r| r.selection.fit.as_ref().is_ok_and(|f| f.converged)).collect()),
            ),
            ("chosen", Values::Bool(rows.iter().map(|r| r.chosen).collect())),
            (
                "skipped",
                Values::Utf8(
                    rows.iter()
                        .map(|r| r.selection.fit.as_ref().err().map(|e| e.to_string()).unwrap_or_default())
                        .collect(),
                ),
            ),
        ],
    )
}

/// `schema`: `gmm-fit/components` or `gmm-table/components` (the same columns).
pub fn components_table(schema: &'static TableSchema, rows: &[FitRow<'_>], d: usize) -> Result<Table, SchemaError> {
    let (mut goal, mut dataset, mut comps, mut comp, mut weight, mut mean, mut cov) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for r in rows {
        let Ok(f) = &r.selection.fit else { continue };
        for k in 0..f.gmm.components() {
            goal.push(r.goal);
            dataset.push(r.dataset.clone());
            comps.push(r.selection.components as u32);
            comp.push(k as u32);
            weight.push(f.gmm.weights[k]);
            mean.extend_from_slice(&f.gmm.means[k * d..(k + 1) * d]);
            cov.extend_from_slice(&f.gmm.covariances[k * d * d..(k + 1) * d * d]);
        }
    }
    Table::new(
        schema,
        d,
        vec![
            ("goal", Values::U32(goal)),
            ("dataset", Values::Utf8(dataset)),
            ("components", Values::U32(comps)),
            ("component", Values::U32(comp)),
            ("weight", Values::F64(weight)),
            ("mean", Values::Posture(mean)),
            ("covariance", Values::Matrix(cov)),
        ],
    )
}
