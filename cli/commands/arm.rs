use anyhow::{Context, Result, bail};
use babble_arm::{Arm, SafetyConfig, open_plant, repeatability};
use clap::{Args, Subcommand};

#[derive(Args)]
pub struct ArmArgs {
    #[command(subcommand)]
    command: ArmCommand,
}

#[derive(Args, Clone)]
struct PlantArgs {
    /// The arm a pipeline's [arm] describes (e.g. a MuJoCo model, pipelines/myoarm.toml),
    /// with its safety settings, instead of --plant and --preset. A file with only an
    /// [arm] table will do.
    #[arg(long, conflicts_with_all = ["plant", "preset"])]
    pipeline: Option<std::path::PathBuf>,
    /// Backend: `sim` (the simulated PAM arm), `planar` or `spatial` (N-link rehearsal arms).
    #[arg(long, default_value = "sim")]
    plant: String,
    /// Preset of the backend: `paper`, `stationary`, `paper-robot` or `file:PATH` for sim, the link count for planar.
    #[arg(long, default_value = "paper")]
    preset: String,
    /// Seed of the arm's noise streams.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

impl PlantArgs {
    fn open(&self) -> Result<Arm> {
        if let Some(path) = &self.pipeline {
            return Ok(babble_runner::Pipeline::load_arm(path, &[])?.open(self.seed)?);
        }
        let plant = open_plant(&self.plant, &self.preset, self.seed)?;
        Ok(Arm::new(plant, SafetyConfig::default()))
    }
}

#[derive(Subcommand)]
enum ArmCommand {
    /// Muscles, actuation range, command rate and home posture.
    Info {
        #[command(flatten)]
        plant: PlantArgs,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Send one command (from the home posture, through the safety layer) and print the observation as JSON.
    Forward {
        #[command(flatten)]
        plant: PlantArgs,
        /// Comma-separated pressures in MPa, one per muscle.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        pressures: Vec<f64>,
    },
    /// Preflight a ROS arm before any stage moves it: the master, the topics and their
    /// types, the rates, the marker, the muscles, the home posture, the reach. Sends no
    /// command. Exits non-zero when a check fails.
    Check {
        /// A pipeline with `plant = "ros"`: its [arm.ros] and [arm.safety] are checked,
        /// and the reach and goal box of an active stage.
        #[arg(long)]
        pipeline: Option<std::path::PathBuf>,
        /// Overrides of the pipeline, as `babble run --set`.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// Without --pipeline: the ROS master (default $ROS_MASTER_URI, else
        /// http://127.0.0.1:11311) and the default [arm.ros] settings.
        #[arg(long)]
        master: Option<String>,
        /// Seconds to listen to the state and pose topics.
        #[arg(long, default_value_t = 2.0)]
        listen: f64,
        #[arg(long)]
        json: bool,
    },
    /// Measure the arm's scale before any learning: the hand's workspace over random
    /// postures, its box, D and how long commands were held. Prints (or writes, --out) the
    /// `[arm.measured]` section that sets a pipeline's default lengths from it.
    Scale {
        #[command(flatten)]
        plant: PlantArgs,
        /// Random postures for the workspace (the goal-space stage's paper-sized 2000).
        #[arg(long, default_value_t = babble_runner::measured::ScaleOptions::default().postures)]
        postures: usize,
        /// The repeatability protocol's postures and repeats for D (0 postures: no D).
        #[arg(long, default_value_t = babble_runner::measured::ScaleOptions::default().repeat_postures)]
        repeat_postures: usize,
        #[arg(long, default_value_t = babble_runner::measured::ScaleOptions::default().repeats)]
        repeats: usize,
        /// Write the section to this file (a new file) instead of printing it.
        #[arg(long)]
        out: Option<std::path::PathBuf>,
        /// No progress bar.
        #[arg(short, long)]
        quiet: bool,
        /// Print the measurement as JSON.
        #[arg(long)]
        json: bool,
    },
    /// The paper's repeatability protocol: P random postures, each reached R times; prints D.
    Repeatability {
        #[command(flatten)]
        plant: PlantArgs,
        #[arg(long, default_value_t = 20)]
        postures: usize,
        #[arg(long, default_value_t = 20)]
        repeats: usize,
        #[arg(long)]
        json: bool,
    },
}

pub fn run(args: ArmArgs) -> Result<()> {
    match args.command {
        ArmCommand::Info { plant, json } => {
            let arm = plant.open()?;
            let info = arm.info();
            if json {
                println!("{}", serde_json::to_string_pretty(info)?);
                return Ok(());
            }
            println!("arm            {}", info.name);
            println!("muscles        {}", info.n_muscles());
            let unit = &info.unit;
            println!("command range  [{}, {}] {unit}", info.pressure_range[0], info.pressure_range[1]);
            println!("command rate   {} Hz", info.command_rate_hz);
            if let Some(reach) = info.reach {
                println!("reach          {:.4} m around {:?}", reach.radius, reach.base);
            }
            println!(
                "safety         max step {} {unit} per command, max rate {} Hz",
                arm.safety().max_step,
                arm.safety().max_rate_hz
            );
            println!();
            println!("{:<11} {:<26} {:>10}", "muscle", "label", format!("home ({unit})"));
            for (m, h) in info.muscles.iter().zip(&info.home) {
                println!("{:<11} {:<26} {:>10.3}", m.name, m.label, h);
            }
        }
        ArmCommand::Forward { plant, pressures } => {
            let mut arm = plant.open()?;
            let n = arm.info().n_muscles();
            if pressures.len() != n {
                bail!(
                    "--pressures has {} values but {} has {n} muscles; give one pressure (MPa) per muscle",
                    pressures.len(),
                    arm.info().name
                );
            }
            let steps = arm.reach(&pressures).context("the arm refused the command")?;
            let last = steps.last().expect("reach returns at least one step");
            let out = serde_json::json!({
                "t": last.observation.t,
                "x": last.observation.x,
                "q": last.observation.q,
                "sent": last.sent,
                "clamps": last.clamps,
                "commands": steps.len(),
            });
            println!("{}", serde_json::to_string_pretty(&out)?);
        }
        ArmCommand::Check { pipeline, sets, master, listen, json } => {
            return check(pipeline, &sets, master, listen, json);
        }
        ArmCommand::Scale { plant, postures, repeat_postures, repeats, out, quiet, json } => {
            let options =
                babble_runner::measured::ScaleOptions { postures, repeat_postures, repeats, seed: plant.seed };
            if let Some(out) = &out
                && out.exists()
            {
                bail!("--out {}: the file exists; babble writes the scale into a new file", out.display());
            }
            let mut arm = plant.open()?;
            let name = arm.info().name.clone();
            let by = match &plant.pipeline {
                Some(p) => format!("babble arm scale --pipeline {} --seed {}", p.display(), plant.seed),
                None => {
                    format!("babble arm scale --plant {} --preset {} --seed {}", plant.plant, plant.preset, plant.seed)
                }
            };
            let by = format!("{by} --postures {postures} --repeat-postures {repeat_postures} --repeats {repeats}");
            let scale = babble_runner::measured::measure(&mut arm, &options, by, !quiet)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&scale)?);
                return Ok(());
            }
            let text = babble_runner::measured::to_toml(&scale, &name);
            match out {
                Some(out) => {
                    babble_schemas::write_atomic(&out, text.as_bytes())?;
                    eprintln!("{}", out.display());
                }
                None => print!("{text}"),
            }
        }
        ArmCommand::Repeatability { plant, postures, repeats, json } => {
            if postures == 0 || repeats < 2 {
                bail!("--postures must be at least 1 and --repeats at least 2");
            }
            let mut arm = plant.open()?;
            let r = repeatability::measure(&mut arm, postures, repeats, plant.seed)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&r)?);
            } else {
                println!("D = {:.2} cm  (P = {postures} postures x R = {repeats} repeats; paper: 1.2 cm)", r.d * 100.0);
                println!("{} commands, {:.0} s robot time", r.commands, r.robot_time);
            }
        }
    }
    Ok(())
}

