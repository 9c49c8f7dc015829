use babble_arm::Annotation;
use babble_babbler::{Babbler, BabblingParams, SampleColumns};
use babble_model::errors::summary as stats;
use babble_model::{Evaluation, model_table};
use babble_schemas::active_goal_babbling::{ATTEMPTS, HISTORY, REGIONS, attempts, history, regions};
use babble_schemas::goal_babbling::{EVALUATION, MODEL, SAMPLES};
use babble_schemas::goal_space::{GOALS, HOME, goals};
use babble_schemas::home_table;
use babble_schemas::summaries::{self, Summary};
use babble_schemas::{SchemaError, Table, TableSchema};
use babble_stage::{ConfigError, Context, Kind, Outputs, Stage, StageError, StageKind};
use serde::{Deserialize, Serialize};

use crate::goals::{ActiveGoals, Attempt, Competence};
use crate::task_space::{TaskPoint, task_space};
use crate::tree::{Tree, TreeParams};

/// Parameters of stage `active-goal-babbling`. The babbling keys are goal-babbling's,
/// with its defaults, embedded flat; the reasons for the active ones are in the README.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ActiveConfig {
    /// Learning samples T.
    pub samples: usize,
    /// The goal box `[[x, y, z], [x, y, z]]` (m, lower and upper corner); the bounding
    /// box of the arm's reported reach when absent.
    #[serde(rename = "box")]
    pub bounds: Option<[[f64; 3]; 2]>,
    /// A leaf with more judged attempts than this is split.
    pub split_threshold: usize,
    /// Attempts a leaf's competence and progress are measured over.
    pub window: usize,
    /// Share of goals drawn in a uniformly chosen leaf instead of by progress.
    pub random_share: f64,
    /// ε (m): an attempt missing by `error` has competence exp(−error/ε), and a leaf
    /// is competent when its window's mean competence is at least e⁻¹ (as if every
    /// attempt missed by ε).
    pub competent_error: f64,
    /// How an attempt's competence is measured: `exponential` (exp(−error/ε), above) or
    /// `normalised` (SAGG-RIAC's: the share of the start-to-goal distance it closed,
    /// 1 − error / ‖x_start − goal‖ in [0, 1]; `competent_error` is then unused). A leaf
    /// is competent at a mean of e⁻¹ either way. Unset: exponential (the kind's first
    /// measure, so a configuration that never named one keeps its stored bytes).
    pub competence: Option<CompetenceKind>,
    /// Abandon an attempt after this many samples without the hand coming δx/4 closer
    /// to the goal (0: never, every path runs to its goal as in the paper).
    pub abandon_after: usize,
    /// Spacing of the task space's grid (m; the paper's X_C: 0.03).
    pub grid_spacing: f64,
    /// Snapshot the leaves into `history` every this many samples.
    pub history_every: usize,
    #[serde(flatten)]
    pub babbling: BabblingParams,
    pub seed: Option<u64>,
}

impl Default for ActiveConfig {
    fn default() -> Self {
        ActiveConfig {
            samples: 10_000,
            bounds: None,
            split_threshold: 20,
            window: 20,
            random_share: 0.2,
            competent_error: 0.10,
            competence: None,
            abandon_after: 5,
            grid_spacing: 0.03,
            history_every: 500,
            babbling: BabblingParams::default(),
            seed: None,
        }
    }
}

/// `competence`: how an attempt's competence is measured (see [`Competence`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CompetenceKind {
    #[default]
    Exponential,
    Normalised,
}

impl ActiveConfig {
    fn measure(&self) -> Competence {
        match self.competence.unwrap_or_default() {
            CompetenceKind::Exponential => Competence::Exponential { scale: self.competent_error },
            CompetenceKind::Normalised => Competence::Normalised,
        }
    }

    /// The babbling keys as the babbler's settings, which it checks.
    fn babbling(&self) -> BabblingParams {
        BabblingParams {
            abandon_after: (self.abandon_after > 0).then_some(self.abandon_after),
            ..self.babbling.clone()
        }
    }

