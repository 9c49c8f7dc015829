//! Pipeline files (`pipelines/*.toml`): the seed, the arm, and each stage's parameters.

use std::collections::BTreeMap;
use std::path::Path;

use babble_arm::{Arm, ArmError, DropsConnection, Plant, SafetyConfig, open_plant};
use babble_ros::{RosArm, RosConfig};
use babble_stage::Stage;
use serde::{Deserialize, Serialize};

use crate::RunError;
use crate::registry;

/// Which arm live stages talk to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmSpec {
    /// `sim` or `planar`.
    #[serde(default = "default_plant")]
    pub plant: String,
    /// `paper`/`stationary` for sim; the link count for planar.
    #[serde(default = "default_preset")]
    pub preset: String,
    #[serde(default)]
    pub safety: SafetyConfig,
    /// Rehearsal on a simulated arm: the connection drops after this many commands,
    /// so the stop-and-hold path and `babble run --resume` can be practised.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub disconnect_after: Option<u64>,
    /// `[arm.ros]`: master, topics, muscles and observation timing of the ROS 1 arm
    /// (plant `ros`); see babble_ros::RosConfig for every key and its default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ros: Option<RosConfig>,
}

fn default_plant() -> String {
    "sim".into()
}

fn default_preset() -> String {
    "paper".into()
}

impl Default for ArmSpec {
    fn default() -> Self {
        ArmSpec {
            plant: default_plant(),
            preset: default_preset(),
            safety: SafetyConfig::default(),
            disconnect_after: None,
            ros: None,
        }
    }
}

impl ArmSpec {
    /// The configured backend, without the safety layer.
    pub fn open_plant(&self, seed: u64) -> Result<Box<dyn Plant>, ArmError> {
        let plant: Box<dyn Plant> = if self.plant == "ros" {
            Box::new(RosArm::connect(&self.ros.clone().unwrap_or_default())?)
        } else {
            open_plant(&self.plant, &self.preset, seed)?
        };
        Ok(match self.disconnect_after {
            Some(n) => Box::new(DropsConnection::new(plant, n)),
            None => plant,
        })
    }

    /// The configured backend behind the safety layer.
    pub fn open(&self, seed: u64) -> Result<Arm, ArmError> {
        Ok(Arm::new(self.open_plant(seed)?, self.safety.clone()))
    }

    /// Check the configuration without moving (or connecting to) anything.
    pub fn check(&self) -> Result<(), String> {
        if self.plant == "ros" {
            return self.ros.clone().unwrap_or_default().validate();
        }
        if self.ros.is_some() {
            return Err(format!("[arm.ros] is set but the plant is `{}`; set plant = \"ros\"", self.plant));
        }
        if self.disconnect_after.is_some() && !self.is_simulated() {
            return Err("disconnect_after rehearses failures on simulated arms only".into());
        }
        self.open(0).map(|_| ()).map_err(|e| match e {
            ArmError::Unknown { kind: "plant", name, .. } => {
                format!("unknown plant `{name}`; valid: {}, ros", babble_arm::PLANTS.join(", "))
            }
            e => e.to_string(),
        })
    }

    /// Simulated plants can be opened many times, independently.
    pub fn is_simulated(&self) -> bool {
        matches!(self.plant.as_str(), "sim" | "planar")
    }

    pub fn label(&self) -> String {
        format!("{}:{}", self.plant, self.preset)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PipelineFile {
    /// Pipeline seed; every stage's seed is derived from it and the stage's name.
    seed: u64,
    #[serde(default)]
    arm: ArmSpec,
    #[serde(default)]
    stages: BTreeMap<String, toml::Value>,
}

/// A parsed and fully validated pipeline: every stage built from its config.
pub struct Pipeline {
    pub seed: u64,
    pub arm: ArmSpec,
    /// Stages in execution order.
    pub stages: Vec<Box<dyn Stage>>,
    /// SHA-256 of the file as given plus the overrides.
    pub source_hash: String,
}

impl Pipeline {
    pub fn load(path: &Path, sets: &[String]) -> Result<Self, RunError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| RunError::Pipeline(format!("{}: cannot read the pipeline file: {e}", path.display())))?;
        Self::parse(&text, &path.display().to_string(), sets)
    }

