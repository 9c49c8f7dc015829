//! A process-wide stop request (Ctrl-C): every arm refuses further commands once it
//! is set, so a live stage ends at a command boundary, its log closed and resumable.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Ask every arm to stop before its next command. Returns whether it was already asked.
pub fn request() -> bool {
    REQUESTED.swap(true, Ordering::SeqCst)
}

pub fn requested() -> bool {
    REQUESTED.load(Ordering::SeqCst)
}
