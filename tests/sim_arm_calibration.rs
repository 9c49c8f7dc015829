//! The simulated `paper` arm against the properties the paper's experiments need,
//! with the numbers printed (run with `--nocapture` to see them; arm/README.md quotes
//! them from docs/results/bench.tsv, `docs/results/update.sh bench`).

use babble_arm::{Arm, SafetyConfig, SimArm, SimParams, repeatability};
use babble_goal_space::hull::{ConvexHull, grid_inside};
use rand::RngExt;

fn paper_arm(seed: u64) -> Arm {
    Arm::new(Box::new(SimArm::new("paper", SimParams::paper(), seed)), SafetyConfig::default())
}

/// Positions reached by `n` uniform random postures, each reached through bounded via-points.
fn random_positions(arm: &mut Arm, n: usize, seed: u64) -> (Vec<Vec<f64>>, Vec<[f64; 3]>) {
    let mut rng = babble_seeds::stream!(seed, "calibration", n as u64);
    let mut qs = Vec::with_capacity(n);
    let mut xs = Vec::with_capacity(n);
    for _ in 0..n {
        let target: Vec<f64> = (0..24).map(|_| rng.random_range(0.0..=0.4)).collect();
        let steps = arm.reach(&target).unwrap();
        let last = steps.last().unwrap();
        qs.push(last.observation.q.clone());
        xs.push(last.observation.x);
    }
    (qs, xs)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn repeatability_is_about_the_papers_1_2_cm() {
    let mut arm = paper_arm(1);
    let r = repeatability::measure(&mut arm, 20, 20, 1).unwrap();
    println!("D = {:.2} cm over {} commands ({:.0} s robot time)", r.d * 100.0, r.commands, r.robot_time);
    crate::common::results::record(
        "sim_repeatability",
        serde_json::json!({ "seed": 1, "d_m": r.d, "commands": r.commands, "robot_s": r.robot_time }),
    );
    assert!((0.008..=0.016).contains(&r.d), "D = {} m", r.d);
}

#[test]
fn workspace_goal_count_nonconvexity_home_and_abundance() {
    let mut arm = paper_arm(2);
    let home_obs = arm.forward(&arm.info().home.clone()).unwrap().observation.x;
    let (_, xe) = random_positions(&mut arm, 2000, 2);
    let hull = ConvexHull::of(&xe).unwrap();
    let goals = grid_inside(&hull, 0.03);
    println!("X_C: {} goals, hull volume {:.1} L", goals.len(), hull.volume() * 1e3);

    let (qs, dense) = random_positions(&mut arm, 20_000, 3);
    let far = goals.iter().filter(|g| dense.iter().all(|x| dist(**g, *x) > 0.02)).count();
    let share = far as f64 / goals.len() as f64;
    println!(
        "non-convexity: {far} of {} goals ({:.0} %) farther than 2 cm from 20 000 random positions",
        goals.len(),
        share * 100.0
    );

    let n = goals.len() as f64;
    let centroid = goals.iter().fold([0.0; 3], |c, g| [c[0] + g[0] / n, c[1] + g[1] / n, c[2] + g[2] / n]);
    let home_off = dist(home_obs, centroid);
    println!("home {:?} is {:.1} cm from the goal centroid {:?}", home_obs, home_off * 100.0, centroid);

    let near: Vec<&Vec<f64>> =
        qs.iter().zip(&dense).filter(|(_, x)| dist(**x, home_obs) < 0.02).map(|(q, _)| q).collect();
    let spreads: Vec<f64> = (0..24)
        .map(|m| {
            let mut v: Vec<f64> = near.iter().map(|q| q[m]).collect();
            v.sort_by(f64::total_cmp);
            v[v.len() * 9 / 10] - v[v.len() / 10]
        })
        .collect();
    let wide = spreads.iter().filter(|s| **s >= 0.1).count();
    println!(
        "abundance: {} postures within 2 cm of home; {wide} muscles vary by >= 0.1 MPa (10-90 %): {:?}",
        near.len(),
        spreads.iter().map(|s| (s * 1000.0).round() / 1000.0).collect::<Vec<_>>()
    );

    let spread = goals.iter().map(|g| dist(*g, centroid)).sum::<f64>() / n;
    println!("mean goal distance to the centroid {:.1} cm", spread * 100.0);
    crate::common::results::record(
        "sim_workspace",
        serde_json::json!({
            "seed": 2, "goals": goals.len(), "hull_l": hull.volume() * 1e3, "far_share": share,
            "home_off_m": home_off, "spread_m": spread, "near": near.len(), "wide": wide,
        }),
    );
    assert!((120..=260).contains(&goals.len()), "|X_C| = {}", goals.len());
    assert!((0.30..=0.60).contains(&share), "non-convex share {share}");
    // The centroid of a curved workspace is not itself reachable: home must lie
    // within two grid spacings of it, and well inside the spread of the goals.
    assert!(home_off < 0.06 && home_off < 0.6 * spread, "home is {home_off} m from the centroid");
    assert!(near.len() >= 20 && wide >= 3, "{} near, {wide} wide", near.len());
}
