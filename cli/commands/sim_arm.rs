use std::io::Write;
use std::sync::atomic::AtomicBool;

use anyhow::{Result, bail};
use babble_ros::RosConfig;
use babble_ros::sim_node::{Fault, SimNodeOptions, run as run_node};
use clap::Args;

/// Run the simulated arm as a ROS 1 node: subscribes to /musculature/command, publishes
/// /musculature/state, /hand_pose and /training/state_data — what the real arm stack does.
#[derive(Args)]
pub struct SimArmArgs {
    /// Serve over ROS 1 (the only mode: the simulator is otherwise built into every stage).
    #[arg(long)]
    ros: bool,
    /// The simulated plant: `sim` (the PAM arm), or `spatial` / `planar` with the link
    /// count as --preset (rehearsal arms that are not the paper's).
    #[arg(long, default_value = "sim")]
    plant: String,
    /// Serve the simulated arm a pipeline's [arm] describes (e.g. a MuJoCo model:
    /// pipelines/myoarm.toml) instead of --plant and --preset.
    #[arg(long, conflicts_with_all = ["plant", "preset"])]
    pipeline: Option<std::path::PathBuf>,
    #[arg(long, default_value = "paper")]
    preset: String,
    /// ROS master; default $ROS_MASTER_URI, else http://127.0.0.1:11311.
    #[arg(long)]
    master: Option<String>,
    #[arg(long, default_value = "/sim_arm")]
    name: String,
    /// Address to bind and advertise.
    #[arg(long, default_value = "127.0.0.1")]
    host: String,
    /// Publications per second of state and pose (the arm stack: 100 Hz).
    #[arg(long, default_value_t = 100.0)]
    rate: f64,
    /// Noise seed of the simulated camera and regulators.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Every muscle's pressure when the arm comes up (MPa), instead of the home
    /// posture: 0 rehearses an arm that was deflated while a run was down.
    #[arg(long)]
    start_pressure: Option<f64>,
    /// Rehearse a broken arm stack: no-pose, no-state, wrong-pose-type, nan-marker,
    /// frozen-marker (a slow one: --rate).
    #[arg(long)]
    fault: Option<String>,
}

pub fn run(args: SimArmArgs) -> Result<()> {
    if !args.ros {
        bail!(
            "babble sim-arm serves the simulated arm over ROS 1: pass --ros (stages use the simulator directly otherwise)"
        );
    }
    if !(args.rate > 0.0 && args.rate <= 10_000.0) {
        bail!("--rate {}: give publications per second in (0, 10000]", args.rate);
    }
    let master =
        args.master.or_else(|| std::env::var("ROS_MASTER_URI").ok()).unwrap_or_else(|| "http://127.0.0.1:11311".into());
    let ros = RosConfig { master_uri: master.clone(), host: args.host, ..RosConfig::default() };
    let plant = match &args.pipeline {
        Some(path) => {
            let arm = babble_runner::Pipeline::load_arm(path, &[])?;
            if !arm.is_simulated() {
                bail!("--pipeline {}: its arm is `{}`, not a simulated one to serve", path.display(), arm.plant);
            }
            arm.open_plant(args.seed)?
        }
        None => babble_arm::open_plant(&args.plant, &args.preset, args.seed)?,
    };
    let [lo, hi] = plant.info().pressure_range;
    let start = match args.start_pressure {
        Some(p) if (lo..=hi).contains(&p) => Some(vec![p; plant.info().n_muscles()]),
        Some(p) => bail!("--start-pressure {p}: give a command in the arm's range [{lo}, {hi}] {}", plant.info().unit),
        None => None,
    };
    let fault = match args.fault.as_deref() {
        None => None,
        Some(name) => Some(
            Fault::parse(name)
                .ok_or_else(|| anyhow::anyhow!("--fault {name}: not a fault; valid: {}", Fault::NAMES.join(", ")))?,
        ),
    };
    let options = SimNodeOptions { ros, node_name: args.name.clone(), rate_hz: args.rate, start, fault };
    // Ctrl-C (see main) also ends the node's loop: it unregisters from the master.
    let stop = AtomicBool::new(false);
    let applied = run_node(plant, &options, &stop, &mut |node| {
        println!("sim-arm: {} ready on {master} (api {}), publishing at {} Hz", node.name(), node.api(), args.rate);
        let _ = std::io::stdout().flush();
    })?;
    println!("sim-arm: {applied} commands applied");
    Ok(())
}
