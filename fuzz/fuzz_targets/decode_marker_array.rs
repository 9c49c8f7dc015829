//! visualization_msgs/MarkerArray: never panics; array counts never reserve more than
//! the bytes left.
#![no_main]

use babble_log::decode;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(markers) = decode::marker_array(data) {
        let points: usize = markers.iter().map(|m| m.points.len()).sum();
        assert!(points * 24 <= data.len());
    }
});
