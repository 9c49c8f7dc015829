//! babble's MuJoCo plant against MuJoCo's own loop, in the same run, on the myoArm of
//! pipelines/myoarm.toml (32 muscles, 10 ms implicit-fast steps). Run:
//! `cargo bench --bench mujoco_steps` (needs tests/run's venv: mujoco==3.17.0).
//!
//! Prints physics steps per second three ways on one trajectory: babble's plant (each
//! command held until the hand is still, the settle rule's checks included), then from
//! the same start with the same commands and holds, MuJoCo's Python `mj_step` loop and
//! `mujoco.rollout` (MuJoCo's C++ loop); the ratio babble / rollout is the cost of
//! babble's boundary, and the three must leave the hand at the same place. Then what the
//! settle rule costs and buys: commands per second, the mean hold, and how far each
//! settled hand is from where the same command leaves it after a fixed 20 s hold.
//! `-- --short` (tests/run's): 100 commands, and no 20 s holds (docs/mujoco.md quotes
//! the full run).

use std::path::{Path, PathBuf};
use std::time::Instant;

use babble_arm::Plant;
use babble_mujoco::{MujocoArm, MujocoConfig};
use rand::RngExt;

#[path = "results.rs"]
mod results;

fn config() -> MujocoConfig {
    let text = std::fs::read_to_string("pipelines/myoarm.toml").expect("pipelines/myoarm.toml");
    let file: toml::Value = toml::from_str(&text).unwrap();
    let mut c: MujocoConfig = file["arm"]["mujoco"].clone().try_into().expect("[arm.mujoco]");
    c.marker_noise_m = 0.0;
    c
}

fn python() -> PathBuf {
    if let Some(p) = std::env::var_os("BABBLE_PYTHON") {
        return PathBuf::from(p);
    }
    let cache = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(std::env::var_os("HOME").unwrap_or_default()).join(".cache"));
    std::env::var_os("BABBLE_VENV").map(PathBuf::from).unwrap_or_else(|| cache.join("babble/venv")).join("bin/python")
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt()
}

fn main() {
    std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).unwrap();
    let short = std::env::args().any(|a| a == "--short");
    let n = if short { 100 } else { 200 };
    let mut rng = babble_seeds::stream!(1, "bench", "mujoco");
    let commands: Vec<Vec<f64>> = (0..n).map(|_| (0..32).map(|_| rng.random_range(0.0..=1.0)).collect()).collect();

    let c = config();
    let mut arm = MujocoArm::new("mujoco:myoarm", &c, 1).expect("open the myoArm (is MuJoCo installed? tests/run)");
    let state: serde_json::Value = serde_json::from_str(&arm.save_state().unwrap()).unwrap();
    let start = Instant::now();
    let observed: Vec<babble_arm::Observation> = commands.iter().map(|q| arm.apply(q).unwrap()).collect();
    let secs = start.elapsed().as_secs_f64();
    let s = arm.stats();
    let babble_steps_per_s = s.steps as f64 / secs;
    // Each command's hold in physics steps, from the observations' robot times.
    let mut before = 0.0;
    let holds: Vec<u64> = observed
        .iter()
        .map(|o| {
            let steps = ((o.t - before) / arm.timestep()).round() as u64;
            before = o.t;
            steps
        })
        .collect();
    assert_eq!(holds.iter().sum::<u64>(), s.steps);

    let dir = std::env::temp_dir().join(format!("babble-mujoco-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("model.xml");
    std::fs::write(&model, babble_mujoco::builtin(&c.model).expect("pipelines/myoarm.toml's built-in model")).unwrap();
    let path = dir.join("trajectory.json");
    let trajectory = serde_json::json!({ "state": state["physics"], "commands": commands, "holds": holds });
    std::fs::write(&path, trajectory.to_string()).unwrap();
    let out = std::process::Command::new(python())
        .arg(Path::new("tests/peers/mujoco_loop.py"))
        .arg(&model)
        .arg(&path)
        .output()
        .expect("run the MuJoCo peer (tests/run's venv)");
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(out.status.success(), "the MuJoCo peer failed: {}", String::from_utf8_lossy(&out.stderr));
    let peer: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let number = |key: &str| peer[key].as_f64().unwrap();
    let point = |key: &str| peer[key].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect::<Vec<_>>();
    let last = observed.last().unwrap().x;
    let (loop_gap, rollout_gap) = (distance(&last, &point("loop_hand")), distance(&last, &point("rollout_hand")));

    let rollout = number("rollout_steps_per_s");
    println!("myoArm (32 muscles, 10 ms implicitfast steps), {n} random commands, {} steps, one core:", s.steps);
    println!("  babble MujocoArm (settle rule)      {babble_steps_per_s:>9.0} steps/s");
    println!("  MuJoCo, Python mj_step loop         {:>9.0} steps/s", number("mj_step_loop_steps_per_s"));
    println!("  MuJoCo, rollout (C++ loop)          {rollout:>9.0} steps/s");
    println!(
        "  babble / rollout                    {:>9.2}  (target >= 0.8: babble's boundary costs little)",
        babble_steps_per_s / rollout
    );
    println!(
        "  the same trajectory: the hand ends {loop_gap:.1e} m (mj_step) and {rollout_gap:.1e} m (rollout) from babble's"
    );
    assert!(loop_gap < 1e-9 && rollout_gap < 1e-9, "babble's plant and MuJoCo's own loop part ways");
    println!(
        "  settle rule: {:.1} commands/s, mean hold {:.2} s of robot time, {} of {n} at the {} s cap",
        n as f64 / secs,
        s.steps as f64 * arm.timestep() / n as f64,
        s.unsettled,
        c.settle.max_s
    );
    let mut fields = serde_json::json!({
        "commands": n, "steps": s.steps, "babble_steps_per_s": babble_steps_per_s,
        "mj_step_steps_per_s": number("mj_step_loop_steps_per_s"), "rollout_steps_per_s": rollout,
        "babble_over_rollout": babble_steps_per_s / rollout, "commands_per_s": n as f64 / secs,
        "mean_hold_s": s.steps as f64 * arm.timestep() / n as f64, "unsettled": s.unsettled,
        "cap_s": c.settle.max_s, "short": short,
    });
    if short {
        println!("  settled hand vs a 20 s hold: not measured (--short)");
        results::record("mujoco_steps", fields);
        return;
    }
    let mut fixed = c.clone();
    fixed.settle.min_s = 20.0;
    fixed.settle.max_s = 20.0;
    let mut long = MujocoArm::new("mujoco:myoarm", &fixed, 1).unwrap();
    let mut gaps: Vec<f64> =
        commands.iter().zip(&observed).map(|(q, o)| distance(&o.x, &long.apply(q).unwrap().x)).collect();
    gaps.sort_by(f64::total_cmp);
    println!(
        "  settled hand vs a 20 s hold: median {:.2} mm, 95 % {:.2} mm, max {:.1} mm, {} of {n} over 1 cm",
        percentile(&gaps, 0.5) * 1e3,
        percentile(&gaps, 0.95) * 1e3,
        gaps[n - 1] * 1e3,
        gaps.iter().filter(|g| **g > 0.01).count()
    );
    fields["gap_median_mm"] = (percentile(&gaps, 0.5) * 1e3).into();
    fields["gap_p95_mm"] = (percentile(&gaps, 0.95) * 1e3).into();
    fields["gap_max_mm"] = (gaps[n - 1] * 1e3).into();
    fields["over_1cm"] = gaps.iter().filter(|g| **g > 0.01).count().into();
    results::record("mujoco_steps", fields);
}
