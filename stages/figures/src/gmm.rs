//! Paper Fig. 9 (baseline vs CMA-ES covariance) and Fig. 10 (static muscle synergies:
//! two postures drawn from the CMA-ES mixture that reach the same point).

use babble_schemas::gmm::{CHANGES, COVARIANCES, REACHES, changes, covariances, reaches};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::skeleton::{self, Skeleton};
use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{BASELINE, Draw, DrawResult, caption, diverging, legend, pressure_colour, span};

/// The goal with the largest covariance change, and its rank-1 pair.
fn headline(t: &RunTables) -> Built<(u32, u32, u32, String, String, f64)> {
    let c = t.need(&CHANGES)?;
    let (rank, change) = (c.get(changes::RANK)?, c.get(changes::CHANGE)?);
    let i = (0..c.rows())
        .filter(|&i| rank[i] == 1)
        .max_by(|&a, &b| change[a].abs().total_cmp(&change[b].abs()))
        .ok_or(Missing)?;
    Ok((
        c.get(changes::GOAL)?[i],
        c.get(changes::MUSCLE_A)?[i],
        c.get(changes::MUSCLE_B)?[i],
        c.get(changes::LABEL_A)?[i].clone(),
        c.get(changes::LABEL_B)?[i].clone(),
        change[i],
    ))
}

pub struct Covariances {
    goal: u32,
    n: usize,
    matrices: Vec<(String, Vec<f64>)>,
    pair: (u32, u32, String, String, f64),
    /// The command unit and its word (`MPa`, `pressure` on a PAM arm).
    unit: (String, &'static str),
}

impl Covariances {
    pub fn from(t: &RunTables) -> Built<Self> {
        let (goal, a, b, la, lb, change) = headline(t)?;
        let cov = t.need(&COVARIANCES)?;
        let n = cov.width;
        let (goals, datasets) = (cov.get(covariances::GOAL)?, cov.get(covariances::DATASET)?);
        let covariance = cov.get(covariances::COVARIANCE)?;
        let mut matrices = Vec::new();
        for name in ["baseline", "cma", "difference"] {
            let i = (0..cov.rows()).find(|&i| goals[i] == goal && datasets[i] == name).ok_or(Missing)?;
            matrices.push((name.to_string(), covariance.row(i).to_vec()));
        }
        Ok(Covariances { goal, n, matrices, pair: (a, b, la, lb, change), unit: (t.command_unit(), t.command_word()) })
    }
}

impl Draw for Covariances {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (a, b, la, lb, change) = &self.pair;
        let (title_area, body) = root.split_vertically(50);
        title_area.titled(
            &format!(
                "Goal {}: muscle-{word} covariance ({unit}²); largest change at muscles {a} ({la}) and {b} ({lb}): {change:+.4}",
                self.goal,
                unit = self.unit.0,
                word = self.unit.1
            ),
            caption(18),
        )?;
        let (body, scale) = body.split_horizontally(body.dim_in_pixel().0.saturating_sub(110));
        let panels = body.split_evenly((1, 3));
        let limit = babble_plot::finite_max(self.matrices.iter().flat_map(|(_, m)| m.iter().map(|v| v.abs())));
        // The colour scale every panel shares: blue negative, white 0, red positive.
        let squared = format!("{}²", self.unit.0);
        babble_plot::colour_bar(&scale, &squared, -limit..limit, &|v| format!("{v:+.3}"), &|v| diverging(v, limit))?;
        let n = self.n as f64;
        for (panel, (name, m)) in panels.iter().zip(&self.matrices) {
            let title = match name.as_str() {
                "baseline" => "goal babbling (baseline)",
                "cma" => "CMA-ES",
                _ => "CMA-ES − baseline",
            };
            let mut chart = ChartBuilder::on(panel)
                .caption(title, caption(16))
                .margin(8)
                .x_label_area_size(42)
                .y_label_area_size(48)
                .build_cartesian_2d(0.5..n + 0.5, (n + 0.5)..0.5)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("muscle")
                .y_desc("muscle")
                .x_labels(self.n / 2)
                .y_labels(self.n / 2)
                .x_label_formatter(&|v| format!("{}", v.round()))
                .y_label_formatter(&|v| format!("{}", v.round()))
                .label_style(caption(10))
                .draw()?;
            chart.draw_series((0..self.n).flat_map(|i| (0..self.n).map(move |j| (i, j))).map(|(i, j)| {
                let (x, y) = (j as f64 + 1.0, i as f64 + 1.0);
                Rectangle::new([(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)], diverging(m[i * self.n + j], limit).filled())
            }))?;
            chart.draw_series(std::iter::once(Rectangle::new(
                [(*b as f64 - 0.5, *a as f64 - 0.5), (*b as f64 + 0.5, *a as f64 + 0.5)],
                BLACK.stroke_width(2),
            )))?;
        }
        Ok(())
    }
}

