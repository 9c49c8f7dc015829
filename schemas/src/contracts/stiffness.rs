//! Tables of stage `stiffness` (paper §V-D, Fig. 10): the hand's stiffness at every
//! posture `gmm-evaluate` forwarded, from the simulator's own mechanics.

use crate::column::{Column, ColumnType::*, TableSchema};

pub const POSTURES: TableSchema = TableSchema {
    name: "postures",
    kind: "stiffness",
    meaning: "Per posture drawn from a mixture and forwarded on the arm: the PAM model settled at its measured \
              pressures from home, and that settled arm's stiffness (arm/src/sim/stiffness.rs). 0 in the \
              stiffness columns where the model has no stable rest (`stable` false).",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("dataset", Utf8, "", "`baseline` (Q_x̂) or `cma` (Q_cma)"),
        Column::new("sample", U32, "", "draw index (as in `gmm-evaluate/reaches`)"),
        Column::new("error", F64, "m", "the reach's error on the arm, ‖x* − x‖ (from `gmm-evaluate/reaches`)"),
        Column::new("x", F64, "m", "the model's settled hand, depth axis"),
        Column::new("y", F64, "m", "the model's settled hand, lateral axis"),
        Column::new("z", F64, "m", "the model's settled hand, vertical axis"),
        Column::new("model_gap", F64, "m", "distance from the model's settled hand to the hand the arm reached"),
        Column::new(
            "stable",
            Bool,
            "",
            "whether the model's rest is a stable minimum (its energy Hessian positive definite)",
        ),
        Column::new(
            "endpoint",
            F64,
            "N/m",
            "the hand's stiffness: geometric mean of K's principal stiffnesses, det(K)^(1/3)",
        ),
        Column::new("endpoint_min", F64, "N/m", "K's smallest principal stiffness (the softest direction)"),
        Column::new("endpoint_max", F64, "N/m", "K's largest principal stiffness (the stiffest direction)"),
        Column::new("joint", F64, "N·m/rad", "mean of the joint stiffness's diagonal, ∂²E/∂θ_j²"),
        Column::new(
            "pair",
            Utf8,
            "",
            "`relaxed` or `stiff` on the two CMA-ES draws of a goal that reach one point with the most different \
             hand stiffness (the summary's `pair`, drawn in Fig. 10), else empty",
        ),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(POSTURES => postures {
    GOAL: U32 = "goal",
    DATASET: Utf8 = "dataset",
    SAMPLE: U32 = "sample",
    ERROR: F64 = "error",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    MODEL_GAP: F64 = "model_gap",
    STABLE: Bool = "stable",
    ENDPOINT: F64 = "endpoint",
    ENDPOINT_MIN: F64 = "endpoint_min",
    ENDPOINT_MAX: F64 = "endpoint_max",
    JOINT: F64 = "joint",
    PAIR: Utf8 = "pair",
});
