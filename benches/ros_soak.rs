//! A soak over ROS: goal babbling through the whole live path (safety layer, view,
//! recorder, ROS adapter, TCPROS) against `babble sim-arm --ros` on a private
//! `rosmaster --core`, at the fastest rate the pair sustains, for many commands. The
//! babble process's RSS and thread count are sampled from /proc every 2 s (0.5 s on a
//! short soak); its command
//! count comes from its own live progress topic. Memory may grow only by what the
//! stage's output tables hold; threads must stay flat; every command must be answered.
//!
//!   cargo test --release --bench ros_soak                          # CI: 10 000 commands
//!   BABBLE_SOAK_COMMANDS=50000 cargo test --release --bench ros_soak   # the documented soak

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use babble_log::Outcome;
use babble_ros::{Node, NodeConfig};
use babble_schemas::goal_babbling::{EVALUATION, MODEL, SAMPLES};

#[path = "results.rs"]
mod results;

/// Kills its process on drop, so a failing soak leaves nothing running.
struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// (RSS in kB, threads) of process `pid`.
fn status(pid: u32) -> Option<(u64, u64)> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let field = |name: &str| {
        text.lines().find_map(|l| l.strip_prefix(name)).and_then(|v| v.split_whitespace().next()?.parse().ok())
    };
    Some((field("VmRSS:")?, field("Threads:")?))
}

#[derive(Debug, Clone, Copy)]
struct Sample {
    wall: f64,
    commands: u64,
    rss_kb: u64,
    threads: u64,
}

