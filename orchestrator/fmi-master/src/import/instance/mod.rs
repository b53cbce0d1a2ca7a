//! A safe handle on one co-simulation instance (`fmi2Component`).
//!
//! Every FMI function returns through `Instance::check`: fmi2OK passes, fmi2Warning passes
//! and is noted in the instance's log, anything else becomes a [`CallError`] naming the
//! instance, the function and the status together with what the FMU logged during the call.
//!
//! Invariants every `unsafe` block below relies on (called "the instance invariants"):
//! - `component` is the non-NULL result of `fmi2Instantiate` from `shared`'s library, not yet
//!   passed to `fmi2FreeInstance`;
//! - `shared` (and so the library and the resolved function table) outlives `component`;
//! - what `fmi2Instantiate` was handed (callback struct, logger environment, strings; see
//!   `Kept`) lives until after `fmi2FreeInstance` returns;
//! - calls on one instance are never concurrent: `Instance` is `Send` but not `Sync`.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::Path;
use std::ptr::{self, NonNull};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use fmi2::abi;
use model_description::CoSimulation;

use super::error::{CallError, CallErrorKind, ImportError, ImportErrorKind};
use super::fmu::Shared;
use super::library::Functions;
use super::logger::{self, InstanceLog, LoggerEnv, VariableNames};
use super::status::{Status, StatusKind};

mod state;
mod values;

pub use state::FmuState;
use state::StatePtr;

extern "C" {
    // The C library's allocator, offered to the FMU as fmi2CallbackAllocateMemory and
    // fmi2CallbackFreeMemory: calloc has exactly the (nobj, size) -> zeroed memory contract
    // FMI 2.0 asks for.
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    fn free(obj: *mut c_void);
}

/// What `instantiate` needs from its [`super::Fmu`].
pub(crate) struct Spec<'a> {
    pub(crate) fmu_path: &'a Path,
    pub(crate) guid: &'a str,
    pub(crate) resource_uri: &'a str,
    pub(crate) co_simulation: &'a CoSimulation,
    /// For the log's `#r123#` substitution.
    pub(crate) names: &'a Arc<VariableNames>,
}

static NEXT_INSTANCE_ID: AtomicU64 = AtomicU64::new(1);

pub(crate) fn instantiate(
    spec: Spec<'_>,
    shared: Arc<Shared>,
    name: &str,
    visible: bool,
    logging_on: bool,
) -> Result<Instance, ImportError> {
    let fail = |kind| ImportError::new(spec.fmu_path, kind);
    if shared.fatal.load(Ordering::Acquire) {
        return Err(fail(ImportErrorKind::AfterFatal {
            instance: name.to_string(),
        }));
    }
    let name_c =
        CString::new(name).map_err(|_| fail(ImportErrorKind::InstanceName(name.to_string())))?;
    let guid_c = CString::new(spec.guid).map_err(|_| fail(ImportErrorKind::GuidNul))?;
    let uri_c = CString::new(spec.resource_uri).map_err(|_| {
        fail(ImportErrorKind::ResourceLocation(
            spec.resource_uri.to_string().into(),
        ))
    })?;

    let previous = shared.live_instances.fetch_add(1, Ordering::AcqRel);
    // From here on, every early return must give the count back; the guard does.
    let slot = LiveSlot(&shared);
    if spec.co_simulation.can_be_instantiated_only_once_per_process && previous > 0 {
        return Err(fail(ImportErrorKind::AlreadyInstantiated {
            instance: name.to_string(),
        }));
    }

    let log = Arc::new(InstanceLog::new(name, spec.names.clone()));
    let kept = Kept::new(LoggerEnv::new(log.clone()), [name_c, guid_c, uri_c]);

    let functions = shared.library().functions;
    // SAFETY: the strings are NUL-terminated and, like the callback struct and the logger
    // environment it points to, owned by `kept`, which the instance holds at a fixed address
    // until after fmi2FreeInstance, as FMI requires of what an FMU may keep pointers to.
    let component = unsafe {
        (functions.instantiate)(
            kept.string(0),
            abi::fmi2CoSimulation,
            kept.string(1),
            kept.string(2),
            kept.callbacks.as_ptr(),
            fmi_bool(visible),
            fmi_bool(logging_on),
        )
    };
    let Some(component) = NonNull::new(component) else {
        return Err(fail(ImportErrorKind::Instantiate {
            instance: name.to_string(),
            guid: spec.guid.to_string(),
            messages: log.records(),
        }));
    };
    std::mem::forget(slot);

    Ok(Instance {
        component,
        id: NEXT_INSTANCE_ID.fetch_add(1, Ordering::Relaxed),
        name: name.to_string(),
        capabilities: spec.co_simulation.clone(),
        log,
        dead_states: Arc::new(Mutex::new(Vec::new())),
        keep: Some(kept),
        shared,
    })
}

