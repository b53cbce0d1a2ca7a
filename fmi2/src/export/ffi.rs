//! The 34 FMI 2.0 co-simulation functions as generic Rust, one per C symbol, with the C
//! signatures of [`crate::abi`]. [`export_fmu!`](crate::export_fmu) forwards each
//! `#[no_mangle]` symbol to the function of the same name here.
//!
//! Raw pointers are turned into references in one place each (`in_slice`, `out_slice`,
//! `c_str`, `out_ptr`, `Instance::from_component`); everything after that is safe code.
//!
//! Every function here is `unsafe` for the same reason: its pointer arguments must satisfy
//! the FMI 2.0.4 contract of the C function it implements (arrays valid for the given length,
//! strings NUL-terminated, components and FMU states obtained from this FMU). NULL pointers
//! and foreign components or FMU states are detected and reported, not trusted.

// Matching on the standard's constants (fmi2Terminated, ...) by their C names.
#![allow(non_upper_case_globals)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::instance::{
    apply_start_values, check_integer, check_real, check_settable, decode_state, describe,
    encode_state, lookup, panic_message, CallResult, Failure, GlueState, Inner, Instance, LastStep,
    Saved, TIME_TOLERANCE_ULPS,
};
use super::logger::{Category, Logger, LOG_ALL};
use super::state::{Func, MachineState};
use super::{Experiment, InstantiateContext, Model, StepError};
use crate::abi::*;
use crate::vars::VarType;

// ---- pointer helpers -----------------------------------------------------------------------

/// `n` elements at `p` as a slice; NULL is an error unless `n == 0`.
///
/// # Safety
/// If `p` is non-NULL it must point to `n` initialized `T`s that stay valid and unmodified for
/// `'a`.
unsafe fn in_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p, n, what)?;
    // SAFETY: non-NULL, aligned and not overflowing isize (checked above); the caller
    // guarantees `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`; NULL is an error unless `n == 0`.
///
/// # Safety
/// If `p` is non-NULL it must point to `n` writable `T`s not aliased by anything else for `'a`.
unsafe fn out_slice<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p, n, what)?;
    // SAFETY: non-NULL, aligned and not overflowing isize (checked above); the caller
    // guarantees `n` writable, unaliased elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn check_array<T>(p: *const T, n: usize, what: &str) -> Result<(), Failure> {
    if p.is_null() {
        return Err(Failure::Error(format!(
            "argument {what} is NULL but its length is {n}"
        )));
    }
    if !p.is_aligned() {
        return Err(Failure::Error(format!("argument {what} is misaligned")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(Failure::Error(format!(
            "argument {what}: length {n} is impossible"
        )));
    }
    Ok(())
}

/// A single out-parameter.
///
/// # Safety
/// If `p` is non-NULL it must be valid for writing one `T`.
unsafe fn out_ptr<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    // SAFETY: forwarded contract; a one-element array is a single object.
    let s = unsafe { out_slice(p, 1, what) }?;
    Ok(&mut s[0])
}

/// A NUL-terminated string argument; `None` for NULL.
///
/// # Safety
/// If `p` is non-NULL it must point to a NUL-terminated string valid for `'a`.
unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a CStr> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL; the caller guarantees NUL termination and lifetime.
        Some(unsafe { CStr::from_ptr(p) })
    }
}

/// Runs `body` on the instance, or returns fmi2Error if the component pointer was NULL or
/// not ours (nothing can be logged then: the logger lives in the instance).
fn call<M: Model>(
    inst: Option<&Instance<M>>,
    func: Func,
    body: impl FnOnce(&mut Inner<M>, &Logger) -> CallResult,
) -> fmi2Status {
    match inst {
        Some(inst) => inst.call(func, body),
        None => fmi2Error,
    }
}

// ---- version, logging, lifecycle ----------------------------------------------------------

