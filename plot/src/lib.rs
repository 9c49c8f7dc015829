//! # babble-plot: figures as PNG and SVG
//!
//! Drawing each figure twice — PNG for people, SVG for papers — with an embedded
//! font, so rendering needs no system fonts and works headless; and the palette, axes
//! and helpers every babble figure shares (the run's figures, a study's, a comparison's).
//! A figure is a [`Draw`]: what it draws, whatever the backend.

pub use plotters;

use std::error::Error;
use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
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

fn register_fonts() {
    FONTS.call_once(|| {
        // DejaVu Sans, embedded by the `dejavu` crate: both styles plotters asks for.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// Draw `figure` to `dir/name.png` and `dir/name.svg`; returns both paths.
pub fn render(dir: &Path, name: &str, size: (u32, u32), figure: &impl Draw) -> Result<(PathBuf, PathBuf), String> {
    register_fonts();
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let png = dir.join(format!("{name}.png"));
    let svg = dir.join(format!("{name}.svg"));
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        figure.draw(&root).map_err(|e| format!("{name}: {e}"))?;
        root.present().map_err(|e| format!("{}: {e}", png.display()))?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        figure.draw(&root).map_err(|e| format!("{name}: {e}"))?;
        root.present().map_err(|e| format!("{}: {e}", svg.display()))?;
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

/// The paper's pressure colours: green low, orange middle, red high.
pub fn pressure_colour(p: f64) -> RGBColor {
    if p < 0.4 / 3.0 {
        RGBColor(40, 170, 60)
    } else if p < 0.8 / 3.0 {
        RGBColor(240, 150, 20)
    } else {
        RGBColor(210, 30, 30)
    }
}

/// Blue (negative) – white – red (positive), for covariances.
pub fn diverging(v: f64, limit: f64) -> RGBColor {
    let t = (v / limit.max(1e-12)).clamp(-1.0, 1.0);
    let mix = |a: f64, b: f64, t: f64| (a + (b - a) * t).round() as u8;
    if t >= 0.0 {
        RGBColor(mix(255.0, 200.0, t), mix(255.0, 30.0, t), mix(255.0, 30.0, t))
    } else {
        RGBColor(mix(255.0, 30.0, -t), mix(255.0, 80.0, -t), mix(255.0, 200.0, -t))
    }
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
