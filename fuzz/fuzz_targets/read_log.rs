//! Any bytes through every log reader: the MCAP and bag scanners, the message
//! decoders they feed, and ingest. None may panic, loop or allocate without bound.
#![no_main]

use babble_log::decode;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = babble_log::read::scan(data, "fuzz", &mut |m| {
        let _ = decode::musculature_command(m.data);
        let _ = decode::musculature_state(m.data);
        let _ = decode::pose_stamped(m.data);
        let _ = decode::training_data(m.data);
        let _ = decode::event(m.data);
        let _ = decode::marker_array(m.data);
        let _ = decode::diagnostic_array(m.data);
        let _ = decode::float64(m.data);
        Ok(())
    });
    let _ = babble_log::ingest::ingest(data, "fuzz", &Default::default());
});
