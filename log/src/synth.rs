//! A synthetic recording shaped like the real arm stack's: `/musculature/state` and
//! `/hand_pose` at 100 Hz, `/musculature/command` at 5 Hz, ROS 1 encoded in a zstd
//! MCAP. For measuring ingest speed (and for tests) without a robot or a rosbag.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use mcap::records::MessageHeader;
use mcap::{Compression, WriteOptions};
use rand::{RngExt, SeedableRng};

use crate::ros1::{self, MsgType};

/// Write `seconds` of arm-stack traffic for `muscles` muscles to `w`; returns the message count.
pub fn write_arm_stack(w: impl Write + Seek, seconds: f64, muscles: usize, seed: u64) -> mcap::McapResult<u64> {
    let mut writer = WriteOptions::new().profile("ros1").compression(Some(Compression::Zstd)).create(w)?;
    let mut add = |t: &MsgType, topic: &str| -> mcap::McapResult<u16> {
        let schema = writer.add_schema(t.name, "ros1msg", ros1::full_definition(t).as_bytes())?;
        writer.add_channel(schema, topic, "ros1", &BTreeMap::from([("md5sum".to_string(), ros1::md5sum(t))]))
    };
    let command = add(&ros1::MUSCULATURE_COMMAND, "/musculature/command")?;
    let state = add(&ros1::MUSCULATURE_STATE, "/musculature/state")?;
    let pose = add(&ros1::POSE_STAMPED, "/hand_pose")?;
    let names: Vec<String> = (1..=muscles).map(|i| format!("muscle_{i}")).collect();
    let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(seed);
    let mut cmd = vec![0.2f64; muscles];
    let mut measured = cmd.clone();
    let ticks = (seconds * 100.0).round() as u64;
    let mut count = 0;
    let mut seq = 0u32;
    for tick in 0..ticks {
        let nanos = tick * 10_000_000;
        let t = crate::seconds_of(nanos);
        let mut put = |channel: u16, data: &[u8]| {
            seq = seq.wrapping_add(1);
            let header = MessageHeader { channel_id: channel, sequence: seq, log_time: nanos, publish_time: nanos };
            count += 1;
            writer.write_to_known_channel(&header, data)
        };
        if tick % 20 == 0 {
            for c in cmd.iter_mut() {
                *c = (*c + rng.random_range(-0.05f64..0.05)).clamp(0.0, 0.4);
            }
            put(command, &ros1::musculature_command(tick as u32, t, &names, &cmd))?;
        }
        for (m, c) in measured.iter_mut().zip(&cmd) {
            *m += 0.3 * (c - *m) + rng.random_range(-0.002f64..0.002);
        }
        put(state, &ros1::musculature_state(tick as u32, t, &names, &cmd, &measured))?;
        let x =
            [0.3 + 0.2 * measured[0] - 0.1 * measured[1], -0.1 + 0.2 * measured[2], -0.3 + 0.3 * measured[3 % muscles]];
        put(pose, &ros1::pose_stamped(tick as u32, t, x))?;
    }
    writer.finish()?;
    Ok(count)
}
