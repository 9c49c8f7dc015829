//! # babble-plot: figures as PNG and SVG
//!
//! Drawing each figure twice — PNG for people, SVG for papers — with an embedded
//! font, so rendering needs no system fonts and works headless; and the palette, axes
//! and helpers every babble figure shares (the run's figures, a study's, a comparison's).
//! A figure is a [`Draw`]: what it draws, whatever the backend.

pub use plotters;

pub mod probe;

use std::error::Error;
use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

pub type DrawResult = Result<(), Box<dyn Error>>;

/// A figure's drawing, independent of the backend it is drawn on.
pub trait Draw {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static;
}

pub const FONT: &str = "sans-serif";

static FONTS: Once = Once::new();

pub(crate) fn register_fonts() {
    FONTS.call_once(|| {
        // DejaVu Sans, embedded by the `dejavu` crate: both styles plotters asks for.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// Why a figure was not drawn. The plotting backend's errors are generic over the
/// backend and not `Send`, so their words are kept, beside what was being drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlotError {
    #[error("{}: {message}", .dir.display())]
    Dir { dir: PathBuf, message: String },
    #[error("{figure}: {message}")]
    Draw { figure: String, message: String },
    #[error("{}: {message}", .file.display())]
    Write { file: PathBuf, message: String },
}

/// Draw `figure` to `dir/name.png` and `dir/name.svg`; returns both paths.
pub fn render(dir: &Path, name: &str, size: (u32, u32), figure: &impl Draw) -> Result<(PathBuf, PathBuf), PlotError> {
    register_fonts();
    std::fs::create_dir_all(dir).map_err(|e| PlotError::Dir { dir: dir.to_path_buf(), message: e.to_string() })?;
    let png = dir.join(format!("{name}.png"));
    let svg = dir.join(format!("{name}.svg"));
    let draw = |e: &dyn std::fmt::Display| PlotError::Draw { figure: name.to_string(), message: e.to_string() };
    let write =
        |file: &Path, e: &dyn std::fmt::Display| PlotError::Write { file: file.to_path_buf(), message: e.to_string() };
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw(&e))?;
        figure.draw(&root).map_err(|e| draw(&e))?;
        root.present().map_err(|e| write(&png, &e))?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw(&e))?;
        figure.draw(&root).map_err(|e| draw(&e))?;
        root.present().map_err(|e| write(&svg, &e))?;
    }
    Ok((png, svg))
}

pub fn caption(size: u32) -> (&'static str, u32) {
    (FONT, size)
}

/// The series legend every chart uses: labels at `size` on translucent white, framed.
pub fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    size: u32,
    position: SeriesLabelPosition,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font(caption(size))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Baseline (goal babbling) and CMA-ES, everywhere.
pub const BASELINE: RGBColor = RGBColor(70, 110, 200);
pub const CMA: RGBColor = RGBColor(220, 90, 40);
pub const GREY: RGBColor = RGBColor(150, 150, 150);

/// The paper's pressure bands (MPa): green below the first, orange below the second,
/// red above.
pub const PRESSURE_BANDS: [f64; 2] = [0.4 / 3.0, 0.8 / 3.0];

/// The paper's pressure colours: green low, orange middle, red high.
pub fn pressure_colour(p: f64) -> RGBColor {
    probe::note_value_colour();
    if p < PRESSURE_BANDS[0] {
        RGBColor(40, 170, 60)
    } else if p < PRESSURE_BANDS[1] {
        RGBColor(240, 150, 20)
    } else {
        RGBColor(210, 30, 30)
    }
}

/// Blue (negative) – white – red (positive), for covariances.
pub fn diverging(v: f64, limit: f64) -> RGBColor {
    probe::note_value_colour();
    let t = (v / limit.max(1e-12)).clamp(-1.0, 1.0);
    let mix = |a: f64, b: f64, t: f64| (a + (b - a) * t).round() as u8;
    if t >= 0.0 {
        RGBColor(mix(255.0, 200.0, t), mix(255.0, 30.0, t), mix(255.0, 30.0, t))
    } else {
        RGBColor(mix(255.0, 30.0, -t), mix(255.0, 80.0, -t), mix(255.0, 200.0, -t))
    }
}

