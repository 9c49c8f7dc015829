//! ROS 1 bags, format 2.0 (what `rosbag record` writes): a magic line, then records of
//! `u32 header length, header fields (u32 length, name=value), u32 data length, data`.
//! Messages live in chunk records (compression `none`, `bz2` or `lz4`) together with
//! the connection records that declare their topics; the index records at the end are
//! not needed for a linear read, so an unindexed bag (recording killed) reads too.

use std::collections::BTreeMap;
use std::io::Read;

use super::{ChannelInfo, MessageRef, ReadError, ScanSummary, Torn, Truncation, VisitResult};

pub const MAGIC: &[u8] = b"#ROSBAG V2.0\n";

const OP_MESSAGE: u8 = 0x02;
const OP_BAG_HEADER: u8 = 0x03;
const OP_CHUNK: u8 = 0x05;
const OP_CONNECTION: u8 = 0x07;

struct Record<'a> {
    fields: BTreeMap<&'a str, &'a [u8]>,
    data: &'a [u8],
}

impl Record<'_> {
    fn op(&self) -> Result<u8, Torn> {
        match self.fields.get("op") {
            Some([op]) => Ok(*op),
            _ => Err(Torn::Bag("record without a one-byte `op` field")),
        }
    }

    fn u32(&self, name: &str) -> Result<u32, Torn> {
        match self.fields.get(name) {
            Some(v) if v.len() == 4 => Ok(u32::from_le_bytes((*v).try_into().expect("4 bytes"))),
            _ => Err(Torn::BagU32(name.into())),
        }
    }

    fn text(&self, name: &str) -> Result<String, Torn> {
        let v = self.fields.get(name).ok_or_else(|| Torn::BagField(name.into()))?;
        Ok(String::from_utf8_lossy(v).into_owned())
    }
}

fn u32_at(buf: &[u8], pos: usize) -> Option<u32> {
    buf.get(pos..pos.checked_add(4)?).map(|b| u32::from_le_bytes(b.try_into().expect("4 bytes")))
}

/// `name=value` fields, each prefixed with its u32 length.
fn fields(mut header: &[u8]) -> Result<BTreeMap<&str, &[u8]>, Torn> {
    let mut out = BTreeMap::new();
    while !header.is_empty() {
        let len = u32_at(header, 0).ok_or(Torn::Bag("a header field's length is cut off"))? as usize;
        let field = header.get(4..4 + len).ok_or(Torn::Bag("a header field is longer than its header"))?;
        let eq = field.iter().position(|&b| b == b'=').ok_or(Torn::Bag("a header field without `=`"))?;
        let name = std::str::from_utf8(&field[..eq]).map_err(|_| Torn::Bag("a header field name is not UTF-8"))?;
        out.insert(name, &field[eq + 1..]);
        header = &header[4 + len..];
    }
    Ok(out)
}

/// The record at `pos` and the position after it, or why there is none.
fn record(buf: &[u8], pos: usize) -> Result<(Record<'_>, usize), Torn> {
    let hlen = u32_at(buf, pos).ok_or(Torn::Bag("the file ends inside a record's header length"))? as usize;
    let hstart = pos + 4;
    let header = buf.get(hstart..hstart + hlen).ok_or(Torn::Bag("the file ends inside a record header"))?;
    let dlen = u32_at(buf, hstart + hlen).ok_or(Torn::Bag("the file ends inside a record's data length"))? as usize;
    let dstart = hstart + hlen + 4;
    let data = buf.get(dstart..dstart + dlen).ok_or(Torn::Bag("the file ends inside a record's data"))?;
    Ok((Record { fields: fields(header)?, data }, dstart + dlen))
}

fn connection(r: &Record) -> Result<(u32, ChannelInfo), Torn> {
    let id = r.u32("conn")?;
    let topic = r.text("topic")?;
    // The data is itself a connection header: type, md5sum, message_definition…
    let conn = fields(r.data)?;
    let get = |k: &str| conn.get(k).map(|v| String::from_utf8_lossy(v).into_owned());
    Ok((
        id,
        ChannelInfo {
            topic,
            type_name: get("type").unwrap_or_default(),
            encoding: "ros1".into(),
            md5sum: get("md5sum"),
            definition: get("message_definition").unwrap_or_default(),
        },
    ))
}