    fn validate(&self) -> Result<(), ConfigError> {
        self.babbling().check().map_err(|e| ConfigError::key(e.key, e.message))?;
        let at_least = |key: &str, v: usize, min: usize, why: &str| {
            if v < min { Err(ConfigError::key(key, format!("{v}: must be at least {min} ({why})"))) } else { Ok(()) }
        };
        at_least("samples", self.samples, 1, "samples to learn")?;
        babble_stage::check_count("samples", self.samples, babble_stage::limits::SAMPLES, "samples to learn")?;
        at_least("split_threshold", self.split_threshold, 4, "a split leaves a quarter of them on each side")?;
        at_least("window", self.window, 2, "progress compares its older and newer half")?;
        at_least("history_every", self.history_every, 1, "samples between snapshots")?;
        use babble_stage::{check_at_most, check_count, limits};
        let most = limits::SAMPLES[1];
        check_count("split_threshold", self.split_threshold, [4, most], "attempts in a leaf before it splits")?;
        check_count("window", self.window, [2, most], "attempts progress is measured over")?;
        check_count("abandon_after", self.abandon_after, [0, most], "samples without approach")?;
        check_count("history_every", self.history_every, [1, most], "samples between snapshots")?;
        if !(0.0..=1.0).contains(&self.random_share) {
            return Err(ConfigError::key("random_share", format!("{}: a share in [0, 1]", self.random_share)));
        }
        if !(self.competent_error.is_finite() && self.competent_error > 0.0) {
            return Err(ConfigError::key(
                "competent_error",
                format!("{}: give a positive error in metres", self.competent_error),
            ));
        }
        babble_stage::check_number("grid_spacing", self.grid_spacing, limits::GRID_SPACING, "m", "paper: 0.03")?;
        check_at_most("competent_error", self.competent_error, limits::DISTANCE_MAX, "m")?;
        // The task space visits every grid point within r of each prototype.
        if self.babbling.llm.radius > MAX_CELLS_PER_RADIUS * self.grid_spacing {
            return Err(ConfigError::key(
                "radius",
                format!(
                    "{} m: at most {MAX_CELLS_PER_RADIUS} grid spacings ({} m) for the task space's grid",
                    self.babbling.llm.radius,
                    MAX_CELLS_PER_RADIUS * self.grid_spacing
                ),
            ));
        }
        if let Some([lo, hi]) = self.bounds {
            for k in 0..3 {
                if !(lo[k].is_finite() && hi[k].is_finite() && hi[k] - lo[k] <= BOX_SIDE_MAX) {
                    return Err(ConfigError::key(
                        "box",
                        format!("{lo:?} to {hi:?}: give finite corners at most {BOX_SIDE_MAX} m apart (m)"),
                    ));
                }
                if hi[k] - lo[k] < 2.0 * self.grid_spacing {
                    return Err(ConfigError::key(
                        "box",
                        format!(
                            "{lo:?} to {hi:?}: each upper corner coordinate must exceed the lower one by at least two \
                             grid spacings ({} m)",
                            2.0 * self.grid_spacing
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Largest prototype radius in grid spacings: the task space checks every grid point
/// within r of every prototype.
const MAX_CELLS_PER_RADIUS: f64 = 20.0;
/// Largest side of the goal box (m): ten metres hold any arm's reach.
const BOX_SIDE_MAX: f64 = 10.0;

pub struct ActiveGoalBabbling {
    pub config: ActiveConfig,
}

pub const KIND: StageKind = StageKind::of::<ActiveGoalBabbling>();

impl Kind for ActiveGoalBabbling {
    const NAME: &'static str = "active-goal-babbling";
    const LIVE: bool = true;
    type Summary = babble_schemas::summaries::ActiveGoalBabbling;
    type Config = ActiveConfig;

    fn arm_lengths() -> Vec<(&'static str, f64)> {
        let d = ActiveConfig::default();
        vec![
            ("step_x", d.babbling.step_x),
            ("radius", d.babbling.llm.radius),
            ("width", d.babbling.llm.width),
            ("grid_spacing", d.grid_spacing),
            ("competent_error", d.competent_error),
        ]
    }

    fn arm_commands() -> Vec<(&'static str, f64, i32, i32)> {
        babble_babbler::BabblingParams::command_settings(&ActiveConfig::default().babbling)
    }

    fn new(mut config: ActiveConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        // Named or not, exponential is stored as unset: the bytes a configuration had
        // before `competence` existed.
        if config.competence == Some(CompetenceKind::Exponential) {
            config.competence = None;
        }
        Ok(ActiveGoalBabbling { config })
    }

    fn config(&self) -> &ActiveConfig {
        &self.config
    }

    fn seed(&self) -> Option<u64> {
        self.config.seed
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// A leaf is competent when its attempts are, on average, as competent as one that
/// misses by `competent_error` (competence e⁻¹).
const COMPETENT: f64 = 1.0 / std::f64::consts::E;

/// A leaf's state as `history` and the summary report it.
struct LeafState {
    region: usize,
    goals: u32,
    competence: f64,
    progress: f64,
    probability: f64,
    competent: bool,
}

fn leaf_states(goals: &ActiveGoals) -> Vec<LeafState> {
    goals
        .probabilities()
        .into_iter()
        .map(|(region, probability)| {
            let competence = goals.tree.competence(region);
            LeafState {
                region,
                goals: goals.tree.regions[region].total,
                competence: competence.unwrap_or(0.0),
                progress: goals.tree.progress(region),
                probability,
                competent: competence.is_some_and(|c| c >= COMPETENT),
            }
        })
        .collect()
}

#[derive(Default)]
struct History {
    sample: Vec<u32>,
    attempts: Vec<u32>,
    leaves: Vec<LeafState>,
}

impl History {
    fn snapshot(&mut self, sample: usize, goals: &ActiveGoals) {
        for leaf in leaf_states(goals) {
            self.sample.push(sample as u32);
            self.attempts.push(goals.tree.judged());
            self.leaves.push(leaf);
        }
    }

    fn table(self) -> Result<Table, SchemaError> {
        let f = |g: &dyn Fn(&LeafState) -> f64| self.leaves.iter().map(g).collect();
        Table::new(
            &HISTORY,
            0,
            vec![
                history::SAMPLE.with(self.sample.clone()),
                history::ATTEMPTS.with(self.attempts.clone()),
                history::REGION.with(self.leaves.iter().map(|l| l.region as u32).collect()),
                history::GOALS.with(self.leaves.iter().map(|l| l.goals).collect()),
                history::COMPETENCE.with(f(&|l| l.competence)),
                history::PROGRESS.with(f(&|l| l.progress)),
                history::PROBABILITY.with(f(&|l| l.probability)),
                history::COMPETENT.with(self.leaves.iter().map(|l| l.competent).collect()),
            ],
        )
    }
}

/// The mean error of the latest 25 judged attempts (m), for the progress bar.
fn recent_error(attempts: &[Attempt]) -> f64 {
    let recent: Vec<f64> = attempts.iter().rev().filter_map(|a| a.end.as_ref()).take(25).map(|e| e.error).collect();
    babble_model::errors::mean(&recent)
}

fn attempts_table(attempts: &[Attempt]) -> Result<Table, SchemaError> {
    let ended: Vec<_> = attempts.iter().map(|a| a.end.as_ref().expect("every attempt is closed")).collect();
    let f = |g: &dyn Fn(usize) -> f64| (0..attempts.len()).map(g).collect();
    Table::new(
        &ATTEMPTS,
        0,
        vec![
            attempts::ATTEMPT.with((0..attempts.len() as u32).collect()),
            attempts::START.with(attempts.iter().map(|a| a.start as u32).collect()),
            attempts::END.with(ended.iter().map(|e| e.sample as u32).collect()),
            attempts::MODE.with(attempts.iter().map(|a| a.mode.label().to_string()).collect()),
            attempts::REGION.with(attempts.iter().map(|a| a.region as u32).collect()),
            attempts::GX.with(f(&|i| attempts[i].goal[0])),
            attempts::GY.with(f(&|i| attempts[i].goal[1])),
            attempts::GZ.with(f(&|i| attempts[i].goal[2])),
            attempts::OUTCOME.with(ended.iter().map(|e| e.outcome.label().to_string()).collect()),
            attempts::X.with(f(&|i| ended[i].hand[0])),
            attempts::Y.with(f(&|i| ended[i].hand[1])),
            attempts::Z.with(f(&|i| ended[i].hand[2])),
            attempts::ERROR.with(f(&|i| ended[i].error)),
            attempts::REGION_AFTER.with(ended.iter().map(|e| e.region_after as u32).collect()),
            attempts::COMPETENCE.with(f(&|i| ended[i].competence)),
            attempts::PROGRESS.with(f(&|i| ended[i].progress)),
        ],
    )
}

fn regions_table(goals: &ActiveGoals, states: &[LeafState], points: &[TaskPoint]) -> Result<Table, SchemaError> {
    let tree = &goals.tree;
    let rs = &tree.regions;
    let state = |r: usize| states.iter().find(|s| s.region == r);
    let mut task_points = vec![0u32; rs.len()];
    for p in points {
        task_points[tree.leaf_of(p.position)] += 1;
    }
    let f = |g: &dyn Fn(usize) -> f64| (0..rs.len()).map(g).collect();
    Table::new(
        &REGIONS,
        0,
        vec![
            regions::REGION.with((0..rs.len() as u32).collect()),
            regions::PARENT.with(rs.iter().map(|r| r.parent as u32).collect()),
            regions::DEPTH.with(rs.iter().map(|r| r.depth).collect()),
            regions::LEAF.with(rs.iter().map(|r| r.is_leaf()).collect()),
            regions::CREATED.with(rs.iter().map(|r| r.created).collect()),
            regions::SPLIT_AXIS
                .with(rs.iter().map(|r| r.split.as_ref().map_or("", |s| AXES[s.axis]).to_string()).collect()),
            regions::SPLIT_AT.with(f(&|i| rs[i].split.as_ref().map_or(0.0, |s| s.at))),
            regions::LO_X.with(f(&|i| rs[i].lo[0])),
            regions::LO_Y.with(f(&|i| rs[i].lo[1])),
            regions::LO_Z.with(f(&|i| rs[i].lo[2])),
            regions::HI_X.with(f(&|i| rs[i].hi[0])),
            regions::HI_Y.with(f(&|i| rs[i].hi[1])),
            regions::HI_Z.with(f(&|i| rs[i].hi[2])),
            regions::GOALS.with(rs.iter().map(|r| r.total).collect()),
            regions::COMPETENCE.with(f(&|i| state(i).map_or(0.0, |s| s.competence))),
            regions::PROGRESS.with(f(&|i| state(i).map_or(0.0, |s| s.progress))),
            regions::COMPETENT.with((0..rs.len()).map(|i| state(i).is_some_and(|s| s.competent)).collect()),
            regions::TASK_POINTS.with(task_points),
        ],
    )
}

fn goals_table(points: &[TaskPoint]) -> Result<Table, SchemaError> {
    let f = |k: usize| points.iter().map(|p| p.position[k]).collect();
    let i = |k: usize| points.iter().map(|p| p.index[k]).collect();
    Table::new(
        &GOALS,
        0,
        vec![
            goals::GOAL.with((0..points.len() as u32).collect()),
            goals::X.with(f(0)),
            goals::Y.with(f(1)),
            goals::Z.with(f(2)),
            goals::I.with(i(0)),
            goals::J.with(i(1)),
            goals::K.with(i(2)),
        ],
    )
}

impl Stage for ActiveGoalBabbling {
    fn inputs(&self) -> Vec<&'static TableSchema> {
        vec![]
    }

    fn outputs(&self) -> Vec<&'static TableSchema> {
        vec![&SAMPLES, &MODEL, &EVALUATION, &GOALS, &HOME, &ATTEMPTS, &REGIONS, &HISTORY]
    }

    fn footprint(&self, muscles: usize) -> Vec<babble_stage::Footprint> {
        let bytes = babble_babbler::footprint_bytes(self.config.samples, muscles);
        vec![babble_stage::Footprint { keys: "samples", bytes }]
    }

    fn run(&self, ctx: &mut dyn Context) -> Result<Outputs, StageError> {
        let c = &self.config;
        let mut arm = ctx.open_arm()?;
        let info = arm.info().clone();
        let bounds = match (c.bounds, info.reach) {
            (Some(b), _) => b,
            (None, Some(reach)) => reach.bounding_box(),
            (None, None) => {
                return Err(StageError::ArmLacks {
                    arm: info.name.clone(),
                    what: "its reach (a ROS arm's is measured into [arm.ros] reach: README, Running on the real arm)"
                        .into(),
                    key: "box".into(),
                });
            }
        };
        let q_home = info.home.clone();
        let home = arm.forward(&q_home)?;
        let x_home = home.observation.x;
        if !(0..3).all(|k| (bounds[0][k]..=bounds[1][k]).contains(&x_home[k])) {
            return Err(StageError::NotInInput {
                table: "the arm".into(),
                key: "box".into(),
                message: format!("the home position {x_home:?} lies outside the goal box {bounds:?}"),
            });
        }
        let params = c.babbling();
        let tree = Tree::new(
            bounds,
            TreeParams { split_threshold: c.split_threshold, window: c.window, min_extent: c.grid_spacing },
        );
        let seed = ctx.seed();
        let goals = ActiveGoals::new(tree, c.random_share, c.measure(), seed);
        let mut babbler = Babbler::new(params, goals, x_home, q_home.clone(), seed);
        arm.event("active", serde_json::json!({ "phase": "start", "box": bounds, "home": x_home }).to_string())?;

        let bar = ctx.progress(c.samples as u64, "samples");
        let mut samples = SampleColumns::with_capacity(c.samples, arm.info().n_muscles());
        let mut history = History::default();
        let mut learning_commands = 0u64;
        let mut regions = 1;
        history.snapshot(0, &babbler.goals);
        let mut judged = 0;
        for t in 1..=c.samples {
            let s = babbler.step(&mut arm)?;
            learning_commands += u64::from(s.commands);
            samples.push(&s);
            if babbler.goals.tree.judged() != judged {
                judged = babbler.goals.tree.judged();
                bar.set_error(recent_error(&babbler.goals.attempts));
            }
            bar.inc(1);
            let tree = &babbler.goals.tree;
            for r in regions..tree.regions.len() {
                let region = &tree.regions[r];
                let split = tree.regions[region.parent].split.as_ref().expect("a child's parent is split");
                arm.event(
                    "region",
                    serde_json::json!({
                        "region": r, "parent": region.parent, "axis": AXES[split.axis], "at": split.at,
                        "lo": region.lo, "hi": region.hi, "samples": t,
                    })
                    .to_string(),
                )?;
            }
            regions = tree.regions.len();
            if t % c.history_every == 0 || t == c.samples {
                history.snapshot(t, &babbler.goals);
            }
        }
        bar.finish();
        let hand = babbler.hand();
        babbler.goals.finish(hand, c.samples);

        let goals = &babbler.goals;
        let model = &babbler.model;
        let states = leaf_states(goals);
        let competent: Vec<usize> = states.iter().filter(|s| s.competent).map(|s| s.region).collect();
        let points = task_space(
            &goals.tree,
            |leaf| competent.contains(&leaf),
            &model.centres,
            c.babbling.llm.radius,
            c.grid_spacing,
        );
        let task: Vec<(u32, [f64; 3])> = points.iter().enumerate().map(|(i, p)| (i as u32, p.position)).collect();
        let task_positions: Vec<[f64; 3]> = points.iter().map(|p| p.position).collect();
        arm.annotate(&Annotation::Spheres {
            ns: "goal_space/X_C",
            centres: &task_positions,
            radii: &vec![0.005; task_positions.len()],
            rgba: [0.2, 0.4, 1.0, 0.8],
        })?;
        arm.annotate(&Annotation::Spheres {
            ns: "prototypes",
            centres: &model.centres,
            radii: &vec![model.params.radius; model.len()],
            rgba: [1.0, 0.6, 0.1, 0.25],
        })?;
        arm.event("phase", serde_json::json!({ "phase": "evaluate", "set": "X_C", "samples": c.samples }).to_string())?;
        let mut eval = Evaluation::default();
        let open_loop = eval.run(&mut arm, model, c.samples, "X_C", &task, None)?;

        let ended: Vec<_> = goals.attempts.iter().filter_map(|a| a.end.as_ref()).collect();
        let count = |label: &str| ended.iter().filter(|e| e.outcome.label() == label).count();
        let random = goals.attempts.iter().filter(|a| a.mode == crate::goals::Mode::Random).count();
        let period = info.command_period();
        let stats_arm = arm.stats();
        let box_volume: f64 = (0..3).map(|k| bounds[1][k] - bounds[0][k]).product();
        let best_leaf = states.iter().map(|s| s.competence).fold(0.0, f64::max);
        let summary = summaries::ActiveGoalBabbling {
            goals_xc: points.len(),
            // An empty task space is written, not refused, so the attempts and regions
            // that show why can be looked at; the stages after it refuse empty goals.
            task_space_found: !points.is_empty(),
            best_leaf_competence: best_leaf,
            task_space_l: points.len() as f64 * c.grid_spacing.powi(3) * 1e3,
            goal_box: bounds,
            box_l: box_volume * 1e3,
            prototypes: model.len(),
            regions: goals.tree.regions.len(),
            leaves: states.len(),
            competent_leaves: competent.len(),
            attempts: goals.attempts.len(),
            reached: count("reached"),
            abandoned: count("abandoned"),
            random_goals: random,
            // No goals, no error: absent rather than a perfect 0 m.
            xc_open_loop: (!open_loop.is_empty()).then(|| stats(&open_loop)),
            robot_time_s: arm.robot_time(),
            learning_time_s: learning_commands as f64 * period,
            learning_commands,
            commands: stats_arm.commands,
            clamps: stats_arm.clamps.range + stats_arm.clamps.step,
        }
        .to_json();
        let o = &home.observation;
        let home_table = home_table(q_home, o.q.clone(), o.x, o.t)?;
        Ok(Outputs {
            tables: vec![
                samples.into_table(model.dim)?,
                model_table(model)?,
                eval.table(&EVALUATION)?,
                goals_table(&points)?,
                home_table,
                attempts_table(&goals.attempts)?,
                regions_table(goals, &states, &points)?,
                history.table()?,
            ],
            summary,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_named() {
        for (key, value) in [
            ("split_threshold", serde_json::json!(3)),
            ("window", serde_json::json!(1)),
            ("random_share", serde_json::json!(1.5)),
            ("competent_error", serde_json::json!(0.0)),
            ("grid_spacing", serde_json::json!(0.0)),
            ("history_every", serde_json::json!(0)),
            ("box", serde_json::json!([[0.0, 0.0, 0.0], [1.0, 0.01, 1.0]])),
            ("sigma", serde_json::json!(-1.0)),
            ("p_home", serde_json::json!(2.0)),
            ("competence", serde_json::json!("linear")),
        ] {
            let e = (KIND.build)(serde_json::json!({ key: value })).err().unwrap_or_else(|| panic!("{key} accepted"));
            assert_eq!(e.key.as_deref(), Some(key), "{e}");
        }
        let e = (KIND.build)(serde_json::json!({ "box": [[0.0, 0.0], [1.0, 1.0]] })).err().unwrap().to_string();
        assert!(e.contains("box") || e.contains("length"), "{e}");
        let e = (KIND.build)(serde_json::json!({ "split": 3 })).err().unwrap().to_string();
        assert!(e.contains("unknown field `split`") && e.contains("split_threshold"), "{e}");
    }
}
