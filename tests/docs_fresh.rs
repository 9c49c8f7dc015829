//! Issue 45: docs whose numbers cannot go stale. docs/study.md's measured block is
//! written by docs/study/render.py from a study's own report, with the code hash of
//! every stage kind that made its numbers. When a stage's code changes, or the claims
//! in the code are not the block's, this fails and says what to rerun.

use crate::common::root;

const BEGIN: &str = "<!-- study:begin";
const END: &str = "<!-- study:end -->";
const RERUN: &str = "babble study pipelines/paper.toml --seeds 1..20 --out runs/study-20 && \
                     python3 docs/study/render.py runs/study-20";

fn block() -> String {
    let doc = std::fs::read_to_string(root().join("docs/study.md")).unwrap();
    let (Some(b), Some(e)) = (doc.find(BEGIN), doc.find(END)) else {
        panic!("docs/study.md has no generated block ({BEGIN} … {END}): {RERUN}");
    };
    doc[b..e].to_string()
}

#[test]
fn docs_study_was_measured_by_this_code_and_states_these_claims() {
    let block = block();
    let codes = block
        .lines()
        .find_map(|l| l.strip_prefix("- stage code: "))
        .unwrap_or_else(|| panic!("docs/study.md's block names no stage code: {RERUN}"));
    let mut stale = Vec::new();
    let mut kinds = Vec::new();
    for pair in codes.split_whitespace() {
        let (kind, hash) = pair.split_once('=').expect("kind=hash");
        let now = babble_runner::registry::find(kind).unwrap_or_else(|| panic!("no stage kind `{kind}`")).code;
        if !now.starts_with(hash) {
            stale.push(kind);
        }
        kinds.push(kind);
    }
    for kind in
        ["repeatability", "goal-space", "goal-babbling", "outlier-cut", "cma-babbling", "gmm-fit", "gmm-evaluate"]
    {
        assert!(kinds.contains(&kind), "docs/study.md's block has no code of `{kind}`");
    }
    assert!(
        stale.is_empty(),
        "docs/study.md was measured by other code of {stale:?}: its numbers may be stale. Rerun: {RERUN}"
    );
    // Every claim of the code is in the block, as the code states its test, and no other.
    for claim in babble_study::claims::CLAIMS {
        let id = format!("| `{}` |", claim.id);
        let test = claim.test.replace('|', "\\|");
        assert!(
            block.lines().any(|l| l.starts_with(&id) && l.contains(&test)),
            "claim `{}` is not in docs/study.md's block as the code states it: {RERUN}",
            claim.id
        );
    }
    let ids: Vec<&str> = babble_study::claims::CLAIMS.iter().map(|c| c.id).collect();
    for line in block.lines().filter(|l| l.starts_with("| `")) {
        let id = line[3..].split('`').next().unwrap();
        assert!(ids.contains(&id), "docs/study.md's block has a claim `{id}` the code no longer makes: {RERUN}");
    }
}

/// Issue 45's mechanism for every other page: numbers quoted as
/// `<!--r:TABLE/KEY-->value<!--/r-->` (and generated blocks) must read what
/// docs/results/TABLE.tsv holds (`docs/results/update.py check`).
fn results_check(root: &std::path::Path) -> std::process::Output {
    std::process::Command::new("python3")
        .arg(crate::common::root().join("docs/results/update.py"))
        .arg("check")
        .env("BABBLE_DOCS_ROOT", root)
        .output()
        .expect("python3 runs docs/results/update.py")
}

#[test]
fn every_quoted_number_reads_its_results_table() {
    let out = results_check(&root());
    let said = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "a quoted number is not its table's:\n{said}");
    let quoted: usize = said.split_whitespace().next().and_then(|n| n.parse().ok()).unwrap_or(0);
    assert!(quoted >= 40, "only {quoted} quoted numbers found: {said}");
    for page in ["README.md", "docs/fidelity.md"] {
        let text = std::fs::read_to_string(root().join(page)).unwrap();
        assert!(text.contains("<!--r:"), "{page} quotes no measured number through docs/results");
    }
}

#[test]
fn a_wrong_quoted_number_fails_the_check() {
    let tmp = tempfile::tempdir().unwrap();
    let results = tmp.path().join("docs/results");
    std::fs::create_dir_all(&results).unwrap();
    for table in ["study-paper.tsv", "run-paper.tsv", "fidelity.tsv"] {
        std::fs::copy(root().join("docs/results").join(table), results.join(table)).unwrap();
    }
    let page = tmp.path().join("README.md");
    std::fs::write(&page, "D is <!--r:study-paper/d-->9.99<!--/r--> cm.\n").unwrap();
    let out = results_check(tmp.path());
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(!out.status.success() && said.contains("study-paper/d reads `9.99`"), "{said}");
    std::fs::write(&page, "<!--r:study-paper/no_such_number-->1<!--/r-->\n").unwrap();
    let said = String::from_utf8_lossy(&results_check(tmp.path()).stdout).to_string();
    assert!(said.contains("does not have"), "{said}");
}

