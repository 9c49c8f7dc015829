//! # babble-files: reads with a ceiling
//!
//! Every file babble reads is read through here, with a limit that suits what it is
//! (a pipeline file is small, an arm log may be gigabytes). The limit is checked before
//! the first byte is read, and [`read`] checks it again while reading, so a file that
//! grows, a pipe, or a device that never ends (`/dev/zero`) cannot make babble read
//! forever: anything that is not a regular file is refused at once. A streaming reader
//! ([`open`]: Parquet, hashing) reads a file that was within its limit when opened. Text that goes into an error message
//! (a TOML parser echoes the offending line) is cut to a readable length with [`cut`].

use std::io::Read;
use std::path::Path;

/// A pipeline file, a preset, a statistics file, `--set` values' files: hand-written TOML.
pub const TEXT_LIMIT: u64 = 1 << 20;
/// JSON records babble writes itself: stage records, manifests, study plans, reports.
pub const RECORD_LIMIT: u64 = 64 << 20;
/// An arm log or a recording to ingest (a two-hour recording is a few hundred MB).
pub const LOG_LIMIT: u64 = 16 << 30;
/// The longest error text babble prints for one problem.
pub const MESSAGE_LIMIT: usize = 8 << 10;
/// The longest line of quoted input in an error message.
pub const LINE_LIMIT: usize = 240;

/// Why a file was not read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error("{path}: cannot {action}: {source}")]
    Io {
        path: String,
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: is {kind}, not a regular file; give the path of a {what}")]
    NotAFile { path: String, kind: &'static str, what: &'static str },
    #[error("{path}: {size} bytes is larger than a {what} may be ({limit} bytes); give the right file")]
    TooLarge { path: String, size: u64, limit: u64, what: &'static str },
    #[error("{path}: not UTF-8 text (byte {at}); a {what} is text")]
    NotText { path: String, at: usize, what: &'static str },
}

/// `path` opened for reading once it is known to be a regular file of at most `limit`
/// bytes (a `what`, as errors name it). Checked before opening: opening a pipe nobody
/// writes would block. For readers that stream (Parquet, hashing); [`read`] reads whole.
pub fn open(path: &Path, limit: u64, what: &'static str) -> Result<(std::fs::File, u64), ReadError> {
    let shown = path.display().to_string();
    let io = |action: &'static str| {
        let path = shown.clone();
        move |source| ReadError::Io { path, action, source }
    };
    let meta = std::fs::metadata(path).map_err(io("open"))?;
    let kind = meta.file_type();
    if !kind.is_file() {
        let kind = if kind.is_dir() {
            "a directory"
        } else if is_fifo(&kind) {
            "a pipe"
        } else {
            "a device or special file"
        };
        return Err(ReadError::NotAFile { path: shown, kind, what });
    }
    if meta.len() > limit {
        return Err(ReadError::TooLarge { path: shown, size: meta.len(), limit, what });
    }
    let file = std::fs::File::open(path).map_err(io("open"))?;
    Ok((file, meta.len()))
}

/// The bytes of `path`, a `what` (as errors name it) of at most `limit` bytes.
pub fn read(path: &Path, limit: u64, what: &'static str) -> Result<Vec<u8>, ReadError> {
    let (file, len) = open(path, limit, what)?;
    let mut bytes = Vec::with_capacity(len as usize);
    file.take(limit + 1).read_to_end(&mut bytes).map_err(|source| ReadError::Io {
        path: path.display().to_string(),
        action: "read",
        source,
    })?;
    // It grew while being read.
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge { path: path.display().to_string(), size: bytes.len() as u64, limit, what });
    }
    Ok(bytes)
}

/// [`read`] as UTF-8 text.
pub fn read_text(path: &Path, limit: u64, what: &'static str) -> Result<String, ReadError> {
    let bytes = read(path, limit, what)?;
    String::from_utf8(bytes).map_err(|e| ReadError::NotText {
        path: path.display().to_string(),
        at: e.utf8_error().valid_up_to(),
        what,
    })
}

#[cfg(unix)]
fn is_fifo(kind: &std::fs::FileType) -> bool {
    use std::os::unix::fs::FileTypeExt;
    kind.is_fifo() || kind.is_socket()
}

#[cfg(not(unix))]
fn is_fifo(_: &std::fs::FileType) -> bool {
    false
}

