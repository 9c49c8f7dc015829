//! The shipped reference dataset: its tables are what its logs replay to (so it cannot
//! silently go stale), every figure and the report come straight from it, and the
//! GMM/BIC analysis reruns on it with other settings without any live stage.

use crate::common;

use std::path::Path;

use common::{babble, root, run_json, statuses, table_hashes};

const DATASET: &str = "datasets/sim-paper-small";

#[test]
fn the_dataset_tables_are_what_its_logs_replay_to() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("replayed");
    let source = format!("replay:{}", root().join(DATASET).display());
    let report = run_json(&format!("{DATASET}/pipeline.toml"), &out, &["--arm", &source]);
    assert!(statuses(&report).iter().all(|(_, s)| s == "ran"), "{report}");
    let shipped = table_hashes(&root().join(DATASET));
    assert_eq!(shipped.len(), 25, "every stage's tables are shipped: {:?}", shipped.keys());
    assert_eq!(table_hashes(&out), shipped, "the dataset is stale: regenerate it as its README says");
}

fn check_png(path: &Path) {
    let img = image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgb8();
    let (w, h) = img.dimensions();
    assert!(w >= 800 && h >= 600, "{}: {w}×{h}", path.display());
    let ink = img.pixels().filter(|p| p.0 != [255, 255, 255]).count();
    let mut colours: Vec<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(ink as f64 > 0.02 * (w * h) as f64, "{}: only {ink} non-white pixels", path.display());
    assert!(colours.len() > 8, "{}: {} colours", path.display(), colours.len());
}

