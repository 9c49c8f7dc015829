//! Where a table came from, carried in its Parquet key-value metadata.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The babble version every table records; a different version is a cache miss.
pub const BABBLE_VERSION: &str = env!("CARGO_PKG_VERSION");

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// Table kind (the contract's name).
    pub table: String,
    /// The stage instance that wrote it (its name in the pipeline, also its directory).
    pub stage: String,
    /// The kind whose contract the table follows (`gmm-fit` for an instance `gmm-fit-b`
    /// of kind `gmm-fit`; `goal-babbling` for the model `active-goal-babbling` writes).
    pub kind: String,
    /// The instance's stage kind when it is not `kind` (a kind writing another kind's
    /// contract); None when the kind writes its own contract.
    pub writer: Option<String>,
    /// The stage's configuration as canonical JSON (keys sorted, no whitespace).
    pub config: String,
    /// SHA-256 of `config`.
    pub config_hash: String,
    /// `stage/table` → SHA-256 of every input table file the stage read.
    pub inputs: BTreeMap<String, String>,
    /// The stage's derived seed.
    pub seed: u64,
    pub version: String,
    /// Muscles per posture (0 when the table has no posture column).
    pub n_muscles: usize,
    /// The arm a live stage talked to (`sim:paper`, …), empty for offline stages.
    pub arm: String,
    /// The unit and range of the command columns (`babble.commands`, written only when
    /// they are not the PAM arm's MPa in [0, 0.4]).
    pub commands: crate::Commands,
}

pub const KEYS: [&str; 10] = [
    "babble.table",
    "babble.stage",
    "babble.config",
    "babble.config_hash",
    "babble.inputs",
    "babble.seed",
    "babble.version",
    "babble.n_muscles",
    "babble.arm",
    "babble.kind",
];

/// Written only when a stage kind writes another kind's contract, so every table of a
/// kind's own contracts keeps the bytes it had before kinds could share contracts.
pub const WRITER_KEY: &str = "babble.writer";

/// Canonical JSON of any serialisable config: serde_json's map is ordered by key,
/// so the same config always gives the same bytes, whatever field order it was written in.
pub fn canonical_json<T: Serialize>(value: &T) -> String {
    let v = serde_json::to_value(value).expect("configs are plain data");
    serde_json::to_string(&v).expect("a JSON value serialises")
}

pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    digest.iter().map(|b| format!("{b:02x}")).collect()
}

/// What every table one run of a stage instance (or of a command such as `babble gmm`)
/// writes has in common: the one place provenance is put together.
#[derive(Debug, Clone, PartialEq)]
pub struct Origin {
    /// The instance (or command) that writes.
    pub stage: String,
    /// Its stage kind (`babble gmm` writes as `gmm-table`). A table's `babble.kind` is its
    /// contract's kind; this becomes `babble.writer` where the two differ.
    pub kind: String,
    /// Any serialisable configuration; stored as canonical JSON.
    pub config: String,
    /// `instance/table` (or a file path) → SHA-256 of every input read.
    pub inputs: BTreeMap<String, String>,
    pub seed: u64,
    /// The arm a live stage talked to; empty for offline work.
    pub arm: String,
}

impl Origin {
    pub fn new<C: Serialize>(stage: &str, kind: &str, config: &C) -> Self {
        Origin {
            stage: stage.into(),
            kind: kind.into(),
            config: canonical_json(config),
            inputs: BTreeMap::new(),
            seed: 0,
            arm: String::new(),
        }
    }

    pub fn config_hash(&self) -> String {
        sha256_hex(self.config.as_bytes())
    }

    /// The provenance of `table`, one of this origin's outputs.
    pub fn provenance(&self, table: &crate::Table) -> Provenance {
        Provenance {
            table: table.schema.name.into(),
            stage: self.stage.clone(),
            kind: table.schema.kind.into(),
            writer: (self.kind != table.schema.kind).then(|| self.kind.clone()),
            config: self.config.clone(),
            config_hash: self.config_hash(),
            inputs: self.inputs.clone(),
            seed: self.seed,
            version: BABBLE_VERSION.into(),
            n_muscles: table.width,
            arm: self.arm.clone(),
            commands: table.commands().clone(),
        }
    }

