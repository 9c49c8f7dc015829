//! `RUN/manifest.json`: what one `babble run` did, stage by stage (also what
//! `babble run --json` prints).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageOutcome {
    /// The instance.
    pub stage: String,
    pub kind: String,
    /// `ran`, `cached` (stored result matched), or `kept` (stored result used because of --from/--only).
    pub status: String,
    pub key: String,
    pub outputs: BTreeMap<String, String>,
    pub summary: serde_json::Value,
    pub wall_seconds: f64,
    /// What the runner noticed: logs recovered from torn files, resumed prefixes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunReport {
    pub version: String,
    pub seed: u64,
    pub pipeline_hash: String,
    pub out: String,
    pub arm: String,
    pub stages: Vec<StageOutcome>,
    /// Results that are not a learned model, in words (`babble_figures::verdict`,
    /// from the stages' summaries); none when no rule is met.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<String>,
}
