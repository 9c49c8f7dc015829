//! Fit results as the mixture contracts' tables (`gmm-fit/…` and `gmm-table/…` share
//! their columns), and [`TableFit`]: one posture set through the BIC sweep, the one
//! path the `gmm-table` stage and `babble gmm` both take.

use babble_schemas::gmm::{TABLE_COMPONENTS, TABLE_FITS, components, fits};
use babble_schemas::{SchemaError, Table, TableSchema};

use crate::em::Fit;
use crate::params::{GmmParams, Method};
use crate::sweep::{Selection, fit_range, reported_components};

/// The two posture sets of each goal that Fig. 7 compares, as the `dataset` column
/// names them: goal babbling's local postures Q_x̂ and CMA-ES's Q_cma.
pub const DATASETS: [&str; 2] = ["baseline", "cma"];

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

/// One posture set (`samples` rows of `dim` values) fitted with P =
/// `components_min..=components_max`, P chosen by the lowest BIC.
pub struct TableFit {
    /// What the `dataset` column calls the set (the contract or the file it came from).
    pub dataset: String,
    pub samples: usize,
    pub dim: usize,
    pub selections: Vec<Selection>,
    /// Index into `selections` of the lowest BIC (the variational method: its one fit);
    /// None when no P could be fitted.
    pub best: Option<usize>,
    method: Method,
}

impl TableFit {
    /// `x`: row-major, `samples × dim`.
    pub fn fit(dataset: String, x: &[f64], samples: usize, dim: usize, params: &GmmParams, seed: u64) -> Self {
        let (selections, best) = fit_range(x, samples, dim, params, seed);
        TableFit { dataset, samples, dim, selections, best, method: params.method() }
    }

    /// P of the lowest BIC; under the variational method, its unpruned components.
    pub fn chosen_components(&self) -> Option<usize> {
        self.best.map(|i| reported_components(&self.selections[i], self.method))
    }

    pub fn rows(&self) -> Vec<FitRow<'_>> {
        self.selections
            .iter()
            .enumerate()
            .map(|(i, s)| FitRow {
                goal: 0,
                dataset: self.dataset.clone(),
                selection: s,
                chosen: Some(i) == self.best,
                samples: self.samples,
            })
            .collect()
    }

    /// `gmm-table/fits` and `gmm-table/components`.
    pub fn tables(&self) -> Result<[Table; 2], SchemaError> {
        let rows = self.rows();
        Ok([fits_table(&TABLE_FITS, &rows)?, components_table(&TABLE_COMPONENTS, &rows, self.dim)?])
    }
}
