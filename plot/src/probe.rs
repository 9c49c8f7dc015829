//! A figure drawn on a recording backend instead of pixels, so a test can ask what a
//! reviewer would: is anything cut off at the canvas edge, are spatial panels drawn to
//! one scale on both axes, and does every colour that encodes a value have a key?
//!
//! The questions are answered from what the shared helpers report while a probe is
//! running: [`crate::spatial`] registers its panel's scale, the value colour maps
//! ([`crate::pressure_colour`], [`crate::diverging`], [`crate::sequential`]) note that
//! colour means a number, and the keys ([`crate::pressure_key`], [`crate::colour_bar`])
//! note that it is explained. Any figure built from the helpers is checked.

use std::cell::RefCell;
use std::convert::Infallible;

use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform};

use crate::Draw;

/// What one probe saw.
#[derive(Debug, Clone, Default)]
pub struct Probe {
    pub size: (u32, u32),
    /// Every primitive's extent in pixels (x0, y0, x1, y1) and what it was.
    pub marks: Vec<Mark>,
    pub panels: Vec<Panel>,
    /// How many value colour maps were asked for a colour, and how many keys drawn.
    pub value_colours: usize,
    pub keys: usize,
}

#[derive(Debug, Clone)]
pub struct Mark {
    pub what: String,
    pub extent: (i32, i32, i32, i32),
}

/// A spatial panel: metres on both axes.
#[derive(Debug, Clone)]
pub struct Panel {
    pub title: String,
    /// Metres per pixel along x and y.
    pub scale: (f64, f64),
}

thread_local! {
    static ACTIVE: RefCell<Option<Probe>> = const { RefCell::new(None) };
}

fn with(f: impl FnOnce(&mut Probe)) {
    ACTIVE.with(|p| {
        if let Some(p) = p.borrow_mut().as_mut() {
            f(p)
        }
    });
}

pub(crate) fn note_value_colour() {
    with(|p| p.value_colours += 1);
}

pub(crate) fn note_key() {
    with(|p| p.keys += 1);
}

/// Register a spatial panel's scale (metres per pixel across and up); see [`crate::note_spatial`].
pub fn note_panel(title: &str, scale: (f64, f64)) {
    with(|p| p.panels.push(Panel { title: title.to_string(), scale }));
}

/// Draw `figure` at `size` on the recording backend.
pub fn probe(size: (u32, u32), figure: &impl Draw) -> Result<Probe, crate::PlotError> {
    crate::register_fonts();
    ACTIVE.with(|p| *p.borrow_mut() = Some(Probe { size, ..Probe::default() }));
    let root = Recorder { size }.into_drawing_area();
    let drawn =
        figure.draw(&root).map_err(|e| crate::PlotError::Draw { figure: "probe".into(), message: e.to_string() });
    let probe = ACTIVE.with(|p| p.borrow_mut().take()).expect("set above");
    drawn.map(|()| probe)
}

impl Probe {
    /// What a reviewer would flag, one line each; empty when the figure is sound.
    pub fn problems(&self) -> Vec<String> {
        let (w, h) = (self.size.0 as i32, self.size.1 as i32);
        let mut out = Vec::new();
        for m in &self.marks {
            let (x0, y0, x1, y1) = m.extent;
            if x0 < 0 || y0 < 0 || x1 > w || y1 > h {
                out.push(format!("{} at x {x0}..{x1}, y {y0}..{y1} is cut off by the {w}×{h} canvas", m.what));
            }
        }
        for p in &self.panels {
            let (sx, sy) = p.scale;
            // A NaN scale (an empty panel) is flagged too.
            let agree = (sx - sy).abs() <= 0.02 * sx.max(sy);
            if !agree {
                out.push(format!(
                    "spatial panel `{}` is drawn at {:.3} mm/px across and {:.3} mm/px up: not one scale",
                    p.title,
                    sx * 1e3,
                    sy * 1e3
                ));
            }
        }
        if self.value_colours > 0 && self.keys == 0 {
            out.push("colour encodes a value, but the figure has no legend or colour bar for it".into());
        }
        out
    }
}

/// A backend that draws nothing and remembers where everything would go.
struct Recorder {
    size: (u32, u32),
}

fn mark(what: impl Into<String>, extent: (i32, i32, i32, i32)) {
    with(|p| p.marks.push(Mark { what: what.into(), extent }));
}

fn extent(points: impl IntoIterator<Item = BackendCoord>, pad: i32) -> Option<(i32, i32, i32, i32)> {
    let mut e: Option<(i32, i32, i32, i32)> = None;
    for (x, y) in points {
        e = Some(match e {
            None => (x, y, x, y),
            Some((a, b, c, d)) => (a.min(x), b.min(y), c.max(x), d.max(y)),
        });
    }
    e.map(|(a, b, c, d)| (a - pad, b - pad, c + pad, d + pad))
}

type Result2 = Result<(), DrawingErrorKind<Infallible>>;

impl DrawingBackend for Recorder {
    type ErrorType = Infallible;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result2 {
        Ok(())
    }

