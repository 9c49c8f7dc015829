//! The views shipped with babble (`ros/rviz/babble.rviz`, `ros/foxglove/babble.json`)
//! parse, and name only topics babble publishes, with the types it publishes them as:
//! the topics of a real run's MCAP logs, which the live arm publishes under the same
//! default names.

use crate::common;

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use babble_log::ros1;
use common::{root, run_json, tiny_paper};

/// Topic → message type over every log of a tiny paper run on the simulated arm.
fn logged_topics() -> BTreeMap<String, String> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    run_json("pipelines/paper.toml", &out, &[&tiny_paper()[..], &["--quiet"]].concat());
    let mut topics = BTreeMap::new();
    for stage in std::fs::read_dir(&out).unwrap().flatten() {
        for log in std::fs::read_dir(stage.path()).into_iter().flatten().flatten() {
            if log.path().extension().is_some_and(|e| e == "mcap") {
                babble_log::read::scan_file(&log.path(), &mut |m| {
                    topics.insert(m.channel.topic.clone(), m.channel.type_name.clone());
                    Ok(())
                })
                .unwrap();
            }
        }
    }
    topics
}

/// The field names of a message type's own definition.
fn fields(t: &ros1::MsgType) -> Vec<&str> {
    t.text.lines().filter(|l| !l.contains('=')).filter_map(|l| l.split_whitespace().nth(1)).collect()
}

#[test]
fn the_rviz_config_and_foxglove_layout_name_only_what_babble_publishes() {
    let published = logged_topics();
    // The live arm's default names are the log's.
    let ros = babble_ros::RosConfig::default();
    for (topic, ty) in [
        (&ros.markers_topic, ros1::MARKER_ARRAY.name),
        (&ros.events_topic, ros1::EVENT.name),
        (&ros.log_topic, ros1::LOG.name),
        (&ros.progress_topic, ros1::DIAGNOSTIC_ARRAY.name),
        (&ros.pose_topic, ros1::POSE_STAMPED.name),
    ] {
        assert_eq!(published.get(topic.as_str()).map(String::as_str), Some(ty), "{topic} in {published:?}");
    }
    for m in babble_arm::annotation::metric::ALL {
        let topic = format!("{}/{m}", ros.metrics_topic);
        assert_eq!(published.get(&topic).map(String::as_str), Some(ros1::FLOAT64.name), "{topic} in {published:?}");
    }
    let check = |what: &str, topic: &str, types: &[&str]| {
        let ty = published.get(topic).unwrap_or_else(|| panic!("{what} names {topic}, which babble does not publish"));
        assert!(types.contains(&ty.as_str()), "{what} shows {topic} ({ty}) in a view for {types:?}");
    };

    // rviz: YAML, read by the Python that ships with Debian's ROS.
    let rviz = root().join("ros/rviz/babble.rviz");
    let o = Command::new("/usr/bin/python3")
        .args(["-c", "import sys, yaml, json; print(json.dumps(yaml.safe_load(open(sys.argv[1]))))"])
        .arg(&rviz)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}: {}", rviz.display(), String::from_utf8_lossy(&o.stderr));
    let rviz: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let vm = &rviz["Visualization Manager"];
    assert_eq!(vm["Global Options"]["Fixed Frame"], "base_link");
    let mut rviz_topics = BTreeSet::new();
    for d in vm["Displays"].as_array().unwrap() {
        let class = d["Class"].as_str().unwrap();
        let (key, types): (&str, &[&str]) = match class {
            "rviz/MarkerArray" => ("Marker Topic", &[ros1::MARKER_ARRAY.name]),
            "rviz/Pose" => ("Topic", &[ros1::POSE_STAMPED.name]),
            "rviz/Grid" | "rviz/Axes" => continue,
            other => panic!("babble.rviz: display class {other} is not one this test knows"),
        };
        let topic = d[key].as_str().unwrap_or_else(|| panic!("{class} without {key}"));
        check("babble.rviz", topic, types);
        rviz_topics.insert(topic.to_string());
    }
    assert_eq!(rviz_topics, BTreeSet::from([ros.markers_topic.clone(), ros.pose_topic.clone()]));

    // Foxglove: every panel's topics, and every panel placed in the layout.
    let text = std::fs::read_to_string(root().join("ros/foxglove/babble.json")).unwrap();
    let layout: serde_json::Value = serde_json::from_str(&text).unwrap();
    let panels = layout["configById"].as_object().unwrap();
    let mut seen = BTreeSet::new();
    for (id, config) in panels {
        let kind = id.split('!').next().unwrap();
        match kind {
            "3D" => {
                assert_eq!(config["followTf"], "base_link");
                for topic in config["topics"].as_object().unwrap().keys() {
                    check(id, topic, &[ros1::MARKER_ARRAY.name, ros1::POSE_STAMPED.name]);
                    seen.insert(topic.clone());
                }
            }
            "Plot" => {
                // Current Foxglove titles a panel by `foxglovePanelTitle`; the old plot
                // config's `title` is ignored, and the panel is headed "Plot".
                assert!(config.get("title").is_none(), "{id}: `title` is the old plot key; use foxglovePanelTitle");
                assert!(config["foxglovePanelTitle"].as_str().is_some_and(|t| !t.is_empty()), "{id}: no panel title");
                for p in config["paths"].as_array().unwrap() {
                    let path = p["value"].as_str().unwrap();
                    let (topic, field) = path.split_once('.').unwrap();
                    check(id, topic, &[ros1::FLOAT64.name]);
                    assert!(fields(&ros1::FLOAT64).contains(&field), "{id}: {path} plots no field of std_msgs/Float64");
                    seen.insert(topic.to_string());
                }
            }
            "DiagnosticSummary" => {
                let topic = config["topicToRender"].as_str().unwrap();
                check(id, topic, &[ros1::DIAGNOSTIC_ARRAY.name]);
                seen.insert(topic.to_string());
            }
            "RosOut" => {
                let topic = config["topicToRender"].as_str().unwrap();
                check(id, topic, &[ros1::LOG.name]);
                seen.insert(topic.to_string());
            }
            "RawMessages" => {
                let topic = config["topicPath"].as_str().unwrap();
                check(id, topic, &[ros1::EVENT.name]);
                seen.insert(topic.to_string());
            }
            other => panic!("babble.json: panel {other} is not one this test knows"),
        }
    }
    fn leaves(node: &serde_json::Value, out: &mut BTreeSet<String>) {
        match node {
            serde_json::Value::String(s) => {
                out.insert(s.clone());
            }
            n => {
                leaves(&n["first"], out);
                leaves(&n["second"], out);
            }
        }
    }
    let mut placed = BTreeSet::new();
    leaves(&layout["layout"], &mut placed);
    assert_eq!(
        placed,
        panels.keys().cloned().collect::<BTreeSet<_>>(),
        "every panel configured is placed, and only those"
    );
    // The layout shows the hand, the markers, both metrics, the progress and the event log.
    for t in [&ros.markers_topic, &ros.pose_topic, &ros.progress_topic, &ros.log_topic, &ros.events_topic] {
        assert!(seen.contains(t.as_str()), "the Foxglove layout does not show {t}");
    }
    for m in babble_arm::annotation::metric::ALL {
        assert!(seen.contains(&format!("{}/{m}", ros.metrics_topic)), "the Foxglove layout does not plot {m}");
    }
}