pub struct Synergy {
    goal: u32,
    postures: [(Vec<f64>, [f64; 3], f64); 2],
    skeletons: [Skeleton; 2],
    /// The two postures' hand stiffness (N/m), relaxed first, when the run has the
    /// `stiffness` stage's pair for this goal: then they are that pair.
    stiffness: Option<[f64; 2]>,
}

/// The `stiffness` stage's relaxed and stiff CMA-ES draws of `goal`: their draw
/// indices and hand stiffness (N/m).
fn stiffness_pair(t: &RunTables, goal: u32) -> Built<Option<[(u32, f64); 2]>> {
    use babble_schemas::stiffness::{POSTURES, postures};
    let Ok(s) = t.need(&POSTURES) else { return Ok(None) };
    let (goals, pair) = (s.get(postures::GOAL)?, s.get(postures::PAIR)?);
    let (sample, endpoint) = (s.get(postures::SAMPLE)?, s.get(postures::ENDPOINT)?);
    let find =
        |mark: &str| (0..s.rows()).find(|&i| goals[i] == goal && pair[i] == mark).map(|i| (sample[i], endpoint[i]));
    Ok(find("relaxed").zip(find("stiff")).map(|(r, s)| [r, s]))
}

impl Synergy {
    pub fn from(t: &RunTables) -> Built<Self> {
        let (goal, ..) = headline(t)?;
        let r = t.need(&REACHES)?;
        let (goals, datasets) = (r.get(reaches::GOAL)?, r.get(reaches::DATASET)?);
        // The measured pressures, as the mixtures were fitted and the stiffness stage
        // settles its draws: the skeleton is the arm the regulators held.
        let (error, q) = (r.get(reaches::ERROR)?, r.get(reaches::Q)?);
        let mut rows: Vec<usize> = (0..r.rows()).filter(|&i| goals[i] == goal && datasets[i] == "cma").collect();
        rows.sort_by(|&a, &b| error[a].total_cmp(&error[b]));
        rows.truncate(30);
        let xs = r.points(reaches::X, reaches::Y, reaches::Z)?;
        let p = |k: usize| (q.row(k).to_vec(), xs[k], error[k]);
        let skeletons = |postures: &[(Vec<f64>, [f64; 3], f64); 2]| -> Built<[Skeleton; 2]> {
            Ok([skeleton::at(&postures[0].0).ok_or(Missing)?, skeleton::at(&postures[1].0).ok_or(Missing)?])
        };
        // The stiffness stage's relaxed and stiffened draws of one point, when the run has them.
        if let Some([(relaxed, kr), (stiff, ks)]) = stiffness_pair(t, goal)? {
            let sample = r.get(reaches::SAMPLE)?;
            let row = |s: u32| {
                (0..r.rows()).find(|&i| goals[i] == goal && datasets[i] == "cma" && sample[i] == s).ok_or(Missing)
            };
            let postures = [p(row(relaxed)?), p(row(stiff)?)];
            let skeletons = skeletons(&postures)?;
            return Ok(Synergy { goal, postures, skeletons, stiffness: Some([kr, ks]) });
        }
        // Else, of the best reaches, the two most different postures that end within 1 cm of each other.
        let mut best: Option<(f64, usize, usize)> = None;
        for (k, &i) in rows.iter().enumerate() {
            for &j in &rows[k + 1..] {
                let dx = (0..3).map(|d| (xs[i][d] - xs[j][d]).powi(2)).sum::<f64>().sqrt();
                let dq: f64 = q.row(i).iter().zip(q.row(j)).map(|(a, b)| (a - b).powi(2)).sum();
                if dx < 0.01 && best.is_none_or(|b| dq > b.0) {
                    best = Some((dq, i, j));
                }
            }
        }
        let (_, i, j) = best.ok_or(Missing)?;
        let postures = [p(i), p(j)];
        let skeletons = skeletons(&postures)?;
        Ok(Synergy { goal, postures, skeletons, stiffness: None })
    }
}

