//! # babble-figures: the paper's figures from stored tables
//!
//! Each figure is drawn from the tables a run left (never from a live arm), as PNG and
//! SVG, with DejaVu Sans embedded so rendering needs no system fonts. The same code
//! serves `babble figures RUN_DIR` and the `figures` stage at the end of a pipeline.

mod active;
mod babbling;
mod cma;
mod gmm;
mod goal_space;
pub mod ledger;

pub mod report;
mod skeleton;
mod stage;
mod stiffness;
pub mod synergy;
mod tables;
/// The rules that say a run is not a learned model (in `babble_schemas`, beside the
/// summaries they read, so each stage can flag its own).
pub use babble_schemas::verdict;

use std::path::{Path, PathBuf};

use babble_plot::Draw;
use babble_schemas::{SchemaError, TableSchema};

pub use stage::{FiguresStage, KIND};
pub use tables::RunTables;

#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub name: &'static str,
    pub paper: &'static str,
    pub title: &'static str,
    pub png: PathBuf,
    pub svg: PathBuf,
}

/// Why a figure was not built.
#[derive(Debug)]
pub(crate) enum Unbuilt {
    /// The run lacks what the figure is drawn from: it is skipped, not an error.
    Missing,
    /// A stored table lacks a column the figure reads: a bug, so the figures fail.
    Schema(SchemaError),
}

impl From<SchemaError> for Unbuilt {
    fn from(e: SchemaError) -> Self {
        Unbuilt::Schema(e)
    }
}

pub(crate) type Built<T> = Result<T, Unbuilt>;

/// Every table a figure is drawn from.
pub fn inputs() -> Vec<&'static TableSchema> {
    use babble_schemas::{active_goal_babbling as a, cma_babbling as c, gmm as g, goal_babbling as b};
    use babble_schemas::{goal_space as s, outlier_cut as o};
    vec![
        &s::POSTURES,
        &s::HULL_VERTICES,
        &s::HULL_FACES,
        &s::GOALS,
        &s::HOME,
        &b::SAMPLES,
        &b::MODEL,
        &b::EVALUATION,
        &a::ATTEMPTS,
        &a::REGIONS,
        &a::HISTORY,
        &o::XS,
        &o::EVALUATION,
        &c::TRIALS,
        &c::GENERATIONS,
        &c::QX,
        &g::REACHES,
        &g::SUMMARY,
        &g::COVARIANCES,
        &g::CHANGES,
        &babble_schemas::stiffness::POSTURES,
    ]
}