    pub fn parse(text: &str, origin: &str, sets: &[String]) -> Result<Self, RunError> {
        let bad = |msg: String| RunError::Pipeline(format!("{origin}: {msg}"));
        let mut file: PipelineFile = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
        for set in sets {
            apply_set(&mut file, set).map_err(bad)?;
        }
        let known: Vec<&str> = registry::KINDS.iter().map(|k| k.name).collect();
        if let Some(name) = file.stages.keys().find(|n| !known.contains(&n.as_str())) {
            return Err(bad(format!("unknown stage `{name}`; valid stages: {}", known.join(", "))));
        }
        // Check the arm now, before any stage moves it.
        file.arm.check().map_err(|e| bad(format!("[arm]: {e}")))?;
        let mut stages = Vec::new();
        for kind in registry::KINDS {
            if let Some(value) = file.stages.get(kind.name) {
                let json = serde_json::to_value(value).map_err(|e| bad(e.to_string()))?;
                stages.push((kind.build)(json).map_err(bad)?);
            }
        }
        if stages.is_empty() {
            return Err(bad(format!(
                "no stages; add a table such as [stages.goal-space] (valid: {})",
                known.join(", ")
            )));
        }
        let mut hashed = text.to_string();
        for s in sets {
            hashed.push('\n');
            hashed.push_str(s);
        }
        Ok(Pipeline {
            seed: file.seed,
            arm: file.arm,
            stages,
            source_hash: babble_schemas::sha256_hex(hashed.as_bytes()),
        })
    }

    pub fn stage_names(&self) -> Vec<&'static str> {
        self.stages.iter().map(|s| s.name()).collect()
    }
}

/// `--set stage.key=value` (or `arm.key=value`, `seed=value`): the value is read as
/// TOML (numbers, booleans, arrays), or taken as a string when it is not TOML.
fn apply_set(file: &mut PipelineFile, set: &str) -> Result<(), String> {
    let (path, raw) = set.split_once('=').ok_or_else(|| format!("--set {set}: expected stage.key=value"))?;
    let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()));
    let parts: Vec<&str> = path.split('.').collect();
    match parts.as_slice() {
        ["seed"] => {
            file.seed = value
                .as_integer()
                .and_then(|v| u64::try_from(v).ok())
                .ok_or("--set seed=: give a non-negative integer")?;
        }
        ["arm", rest @ ..] if !rest.is_empty() => {
            let mut arm = toml::Value::try_from(&file.arm).map_err(|e| e.to_string())?;
            insert(&mut arm, rest, value)?;
            file.arm = arm.try_into().map_err(|e: toml::de::Error| format!("--set {set}: [arm]: {e}"))?;
        }
        [stage, rest @ ..] if !rest.is_empty() => {
            let known: Vec<&str> = registry::KINDS.iter().map(|k| k.name).collect();
            if !known.contains(stage) {
                return Err(format!("--set {set}: unknown stage `{stage}`; valid stages: {}", known.join(", ")));
            }
            let entry = file.stages.entry(stage.to_string()).or_insert_with(|| toml::Value::Table(Default::default()));
            insert(entry, rest, value)?;
        }
        _ => return Err(format!("--set {set}: expected stage.key=value, arm.key=value or seed=value")),
    }
    Ok(())
}

fn insert(target: &mut toml::Value, path: &[&str], value: toml::Value) -> Result<(), String> {
    let table = target.as_table_mut().ok_or("--set: cannot set a key inside a non-table value")?;
    if path.len() == 1 {
        table.insert(path[0].to_string(), value);
        return Ok(());
    }
    let inner = table.entry(path[0].to_string()).or_insert_with(|| toml::Value::Table(Default::default()));
    insert(inner, &path[1..], value)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINI: &str = "seed = 3\n[stages.goal-space]\nn_postures = 100\n";

    #[test]
    fn parses_and_overrides() {
        let p = Pipeline::parse(MINI, "mini", &["goal-space.grid_spacing=0.05".into(), "seed=9".into()]).unwrap();
        assert_eq!(p.seed, 9);
        assert!(p.stages[0].config_json().contains("\"grid_spacing\":0.05"));
        assert_eq!(p.arm, ArmSpec::default());
    }

    #[test]
    fn unknown_stage_and_key_list_the_valid_ones() {
        let e = Pipeline::parse("seed = 1\n[stages.goal-spaces]\n", "x", &[]).err().unwrap().to_string();
        assert!(e.contains("unknown stage `goal-spaces`") && e.contains("goal-space"), "{e}");
        let e = Pipeline::parse(MINI, "x", &["goal-space.n_posture=3".into()]).err().unwrap().to_string();
        assert!(e.contains("unknown field `n_posture`") && e.contains("n_postures"), "{e}");
        let e = Pipeline::parse(MINI, "x", &["nostage.a=1".into()]).err().unwrap().to_string();
        assert!(e.contains("unknown stage `nostage`"), "{e}");
        let e = Pipeline::parse("seed = 1\ncolour = 2\n", "x", &[]).err().unwrap().to_string();
        assert!(e.contains("unknown field `colour`"), "{e}");
        let e = Pipeline::parse(MINI, "x", &["arm.preset=moon".into()]).err().unwrap().to_string();
        assert!(e.contains("valid: paper, stationary"), "{e}");
    }
}