/// The paper pipeline's results tables (one run, 20 seeds) are as strict as
/// docs/study.md: measured by the stages' current code, or rerun (seconds, minutes).
#[test]
fn the_paper_results_tables_were_measured_by_this_code() {
    for table in ["study-paper", "run-paper"] {
        let path = root().join(format!("docs/results/{table}.json"));
        let meta: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let codes = meta["stage_code"].as_object().expect("stage_code");
        assert!(codes.contains_key("goal-babbling") && codes.contains_key("cma-babbling"), "{table}: {codes:?}");
        let stale: Vec<&String> = codes
            .iter()
            .filter(|(kind, hash)| {
                let now = babble_runner::registry::find(kind).unwrap_or_else(|| panic!("no stage kind `{kind}`")).code;
                !now.starts_with(hash.as_str().unwrap())
            })
            .map(|(k, _)| k)
            .collect();
        assert!(
            stale.is_empty(),
            "docs/results/{table}.tsv was measured by other code of {stale:?}: rerun docs/results/update.sh {table}"
        );
    }
}

/// The benchmarks' and the suite's figures reach the pages the same way: a benchmark's
/// JSON lines (benches/results.rs) and a tests/run log become tables whose blocks
/// render, and a record of a kind the script does not know is refused by name.
#[test]
fn benchmark_records_and_suite_logs_become_results_tables() {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(tmp.path().join("docs/results")).unwrap();
    let measure = |args: &[&str]| {
        std::process::Command::new("python3")
            .arg(root().join("docs/results/update.py"))
            .arg("measure")
            .args(args)
            .env("BABBLE_DOCS_ROOT", tmp.path())
            .current_dir(tmp.path())
            .output()
            .unwrap()
    };
    let records = tmp.path().join("bench.jsonl");
    let adapter = |mean: f64| {
        format!(
            r#"{{"bench":"ros_adapter","fields":{{"commands":400,"mean_ms":{mean},"p50_ms":2.0,"p90_ms":2.05,"p99_ms":2.1,"max_ms":4.7}}}}"#
        )
    };
    // A rerun of one benchmark replaces its earlier figures, and names its own sitting.
    let sitting =
        |commit: &str| format!(r#"{{"bench":"sitting","fields":{{"commit":"{commit}","date":"2026-12-24"}}}}"#);
    std::fs::write(&records, format!("{}\n{}\n{}\n{}\n", sitting("aaa"), adapter(3.0), sitting("bbb"), adapter(2.014)))
        .unwrap();
    let out = measure(&["bench", records.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = std::fs::read_to_string(tmp.path().join("docs/results/bench.tsv")).unwrap();
    assert!(table.contains("adapter.mean_ms\t2.01\t") && table.contains("adapter.period_pct\t1.0\t"), "{table}");
    assert!(table.contains("sitting.ros_adapter\tbbb, 2026-12-24\t"), "{table}");

    std::fs::write(&records, r#"{"bench":"no_such_bench","fields":{}}"#).unwrap();
    let out = measure(&["bench", records.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && said.contains("no_such_bench"), "{said}");

    let log = tmp.path().join("ci.log");
    std::fs::write(
        &log,
        "all checks passed\n\nstep times (wall, s):\n   300  tests: build\n    90  lints\n   390  in all\n",
    )
    .unwrap();
    let out = measure(&["suite", log.to_str().unwrap(), "abc1234", "a note"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::write(tmp.path().join("README.md"), "<!--r:suite/steps:begin-->\n<!--r:end-->\n").unwrap();
    let out = std::process::Command::new("python3")
        .arg(root().join("docs/results/update.py"))
        .arg("docs")
        .env("BABBLE_DOCS_ROOT", tmp.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let page = std::fs::read_to_string(tmp.path().join("README.md")).unwrap();
    assert!(page.contains("| tests: build | 300 |") && page.contains("**390 (6.5 min), passed**"), "{page}");
    std::fs::write(&log, "no step times here\n").unwrap();
    let said = String::from_utf8_lossy(&measure(&["suite", log.to_str().unwrap(), "abc1234", ""]).stderr).to_string();
    assert!(said.contains("step times"), "{said}");
}
