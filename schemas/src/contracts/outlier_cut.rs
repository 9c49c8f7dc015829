//! Tables of stage `outlier-cut` (paper §IV-B): the cut goal space X_S and the model's
//! reaching error on it with the feedback controller.

use crate::column::{Column, ColumnType::*, TableSchema};
use crate::goal_babbling;

pub const XS: TableSchema = TableSchema {
    name: "goals",
    kind: "outlier-cut",
    meaning: "X_S = S ∩ X_C: the goals of X_C inside the union S of the model's prototype spheres; ids kept from X_C.",
    columns: &[
        Column::new("goal", U32, "", "X_C goal id"),
        Column::new("x", F64, "m", "goal position, depth axis"),
        Column::new("y", F64, "m", "goal position, lateral axis"),
        Column::new("z", F64, "m", "goal position, vertical axis"),
        Column::new("nearest", F64, "m", "distance to the nearest prototype centre (≤ r)"),
    ],
};

pub const EVALUATION: TableSchema = TableSchema {
    name: "evaluation",
    kind: "outlier-cut",
    meaning: "Reaching errors of the model with the feedback controller on X_S (the columns of \
              `goal-babbling/evaluation`, `goal_set` = `X_S`).",
    columns: goal_babbling::EVALUATION.columns,
};

// Typed column handles: what stages read tables through.
crate::columns!(XS => xs {
    GOAL: U32 = "goal",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    NEAREST: F64 = "nearest",
});

/// The columns of `goal-babbling/evaluation`, which this contract shares.
pub use crate::goal_babbling::evaluation;