/// `message` made readable: each line cut to [`LINE_LIMIT`] characters and the whole to
/// [`MESSAGE_LIMIT`] bytes, each cut said (`…[N more characters]`). A parser that echoes
/// a 50 MB line then gives an error of a few hundred bytes.
pub fn cut(message: &str) -> String {
    let mut out = String::new();
    for (k, line) in message.split('\n').enumerate() {
        if k > 0 {
            out.push('\n');
        }
        let chars = line.chars().count();
        if chars > LINE_LIMIT {
            out.extend(line.chars().take(LINE_LIMIT));
            out.push_str(&format!("…[{} more characters]", chars - LINE_LIMIT));
        } else {
            out.push_str(line);
        }
        if out.len() > MESSAGE_LIMIT {
            let mut end = MESSAGE_LIMIT;
            while !out.is_char_boundary(end) {
                end -= 1;
            }
            let rest = message.len().saturating_sub(end);
            out.truncate(end);
            out.push_str(&format!("…[about {rest} more bytes]"));
            break;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn endless_and_special_files_end_at_once_with_an_error() {
        let started = std::time::Instant::now();
        for p in ["/dev/zero", "/dev/urandom", "/dev/null"] {
            if Path::new(p).exists() {
                let e = read(Path::new(p), TEXT_LIMIT, "pipeline file").unwrap_err().to_string();
                assert!(e.contains("not a regular file"), "{p}: {e}");
            }
        }
        let dir = tempfile::tempdir().unwrap();
        let e = read(dir.path(), TEXT_LIMIT, "pipeline file").unwrap_err().to_string();
        assert!(e.contains("a directory"), "{e}");
        let fifo = dir.path().join("fifo");
        // A pipe nobody writes: opening it would block, so it is never opened.
        if std::process::Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success()) {
            let e = read(&fifo, TEXT_LIMIT, "pipeline file").unwrap_err().to_string();
            assert!(e.contains("a pipe"), "{e}");
        }
        assert!(started.elapsed() < std::time::Duration::from_secs(1));
    }

    #[test]
    fn a_file_over_its_limit_is_refused_before_it_is_read() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("big.toml");
        std::fs::write(&p, vec![b'a'; 2000]).unwrap();
        let e = read(&p, 1000, "pipeline file").unwrap_err().to_string();
        assert!(e.contains("2000 bytes") && e.contains("1000 bytes"), "{e}");
        assert_eq!(read(&p, 2000, "pipeline file").unwrap().len(), 2000);
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert!(read_text(&p, 10, "pipeline file").unwrap_err().to_string().contains("not UTF-8"));
    }

    #[test]
    fn a_fifty_megabyte_line_is_cut_to_a_short_message() {
        let line = "x".repeat(50 << 20);
        let message = format!("TOML parse error at line 1, column 3\n  |\n1 | {line}\n  |   ^\nexpected `=`");
        let short = cut(&message);
        assert!(short.len() < MESSAGE_LIMIT + 200, "{}", short.len());
        assert!(short.contains("more characters]") && short.contains("expected `=`"), "{short}");
    }

    proptest! {
        /// Over any input, huge, binary or many-lined: the cut is short, keeps short
        /// lines whole, and is valid text.
        #[test]
        fn cut_is_bounded_for_any_text(bytes in proptest::collection::vec(any::<u8>(), 0..20_000), lines in 0usize..400) {
            let text = String::from_utf8_lossy(&bytes).into_owned() + &"short line\n".repeat(lines);
            let short = cut(&text);
            prop_assert!(short.len() <= MESSAGE_LIMIT + 64);
            if text.len() <= MESSAGE_LIMIT && text.split('\n').all(|l| l.chars().count() <= LINE_LIMIT) {
                prop_assert_eq!(short, text);
            }
        }

        /// Any file within its limit reads back whole; any beyond it is refused.
        #[test]
        fn read_takes_exactly_what_fits(len in 0usize..5000, limit in 0u64..5000) {
            let dir = tempfile::tempdir().unwrap();
            let p = dir.path().join("f");
            std::fs::write(&p, vec![7u8; len]).unwrap();
            match read(&p, limit, "file") {
                Ok(b) => prop_assert!(b.len() == len && len as u64 <= limit),
                Err(ReadError::TooLarge { .. }) => prop_assert!(len as u64 > limit),
                Err(e) => prop_assert!(false, "{e}"),
            }
        }
    }
}
