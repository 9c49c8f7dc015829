//! arl_hw_msgs/MusculatureState: the full decoder and the visitor the ROS arm reads
//! measured and desired pressures with agree on every input both accept.
#![no_main]

use babble_log::decode::{self, MuscleField};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let full = decode::musculature_state(data);
    for field in [MuscleField::CurrentPressure, MuscleField::DesiredPressure] {
        let mut seen = Vec::new();
        let visited = decode::visit_muscles(data, field, &mut |name, v, _| seen.push((name.to_vec(), v.to_bits())));
        if let (Ok(s), Ok(())) = (&full, &visited) {
            let want: Vec<_> = s
                .muscles
                .iter()
                .map(|m| {
                    let v = if field == MuscleField::CurrentPressure { m.current_pressure } else { m.desired_pressure };
                    (m.name.as_bytes().to_vec(), v.to_bits())
                })
                .collect();
            assert_eq!(seen, want);
        }
    }
});