/// Red (0) through yellow to green (1): a score such as competence.
pub fn sequential(v: f64) -> RGBColor {
    probe::note_value_colour();
    let lerp = |a: f64, b: f64, t: f64| (a + (b - a) * t).round() as u8;
    let v = v.clamp(0.0, 1.0);
    if v < 0.5 {
        let t = v / 0.5;
        RGBColor(lerp(200.0, 230.0, t), lerp(50.0, 190.0, t), lerp(40.0, 50.0, t))
    } else {
        let t = (v - 0.5) / 0.5;
        RGBColor(lerp(230.0, 40.0, t), lerp(190.0, 160.0, t), lerp(50.0, 70.0, t))
    }
}

#[cfg(test)]
#[test]
fn sequential_runs_from_red_to_green() {
    let (r0, r1) = (sequential(0.0), sequential(1.0));
    assert!(r0.0 > r0.1 && r1.1 > r1.0);
    assert_eq!(sequential(-1.0), r0);
}

/// A legend entry's mark, for [`legend_row`].
#[derive(Debug, Clone, Copy)]
pub enum Glyph {
    /// A filled dot of this radius (px).
    Dot(RGBColor, u32),
    /// An outlined box.
    Outline(RGBColor),
}

/// A legend as one row in its own `area` (e.g. a strip below the panels), for
/// figures whose data fill the plot, where a legend inside would cover some of it.
pub fn legend_row<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, items: &[(Glyph, String)], size: u32) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let (_, h) = area.dim_in_pixel();
    let y = (h / 2) as i32;
    let mut x = 20i32;
    for (glyph, label) in items {
        match *glyph {
            Glyph::Dot(c, r) => area.draw(&Circle::new((x, y), r, c.filled()))?,
            Glyph::Outline(c) => area.draw(&Rectangle::new([(x - 7, y - 6), (x + 7, y + 6)], c.stroke_width(1)))?,
        }
        let style = TextStyle::from(caption(size)).pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Left,
            plotters::style::text_anchor::VPos::Center,
        ));
        area.draw(&Text::new(label.clone(), (x + 14, y), style.clone()))?;
        let (w, _) = area.estimate_text_size(label, &style)?;
        x += 14 + w as i32 + 28;
    }
    Ok(())
}

/// Add the pressure bands to `chart`'s series legend (draw it with [`legend`]).
pub fn pressure_key<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(chart: &mut ChartContext<'a, DB, CT>) -> DrawResult
where
    DB::ErrorType: 'static,
    CT::From: 'a,
{
    let [lo, hi] = PRESSURE_BANDS;
    for (label, p) in [
        (format!("muscle < {lo:.2} MPa"), 0.0),
        (format!("muscle {lo:.2}–{hi:.2} MPa"), 0.2),
        (format!("muscle ≥ {hi:.2} MPa"), 0.4),
    ] {
        let c = pressure_colour(p);
        // An empty series: only its legend entry is drawn.
        chart
            .draw_series(std::iter::empty::<PathElement<CT::From>>())?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], c.stroke_width(3)));
    }
    probe::note_key();
    Ok(())
}

/// A vertical colour bar in `area`, from `range.start` to `range.end`, coloured by
/// `colour`, its ticks formatted by `ticks` and titled `title` (the unit).
pub fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    range: std::ops::Range<f64>,
    ticks: &dyn Fn(&f64) -> String,
    colour: &dyn Fn(f64) -> RGBColor,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let mut bar = ChartBuilder::on(area)
        .caption(title, caption(14))
        .margin(8)
        .margin_top(40)
        .x_label_area_size(30)
        .y_label_area_size(62)
        .build_cartesian_2d(0.0..1.0, range.clone())?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(7)
        .y_label_formatter(ticks)
        .label_style(caption(11))
        .draw()?;
    let steps = 64;
    let (lo, hi) = (range.start, range.end);
    bar.draw_series((0..steps).map(|k| {
        let a = lo + (hi - lo) * k as f64 / steps as f64;
        let b = lo + (hi - lo) * (k + 1) as f64 / steps as f64;
        Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b)).filled())
    }))?;
    probe::note_key();
    Ok(())
}