impl Draw for Synergy {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (title_area, body) = root.split_vertically(40);
        title_area.titled(
            &format!(
                "Goal {}: two postures drawn from the CMA-ES mixture that reach the same point (side view)",
                self.goal
            ),
            caption(16),
        )?;
        let panels = body.split_evenly((1, 2));
        // Muscles are drawn beside the bones they span, fanned out so each stays
        // visible; the ranges hold every line drawn, at one scale on both axes.
        let fan = |m: usize| 0.012 * ((m % 6) as f64 - 2.5);
        let muscle = |s: &Skeleton, m: usize| {
            let (a, b) = s.muscles[m];
            let off = fan(m);
            [(a[0] + off, a[2] + 0.3 * off), (b[0] + off, b[2] + 0.3 * off)]
        };
        let mut points: Vec<(f64, f64)> = Vec::new();
        for (s, (_, x, _)) in self.skeletons.iter().zip(&self.postures) {
            points.extend(s.chain.iter().map(|p| (p[0], p[2])));
            points.extend((0..s.muscles.len()).flat_map(|m| muscle(s, m)));
            points.push((x[0], x[2]));
        }
        let (rx, rz) = (span(points.iter().map(|p| p.0), 0.08), span(points.iter().map(|p| p.1), 0.08));
        for (k, panel) in panels.iter().enumerate() {
            let (q, x, e) = &self.postures[k];
            let s = &self.skeletons[k];
            let title = match self.stiffness {
                Some(stiffness) => format!(
                    "{}: hand stiffness {:.0} N/m (error {:.1} cm)",
                    ["relaxed", "stiffened"][k],
                    stiffness[k],
                    e * 100.0
                ),
                None => format!("posture {} (error {:.1} cm)", k + 1, e * 100.0),
            };
            let area = panel.titled(&title, caption(15))?;
            let mut chart = babble_plot::spatial(&area, &title, rx.clone(), rz.clone(), ("x (m)", "z (m)"))?;
            {
                let chart = &mut chart;
                chart
                    .draw_series(LineSeries::new(s.chain.iter().map(|p| (p[0], p[2])), BLACK.stroke_width(4)))?
                    .label("bones: the noiseless arm settled at these pressures")
                    .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BLACK.stroke_width(4)));
                for (m, &p) in q.iter().enumerate().take(s.muscles.len()) {
                    chart.draw_series(LineSeries::new(muscle(s, m), pressure_colour(p).stroke_width(3)))?;
                }
                chart
                    .draw_series(s.chain.iter().map(|p| Circle::new((p[0], p[2]), 4, BASELINE.filled())))?
                    .label("joints")
                    .legend(|(x, y)| Circle::new((x, y), 4, BASELINE.filled()));
                chart
                    .draw_series(std::iter::once(Circle::new((x[0], x[2]), 7, RED.stroke_width(2))))?
                    .label("hand marker, as reached")
                    .legend(|(x, y)| Circle::new((x, y), 6, RED.stroke_width(2)));
                chart
                    .draw_series(std::iter::once(Circle::new((0.0, 0.0), 6, RED.filled())))?
                    .label("base marker (origin)")
                    .legend(|(x, y)| Circle::new((x, y), 5, RED.filled()));
                if k == 0 {
                    babble_plot::pressure_key(chart)?;
                }
                legend(chart, 12, SeriesLabelPosition::UpperRight)?;
            }
        }
        Ok(())
    }
}
