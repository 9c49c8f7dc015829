//! Fit results as the `gmm-fit` tables, shared by the stage and `babble gmm`.

use babble_schemas::gmm::{components, fits};
use babble_schemas::{SchemaError, Table, TableSchema};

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
        rows.iter().map(|r| r.selection.fit.as_ref().map_or(0.0, |x| f(x, r.samples))).collect()
    };
    Table::new(
        schema,
        0,
        vec![
            fits::GOAL.with(rows.iter().map(|r| r.goal).collect()),
            fits::DATASET.with(rows.iter().map(|r| r.dataset.clone()).collect()),
            fits::COMPONENTS.with(rows.iter().map(|r| r.selection.components as u32).collect()),
            fits::SAMPLES.with(rows.iter().map(|r| r.samples as u32).collect()),
            fits::BIC.with(num(&|f, n| f.bic(n))),
            fits::AIC.with(num(&|f, n| f.aic(n))),
            fits::LOG_LIKELIHOOD.with(num(&|f, _| f.log_likelihood)),
            fits::ITERATIONS
                .with(rows.iter().map(|r| r.selection.fit.as_ref().map_or(0, |f| f.iterations as u32)).collect()),
            fits::CONVERGED.with(rows.iter().map(|r| r.selection.fit.as_ref().is_ok_and(|f| f.converged)).collect()),
            fits::CHOSEN.with(rows.iter().map(|r| r.chosen).collect()),
            fits::SKIPPED.with(
                rows.iter()
                    .map(|r| r.selection.fit.as_ref().err().map(|e| e.to_string()).unwrap_or_default())
                    .collect(),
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
            components::GOAL.with(goal),
            components::DATASET.with(dataset),
            components::COMPONENTS.with(comps),
            components::COMPONENT.with(comp),
            components::WEIGHT.with(weight),
            components::MEAN.with(mean),
            components::COVARIANCE.with(cov),
        ],
    )
}
