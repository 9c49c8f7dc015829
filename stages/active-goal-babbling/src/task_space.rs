//! The task space the learner found: the grid points of competent leaves that the model
//! reaches, i.e. that lie within a prototype radius of some prototype centre (a centre
//! is a hand position the arm was observed at, so every such point is within r of where
//! the arm went: outlier-cut's criterion, applied before anything is cut). The grid is
//! anchored at the origin, like the paper's metres, so two runs' task spaces (and
//! `babble compare`'s common set) share their points.

use std::collections::BTreeSet;

use babble_model::dist2;

use crate::tree::Tree;

/// One point of the task space: its position and its grid index, counted from the first
/// grid point inside the box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskPoint {
    pub position: [f64; 3],
    pub index: [u32; 3],
}

/// The grid points (multiples of `spacing`) inside the box, in a leaf that `competent`
/// accepts, within `radius` of a centre. In grid order: x fastest, then y, then z.
pub fn task_space(
    tree: &Tree,
    competent: impl Fn(usize) -> bool,
    centres: &[[f64; 3]],
    radius: f64,
    spacing: f64,
) -> Vec<TaskPoint> {
    let root = &tree.regions[0];
    // Grid indices relative to the first multiple of the spacing inside the box.
    let first: [i64; 3] = std::array::from_fn(|k| (root.lo[k] / spacing).ceil() as i64);
    let count: [i64; 3] = std::array::from_fn(|k| (root.hi[k] / spacing).floor() as i64 - first[k]);
    let at = |i: [i64; 3]| -> [f64; 3] { std::array::from_fn(|k| (first[k] + i[k]) as f64 * spacing) };
    // Only the few grid points around each centre can be within `radius` of it.
    let mut near: BTreeSet<[i64; 3]> = BTreeSet::new();
    let reach = (radius / spacing).ceil() as i64;
    for c in centres {
        let centre: [i64; 3] = std::array::from_fn(|k| (c[k] / spacing).round() as i64 - first[k]);
        for di in -reach..=reach {
            for dj in -reach..=reach {
                for dk in -reach..=reach {
                    let i = [centre[0] + di, centre[1] + dj, centre[2] + dk];
                    if (0..3).all(|k| (0..=count[k]).contains(&i[k])) && dist2(at(i), *c) <= radius * radius {
                        near.insert([i[2], i[1], i[0]]);
                    }
                }
            }
        }
    }
    near.into_iter()
        .map(|[k, j, i]| TaskPoint { position: at([i, j, k]), index: [i as u32, j as u32, k as u32] })
        .filter(|p| competent(tree.leaf_of(p.position)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::TreeParams;

    #[test]
    fn the_grid_is_anchored_at_the_origin_whatever_the_box() {
        let tree = Tree::new(
            [[-0.1, -0.1, -0.1], [0.2, 0.2, 0.2]],
            TreeParams { split_threshold: 10, window: 5, min_extent: 0.03 },
        );
        let points = task_space(&tree, |_| true, &[[0.031, 0.0, 0.0]], 0.02, 0.03);
        assert_eq!(points.len(), 1);
        assert!((points[0].position[0] - 0.03).abs() < 1e-15 && points[0].position[1].abs() < 1e-15);
        // −0.09 is the first multiple of 0.03 inside the box: index 4 is 0.03.
        assert_eq!(points[0].index, [4, 3, 3]);
    }

    #[test]
    fn points_near_centres_in_competent_leaves_in_grid_order() {
        let tree = Tree::new([[0.0; 3], [0.3; 3]], TreeParams { split_threshold: 10, window: 5, min_extent: 0.03 });
        let centres = [[0.15, 0.15, 0.15], [0.0, 0.0, 0.0]];
        let points = task_space(&tree, |_| true, &centres, 0.031, 0.03);
        // The centre's own point and its 6 neighbours; the corner's point and its 3.
        assert_eq!(points.len(), 7 + 4);
        let keys: Vec<[u32; 3]> = points.iter().map(|p| [p.index[2], p.index[1], p.index[0]]).collect();
        assert!(keys.windows(2).all(|w| w[0] < w[1]), "grid order");
        for p in &points {
            assert!(centres.iter().any(|c| dist2(*c, p.position) <= 0.031 * 0.031));
            assert!((0..3).all(|k| (p.position[k] - 0.03 * p.index[k] as f64).abs() < 1e-12));
        }
        assert!(task_space(&tree, |_| false, &centres, 0.031, 0.03).is_empty());
    }
}
