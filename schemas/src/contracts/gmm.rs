//! Tables of stages `gmm-fit` and `gmm-evaluate` (paper §V-B, V-C), and of `gmm-table`
//! (the same fits on one posture column of any table).

use crate::column::{Column, ColumnType::*, TableSchema};

const P_MAX: f64 = 0.4;

pub const FITS: TableSchema = TableSchema {
    name: "fits",
    kind: "gmm-fit",
    meaning: "Every mixture fitted: per goal, data set and number of components P, its BIC and fit diagnostics.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id (0 for a standalone `babble gmm` input)"),
        Column::new("dataset", Utf8, "", "`baseline` (Q_x̂), `cma` (Q_cma), or the input file for `babble gmm`"),
        Column::new("components", U32, "", "P"),
        Column::new("samples", U32, "", "N, postures fitted"),
        Column::new("bic", F64, "", "−2·N·(mean log-likelihood) + p·ln N (0 when skipped)"),
        Column::new("aic", F64, "", "−2·N·(mean log-likelihood) + 2p (0 when skipped)"),
        Column::new("log_likelihood", F64, "", "mean per-sample log-likelihood under the fit (0 when skipped)"),
        Column::new("iterations", U32, "", "EM iterations of the kept initialisation"),
        Column::new("converged", Bool, "", "whether the lower bound changed by less than tol"),
        Column::new("chosen", Bool, "", "whether this P has the lowest BIC of its goal and data set"),
        Column::new("skipped", Utf8, "", "empty, or why no fit exists (e.g. fewer samples than components)"),
    ],
};

pub const COMPONENTS: TableSchema = TableSchema {
    name: "components",
    kind: "gmm-fit",
    meaning: "The parameters of every fitted mixture, one row per component.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("dataset", Utf8, "", "data set"),
        Column::new("components", U32, "", "P of the mixture"),
        Column::new("component", U32, "", "k = 0..P"),
        Column::new("weight", F64, "", "mixing weight (the weights of a mixture sum to 1)"),
        Column::new("mean", Posture, "MPa", "component mean"),
        Column::new("covariance", Matrix, "MPa²", "component covariance (reg_covar included), muscles × muscles"),
    ],
};

pub const DRAWS: TableSchema = TableSchema {
    name: "samples",
    kind: "gmm-fit",
    meaning: "Postures sampled from each chosen mixture, clamped to the actuation range.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("dataset", Utf8, "", "data set"),
        Column::new("sample", U32, "", "draw index"),
        Column::new("q", Posture, "MPa", "the sampled posture, clamped to [0, 0.4]").within(0.0, P_MAX),
        Column::new("clamped", U32, "", "muscles of this draw that fell outside the range and were clamped"),
    ],
};

pub const REACHES: TableSchema = TableSchema {
    name: "reaches",
    kind: "gmm-evaluate",
    meaning: "Every sampled posture forwarded on the arm and where the marker went.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("dataset", Utf8, "", "data set"),
        Column::new("sample", U32, "", "draw index"),
        Column::new("q_cmd", Posture, "MPa", "the sampled posture").within(0.0, P_MAX),
        Column::new("q", Posture, "MPa", "measured pressures").within(0.0, P_MAX),
        Column::new("x", F64, "m", "reached marker position, depth axis"),
        Column::new("y", F64, "m", "reached marker position, lateral axis"),
        Column::new("z", F64, "m", "reached marker position, vertical axis"),
        Column::new("error", F64, "m", "‖x* − x‖"),
    ],
};

pub const SUMMARY: TableSchema = TableSchema {
    name: "summary",
    kind: "gmm-evaluate",
    meaning: "Per goal and data set: reaching error and muscle-pressure variance of the sampled postures (the paper's Fig. 7). Mixtures are fitted to measured pressures (Q_x̂ `q`, Q_cma `q_measured`).",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("dataset", Utf8, "", "`baseline` or `cma`"),
        Column::new("components", U32, "", "BIC-chosen P"),
        Column::new("samples", U32, "", "postures forwarded"),
        Column::new("error_mean", F64, "m", "mean reaching error"),
        Column::new("error_std", F64, "m", "standard deviation of the reaching error"),
        Column::new("variance_mean", F64, "MPa²", "mean over muscles of the per-muscle pressure variance"),
        Column::new("variance_std", F64, "MPa²", "standard deviation over muscles of the per-muscle pressure variance"),
    ],
};

