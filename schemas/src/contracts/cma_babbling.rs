//! Tables of stage `cma-babbling` (paper §V-A, Algorithm 1).

use crate::column::{Column, ColumnType::*, TableSchema};

const P_MAX: f64 = 0.4;

pub const TRIALS: TableSchema = TableSchema {
    name: "trials",
    kind: "cma-babbling",
    meaning: "One row per CMA-ES trial: the queried goal, the neighbour it started from, its initialisation and outcome.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id (X_C id; u32::MAX for a goal given by coordinates)"),
        Column::new(
            "role",
            Utf8,
            "",
            "why the goal was queried: the paper's choice `near_home`, `edge`, `between` (or `fill` on a small X_S), \
             else `farthest`, `given` (by id) or `position` (by coordinates)",
        ),
        Column::new("gx", F64, "m", "queried goal x*, depth axis"),
        Column::new("gy", F64, "m", "queried goal x*, lateral axis"),
        Column::new("gz", F64, "m", "queried goal x*, vertical axis"),
        Column::new("trial", U32, "", "trial n = 0..N"),
        Column::new("neighbour", U32, "", "X_C id of the neighbouring goal the feedback controller started from"),
        Column::new("local_samples", U32, "", "|Q_x̂|: goal-babbling samples within r of x*"),
        Column::new("feedback_samples", U32, "", "|Q_fb|: feedback reaches within r of x*"),
        Column::new("feedback_best_error", F64, "m", "smallest ‖x* − x_t‖ of the feedback run"),
        Column::new(
            "sigma0",
            F64,
            "MPa",
            "initial step size: mean per-muscle variance of Q_x̂ ∪ Q_fb (the paper's rule)",
        ),
        Column::new(
            "init",
            Utf8,
            "",
            "`qfb`, or what the trial fell back on: `trace` (Q_fb empty), `default_sigma` (fewer than 2 samples)",
        ),
        Column::new("generations", U32, "", "CMA-ES generations run"),
        Column::new("evaluations", U32, "", "postures evaluated on the arm"),
        Column::new("best_f", F64, "", "best f = c·‖x* − x‖ reached"),
        Column::new("reached", Bool, "", "whether best_f ≤ f*"),
        Column::new(
            "stop",
            Utf8,
            "",
            "why the trial stopped (`ftarget`, `max_trial_robot_s`, `max_generations`, or a CMA-ES criterion)",
        ),
        Column::new("collected", U32, "", "postures this trial added to Q_cma"),
    ],
};

pub const GENERATIONS: TableSchema = TableSchema {
    name: "generations",
    kind: "cma-babbling",
    meaning: "One row per CMA-ES generation: the search distribution and the f-values (the paper's Fig. 8).",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("trial", U32, "", "trial"),
        Column::new("generation", U32, "", "generation, from 1"),
        Column::new("sigma", F64, "MPa", "step size σ after the update"),
        Column::new("best_f", F64, "", "best f of this generation"),
        Column::new("mean_f", F64, "", "mean f of this generation"),
        Column::new("min_std", F64, "MPa", "smallest standard deviation σ·√C_ii after the update"),
        Column::new("max_std", F64, "MPa", "largest standard deviation σ·√C_ii after the update"),
        Column::new("evaluations", U32, "", "evaluations of the trial so far"),
    ],
};

pub const EVALUATIONS: TableSchema = TableSchema {
    name: "evaluations",
    kind: "cma-babbling",
    meaning: "Every posture CMA-ES evaluated on the arm.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("trial", U32, "", "trial"),
        Column::new("generation", U32, "", "generation, from 1"),
        Column::new("index", U32, "", "candidate k = 0..λ in the generation"),
        Column::new("q_cmd", Posture, "MPa", "the candidate posture q_k").within(0.0, P_MAX),
        Column::new("q", Posture, "MPa", "measured pressures").within(0.0, P_MAX),
        Column::new("x", F64, "m", "reached marker position, depth axis"),
        Column::new("y", F64, "m", "reached marker position, lateral axis"),
        Column::new("z", F64, "m", "reached marker position, vertical axis"),
        Column::new("f", F64, "", "c·‖x* − x‖"),
        Column::new("collected", Bool, "", "whether ‖x* − x‖ < r, i.e. the posture is in Q_cma"),
        Column::new("t", F64, "s", "robot time of the observation (the arm's clock; per goal with `parallel_arms`)"),
    ],
};

