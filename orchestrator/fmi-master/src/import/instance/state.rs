//! FMU states (`fmi2FMUstate`): taking, restoring, freeing and serializing them, and the
//! [`FmuState`] handle that frees a state when dropped.

use std::ffi::c_void;
use std::ptr::{self, NonNull};
use std::sync::{Arc, Mutex, PoisonError, Weak};

use fmi2::abi;

use super::Instance;
use crate::import::error::CallError;
use crate::import::status::Status;

impl Instance {
    /// `fmi2GetFMUstate` into a new state owned by the returned handle.
    pub fn get_fmu_state(&mut self) -> Result<FmuState, CallError> {
        const F: &str = "fmi2GetFMUstate";
        self.require(
            F,
            self.capabilities.can_get_and_set_fmu_state,
            "canGetAndSetFMUstate",
        )?;
        self.free_dead_states();
        let mut state: abi::fmi2FMUstate = ptr::null_mut();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `state` is NULL, asking for a new state.
            unsafe { (f.get_fmu_state)(c, &mut state) }
        })?;
        let state =
            NonNull::new(state).ok_or_else(|| self.bad_output(F, "a NULL FMU state".into()))?;
        Ok(self.adopt(state))
    }

    /// `fmi2GetFMUstate` into an existing state, overwriting it.
    pub fn update_fmu_state(&mut self, state: &mut FmuState) -> Result<(), CallError> {
        const F: &str = "fmi2GetFMUstate";
        self.require(
            F,
            self.capabilities.can_get_and_set_fmu_state,
            "canGetAndSetFMUstate",
        )?;
        self.owns(F, state)?;
        let mut raw = state.ptr.as_ptr();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `raw` is a state of this instance, which the
            // FMU overwrites in place (or replaces, hence reading it back).
            unsafe { (f.get_fmu_state)(c, &mut raw) }
        })?;
        state.ptr =
            NonNull::new(raw).ok_or_else(|| self.bad_output(F, "a NULL FMU state".into()))?;
        Ok(())
    }

    /// `fmi2SetFMUstate`: rolls the instance back to `state`.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<(), CallError> {
        const F: &str = "fmi2SetFMUstate";
        self.require(
            F,
            self.capabilities.can_get_and_set_fmu_state,
            "canGetAndSetFMUstate",
        )?;
        self.owns(F, state)?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; the state belongs to this instance (checked)
            // and has not been freed (the handle is alive).
            unsafe { (f.set_fmu_state)(c, state.ptr.as_ptr()) }
        })
    }

    /// Frees a state now and reports failure; dropping the handle frees it later, quietly.
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<(), CallError> {
        const F: &str = "fmi2FreeFMUstate";
        self.owns(F, &state)?;
        let mut raw = state.into_raw().as_ptr();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; the state belongs to this instance and its
            // handle is consumed, so it is freed exactly once.
            unsafe { (f.free_fmu_state)(c, &mut raw) }
        })
    }

    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate`: the state as bytes.
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, CallError> {
        self.require(
            "fmi2SerializedFMUstateSize",
            self.capabilities.can_serialize_fmu_state,
            "canSerializeFMUstate",
        )?;
        self.owns("fmi2SerializeFMUstate", state)?;
        let mut size = 0usize;
        self.call("fmi2SerializedFMUstateSize", |f, c| {
            // SAFETY: the instance invariants; the state is this instance's and alive.
            unsafe { (f.serialized_fmu_state_size)(c, state.ptr.as_ptr(), &mut size) }
        })?;
        let mut bytes = vec![0u8; size];
        self.call("fmi2SerializeFMUstate", |f, c| {
            // SAFETY: the instance invariants; `bytes` has the `size` bytes the FMU asked for.
            unsafe {
                (f.serialize_fmu_state)(
                    c,
                    state.ptr.as_ptr(),
                    bytes.as_mut_ptr().cast(),
                    bytes.len(),
                )
            }
        })?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate`: a state from bytes of the same FMU.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, CallError> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.require(
            F,
            self.capabilities.can_serialize_fmu_state,
            "canSerializeFMUstate",
        )?;
        self.free_dead_states();
        let mut state: abi::fmi2FMUstate = ptr::null_mut();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `bytes` is read for its length only, and
            // `state` is NULL, asking for a new state.
            unsafe { (f.deserialize_fmu_state)(c, bytes.as_ptr().cast(), bytes.len(), &mut state) }
        })?;
        let state =
            NonNull::new(state).ok_or_else(|| self.bad_output(F, "a NULL FMU state".into()))?;
        Ok(self.adopt(state))
    }
    fn owns(&self, function: &'static str, state: &FmuState) -> Result<(), CallError> {
        if state.owner == self.id {
            Ok(())
        } else {
            Err(self.invalid(function, "the FMU state belongs to another instance".into()))
        }
    }

    fn adopt(&self, ptr: NonNull<c_void>) -> FmuState {
        FmuState {
            ptr,
            owner: self.id,
            graveyard: Arc::downgrade(&self.dead_states),
        }
    }

    /// Frees the states whose handles were dropped. Failures are noted in the log: there is
    /// no caller left to hand them to.
    pub(super) fn free_dead_states(&mut self) {
        let dead: Vec<StatePtr> = std::mem::take(
            &mut *self
                .dead_states
                .lock()
                .unwrap_or_else(PoisonError::into_inner),
        );
        for StatePtr(state) in dead {
            let mut raw = state.as_ptr();
            let result = self.call("fmi2FreeFMUstate", |f, c| {
                // SAFETY: the instance invariants; the state is this instance's (only its
                // own handles hold a link to this graveyard) and is freed exactly once.
                unsafe { (f.free_fmu_state)(c, &mut raw) }
            });
            if let Err(e) = result {
                self.log.note(Status::Error, e.to_string());
            }
        }
    }
}

/// An `fmi2FMUstate` of one instance. Dropping it frees it (at that instance's next state
/// call or its drop, on whichever thread owns the instance then); it can only be used with
/// the instance that made it.
pub struct FmuState {
    ptr: NonNull<c_void>,
    owner: u64,
    graveyard: Weak<Mutex<Vec<StatePtr>>>,
}

// SAFETY: the pointer is an opaque token Rust never dereferences; it is only ever passed back
// to the FMU through its own instance (checked by `owner`), and that instance serialises all
// its calls. Dropping on another thread only pushes the token into a mutex-guarded list.
unsafe impl Send for FmuState {}

impl FmuState {
    fn into_raw(self) -> NonNull<c_void> {
        let ptr = self.ptr;
        std::mem::forget(self);
        ptr
    }
}

impl std::fmt::Debug for FmuState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuState")
            .field("ptr", &self.ptr)
            .finish_non_exhaustive()
    }
}

impl Drop for FmuState {
    fn drop(&mut self) {
        // If the instance is gone, so is the state: fmi2FreeInstance released it.
        if let Some(graveyard) = self.graveyard.upgrade() {
            graveyard
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .push(StatePtr(self.ptr));
        }
    }
}

pub(super) struct StatePtr(NonNull<c_void>);

// SAFETY: as for `FmuState`: an opaque token, only handed back to its own instance.
unsafe impl Send for StatePtr {}