fn time_nanos(r: &Record) -> Result<u64, Torn> {
    match r.fields.get("time") {
        Some(v) if v.len() == 8 => {
            let secs = u32::from_le_bytes(v[0..4].try_into().expect("4 bytes")) as u64;
            let nsecs = u32::from_le_bytes(v[4..8].try_into().expect("4 bytes")) as u64;
            Ok(secs * 1_000_000_000 + nsecs)
        }
        _ => Err(Torn::Bag("message record without an 8-byte `time` field")),
    }
}

fn decompress(r: &Record, file_len: usize) -> Result<Vec<u8>, Torn> {
    let size = r.u32("size")? as usize;
    let limit = super::decompressed_limit(file_len);
    if size > limit {
        return Err(Torn::BagChunkLimit { size, limit, file_len });
    }
    let compression = r.text("compression")?;
    // Grown as data arrives, not reserved from a header that may lie.
    let mut out = Vec::with_capacity(size.min(r.data.len().saturating_mul(16)));
    match compression.as_str() {
        "none" => out.extend_from_slice(r.data),
        "bz2" => {
            bzip2::read::BzDecoder::new(r.data)
                .take(size as u64 + 1)
                .read_to_end(&mut out)
                .map_err(|e| Torn::BagDecompress { codec: "bz2", message: e.to_string() })?;
        }
        "lz4" => {
            lz4_flex::frame::FrameDecoder::new(r.data)
                .take(size as u64 + 1)
                .read_to_end(&mut out)
                .map_err(|e| Torn::BagDecompress { codec: "lz4", message: e.to_string() })?;
        }
        other => return Err(Torn::BagCompression(other.to_string())),
    }
    if out.len() != size {
        return Err(Torn::BagSize { got: out.len(), size });
    }
    Ok(out)
}

/// Why a record could not be used: the file is torn there, or the visitor said stop.
enum Stop {
    Torn(Torn),
    Visit(super::VisitError),
}

