//! [`MujocoArm`]: a MuJoCo model behind babble's plant boundary.
//!
//! A command sets the controls of the commanded actuators (the rest hold
//! [`MujocoConfig::hold`]); the physics runs in simulated time until the hand is still
//! ([`crate::Settle`]); the observation is the marker site in the base body's frame,
//! with the camera's seeded noise. Deterministic: the same seed and commands give the
//! same bits, on any thread, and [`Plant::save_state`] continues it exactly.

use std::path::{Path, PathBuf};

use babble_arm::{ArmError, ArmInfo, MuscleInfo, Observation, Plant, Reach};
use serde::{Deserialize, Serialize};

use crate::MujocoError;
use crate::config::{MYO_SIM, MujocoConfig, integrator_code, matches};
use crate::model::{JointKind, Object, Sim};

pub struct MujocoArm {
    info: ArmInfo,
    config: MujocoConfig,
    sim: Sim,
    /// Actuator ids, in command order.
    commanded: Vec<usize>,
    marker: usize,
    base: usize,
    /// Physics step in whole nanoseconds: robot time is counted in steps.
    step_ns: u64,
    t_ns: u64,
    /// The last command applied; None before the first.
    last_command: Option<Vec<f64>>,
    /// The marker without noise, in the base frame, as of the last observation.
    hand: Option<[f64; 3]>,
    noise: babble_seeds::StreamRng,
    frames: babble_seeds::StreamRng,
    stats: SettleStats,
}

/// How the holds went: commands that reached `settle.max_s` before the hand was still
/// are observed as they stand, and counted here.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SettleStats {
    pub commands: u64,
    pub unsettled: u64,
    /// Physics steps run for commands (the home posture's excluded).
    pub steps: u64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SavedState {
    model_sha256: Option<String>,
    t_ns: u64,
    physics: Vec<f64>,
    last_command: Option<Vec<f64>>,
    hand: Option<[f64; 3]>,
    noise: (String, u64, String),
    frames: (String, u64, String),
    stats: SettleStats,
}

