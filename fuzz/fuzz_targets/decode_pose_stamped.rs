//! geometry_msgs/PoseStamped: the full decoder and the position-only fast path agree.
#![no_main]

use babble_log::decode;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let (Ok(p), Ok(x)) = (decode::pose_stamped(data), decode::pose_position(data)) {
        assert_eq!(p.position.map(f64::to_bits), x.map(f64::to_bits));
    }
});
