//! Finding and opening libmujoco, once per process.
//!
//! babble links no MuJoCo: the library is opened at run time from the pip wheel
//! (`pip install mujoco==3.17.0` ships `libmujoco.so` inside its package directory) or
//! from `MUJOCO_DIR`, so the default build and the built-in arm need none of it, and an
//! arm that needs it says what is missing.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use crate::MujocoError;
use crate::layout;

/// The MuJoCo release whose struct layout `src/layout.rs` holds (`mj_version()`).
pub const VERSION: i32 = layout::HEADER_VERSION;

/// The environment variable naming a directory with `libmujoco.so*` (a MuJoCo
/// release's `lib/`, or the pip package directory `…/site-packages/mujoco`).
pub const DIR_VAR: &str = "MUJOCO_DIR";

pub(crate) type Model = c_void;
pub(crate) type Data = c_void;

/// MuJoCo's `mjVFS`: a virtual file system, one pointer to memory MuJoCo manages.
#[repr(C)]
pub(crate) struct Vfs {
    pub impl_: *mut c_void,
}

const _: () = assert!(std::mem::size_of::<Vfs>() == crate::layout::SIZEOF_VFS);

/// The C functions babble calls. Pointers copied out of the library, which is never
/// closed (it lives in a process-wide `OnceLock`), so they stay valid.
pub(crate) struct Api {
    pub path: PathBuf,
    pub load_xml: unsafe extern "C" fn(*const c_char, *const c_void, *mut c_char, c_int) -> *mut Model,
    pub delete_model: unsafe extern "C" fn(*mut Model),
    pub make_data: unsafe extern "C" fn(*const Model) -> *mut Data,
    pub delete_data: unsafe extern "C" fn(*mut Data),
    pub step: unsafe extern "C" fn(*const Model, *mut Data),
    pub forward: unsafe extern "C" fn(*const Model, *mut Data),
    pub kinematics: unsafe extern "C" fn(*const Model, *mut Data),
    pub name2id: unsafe extern "C" fn(*const Model, c_int, *const c_char) -> c_int,
    pub id2name: unsafe extern "C" fn(*const Model, c_int, c_int) -> *const c_char,
    pub state_size: unsafe extern "C" fn(*const Model, c_int) -> c_int,
    pub get_state: unsafe extern "C" fn(*const Model, *const Data, *mut f64, c_int),
    pub set_state: unsafe extern "C" fn(*const Model, *mut Data, *const f64, c_int),
    pub default_vfs: unsafe extern "C" fn(*mut Vfs),
    pub add_buffer_vfs: unsafe extern "C" fn(*mut Vfs, *const c_char, *const c_void, c_int) -> c_int,
    pub delete_vfs: unsafe extern "C" fn(*mut Vfs),
    _library: libloading::Library,
}

static API: OnceLock<Result<Api, MujocoError>> = OnceLock::new();

/// The opened library, or why there is none (the same answer for the whole process).
pub(crate) fn api() -> Result<&'static Api, MujocoError> {
    API.get_or_init(open).as_ref().map_err(Clone::clone)
}

/// Where libmujoco was found and which version it is, or why it was not.
pub fn describe() -> Result<String, MujocoError> {
    let api = api()?;
    Ok(format!("MuJoCo {} at {}", version_string(VERSION), api.path.display()))
}

fn version_string(v: i32) -> String {
    format!("{}.{}.{}", v / 1_000_000, v / 1000 % 1000, v % 1000)
}

/// Every place looked in, in order: `$MUJOCO_DIR` (and its `lib/`), the active
/// virtualenv's `mujoco` package, then the venv `tests/run` makes (`$BABBLE_VENV`,
/// default `~/.cache/babble/venv`).
pub fn search_dirs() -> Vec<PathBuf> {
    let mut dirs = Vec::new();
    if let Some(dir) = std::env::var_os(DIR_VAR) {
        let dir = PathBuf::from(dir);
        dirs.push(dir.join("lib"));
        dirs.push(dir);
    }
    let cache = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")));
    let venvs = [
        std::env::var_os("VIRTUAL_ENV").map(PathBuf::from),
        std::env::var_os("BABBLE_VENV").map(PathBuf::from),
        cache.map(|c| c.join("babble/venv")),
    ];
    for venv in venvs.into_iter().flatten() {
        dirs.extend(site_packages(&venv).into_iter().map(|p| p.join("mujoco")));
    }
    dirs
}

/// `VENV/lib/python3.*/site-packages`, every one present.
pub fn site_packages(venv: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(venv.join("lib")) else { return Vec::new() };
    let mut found: Vec<PathBuf> = entries
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with("python3"))
        .map(|e| e.path().join("site-packages"))
        .filter(|p| p.is_dir())
        .collect();
    found.sort();
    found
}

fn library_in(dir: &Path) -> Option<PathBuf> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with("libmujoco.so"))
        .map(|e| e.path())
        .collect();
    names.sort();
    names.pop()
}

