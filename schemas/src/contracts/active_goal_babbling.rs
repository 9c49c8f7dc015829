//! Tables of stage `active-goal-babbling`: goal babbling that finds its own goal space
//! (k-d tree regions, goals drawn by learning progress; after Baranes & Oudeyer's
//! SAGG-RIAC). The kind also writes `goal-babbling/samples`, `/model`, `/evaluation`
//! and `goal-space/goals`, `/home`, so every later stage runs on it unchanged.

use crate::column::{Column, ColumnType::*, TableSchema};

pub const ATTEMPTS: TableSchema = TableSchema {
    name: "attempts",
    kind: "active-goal-babbling",
    meaning: "Every goal the learner set itself, in order: where it was drawn, how the attempt ended, and the \
              state of its region after it.",
    columns: &[
        Column::new("attempt", U32, "", "attempt id (the `goal` of `goal-babbling/samples`)"),
        Column::new("start", U32, "", "samples learned when the goal was drawn"),
        Column::new("end", U32, "", "samples learned when the attempt ended"),
        Column::new("mode", Utf8, "", "`progress` (region drawn in proportion to learning progress) or `random`"),
        Column::new("region", U32, "", "leaf region the goal was drawn in"),
        Column::new("gx", F64, "m", "goal, depth axis"),
        Column::new("gy", F64, "m", "goal, lateral axis"),
        Column::new("gz", F64, "m", "goal, vertical axis"),
        Column::new(
            "outcome",
            Utf8,
            "",
            "`reached` (the targets arrived at the goal), `abandoned` (the hand stopped approaching it) or \
             `unfinished` (the stage ended first; not judged)",
        ),
        Column::new("x", F64, "m", "hand when the attempt ended, depth axis"),
        Column::new("y", F64, "m", "hand when the attempt ended, lateral axis"),
        Column::new("z", F64, "m", "hand when the attempt ended, vertical axis"),
        Column::new("error", F64, "m", "‖goal − hand‖ when the attempt ended"),
        Column::new("region_after", U32, "", "leaf holding the goal after it was added (a split may have made it)"),
        Column::new(
            "competence",
            F64,
            "",
            "that leaf's competence after the attempt: the mean of exp(−error/competent_error) over its latest \
             `window` attempts; 1 is perfect",
        )
        .within(0.0, 1.0),
        Column::new(
            "progress",
            F64,
            "",
            "that leaf's learning progress: |mean competence of the newer half of its window − of the older half|",
        )
        .within(0.0, 1.0),
    ],
};

pub const REGIONS: TableSchema = TableSchema {
    name: "regions",
    kind: "active-goal-babbling",
    meaning: "The k-d tree over the goal box as the stage ended: every region ever made, the leaves with their \
              competence and progress.",
    columns: &[
        Column::new("region", U32, "", "region id, in creation order (0: the whole box)"),
        Column::new("parent", U32, "", "the region it was split from (the root: itself)"),
        Column::new("depth", U32, "", "splits from the root"),
        Column::new("leaf", Bool, "", "whether the region is a leaf (not split)"),
        Column::new("created", U32, "", "attempts made when the region was created"),
        Column::new("split_axis", Utf8, "", "`x`, `y` or `z`, the axis it was split along (empty for a leaf)"),
        Column::new("split_at", F64, "m", "where it was split (0 for a leaf)"),
        Column::new("lo_x", F64, "m", "lower corner, depth axis"),
        Column::new("lo_y", F64, "m", "lower corner, lateral axis"),
        Column::new("lo_z", F64, "m", "lower corner, vertical axis"),
        Column::new("hi_x", F64, "m", "upper corner, depth axis"),
        Column::new("hi_y", F64, "m", "upper corner, lateral axis"),
        Column::new("hi_z", F64, "m", "upper corner, vertical axis"),
        Column::new("goals", U32, "", "judged attempts whose goal lies in the region"),
        Column::new("competence", F64, "", "a leaf's competence (see `attempts`; 0 when it has no attempt)")
            .within(0.0, 1.0),
        Column::new("progress", F64, "", "a leaf's learning progress (see `attempts`)").within(0.0, 1.0),
        Column::new(
            "competent",
            Bool,
            "",
            "a leaf whose competence is at least e⁻¹ (attempts missing by competent_error)",
        ),
        Column::new("task_points", U32, "", "grid points of the learned task space in the region"),
    ],
};

pub const HISTORY: TableSchema = TableSchema {
    name: "history",
    kind: "active-goal-babbling",
    meaning: "The leaves every `history_every` samples (and at the end): how competence, progress and the \
              probability of being drawn moved over the run.",
    columns: &[
        Column::new("sample", U32, "", "samples learned at the snapshot"),
        Column::new("attempts", U32, "", "attempts judged at the snapshot"),
        Column::new("region", U32, "", "leaf region id (see `regions`)"),
        Column::new("goals", U32, "", "judged attempts in the leaf"),
        Column::new("competence", F64, "", "the leaf's competence").within(0.0, 1.0),
        Column::new("progress", F64, "", "the leaf's learning progress").within(0.0, 1.0),
        Column::new("probability", F64, "", "chance that the next goal is drawn in this leaf").within(0.0, 1.0),
        Column::new("competent", Bool, "", "competence ≥ e⁻¹"),
    ],
};

crate::columns!(ATTEMPTS => attempts {
    ATTEMPT: U32 = "attempt",
    START: U32 = "start",
    END: U32 = "end",
    MODE: Utf8 = "mode",
    REGION: U32 = "region",
    GX: F64 = "gx",
    GY: F64 = "gy",
    GZ: F64 = "gz",
    OUTCOME: Utf8 = "outcome",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    ERROR: F64 = "error",
    REGION_AFTER: U32 = "region_after",
    COMPETENCE: F64 = "competence",
    PROGRESS: F64 = "progress",
});

crate::columns!(REGIONS => regions {
    REGION: U32 = "region",
    PARENT: U32 = "parent",
    DEPTH: U32 = "depth",
    LEAF: Bool = "leaf",
    CREATED: U32 = "created",
    SPLIT_AXIS: Utf8 = "split_axis",
    SPLIT_AT: F64 = "split_at",
    LO_X: F64 = "lo_x",
    LO_Y: F64 = "lo_y",
    LO_Z: F64 = "lo_z",
    HI_X: F64 = "hi_x",
    HI_Y: F64 = "hi_y",
    HI_Z: F64 = "hi_z",
    GOALS: U32 = "goals",
    COMPETENCE: F64 = "competence",
    PROGRESS: F64 = "progress",
    COMPETENT: Bool = "competent",
    TASK_POINTS: U32 = "task_points",
});

crate::columns!(HISTORY => history {
    SAMPLE: U32 = "sample",
    ATTEMPTS: U32 = "attempts",
    REGION: U32 = "region",
    GOALS: U32 = "goals",
    COMPETENCE: F64 = "competence",
    PROGRESS: F64 = "progress",
    PROBABILITY: F64 = "probability",
    COMPETENT: Bool = "competent",
});
