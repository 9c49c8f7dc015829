//! Whose directory this is, and who writes it now.
//!
//! babble writes only into run directories it created. Creating one leaves a mark
//! (`OUT/.babble-run`); an existing directory without it is babble's only when it is
//! empty, or when an older babble left its lock file there. Anything else is a person's
//! directory and is refused before anything in it is touched.
//!
//! One writer at a time: a process that writes `OUT` holds an exclusive lock on
//! `OUT/.babble.lock` until it exits (the kernel drops it even on SIGKILL, so no stale
//! lock is ever left). A second `babble run` (or study) on the same `OUT` is refused at
//! once, naming the process that holds it. Taking the lock also clears what killed
//! writes left behind: babble's own temporaries (named by `babble_schemas::write_atomic`,
//! [`babble_schemas::is_temp_name`]), in the run directory and in the stage directories
//! the caller names, and nowhere else.

use std::fs::File;
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

/// The lock file's name in a run directory.
pub const LOCK_FILE: &str = ".babble.lock";
/// The mark of a directory babble created (or was told it may write).
pub const MARK_FILE: &str = ".babble-run";

/// Why a run directory cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    #[error(
        "{out} is in use by another babble process ({holder}): two runs must not write one run directory; \
         wait for it to finish, or give another --out"
    )]
    Busy { out: String, holder: String },
    #[error(
        "{out} is not a babble run directory: it already holds {} that babble did not write, and babble writes \
         only into directories it created, so none of them is touched. Give a new or empty directory, or, \
         to let babble write here anyway (it then overwrites files of its own names, such as manifest.json \
         and <stage>/<table>.parquet), mark it first: `touch {out}/{MARK_FILE}`",
        shown_entries(.entries, *.more)
    )]
    NotOurs { out: String, entries: Vec<String>, more: usize },
    #[error("{out} exists and is not a directory; give a directory for the run")]
    NotADirectory { out: String },
    #[error("{path}: cannot {action}: {source}")]
    Io {
        path: String,
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
}

fn shown_entries(entries: &[String], more: usize) -> String {
    let list = entries.join(", ");
    if more > 0 { format!("{list} and {more} more") } else { list }
}

/// Held while a process writes a run directory.
#[derive(Debug)]
pub struct RunLock {
    _file: File,
    pub path: PathBuf,
    /// Temporary files of earlier, killed writes that were removed.
    pub cleaned: Vec<PathBuf>,
}

impl RunLock {
    /// Claim `out` (created and marked when missing), lock it for this process, and
    /// clear babble's temporaries in it and in its subdirectories `owned` (the stage
    /// directories the caller writes); or say whose it is.
    pub fn acquire(out: &Path, owned: &[&str]) -> Result<RunLock, LockError> {
        let io = |action: &'static str| {
            let path = out.display().to_string();
            move |source| LockError::Io { path, action, source }
        };
        claim(out)?;
        let path = out.join(LOCK_FILE);
        let mut file = File::options()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(io("open its lock file"))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = (&file).take(4096).read_to_string(&mut holder);
                return Err(LockError::Busy { out: out.display().to_string(), holder: holder.trim().to_string() });
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(io("lock")(e)),
        }
        let me = format!("pid {} ({})", std::process::id(), std::env::args().collect::<Vec<_>>().join(" "));
        file.set_len(0)
            .and_then(|()| file.rewind())
            .and_then(|()| file.write_all(me.as_bytes()))
            .map_err(io("write its lock file"))?;
        let mut dirs = vec![out.to_path_buf()];
        dirs.extend(owned.iter().map(|d| out.join(d)));
        let cleaned = clean_temporaries(&dirs);
        Ok(RunLock { _file: file, path, cleaned })
    }
}

/// Make sure `out` is babble's to write: create and mark it, mark it when empty or left
/// by an older babble (its lock file), accept it when marked; refuse anything else.
pub fn claim(out: &Path) -> Result<(), LockError> {
    let shown = out.display().to_string();
    let io = |action: &'static str| {
        let path = shown.clone();
        move |source| LockError::Io { path, action, source }
    };
    match std::fs::symlink_metadata(out) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            std::fs::create_dir_all(out).map_err(io("create the run directory"))?;
        }
        Err(e) => return Err(io("read")(e)),
        Ok(m) if !m.is_dir() && !std::fs::metadata(out).is_ok_and(|m| m.is_dir()) => {
            return Err(LockError::NotADirectory { out: shown });
        }
        Ok(_) => {
            if out.join(MARK_FILE).is_file() {
                return Ok(());
            }
            let mut entries: Vec<String> = std::fs::read_dir(out)
                .map_err(io("list"))?
                .flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect();
            // An older babble marked its run directories only with the lock file.
            let legacy = entries.iter().any(|e| e == LOCK_FILE);
            if !entries.is_empty() && !legacy {
                entries.sort();
                let more = entries.len().saturating_sub(5);
                entries.truncate(5);
                return Err(LockError::NotOurs { out: shown, entries, more });
            }
        }
    }
    let mark = format!("a babble run directory (babble {}); babble writes here\n", env!("CARGO_PKG_VERSION"));
    std::fs::write(out.join(MARK_FILE), mark).map_err(io("mark the run directory"))
}

