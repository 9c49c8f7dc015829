//! The comparison's report (`compare.md`) and its figure: mean error on the ground
//! truth (and on its interior) against the robot commands spent, per method (median
//! over runs, interquartile band), and every pair of methods paired by seed with 95 %
//! bootstrap intervals.

use std::fmt::Write as _;
use std::path::Path;

use babble_plot::{BASELINE, CMA, Draw, DrawResult, GREY, caption, legend, render};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::StudyError;
use crate::compare::{Comparison, CurvePoint, Part, RunResult, commands_to, summary};
use crate::stats::{bootstrap_median, quantile};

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
    let mut v: Vec<f64> = c.runs_of(method).map(|r| commands_to(r, target, part).unwrap_or(f64::INFINITY)).collect();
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
    let without = runs.len() - with.len();
    match without {
        0 => shown,
        1 => format!("{shown} (1 run without)"),
        n => format!("{shown} ({n} runs without)"),
    }
}

pub fn markdown(c: &Comparison) -> String {
    let mut out = String::new();
    let methods = c.methods();
    let interior = c.truth.interior.iter().filter(|b| **b).count();
    let t = &c.truth.request;
    let truth_from = match &c.request.truth {
        Some(dir) => format!("`{}`", dir.display()),
        None => "built in place".into(),
    };
    let _ = writeln!(out, "# Comparison on one ground truth\n");
    let _ = writeln!(
        out,
        "Ground truth ({truth_from}): {} grid points ({} m spacing) within {} m of a hand position of a method-free \
         exploration of the `{}` arm ({} reaches: uniform and extreme random postures and random walks), {interior} of \
         them interior; no compared run decides it. Each model reaches it with the feedback controller (α = {}, {} \
         steps) on a fresh simulated arm, every {} samples. Commands: goal-space's random postures (via-points \
         included) and the learning samples; evaluations not counted. Medians [interquartile range] over runs.\n",
        c.truth.points.len(),
        t.spacing,
        t.tolerance,
        t.preset,
        t.reaches,
        c.request.gain,
        c.request.steps,
        c.request.every
    );
    if !c.request.merged.is_empty() {
        let parts: Vec<String> = c.request.merged.iter().map(|p| format!("`{}`", p.display())).collect();
        let _ = writeln!(
            out,
            "Merged from {} comparisons (`babble compare --merge`): {}.\n",
            parts.len(),
            parts.join(", ")
        );
    }
    let _ = writeln!(
        out,
        "| method | runs | samples | commands | final mean error (cm) | on the interior (cm) | F1 goal-space/goals | F1 X_S | goals | X_S goals | Fig. 7 goals |"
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
            cm(summary(&f(&|r| Some(r.last().interior_mean_m)))),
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
         truth's grid, what the model reaches at all, of which the goal sets are cuts:\n"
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
    for (part, name) in [(Part::All, "the whole truth"), (Part::Interior, "the truth's interior")] {
        let (Some(target), Some(reference)) = (target(c, part), methods.first()) else { continue };
        let reference_commands: Vec<f64> = c.runs_of(reference).map(|r| r.last().commands as f64).collect();
        let reference_median = quantile(&reference_commands, 0.5).unwrap_or(f64::NAN);
        // The reference's own time to its median final error: its curve is flat long before
        // its budget ends, so a share of the whole budget flatters whoever is compared.
        let (own, _, _) = commands_to_target(c, reference, target, part);
        let _ = writeln!(
            out,
            "\nTarget on {name}: `{reference}`'s median final mean error, {:.2} cm, after a median {:.0} commands; \
             its runs get there after a median {} commands (interpolated between checkpoints).\n",
            100.0 * target,
            reference_median,
            own.map_or("–".into(), |v| format!("{v:.0}"))
        );
        let _ = writeln!(
            out,
            "| method | runs reaching it | median commands to reach it | share of `{reference}`'s budget | share of \
             `{reference}`'s time to it |"
        );
        let _ = writeln!(out, "|---|---|---|---|---|");
        for m in &methods {
            let (median, reached, n) = commands_to_target(c, m, target, part);
            let share = |of: Option<f64>| match (median, of) {
                (Some(v), Some(of)) if of > 0.0 => format!("{:.0} %", 100.0 * v / of),
                _ => "–".into(),
            };
            let _ = writeln!(
                out,
                "| {m} | {reached} of {n} | {} | {} | {} |",
                median.map_or("not reached by half the runs".into(), |v| format!("{v:.0}")),
                share(Some(reference_median)),
                share(own)
            );
        }
    }
    paired(c, &mut out);
    out
}

/// The error of `run`'s curve at `commands` (interpolated between checkpoints; the
/// last checkpoint's past its end).
fn error_at(run: &RunResult, commands: f64, part: Part) -> Option<f64> {
    let k = run.curve.iter().position(|p| p.commands as f64 >= commands);
    let (a, b): (&CurvePoint, &CurvePoint) = match k {
        None => return run.curve.last().map(|p| part.of(p)),
        Some(0) => return Some(part.of(&run.curve[0])),
        Some(k) => (&run.curve[k - 1], &run.curve[k]),
    };
    let f = (commands - a.commands as f64) / (b.commands as f64 - a.commands as f64).max(1.0);
    Some(part.of(a) + f.clamp(0.0, 1.0) * (part.of(b) - part.of(a)))
}

/// `median [lo, hi]` of a paired difference, scaled, with how many pairs were negative.
fn difference(d: &[f64], scale: f64, seed: u64, digits: usize) -> String {
    match bootstrap_median(d, seed) {
        None => "–".into(),
        Some((m, lo, hi)) => {
            let below = d.iter().filter(|x| **x < 0.0).count();
            let excludes = if lo > 0.0 || hi < 0.0 { " *" } else { "" };
            format!(
                "{:+.digits$} [{:+.digits$}, {:+.digits$}]{excludes} ({below} of {} < 0)",
                m * scale,
                lo * scale,
                hi * scale,
                d.len()
            )
        }
    }
}

/// Every later method against every earlier one, run against run of the same seed:
/// the differences of final error (whole truth, interior), of error at equal commands
/// (the smaller of the two runs' budgets), of task-space F1, with their medians and 95 %
/// bootstrap intervals; whether it reaches the other run's final error, and with what
/// share of that run's commands.
fn paired(c: &Comparison, out: &mut String) {
    let methods = c.methods();
    if methods.len() < 2 {
        return;
    }
    let f1 = |r: &RunResult, set: &str| r.sets.iter().find(|s| s.set == set).map(|s| s.f1);
    let _ = writeln!(
        out,
        "\nPaired by seed: each row is method B's run minus method A's run of the same seed, median [95 % \
         bootstrap interval] over the seeds both have; `*` marks an interval that excludes zero. Errors in cm \
         (negative: B is better). \"At equal commands\": both curves read at the smaller of the two runs' final \
         commands. F1: B's goal-space/goals (the active learner's task space) against A's best estimate of the task \
         space (its X_S where it has one, else its goal-space/goals).\n"
    );
    let _ = writeln!(
        out,
        "| B − A | seeds | final error | on the interior | at equal commands | F1 | B reaches A's final error | median share of A's commands | Fig. 7 goals ≥ |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|");
    for (ai, a) in methods.iter().enumerate() {
        for b in methods.iter().skip(ai + 1) {
            let (mut fin, mut inner, mut equal, mut df1, mut shares) =
                (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let (mut reached, mut fig7_ok, mut fig7_pairs) = (0, 0, 0);
            for rb in c.runs_of(b) {
                let Some(ra) = c.runs_of(a).find(|x| x.seed == rb.seed) else { continue };
                fin.push(rb.last().mean_m - ra.last().mean_m);
                inner.push(rb.last().interior_mean_m - ra.last().interior_mean_m);
                let at = (ra.last().commands.min(rb.last().commands)) as f64;
                if let (Some(eb), Some(ea)) = (error_at(rb, at, Part::All), error_at(ra, at, Part::All)) {
                    equal.push(eb - ea);
                }
                let fa = f1(ra, "X_S").or_else(|| f1(ra, "goals"));
                if let (Some(fb), Some(fa)) = (f1(rb, "goals"), fa) {
                    df1.push(fb - fa);
                }
                // A run that never reaches it counts as needing infinitely many commands.
                let share = commands_to(rb, ra.last().mean_m, Part::All)
                    .map_or(f64::INFINITY, |k| k / ra.last().commands as f64);
                reached += usize::from(share.is_finite());
                shares.push(share);
                if rb.fig7.1 > 0 && ra.fig7.1 > 0 {
                    fig7_pairs += 1;
                    fig7_ok += usize::from(rb.fig7.0 >= ra.fig7.0);
                }
            }
            let n = fin.len();
            let seed = babble_seeds::derive(c.request.seed, &["paired".into(), (*a).into(), (*b).into()]);
            let median = median_with_infinities(&mut shares);
            let _ = writeln!(
                out,
                "| {b} − {a} | {n} | {} | {} | {} | {} | {reached} of {n} | {} | {fig7_ok} of {fig7_pairs} |",
                difference(&fin, 100.0, seed, 2),
                difference(&inner, 100.0, seed ^ 1, 2),
                difference(&equal, 100.0, seed ^ 2, 2),
                difference(&df1, 1.0, seed ^ 3, 3),
                median.map_or("not reached by half".into(), |v| format!("{:.0} %", 100.0 * v))
            );
        }
    }
}

struct Curves<'a>(&'a Comparison);

impl Draw for Curves<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let panels = root.split_evenly((1, 2));
        let interior = self.0.truth.interior.iter().filter(|b| **b).count();
        panel(&panels[0], self.0, Part::All, format!("whole truth ({} points)", self.0.truth.points.len()))?;
        panel(&panels[1], self.0, Part::Interior, format!("its interior ({interior} points)"))
    }
}

