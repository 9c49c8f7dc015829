//! MCAP through the `mcap` crate's sans-io reader, driven here so the record-length
//! limit (a corrupt chunk must not allocate without bound) and the recovery of torn
//! files are ours to decide. The records babble uses are parsed here too, every length
//! checked against the bytes of its record before anything is reserved: the crate's own
//! record parser reserves a string's claimed length first, so a 60 KB file claiming a
//! 3 GB Metadata string would take 3 GB.

use std::collections::BTreeMap;

use mcap::records::op;
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

use super::{ChannelInfo, MessageRef, ReadError, ScanSummary, Truncation, VisitResult, decompressed_limit};

pub fn scan(
    bytes: &[u8],
    file: &str,
    visit: &mut dyn FnMut(MessageRef) -> VisitResult,
) -> Result<ScanSummary, ReadError> {
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default()
            .with_record_length_limit(decompressed_limit(bytes.len()))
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
            Ok(LinearReadEvent::Record { data, opcode }) => match parse(opcode, data) {
                Ok(r) => r,
                Err(e) => {
                    summary.truncated = Some(torn(format!("near byte {fed}: {e}"), intact, bytes.len()));
                    break;
                }
            },
            Err(e) => {
                summary.truncated = Some(torn(format!("near byte {fed}: {e}"), intact, bytes.len()));
                break;
            }
        };
        intact = fed;
        match record {
            Parsed::Schema { id, name, data } => {
                schemas.insert(id, (name, String::from_utf8_lossy(data).into_owned()));
            }
            Parsed::Channel { id, schema_id, topic, encoding, metadata } => {
                let (type_name, definition) = schemas.get(&schema_id).cloned().unwrap_or_default();
                let md5sum = metadata.get("md5sum").cloned();
                channels.insert(id, ChannelInfo { topic, type_name, encoding, md5sum, definition });
            }
            Parsed::Message { channel_id, log_time, data } if !past_data_end => {
                let channel = channels.get(&channel_id).ok_or_else(|| ReadError::Invalid {
                    file: file.into(),
                    message: format!(
                        "message {} is on channel {channel_id}, which the file never declares",
                        summary.messages
                    ),
                })?;
                visit(MessageRef { channel, log_time, data })
                    .map_err(|message| ReadError::Visit { file: file.into(), message })?;
                summary.messages += 1;
            }
            Parsed::Metadata { name, metadata } if !past_data_end => summary.metadata.push((name, metadata)),
            Parsed::DataEnd => past_data_end = true,
            _ => {}
        }
    }
    if summary.truncated.is_none() && !past_data_end {
        summary.truncated = Some(torn("no data-end record: the writer never finished".into(), intact, bytes.len()));
    }
    Ok(summary)
}

/// The records babble reads; the others (header, footer, indexes, statistics,
/// attachments) are skipped unparsed.
enum Parsed<'a> {
    Schema { id: u16, name: String, data: &'a [u8] },
    Channel { id: u16, schema_id: u16, topic: String, encoding: String, metadata: BTreeMap<String, String> },
    Message { channel_id: u16, log_time: u64, data: &'a [u8] },
    Metadata { name: String, metadata: BTreeMap<String, String> },
    DataEnd,
    Skipped,
}

/// Little-endian fields of one record, every length checked against what remains of it.
struct Fields<'a> {
    record: &'static str,
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Fields<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let left = self.buf.len() - self.pos;
        if n > left {
            return Err(format!(
                "the {} record's {what} claims {n} bytes, but only {left} of its {} remain",
                self.record,
                self.buf.len()
            ));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    fn u16(&mut self, what: &str) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.take(2, what)?.try_into().expect("2 bytes")))
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }

    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }

    fn bytes(&mut self, what: &str) -> Result<&'a [u8], String> {
        let n = self.u32(what)? as usize;
        self.take(n, what)
    }

    fn string(&mut self, what: &str) -> Result<String, String> {
        let b = self.bytes(what)?;
        String::from_utf8(b.to_vec()).map_err(|_| format!("the {} record's {what} is not UTF-8", self.record))
    }

    /// A `map<string, string>`: its byte length, then key-value pairs within it.
    fn map(&mut self, what: &str) -> Result<BTreeMap<String, String>, String> {
        let inner = self.bytes(what)?;
        let mut f = Fields { record: self.record, buf: inner, pos: 0 };
        let mut out = BTreeMap::new();
        while f.pos < inner.len() {
            let k = f.string(what)?;
            out.insert(k, f.string(what)?);
        }
        Ok(out)
    }

    fn rest(&mut self) -> &'a [u8] {
        let s = &self.buf[self.pos..];
        self.pos = self.buf.len();
        s
    }
}

fn parse(opcode: u8, data: &[u8]) -> Result<Parsed<'_>, String> {
    let name = match opcode {
        op::HEADER => "Header",
        op::SCHEMA => "Schema",
        op::CHANNEL => "Channel",
        op::MESSAGE => "Message",
        op::METADATA => "Metadata",
        op::DATA_END => return Ok(Parsed::DataEnd),
        _ => return Ok(Parsed::Skipped),
    };
    let mut f = Fields { record: name, buf: data, pos: 0 };
    Ok(match opcode {
        // Unused, but a file whose header lies is corrupt from its first record.
        op::HEADER => {
            f.string("profile")?;
            f.string("library")?;
            Parsed::Skipped
        }
        op::SCHEMA => {
            let (id, name) = (f.u16("id")?, f.string("name")?);
            f.string("encoding")?;
            Parsed::Schema { id, name, data: f.bytes("data")? }
        }
        op::CHANNEL => Parsed::Channel {
            id: f.u16("id")?,
            schema_id: f.u16("schema id")?,
            topic: f.string("topic")?,
            encoding: f.string("message encoding")?,
            metadata: f.map("metadata")?,
        },
        op::MESSAGE => {
            let channel_id = f.u16("channel id")?;
            f.u32("sequence")?;
            let log_time = f.u64("log time")?;
            f.u64("publish time")?;
            Parsed::Message { channel_id, log_time, data: f.rest() }
        }
        _ => Parsed::Metadata { name: f.string("name")?, metadata: f.map("metadata")? },
    })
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

    #[test]
    fn lying_lengths_are_refused_before_anything_is_reserved() {
        for (what, file) in crate::synth::lying_mcaps(60_000) {
            let started = std::time::Instant::now();
            let s = count(&file).unwrap();
            let t = s.truncated.unwrap_or_else(|| panic!("{what}: read as whole"));
            assert!(
                t.error.contains("claims 3271557130 bytes")
                    || t.error.contains("exceeds limit: `1099511627776`")
                    || t.error.contains("(3271557170) exceeds space in record"),
                "{what}: {}",
                t.error
            );
            assert!(t.error.contains("near byte"), "{what}: the offset is named: {}", t.error);
            assert!(started.elapsed().as_millis() < 500, "{what}");
            // What came before the lie is kept.
            assert_eq!(s.messages, if what == "header profile" { 0 } else { 1 }, "{what}: {}", t.error);
        }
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
