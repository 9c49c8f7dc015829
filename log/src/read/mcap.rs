//! MCAP through the `mcap` crate's sans-io reader, driven here so the record-length
//! limit (a corrupt chunk must not allocate without bound), the recovery of torn files
//! and the decompression of chunks (on a thread of its own) are ours to decide. The records babble uses are parsed here too, every length
//! checked against the bytes of its record before anything is reserved: the crate's own
//! record parser reserves a string's claimed length first, so a 60 KB file claiming a
//! 3 GB Metadata string would take 3 GB.

use std::collections::BTreeMap;

use mcap::records::op;
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

use super::{ChannelInfo, MessageRef, ReadError, ScanSummary, Torn, Truncation, VisitResult, decompressed_limit};

/// Chunks handed to the decompressing thread before the reader waits for it: enough to
/// keep both threads busy, few enough to bound the memory (a chunk of ours is 256 KiB).
const AHEAD: usize = 8;

/// A chunk's records, still compressed, on their way to the decompressing thread.
struct Packed {
    compression: String,
    uncompressed_size: u64,
    uncompressed_crc: u32,
    records: Vec<u8>,
}

impl Packed {
    /// The chunk's records, decompressed and checked against its size and CRC; the size
    /// is checked against `limit` before anything is reserved.
    fn unpack(self, limit: usize) -> Result<Vec<u8>, Torn> {
        let size = self.uncompressed_size;
        if size > limit as u64 {
            return Err(Torn::ChunkLimit { size, limit });
        }
        let data = match self.compression.as_str() {
            "" => self.records,
            "zstd" => {
                zstd::bulk::decompress(&self.records, size as usize).map_err(|e| Torn::Decompress(e.to_string()))?
            }
            other => return Err(Torn::Compression(other.to_string())),
        };
        if data.len() as u64 != size {
            return Err(Torn::ChunkSize { size, got: data.len() });
        }
        if self.uncompressed_crc != 0 {
            let calculated = crc32fast::hash(&data);
            if calculated != self.uncompressed_crc {
                return Err(Torn::Crc { expected: self.uncompressed_crc, got: calculated });
            }
        }
        Ok(data)
    }
}

/// Parse a Chunk record's fields; its records are copied out, still compressed.
fn chunk(data: &[u8]) -> Result<Packed, Torn> {
    let mut f = Fields { record: "Chunk", buf: data, pos: 0 };
    f.u64("message start time")?;
    f.u64("message end time")?;
    let uncompressed_size = f.u64("uncompressed size")?;
    let uncompressed_crc = f.u32("uncompressed crc")?;
    let compression = f.string("compression")?;
    let n = f.u64("records")?;
    let records = f.take(usize::try_from(n).unwrap_or(usize::MAX), "records")?.to_vec();
    Ok(Packed { compression, uncompressed_size, uncompressed_crc, records })
}

/// What the scan has learnt so far, and where the readable prefix ends.
struct Scan<'v, 'f> {
    file: &'f str,
    visit: &'v mut dyn FnMut(MessageRef) -> VisitResult,
    schemas: BTreeMap<u16, (String, String)>,
    channels: BTreeMap<u16, ChannelInfo>,
    summary: ScanSummary,
    past_data_end: bool,
    /// How far the file had been fed when the last record came out whole: where the
    /// readable prefix ends (to within one read request).
    intact: usize,
}

impl Scan<'_, '_> {
    fn record(&mut self, record: Parsed) -> Result<(), ReadError> {
        match record {
            Parsed::Schema { id, name, data } => {
                self.schemas.insert(id, (name, String::from_utf8_lossy(data).into_owned()));
            }
            Parsed::Channel { id, schema_id, topic, encoding, metadata } => {
                let (type_name, definition) = self.schemas.get(&schema_id).cloned().unwrap_or_default();
                let md5sum = metadata.get("md5sum").cloned();
                self.channels.insert(id, ChannelInfo { topic, type_name, encoding, md5sum, definition });
            }
            Parsed::Message { channel_id, log_time, data } if !self.past_data_end => {
                let channel = self.channels.get(&channel_id).ok_or_else(|| ReadError::Invalid {
                    file: self.file.into(),
                    message: format!(
                        "message {} is on channel {channel_id}, which the file never declares",
                        self.summary.messages
                    ),
                })?;
                (self.visit)(MessageRef { channel, log_time, data })
                    .map_err(|e| ReadError::Visit { file: self.file.into(), message: e.to_string() })?;
                self.summary.messages += 1;
            }
            Parsed::Metadata { name, metadata } if !self.past_data_end => self.summary.metadata.push((name, metadata)),
            Parsed::DataEnd => self.past_data_end = true,
            _ => {}
        }
        Ok(())
    }

