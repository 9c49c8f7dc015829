//! # Stage `gmm-fit` (offline; paper §V-B)
//!
//! Gaussian mixtures for every queried goal's baseline Q_x̂ (goal babbling's local
//! postures) and Q_cma (CMA-ES babbling's), P by the lowest BIC (`babble-gmm`), and
//! draws from the chosen mixtures for `gmm-evaluate` to forward on the arm. Offline, so
//! it reruns in parallel with other settings from the stored tables.

use babble_arm::{PRESSURE_MAX, PRESSURE_MIN};
use babble_schemas::cma_babbling::{QCMA, QX, qcma, qx};
use babble_schemas::gmm::draws;
use babble_schemas::gmm::{COMPONENTS, DRAWS, FITS};
use babble_schemas::summaries::{self, Summary};
use babble_schemas::typed::{Posture, U32};
use babble_schemas::{Col, SchemaError, Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

use babble_gmm::{
    DATASETS, Dataset, EmSettings, FitRow, GmmParams, chosen, components_table, fits_table, reported_components, sweep,
};

/// The EM keys (`components_max`, paper: 10; `n_init`, `reg_covar`, `tol`, `max_iter`,
/// `init`; `method`, `em` or `variational`, with `weight_prior` and
/// `weight_concentration`) are `babble-gmm`'s settings, embedded flat.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GmmFitConfig {
    #[serde(flatten)]
    pub em: EmSettings,
    /// Postures drawn from each chosen mixture (paper: 200).
    pub draws: usize,
    pub seed: Option<u64>,
    /// The actuation range draws are clamped into: the arm's, when the pipeline loads
    /// (not a key: it is the arm's, and keys nothing).
    #[serde(skip, default = "pam_range")]
    pub range: [f64; 2],
}

fn pam_range() -> [f64; 2] {
    [PRESSURE_MIN, PRESSURE_MAX]
}

impl Default for GmmFitConfig {
    fn default() -> Self {
        GmmFitConfig { em: EmSettings::default(), draws: 200, seed: None, range: pam_range() }
    }
}

pub struct GmmFit {
    pub config: GmmFitConfig,
    params: GmmParams,
}

pub const KIND: StageKind = StageKind::of::<GmmFit>();

/// The EM settings as `babble-gmm` checks them, refused under the configuration's key.
pub fn em_params(s: EmSettings) -> Result<GmmParams, ConfigError> {
    s.check().map_err(|e| ConfigError::key(e.key, e.message))
}

impl Kind for GmmFit {
    const NAME: &'static str = "gmm-fit";
    const LIVE: bool = false;
    type Summary = babble_schemas::summaries::GmmFit;
    type Config = GmmFitConfig;

    fn arm_commands() -> Vec<(&'static str, f64, i32, i32)> {
        // A variance: the command unit squared.
        vec![("reg_covar", EmSettings::default().reg_covar, 2, 0)]
    }

    fn arm_defaults(config: &mut GmmFitConfig, arm: &babble_stage::ArmFacts) {
        config.range = arm.range;
    }

    fn new(config: GmmFitConfig) -> Result<Self, ConfigError> {
        let c = config;
        let params = em_params(c.em)?;
        babble_stage::check_count("draws", c.draws, DRAWS_RANGE, "paper: 200; each is reached on the arm")?;
        Ok(GmmFit { config: c, params })
    }

