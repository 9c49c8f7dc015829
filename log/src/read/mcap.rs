//! MCAP through the `mcap` crate's sans-io reader, driven here so the record-length
//! limit (a corrupt chunk must not allocate without bound) and the recovery of torn
//! files are ours to decide.

use std::collections::BTreeMap;

use mcap::records::Record;
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

use super::{ChannelInfo, MessageRef, ReadError, ScanSummary, Truncation, VisitResult};

/// Largest record (or decompressed chunk) accepted: proportional to the file, since
/// chunks compress at most a few hundredfold, with a floor for small files and a cap.
fn record_limit(file_len: usize) -> usize {
    file_len.saturating_mul(256).clamp(64 << 20, 1 << 30)
}

pub fn scan(
    bytes: &[u8],
    file: &str,
    visit: &mut dyn FnMut(MessageRef) -> VisitResult,
) -> Result<ScanSummary, ReadError> {
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default()
            .with_record_length_limit(record_limit(bytes.len()))
            .with_prevalidate_chunk_crcs(true),
    );
    let mut schemas: BTreeMap<u16, (String, String)> = BTreeMap::new();
    let mut channels: BTreeMap<u16, ChannelInfo> = BTreeMap::new();
    let mut summary = ScanSummary { format: "mcap", ..Default::default() };
    let mut fed = 0usize;
    // How far the file had been fed when the last record came out whole: where the
    // readable prefix ends (to within one read request).
    let mut intact = 0usize;
    let mut past_data_end = false;
    loop {
        let Some(event) = reader.next_event() else { break };
        let record = match event {
            Ok(LinearReadEvent::ReadRequest(need)) => {
                let n = need.min(bytes.len() - fed);
                reader.insert(n).copy_from_slice(&bytes[fed..fed + n]);
                reader.notify_read(n);
                fed += n;
                continue;
            }
            Ok(LinearReadEvent::Record { data, opcode }) => match mcap::parse_record(opcode, data) {
                Ok(r) => r,
                Err(e) => {
                    summary.truncated = Some(torn(e.to_string(), intact, bytes.len()));
                    break;
                }
            },
            Err(e) => {
                summary.truncated = Some(torn(e.to_string(), intact, bytes.len()));
                break;
            }
        };
        intact = fed;
        match record {
            Record::Schema { header, data } => {
                let text = String::from_utf8_lossy(&data).into_owned();
                schemas.insert(header.id, (header.name, text));
            }
            Record::Channel(c) => {
                let (type_name, definition) = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                channels.insert(
                    c.id,
                    ChannelInfo {
                        topic: c.topic,
                        type_name,
                        encoding: c.message_encoding,
                        md5sum: c.metadata.get("md5sum").cloned(),
                        definition,
                    },
                );
            }
            Record::Message { header, data } if !past_data_end => {
                let channel = channels.get(&header.channel_id).ok_or_else(|| ReadError::Invalid {
                    file: file.into(),
                    message: format!(
                        "message {} is on channel {}, which the file never declares",
                        summary.messages, header.channel_id
                    ),
                })?;
                visit(MessageRef { channel, log_time: header.log_time, data: &data })
                    .map_err(|message| ReadError::Visit { file: file.into(), message })?;
                summary.messages += 1;
            }
            Record::Metadata(m) if !past_data_end => summary.metadata.push((m.name, m.metadata)),
            Record::DataEnd(_) => past_data_end = true,
            _ => {}
        }
    }
    if summary.truncated.is_none() && !past_data_end {
        summary.truncated = Some(torn("no data-end record: the writer never finished".into(), intact, bytes.len()));
    }
    Ok(summary)
}

fn torn(error: String, used: usize, total: usize) -> Truncation {
    Truncation { error, bytes_used: used as u64, bytes_total: total as u64 }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    fn synthetic() -> Vec<u8> {
        let mut c = std::io::Cursor::new(Vec::new());
        crate::synth::write_arm_stack(&mut c, 2.0, 3, 1).unwrap();
        c.into_inner()
    }

    fn count(bytes: &[u8]) -> Result<super::ScanSummary, super::ReadError> {
        super::super::scan(bytes, "t.mcap", &mut |_| Ok(()))
    }

    #[test]
    fn a_complete_file_reads_whole_and_a_torn_one_reports_it() {
        let b = synthetic();
        let full = count(&b).unwrap();
        assert_eq!(full.messages, 2 * 100 * 2 + 10);
        assert_eq!(full.truncated, None);
        let torn = count(&b[..b.len() - 40]).unwrap();
        assert!(torn.truncated.is_some());
        assert_eq!(torn.messages, full.messages, "only the summary was cut");
        let early = count(&b[..b.len() / 2]).unwrap();
        assert!(early.truncated.is_some() && early.messages < full.messages);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn corrupted_files_never_panic(flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8), cut in any::<usize>()) {
            let mut b = synthetic();
            for (at, v) in flips {
                let i = 8 + at % (b.len() - 8);
                b[i] = v;
            }
            let cut = 8 + cut % (b.len() - 8);
            let _ = count(&b[..cut]);
            let _ = crate::ingest::ingest(&b[..cut], "t.mcap", &Default::default());
        }
    }
}
