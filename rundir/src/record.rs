//! A stage's record, `RUN/<instance>/stage.json`: what it read, wrote and reported,
//! sealed (see [`crate::records`]).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::input::InputRef;

/// What a finished stage left behind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageRecord {
    /// The instance.
    pub stage: String,
    /// Its stage kind.
    #[serde(default)]
    pub kind: String,
    /// The hash of the kind's code when it ran (see babble-codehash).
    #[serde(default)]
    pub code: String,
    /// Cache key: hash of (kind, config, input hashes, seed, version, code, arm if live).
    pub key: String,
    pub config: serde_json::Value,
    pub seed: u64,
    pub version: String,
    pub arm: String,
    /// Input key ([`InputRef`]: `instance/table`, `file:PATH`, `arm:INSTANCE`) → SHA-256.
    pub inputs: BTreeMap<String, String>,
    /// Table name → SHA-256 of its file.
    pub outputs: BTreeMap<String, String>,
    /// SHA-256 of `arm_state.json`, the simulated arm's state when the stage ended
    /// (what the next live stage continues from); None when the arm keeps its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm_state: Option<String>,
    pub summary: serde_json::Value,
    pub wall_seconds: f64,
}

impl StageRecord {
    /// Its inputs, typed, with their hashes (a key of no known shape is left out).
    pub fn input_refs(&self) -> impl Iterator<Item = (InputRef, &String)> {
        self.inputs.iter().filter_map(|(k, h)| Some((InputRef::parse(k)?, h)))
    }
}