    fn config(&self) -> &GmmFitConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

/// Postures drawn per chosen mixture: each is reached on the arm (paper: 200).
pub const DRAWS_RANGE: [usize; 2] = [1, 1_000_000];

/// Every goal's postures (posture column `column`) of one table, in goal order.
fn by_goal(table: &Table, goal: Col<U32>, column: Col<Posture>) -> Result<Vec<(u32, Vec<f64>)>, SchemaError> {
    let (goals, q) = (table.get(goal)?, table.get(column)?);
    let mut out: Vec<(u32, Vec<f64>)> = Vec::new();
    for (i, g) in goals.iter().enumerate() {
        match out.iter_mut().find(|(id, _)| id == g) {
            Some((_, rows)) => rows.extend_from_slice(q.row(i)),
            None => out.push((*g, q.row(i).to_vec())),
        }
    }
    out.sort_by_key(|(g, _)| *g);
    Ok(out)
}

impl Stage for GmmFit {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![&QX, &QCMA]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&FITS, &COMPONENTS, &DRAWS]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let (qx, qcma) = (ctx.input(&QX)?, ctx.input(&QCMA)?);
        let d = qx.width.max(qcma.width);
        // Measured pressures on both sides: Q_x̂ holds goal babbling's measured q_t, so
        // Q_cma is compared by what the regulators reached too.
        let (base, cma) = (by_goal(qx, qx::GOAL, qx::Q)?, by_goal(qcma, qcma::GOAL, qcma::Q_MEASURED)?);
        let mut goals: Vec<u32> = base.iter().chain(&cma).map(|(g, _)| *g).collect();
        goals.sort_unstable();
        goals.dedup();
        let empty = Vec::new();
        fn rows_of<'a>(set: &'a [(u32, Vec<f64>)], g: u32, empty: &'a Vec<f64>) -> &'a Vec<f64> {
            set.iter().find(|(id, _)| *id == g).map_or(empty, |(_, r)| r)
        }
        let mut keys = Vec::new();
        let mut data = Vec::new();
        for &g in &goals {
            for (s, set) in [&base, &cma].into_iter().enumerate() {
                let x = rows_of(set, g, &empty);
                keys.push((g, s));
                data.push(Dataset { key: u64::from(g) * 2 + s as u64, x, n: x.len() / d.max(1), d });
            }
        }
        let bar = ctx.progress(data.len() as u64, "data sets");
        let results = sweep(&data, &self.params, ctx.seed());
        bar.inc(data.len() as u64);
        bar.finish();

        let mut rows = Vec::new();
        let (mut dg, mut dds, mut di, mut dq, mut dc) = (vec![], vec![], vec![], vec![], vec![]);
        let mut summary = Vec::new();
        for ((&(g, s), ds), selections) in keys.iter().zip(&data).zip(&results) {
            let best = chosen(selections, ds.n);
            for (i, sel) in selections.iter().enumerate() {
                rows.push(FitRow {
                    goal: g,
                    dataset: DATASETS[s].into(),
                    selection: sel,
                    chosen: Some(i) == best,
                    samples: ds.n,
                });
            }
            let chosen_p = best.map(|i| reported_components(&selections[i], self.params.method()));
            if let Some(i) = best {
                let fit = selections[i].fit.as_ref().expect("chosen fits exist");
                let mut rng = babble_seeds::stream!(ctx.seed(), "draws", u64::from(g), s as u64);
                let (draws, clamps) = fit.gmm.sample(c.draws, c.range[0], c.range[1], &mut rng);
                for (k, (q, clamped)) in draws.chunks_exact(d).zip(clamps).enumerate() {
                    dg.push(g);
                    dds.push(DATASETS[s].to_string());
                    di.push(k as u32);
                    dq.extend_from_slice(q);
                    dc.push(clamped);
                }
            }
            summary.push(summaries::GmmFitSet {
                goal: g,
                dataset: DATASETS[s].into(),
                samples: ds.n,
                chosen_components: chosen_p,
            });
        }
        let draws = Table::new(
            &DRAWS,
            d,
            vec![
                draws::GOAL.with(dg),
                draws::DATASET.with(dds),
                draws::SAMPLE.with(di),
                draws::Q.with(dq),
                draws::CLAMPED.with(dc),
            ],
        )?;
        let fits = fits_table(&FITS, &rows)?;
        let components = components_table(&COMPONENTS, &rows, d)?;
        Ok(Outputs {
            tables: vec![fits, components, draws],
            summary: {
                let mut missing: Vec<u32> =
                    summary.iter().filter(|f| f.chosen_components.is_none()).map(|f| f.goal).collect();
                missing.dedup();
                let flags =
                    babble_schemas::verdict::says(babble_schemas::verdict::flags(None, None, None, None, &missing));
                summaries::GmmFit { goals: goals.len(), fits: summary, flags }.to_json()
            },
        })
    }
}
