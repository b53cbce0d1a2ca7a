//! The heap object behind an `fmi2Component`, the call wrapper every entry point goes
//! through, and the serialized FMU-state format.

use std::collections::BTreeMap;
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, TryLockError};

use super::codec::{fnv1a64, DecodeError, Decoder, Encoder};
use super::logger::{Category, Logger};
use super::state::{may_set, Func, MachineState};
use super::{Experiment, InstantiateContext, Model};
use crate::abi::{
    fmi2Component, fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK, fmi2Status, fmi2Warning,
};
use crate::vars::{StartValue, VarDesc, VarType};

/// How far `currentCommunicationPoint` may be from the FMU's own time, in units of
/// `f64::EPSILON * max(|time|, |h|, 1)`. A master that accumulates `t += h` matches us exactly
/// (we also compute `t + h`); one that computes `t0 + n*h` differs by at most ~2 ulps of `t`.
/// 4 covers both while still catching a skipped or repeated step for any `h` above a few ulps.
pub const TIME_TOLERANCE_ULPS: f64 = 4.0;

/// First bytes of every serialized FMU state.
pub const STATE_MAGIC: [u8; 8] = *b"RSFMI2ST";
/// Version of the framing written around a model's state (not of the model's own layout,
/// which is [`Model::STATE_VERSION`]).
pub const FORMAT_VERSION: u32 = 1;

/// Errors a call body reports; the wrapper logs them and sets the state.
pub(crate) enum Failure {
    /// fmi2Error: the instance goes to state `error`.
    Error(String),
    /// fmi2Discard: the state is whatever the body set.
    Discard(String),
}

pub(crate) type CallResult = Result<(), Failure>;

impl From<String> for Failure {
    fn from(m: String) -> Self {
        Failure::Error(m)
    }
}

/// Outcome of the last `fmi2DoStep`, for `fmi2GetStatus(fmi2DoStepStatus)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LastStep {
    None,
    Ok,
    Discard,
}

/// The glue's own part of an instance's state: saved and restored with FMU states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GlueState {
    pub machine: MachineState,
    /// The FMU's time: the start time until the first step, then the end of the last
    /// completed step.
    pub time: f64,
    pub experiment: Experiment,
    pub last_step: LastStep,
    pub terminate_requested: bool,
}

impl GlueState {
    pub fn new() -> Self {
        GlueState {
            machine: MachineState::Instantiated,
            time: 0.0,
            experiment: Experiment::default(),
            last_step: LastStep::None,
            terminate_requested: false,
        }
    }

    fn encode(&self, e: &mut Encoder) {
        e.u8(self.machine.to_code());
        e.f64(self.time);
        e.f64(self.experiment.start_time);
        e.put(&self.experiment.stop_time);
        e.put(&self.experiment.tolerance);
        e.u8(match self.last_step {
            LastStep::None => 0,
            LastStep::Ok => 1,
            LastStep::Discard => 2,
        });
        e.bool(self.terminate_requested);
    }

    fn decode(d: &mut Decoder<'_>) -> Result<Self, DecodeError> {
        let at = d.position();
        let code = d.u8()?;
        let machine = MachineState::from_code(code)
            .ok_or_else(|| DecodeError::new(at, format!("invalid state-machine code {code}")))?;
        let finite = |d: &mut Decoder<'_>, what: &str| -> Result<f64, DecodeError> {
            let at = d.position();
            let x = d.f64()?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(DecodeError::new(at, format!("{what} {x} is not finite")))
            }
        };
        let time = finite(d, "time")?;
        let start_time = finite(d, "start time")?;
        let stop_time = d.get::<Option<f64>>()?;
        let tolerance = d.get::<Option<f64>>()?;
        let at = d.position();
        let last_step = match d.u8()? {
            0 => LastStep::None,
            1 => LastStep::Ok,
            2 => LastStep::Discard,
            b => return Err(DecodeError::new(at, format!("invalid last-step code {b}"))),
        };
        let terminate_requested = d.bool()?;
        Ok(GlueState {
            machine,
            time,
            experiment: Experiment {
                start_time,
                stop_time,
                tolerance,
            },
            last_step,
            terminate_requested,
        })
    }
}

/// An FMU state (`fmi2FMUstate` points at one). Owned by the instance that made it.
pub(crate) struct Saved<M> {
    pub glue: GlueState,
    pub model: M,
}

