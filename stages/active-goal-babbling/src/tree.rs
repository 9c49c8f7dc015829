//! The goal box split into regions by a k-d tree, each leaf keeping the attempts whose
//! goals fell in it (SAGG-RIAC, Baranes & Oudeyer 2013).
//!
//! A leaf's competence is the mean competence of its latest `window` attempts (see
//! [`crate::goals::competence`]), its learning progress the change of competence across that window: |mean of the newer half −
//! mean of the older half|. A leaf holding more than `split_threshold` attempts is cut
//! in two along the axis and at the place (its midpoint or the median of its goals)
//! that best separates competence, SAGG-RIAC's criterion with competence in place of
//! interest: the cut then follows the edge of what the arm reaches, which is what the
//! task space estimate needs, and progress is measured on each side of it. Long axes
//! are preferred (the separation is weighted by the axis's share of the longest
//! extent), so leaves stay near cubes.

/// One judged attempt: where its goal was and how close the hand came.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Judged {
    pub goal: [f64; 3],
    /// In (0, 1]: 1 is a hit (see [`crate::goals::competence`]).
    pub competence: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Split {
    pub axis: usize,
    pub at: f64,
    /// The regions below and above `at`.
    pub children: [usize; 2],
}

#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
    pub parent: usize,
    pub depth: u32,
    /// Attempts judged when the region was created.
    pub created: u32,
    pub split: Option<Split>,
    /// The judged attempts in the region, oldest first (moved to the children on a split).
    pub judged: Vec<Judged>,
    /// Judged attempts ever in the region.
    pub total: u32,
}

impl Region {
    pub fn is_leaf(&self) -> bool {
        self.split.is_none()
    }

    fn window(&self, window: usize) -> &[Judged] {
        &self.judged[self.judged.len().saturating_sub(window)..]
    }

    pub fn volume(&self) -> f64 {
        (0..3).map(|k| self.hi[k] - self.lo[k]).product()
    }