pub const COVARIANCES: TableSchema = TableSchema {
    name: "covariances",
    kind: "gmm-evaluate",
    meaning: "Empirical covariance of each goal's sampled postures: `baseline`, `cma`, and `difference` (cma − baseline).",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("dataset", Utf8, "", "`baseline`, `cma` or `difference`"),
        Column::new("covariance", Matrix, "MPa²", "muscles × muscles"),
    ],
};

pub const CHANGES: TableSchema = TableSchema {
    name: "changes",
    kind: "gmm-evaluate",
    meaning: "Per goal, the muscle pairs whose covariance changed most from baseline to CMA-ES (the paper's Fig. 9).",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("rank", U32, "", "1 = largest |change|"),
        Column::new("muscle_a", U32, "", "first muscle, 1-based (`muscle_8` is 8)"),
        Column::new("muscle_b", U32, "", "second muscle, 1-based (a ≤ b; a = b is a variance)"),
        Column::new("label_a", Utf8, "", "anatomical label of muscle a"),
        Column::new("label_b", Utf8, "", "anatomical label of muscle b"),
        Column::new("baseline", F64, "MPa²", "covariance in the baseline samples"),
        Column::new("cma", F64, "MPa²", "covariance in the CMA-ES samples"),
        Column::new("change", F64, "MPa²", "cma − baseline"),
    ],
};

pub const TABLE_FITS: TableSchema = TableSchema {
    name: "fits",
    kind: "gmm-table",
    meaning: "Every mixture fitted to the postures of one input table (the columns of `gmm-fit/fits`; `goal` 0, \
              `dataset` the input contract).",
    columns: FITS.columns,
};

pub const TABLE_COMPONENTS: TableSchema = TableSchema {
    name: "components",
    kind: "gmm-table",
    meaning: "The parameters of every mixture of `gmm-table/fits` (the columns of `gmm-fit/components`).",
    columns: COMPONENTS.columns,
};

// Typed column handles: what stages read tables through.
crate::columns!(FITS => fits {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    COMPONENTS: U32 = "components",
    SAMPLES: U32 = "samples",
    BIC: F64 = "bic",
    AIC: F64 = "aic",
    LOG_LIKELIHOOD: F64 = "log_likelihood",
    ITERATIONS: U32 = "iterations",
    CONVERGED: Bool = "converged",
    CHOSEN: Bool = "chosen",
    SKIPPED: Utf8 = "skipped",
});

crate::columns!(COMPONENTS => components {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    COMPONENTS: U32 = "components",
    COMPONENT: U32 = "component",
    WEIGHT: F64 = "weight",
    MEAN: Posture = "mean",
    COVARIANCE: Matrix = "covariance",
});

crate::columns!(DRAWS => draws {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    SAMPLE: U32 = "sample",
    Q: Posture = "q",
    CLAMPED: U32 = "clamped",
});

crate::columns!(REACHES => reaches {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    SAMPLE: U32 = "sample",
    Q_CMD: Posture = "q_cmd",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    ERROR: F64 = "error",
});

crate::columns!(SUMMARY => summary {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    COMPONENTS: U32 = "components",
    SAMPLES: U32 = "samples",
    ERROR_MEAN: F64 = "error_mean",
    ERROR_STD: F64 = "error_std",
    VARIANCE_MEAN: F64 = "variance_mean",
    VARIANCE_STD: F64 = "variance_std",
});

crate::columns!(COVARIANCES => covariances {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    COVARIANCE: Matrix = "covariance",
});

crate::columns!(CHANGES => changes {
    GOAL: U32 = "goal",
    RANK: U32 = "rank",
    MUSCLE_A: U32 = "muscle_a",
    MUSCLE_B: U32 = "muscle_b",
    LABEL_A: Utf8 = "label_a",
    LABEL_B: Utf8 = "label_b",
    BASELINE: F64 = "baseline",
    CMA: F64 = "cma",
    CHANGE: F64 = "change",
});

/// The columns of `gmm-fit/fits`, which this contract shares.
pub use fits as table_fits;

/// The columns of `gmm-fit/components`, which this contract shares.
pub use components as table_components;
