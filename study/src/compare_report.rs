//! The comparison's report (`compare.md`) and its figure: mean error on the common set
//! against the robot commands spent, per method (median over runs, interquartile band).

use std::fmt::Write as _;
use std::path::Path;

use babble_plot::{BASELINE, CMA, Draw, DrawResult, GREY, caption, legend, render};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::StudyError;
use crate::compare::{Comparison, Part, commands_to, summary};
use crate::stats::quantile;

fn cm(v: Option<(f64, f64, f64)>) -> String {
    v.map_or("–".into(), |(m, a, b)| format!("{:.2} [{:.2}, {:.2}]", 100.0 * m, 100.0 * a, 100.0 * b))
}

fn plain(v: Option<(f64, f64, f64)>, digits: usize) -> String {
    v.map_or("–".into(), |(m, a, b)| format!("{m:.digits$} [{a:.digits$}, {b:.digits$}]"))
}

/// The reference (first) method's median final mean error: what the others must reach.
pub fn target(c: &Comparison, part: Part) -> Option<f64> {
    let reference = *c.methods().first()?;
    let finals: Vec<f64> = c.runs_of(reference).map(|r| part.of(r.last())).collect();
    quantile(&finals, 0.5)
}

/// Median commands of a method's runs to reach `target`; a run that never does counts
/// as infinitely many, so the median is None when half of them or more never do.
/// Also: how many runs reached it, of how many.
fn commands_to_target(c: &Comparison, method: &str, target: f64, part: Part) -> (Option<f64>, usize, usize) {
    let mut v: Vec<f64> =
        c.runs_of(method).map(|r| commands_to(r, target, part).map_or(f64::INFINITY, |n| n as f64)).collect();
    let reached = v.iter().filter(|x| x.is_finite()).count();
    let n = v.len();
    (median_with_infinities(&mut v), reached, n)
}

/// The median of values some of which may be infinite (runs that never got there);
/// None when it is infinite, i.e. when half of them or more are.
fn median_with_infinities(v: &mut [f64]) -> Option<f64> {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some(0.5 * (v[n / 2 - 1] + v[n / 2])),
    };
    median.filter(|m| m.is_finite())
}

/// Median [IQR] of the Fig. 7 goals over the runs that have a result, and how many do.
fn fig7(runs: &[&crate::compare::RunResult]) -> String {
    let with: Vec<f64> = runs.iter().filter(|r| r.fig7.1 > 0).map(|r| f64::from(r.fig7.0)).collect();
    let shown = plain(summary(&with), 1);
    if with.len() == runs.len() { shown } else { format!("{shown} ({} runs without)", runs.len() - with.len()) }
}

