//! `babble ingest` on recordings written by other people's tools (Python's
//! mcap-ros1-support; Debian's rosbag, uncompressed, bz2 and lz4), on babble's own
//! stage logs, and on corrupted files.

use crate::common;

use babble_schemas::goal_space::postures as pc;
use babble_schemas::ingest::samples as ic;

use std::path::{Path, PathBuf};
use std::process::Command;

use babble_schemas::ingest::SAMPLES;
use common::{babble, peer_python, root, run_json};

fn write(python: &Path, args: &[&str]) {
    let script = root().join("tests/peers/write_recordings.py");
    let out = Command::new(python).arg(&script).args(args).output().expect("run the recording writer");
    assert!(out.status.success(), "{} {args:?} failed:\n{}", python.display(), String::from_utf8_lossy(&out.stderr));
}

/// Debian's ROS 1 Python (rosbag, genpy) lives under /usr/bin/python3, not a venv.
fn ros_python() -> PathBuf {
    let p = PathBuf::from("/usr/bin/python3");
    let ok = Command::new(&p).args(["-c", "import rosbag, genpy, roslz4"]).status().is_ok_and(|s| s.success());
    assert!(ok, "Debian's python3-rosbag (and python3-roslz4) are missing: run `tests/run`, which installs them");
    p
}

fn ingest(log: &Path, out: &Path, extra: &[&str]) -> serde_json::Value {
    let (log_s, out_s) = (log.display().to_string(), out.display().to_string());
    let mut args = vec!["ingest", &log_s, "--out", &out_s, "--json"];
    args.extend_from_slice(extra);
    let o = babble(&args);
    assert!(o.ok, "babble {args:?} failed:\n{}", o.stderr);
    serde_json::from_str(&o.stdout).unwrap()
}

fn check_rows(out: &Path, expected: &serde_json::Value, label: &str) {
    let (table, _) = babble_schemas::read_table(&out.join("ingest/samples.parquet"), &SAMPLES).unwrap();
    let rows = expected["rows"].as_array().unwrap();
    assert_eq!(table.rows(), rows.len(), "{label}: rows");
    assert!(!rows.is_empty());
    let f = |v: &serde_json::Value| v.as_f64().unwrap();
    for (i, r) in rows.iter().enumerate() {
        assert!((table.get(ic::T).unwrap()[i] - f(&r["t"])).abs() < 1e-9, "{label}: t of row {i}");
        let qc: Vec<f64> = r["q_command"].as_array().unwrap().iter().map(f).collect();
        let q: Vec<f64> = r["q"].as_array().unwrap().iter().map(f).collect();
        assert_eq!(table.get(ic::Q_COMMAND).unwrap().row(i), qc.as_slice(), "{label}: q_command of row {i}");
        assert_eq!(table.get(ic::Q).unwrap().row(i), q.as_slice(), "{label}: q of row {i}");
        let x: Vec<f64> = r["x"].as_array().unwrap().iter().map(f).collect();
        assert_eq!(table.points(ic::X, ic::Y, ic::Z).unwrap()[i].to_vec(), x, "{label}: x of row {i}");
    }
}

#[test]
fn recordings_from_mcap_ros1_support_and_rosbag() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mcap = d.join("stack.mcap");
    write(&peer_python(), &["mcap", &mcap.display().to_string(), &d.join("mcap.json").display().to_string()]);
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("mcap.json")).unwrap()).unwrap();
    let report = ingest(&mcap, &d.join("from-mcap"), &[]);
    assert_eq!(report["format"], "mcap");
    assert_eq!(report["skipped_topics"], expected["skipped"]);
    assert_eq!(report["muscles"], expected["muscles"]);
    assert_eq!(report["recovery"], serde_json::Value::Null);
    check_rows(&d.join("from-mcap"), &expected, "mcap");

    // The hand tracker's combined topic stands in when the separate ones are absent.
    let report = ingest(&mcap, &d.join("from-training"), &["--state-topic", "/none", "--pose-topic", "/none"]);
    assert_eq!(report["pose_source"], "/training/state_data");
    check_rows(&d.join("from-training"), &expected, "mcap via /training/state_data");

    let python = ros_python();
    for compression in ["none", "bz2", "lz4"] {
        let bag = d.join(format!("stack-{compression}.bag"));
        let exp = d.join(format!("bag-{compression}.json"));
        write(&python, &["bag", &bag.display().to_string(), &exp.display().to_string(), compression]);
        let expected: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&exp).unwrap()).unwrap();
        let out = d.join(format!("from-bag-{compression}"));
        let report = ingest(&bag, &out, &[]);
        assert_eq!(report["format"], "bag");
        assert_eq!(report["recovery"], serde_json::Value::Null, "{compression}: {report}");
        assert_eq!(report["skipped_topics"], expected["skipped"]);
        check_rows(&out, &expected, &format!("bag ({compression})"));
    }

    // The md5sums genpy computed for the bag's connections are the ones babble computes.
    let o = babble(&["log", "info", &d.join("stack-none.bag").display().to_string(), "--json"]);
    assert!(o.ok, "{}", o.stderr);
    let info: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    let ours = [
        &babble_log::ros1::MUSCULATURE_COMMAND,
        &babble_log::ros1::MUSCULATURE_STATE,
        &babble_log::ros1::POSE_STAMPED,
        &babble_log::ros1::TRAINING_DATA,
    ];
    for t in ours {
        let topic = info["topics"].as_object().unwrap().values().find(|v| v["type"] == t.name).expect(t.name);
        assert_eq!(topic["md5sum"], babble_log::ros1::md5sum(t).as_str(), "{}", t.name);
    }
    // And visualization_msgs/MarkerArray as Debian's package defines it.
    let out = Command::new(&python)
        .args(["-c", "from visualization_msgs.msg import MarkerArray; print(MarkerArray._md5sum)"])
        .output()
        .unwrap();
    assert!(out.status.success(), "python3-visualization-msgs: {}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), babble_log::ros1::md5sum(&babble_log::ros1::MARKER_ARRAY));
}

