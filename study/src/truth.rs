//! `babble truth`: a ground truth of a simulated arm's task space that no compared
//! method decides (docs/active.md).
//!
//! The arm is explored without any learner: every reach goes to a posture drawn by
//! one of three method-free rules, and every via-point on the way is a hand position
//! too:
//! - a uniform random posture (every muscle uniform in the actuation range);
//! - an extreme posture (every muscle at the bottom or the top of the range), which
//!   takes the hand to the edges of the reach that uniform postures, averaging many
//!   muscles, rarely visit;
//! - a step of a random walk from the current posture (each muscle moved uniformly by
//!   at most `walk_step`, clamped to the range), which fills in around wherever the
//!   arm is.
//!
//! The truth is the set of grid points within `tolerance` of some hand position. Its
//! convergence is recorded at every doubling of the reaches, so anyone can see how
//! many points the last doublings still added. The exploration runs in chunks of
//! their own streams and arms, so the truth does not depend on the threads.
//!
//! Any simulated arm a pipeline describes can be explored ([`TruthRequest::on_arm`]: a
//! MuJoCo model too). Its settings then follow the arm by the pipeline's own rules
//! (docs/fidelity.md): the grid and the tolerance are the paper arm's 3 cm and 2 cm (the
//! paper's goal grid and prototype radius) × the arm's scale, the walk's step the
//! paper arm's 0.05 MPa × the arm's range over 0.4 MPa.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;

use babble_arm::SafetyConfig;
use babble_runner::ArmSpec;
use babble_schemas::truth::{CONVERGENCE, POINTS, convergence, points};
use babble_schemas::{Origin, Table, read_table};
use rand::RngExt;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::StudyError;

/// How the truth is explored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthRequest {
    /// The simulated arm's preset (`paper`, `stationary`); with `arm`, that arm's label
    /// ([`ArmSpec::label`]).
    pub preset: String,
    /// The arm explored, as a pipeline's `[arm]` describes it once loaded (any simulated
    /// plant); None: the built-in `sim` plant with `preset`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm: Option<ArmSpec>,
    /// Reaches of the exploration, in all.
    pub reaches: u64,
    /// Share of reaches that are a random walk's step rather than a jump to a new posture.
    pub walk_share: f64,
    /// Largest change of one muscle in a walk's step, in the arm's command unit (MPa on
    /// the PAM arm).
    pub walk_step: f64,
    /// Share of jumps that go to an extreme posture rather than a uniform one.
    pub extreme_share: f64,
    pub seed: u64,
    /// Grid spacing and reach tolerance (m).
    pub spacing: f64,
    pub tolerance: f64,
}

impl TruthRequest {
    pub fn new(preset: &str, reaches: u64) -> Self {
        TruthRequest {
            preset: preset.to_string(),
            arm: None,
            reaches,
            walk_share: 0.5,
            walk_step: 0.05,
            extreme_share: 0.25,
            seed: 2026,
            spacing: 0.03,
            tolerance: 0.02,
        }
    }

    /// A truth of the arm `spec` describes (a loaded pipeline's `[arm]`), its lengths
    /// and its walk's step moved to that arm by the pipeline's rules (the module's doc).
    pub fn on_arm(spec: ArmSpec, reaches: u64) -> Result<Self, StudyError> {
        if !spec.is_simulated() {
            return Err(StudyError::Request(format!(
                "a ground truth explores a simulated arm without limit; `{}` is not one (a robot's truth would be \
                 millions of commands on it)",
                spec.label()
            )));
        }
        let facts = spec.check().map_err(|e| StudyError::Request(format!("[arm]: {e}")))?;
        let (scale, command) = (facts.scale().unwrap_or(1.0), facts.command_scale());
        let paper = TruthRequest::new("paper", reaches);
        Ok(TruthRequest {
            preset: spec.label(),
            arm: Some(spec),
            walk_step: paper.walk_step * command,
            spacing: paper.spacing * scale,
            tolerance: paper.tolerance * scale,
            ..paper
        })
    }

