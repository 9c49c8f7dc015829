//! Every figure as a reviewer would look at it: drawn on a recording backend
//! (`babble_plot::probe`) from a full-size paper run, the shipped small dataset and an
//! active run, nothing may be cut off at the canvas edge, every spatial panel must be
//! drawn to one scale on both axes, and every colour that encodes a value must have a
//! legend or colour bar. The README's gallery must be that full-size run's figures.

use crate::common;

use std::collections::BTreeMap;
use std::path::Path;

use babble_figures::{RunTables, inputs, probe_all};
use common::{root, run_json};

fn problems(run: &Path, expect: &[&str]) -> Vec<String> {
    let tables = RunTables::load(run, &inputs(), &BTreeMap::new()).unwrap();
    let probes = probe_all(&tables).unwrap();
    let names: Vec<&str> = probes.iter().map(|(n, _)| *n).collect();
    for e in expect {
        assert!(names.contains(e), "{}: {e} was not drawn (drawn: {names:?})", run.display());
    }
    let mut out = Vec::new();
    for (name, probe) in &probes {
        assert!(probe.marks.len() > 50, "{name}: almost nothing drawn");
        // What each mended figure must say, so a fault that comes back is seen.
        let texts: Vec<&str> = probe.marks.iter().filter_map(|m| m.what.strip_prefix("text `")).collect();
        let says = |what: &str| texts.iter().any(|t| t.contains(what));
        let wants: &[&str] = match *name {
            "fig03_error_curve" => &["with feedback, after learning"],
            "fig08_cma_trial" => &["f* = "],
            "fig07_error_variance" => &["bar: mean, whiskers: ± 1 std of the draws", "role in the paper's choice"],
            "fig09_covariances" => &["muscle", "MPa²"],
            // With the stiffness stage's pair, Fig. 10's postures are it, named by stiffness.
            "fig10_synergy" if names.contains(&"stiffness") => {
                &["hand marker, as reached", "base marker (origin)", "joints", "MPa", "relaxed: hand stiffness"]
            }
            "fig10_synergy" => &["hand marker, as reached", "base marker (origin)", "joints", "MPa"],
            "stiffness" => &["N/m", "CMA-ES", "the relaxed and the stiffened CMA-ES draw of one point"],
            "synergy" => &["the paper's nine high-variance muscles", "3 *", "20 *", "CMA-ES", "muscle"],
            "active_regions" => &["competence", "leaf, shaded by competence"],
            "active_progress" => &["median leaf", "middle half of the leaves"],
            _ => &[],
        };
        for w in wants {
            if !says(w) {
                out.push(format!("{} {name}: no text `{w}`", run.display()));
            }
        }
        out.extend(probe.problems().into_iter().map(|p| format!("{} {name}: {p}", run.display())));
    }
    out
}

#[test]
fn every_figure_is_uncut_to_scale_and_keyed() {
    let dir = tempfile::tempdir().unwrap();
    let paper = dir.path().join("paper");
    run_json("pipelines/paper.toml", &paper, &["--quiet"]);
    let active = dir.path().join("active");
    let mut args = common::TINY_LATER_STAGES.to_vec();
    args.extend(["--set", "active-goal-babbling.history_every=250"]);
    run_json("pipelines/active.toml", &active, &args);
    let papers = [
        "fig01_arm_goal_space",
        "fig02_xe_xc",
        "fig03_error_curve",
        "fig04_error_histograms",
        "fig05_prototypes_xs",
        "fig06_selected_goals",
        "fig07_error_variance",
        "fig08_cma_trial",
        "fig09_covariances",
        "fig10_synergy",
        "stiffness",
        "synergy",
    ];
    // The README's gallery is this run's figures, as drawn (docs/gallery/update.sh).
    for f in papers {
        let (drawn, shown) = (paper.join(format!("figures/{f}.png")), root().join(format!("docs/gallery/{f}.png")));
        assert!(
            std::fs::read(&drawn).unwrap() == std::fs::read(&shown).unwrap_or_default(),
            "{} is not the full-size run's {f}: run docs/gallery/update.sh",
            shown.display()
        );
    }
    // The stage draws what `babble figures` draws from the same tables: both read the
    // writers' settings (f*, the local radius) from the files' provenance.
    let redrawn = dir.path().join("redrawn");
    let tables = RunTables::load(&paper, &inputs(), &BTreeMap::new()).unwrap();
    babble_figures::render_all(&tables, &redrawn).unwrap();
    for f in papers {
        let (stage, cli) = (paper.join(format!("figures/{f}.png")), redrawn.join(format!("{f}.png")));
        assert!(
            std::fs::read(&stage).unwrap() == std::fs::read(&cli).unwrap(),
            "{f}: the stage and babble figures differ"
        );
    }
    let mut all = problems(&paper, &papers);
    all.extend(problems(&root().join("datasets/sim-paper-small"), &papers));
    all.extend(problems(&active, &["active_regions", "active_progress"]));
    assert!(all.is_empty(), "{} problems:\n{}", all.len(), all.join("\n"));
}
