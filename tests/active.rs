//! The active pipeline (`pipelines/active.toml`, stage `active-goal-babbling`) end to
//! end on the simulated arm: every later stage on its tables, determinism across
//! threads, replay from its logs, clear refusals, and `babble compare` against the
//! paper pipeline on one ground truth. Over ROS: tests/ros.rs.

use crate::common;

use std::path::Path;

use babble_schemas::active_goal_babbling::{ATTEMPTS, REGIONS, attempts, regions};
use babble_schemas::goal_babbling::{MODEL, SAMPLES, samples};
use babble_schemas::goal_space::GOALS;
use babble_schemas::read_table;
use common::{babble, run_json, stage, status, table_hashes};

/// `pipelines/active.toml` with every stage after the learner at its smallest (the
/// learner keeps its 10 000 samples, well under a second: fewer find no task space in
/// the 3.7 m³ box of the arm's reach).
fn tiny_active() -> Vec<&'static str> {
    let mut args = common::TINY_LATER_STAGES.to_vec();
    args.extend(["--set", "active-goal-babbling.history_every=250"]);
    args
}

fn tiny(out: &Path, extra: &[&str]) -> serde_json::Value {
    let mut args = tiny_active();
    args.extend_from_slice(extra);
    run_json("pipelines/active.toml", out, &args)
}

#[test]
fn the_later_stages_run_unchanged_on_what_the_active_learner_found() {
    let dir = tempfile::tempdir().unwrap();
    let report = tiny(dir.path(), &[]);
    for s in
        ["repeatability", "active-goal-babbling", "outlier-cut", "cma-babbling", "gmm-fit", "gmm-evaluate", "figures"]
    {
        assert_eq!(status(&report, s), "ran", "{s}");
    }
    let summary = &stage(&report, "active-goal-babbling")["summary"];
    let stage_dir = dir.path().join("active-goal-babbling");
    let (goals, _) = read_table(&stage_dir.join("goals.parquet"), &GOALS).unwrap();
    assert!(goals.rows() > 0 && summary["goals_xc"] == goals.rows(), "{summary}");
    assert_eq!(summary["task_space_found"], true);
    // The paper's contracts, written by another kind: provenance says both.
    let (_, prov) = read_table(&stage_dir.join("model.parquet"), &MODEL).unwrap();
    assert_eq!((prov.kind.as_str(), prov.writer.as_deref()), ("goal-babbling", Some("active-goal-babbling")));
    // outlier-cut read the active learner's model and goal space.
    let cut: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("outlier-cut/stage.json")).unwrap()).unwrap();
    let inputs = cut["inputs"].as_object().unwrap();
    assert!(inputs.contains_key("active-goal-babbling/model") && inputs.contains_key("active-goal-babbling/goals"));

    // Every sample pursues an attempt of the attempts table; every judged attempt sits
    // in a leaf that contains its goal.
    let (s, _) = read_table(&stage_dir.join("samples.parquet"), &SAMPLES).unwrap();
    let (a, _) = read_table(&stage_dir.join("attempts.parquet"), &ATTEMPTS).unwrap();
    let (r, _) = read_table(&stage_dir.join("regions.parquet"), &REGIONS).unwrap();
    assert_eq!(s.rows(), 10_000);
    assert!(s.get(samples::GOAL).unwrap().iter().all(|&g| (g as usize) < a.rows()));
    assert_eq!(a.rows(), summary["attempts"].as_u64().unwrap() as usize);
    let (lo, hi) = (
        r.points(regions::LO_X, regions::LO_Y, regions::LO_Z).unwrap(),
        r.points(regions::HI_X, regions::HI_Y, regions::HI_Z).unwrap(),
    );
    let leaf = r.get(regions::LEAF).unwrap();
    let g = a.points(attempts::GX, attempts::GY, attempts::GZ).unwrap();
    let (after, outcome) = (a.get(attempts::REGION_AFTER).unwrap(), a.get(attempts::OUTCOME).unwrap());
    for i in 0..a.rows() {
        let l = after[i] as usize;
        assert!((0..3).all(|k| g[i][k] >= lo[l][k] && g[i][k] <= hi[l][k]), "attempt {i} outside its leaf");
        if outcome[i] != "unfinished" {
            assert!(["reached", "abandoned"].contains(&outcome[i].as_str()));
        }
    }
    assert!(leaf.iter().filter(|l| **l).count() >= 1);
    let task_points: u32 = r.get(regions::TASK_POINTS).unwrap().iter().sum();
    assert_eq!(task_points as usize, goals.rows());
    for f in ["active_regions", "active_progress", "fig07_error_variance"] {
        assert!(dir.path().join(format!("figures/{f}.png")).exists(), "{f}");
        assert!(dir.path().join(format!("figures/{f}.svg")).exists(), "{f}");
    }
    // `babble figures` on the run directory finds the goal-babbling tables where the
    // active learner wrote them.
    let figures = dir.path().join("again");
    let o = babble(&["figures", &dir.path().display().to_string(), "--out", &figures.display().to_string()]);
    assert!(o.ok, "{}", o.stderr);
    assert!(figures.join("active_regions.png").exists() && figures.join("fig05_prototypes_xs.png").exists());
}

