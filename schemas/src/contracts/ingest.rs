//! Tables of `babble ingest`: a recording of the arm stack (ours or theirs) as samples.

use crate::column::{Column, ColumnType::*, TableSchema};

pub const SAMPLES: TableSchema = TableSchema {
    name: "samples",
    kind: "ingest",
    meaning: "One row per pressure command in the recording, with the measured state and the marker pose that \
              followed it: the latest of each after the command and no later than the settle time after it \
              (or the next command, if that came first), on the alignment clock: receive time, or the \
              publishers' header stamps with `stamps = \"header\"`. Commands no state or pose answered are \
              counted in the ingest report, not written.",
    columns: &[
        Column::new("sample", U32, "", "index of the command among the matched ones, in time order"),
        Column::new("t", F64, "s", "time of the command on the alignment clock, since the earliest message on it"),
        Column::new("q_command", Posture, "MPa", "the commanded pressures q*, in the table's muscle order"),
        Column::new("q", Posture, "MPa", "measured pressures (current_pressure) of the matched state"),
        Column::new("x", F64, "m", "marker position, depth axis, in the pose's frame (base_link)"),
        Column::new("y", F64, "m", "marker position, lateral axis"),
        Column::new("z", F64, "m", "marker position, vertical axis"),
        Column::new("state_delay", F64, "s", "time of the matched state minus the command's, on the alignment clock")
            .within(0.0, 1e6),
        Column::new("pose_delay", F64, "s", "time of the matched pose minus the command's, on the alignment clock")
            .within(0.0, 1e6),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(SAMPLES => samples {
    SAMPLE: U32 = "sample",
    T: F64 = "t",
    Q_COMMAND: Posture = "q_command",
    Q: Posture = "q",
    X: F64 = "x",
    Y: F64 = "y",
    Z: F64 = "z",
    STATE_DELAY: F64 = "state_delay",
    POSE_DELAY: F64 = "pose_delay",
});
