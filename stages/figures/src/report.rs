//! `babble report RUN_DIR`: the reproduction table — the paper's value beside this
//! run's for every headline number — per-goal results, and the figures, as Markdown
//! and as JSON. Everything comes from the run's stage records and tables; the
//! repeatability D is the `repeatability` stage's, measured on the run's own arm.

use babble_schemas::summaries::{
    CmaBabbling, GmmEvaluate, GoalBabbling, GoalSpace, OutlierCut, Repeatability, Summary,
};
use std::collections::BTreeMap;
use std::path::Path;

use babble_rundir::{Setting, StageRecord, settings};
use babble_schemas::SchemaError;
use babble_schemas::gmm::{CHANGES, SUMMARY, changes, summary};
use serde::Serialize;
use serde_json::Value;

use crate::tables::instance_dir;
use crate::{Figure, RunTables};

#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub quantity: String,
    pub paper: String,
    pub run: String,
    pub note: String,
}

/// One goal's mixtures; a data set without a fitted mixture (fewer than two
/// postures, or none in the table) is None, shown as "none", never as 0.
#[derive(Debug, Clone, Serialize)]
pub struct GoalRow {
    pub goal: u32,
    pub baseline_error_cm: Option<f64>,
    pub cma_error_cm: Option<f64>,
    pub baseline_variance: Option<f64>,
    pub cma_variance: Option<f64>,
    pub baseline_components: Option<u32>,
    pub cma_components: Option<u32>,
    /// CMA-ES: smaller error and larger variance, as in the paper (false without
    /// both mixtures).
    pub paper_result: bool,
}

#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub run: String,
    pub arm: String,
    /// The arm's command unit (`MPa` on a PAM arm): variances are in its square.
    pub unit: String,
    pub version: String,
    pub rows: Vec<Row>,
    /// Results that are not a learned model, in words (crate::verdict); empty when
    /// none of its rules is met.
    pub flags: Vec<crate::verdict::Flag>,
    pub goals: Vec<GoalRow>,
    /// Postures drawn per mixture (gmm-fit's `draws`), for the per-goal table.
    pub draws: Option<u64>,
    pub ledger: Vec<crate::ledger::Entry>,
    pub figures: Vec<(String, String, String)>,
}

/// The stage record of kind `kind`, from the instance `instances` names for it (its
/// seal checked; the run as a whole was checked before the report is built).
fn record(run: &Path, instances: &BTreeMap<String, String>, kind: &str) -> Option<StageRecord> {
    babble_rundir::RunDir::new(run).record(instance_dir(instances, kind)).ok()
}

/// The summary of a stage record read by [`record`] (None when absent or of another shape).
fn summary<S: Summary>(record: &Option<StageRecord>) -> Option<S> {
    S::from_json(&record.as_ref()?.summary)
}

/// A setting of a record read by [`record`] (None when absent or unset).
fn setting(record: &Option<StageRecord>, setting: Setting) -> Option<&Value> {
    record.as_ref()?.setting(setting)
}

fn cm(v: Option<f64>) -> String {
    v.map_or("—".into(), |m| format!("{:.2} cm", m * 100.0))
}