#[test]
fn tables_do_not_depend_on_threads_and_replay_from_the_logs() {
    let (one, two, replayed) =
        (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    tiny(one.path(), &["--threads", "1"]);
    tiny(two.path(), &["--threads", "2"]);
    let (a, b) = (table_hashes(one.path()), table_hashes(two.path()));
    assert!(a.keys().any(|k| k.starts_with("active-goal-babbling/")));
    assert_eq!(a, b, "tables differ between 1 and 2 threads");
    // Answered from the first run's logs, without an arm: the same tables.
    let source = format!("replay:{}", one.path().display());
    let report = tiny(replayed.path(), &["--arm", &source]);
    assert_eq!(status(&report, "active-goal-babbling"), "ran");
    let c = table_hashes(replayed.path());
    for (k, v) in &a {
        if !k.starts_with("figures/") {
            assert_eq!(c.get(k), Some(v), "{k} differs when replayed");
        }
    }
}

#[test]
fn bad_settings_are_refused_with_the_key_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    let run = |set: &str| babble(&["run", "pipelines/active.toml", "--out", &out, "--set", set]);
    for (set, key) in [
        ("active-goal-babbling.random_share=1.5", "random_share"),
        ("active-goal-babbling.split_threshold=2", "split_threshold"),
        ("active-goal-babbling.window=1", "window"),
        ("active-goal-babbling.competent_error=-0.1", "competent_error"),
        ("active-goal-babbling.box=[[0.0, 0.0, 0.0], [0.01, 1.0, 1.0]]", "box"),
    ] {
        let o = run(set);
        assert!(!o.ok, "{set} accepted");
        assert!(o.stderr.contains(key) && o.stderr.contains("active-goal-babbling"), "{set}: {}", o.stderr);
    }
    // A box that leaves home out is refused when the stage starts, naming `box`.
    let o = babble(&[
        "run",
        "pipelines/active.toml",
        "--out",
        &out,
        "--only",
        "active-goal-babbling",
        "--set",
        "arm.fresh_per_stage=true",
        "--set",
        "active-goal-babbling.box=[[1.0, 1.0, 1.0], [2.0, 2.0, 2.0]]",
    ]);
    assert!(!o.ok && o.stderr.contains("outside the goal box") && o.stderr.contains("`box`"), "{}", o.stderr);
}