    /// The arm explored, and every evaluation on this truth is made on.
    pub fn spec(&self) -> ArmSpec {
        self.arm.clone().unwrap_or_else(|| ArmSpec {
            preset: self.preset.clone(),
            safety: SafetyConfig::default(),
            ..ArmSpec::default()
        })
    }

    /// The explored arm's label (`sim:paper`, `mujoco:myoarm@…`), as runs on it record
    /// their arm in their tables' provenance.
    pub fn arm_label(&self) -> String {
        self.spec().label()
    }

    fn check(&self) -> Result<(), StudyError> {
        let bad = |m: String| Err(StudyError::Request(m));
        if self.reaches == 0 {
            return bad("--reaches must be at least 1".into());
        }
        for (name, v) in [("walk_share", self.walk_share), ("extreme_share", self.extreme_share)] {
            if !(0.0..=1.0).contains(&v) {
                return bad(format!("{name} = {v}: a share in [0, 1]"));
            }
        }
        if !(self.walk_step.is_finite() && self.walk_step > 0.0) {
            return bad(format!("walk_step = {}: give a positive step in the arm's command unit", self.walk_step));
        }
        if !(self.tolerance > 0.0 && self.spacing > self.tolerance && self.spacing <= 1.0) {
            return bad(format!(
                "the reach tolerance ({} m) must be positive and below the grid spacing ({} m, at most 1 m)",
                self.tolerance, self.spacing
            ));
        }
        Ok(())
    }
}

pub type Cell = [i64; 3];

/// The grid cell nearest to `p`.
pub fn cell(p: [f64; 3], spacing: f64) -> Cell {
    p.map(|v| (v / spacing).round() as i64)
}

/// The grid points within `tolerance` of `p` (tolerance below the spacing: a handful).
pub fn cells_near(p: [f64; 3], spacing: f64, tolerance: f64, mut each: impl FnMut(Cell)) {
    let lo = p.map(|v| ((v - tolerance) / spacing).ceil() as i64);
    let hi = p.map(|v| ((v + tolerance) / spacing).floor() as i64);
    for i in lo[0]..=hi[0] {
        for j in lo[1]..=hi[1] {
            for k in lo[2]..=hi[2] {
                let g = [i as f64 * spacing, j as f64 * spacing, k as f64 * spacing];
                if (0..3).map(|a| (g[a] - p[a]).powi(2)).sum::<f64>() <= tolerance * tolerance {
                    each([i, j, k]);
                }
            }
        }
    }
}

/// The position of grid cell `c`.
pub fn position(c: Cell, spacing: f64) -> [f64; 3] {
    c.map(|v| v as f64 * spacing)
}

/// A ground truth: its grid points in grid order (x fastest, then y, then z), which of
/// them are interior, and how it converged.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Truth {
    pub request: TruthRequest,
    pub points: Vec<[f64; 3]>,
    pub interior: Vec<bool>,
    /// (reaches so far, points so far, interior points so far), at every doubling and
    /// at the end.
    pub convergence: Vec<(u64, u64, u64)>,
    /// SHA-256 of the stored points table, when read from one.
    pub hash: String,
}

const CHUNKS: u64 = 16;

