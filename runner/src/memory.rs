//! How much memory the machine can give a run, so that settings which would need more
//! are refused when the pipeline loads instead of aborting mid-run.

/// Bytes the kernel says can be allocated without swapping (`MemAvailable`), or the
/// cgroup's limit when that is lower; None where neither can be read (not Linux).
pub fn available_bytes() -> Option<f64> {
    let meminfo = std::fs::read_to_string("/proc/meminfo").ok()?;
    let kib: f64 = meminfo
        .lines()
        .find_map(|l| l.strip_prefix("MemAvailable:"))?
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()?;
    let mut bytes = kib * 1024.0;
    // A container's limit (cgroup v2), when one is set.
    if let Ok(max) = std::fs::read_to_string("/sys/fs/cgroup/memory.max")
        && let Ok(limit) = max.trim().parse::<f64>()
    {
        let used = std::fs::read_to_string("/sys/fs/cgroup/memory.current")
            .ok()
            .and_then(|u| u.trim().parse::<f64>().ok())
            .unwrap_or(0.0);
        bytes = bytes.min((limit - used).max(0.0));
    }
    Some(bytes)
}

/// `12.3 GB`, `456 MB`, `2.0e6 TB`.
pub fn describe(bytes: f64) -> String {
    match bytes {
        b if b >= 1e15 => format!("{:.1e} TB", b / 1e12),
        b if b >= 1e12 => format!("{:.1} TB", b / 1e12),
        b if b >= 1e9 => format!("{:.1} GB", b / 1e9),
        b => format!("{:.0} MB", b / 1e6),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn this_machine_reports_its_memory_and_sizes_read_well() {
        let bytes = available_bytes().expect("Linux reports MemAvailable");
        assert!(bytes > 1e8 && bytes < 1e14, "{bytes}");
        assert_eq!(describe(24e12), "24.0 TB");
        assert_eq!(describe(3.5e9), "3.5 GB");
        assert_eq!(describe(4.56e8), "456 MB");
        assert_eq!(describe(7e17), "7.0e5 TB");
    }
}
