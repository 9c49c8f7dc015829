//! The arm a pipeline's live stages drive, as a resource declared once in `[arm]`:
//! which plant, which preset (or the twin a `calibrate` instance writes), its safety
//! limits and its ROS settings; checked when the pipeline loads, before anything moves.
//! A twin (`preset = "stage:NAME"`) is this resource's one input: the table
//! [`ArmSpec::RESOURCE`] of instance NAME, bound and hashed like any stage input.

use std::path::Path;

use babble_arm::{Arm, ArmError, DropsConnection, Plant, SafetyConfig, SimArm, SimParams};
use babble_mujoco::{MujocoArm, MujocoConfig};
use babble_ros::{RosArm, RosConfig};
use babble_schemas::{Table, TableSchema};
use serde::{Deserialize, Serialize};
/// Which arm live stages talk to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmSpec {
    /// `sim`, `planar`, `spatial` (a rehearsal arm that is not the paper's), `mujoco`
    /// (a MuJoCo model, `[arm.mujoco]`) or `ros`.
    #[serde(default = "default_plant")]
    pub plant: String,
    /// `paper`, `stationary`, `paper-robot`, `file:PATH` (a preset file) or `stage:NAME`
    /// (the twin instance NAME of kind `calibrate` writes) for sim; the link count for planar;
    /// for mujoco, the arm's name, which defaults to the model's (`myofinger_v0` for
    /// `myo-sim:legacy/finger/myofinger_v0.xml`): a MuJoCo arm is never the paper's.
    #[serde(default = "default_preset")]
    pub preset: String,
    /// The safety layer's limits; `max_step` not given is half the arm's range
    /// (filled when the pipeline loads, once the arm is known).
    #[serde(default = "unset_safety")]
    pub safety: SafetyConfig,
    /// Rehearsal on a simulated arm: the connection drops after this many commands,
    /// so the stop-and-hold path and `babble run --resume` can be practised.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub disconnect_after: Option<u64>,
    /// `[arm.ros]`: master, topics, muscles and observation timing of the ROS 1 arm
    /// (plant `ros`); see babble_ros::RosConfig for every key and its default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ros: Option<RosConfig>,
    /// `[arm.mujoco]`: the model, its commanded actuators, marker, base frame and settle
    /// rule (plant `mujoco`); see babble_mujoco::MujocoConfig.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mujoco: Option<MujocoConfig>,
    /// Open a fresh simulated arm (robot time 0, new creep phases and noise) for every
    /// live stage instead of continuing one arm through the experiment. A deviation
    /// from the robot, kept to measure what the continuity changes.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub fresh_per_stage: bool,
    /// SHA-256 of a preset file's bytes (`preset = "file:PATH"`), filled when the
    /// pipeline loads and never written by hand: it keys the live stages (an edited
    /// preset reruns them) and travels in their recordings' `arm_spec`, so a replay
    /// needs the recording only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset_sha256: Option<String>,
    /// The twin's parameters (`preset = "stage:NAME"`), read from NAME's `calibrate/twin`
    /// table when a live stage runs (its hash in [`Self::preset_sha256`]) and never
    /// written by hand: a recording carries the arm it was made on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twin: Option<SimParams>,
    /// `[arm.measured]`: the arm's scale as `babble arm scale` measured it on this arm;
    /// its workspace sets the stages' default lengths (docs/fidelity.md, "Lengths on
    /// another arm").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measured: Option<crate::measured::Measured>,
}

/// The plant of a MuJoCo model, described in `[arm.mujoco]`.
pub const MUJOCO_PLANT: &str = "mujoco";

const MUJOCO_UNDESCRIBED: &str =
    "plant = \"mujoco\" needs [arm.mujoco] with at least `model` (an MJCF file) and `marker` (the hand's site)";

/// A MuJoCo model's name: a built-in model's own, or its file's stem.
fn model_name(model: &str) -> String {
    let path = Path::new(model.strip_prefix(babble_mujoco::MYO_SIM).unwrap_or(model));
    match path.file_stem().and_then(|s| s.to_str()) {
        Some(stem) if !stem.is_empty() => stem.to_string(),
        _ => model.to_string(),
    }
}

/// What marks a preset as the twin a pipeline's `calibrate` instance writes.
pub const STAGE_PRESET: &str = "stage:";

