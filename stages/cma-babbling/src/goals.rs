//! Which goals of X_S are queried: spread from the centre, or chosen as the paper
//! chose its ten (near home, at the edges, between).

use babble_model::dist2;
use serde::{Deserialize, Serialize};

/// How the queried goals are chosen over X_S.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GoalSelection {
    Paper,
    Farthest,
}

/// Spread `n` goals over X_S: start with the goal nearest the centroid, then keep
/// adding the goal farthest from those chosen (ties: the lower id). Mostly extremes.
pub fn select_goals(xs: &[(u32, [f64; 3])], n: usize) -> Vec<(u32, [f64; 3])> {
    if xs.is_empty() || n == 0 {
        return vec![];
    }
    let centroid = centroid(xs);
    let first =
        xs.iter().min_by(|a, b| dist2(a.1, centroid).total_cmp(&dist2(b.1, centroid))).copied().expect("non-empty");
    spread(xs, vec![first], n)
}

fn centroid(xs: &[(u32, [f64; 3])]) -> [f64; 3] {
    let k = xs.len() as f64;
    xs.iter().fold([0.0; 3], |c, (_, p)| [c[0] + p[0] / k, c[1] + p[1] / k, c[2] + p[2] / k])
}

/// Add goals of `pool` to `chosen` until it has `n` (or `pool` runs out), each the one
/// farthest from those chosen (ties: the lower id): an even spread.
fn spread(pool: &[(u32, [f64; 3])], mut chosen: Vec<(u32, [f64; 3])>, n: usize) -> Vec<(u32, [f64; 3])> {
    while chosen.len() < n {
        let Some(next) = pool
            .iter()
            .filter(|g| !chosen.iter().any(|c| c.0 == g.0))
            .map(|g| (g, chosen.iter().map(|c| dist2(c.1, g.1)).fold(f64::INFINITY, f64::min)))
            .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.0.cmp(&a.0.0)))
            .map(|(g, _)| *g)
        else {
            break;
        };
        chosen.push(next);
    }
    chosen
}

/// The paper's choice (§V-C): of `n` goals (10), a fifth nearest the home position
/// (2), two fifths at the edges of X_S (4), the rest in between (4), each group spread
/// evenly. "Edges" are the outer quarter of X_S by distance from its centroid, "in
/// between" the middle half; within each group goals are added farthest-first from
/// those already chosen, so the groups do not bunch.
/// Each goal comes with its role: `near_home`, `edge`, `between`, or `fill` (a small
/// X_S topped up from all of it).
pub fn select_goals_paper(xs: &[(u32, [f64; 3])], home: [f64; 3], n: usize) -> Vec<(u32, [f64; 3], &'static str)> {
    if xs.is_empty() || n == 0 {
        return vec![];
    }
    let n = n.min(xs.len());
    let n_home = ((n as f64) * 0.2).round().max(1.0) as usize;
    let n_edge = ((n as f64) * 0.4).round() as usize;
    let mut by_home = xs.to_vec();
    by_home.sort_by(|a, b| dist2(a.1, home).total_cmp(&dist2(b.1, home)).then(a.0.cmp(&b.0)));
    let mut chosen: Vec<(u32, [f64; 3])> = by_home.into_iter().take(n_home.min(n)).collect();
    let mut ends = vec![(chosen.len(), "near_home")];
    let c = centroid(xs);
    let mut by_centre = xs.to_vec();
    by_centre.sort_by(|a, b| dist2(a.1, c).total_cmp(&dist2(b.1, c)).then(a.0.cmp(&b.0)));
    let k = by_centre.len();
    let outer: Vec<_> = by_centre[k - (k / 4).max(n_edge).min(k)..].to_vec();
    let middle: Vec<_> = by_centre[k / 4..k - k / 4].to_vec();
    // Edges: first the goal farthest from the centroid, then spread from all chosen.
    if let Some(first) = outer.iter().rev().find(|g| !chosen.iter().any(|c| c.0 == g.0)).copied()
        && n_edge > 0
        && chosen.len() < n
    {
        let target = (chosen.len() + n_edge).min(n);
        chosen.push(first);
        chosen = spread(&outer, chosen, target);
    }
    ends.push((chosen.len(), "edge"));
    chosen = spread(&middle, chosen, n);
    ends.push((chosen.len(), "between"));
    // A small X_S: fill from all of it.
    chosen = spread(xs, chosen, n);
    ends.push((chosen.len(), "fill"));
    chosen
        .into_iter()
        .enumerate()
        .map(|(i, (id, x))| (id, x, ends.iter().find(|(end, _)| i < *end).map_or("fill", |(_, role)| *role)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn selection_starts_central_and_spreads_out() {
        let xs: Vec<(u32, [f64; 3])> =
            (0..5).flat_map(|i| (0..5).map(move |j| (i * 5 + j, [i as f64, j as f64, 0.0]))).collect();
        let chosen = select_goals(&xs, 5);
        assert_eq!(chosen[0].0, 12, "the centre first");
        let corners: Vec<u32> = chosen[1..].iter().map(|g| g.0).collect();
        for c in [0, 4, 20, 24] {
            assert!(corners.contains(&c), "{corners:?}");
        }
        assert_eq!(select_goals(&xs, 5), chosen, "deterministic");
    }

    #[test]
    fn the_paper_selection_takes_goals_near_home_at_the_edges_and_between() {
        let xs: Vec<(u32, [f64; 3])> =
            (0..9).flat_map(|i| (0..9).map(move |j| (i * 9 + j, [i as f64 * 0.03, j as f64 * 0.03, 0.0]))).collect();
        let home = [0.06, 0.12, 0.0];
        let chosen = select_goals_paper(&xs, home, 10);
        assert_eq!(chosen.len(), 10);
        let ids: Vec<u32> = chosen.iter().map(|g| g.0).collect();
        let mut unique = ids.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), 10, "no goal twice: {ids:?}");
        // The two nearest home first.
        let d = |p: [f64; 3], q: [f64; 3]| dist2(p, q).sqrt();
        assert!(d(chosen[0].1, home) < 1e-9 && d(chosen[1].1, home) <= 0.03 + 1e-9, "{chosen:?}");
        // Four in the outer quarter by distance from the centroid, four in the middle half.
        let c = centroid(&xs);
        let mut r: Vec<f64> = xs.iter().map(|g| d(g.1, c)).collect();
        r.sort_by(f64::total_cmp);
        let (q1, q3) = (r[r.len() / 4], r[r.len() - r.len() / 4]);
        assert!(chosen[2..6].iter().all(|g| d(g.1, c) >= q3 - 1e-9), "edges: {:?}", &chosen[2..6]);
        assert!(
            chosen[6..].iter().all(|g| (q1 - 1e-9..=q3 + 1e-9).contains(&d(g.1, c))),
            "between: {:?}",
            &chosen[6..]
        );
        assert_eq!(select_goals_paper(&xs, home, 10), chosen, "deterministic");
        let roles: Vec<&str> = chosen.iter().map(|g| g.2).collect();
        assert_eq!(roles, [["near_home"; 2].as_slice(), &["edge"; 4], &["between"; 4]].concat());
        // Fewer goals than asked: all of them.
        assert_eq!(select_goals_paper(&xs[..3], home, 10).len(), 3);
    }
}