/// A chart of metres against metres filling `area`: the ranges are widened so one
/// metre spans as many pixels on both axes (a stretched arm misleads), the mesh is
/// labelled with `labels`, and the panel is registered with a running probe, which
/// checks it. Title the area first (`area.titled(…)`) if the panel has a title.
pub fn spatial<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    name: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    labels: (&str, &str),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    let (margin, x_labels, y_labels) = (12u32, 40u32, 60u32);
    let (w, h) = area.dim_in_pixel();
    let plot = (w.saturating_sub(2 * margin + y_labels), h.saturating_sub(2 * margin + x_labels));
    let (x, y) = equal_aspect(x, y, plot);
    let mut chart = ChartBuilder::on(area)
        .margin(margin)
        .x_label_area_size(x_labels)
        .y_label_area_size(y_labels)
        .build_cartesian_2d(x, y)?;
    chart.configure_mesh().x_desc(labels.0).y_desc(labels.1).label_style(caption(12)).draw()?;
    note_spatial(&chart, name);
    Ok(chart)
}

/// Tell a running probe that `chart` plots metres against metres, so it checks the
/// two scales agree (for spatial charts not built by [`spatial`]).
pub fn note_spatial<DB: DrawingBackend>(
    chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    title: &str,
) {
    let (px, py) = chart.plotting_area().get_pixel_range();
    let per_pixel = |r: std::ops::Range<f64>, p: std::ops::Range<i32>| {
        (r.end - r.start).abs() / f64::from((p.end - p.start).max(1))
    };
    probe::note_panel(title, (per_pixel(chart.x_range(), px), per_pixel(chart.y_range(), py)));
}

/// The largest finite value (0 when there is none): chart bounds must be finite.
pub fn finite_max(values: impl Iterator<Item = f64>) -> f64 {
    values.filter(|v| v.is_finite()).fold(0.0, f64::max)
}

/// A range around `values` with a margin, never empty.
pub fn span(values: impl Iterator<Item = f64>, margin: f64) -> std::ops::Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let pad = ((hi - lo) * margin).max(1e-6);
    (lo - pad)..(hi + pad)
}

/// Widen the shorter of two data ranges so one metre spans as many pixels on both
/// axes of a plot area `pixels` large (width, height): circles in data units (the
/// 2 cm spheres) are then drawn round, and distances read the same both ways.
pub fn equal_aspect(
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    pixels: (u32, u32),
) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let (w, h) = (f64::from(pixels.0.max(1)), f64::from(pixels.1.max(1)));
    let (dx, dy) = (x.end - x.start, y.end - y.start);
    if dx / w > dy / h {
        let pad = (dx / w * h - dy) / 2.0;
        (x, (y.start - pad)..(y.end + pad))
    } else {
        let pad = (dy / h * w - dx) / 2.0;
        ((x.start - pad)..(x.end + pad), y)
    }
}

/// A circle of radius `r` around `c` as a closed polyline (data units, not pixels).
pub fn ring(c: (f64, f64), r: f64) -> Vec<(f64, f64)> {
    (0..=32)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 32.0;
            (c.0 + r * a.cos(), c.1 + r * a.sin())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_font_renders_without_system_fonts() {
        // A text-only figure exercises the embedded font on both backends.
        struct Text;
        impl crate::Draw for Text {
            fn draw<DB: plotters::prelude::DrawingBackend>(
                &self,
                root: &plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
            ) -> crate::DrawResult
            where
                DB::ErrorType: 'static,
            {
                root.titled("σ² ≤ 0.4 MPa — ∩ X_S", crate::caption(30))?;
                Ok(())
            }
        }
        let dir = tempfile::tempdir().unwrap();
        let (png, svg) = crate::render(dir.path(), "text", (300, 100), &Text).unwrap();
        assert!(std::fs::metadata(png).unwrap().len() > 500);
        assert!(std::fs::read_to_string(svg).unwrap().contains("MPa"));
    }
}
