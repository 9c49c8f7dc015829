//! Issue 25: operator errors and process faults off the arm. An edited record is not
//! trusted (by the cache, the report or the figures); nor is a result downstream of a
//! rerun that was killed; two processes cannot write one run directory; what a killed
//! write left is cleared; a killed study takes its runs with it.

use crate::common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{babble, copy_dir, root, run_json, status, table_hashes, tiny_paper};

fn tiny_run(out: &Path) -> serde_json::Value {
    run_json("pipelines/paper.toml", out, &tiny_paper())
}

#[test]
fn an_edited_record_is_trusted_by_neither_the_cache_nor_the_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    tiny_run(&out);
    assert!(babble(&["report", out.to_str().unwrap()]).ok);

    // One digit of a headline number edited by hand (4.74 cm → 0.74 cm, say).
    let path = out.join("outlier-cut/stage.json");
    let mut record: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let mean = &mut record["summary"]["xs_feedback"]["mean_m"];
    *mean = serde_json::json!(mean.as_f64().unwrap() - 0.04);
    std::fs::write(&path, serde_json::to_string_pretty(&record).unwrap()).unwrap();

    for command in ["report", "figures"] {
        let o = babble(&[command, out.to_str().unwrap()]);
        assert!(!o.ok, "babble {command} trusted an edited record");
        assert!(o.stderr.contains("outlier-cut") && o.stderr.contains("changed after"), "{}", o.stderr);
    }
    // The rerun does not take the edited stage for finished: it runs it again, and the
    // stages after it, whose inputs come out the same, stay cached.
    let report = tiny_run(&out);
    assert_eq!(status(&report, "outlier-cut"), "ran");
    assert_eq!(status(&report, "cma-babbling"), "cached");
    assert!(babble(&["report", out.to_str().unwrap()]).ok);
}

#[test]
fn after_a_killed_rerun_neither_report_nor_figures_show_the_previous_result() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    tiny_run(&out);
    // What `--from gmm-fit` killed mid-way leaves: before rerunning a stage the runner
    // removes its record (so it cannot pass for finished) and the killed process wrote
    // one new table; gmm-evaluate's record and tables are the previous fit's.
    std::fs::remove_file(out.join("gmm-fit/stage.json")).unwrap();
    std::fs::write(out.join("gmm-fit/.fits.parquet.tmp-999999-0-1"), b"half a table").unwrap();
    for command in ["report", "figures"] {
        let o = babble(&[command, out.to_str().unwrap()]);
        assert!(!o.ok, "babble {command} drew the previous gmm-fit's results");
        assert!(
            o.stderr.contains("gmm-fit: tables without a record")
                && o.stderr.contains("gmm-evaluate: it read gmm-fit/"),
            "{}",
            o.stderr
        );
    }
    // The rerun finishes it; the torn temporary is gone and the report is back.
    let report = run_json("pipelines/paper.toml", &out, &[tiny_paper(), vec!["--from", "gmm-fit"]].concat());
    assert_eq!(status(&report, "gmm-fit"), "ran");
    assert!(!out.join("gmm-fit/.fits.parquet.tmp-999999-0-1").exists());
    assert!(babble(&["report", out.to_str().unwrap()]).ok);
}

#[test]
fn two_processes_cannot_write_one_run_directory() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let mut first = Command::new(env!("CARGO_BIN_EXE_babble"))
        .current_dir(root())
        .args(["run", "pipelines/paper.toml", "--out", out.to_str().unwrap(), "-q"])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let lock = out.join(babble_runner::LOCK_FILE);
    let deadline = Instant::now() + Duration::from_secs(30);
    while !std::fs::read_to_string(&lock).is_ok_and(|s| s.contains(&format!("pid {}", first.id()))) {
        assert!(Instant::now() < deadline, "the first run never took its lock");
        std::thread::sleep(Duration::from_millis(5));
    }
    let o = babble(&["run", "pipelines/paper.toml", "--out", out.to_str().unwrap(), "-q"]);
    assert!(!o.ok, "a second run wrote the same --out");
    assert!(
        o.stderr.contains("is in use by another babble process") && o.stderr.contains(&format!("pid {}", first.id())),
        "{}",
        o.stderr
    );
    let o = babble(&[
        "run",
        "pipelines/paper.toml",
        "--out",
        out.to_str().unwrap(),
        "--data",
        "datasets/sim-paper-small",
        "-q",
    ]);
    assert!(!o.ok && o.stderr.contains("in use"), "--data copied into a directory another run writes: {}", o.stderr);
    assert!(first.wait().unwrap().success(), "the first run was disturbed");
    // Once it is done, the directory is free again (the rerun is all cached).
    let report = run_json("pipelines/paper.toml", &out, &[]);
    assert!(common::statuses(&report).iter().all(|(_, s)| s == "cached"), "{report}");
}