/// A figure not drawn, and why (its tables are missing).
pub type Skipped = (&'static str, String);

/// A figure's identity and canvas, as the list in [`each`] gives them.
struct Spec {
    name: &'static str,
    paper: &'static str,
    title: &'static str,
    size: (u32, u32),
}

/// Why the figures could not be drawn: a table that disagrees with its contract, or a
/// figure the plotting backend failed on.
#[derive(Debug, thiserror::Error)]
pub enum FiguresError {
    #[error("{figure}: {source}")]
    Contract { figure: &'static str, source: babble_schemas::SchemaError },
    #[error(transparent)]
    Plot(#[from] babble_plot::PlotError),
    #[error(transparent)]
    Table(#[from] babble_schemas::SchemaError),
}

/// What is done with each figure that can be built.
trait Sink {
    fn figure<F: Draw>(&mut self, spec: &Spec, f: &F) -> Result<(), FiguresError>;
}

/// Draw every figure whose tables are present into `out`; returns the figures drawn
/// and, for the others, why not. A present table lacking a column a figure reads is
/// an error, not a skip: it means a stage and this crate disagree on a contract.
pub fn render_all(t: &RunTables, out: &Path) -> Result<(Vec<Figure>, Vec<Skipped>), FiguresError> {
    struct Render<'a>(&'a Path, Vec<Figure>);
    impl Sink for Render<'_> {
        fn figure<F: Draw>(&mut self, s: &Spec, f: &F) -> Result<(), FiguresError> {
            let (png, svg) = babble_plot::render(self.0, s.name, s.size, f)?;
            self.1.push(Figure { name: s.name, paper: s.paper, title: s.title, png, svg });
            Ok(())
        }
    }
    let mut sink = Render(out, Vec::new());
    let skipped = each(t, &mut sink)?;
    Ok((sink.1, skipped))
}

/// Every figure that can be built, drawn on a recording backend: what a reviewer
/// would flag in each (`babble_plot::probe`), by name.
pub fn probe_all(t: &RunTables) -> Result<Vec<(&'static str, babble_plot::probe::Probe)>, FiguresError> {
    struct Probes(Vec<(&'static str, babble_plot::probe::Probe)>);
    impl Sink for Probes {
        fn figure<F: Draw>(&mut self, s: &Spec, f: &F) -> Result<(), FiguresError> {
            self.0.push((s.name, babble_plot::probe::probe(s.size, f)?));
            Ok(())
        }
    }
    let mut sink = Probes(Vec::new());
    each(t, &mut sink)?;
    Ok(sink.0)
}

fn each(t: &RunTables, sink: &mut impl Sink) -> Result<Vec<Skipped>, FiguresError> {
    let mut skipped = Vec::new();
    macro_rules! figure {
        ($name:literal, $paper:literal, $title:expr, $size:expr, $build:expr, $needs:literal) => {
            match $build {
                Ok(f) => sink.figure(&Spec { name: $name, paper: $paper, title: $title, size: $size }, &f)?,
                Err(Unbuilt::Missing) => skipped.push(($name, format!("needs {}", $needs))),
                Err(Unbuilt::Schema(e)) => return Err(FiguresError::Contract { figure: $name, source: e }),
            }
        };
    }
    let arm_goal_space = goal_space::ArmGoalSpace::from(t);
    let fig01_title = match &arm_goal_space {
        Ok(f) if !f.has_skeleton() => "the arm's reached positions and goal space (no skeleton of this arm is known)",
        _ => "the arm at home with its goal space",
    };
    figure!(
        "fig01_arm_goal_space",
        "Fig. 1",
        fig01_title,
        (1000, 800),
        arm_goal_space,
        "goal-space/postures, goals, home"
    );
    figure!(
        "fig02_xe_xc",
        "Fig. 2",
        "X_E (hull of the reached positions) and X_C (grid inside it)",
        (1400, 700),
        goal_space::HullAndGrid::from(t),
        "goal-space/hull_vertices, hull_faces, goals"
    );
    figure!(
        "fig03_error_curve",
        "Fig. 3",
        "mean reaching error over learning; X_C and X_S with feedback",
        (1000, 650),
        babbling::ErrorCurve::from(t),
        "goal-babbling/evaluation"
    );
    figure!(
        "fig04_error_histograms",
        "Fig. 4",
        "error histograms of X_C and X_S with feedback",
        (1000, 650),
        babbling::ErrorHistograms::from(t),
        "goal-babbling/evaluation"
    );
    figure!(
        "fig05_prototypes_xs",
        "Fig. 5",
        "prototype spheres S around X_S",
        (1400, 700),
        babbling::Prototypes::from(t),
        "goal-babbling/model, outlier-cut/goals, goal-space/goals"
    );
    figure!(
        "fig06_selected_goals",
        "Fig. 6",
        "the selected goals with their local samples",
        (1400, 700),
        cma::SelectedGoals::from(t),
        "cma-babbling/trials, q_local"
    );
    figure!(
        "fig07_error_variance",
        "Fig. 7",
        "reaching error and muscle variance, goal babbling vs CMA-ES",
        (1200, 900),
        cma::ErrorVariance::from(t),
        "gmm-evaluate/summary"
    );
    figure!(
        "fig08_cma_trial",
        "Fig. 8",
        "one CMA-ES trial: σ, min/max std and best f over generations",
        (1000, 850),
        cma::CmaTrial::from(t),
        "cma-babbling/generations"
    );
    figure!(
        "fig09_covariances",
        "Fig. 9",
        "baseline vs CMA-ES covariance and their difference",
        (1500, 600),
        gmm::Covariances::from(t),
        "gmm-evaluate/covariances, changes"
    );
    figure!(
        "fig10_synergy",
        "Fig. 10",
        "two sampled postures reaching the same point, muscles by pressure",
        (1300, 650),
        gmm::Synergy::from(t),
        "gmm-evaluate/reaches, changes (and two CMA-ES draws within 1 cm of each other)"
    );
    figure!(
        "stiffness",
        "Fig. 10",
        "the hand's stiffness at every drawn posture, goal babbling vs CMA-ES",
        (1200, 650),
        stiffness::HandStiffness::from(t),
        "stiffness/postures"
    );
    figure!(
        "synergy",
        "Table I",
        "§V-D's muscle synergy: each muscle's spread per goal and mixture, the paper's high-variance muscles marked",
        (1400, 700),
        synergy::MuscleSpread::from(t),
        "gmm-evaluate/covariances"
    );
    figure!(
        "active_regions",
        "beyond",
        "active goal babbling: the k-d tree's leaves by competence, and the task space found",
        (1400, 700),
        active::Regions::from(t),
        "active-goal-babbling/regions, goal-babbling/samples, goal-space/goals"
    );
    figure!(
        "active_progress",
        "beyond",
        "active goal babbling: learning progress per leaf, attempt errors and leaves over samples",
        (1100, 900),
        active::Progress::from(t),
        "active-goal-babbling/history, attempts"
    );
    Ok(skipped)
}