/// Gives back an instance count taken by `instantiate` if instantiation fails.
struct LiveSlot<'a>(&'a Shared);

impl Drop for LiveSlot<'_> {
    fn drop(&mut self) {
        self.0.live_instances.fetch_sub(1, Ordering::AcqRel);
    }
}

/// What must stay at a fixed address for as long as the FMU holds the component: the
/// callback struct, the logger environment it points at, and the strings passed to
/// fmi2Instantiate. Held as raw pointers from `Box::into_raw`/`CString::into_raw` rather
/// than as owners, so moving the instance never retags memory the FMU still points into.
struct Kept {
    callbacks: NonNull<abi::fmi2CallbackFunctions>,
    env: NonNull<LoggerEnv>,
    strings: [*mut c_char; 3],
}

impl Kept {
    fn new(env: Box<LoggerEnv>, strings: [CString; 3]) -> Kept {
        let env = NonNull::from(Box::leak(env));
        let callbacks = Box::new(abi::fmi2CallbackFunctions {
            logger: Some(logger::callback()),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            // NULL: steps are synchronous, so fmi2DoStep never returns fmi2Pending.
            stepFinished: None,
            componentEnvironment: env.as_ptr().cast::<c_void>(),
        });
        Kept {
            callbacks: NonNull::from(Box::leak(callbacks)),
            env,
            strings: strings.map(CString::into_raw),
        }
    }

    fn string(&self, i: usize) -> *const c_char {
        self.strings[i]
    }
}

impl Drop for Kept {
    fn drop(&mut self) {
        // SAFETY: each pointer came from `Box::leak`/`CString::into_raw` in `Kept::new` and
        // is released exactly once, here; the FMU no longer uses them (fmi2FreeInstance has
        // returned, or fmi2Instantiate failed).
        unsafe {
            drop(Box::from_raw(self.callbacks.as_ptr()));
            drop(Box::from_raw(self.env.as_ptr()));
            for s in self.strings {
                drop(CString::from_raw(s));
            }
        }
    }
}

/// One co-simulation instance. Freed with `fmi2FreeInstance` on drop.
pub struct Instance {
    component: NonNull<c_void>,
    id: u64,
    name: String,
    capabilities: CoSimulation,
    log: Arc<InstanceLog>,
    /// FMU states dropped by their owners, waiting to be freed on this instance's thread.
    dead_states: Arc<Mutex<Vec<StatePtr>>>,
    /// `None` only after a fatal error, when it is leaked on purpose (see `Drop`).
    keep: Option<Kept>,
    // Last: the library must outlive everything above that points into it.
    shared: Arc<Shared>,
}

// SAFETY: FMI 2.0 asks for no thread affinity of an instance, only that the functions of one
// instance are not called concurrently (an FMU need not be thread safe per instance). Moving
// the instance to another thread keeps that, and `Instance` is deliberately not `Sync`, so
// its functions can only be called through one thread at a time. The pointers it holds (the
// component, and in `Kept` the callbacks, logger environment and strings) are owned by the
// instance; what it
// shares (`Shared`: the library and atomics, `InstanceLog`: behind a mutex) is `Sync`.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("component", &self.component)
            .finish_non_exhaustive()
    }
}

