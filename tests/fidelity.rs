//! The fidelity ledger of `babble report`: every paper element beside the run's value,
//! read from the run's records (a changed setting shows up as a departure), and the
//! report's other statements come from the run too (the number of draws, D).

use crate::common;

use common::{babble, run_json};

#[test]
fn the_ledger_reports_the_runs_own_settings_and_departures() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    // The tiny paper pipeline, with departures the ledger must report.
    let mut args: Vec<&str> = common::tiny_paper();
    args.extend(["--set", "cma-babbling.goal_selection=\"farthest\"", "--set", "gmm-fit.draws=30"]);
    run_json("pipelines/paper.toml", &run, &args);
    let o = babble(&["report", &run.display().to_string()]);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("report.json")).unwrap()).unwrap();
    let ledger = report["ledger"].as_array().unwrap();
    let row = |element: &str| {
        ledger.iter().find(|e| e["element"] == element).unwrap_or_else(|| panic!("no ledger row `{element}`"))
    };
    assert!(ledger.len() >= 30, "{} rows", ledger.len());
    assert_eq!(row("goal choice")["run"], "`farthest`: farthest points from the centroid");
    assert_eq!(row("goal choice")["agrees"], false);
    assert_eq!(row("random postures for X_E")["run"], "300 postures");
    assert_eq!(row("random postures for X_E")["agrees"], false);
    assert_eq!(row("trials N per goal")["agrees"], false);
    assert_eq!(row("stopping")["agrees"], true);
    assert_eq!(row("σ0")["agrees"], false, "the default takes the square root: a named departure");
    assert_eq!(row("one arm through the experiment")["agrees"], true);
    assert_eq!(row("CMA-ES goals on that arm")["agrees"], true);
    assert!(row("safety cap on a trial's robot time")["run"].as_str().unwrap().starts_with("60"));
    assert_eq!(row("postures drawn per mixture")["run"], "30 postures");
    assert_eq!(row("goal grid spacing")["run"], "0.03 m");
    assert_eq!(row("mixture components P")["run"], "1..2, the lowest BIC");
    // The paper's EM maximises the likelihood; its prior/posterior words are named beside it.
    let fit = row("how the mixture is fitted");
    assert!(fit["run"].as_str().unwrap().starts_with("maximum-likelihood EM") && fit["agrees"] == true, "{fit}");
    assert!(fit["note"].as_str().unwrap().contains("BayesianGaussianMixture"), "{fit}");
    assert_eq!(row("outlier cut radius (X_S = S ∩ X_C)")["run"], "the prototype radius r (no other radius set)");
    // Every row reads on its own: a bare number only where the quantity has no unit.
    let unitless = ["feedback gain α", "objective scale c", "target f*"];
    for e in ledger {
        let (element, run) = (e["element"].as_str().unwrap(), e["run"].as_str().unwrap());
        if run.parse::<f64>().is_ok() {
            assert!(
                unitless.iter().any(|u| element.starts_with(u) || element.contains("gain α")),
                "ledger row `{element}`: `{run}` has no unit"
            );
        }
    }

    let md = std::fs::read_to_string(run.join("report.md")).unwrap();
    assert!(md.contains("## Fidelity ledger"), "{md}");
    assert!(md.contains("## Per goal: 30 postures drawn"), "the draws count is the run's");
    assert!(md.contains("repeatability D (4 postures × 20 repeats)"), "D is the run's own stage");
    assert!(!md.contains("## Per goal: 200 postures"), "{md}");

    // With a fresh arm per stage the ledger says so.
    let mut fresh: Vec<&str> = args.clone();
    fresh.extend(["--set", "arm.fresh_per_stage=true"]);
    let other = dir.path().join("fresh");
    run_json("pipelines/paper.toml", &other, &fresh);
    assert!(babble(&["report", &other.display().to_string()]).ok);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(other.join("report.json")).unwrap()).unwrap();
    let one_arm =
        report["ledger"].as_array().unwrap().iter().find(|e| e["element"] == "one arm through the experiment");
    assert_eq!(one_arm.unwrap()["agrees"], false);
}
