//! Tables of stage `repeatability` (paper §IV, its opening paragraph): the arm's control accuracy D, measured
//! on the arm the experiment runs on.

use crate::column::{Column, ColumnType::*, TableSchema};

pub const REACHES: TableSchema = TableSchema {
    name: "reaches",
    kind: "repeatability",
    meaning: "P random postures each commanded R times, every round in a fresh random order (after Rolf & Steil \
              2014): where the marker settled each time. D = mean over postures of the mean `spread`.",
    columns: &[
        Column::new("posture", U32, "", "posture id, 0..P"),
        Column::new("repeat", U32, "", "round, 0..R"),
        Column::new("t", F64, "s", "robot time at the end of the reach"),
        Column::new("q_target", Posture, "MPa", "the commanded posture").within(0.0, 0.4),
        Column::new("q", Posture, "MPa", "measured pressures at the end of the reach").within(0.0, 0.4),
        Column::new("x", F64, "m", "settled marker position, depth axis"),
        Column::new("y", F64, "m", "settled marker position, lateral axis"),
        Column::new("z", F64, "m", "settled marker position, vertical axis"),
        Column::new("spread", F64, "m", "distance to the mean position of this posture's R reaches"),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(REACHES => reaches {
    POSTURE: U32 = "posture",
    REPEAT: U32 = "repeat",
    T: F64 = "t",
    Q_TARGET: Posture = "q_target",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    SPREAD: F64 = "spread",
});
