//! The ROS adapter's per-command overhead: publish a command → its observation back,
//! after its echo, with no settle time or averaging window, against `babble sim-arm`'s node running
//! in-process at 1 kHz on a private `rosmaster --core` (Debian's ros-core, installed
//! by tests/run). The sim node's tick (≤ 1 ms) and its equilibrium solve (~10 µs)
//! are part of the figure; everything else is XML-RPC-free TCPROS on loopback.
//! Run: `cargo test --release --bench ros_adapter`.

use std::process::{Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use babble_arm::Plant;
use babble_ros::sim_node::{SimNodeOptions, run};
use babble_ros::{RosArm, RosConfig};

#[path = "results.rs"]
mod results;

fn main() {
    if !std::path::Path::new("/usr/bin/rosmaster").exists() {
        eprintln!("ros_adapter: Debian's ros-core is not installed (tests/run installs it); nothing measured");
        std::process::exit(1);
    }
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let home = std::env::temp_dir().join(format!("babble-bench-ros-{port}"));
    let mut master = Command::new("rosmaster")
        .args(["--core", "-p", &port.to_string()])
        .env("ROS_HOME", &home)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        std::thread::sleep(Duration::from_millis(50));
    }
    let ros =
        RosConfig { master_uri: format!("http://127.0.0.1:{port}"), settle: 0.0, window: 0.0, ..RosConfig::default() };
    let stop = Arc::new(AtomicBool::new(false));
    let (node_ros, node_stop) = (ros.clone(), stop.clone());
    let node = std::thread::spawn(move || {
        let plant = babble_arm::open_plant("sim", "paper", 1).unwrap();
        let options =
            SimNodeOptions { ros: node_ros, node_name: "/sim_arm".into(), rate_hz: 1000.0, start: None, fault: None };
        run(plant, &options, &node_stop, &mut |_| {}).unwrap();
    });
    let mut arm = RosArm::connect(&ros).expect("the in-process sim node");
    let home_q = arm.info().home.clone();
    let mut times = Vec::new();
    for k in 0..400 {
        let q: Vec<f64> = home_q.iter().map(|h| h + 0.02 * ((k % 5) as f64 - 2.0)).collect();
        let t = Instant::now();
        arm.apply(&q).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let mean = times.iter().sum::<f64>() / times.len() as f64;
    let p = |q: f64| times[((times.len() - 1) as f64 * q) as usize];
    println!("ROS adapter, publish → observation (settle 0, window 0; sim node at 1 kHz), {} commands:", times.len());
    println!(
        "  mean {mean:.2} ms   p50 {:.2} ms   p90 {:.2} ms   p99 {:.2} ms   max {:.2} ms",
        p(0.5),
        p(0.9),
        p(0.99),
        p(1.0)
    );
    println!("  of the 200 ms command period at the paper's 5 Hz: {:.1} %", 100.0 * mean / 200.0);
    results::record(
        "ros_adapter",
        serde_json::json!({
            "commands": times.len(), "mean_ms": mean, "p50_ms": p(0.5), "p90_ms": p(0.9),
            "p99_ms": p(0.99), "max_ms": p(1.0),
        }),
    );
    stop.store(true, Ordering::SeqCst);
    drop(arm);
    let _ = node.join();
    let _ = master.kill();
    let _ = master.wait();
    let _ = std::fs::remove_dir_all(home);
}
