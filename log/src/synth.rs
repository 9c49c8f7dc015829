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

/// MCAP files that lie about their lengths: a valid header and a real message, an
/// attachment of `padding` bytes (60 000 makes them the ~60 KB of the inputs the fuzzer
/// found), then one record whose length field claims gigabytes. A reader must refuse
/// each without reserving what it claims. Named by the record and field that lies.
pub fn lying_mcaps(padding: usize) -> Vec<(&'static str, Vec<u8>)> {
    use mcap::records::op;
    const CLAIM: u32 = 3_271_557_130;
    fn record(opcode: u8, body: &[u8]) -> Vec<u8> {
        let mut r = vec![opcode];
        r.extend_from_slice(&(body.len() as u64).to_le_bytes());
        r.extend_from_slice(body);
        r
    }
    fn string(s: &str) -> Vec<u8> {
        let mut b = (s.len() as u32).to_le_bytes().to_vec();
        b.extend_from_slice(s.as_bytes());
        b
    }
    /// A length prefix that claims `CLAIM` bytes, followed by a few.
    fn lie() -> Vec<u8> {
        let mut b = CLAIM.to_le_bytes().to_vec();
        b.extend_from_slice(b"only a few bytes follow");
        b
    }
    let file = |records: &[Vec<u8>]| {
        let mut f = mcap::MAGIC.to_vec();
        f.extend(record(op::HEADER, &[string("ros1"), string("babble")].concat()));
        let schema =
            [1u16.to_le_bytes().to_vec(), string("std_msgs/Float64"), string("ros1msg"), string("float64 data")];
        f.extend(record(op::SCHEMA, &schema.concat()));
        let channel = [
            1u16.to_le_bytes().to_vec(),
            1u16.to_le_bytes().to_vec(),
            string("/x"),
            string("ros1"),
            0u32.to_le_bytes().to_vec(),
        ];
        f.extend(record(op::CHANNEL, &channel.concat()));
        let message = [
            1u16.to_le_bytes().to_vec(),
            0u32.to_le_bytes().to_vec(),
            [0u8; 16].to_vec(),
            1.5f64.to_le_bytes().to_vec(),
        ];
        f.extend(record(op::MESSAGE, &message.concat()));
        // Padding as the fuzzer's inputs had: an attachment, which readers skip.
        let attachment = [
            [0u8; 16].to_vec(),
            string("pad"),
            string("application/octet-stream"),
            (padding as u64).to_le_bytes().to_vec(),
            vec![0; padding],
            0u32.to_le_bytes().to_vec(),
        ];
        f.extend(record(op::ATTACHMENT, &attachment.concat()));
        for r in records {
            f.extend_from_slice(r);
        }
        f.extend(record(op::DATA_END, &0u32.to_le_bytes()));
        f.extend(record(op::FOOTER, &[0u8; 20]));
        f.extend_from_slice(mcap::MAGIC);
        f
    };
    let id = 2u16.to_le_bytes().to_vec();
    let chunk = |uncompressed: u64, compression: Vec<u8>| {
        let body = [
            [0u8; 16].to_vec(),
            uncompressed.to_le_bytes().to_vec(),
            // A CRC, so the reader checks the whole chunk (and its size) before any record.
            1u32.to_le_bytes().to_vec(),
            compression,
            8u64.to_le_bytes().to_vec(),
            vec![0; 8],
        ];
        record(op::CHUNK, &body.concat())
    };
    vec![
        ("header profile", {
            let mut f = mcap::MAGIC.to_vec();
            f.extend(record(op::HEADER, &[lie(), string("babble")].concat()));
            f.extend(vec![0; padding]);
            f
        }),
        ("metadata name", file(&[record(op::METADATA, &lie())])),
        ("metadata map", file(&[record(op::METADATA, &[string("babble"), lie()].concat())])),
        (
            "metadata value",
            file(&[record(
                op::METADATA,
                &[string("babble"), {
                    let entry = [string("arm_info"), lie()].concat();
                    [(entry.len() as u32).to_le_bytes().to_vec(), entry].concat()
                }]
                .concat(),
            )]),
        ),
        ("schema name", file(&[record(op::SCHEMA, &[id.clone(), lie()].concat())])),
        ("schema data", file(&[record(op::SCHEMA, &[id.clone(), string("a/B"), string("ros1msg"), lie()].concat())])),
        ("channel topic", file(&[record(op::CHANNEL, &[id.clone(), 1u16.to_le_bytes().to_vec(), lie()].concat())])),
        (
            "channel metadata",
            file(&[record(
                op::CHANNEL,
                &[id.clone(), 1u16.to_le_bytes().to_vec(), string("/y"), string("ros1"), lie()].concat(),
            )]),
        ),
        ("chunk uncompressed size", file(&[chunk(1 << 40, string("zstd"))])),
        ("chunk compression", file(&[chunk(8, lie())])),
    ]
}