pub fn scan(
    bytes: &[u8],
    file: &str,
    visit: &mut dyn FnMut(MessageRef) -> VisitResult,
) -> Result<ScanSummary, ReadError> {
    let mut summary = ScanSummary { format: "bag", ..Default::default() };
    let mut connections: BTreeMap<u32, ChannelInfo> = BTreeMap::new();
    let mut pos = MAGIC.len();
    let mut first = true;
    // Where the index section starts (0: the bag was never closed), and whether a
    // record of it was read: a closed, complete bag has both.
    let mut index_pos = 0u64;
    let mut index_seen = false;
    let visit_err = |e: super::VisitError| ReadError::Visit { file: file.into(), message: e.to_string() };
    while pos < bytes.len() {
        let (r, next) = match record(bytes, pos).and_then(|(r, n)| r.op().map(|op| (r, n, op))) {
            Ok((r, n, _)) => (r, n),
            Err(error) => {
                summary.truncated = Some(Truncation {
                    error: error.to_string(),
                    bytes_used: pos as u64,
                    bytes_total: bytes.len() as u64,
                });
                break;
            }
        };
        let op = r.op().expect("checked");
        if first && op != OP_BAG_HEADER {
            return Err(ReadError::Invalid {
                file: file.into(),
                message: "the first record is not a bag header".into(),
            });
        }
        if first {
            index_pos = match r.fields.get("index_pos") {
                Some(v) if v.len() == 8 => u64::from_le_bytes((*v).try_into().expect("8 bytes")),
                _ => 0,
            };
        }
        first = false;
        if index_pos > 0 && pos as u64 >= index_pos {
            index_seen = true;
        }
        let step: Result<(), Stop> = (|| {
            match op {
                OP_CHUNK => {
                    let chunk = decompress(&r, bytes.len()).map_err(Stop::Torn)?;
                    // Parse the whole chunk before visiting any of it, so a torn chunk
                    // contributes nothing rather than half its messages.
                    let mut inner = Vec::new();
                    let mut p = 0;
                    while p < chunk.len() {
                        let (rec, n) = record(&chunk, p).map_err(Stop::Torn)?;
                        let op = rec.op().map_err(Stop::Torn)?;
                        inner.push((op, rec));
                        p = n;
                    }
                    for (op, rec) in inner {
                        match op {
                            OP_CONNECTION => {
                                let (id, info) = connection(&rec).map_err(Stop::Torn)?;
                                connections.insert(id, info);
                            }
                            OP_MESSAGE => {
                                let conn = rec.u32("conn").map_err(Stop::Torn)?;
                                let channel = connections.get(&conn).ok_or(Stop::Torn(Torn::Undeclared(conn)))?;
                                let log_time = time_nanos(&rec).map_err(Stop::Torn)?;
                                visit(MessageRef { channel, log_time, data: rec.data }).map_err(Stop::Visit)?;
                                summary.messages += 1;
                            }
                            _ => {}
                        }
                    }
                }
                OP_CONNECTION => {
                    let (id, info) = connection(&r).map_err(Stop::Torn)?;
                    connections.entry(id).or_insert(info);
                }
                _ => {}
            }
            Ok(())
        })();
        match step {
            Ok(()) => pos = next,
            // A visitor's own error ends the scan as an error, not as a torn file.
            Err(Stop::Visit(e)) => return Err(visit_err(e)),
            Err(Stop::Torn(error)) => {
                summary.truncated = Some(Truncation {
                    error: error.to_string(),
                    bytes_used: pos as u64,
                    bytes_total: bytes.len() as u64,
                });
                break;
            }
        }
    }
    if summary.truncated.is_none() {
        let error = if first {
            Some("no bag header after the magic line")
        } else if index_pos == 0 {
            Some("the bag was never closed (no index): the recording was interrupted")
        } else if !index_seen {
            Some("the file ends before its index section")
        } else {
            None
        };
        summary.truncated = error.map(|e| Truncation {
            error: e.into(),
            bytes_used: bytes.len() as u64,
            bytes_total: bytes.len() as u64,
        });
    }
    Ok(summary)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A minimal writer for tests: the records rosbag writes, uncompressed or bz2/lz4.
    pub(crate) struct BagWriter {
        pub buf: Vec<u8>,
        chunk: Vec<u8>,
        compression: &'static str,
    }

    fn put_record(out: &mut Vec<u8>, fields: &[(&str, &[u8])], data: &[u8]) {
        let mut header = Vec::new();
        for (k, v) in fields {
            header.extend_from_slice(&((k.len() + 1 + v.len()) as u32).to_le_bytes());
            header.extend_from_slice(k.as_bytes());
            header.push(b'=');
            header.extend_from_slice(v);
        }
        out.extend_from_slice(&(header.len() as u32).to_le_bytes());
        out.extend_from_slice(&header);
        out.extend_from_slice(&(data.len() as u32).to_le_bytes());
        out.extend_from_slice(data);
    }

    impl BagWriter {
        pub fn new(compression: &'static str) -> Self {
            let mut buf = MAGIC.to_vec();
            put_record(
                &mut buf,
                &[("op", &[OP_BAG_HEADER]), ("index_pos", &0u64.to_le_bytes()), ("conn_count", &0u32.to_le_bytes())],
                &[b' '; 16],
            );
            BagWriter { buf, chunk: Vec::new(), compression }
        }

        pub fn connection(&mut self, id: u32, topic: &str, type_name: &str, md5: &str, definition: &str) {
            let mut data = Vec::new();
            put_record_fields(
                &mut data,
                &[
                    ("topic", topic.as_bytes()),
                    ("type", type_name.as_bytes()),
                    ("md5sum", md5.as_bytes()),
                    ("message_definition", definition.as_bytes()),
                ],
            );
            put_record(
                &mut self.chunk,
                &[("op", &[OP_CONNECTION]), ("conn", &id.to_le_bytes()), ("topic", topic.as_bytes())],
                &data,
            );
        }

        pub fn message(&mut self, conn: u32, nanos: u64, data: &[u8]) {
            let mut time = Vec::new();
            time.extend_from_slice(&((nanos / 1_000_000_000) as u32).to_le_bytes());
            time.extend_from_slice(&((nanos % 1_000_000_000) as u32).to_le_bytes());
            put_record(&mut self.chunk, &[("op", &[OP_MESSAGE]), ("conn", &conn.to_le_bytes()), ("time", &time)], data);
        }

        pub fn close_chunk(&mut self) {
            let raw = std::mem::take(&mut self.chunk);
            let data = match self.compression {
                "none" => raw.clone(),
                "bz2" => {
                    let mut e = bzip2::write::BzEncoder::new(Vec::new(), bzip2::Compression::default());
                    std::io::Write::write_all(&mut e, &raw).unwrap();
                    e.finish().unwrap()
                }
                "lz4" => {
                    let mut e = lz4_flex::frame::FrameEncoder::new(Vec::new());
                    std::io::Write::write_all(&mut e, &raw).unwrap();
                    e.finish().unwrap()
                }
                _ => unreachable!(),
            };
            put_record(
                &mut self.buf,
                &[
                    ("op", &[OP_CHUNK]),
                    ("compression", self.compression.as_bytes()),
                    ("size", &(raw.len() as u32).to_le_bytes()),
                ],
                &data,
            );
        }
    }

    impl BagWriter {
        /// Close the bag as rosbag does: the index section (here one connection record)
        /// after the chunks, its position patched into the bag header.
        pub fn finish(mut self, conn: u32, topic: &str) -> Vec<u8> {
            let index_pos = self.buf.len() as u64;
            let mut data = Vec::new();
            put_record_fields(&mut data, &[("topic", topic.as_bytes())]);
            put_record(
                &mut self.buf,
                &[("op", &[OP_CONNECTION]), ("conn", &conn.to_le_bytes()), ("topic", topic.as_bytes())],
                &data,
            );
            let at = self.buf.windows(10).position(|w| w == b"index_pos=").expect("header field") + 10;
            self.buf[at..at + 8].copy_from_slice(&index_pos.to_le_bytes());
            self.buf
        }
    }

    fn put_record_fields(out: &mut Vec<u8>, fields: &[(&str, &[u8])]) {
        for (k, v) in fields {
            out.extend_from_slice(&((k.len() + 1 + v.len()) as u32).to_le_bytes());
            out.extend_from_slice(k.as_bytes());
            out.push(b'=');
            out.extend_from_slice(v);
        }
    }

    fn sample(compression: &'static str) -> Vec<u8> {
        let mut w = BagWriter::new(compression);
        w.connection(0, "/a", "std_msgs/String", "992ce8a1687cec8c8bd883ec73ca41d1", "string data");
        w.message(0, 1_500_000_000, b"\x02\x00\x00\x00hi");
        w.message(0, 2_000_000_000, b"\x03\x00\x00\x00hey");
        w.close_chunk();
        w.message(0, 3_000_000_000, b"\x00\x00\x00\x00");
        w.close_chunk();
        w.finish(0, "/a")
    }

    type Got = Vec<(String, u64, Vec<u8>)>;

    fn collect(bytes: &[u8]) -> Result<(Got, ScanSummary), ReadError> {
        let mut got = Vec::new();
        let s = super::super::scan(bytes, "t.bag", &mut |m| {
            got.push((m.channel.topic.clone(), m.log_time, m.data.to_vec()));
            Ok(())
        })?;
        Ok((got, s))
    }

    #[test]
    fn reads_every_compression() {
        for c in ["none", "bz2", "lz4"] {
            let (got, s) = collect(&sample(c)).unwrap();
            assert_eq!(s.truncated, None, "{c}");
            assert_eq!(got.len(), 3, "{c}");
            assert_eq!(got[0], ("/a".to_string(), 1_500_000_000, b"\x02\x00\x00\x00hi".to_vec()));
            assert_eq!(got[2].1, 3_000_000_000);
        }
    }

    #[test]
    fn a_torn_bag_keeps_its_complete_chunks() {
        let full = sample("bz2");
        for cut in MAGIC.len()..full.len() {
            let (got, s) = collect(&full[..cut]).unwrap();
            assert!(s.truncated.is_some(), "cut at {cut}");
            assert!([0, 2, 3].contains(&got.len()), "cut at {cut}: {} messages", got.len());
        }
    }

    proptest::proptest! {
        #[test]
        fn garbage_after_the_magic_never_panics(tail in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..400)) {
            let mut b = MAGIC.to_vec();
            b.extend(tail);
            let _ = collect(&b);
        }
    }
}