impl MujocoArm {
    /// Open `config`'s model as the arm `name` (e.g. `mujoco:myoarm`), settled at its
    /// home posture; `seed` keys the camera's noise.
    pub fn new(name: &str, config: &MujocoConfig, seed: u64) -> Result<Self, MujocoError> {
        config.validate()?;
        let (mut sim, path) = match builtin(&config.model) {
            Some(xml) => (Sim::load_text(&format!("{}.xml", config.model), xml)?, PathBuf::from(&config.model)),
            None => {
                let path = model_path(&config.model)?;
                (Sim::load(&path)?, path)
            }
        };
        if let Some(dt) = config.timestep {
            sim.set_timestep(dt);
        }
        if let Some(name) = &config.integrator {
            sim.set_integrator(integrator_code(name)?);
        }
        let step_ns = babble_arm::nanos(sim.timestep());
        if step_ns == 0 || babble_arm::seconds(step_ns) != sim.timestep() {
            return Err(MujocoError::Setting {
                key: "timestep",
                value: sim.timestep().to_string(),
                expected: "a whole number of nanoseconds (robot time is counted in steps)".into(),
            });
        }
        let commanded = select(&sim, &config.actuators)?;
        let range = common_range(&sim, &commanded)?;
        let home = match &config.home {
            Some(home) => {
                if home.len() != commanded.len() {
                    return Err(MujocoError::Setting {
                        key: "home",
                        value: format!("{} controls", home.len()),
                        expected: format!("one per commanded actuator ({})", commanded.len()),
                    });
                }
                if let Some(v) = home.iter().find(|v| !(v.is_finite() && (range[0]..=range[1]).contains(*v))) {
                    return Err(MujocoError::Setting {
                        key: "home",
                        value: v.to_string(),
                        expected: format!("controls in the actuators' range [{}, {}]", range[0], range[1]),
                    });
                }
                home.clone()
            }
            // The middle of the range, as the PAM arm's home is (0.2 of 0.4 MPa): room
            // to explore either way from it.
            None => vec![0.5 * (range[0] + range[1]); commanded.len()],
        };
        let marker = find(&sim, Object::Site, &config.marker, "marker")?;
        let base = find(&sim, Object::Body, &config.base, "base")?;
        if !moves_in(&sim, sim.site_body(marker), base) {
            // A target or a site on the base would be "observed" at one place forever,
            // and every stage after would learn nothing, silently.
            // Deepest first: a hand's or a fingertip's sites lead the list.
            let depth = |mut b: usize| std::iter::from_fn(|| (b != 0).then(|| b = sim.body_parent(b))).count();
            let mut moving: Vec<usize> = (0..sim.nsite()).filter(|&s| moves_in(&sim, sim.site_body(s), base)).collect();
            moving.sort_by_key(|&s| std::cmp::Reverse(depth(sim.site_body(s))));
            let moving: Vec<String> = moving.into_iter().filter_map(|s| sim.name(Object::Site, s)).collect();
            return Err(MujocoError::Setting {
                key: "marker",
                value: config.marker.clone(),
                expected: format!(
                    "a site that a joint moves relative to base `{}` (no joint lies between them); sites that move: {}",
                    config.base,
                    if moving.is_empty() { "none".into() } else { shortlist(&moving) }
                ),
            });
        }
        let muscles = commanded
            .iter()
            .map(|&a| {
                let name = sim.name(Object::Actuator, a).unwrap_or_else(|| format!("actuator_{a}"));
                MuscleInfo { label: name.clone(), name }
            })
            .collect();
        for a in 0..sim.nu() {
            if !commanded.contains(&a) {
                sim.ctrl_mut()[a] = config.hold;
            }
        }
        sim.forward();
        let reach = reach(&sim, marker, base);
        let info = ArmInfo {
            name: name.to_string(),
            muscles,
            pressure_range: range,
            unit: config.unit.clone(),
            settles: true,
            // The shortest hold: the robot time of a command's observation says its own.
            command_rate_hz: 1.0 / config.settle.min_s.max(config.settle.window_s).max(sim.timestep()),
            home: home.clone(),
            reach,
        };
        let mut arm = MujocoArm {
            info,
            config: config.clone(),
            sim,
            commanded,
            marker,
            base,
            step_ns,
            t_ns: 0,
            last_command: None,
            hand: None,
            noise: babble_seeds::stream!(seed, "mujoco", "noise"),
            frames: babble_seeds::stream!(seed, "mujoco", "frames"),
            stats: SettleStats::default(),
        };
        // As after power-up: the arm at rest at home, robot time 0, nothing counted.
        arm.set_controls(&home);
        arm.settle().map_err(|e| MujocoError::Model { path: path.display().to_string(), reason: e.to_string() })?;
        arm.t_ns = 0;
        arm.stats = SettleStats::default();
        Ok(arm)
    }

    /// [`Self::new`], continuing from what [`Plant::save_state`] returned.
    pub fn restore(name: &str, config: &MujocoConfig, state: &str) -> Result<Self, ArmError> {
        let bad = |m: String| ArmError::State(m);
        let s: SavedState = serde_json::from_str(state).map_err(|e| bad(format!("not a MuJoCo arm's state: {e}")))?;
        if s.model_sha256 != config.model_sha256 {
            return Err(bad("the state is of another model file (its SHA-256 differs)".into()));
        }
        let mut arm = MujocoArm::new(name, config, 0).map_err(|e| bad(e.to_string()))?;
        if s.physics.len() != arm.sim.state_len() || s.physics.iter().any(|v| !v.is_finite()) {
            return Err(bad(format!(
                "{} state values, not the model's {} finite ones",
                s.physics.len(),
                arm.sim.state_len()
            )));
        }
        if s.last_command.as_ref().is_some_and(|c| c.len() != arm.commanded.len() || c.iter().any(|v| !v.is_finite())) {
            return Err(bad(format!("the last command is not {} finite controls", arm.commanded.len())));
        }
        let stream = |(seed, stream, word_pos): (String, u64, String)| {
            babble_seeds::resume(&babble_seeds::Position { seed, stream, word_pos })
                .ok_or_else(|| bad("a noise stream's position is malformed".into()))
        };
        arm.noise = stream(s.noise)?;
        arm.frames = stream(s.frames)?;
        arm.sim.set_state(&s.physics);
        arm.sim.kinematics();
        arm.t_ns = s.t_ns;
        arm.last_command = s.last_command;
        arm.hand = s.hand;
        arm.stats = s.stats;
        Ok(arm)
    }