/// One part of the truth: per method, the median curve over runs with its IQR band.
fn panel<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Comparison, part: Part, title: String) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let colours =
        [BASELINE, CMA, RGBColor(60, 160, 80), RGBColor(140, 80, 170), RGBColor(150, 100, 40), RGBColor(30, 150, 150)];
    // Per method and checkpoint index: commands and errors over runs.
    let mut series = Vec::new();
    for m in c.methods() {
        let runs: Vec<_> = c.runs_of(m).collect();
        let len = runs.iter().map(|r| r.curve.len()).max().unwrap_or(0);
        let points: Vec<(f64, f64, f64, f64)> = (0..len)
            .filter_map(|k| {
                let at: Vec<_> = runs.iter().filter_map(|r| r.curve.get(k)).collect();
                let cmds: Vec<f64> = at.iter().map(|p| p.commands as f64 / 1000.0).collect();
                let errs: Vec<f64> = at.iter().map(|p| 100.0 * part.of(p)).collect();
                Some((quantile(&cmds, 0.5)?, quantile(&errs, 0.5)?, quantile(&errs, 0.25)?, quantile(&errs, 0.75)?))
            })
            .collect();
        series.push((m.to_string(), points));
    }
    let x_max = series.iter().flat_map(|s| s.1.iter().map(|p| p.0)).fold(1.0, f64::max) * 1.05;
    let y_max = series.iter().flat_map(|s| s.1.iter().map(|p| p.3)).filter(|v| v.is_finite()).fold(1.0, f64::max) * 1.1;
    let mut chart = ChartBuilder::on(root)
        .caption(format!("Mean error with feedback: {title}"), caption(20))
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
    }
    if let Some(t) = target(c, part) {
        chart
            .draw_series(DashedLineSeries::new(vec![(0.0, 100.0 * t), (x_max, 100.0 * t)], 8, 6, GREY.stroke_width(1)))?
            .label("target: the first method's final error")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], GREY));
    }
    legend(&mut chart, 14, SeriesLabelPosition::UpperRight)?;
    Ok(())
}

/// Write `compare.md`, `compare.json` and the figure `compare_curves.{png,svg}` into `out`.
pub fn write(c: &Comparison, out: &Path) -> Result<String, StudyError> {
    let md = markdown(c);
    let io =
        |p: &Path, e: &dyn std::fmt::Display| StudyError::Io { path: p.display().to_string(), message: e.to_string() };
    babble_schemas::write_atomic(&out.join("compare.md"), md.as_bytes()).map_err(|e| io(out, &e))?;
    babble_schemas::write_json_atomic(&out.join("compare.json"), c).map_err(|e| io(out, &e))?;
    render(out, "compare_curves", (1600, 700), &Curves(c)).map_err(StudyError::Figures)?;
    Ok(md)
}
