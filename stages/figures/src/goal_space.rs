//! Paper Fig. 1 (the arm and its goal space) and Fig. 2 (X_E and X_C).

use babble_schemas::goal_space::{
    GOALS, HOME, HULL_FACES, HULL_VERTICES, POSTURES, goals, home, hull_faces, hull_vertices, postures,
};
use plotters::coord::Shift;
use plotters::coord::ranged3d::Cartesian3d;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::skeleton;
use crate::tables::RunTables;
use crate::{Built, Unbuilt::Missing};
use babble_plot::{BASELINE, Draw, DrawResult, GREY, caption, span};

type P3 = [f64; 3];

fn ranges(points: &[P3]) -> [std::ops::Range<f64>; 3] {
    [0, 1, 2].map(|k| span(points.iter().map(|p| p[k]), 0.08))
}

pub struct ArmGoalSpace {
    reached: Vec<P3>,
    goals: Vec<P3>,
    arm: Vec<P3>,
}

impl ArmGoalSpace {
    pub fn from(t: &RunTables) -> Built<Self> {
        let goals = t.need(&GOALS)?.points(goals::X, goals::Y, goals::Z)?;
        let reached = t.need(&POSTURES)?.points(postures::X, postures::Y, postures::Z)?;
        let h = t.get(&HOME).filter(|h| h.rows() > 0).ok_or(Missing)?;
        // Only the simulated PAM arm's skeleton is known; any other arm's figure shows
        // what was measured (its positions and goals) and says so.
        let arm = skeleton::at(h.get(home::Q_HOME)?.row(0)).map(|s| s.chain).unwrap_or_default();
        Ok(ArmGoalSpace { reached, goals, arm })
    }

    /// Whether the arm is drawn (only the simulated PAM arm's skeleton is known).
    pub fn has_skeleton(&self) -> bool {
        !self.arm.is_empty()
    }
}

/// The axis names with units at the far end of each axis (plotters' 3-D axes have no
/// descriptions). The charts are built (x, z, y): depth, vertical, lateral.
fn axis_names<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>,
    xr: &std::ops::Range<f64>,
    yr: &std::ops::Range<f64>,
    zr: &std::ops::Range<f64>,
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    // Beside the middle of the edge each axis's ticks are drawn on, pushed outwards
    // past the tick labels: x's ticks run along the edge at the lateral maximum, y's
    // along the edge at the depth maximum.
    let style = caption(15);
    let mid = |r: &std::ops::Range<f64>| 0.5 * (r.start + r.end);
    let out = |r: &std::ops::Range<f64>| r.end + 0.22 * (r.end - r.start);
    chart.draw_series([
        Text::new("x (m, depth)", (mid(xr), zr.start, out(yr)), style),
        Text::new("y (m, lateral)", (out(xr), zr.start, mid(yr)), style),
        Text::new("z (m, up)", (xr.start, zr.end, yr.start), style),
    ])?;
    Ok(())
}

impl Draw for ArmGoalSpace {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let all: Vec<P3> = self.reached.iter().chain(&self.goals).chain(&self.arm).copied().collect();
        let [xr, yr, zr] = ranges(&all);
        let title = if self.arm.is_empty() {
            "The arm's reached positions and goal space (m; no skeleton of this arm is known)"
        } else {
            "The simulated arm at home and its goal space (m)"
        };
        let mut chart = ChartBuilder::on(root).caption(title, caption(22)).margin(20).build_cartesian_3d(
            xr.clone(),
            zr.clone(),
            yr.clone(),
        )?;
        chart.with_projection(|mut p| {
            p.yaw = 0.6;
            p.pitch = 0.25;
            p.scale = 0.85;
            p.into_matrix()
        });
        chart.configure_axes().label_style(caption(12)).draw()?;
        axis_names(&mut chart, &xr, &yr, &zr)?;
        chart
            .draw_series(self.reached.iter().map(|p| Circle::new((p[0], p[2], p[1]), 1, GREY.mix(0.5).filled())))?
            .label(format!("reached positions ({})", self.reached.len()))
            .legend(|(x, y)| Circle::new((x, y), 3, GREY.filled()));
        chart
            .draw_series(self.goals.iter().map(|p| Circle::new((p[0], p[2], p[1]), 3, BASELINE.filled())))?
            .label(format!("goals X_C ({})", self.goals.len()))
            .legend(|(x, y)| Circle::new((x, y), 3, BASELINE.filled()));
        if !self.arm.is_empty() {
            chart
                .draw_series(LineSeries::new(self.arm.iter().map(|p| (p[0], p[2], p[1])), BLACK.stroke_width(3)))?
                .label("arm at home (base marker → hand marker)")
                .legend(|(x, y)| PathElement::new(vec![(x - 8, y), (x + 8, y)], BLACK.stroke_width(3)));
        }
        chart.draw_series(std::iter::once(Circle::new((0.0, 0.0, 0.0), 6, RED.filled())))?;
        chart
            .configure_series_labels()
            .label_font(caption(14))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    }
}

pub struct HullAndGrid {
    vertices: Vec<P3>,
    faces: Vec<[usize; 3]>,
    goals: Vec<P3>,
}

impl HullAndGrid {
    pub fn from(t: &RunTables) -> Built<Self> {
        let v = t.need(&HULL_VERTICES)?;
        let f = t.need(&HULL_FACES)?;
        let (a, b, c) = (f.get(hull_faces::A)?, f.get(hull_faces::B)?, f.get(hull_faces::C)?);
        let faces = (0..f.rows())
            .map(|i| [a[i] as usize, b[i] as usize, c[i] as usize])
            .filter(|t| t.iter().all(|&k| k < v.rows()))
            .collect();
        let vertices = v.points(hull_vertices::X, hull_vertices::Y, hull_vertices::Z)?;
        Ok(HullAndGrid { vertices, faces, goals: t.need(&GOALS)?.points(goals::X, goals::Y, goals::Z)? })
    }
}

impl Draw for HullAndGrid {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((1, 2));
        let all: Vec<P3> = self.vertices.iter().chain(&self.goals).copied().collect();
        let [xr, yr, zr] = ranges(&all);
        for (i, panel) in panels.iter().enumerate() {
            let title = if i == 0 { "X_E: convex hull of the reached positions" } else { "X_C = X_E ∩ grid" };
            let mut chart = ChartBuilder::on(panel).caption(title, caption(20)).margin(15).build_cartesian_3d(
                xr.clone(),
                zr.clone(),
                yr.clone(),
            )?;
            chart.with_projection(|mut p| {
                p.yaw = 0.6;
                p.pitch = 0.25;
                p.scale = 0.85;
                p.into_matrix()
            });
            chart.configure_axes().label_style(caption(11)).draw()?;
            axis_names(&mut chart, &xr, &yr, &zr)?;
            let edge = if i == 0 { BASELINE.mix(0.6) } else { GREY.mix(0.35) };
            for f in &self.faces {
                let pts: Vec<(f64, f64, f64)> = [f[0], f[1], f[2], f[0]]
                    .iter()
                    .map(|&k| (self.vertices[k][0], self.vertices[k][2], self.vertices[k][1]))
                    .collect();
                chart.draw_series(LineSeries::new(pts, edge.stroke_width(1)))?;
            }
            if i == 1 {
                chart.draw_series(self.goals.iter().map(|p| Circle::new((p[0], p[2], p[1]), 3, BASELINE.filled())))?;
            }
        }
        Ok(())
    }
}
