//! §V-D's muscle synergy, per goal: each muscle's spread in the draws of the goal's
//! two mixtures, the nine largest of each outlined, beside the paper's list (Table I's
//! high-variance muscles) on the paper's arm.

use std::collections::BTreeMap;

use babble_schemas::cma_babbling::{TRIALS, trials};
use babble_schemas::gmm::{COVARIANCES, covariances};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{Draw, DrawResult, caption};

/// §V-D: "muscles of high variances, namely muscle 3, 7, 8, 10, 11, 15, 18, 19, 20".
/// Numbered from 1 as Table I numbers them; meaningful on the paper's 24-muscle arm only.
pub const PAPER_HIGH_VARIANCE: [usize; 9] = [3, 7, 8, 10, 11, 15, 18, 19, 20];

/// How many of each column's largest spreads are outlined: the paper's list is nine.
const TOP: usize = PAPER_HIGH_VARIANCE.len();

pub(crate) struct MuscleSpread {
    /// Muscles (rows of every column).
    d: usize,
    /// (goal, its role) in goal order.
    goals: Vec<(u32, Option<String>)>,
    /// Per data set (baseline, cma), per goal: every muscle's standard deviation in the
    /// draws (the command unit); None where the goal has no such draws.
    std: [Vec<Option<Vec<f64>>>; 2],
    unit: String,
    /// The paper's nine, when the arm is the paper's (24 muscles in MPa).
    paper: bool,
}

impl MuscleSpread {
    pub(crate) fn from(t: &RunTables) -> Built<Self> {
        let cov = t.need(&COVARIANCES)?;
        let d = cov.width;
        let (goal, dataset, c) =
            (cov.get(covariances::GOAL)?, cov.get(covariances::DATASET)?, cov.get(covariances::COVARIANCE)?);
        let mut by_goal: BTreeMap<u32, [Option<Vec<f64>>; 2]> = BTreeMap::new();
        for i in 0..cov.rows() {
            let k = match dataset[i].as_str() {
                "baseline" => 0,
                "cma" => 1,
                _ => continue,
            };
            let m = c.row(i);
            by_goal.entry(goal[i]).or_default()[k] = Some((0..d).map(|a| m[a * d + a].max(0.0).sqrt()).collect());
        }
        if by_goal.is_empty() || d == 0 {
            return Err(Missing);
        }
        let mut roles = BTreeMap::new();
        if let Ok(tr) = t.need(&TRIALS) {
            for (g, r) in tr.get(trials::GOAL)?.iter().zip(tr.get(trials::ROLE)?) {
                roles.insert(*g, r.replace('_', " "));
            }
        }
        let unit = t.command_unit();
        let paper = d == babble_arm::sim::N_MUSCLES && unit == babble_arm::MPA;
        let goals = by_goal.keys().map(|g| (*g, roles.get(g).cloned())).collect();
        let [base, cma]: [Vec<Option<Vec<f64>>>; 2] =
            [0, 1].map(|k| by_goal.values().map(|sets| sets[k].clone()).collect());
        Ok(MuscleSpread { d, goals, std: [base, cma], unit, paper })
    }
}

/// The `TOP` largest entries of `v` (indices).
fn largest(v: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..v.len()).collect();
    order.sort_by(|&a, &b| v[b].total_cmp(&v[a]).then(a.cmp(&b)));
    order.truncate(TOP);
    order
}

/// White (0) to dark green (the largest spread): a magnitude.
fn shade(v: f64, max: f64) -> RGBColor {
    let t = (v / max.max(1e-12)).clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    RGBColor(lerp(255.0, 20.0), lerp(255.0, 110.0), lerp(255.0, 60.0))
}

impl Draw for MuscleSpread {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (title, body) = root.split_vertically(50);
        title.titled(
            &format!(
                "Each muscle's standard deviation ({}) in the draws of each goal's mixture; outlined: the goal's {TOP} \
                 largest{}",
                self.unit,
                if self.paper { "; * the paper's nine high-variance muscles (§V-D)" } else { "" }
            ),
            caption(16),
        )?;
        let (body, scale) = body.split_horizontally(body.dim_in_pixel().0.saturating_sub(110));
        let max = babble_plot::finite_max(self.std.iter().flatten().flatten().flatten().copied());
        let unit = self.unit.clone();
        babble_plot::colour_bar(&scale, &unit, 0.0..max, &|v| format!("{v:.3}"), &|v| shade(v, max))?;
        let (n, d) = (self.goals.len(), self.d);
        let labels: Vec<String> = self
            .goals
            .iter()
            .map(|(g, role)| role.as_ref().map_or_else(|| g.to_string(), |r| format!("{g} {r}")))
            .collect();
        for (panel, (name, k)) in body.split_evenly((1, 2)).iter().zip([("goal babbling (baseline)", 0), ("CMA-ES", 1)])
        {
            let mut chart = ChartBuilder::on(panel)
                .caption(name, caption(15))
                .margin(8)
                .x_label_area_size(48)
                .y_label_area_size(44)
                .build_cartesian_2d(-0.5..n as f64 - 0.5, (d as f64 + 0.5)..0.5)?;
            let paper = self.paper;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(n)
                .y_labels(d)
                .x_label_formatter(&|x| labels.get(x.round() as usize).cloned().unwrap_or_default())
                .y_label_formatter(&|y| {
                    let m = y.round() as usize;
                    if paper && PAPER_HIGH_VARIANCE.contains(&m) { format!("{m} *") } else { format!("{m}") }
                })
                .x_desc("goal: id and role in the paper's choice")
                .y_desc("muscle")
                .label_style(caption(10))
                .draw()?;
            for (i, column) in self.std[k].iter().enumerate() {
                let Some(s) = column else { continue };
                let x = i as f64;
                chart.draw_series((0..d).map(|m| {
                    let y = m as f64 + 1.0;
                    Rectangle::new([(x - 0.45, y - 0.5), (x + 0.45, y + 0.5)], shade(s[m], max).filled())
                }))?;
                chart.draw_series(largest(s).into_iter().map(|m| {
                    let y = m as f64 + 1.0;
                    Rectangle::new([(x - 0.45, y - 0.5), (x + 0.45, y + 0.5)], BLACK.stroke_width(2))
                }))?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_largest_are_the_top_nine_ties_by_muscle_number() {
        let mut v = vec![0.0; 24];
        for (rank, m) in [5, 1, 22, 9, 14, 3, 18, 7, 11, 20].into_iter().enumerate() {
            v[m] = 1.0 - rank as f64 * 0.05;
        }
        assert_eq!(largest(&v), [5, 1, 22, 9, 14, 3, 18, 7, 11]);
        assert_eq!(largest(&[0.1, 0.1, 0.2]), [2, 0, 1]);
        assert_eq!(shade(0.0, 1.0), RGBColor(255, 255, 255));
        assert_eq!(shade(2.0, 1.0), RGBColor(20, 110, 60));
    }
}
