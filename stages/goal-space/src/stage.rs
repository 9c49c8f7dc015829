use babble_arm::Annotation;
use babble_schemas::goal_space::{GOALS, HOME, HULL_FACES, HULL_VERTICES, POSTURES};
use babble_schemas::goal_space::{goals, hull_faces, hull_vertices, postures};
use babble_schemas::home_table;
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::hull::{ConvexHull, grid_points_inside};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GoalSpaceConfig {
    /// Random postures N (paper: 2000).
    pub n_postures: usize,
    /// Cube grid spacing (m; paper: 0.03).
    pub grid_spacing: f64,
    /// Seed of the random postures; derived from the pipeline seed when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

impl Default for GoalSpaceConfig {
    fn default() -> Self {
        GoalSpaceConfig { n_postures: 2000, grid_spacing: 0.03, seed: None }
    }
}

pub struct GoalSpace {
    pub config: GoalSpaceConfig,
}

pub const KIND: StageKind = StageKind::of::<GoalSpace>();

impl Kind for GoalSpace {
    const NAME: &'static str = "goal-space";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::GoalSpace;
    type Config = GoalSpaceConfig;

    fn arm_lengths() -> Vec<(&'static str, f64)> {
        vec![("grid_spacing", GoalSpaceConfig::default().grid_spacing)]
    }

    fn new(config: GoalSpaceConfig) -> Result<Self, ConfigError> {
        babble_stage::check_count("n_postures", config.n_postures, N_POSTURES, "a 3-D hull needs 4; paper: 2000")?;
        let spacing = babble_stage::limits::GRID_SPACING;
        babble_stage::check_number("grid_spacing", config.grid_spacing, spacing, "m", "paper: 0.03")?;
        Ok(GoalSpace { config })
    }

    fn config(&self) -> &GoalSpaceConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

/// Random postures: a hull needs 4 (paper: 2000); at most 1 000 000 (55 h at 5 Hz).
pub const N_POSTURES: [usize; 2] = [4, 1_000_000];

/// The random postures reached too little for a goal space.
fn too_little(message: impl std::fmt::Display) -> StageError {
    StageError::Insufficient { table: POSTURES.id(), message: message.to_string() }
}

impl Stage for GoalSpace {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&POSTURES, &HULL_VERTICES, &HULL_FACES, &GOALS, &HOME]
    }

    /// Every posture's command, measured pressures and position, kept for the table.
    fn footprint(&self, muscles: usize) -> Vec<babble_stage::Footprint> {
        let bytes = self.config.n_postures as f64 * (160.0 + 24.0 * muscles as f64);
        vec![babble_stage::Footprint { keys: "n_postures", bytes }]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let mut arm = ctx.open_arm()?;
        let n = arm.info().n_muscles();
        let [lo, hi] = arm.info().pressure_range;
        let q_home = arm.info().home.clone();
        let home = arm.forward(&q_home)?;

        let mut rng = babble_seeds::stream!(ctx.seed(), "postures");
        let count = self.config.n_postures;
        let (mut t, mut q_target, mut q_sent, mut q) = (vec![], vec![], vec![], vec![]);
        let (mut x, mut y, mut z, mut commands, mut clamps) = (vec![], vec![], vec![], vec![], vec![]);
        let bar = ctx.progress(count as u64, "postures");
        for _ in 0..count {
            let target: Vec<f64> = (0..n).map(|_| rng.random_range(lo..=hi)).collect();
            let steps = arm.reach(&target)?;
            let last = steps.last().expect("reach returns at least one step");
            t.push(last.observation.t);
            q_target.extend_from_slice(&target);
            q_sent.extend_from_slice(&last.sent);
            q.extend_from_slice(&last.observation.q);
            x.push(last.observation.x[0]);
            y.push(last.observation.x[1]);
            z.push(last.observation.x[2]);
            commands.push(steps.len() as u32);
            clamps.push(steps.iter().map(|s| s.clamps.range + s.clamps.step).sum());
            bar.inc(1);
        }
        bar.finish();
        let positions: Vec<[f64; 3]> = (0..count).map(|i| [x[i], y[i], z[i]]).collect();
        // The stage's own robot time (the arm's clock continues from the previous stage).
        let robot_time = arm.robot_time();

        let hull = ConvexHull::of(&positions).map_err(too_little)?;
        arm.annotate(&Annotation::Spheres {
            ns: "goal_space/reached",
            centres: &positions,
            radii: &vec![0.004; positions.len()],
            rgba: [0.6, 0.6, 0.6, 0.6],
        })?;
        let goals = grid_points_inside(&hull, self.config.grid_spacing);
        if goals.is_empty() {
            return Err(too_little(format!(
                "no grid point of spacing {} m falls inside the hull; lower grid_spacing",
                self.config.grid_spacing
            )));
        }

        let ids = |len: usize| (0..len as u32).collect();
        let coord = |k: usize, pts: &[[f64; 3]]| pts.iter().map(|p| p[k]).collect();
        let postures = Table::new(
            &POSTURES,
            n,
            vec![
                postures::SAMPLE.with(ids(count)),
                postures::T.with(t),
                postures::Q_TARGET.with(q_target),
                postures::Q_SENT.with(q_sent),
                postures::Q.with(q),
                postures::X.with(x),
                postures::Y.with(y),
                postures::Z.with(z),
                postures::COMMANDS.with(commands),
                postures::CLAMPS.with(clamps),
            ],
        )?;
        let vertices = Table::new(
            &HULL_VERTICES,
            0,
            vec![
                hull_vertices::VERTEX.with(ids(hull.vertices.len())),
                hull_vertices::X.with(coord(0, &hull.vertices)),
                hull_vertices::Y.with(coord(1, &hull.vertices)),
                hull_vertices::Z.with(coord(2, &hull.vertices)),
            ],
        )?;
        let face = |k: usize| hull.faces.iter().map(|f| f[k]).collect();
        let faces = Table::new(
            &HULL_FACES,
            0,
            vec![
                hull_faces::FACE.with(ids(hull.faces.len())),
                hull_faces::A.with(face(0)),
                hull_faces::B.with(face(1)),
                hull_faces::C.with(face(2)),
            ],
        )?;
        let goal_positions: Vec<[f64; 3]> = goals.iter().map(|g| g.position).collect();
        let index = |k: usize| goals.iter().map(|g| g.index[k]).collect();
        let goal_table = Table::new(
            &GOALS,
            0,
            vec![
                goals::GOAL.with(ids(goals.len())),
                goals::X.with(coord(0, &goal_positions)),
                goals::Y.with(coord(1, &goal_positions)),
                goals::Z.with(coord(2, &goal_positions)),
                goals::I.with(index(0)),
                goals::J.with(index(1)),
                goals::K.with(index(2)),
            ],
        )?;
        let o = &home.observation;
        let home_table = home_table(q_home, o.q.clone(), o.x, o.t)?;
        let stats = arm.stats();
        let summary = summaries::GoalSpace {
            postures: count,
            goals_xc: goals.len(),
            hull_volume_l: hull.volume() * 1e3,
            hull_vertices: hull.vertices.len(),
            home: o.x,
            commands: stats.commands,
            clamps: stats.clamps.range + stats.clamps.step,
            robot_time_s: robot_time,
        }
        .to_json();
        Ok(Outputs { tables: vec![postures, vertices, faces, goal_table, home_table], summary })
    }
}
