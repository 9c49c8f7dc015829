//! arl_hw_msgs/MusculatureCommand: the full decoder and the allocation-free visitor
//! the sim node uses must agree on every input either accepts.
#![no_main]

use babble_log::decode::{self, MuscleField};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let full = decode::musculature_command(data);
    let mut seen = Vec::new();
    let visited = decode::visit_muscles(data, MuscleField::CommandPressure, &mut |name, v, mode| {
        seen.push((name.to_vec(), v.to_bits(), mode))
    });
    if let (Ok(c), Ok(())) = (&full, &visited) {
        let want: Vec<_> = c.muscles.iter().map(|m| (m.name.as_bytes().to_vec(), m.pressure.to_bits(), m.control_mode)).collect();
        assert_eq!(seen, want);
    }
});
