//! Gaussian mixtures end to end: the paper pipeline's gmm stages, a parallel rerun of
//! the analysis with other settings, and `babble gmm` on a stored table.

use crate::common;

use common::{babble, run_json, statuses, table_hashes};

#[test]
fn the_pipeline_compares_baseline_and_cma_mixtures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let report = run_json("pipelines/paper.toml", &out, &[]);
    let s = &report["stages"].as_array().unwrap().iter().find(|s| s["stage"] == "gmm-evaluate").unwrap()["summary"];
    let (compared, paper) = (s["goals_compared"].as_u64().unwrap(), s["goals_with_paper_result"].as_u64().unwrap());
    let largest = &s["largest_change"];
    println!(
        "{paper}/{compared} goals show larger variance and smaller error with CMA-ES; largest covariance change {:.4} MPa² at muscles {} ({})",
        largest["change"].as_f64().unwrap(),
        largest["muscles"],
        largest["labels"]
    );
    assert_eq!(compared, 10);
    assert!(paper * 2 > compared, "{paper}/{compared}");
    let (fits, _) = babble_schemas::read_table(&out.join("gmm-fit/fits.parquet"), &babble_schemas::gmm::FITS).unwrap();
    assert_eq!(fits.rows(), 10 * 2 * 10, "goal × data set × P");
    assert_eq!(
        fits.get(babble_schemas::gmm::fits::CHOSEN).unwrap().iter().filter(|c| **c).count(),
        20,
        "one chosen P per goal and data set"
    );
    let (draws, _) =
        babble_schemas::read_table(&out.join("gmm-fit/samples.parquet"), &babble_schemas::gmm::DRAWS).unwrap();
    assert_eq!(draws.rows(), 20 * 200);
}

#[test]
fn rerunning_the_analysis_with_other_settings_touches_only_the_gmm_stages() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let small = [
        "--set",
        "cma-babbling.n_goals=3",
        "--set",
        "cma-babbling.trials=2",
        "--set",
        "cma-babbling.max_generations=30",
    ];
    run_json("pipelines/paper.toml", &out, &small);
    let before = table_hashes(&out);
    let mut args = small.to_vec();
    args.extend([
        "--set",
        "gmm-fit.reg_covar=1e-4",
        "--set",
        "gmm-fit.components_max=4",
        "--from",
        "gmm-fit",
        "--threads",
        "2",
    ]);
    let r = run_json("pipelines/paper.toml", &out, &args);
    let st = statuses(&r);
    assert!(st[..5].iter().all(|(_, s)| s == "kept"), "{st:?}");
    assert!(st[5..].iter().all(|(_, s)| s == "ran"), "{st:?}");
    let after = table_hashes(&out);
    for (k, v) in &before {
        // The GMM stages, the stiffness of their draws and the figures drawn from them
        // rerun; nothing upstream may change.
        if !k.starts_with("gmm") && !k.starts_with("stiffness") && !k.starts_with("figures") {
            assert_eq!(after[k], *v, "{k} changed");
        }
    }
    assert_ne!(after["gmm-fit/fits.parquet"], before["gmm-fit/fits.parquet"]);
}

#[test]
fn babble_gmm_fits_any_stored_table_and_names_bad_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let small = [
        "--set",
        "cma-babbling.n_goals=2",
        "--set",
        "cma-babbling.trials=1",
        "--set",
        "cma-babbling.max_generations=20",
    ];
    run_json("pipelines/paper.toml", &out, &small);
    let input = out.join("goal-space/postures.parquet");
    let fits_dir = dir.path().join("fits");
    let o = babble(&[
        "gmm",
        input.to_str().unwrap(),
        "--column",
        "q",
        "--components",
        "1..4",
        "--json",
        "--out",
        fits_dir.to_str().unwrap(),
    ]);
    assert!(o.ok, "{}", o.stderr);
    let r: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(r["samples"], 2000);
    assert_eq!(r["fits"].as_array().unwrap().len(), 4);
    let (fits, prov) =
        babble_schemas::read_table(&fits_dir.join("fits.parquet"), &babble_schemas::gmm::TABLE_FITS).unwrap();
    assert_eq!(fits.rows(), 4);
    assert!(prov.inputs.contains_key(&format!("file:{}", input.display())), "{:?}", prov.inputs);
    // Float columns side by side work too.
    let o = babble(&["gmm", input.to_str().unwrap(), "--column", "x,y,z", "--components", "2"]);
    assert!(o.ok && o.stdout.contains("chosen P = 2"), "{}{}", o.stdout, o.stderr);
    let o = babble(&["gmm", input.to_str().unwrap(), "--column", "nope"]);
    assert!(!o.ok && o.stderr.contains("nope") && o.stderr.contains("q_target"), "{}", o.stderr);
    let o = babble(&["gmm", input.to_str().unwrap(), "--components", "5..2"]);
    assert!(!o.ok && o.stderr.contains("--components"), "{}", o.stderr);
}