    pub fn stats(&self) -> SettleStats {
        self.stats
    }

    /// The physics step (s).
    pub fn timestep(&self) -> f64 {
        self.sim.timestep()
    }

    fn set_controls(&mut self, command: &[f64]) {
        let ctrl = self.sim.ctrl_mut();
        for (&a, &v) in self.commanded.iter().zip(command) {
            ctrl[a] = v;
        }
    }

    /// Where the marker is now, in the base frame, without noise.
    fn marker_in_base(&self) -> [f64; 3] {
        let p = self.sim.site_position(self.marker);
        let (o, r) = self.sim.body_frame(self.base);
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        // xmat is body-to-world, row-major: the base-frame vector is Rᵀ·d.
        std::array::from_fn(|i| r[i] * d[0] + r[3 + i] * d[1] + r[6 + i] * d[2])
    }

    /// Run the physics until the hand is still (or the hold's cap), counting robot time.
    fn settle(&mut self) -> Result<(), ArmError> {
        let s = self.config.settle;
        let dt = self.sim.timestep();
        let steps = |seconds: f64| (seconds / dt).round().max(0.0) as u64;
        let (min, max, window) = (steps(s.min_s), steps(s.max_s).max(1), steps(s.window_s).max(1));
        let diverged = self.sim.diverged();
        let mut then = self.marker_in_base();
        let mut settled = false;
        let mut taken = 0;
        while taken < max {
            self.sim.step();
            taken += 1;
            if taken % window == 0 {
                let now = self.marker_in_base();
                let moved = (0..3).map(|i| (now[i] - then[i]).powi(2)).sum::<f64>().sqrt();
                then = now;
                if taken >= min && moved < s.still_m {
                    settled = true;
                    break;
                }
            }
        }
        self.sim.kinematics();
        self.t_ns += taken * self.step_ns;
        self.stats.steps += taken;
        self.stats.unsettled += u64::from(!settled);
        if self.sim.diverged() != diverged {
            return Err(ArmError::NotSettled(format!(
                "MuJoCo's simulation diverged (a non-finite acceleration) at t = {:.3} s and was reset; a smaller \
                 [arm.mujoco] timestep or the implicitfast integrator keeps the model stable",
                babble_arm::seconds(self.t_ns)
            )));
        }
        Ok(())
    }
}

impl Plant for MujocoArm {
    fn info(&self) -> &ArmInfo {
        &self.info
    }

    fn apply(&mut self, command: &[f64]) -> Result<Observation, ArmError> {
        let n = self.info.n_muscles();
        if command.len() != n {
            return Err(ArmError::WrongLength { expected: n, got: command.len() });
        }
        self.set_controls(command);
        self.last_command = Some(command.to_vec());
        self.stats.commands += 1;
        self.settle()?;
        let at = self.marker_in_base();
        self.hand = Some(at);
        Ok(Observation {
            t: babble_arm::seconds(self.t_ns),
            q: command.to_vec(),
            x: babble_arm::seen_by_camera(&mut self.noise, self.config.marker_noise_m, at),
        })
    }

    fn current_command(&mut self) -> Option<Vec<f64>> {
        self.last_command.clone()
    }

    fn save_state(&self) -> Option<String> {
        let position = |rng: &babble_seeds::StreamRng| {
            let p = babble_seeds::position(rng);
            (p.seed, p.stream, p.word_pos)
        };
        let state = SavedState {
            model_sha256: self.config.model_sha256.clone(),
            t_ns: self.t_ns,
            physics: self.sim.state(),
            last_command: self.last_command.clone(),
            hand: self.hand,
            noise: position(&self.noise),
            frames: position(&self.frames),
            stats: self.stats,
        };
        Some(serde_json::to_string(&state).expect("plain data"))
    }

    fn frame(&mut self) -> Option<[f64; 3]> {
        let at = self.hand?;
        Some(babble_arm::seen_by_camera(&mut self.frames, self.config.marker_noise_m, at))
    }
}

/// Models built into babble, by name: an installed babble (the pip wheel) opens them
/// without a clone. `myoarm`: `datasets/myoarm/myoarm.xml`, MyoSuite's arm composed
/// by `datasets/myoarm/compose.py` (Apache-2.0, `datasets/myoarm/LICENSE`).
pub const BUILTIN: &[(&str, &str)] = &[("myoarm", include_str!("../../datasets/myoarm/myoarm.xml"))];