/// Everything mutable about an instance, behind the instance's mutex.
pub(crate) struct Inner<M> {
    pub glue: GlueState,
    pub model: M,
    pub ctx: InstantiateContext,
    /// FMU states of this instance, keyed by the address handed to the master. The master's
    /// pointer is only ever compared against these keys, never dereferenced, so a stale or
    /// foreign `fmi2FMUstate` is an error instead of undefined behaviour. Freed with the
    /// instance (fmi2FreeInstance releases everything the instance allocated).
    pub states: BTreeMap<usize, Box<Saved<M>>>,
    /// Backing store of the strings returned by the last fmi2GetString.
    pub strings: Vec<CString>,
}

/// The object an `fmi2Component` points to.
#[repr(C)]
pub(crate) struct Instance<M: Model> {
    /// Must stay the first field: it is read through the raw component pointer before the
    /// pointer is trusted to be an `Instance<M>`.
    magic: u64,
    /// Outside the mutex so failures can be reported even when the lock can't be taken.
    logger: Logger,
    inner: Mutex<Inner<M>>,
}

/// Identifies instances of `M` specifically, so a component of another FMU that uses this
/// same glue (loaded in the same process) is rejected rather than misinterpreted.
fn instance_magic<M: Model>() -> u64 {
    const TAG: u64 = u64::from_le_bytes(*b"FMI2INST");
    TAG ^ fnv1a64(M::INFO.guid.as_bytes())
        ^ fnv1a64(M::INFO.model_identifier.as_bytes()).rotate_left(21)
        ^ (std::mem::size_of::<Instance<M>>() as u64).rotate_left(42)
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger, inner: Inner<M>) -> Box<Self> {
        Box::new(Instance {
            magic: instance_magic::<M>(),
            logger,
            inner: Mutex::new(inner),
        })
    }

    /// The instance behind `c`, if `c` looks like one of ours.
    ///
    /// Catches NULL, misaligned pointers, and pointers to anything whose first 8 bytes are
    /// not our magic (another FMU's instance, a freed-and-reused block, most garbage). It
    /// cannot make reading through a pointer to unmapped memory safe: that still faults, as in
    /// any C FMU.
    ///
    /// # Safety
    /// `c` must be NULL or point to at least 8 readable bytes; if those hold our magic, it must
    /// be a live instance created by [`Instance::new`] for this `M`.
    pub unsafe fn from_component<'a>(c: fmi2Component) -> Option<&'a Instance<M>> {
        if c.is_null() || !c.cast::<Instance<M>>().is_aligned() {
            return None;
        }
        // SAFETY: non-NULL and aligned for `Instance<M>` (hence for its leading u64); the
        // caller guarantees 8 readable bytes.
        let magic = unsafe { c.cast::<u64>().read() };
        if magic != instance_magic::<M>() {
            return None;
        }
        // SAFETY: the magic matches, so by the caller's contract this is a live Instance<M>.
        // Only shared references are created; mutation goes through the mutex.
        Some(unsafe { &*c.cast::<Instance<M>>() })
    }

    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    /// Whether another call is running on this instance right now (which FMI forbids).
    pub fn is_busy(&self) -> bool {
        matches!(self.inner.try_lock(), Err(TryLockError::WouldBlock))
    }

    /// Clears the magic so a later call with this (dangling) pointer is likely rejected.
    pub fn invalidate(&mut self) {
        // SAFETY: `self.magic` is a valid, aligned, exclusively borrowed u64. A volatile
        // write keeps the compiler from dropping a store that precedes deallocation.
        unsafe { std::ptr::write_volatile(&mut self.magic, 0) };
    }

    /// Runs `body` for `func` with the state-machine check, logging, state transitions on
    /// failure, and panic containment shared by every entry point.
    pub fn call(
        &self,
        func: Func,
        body: impl FnOnce(&mut Inner<M>, &Logger) -> CallResult,
    ) -> fmi2Status {
        let logger = &self.logger;
        let name = func.name();
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let mut guard = match self.inner.try_lock() {
                Ok(g) => g,
                Err(TryLockError::WouldBlock) => {
                    logger.log(
                        Category::StatusError,
                        &format!(
                            "{name}: called while another call on this instance is running; \
                             FMI 2.0 allows one call at a time per instance"
                        ),
                    );
                    return fmi2Error;
                }
                Err(TryLockError::Poisoned(_)) => {
                    logger.log(
                        Category::StatusFatal,
                        &format!(
                            "{name}: the instance is in state fatal (a previous call panicked); \
                             only fmi2FreeInstance is allowed"
                        ),
                    );
                    return fmi2Fatal;
                }
            };
            let inner = &mut *guard;
            let state = inner.glue.machine;
            if state == MachineState::Fatal {
                logger.log(
                    Category::StatusFatal,
                    &format!(
                        "{name}: the instance is in state fatal; only fmi2FreeInstance is allowed"
                    ),
                );
                return fmi2Fatal;
            }
            if !func.allowed_in(state) {
                logger.log(
                    Category::StatusError,
                    &format!(
                        "{name}: not allowed in state {} (allowed in: {})",
                        state.name(),
                        func.allowed_states()
                    ),
                );
                inner.glue.machine = MachineState::Error;
                return fmi2Error;
            }
            logger.take_warned();
            match body(inner, logger) {
                Ok(()) if logger.take_warned() => fmi2Warning,
                Ok(()) => fmi2OK,
                Err(Failure::Discard(m)) => {
                    logger.log(Category::StatusDiscard, &format!("{name}: {m}"));
                    fmi2Discard
                }
                Err(Failure::Error(m)) => {
                    logger.log(Category::StatusError, &format!("{name}: {m}"));
                    inner.glue.machine = MachineState::Error;
                    fmi2Error
                }
            }
        }));
        outcome.unwrap_or_else(|payload| {
            // The unwind poisoned the mutex, which alone keeps the instance fatal; recording the
            // state as well keeps a state-machine check that ignores poisoning correct.
            if let Err(TryLockError::Poisoned(p)) = self.inner.try_lock() {
                p.into_inner().glue.machine = MachineState::Fatal;
            }
            logger.log(
                Category::StatusFatal,
                &format!(
                    "{name}: panic: {}; the instance is now fatal, only fmi2FreeInstance is allowed",
                    panic_message(payload.as_ref())
                ),
            );
            fmi2Fatal
        })
    }
}

