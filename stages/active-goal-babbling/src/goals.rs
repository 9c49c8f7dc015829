//! Where the learner sets its goals: a leaf of the tree drawn in proportion to its
//! learning progress (or, for a share of goals, uniformly), then a point uniformly in
//! it. Each ended attempt is judged into the tree.

use babble_babbler::GoalSource;
use babble_model::dist2;
use rand::RngExt;

use crate::tree::{Judged, Tree};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Progress,
    Random,
}

impl Mode {
    pub fn label(&self) -> &'static str {
        match self {
            Mode::Progress => "progress",
            Mode::Random => "random",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    Reached,
    Abandoned,
    Unfinished,
}

impl Outcome {
    pub fn label(&self) -> &'static str {
        match self {
            Outcome::Reached => "reached",
            Outcome::Abandoned => "abandoned",
            Outcome::Unfinished => "unfinished",
        }
    }
}

/// One goal the learner set itself, as `active-goal-babbling/attempts` stores it.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    pub start: usize,
    pub mode: Mode,
    pub region: usize,
    pub goal: [f64; 3],
    /// Filled when the attempt ends.
    pub end: Option<Ended>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ended {
    pub sample: usize,
    pub outcome: Outcome,
    pub hand: [f64; 3],
    pub error: f64,
    pub region_after: usize,
    pub competence: f64,
    pub progress: f64,
}

pub struct ActiveGoals {
    pub tree: Tree,
    pub attempts: Vec<Attempt>,
    /// Share of goals drawn in a uniformly chosen leaf.
    random_share: f64,
    /// How an attempt's competence is measured.
    measure: Competence,
    /// Where the hand was when each attempt's goal was drawn (by attempt id).
    starts: Vec<[f64; 3]>,
    rng: babble_seeds::StreamRng,
}

/// How an attempt's competence is measured from where it ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Competence {
    /// exp(−error/ε): 1 for a hit, e⁻¹ at ε, and indistinguishable from 0 far beyond, so
    /// the spread of errors among unreachable goals (tens of centimetres, from where in
    /// a large region they were drawn) shows up neither as competence nor as progress.
    Exponential { scale: f64 },
    /// SAGG-RIAC's (Baranes & Oudeyer 2013): the share of the start-to-goal distance the
    /// attempt closed, 1 − ‖x_end − goal‖ / ‖x_start − goal‖, clipped to [0, 1], so a
    /// far goal missed by a few centimetres counts as nearly competent.
    Normalised,
}

impl Competence {
    pub fn of(self, error: f64, start: [f64; 3], goal: [f64; 3]) -> f64 {
        match self {
            Competence::Exponential { scale } => (-error / scale).exp(),
            Competence::Normalised => {
                let from = dist2(start, goal).sqrt();
                if from <= f64::EPSILON {
                    f64::from(u8::from(error <= f64::EPSILON))
                } else {
                    (1.0 - error / from).clamp(0.0, 1.0)
                }
            }
        }
    }
}

impl ActiveGoals {
    pub fn new(tree: Tree, random_share: f64, measure: Competence, seed: u64) -> Self {
        ActiveGoals {
            tree,
            attempts: Vec::new(),
            random_share,
            measure,
            starts: Vec::new(),
            rng: babble_seeds::stream!(seed, "active", "goals"),
        }
    }

    /// The leaves with their learning progress, and its total.
    fn progress(&self) -> (Vec<usize>, Vec<f64>, f64) {
        let leaves = self.tree.leaves();
        let progress: Vec<f64> = leaves.iter().map(|&l| self.tree.progress(l)).collect();
        let total = progress.iter().sum();
        (leaves, progress, total)
    }

    /// The chance of each leaf (in [`Tree::leaves`] order) to hold the next goal.
    pub fn probabilities(&self) -> Vec<(usize, f64)> {
        let (leaves, progress, total) = self.progress();
        let uniform = 1.0 / leaves.len() as f64;
        leaves
            .iter()
            .zip(&progress)
            .map(|(&l, p)| {
                // Before any leaf shows progress, progress mode is uniform too.
                let by_progress = if total > 0.0 { p / total } else { uniform };
                (l, self.random_share * uniform + (1.0 - self.random_share) * by_progress)
            })
            .collect()
    }

    fn draw_leaf(&mut self) -> (usize, Mode) {
        let (leaves, progress, total) = self.progress();
        if self.rng.random_bool(self.random_share) {
            return (leaves[self.rng.random_range(0..leaves.len())], Mode::Random);
        }
        if total <= 0.0 {
            return (leaves[self.rng.random_range(0..leaves.len())], Mode::Progress);
        }
        let mut u = self.rng.random_range(0.0..total);
        for (&l, p) in leaves.iter().zip(&progress) {
            if u < *p {
                return (l, Mode::Progress);
            }
            u -= p;
        }
        // Rounding left u at the end of the last interval.
        let last = leaves.iter().zip(&progress).rev().find(|(_, p)| **p > 0.0).map(|(l, _)| *l);
        (last.expect("total > 0 means some leaf has progress"), Mode::Progress)
    }