/// The MJCF text of the built-in model `name`.
pub fn builtin(name: &str) -> Option<&'static str> {
    BUILTIN.iter().find(|(n, _)| *n == name).map(|(_, xml)| *xml)
}

/// The largest MJCF file babble hands to MuJoCo (the composed myoArm is 186 kB; the
/// files it includes, meshes among them, MuJoCo reads itself).
pub const MAX_MODEL_BYTES: u64 = 64 << 20;

/// The file `model` names: a path, or [`MYO_SIM`]`PATH` inside MyoSuite's `myo-sim`
/// package (found in the same virtualenvs as libmujoco).
pub fn model_path(model: &str) -> Result<PathBuf, MujocoError> {
    let Some(inside) = model.strip_prefix(MYO_SIM) else {
        let path = PathBuf::from(model);
        return match std::fs::metadata(&path) {
            Ok(m) if m.is_file() && m.len() <= MAX_MODEL_BYTES => Ok(path),
            Ok(m) if m.is_file() => Err(MujocoError::Model {
                path: model.into(),
                reason: format!("{} bytes, more than the {MAX_MODEL_BYTES} an MJCF file may have here", m.len()),
            }),
            _ => Err(MujocoError::Model { path: model.into(), reason: "no such file".into() }),
        };
    };
    let mut looked = Vec::new();
    for dir in myo_sim_dirs() {
        let candidate = dir.join(inside);
        if candidate.is_file() {
            return Ok(candidate);
        }
        looked.push(dir.display().to_string());
    }
    Err(MujocoError::Model {
        path: model.into(),
        reason: format!(
            "not found in myo-sim's models (looked in: {}); `pip install myo-sim` into the venv MuJoCo comes from",
            if looked.is_empty() { "no venv with myo_sim".to_string() } else { looked.join(", ") }
        ),
    })
}

fn myo_sim_dirs() -> Vec<PathBuf> {
    crate::library::search_dirs()
        .into_iter()
        .filter_map(|d| d.parent().map(|site| site.join("myo_sim").join("models")))
        .filter(|d| d.is_dir())
        .collect()
}

/// The actuators `patterns` name, in order, each once.
fn select(sim: &Sim, patterns: &[String]) -> Result<Vec<usize>, MujocoError> {
    let names: Vec<String> =
        (0..sim.nu()).map(|a| sim.name(Object::Actuator, a).unwrap_or_else(|| format!("actuator_{a}"))).collect();
    let mut chosen = Vec::new();
    for pattern in patterns {
        let hits: Vec<usize> = (0..names.len()).filter(|&a| matches(pattern, &names[a])).collect();
        if hits.is_empty() {
            return Err(MujocoError::Setting {
                key: "actuators",
                value: pattern.clone(),
                expected: format!("names or patterns of the model's actuators: {}", shortlist(&names)),
            });
        }
        chosen.extend(hits.into_iter().filter(|a| !chosen.contains(a)).collect::<Vec<_>>());
    }
    Ok(chosen)
}

fn shortlist(names: &[String]) -> String {
    let shown: Vec<&str> = names.iter().take(40).map(String::as_str).collect();
    let more = names.len().saturating_sub(shown.len());
    if more > 0 { format!("{} … ({more} more)", shown.join(", ")) } else { shown.join(", ") }
}

fn find(sim: &Sim, kind: Object, name: &str, key: &'static str) -> Result<usize, MujocoError> {
    if kind == Object::Body && name == "world" {
        return Ok(0);
    }
    sim.id(kind, name).ok_or_else(|| {
        let count = if kind == Object::Site { sim.nsite() } else { sim.nbody() };
        let names: Vec<String> = (0..count).filter_map(|i| sim.name(kind, i)).collect();
        MujocoError::Setting {
            key,
            value: name.into(),
            expected: format!("a {} of the model: {}", kind.name(), shortlist(&names)),
        }
    })
}

