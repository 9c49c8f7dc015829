//! The fuzzers' seed corpus (`fuzz/corpus/<target>/`) holds what babble itself writes,
//! current with its encoders: one message of every type it decodes, a small recording,
//! the files that lie about their lengths (regression inputs), TCPROS and XML-RPC
//! traffic. `BABBLE_WRITE_FUZZ_CORPUS=1` rewrites these seeds (`fuzz/corpus.sh` also
//! adds recordings by Python's mcap and Debian's rosbag); otherwise this test checks
//! they are there and unchanged.

use crate::common;

use std::collections::BTreeMap;
use std::path::PathBuf;

use babble_arm::{Annotation, Plant, ProgressReport, SimArm, SimParams};
use babble_log::{RecordingPlant, View, ros1};

fn seeds() -> BTreeMap<(&'static str, String), Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut put = |target: &'static str, name: &str, bytes: Vec<u8>| {
        out.insert((target, name.to_string()), bytes);
    };
    let names: Vec<String> = (1..=24).map(|i| format!("muscle_{i}")).collect();
    let q: Vec<f64> = (0..24).map(|i| 0.01 * i as f64).collect();
    put("decode_musculature_command", "babble-24", ros1::musculature_command(7, 1.5, &names, &q));
    put("decode_musculature_command", "babble-3", ros1::musculature_command(1, 0.0, &names[..3], &q[..3]));
    put("decode_musculature_state", "babble-24", ros1::musculature_state(7, 1.5, &names, &q, &q));
    put("decode_pose_stamped", "babble", ros1::pose_stamped(7, 1.5, [0.1, -0.2, -0.3]));
    put(
        "decode_training_data",
        "babble",
        ros1::training_data(7, 1.5, &names[..4], &q[..4], &q[..4], [0.1, -0.2, -0.3]),
    );
    put("decode_event", "babble", ros1::event(3, 2.0, "goal-babbling", "phase", "{\"phase\":\"feedback\"}"));
    put(
        "decode_marker_array",
        "spheres",
        ros1::sphere_markers(1, 1.0, "X_C", &[[0.1, 0.2, 0.3], [0.2, 0.2, 0.3]], &[0.005, 0.005], [1.0; 4]),
    );
    put(
        "decode_marker_array",
        "spheres-sized",
        ros1::sphere_markers(1, 1.0, "g", &[[0.0; 3], [1.0; 3]], &[0.01, 0.02], [1.0; 4]),
    );
    let report = ProgressReport::new("goal-babbling", 5, 10, "samples", 20, 0.2, Some(0.03));
    put("decode_diagnostic_array", "progress", ros1::progress(2, 4.0, &report));
    put("decode_diagnostic_array", "float64", ros1::float64(0.125));
    let mut tcpros = babble_ros::tcpros::encode_header(&[
        ("callerid", "/babble"),
        ("topic", "/hand_pose"),
        ("md5sum", &ros1::md5sum(&ros1::POSE_STAMPED)),
        ("type", ros1::POSE_STAMPED.name),
    ]);
    let pose = ros1::pose_stamped(1, 0.5, [0.1, 0.2, 0.3]);
    tcpros.extend_from_slice(&(pose.len() as u32).to_le_bytes());
    tcpros.extend_from_slice(&pose);
    put("tcpros_header", "pose-connection", tcpros);
    use babble_ros::xmlrpc::{Value, encode_call, encode_response};
    let call = encode_call(
        "registerPublisher",
        &[
            Value::from("/babble"),
            Value::from("/babble/markers"),
            Value::from("visualization_msgs/MarkerArray"),
            Value::from("http://127.0.0.1:4000/"),
        ],
    );
    put("xmlrpc", "register-publisher", call.into_bytes());
    let reply = encode_response(&Value::Array(vec![
        Value::Int(1),
        Value::from(""),
        Value::Array(vec![Value::from("TCPROS"), Value::from("127.0.0.1"), Value::Int(40123)]),
    ]));
    put("xmlrpc", "request-topic-reply", reply.into_bytes());

    // A few commands of the simulated arm as a live stage records them, with the view.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("arm.mcap");
    {
        let sim = SimArm::new("paper", SimParams::paper(), 1);
        let home = sim.info().home.clone();
        let rec = RecordingPlant::new(Box::new(sim), &path, "goal-babbling", &BTreeMap::new()).unwrap();
        let mut view = View::new(Box::new(rec), "goal-babbling", None);
        view.annotate(&Annotation::Event { name: "phase", data: "{\"phase\":\"start\"}".into() }).unwrap();
        view.annotate(&Annotation::Focus { goal: [0.1, -0.2, -0.2], target: [0.1, -0.2, -0.2] }).unwrap();
        for _ in 0..6 {
            view.apply(&home).unwrap();
        }
        view.annotate(&Annotation::Metric { name: "sigma", value: 0.05 }).unwrap();
    }
    put("read_log", "babble-sim", std::fs::read(&path).unwrap());
    for (what, bytes) in babble_log::synth::lying_mcaps(0) {
        put("read_log", &format!("regression-lying-{}", what.replace(' ', "-")), bytes);
    }
    out
}

fn corpus() -> PathBuf {
    common::root().join("fuzz/corpus")
}

#[test]
fn the_seed_corpus_holds_what_babble_writes() {
    let write = std::env::var_os("BABBLE_WRITE_FUZZ_CORPUS").is_some();
    let mut stale = Vec::new();
    for ((target, name), bytes) in seeds() {
        let path = corpus().join(target).join(&name);
        if write {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &bytes).unwrap();
        } else if std::fs::read(&path).ok().as_deref() != Some(bytes.as_slice()) {
            stale.push(path.display().to_string());
        }
    }
    assert!(stale.is_empty(), "seeds missing or out of date (rerun fuzz/corpus.sh): {stale:#?}");
    // Every target has seeds, and the corpus has no target the fuzz crate lacks.
    let manifest = std::fs::read_to_string(common::root().join("fuzz/Cargo.toml")).unwrap();
    let targets: Vec<&str> = manifest
        .lines()
        .filter_map(|l| l.strip_prefix("name = \"")?.strip_suffix('"'))
        .filter(|n| *n != "babble-fuzz")
        .collect();
    for t in &targets {
        let n = std::fs::read_dir(corpus().join(t)).map(|d| d.count()).unwrap_or(0);
        assert!(n > 0, "fuzz target {t} has no seeds in fuzz/corpus/{t}");
    }
    for d in std::fs::read_dir(corpus()).unwrap().flatten() {
        let name = d.file_name().to_string_lossy().into_owned();
        assert!(targets.contains(&name.as_str()), "fuzz/corpus/{name} is no fuzz target's");
    }
}
