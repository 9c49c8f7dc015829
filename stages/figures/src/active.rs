//! The active learner's figures (beyond the paper): the k-d tree's leaves coloured by
//! competence around the task space it found, and learning progress over the run.

use std::collections::BTreeMap;

use babble_schemas::active_goal_babbling::{ATTEMPTS, HISTORY, REGIONS, attempts, history, regions};
use babble_schemas::goal_babbling::{SAMPLES, samples};
use babble_schemas::goal_space::{GOALS, goals};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{BASELINE, CMA, Draw, DrawResult, GREY, Glyph, caption, finite_max, legend, sequential, span};

type P3 = [f64; 3];

/// A competent leaf's colour, where colour names a kind and not a value.
const COMPETENT: RGBColor = RGBColor(40, 160, 70);

struct Leaf {
    lo: P3,
    hi: P3,
    competence: f64,
    competent: bool,
}

pub struct Regions {
    leaves: Vec<Leaf>,
    task: Vec<P3>,
    /// Where the hand went: the panels are drawn around it (the goal box is far larger).
    hand: Vec<P3>,
}

impl Regions {
    pub fn from(t: &RunTables) -> Built<Self> {
        let r = t.need(&REGIONS)?;
        let (leaf, competence, competent) =
            (r.get(regions::LEAF)?, r.get(regions::COMPETENCE)?, r.get(regions::COMPETENT)?);
        let lo = r.points(regions::LO_X, regions::LO_Y, regions::LO_Z)?;
        let hi = r.points(regions::HI_X, regions::HI_Y, regions::HI_Z)?;
        let mut leaves: Vec<Leaf> = (0..r.rows())
            .filter(|&i| leaf[i])
            .map(|i| Leaf { lo: lo[i], hi: hi[i], competence: competence[i], competent: competent[i] })
            .collect();
        // Competent leaves last, so they are drawn on top.
        leaves.sort_by(|a, b| a.competence.total_cmp(&b.competence));
        let task = t.need(&GOALS)?.points(goals::X, goals::Y, goals::Z)?;
        let hand = t.need(&SAMPLES)?.points(samples::X, samples::Y, samples::Z)?;
        Ok(Regions { leaves, task, hand })
    }
}

impl Draw for Regions {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (body, scale) = root.split_horizontally(root.dim_in_pixel().0.saturating_sub(110));
        babble_plot::colour_bar(&scale, "competence", 0.0..1.0, &|v| format!("{v:.1}"), &sequential)?;
        // The leaves fill the plot: the legend goes below it, covering nothing.
        let (body, key) = body.split_vertically(body.dim_in_pixel().1.saturating_sub(36));
        babble_plot::legend_row(
            &key,
            &[
                (Glyph::Dot(GREY, 3), "hand (every 10th sample)".to_string()),
                (Glyph::Dot(BASELINE, 4), format!("task space found ({} grid points)", self.task.len())),
                (Glyph::Outline(BLACK), "leaf, shaded by competence (outlined: competent)".to_string()),
            ],
            13,
        )?;
        let panels = body.split_evenly((1, 2));
        for (panel, (a, b, name, title)) in panels.iter().zip([
            (0usize, 2usize, "x (m)", "Leaves of the k-d tree by competence, side view"),
            (1, 2, "y (m)", "front view"),
        ]) {
            let area = panel.titled(title, caption(18))?;
            let (x, z) = (span(self.hand.iter().map(|p| p[a]), 0.25), span(self.hand.iter().map(|p| p[b]), 0.25));
            let mut chart = babble_plot::spatial(&area, title, x, z, (name, "z (m)"))?;
            let (xa, xb) = (chart.x_range().start, chart.x_range().end);
            let (ya, yb) = (chart.y_range().start, chart.y_range().end);
            // Each leaf's shadow on the plane, clipped to the view; the projections of
            // leaves behind one another overlap, so they are translucent.
            chart.draw_series(self.leaves.iter().filter_map(|l| {
                let x0 = l.lo[a].max(xa);
                let x1 = l.hi[a].min(xb);
                let y0 = l.lo[b].max(ya);
                let y1 = l.hi[b].min(yb);
                (x0 < x1 && y0 < y1).then(|| {
                    let c = sequential(l.competence);
                    Rectangle::new([(x0, y0), (x1, y1)], c.mix(if l.competent { 0.45 } else { 0.12 }).filled())
                })
            }))?;
            chart.draw_series(self.leaves.iter().filter(|l| l.competent).map(|l| {
                Rectangle::new(
                    [(l.lo[a].max(xa), l.lo[b].max(ya)), (l.hi[a].min(xb), l.hi[b].min(yb))],
                    BLACK.stroke_width(1),
                )
            }))?;
            chart.draw_series(self.hand.iter().step_by(10).map(|p| Circle::new((p[a], p[b]), 1, GREY.filled())))?;
            chart.draw_series(self.task.iter().map(|p| Circle::new((p[a], p[b]), 4, BASELINE.filled())))?;
        }
        Ok(())
    }
}

pub struct Progress {
    /// Per leaf: (samples, progress) over the snapshots it lived through.
    leaves: BTreeMap<u32, Vec<(f64, f64)>>,
    /// (samples, leaves, competent leaves).
    counts: Vec<(f64, f64, f64)>,
    /// (end sample, median error of the 25 attempts ending there and before, cm).
    errors: Vec<(f64, f64)>,
}