/// Issue 41: `--out` at a person's non-empty directory (their manifest.json, a table of
/// a stage's name, hidden `.NAME.tmp-N` files, one in a folder) is refused, for a run,
/// a study and `--data`, and every file keeps its bytes; marked as babble's, it is run.
#[test]
fn a_persons_directory_is_refused_as_out_and_keeps_every_byte() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("thesis");
    std::fs::create_dir_all(out.join("goal-space")).unwrap();
    std::fs::create_dir_all(out.join("docs")).unwrap();
    let files = [
        (out.join("manifest.json"), &b"{\"mine\": true}"[..]),
        (out.join("goal-space/goals.parquet"), b"my goals"),
        (out.join(".profile.tmp-1"), b"my profile"),
        (out.join("docs/.thesis.tex.tmp-3"), b"my thesis"),
    ];
    for (p, b) in &files {
        std::fs::write(p, b).unwrap();
    }
    let o = out.to_str().unwrap();
    let attempts: [&[&str]; 3] = [
        &["run", "pipelines/paper.toml", "--out", o, "-q"],
        &["run", "pipelines/paper.toml", "--out", o, "--data", "datasets/sim-paper-small", "--only", "gmm-fit", "-q"],
        &["study", "pipelines/paper.toml", "--seeds", "1", "--out", o, "--json"],
    ];
    for args in attempts {
        let r = babble(args);
        assert!(!r.ok, "{args:?} wrote into a person's directory");
        assert!(
            r.stderr.contains("is not a babble run directory")
                && r.stderr.contains(".babble-run")
                && !r.stderr.contains("panicked"),
            "{args:?}: {}",
            r.stderr
        );
        for (p, b) in &files {
            assert_eq!(std::fs::read(p).unwrap(), *b, "{args:?} changed {}", p.display());
        }
        let mut names: Vec<String> = walk(&out);
        names.sort();
        let mut expected = [".profile.tmp-1", "docs/.thesis.tex.tmp-3", "goal-space/goals.parquet", "manifest.json"];
        expected.sort_unstable();
        assert_eq!(names, expected, "{args:?} added files");
    }
    // The documented way on: mark it. babble then writes its own names and removes none
    // of the person's hidden files.
    std::fs::write(out.join(babble_runner::MARK_FILE), b"").unwrap();
    let report = run_json("pipelines/paper.toml", &out, &tiny_paper());
    assert!(common::statuses(&report).iter().all(|(_, s)| s == "ran"), "{report}");
    for (p, b) in &files[2..] {
        assert_eq!(std::fs::read(p).unwrap(), *b, "{} changed", p.display());
    }
}

/// Every file below `dir`, relative to it.
fn walk(dir: &Path) -> Vec<String> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            if e.file_type().unwrap().is_dir() {
                stack.push(e.path());
            } else {
                found.push(e.path().strip_prefix(dir).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    found
}

#[test]
fn temporaries_of_a_killed_write_are_cleared_and_nothing_else_is_touched() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    tiny_run(&out);
    let before = table_hashes(&out);
    let torn = [out.join("goal-space/.goals.parquet.tmp-4242-3-99"), out.join(".manifest.json.tmp-4242-4-1")];
    for t in &torn {
        std::fs::write(t, b"torn").unwrap();
    }
    let kept = out.join("goal-space/notes.txt");
    std::fs::write(&kept, b"a person's notes").unwrap();
    let report = tiny_run(&out);
    assert!(common::statuses(&report).iter().all(|(_, s)| s == "cached"), "{report}");
    assert!(torn.iter().all(|t| !t.exists()));
    assert!(kept.exists());
    assert_eq!(table_hashes(&out), before);
}

/// The children of a process, from /proc.
fn children(pid: u32) -> Vec<u32> {
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(child) = e.file_name().to_string_lossy().parse::<u32>() else { continue };
        let Ok(stat) = std::fs::read_to_string(e.path().join("stat")) else { continue };
        // pid (comm) state ppid …: comm may hold spaces, so read after the last ')'.
        let ppid = stat.rsplit(')').next().and_then(|rest| rest.split_whitespace().nth(1)).and_then(|p| p.parse().ok());
        if ppid == Some(pid) {
            out.push(child);
        }
    }
    out
}

/// Running (not gone, not a zombie).
fn alive(pid: u32) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .is_ok_and(|s| s.rsplit(')').next().and_then(|r| r.split_whitespace().next()) != Some("Z"))
}

#[test]
fn a_killed_study_takes_its_runs_with_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    // Runs at the paper's goal-babbling size (seconds each, so the kill finds them
    // running), smaller after it.
    let base =
        ["study", "pipelines/paper.toml", "--seeds", "1..4", "--jobs", "2", "--out", out.to_str().unwrap(), "--quiet"];
    let args: Vec<&str> = base.iter().chain(&crate::common::TINY_LATER_STAGES).copied().collect();
    let mut study = Command::new(env!("CARGO_BIN_EXE_babble")).current_dir(root()).args(&args).spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(30);
    let runs = loop {
        let c = children(study.id());
        if !c.is_empty() {
            break c;
        }
        assert!(Instant::now() < deadline, "the study started no run");
        std::thread::sleep(Duration::from_millis(10));
    };
    study.kill().unwrap();
    study.wait().unwrap();
    // A paper run takes seconds: runs still alive after 2 s were not stopped.
    let deadline = Instant::now() + Duration::from_secs(2);
    while runs.iter().any(|&r| alive(r)) {
        assert!(Instant::now() < deadline, "runs {runs:?} kept running after their study was killed");
        std::thread::sleep(Duration::from_millis(20));
    }
    // Started again, the study finishes: no orphan holds a run directory.
    let o = babble(&args);
    assert!(o.ok, "{}", o.stderr);
}

#[test]
fn a_copied_run_keeps_its_trust() {
    // A run directory copied elsewhere (a dataset) is as trustworthy as where it was made.
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("copy");
    copy_dir(&root().join("datasets/sim-paper-small"), &copy);
    assert!(babble_rundir::RunDir::new(&copy).check_run().is_whole());
}
