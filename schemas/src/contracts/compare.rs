//! Tables of `babble compare`: methods (studies of different pipelines) judged on one
//! ground truth of the simulated arm's task space (docs/active.md).

use crate::column::{Column, ColumnType::*, TableSchema};

pub const CURVES: TableSchema = TableSchema {
    name: "curves",
    kind: "compare",
    meaning: "Each run's model, rebuilt from its samples every `every` samples, reaching the ground truth with the \
              feedback controller of eq. 8 on a fresh simulated arm, against the robot commands spent to learn it.",
    columns: &[
        Column::new("method", Utf8, "", "the method's label (as given to `babble compare`)"),
        Column::new("seed", U64, "", "the run's pipeline seed"),
        Column::new("samples", U32, "", "learning samples the model had seen"),
        Column::new(
            "commands",
            U64,
            "",
            "robot commands spent to get there: goal-space's random postures (via-points included) and the \
             learning samples' commands",
        ),
        Column::new("robot_time_s", F64, "s", "those commands at the arm's command rate"),
        Column::new("goals", U32, "", "goals of the ground truth evaluated"),
        Column::new("mean_m", F64, "m", "mean reaching error with feedback on the ground truth"),
        Column::new("median_m", F64, "m", "median reaching error with feedback"),
        Column::new("interior_mean_m", F64, "m", "mean error on the truth's interior points (truth/points `interior`)"),
    ],
};

pub const SETS: TableSchema = TableSchema {
    name: "sets",
    kind: "compare",
    meaning: "Each run's goal sets against the ground truth: a goal is a true positive when the ground truth holds \
              the grid point of its cell, a common point is recalled when some goal lies in its cell.",
    columns: &[
        Column::new("method", Utf8, "", "the method's label"),
        Column::new("seed", U64, "", "the run's pipeline seed"),
        Column::new(
            "set",
            Utf8,
            "",
            "`goals` (goal-space/goals: the paper's X_C, the active learner's task space), `X_S` (outlier-cut) or `S` \
             (the grid points within the prototype radius of the model's prototypes: what the model reaches at all)",
        ),
        Column::new("goals", U32, "", "goals in the set"),
        Column::new("precision", F64, "", "share of the set's goals whose cell is in the ground truth")
            .within(0.0, 1.0),
        Column::new("recall", F64, "", "share of the ground truth with a goal of the set in its cell").within(0.0, 1.0),
        Column::new("f1", F64, "", "harmonic mean of precision and recall").within(0.0, 1.0),
    ],
};

pub const RUNS: TableSchema = TableSchema {
    name: "runs",
    kind: "compare",
    meaning: "One row per run compared: its cost, its final error on the ground truth and the paper's Fig. 7 result.",
    columns: &[
        Column::new("method", Utf8, "", "the method's label"),
        Column::new("seed", U64, "", "the run's pipeline seed"),
        Column::new("samples", U32, "", "learning samples"),
        Column::new("commands", U64, "", "robot commands spent on learning (see `curves`)"),
        Column::new("final_mean_m", F64, "m", "mean error with feedback on the ground truth, final model"),
        Column::new("final_interior_mean_m", F64, "m", "the same on the truth's interior points"),
        Column::new(
            "fig7_goals",
            U32,
            "",
            "goals where CMA-ES's draws have the smaller error and the larger variance (gmm-evaluate)",
        ),
        Column::new("fig7_compared", U32, "", "goals gmm-evaluate compared"),
        Column::new(
            "period_s",
            F64,
            "s",
            "seconds per robot command of the run's arm (its learner's robot time over its commands): `curves`' \
             robot_time_s is commands times this",
        ),
    ],
};

crate::columns!(CURVES => curves {
    METHOD: Utf8 = "method",
    SEED: U64 = "seed",
    SAMPLES: U32 = "samples",
    COMMANDS: U64 = "commands",
    ROBOT_TIME_S: F64 = "robot_time_s",
    GOALS: U32 = "goals",
    MEAN_M: F64 = "mean_m",
    MEDIAN_M: F64 = "median_m",
    INTERIOR_MEAN_M: F64 = "interior_mean_m",
});

crate::columns!(SETS => sets {
    METHOD: Utf8 = "method",
    SEED: U64 = "seed",
    SET: Utf8 = "set",
    GOALS: U32 = "goals",
    PRECISION: F64 = "precision",
    RECALL: F64 = "recall",
    F1: F64 = "f1",
});

crate::columns!(RUNS => runs {
    METHOD: Utf8 = "method",
    SEED: U64 = "seed",
    SAMPLES: U32 = "samples",
    COMMANDS: U64 = "commands",
    FINAL_MEAN_M: F64 = "final_mean_m",
    FINAL_INTERIOR_MEAN_M: F64 = "final_interior_mean_m",
    FIG7_GOALS: U32 = "fig7_goals",
    FIG7_COMPARED: U32 = "fig7_compared",
    PERIOD_S: F64 = "period_s",
});