impl Progress {
    pub fn from(t: &RunTables) -> Built<Self> {
        let h = t.need(&HISTORY)?;
        let (sample, region, progress, competent) =
            (h.get(history::SAMPLE)?, h.get(history::REGION)?, h.get(history::PROGRESS)?, h.get(history::COMPETENT)?);
        if h.rows() == 0 {
            return Err(Missing);
        }
        let mut leaves: BTreeMap<u32, Vec<(f64, f64)>> = BTreeMap::new();
        let mut by_sample: BTreeMap<u32, (f64, f64)> = BTreeMap::new();
        for i in 0..h.rows() {
            leaves.entry(region[i]).or_default().push((f64::from(sample[i]), progress[i]));
            let c = by_sample.entry(sample[i]).or_default();
            c.0 += 1.0;
            c.1 += f64::from(u8::from(competent[i]));
        }
        let counts = by_sample.into_iter().map(|(s, (n, c))| (f64::from(s), n, c)).collect();
        let a = t.need(&ATTEMPTS)?;
        let (end, error, outcome) = (a.get(attempts::END)?, a.get(attempts::ERROR)?, a.get(attempts::OUTCOME)?);
        let judged: Vec<(f64, f64)> =
            (0..a.rows()).filter(|&i| outcome[i] != "unfinished").map(|i| (f64::from(end[i]), error[i])).collect();
        let errors = (0..judged.len())
            .map(|i| {
                let mut w: Vec<f64> = judged[i.saturating_sub(24)..=i].iter().map(|j| j.1).collect();
                w.sort_by(f64::total_cmp);
                (judged[i].0, 100.0 * w[w.len() / 2])
            })
            .collect();
        Ok(Progress { leaves, counts, errors })
    }
}

impl Draw for Progress {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((2, 1));
        let x_max = self.counts.last().map_or(1.0, |c| c.0).max(1.0);
        // The top third stays free for the legend.
        let p_max = (finite_max(self.leaves.values().flatten().map(|p| p.1)) * 1.45).max(1e-3);
        let e_max = (finite_max(self.errors.iter().map(|e| e.1)) * 1.1).max(1e-3);
        let mut chart = ChartBuilder::on(&panels[0])
            .caption("Learning progress of the leaves, and the attempts' error", caption(20))
            .margin(15)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .right_y_label_area_size(60)
            .build_cartesian_2d(0.0..x_max, 0.0..p_max)?
            .set_secondary_coord(0.0..x_max, 0.0..e_max);
        chart
            .configure_mesh()
            .x_desc("samples")
            .y_desc("progress (Δ competence)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .label_style(caption(12))
            .draw()?;
        chart.configure_secondary_axes().y_desc("median attempt error (cm)").label_style(caption(12)).draw()?;
        // Hundreds of leaves' lines are a tangle: their spread per snapshot instead.
        let mut at: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
        for &(x, p) in self.leaves.values().flatten() {
            at.entry(x.to_bits()).or_default().push(p);
        }
        let mut spread: Vec<(f64, [f64; 4])> = at
            .into_iter()
            .map(|(x, mut v)| {
                v.sort_by(f64::total_cmp);
                let q = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
                (f64::from_bits(x), [q(0.25), q(0.5), q(0.75), q(1.0)])
            })
            .collect();
        spread.sort_by(|a, b| a.0.total_cmp(&b.0));
        let band: Vec<(f64, f64)> =
            spread.iter().map(|(x, q)| (*x, q[2])).chain(spread.iter().rev().map(|(x, q)| (*x, q[0]))).collect();
        chart
            .draw_series(std::iter::once(Polygon::new(band, GREY.mix(0.3).filled())))?
            .label("middle half of the leaves")
            .legend(|(x, y)| Rectangle::new([(x - 10, y - 5), (x + 10, y + 5)], GREY.mix(0.3).filled()));
        chart
            .draw_series(LineSeries::new(spread.iter().map(|(x, q)| (*x, q[1])), BLACK.stroke_width(2)))?
            .label("median leaf")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BLACK.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(spread.iter().map(|(x, q)| (*x, q[3])), BASELINE.stroke_width(1)))?
            .label("most progressing leaf")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BASELINE.stroke_width(1)));
        chart
            .draw_secondary_series(LineSeries::new(self.errors.iter().copied(), CMA.stroke_width(2)))?
            .label("median error of the last 25 attempts (right axis)")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], CMA.stroke_width(2)));
        legend(&mut chart, 12, SeriesLabelPosition::UpperRight)?;

        let n_max = finite_max(self.counts.iter().map(|c| c.1)) * 1.1 + 1.0;
        let mut chart = ChartBuilder::on(&panels[1])
            .caption("Leaves of the tree, and the competent ones", caption(20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..x_max, 0.0..n_max)?;
        chart
            .configure_mesh()
            .x_desc("samples")
            .y_desc("leaves")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .label_style(caption(12))
            .draw()?;
        chart
            .draw_series(LineSeries::new(self.counts.iter().map(|c| (c.0, c.1)), BASELINE.stroke_width(2)))?
            .label("leaves")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BASELINE.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(self.counts.iter().map(|c| (c.0, c.2)), COMPETENT.stroke_width(2)))?
            .label("competent leaves")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], COMPETENT.stroke_width(2)));
        legend(&mut chart, 12, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    }
}