#[test]
fn compare_judges_both_pipelines_on_one_ground_truth() {
    let dir = tempfile::tempdir().unwrap();
    let (paper, active) = (dir.path().join("paper"), dir.path().join("active"));
    run_json("pipelines/paper.toml", &paper, &common::tiny_paper());
    tiny(&active, &[]);
    // Random motor babbling, the standing control: every command one sample.
    let motor = dir.path().join("motor");
    let r = run_json("pipelines/motor-babbling.toml", &motor, &["--set", "motor-babbling.samples=2000"]);
    assert_eq!(common::status(&r, "motor-babbling"), "ran");
    let (ms, _) =
        read_table(&motor.join("motor-babbling/samples.parquet"), &babble_schemas::goal_babbling::SAMPLES).unwrap();
    use babble_schemas::goal_babbling::samples as gs;
    assert_eq!(ms.rows(), 2000);
    assert!(ms.get(gs::PHASE).unwrap().iter().all(|p| p == "motor"));
    assert!(ms.get(gs::COMMANDS).unwrap().iter().all(|c| *c == 1));
    let paper_m = format!("paper={}", paper.display());
    let active_m = format!("active={}", active.display());
    let motor_m = format!("motor={}", motor.display());
    let compare = |out: &Path, threads: &str, methods: &[&str], truth: &[&str]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_babble"))
            .current_dir(common::root())
            .env("RAYON_NUM_THREADS", threads)
            .arg("compare")
            .args(methods)
            .args(["--out", &out.display().to_string(), "--every", "2500", "--quiet"])
            .args(truth)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let small = ["--reaches", "3000"];
    let (a, b, alone) = (dir.path().join("cmp1"), dir.path().join("cmp2"), dir.path().join("alone"));
    let md = compare(&a, "1", &[&paper_m, &active_m, &motor_m], &small);
    compare(&b, "2", &[&paper_m, &active_m, &motor_m], &small);
    assert!(
        md.contains("| paper | 1 |")
            && md.contains("| active | 1 |")
            && md.contains("| motor | 1 |")
            && md.contains("| motor − active | 1 |")
            && md.contains("Target on the whole truth: `paper`")
            && md.contains("| active − paper | 1 |"),
        "{md}"
    );
    for t in ["points", "curves", "sets", "runs"] {
        let f = format!("{t}.parquet");
        assert_eq!(
            babble_schemas::file_hash(&a.join(&f)).unwrap(),
            babble_schemas::file_hash(&b.join(&f)).unwrap(),
            "{f} depends on the threads"
        );
    }
    // No method decides the truth: compared alone, or beside another, on the shipped
    // truth or on one built in place, a method's numbers are the same.
    let rows = |dir: &Path, method: &str| {
        let (runs, _) = read_table(&dir.join("runs.parquet"), &babble_schemas::compare::RUNS).unwrap();
        let (curves, _) = read_table(&dir.join("curves.parquet"), &babble_schemas::compare::CURVES).unwrap();
        use babble_schemas::compare::{curves as c, runs as r};
        let pick = |m: &[String], v: &[f64]| -> Vec<u64> {
            m.iter().zip(v).filter(|(x, _)| *x == method).map(|(_, v)| v.to_bits()).collect()
        };
        let (rm, cm) = (runs.get(r::METHOD).unwrap(), curves.get(c::METHOD).unwrap());
        (
            pick(rm, runs.get(r::FINAL_MEAN_M).unwrap()),
            pick(rm, runs.get(r::FINAL_INTERIOR_MEAN_M).unwrap()),
            pick(cm, curves.get(c::MEAN_M).unwrap()),
        )
    };
    compare(&alone, "2", &[&paper_m], &small);
    assert_eq!(rows(&alone, "paper"), rows(&a, "paper"), "paper's numbers depend on who else is compared");
    let shipped = ["--truth", "datasets/truth-sim-paper"];
    let (with_truth, alone_truth) = (dir.path().join("t1"), dir.path().join("t2"));
    let md = compare(&with_truth, "2", &[&paper_m, &active_m], &shipped);
    compare(&alone_truth, "2", &[&active_m], &shipped);
    assert_eq!(rows(&with_truth, "active"), rows(&alone_truth, "active"));
    assert!(md.contains("datasets/truth-sim-paper"), "{md}");
    // Parts compared apart (other machines, other days) merge into the comparison of
    // all their runs at once, table for table; the report only adds where it came from.
    let (paper_truth, merged) = (dir.path().join("t3"), dir.path().join("merged"));
    compare(&paper_truth, "1", &[&paper_m], &shipped);
    let (pp, ap, mp) =
        (paper_truth.display().to_string(), alone_truth.display().to_string(), merged.display().to_string());
    let merge = |parts: &[&str], out: &str| {
        let mut args = vec!["compare", "--truth", "datasets/truth-sim-paper", "--out", out, "--quiet"];
        args.extend(parts.iter().flat_map(|p| ["--merge", *p]));
        babble(&args)
    };
    let o = merge(&[&pp, &ap], &mp);
    assert!(o.ok && o.stdout.contains("2 runs of 2 parts merged"), "{}", o.stderr);
    for t in ["points", "curves", "sets", "runs"] {
        let f = format!("{t}.parquet");
        let (x, y) = (with_truth.join(&f), merged.join(&f));
        assert_eq!(babble_schemas::file_hash(&x).unwrap(), babble_schemas::file_hash(&y).unwrap(), "merged {f}");
    }
    let report = |d: &Path| {
        let md = std::fs::read_to_string(d.join("compare.md")).unwrap();
        match md.find("Merged from 2 comparisons") {
            Some(i) => format!("{}{}", &md[..i], &md[i + md[i..].find("\n\n").unwrap() + 2..]),
            None => md,
        }
    };
    assert_eq!(report(&merged), report(&with_truth));
    // Refused: a run in two parts, a part judged on a truth built in place, and an --out
    // that is a part.
    let o = merge(&[&pp, &pp], &dir.path().join("m2").display().to_string());
    assert!(!o.ok && o.stderr.contains("run paper/") && o.stderr.contains("is in both"), "{}", o.stderr);
    let o = merge(&[&pp, &dir.path().join("cmp1").display().to_string()], &dir.path().join("m3").display().to_string());
    assert!(!o.ok && o.stderr.contains("built in place"), "{}", o.stderr);
    let o = merge(&[&pp, &ap], &ap);
    assert!(!o.ok && o.stderr.contains("is a part of the merge"), "{}", o.stderr);
    let (truth, provenance) = read_table(&with_truth.join("points.parquet"), &babble_schemas::truth::POINTS).unwrap();
    assert!(truth.rows() > 500);
    assert!(provenance.inputs.contains_key("truth/points"), "{:?}", provenance.inputs);
    assert!(a.join("compare_curves.png").exists() && a.join("compare_curves.svg").exists());
    let (curves, _) = read_table(&a.join("curves.parquet"), &babble_schemas::compare::CURVES).unwrap();
    use babble_schemas::compare::curves as c;
    let (method, samples, commands) =
        (curves.get(c::METHOD).unwrap(), curves.get(c::SAMPLES).unwrap(), curves.get(c::COMMANDS).unwrap());
    // Checkpoints every 2500 samples and the last; the paper's cost starts with its postures.
    assert_eq!(samples.to_vec(), vec![0, 1500, 0, 2500, 5000, 7500, 10_000, 0, 2000]);
    let first = |m: &str| (0..curves.rows()).find(|&i| method[i] == m).map(|i| commands[i]).unwrap();
    assert!(first("paper") >= 300 && first("active") == 0, "{} {}", first("paper"), first("active"));
    let (sets, _) = read_table(&a.join("sets.parquet"), &babble_schemas::compare::SETS).unwrap();
    use babble_schemas::compare::sets as s;
    let set = sets.get(s::SET).unwrap();
    assert_eq!(set.iter().filter(|v| *v == "X_S").count(), 2);
    // The paper's X_S lies inside what the arm reached: it is (nearly) all true positives.
    let precision = sets.get(s::PRECISION).unwrap();
    let xs_paper = (0..sets.rows()).find(|&i| set[i] == "X_S" && sets.get(s::METHOD).unwrap()[i] == "paper").unwrap();
    assert!(precision[xs_paper] > 0.9, "paper X_S precision {}", precision[xs_paper]);
    // polars reads the comparison's and the active learner's tables as they are.
    let script = "import sys, polars as pl, pathlib\n\
                  for d in sys.argv[1:]:\n\
                  \x20   for p in sorted(pathlib.Path(d).glob('*.parquet')):\n\
                  \x20       f = pl.read_parquet(p)\n\
                  \x20       print(p.parent.name, p.stem, f.height, f.width)\n\
                  print('read', pl.read_parquet(sys.argv[1] + '/runs.parquet').height)\n";
    let o = std::process::Command::new(common::peer_python())
        .args(["-c", script, &a.display().to_string(), &active.join("active-goal-babbling").display().to_string()])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{stdout}{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("read 3") && stdout.contains("active-goal-babbling regions"), "{stdout}");
    // A method directory that holds no run is refused by name.
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = babble(&["compare", &format!("x={}", empty.display()), "--out", &a.display().to_string()]);
    assert!(!o.ok && o.stderr.contains("neither a run"), "{}", o.stderr);
}