fn open() -> Result<Api, MujocoError> {
    let dirs = search_dirs();
    let path = dirs.iter().find_map(|d| library_in(d)).ok_or_else(|| MujocoError::NotInstalled {
        looked: dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", "),
        version: version_string(VERSION),
    })?;
    let failed =
        |e: libloading::Error| MujocoError::Library { path: path.display().to_string(), reason: e.to_string() };
    // SAFETY: opening a shared library runs its initialisers; libmujoco's only set up
    // its own globals.
    let library = unsafe { libloading::Library::new(&path) }.map_err(failed)?;
    // SAFETY: each symbol is declared with the signature of MuJoCo's C API for the
    // version checked right below, before any of them is called.
    unsafe {
        let version: unsafe extern "C" fn() -> c_int = *library.get(b"mj_version\0").map_err(failed)?;
        let found = version();
        if found != VERSION {
            return Err(MujocoError::Version {
                path: path.display().to_string(),
                found: version_string(found),
                expected: version_string(VERSION),
            });
        }
        install_handlers(&library).map_err(failed)?;
        // Each pointer copied out in its own statement: the symbol borrowing the
        // library ends there, before the library moves into the Api.
        let load_xml = *library.get(b"mj_loadXML\0").map_err(failed)?;
        let delete_model = *library.get(b"mj_deleteModel\0").map_err(failed)?;
        let make_data = *library.get(b"mj_makeData\0").map_err(failed)?;
        let delete_data = *library.get(b"mj_deleteData\0").map_err(failed)?;
        let step = *library.get(b"mj_step\0").map_err(failed)?;
        let forward = *library.get(b"mj_forward\0").map_err(failed)?;
        let kinematics = *library.get(b"mj_kinematics\0").map_err(failed)?;
        let name2id = *library.get(b"mj_name2id\0").map_err(failed)?;
        let id2name = *library.get(b"mj_id2name\0").map_err(failed)?;
        let state_size = *library.get(b"mj_stateSize\0").map_err(failed)?;
        let get_state = *library.get(b"mj_getState\0").map_err(failed)?;
        let set_state = *library.get(b"mj_setState\0").map_err(failed)?;
        let default_vfs = *library.get(b"mj_defaultVFS\0").map_err(failed)?;
        let add_buffer_vfs = *library.get(b"mj_addBufferVFS\0").map_err(failed)?;
        let delete_vfs = *library.get(b"mj_deleteVFS\0").map_err(failed)?;
        Ok(Api {
            path: path.clone(),
            load_xml,
            delete_model,
            make_data,
            delete_data,
            step,
            forward,
            kinematics,
            name2id,
            id2name,
            state_size,
            get_state,
            set_state,
            default_vfs,
            add_buffer_vfs,
            delete_vfs,
            _library: library,
        })
    }
}

type Handler = Option<unsafe extern "C" fn(*const c_char)>;

/// MuJoCo's default handlers print warnings to stdout (where babble's own output
/// goes) and `exit()` on an error. Warnings go to stderr instead. An error inside
/// MuJoCo leaves its data in no defined state and cannot unwind through C, so the
/// process stops with MuJoCo's message; tables already written are whole (every
/// write is atomic) and the live stage reruns or resumes from its last checkpoint.
unsafe fn install_handlers(library: &libloading::Library) -> Result<(), libloading::Error> {
    unsafe {
        let error: libloading::Symbol<*mut Handler> = library.get(b"mju_user_error\0")?;
        let warning: libloading::Symbol<*mut Handler> = library.get(b"mju_user_warning\0")?;
        **error = Some(on_error);
        **warning = Some(on_warning);
    }
    Ok(())
}

unsafe extern "C" fn on_error(message: *const c_char) {
    let text = unsafe { message_text(message) };
    eprintln!("babble: MuJoCo error: {text}; stopping (the simulation has no defined state after it)");
    std::process::abort();
}

unsafe extern "C" fn on_warning(message: *const c_char) {
    let text = unsafe { message_text(message) };
    eprintln!("babble: MuJoCo warning: {text}");
}

unsafe fn message_text(message: *const c_char) -> String {
    if message.is_null() {
        return "(no message)".into();
    }
    unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_read_as_releases() {
        assert_eq!(version_string(3_017_000), "3.17.0");
        assert_eq!(version_string(2_003_007), "2.3.7");
    }

    #[test]
    fn a_virtualenv_is_searched_by_its_python_directories() {
        let dir = std::env::temp_dir().join(format!("babble-mujoco-venv-{}", std::process::id()));
        let site = dir.join("lib/python3.11/site-packages");
        std::fs::create_dir_all(site.join("mujoco")).unwrap();
        std::fs::write(site.join("mujoco/libmujoco.so.3.17.0"), b"").unwrap();
        assert_eq!(site_packages(&dir), vec![site.clone()]);
        assert_eq!(library_in(&site.join("mujoco")), Some(site.join("mujoco/libmujoco.so.3.17.0")));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
