//! The live arm over Debian's real ROS 1: `rosmaster --core` on loopback, the
//! simulated arm as a node (`babble sim-arm --ros`), Debian's rostopic, rospy and
//! rosbag as the other side. `tests/run` installs the packages when missing.

mod common;

use std::io::{BufRead, BufReader};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use babble_schemas::goal_space::POSTURES;
use babble_schemas::ingest::SAMPLES;
use common::{babble, root};

/// A ROS master on a free loopback port, with its own ROS_HOME; killed on drop.
struct Ros {
    port: u16,
    home: tempfile::TempDir,
    children: Vec<Child>,
}

impl Ros {
    fn start() -> Ros {
        assert!(
            Path::new("/usr/bin/rosmaster").exists(),
            "Debian's ros-core is missing: run `tests/run`, which installs it"
        );
        let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let home = tempfile::tempdir().unwrap();
        let mut ros = Ros { port, home, children: Vec::new() };
        let master = ros.command("rosmaster").args(["--core", "-p", &port.to_string()]).spawn().unwrap();
        ros.children.push(master);
        let deadline = Instant::now() + Duration::from_secs(20);
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(Instant::now() < deadline, "rosmaster did not start on port {port}");
            std::thread::sleep(Duration::from_millis(50));
        }
        ros
    }

    fn uri(&self) -> String {
        format!("http://127.0.0.1:{}", self.port)
    }

    /// A command with this master in its environment, on loopback only.
    fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("ROS_MASTER_URI", self.uri())
            .env("ROS_IP", "127.0.0.1")
            .env("ROS_HOME", self.home.path())
            .env("ROS_LOG_DIR", self.home.path().join("log"))
            .current_dir(root())
            .stdin(Stdio::null());
        c
    }

    /// `babble sim-arm --ros`, returned once it says it is ready (killed on drop, so a
    /// failing test leaves no node behind).
    fn sim_arm(&self) -> Node {
        self.sim_arm_with(&[])
    }

    fn output(&self, program: &str, args: &[&str]) -> String {
        let out = self.command(program).args(args).output().unwrap();
        assert!(out.status.success(), "{program} {args:?}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn babble_run(&self, out: &Path, extra: &[&str]) -> Command {
        self.babble_pipeline("pipelines/live-smoke.toml", out, extra)
    }

    /// `babble run PIPELINE` against this master.
    fn babble_pipeline(&self, pipeline: &str, out: &Path, extra: &[&str]) -> Command {
        let mut c = self.command(env!("CARGO_BIN_EXE_babble"));
        let master = format!("arm.ros.master_uri={}", self.uri());
        c.args(["run", pipeline, "--out", &out.display().to_string(), "--json", "--set", &master]);
        c.args(extra);
        c
    }
}

/// How many ROS tests run at once (with as many test threads: tests/run gives
/// `--test-threads=3`). Each has its own master port, ROS_HOME, arm and nodes, and most
/// of them wait on the arm's clock far more than they compute (all eleven together:
/// 24 s of CPU in 412 s one at a time), so they share the machine. A test whose
/// assertion is about timing (a rate, a slow-down against a free run, a pairing by
/// arrival, a marker timeout) runs alone, so the machine's load cannot decide it; its
/// name starts with `timing_`, so tests/run can run those with nothing beside them
/// and the others beside the fuzz build.
const SLOTS: usize = 3;

struct Slots {
    /// Slots taken, and whether a test waits to run alone (then no new test starts).
    state: Mutex<(usize, bool)>,
    freed: std::sync::Condvar,
}

static RUNNING: Slots = Slots { state: Mutex::new((0, false)), freed: std::sync::Condvar::new() };

/// Held for the whole test; frees its slots when dropped, also on a failed assertion.
struct Slot(usize);

fn take(n: usize) -> Slot {
    let mut state = RUNNING.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    loop {
        let (used, alone_waiting) = *state;
        let free = used + n <= SLOTS;
        if free && (n == SLOTS || !alone_waiting) {
            state.0 += n;
            if n == SLOTS {
                state.1 = false;
            }
            return Slot(n);
        }
        if n == SLOTS {
            state.1 = true;
        }
        state = RUNNING.freed.wait(state).unwrap_or_else(|poisoned| poisoned.into_inner());
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        let mut state = RUNNING.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        state.0 -= self.0;
        RUNNING.freed.notify_all();
    }
}

/// A ROS test that mostly waits: it shares the machine with others like it (and, in
/// tests/run, with the fuzz build at nice 19: `--skip timing_`).
fn shared() -> Slot {
    named_for(false);
    take(1)
}

/// A ROS test whose assertion is about timing: it runs alone (tests/run runs the tests
/// named `timing_…` on their own, with nothing beside them).
fn alone() -> Slot {
    named_for(true);
    take(SLOTS)
}

/// tests/run tells the two kinds apart by name; a test whose name says otherwise
/// than its slot would run beside a build, or hold the machine for nothing.
fn named_for(alone: bool) {
    let thread = std::thread::current();
    let Some(name) = thread.name().filter(|n| *n != "main") else { return };
    let timing = name.starts_with("timing_");
    assert_eq!(timing, alone, "{name}: a ROS test that runs alone is named timing_…, and only such a test");
}

struct Node(Child);

impl Node {
    fn kill(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }

    /// End it with `signal` (INT for babble, TERM for the rospy stand-in), so it
    /// unregisters from the master as a node that is stopped does.
    fn stop(&mut self, signal: &str) {
        let _ = Command::new("kill").args([&format!("-{signal}"), &self.0.id().to_string()]).status();
        let deadline = Instant::now() + Duration::from_secs(10);
        while self.0.try_wait().ok().flatten().is_none() && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(20));
        }
        self.kill();
    }
}

impl Drop for Node {
    fn drop(&mut self) {
        self.kill();
    }
}

