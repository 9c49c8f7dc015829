//! Paper Fig. 3 (error over samples), Fig. 4 (error histograms of X_C and X_S) and
//! Fig. 5 (prototype spheres S around X_S).

use babble_schemas::goal_babbling::{EVALUATION, MODEL, evaluation, model};
use babble_schemas::goal_space::{GOALS, goals};
use babble_schemas::outlier_cut::{self, evaluation as cut_evaluation, xs as cut_xs};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{BASELINE, CMA, Draw, DrawResult, GREY, caption, finite_max, legend, ring, span};

struct Errors {
    /// (checkpoint, mean error in cm) of the open-loop model on X_C.
    curve: Vec<(f64, f64)>,
    /// Final errors with feedback (cm).
    xc_fb: Vec<f64>,
    xs_fb: Vec<f64>,
}

/// X_C from goal babbling's own evaluation; X_S, when the run has cut it, from the
/// outlier cut's (a run without one draws X_C alone).
fn errors(t: &RunTables) -> Built<Errors> {
    let e = t.need(&EVALUATION)?;
    let (cp, set, fb, err) = (
        e.get(evaluation::CHECKPOINT)?,
        e.get(evaluation::GOAL_SET)?,
        e.get(evaluation::FEEDBACK)?,
        e.get(evaluation::ERROR)?,
    );
    let mut by_cp: std::collections::BTreeMap<u32, (f64, usize)> = Default::default();
    let mut xc_fb = Vec::new();
    for i in 0..e.rows() {
        match (set[i].as_str(), fb[i]) {
            ("X_C", false) => {
                let s = by_cp.entry(cp[i]).or_default();
                s.0 += err[i];
                s.1 += 1;
            }
            ("X_C", true) => xc_fb.push(100.0 * err[i]),
            _ => {}
        }
    }
    let xs_fb: Vec<f64> = match t.get(&outlier_cut::EVALUATION) {
        Some(e) => {
            let (set, fb, err) =
                (e.get(cut_evaluation::GOAL_SET)?, e.get(cut_evaluation::FEEDBACK)?, e.get(cut_evaluation::ERROR)?);
            (0..e.rows()).filter(|&i| set[i] == "X_S" && fb[i]).map(|i| 100.0 * err[i]).collect()
        }
        None => Vec::new(),
    };
    let curve = by_cp.iter().map(|(c, (s, n))| (*c as f64, 100.0 * s / *n as f64)).collect();
    Ok(Errors { curve, xc_fb, xs_fb })
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

pub struct ErrorCurve(Errors);

impl ErrorCurve {
    pub fn from(t: &RunTables) -> Built<Self> {
        let e = errors(t)?;
        if e.curve.is_empty() {
            return Err(Missing);
        }
        Ok(ErrorCurve(e))
    }
}

impl Draw for ErrorCurve {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let e = &self.0;
        let x_max = e.curve.last().map_or(1.0, |c| c.0).max(1.0);
        let y_max = (finite_max(e.curve.iter().map(|c| c.1)) * 1.1).max(1e-6);
        let mut chart = ChartBuilder::on(root)
            .caption("Goal babbling: mean reaching error over learning", caption(22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..x_max * 1.04, 0.0..y_max)?;
        chart
            .configure_mesh()
            .x_desc("samples learned")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_desc("mean reaching error (cm)")
            .label_style(caption(14))
            .axis_desc_style(caption(16))
            .draw()?;
        chart
            .draw_series(LineSeries::new(e.curve.iter().copied(), BASELINE.stroke_width(2)))?
            .label("X_C, open loop")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BASELINE.stroke_width(2)));
        chart.draw_series(e.curve.iter().map(|&(x, y)| Circle::new((x, y), 4, BASELINE.filled())))?;
        // With feedback is measured once, after learning: a marker there, not a line
        // across samples it was never measured at.
        if !e.xc_fb.is_empty() {
            let m = mean(&e.xc_fb);
            chart
                .draw_series(std::iter::once(TriangleMarker::new((x_max, m), 8, GREY.filled())))?
                .label(format!("X_C with feedback, after learning: {m:.2} cm"))
                .legend(|(x, y)| TriangleMarker::new((x, y), 7, GREY.filled()));
        }
        if !e.xs_fb.is_empty() {
            let m = mean(&e.xs_fb);
            chart
                .draw_series(std::iter::once(Cross::new((x_max, m), 7, CMA.stroke_width(3))))?
                .label(format!("X_S with feedback, after learning: {m:.2} cm"))
                .legend(|(x, y)| Cross::new((x, y), 6, CMA.stroke_width(3)));
        }
        legend(&mut chart, 15, SeriesLabelPosition::MiddleRight)?;
        Ok(())
    }
}

pub struct ErrorHistograms(Errors);

