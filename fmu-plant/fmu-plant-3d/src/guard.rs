//! MuJoCo engine calls that cannot end the process.
//!
//! MuJoCo reports a fatal error (`mju_error`) through its log handler, must not continue after
//! it, and its default handler exits the process; mujoco-rs's own hook exits too. An FMU must
//! never end its master's process, so every engine call of this crate goes through
//! `csrc/guard.c`: its handler records the message and `longjmp`s back to the wrapper, which
//! returns an error here. The handler is MuJoCo's one global handler, installed once per
//! process; the routing is thread-local, so instances on different threads never see each
//! other's messages, and outside a guarded call it forwards to the handler it replaced.

use std::ffi::{c_char, c_int, CStr};
use std::sync::{Arc, Once};

use mujoco_rs::mujoco_c::{mjData, mjModel, mjtNum};
use mujoco_rs::prelude::{MjData, MjModel};

/// The plant's MuJoCo data with its shared model.
pub(crate) type Data = MjData<Arc<MjModel>>;

extern "C" {
    fn a1p3d_install_handler();
    fn a1p3d_set_capture(on: c_int);
    fn a1p3d_last_error() -> *const c_char;
    fn a1p3d_take_warnings(last: *mut *const c_char) -> c_int;
    fn a1p3d_step(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_step1(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_step2(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_subtree_vel(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_forward(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_kinematics(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_reset(m: *const mjModel, d: *mut mjData) -> c_int;
    fn a1p3d_set_state(
        m: *const mjModel,
        d: *mut mjData,
        state: *const mjtNum,
        spec: c_int,
    ) -> c_int;
    fn a1p3d_get_state(
        m: *const mjModel,
        d: *const mjData,
        state: *mut mjtNum,
        spec: c_int,
    ) -> c_int;
}

static INSTALL: Once = Once::new();

/// Installs the guard's log handler (once per process). Every function below calls it, so
/// callers need not.
pub(crate) fn install() {
    // SAFETY: FFI edge. `a1p3d_install_handler` writes MuJoCo's global handler pointer once,
    // under `Once`; the handler it installs is valid for the whole process (static C code).
    INSTALL.call_once(|| unsafe { a1p3d_install_handler() });
}

/// While alive, this thread's MuJoCo warnings outside guarded calls are recorded for
/// [`take_warnings`] instead of reaching another handler: around the mujoco-rs calls that
/// parse and compile models (MuJoCo reports their errors as return values).
pub(crate) struct Capture(());

impl Capture {
    pub(crate) fn start() -> Self {
        install();
        // SAFETY: FFI edge. Sets a thread-local flag of the C side; no pointers involved.
        unsafe { a1p3d_set_capture(1) };
        Capture(())
    }
}

impl Drop for Capture {
    fn drop(&mut self) {
        // SAFETY: FFI edge. Clears the thread-local flag set in `start`.
        unsafe { a1p3d_set_capture(0) };
    }
}

/// This thread's last MuJoCo error message.
fn last_error() -> String {
    // SAFETY: FFI edge. The C side returns a pointer to a thread-local, always NUL-terminated
    // buffer that lives as long as the thread; it is copied out at once.
    unsafe { CStr::from_ptr(a1p3d_last_error()) }
        .to_string_lossy()
        .into_owned()
}

/// MuJoCo warnings this thread received since the last call: how many, and the last one.
pub(crate) fn take_warnings() -> Option<(u32, String)> {
    let mut last: *const c_char = std::ptr::null();
    // SAFETY: FFI edge. `last` is a valid out-pointer; the C side stores a pointer to its
    // thread-local, NUL-terminated buffer in it.
    let n = unsafe { a1p3d_take_warnings(&mut last) };
    if n <= 0 || last.is_null() {
        return None;
    }
    // SAFETY: non-null, NUL-terminated thread-local buffer (see above), copied out at once.
    let text = unsafe { CStr::from_ptr(last) }
        .to_string_lossy()
        .into_owned();
    Some((n.unsigned_abs(), text))
}

type Call = unsafe extern "C" fn(*const mjModel, *mut mjData) -> c_int;

fn guarded(data: &mut Data, call: Call) -> Result<(), String> {
    install();
    let m: *const mjModel = data.model().ffi();
    // SAFETY: FFI edge. `m` and the data pointer belong together (the data was made from this
    // model), both live across the call, and the wrapper only runs MuJoCo's own functions on
    // them; MuJoCo errors come back as a return value instead of ending the process.
    let status = unsafe { call(m, data.ffi_mut()) };
    if status == 0 {
        Ok(())
    } else {
        Err(last_error())
    }
}

/// `mj_step`.
pub(crate) fn step(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_step)
}

/// `mj_step1`: everything that depends on position and velocity (kinematics, CoM, collision,
/// constraints, `mj_comVel`), before the controls are set.
pub(crate) fn step1(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_step1)
}

/// `mj_step2`: actuation, acceleration, constraint solve and integration (Euler or implicit).
pub(crate) fn step2(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_step2)
}

/// `mj_subtreeVel`: the subtrees' CoM velocities (needs `mj_comVel`'s results).
pub(crate) fn subtree_vel(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_subtree_vel)
}

/// `mj_forward`.
pub(crate) fn forward(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_forward)
}

/// `mj_kinematics`, `mj_comPos`, `mj_comVel`, `mj_subtreeVel`: positions, CoM and velocities
/// of the current state, without collision detection or dynamics.
pub(crate) fn kinematics(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_kinematics)
}

/// `mj_resetData`.
pub(crate) fn reset(data: &mut Data) -> Result<(), String> {
    guarded(data, a1p3d_reset)
}

/// `mj_setState`; `state` must hold `mj_stateSize(spec)` numbers.
pub(crate) fn set_state(data: &mut Data, state: &[f64], spec: u32) -> Result<(), String> {
    install();
    let need = data.model().state_size(spec);
    if state.len() != need {
        return Err(format!(
            "a state of {} numbers where the model needs {need}",
            state.len()
        ));
    }
    let spec = c_int::try_from(spec).map_err(|_| format!("state spec {spec} out of range"))?;
    let m: *const mjModel = data.model().ffi();
    // SAFETY: FFI edge. Model and data belong together, `state` holds exactly the
    // `mj_stateSize(spec)` numbers mj_setState reads (checked above).
    let status = unsafe { a1p3d_set_state(m, data.ffi_mut(), state.as_ptr(), spec) };
    if status == 0 {
        Ok(())
    } else {
        Err(last_error())
    }
}

/// `mj_getState` into a new vector.
pub(crate) fn get_state(data: &Data, spec: u32) -> Result<Vec<f64>, String> {
    install();
    let mut state = vec![0.0; data.model().state_size(spec)];
    let spec = c_int::try_from(spec).map_err(|_| format!("state spec {spec} out of range"))?;
    // SAFETY: FFI edge. Model and data belong together, `state` has room for exactly the
    // `mj_stateSize(spec)` numbers mj_getState writes.
    let status =
        unsafe { a1p3d_get_state(data.model().ffi(), data.ffi(), state.as_mut_ptr(), spec) };
    if status == 0 {
        Ok(state)
    } else {
        Err(last_error())
    }
}