fn check(
    pipeline: Option<std::path::PathBuf>,
    sets: &[String],
    master: Option<String>,
    listen: f64,
    json: bool,
) -> Result<()> {
    use babble_ros::preflight::{PreflightOptions, Status, passed, preflight};
    if !(listen.is_finite() && (0.2..=600.0).contains(&listen)) {
        bail!("--listen {listen}: give seconds in [0.2, 600]");
    }
    let (ros, options) = match &pipeline {
        Some(path) => {
            if master.is_some() {
                bail!(
                    "--master is for checking without a pipeline; set [arm.ros] master_uri (or --set arm.ros.master_uri=…)"
                );
            }
            let p = babble_runner::Pipeline::load(path, sets)?;
            if p.arm.plant != "ros" {
                bail!(
                    "{}: plant is `{}`; babble arm check checks a ROS arm (set plant = \"ros\" and [arm.ros])",
                    path.display(),
                    p.arm.plant
                );
            }
            let box_setting = babble_rundir::settings::ACTIVE_BOX;
            let active: Vec<&babble_runner::Instance> =
                p.instances.iter().filter(|i| i.kind.name == box_setting.kind).collect();
            let goal_box = active.iter().find_map(|i| {
                let config = serde_json::from_str(&i.stage.config_json()).ok()?;
                box_setting.read::<[[f64; 3]; 2]>(i.kind.name, &config)
            });
            let options = PreflightOptions {
                listen,
                safety: p.arm.safety.clone(),
                needs_reach: !active.is_empty() && goal_box.is_none(),
                goal_box,
            };
            (p.arm.ros.clone().unwrap_or_default(), options)
        }
        None => {
            if !sets.is_empty() {
                bail!("--set needs --pipeline");
            }
            let master = master
                .or_else(|| std::env::var("ROS_MASTER_URI").ok())
                .unwrap_or_else(|| "http://127.0.0.1:11311".into());
            let ros = babble_ros::RosConfig { master_uri: master, ..babble_ros::RosConfig::default() };
            (ros, PreflightOptions { listen, safety: SafetyConfig::default(), needs_reach: false, goal_box: None })
        }
    };
    let checks = preflight(&ros, &options);
    if json {
        println!("{}", serde_json::to_string_pretty(&checks)?);
    } else {
        println!("babble arm check: {} (sends no command)", ros.master_uri);
        for c in &checks {
            let mark = match c.status {
                Status::Pass => "ok  ",
                Status::Warn => "WARN",
                Status::Fail => "FAIL",
            };
            println!("{mark} {:<28} {}", c.check, c.observed);
            if !c.fix.is_empty() {
                println!("     {:<28} fix: {}", "", c.fix);
            }
        }
    }
    if !passed(&checks) {
        let failed: Vec<&str> = checks.iter().filter(|c| c.status == Status::Fail).map(|c| c.check.as_str()).collect();
        bail!("{} check(s) failed: {}; fix them before a live stage moves this arm", failed.len(), failed.join(", "));
    }
    Ok(())
}