/// The shipped ground truth is what `babble truth` builds: a shorter exploration is a
/// prefix of the shipped one, so a build of 16 000 reaches must give the shipped
/// truth's points at 16 000 reaches, and lie inside it.
#[test]
fn the_shipped_truth_is_what_babble_truth_builds() {
    use babble_schemas::truth::{CONVERGENCE, POINTS, convergence as c, points as p};
    let dir = tempfile::tempdir().unwrap();
    let shipped = common::root().join("datasets/truth-sim-paper");
    let (conv, provenance) = read_table(&shipped.join("convergence.parquet"), &CONVERGENCE).unwrap();
    let config: serde_json::Value = serde_json::from_str(&provenance.config).unwrap();
    let out = dir.path().join("t");
    let o = babble(&[
        "truth",
        "--preset",
        config["preset"].as_str().unwrap(),
        "--seed",
        &config["seed"].to_string(),
        "--reaches",
        "16000",
        "--out",
        &out.display().to_string(),
        "-q",
    ]);
    assert!(o.ok, "{}", o.stderr);
    let (short, _) = read_table(&out.join("points.parquet"), &POINTS).unwrap();
    let at = conv.get(c::REACHES).unwrap().iter().position(|r| *r == 16000).expect("a row at 16 000 reaches");
    assert_eq!(short.rows() as u64, conv.get(c::POINTS).unwrap()[at], "the shipped truth is not this code's");
    let (full, _) = read_table(&shipped.join("points.parquet"), &POINTS).unwrap();
    let key = |t: &babble_schemas::Table| -> std::collections::BTreeSet<[i64; 3]> {
        t.points(p::X, p::Y, p::Z).unwrap().iter().map(|q| q.map(|v| (v / 0.03).round() as i64)).collect()
    };
    assert!(key(&short).is_subset(&key(&full)));
    // It converged: the last doubling added under 5 % of its points.
    let points = conv.get(c::POINTS).unwrap();
    let n = points.len();
    assert!(n >= 3 && (points[n - 2] - points[n - 3]) * 20 < points[n - 1], "{points:?}");
}