/// Explore the arm and build the truth.
pub fn build(request: &TruthRequest, progress: bool) -> Result<Truth, StudyError> {
    request.check()?;
    let bar = if progress { indicatif::ProgressBar::new(request.reaches) } else { indicatif::ProgressBar::hidden() };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix:>14} [{bar:32}] {pos}/{len} reaches · {per_sec} · ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix("truth");
    let (s, tol) = (request.spacing, request.tolerance);
    // Each chunk: every cell it reached, with the first of its reaches that reached it.
    let chunks: Vec<Result<HashMap<Cell, u64>, StudyError>> = (0..CHUNKS)
        .into_par_iter()
        .map(|c| {
            let count = request.reaches / CHUNKS + u64::from(c < request.reaches % CHUNKS);
            let spec = request.spec();
            let arm_seed = babble_seeds::derive(request.seed, &["truth".into(), c.into()]);
            let run = |e: babble_arm::ArmError| StudyError::Run(e.to_string());
            let mut arm = spec.open(arm_seed).map_err(run)?;
            let mut rng = babble_seeds::stream!(request.seed, "truth", "reaches", c);
            let [lo, hi] = arm.info().pressure_range;
            let mut q = arm.info().home.clone();
            let mut first: HashMap<Cell, u64> = HashMap::new();
            for i in 0..count {
                if rng.random_bool(request.walk_share) {
                    for v in q.iter_mut() {
                        *v = (*v + rng.random_range(-request.walk_step..=request.walk_step)).clamp(lo, hi);
                    }
                } else if rng.random_bool(request.extreme_share) {
                    q.iter_mut().for_each(|v| *v = if rng.random_bool(0.5) { hi } else { lo });
                } else {
                    q.iter_mut().for_each(|v| *v = rng.random_range(lo..=hi));
                }
                for step in arm.reach(&q).map_err(run)? {
                    cells_near(step.observation.x, s, tol, |cell| {
                        first.entry(cell).or_insert(i);
                    });
                }
                if i % 4096 == 4095 {
                    bar.inc(4096);
                }
            }
            Ok(first)
        })
        .collect();
    bar.finish_and_clear();
    // Reach i of chunk c is reach i·CHUNKS + c of the whole exploration: the chunks
    // interleaved, so every prefix holds every rule in its share.
    let mut order: BTreeMap<Cell, u64> = BTreeMap::new();
    for (c, chunk) in chunks.into_iter().enumerate() {
        for (cell, i) in chunk? {
            let global = i * CHUNKS + c as u64;
            order.entry(cell).and_modify(|g| *g = (*g).min(global)).or_insert(global);
        }
    }
    let mut convergence = Vec::new();
    let mut n = 1000u64.min(request.reaches);
    loop {
        let so_far: BTreeSet<Cell> = order.iter().filter(|(_, g)| **g < n).map(|(c, _)| *c).collect();
        let inner = so_far.iter().filter(|c| is_interior(c, &so_far)).count() as u64;
        convergence.push((n, so_far.len() as u64, inner));
        if n == request.reaches {
            break;
        }
        n = (2 * n).min(request.reaches);
    }
    Ok(from_cells(request.clone(), order.keys().copied().collect(), convergence, String::new()))
}

/// Whether all six grid neighbours of `c` are in `cells`.
fn is_interior(c: &Cell, cells: &BTreeSet<Cell>) -> bool {
    (0..3).all(|a| {
        [-1, 1].iter().all(|d| {
            let mut n = *c;
            n[a] += d;
            cells.contains(&n)
        })
    })
}

fn from_cells(request: TruthRequest, cells: BTreeSet<Cell>, convergence: Vec<(u64, u64, u64)>, hash: String) -> Truth {
    // Grid order: x fastest, then y, then z.
    let mut sorted: Vec<Cell> = cells.iter().copied().collect();
    sorted.sort_by_key(|c| [c[2], c[1], c[0]]);
    let interior = sorted.iter().map(|c| is_interior(c, &cells)).collect();
    let points = sorted.iter().map(|c| position(*c, request.spacing)).collect();
    Truth { request, points, interior, convergence, hash }
}

impl Truth {
    /// The truth's cells (for judging sets cell by cell).
    pub fn cells(&self) -> BTreeSet<Cell> {
        self.points.iter().map(|p| cell(*p, self.request.spacing)).collect()
    }

