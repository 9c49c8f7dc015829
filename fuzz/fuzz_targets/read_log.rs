//! Any bytes through every log reader: the MCAP and bag scanners, the message
//! decoders they feed, and ingest. None may panic, loop or allocate without bound.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = babble_log::read::scan(data, "fuzz", &mut |m| {
        let _ = babble_log::decode::musculature_command(m.data);
        let _ = babble_log::decode::musculature_state(m.data);
        let _ = babble_log::decode::pose_stamped(m.data);
        let _ = babble_log::decode::training_data(m.data);
        let _ = babble_log::decode::event(m.data);
        Ok(())
    });
    let _ = babble_log::ingest::ingest(data, "fuzz", &Default::default());
});
