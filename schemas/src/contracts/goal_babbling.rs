//! Tables of stage `goal-babbling` (paper §II, §IV-B).

use crate::column::{Column, ColumnType::*, TableSchema};

const P_MAX: f64 = 0.4;

pub const SAMPLES: TableSchema = TableSchema {
    name: "samples",
    kind: "goal-babbling",
    meaning: "Every learned sample of directed goal babbling, in order.",
    columns: &[
        Column::new("sample", U32, "", "sample index t, 0..T"),
        Column::new(
            "t",
            F64,
            "s",
            "robot time of the observation, since the stage opened the arm (evaluation moves included)",
        ),
        Column::new(
            "phase",
            Utf8,
            "",
            "`goal` (directed movement), `home` (return to q_home) or `motor` (a random posture, when \
             `motor-babbling` wrote the table)",
        ),
        Column::new(
            "goal",
            U32,
            "",
            "id of the goal being pursued (the last one while returning home): its X_C id, or its attempt id in \
             `active-goal-babbling/attempts` when that kind wrote the table, the random posture's index when \
             `motor-babbling` did",
        ),
        Column::new("tx", F64, "m", "target x*_t, depth axis"),
        Column::new("ty", F64, "m", "target x*_t, lateral axis"),
        Column::new("tz", F64, "m", "target x*_t, vertical axis"),
        Column::new("q_cmd", Posture, "MPa", "command q*_t = g(x*_t) + E_t(x*_t), clamped to the range")
            .within(0.0, P_MAX),
        Column::new("q_sent", Posture, "MPa", "command sent after the safety layer").within(0.0, P_MAX),
        Column::new("q", Posture, "MPa", "measured pressures q_t").within(0.0, P_MAX),
        Column::new("x", F64, "m", "observed marker position x_t, depth axis"),
        Column::new("y", F64, "m", "observed marker position, lateral axis"),
        Column::new("z", F64, "m", "observed marker position, vertical axis"),
        Column::new("w_dir", F64, "", "direction weight ½(1 + cos∠(Δx*, Δx)) (1 while returning home)")
            .within(0.0, 1.0),
        Column::new("w_eff", F64, "m/MPa", "efficiency weight ‖Δx‖/‖Δq‖, capped"),
        Column::new("w", F64, "m/MPa", "sample weight w_dir·w_eff"),
        Column::new("prototypes", U32, "", "prototypes of the model after learning this sample"),
        Column::new("commands", U32, "", "commands this sample took (more than 1 when the step bound split it)"),
    ],
};

pub const MODEL: TableSchema = TableSchema {
    name: "model",
    kind: "goal-babbling",
    meaning: "The learned inverse model g(x): one local linear model per prototype. Loading it gives bit-identical predictions.",
    columns: &[
        Column::new("prototype", U32, "", "prototype id, in creation order"),
        Column::new("cx", F64, "m", "centre c_k, depth axis"),
        Column::new("cy", F64, "m", "centre c_k, lateral axis"),
        Column::new("cz", F64, "m", "centre c_k, vertical axis"),
        Column::new("offset", Posture, "MPa", "offset o_k = g(c_k)"),
        Column::new("jacobian", Jacobian, "MPa/m", "W_k, row i = ∂q_i/∂(x, y, z)"),
        Column::new("radius", F64, "m", "prototype radius r (same on every row)"),
        Column::new("width", F64, "m", "kernel width h of the responsibilities (same on every row)"),
        Column::new("rate", F64, "", "learning rate η (same on every row)"),
    ],
};

pub const EVALUATION: TableSchema = TableSchema {
    name: "evaluation",
    kind: "goal-babbling",
    meaning: "Reaching errors of the model: open loop on X_C at every checkpoint, then with feedback on X_C \
              (`active-goal-babbling`: open loop on the task space it found, its X_C, once at the end).",
    columns: &[
        Column::new("checkpoint", U32, "", "samples learned when evaluated"),
        Column::new("goal_set", Utf8, "", "`X_C` (here), `X_S` (in `outlier-cut/evaluation`)"),
        Column::new("feedback", Bool, "", "whether the target-shifting feedback controller was used"),
        Column::new("goal", U32, "", "X_C goal id"),
        Column::new("gx", F64, "m", "goal position, depth axis"),
        Column::new("gy", F64, "m", "goal position, lateral axis"),
        Column::new("gz", F64, "m", "goal position, vertical axis"),
        Column::new("x", F64, "m", "reached marker position (last feedback step), depth axis"),
        Column::new("y", F64, "m", "reached marker position, lateral axis"),
        Column::new("z", F64, "m", "reached marker position, vertical axis"),
        Column::new("error", F64, "m", "‖goal − reached‖"),
        Column::new("steps", U32, "", "reaches used (1 open loop, the controller's steps with feedback)"),
        Column::new("t", F64, "s", "robot time at the end of this goal's evaluation"),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(SAMPLES => samples {
    SAMPLE: U32 = "sample",
    T: F64 = "t",
    PHASE: Utf8 = "phase",
    GOAL: U32 = "goal",
    TX: F64 = "tx",
    TY: F64 = "ty",
    TZ: F64 = "tz",
    Q_CMD: Posture = "q_cmd",
    Q_SENT: Posture = "q_sent",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    W_DIR: F64 = "w_dir",
    W_EFF: F64 = "w_eff",
    W: F64 = "w",
    PROTOTYPES: U32 = "prototypes",
    COMMANDS: U32 = "commands",
});

crate::columns!(MODEL => model {
    PROTOTYPE: U32 = "prototype",
    CX: F64 = "cx",
    CY: F64 = "cy",
    CZ: F64 = "cz",
    OFFSET: Posture = "offset",
    JACOBIAN: Jacobian = "jacobian",
    RADIUS: F64 = "radius",
    WIDTH: F64 = "width",
    RATE: F64 = "rate",
});

crate::columns!(EVALUATION => evaluation {
    CHECKPOINT: U32 = "checkpoint",
    GOAL_SET: Utf8 = "goal_set",
    FEEDBACK: Bool = "feedback",
    GOAL: U32 = "goal",
    GX: F64 = "gx",
    GY: F64 = "gy",
    GZ: F64 = "gz",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    ERROR: F64 = "error",
    STEPS: U32 = "steps",
    T: F64 = "t",
});
