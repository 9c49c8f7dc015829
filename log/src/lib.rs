//! # babble-log: recorded arm interactions
//!
//! ```text
//! live arm ─► view (cloud, goal, progress) ─► recorder (MCAP: command, state, pose, events, markers, progress)
//!                 │
//!   read (MCAP or ROS 1 bag) ─► recording (our logs as interactions) ─► replay / resume
//!                           └─► ingest (any arm-stack recording ─► sample table rows)
//! ```
//!
//! [`ros1`] holds the arm stack's message definitions (field for field, with the
//! md5sums ROS computes) and their wire encoding, [`decode`] the way back.

pub mod decode;
pub mod ingest;
pub mod metadata;
pub mod read;
pub mod recorder;
pub mod recording;
pub mod replay;
pub mod ros1;
pub mod synth;
pub mod view;

/// Seconds of a nanosecond stamp, as robot time is kept everywhere.
pub fn seconds_of(nanos: u64) -> f64 {
    babble_arm::seconds(nanos)
}

pub use metadata::{LogMetadata, MetadataError};
pub use recorder::{Log, LogError, RecordingPlant};
pub use recording::{Interaction, Outcome, Recording, RecordingError, read_recording, segment_path};
pub use replay::{ReplayPlant, ResumePlant};
pub use view::{StageStatus, View};
