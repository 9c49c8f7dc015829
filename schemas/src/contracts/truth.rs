//! Tables of `babble truth`: a ground truth of a simulated arm's task space that no
//! compared method decides (docs/active.md), read by `babble compare --truth DIR`.

use crate::column::{Column, ColumnType::*, TableSchema};

pub const POINTS: TableSchema = TableSchema {
    name: "points",
    kind: "truth",
    meaning: "The ground truth: the grid points (anchored at the origin) that some hand position of a method-free \
              exploration of the arm reaches within the tolerance (uniform and extreme random postures and random \
              walks in posture space, via-points included).",
    columns: &[
        Column::new("goal", U32, "", "point id, in grid order (x fastest, then y, then z)"),
        Column::new("x", F64, "m", "grid point, depth axis"),
        Column::new("y", F64, "m", "grid point, lateral axis"),
        Column::new("z", F64, "m", "grid point, vertical axis"),
        Column::new(
            "interior",
            Bool,
            "",
            "whether all six neighbouring grid points are in the truth too (not on its surface)",
        ),
    ],
};

pub const CONVERGENCE: TableSchema = TableSchema {
    name: "convergence",
    kind: "truth",
    meaning: "How the truth grew with the exploration: its points after the first `reaches` reaches, at every \
              doubling. A converged truth adds few points in its last doublings.",
    columns: &[
        Column::new("reaches", U64, "", "reaches of the exploration so far (each a posture, via-points included)"),
        Column::new("points", U64, "", "grid points reached so far"),
        Column::new("added", U64, "", "points added since the previous row"),
        Column::new("interior", U64, "", "interior points of the truth so far (all six grid neighbours in it)"),
    ],
};

crate::columns!(POINTS => points {
    GOAL: U32 = "goal",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    INTERIOR: Bool = "interior",
});

crate::columns!(CONVERGENCE => convergence {
    REACHES: U64 = "reaches",
    POINTS: U64 = "points",
    ADDED: U64 = "added",
    INTERIOR: U64 = "interior",
});
