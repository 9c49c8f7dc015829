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

/// What a visitor returns to stop the scan with an error.
pub type VisitResult = Result<(), String>;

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
    let bytes = std::fs::read(path).map_err(|e| ReadError::Io { file: file.clone(), message: e.to_string() })?;
    scan(&bytes, &file, visit)
}