    /// The records of a decompressed chunk that ended at byte `fed` of the file; Err is
    /// the torn record, Ok(Err) a visitor's or a channel's error.
    fn chunk_records(&mut self, records: &[u8], fed: usize) -> Result<Result<(), Torn>, ReadError> {
        let mut pos = 0;
        while pos < records.len() {
            let left = records.len() - pos;
            if left < 9 {
                return Ok(Err(Torn::RecordCut.near(fed)));
            }
            let opcode = records[pos];
            let len = u64::from_le_bytes(records[pos + 1..pos + 9].try_into().expect("8 bytes"));
            if len > (left - 9) as u64 {
                return Ok(Err(Torn::RecordClaims { len, left: left - 9 }.near(fed)));
            }
            let body = &records[pos + 9..pos + 9 + len as usize];
            pos += 9 + len as usize;
            match parse(opcode, body) {
                Ok(r) => self.record(r)?,
                Err(e) => return Ok(Err(e.near(fed))),
            }
        }
        self.intact = fed;
        Ok(Ok(()))
    }
}

/// Every message of `bytes`, in file order. Chunks are decompressed (and their CRCs
/// checked) on a second thread while this one decodes the chunk before: on the two-hour
/// recording that halves the time of a read that did both in turn.
pub fn scan(
    bytes: &[u8],
    file: &str,
    visit: &mut dyn FnMut(MessageRef) -> VisitResult,
) -> Result<ScanSummary, ReadError> {
    let limit = decompressed_limit(bytes.len());
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default().with_record_length_limit(limit).with_emit_chunks(true),
    );
    let mut scan = Scan {
        file,
        visit,
        schemas: BTreeMap::new(),
        channels: BTreeMap::new(),
        summary: ScanSummary { format: "mcap", ..Default::default() },
        past_data_end: false,
        intact: 0,
    };
    std::thread::scope(|threads| -> Result<(), ReadError> {
        let (to_unpack, packed) = std::sync::mpsc::sync_channel::<Packed>(AHEAD);
        let (unpacked, from_unpack) = std::sync::mpsc::sync_channel::<Result<Vec<u8>, Torn>>(AHEAD);
        threads.spawn(move || {
            for p in packed {
                if unpacked.send(p.unpack(limit)).is_err() {
                    break;
                }
            }
        });
        // Chunks sent and not yet read, with the byte of the file each ended at.
        let mut in_flight: std::collections::VecDeque<usize> = Default::default();
        let mut fed = 0usize;
        // The oldest chunk in flight, read; Ok(false) when it was torn.
        let next = |scan: &mut Scan, in_flight: &mut std::collections::VecDeque<usize>| {
            let end = in_flight.pop_front().expect("a chunk in flight");
            let torn_chunk = match from_unpack.recv() {
                Ok(Ok(records)) => scan.chunk_records(&records, end)?,
                Ok(Err(e)) => Err(e.near(end)),
                Err(_) => Err(Torn::NotDecompressed.near(end)),
            };
            match torn_chunk {
                Ok(()) => Ok(true),
                Err(error) => {
                    scan.summary.truncated = Some(torn(error, scan.intact, bytes.len()));
                    Ok::<bool, ReadError>(false)
                }
            }
        };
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
                Ok(LinearReadEvent::Record { data, opcode: op::CHUNK }) => match chunk(data) {
                    Ok(p) => {
                        if in_flight.len() == AHEAD && !next(&mut scan, &mut in_flight)? {
                            return Ok(());
                        }
                        if to_unpack.send(p).is_err() {
                            // Only a decompressing thread that died drops its end.
                            let error = Torn::DecompressorGone.near(fed);
                            scan.summary.truncated = Some(torn(error, scan.intact, bytes.len()));
                            return Ok(());
                        }
                        in_flight.push_back(fed);
                        continue;
                    }
                    Err(e) => Err(e.near(fed)),
                },
                Ok(LinearReadEvent::Record { data, opcode }) => parse(opcode, data).map_err(|e| e.near(fed)),
                Err(e) => Err(Torn::Mcap(e.to_string()).near(fed)),
            };
            // A record babble reads waits for the chunks in flight: file order. The
            // message index after every chunk is skipped unread, so it need not.
            if matches!(record, Ok(Parsed::Skipped)) && !in_flight.is_empty() {
                continue;
            }
            while !in_flight.is_empty() {
                if !next(&mut scan, &mut in_flight)? {
                    return Ok(());
                }
            }
            match record {
                Ok(r) => {
                    scan.record(r)?;
                    scan.intact = fed;
                }
                Err(error) => {
                    scan.summary.truncated = Some(torn(error, scan.intact, bytes.len()));
                    return Ok(());
                }
            }
        }
        while !in_flight.is_empty() {
            if !next(&mut scan, &mut in_flight)? {
                return Ok(());
            }
        }
        Ok(())
    })?;
    let mut summary = scan.summary;
    if summary.truncated.is_none() && !scan.past_data_end {
        summary.truncated = Some(torn(Torn::NoDataEnd, scan.intact, bytes.len()));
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
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], Torn> {
        let left = self.buf.len() - self.pos;
        if n > left {
            return Err(Torn::FieldClaims { record: self.record, what: what.into(), n, left, len: self.buf.len() });
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    fn u16(&mut self, what: &str) -> Result<u16, Torn> {
        Ok(u16::from_le_bytes(self.take(2, what)?.try_into().expect("2 bytes")))
    }

    fn u32(&mut self, what: &str) -> Result<u32, Torn> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }

    fn u64(&mut self, what: &str) -> Result<u64, Torn> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }

    fn bytes(&mut self, what: &str) -> Result<&'a [u8], Torn> {
        let n = self.u32(what)? as usize;
        self.take(n, what)
    }

    fn string(&mut self, what: &str) -> Result<String, Torn> {
        let b = self.bytes(what)?;
        String::from_utf8(b.to_vec()).map_err(|_| Torn::NotUtf8 { record: self.record, what: what.into() })
    }

    /// A `map<string, string>`: its byte length, then key-value pairs within it.
    fn map(&mut self, what: &str) -> Result<BTreeMap<String, String>, Torn> {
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

fn parse(opcode: u8, data: &[u8]) -> Result<Parsed<'_>, Torn> {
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

fn torn(error: Torn, used: usize, total: usize) -> Truncation {
    Truncation { error: error.to_string(), bytes_used: used as u64, bytes_total: total as u64 }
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
                    || t.error.contains("claims 1099511627776 bytes, which exceeds limit")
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

    /// More chunks than go to the decompressing thread at once: every message comes out
    /// in file order, as the mcap crate's own reader gives them.
    #[test]
    fn chunks_decompressed_ahead_come_out_in_file_order() {
        let mut c = std::io::Cursor::new(Vec::new());
        crate::synth::write_arm_stack(&mut c, 200.0, 24, 7).unwrap();
        let b = c.into_inner();
        let summary = mcap::Summary::read(&b).unwrap().unwrap();
        assert!(summary.chunk_indexes.len() > 2 * super::AHEAD, "{} chunks", summary.chunk_indexes.len());
        let mut ours = Vec::new();
        let s = super::super::scan(&b, "t.mcap", &mut |m| {
            ours.push((m.channel.topic.clone(), m.log_time, m.data.to_vec()));
            Ok(())
        })
        .unwrap();
        assert_eq!(s.truncated, None);
        let theirs: Vec<_> = mcap::MessageStream::new(&b)
            .unwrap()
            .map(|m| {
                let m = m.unwrap();
                (m.channel.topic.clone(), m.log_time, m.data.to_vec())
            })
            .collect();
        assert_eq!(ours.len(), theirs.len());
        assert!(ours == theirs, "the same messages in the same order");
    }

    /// A chunk whose bytes changed fails its CRC: what came before it is kept, the loss
    /// is reported with the offset, and nothing after it is read.
    #[test]
    fn a_corrupt_chunk_ends_the_scan_where_it_starts() {
        let mut c = std::io::Cursor::new(Vec::new());
        crate::synth::write_arm_stack(&mut c, 200.0, 24, 7).unwrap();
        let mut b = c.into_inner();
        let summary = mcap::Summary::read(&b).unwrap().unwrap();
        let third = &summary.chunk_indexes[3];
        // A byte in the middle of the fourth chunk's compressed records.
        let at = (third.chunk_start_offset + third.chunk_length / 2) as usize;
        b[at] ^= 0x5a;
        let full = count(&b).unwrap();
        let t = full.truncated.expect("the corrupt chunk is reported");
        assert!(t.error.contains("near byte"), "{}", t.error);
        assert!(t.bytes_used <= third.chunk_start_offset, "{} > {}", t.bytes_used, third.chunk_start_offset);
        let intact = count(&b[..third.chunk_start_offset as usize]).unwrap().messages;
        assert_eq!(full.messages, intact, "every message of the first three chunks, none after");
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