impl Instance {
    /// The instance name given to fmi2Instantiate.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// This instance's log: what the FMU reported through the logger callback, plus the
    /// master's notes about warnings. Shared, so it may be read from another thread.
    pub fn log(&self) -> &Arc<InstanceLog> {
        &self.log
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), CallError> {
        const F: &str = "fmi2SetDebugLogging";
        let owned = categories
            .iter()
            .map(|c| {
                CString::new(*c).map_err(|_| {
                    self.invalid(F, format!("category {c:?} contains a NUL character"))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let pointers: Vec<abi::fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `pointers` holds `len` NUL-terminated strings
            // kept alive by `owned` for the call.
            unsafe {
                (f.set_debug_logging)(c, fmi_bool(logging_on), pointers.len(), pointers.as_ptr())
            }
        })
    }

    /// `fmi2SetupExperiment`; `None` leaves the tolerance or stop time undefined.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), CallError> {
        self.call("fmi2SetupExperiment", |f, c| {
            // SAFETY: the instance invariants; all other arguments are plain values.
            unsafe {
                (f.setup_experiment)(
                    c,
                    fmi_bool(tolerance.is_some()),
                    tolerance.unwrap_or(0.0),
                    start_time,
                    fmi_bool(stop_time.is_some()),
                    stop_time.unwrap_or(0.0),
                )
            }
        })
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        // SAFETY: the instance invariants.
        self.call("fmi2EnterInitializationMode", |f, c| unsafe {
            (f.enter_initialization_mode)(c)
        })
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        // SAFETY: the instance invariants.
        self.call("fmi2ExitInitializationMode", |f, c| unsafe {
            (f.exit_initialization_mode)(c)
        })
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), CallError> {
        // SAFETY: the instance invariants.
        self.call("fmi2Terminate", |f, c| unsafe { (f.terminate)(c) })
    }

    /// `fmi2Reset`.
    pub fn reset(&mut self) -> Result<(), CallError> {
        // SAFETY: the instance invariants.
        self.call("fmi2Reset", |f, c| unsafe { (f.reset)(c) })
    }

    /// `fmi2DoStep` from `current_time` over `step_size`. fmi2Discard (the FMU could not
    /// complete the step) comes back as an error whose [`CallError::status`] says so; ask
    /// [`Instance::get_real_status`] for the last successful time.
    pub fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        no_set_fmu_state_prior: bool,
    ) -> Result<(), CallError> {
        self.call("fmi2DoStep", |f, c| {
            // SAFETY: the instance invariants; the other arguments are plain values.
            unsafe { (f.do_step)(c, current_time, step_size, fmi_bool(no_set_fmu_state_prior)) }
        })
    }

    /// `fmi2CancelStep`.
    pub fn cancel_step(&mut self) -> Result<(), CallError> {
        // SAFETY: the instance invariants.
        self.call("fmi2CancelStep", |f, c| unsafe { (f.cancel_step)(c) })
    }

