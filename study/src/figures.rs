//! Each headline number's distribution per variant: one strip per variant (every run a
//! point, spread sideways so equal values stay visible), its median as a bar and its
//! interquartile range as a box, and the paper's value as a dashed line.

use std::path::Path;

use babble_plot::{CMA, Draw, DrawResult, GREY, caption, render, span};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::claims::{HEADLINES, Headline};
use crate::collect::RunFacts;
use crate::plan::Plan;
use crate::report::values;
use crate::stats::quantile;

struct Strips<'a> {
    headline: &'a Headline,
    /// (label, values) per variant.
    strips: Vec<(String, Vec<f64>)>,
}

impl Draw for Strips<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let h = self.headline;
        let all = self.strips.iter().flat_map(|(_, v)| v.iter().copied()).chain(h.paper);
        let y = span(all, 0.12);
        let k = self.strips.len();
        let unit = if h.unit.is_empty() { String::new() } else { format!(" ({})", h.unit) };
        let runs: usize = self.strips.iter().map(|(_, v)| v.len()).sum();
        let mut chart = ChartBuilder::on(root)
            .caption(format!("{}{unit}: {runs} runs", h.label), caption(22))
            .margin(20)
            .x_label_area_size(if k > 3 { 110 } else { 45 })
            .y_label_area_size(70)
            .build_cartesian_2d(-0.5..(k as f64 - 0.5), y.clone())?;
        let labels: Vec<String> = self.strips.iter().map(|(l, _)| l.clone()).collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(k.max(1))
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 {
                    labels.get(i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .x_label_style(caption(13).into_font().transform(if k > 3 {
                FontTransform::Rotate90
            } else {
                FontTransform::None
            }))
            .y_desc(format!("{}{unit}", h.label))
            .label_style(caption(13))
            .draw()?;
        if let Some(p) = h.paper {
            chart
                .draw_series(DashedLineSeries::new([(-0.5, p), (k as f64 - 0.5, p)], 8, 5, BLACK.stroke_width(1)))?
                .label(format!("paper: {}", crate::report::num(Some(p))))
                .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLACK));
        }
        for (i, (_, v)) in self.strips.iter().enumerate() {
            let x = i as f64;
            if let (Some(q1), Some(q3), Some(m)) = (quantile(v, 0.25), quantile(v, 0.75), quantile(v, 0.5)) {
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.3, q1), (x + 0.3, q3)],
                    GREY.mix(0.25).filled(),
                )))?;
                chart.draw_series(std::iter::once(PathElement::new(
                    [(x - 0.34, m), (x + 0.34, m)],
                    BLACK.stroke_width(3),
                )))?;
            }
            // Golden-ratio offsets: deterministic, evenly spread, no two runs at one x.
            chart.draw_series(v.iter().enumerate().map(|(j, y)| {
                let dx = ((j as f64 * 0.618_033_988_75).fract() - 0.5) * 0.45;
                Circle::new((x + dx, *y), 5, CMA.mix(0.8).filled())
            }))?;
        }
        if h.paper.is_some() {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font(caption(13))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
        }
        Ok(())
    }
}

/// A variant as an axis label: its values only (the keys are in the report).
fn label(plan: &Plan, variant: &str) -> String {
    plan.runs
        .iter()
        .find(|r| r.variant == variant)
        .map(|r| {
            if r.settings.is_empty() {
                "base".into()
            } else {
                r.settings.iter().map(|(_, v)| v.as_str()).collect::<Vec<_>>().join(", ")
            }
        })
        .unwrap_or_else(|| variant.to_string())
}

/// A label that fits under its strip: the values, or `V<n>` (the report's numbering)
/// when they are long.
fn short_label(plan: &Plan, variant: &str, index: usize) -> String {
    let l = label(plan, variant);
    if l.chars().count() <= 16 { l } else { format!("V{}", index + 1) }
}

/// Draw every headline number that some run has into `dir` as `study_<id>.png/.svg`;
/// returns the file stems drawn.
pub fn draw_all(plan: &Plan, runs: &[RunFacts], dir: &Path) -> Result<Vec<String>, babble_plot::PlotError> {
    let mut drawn = Vec::new();
    for h in HEADLINES {
        let strips: Vec<(String, Vec<f64>)> = plan
            .variants()
            .into_iter()
            .enumerate()
            .map(|(i, v)| (short_label(plan, v, i), values(runs, v, h.id)))
            .collect();
        if strips.iter().all(|(_, v)| v.is_empty()) {
            continue;
        }
        let name = format!("study_{}", h.id);
        render(dir, &name, (1000, 700), &Strips { headline: h, strips })?;
        drawn.push(name);
    }
    Ok(drawn)
}
