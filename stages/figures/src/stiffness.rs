//! The hand's stiffness at every drawn posture (stage `stiffness`): what Fig. 10's
//! "relaxed versus stiffened arm at the same point" is as a number.

use std::collections::BTreeMap;

use babble_schemas::cma_babbling::{TRIALS, trials};
use babble_schemas::stiffness::{POSTURES, postures};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{BASELINE, CMA, Draw, DrawResult, caption, legend, span};

struct GoalDraws {
    goal: u32,
    /// Per data set (baseline, cma): every stable draw's hand stiffness (N/m).
    draws: [Vec<f64>; 2],
    /// The CMA-ES pair the stage marked: (relaxed, stiff) N/m.
    pair: Option<(f64, f64)>,
}

pub struct HandStiffness {
    goals: Vec<GoalDraws>,
    roles: BTreeMap<u32, String>,
}

impl HandStiffness {
    pub fn from(t: &RunTables) -> Built<Self> {
        let s = t.need(&POSTURES)?;
        let (goal, dataset, stable) = (s.get(postures::GOAL)?, s.get(postures::DATASET)?, s.get(postures::STABLE)?);
        let (endpoint, pair) = (s.get(postures::ENDPOINT)?, s.get(postures::PAIR)?);
        let mut goals: BTreeMap<u32, GoalDraws> = BTreeMap::new();
        let mut marks: BTreeMap<u32, (Option<f64>, Option<f64>)> = BTreeMap::new();
        for i in (0..s.rows()).filter(|&i| stable[i]) {
            let g = goals.entry(goal[i]).or_insert(GoalDraws { goal: goal[i], draws: [vec![], vec![]], pair: None });
            g.draws[usize::from(dataset[i] == "cma")].push(endpoint[i]);
            let m = marks.entry(goal[i]).or_default();
            match pair[i].as_str() {
                "relaxed" => m.0 = Some(endpoint[i]),
                "stiff" => m.1 = Some(endpoint[i]),
                _ => {}
            }
        }
        for (g, (relaxed, stiff)) in marks {
            if let (Some(r), Some(s), Some(d)) = (relaxed, stiff, goals.get_mut(&g)) {
                d.pair = Some((r, s));
            }
        }
        if goals.is_empty() {
            return Err(Missing);
        }
        let mut roles = BTreeMap::new();
        if let Ok(tr) = t.need(&TRIALS) {
            for (g, r) in tr.get(trials::GOAL)?.iter().zip(tr.get(trials::ROLE)?) {
                roles.insert(*g, r.replace('_', " "));
            }
        }
        Ok(HandStiffness { goals: goals.into_values().collect(), roles })
    }
}

impl Draw for HandStiffness {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let n = self.goals.len() as f64;
        let all = self.goals.iter().flat_map(|g| g.draws.iter().flatten().copied());
        let range = span(all, 0.08);
        // Room above the draws for the legend, so it covers none.
        let top = range.end + 0.35 * (range.end - range.start);
        let mut chart = ChartBuilder::on(root)
            .caption(
                "The hand's stiffness at each posture drawn from the goal's mixture (dots: draws; bar: median; \
                 triangles: the two CMA-ES draws reaching one point with the most different stiffness)",
                caption(14),
            )
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(-0.5..n - 0.5, range.start..top)?;
        let labels: Vec<String> = self
            .goals
            .iter()
            .map(|g| match self.roles.get(&g.goal) {
                Some(role) => format!("{} {role}", g.goal),
                None => g.goal.to_string(),
            })
            .collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(self.goals.len())
            .x_label_formatter(&|x| labels.get(x.round() as usize).cloned().unwrap_or_default())
            .x_desc("goal: id and role in the paper's choice")
            .y_desc("hand stiffness det(K)^(1/3) (N/m), the PAM model settled at the draw")
            .label_style(caption(11))
            .draw()?;
        for (k, (label, colour)) in [("goal babbling (baseline)", BASELINE), ("CMA-ES", CMA)].into_iter().enumerate() {
            let off = if k == 0 { -0.2 } else { 0.2 };
            // A fixed spread across the column (by draw index), so the strip is the same
            // on every rendering.
            let dots = self.goals.iter().enumerate().flat_map(move |(i, g)| {
                g.draws[k].iter().enumerate().map(move |(j, &v)| {
                    let jitter = ((j * 37) % 17) as f64 / 17.0 - 0.5;
                    (i as f64 + off + 0.25 * jitter, v)
                })
            });
            chart
                .draw_series(dots.map(|p| Circle::new(p, 2, colour.mix(0.35).filled())))?
                .label(label)
                .legend(move |(x, y)| Circle::new((x, y), 4, colour.filled()));
            chart.draw_series(self.goals.iter().enumerate().filter(|(_, g)| !g.draws[k].is_empty()).map(
                |(i, g)| {
                    let m = babble_model::errors::median(&g.draws[k]);
                    PathElement::new(
                        vec![(i as f64 + off - 0.16, m), (i as f64 + off + 0.16, m)],
                        BLACK.stroke_width(3),
                    )
                },
            ))?;
        }
        let pairs: Vec<(f64, (f64, f64))> =
            self.goals.iter().enumerate().filter_map(|(i, g)| Some((i as f64 + 0.2, g.pair?))).collect();
        chart
            .draw_series(pairs.iter().flat_map(|&(x, (r, s))| {
                [
                    TriangleMarker::new((x + 0.17, r), 6, BLACK.filled()),
                    TriangleMarker::new((x + 0.17, s), 6, BLACK.filled()),
                ]
            }))?
            .label("the relaxed and the stiffened CMA-ES draw of one point")
            .legend(|(x, y)| TriangleMarker::new((x, y), 6, BLACK.filled()));
        legend(&mut chart, 13, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    }
}