    fn present(&mut self) -> Result2 {
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result2 {
        if color.alpha > 0.0 {
            mark("a pixel", (point.0, point.1, point.0 + 1, point.1 + 1));
        }
        Ok(())
    }

    fn draw_line<S: BackendStyle>(&mut self, from: BackendCoord, to: BackendCoord, style: &S) -> Result2 {
        if style.color().alpha > 0.0
            && let Some(e) = extent([from, to], (style.stroke_width() / 2) as i32)
        {
            mark("a line", e);
        }
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, style: &S, _fill: bool) -> Result2 {
        if style.color().alpha > 0.0
            && let Some(e) = extent([a, b], 0)
        {
            mark("a rectangle", e);
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, path: I, style: &S) -> Result2 {
        if style.color().alpha > 0.0
            && let Some(e) = extent(path, (style.stroke_width() / 2) as i32)
        {
            mark("a line", e);
        }
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(&mut self, c: BackendCoord, r: u32, style: &S, _fill: bool) -> Result2 {
        if style.color().alpha > 0.0 {
            let r = r as i32;
            mark("a marker", (c.0 - r, c.1 - r, c.0 + r, c.1 + r));
        }
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, vert: I, style: &S) -> Result2 {
        if style.color().alpha > 0.0
            && let Some(e) = extent(vert, 0)
        {
            mark("a filled area", e);
        }
        Ok(())
    }

    fn draw_text<T: BackendTextStyle>(&mut self, text: &str, style: &T, pos: BackendCoord) -> Result2 {
        if style.color().alpha == 0.0 || text.trim().is_empty() {
            return Ok(());
        }
        let ((x0, y0), (x1, y1)) = style.layout_box(text).map_err(|e| DrawingErrorKind::FontError(Box::new(e)))?;
        let (width, height) = (x1 - x0, y1 - y0);
        // The anchor, as the pixel backends place text (plotters-backend's draw_text).
        let dx = match style.anchor().h_pos {
            HPos::Left => 0,
            HPos::Right => -width,
            HPos::Center => -width / 2,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -height / 2,
            VPos::Bottom => -height,
        };
        let t: FontTransform = style.transform();
        let corners = [(0, 0), (width, 0), (0, height), (width, height)]
            .map(|(x, y)| t.transform(x + dx, y + dy))
            .map(|(x, y)| (pos.0 + x, pos.1 + y));
        if let Some(e) = extent(corners, 0) {
            mark(format!("text `{text}`"), e);
        }
        Ok(())
    }

    fn blit_bitmap(&mut self, pos: BackendCoord, (w, h): (u32, u32), _src: &[u8]) -> Result2 {
        mark("a bitmap", (pos.0, pos.1, pos.0 + w as i32, pos.1 + h as i32));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The probe itself: a figure that cuts a label, stretches a spatial panel or colours
    /// by value without a key is caught, each by its own line.
    #[test]
    fn the_probe_flags_a_cut_label_a_stretched_panel_and_a_missing_key() {
        use crate::{Draw, DrawResult};
        use plotters::coord::Shift;

        struct Bad;
        impl Draw for Bad {
            fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
            where
                DB::ErrorType: 'static,
            {
                root.draw(&Text::new("cut off", (380, 10), crate::caption(20)))?;
                let mut chart = ChartBuilder::on(root).margin(10).build_cartesian_2d(0.0..1.0, 0.0..10.0)?;
                chart.draw_series(std::iter::once(Circle::new((0.5, 5.0), 5, crate::pressure_colour(0.3).filled())))?;
                Ok(())
            }
        }
        let p = crate::probe::probe((400, 300), &Bad).unwrap().problems();
        assert!(p.iter().any(|l| l.contains("text `cut off`") && l.contains("cut off by the 400×300 canvas")), "{p:?}");
        assert!(p.iter().any(|l| l.contains("no legend or colour bar")), "{p:?}");

        struct Stretched;
        impl Draw for Stretched {
            fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
            where
                DB::ErrorType: 'static,
            {
                // Equal aspect by construction: the helper widens the ranges.
                crate::spatial(root, "side", 0.0..0.05, 0.0..0.65, ("x (m)", "z (m)"))?;
                Ok(())
            }
        }
        let p = crate::probe::probe((600, 400), &Stretched).unwrap();
        assert!(p.problems().is_empty(), "{:?}", p.problems());
        let (sx, sy) = p.panels[0].scale;
        assert!((sx - sy).abs() < 0.02 * sx, "{sx} {sy}");

        // A spatial panel built by hand at 0.05 m by 0.65 m on a square area.
        struct ByHand;
        impl Draw for ByHand {
            fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
            where
                DB::ErrorType: 'static,
            {
                crate::probe::note_panel("by hand", (0.05 / 300.0, 0.65 / 300.0));
                root.draw(&Text::new("x", (10, 10), crate::caption(12)))?;
                Ok(())
            }
        }
        let p = crate::probe::probe((300, 300), &ByHand).unwrap().problems();
        assert!(p.iter().any(|l| l.contains("`by hand`") && l.contains("not one scale")), "{p:?}");
    }
}