impl Drop for Ros {
    fn drop(&mut self) {
        for c in &mut self.children {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

#[test]
fn sim_arm_node_is_a_ros_node_to_rostopic_and_rospy() {
    let _slot = shared();
    let ros = Ros::start();
    let _sim = ros.sim_arm();

    // (a) rostopic sees the arm stack's topics with their types; echo decodes a pose
    // (rostopic checks the md5sum against Debian's geometry_msgs).
    let list = ros.output("rostopic", &["list"]);
    for t in ["/musculature/command", "/musculature/state", "/hand_pose", "/training/state_data"] {
        assert!(list.lines().any(|l| l == t), "{t} not in\n{list}");
    }
    assert_eq!(ros.output("rostopic", &["type", "/musculature/state"]).trim(), "arl_hw_msgs/MusculatureState");
    assert_eq!(ros.output("rostopic", &["type", "/training/state_data"]).trim(), "arl_hand_tracker_msgs/TrainingData");
    let echo = ros.output("rostopic", &["echo", "-n", "1", "/hand_pose"]);
    assert!(echo.contains("frame_id: \"base_link\"") && echo.contains("position:"), "{echo}");

    // (b) a rospy script with the arm's messages generated from their .msg text
    // commands the arm and receives its states (rospy refuses a wrong md5sum).
    let out = ros.output("/usr/bin/python3", &[root().join("tests/ros/arm_client.py").to_str().unwrap(), "0.3"]);
    let seen: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert!(seen["states"].as_u64().unwrap() > 0 && seen["training"].as_u64().unwrap() > 0, "{seen}");
    let desired: Vec<f64> = seen["desired"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(desired, vec![0.3; 24], "the state reports the command as desired");
    let current: Vec<f64> = seen["current"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!(current.iter().all(|c| (c - 0.3).abs() < 0.02), "measured pressures follow: {current:?}");
    assert_eq!(seen["names"][0], "muscle_1");
}

#[test]
fn timing_live_smoke_over_ros_recorded_and_resumed() {
    let _slot = alone();
    let ros = Ros::start();
    let mut sim = ros.sim_arm();
    let dir = tempfile::tempdir().unwrap();

    // (c) the live-smoke pipeline over ROS, while rosbag records the same topics.
    let bag = dir.path().join("smoke.bag");
    // In its own process group: `rosbag record` runs the recorder as a child, and
    // both must get the SIGINT (as from a terminal's Ctrl-C) for the bag to be closed.
    let mut rosbag = ros
        .command("rosbag")
        .args(["record", "-O", bag.to_str().unwrap(), "/musculature/command", "/musculature/state", "/hand_pose"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .process_group(0)
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(2)); // rosbag subscribes before anything is sent
    let out = dir.path().join("smoke");
    let started = Instant::now();
    let o = ros.babble_run(&out, &[]).output().unwrap();
    let wall = started.elapsed();
    assert!(o.status.success(), "live-smoke over ROS failed:\n{}", String::from_utf8_lossy(&o.stderr));
    println!("live-smoke over ROS: {:.1} s", wall.as_secs_f64());
    assert!(wall < Duration::from_secs(120), "live-smoke took {wall:?}");
    std::thread::sleep(Duration::from_secs(1));
    let _ = Command::new("kill").args(["-INT", "--", &format!("-{}", rosbag.id())]).status();
    let _ = rosbag.wait();
    // The recorder child closes the bag after its parent has gone: give it time.
    let deadline = Instant::now() + Duration::from_secs(20);
    while !bag.exists() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(100));
    }
    let bag = if bag.exists() { bag } else { PathBuf::from(format!("{}.active", bag.display())) };
    let ing = dir.path().join("ing");
    // The default settle time: windows end at the next command anyway, and the last
    // command's answer may reach rosbag later than 25 ms on a loaded machine.
    let o = babble(&["ingest", bag.to_str().unwrap(), "--out", ing.to_str().unwrap(), "--json"]);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    // An ingested bag's commands and marker positions, row by row.
    let samples = |ing: &Path| -> (Vec<Vec<f64>>, Vec<[f64; 3]>) {
        use babble_schemas::ingest::samples as sc;
        let (t, _) = babble_schemas::read_table(&ing.join("ingest/samples.parquet"), &SAMPLES).unwrap();
        (
            (0..t.rows()).map(|i| t.get(sc::Q_COMMAND).unwrap().row(i).to_vec()).collect(),
            t.points(sc::X, sc::Y, sc::Z).unwrap(),
        )
    };
    let (bag_commands, bag_xs) = samples(&ing);

    // The bag holds exactly the commands the live stages sent (their MCAP logs agree), …
    let mut logged: Vec<Vec<f64>> = Vec::new();
    for stage in ["goal-space", "goal-babbling", "outlier-cut"] {
        let rec = babble_log::read_recording(&out.join(stage).join("arm.mcap")).unwrap();
        logged.extend(rec.interactions.iter().map(|i| i.command.clone()));
    }
    assert_eq!(report["commands"].as_u64().unwrap() as usize, logged.len(), "{report}");
    // rosbag stamps messages when they reach it, over separate connections: on a
    // loaded machine two commands can arrive back to back with the answer to the
    // first behind them, and that command has no answer in its window. A few of
    // those are the recording's, not babble's; every other command is paired.
    let unmatched = report["unmatched_commands"].as_u64().unwrap() as usize;
    assert!(unmatched <= logged.len() / 100, "{unmatched} of {} commands unmatched: {report}", logged.len());
    assert_eq!(bag_commands.len() + unmatched, logged.len(), "{report}");
    let mut rest = logged.iter();
    assert!(bag_commands.iter().all(|c| rest.any(|l| l == c)), "the bag's commands are the recorded ones, in order");
    // … (e) never outside [0, 0.4] MPa, …
    assert!(bag_commands.iter().flatten().all(|p| (0.0..=0.4).contains(p)));
    // … and the ingested observations agree with the goal-space table. On receive
    // time a loaded rosbag can get a command before the last frames of the posture
    // before it (a CI run paired 3 of 200 postures so): the sim node and babble stamp
    // their headers on one machine's clock, so aligned on those stamps every command
    // is answered by frames of its own posture. A window up to the next command: babble
    // sent that one only after it had the frames it averaged.
    let (postures, _) = babble_schemas::read_table(&out.join("goal-space/postures.parquet"), &POSTURES).unwrap();
    let lateral_beyond = |commands: &[Vec<f64>], xs: &[[f64; 3]]| -> (Vec<f64>, Vec<f64>, usize) {
        // The sim node, like a tracker, measures every frame anew: the bag's pose is
        // one frame, the table's the mean of the adapter's window. They differ by the
        // camera noise (4 mm in depth, bounded 1 mm laterally per frame), not by the
        // centimetres between postures that a wrong match would show.
        let (mut off, mut beyond, mut paired) = (Vec::new(), Vec::new(), 0);
        use babble_schemas::goal_space::postures as pc;
        for (i, p) in postures.points(pc::X, pc::Y, pc::Z).unwrap().iter().enumerate() {
            let sent = postures.get(pc::Q_SENT).unwrap().row(i);
            if let Some(row) = commands.iter().position(|c| c.as_slice() == sent) {
                paired += 1;
                off.push((0..3).map(|k| (xs[row][k] - p[k]).powi(2)).sum::<f64>().sqrt());
                let lateral = (xs[row][1] - p[1]).abs().max((xs[row][2] - p[2]).abs());
                if lateral > 2.0e-3 + 1e-9 {
                    beyond.push(lateral);
                }
            }
        }
        off.sort_by(f64::total_cmp);
        (off, beyond, paired)
    };
    let (_, on_receipt, _) = lateral_beyond(&bag_commands, &bag_xs);
    println!(
        "on receive time, {} of {} postures paired with another posture's frame",
        on_receipt.len(),
        postures.rows()
    );
    let ing_header = dir.path().join("ing-header");
    let o = babble(&[
        "ingest",
        bag.to_str().unwrap(),
        "--out",
        ing_header.to_str().unwrap(),
        "--stamps",
        "header",
        "--settle",
        "60",
        "--json",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(report["unmatched_commands"], 0, "on header stamps every command is answered: {report}");
    let (stamped_commands, stamped_xs) = samples(&ing_header);
    assert!(stamped_commands == logged, "on header stamps the bag's commands are every recorded one, in order");
    let (off, beyond, paired) = lateral_beyond(&stamped_commands, &stamped_xs);
    assert_eq!(paired, postures.rows(), "a posture's command is missing from the bag");
    assert!(off[off.len() / 2] < 6e-3, "median |x_bag − x_table| = {} m", off[off.len() / 2]);
    assert!(
        beyond.is_empty(),
        "{} of {paired} postures beyond 2 mm laterally from the table: {beyond:?} m",
        beyond.len()
    );

    // (d) the sim node killed in the middle of goal babbling: the stage stops with a
    // clear error; after a restart, --resume finishes it.
    let out2 = dir.path().join("killed");
    let mut run = ros.babble_run(&out2, &["--only", "goal-space"]).output().unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let mut child = ros.babble_run(&out2, &[]).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    std::thread::sleep(Duration::from_secs(6));
    sim.kill();
    let status = child.wait().unwrap();
    let mut stderr = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut stderr).unwrap();
    assert!(!status.success(), "the stage must stop when the arm goes away");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.contains("goal-babbling") && (stderr.contains("connection") || stderr.contains("marker")),
        "{stderr}"
    );
    let mut sim = ros.sim_arm();
    run = ros.babble_run(&out2, &["--resume"]).output().unwrap();
    assert!(run.status.success(), "--resume failed:\n{}", String::from_utf8_lossy(&run.stderr));
    let report: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let gb = report["stages"].as_array().unwrap().iter().find(|s| s["stage"] == "goal-babbling").unwrap();
    assert_eq!(gb["status"], "ran");
    assert!(gb["notes"].to_string().contains("resumed arm"), "{gb}");
    assert!(out2.join("goal-babbling/arm.1.mcap").exists());
    // (e) again, from babble's own recordings of both segments.
    for seg in ["arm.mcap", "arm.1.mcap"] {
        let rec = babble_log::read_recording(&out2.join("goal-babbling").join(seg)).unwrap();
        assert!(rec.interactions.iter().flat_map(|i| &i.command).all(|p| (0.0..=0.4).contains(p)));
    }
    sim.kill();
}

/// The active pipeline over ROS: `pipelines/active.toml` with live-smoke's ROS arm
/// (40 Hz), short enough for a test, every stage after the learner on its tables; then
/// the same run replayed from its logs without ROS gives the same tables.
#[test]
fn the_active_pipeline_runs_over_ros_and_replays() {
    let _slot = shared();
    let ros = Ros::start();
    let mut sim = ros.sim_arm();
    let dir = tempfile::tempdir().unwrap();
    let smoke = std::fs::read_to_string(root().join("pipelines/live-smoke.toml")).unwrap();
    let arm = &smoke[smoke.find("[arm]").unwrap()..smoke.find("[stages.").unwrap()];
    let active = std::fs::read_to_string(root().join("pipelines/active.toml")).unwrap();
    let stages = &active[active.find("[stages.").unwrap()..];
    // 2500 samples at 40 Hz, a coarse grid and a tolerant ε so that so short a run
    // finds a task space; CMA-ES on one goal, briefly. The run is on the wall clock, so
    // what it learns depends on the machine's load: at ε = 0.3 m it ended with 1 to 3
    // competent leaves here (two other processes busy on both cores) and with none in
    // one CI run; at ε = 0.5 m, 4 in each of 3 loaded runs.
    let pipeline = dir.path().join("active-ros.toml");
    // A ROS arm's reach is never defaulted: without it (or the stage's box) the
    // active learner refuses before the arm moves, naming both.
    std::fs::write(&pipeline, format!("seed = 5\n{arm}{stages}")).unwrap();
    let settings = [
        "repeatability.postures=3",
        "repeatability.repeats=3",
        "active-goal-babbling.samples=2500",
        "active-goal-babbling.history_every=500",
        "active-goal-babbling.competent_error=0.5",
        "active-goal-babbling.grid_spacing=0.06",
        "outlier-cut.feedback_steps=3",
        "cma-babbling.n_goals=1",
        "cma-babbling.trials=1",
        "cma-babbling.max_trial_robot_s=4",
        "cma-babbling.feedback_steps=3",
        "gmm-fit.components_max=2",
        "gmm-fit.draws=10",
    ];
    let mut extra: Vec<String> = settings.iter().flat_map(|s| ["--set".to_string(), s.to_string()]).collect();
    extra.extend(["--set".into(), "cma-babbling.goal_selection=farthest".into()]);
    let extra: Vec<&str> = extra.iter().map(String::as_str).collect();
    let refused =
        ros.babble_pipeline(pipeline.to_str().unwrap(), &dir.path().join("no-reach"), &extra).output().unwrap();
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success() && stderr.contains("[arm.ros] reach") && stderr.contains("`box`"), "{stderr}");
    // The sim node is the paper arm: its reach, as an operator would measure it.
    let reach = babble_arm::sim::preset::paper_reach();
    let measured = format!("[arm.ros.reach]\nbase = {:?}\nradius = {}\n", reach.base, reach.radius);
    std::fs::write(&pipeline, format!("seed = 5\n{arm}{measured}{stages}")).unwrap();
    let out = dir.path().join("active");
    let started = Instant::now();
    let o = ros.babble_pipeline(pipeline.to_str().unwrap(), &out, &extra).output().unwrap();
    assert!(
        o.status.success(),
        "the active pipeline over ROS failed:\n{}\nthe stages that ran (manifest.json):\n{}",
        String::from_utf8_lossy(&o.stderr),
        std::fs::read_to_string(out.join("manifest.json")).unwrap_or_default()
    );
    println!("active pipeline over ROS: {:.1} s", started.elapsed().as_secs_f64());
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for s in ["active-goal-babbling", "outlier-cut", "cma-babbling", "gmm-fit", "gmm-evaluate", "figures"] {
        let st = report["stages"].as_array().unwrap().iter().find(|r| r["stage"] == s).unwrap();
        assert_eq!(st["status"], "ran", "{s}: {st}");
    }
    let rec = babble_log::read_recording(&out.join("active-goal-babbling/arm.mcap")).unwrap();
    assert!(rec.interactions.len() >= 1500 && rec.arm_info().unwrap().name.starts_with("ros:"));
    assert!(rec.interactions.iter().flat_map(|i| &i.command).all(|p| (0.0..=0.4).contains(p)));
    sim.kill();
    // Replayed from those logs with no ROS at all: the same tables.
    let replayed = dir.path().join("replayed");
    let source = format!("replay:{}", out.display());
    let mut args = vec!["run", pipeline.to_str().unwrap(), "--out", replayed.to_str().unwrap(), "--arm", &source];
    args.extend(extra.iter().copied());
    let o = babble(&args);
    assert!(o.ok, "replay failed:\n{}", o.stderr);
    let (a, b) = (common::table_hashes(&out), common::table_hashes(&replayed));
    for (k, v) in &a {
        if k.starts_with("active-goal-babbling/") || k.starts_with("outlier-cut/") {
            assert_eq!(b.get(k), Some(v), "{k} differs when replayed");
        }
    }
}

/// What babble encodes for the live view, genpy decodes: the progress as a
/// diagnostic_msgs/DiagnosticArray and the spheres as a visualization_msgs/MarkerArray,
/// with genpy's md5sums.
#[test]
fn genpy_decodes_the_progress_and_marker_messages_babble_encodes() {
    use babble_log::ros1;
    let dir = tempfile::tempdir().unwrap();
    let report = babble_arm::ProgressReport::new("goal-babbling", 2000, 20_000, "samples", 6000, 0.2, Some(0.0234));
    let progress = ros1::progress(3, 12.5, &report);
    let markers = ros1::sphere_markers(
        4,
        12.5,
        "goal_space/X_C",
        &[[0.1, -0.2, -0.25], [0.13, -0.2, -0.25]],
        &[0.005, 0.005],
        [0.2, 0.4, 1.0, 0.8],
    );
    let log = ros1::event_log(5, 12.5, ros1::LOG_INFO, "goal-babbling", "phase", "{\"phase\":\"feedback\"}");
    std::fs::write(dir.path().join("progress.bin"), &progress).unwrap();
    std::fs::write(dir.path().join("markers.bin"), &markers).unwrap();
    std::fs::write(dir.path().join("log.bin"), &log).unwrap();
    std::fs::write(dir.path().join("metric.bin"), ros1::float64(0.0625)).unwrap();
    let script = format!(
        "from diagnostic_msgs.msg import DiagnosticArray\n\
         from visualization_msgs.msg import MarkerArray\n\
         from rosgraph_msgs.msg import Log\n\
         from std_msgs.msg import Float64\n\
         read = lambda n: open('{0}/' + n, 'rb').read()\n\
         d = DiagnosticArray().deserialize(read('progress.bin'))\n\
         s = d.status[0]\n\
         print(DiagnosticArray._md5sum, d.header.seq, s.name, '|', s.message, '|', [(v.key, v.value) for v in s.values][:3])\n\
         m = MarkerArray().deserialize(read('markers.bin'))\n\
         k = m.markers[0]\n\
         print(MarkerArray._md5sum, k.header.frame_id, k.ns, k.type, len(k.points), round(k.points[1].x, 3))\n\
         l = Log().deserialize(read('log.bin'))\n\
         print(Log._md5sum, l.level, l.name, l.function, '|', l.msg)\n\
         print(Float64._md5sum, Float64().deserialize(read('metric.bin')).data)\n",
        dir.path().display()
    );
    let out = Command::new("/usr/bin/python3").args(["-c", &script]).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines[0],
        format!(
            "{} 3 babble: goal-babbling | 2000/20000 samples · robot 0:20:00 · 3:00:00 left · error 2.34 cm | \
             [('stage', 'goal-babbling'), ('done', '2000'), ('total', '20000')]",
            ros1::md5sum(&ros1::DIAGNOSTIC_ARRAY)
        )
    );
    assert_eq!(lines[1], format!("{} base_link goal_space/X_C 7 2 0.13", ros1::md5sum(&ros1::MARKER_ARRAY)));
    assert_eq!(
        lines[2],
        format!(
            "{} 2 babble goal-babbling | goal-babbling: phase {{\"phase\":\"feedback\"}}",
            ros1::md5sum(&ros1::LOG)
        )
    );
    assert_eq!(lines[3], format!("{} 0.0625", ros1::md5sum(&ros1::FLOAT64)));
}

/// A stand-in arm stack in this process whose marker misbehaves on request, which
/// takes commands late or not at all on request (an arm reports a command it took as
/// its desired pressures: the observation is taken after that echo, however late).
#[test]
fn timing_a_lost_nan_or_jumping_marker_or_a_deaf_stack_stops_with_a_clear_error_and_hold_resends_the_last_safe_command()
{
    let _slot = alone();
    use babble_arm::{ArmError, Plant};
    use babble_log::ros1;
    use babble_ros::{Node, NodeConfig, RosArm, RosConfig};
    use std::sync::atomic::{AtomicU8, AtomicU64, Ordering};
    use std::sync::{Arc, Mutex};

    let ros = Ros::start();
    let node = Node::start(&NodeConfig {
        master_uri: ros.uri(),
        name: "/fake_arm".into(),
        host: "127.0.0.1".into(),
        timeout: Duration::from_secs(2),
    })
    .unwrap();
    let state = node.advertise("/musculature/state", &ros1::MUSCULATURE_STATE, false).unwrap();
    let pose = node.advertise("/hand_pose", &ros1::POSE_STAMPED, false).unwrap();
    let commands = node.subscribe("/musculature/command", &ros1::MUSCULATURE_COMMAND).unwrap();
    // 0: fine, 1: NaN marker, 2: marker far away, 3: silent marker, 4: deaf (takes no command).
    let mode = Arc::new(AtomicU8::new(0));
    // Milliseconds between a command's arrival and the stack taking it.
    let lag = Arc::new(AtomicU64::new(0));
    let received = Arc::new(Mutex::new(Vec::<Vec<f64>>::new()));
    let (m, l, r) = (mode.clone(), lag.clone(), received.clone());
    let names: Vec<String> = (1..=24).map(|i| format!("muscle_{i}")).collect();
    std::thread::spawn(move || {
        let mut pending = std::collections::VecDeque::<(std::time::Instant, Vec<f64>)>::new();
        let mut taken = vec![0.2; 24];
        loop {
            while let Ok(c) = commands.rx.try_recv() {
                let cmd = babble_log::decode::musculature_command(&c.data).unwrap();
                let q: Vec<f64> = cmd.muscles.iter().map(|x| x.pressure).collect();
                r.lock().unwrap().push(q.clone());
                if m.load(Ordering::SeqCst) != 4 {
                    pending.push_back((c.at, q));
                }
            }
            let due = Duration::from_millis(l.load(Ordering::SeqCst));
            while pending.front().is_some_and(|(at, _)| at.elapsed() >= due) {
                taken = pending.pop_front().unwrap().1;
            }
            // The hand follows the first muscle's pressure: 0.25 MPa puts it at x = 0.2 m.
            let x = match m.load(Ordering::SeqCst) {
                0 | 4 => [taken[0] - 0.05, -0.1, -0.3],
                1 => [f64::NAN, 0.0, 0.0],
                2 => [2.0, -0.1, -0.3],
                _ => [0.0; 3],
            };
            state.publish(&ros1::musculature_state(0, 0.0, &names, &taken, &[0.2; 24]));
            if m.load(Ordering::SeqCst) != 3 {
                pose.publish(&ros1::pose_stamped(0, 0.0, x));
            }
            std::thread::sleep(Duration::from_millis(5));
        }
    });
    // The arm stack's emergency stop, as a rospy std_srvs/Empty service.
    let mut estop = ros
        .command("/usr/bin/python3")
        .arg(root().join("tests/ros/estop_server.py"))
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut estop_out = BufReader::new(estop.stdout.take().unwrap());
    // Killed however the test ends: a server left behind holds the harness's output open.
    let estop = crate::Node(estop);
    let mut line = String::new();
    estop_out.read_line(&mut line).unwrap();
    assert_eq!(line.trim(), "ready");
    let config = RosConfig {
        master_uri: ros.uri(),
        settle: 0.02,
        window: 0.02,
        timeout: 0.5,
        emergency_stop: "/emergency_stop".into(),
        ..RosConfig::default()
    };
    let mut arm = RosArm::connect(&config).unwrap();
    let q = vec![0.25; 24];
    let o = arm.apply(&q).unwrap();
    // Means over the window: how many poses it caught varies, and so does the last bit.
    let close = |a: &[f64], b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(u, v)| (u - v).abs() < 1e-12);
    assert!(close(&o.x, &[0.2, -0.1, -0.3]), "{:?}", o.x);
    assert!(close(&o.q, &[0.2; 24]), "{:?}", o.q);
    // A stack that takes the command 150 ms late (a loaded machine): the window after
    // the settle time from sending would average the previous command's posture.
    lag.store(150, Ordering::SeqCst);
    let late = vec![0.35; 24];
    let o = arm.apply(&late).unwrap();
    assert!(close(&o.x, &[0.3, -0.1, -0.3]), "the previous command's posture: {:?}", o.x);
    lag.store(0, Ordering::SeqCst);
    // A stack that takes no command: a lost connection after the timeout, naming the echo.
    mode.store(4, Ordering::SeqCst);
    let e = arm.apply(&[0.3; 24]).unwrap_err();
    assert!(matches!(e, ArmError::ConnectionLost(_)) && e.to_string().contains("did not take the command"), "{e}");
    mode.store(1, Ordering::SeqCst);
    assert!(matches!(arm.apply(&[0.3; 24]), Err(ArmError::MarkerLost { .. })), "a NaN marker is a lost marker");
    mode.store(2, Ordering::SeqCst);
    let e = arm.apply(&[0.3; 24]).unwrap_err();
    assert!(e.to_string().contains("jumped"), "{e}");
    mode.store(3, Ordering::SeqCst);
    assert!(matches!(arm.apply(&[0.3; 24]), Err(ArmError::MarkerLost { .. })), "a silent marker is a lost marker");
    // Hold re-sends the last command that was answered and calls the emergency stop.
    arm.hold().unwrap();
    std::thread::sleep(Duration::from_millis(100));
    assert_eq!(received.lock().unwrap().last().unwrap(), &late);
    line.clear();
    estop_out.read_line(&mut line).unwrap();
    assert_eq!(line.trim(), "emergency_stop called");
    drop(estop);
    node.shutdown();
}

/// The topics `node` publishes, from the master's system state.
fn published_by(master: &str, node: &str) -> std::collections::BTreeSet<String> {
    use babble_ros::xmlrpc::{self, Value};
    let state = xmlrpc::call(master, "getSystemState", &[Value::from("/babble_test")], Duration::from_secs(2));
    let Ok(state) = state else { return Default::default() };
    let publishers = state.as_array().and_then(|a| a.get(2)).and_then(Value::as_array).and_then(|s| s.first());
    publishers
        .and_then(Value::as_array)
        .unwrap_or(&[])
        .iter()
        .filter_map(|entry| {
            let e = entry.as_array()?;
            let topic = e.first()?.as_str()?;
            let nodes = e.get(1)?.as_array()?;
            nodes.iter().any(|n| n.as_str() == Some(node)).then(|| topic.to_string())
        })
        .collect()
}

/// Run `cmd` to the end, noting every topic babble's node publishes meanwhile.
fn run_watching_topics(ros: &Ros, cmd: &mut Command) -> (std::process::Output, std::collections::BTreeSet<String>) {
    let child = cmd.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let watcher = {
        let (done, master) = (done.clone(), ros.uri());
        std::thread::spawn(move || {
            let mut seen = std::collections::BTreeSet::new();
            while !done.load(std::sync::atomic::Ordering::SeqCst) {
                seen.extend(published_by(&master, "/babble"));
                std::thread::sleep(Duration::from_millis(100));
            }
            seen
        })
    };
    let out = child.wait_with_output().unwrap();
    done.store(true, std::sync::atomic::Ordering::SeqCst);
    (out, watcher.join().unwrap())
}

/// Issue 18's live view: while live-smoke runs against `babble sim-arm --ros`,
/// Debian's rostopic receives babble's markers and progress (genpy decodes them and
/// checks their md5sums); every marker seen live is in the run's MCAP logs; with
/// `live_topics = false` babble advertises the command topic alone.
#[test]
fn the_live_view_is_on_ros_and_in_the_log_and_off_with_one_setting() {
    let _slot = shared();
    let ros = Ros::start();
    let _sim = ros.sim_arm();
    let dir = tempfile::tempdir().unwrap();

    // rostopic waits for the topics to appear, then takes three messages of each.
    let echo = |topic: &str| {
        ros.command("rostopic")
            .args(["echo", "-n", "3", topic])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let markers_echo = echo("/babble/markers");
    let progress_echo = echo("/babble/progress");
    // The static transform is latched: one message, whenever rostopic joins.
    let tf_echo = ros
        .command("rostopic")
        .args(["echo", "-n", "1", "/tf_static"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(2));
    let out = dir.path().join("live");
    let (o, topics) = run_watching_topics(&ros, &mut ros.babble_run(&out, &[]));
    assert!(o.status.success(), "live-smoke failed:\n{}", String::from_utf8_lossy(&o.stderr));
    for t in [
        "/musculature/command",
        "/babble/markers",
        "/babble/events",
        "/rosout",
        "/babble/progress",
        "/babble/metrics/error",
        "/tf_static",
    ] {
        assert!(topics.contains(t), "babble never published {t}: {topics:?}");
    }
    let markers = markers_echo.wait_with_output().unwrap();
    let progress = progress_echo.wait_with_output().unwrap();
    assert!(markers.status.success(), "rostopic echo /babble/markers: {}", String::from_utf8_lossy(&markers.stderr));
    assert!(progress.status.success(), "rostopic echo /babble/progress: {}", String::from_utf8_lossy(&progress.stderr));

    // rostopic's YAML, through genpy's types, as JSON.
    let to_json = |yaml: &[u8]| -> serde_json::Value {
        let mut py = Command::new("/usr/bin/python3")
            .args(["-c", "import sys, yaml, json; print(json.dumps([d for d in yaml.safe_load_all(sys.stdin) if d]))"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        std::io::Write::write_all(py.stdin.as_mut().unwrap(), yaml).unwrap();
        drop(py.stdin.take());
        let o = py.wait_with_output().unwrap();
        assert!(o.status.success());
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let live_markers = to_json(&markers.stdout);
    let live_progress = to_json(&progress.stdout);
    // rviz's fixed frame base_link has a transform: world → base_link, identity.
    let tf = tf_echo.wait_with_output().unwrap();
    assert!(tf.status.success(), "rostopic echo /tf_static: {}", String::from_utf8_lossy(&tf.stderr));
    let tf = to_json(&tf.stdout);
    let t = &tf[0]["transforms"][0];
    assert_eq!(
        (t["header"]["frame_id"].as_str(), t["child_frame_id"].as_str()),
        (Some("world"), Some("base_link")),
        "{tf}"
    );
    assert_eq!(t["transform"]["rotation"]["w"], 1.0, "{tf}");
    assert_eq!(live_markers.as_array().unwrap().len(), 3, "{live_markers}");
    assert_eq!(live_progress.as_array().unwrap().len(), 3, "{live_progress}");
    for p in live_progress.as_array().unwrap() {
        let status = &p["status"][0];
        assert!(status["name"].as_str().unwrap().starts_with("babble: "), "{p}");
        let keys: Vec<&str> = status["values"].as_array().unwrap().iter().map(|v| v["key"].as_str().unwrap()).collect();
        assert_eq!(keys, ["stage", "done", "total", "unit", "commands", "robot_time_s", "remaining_s", "error_m"]);
    }

    // genpy's md5sums are the ones babble's logs carry; every marker seen live is logged.
    let md5s = ros.output(
        "/usr/bin/python3",
        &["-c", "from visualization_msgs.msg import MarkerArray as M\nfrom diagnostic_msgs.msg import DiagnosticArray as D\nprint(M._md5sum, D._md5sum)"],
    );
    let mut logged: Vec<(String, i64, i64, Vec<[f64; 3]>)> = Vec::new();
    let mut md5_logged = std::collections::BTreeSet::new();
    for stage in ["goal-space", "goal-babbling", "outlier-cut"] {
        babble_log::read::scan_file(&out.join(stage).join("arm.mcap"), &mut |m| {
            if ["/babble/markers", "/babble/progress"].contains(&m.channel.topic.as_str()) {
                md5_logged.insert(m.channel.md5sum.clone().unwrap_or_default());
            }
            if m.channel.topic == "/babble/markers" {
                for k in babble_log::decode::marker_array(m.data).map_err(babble_log::read::VisitError::decode(&m))? {
                    logged.push((k.ns, k.id as i64, k.kind as i64, k.points));
                }
            }
            Ok(())
        })
        .unwrap();
    }
    let genpy: std::collections::BTreeSet<String> = md5s.split_whitespace().map(String::from).collect();
    assert_eq!(md5_logged, genpy, "the logs' md5sums are genpy's");
    let mut namespaces = std::collections::BTreeSet::new();
    for array in live_markers.as_array().unwrap() {
        for k in array["markers"].as_array().unwrap() {
            let points: Vec<[f64; 3]> = k["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| [p["x"].as_f64().unwrap(), p["y"].as_f64().unwrap(), p["z"].as_f64().unwrap()])
                .collect();
            let key =
                (k["ns"].as_str().unwrap().to_string(), k["id"].as_i64().unwrap(), k["type"].as_i64().unwrap(), points);
            assert_eq!(k["header"]["frame_id"], "base_link");
            // The colour legend is for live viewers only (a log's viewer has the README).
            if key.0 == babble_ros::live::LEGEND_NS {
                assert_eq!(k["text"].as_str(), Some(babble_ros::live::LEGEND), "{k}");
                namespaces.insert(key.0);
                continue;
            }
            assert!(
                logged.contains(&key),
                "marker {} {} (type {}, {} points) seen live is not in the logs",
                key.0,
                key.1,
                key.2,
                key.3.len()
            );
            namespaces.insert(key.0);
        }
    }
    assert!(
        namespaces.iter().any(|ns| ns == "reached") && namespaces.contains(babble_ros::live::LEGEND_NS),
        "the live markers hold the cloud of reached positions and the legend: {namespaces:?}"
    );

    // Off with one setting: the command topic and nothing else.
    let quiet = dir.path().join("quiet");
    let (o, topics) = run_watching_topics(
        &ros,
        &mut ros.babble_run(&quiet, &["--only", "goal-space", "--set", "arm.ros.live_topics=false"]),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(topics, std::collections::BTreeSet::from(["/musculature/command".to_string()]));
}

impl Ros {
    /// `babble sim-arm --ros` with extra flags (e.g. `--start-pressure 0`).
    fn sim_arm_with(&self, extra: &[&str]) -> Node {
        let mut c = self.command(env!("CARGO_BIN_EXE_babble"));
        c.args(["sim-arm", "--ros", "--master", &self.uri()])
            .args(if extra.contains(&"--rate") { &[][..] } else { &["--rate", "200"][..] })
            .args(extra);
        Node::ready(c, "sim-arm")
    }
}

impl Node {
    /// Spawn `command` and return once its first line of output says it is ready.
    fn ready(mut command: Command, what: &str) -> Node {
        let mut child = command.stdout(Stdio::piped()).stderr(Stdio::inherit()).spawn().unwrap();
        let mut line = String::new();
        BufReader::new(child.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
        assert!(line.contains("ready"), "{what}: {line}");
        Node(child)
    }
}

/// Wait until `path` exists (a stage has started recording), then `extra` longer.
fn wait_for(path: &Path, extra: Duration) {
    let deadline = Instant::now() + Duration::from_secs(60);
    while !path.exists() {
        assert!(Instant::now() < deadline, "{} never appeared", path.display());
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(extra);
}

/// Issue 25: the arm node is killed during goal babbling three times and comes back
/// at home, deflated (0 MPa) and moved by another client (0.35 MPa); after each,
/// `--resume`'s first live command is within `max_step` of the pressures the arm
/// reports, not of the log's last command, and the log says it re-based there.
#[test]
fn after_an_arm_restart_resume_steps_from_the_pressures_the_arm_reports() {
    let _slot = shared();
    let ros = Ros::start();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("restarts");
    let max_step = 0.05;
    let sets = [
        "--set",
        "arm.safety.max_step=0.05",
        "--set",
        "goal-space.n_postures=40",
        "--set",
        "goal-babbling.samples=900",
        "--set",
        "goal-babbling.eval_every=900",
    ];
    let gb = out.join("goal-babbling");
    let mut sim = ros.sim_arm();
    let run = ros.babble_run(&out, &[&sets[..], &["--only", "goal-space"]].concat()).output().unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));

    let home = babble_arm::sim::preset::paper_home().to_vec();
    let restarts: [(&str, Vec<f64>); 3] =
        [("at home", home), ("deflated", vec![0.0; 24]), ("moved by another client", vec![0.35; 24])];
    for (k, (how, _)) in restarts.iter().enumerate() {
        let resume: &[&str] = if k == 0 { &[] } else { &["--resume"] };
        let child = ros
            .babble_run(&out, &[&sets[..], resume].concat())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let segment = babble_log::segment_path(&gb, "arm", k);
        wait_for(&segment, Duration::from_secs(2));
        sim.kill();
        let o = child.wait_with_output().unwrap();
        assert!(!o.status.success(), "goal babbling must stop when the arm goes away");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!stderr.contains("panicked"), "{stderr}");
        sim = match *how {
            "deflated" => ros.sim_arm_with(&["--start-pressure", "0"]),
            _ => ros.sim_arm(),
        };
        if *how == "moved by another client" {
            let client = root().join("tests/ros/arm_client.py");
            ros.output("/usr/bin/python3", &[client.to_str().unwrap(), "0.35"]);
        }
    }
    let o = ros.babble_run(&out, &[&sets[..], &["--resume"]].concat()).output().unwrap();
    assert!(o.status.success(), "the last --resume failed:\n{}", String::from_utf8_lossy(&o.stderr));

    for (k, (how, reported)) in restarts.iter().enumerate() {
        let rec = babble_log::read_recording(&babble_log::segment_path(&gb, "arm", k + 1)).unwrap();
        let first = &rec.interactions[0];
        let rebased =
            first.rebased_from.as_ref().unwrap_or_else(|| panic!("{how}: no rebase before segment {}", k + 1));
        assert!(rebased.iter().zip(reported).all(|(a, b)| (a - b).abs() < 1e-9), "{how}: re-based on {rebased:?}");
        let step = first.command.iter().zip(reported).map(|(c, r)| (c - r).abs()).fold(0.0, f64::max);
        assert!(step <= max_step + 1e-9, "{how}: the first live command is {step} MPa from the arm's pressures");
        // And every later command of the segment stays within the bound of the one before.
        for pair in rec.interactions.windows(2) {
            let d = pair[0].command.iter().zip(&pair[1].command).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(d <= max_step + 1e-9 || pair[1].rebased_from.is_some(), "{how}: a step of {d} MPa");
        }
    }
    // The whole stage, all four segments, replays to the same tables without ROS.
    let replayed = dir.path().join("replayed");
    let source = format!("replay:{}", out.display());
    let replay_args = ["run", "pipelines/live-smoke.toml", "--out", replayed.to_str().unwrap(), "--arm", &source, "-q"];
    let o = babble(&[&replay_args[..], &sets[..]].concat());
    assert!(o.ok, "{}", o.stderr);
    let original = common::table_hashes(&gb);
    assert_eq!(common::table_hashes(&replayed.join("goal-babbling")), original);
    sim.kill();
}

/// Issue 25: one arm, one driver. While a run drives the arm, a second run (another
/// `--out`) is refused before it sends anything, naming the driver; a node that takes
/// babble's name makes the master shut babble down, and babble stops with that reason
/// instead of driving on.
#[test]
fn a_second_driver_is_refused_and_a_shutdown_from_the_master_stops_the_run() {
    let _slot = shared();
    let ros = Ros::start();
    let _sim = ros.sim_arm();
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("first");
    let child = ros.babble_run(&first, &[]).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    wait_for(&first.join("goal-space/arm.mcap"), Duration::from_secs(1));
    let second = dir.path().join("second");
    let o = ros.babble_run(&second, &[]).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "a second driver was let in");
    assert!(stderr.contains("already published by /babble") && stderr.contains("one driver"), "{stderr}");
    // It sent nothing: no command in any log it may have opened.
    let sent: usize = ["goal-space", "goal-babbling"]
        .iter()
        .filter_map(|s| babble_log::read_recording(&second.join(s).join("arm.mcap")).ok())
        .map(|r| r.interactions.len())
        .sum();
    assert_eq!(sent, 0);
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "the first run was disturbed:\n{}", String::from_utf8_lossy(&o.stderr));

    // A node registering as /babble while babble runs: the master tells babble to shut down.
    let third = dir.path().join("third");
    let child = ros.babble_run(&third, &[]).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    wait_for(&third.join("goal-space/arm.mcap"), Duration::from_secs(1));
    let mut impostor = ros
        .command("/usr/bin/python3")
        .args(["-c", "import rospy, time; rospy.init_node('babble', disable_signals=True); time.sleep(30)"])
        .spawn()
        .unwrap();
    let o = child.wait_with_output().unwrap();
    let _ = impostor.kill();
    let _ = impostor.wait();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "babble drove on after the master told it to shut down");
    assert!(stderr.contains("told /babble to shut down") && !stderr.contains("panicked"), "{stderr}");
}

/// Issue 41: a driver that appears mid-stage (a rospy node of its own name publishing
/// the command topic) stops the run, named, within a measured time; the log records
/// it as an `arm/intruder` event, and `--resume` continues once the topic is babble's
/// alone.
#[test]
fn a_driver_that_appears_mid_stage_stops_the_run_naming_it_and_resume_continues() {
    let _slot = shared();
    let ros = Ros::start();
    let _sim = ros.sim_arm();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let child = ros.babble_run(&out, &[]).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    let gb = out.join("goal-babbling");
    wait_for(&gb.join("arm.mcap"), Duration::from_secs(1));
    let script = root().join("tests/ros/intruder.py");
    let mut intruder = ros
        .command("/usr/bin/python3")
        .args([script.to_str().unwrap(), "teleop", "10", "3"])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(intruder.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
    assert!(line.contains("advertised"), "the intruder did not start: {line}");
    let advertised = Instant::now();
    let o = child.wait_with_output().unwrap();
    let stopped = advertised.elapsed();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "babble drove on beside another driver");
    assert!(
        stderr.contains("another driver appeared")
            && stderr.contains("/teleop")
            && stderr.contains("rosnode kill /teleop")
            && stderr.contains("--resume")
            && !stderr.contains("panicked"),
        "{stderr}"
    );
    eprintln!("a second driver: babble stopped {:.0} ms after it advertised", stopped.as_secs_f64() * 1e3);
    assert!(stopped < Duration::from_secs(3), "noticed only after {stopped:?}");
    // The log says who, at the command it stopped on.
    let rec = babble_log::read_recording(&gb.join("arm.mcap")).unwrap();
    let failure = rec.interactions.iter().rev().find_map(|i| match &i.outcome {
        babble_log::Outcome::Failed(f) => Some(f.clone()),
        _ => None,
    });
    assert!(failure.as_deref().is_some_and(|f| f.contains("/teleop")), "{failure:?}");
    let _ = intruder.wait();
    // Gone again (it unregistered): --resume continues the stage from its log.
    let o = ros.babble_run(&out, &["--resume"]).output().unwrap();
    assert!(o.status.success(), "--resume after the intruder left:\n{}", String::from_utf8_lossy(&o.stderr));
}

/// Issue 25: subscribers that never read (a frozen viewer, a stuck rosbag) on every
/// topic of the arm node and of babble delay neither: live-smoke runs as fast as
/// without them and its commands are all answered.
#[test]
fn timing_subscribers_that_never_read_stall_neither_the_arm_node_nor_babble() {
    let _slot = alone();
    let ros = Ros::start();
    let _sim = ros.sim_arm();
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let o = ros.babble_run(&dir.path().join("free"), &[]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let free = started.elapsed();

    let topics = [
        "/musculature/state",
        "/hand_pose",
        "/training/state_data",
        "/musculature/command",
        "/babble/markers",
        "/babble/events",
        "/babble/progress",
        "/babble/metrics/*",
        "/rosout",
    ];
    let mut stalled = ros
        .command("/usr/bin/python3")
        .arg(root().join("tests/ros/stalled_subscriber.py"))
        .args(topics)
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(stalled.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
    assert!(line.starts_with("connected"), "{line}");
    std::thread::sleep(Duration::from_secs(3)); // the arm node's sockets fill meanwhile
    let started = Instant::now();
    let out = dir.path().join("stalled");
    let o = ros.babble_run(&out, &[]).output().unwrap();
    let slowed = started.elapsed();
    let _ = stalled.kill();
    let _ = stalled.wait();
    assert!(
        o.status.success(),
        "a subscriber that never reads stopped the run:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    println!("live-smoke: {:.1} s free, {:.1} s with stalled subscribers", free.as_secs_f64(), slowed.as_secs_f64());
    assert!(slowed.as_secs_f64() < 1.3 * free.as_secs_f64() + 3.0, "{slowed:?} against {free:?}");
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(common::statuses(&report).iter().all(|(_, s)| s == "ran"), "{report}");
}

/// `babble arm check` against `ros`: its checks as JSON, and whether it exited 0.
fn arm_check(ros: &Ros, extra: &[&str]) -> (bool, Vec<serde_json::Value>) {
    let out = ros
        .command(env!("CARGO_BIN_EXE_babble"))
        .args(["arm", "check", "--listen", "1.5", "--json"])
        .args(extra)
        .output()
        .unwrap();
    let checks: Vec<serde_json::Value> =
        serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&out.stderr)));
    (out.status.success(), checks)
}

fn failed(checks: &[serde_json::Value]) -> Vec<String> {
    checks.iter().filter(|c| c["status"] == "fail").map(|c| c["check"].as_str().unwrap().to_string()).collect()
}

/// The fix of the failed check named `name`, which must be the only failure.
fn only_failure<'a>(checks: &'a [serde_json::Value], name: &str) -> &'a serde_json::Value {
    assert_eq!(failed(checks), vec![name.to_string()], "{checks:#?}");
    let c = checks.iter().find(|c| c["check"] == name).unwrap();
    assert!(!c["fix"].as_str().unwrap().is_empty(), "a failure says what to do: {c}");
    c
}

/// Issue 28: the preflight passes on the rospy stand-in of the arm stack and on the
/// simulated arm node, and names each injected fault with its fix; it sends nothing.
#[test]
fn timing_arm_check_passes_on_a_healthy_arm_and_names_each_fault() {
    let _slot = alone();
    let ros = Ros::start();
    let master = ros.uri();

    // The rospy stand-in: everything passes, the frame is reported, and nothing was
    // published on the command topic (the stand-in would hold it).
    let stand_in = |extra: &[&str]| {
        let mut c = ros.command("/usr/bin/python3");
        c.arg(root().join("tests/ros/arm_stack.py")).args(extra);
        Node::ready(c, "arm_stack.py")
    };
    let mut arm = stand_in(&[]);
    let (ok, checks) = arm_check(&ros, &["--master", &master]);
    assert!(ok, "{checks:#?}");
    for name in ["master", "one driver", "topic /musculature/command", "topic /hand_pose", "marker visible", "home"] {
        assert!(checks.iter().any(|c| c["check"] == name && c["status"] == "pass"), "{name}: {checks:#?}");
    }
    let frame = checks.iter().find(|c| c["check"] == "marker frame").unwrap();
    assert!(frame["observed"].as_str().unwrap().contains("base_link"), "{frame}");
    assert_eq!(ros.output("rostopic", &["info", "/musculature/command"]).matches("* /babble").count(), 0);
    // A pipeline that expects another frame, and an active learner whose reach is elsewhere.
    let pipeline = ["--pipeline", "pipelines/live-smoke.toml", "--set"];
    let m = format!("arm.ros.master_uri={master}");
    let (ok, checks) = arm_check(&ros, &[&pipeline[..], &[&m, "--set", "arm.ros.pose_frame=camera"]].concat());
    assert!(!ok);
    assert!(only_failure(&checks, "marker frame")["fix"].as_str().unwrap().contains("camera"));
    let reach = "arm.ros.reach={ base = [1.0, 1.0, 1.0], radius = 0.2 }";
    let (ok, checks) = arm_check(&ros, &[&pipeline[..], &[&m, "--set", reach]].concat());
    assert!(!ok);
    only_failure(&checks, "reach");
    arm.stop("TERM");
    // An arm stack built from other .msg files: same type name, another md5sum.
    let mut arm = stand_in(&["--bad-md5"]);
    let (ok, checks) = arm_check(&ros, &["--master", &master]);
    assert!(!ok);
    assert!(only_failure(&checks, "connection /musculature/state")["fix"].as_str().unwrap().contains("md5sum"));
    arm.stop("TERM");

    // The simulated arm node, healthy, then with each fault.
    let mut sim = ros.sim_arm();
    let (ok, checks) = arm_check(&ros, &["--master", &master]);
    assert!(ok, "{checks:#?}");
    sim.stop("INT");
    for (fault, check, says) in [
        ("no-pose", "topic /hand_pose", "no node publishes it"),
        ("no-state", "topic /musculature/state", "no node publishes it"),
        ("wrong-pose-type", "topic /hand_pose", "geometry_msgs/Point"),
        ("nan-marker", "marker visible", "NaN"),
        ("frozen-marker", "marker live", "all exactly"),
    ] {
        let mut sim = ros.sim_arm_with(&["--fault", fault]);
        let (ok, checks) = arm_check(&ros, &["--master", &master]);
        assert!(!ok, "{fault}: {checks:#?}");
        let c = only_failure(&checks, check);
        assert!(c["observed"].as_str().unwrap().contains(says), "{fault}: {c}");
        sim.stop("INT");
    }
    // A slow publisher, against the live-smoke pipeline's 40 Hz commands.
    let mut slow = ros.sim_arm_with(&["--rate", "20"]);
    let (ok, checks) = arm_check(&ros, &[&pipeline[..], &[&m]].concat());
    assert!(!ok);
    let failures = failed(&checks);
    assert!(failures.contains(&"rate /hand_pose".to_string()), "{checks:#?}");
    assert!(failures.iter().all(|f| f.starts_with("rate ")), "{checks:#?}");
    slow.stop("INT");
    // No master at all.
    drop(ros);
    let out = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(["arm", "check", "--master", &master, "--json"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let checks: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    only_failure(&checks, "master");
}

/// Issue 43: an arm that is not the paper's robot, over ROS. `babble sim-arm --ros
/// --plant spatial --preset 3` serves the rehearsal arm of 8 muscles and a 0.6 m reach
/// on the paper arm's topics; a pipeline declaring it (`preset = "rehearsal"`, its
/// muscles and home in [arm.ros]) runs every paper stage over ROS, and the run, its
/// report and ledger, CMA-ES's population and the muscle labels describe that arm.
/// Without its muscles the same pipeline is refused before anything moves.
#[test]
fn another_arm_over_ros_is_described_as_that_arm_and_an_undescribed_one_is_refused() {
    let _slot = shared();
    let ros = Ros::start();
    let _sim = ros.sim_arm_with(&["--plant", "spatial", "--preset", "3"]);
    let dir = tempfile::tempdir().unwrap();
    let described = r#"
muscles = ["muscle_1", "muscle_2", "muscle_3", "muscle_4", "muscle_5", "muscle_6", "muscle_7", "muscle_8"]
home = [0.2, 0.2, 0.3, 0.1, 0.15, 0.25, 0.15, 0.25]
reach = { base = [0.0, 0.0, 0.0], radius = 0.6 }
"#;
    let pipeline = |arm_ros: &str| {
        format!(
            r#"seed = 7
[arm]
plant = "ros"
preset = "rehearsal"
[arm.safety]
max_step = 0.2
max_rate_hz = 40.0
[arm.ros]
settle = 0.01
window = 0.01
command_rate_hz = 40.0
{arm_ros}
[stages.repeatability]
postures = 4
repeats = 3
[stages.goal-space]
n_postures = 200
grid_spacing = 0.08
[stages.goal-babbling]
samples = 600
eval_every = 300
feedback_steps = 5
[stages.outlier-cut]
[stages.cma-babbling]
n_goals = 2
trials = 2
max_generations = 4
[stages.gmm-fit]
components_max = 2
draws = 20
[stages.gmm-evaluate]
[stages.figures]
"#
        )
    };
    let file = dir.path().join("undescribed.toml");
    std::fs::write(&file, pipeline("")).unwrap();
    let o = ros.babble_pipeline(file.to_str().unwrap(), &dir.path().join("refused"), &[]).output().unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && e.contains("[arm.ros] muscles") && e.contains("preset = \"rehearsal\""), "{e}");

    let file = dir.path().join("rehearsal.toml");
    std::fs::write(&file, pipeline(described)).unwrap();
    let out = dir.path().join("run");
    let o = ros.babble_pipeline(file.to_str().unwrap(), &out, &[]).output().unwrap();
    assert!(o.status.success(), "the rehearsal arm over ROS:\n{}", String::from_utf8_lossy(&o.stderr));
    let run: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(run["arm"], "ros:rehearsal");
    let record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("cma-babbling/stage.json")).unwrap()).unwrap();
    assert_eq!(record["config"]["popsize"], 10, "4 + ⌊3 ln 8⌋: {}", record["config"]);

    let o = babble(&["report", out.to_str().unwrap(), "--json"]);
    assert!(o.ok, "babble report: {}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    let ledger =
        |element: &str| report["ledger"].as_array().unwrap().iter().find(|e| e["element"] == element).unwrap().clone();
    assert_eq!(
        (ledger("the arm")["run"].clone(), ledger("the arm")["agrees"].clone()),
        ("ros:rehearsal".into(), false.into())
    );
    assert_eq!(ledger("population λ")["run"], "10 candidates");
    // Its muscles by its own names: none of the paper's Table I.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap().to_lowercase();
    for paper_only in ["serratus", "supinator", "deltoid", "biceps"] {
        assert!(!md.contains(paper_only), "the report names a PAM muscle ({paper_only})");
    }
    let rows = report["rows"].as_array().unwrap();
    if let Some(pair) = rows.iter().find(|r| r["quantity"] == "largest covariance change: muscle pair") {
        assert!(pair["run"].as_str().unwrap().contains("muscle_"), "{pair}");
    }
}

/// Issue 44: the MuJoCo myoArm served over ROS (`babble sim-arm --ros --pipeline
/// pipelines/myoarm.toml`) and driven as a ROS arm described in its own unit and range:
/// every command goes out, and is recorded, as an activation in [0, 1], none held to
/// the PAM arm's 0.4 MPa; the tables say so in their metadata.
#[test]
fn the_myoarm_over_ros_is_driven_in_its_own_unit_and_range() {
    let _slot = shared();
    let o = babble(&["arm", "info", "--pipeline", "pipelines/myoarm.toml", "--json"]);
    assert!(o.ok, "the myoArm (MuJoCo from tests/run's venv, MUJOCO_DIR): {}", o.stderr);
    let info: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    let names: Vec<String> = info["muscles"].as_array().unwrap().iter().map(|m| m["name"].to_string()).collect();
    let reach = &info["reach"];
    let ros = Ros::start();
    let _sim = ros.sim_arm_with(&["--pipeline", "pipelines/myoarm.toml"]);
    let dir = tempfile::tempdir().unwrap();
    // The node holds each command until the hand is still (up to 10 s of simulated time,
    // about 0.1 s of wall time): the adapter waits that out before it observes.
    let pipeline = format!(
        r#"seed = 9
[arm]
plant = "ros"
preset = "myoarm"
[arm.safety]
max_rate_hz = 4.0
[arm.ros]
settle = 0.2
window = 0.02
command_rate_hz = 4.0
unit = "activation"
range = [0.0, 1.0]
muscles = [{}]
home = {}
reach = {{ base = {}, radius = {} }}
[stages.repeatability]
postures = 3
repeats = 2
[stages.goal-space]
n_postures = 40
grid_spacing = 0.2
"#,
        names.join(", "),
        info["home"],
        reach["base"],
        reach["radius"]
    );
    let file = dir.path().join("myoarm-ros.toml");
    std::fs::write(&file, pipeline).unwrap();
    let out = dir.path().join("run");
    let o = ros.babble_pipeline(file.to_str().unwrap(), &out, &[]).output().unwrap();
    assert!(o.status.success(), "the myoArm over ROS:\n{}", String::from_utf8_lossy(&o.stderr));
    let run: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(run["arm"], "ros:myoarm");
    let (postures, provenance) =
        babble_schemas::read_table(&out.join("goal-space/postures.parquet"), &POSTURES).unwrap();
    assert_eq!(provenance.commands, babble_schemas::Commands { unit: "activation".into(), range: [0.0, 1.0] });
    let q = postures.get(babble_schemas::goal_space::postures::Q_SENT).unwrap().flat().to_vec();
    assert!(q.iter().all(|v| (0.0..=1.0).contains(v)), "a command outside [0, 1]");
    let above = q.iter().filter(|v| **v > 0.4).count();
    assert!(above > q.len() / 3, "{above} of {} commands above 0.4: held to the PAM arm's range?", q.len());
}