/// The report of the run in `run`, each stage record read from the instance `instances`
/// names for its kind (the canonical one, named after the kind, when it names none).
pub fn build(
    run: &Path,
    tables: &RunTables,
    figures: &[Figure],
    instances: &BTreeMap<String, String>,
) -> Result<Report, SchemaError> {
    let read = |kind: &str| record(run, instances, kind);
    let gs = read("goal-space");
    let gb = read("goal-babbling");
    let cut = read("outlier-cut");
    let cma = read("cma-babbling");
    let ev = read("gmm-evaluate");
    let active = read("active-goal-babbling");
    let arm = [&gb, &gs, &active, &cut].iter().find_map(|r| r.as_ref().map(|r| r.arm.clone())).unwrap_or_default();
    let unit = tables.command_unit();
    let mut rows = Vec::new();
    let mut row = |q: &str, paper: &str, run: String, note: &str| {
        rows.push(Row { quantity: q.into(), paper: paper.into(), run, note: note.into() })
    };
    let rep = read("repeatability");
    row(
        &format!(
            "repeatability D ({} postures × {} repeats)",
            // The run's own protocol; a run without the stage has none to show.
            setting(&rep, settings::REPEATABILITY_POSTURES)
                .and_then(Value::as_u64)
                .map_or("—".into(), |v| v.to_string()),
            setting(&rep, settings::REPEATABILITY_REPEATS)
                .and_then(Value::as_u64)
                .map_or("—".into(), |v| v.to_string())
        ),
        "1.2 cm",
        cm(summary::<Repeatability>(&rep).map(|s| s.d_m)),
        if rep.is_none() {
            "not measured in this run: add a `[stages.repeatability]` to its pipeline"
        } else {
            "measured on the run's arm by stage `repeatability` (paper §IV protocol)"
        },
    );
    // A run without the stage (the active pipeline has no goal-space) shows a dash.
    let count = |v: Option<&Value>| v.map_or_else(|| "—".to_string(), Value::to_string);
    row("random postures for X_E", "2000", count(setting(&gs, settings::GOAL_SPACE_POSTURES)), "");
    let (space, babbled, cut_) = (summary::<GoalSpace>(&gs), summary::<GoalBabbling>(&gb), summary::<OutlierCut>(&cut));
    let dash = || "—".to_string();
    let grid = setting(&gs, settings::GOAL_SPACE_GRID)
        .and_then(Value::as_f64)
        .map_or_else(|| "grid".to_string(), |g| format!("{} cm grid", (1000.0 * g).round() / 10.0));
    row(
        &format!("|X_C| ({grid} inside X_E)"),
        "179 (3 cm grid)",
        space.as_ref().map_or_else(dash, |s| s.goals_xc.to_string()),
        "",
    );
    row("|X_S| = S ∩ X_C", "94", cut_.as_ref().map_or_else(dash, |s| s.goals_xs.to_string()), "");
    for c in babbled.iter().flat_map(|b| &b.curve) {
        row(
            &format!("mean error on X_C after {} samples (open loop)", c.samples),
            "Fig. 3 only",
            cm(Some(c.mean_m)),
            "",
        );
    }
    row("mean error on X_C with feedback", "3.4 cm", cm(babbled.as_ref().map(|b| b.xc_feedback.mean_m)), "");
    row("mean error on X_S with feedback", "1.8 cm", cm(cut_.as_ref().map(|c| c.xs_feedback.mean_m)), "");
    row(
        "robot time of goal babbling incl. evaluations",
        "< 2 h",
        babbled.as_ref().map_or_else(dash, |b| format!("{:.2} h", b.robot_time_s / 3600.0)),
        "commands × command period",
    );
    let of = |pair: Option<(usize, usize)>| pair.map_or_else(dash, |(k, n)| format!("{k} of {n}"));
    let cma_ = summary::<CmaBabbling>(&cma);
    row("CMA-ES trials reaching f*", "—", of(cma_.as_ref().map(|c| (c.trials_reached_f_target, c.trials))), "");
    row(
        "goals where CMA-ES gives smaller error and larger variance",
        "all 10 (Fig. 7)",
        of(summary::<GmmEvaluate>(&ev).map(|e| (e.goals_with_paper_result, e.goals_compared))),
        "",
    );
    if let Some(c) = tables.get(&CHANGES) {
        let (rank, change) = (c.get(changes::RANK)?, c.get(changes::CHANGE)?);
        let best = (0..c.rows()).filter(|&i| rank[i] == 1).max_by(|&a, &b| change[a].abs().total_cmp(&change[b].abs()));
        if let Some(i) = best {
            row(
                "largest covariance change: muscle pair",
                "(8, 20)",
                format!(
                    "({}, {}) {} / {}, goal {}",
                    c.get(changes::MUSCLE_A)?[i],
                    c.get(changes::MUSCLE_B)?[i],
                    c.get(changes::LABEL_A)?[i],
                    c.get(changes::LABEL_B)?[i],
                    c.get(changes::GOAL)?[i]
                ),
                "",
            );
            row(
                &format!("largest covariance change: baseline → CMA-ES ({unit}²)"),
                "0.003 → −0.01",
                format!("{:.4} → {:.4}", c.get(changes::BASELINE)?[i], c.get(changes::CMA)?[i]),
                if unit == "MPa" { "" } else { "the paper's in MPa², on its PAM arm" },
            );
        }
    }
    let mut goals: BTreeMap<u32, GoalRow> = BTreeMap::new();
    if let Some(s) = tables.get(&SUMMARY) {
        let (goal, dataset, components) =
            (s.get(summary::GOAL)?, s.get(summary::DATASET)?, s.get(summary::COMPONENTS)?);
        let (error_mean, variance_mean) = (s.get(summary::ERROR_MEAN)?, s.get(summary::VARIANCE_MEAN)?);
        for i in 0..s.rows() {
            let g = goals.entry(goal[i]).or_insert(GoalRow {
                goal: goal[i],
                baseline_error_cm: None,
                cma_error_cm: None,
                baseline_variance: None,
                cma_variance: None,
                baseline_components: None,
                cma_components: None,
                paper_result: false,
            });
            // A mixture of no components (a data set too small to fit) describes nothing.
            let fitted = components[i] > 0 && error_mean[i].is_finite();
            let (e, v, p) = if fitted {
                (Some(100.0 * error_mean[i]), Some(variance_mean[i]), Some(components[i]))
            } else {
                (None, None, None)
            };
            if dataset[i] == "cma" {
                (g.cma_error_cm, g.cma_variance, g.cma_components) = (e, v, p);
            } else {
                (g.baseline_error_cm, g.baseline_variance, g.baseline_components) = (e, v, p);
            }
        }
    }
    for g in goals.values_mut() {
        g.paper_result = match (g.cma_error_cm, g.baseline_error_cm, g.cma_variance, g.baseline_variance) {
            (Some(ce), Some(be), Some(cv), Some(bv)) => ce < be && cv > bv,
            _ => false,
        };
    }
    let missing: Vec<u32> = goals
        .values()
        .filter(|g| g.baseline_components.is_none() || g.cma_components.is_none())
        .map(|g| g.goal)
        .collect();
    let flags = crate::verdict::flags(
        summary::<Repeatability>(&rep).as_ref(),
        babbled.as_ref(),
        cut_.as_ref(),
        cma_.as_ref(),
        &missing,
    );
    if flags.iter().any(|f| matches!(f.kind, "far-above-d" | "did-not-learn")) {
        // The error rows are the learner's numbers: say beside them what they are.
        for r in rows.iter_mut().filter(|r| r.quantity.starts_with("mean error")) {
            r.note = "NOT A LEARNED MODEL: see \"Is it a learned model?\"".into();
        }
    }
    let fit = read("gmm-fit");
    let ledger = crate::ledger::entries(&crate::ledger::Records {
        repeatability: rep.as_ref(),
        goal_space: gs.as_ref(),
        goal_babbling: gb.as_ref(),
        outlier_cut: cut.as_ref(),
        cma: cma.as_ref(),
        gmm_fit: fit.as_ref(),
        gmm_evaluate: ev.as_ref(),
        commands: tables.commands(),
    });
    Ok(Report {
        run: run.display().to_string(),
        arm,
        unit: unit.clone(),
        version: babble_schemas::BABBLE_VERSION.into(),
        rows,
        flags,
        goals: goals.into_values().collect(),
        draws: setting(&fit, settings::GMM_DRAWS).and_then(Value::as_u64),
        ledger,
        figures: figures
            .iter()
            .map(|f| {
                let rel = f.png.strip_prefix(run).unwrap_or(&f.png).display().to_string();
                (f.paper.to_string(), f.title.to_string(), rel)
            })
            .collect(),
    })
}