    /// End the attempt still open when the stage stops, unjudged.
    pub fn finish(&mut self, hand: [f64; 3], sample: usize) {
        if let Some(a) = self.attempts.last_mut()
            && a.end.is_none()
        {
            let region = self.tree.leaf_of(a.goal);
            a.end = Some(Ended {
                sample,
                outcome: Outcome::Unfinished,
                hand,
                error: dist2(hand, a.goal).sqrt(),
                region_after: region,
                competence: self.tree.competence(region).unwrap_or(0.0),
                progress: self.tree.progress(region),
            });
        }
    }
}

impl GoalSource for ActiveGoals {
    fn next_goal(&mut self, _rng: &mut babble_seeds::StreamRng, sample: usize, hand: [f64; 3]) -> (u32, [f64; 3]) {
        let (region, mode) = self.draw_leaf();
        let r = &self.tree.regions[region];
        let goal: [f64; 3] = std::array::from_fn(|k| self.rng.random_range(r.lo[k]..=r.hi[k]));
        self.attempts.push(Attempt { start: sample, mode, region, goal, end: None });
        self.starts.push(hand);
        ((self.attempts.len() - 1) as u32, goal)
    }

    fn attempt_ended(&mut self, id: u32, hand: [f64; 3], sample: usize, reached: bool) {
        let goal = self.attempts[id as usize].goal;
        let error = dist2(hand, goal).sqrt();
        let start = self.starts[id as usize];
        let region_after = self.tree.add(Judged { goal, competence: self.measure.of(error, start, goal) });
        self.attempts[id as usize].end = Some(Ended {
            sample,
            outcome: if reached { Outcome::Reached } else { Outcome::Abandoned },
            hand,
            error,
            region_after,
            competence: self.tree.competence(region_after).unwrap_or(0.0),
            progress: self.tree.progress(region_after),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::TreeParams;

    #[test]
    fn competence_is_exponential_in_the_error_or_the_share_of_the_distance_closed() {
        let e = Competence::Exponential { scale: 0.1 };
        assert!((e.of(0.1, [0.0; 3], [1.0, 0.0, 0.0]) - (-1.0f64).exp()).abs() < 1e-12);
        assert_eq!(e.of(0.0, [9.0; 3], [0.0; 3]), 1.0);
        let n = Competence::Normalised;
        // Started 40 cm away, ended 10 cm away: three quarters of the way.
        assert!((n.of(0.1, [0.0; 3], [0.4, 0.0, 0.0]) - 0.75).abs() < 1e-12);
        // Ended farther than it started: none; at the goal: all.
        assert_eq!(n.of(0.5, [0.0; 3], [0.4, 0.0, 0.0]), 0.0);
        assert_eq!(n.of(0.0, [0.0; 3], [0.4, 0.0, 0.0]), 1.0);
        // A far goal missed by the same 10 cm is more competent than a near one.
        assert!(n.of(0.1, [0.0; 3], [0.8, 0.0, 0.0]) > n.of(0.1, [0.0; 3], [0.2, 0.0, 0.0]));
    }

    fn goals(random_share: f64) -> ActiveGoals {
        let tree = Tree::new([[0.0; 3], [1.0; 3]], TreeParams { split_threshold: 10, window: 6, min_extent: 0.05 });
        ActiveGoals::new(tree, random_share, Competence::Exponential { scale: 0.05 }, 3)
    }

    #[test]
    fn goals_go_where_competence_changes() {
        // The lower half in x improves attempt by attempt; the upper half stays bad.
        let mut g = goals(0.0);
        let mut rng = babble_seeds::stream!(1, "unused");
        let mut error_low = 0.2;
        for _ in 0..400 {
            let (id, p) = g.next_goal(&mut rng, 0, [0.0; 3]);
            let e = if p[0] < 0.5 {
                error_low = (error_low * 0.98f64).max(0.01);
                error_low
            } else {
                0.3
            };
            g.attempt_ended(id, [p[0] + e, p[1], p[2]], 0, true);
        }
        let late = &g.attempts[200..];
        let low = late.iter().filter(|a| a.goal[0] < 0.5).count();
        assert!(low > late.len() * 2 / 3, "{low} of {} late goals where progress is", late.len());
        let p: f64 = g.probabilities().iter().map(|(_, p)| p).sum();
        assert!((p - 1.0).abs() < 1e-9);
    }

    #[test]
    fn random_share_draws_leaves_uniformly_and_is_labelled() {
        let mut g = goals(1.0);
        let mut rng = babble_seeds::stream!(1, "unused");
        for _ in 0..50 {
            let (id, p) = g.next_goal(&mut rng, 0, [0.0; 3]);
            g.attempt_ended(id, p, 0, true);
        }
        assert!(g.attempts.iter().all(|a| a.mode == Mode::Random));
        assert!(g.probabilities().windows(2).all(|w| (w[0].1 - w[1].1).abs() < 1e-12));
    }

    #[test]
    fn the_open_attempt_is_closed_unjudged() {
        let mut g = goals(0.2);
        let mut rng = babble_seeds::stream!(1, "unused");
        let (_, p) = g.next_goal(&mut rng, 5, [0.0; 3]);
        g.finish([p[0] + 0.1, p[1], p[2]], 9);
        let end = g.attempts[0].end.as_ref().unwrap();
        assert_eq!((end.outcome, end.sample), (Outcome::Unfinished, 9));
        assert!((end.error - 0.1).abs() < 1e-12);
        assert_eq!(g.tree.judged(), 0);
    }
}