/// # Safety
/// None; `unsafe` only for a uniform signature.
pub unsafe fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// # Safety
/// None; `unsafe` only for a uniform signature.
pub unsafe fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`. With `nCategories == 0`, `loggingOn` applies to every category;
/// otherwise to the listed ones (`logAll` meaning all). An unknown category name is an
/// error. Errors and fatal errors are logged regardless.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::SetDebugLogging, |_, logger| {
        let on = logging_on != fmi2False;
        if n_categories == 0 {
            logger.set_all(on);
            return Ok(());
        }
        // SAFETY: the master passes `n_categories` string pointers.
        let names = unsafe { in_slice(categories, n_categories, "categories") }?;
        let mut parsed = Vec::with_capacity(names.len());
        for (i, &p) in names.iter().enumerate() {
            // SAFETY: each entry is NULL or a NUL-terminated string.
            let name = unsafe { c_str(p) }
                .ok_or_else(|| format!("categories[{i}] is NULL"))?
                .to_string_lossy();
            if name == LOG_ALL {
                parsed.extend(Category::ALL);
            } else {
                parsed.push(Category::from_name(&name).ok_or_else(|| {
                    format!(
                        "unknown log category '{name}' (this FMU has: {})",
                        super::LOG_CATEGORY_NAMES.join(", ")
                    )
                })?);
            }
        }
        for cat in parsed {
            logger.set(cat, on);
        }
        Ok(())
    })
}

/// `fmi2Instantiate`. Returns NULL (after logging through `functions->logger`, if any) for a
/// NULL or blank instance name, a fmuType other than co-simulation, a NULL or wrong GUID, a
/// model that fails to instantiate, or a start value the model rejects.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() || !functions.is_aligned() {
        // No logger to tell: the standard requires the callback struct.
        return ptr::null_mut();
    }
    // SAFETY: non-NULL and aligned; the master passes a valid fmi2CallbackFunctions. We copy
    // what we need, so it need not outlive this call.
    let functions = unsafe { *functions };
    // SAFETY: NULL or a NUL-terminated string, per the contract.
    let name = unsafe { c_str(instance_name) };
    let logger = Logger::new(
        functions.logger,
        functions.componentEnvironment,
        name.map(CStr::to_owned).unwrap_or_default(),
        logging_on != fmi2False,
    );
    let fail = |msg: &str| {
        logger.log(Category::StatusError, &format!("fmi2Instantiate: {msg}"));
        ptr::null_mut()
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<fmi2Component, String> {
        let name = name
            .ok_or("instanceName is NULL")?
            .to_str()
            .map_err(|_| "instanceName is not valid UTF-8".to_string())?;
        if name.trim().is_empty() {
            return Err("instanceName is empty; the standard requires a non-blank name".into());
        }
        if fmu_type != fmi2CoSimulation {
            return Err(match fmu_type {
                fmi2ModelExchange => "fmuType is fmi2ModelExchange, but this FMU only implements co-simulation (fmi2CoSimulation)".into(),
                t => format!("fmuType {t} is not a valid fmi2Type; this FMU implements fmi2CoSimulation"),
            });
        }
        // SAFETY: NULL or a NUL-terminated string, per the contract.
        let guid = unsafe { c_str(fmu_guid) }.ok_or("fmuGUID is NULL")?;
        if guid.to_bytes() != M::INFO.guid.as_bytes() {
            return Err(format!(
                "fmuGUID {} does not match this binary's GUID {} (modelDescription.xml and binary are from different builds)",
                guid.to_string_lossy(),
                M::INFO.guid
            ));
        }
        // SAFETY: NULL or a NUL-terminated string, per the contract.
        let location = match unsafe { c_str(fmu_resource_location) } {
            None => None,
            Some(s) => Some(
                s.to_str()
                    .map_err(|_| "fmuResourceLocation is not valid UTF-8".to_string())?,
            ),
        };
        let ctx = InstantiateContext::new(name, location, logger.clone())
            .with_visible(visible != fmi2False);
        let mut model =
            M::instantiate(&ctx).map_err(|e| format!("the model failed to instantiate: {e}"))?;
        apply_start_values(&mut model)?;
        let inner = Inner {
            glue: GlueState::new(),
            model,
            ctx,
            states: Default::default(),
            strings: Vec::new(),
        };
        let inst = Instance::new(logger.clone(), inner);
        Ok(Box::into_raw(inst).cast())
    }));
    match outcome {
        Ok(Ok(c)) => c,
        Ok(Err(msg)) => fail(&msg),
        Err(payload) => {
            logger.log(
                Category::StatusFatal,
                &format!(
                    "fmi2Instantiate: panic: {}",
                    panic_message(payload.as_ref())
                ),
            );
            ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still owns. Ignores NULL
/// and pointers that are not ours; refuses (logging an error) while another call is running
/// on the instance, leaking it rather than freeing memory in use.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation); `c` must not be used afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { Instance::<M>::from_component(c) }) else {
        return;
    };
    if inst.is_busy() {
        inst.logger().log(
            Category::StatusError,
            "fmi2FreeInstance: called while another call on this instance is running; not freed",
        );
        return;
    }
    // SAFETY: `c` came from `Box::into_raw` in `instantiate` (the magic matched) and the
    // master hands ownership back here.
    let mut boxed = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
    boxed.invalidate();
    let logger = boxed.logger().clone();
    if let Err(payload) = catch_unwind(AssertUnwindSafe(move || drop(boxed))) {
        logger.log(
            Category::StatusFatal,
            &format!(
                "fmi2FreeInstance: panic while dropping the model: {}",
                panic_message(payload.as_ref())
            ),
        );
    }
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::SetupExperiment, |inner, _| {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite").into());
        }
        let tolerance = if tolerance_defined != fmi2False {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(format!("tolerance = {tolerance} must be finite and > 0").into());
            }
            Some(tolerance)
        } else {
            None
        };
        let stop_time = if stop_time_defined != fmi2False {
            if !stop_time.is_finite() || stop_time < start_time {
                return Err(format!(
                    "stopTime = {stop_time} must be finite and >= startTime = {start_time}"
                )
                .into());
            }
            Some(stop_time)
        } else {
            None
        };
        let exp = Experiment {
            start_time,
            stop_time,
            tolerance,
        };
        inner.model.setup_experiment(&exp)?;
        inner.glue.experiment = exp;
        inner.glue.time = start_time;
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::EnterInitializationMode, |inner, _| {
        inner.model.enter_initialization()?;
        inner.glue.time = inner.glue.experiment.start_time;
        inner.glue.machine = MachineState::InitializationMode;
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::ExitInitializationMode, |inner, _| {
        inner.model.exit_initialization()?;
        inner.glue.machine = MachineState::StepComplete;
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::Terminate, |inner, _| {
        inner.model.terminate()?;
        inner.glue.machine = MachineState::Terminated;
        Ok(())
    })
}

/// `fmi2Reset`: back to `instantiated` with start values applied again. FMU states stay
/// valid (they belong to the instance, not to one run); logging settings are kept.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::Reset, |inner, _| {
        inner.model.reset(&inner.ctx)?;
        apply_start_values(&mut inner.model)?;
        inner.glue = GlueState::new();
        inner.strings.clear();
        Ok(())
    })
}

// ---- get / set ----------------------------------------------------------------------------

/// Shared shape of the four getters: look every value reference up, then read it.
///
/// # Safety
/// `vr` and `value` valid for `nvr` elements (or NULL, reported).
unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    func: Func,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    read: impl Fn(&Inner<M>, &crate::vars::VarDesc) -> Result<T, String>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, func, |inner, _| {
        // SAFETY: the master passes `nvr` value references and `nvr` writable values.
        let vrs = unsafe { in_slice(vr, nvr, "vr") }?;
        // SAFETY: as above.
        let out = unsafe { out_slice(value, nvr, "value") }?;
        for (slot, &r) in out.iter_mut().zip(vrs) {
            let var = lookup::<M>(r, ty)?;
            *slot = read(inner, var).map_err(|e| format!("{}: {e}", describe(var)))?;
        }
        Ok(())
    })
}

/// Shared shape of the four setters: every value is looked up and checked (type, state,
/// finiteness, range, ...) before any is applied, so a rejected call changes nothing in
/// the model.
///
/// # Safety
/// `vr` and `value` valid for `nvr` elements (or NULL, reported).
unsafe fn set_values<M: Model, T: Copy, V>(
    c: fmi2Component,
    (func, ty): (Func, VarType),
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(&crate::vars::VarDesc, T) -> Result<V, String>,
    write: impl Fn(&mut M, u32, V) -> Result<(), String>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, func, |inner, _| {
        // SAFETY: the master passes `nvr` value references and `nvr` values.
        let vrs = unsafe { in_slice(vr, nvr, "vr") }?;
        // SAFETY: as above.
        let vals = unsafe { in_slice(value, nvr, "value") }?;
        let state = inner.glue.machine;
        // Check everything, then write: two passes rather than a list of checked values, so
        // that a call (every step, for every input) allocates nothing.
        for (&r, &x) in vrs.iter().zip(vals) {
            let var = lookup::<M>(r, ty)?;
            check_settable(var, state)?;
            convert(var, x)?;
        }
        for (&r, &x) in vrs.iter().zip(vals) {
            let var = lookup::<M>(r, ty)?;
            let x = convert(var, x)?;
            write(&mut inner.model, var.vr, x).map_err(|e| format!("{}: {e}", describe(var)))?;
        }
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, _>(c, Func::GetReal, VarType::Real, vr, nvr, value, |i, v| {
            // The independent variable is the glue's own clock; the model needn't track it.
            if v.causality == crate::vars::Causality::Independent {
                Ok(i.glue.time)
            } else {
                i.model.get_real(v.vr)
            }
        })
    }
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, _>(
            c,
            Func::GetInteger,
            VarType::Integer,
            vr,
            nvr,
            value,
            |i, v| i.model.get_integer(v.vr),
        )
    }
}

/// Writes exactly fmi2True or fmi2False.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, _>(
            c,
            Func::GetBoolean,
            VarType::Boolean,
            vr,
            nvr,
            value,
            |i, v| {
                i.model
                    .get_boolean(v.vr)
                    .map(|b| if b { fmi2True } else { fmi2False })
            },
        )
    }
}

/// The returned pointers stay valid until the next fmi2GetString or fmi2Reset on this
/// instance (the standard asks for "until the next call"; this is longer).
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetString, |inner, _| {
        // SAFETY: the master passes `nvr` value references and `nvr` writable pointers.
        let vrs = unsafe { in_slice(vr, nvr, "vr") }?;
        // SAFETY: as above.
        let out = unsafe { out_slice(value, nvr, "value") }?;
        inner.strings.clear();
        for &r in vrs {
            let var = lookup::<M>(r, VarType::String)?;
            let s = inner
                .model
                .get_string(r)
                .map_err(|e| format!("{}: {e}", describe(var)))?;
            let s = CString::new(s)
                .map_err(|_| format!("{}: the model's value contains a NUL byte", describe(var)))?;
            inner.strings.push(s);
        }
        // Pointers are taken only after the vector stopped growing; moving a CString
        // inside the vector does not move its heap buffer anyway.
        for (slot, s) in out.iter_mut().zip(&inner.strings) {
            *slot = s.as_ptr();
        }
        Ok(())
    })
}

/// Rejects NaN, ±inf, and values outside the variable's `min`/`max`.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2Real, f64>(
            c,
            (Func::SetReal, VarType::Real),
            vr,
            nvr,
            value,
            |var, x| check_real(var, x).map(|()| x),
            |m, r, x| m.set_real(r, x),
        )
    }
}

/// Rejects values outside the variable's `min`/`max`.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2Integer, i32>(
            c,
            (Func::SetInteger, VarType::Integer),
            vr,
            nvr,
            value,
            |var, x| check_integer(var, x).map(|()| x),
            |m, r, x| m.set_integer(r, x),
        )
    }
}

/// Any nonzero value is true: fmi2Boolean is a C `int`, and C code routinely produces
/// "true" as nonzero values other than 1 (the Reference FMUs read it the same way).
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2Boolean, bool>(
            c,
            (Func::SetBoolean, VarType::Boolean),
            vr,
            nvr,
            value,
            |_, x| Ok(x != fmi2False),
            |m, r, x| m.set_boolean(r, x),
        )
    }
}

/// Rejects NULL elements and strings that are not UTF-8.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let convert = |var: &crate::vars::VarDesc, p: fmi2String| {
        // SAFETY: each element is NULL or a NUL-terminated string, per the contract.
        let s = unsafe { c_str(p) }
            .ok_or_else(|| format!("{}: the string pointer is NULL", describe(var)))?;
        s.to_str()
            .map(str::to_string)
            .map_err(|_| format!("{}: the value is not valid UTF-8", describe(var)))
    };
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2String, String>(
            c,
            (Func::SetString, VarType::String),
            vr,
            nvr,
            value,
            convert,
            |m, r, s| m.set_string(r, &s),
        )
    }
}

// ---- FMU states ---------------------------------------------------------------------------

fn state_key(s: fmi2FMUstate) -> usize {
    s as usize
}

fn unknown_state(what: &str) -> Failure {
    Failure::Error(format!(
        "{what} is not an FMU state of this instance (never returned by it, or already freed)"
    ))
}

type States<M> = std::collections::BTreeMap<usize, Box<Saved<M>>>;

/// The state `*slot` names, `None` if `*slot` is NULL (the master wants a new one), or an
/// error if it names none of this instance's states.
fn reused_state<M>(
    states: &mut States<M>,
    slot: fmi2FMUstate,
) -> Result<Option<&mut Saved<M>>, Failure> {
    if slot.is_null() {
        return Ok(None);
    }
    states
        .get_mut(&state_key(slot))
        .map(|b| Some(&mut **b))
        .ok_or_else(|| unknown_state("*FMUstate (neither NULL nor a previous state)"))
}

/// Moves `saved` to the heap, registers it, and returns its handle.
fn new_state<M>(states: &mut States<M>, saved: Saved<M>) -> fmi2FMUstate {
    let mut boxed = Box::new(saved);
    // The handle is only ever used as a key, never dereferenced.
    let handle: fmi2FMUstate = ptr::from_mut::<Saved<M>>(&mut *boxed).cast();
    states.insert(state_key(handle), boxed);
    handle
}

/// `fmi2GetFMUstate`: `*FMUstate == NULL` allocates a new state; otherwise it must be a state
/// of this instance, which is overwritten in place (as the standard suggests).
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetFMUstate, |inner, _| {
        // SAFETY: the master passes a writable fmi2FMUstate slot.
        let slot = unsafe { out_ptr(state, "FMUstate") }?;
        let Inner {
            glue,
            model,
            states,
            ..
        } = inner;
        match reused_state(states, *slot)? {
            Some(old) => {
                old.glue = *glue;
                old.model.clone_from(model);
            }
            None => {
                *slot = new_state(
                    states,
                    Saved {
                        glue: *glue,
                        model: model.clone(),
                    },
                );
            }
        }
        Ok(())
    })
}

/// `fmi2SetFMUstate`: restores time, state-machine state, experiment and model exactly.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::SetFMUstate, |inner, _| {
        if state.is_null() {
            return Err("argument FMUstate is NULL".to_string().into());
        }
        let saved = inner
            .states
            .get(&state_key(state))
            .ok_or_else(|| unknown_state("FMUstate"))?;
        inner.glue = saved.glue;
        inner.model.clone_from(&saved.model);
        Ok(())
    })
}

/// `fmi2FreeFMUstate`: `*FMUstate == NULL` is a no-op; afterwards `*FMUstate` is NULL.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::FreeFMUstate, |inner, _| {
        // SAFETY: the master passes a writable fmi2FMUstate slot.
        let slot = unsafe { out_ptr(state, "FMUstate") }?;
        if slot.is_null() {
            return Ok(());
        }
        inner
            .states
            .remove(&state_key(*slot))
            .ok_or_else(|| unknown_state("*FMUstate"))?;
        *slot = ptr::null_mut();
        Ok(())
    })
}

fn serialized<M: Model>(inner: &Inner<M>, state: fmi2FMUstate) -> Result<Vec<u8>, Failure> {
    if state.is_null() {
        return Err(Failure::Error("argument FMUstate is NULL".into()));
    }
    let saved = inner
        .states
        .get(&state_key(state))
        .ok_or_else(|| unknown_state("FMUstate"))?;
    Ok(encode_state(&saved.glue, &saved.model))
}

/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::SerializedFMUstateSize, |inner, _| {
        // SAFETY: the master passes a writable size_t.
        let out = unsafe { out_ptr(size, "size") }?;
        *out = serialized(inner, state)?.len();
        Ok(())
    })
}

/// `size` must be exactly what fmi2SerializedFMUstateSize reported.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::SerializeFMUstate, |inner, _| {
        let bytes = serialized(inner, state)?;
        if size != bytes.len() {
            return Err(format!(
                "size = {size}, but this state serializes to {} bytes (see fmi2SerializedFMUstateSize)",
                bytes.len()
            )
            .into());
        }
        // SAFETY: the master passes a buffer of `size` writable bytes.
        let out = unsafe { out_slice(serialized_state.cast::<u8>(), size, "serializedState") }?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

/// Checks magic, format version, length, checksum, GUID and the model's layout version
/// before decoding; any mismatch or trailing byte is an error and `*FMUstate` is untouched.
/// `*FMUstate == NULL` allocates; otherwise it must be a state of this instance, which is
/// overwritten.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn de_serialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::DeSerializeFMUstate, |inner, _| {
        // SAFETY: the master passes a writable fmi2FMUstate slot.
        let slot = unsafe { out_ptr(state, "FMUstate") }?;
        // SAFETY: the master passes `size` readable bytes.
        let bytes = unsafe { in_slice(serialized_state.cast::<u8>(), size, "serializedState") }?;
        let saved =
            decode_state(bytes, &inner.model).map_err(|e| format!("cannot deserialize: {e}"))?;
        match reused_state(&mut inner.states, *slot)? {
            Some(old) => *old = saved,
            None => *slot = new_state(&mut inner.states, saved),
        }
        Ok(())
    })
}

// ---- unsupported capabilities -------------------------------------------------------------

/// Always fmi2Error (after the state check): `providesDirectionalDerivative="false"`.
///
/// # Safety
/// None beyond the component pointer; the other arguments are not read.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetDirectionalDerivative, |_, _| {
        Err(
            "not supported: this FMU declares providesDirectionalDerivative=\"false\""
                .to_string()
                .into(),
        )
    })
}

/// Always fmi2Error (after the state check): `canInterpolateInputs="false"`.
///
/// # Safety
/// None beyond the component pointer; the other arguments are not read.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::SetRealInputDerivatives, |_, _| {
        Err("not supported: this FMU declares canInterpolateInputs=\"false\"; inputs are held constant over a step"
            .to_string()
            .into())
    })
}

/// Always fmi2Error (after the state check): `maxOutputDerivativeOrder="0"`.
///
/// # Safety
/// None beyond the component pointer; the other arguments are not read.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetRealOutputDerivatives, |_, _| {
        Err(
            "not supported: this FMU declares maxOutputDerivativeOrder=\"0\""
                .to_string()
                .into(),
        )
    })
}

/// Always fmi2Error: the table allows it only in stepInProgress, which never occurs because
/// fmi2DoStep never returns fmi2Pending (`canRunAsynchronuously="false"`).
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract. The state check rejects the call in every state, with a
    // message saying why; the body is unreachable but written out for completeness.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::CancelStep, |_, _| {
        Err("not supported: canRunAsynchronuously=\"false\""
            .to_string()
            .into())
    })
}

// ---- stepping -----------------------------------------------------------------------------

/// `fmi2DoStep`. `communicationStepSize` must be finite and > 0; `currentCommunicationPoint`
/// must equal the FMU's time within [`TIME_TOLERANCE_ULPS`]; with a stop time the step must
/// not end past it (same tolerance). After a completed step the FMU's time is
/// `currentCommunicationPoint + communicationStepSize`, computed like the master computes
/// it, so the two clocks cannot drift apart.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    let t = current_communication_point;
    let h = communication_step_size;
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::DoStep, |inner, _| {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h} must be finite and > 0").into());
        }
        if !t.is_finite() {
            return Err(format!("currentCommunicationPoint = {t} is not finite").into());
        }
        let now = inner.glue.time;
        let tol = TIME_TOLERANCE_ULPS * f64::EPSILON * now.abs().max(h.abs()).max(1.0);
        if (t - now).abs() > tol {
            return Err(format!(
                "currentCommunicationPoint = {t:?} but the FMU's time is {now:?} \
                 (difference {:e} exceeds the tolerance {tol:e}); steps must be contiguous",
                t - now
            )
            .into());
        }
        let end = t + h;
        if let Some(stop) = inner.glue.experiment.stop_time {
            let tol = TIME_TOLERANCE_ULPS * f64::EPSILON * stop.abs().max(h.abs()).max(1.0);
            if end > stop + tol {
                return Err(format!(
                    "the step would end at {end:?}, past stopTime = {stop:?} set by fmi2SetupExperiment"
                )
                .into());
            }
        }
        match inner.model.do_step(t, h) {
            Ok(()) => {
                inner.glue.time = end;
                inner.glue.last_step = LastStep::Ok;
                Ok(())
            }
            Err(StepError::Discard(m)) => {
                inner.glue.machine = MachineState::StepFailed;
                inner.glue.last_step = LastStep::Discard;
                Err(Failure::Discard(format!(
                    "step from t={t:?} with h={h:?} rejected: {m}"
                )))
            }
            Err(StepError::Terminate(m)) => {
                inner.glue.machine = MachineState::StepFailed;
                inner.glue.last_step = LastStep::Discard;
                inner.glue.terminate_requested = true;
                Err(Failure::Discard(format!(
                    "the model requests the end of the simulation at t={t:?}: {m}"
                )))
            }
            Err(StepError::Error(m)) => Err(Failure::Error(format!(
                "step from t={t:?} with h={h:?} failed: {m}"
            ))),
        }
    })
}

// ---- status queries -----------------------------------------------------------------------

fn kind_name(kind: fmi2StatusKind) -> Result<&'static str, Failure> {
    match kind {
        fmi2DoStepStatus => Ok("fmi2DoStepStatus"),
        fmi2PendingStatus => Ok("fmi2PendingStatus"),
        fmi2LastSuccessfulTime => Ok("fmi2LastSuccessfulTime"),
        fmi2Terminated => Ok("fmi2Terminated"),
        k => Err(Failure::Error(format!("{k} is not a valid fmi2StatusKind"))),
    }
}

/// The standard: "If a status is required which cannot be retrieved by the slave it returns
/// fmi2Discard."
fn not_available(kind: fmi2StatusKind, getter: &str) -> CallResult {
    let name = kind_name(kind)?;
    Err(Failure::Discard(format!(
        "{name} is not available through {getter}"
    )))
}

/// `fmi2DoStepStatus`: the status of the last fmi2DoStep (fmi2OK, or fmi2Discard if it was
/// rejected); fmi2Discard if no step has been made. The standard defines it for asynchronous
/// steps, which this FMU never makes; reporting the last synchronous step is the meaningful
/// answer. `fmi2PendingStatus` is never available (no step is ever pending).
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetStatus, |inner, _| {
        // SAFETY: the master passes a writable fmi2Status.
        let out = unsafe { out_ptr(value, "value") }?;
        match kind {
            fmi2DoStepStatus => match inner.glue.last_step {
                LastStep::None => Err(Failure::Discard(
                    "fmi2DoStepStatus: no fmi2DoStep has been made yet".into(),
                )),
                LastStep::Ok => {
                    *out = fmi2OK;
                    Ok(())
                }
                LastStep::Discard => {
                    *out = fmi2Discard;
                    Ok(())
                }
            },
            fmi2PendingStatus => Err(Failure::Discard(
                "fmi2PendingStatus: no step is pending (canRunAsynchronuously=\"false\")".into(),
            )),
            k => not_available(k, "fmi2GetStatus"),
        }
    })
}

/// `fmi2LastSuccessfulTime`: the end of the last completed step (the start time before the
/// first step). Other kinds: fmi2Discard.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetRealStatus, |inner, _| {
        // SAFETY: the master passes a writable fmi2Real.
        let out = unsafe { out_ptr(value, "value") }?;
        match kind {
            fmi2LastSuccessfulTime => {
                *out = inner.glue.time;
                Ok(())
            }
            k => not_available(k, "fmi2GetRealStatus"),
        }
    })
}

/// No integer status kind exists in FMI 2.0: always fmi2Discard (fmi2Error for an invalid kind).
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetIntegerStatus, |_, _| {
        // SAFETY: the master passes a writable fmi2Integer.
        unsafe { out_ptr(value, "value") }?;
        not_available(kind, "fmi2GetIntegerStatus")
    })
}

/// `fmi2Terminated`: whether the model asked to end the simulation (see
/// [`StepError::Terminate`]). Other kinds: fmi2Discard.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetBooleanStatus, |inner, _| {
        // SAFETY: the master passes a writable fmi2Boolean.
        let out = unsafe { out_ptr(value, "value") }?;
        match kind {
            fmi2Terminated => {
                *out = if inner.glue.terminate_requested {
                    fmi2True
                } else {
                    fmi2False
                };
                Ok(())
            }
            k => not_available(k, "fmi2GetBooleanStatus"),
        }
    })
}

/// `fmi2PendingStatus` describes a running asynchronous step, of which there never is one:
/// fmi2Discard, as for every other kind.
///
/// # Safety
/// FMI 2.0 contract (see the module documentation).
pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    let inst = unsafe { Instance::<M>::from_component(c) };
    call(inst, Func::GetStringStatus, |_, _| {
        // SAFETY: the master passes a writable fmi2String.
        unsafe { out_ptr(value, "value") }?;
        match kind {
            fmi2PendingStatus => Err(Failure::Discard(
                "fmi2PendingStatus: no step is pending (canRunAsynchronuously=\"false\")".into(),
            )),
            k => not_available(k, "fmi2GetStringStatus"),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_strings_match_the_abi() {
        // SAFETY: both return pointers to static NUL-terminated strings.
        let (tp, v) = unsafe {
            (
                CStr::from_ptr(get_types_platform()),
                CStr::from_ptr(get_version()),
            )
        };
        assert_eq!(tp.to_str(), Ok(TYPES_PLATFORM));
        assert_eq!(v.to_str(), Ok(VERSION));
    }
}
