//! Every stage kind the runner knows, in pipeline order.

use babble_stage::StageKind;

pub const KINDS: &[StageKind] = &[
    babble_goal_space::KIND,
    babble_goal_babbling::KIND,
    babble_outlier_cut::KIND,
    babble_cma_babbling::KIND,
    babble_gmm_fit::FIT_KIND,
    babble_gmm_fit::EVALUATE_KIND,
    babble_figures::KIND,
];