/// The text of a panic payload (`panic!` produces `&str` or `String`).
pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}

// ---- variable lookup and value checks -------------------------------------------------------

/// The variable with value reference `vr` of base type `ty`, or an error naming what `vr`
/// is instead.
pub(crate) fn lookup<M: Model>(vr: u32, ty: VarType) -> Result<&'static VarDesc, String> {
    if let Some(v) = M::INFO.find(vr, ty) {
        return Ok(v);
    }
    let other = M::INFO.variables.iter().find(|v| v.vr == vr);
    Err(match other {
        Some(v) => format!(
            "value reference {vr} is not a {ty} variable of this FMU (it is the {} variable '{}')",
            v.var_type, v.name
        ),
        None => format!("value reference {vr} is not a {ty} variable of this FMU"),
    })
}

/// `name (vr N)` for messages.
pub(crate) fn describe(v: &VarDesc) -> String {
    format!("variable '{}' (vr {})", v.name, v.vr)
}

pub(crate) fn check_real(v: &VarDesc, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("{}: value {x} is not finite", describe(v)));
    }
    check_range(v, x, || x.to_string())
}

pub(crate) fn check_integer(v: &VarDesc, i: i32) -> Result<(), String> {
    check_range(v, f64::from(i), || i.to_string())
}

/// `shown` formats the value for a message; only an error pays for it (setters run on
/// every value the master sends, every step).
fn check_range(v: &VarDesc, x: f64, shown: impl Fn() -> String) -> Result<(), String> {
    if let Some(min) = v.min {
        if x < min {
            return Err(format!(
                "{}: value {} is below min={min}",
                describe(v),
                shown()
            ));
        }
    }
    if let Some(max) = v.max {
        if x > max {
            return Err(format!(
                "{}: value {} is above max={max}",
                describe(v),
                shown()
            ));
        }
    }
    Ok(())
}

/// Checks that `v` may be set in `state`, with a message naming the variable.
pub(crate) fn check_settable(v: &VarDesc, state: MachineState) -> Result<(), String> {
    may_set(v, state).map_err(|why| {
        format!(
            "cannot set {} in state {}: {why}",
            describe(v),
            state.name()
        )
    })
}

