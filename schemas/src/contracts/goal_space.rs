//! Tables of stage `goal-space` (paper §IV-A).

use crate::column::{Column, ColumnType::*, TableSchema};

const P_MAX: f64 = 0.4;

pub const POSTURES: TableSchema = TableSchema {
    name: "postures",
    kind: "goal-space",
    meaning: "The N uniform random postures sent through the arm boundary and where the marker went.",
    columns: &[
        Column::new("sample", U32, "", "index of the random posture, 0..N"),
        Column::new(
            "t",
            F64,
            "s",
            "robot time of the observation (the arm's clock, continued from the previous live stage)",
        ),
        Column::new("q_target", Posture, "MPa", "the random posture q*, each muscle uniform in [0, 0.4]")
            .within(0.0, P_MAX),
        Column::new("q_sent", Posture, "MPa", "the last command sent, after the safety layer").within(0.0, P_MAX),
        Column::new("q", Posture, "MPa", "measured pressures the regulators reached").within(0.0, P_MAX),
        Column::new("x", F64, "m", "marker position, depth axis, relative to the base marker"),
        Column::new("y", F64, "m", "marker position, lateral axis"),
        Column::new("z", F64, "m", "marker position, vertical axis"),
        Column::new("commands", U32, "", "commands used to reach the posture (via-points within the step bound)"),
        Column::new("clamps", U32, "", "muscle commands the safety layer clamped on the way"),
    ],
};

pub const HULL_VERTICES: TableSchema = TableSchema {
    name: "hull_vertices",
    kind: "goal-space",
    meaning: "Vertices of X_E, the convex hull of the reached positions.",
    columns: &[
        Column::new("vertex", U32, "", "vertex id, referenced by hull_faces"),
        Column::new("x", F64, "m", "position, depth axis"),
        Column::new("y", F64, "m", "position, lateral axis"),
        Column::new("z", F64, "m", "position, vertical axis"),
    ],
};

pub const HULL_FACES: TableSchema = TableSchema {
    name: "hull_faces",
    kind: "goal-space",
    meaning: "Triangles of X_E, wound counter-clockwise seen from outside.",
    columns: &[
        Column::new("face", U32, "", "face id"),
        Column::new("a", U32, "", "first vertex id"),
        Column::new("b", U32, "", "second vertex id"),
        Column::new("c", U32, "", "third vertex id"),
    ],
};

pub const GOALS: TableSchema = TableSchema {
    name: "goals",
    kind: "goal-space",
    meaning: "X_C = X_E ∩ C: the cube-grid points inside the hull. Goal ids are kept by every later stage.",
    columns: &[
        Column::new("goal", U32, "", "goal id in X_C, in grid order (x fastest, then y, then z)"),
        Column::new("x", F64, "m", "goal position, depth axis"),
        Column::new("y", F64, "m", "goal position, lateral axis"),
        Column::new("z", F64, "m", "goal position, vertical axis"),
        Column::new("i", U32, "", "grid index along x"),
        Column::new("j", U32, "", "grid index along y"),
        Column::new("k", U32, "", "grid index along z"),
    ],
};

pub const HOME: TableSchema = TableSchema {
    name: "home",
    kind: "goal-space",
    meaning: "The home pair (x_home, q_home), observed when the stage opened the arm.",
    columns: &[
        Column::new("q_home", Posture, "MPa", "the home posture commanded").within(0.0, P_MAX),
        Column::new("q", Posture, "MPa", "measured pressures at home").within(0.0, P_MAX),
        Column::new("x", F64, "m", "home marker position, depth axis"),
        Column::new("y", F64, "m", "home marker position, lateral axis"),
        Column::new("z", F64, "m", "home marker position, vertical axis"),
        Column::new("t", F64, "s", "robot time of the observation"),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(POSTURES => postures {
    SAMPLE: U32 = "sample",
    T: F64 = "t",
    Q_TARGET: Posture = "q_target",
    Q_SENT: Posture = "q_sent",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    COMMANDS: U32 = "commands",
    CLAMPS: U32 = "clamps",
});

crate::columns!(HULL_VERTICES => hull_vertices {
    VERTEX: U32 = "vertex",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
});

crate::columns!(HULL_FACES => hull_faces {
    FACE: U32 = "face",
    A: U32 = "a",
    B: U32 = "b",
    C: U32 = "c",
});

crate::columns!(GOALS => goals {
    GOAL: U32 = "goal",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    I: U32 = "i",
    J: U32 = "j",
    K: U32 = "k",
});

crate::columns!(HOME => home {
    Q_HOME: Posture = "q_home",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    T: F64 = "t",
});