fn main() {
    if !Path::new("/usr/bin/rosmaster").exists() {
        eprintln!("ros_soak: Debian's ros-core is not installed (tests/run installs it); nothing measured");
        std::process::exit(1);
    }
    let commands: u64 = std::env::var("BABBLE_SOAK_COMMANDS").ok().and_then(|v| v.parse().ok()).unwrap_or(10_000);
    let babble = env!("CARGO_BIN_EXE_babble");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let work = tempfile::tempdir().unwrap();
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let master = format!("http://127.0.0.1:{port}");
    let env = |c: &mut Command| {
        c.env("ROS_MASTER_URI", &master).env("ROS_HOME", work.path()).env("ROS_LOG_DIR", work.path()).current_dir(root);
    };
    let mut c = Command::new("rosmaster");
    env(&mut c);
    let _master = Killed(
        c.args(["--core", "-p", &port.to_string()]).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap(),
    );
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut c = Command::new(babble);
    env(&mut c);
    let mut sim = Killed(
        c.args(["sim-arm", "--ros", "--rate", "1000", "--master", &master]).stdout(Stdio::piped()).spawn().unwrap(),
    );
    let mut line = String::new();
    BufReader::new(sim.0.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
    assert!(line.contains("ready"), "sim-arm: {line}");

    // As fast as the sim node answers: no settle time, a 1 ms window, no rate cap below 1 kHz.
    let out = work.path().join("run");
    let out_s = out.display().to_string();
    let fast = [
        format!("arm.ros.master_uri={master}"),
        "arm.ros.settle=0".into(),
        "arm.ros.window=0.001".into(),
        "arm.ros.command_rate_hz=1000".into(),
        "arm.safety.max_rate_hz=1000".into(),
        format!("goal-babbling.samples={commands}"),
        format!("goal-babbling.eval_every={commands}"),
    ];
    let run = |only: &str| {
        let mut c = Command::new(babble);
        env(&mut c);
        c.args(["run", "pipelines/live-smoke.toml", "--out", &out_s, "--quiet", "--only", only]);
        for s in &fast {
            c.args(["--set", s]);
        }
        c
    };
    let o = run("goal-space").output().unwrap();
    assert!(o.status.success(), "goal-space: {}", String::from_utf8_lossy(&o.stderr));

    // babble's own progress topic says how many commands it has answered.
    let node = Node::start(&NodeConfig {
        master_uri: master.clone(),
        name: "/soak_watch".into(),
        host: "127.0.0.1".into(),
        timeout: Duration::from_secs(2),
    })
    .unwrap();
    let progress = node.subscribe("/babble/progress", &babble_log::ros1::DIAGNOSTIC_ARRAY).unwrap();
    let answered = Arc::new(AtomicU64::new(0));
    let watcher = {
        let answered = answered.clone();
        std::thread::spawn(move || {
            while let Ok(m) = progress.rx.recv() {
                if let Ok((_, s)) = babble_log::decode::diagnostic_array(&m.data)
                    && let Some((_, v)) = s.first().and_then(|s| s.values.iter().find(|(k, _)| k == "commands"))
                {
                    answered.store(v.parse().unwrap_or(0), Ordering::Relaxed);
                }
            }
        })
    };

    let started = Instant::now();
    let mut stage = Killed(run("goal-babbling").stderr(Stdio::piped()).spawn().unwrap());
    let pid = stage.0.id();
    let samples = Arc::new(Mutex::new(Vec::<Sample>::new()));
    // Every 2 s on a long soak, every 0.5 s on CI's short one.
    let every = Duration::from_millis(if commands >= 20_000 { 2000 } else { 500 });
    loop {
        std::thread::sleep(every);
        if let Some(status) = stage.0.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(stage.0.stderr.as_mut().unwrap(), &mut err).unwrap();
            assert!(status.success(), "goal-babbling over ROS failed:\n{err}");
            break;
        }
        if let Some((rss_kb, threads)) = status(pid) {
            let s = Sample {
                wall: started.elapsed().as_secs_f64(),
                commands: answered.load(Ordering::Relaxed),
                rss_kb,
                threads,
            };
            samples.lock().unwrap().push(s);
        }
    }
    let wall = started.elapsed().as_secs_f64();
    node.shutdown();
    drop(watcher);
    sim.0.kill().ok();

    let samples = samples.lock().unwrap().clone();
    // While the stage babbles: from its first tenth (start-up allocations behind it) to
    // before its last samples (the evaluation and the tables it then writes are not growth).
    let live: Vec<&Sample> =
        samples.iter().filter(|s| s.commands >= commands / 10 && s.commands <= commands * 95 / 100).collect();
    assert!(live.len() >= 3, "too few samples of a running stage ({} in {wall:.0} s): lengthen the soak", live.len());
    let (first, last) = (live[0], live[live.len() - 1]);

    let rec = babble_log::read_recording(&out.join("goal-babbling/arm.mcap")).unwrap();
    let failed = rec.interactions.iter().filter(|i| matches!(i.outcome, Outcome::Failed(_))).count();
    let total = rec.interactions.len() as u64;
    let mut table_bytes = 0usize;
    for schema in [&SAMPLES, &MODEL, &EVALUATION] {
        let (t, _) = babble_schemas::read_table(&out.join("goal-babbling").join(schema.file_name()), schema).unwrap();
        table_bytes += t.value_bytes();
    }
    let per_command_tables = table_bytes as f64 / total as f64;
    let grown = (last.rss_kb as f64 - first.rss_kb as f64) * 1024.0;
    let per_command_rss = grown / (last.commands - first.commands).max(1) as f64;
    let threads_max = live.iter().map(|s| s.threads).max().unwrap();
    let robot_h = total as f64 / 5.0 / 3600.0;

    println!("ROS soak: goal babbling over ROS against babble sim-arm --ros (sim node at 1 kHz):");
    println!(
        "  {total} commands in {wall:.0} s ({:.0} Hz) = {robot_h:.2} h of robot time at the paper's 5 Hz",
        total as f64 / wall
    );
    println!("  {:>10} {:>10} {:>12} {:>10} {:>8}", "wall s", "commands", "robot time", "RSS MB", "threads");
    for s in [first, last] {
        let robot = babble_arm::annotation::clock_time(s.commands as f64 / 5.0);
        println!(
            "  {:>10.1} {:>10} {:>12} {:>10.1} {:>8}",
            s.wall,
            s.commands,
            robot,
            s.rss_kb as f64 / 1024.0,
            s.threads
        );
    }
    println!(
        "  RSS growth {:.0} B per command; the output tables hold {:.0} B per command ({:.1} MB in all): ratio {:.2}",
        per_command_rss,
        per_command_tables,
        table_bytes as f64 / 1e6,
        per_command_rss / per_command_tables
    );
    println!(
        "  threads: {} at start, {} at end, {threads_max} at most; unanswered commands: {}, failed: {failed}",
        first.threads, last.threads, rec.unanswered
    );
    let at = |s: &Sample| serde_json::json!({ "wall_s": s.wall, "commands": s.commands, "rss_mb": s.rss_kb as f64 / 1024.0, "threads": s.threads });
    results::record(
        "ros_soak",
        serde_json::json!({
            "requested": commands, "commands": total, "wall_s": wall, "rate_hz": total as f64 / wall,
            "robot_h": robot_h, "first": at(first), "last": at(last), "threads_max": threads_max,
            "rss_per_command_b": per_command_rss, "tables_per_command_b": per_command_tables,
            "tables_mb": table_bytes as f64 / 1e6, "ratio": per_command_rss / per_command_tables,
            "unanswered": rec.unanswered, "failed": failed,
        }),
    );
    assert_eq!(rec.unanswered, 0, "every command must be answered");
    assert_eq!(failed, 0, "no command may fail");
    assert!(total >= commands, "{total} commands for {commands} samples");
    assert!(last.threads <= first.threads, "threads grew from {} to {}", first.threads, last.threads);
    assert!(
        per_command_rss <= 1.1 * per_command_tables,
        "memory grew by {per_command_rss:.0} B per command, more than the {per_command_tables:.0} B the tables hold (+10 %)"
    );
}
