//! arl_hand_tracker_msgs/TrainingData: the full decoder and the visitor the ROS arm
//! reads the hand and the pressures with agree.
#![no_main]

use babble_log::decode;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let full = decode::training_data(data);
    let mut seen = Vec::new();
    let hand = decode::visit_training(data, &mut |name, v, _| seen.push((name.to_vec(), v.to_bits())));
    if let (Ok(t), Ok(x)) = (&full, &hand) {
        assert_eq!(t.hand.position.map(f64::to_bits), x.map(f64::to_bits));
        let want: Vec<_> =
            t.state.muscles.iter().map(|m| (m.name.as_bytes().to_vec(), m.current_pressure.to_bits())).collect();
        assert_eq!(seen, want);
    }
});
