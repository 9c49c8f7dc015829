//! Forward evaluations per second of the simulated `paper` arm on one core, and the
//! cost of the repeatability protocol. Run: `cargo bench --bench arm_forward`.
//!
//! The cost is the static-equilibrium solve: each command runs damped Newton on the
//! 10-joint energy (forward kinematics, exact gravity Hessian, 24 muscle
//! rank-one terms, a 10×10 Cholesky), warm-started from the previous posture.

use std::time::Instant;

use babble_arm::{Arm, Plant, SafetyConfig, SimArm, SimParams, repeatability};
use rand::RngExt;

#[path = "results.rs"]
mod results;

fn main() {
    let n = 100_000;
    let mut rng = babble_seeds::stream!(1, "bench");
    let random: Vec<Vec<f64>> = (0..n).map(|_| (0..24).map(|_| rng.random_range(0.0..=0.4)).collect()).collect();
    // Goal-babbling-like commands: small steps around home.
    let mut q = SimArm::new("paper", SimParams::paper(), 1).info().home.clone();
    let local: Vec<Vec<f64>> = (0..n)
        .map(|_| {
            for v in q.iter_mut() {
                *v = (*v + rng.random_range(-0.01..=0.01)).clamp(0.0, 0.4);
            }
            q.clone()
        })
        .collect();

    let mut fields = serde_json::Map::new();
    for (key, name, commands) in
        [("random", "uniform random postures", &random), ("steps", "small steps (goal babbling)", &local)]
    {
        let mut sim = SimArm::new("paper", SimParams::paper(), 1);
        let start = Instant::now();
        for c in commands.iter() {
            std::hint::black_box(sim.apply(c).unwrap());
        }
        let secs = start.elapsed().as_secs_f64();
        let stats = sim.solver_stats();
        println!(
            "sim paper forward, {name:<28} {:>9.0} evals/s  ({:.1} µs each, {:.2} Newton iterations, {} unconverged)  target >= 20000/s",
            n as f64 / secs,
            secs / n as f64 * 1e6,
            stats.iterations as f64 / stats.solves as f64,
            stats.unconverged
        );
        fields.insert(format!("{key}_per_s"), (n as f64 / secs).into());
        fields.insert(format!("{key}_iterations"), (stats.iterations as f64 / stats.solves as f64).into());
    }

    let mut arm = Arm::new(Box::new(SimArm::new("paper", SimParams::paper(), 1)), SafetyConfig::default());
    let start = Instant::now();
    for c in local.iter().take(20_000) {
        std::hint::black_box(arm.forward(c).unwrap());
    }
    let secs = start.elapsed().as_secs_f64();
    println!("through the safety layer (Arm::forward)              {:>9.0} evals/s", 20_000.0 / secs);

    let mut arm = Arm::new(Box::new(SimArm::new("paper", SimParams::paper(), 1)), SafetyConfig::default());
    let start = Instant::now();
    let r = repeatability::measure(&mut arm, 20, 20, 1).unwrap();
    let ms = start.elapsed().as_secs_f64() * 1e3;
    println!(
        "repeatability protocol P=20 x R=20: {ms:.1} ms wall for {} commands ({:.0} s of robot time), D = {:.2} cm",
        r.commands,
        r.robot_time,
        r.d * 100.0
    );
    fields.insert("repeatability_ms".into(), ms.into());
    fields.insert("repeatability_commands".into(), r.commands.into());
    fields.insert("repeatability_robot_s".into(), r.robot_time.into());
    results::record("arm_forward", fields.into());
}
