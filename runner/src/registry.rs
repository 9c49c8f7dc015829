//! Every stage kind the runner knows. Adding a kind: its crate under `stages/`, one
//! dependency line in `runner/Cargo.toml`, one line here.

use babble_stage::StageKind;

pub const KINDS: &[StageKind] = &[
    babble_repeatability::KIND,
    babble_goal_space::KIND,
    babble_goal_babbling::KIND,
    babble_active_goal_babbling::KIND,
    babble_outlier_cut::KIND,
    babble_cma_babbling::KIND,
    babble_gmm_fit::KIND,
    babble_gmm_evaluate::KIND,
    babble_gmm_table::KIND,
    babble_figures::KIND,
    babble_ingest::KIND,
];

pub fn find(name: &str) -> Option<&'static StageKind> {
    KINDS.iter().find(|k| k.name == name)
}

pub fn names() -> Vec<&'static str> {
    KINDS.iter().map(|k| k.name).collect()
}
