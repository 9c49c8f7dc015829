//! Reading recordings: MCAP (ours, or any `ros1`-encoded one) and ROS 1 bags (format
//! 2.0, chunks uncompressed, bz2 or lz4), through one visitor over messages. A file
//! that ends early or turns to garbage is read up to its last complete message and
//! the loss is reported, because a log torn by a crash is still the experiment's data.

pub mod bag;
pub mod mcap;

use std::collections::BTreeMap;
use std::path::Path;

use thiserror::Error;

#[derive(Debug, Error)]
pub enum ReadError {
    #[error("{file}: cannot read: {message}")]
    Io { file: String, message: String },
    #[error("{file}: not an MCAP file or a ROS 1 bag (format 2.0); it starts with {start:?}")]
    Format { file: String, start: String },
    #[error("{file}: {message}")]
    Invalid { file: String, message: String },
    #[error("{file}: {message}")]
    Visit { file: String, message: String },
}

/// A topic as the recording declares it.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelInfo {
    pub topic: String,
    /// Message type, e.g. `arl_hw_msgs/MusculatureState`.
    pub type_name: String,
    /// `ros1` for ROS 1 serialisation.
    pub encoding: String,
    /// The md5sum the recorder stored, when it stored one.
    pub md5sum: Option<String>,
    /// Full message definition (ros1msg / rosbag `message_definition`).
    pub definition: String,
}

/// One message, borrowed from the reader.
pub struct MessageRef<'a> {
    pub channel: &'a ChannelInfo,
    /// Receive (log) time in nanoseconds.
    pub log_time: u64,
    pub data: &'a [u8],
}

/// How a file that did not end cleanly was read.
#[derive(Debug, Clone, PartialEq)]
pub struct Truncation {
    /// Why reading stopped.
    pub error: String,
    /// Bytes of the file in records read completely.
    pub bytes_used: u64,
    pub bytes_total: u64,
}

/// What a scan found besides the messages.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScanSummary {
    pub format: &'static str,
    pub messages: u64,
    /// Named metadata records (MCAP only).
    pub metadata: Vec<(String, BTreeMap<String, String>)>,
    /// Set when the file was torn or corrupt past some point: everything before it was read.
    pub truncated: Option<Truncation>,
}

impl ScanSummary {
    /// A one-line account of what was recovered from a torn file.
    pub fn recovery_note(&self, file: &str) -> Option<String> {
        self.truncated.as_ref().map(|t| {
            format!(
                "{file}: the file is incomplete ({}); recovered {} messages from the first {} of {} bytes ({:.1} %)",
                t.error,
                self.messages,
                t.bytes_used,
                t.bytes_total,
                100.0 * t.bytes_used as f64 / t.bytes_total.max(1) as f64
            )
        })
    }
}

/// Largest decompressed chunk (or MCAP record) a reader accepts from a file of
/// `file_len` bytes: 256 times the file (chunks compress a few hundredfold at most),
/// at least 16 MB, at most 256 MB (rosbag writes 768 KiB chunks, MCAP writers about 1 MB).
/// A header claiming more is refused before anything is reserved for it.
pub fn decompressed_limit(file_len: usize) -> usize {
    file_len.saturating_mul(256).clamp(16 << 20, 256 << 20)
}