#[test]
fn a_stage_log_ingests_to_the_stage_table() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    // A fresh arm: goal-space alone, without the repeatability stage it would continue.
    run_json(
        "pipelines/paper.toml",
        &run,
        &["--only", "goal-space", "--set", "goal-space.n_postures=300", "--set", "arm.fresh_per_stage=true"],
    );
    let report = ingest(&run.join("goal-space/arm.mcap"), &dir.path().join("ing"), &[]);
    assert_eq!(report["unmatched_commands"], 0);
    let (ing, _) = babble_schemas::read_table(&dir.path().join("ing/ingest/samples.parquet"), &SAMPLES).unwrap();
    let (postures, _) =
        babble_schemas::read_table(&run.join("goal-space/postures.parquet"), &babble_schemas::goal_space::POSTURES)
            .unwrap();
    // Every posture's final command is an ingested row with the same measured q and x.
    let rows: Vec<(Vec<f64>, [f64; 3])> = (0..ing.rows())
        .map(|i| (ing.get(ic::Q).unwrap().row(i).to_vec(), ing.points(ic::X, ic::Y, ic::Z).unwrap()[i]))
        .collect();
    for i in 0..postures.rows() {
        let want = (postures.get(pc::Q).unwrap().row(i).to_vec(), postures.points(pc::X, pc::Y, pc::Z).unwrap()[i]);
        assert!(rows.contains(&want), "posture {i} not among the ingested rows");
    }
}

#[test]
fn corrupted_recordings_give_clear_errors_or_recovered_data() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let log = d.join("synth.mcap");
    let o = babble(&["log", "synth", "--out", &log.display().to_string(), "--minutes", "1", "--muscles", "4"]);
    assert!(o.ok, "{}", o.stderr);
    let bytes = std::fs::read(&log).unwrap();
    let fails = |file: &Path| {
        let o = babble(&["ingest", &file.display().to_string(), "--out", &d.join("o").display().to_string()]);
        assert!(!o.ok, "{} should not ingest", file.display());
        assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
        assert!(o.stderr.contains(&file.display().to_string()), "the error names the file: {}", o.stderr);
        o.stderr
    };

    // Truncated: the prefix is recovered and the loss reported.
    let torn = d.join("torn.mcap");
    std::fs::write(&torn, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let report = ingest(&torn, &d.join("torn-out"), &[]);
    let note = report["recovery"].as_str().expect("a recovery note");
    assert!(note.contains("incomplete") && note.contains("recovered"), "{note}");
    assert!(report["rows"].as_u64().unwrap() > 0);

    // Garbage and an empty file.
    let garbage = d.join("garbage.mcap");
    std::fs::write(&garbage, b"this is not a recording at all").unwrap();
    assert!(fails(&garbage).contains("not an MCAP file or a ROS 1 bag"));
    let empty = d.join("empty.bag");
    std::fs::write(&empty, b"").unwrap();
    fails(&empty);
    let missing = d.join("missing.mcap");
    assert!(fails(&missing).contains("cannot read"));

    // A wrong schema name on a topic ingest reads.
    let e = {
        let o = babble(&[
            "ingest",
            &log.display().to_string(),
            "--out",
            &d.join("o").display().to_string(),
            "--command-topic",
            "/hand_pose",
        ]);
        assert!(!o.ok && !o.stderr.contains("panicked"), "{}", o.stderr);
        o.stderr
    };
    assert!(e.contains("carries `geometry_msgs/PoseStamped`") && e.contains("arl_hw_msgs/MusculatureCommand"), "{e}");

    // A message that does not decode: flip the length of a muscle name inside an
    // uncompressed bag so the state message is cut short.
    let bag = babble_bag_with_bad_message();
    let path = d.join("bad-message.bag");
    std::fs::write(&path, &bag).unwrap();
    let e = fails(&path);
    assert!(e.contains("cannot decode") && e.contains("/musculature/state"), "{e}");
}

/// A bag (written by Debian's rosbag, uncompressed) whose first state message has a
/// corrupted string length.
fn babble_bag_with_bad_message() -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("b.bag");
    let exp = dir.path().join("b.json");
    write(&ros_python(), &["bag", &bag.display().to_string(), &exp.display().to_string(), "none"]);
    let mut bytes = std::fs::read(&bag).unwrap();
    // The first muscle name of the first state: "muscle_1" follows its u32 length 8;
    // states carry desired and current pressure after the name, commands pressure and
    // activation; the first occurrence is in a command, the second in a state.
    let needle = b"\x08\x00\x00\x00muscle_1";
    let hits: Vec<usize> =
        bytes.windows(needle.len()).enumerate().filter(|(_, w)| w == needle).map(|(i, _)| i).collect();
    let at = hits.iter().copied().find(|&i| {
        // A state's element: name then 5 float64 and a uint8; a command's: 2 float64 and a uint8
        // followed by the next name's length 8.
        bytes.get(i + 12 + 17..i + 12 + 21) != Some(&8u32.to_le_bytes()[..])
    });
    let at = at.expect("a state message in the bag");
    bytes[at..at + 4].copy_from_slice(&0x00ff_ffffu32.to_le_bytes());
    bytes
}
