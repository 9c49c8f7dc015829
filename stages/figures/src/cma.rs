//! Paper Fig. 6 (the selected goals with their local samples), Fig. 7 (reaching error
//! and muscle variability, goal babbling vs CMA-ES) and Fig. 8 (one CMA-ES trial).

use std::collections::BTreeMap;

use babble_schemas::cma_babbling::{GENERATIONS, QX, TRIALS, generations, qx, trials};
use babble_schemas::gmm::{SUMMARY, summary};
use babble_schemas::outlier_cut::{XS, xs};
use plotters::coord::Shift;
use plotters::prelude::*;

use babble_rundir::settings;

use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{BASELINE, CMA, Draw, DrawResult, GREY, caption, finite_max, legend, ring, span};

pub struct SelectedGoals {
    goals: Vec<(u32, [f64; 3])>,
    local: Vec<(u32, [f64; 3])>,
    xs: Vec<[f64; 3]>,
    radius: f64,
}

impl SelectedGoals {
    pub fn from(t: &RunTables) -> Built<Self> {
        let tr = t.need(&TRIALS)?;
        let mut goals: BTreeMap<u32, [f64; 3]> = BTreeMap::new();
        for (g, p) in tr.get(trials::GOAL)?.iter().zip(tr.points(trials::GX, trials::GY, trials::GZ)?) {
            goals.insert(*g, p);
        }
        let q = t.need(&QX)?;
        let local = q.get(qx::GOAL)?.iter().copied().zip(q.points(qx::X, qx::Y, qx::Z)?).collect();
        // The radius the local samples were collected in: without it the figure cannot
        // say what it draws, so it is skipped rather than drawn with a guess.
        let radius = t.setting::<f64>(&TRIALS, settings::CMA_RADIUS).ok_or(Missing)?;
        // X_S is only the backdrop: without an outlier cut the goals are drawn alone.
        let xs = match t.get(&XS) {
            Some(x) => x.points(xs::X, xs::Y, xs::Z)?,
            None => Vec::new(),
        };
        Ok(SelectedGoals { goals: goals.into_iter().collect(), local, xs, radius })
    }
}

impl Draw for SelectedGoals {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((1, 2));
        let all: Vec<[f64; 3]> = self.xs.iter().chain(self.goals.iter().map(|g| &g.1)).copied().collect();
        let colour = |goal: u32| {
            let k = self.goals.iter().position(|g| g.0 == goal).unwrap_or(0);
            Palette99::pick(k).to_rgba()
        };
        for (panel, (a, b, name)) in panels.iter().zip([(0usize, 2usize, "x (m)"), (1, 2, "y (m)")]) {
            let title = if a == 0 {
                format!(
                    "{} selected goals and their {:.0} cm local samples, side view",
                    self.goals.len(),
                    self.radius * 100.0
                )
            } else {
                "front view".to_string()
            };
            // Equal scales, so the 2 cm spheres are drawn round.
            let (w, h) = panel.dim_in_pixel();
            let (ra, rb) = babble_plot::equal_aspect(
                span(all.iter().map(|p| p[a]), 0.15),
                span(all.iter().map(|p| p[b]), 0.15),
                (w.saturating_sub(30 + 55), h.saturating_sub(30 + 40 + 25)),
            );
            let mut chart = ChartBuilder::on(panel)
                .caption(&title, caption(18))
                .margin(15)
                .x_label_area_size(40)
                .y_label_area_size(55)
                .build_cartesian_2d(ra, rb)?;
            chart.configure_mesh().x_desc(name).y_desc("z (m)").label_style(caption(12)).draw()?;
            babble_plot::note_spatial(&chart, &title);
            chart.draw_series(self.xs.iter().map(|p| Cross::new((p[a], p[b]), 3, GREY.mix(0.7))))?;
            chart.draw_series(self.local.iter().map(|(g, p)| Circle::new((p[a], p[b]), 2, colour(*g).filled())))?;
            for (g, p) in &self.goals {
                chart.draw_series(LineSeries::new(ring((p[a], p[b]), self.radius), colour(*g).stroke_width(1)))?;
                chart.draw_series(std::iter::once(TriangleMarker::new((p[a], p[b]), 6, BLACK.filled())))?;
                chart.draw_series(std::iter::once(Text::new(
                    format!("{g}"),
                    (p[a] + 0.4 * self.radius, p[b] + 0.4 * self.radius),
                    caption(12),
                )))?;
            }
        }
        Ok(())
    }
}

struct Bar {
    goal: u32,
    error: [(f64, f64); 2],
    variance: [(f64, f64); 2],
}