    pub fn tables(&self) -> Result<Vec<Table>, StudyError> {
        let schema = |e: babble_schemas::SchemaError| StudyError::Run(e.to_string());
        let p = &self.points;
        let pts = Table::new(
            &POINTS,
            0,
            vec![
                points::GOAL.with((0..p.len() as u32).collect()),
                points::X.with(p.iter().map(|p| p[0]).collect()),
                points::Y.with(p.iter().map(|p| p[1]).collect()),
                points::Z.with(p.iter().map(|p| p[2]).collect()),
                points::INTERIOR.with(self.interior.clone()),
            ],
        )
        .map_err(schema)?;
        let c = &self.convergence;
        let added: Vec<u64> =
            c.iter().enumerate().map(|(i, &(_, n, _))| n - if i == 0 { 0 } else { c[i - 1].1 }).collect();
        let conv = Table::new(
            &CONVERGENCE,
            0,
            vec![
                convergence::REACHES.with(c.iter().map(|r| r.0).collect()),
                convergence::POINTS.with(c.iter().map(|r| r.1).collect()),
                convergence::ADDED.with(added),
                convergence::INTERIOR.with(c.iter().map(|r| r.2).collect()),
            ],
        )
        .map_err(schema)?;
        Ok(vec![pts, conv])
    }

    /// Write `points.parquet` and `convergence.parquet` (atomically, with provenance:
    /// the request is the configuration) into `out`.
    pub fn write(&self, out: &Path) -> Result<(), StudyError> {
        babble_rundir::lock::claim(out).map_err(|e| StudyError::Request(e.to_string()))?;
        let mut origin = Origin::new("truth", "truth", &self.request);
        origin.seed = self.request.seed;
        origin.arm = self.request.arm_label();
        for t in self.tables()? {
            origin.write(out, &t).map_err(|e| StudyError::Run(e.to_string()))?;
        }
        Ok(())
    }

