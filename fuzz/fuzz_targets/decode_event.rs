//! babble_msgs/Event: decoding never panics, and what decodes re-encodes to a message
//! that decodes the same.
#![no_main]

use babble_log::{decode, ros1};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mut e) = decode::event(data) {
        // The encoder stamps from seconds: beyond f64's exact nanoseconds a stamp moves.
        let nanos = e.header.stamp_nanos;
        if ((nanos as f64 / 1e9) * 1e9).round() as u64 != nanos || nanos / 1_000_000_000 > u64::from(u32::MAX) {
            return;
        }
        let again = ros1::event(e.header.seq, e.header.stamp, &e.stage, &e.event, &e.data);
        e.header.frame_id.clear();
        assert_eq!(decode::event(&again).expect("what babble encodes decodes"), e);
    }
});
