//! One compiled model and its data: the only place babble dereferences MuJoCo's
//! memory, through the offsets of [`crate::layout`] for the version the library was
//! checked to be.

use std::ffi::{CStr, CString, c_char, c_int};
use std::path::Path;

use crate::MujocoError;
use crate::layout::{self, data, model};
use crate::library::{Api, Data, Model, Vfs, api};

const _: () = assert!(layout::SIZEOF_COUNT == 8 && layout::SIZEOF_ID == 4 && layout::SIZEOF_MJTNUM == 8);
const _: () = assert!(layout::SIZEOF_INTEGRATOR == 4);

/// Object kinds babble looks up by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Object {
    Body,
    Joint,
    Site,
    Actuator,
}

/// How a joint moves its body ([`Sim::joint_kind`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    Turns,
    Slides,
    Free,
}

impl Object {
    fn code(self) -> c_int {
        match self {
            Object::Body => layout::OBJ_BODY,
            Object::Joint => layout::OBJ_JOINT,
            Object::Site => layout::OBJ_SITE,
            Object::Actuator => layout::OBJ_ACTUATOR,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Object::Body => "body",
            Object::Joint => "joint",
            Object::Site => "site",
            Object::Actuator => "actuator",
        }
    }
}

/// A compiled model with one `mjData`. Owns both; freed on drop.
pub struct Sim {
    api: &'static Api,
    m: *mut Model,
    d: *mut Data,
}

// SAFETY: a Sim owns its model and data exclusively (nothing else holds the pointers),
// and MuJoCo keeps no thread-local state for them: moving it to another thread is a
// move of plain memory. It is not Sync (stepping mutates it).
unsafe impl Send for Sim {}

impl Drop for Sim {
    fn drop(&mut self) {
        // SAFETY: both were made by this library and are freed once, here.
        unsafe {
            (self.api.delete_data)(self.d);
            (self.api.delete_model)(self.m);
        }
    }
}

impl Sim {
    /// Compile the MJCF file at `path`.
    pub fn load(path: &Path) -> Result<Sim, MujocoError> {
        Self::compile(path, None)
    }

    /// Compile the MJCF text `xml` (a model built into babble), named `name` in messages.
    pub fn load_text(name: &str, xml: &str) -> Result<Sim, MujocoError> {
        Self::compile(Path::new(name), Some(xml))
    }

    fn compile(path: &Path, text: Option<&str>) -> Result<Sim, MujocoError> {
        let api = api()?;
        let shown = path.display().to_string();
        let c_path = CString::new(path.as_os_str().as_encoded_bytes())
            .map_err(|_| MujocoError::Model { path: shown.clone(), reason: "the path holds a NUL byte".into() })?;
        let mut error = vec![0 as c_char; 1024];
        let mut vfs = Vfs { impl_: std::ptr::null_mut() };
        if let Some(text) = text {
            let len = c_int::try_from(text.len())
                .map_err(|_| MujocoError::Model { path: shown.clone(), reason: "too large".into() })?;
            // SAFETY: a VFS MuJoCo initialises, then a copy of `text` added to it under
            // the name the model is then loaded by.
            let added = unsafe {
                (api.default_vfs)(&mut vfs);
                (api.add_buffer_vfs)(&mut vfs, c_path.as_ptr(), text.as_ptr().cast(), len)
            };
            if added != 0 {
                unsafe { (api.delete_vfs)(&mut vfs) };
                return Err(MujocoError::Model { path: shown, reason: format!("mj_addBufferVFS failed ({added})") });
            }
        }
        let vfs_ptr: *const Vfs = if text.is_some() { &vfs } else { std::ptr::null() };
        // SAFETY: a NUL-terminated path, the VFS (or none), and an error buffer of the
        // length passed.
        let m = unsafe { (api.load_xml)(c_path.as_ptr(), vfs_ptr.cast(), error.as_mut_ptr(), error.len() as c_int) };
        if text.is_some() {
            // SAFETY: the model holds no reference to the VFS once compiled.
            unsafe { (api.delete_vfs)(&mut vfs) };
        }
        if m.is_null() {
            // SAFETY: MuJoCo wrote a NUL-terminated message into the buffer (zeroed first).
            let reason = unsafe { CStr::from_ptr(error.as_ptr()) }.to_string_lossy().trim().to_string();
            return Err(MujocoError::Model { path: shown, reason });
        }
        // SAFETY: `m` is a valid model.
        let d = unsafe { (api.make_data)(m) };
        if d.is_null() {
            // SAFETY: `m` was made above and is not used again.
            unsafe { (api.delete_model)(m) };
            return Err(MujocoError::Model { path: shown, reason: "mj_makeData failed (out of memory)".into() });
        }
        Ok(Sim { api, m, d })
    }