/// Why a log stops being readable at some record: the file is torn or corrupt there,
/// and what came before it is all that is read (kept in [`Truncation::error`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Torn {
    #[error("near byte {at}: {source}")]
    Near { at: usize, source: Box<Torn> },
    #[error("the {record} record's {what} claims {n} bytes, but only {left} of its {len} remain")]
    FieldClaims { record: &'static str, what: String, n: usize, left: usize, len: usize },
    #[error("the {record} record's {what} is not UTF-8")]
    NotUtf8 { record: &'static str, what: String },
    #[error(
        "the Chunk record's uncompressed size claims {size} bytes, which exceeds limit ({limit} bytes for a record \
         of a file this size)"
    )]
    ChunkLimit { size: u64, limit: usize },
    /// The decompressor's own words.
    #[error("Error during decompression: `{0}`")]
    Decompress(String),
    #[error("Unsupported compression format `{0}`")]
    Compression(String),
    #[error("the Chunk record claims {size} uncompressed bytes, but its records are {got}")]
    ChunkSize { size: u64, got: usize },
    #[error("Chunk CRC failed (expected {expected:08X}, got {got:08X})")]
    Crc { expected: u32, got: u32 },
    #[error("Chunk ended in the middle of a record")]
    RecordCut,
    #[error("a record in the chunk claims {len} bytes, but only {left} of the chunk remain")]
    RecordClaims { len: u64, left: usize },
    #[error("the chunk was not decompressed")]
    NotDecompressed,
    #[error("the chunk could not be decompressed")]
    DecompressorGone,
    /// The mcap crate's linear reader's own error.
    #[error("{0}")]
    Mcap(String),
    #[error("no data-end record: the writer never finished")]
    NoDataEnd,
    /// A bag whose framing is broken, in so many words.
    #[error("{0}")]
    Bag(&'static str),
    #[error("record without a 4-byte `{0}` field")]
    BagU32(String),
    #[error("record without a `{0}` field")]
    BagField(String),
    #[error("chunk claims {size} uncompressed bytes, more than the {limit} accepted from a {file_len}-byte bag")]
    BagChunkLimit { size: usize, limit: usize, file_len: usize },
    #[error("{codec} chunk does not decompress: {message}")]
    BagDecompress { codec: &'static str, message: String },
    #[error("chunk compression `{0}` is not one of none, bz2, lz4")]
    BagCompression(String),
    #[error("chunk decompressed to {got} bytes, its header says {size}")]
    BagSize { got: usize, size: usize },
    #[error("a message on connection {0}, which is never declared")]
    Undeclared(u32),
}

impl Torn {
    /// This, found near byte `at` of the file.
    pub fn near(self, at: usize) -> Torn {
        Torn::Near { at, source: Box::new(self) }
    }
}

/// What a visitor returns to stop the scan with an error.
pub type VisitResult = Result<(), VisitError>;

/// Why a visitor stopped a scan: a message it cannot use.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VisitError {
    /// A topic of babble's arm log with another type: not a babble arm log.
    #[error("topic {topic} has schema `{found}`, expected `{expected}`; this is not a babble arm log")]
    NotArmLog { topic: String, found: String, expected: String },
    /// A topic ingest reads with another type than it reads there.
    #[error(
        "topic {topic} carries `{found}`, but ingest reads `{expected}` there; name the right topic with the \
         --*-topic options"
    )]
    WrongType { topic: String, found: String, expected: String },
    #[error("topic {topic} at {log_time} ns: {source}")]
    Decode { topic: String, log_time: u64, source: crate::decode::DecodeError },
    /// A rebase event without the pressures it re-based on.
    #[error("event {event} at {log_time} ns: no `reported` pressures")]
    NoReported { event: &'static str, log_time: u64 },
}

impl VisitError {
    /// A message of `m` that does not decode.
    pub fn decode<'a>(m: &'a MessageRef<'a>) -> impl Fn(crate::decode::DecodeError) -> VisitError + 'a {
        move |source| VisitError::Decode { topic: m.channel.topic.clone(), log_time: m.log_time, source }
    }
}

/// Scan `bytes` (an MCAP file or a bag, told apart by their magic) and call `visit` for
/// every message in file order.
pub fn scan(
    bytes: &[u8],
    file: &str,
    visit: &mut dyn FnMut(MessageRef) -> VisitResult,
) -> Result<ScanSummary, ReadError> {
    if bytes.starts_with(::mcap::MAGIC) {
        mcap::scan(bytes, file, visit)
    } else if bytes.starts_with(bag::MAGIC) {
        bag::scan(bytes, file, visit)
    } else {
        let start: String =
            bytes.iter().take(16).map(|&b| if b.is_ascii_graphic() { b as char } else { '.' }).collect();
        Err(ReadError::Format { file: file.into(), start })
    }
}

/// Read a whole file and [`scan`] it.
pub fn scan_file(path: &Path, visit: &mut dyn FnMut(MessageRef) -> VisitResult) -> Result<ScanSummary, ReadError> {
    let file = path.display().to_string();
    let bytes = babble_files::read(path, babble_files::LOG_LIMIT, "arm log")
        .map_err(|e| ReadError::Io { file: file.clone(), message: e.to_string() })?;
    scan(&bytes, &file, visit)
}