/// Remove babble's own temporaries (what a write killed before its rename left) directly
/// inside `dirs`; nothing else, and nothing deeper.
fn clean_temporaries(dirs: &[PathBuf]) -> Vec<PathBuf> {
    let mut cleaned = Vec::new();
    for dir in dirs {
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let path = entry.path();
            let ours = entry.file_type().is_ok_and(|t| t.is_file())
                && babble_schemas::is_temp_name(&entry.file_name().to_string_lossy());
            if ours && std::fs::remove_file(&path).is_ok() {
                cleaned.push(path);
            }
        }
    }
    cleaned
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_writer_is_refused_and_a_killed_writes_temporaries_are_cleared() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("run");
        RunLock::acquire(&out, &[]).unwrap();
        std::fs::create_dir_all(out.join("gmm-fit")).unwrap();
        let temp = out.join("gmm-fit").join(".fits.parquet.tmp-123-0-456");
        std::fs::write(&temp, b"torn").unwrap();
        std::fs::write(out.join("gmm-fit").join("fits.parquet"), b"kept").unwrap();
        let first = RunLock::acquire(&out, &["gmm-fit"]).unwrap();
        assert_eq!(first.cleaned, vec![temp.clone()]);
        assert!(!temp.exists() && out.join("gmm-fit/fits.parquet").exists());
        let e = RunLock::acquire(&out, &[]).unwrap_err().to_string();
        assert!(e.contains("in use by") && e.contains(&format!("pid {}", std::process::id())), "{e}");
        drop(first);
        RunLock::acquire(&out, &[]).unwrap();
    }

    /// Issue 41: a person's directory is refused whole; a marked one is written but only
    /// babble's own temporaries go, and only where babble writes.
    #[test]
    fn a_directory_babble_did_not_create_is_refused_and_nothing_of_a_persons_is_removed() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("mine");
        std::fs::create_dir_all(out.join("docs")).unwrap();
        std::fs::create_dir_all(out.join("goal-space")).unwrap();
        let files = [
            (out.join("manifest.json"), &b"my manifest"[..]),
            (out.join("goal-space/goals.parquet"), b"my goals"),
            (out.join(".profile.tmp-1"), b"my profile"),
            (out.join("docs/.thesis.tex.tmp-3"), b"my thesis"),
        ];
        for (p, b) in &files {
            std::fs::write(p, b).unwrap();
        }
        let e = RunLock::acquire(&out, &["goal-space", "docs"]).unwrap_err().to_string();
        assert!(
            e.contains("not a babble run directory") && e.contains("manifest.json") && e.contains(MARK_FILE),
            "{e}"
        );
        for (p, b) in &files {
            assert_eq!(std::fs::read(p).unwrap(), *b, "{} changed", p.display());
        }
        assert!(!out.join(LOCK_FILE).exists() && !out.join(MARK_FILE).exists());
        // Marked by hand: babble may write, and still removes none of these.
        std::fs::write(out.join(MARK_FILE), b"").unwrap();
        let ours = out.join("goal-space/.goals.parquet.tmp-77-1-123");
        std::fs::write(&ours, b"torn").unwrap();
        let lock = RunLock::acquire(&out, &["goal-space"]).unwrap();
        assert_eq!(lock.cleaned, vec![ours]);
        for (p, b) in &files {
            assert_eq!(std::fs::read(p).unwrap(), *b, "{} changed", p.display());
        }
    }

    #[test]
    fn an_empty_or_older_babble_directory_is_claimed_and_a_file_is_not_a_directory() {
        let dir = tempfile::tempdir().unwrap();
        let empty = dir.path().join("empty");
        std::fs::create_dir_all(&empty).unwrap();
        RunLock::acquire(&empty, &[]).unwrap();
        assert!(empty.join(MARK_FILE).is_file());
        let older = dir.path().join("older");
        std::fs::create_dir_all(older.join("goal-space")).unwrap();
        std::fs::write(older.join(LOCK_FILE), b"pid 1").unwrap();
        RunLock::acquire(&older, &[]).unwrap();
        assert!(older.join(MARK_FILE).is_file());
        let file = dir.path().join("file");
        std::fs::write(&file, b"x").unwrap();
        assert!(matches!(RunLock::acquire(&file, &[]), Err(LockError::NotADirectory { .. })));
    }
}