pub fn markdown(c: &Comparison) -> String {
    let mut out = String::new();
    let methods = c.methods();
    let by_postures = c.truth_by_postures.iter().filter(|b| **b).count();
    let _ = writeln!(out, "# Comparison on one ground truth\n");
    let _ = writeln!(
        out,
        "Common set: {} grid points ({} m spacing) within {} m of an observed hand position, {} of them reached by \
         the {} random postures alone. Each model reaches it with the feedback controller (α = {}, {} steps) on a \
         fresh simulated arm, every {} samples. Commands: goal-space's random postures (via-points included) and \
         the learning samples; evaluations not counted. Medians [interquartile range] over runs.\n",
        c.truth.len(),
        c.request.spacing,
        c.request.tolerance,
        by_postures,
        c.request.postures,
        c.request.gain,
        c.request.steps,
        c.request.every
    );
    let _ = writeln!(
        out,
        "| method | runs | samples | commands | final mean error (cm) | on the postures' part (cm) | F1 goal-space/goals | F1 X_S | goals | X_S goals | Fig. 7 goals |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|");
    for m in &methods {
        let runs: Vec<_> = c.runs_of(m).collect();
        let f = |g: &dyn Fn(&crate::compare::RunResult) -> Option<f64>| -> Vec<f64> {
            runs.iter().filter_map(|r| g(r)).collect()
        };
        let set = |name: &'static str, k: usize| {
            move |r: &crate::compare::RunResult| {
                r.sets.iter().find(|s| s.set == name).map(|s| [s.goals as f64, s.precision, s.recall, s.f1][k])
            }
        };
        let _ = writeln!(
            out,
            "| {m} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            runs.len(),
            plain(summary(&f(&|r| Some(r.last().samples as f64))), 0),
            plain(summary(&f(&|r| Some(r.last().commands as f64))), 0),
            cm(summary(&f(&|r| Some(r.last().mean_m)))),
            cm(summary(&f(&|r| Some(r.last().postures_mean_m)))),
            plain(summary(&f(&set("goals", 3))), 2),
            plain(summary(&f(&set("X_S", 3))), 2),
            plain(summary(&f(&set("goals", 0))), 0),
            plain(summary(&f(&set("X_S", 0))), 0),
            fig7(&runs),
        );
    }
    let _ = writeln!(
        out,
        "\nPrecision and recall of the sets (medians); `S` is the union of the model's prototype spheres on the \
         common grid, what the model reaches at all, of which the goal sets are cuts:\n"
    );
    let _ = writeln!(out, "| method | set | precision | recall |");
    let _ = writeln!(out, "|---|---|---|---|");
    for m in &methods {
        for name in ["goals", "X_S", "S"] {
            let pick = |k: usize| -> Vec<f64> {
                c.runs_of(m)
                    .filter_map(|r| {
                        r.sets.iter().find(|s| s.set == name).map(|s| if k == 0 { s.precision } else { s.recall })
                    })
                    .collect()
            };
            if pick(0).is_empty() {
                continue;
            }
            let _ =
                writeln!(out, "| {m} | {name} | {} | {} |", plain(summary(&pick(0)), 2), plain(summary(&pick(1)), 2));
        }
    }
    for (part, name) in [(Part::All, "the common set"), (Part::Postures, "the random postures' part of it")] {
        let (Some(target), Some(reference)) = (target(c, part), methods.first()) else { continue };
        let reference_commands: Vec<f64> = c.runs_of(reference).map(|r| r.last().commands as f64).collect();
        let reference_median = quantile(&reference_commands, 0.5).unwrap_or(f64::NAN);
        let _ = writeln!(
            out,
            "\nTarget on {name}: `{reference}`'s median final mean error, {:.2} cm, after a median {:.0} commands.\n",
            100.0 * target,
            reference_median
        );
        let _ = writeln!(out, "| method | runs reaching it | median commands to reach it | share of `{reference}`'s |");
        let _ = writeln!(out, "|---|---|---|---|");
        for m in &methods {
            let (median, reached, n) = commands_to_target(c, m, target, part);
            let _ = writeln!(
                out,
                "| {m} | {reached} of {n} | {} | {} |",
                median.map_or("not reached by half the runs".into(), |v| format!("{v:.0}")),
                median.map_or("–".into(), |v| format!("{:.0} %", 100.0 * v / reference_median))
            );
        }
    }
    paired(c, &mut out);
    out
}

/// Each method against the reference run of the same seed.
fn paired(c: &Comparison, out: &mut String) {
    let methods = c.methods();
    let Some(reference) = methods.first() else { return };
    let f1 = |r: &crate::compare::RunResult, set: &str| r.sets.iter().find(|s| s.set == set).map(|s| s.f1);
    let _ = writeln!(
        out,
        "\nPaired by seed, each run against `{reference}`'s run of the same seed: whether it reaches that run's final \
         error and with what share of that run's commands; whether its goal set's F1 (goal-space/goals, for the active \
         learner its task space) is at least that run's X_S F1 (the outlier cut's); whether it has at least as many \
         Fig. 7 goals.\n"
    );
    let _ = writeln!(
        out,
        "| method | seeds | reaches the final error | median share of commands | F1 ≥ X_S's | Fig. 7 goals ≥ |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    for m in methods.iter().skip(1) {
        let (mut n, mut reached, mut f1_ok, mut fig7_ok, mut fig7_pairs, mut shares) = (0, 0, 0, 0, 0, Vec::new());
        for r in c.runs_of(m) {
            let Some(base) = c.runs_of(reference).find(|b| b.seed == r.seed) else { continue };
            n += 1;
            // A run that never reaches it counts as needing infinitely many commands.
            let share = commands_to(r, base.last().mean_m, Part::All)
                .map_or(f64::INFINITY, |k| k as f64 / base.last().commands as f64);
            reached += usize::from(share.is_finite());
            shares.push(share);
            f1_ok += usize::from(f1(r, "goals").unwrap_or(0.0) >= f1(base, "X_S").unwrap_or(f64::INFINITY));
            // Only seeds where both runs got to gmm-evaluate have a Fig. 7 result.
            if r.fig7.1 > 0 && base.fig7.1 > 0 {
                fig7_pairs += 1;
                fig7_ok += usize::from(r.fig7.0 >= base.fig7.0);
            }
        }
        let median = median_with_infinities(&mut shares);
        let _ = writeln!(
            out,
            "| {m} | {n} | {reached} of {n} | {} | {f1_ok} of {n} | {fig7_ok} of {fig7_pairs} |",
            median.map_or("not reached by half".into(), |v| format!("{:.0} %", 100.0 * v))
        );
    }
}