/// The bars, how many postures each mixture's were drawn from (the run's `draws`),
/// and each goal's role in the paper's choice (from `cma-babbling/trials`).
/// And the command unit and its word (`MPa`, `pressure` on a PAM arm).
pub struct ErrorVariance(Vec<Bar>, u32, BTreeMap<u32, String>, (String, &'static str));

impl ErrorVariance {
    pub fn from(t: &RunTables) -> Built<Self> {
        let s = t.need(&SUMMARY)?;
        let (goal, dataset) = (s.get(summary::GOAL)?, s.get(summary::DATASET)?);
        let (error_mean, error_std) = (s.get(summary::ERROR_MEAN)?, s.get(summary::ERROR_STD)?);
        let (variance_mean, variance_std) = (s.get(summary::VARIANCE_MEAN)?, s.get(summary::VARIANCE_STD)?);
        let mut bars: BTreeMap<u32, Bar> = BTreeMap::new();
        for i in 0..s.rows() {
            let g = goal[i];
            let k = if dataset[i] == "cma" { 1 } else { 0 };
            let b = bars.entry(g).or_insert(Bar { goal: g, error: [(0.0, 0.0); 2], variance: [(0.0, 0.0); 2] });
            b.error[k] = (100.0 * error_mean[i], 100.0 * error_std[i]);
            b.variance[k] = (1e3 * variance_mean[i], 1e3 * variance_std[i]);
        }
        if bars.is_empty() {
            return Err(Missing);
        }
        let draws = s.get(summary::SAMPLES)?.first().copied().unwrap_or(0);
        let mut roles = BTreeMap::new();
        if let Ok(tr) = t.need(&TRIALS) {
            for (g, r) in tr.get(trials::GOAL)?.iter().zip(tr.get(trials::ROLE)?) {
                roles.insert(*g, r.replace('_', " "));
            }
        }
        Ok(ErrorVariance(bars.into_values().collect(), draws, roles, (t.command_unit(), t.command_word())))
    }
}

impl Draw for ErrorVariance {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((2, 1));
        let n = self.0.len() as f64;
        for (p, panel) in panels.iter().enumerate() {
            let get = |b: &Bar, k: usize| if p == 0 { b.error[k] } else { b.variance[k] };
            let top = self
                .0
                .iter()
                .flat_map(|b| (0..2).map(move |k| (b, k)))
                .map(|(b, k)| get(b, k).0 + get(b, k).1)
                .filter(|v| v.is_finite())
                .fold(1e-6, f64::max);
            // A whisker below 0 is cut there (an error or a variance is not negative): said.
            let cut = self.0.iter().any(|b| (0..2).any(|k| get(b, k).0 < get(b, k).1));
            let cut = if cut { "; whiskers cut at 0" } else { "" };
            let variance_unit = format!("variance (10⁻³ {}²)", self.3.0);
            let (title, unit) = if p == 0 {
                (
                    format!(
                        "Reaching error of the {} postures drawn from each goal's mixture (bar: mean, whiskers: ± 1 std \
                         of the draws{cut})",
                        self.1
                    ),
                    "error (cm)",
                )
            } else {
                (
                    format!(
                        "Muscle-{} variance of the drawn postures (bar: mean over the muscles, whiskers: ± 1 std \
                         over the muscles{cut})",
                        self.3.1
                    ),
                    &*variance_unit,
                )
            };
            // The top third is left free for the legend, so it covers no whisker.
            let mut chart = ChartBuilder::on(panel)
                .caption(title, caption(15))
                .margin(12)
                .x_label_area_size(48)
                .y_label_area_size(60)
                .build_cartesian_2d(-0.5..n - 0.5, 0.0..top * 1.4)?;
            let labels: Vec<String> = self
                .0
                .iter()
                .map(|b| match self.2.get(&b.goal) {
                    Some(role) => format!("{} {role}", b.goal),
                    None => b.goal.to_string(),
                })
                .collect();
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(self.0.len())
                .x_label_formatter(&|x| labels.get(x.round() as usize).cloned().unwrap_or_default())
                .x_desc("goal: id and role in the paper's choice")
                .y_desc(unit)
                .label_style(caption(11))
                .draw()?;
            for (k, (label, colour)) in
                [("goal babbling (baseline)", BASELINE), ("CMA-ES", CMA)].into_iter().enumerate()
            {
                let off = if k == 0 { -0.2 } else { 0.2 };
                chart
                    .draw_series(self.0.iter().enumerate().map(|(i, b)| {
                        let (m, _) = get(b, k);
                        Rectangle::new([(i as f64 + off - 0.18, 0.0), (i as f64 + off + 0.18, m)], colour.filled())
                    }))?
                    .label(label)
                    .legend(move |(x, y)| Rectangle::new([(x - 6, y - 6), (x + 6, y + 6)], colour.filled()));
                chart.draw_series(self.0.iter().enumerate().map(|(i, b)| {
                    let (m, s) = get(b, k);
                    ErrorBar::new_vertical(i as f64 + off, (m - s).max(0.0), m, m + s, BLACK.stroke_width(1), 6)
                }))?;
            }
            legend(&mut chart, 13, SeriesLabelPosition::UpperLeft)?;
        }
        Ok(())
    }
}

/// (generation, σ, min std, max std, best f)
type GenerationRow = (f64, f64, f64, f64, f64);

pub struct CmaTrial {
    goal: u32,
    trial: u32,
    rows: Vec<GenerationRow>,
    f_target: Option<f64>,
    /// The command unit σ and the stds are in.
    unit: String,
}

impl CmaTrial {
    /// The longest trial of the run (the most generations), the most telling one.
    pub fn from(t: &RunTables) -> Built<Self> {
        let g = t.need(&GENERATIONS)?;
        let (goal, trial, generation) =
            (g.get(generations::GOAL)?, g.get(generations::TRIAL)?, g.get(generations::GENERATION)?);
        let (sigma, min_std) = (g.get(generations::SIGMA)?, g.get(generations::MIN_STD)?);
        let (max_std, best_f) = (g.get(generations::MAX_STD)?, g.get(generations::BEST_F)?);
        let mut by: BTreeMap<(u32, u32), Vec<GenerationRow>> = BTreeMap::new();
        for i in 0..g.rows() {
            by.entry((goal[i], trial[i])).or_default().push((
                generation[i] as f64,
                sigma[i],
                min_std[i],
                max_std[i],
                best_f[i],
            ));
        }
        let ((goal, trial), rows) =
            by.into_iter().max_by_key(|(k, r)| (r.len(), std::cmp::Reverse(*k))).ok_or(Missing)?;
        let f_target = t.setting::<f64>(&GENERATIONS, settings::CMA_F_TARGET);
        Ok(CmaTrial { goal, trial, rows, f_target, unit: t.command_unit() })
    }
}

impl Draw for CmaTrial {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((2, 1));
        let gens = self.rows.last().map_or(1.0, |r| r.0);
        // The top third stays free for the legend.
        let top = finite_max(self.rows.iter().map(|r| r.1.max(r.3))) * 1.45;
        let mut chart = ChartBuilder::on(&panels[0])
            .caption(format!("CMA-ES trial {} of goal {}: step size and spread", self.trial, self.goal), caption(20))
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..gens + 1.0, 0.0..top.max(1e-6))?;
        chart
            .configure_mesh()
            .x_desc("generation")
            .y_desc(self.unit.as_str())
            .x_label_formatter(&|v| format!("{v:.0}"))
            .label_style(caption(12))
            .draw()?;
        for (label, k, colour) in [("σ", 1usize, BLACK), ("min std σ√C_ii", 2, BASELINE), ("max std σ√C_ii", 3, CMA)]
        {
            let pick = move |r: &GenerationRow| match k {
                1 => r.1,
                2 => r.2,
                _ => r.3,
            };
            chart
                .draw_series(LineSeries::new(self.rows.iter().map(|r| (r.0, pick(r))), colour.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], colour.stroke_width(2)));
        }
        legend(&mut chart, 13, SeriesLabelPosition::UpperRight)?;
        let f_top = finite_max(self.rows.iter().map(|r| r.4).chain(self.f_target)) * 1.45;
        let mut chart = ChartBuilder::on(&panels[1])
            .caption("best f = c·‖x* − x‖ per generation", caption(20))
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..gens + 1.0, 0.0..f_top.max(1e-6))?;
        chart
            .configure_mesh()
            .x_desc("generation")
            .y_desc("f")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .label_style(caption(12))
            .draw()?;
        chart
            .draw_series(LineSeries::new(self.rows.iter().map(|r| (r.0, r.4)), GREY.stroke_width(2)))?
            .label("best f of the generation")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], GREY.stroke_width(2)));
        if let Some(f) = self.f_target {
            chart
                .draw_series(DashedLineSeries::new(vec![(0.0, f), (gens + 1.0, f)], 8, 5, RED.stroke_width(2)))?
                .label(format!("f* = {f}"))
                .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], RED.stroke_width(2)));
        }
        legend(&mut chart, 13, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}