    pub fn contains(&self, p: [f64; 3]) -> bool {
        (0..3).all(|k| p[k] >= self.lo[k] && p[k] <= self.hi[k])
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TreeParams {
    /// A leaf with more judged attempts than this is split.
    pub split_threshold: usize,
    /// Attempts competence and progress are measured over.
    pub window: usize,
    /// No region is cut narrower than this along any axis (m).
    pub min_extent: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Tree {
    pub params: TreeParams,
    /// Every region ever made; 0 is the whole box.
    pub regions: Vec<Region>,
    judged: u32,
}

fn mean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (sum, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    (n > 0).then(|| sum / n as f64)
}

impl Tree {
    pub fn new(bounds: [[f64; 3]; 2], params: TreeParams) -> Tree {
        let root = Region {
            lo: bounds[0],
            hi: bounds[1],
            parent: 0,
            depth: 0,
            created: 0,
            split: None,
            judged: Vec::new(),
            total: 0,
        };
        Tree { params, regions: vec![root], judged: 0 }
    }

    /// The leaves, in region order.
    pub fn leaves(&self) -> Vec<usize> {
        (0..self.regions.len()).filter(|&r| self.regions[r].is_leaf()).collect()
    }

    /// The leaf a point falls in (a point outside the box: the leaf nearest along each cut).
    pub fn leaf_of(&self, p: [f64; 3]) -> usize {
        let mut r = 0;
        while let Some(s) = &self.regions[r].split {
            r = s.children[usize::from(p[s.axis] >= s.at)];
        }
        r
    }

    /// Mean competence of the leaf's latest attempts; None before its first attempt.
    pub fn competence(&self, leaf: usize) -> Option<f64> {
        mean(self.regions[leaf].window(self.params.window).iter().map(|j| j.competence))
    }

    /// |mean competence of the window's newer half − of its older half|; 0 below 2 attempts.
    pub fn progress(&self, leaf: usize) -> f64 {
        let w = self.regions[leaf].window(self.params.window);
        if w.len() < 2 {
            return 0.0;
        }
        let (older, newer) = w.split_at(w.len() / 2);
        let m = |h: &[Judged]| mean(h.iter().map(|j| j.competence)).unwrap_or(0.0);
        (m(newer) - m(older)).abs()
    }

    /// Judged attempts so far.
    pub fn judged(&self) -> u32 {
        self.judged
    }

    /// Add a judged attempt; split its leaf when it holds too many. Returns the leaf
    /// holding the attempt afterwards.
    pub fn add(&mut self, judged: Judged) -> usize {
        self.judged += 1;
        let mut leaf = 0;
        loop {
            self.regions[leaf].total += 1;
            match &self.regions[leaf].split {
                Some(s) => leaf = s.children[usize::from(judged.goal[s.axis] >= s.at)],
                None => break,
            }
        }
        self.regions[leaf].judged.push(judged);
        if self.regions[leaf].judged.len() > self.params.split_threshold {
            self.split(leaf);
        }
        self.leaf_of(judged.goal)
    }

    /// The cut of `leaf` that best separates competence: (axis, at).
    fn best_cut(&self, leaf: usize) -> Option<(usize, f64)> {
        let region = &self.regions[leaf];
        let judged = &region.judged;
        let n = judged.len() as f64;
        let min_child = (self.params.split_threshold / 4).max(1);
        let longest = (0..3).map(|k| region.hi[k] - region.lo[k]).fold(0.0, f64::max);
        let mut best: Option<(f64, usize, f64)> = None;
        for axis in 0..3 {
            let mut along: Vec<f64> = judged.iter().map(|j| j.goal[axis]).collect();
            along.sort_by(f64::total_cmp);
            let median = along[along.len() / 2];
            let midpoint = 0.5 * (region.lo[axis] + region.hi[axis]);
            for at in [midpoint, median] {
                if at - region.lo[axis] < self.params.min_extent || region.hi[axis] - at < self.params.min_extent {
                    continue;
                }
                let (below, above): (Vec<&Judged>, Vec<&Judged>) = judged.iter().partition(|j| j.goal[axis] < at);
                if below.len() < min_child || above.len() < min_child {
                    continue;
                }
                let c = |side: &[&Judged]| mean(side.iter().map(|j| j.competence)).unwrap_or(0.0);
                let gap = c(&below) - c(&above);
                // Separation weighted by balance and by the axis's share of the longest
                // extent, so regions stay near cubes instead of slabs that straddle the
                // edge of the reach along their long sides; the extent also breaks ties
                // (and all-equal competence).
                let extent = (region.hi[axis] - region.lo[axis]) / longest;
                let balance = below.len() as f64 * above.len() as f64 / (n * n);
                let score = balance * gap * gap * extent + 1e-12 * extent;
                if best.is_none_or(|(s, _, _)| score > s) {
                    best = Some((score, axis, at));
                }
            }
        }
        best.map(|(_, axis, at)| (axis, at))
    }

    fn split(&mut self, leaf: usize) {
        let Some((axis, at)) = self.best_cut(leaf) else { return };
        let parent = &self.regions[leaf];
        let (mut lo_hi, mut hi_lo) = (parent.hi, parent.lo);
        lo_hi[axis] = at;
        hi_lo[axis] = at;
        let (below, above): (Vec<Judged>, Vec<Judged>) = parent.judged.iter().partition(|j| j.goal[axis] < at);
        let child = |lo, hi, judged: Vec<Judged>| Region {
            lo,
            hi,
            parent: leaf,
            depth: parent.depth + 1,
            created: self.judged,
            split: None,
            total: judged.len() as u32,
            judged,
        };
        let a = child(parent.lo, lo_hi, below);
        let b = child(hi_lo, parent.hi, above);
        let first = self.regions.len();
        self.regions.push(a);
        self.regions.push(b);
        let parent = &mut self.regions[leaf];
        parent.split = Some(Split { axis, at, children: [first, first + 1] });
        parent.judged = Vec::new();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn params() -> TreeParams {
        TreeParams { split_threshold: 8, window: 6, min_extent: 0.05 }
    }

    fn judged(goal: [f64; 3], error: f64) -> Judged {
        Judged { goal, competence: crate::goals::Competence::Exponential { scale: 0.05 }.of(error, goal, goal) }
    }

    #[test]
    fn a_full_leaf_is_cut_where_competence_changes() {
        // Reachable below x = 0.3 (error 1 cm), not above (error 30 cm).
        let mut tree = Tree::new([[0.0; 3], [1.0; 3]], params());
        for i in 0..9 {
            let x = 0.05 + 0.1 * i as f64;
            tree.add(judged([x, 0.5, 0.5], if x < 0.3 { 0.01 } else { 0.3 }));
        }
        let s = tree.regions[0].split.clone().expect("the root was split");
        assert_eq!(s.axis, 0);
        assert!(s.at > 0.25 && s.at <= 0.5, "cut at {}", s.at);
        let [a, b] = s.children;
        assert!(tree.competence(a).unwrap() > tree.competence(b).unwrap());
        assert_eq!(tree.regions[a].total + tree.regions[b].total, 9);
        assert_eq!(tree.leaves(), vec![1, 2]);
    }

    #[test]
    fn progress_is_the_change_of_competence_across_the_window() {
        let mut tree = Tree::new([[0.0; 3], [1.0; 3]], TreeParams { split_threshold: 100, ..params() });
        for c in [0.2, 0.2, 0.2, 0.8, 0.8, 0.8] {
            tree.add(Judged { goal: [0.5; 3], competence: c });
        }
        assert!((tree.progress(0) - 0.6).abs() < 1e-12);
        assert!((tree.competence(0).unwrap() - 0.5).abs() < 1e-12);
        // Only the latest `window` attempts count: a plateau has no progress.
        for _ in 0..6 {
            tree.add(Judged { goal: [0.5; 3], competence: 0.8 });
        }
        assert!(tree.progress(0).abs() < 1e-12);
    }

    #[test]
    fn no_region_is_cut_below_the_minimum_extent() {
        let mut tree = Tree::new([[0.0; 3], [0.08; 3]], params());
        for i in 0..40 {
            tree.add(judged([0.001 * i as f64; 3], 0.01 * (i % 3) as f64));
        }
        assert_eq!(tree.regions.len(), 1, "a box of 8 cm with 5 cm minimum cannot be cut");
    }

    proptest! {
        #[test]
        fn leaves_partition_the_box_and_hold_every_attempt(
            points in proptest::collection::vec(((0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64), 0.0..0.5f64), 1..300)
        ) {
            let mut tree = Tree::new([[0.0; 3], [1.0; 3]], params());
            for ((x, y, z), e) in &points {
                let leaf = tree.add(judged([*x, *y, *z], *e));
                prop_assert!(tree.regions[leaf].is_leaf() && tree.regions[leaf].contains([*x, *y, *z]));
            }
            let leaves = tree.leaves();
            let volume: f64 = leaves.iter().map(|&l| tree.regions[l].volume()).sum();
            prop_assert!((volume - 1.0).abs() < 1e-9, "leaves cover {volume}");
            let held: u32 = leaves.iter().map(|&l| tree.regions[l].judged.len() as u32).sum();
            prop_assert_eq!(held, points.len() as u32);
            prop_assert_eq!(tree.regions[0].total, points.len() as u32);
            for r in &tree.regions {
                for k in 0..3 {
                    prop_assert!(r.hi[k] - r.lo[k] >= params().min_extent - 1e-12);
                }
            }
        }
    }
}
