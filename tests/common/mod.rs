//! Helpers shared by the end-to-end tests: run the real `babble` binary.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// A test's figures for the docs, as the benchmarks leave theirs (BABBLE_RESULTS).
#[path = "../../benches/results.rs"]
pub mod results;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub struct Out {
    pub ok: bool,
    pub stdout: String,
    pub stderr: String,
}

pub fn babble(args: &[&str]) -> Out {
    let out = Command::new(env!("CARGO_BIN_EXE_babble")).current_dir(root()).args(args).output().expect("run babble");
    Out {
        ok: out.status.success(),
        stdout: String::from_utf8_lossy(&out.stdout).into(),
        stderr: String::from_utf8_lossy(&out.stderr).into(),
    }
}

/// The stages after learning at their smallest that still run every one of them on one
/// continuing arm: a few goals, trials and draws (and a short repeatability).
pub const TINY_LATER_STAGES: [&str; 12] = [
    "--set",
    "cma-babbling.n_goals=3",
    "--set",
    "cma-babbling.trials=2",
    "--set",
    "cma-babbling.max_trial_robot_s=60",
    "--set",
    "gmm-fit.components_max=2",
    "--set",
    "gmm-fit.draws=20",
    "--set",
    "repeatability.postures=4",
];

/// `pipelines/paper.toml` at its smallest that still runs every live stage on one
/// continuing arm (about a second): a few postures, samples, goals, trials and draws.
pub fn tiny_paper() -> Vec<&'static str> {
    let learning = [
        "--set",
        "goal-space.n_postures=300",
        "--set",
        "goal-babbling.samples=1500",
        "--set",
        "goal-babbling.eval_every=750",
    ];
    [learning.as_slice(), TINY_LATER_STAGES.as_slice()].concat()
}

/// `babble run PIPELINE --out OUT --json EXTRA…` and its report.
pub fn run_json(pipeline: &str, out: &Path, extra: &[&str]) -> serde_json::Value {
    let out_s = out.display().to_string();
    let mut args = vec!["run", pipeline, "--out", &out_s, "--json"];
    args.extend_from_slice(extra);
    let o = babble(&args);
    assert!(o.ok, "babble {args:?} failed:\n{}", o.stderr);
    serde_json::from_str(&o.stdout).unwrap_or_else(|e| panic!("not JSON ({e}): {}", o.stdout))
}

/// The outcome of instance `name` in a run report.
pub fn stage<'a>(report: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    report["stages"]
        .as_array()
        .and_then(|s| s.iter().find(|s| s["stage"] == name))
        .unwrap_or_else(|| panic!("no stage `{name}` in {report}"))
}

/// The status of instance `name` in a run report.
pub fn status(report: &serde_json::Value, name: &str) -> String {
    stage(report, name)["status"].as_str().unwrap().to_string()
}

pub fn statuses(report: &serde_json::Value) -> Vec<(String, String)> {
    report["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| (s["stage"].as_str().unwrap().to_string(), s["status"].as_str().unwrap().to_string()))
        .collect()
}

/// Every Parquet file under `dir` with its SHA-256, by relative path.
pub fn table_hashes(dir: &Path) -> std::collections::BTreeMap<String, String> {
    let mut out = std::collections::BTreeMap::new();
    for stage in std::fs::read_dir(dir).unwrap().flatten() {
        if !stage.path().is_dir() {
            continue;
        }
        for f in std::fs::read_dir(stage.path()).unwrap().flatten() {
            let p = f.path();
            if p.extension().is_some_and(|e| e == "parquet") {
                let rel = p.strip_prefix(dir).unwrap().display().to_string();
                out.insert(rel, babble_schemas::file_hash(&p).unwrap());
            }
        }
    }
    out
}

/// The Python with the peers installed: $BABBLE_PYTHON, else the venv `tests/run`
/// makes ($BABBLE_VENV, default ~/.cache/babble/venv).
pub fn peer_python() -> PathBuf {
    if let Some(p) = std::env::var_os("BABBLE_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = std::env::var_os("BABBLE_VENV").map(PathBuf::from).unwrap_or_else(|| {
        let cache = std::env::var_os("XDG_CACHE_HOME")
            .map(PathBuf::from)
            .unwrap_or_else(|| PathBuf::from(std::env::var_os("HOME").unwrap_or_default()).join(".cache"));
        cache.join("babble/venv")
    });
    let python = venv.join("bin/python");
    assert!(
        python.exists(),
        "no Python peers at {}: run `tests/run` (it creates the venv with the peers) or set BABBLE_PYTHON",
        python.display()
    );
    python
}

/// A run directory copied whole (tables, records, logs), to damage one copy.
pub fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let target = to.join(e.file_name());
        if e.path().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}