pub const QCMA: TableSchema = TableSchema {
    name: "q_cma",
    kind: "cma-babbling",
    meaning: "Q_cma: every evaluated posture whose marker landed within r of its goal — the motor abundance found. \
              The `collected` rows of `cma-babbling/evaluations`, derived from them: `babble study --keep tables` drops \
              it, and any `babble run` of the run directory rebuilds it bit for bit.",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("trial", U32, "", "trial"),
        Column::new("q", Posture, "MPa", "the posture (command)").within(0.0, P_MAX),
        Column::new("q_measured", Posture, "MPa", "measured pressures").within(0.0, P_MAX),
        Column::new("x", F64, "m", "reached marker position, depth axis"),
        Column::new("y", F64, "m", "reached marker position, lateral axis"),
        Column::new("z", F64, "m", "reached marker position, vertical axis"),
        Column::new("error", F64, "m", "‖x* − x‖"),
    ],
};

pub const QX: TableSchema = TableSchema {
    name: "q_local",
    kind: "cma-babbling",
    meaning: "Q_x̂: the goal-babbling samples within r of each queried goal (the baseline motor abundance).",
    columns: &[
        Column::new("goal", U32, "", "queried goal id"),
        Column::new("sample", U32, "", "goal-babbling sample index"),
        Column::new("q", Posture, "MPa", "measured pressures of the sample").within(0.0, P_MAX),
        Column::new("x", F64, "m", "marker position, depth axis"),
        Column::new("y", F64, "m", "marker position, lateral axis"),
        Column::new("z", F64, "m", "marker position, vertical axis"),
        Column::new("error", F64, "m", "‖x* − x‖"),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(TRIALS => trials {
    GOAL: U32 = "goal",
    ROLE: Utf8 = "role",
    GX: F64 = "gx",
    GY: F64 = "gy",
    GZ: F64 = "gz",
    TRIAL: U32 = "trial",
    NEIGHBOUR: U32 = "neighbour",
    LOCAL_SAMPLES: U32 = "local_samples",
    FEEDBACK_SAMPLES: U32 = "feedback_samples",
    FEEDBACK_BEST_ERROR: F64 = "feedback_best_error",
    SIGMA0: F64 = "sigma0",
    INIT: Utf8 = "init",
    GENERATIONS: U32 = "generations",
    EVALUATIONS: U32 = "evaluations",
    BEST_F: F64 = "best_f",
    REACHED: Bool = "reached",
    STOP: Utf8 = "stop",
    COLLECTED: U32 = "collected",
});

crate::columns!(GENERATIONS => generations {
    GOAL: U32 = "goal",
    TRIAL: U32 = "trial",
    GENERATION: U32 = "generation",
    SIGMA: F64 = "sigma",
    BEST_F: F64 = "best_f",
    MEAN_F: F64 = "mean_f",
    MIN_STD: F64 = "min_std",
    MAX_STD: F64 = "max_std",
    EVALUATIONS: U32 = "evaluations",
});

crate::columns!(EVALUATIONS => evaluations {
    GOAL: U32 = "goal",
    TRIAL: U32 = "trial",
    GENERATION: U32 = "generation",
    INDEX: U32 = "index",
    Q_CMD: Posture = "q_cmd",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    F: F64 = "f",
    COLLECTED: Bool = "collected",
    T: F64 = "t",
});

crate::columns!(QCMA => qcma {
    GOAL: U32 = "goal",
    TRIAL: U32 = "trial",
    Q: Posture = "q",
    Q_MEASURED: Posture = "q_measured",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    ERROR: F64 = "error",
});

crate::columns!(QX => qx {
    GOAL: U32 = "goal",
    SAMPLE: U32 = "sample",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    ERROR: F64 = "error",
});
