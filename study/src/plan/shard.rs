//! Shards of a study on a cluster: which runs each takes, and the record that keeps
//! every shard of one study cutting it the same way.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::Plan;
use crate::StudyError;

/// `--shard K/N`: the K-th (1-based) of N slices, runs K, K+N, K+2N, … in plan order,
/// so every shard gets a share of every variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub fn parse(text: &str) -> Result<Shard, StudyError> {
        let bad = |m: &str| StudyError::Request(format!("--shard {text}: {m}"));
        let (k, n) = text.split_once('/').ok_or_else(|| bad("give K/N, e.g. 2/8 (K counts from 1)"))?;
        let k: usize = k.trim().parse().map_err(|_| bad("K is not a whole number"))?;
        let n: usize = n.trim().parse().map_err(|_| bad("N is not a whole number"))?;
        if n == 0 {
            return Err(bad("N must be at least 1"));
        }
        if k == 0 || k > n {
            return Err(bad(&format!(
                "K must be 1..{n} (in a Slurm array, N is the number of shards written in the script and \
                 $SLURM_ARRAY_TASK_ID is K: --array=1-{n}, or --array=K to rerun shard K)"
            )));
        }
        Ok(Shard { k, n })
    }

    pub fn takes(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }

    /// Record, for the first shard of a study, how it is cut and which plan it cuts;
    /// check it for every later one. A shard's runs are its index modulo N, so a shard
    /// with another N, or of another plan, would run runs that belong to other shards
    /// (a rerun with `--array=1` once made the whole study one shard, silently).
    pub fn claim(&self, plan: &Plan, dir: &Path) -> Result<(), StudyError> {
        let path = dir.join(SHARDS_FILE);
        let io = |e: std::io::Error| StudyError::Io { path: path.display().to_string(), message: e.to_string() };
        let mine = Sharding { shards: self.n, plan: plan.hash() };
        let text = serde_json::to_string_pretty(&mine).expect("plain data");
        // Create-if-absent, atomically even on a shared filesystem: write aside, then
        // hard-link into place, which fails when another shard got there first.
        // Unique across nodes too: two shards on two machines may share a pid.
        let host = std::fs::read_to_string("/proc/sys/kernel/hostname").unwrap_or_default();
        let tmp = dir.join(format!(".{SHARDS_FILE}.{}.{}", host.trim(), babble_schemas::temp_suffix()));
        std::fs::write(&tmp, &text).map_err(io)?;
        let linked = std::fs::hard_link(&tmp, &path);
        let _ = std::fs::remove_file(&tmp);
        match linked {
            Ok(()) => return Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
            Err(e) => return Err(io(e)),
        }
        let stored: Sharding = serde_json::from_str(
            &babble_files::read_text(&path, babble_files::RECORD_LIMIT, "shards record")
                .map_err(|e| StudyError::Request(e.to_string()))?,
        )
        .map_err(|e| {
            StudyError::Request(format!("{}: not a record of a study's shards ({e}); remove it", path.display()))
        })?;
        let here = format!("--shard {}/{}", self.k, self.n);
        if stored.plan != mine.plan {
            return Err(StudyError::Request(format!(
                "{here}: {} holds shards of another plan ({}: plan {}, this one {}); every shard of a study runs the \
                 same pipeline, seeds and settings. To grow or change it, remove {} first (the runs the plans share \
                 are kept), or give another --out",
                dir.display(),
                path.display(),
                stored.plan.get(..12).unwrap_or(&stored.plan),
                &mine.plan[..12],
                path.display()
            )));
        }
        if stored.shards != self.n {
            return Err(StudyError::Request(format!(
                "{here}: {} is cut into {} shards ({}), so every shard of it is K/{}: rerun shard K with --shard \
                 K/{} (the Slurm script's N stays, only --array changes), or give another --out",
                dir.display(),
                stored.shards,
                path.display(),
                stored.shards,
                stored.shards
            )));
        }
        Ok(())
    }
}

/// The file in a sharded study's directory that says how it is cut.
pub const SHARDS_FILE: &str = "shards.json";

#[derive(Debug, Serialize, Deserialize)]
struct Sharding {
    shards: usize,
    /// [`Plan::hash`] of the plan the shards cut.
    plan: String,
}