    /// `fmi2GetStatus`.
    pub fn get_status(&self, kind: StatusKind) -> Result<Status, CallError> {
        const F: &str = "fmi2GetStatus";
        let mut raw = abi::fmi2OK;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `raw` is a valid out-pointer.
            unsafe { (f.get_status)(c, kind.to_raw(), &mut raw) }
        })?;
        Status::from_raw(raw).ok_or_else(|| {
            self.bad_output(F, format!("{raw} for {kind}, which is not an fmi2Status"))
        })
    }

    /// `fmi2GetRealStatus` (e.g. the last successful time after a discarded step).
    pub fn get_real_status(&self, kind: StatusKind) -> Result<f64, CallError> {
        let mut value = 0.0;
        self.call("fmi2GetRealStatus", |f, c| {
            // SAFETY: the instance invariants; `value` is a valid out-pointer.
            unsafe { (f.get_real_status)(c, kind.to_raw(), &mut value) }
        })?;
        Ok(value)
    }

    /// `fmi2GetIntegerStatus`.
    pub fn get_integer_status(&self, kind: StatusKind) -> Result<i32, CallError> {
        let mut value = 0;
        self.call("fmi2GetIntegerStatus", |f, c| {
            // SAFETY: the instance invariants; `value` is a valid out-pointer.
            unsafe { (f.get_integer_status)(c, kind.to_raw(), &mut value) }
        })?;
        Ok(value)
    }

    /// `fmi2GetBooleanStatus`.
    pub fn get_boolean_status(&self, kind: StatusKind) -> Result<bool, CallError> {
        let mut value = abi::fmi2False;
        self.call("fmi2GetBooleanStatus", |f, c| {
            // SAFETY: the instance invariants; `value` is a valid out-pointer.
            unsafe { (f.get_boolean_status)(c, kind.to_raw(), &mut value) }
        })?;
        Ok(value != abi::fmi2False)
    }

    /// `fmi2GetStringStatus`.
    pub fn get_string_status(&self, kind: StatusKind) -> Result<String, CallError> {
        const F: &str = "fmi2GetStringStatus";
        let mut value: abi::fmi2String = ptr::null();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `value` is a valid out-pointer.
            unsafe { (f.get_string_status)(c, kind.to_raw(), &mut value) }
        })?;
        if value.is_null() {
            return Err(self.bad_output(F, format!("NULL for {kind}")));
        }
        // SAFETY: a non-NULL string from a successful call, valid until the next call.
        let s = unsafe { CStr::from_ptr(value) };
        s.to_str()
            .map(str::to_owned)
            .map_err(|e| self.bad_output(F, format!("a string that is not UTF-8 ({e})")))
    }

    /// Calls one FMI function and turns its status into a `Result`.
    fn call(
        &self,
        function: &'static str,
        f: impl FnOnce(&Functions, abi::fmi2Component) -> abi::fmi2Status,
    ) -> Result<(), CallError> {
        if self.shared.fatal.load(Ordering::Acquire) {
            return Err(CallError::new(
                &self.name,
                function,
                CallErrorKind::AfterFatal,
            ));
        }
        let mark = self.log.next_seq();
        let raw = f(&self.shared.library().functions, self.component.as_ptr());
        self.check(function, raw, mark)
    }

    fn check(
        &self,
        function: &'static str,
        raw: abi::fmi2Status,
        mark: u64,
    ) -> Result<(), CallError> {
        let kind = match Status::from_raw(raw) {
            Some(Status::Ok) => return Ok(()),
            Some(Status::Warning) => {
                self.log
                    .note(Status::Warning, format!("{function} returned fmi2Warning"));
                return Ok(());
            }
            Some(status) => {
                if status == Status::Fatal {
                    self.shared.fatal.store(true, Ordering::Release);
                }
                CallErrorKind::Status {
                    status,
                    messages: self.fmu_messages_since(mark),
                }
            }
            None => CallErrorKind::InvalidStatus {
                raw,
                messages: self.fmu_messages_since(mark),
            },
        };
        Err(CallError::new(&self.name, function, kind))
    }

    fn fmu_messages_since(&self, mark: u64) -> Vec<super::LogRecord> {
        self.log
            .since(mark)
            .into_iter()
            .filter(|r| r.from_fmu)
            .collect()
    }

    fn same_len(&self, function: &'static str, vrs: usize, values: usize) -> Result<(), CallError> {
        if vrs == values {
            Ok(())
        } else {
            Err(self.invalid(
                function,
                format!("{vrs} value references but {values} values"),
            ))
        }
    }

    fn require(
        &self,
        function: &'static str,
        capable: bool,
        capability: &'static str,
    ) -> Result<(), CallError> {
        if capable {
            Ok(())
        } else {
            Err(CallError::new(
                &self.name,
                function,
                CallErrorKind::Unsupported { capability },
            ))
        }
    }

    fn invalid(&self, function: &'static str, what: String) -> CallError {
        CallError::new(&self.name, function, CallErrorKind::InvalidArgument(what))
    }

    fn bad_output(&self, function: &'static str, what: String) -> CallError {
        CallError::new(&self.name, function, CallErrorKind::BadOutput { what })
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.shared.fatal.load(Ordering::Acquire) {
            // FMI 2.0 allows not even fmi2FreeInstance after fmi2Fatal. The component is
            // abandoned, and what it may still point at is leaked rather than freed under it.
            if let Some(kept) = self.keep.take() {
                std::mem::forget(kept);
            }
        } else {
            self.free_dead_states();
            let functions = self.shared.library().functions;
            // SAFETY: the instance invariants; this is the component's last use.
            unsafe { (functions.free_instance)(self.component.as_ptr()) };
        }
        self.shared.live_instances.fetch_sub(1, Ordering::AcqRel);
    }
}
fn fmi_bool(b: bool) -> abi::fmi2Boolean {
    if b {
        abi::fmi2True
    } else {
        abi::fmi2False
    }
}
