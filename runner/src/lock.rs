//! One writer per run directory: a process that writes `OUT` holds an exclusive lock on
//! `OUT/.babble.lock` until it exits (the kernel drops it even on SIGKILL, so no stale
//! lock is ever left). A second `babble run` (or study) on the same `OUT` is refused at
//! once, naming the process that holds it. Taking the lock also clears the temporary
//! files killed writes left behind: nobody else can be writing them.

use std::fs::File;
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

use crate::RunError;

/// The lock file's name in a run directory.
pub const LOCK_FILE: &str = ".babble.lock";

/// Held while a process writes a run directory.
#[derive(Debug)]
pub struct RunLock {
    _file: File,
    pub path: PathBuf,
    /// Temporary files of earlier, killed writes that were removed.
    pub cleaned: Vec<PathBuf>,
}

impl RunLock {
    /// Lock `out` (created when missing) for this process, or say who holds it.
    pub fn acquire(out: &Path) -> Result<RunLock, RunError> {
        let io = |action: &'static str| {
            let path = out.display().to_string();
            move |source| RunError::Io { path, action, source }
        };
        std::fs::create_dir_all(out).map_err(io("create the run directory"))?;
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
                let _ = file.read_to_string(&mut holder);
                return Err(RunError::Busy { out: out.display().to_string(), holder: holder.trim().to_string() });
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(io("lock")(e)),
        }
        let me = format!("pid {} ({})", std::process::id(), std::env::args().collect::<Vec<_>>().join(" "));
        file.set_len(0)
            .and_then(|()| file.rewind())
            .and_then(|()| file.write_all(me.as_bytes()))
            .map_err(io("write its lock file"))?;
        let cleaned = clean_temporaries(out);
        Ok(RunLock { _file: file, path, cleaned })
    }
}

/// Remove `.<name>.tmp-…` files (babble's atomic writes) in `out` and its stage
/// directories: what a write killed before its rename left.
fn clean_temporaries(out: &Path) -> Vec<PathBuf> {
    let is_temp = |p: &Path| {
        p.is_file()
            && p.file_name().is_some_and(|n| {
                let n = n.to_string_lossy();
                n.starts_with('.') && n.contains(".tmp-")
            })
    };
    let mut dirs = vec![out.to_path_buf()];
    dirs.extend(std::fs::read_dir(out).into_iter().flatten().flatten().map(|e| e.path()).filter(|p| p.is_dir()));
    let mut cleaned = Vec::new();
    for dir in dirs {
        for path in std::fs::read_dir(&dir).into_iter().flatten().flatten().map(|e| e.path()) {
            if is_temp(&path) && std::fs::remove_file(&path).is_ok() {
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
        std::fs::create_dir_all(out.join("gmm-fit")).unwrap();
        let temp = out.join("gmm-fit").join(".fits.parquet.tmp-123-0-456");
        std::fs::write(&temp, b"torn").unwrap();
        std::fs::write(out.join("gmm-fit").join("fits.parquet"), b"kept").unwrap();
        let first = RunLock::acquire(&out).unwrap();
        assert_eq!(first.cleaned, vec![temp.clone()]);
        assert!(!temp.exists() && out.join("gmm-fit/fits.parquet").exists());
        let e = RunLock::acquire(&out).unwrap_err().to_string();
        assert!(e.contains("in use by") && e.contains(&format!("pid {}", std::process::id())), "{e}");
        drop(first);
        RunLock::acquire(&out).unwrap();
    }
}