fn common_range(sim: &Sim, commanded: &[usize]) -> Result<[f64; 2], MujocoError> {
    let name = |a: usize| sim.name(Object::Actuator, a).unwrap_or_else(|| format!("actuator_{a}"));
    let first = sim.ctrl_range(commanded[0]);
    for &a in commanded {
        let r = sim.ctrl_range(a);
        if !(r[0].is_finite() && r[1].is_finite() && r[0] < r[1]) {
            return Err(MujocoError::Setting {
                key: "actuators",
                value: name(a),
                expected: "actuators with a control range (ctrlrange, ctrllimited): the safety layer clamps to it"
                    .into(),
            });
        }
        if r != first {
            return Err(MujocoError::Setting {
                key: "actuators",
                value: format!("{} (range [{}, {}])", name(a), r[0], r[1]),
                expected: format!(
                    "actuators of one control range (the first, {}, has [{}, {}]); command the others apart",
                    name(commanded[0]),
                    first[0],
                    first[1]
                ),
            });
        }
    }
    Ok(first)
}

/// Whether a joint lies between `body` and the `base` body: on `body`'s chain below
/// `base`, or anywhere on it when `base` is not one of its ancestors.
fn moves_in(sim: &Sim, mut body: usize, base: usize) -> bool {
    while body != 0 && body != base {
        if sim.body_joints(body) > 0 {
            return true;
        }
        body = sim.body_parent(body);
    }
    false
}

/// The ball the marker never leaves: centred on the anchor of the first joint of the
/// root-most moving body of the marker's chain (in the base frame as the model stands),
/// with as radius the length of a path from there to the marker through points whose
/// distances no hinge or ball changes: each moving body's joint anchors (fixed in its
/// parent too), each fixed body's origin. By the triangle inequality that is an upper
/// bound, as the PAM arm's reach is, and exact for a straight chain; a model whose
/// joints sit away from their bodies' origins (myo-sim's legacy finger) is measured by
/// its joints, not by its bodies' offsets. A slide adds its travel; a free joint or an
/// unlimited slide leaves the marker no bound (None: lengths then need `[arm.measured]`).
fn reach(sim: &Sim, marker: usize, base: usize) -> Option<Reach> {
    let dist =
        |a: [f64; 3], b: [f64; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    // At the model's reference pose (as loaded), so every joint's transform is the
    // identity and a body's final frame places all its anchors.
    let world = |body: usize, local: [f64; 3]| -> [f64; 3] {
        let (o, r) = sim.body_frame(body);
        std::array::from_fn(|i| o[i] + r[3 * i] * local[0] + r[3 * i + 1] * local[1] + r[3 * i + 2] * local[2])
    };
    let mut chain = Vec::new();
    let mut body = sim.site_body(marker);
    while body != 0 {
        chain.push(body);
        body = sim.body_parent(body);
    }
    // The root-most moving body: every body above it is fixed to the world.
    let top = chain.iter().rposition(|&b| sim.body_joints(b) > 0)?;
    let (mut at, mut radius) = (sim.site_position(marker), 0.0);
    for &b in &chain[..=top] {
        let joints: Vec<usize> = (0..sim.njnt()).filter(|&j| sim.joint_body(j) == b).collect();
        let points: Vec<[f64; 3]> = match joints.is_empty() {
            true => vec![world(b, [0.0; 3])],
            false => joints.iter().rev().map(|&j| world(b, sim.joint_offset(j))).collect(),
        };
        for p in points {
            radius += dist(at, p);
            at = p;
        }
        for &j in &joints {
            let [lo, hi] = sim.joint_range(j);
            match sim.joint_kind(j) {
                JointKind::Free => return None,
                JointKind::Slides if lo == 0.0 && hi == 0.0 => return None,
                JointKind::Slides => radius += (hi - lo).max(lo.abs()).max(hi.abs()),
                JointKind::Turns => {}
            }
        }
    }
    let (bo, br) = sim.body_frame(base);
    let d = [at[0] - bo[0], at[1] - bo[1], at[2] - bo[2]];
    let centre = std::array::from_fn(|i| br[i] * d[0] + br[3 + i] * d[1] + br[6 + i] * d[2]);
    Some(Reach { base: centre, radius })
}

/// Whether `path` is a MuJoCo model this build can open, without opening it as an arm.
pub fn can_open(path: &Path) -> Result<(), MujocoError> {
    Sim::load(path).map(|_| ())
}
