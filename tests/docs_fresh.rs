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