struct Curves<'a>(&'a Comparison);

impl Draw for Curves<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let c = self.0;
        let colours = [
            BASELINE,
            CMA,
            RGBColor(60, 160, 80),
            RGBColor(140, 80, 170),
            RGBColor(150, 100, 40),
            RGBColor(30, 150, 150),
        ];
        // Per method and checkpoint index: commands and errors over runs.
        let mut series = Vec::new();
        for m in c.methods() {
            let runs: Vec<_> = c.runs_of(m).collect();
            let len = runs.iter().map(|r| r.curve.len()).max().unwrap_or(0);
            let points: Vec<(f64, f64, f64, f64)> = (0..len)
                .filter_map(|k| {
                    let at: Vec<_> = runs.iter().filter_map(|r| r.curve.get(k)).collect();
                    let cmds: Vec<f64> = at.iter().map(|p| p.commands as f64 / 1000.0).collect();
                    let errs: Vec<f64> = at.iter().map(|p| 100.0 * p.mean_m).collect();
                    Some((quantile(&cmds, 0.5)?, quantile(&errs, 0.5)?, quantile(&errs, 0.25)?, quantile(&errs, 0.75)?))
                })
                .collect();
            series.push((m.to_string(), points));
        }
        let x_max = series.iter().flat_map(|s| s.1.iter().map(|p| p.0)).fold(1.0, f64::max) * 1.05;
        let y_max =
            series.iter().flat_map(|s| s.1.iter().map(|p| p.3)).filter(|v| v.is_finite()).fold(1.0, f64::max) * 1.1;
        let mut chart = ChartBuilder::on(root)
            .caption(format!("Mean error with feedback on the common set ({} points)", c.truth.len()), caption(22))
            .margin(20)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
        chart
            .configure_mesh()
            .x_desc("robot commands spent (thousands)")
            .y_desc("mean error (cm)")
            .label_style(caption(13))
            .draw()?;
        for (i, (label, points)) in series.iter().enumerate() {
            let colour = colours[i % colours.len()];
            let mut band: Vec<(f64, f64)> = points.iter().map(|p| (p.0, p.3)).collect();
            band.extend(points.iter().rev().map(|p| (p.0, p.2)));
            chart.draw_series(std::iter::once(Polygon::new(band, colour.mix(0.18).filled())))?;
            chart
                .draw_series(LineSeries::new(points.iter().map(|p| (p.0, p.1)), colour.stroke_width(2)))?
                .label(format!("{label} (median, IQR band)"))
                .legend(move |(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], colour.stroke_width(2)));
            chart.draw_series(points.iter().map(|p| Circle::new((p.0, p.1), 3, colour.filled())))?;
        }
        if let Some(t) = target(c, Part::All) {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(0.0, 100.0 * t), (x_max, 100.0 * t)],
                    8,
                    6,
                    GREY.stroke_width(1),
                ))?
                .label("target: the first method's final error")
                .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], GREY));
        }
        legend(&mut chart, 14, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

/// Write `compare.md`, `compare.json` and the figure `compare_curves.{png,svg}` into `out`.
pub fn write(c: &Comparison, out: &Path) -> Result<String, StudyError> {
    let md = markdown(c);
    let io =
        |p: &Path, e: &dyn std::fmt::Display| StudyError::Io { path: p.display().to_string(), message: e.to_string() };
    babble_schemas::write_atomic(&out.join("compare.md"), md.as_bytes()).map_err(|e| io(out, &e))?;
    babble_schemas::write_json_atomic(&out.join("compare.json"), c).map_err(|e| io(out, &e))?;
    render(out, "compare_curves", (1100, 750), &Curves(c)).map_err(StudyError::Figures)?;
    Ok(md)
}