/// The paper's arm: a simulated arm's preset, and what a ROS arm declares itself when
/// it is the paper's robot (24 PAMs, Table I; the ledger's "the arm" agrees only then).
pub const PAPER_PRESET: &str = "paper";

fn unset_safety() -> SafetyConfig {
    SafetyConfig { max_step: f64::NAN, ..SafetyConfig::default() }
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
            mujoco: None,
            fresh_per_stage: false,
            preset_sha256: None,
            twin: None,
            measured: None,
        }
    }
}

impl ArmSpec {
    /// The configured backend, without the safety layer.
    pub fn open_plant(&self, seed: u64) -> Result<Box<dyn Plant>, ArmError> {
        self.open_plant_at(seed, None)
    }

    /// The configured backend continuing from `state` (a simulator's saved state).
    pub fn open_plant_at(&self, seed: u64, state: Option<&str>) -> Result<Box<dyn Plant>, ArmError> {
        self.open_stage_plant("", seed, state)
    }

    /// [`Self::open_plant_at`] for `stage` (a ROS arm names it in the events it publishes).
    pub fn open_stage_plant(&self, stage: &str, seed: u64, state: Option<&str>) -> Result<Box<dyn Plant>, ArmError> {
        let plant: Box<dyn Plant> = if self.plant == "ros" {
            Box::new(RosArm::connect(&self.ros.clone().unwrap_or_default())?.for_stage(stage))
        } else if self.plant == MUJOCO_PLANT {
            let config = self.mujoco.as_ref().ok_or_else(|| ArmError::Preset(MUJOCO_UNDESCRIBED.into()))?;
            let name = self.arm_name();
            match state {
                Some(state) => Box::new(MujocoArm::restore(&name, config, state)?),
                None => Box::new(MujocoArm::new(&name, config, seed).map_err(|e| ArmError::Preset(e.to_string()))?),
            }
        } else if self.twin_source().is_some() {
            let params = self.twin.clone().ok_or_else(|| {
                ArmError::Preset(format!(
                    "preset `{}`: the twin's parameters come from that instance's table when a live stage runs, \
                     and this arm was opened without them (a bug in the runner)",
                    self.preset
                ))
            })?;
            match state {
                Some(state) => Box::new(SimArm::restore(&self.preset, params, state)?),
                None => Box::new(SimArm::new(&self.preset, params, seed)),
            }
        } else {
            babble_arm::open_plant_at(&self.plant, &self.preset, seed, state)?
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

    /// Settle what depends on the arm once `facts` are known: an unset step bound
    /// becomes half the arm's range ([`SafetyConfig::on_arm`]).
    pub fn settle_on(&mut self, facts: &babble_stage::ArmFacts) {
        self.safety = self.safety.on_arm(facts.command_scale());
    }

    /// Hash a preset file into [`Self::preset_sha256`]; a hand-written hash is refused.
    /// A measured scale given as a file is read into the section.
    pub fn resolve_preset(&mut self) -> Result<(), ArmSettingError> {
        if let Some(m) = &self.measured {
            self.measured = Some(crate::measured::Measured::Inline(m.resolve().map_err(ArmSettingError::Measured)?));
        }
        if self.preset_sha256.take().is_some() {
            return Err(ArmSettingError::HashGiven);
        }
        if self.twin.take().is_some() {
            return Err(ArmSettingError::TwinGiven);
        }
        if self.plant == "ros" {
            let paper = self.preset == PAPER_PRESET;
            let ros = match self.ros.take() {
                Some(ros) => ros,
                None if paper => RosConfig::default(),
                None => return Err(ArmSettingError::RosUndescribed { preset: self.preset.clone() }),
            };
            self.ros = Some(ros.described(paper, &self.preset)?);
        }
        if let Some(mujoco) = &mut self.mujoco {
            if mujoco.model_sha256.take().is_some() {
                return Err(ArmSettingError::ModelHashGiven);
            }
            let hash = match babble_mujoco::builtin(&mujoco.model) {
                Some(xml) => babble_schemas::sha256_hex(xml.as_bytes()),
                None => {
                    let path = babble_mujoco::model_path(&mujoco.model).map_err(ArmSettingError::Mujoco)?;
                    babble_schemas::file_hash(&path)
                        .map_err(|source| ArmSettingError::PresetFile { preset: mujoco.model.clone(), source })?
                }
            };
            mujoco.model_sha256 = Some(hash);
            if self.preset == PAPER_PRESET {
                self.preset = model_name(&mujoco.model);
            }
        }
        if let Some(path) = self.preset.strip_prefix(babble_arm::sim::preset_file::PREFIX) {
            let hash = babble_schemas::file_hash(Path::new(path))
                .map_err(|source| ArmSettingError::PresetFile { preset: self.preset.clone(), source })?;
            self.preset_sha256 = Some(hash);
        }
        Ok(())
    }

    /// Check the configuration without moving (or connecting to) anything; returns what
    /// the stages' arm-dependent defaults derive from: the arm's number of muscles
    /// (also what a stage's memory footprint scales with) and its reach.
    pub fn check(&self) -> Result<babble_stage::ArmFacts, ArmSettingError> {
        let facts = self.facts()?;
        self.safety.on_arm(facts.command_scale()).validate_on(facts.command_scale())?;
        Ok(facts)
    }

    /// [`Self::check`] but for the safety layer, which is checked against what this finds.
    fn facts(&self) -> Result<babble_stage::ArmFacts, ArmSettingError> {
        let measured = self.measured.as_ref().map(|m| m.resolve()).transpose().map_err(ArmSettingError::Measured)?;
        if let Some(m) = &measured {
            m.validate().map_err(ArmSettingError::Measured)?;
        }
        let mut facts = self.stated_facts()?;
        facts.workspace_m3 = measured.map(|m| m.workspace_m3);
        Ok(facts)
    }

    /// What the arm states of itself (its muscles, range, unit and reach).
    fn stated_facts(&self) -> Result<babble_stage::ArmFacts, ArmSettingError> {
        let pam = [babble_arm::PRESSURE_MIN, babble_arm::PRESSURE_MAX];
        if self.plant == "ros" {
            let ros = self.ros.clone().unwrap_or_default();
            ros.validate()?;
            return Ok(babble_stage::ArmFacts {
                muscles: ros.muscles.len(),
                reach_m: ros.reach.map(|r| r.radius),
                range: ros.range,
                unit: ros.unit.clone(),
                workspace_m3: None,
                pam_model: None,
            });
        }
        if self.ros.is_some() {
            return Err(ArmSettingError::RosWithoutPlant { plant: self.plant.clone() });
        }
        match (&self.mujoco, self.plant == MUJOCO_PLANT) {
            (Some(_), false) => return Err(ArmSettingError::MujocoWithoutPlant { plant: self.plant.clone() }),
            (None, true) => {
                return Err(ArmSettingError::Mujoco(babble_mujoco::MujocoError::Setting {
                    key: "model",
                    value: "(none)".into(),
                    expected: MUJOCO_UNDESCRIBED.into(),
                }));
            }
            _ => {}
        }
        if self.disconnect_after.is_some() && !self.is_simulated() {
            return Err(ArmSettingError::DisconnectNotSimulated);
        }
        if let Some(name) = self.twin_source() {
            // The twin is the simulated arm with fitted parameters: its body, and its
            // muscles, are the `sim` plant's; its parameters are checked when read.
            if self.plant != "sim" {
                return Err(ArmSettingError::TwinNotSim { name: name.into(), plant: self.plant.clone() });
            }
            return Ok(babble_stage::ArmFacts {
                muscles: babble_arm::sim::N_MUSCLES,
                reach_m: Some(babble_arm::sim::preset::paper_reach().radius),
                range: pam,
                unit: babble_arm::MPA.into(),
                workspace_m3: None,
                pam_model: None,
            });
        }
        self.open_plant(0)
            .map(|plant| babble_stage::ArmFacts {
                muscles: plant.info().n_muscles(),
                reach_m: plant.info().reach.map(|r| r.radius),
                range: plant.info().pressure_range,
                unit: plant.info().unit.clone(),
                workspace_m3: None,
                pam_model: (self.plant == "sim").then(|| self.preset.clone()),
            })
            .map_err(|e| match e {
                ArmError::Unknown { kind: "plant", name, .. } => ArmSettingError::UnknownPlant { name },
                e => ArmSettingError::Arm(e),
            })
    }

    /// The instance whose twin the live stages run on (`preset = "stage:NAME"`).
    pub fn twin_source(&self) -> Option<&str> {
        self.preset.strip_prefix(STAGE_PRESET)
    }

    /// Simulated plants can be opened many times, independently.
    pub fn is_simulated(&self) -> bool {
        matches!(self.plant.as_str(), "sim" | "planar" | "spatial" | MUJOCO_PLANT)
    }

    /// The name the arm reports itself by (`ArmInfo::name`) for a plant configured here
    /// rather than by preset: `mujoco:PRESET`.
    fn arm_name(&self) -> String {
        format!("{}:{}", self.plant, self.preset)
    }

    /// `plant:preset`, and a preset file's hash prefix (`@1a2b3c4d`): two runs on
    /// differently edited files of one path are on different arms.
    pub fn label(&self) -> String {
        let model = self.mujoco.as_ref().and_then(|m| m.model_sha256.as_ref());
        match model.or(self.preset_sha256.as_ref()) {
            Some(hash) => format!("{}:{}@{}", self.plant, self.preset, &hash[..8.min(hash.len())]),
            None => format!("{}:{}", self.plant, self.preset),
        }
    }

    /// Whether live stages continue one simulated arm from stage to stage (the `sim`
    /// plant): each starts from the state its predecessor's arm stopped in, as one robot
    /// runs the whole experiment. A real arm carries its state by itself.
    pub fn continues(&self) -> bool {
        matches!(self.plant.as_str(), "sim" | MUJOCO_PLANT) && !self.fresh_per_stage
    }
}

impl ArmSpec {
    /// The table contract a twin preset is read from (`preset = "stage:NAME"`: NAME's).
    pub const RESOURCE: &'static TableSchema = &babble_schemas::calibrate::TWIN;

    /// This arm on the twin `table` defines (read from `origin`, whose bytes hash to
    /// `hash`): the twin's parameters, checked as a preset file's, and its hash, which
    /// keys the live stages like a preset file's.
    pub fn with_resource(
        &self,
        table: &Table,
        origin: &str,
        hash: &str,
    ) -> Result<ArmSpec, babble_calibrate::TwinError> {
        let params = babble_calibrate::twin::params(table, origin)?;
        let mut spec = self.clone();
        spec.preset_sha256 = Some(hash.to_string());
        spec.twin = Some(params);
        Ok(spec)
    }
}

/// An `[arm]` setting refused when the pipeline loads, before anything moves.
#[derive(Debug, thiserror::Error)]
pub enum ArmSettingError {
    #[error("`preset_sha256` is set by babble when it reads a preset file; remove it")]
    HashGiven,
    #[error("`twin` is set by babble from a calibrate stage's table (preset = \"{STAGE_PRESET}NAME\"); remove it")]
    TwinGiven,
    #[error("preset `{preset}`: cannot read the preset file: {source}")]
    PresetFile { preset: String, source: babble_schemas::SchemaError },
    #[error(transparent)]
    Safety(#[from] babble_arm::ParamError),
    #[error(transparent)]
    Ros(#[from] babble_ros::RosConfigError),
    #[error(
        "plant = \"ros\" with preset = \"{preset}\" and no [arm.ros]: an arm other than the paper's robot \
         (preset = \"paper\") declares its muscles and home there"
    )]
    RosUndescribed { preset: String },
    #[error("[arm.ros] is set but the plant is `{plant}`; set plant = \"ros\"")]
    RosWithoutPlant { plant: String },
    #[error("[arm.mujoco] is set but the plant is `{plant}`; set plant = \"mujoco\"")]
    MujocoWithoutPlant { plant: String },
    #[error("`model_sha256` is set by babble when it reads the model file; remove it from [arm.mujoco]")]
    ModelHashGiven,
    #[error(transparent)]
    Mujoco(babble_mujoco::MujocoError),
    #[error("[arm.measured]: {0}")]
    Measured(crate::measured::MeasuredError),
    #[error("disconnect_after rehearses failures on simulated arms only")]
    DisconnectNotSimulated,
    #[error("preset `{STAGE_PRESET}{name}` is a twin of the simulated arm; set plant = \"sim\" (it is `{plant}`)")]
    TwinNotSim { name: String, plant: String },
    #[error("unknown plant `{name}`; valid: {}, {MUJOCO_PLANT}, ros", babble_arm::PLANTS.join(", "))]
    UnknownPlant { name: String },
    #[error(transparent)]
    Arm(ArmError),
}