    /// A truth written by [`Truth::write`] (or `babble truth`), its request read back
    /// from the table's provenance.
    pub fn load(dir: &Path) -> Result<Truth, StudyError> {
        let path = dir.join(POINTS.file_name());
        let run = |m: String| StudyError::Run(format!("{}: {m}", path.display()));
        let (t, provenance) =
            read_table(&path, &POINTS).map_err(|e| run(format!("{e}; build one with `babble truth`")))?;
        let request: TruthRequest = serde_json::from_str(&provenance.config)
            .map_err(|e| run(format!("its provenance holds no truth request ({e}); build it with `babble truth`")))?;
        let points = t.points(points::X, points::Y, points::Z).map_err(|e| run(e.to_string()))?;
        let interior = t.get(points::INTERIOR).map_err(|e| run(e.to_string()))?.to_vec();
        let (c, _) = read_table(&dir.join(CONVERGENCE.file_name()), &CONVERGENCE).map_err(|e| run(e.to_string()))?;
        let reaches = c.get(convergence::REACHES).map_err(|e| run(e.to_string()))?;
        let counts = c.get(convergence::POINTS).map_err(|e| run(e.to_string()))?;
        let inner = c.get(convergence::INTERIOR).map_err(|e| run(e.to_string()))?;
        let convergence = (0..c.rows()).map(|i| (reaches[i], counts[i], inner[i])).collect();
        let hash = babble_schemas::file_hash(&path).map_err(|e| run(e.to_string()))?;
        let truth = Truth { request, points, interior, convergence, hash };
        // The grid it claims: every point on it, each once.
        let cells = truth.cells();
        if cells.len() != truth.points.len()
            || truth.points.iter().any(|p| {
                let c = position(cell(*p, truth.request.spacing), truth.request.spacing);
                (0..3).any(|a| (c[a] - p[a]).abs() > 1e-9)
            })
        {
            return Err(run(format!("its points are not distinct points of its {} m grid", truth.request.spacing)));
        }
        Ok(truth)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_near_a_position_are_the_grid_points_within_the_tolerance() {
        let near = |p| {
            let mut v = Vec::new();
            cells_near(p, 0.03, 0.02, |c| v.push(c));
            v
        };
        assert_eq!(near([0.0, 0.0, 0.0]), vec![[0, 0, 0]]);
        // Halfway between two points along x: both are 1.5 cm away.
        assert_eq!(near([0.015, 0.0, 0.0]), vec![[0, 0, 0], [1, 0, 0]]);
    }

    #[test]
    fn interior_points_have_all_six_neighbours() {
        let mut cells = BTreeSet::new();
        for i in -1..=1 {
            for j in -1..=1 {
                for k in -1..=1 {
                    cells.insert([i, j, k]);
                }
            }
        }
        let t = from_cells(TruthRequest::new("paper", 1), cells, Vec::new(), String::new());
        assert_eq!(t.points.len(), 27);
        assert_eq!(t.interior.iter().filter(|b| **b).count(), 1);
        assert_eq!(t.points[13], [0.0, 0.0, 0.0]);
        assert!(t.interior[13]);
        // Grid order: x fastest.
        assert!(t.points[0][0] < t.points[1][0] && t.points[0][2] == t.points[1][2]);
    }

    #[test]
    fn another_arms_truth_follows_its_scale_and_range_and_a_robot_has_none() {
        // The paper arm through its [arm]: the preset truth's settings exactly.
        let paper = TruthRequest::on_arm(ArmSpec::default(), 100).unwrap();
        assert_eq!((paper.spacing, paper.tolerance, paper.walk_step), (0.03, 0.02, 0.05));
        assert_eq!(paper.arm_label(), TruthRequest::new("paper", 100).arm_label());
        // A 3-link planar arm of 1 m reach (PAM range): lengths × its reach over the paper arm's.
        let planar = ArmSpec { plant: "planar".into(), preset: "3".into(), ..ArmSpec::default() };
        let request = TruthRequest::on_arm(planar, 400).unwrap();
        let scale = 1.0 / babble_arm::sim::preset::paper_reach().radius;
        assert!((request.spacing - 0.03 * scale).abs() < 1e-12 && (request.tolerance - 0.02 * scale).abs() < 1e-12);
        assert_eq!(request.walk_step, 0.05);
        let truth = build(&request, false).unwrap();
        assert_eq!(truth.request.arm_label(), "planar:3");
        assert!(truth.points.len() > 10 && truth.points.iter().all(|p| p[2].abs() < 1e-12), "a planar arm's truth");
        let dir = tempfile::tempdir().unwrap();
        truth.write(dir.path()).unwrap();
        assert_eq!(Truth::load(dir.path()).unwrap().request, request, "the arm travels in the provenance");
        let robot = ArmSpec { plant: "ros".into(), ..ArmSpec::default() };
        assert!(TruthRequest::on_arm(robot, 10).unwrap_err().to_string().contains("not one"));
    }

    #[test]
    fn a_truth_is_the_same_on_one_thread_or_many_and_grows_monotonically() {
        let request = TruthRequest::new("paper", 3000);
        let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap().install(|| build(&request, false));
        let many = rayon::ThreadPoolBuilder::new().num_threads(4).build().unwrap().install(|| build(&request, false));
        let (one, many) = (one.unwrap(), many.unwrap());
        assert_eq!(one, many);
        assert!(one.points.len() > 50, "{}", one.points.len());
        let inner = one.interior.iter().filter(|b| **b).count() as u64;
        assert_eq!(one.convergence.last(), Some(&(3000, one.points.len() as u64, inner)));
        assert!(one.convergence.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 <= w[1].1));
        // A shorter exploration is a prefix of a longer one: its truth is the longer one's
        // at that many reaches (what keeps a stored truth checkable from a short build).
        let short = build(&TruthRequest::new("paper", 2000), false).unwrap();
        assert_eq!(
            Some(&(2000, short.points.len() as u64, short.interior.iter().filter(|b| **b).count() as u64)),
            one.convergence.get(1)
        );
        assert!(short.cells().is_subset(&one.cells()));
        let dir = tempfile::tempdir().unwrap();
        one.write(dir.path()).unwrap();
        let back = Truth::load(dir.path()).unwrap();
        assert_eq!(
            (back.points.clone(), back.interior.clone(), back.convergence.clone()),
            (one.points, one.interior, one.convergence)
        );
        assert_eq!(back.request, request);
        assert!(Truth::load(&dir.path().join("nowhere")).unwrap_err().to_string().contains("babble truth"));
    }
}
