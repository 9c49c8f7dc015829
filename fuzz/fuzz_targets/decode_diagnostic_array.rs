//! diagnostic_msgs/DiagnosticArray (the progress message) and std_msgs/Float64.
#![no_main]

use babble_log::decode;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok((_, status)) = decode::diagnostic_array(data) {
        let values: usize = status.iter().map(|s| s.values.len()).sum();
        assert!(values * 8 <= data.len());
    }
    let _ = decode::float64(data);
});