/// Applies every start value that the master could set in state `instantiated`, through the
/// same checks as fmi2SetXXX, and checks each constant's value against its start value.
/// Run after `Model::instantiate` and `Model::reset`, so the XML is the one place start values
/// are written down.
pub(crate) fn apply_start_values<M: Model>(model: &mut M) -> Result<(), String> {
    for v in M::INFO.variables {
        let Some(start) = v.start else { continue };
        let mismatch = || {
            format!(
                "{}: start value {start:?} does not match its type {}",
                describe(v),
                v.var_type
            )
        };
        if v.variability == crate::vars::Variability::Constant {
            let matches = match (v.var_type, start) {
                (VarType::Real, StartValue::Real(x)) => {
                    model.get_real(v.vr)?.to_bits() == x.to_bits()
                }
                (VarType::Integer | VarType::Enumeration, StartValue::Integer(i)) => {
                    model.get_integer(v.vr)? == i
                }
                (VarType::Boolean, StartValue::Boolean(b)) => model.get_boolean(v.vr)? == b,
                (VarType::String, StartValue::String(s)) => model.get_string(v.vr)? == s,
                _ => return Err(mismatch()),
            };
            if !matches {
                return Err(format!(
                    "constant {} has a different value in the model than its start value {start:?} in modelDescription.xml",
                    describe(v)
                ));
            }
            continue;
        }
        if may_set(v, MachineState::Instantiated).is_err() {
            continue;
        }
        let applied = match (v.var_type, start) {
            (VarType::Real, StartValue::Real(x)) => {
                check_real(v, x)?;
                model.set_real(v.vr, x)
            }
            (VarType::Integer | VarType::Enumeration, StartValue::Integer(i)) => {
                check_integer(v, i)?;
                model.set_integer(v.vr, i)
            }
            (VarType::Boolean, StartValue::Boolean(b)) => model.set_boolean(v.vr, b),
            (VarType::String, StartValue::String(s)) => model.set_string(v.vr, s),
            _ => return Err(mismatch()),
        };
        applied
            .map_err(|e| format!("start value of {} rejected by the model: {e}", describe(v)))?;
    }
    Ok(())
}

// ---- serialized FMU states -----------------------------------------------------------------

const LENGTH_OFFSET: usize = STATE_MAGIC.len() + 4;

/// The bytes of one FMU state:
/// magic (8) | format version u32 | total length u64 | GUID (u64 len + UTF-8) |
/// model state version u32 | glue state | model state | FNV-1a-64 of everything before (u64).
pub(crate) fn encode_state<M: Model>(glue: &GlueState, model: &M) -> Vec<u8> {
    let mut e = Encoder::new();
    e.raw(&STATE_MAGIC);
    e.u32(FORMAT_VERSION);
    e.u64(0); // total length, patched below
    e.str(M::INFO.guid);
    e.u32(M::STATE_VERSION);
    glue.encode(&mut e);
    model.serialize(&mut e);
    let mut bytes = e.into_bytes();
    let total = (bytes.len() + 8) as u64;
    bytes[LENGTH_OFFSET..LENGTH_OFFSET + 8].copy_from_slice(&total.to_le_bytes());
    let sum = fnv1a64(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    bytes
}

/// Inverse of [`encode_state`]; the model part is read into a clone of `template` (the live
/// model), see [`Model::deserialize`].
pub(crate) fn decode_state<M: Model>(bytes: &[u8], template: &M) -> Result<Saved<M>, String> {
    // magic, format version, length and checksum at the very least.
    const MIN_LEN: usize = LENGTH_OFFSET + 8 + 8;
    if bytes.len() < MIN_LEN {
        return Err(format!(
            "{} bytes are too short to be a serialized FMU state",
            bytes.len()
        ));
    }
    let mut d = Decoder::new(bytes);
    let magic = d
        .raw(STATE_MAGIC.len(), "magic")
        .map_err(|e| e.to_string())?;
    if magic != STATE_MAGIC {
        return Err("not a serialized FMU state of this FMU (bad magic number)".into());
    }
    let version = d.u32().map_err(|e| e.to_string())?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state has format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let total = d.u64().map_err(|e| e.to_string())?;
    if total != bytes.len() as u64 {
        return Err(format!(
            "serialized state says it is {total} bytes long but {} bytes were given (truncated or padded)",
            bytes.len()
        ));
    }
    let body_len = bytes.len().saturating_sub(8);
    let stored = u64::from_le_bytes(
        bytes[body_len..]
            .try_into()
            .map_err(|_| "serialized state is too short for its checksum".to_string())?,
    );
    if fnv1a64(&bytes[..body_len]) != stored {
        return Err("serialized state is corrupt (checksum mismatch)".into());
    }
    let mut d = Decoder::new(&bytes[..body_len]);
    d.raw(LENGTH_OFFSET + 8, "header")
        .map_err(|e| e.to_string())?;
    let guid = d.str().map_err(|e| e.to_string())?;
    if guid != M::INFO.guid {
        return Err(format!(
            "serialized state belongs to the FMU with GUID {guid}, this FMU is {}",
            M::INFO.guid
        ));
    }
    let sv = d.u32().map_err(|e| e.to_string())?;
    if sv != M::STATE_VERSION {
        return Err(format!(
            "serialized model state has layout version {sv}, this FMU reads version {}",
            M::STATE_VERSION
        ));
    }
    let glue = GlueState::decode(&mut d).map_err(|e| format!("glue state: {e}"))?;
    let mut model = template.clone();
    model
        .deserialize(&mut d)
        .map_err(|e| format!("model state: {e}"))?;
    d.finish().map_err(|e| format!("model state: {e}"))?;
    Ok(Saved { glue, model })
}