    /// Write `table` atomically to `dir/<table>.parquet` with this origin's provenance;
    /// returns the file's SHA-256.
    pub fn write(&self, dir: &std::path::Path, table: &crate::Table) -> Result<String, crate::SchemaError> {
        crate::write_table(&dir.join(table.schema.file_name()), table, &self.provenance(table))
    }
}

impl Provenance {
    pub fn to_pairs(&self) -> Vec<(String, String)> {
        let mut pairs = vec![
            (KEYS[0].into(), self.table.clone()),
            (KEYS[1].into(), self.stage.clone()),
            (KEYS[2].into(), self.config.clone()),
            (KEYS[3].into(), self.config_hash.clone()),
            (KEYS[4].into(), serde_json::to_string(&self.inputs).expect("map of strings")),
            (KEYS[5].into(), self.seed.to_string()),
            (KEYS[6].into(), self.version.clone()),
            (KEYS[7].into(), self.n_muscles.to_string()),
            (KEYS[8].into(), self.arm.clone()),
            (KEYS[9].into(), self.kind.clone()),
        ];
        if let Some(writer) = &self.writer {
            pairs.push((WRITER_KEY.into(), writer.clone()));
        }
        if !self.commands.is_pam() {
            pairs.push((crate::COMMANDS_KEY.into(), serde_json::to_string(&self.commands).expect("plain data")));
        }
        pairs
    }

    /// Parse from metadata pairs; `Err((key, message))` names the bad key.
    pub fn from_pairs(pairs: &BTreeMap<String, String>) -> Result<Self, (&'static str, String)> {
        let get = |k: &'static str| pairs.get(k).cloned().ok_or((k, "missing".to_string()));
        let stage = get(KEYS[1])?;
        Ok(Provenance {
            table: get(KEYS[0])?,
            // Tables written before stage instances existed: the stage was its own kind.
            kind: pairs.get(KEYS[9]).cloned().unwrap_or_else(|| stage.clone()),
            writer: pairs.get(WRITER_KEY).cloned(),
            stage,
            config: get(KEYS[2])?,
            config_hash: get(KEYS[3])?,
            inputs: serde_json::from_str(&get(KEYS[4])?).map_err(|e| (KEYS[4], e.to_string()))?,
            seed: get(KEYS[5])?.parse().map_err(|e: std::num::ParseIntError| (KEYS[5], e.to_string()))?,
            version: get(KEYS[6])?,
            n_muscles: get(KEYS[7])?.parse().map_err(|e: std::num::ParseIntError| (KEYS[7], e.to_string()))?,
            arm: get(KEYS[8])?,
            commands: match pairs.get(crate::COMMANDS_KEY) {
                None => crate::Commands::pam(),
                Some(json) => serde_json::from_str::<crate::Commands>(json)
                    .ok()
                    .filter(crate::Commands::valid)
                    .ok_or((crate::COMMANDS_KEY, format!("{json}: not a unit and an increasing range")))?,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_json_sorts_keys() {
        #[derive(Serialize)]
        struct A {
            z: u32,
            a: f64,
        }
        assert_eq!(canonical_json(&A { z: 1, a: 0.5 }), r#"{"a":0.5,"z":1}"#);
    }

    #[test]
    fn pairs_round_trip() {
        let p = Provenance {
            table: "goals".into(),
            stage: "goal-space".into(),
            kind: "goal-space".into(),
            writer: None,
            config: "{}".into(),
            config_hash: sha256_hex(b"{}"),
            inputs: BTreeMap::from([("a/b".to_string(), "00".to_string())]),
            seed: 42,
            version: BABBLE_VERSION.into(),
            n_muscles: 24,
            arm: "sim:paper".into(),
            commands: crate::Commands::pam(),
        };
        let map: BTreeMap<String, String> = p.to_pairs().into_iter().collect();
        assert_eq!(Provenance::from_pairs(&map).unwrap(), p);
    }
}