impl ErrorHistograms {
    pub fn from(t: &RunTables) -> Built<Self> {
        let e = errors(t)?;
        if e.xc_fb.is_empty() {
            return Err(Missing);
        }
        Ok(ErrorHistograms(e))
    }
}

impl Draw for ErrorHistograms {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let e = &self.0;
        let bin = 0.5;
        let top = finite_max(e.xc_fb.iter().chain(&e.xs_fb).copied());
        let bins = ((top / bin).ceil() as usize).clamp(1, 400);
        let count = |v: &[f64]| {
            let mut c = vec![0usize; bins];
            for x in v.iter().filter(|x| x.is_finite()) {
                c[((x / bin) as usize).min(bins - 1)] += 1;
            }
            c
        };
        let (cc, cs) = (count(&e.xc_fb), count(&e.xs_fb));
        let y_max = cc.iter().chain(&cs).copied().max().unwrap_or(1) as f64 * 1.15;
        let mut chart = ChartBuilder::on(root)
            .caption("Reaching error with feedback: X_C against X_S", caption(22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..bins as f64 * bin, 0.0..y_max)?;
        chart
            .configure_mesh()
            .x_desc("reaching error (cm)")
            .y_desc("goals")
            .label_style(caption(14))
            .axis_desc_style(caption(16))
            .draw()?;
        for (label, c, colour, shift) in [
            (format!("X_C ({} goals, mean {:.2} cm)", e.xc_fb.len(), mean(&e.xc_fb)), &cc, BASELINE, 0.0),
            (format!("X_S ({} goals, mean {:.2} cm)", e.xs_fb.len(), mean(&e.xs_fb)), &cs, CMA, 0.5),
        ] {
            chart
                .draw_series(c.iter().enumerate().map(|(k, &n)| {
                    let x0 = k as f64 * bin + shift * bin;
                    Rectangle::new([(x0, 0.0), (x0 + 0.5 * bin, n as f64)], colour.mix(0.8).filled())
                }))?
                .label(label)
                .legend(move |(x, y)| Rectangle::new([(x - 6, y - 6), (x + 6, y + 6)], colour.filled()));
        }
        legend(&mut chart, 15, SeriesLabelPosition::MiddleRight)?;
        Ok(())
    }
}

pub struct Prototypes {
    centres: Vec<[f64; 3]>,
    radius: f64,
    xs: Vec<[f64; 3]>,
    xc: Vec<[f64; 3]>,
}

impl Prototypes {
    pub fn from(t: &RunTables) -> Built<Self> {
        let m = t.need(&MODEL)?;
        let centres = m.points(model::CX, model::CY, model::CZ)?;
        let radius = m.get(model::RADIUS)?.first().copied().ok_or(Missing)?;
        let xs = t.need(&outlier_cut::XS)?.points(cut_xs::X, cut_xs::Y, cut_xs::Z)?;
        let xc = t.need(&GOALS)?.points(goals::X, goals::Y, goals::Z)?;
        Ok(Prototypes { centres, radius, xs, xc })
    }
}

impl Draw for Prototypes {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((1, 2));
        let all: Vec<[f64; 3]> = self.centres.iter().chain(&self.xc).copied().collect();
        for (panel, (a, b, name)) in panels.iter().zip([(0usize, 2usize, "x (m)"), (1, 2, "y (m)")]) {
            // The plot area: the panel less its margins, label areas and caption.
            let (w, h) = panel.dim_in_pixel();
            let (ra, rb) = babble_plot::equal_aspect(
                span(all.iter().map(|p| p[a]), 0.1),
                span(all.iter().map(|p| p[b]), 0.1),
                (w.saturating_sub(30 + 55), h.saturating_sub(30 + 40 + 30)),
            );
            let title = if a == 0 { "Prototype spheres S and X_S, side view" } else { "front view" };
            let mut chart = ChartBuilder::on(panel)
                .caption(title, caption(20))
                .margin(15)
                .x_label_area_size(40)
                .y_label_area_size(55)
                .build_cartesian_2d(ra, rb)?;
            chart.configure_mesh().x_desc(name).y_desc("z (m)").label_style(caption(12)).draw()?;
            babble_plot::note_spatial(&chart, title);
            for c in &self.centres {
                chart.draw_series(LineSeries::new(ring((c[a], c[b]), self.radius), CMA.mix(0.35)))?;
            }
            chart
                .draw_series(self.xc.iter().map(|p| Cross::new((p[a], p[b]), 3, GREY)))?
                .label("X_C")
                .legend(|(x, y)| Cross::new((x, y), 4, GREY));
            chart
                .draw_series(self.xs.iter().map(|p| Circle::new((p[a], p[b]), 4, BASELINE.filled())))?
                .label(format!("X_S ({} goals inside S)", self.xs.len()))
                .legend(|(x, y)| Circle::new((x, y), 4, BASELINE.filled()));
            legend(&mut chart, 13, SeriesLabelPosition::MiddleRight)?;
        }
        Ok(())
    }
}