    // SAFETY (all readers below): `m` and `d` are valid for this Sim's life, and the
    // offsets are those of the library's version (checked when it was opened).
    fn count(&self, offset: usize) -> usize {
        unsafe { self.m.cast::<u8>().add(offset).cast::<i64>().read() as usize }
    }

    fn model_array<T>(&self, offset: usize) -> *mut T {
        unsafe { self.m.cast::<u8>().add(offset).cast::<*mut T>().read() }
    }

    fn data_array(&self, offset: usize) -> *mut f64 {
        unsafe { self.d.cast::<u8>().add(offset).cast::<*mut f64>().read() }
    }

    fn ids(&self, offset: usize, len: usize) -> &[i32] {
        unsafe { std::slice::from_raw_parts(self.model_array::<i32>(offset), len) }
    }

    fn numbers(&self, offset: usize, len: usize) -> &[f64] {
        unsafe { std::slice::from_raw_parts(self.model_array::<f64>(offset), len) }
    }

    pub fn nq(&self) -> usize {
        self.count(model::nq)
    }
    pub fn nv(&self) -> usize {
        self.count(model::nv)
    }
    pub fn nu(&self) -> usize {
        self.count(model::nu)
    }
    pub fn na(&self) -> usize {
        self.count(model::na)
    }
    pub fn nbody(&self) -> usize {
        self.count(model::nbody)
    }
    pub fn njnt(&self) -> usize {
        self.count(model::njnt)
    }
    pub fn nsite(&self) -> usize {
        self.count(model::nsite)
    }

    pub fn timestep(&self) -> f64 {
        unsafe { self.m.cast::<u8>().add(model::opt_timestep).cast::<f64>().read() }
    }

    pub fn set_timestep(&mut self, dt: f64) {
        unsafe { self.m.cast::<u8>().add(model::opt_timestep).cast::<f64>().write(dt) }
    }

    pub fn integrator(&self) -> i32 {
        unsafe { self.m.cast::<u8>().add(model::opt_integrator).cast::<i32>().read() }
    }

    pub fn set_integrator(&mut self, code: i32) {
        unsafe { self.m.cast::<u8>().add(model::opt_integrator).cast::<i32>().write(code) }
    }

    /// The id of the object `name` of `kind`.
    pub fn id(&self, kind: Object, name: &str) -> Option<usize> {
        let name = CString::new(name).ok()?;
        // SAFETY: a valid model and a NUL-terminated name.
        let id = unsafe { (self.api.name2id)(self.m, kind.code(), name.as_ptr()) };
        usize::try_from(id).ok()
    }

    /// The name of object `id` of `kind` (None for an unnamed one).
    pub fn name(&self, kind: Object, id: usize) -> Option<String> {
        // SAFETY: MuJoCo checks the id and returns NULL outside its range.
        let name = unsafe { (self.api.id2name)(self.m, kind.code(), id as c_int) };
        (!name.is_null()).then(|| unsafe { CStr::from_ptr(name) }.to_string_lossy().into_owned())
    }