#[test]
fn every_figure_and_the_report_come_from_the_dataset() {
    let dir = tempfile::tempdir().unwrap();
    let figs = dir.path().join("figs");
    let o = babble(&["figures", DATASET, "--out", figs.to_str().unwrap()]);
    assert!(o.ok, "{}", o.stderr);
    // Every paper figure is drawn; only the active learner's (another pipeline's) are skipped.
    for line in o.stdout.lines().filter(|l| l.contains("skipped")) {
        assert!(line.contains("skipped  active_"), "{}", o.stdout);
    }
    let mut n = 0;
    for f in std::fs::read_dir(&figs).unwrap().flatten() {
        let p = f.path();
        if p.extension().is_some_and(|e| e == "png") {
            check_png(&p);
            let svg = std::fs::read_to_string(p.with_extension("svg")).unwrap();
            assert!(svg.starts_with("<svg") && svg.contains("<text") && svg.len() > 10_000, "{}", p.display());
            n += 1;
        }
    }
    assert_eq!(n, 12, "ten paper figures, the hand's stiffness and the synergy");

    // The report, on a copy of the dataset (it writes report.md, report.json, figures/).
    let copy = dir.path().join("copy");
    let o = babble(&[
        "run",
        &format!("{DATASET}/pipeline.toml"),
        "--out",
        copy.to_str().unwrap(),
        "--data",
        DATASET,
        "--only",
        "figures",
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let o = babble(&["report", copy.to_str().unwrap(), "--json"]);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    let rows = report["rows"].as_array().unwrap();
    for q in ["repeatability D", "|X_C|", "|X_S|", "with feedback", "robot time", "largest covariance change"] {
        assert!(rows.iter().any(|r| r["quantity"].as_str().unwrap().contains(q)), "no `{q}` row");
    }
    // One row per queried goal, as the dataset's pipeline asks.
    let pipeline: toml::Value =
        toml::from_str(&std::fs::read_to_string(format!("{DATASET}/pipeline.toml")).unwrap()).unwrap();
    let n_goals = pipeline["stages"]["cma-babbling"]["n_goals"].as_integer().unwrap() as usize;
    assert_eq!(report["goals"].as_array().unwrap().len(), n_goals);
    assert_eq!(report["figures"].as_array().unwrap().len(), 12);
    let md = std::fs::read_to_string(copy.join("report.md")).unwrap();
    assert!(md.contains("| paper | this run |") && md.matches("![Fig.").count() == 11, "{md}");
}

#[test]
fn the_gmm_analysis_reruns_on_the_dataset_without_a_live_stage() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rerun");
    let report = run_json(
        "pipelines/paper.toml",
        &out,
        &[
            "--data",
            DATASET,
            "--only",
            "gmm-fit",
            "--set",
            "gmm-fit.reg_covar=1e-4",
            "--set",
            "gmm-fit.components_max=3",
        ],
    );
    assert_eq!(statuses(&report), vec![("gmm-fit".to_string(), "ran".to_string())]);
    // The shipped upstream tables were used as they are.
    let shipped = table_hashes(&root().join(DATASET));
    let rerun = table_hashes(&out);
    assert_eq!(rerun["cma-babbling/q_cma.parquet"], shipped["cma-babbling/q_cma.parquet"]);
    assert_ne!(rerun["gmm-fit/fits.parquet"], shipped["gmm-fit/fits.parquet"]);
}

/// Claims, the report and the ledger read summaries by their kind's type: every shipped
/// record's summary must have its kind's shape, or they would read as "not evaluated".
#[test]
fn every_shipped_summary_has_its_kinds_shape() {
    let mut checked = 0;
    for entry in std::fs::read_dir(root().join(DATASET)).unwrap() {
        let path = entry.unwrap().path().join("stage.json");
        let Ok(text) = std::fs::read_to_string(&path) else { continue };
        let record: serde_json::Value = serde_json::from_str(&text).unwrap();
        let kind = record["kind"].as_str().unwrap();
        let declared =
            babble_runner::registry::find(kind).unwrap_or_else(|| panic!("{}: no kind `{kind}`", path.display()));
        (declared.fits)(&record["summary"]).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} records");
}

/// The myoArm study's finished seeds (kept as facts) and the comparison's parts, as
/// shipped: each collects or merges from its files alone, with no MuJoCo, so the numbers
/// docs/mujoco.md quotes stay readable by the code that quotes them.
#[test]
fn the_myoarm_study_and_comparison_parts_collect_from_their_files_alone() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study");
    common::copy_dir(&root().join("datasets/study-myoarm"), &study);
    let seeds = std::fs::read_dir(study.join("runs/base")).unwrap().count();
    let o = babble(&["study", "--collect", study.to_str().unwrap(), "--partial", "--json"]);
    assert!(o.ok, "{}", o.stderr);
    let report: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert_eq!(report["report"]["runs_present"], seeds, "{}", report["report"]["missing"]);
    assert_eq!(report["report"]["runs_planned"], 20);
    // Seed 1 is docs/mujoco.md's one-seed run, rerun: its D and X_C error with
    // feedback are the ones that page quotes from it (docs/results/myoarm-why.tsv).
    let why = results_table("myoarm-why");
    let summary = |stage: &str| -> serde_json::Value {
        let record = std::fs::read_to_string(study.join(format!("runs/base/1/{stage}/stage.json"))).unwrap();
        serde_json::from_str::<serde_json::Value>(&record).unwrap()["summary"].clone()
    };
    let d_cm = 100.0 * summary("repeatability")["d_m"].as_f64().unwrap();
    let xc_cm = 100.0 * summary("goal-babbling")["xc_feedback"]["mean_m"].as_f64().unwrap();
    assert_eq!((format!("{d_cm:.2}"), format!("{xc_cm:.1}")), (why.value("d_cm"), why.value("xc_feedback")));
    let arms = &report["report"]["variants"][0]["arms"];
    assert!(arms.as_array().unwrap().iter().all(|a| a.as_str().unwrap().starts_with("mujoco:myoarm")), "{arms}");
    // docs/mujoco.md's study table (docs/results/myoarm-study.tsv) is measured from this
    // dataset: its seeds, and each headline's median and range as babble study writes
    // them, are this collect's. A seed added to the dataset without remeasuring fails here.
    let study_table = results_table("myoarm-study");
    assert_eq!(study_table.value("runs"), seeds.to_string(), "remeasure: docs/results/update.py measure myoarm-study");
    let num = |h: &serde_json::Value, k: &str| babble_study::report::num(h[k].as_f64());
    for h in report["report"]["variants"][0]["headlines"].as_array().unwrap() {
        let id = h["id"].as_str().unwrap();
        if h["median"].is_null() {
            continue;
        }
        assert_eq!(study_table.value(id), num(h, "median"), "headline {id}");
        assert_eq!(study_table.value(&format!("{id}.range")), format!("{}–{}", num(h, "min"), num(h, "max")), "{id}");
    }
    // Its claims rows too: runs holding / runs judged, with the 95 % Wilson interval.
    for c in report["report"]["variants"][0]["claims"].as_array().unwrap() {
        let f = |k: &str| c[k].as_f64().unwrap();
        let said = match c["of"].as_u64().unwrap() {
            0 => "—".to_owned(),
            of => format!("{}/{of} ({:.0}–{:.0} %)", c["holds"], f("low") * 100.0, f("high") * 100.0),
        };
        assert_eq!(study_table.value(&format!("claim.{}", c["id"].as_str().unwrap())), said, "{c}");
    }
    // The synergy read without Table I's names (docs/mujoco.md): the mean overlap over
    // pairs of runs of the nine highest-variance muscles at each run's goal nearest home.
    let record = |run: &Path, stage: &str| -> serde_json::Value {
        let text = std::fs::read_to_string(run.join(stage).join("stage.json")).unwrap();
        serde_json::from_str::<serde_json::Value>(&text).unwrap()["summary"]["per_goal"].clone()
    };
    let mut nines: [Vec<Vec<u64>>; 2] = Default::default();
    for run in std::fs::read_dir(study.join("runs/base")).unwrap().flatten().map(|e| e.path()) {
        let near = record(&run, "cma-babbling")
            .as_array()
            .unwrap()
            .iter()
            .min_by(|a, b| a["home_distance_m"].as_f64().unwrap().total_cmp(&b["home_distance_m"].as_f64().unwrap()))
            .unwrap()["goal"]
            .clone();
        let evaluated = record(&run, "gmm-evaluate");
        let goal = evaluated.as_array().unwrap().iter().find(|g| g["goal"] == near).unwrap();
        for (kind, key) in [(0, "synergy"), (1, "synergy_baseline")] {
            let nine = goal[key]["high_variance"].as_array().unwrap().iter().map(|m| m.as_u64().unwrap()).collect();
            nines[kind].push(nine);
        }
    }
    for (kind, name) in [(0, "cma"), (1, "baseline")] {
        let runs = &nines[kind];
        let (mut shared, mut pairs) = (0usize, 0usize);
        for (i, a) in runs.iter().enumerate() {
            for b in &runs[i + 1..] {
                shared += a.iter().filter(|m| b.contains(m)).count();
                pairs += 1;
            }
        }
        let mean = shared as f64 / pairs as f64;
        assert_eq!(study_table.value(&format!("synergy.{name}")), format!("{mean:.2}"), "synergy.{name}");
    }
    assert_eq!(study_table.value("synergy.runs"), seeds.to_string());
    // docs/mujoco.md says both overlaps lie inside the random-sets interval.
    let interval = study_table.value("synergy.chance.interval");
    let bounds: Vec<f64> = interval.trim_matches(['[', ']']).split(", ").map(|v| v.parse().unwrap()).collect();
    for name in ["cma", "baseline"] {
        let v: f64 = study_table.value(&format!("synergy.{name}")).parse().unwrap();
        assert!(bounds[0] <= v && v <= bounds[1], "synergy.{name} {v} outside {interval}: docs/mujoco.md's words");
    }

    let parts: Vec<String> = std::fs::read_dir(root().join("datasets/compare-myoarm"))
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_dir())
        .map(|e| e.path().display().to_string())
        .collect();
    let merged = dir.path().join("merged");
    let mut args = vec!["compare", "--truth", "datasets/truth-myoarm", "--out", merged.to_str().unwrap(), "--quiet"];
    args.extend(parts.iter().flat_map(|p| ["--merge", p.as_str()]));
    let o = babble(&args);
    assert!(o.ok, "{}", o.stderr);
    assert!(o.stdout.contains(&format!("{} runs of {} parts merged", 4 * parts.len(), parts.len())), "{}", o.stdout);
    // docs/mujoco.md's comparison (docs/results/myoarm-compare.tsv) is measured from these
    // parts: every method's row and every paired difference the merge writes is the
    // table's, cell for cell. A part added without remeasuring fails here.
    let compare_table = results_table("myoarm-compare");
    let merged_md = std::fs::read_to_string(merged.join("compare.md")).unwrap();
    // The pages print babble's ASCII minus before a digit as "−" (update.py's `minus`).
    let minus = |cell: &str| -> String {
        let mut out = String::new();
        let mut chars = cell.chars().peekable();
        while let Some(ch) = chars.next() {
            let before_digit = chars.peek().is_some_and(|n| n.is_ascii_digit());
            out.push(if ch == '-' && before_digit { '−' } else { ch });
        }
        out
    };
    let cells =
        |line: &str| -> Vec<String> { line.trim().trim_matches('|').split('|').map(|c| minus(c.trim())).collect() };
    let (mut methods, mut pairs, mut separated) = (0, 0, 0);
    for line in merged_md.lines().filter(|l| l.starts_with("| ")) {
        let c = cells(line);
        let is_method_row = c.len() == 11 && ["paper", "active", "random-goals", "motor"].contains(&c[0].as_str());
        if is_method_row {
            let method = &c[0];
            for (col, cell) in ["runs", "samples", "commands", "final", "interior"].iter().zip(&c[1..6]) {
                assert_eq!(&compare_table.value(&format!("main.{method}.{col}")), cell, "{method} {col}");
            }
            methods += 1;
        } else if c[0].contains(" − ") && c.len() == 9 && c[1] != "seeds" {
            let pair = c[0].replace(" − ", "-");
            assert_eq!(compare_table.value(&format!("main.pair.{pair}.final.n")), c[1], "{pair}: seeds paired");
            let median = c[2].split(' ').next().unwrap();
            assert_eq!(compare_table.value(&format!("main.pair.{pair}.final.median")), median, "{pair}");
            pairs += 1;
            separated += usize::from(c[2].contains("] *"));
        }
    }
    assert_eq!((methods, pairs), (4, 6), "{merged_md}");
    assert_eq!(compare_table.value("final_separated"), format!("{separated} of {pairs}"));
    // The worst seed for motor babbling against the paper pipeline, from the merged runs.
    let judged: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(merged.join("compare.json")).unwrap()).unwrap();
    let final_cm = |method: &str, seed: &serde_json::Value| -> Option<f64> {
        let runs = judged["runs"].as_array().unwrap();
        let run = runs.iter().find(|r| r["method"] == method && &r["seed"] == seed)?;
        Some(100.0 * run["curve"].as_array().unwrap().last().unwrap()["mean_m"].as_f64().unwrap())
    };
    let worst = judged["runs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["method"] == "motor")
        .filter_map(|r| Some(final_cm("motor", &r["seed"])? - final_cm("paper", &r["seed"])?))
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(compare_table.value("motor_worst"), minus(&format!("{worst:+.2}")));
    let mut seeds: Vec<u64> =
        parts.iter().map(|p| Path::new(p).file_name().unwrap().to_str().unwrap().parse().unwrap()).collect();
    seeds.sort_unstable();
    let seeds: Vec<String> = seeds.iter().map(u64::to_string).collect();
    assert_eq!(compare_table.value("parts"), seeds.join(", "), "the parts merged are the dataset's");
    assert_eq!(compare_table.value("main.paper.runs"), parts.len().to_string());
    // docs/mujoco.md's words: the medians go the built-in arm's way, random goals and
    // motor babbling below the paper pipeline, motor babbling lowest.
    let median = |m: &str| -> f64 { compare_table.value(&format!("main.{m}.final.median")).parse().unwrap() };
    assert!(
        median("motor") < median("random-goals") && median("random-goals") < median("paper"),
        "reword docs/mujoco.md"
    );
    assert!(median("motor") < median("active"), "reword docs/mujoco.md");
}

/// A table of docs/results (key, value, what), read as the docs quote it.
struct ResultsTable(String, String);

fn results_table(name: &str) -> ResultsTable {
    let path = root().join(format!("docs/results/{name}.tsv"));
    ResultsTable(name.into(), std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display())))
}

impl ResultsTable {
    fn value(&self, key: &str) -> String {
        let row = self.1.lines().find_map(|l| l.strip_prefix(&format!("{key}\t")));
        let row = row.unwrap_or_else(|| panic!("docs/results/{}.tsv has no `{key}`", self.0));
        row.split('\t').next().unwrap().to_owned()
    }
}
