//! Issue 41: one owner for the run directory. Every file of a run directory is named
//! and written through babble-rundir alone, and one trust rule (`RunDir::trust` /
//! `RunDir::check_run`) decides what may be trusted: no other crate names a run
//! directory's files or keeps a trust check of its own.

use crate::common;

use std::path::{Path, PathBuf};

/// Non-test Rust source of the workspace outside `rundir/` (test modules cut off at
/// their `#[cfg(test)]`).
fn library_sources() -> Vec<(PathBuf, String)> {
    let root = common::root();
    let mut out = Vec::new();
    let mut stack = vec![root.clone()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap().flatten() {
            let p = e.path();
            let rel = p.strip_prefix(&root).unwrap().to_string_lossy().into_owned();
            if ["target", ".git", "tests", "benches", "fuzz", "rundir", "datasets", "docs"].contains(&rel.as_str()) {
                continue;
            }
            if p.is_dir() {
                stack.push(p);
            } else if rel.ends_with(".rs") && !rel.ends_with("/tests.rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                let code = text.split("#[cfg(test)]").next().unwrap_or_default().to_string();
                out.push((p, code));
            }
        }
    }
    out
}

#[test]
fn only_babble_rundir_names_a_run_directorys_files_and_judges_them() {
    let names =
        ["stage.json", "manifest.json", "dropped.json", "study-run.json", "report.json", "report.md", "arm_state.json"];
    let judges = ["fn consistent(", "fn check_run(", "struct Store", "fn own_files_hold(", "fn stale_input("];
    let mut found = Vec::new();
    for (path, code) in library_sources() {
        let shown = path.strip_prefix(common::root()).unwrap_or(Path::new("?")).display().to_string();
        for n in names.iter().chain(&judges) {
            if code.contains(n) {
                found.push(format!("{shown}: {n}"));
            }
        }
    }
    assert!(found.is_empty(), "outside babble-rundir:\n{}", found.join("\n"));
}