pub fn markdown(r: &Report) -> String {
    let mut s = format!(
        "# Reproduction report\n\nRun `{}` on `{}`, babble {}. The paper's values are from Liu et al., *Local Online \
         Motor Babbling*; the run's come from its stage records and tables.\n\n## Headline numbers\n\n\
         | quantity | paper | this run | note |\n|---|---|---|---|\n",
        r.run, r.arm, r.version
    );
    for row in &r.rows {
        let cell = |t: &str| t.replace('|', "\\|");
        s.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            cell(&row.quantity),
            cell(&row.paper),
            cell(&row.run),
            cell(&row.note)
        ));
    }
    s.push_str("\n## Is it a learned model?\n\n");
    if r.flags.is_empty() {
        s.push_str(
            "No rule of crate `babble-figures`' verdict module is met: the final error is within 10 D, the learner \
             ended below half its starting error, feedback did not make errors worse, every CMA-ES trial reached f* \
             and every goal has both mixtures.\n",
        );
    } else {
        for f in &r.flags {
            s.push_str(&format!("- **{}**: {}\n", f.kind, f.says));
        }
    }
    if !r.goals.is_empty() {
        let draws = r.draws.map_or("the".to_string(), |d| d.to_string());
        s.push_str(&format!(
            "\n## Per goal: {draws} postures drawn from the BIC-chosen mixture, forwarded on the arm\n\n\
             | goal | error baseline (cm) | error CMA-ES (cm) | variance baseline ({u}²) | variance CMA-ES ({u}²) \
             | P baseline | P CMA-ES | paper's result |\n|---|---|---|---|---|---|---|---|\n",
            u = r.unit
        ));
        let or_none = |v: Option<f64>, digits: usize| v.map_or("none".to_string(), |v| format!("{v:.digits$}"));
        for g in &r.goals {
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
                g.goal,
                or_none(g.baseline_error_cm, 2),
                or_none(g.cma_error_cm, 2),
                or_none(g.baseline_variance, 5),
                or_none(g.cma_variance, 5),
                g.baseline_components.map_or("none".to_string(), |p| p.to_string()),
                g.cma_components.map_or("none".to_string(), |p| p.to_string()),
                if g.paper_result { "yes" } else { "no" }
            ));
        }
    }
    s.push_str(&crate::ledger::markdown(&r.ledger));
    if !r.figures.is_empty() {
        s.push_str("\n## Figures\n\n");
        for (paper, title, png) in &r.figures {
            s.push_str(&format!("### {paper}: {title}\n\n![{paper}]({png})\n\n"));
        }
    }
    s
}