    pub fn body_parent(&self, body: usize) -> usize {
        self.ids(model::body_parentid, self.nbody())[body] as usize
    }
    pub fn body_joints(&self, body: usize) -> usize {
        self.ids(model::body_jntnum, self.nbody())[body] as usize
    }
    pub fn joint_body(&self, joint: usize) -> usize {
        self.ids(model::jnt_bodyid, self.njnt())[joint] as usize
    }
    /// A joint's anchor in its body's frame (m).
    pub fn joint_offset(&self, joint: usize) -> [f64; 3] {
        let v = &self.numbers(model::jnt_pos, 3 * self.njnt())[3 * joint..3 * joint + 3];
        [v[0], v[1], v[2]]
    }
    /// How a joint moves its body: it turns it about its anchor (a hinge or a ball,
    /// `Turns`), translates it (`Slides`), or frees it (`Free`).
    pub fn joint_kind(&self, joint: usize) -> JointKind {
        match self.ids(model::jnt_type, self.njnt())[joint] {
            layout::JNT_FREE => JointKind::Free,
            layout::JNT_SLIDE => JointKind::Slides,
            _ => JointKind::Turns,
        }
    }
    /// A joint's range `[lo, hi]` (`[0, 0]` when the model leaves it unlimited).
    pub fn joint_range(&self, joint: usize) -> [f64; 2] {
        let v = &self.numbers(model::jnt_range, 2 * self.njnt())[2 * joint..2 * joint + 2];
        [v[0], v[1]]
    }
    pub fn site_body(&self, site: usize) -> usize {
        self.ids(model::site_bodyid, self.nsite())[site] as usize
    }
    pub fn ctrl_range(&self, actuator: usize) -> [f64; 2] {
        let v = &self.numbers(model::actuator_ctrlrange, 2 * self.nu())[2 * actuator..2 * actuator + 2];
        [v[0], v[1]]
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        unsafe { self.d.cast::<u8>().add(data::time).cast::<f64>().read() }
    }

    /// How many times MuJoCo found a non-finite acceleration and reset the simulation.
    pub fn diverged(&self) -> i32 {
        let at =
            data::warning + layout::WARN_BADQACC as usize * layout::SIZEOF_WARNING_STAT + layout::WARNING_STAT_NUMBER;
        unsafe { self.d.cast::<u8>().add(at).cast::<i32>().read() }
    }

    pub fn ctrl_mut(&mut self) -> &mut [f64] {
        unsafe { std::slice::from_raw_parts_mut(self.data_array(data::ctrl), self.nu()) }
    }

    pub fn qvel(&self) -> &[f64] {
        unsafe { std::slice::from_raw_parts(self.data_array(data::qvel), self.nv()) }
    }

    pub fn site_position(&self, site: usize) -> [f64; 3] {
        let v = unsafe { std::slice::from_raw_parts(self.data_array(data::site_xpos), 3 * self.nsite()) };
        [v[3 * site], v[3 * site + 1], v[3 * site + 2]]
    }

    /// A body's frame: its origin and its rotation (row-major, body to world).
    pub fn body_frame(&self, body: usize) -> ([f64; 3], [f64; 9]) {
        let n = self.nbody();
        let p = unsafe { std::slice::from_raw_parts(self.data_array(data::xpos), 3 * n) };
        let r = unsafe { std::slice::from_raw_parts(self.data_array(data::xmat), 9 * n) };
        let mut rot = [0.0; 9];
        rot.copy_from_slice(&r[9 * body..9 * body + 9]);
        ([p[3 * body], p[3 * body + 1], p[3 * body + 2]], rot)
    }

    pub fn step(&mut self) {
        unsafe { (self.api.step)(self.m, self.d) }
    }

    pub fn forward(&mut self) {
        unsafe { (self.api.forward)(self.m, self.d) }
    }

    /// Positions and frames of the current `qpos` (nothing else recomputed).
    pub fn kinematics(&mut self) {
        unsafe { (self.api.kinematics)(self.m, self.d) }
    }

    /// Everything the next step depends on (`mjSTATE_INTEGRATION`: time, positions,
    /// velocities, activations, controls, warm start…), so a restored simulation
    /// continues bit for bit.
    pub fn state(&self) -> Vec<f64> {
        let n = unsafe { (self.api.state_size)(self.m, layout::STATE_INTEGRATION) } as usize;
        let mut state = vec![0.0; n];
        unsafe { (self.api.get_state)(self.m, self.d, state.as_mut_ptr(), layout::STATE_INTEGRATION) };
        state
    }

    pub fn state_len(&self) -> usize {
        unsafe { (self.api.state_size)(self.m, layout::STATE_INTEGRATION) as usize }
    }

    /// Restore [`Self::state`]; `state` must have [`Self::state_len`] entries.
    pub fn set_state(&mut self, state: &[f64]) {
        assert_eq!(state.len(), self.state_len(), "a state of this model");
        unsafe { (self.api.set_state)(self.m, self.d, state.as_ptr(), layout::STATE_INTEGRATION) }
    }
}
