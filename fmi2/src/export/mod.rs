//! The generic FMI 2.0.4 co-simulation export glue.
//!
//! A model is plain Rust implementing [`Model`]; `fmi2::export_fmu!(MyModel);` then emits the
//! 34 `fmi2*` C symbols of [`crate::abi::CS_FUNCTION_NAMES`]. Each symbol is a one-line call
//! into [`ffi`], where all of the FMI behaviour lives as ordinary generic Rust:
//!
//! - the co-simulation state machine of the standard's section 4.2.4 ([`state`]), including
//!   the per-variable rules of `fmi2SetXXX` (which variable may be set in which state);
//! - argument checks: null pointers, unknown value references, non-finite or out-of-range
//!   Reals, a `currentCommunicationPoint` that disagrees with the FMU's time, ...; every
//!   failure is logged through the master's logger naming the function and the variable;
//! - after fmi2Error the instance is in state `error`, after fmi2Fatal in `fatal`;
//! - every entry point runs under `catch_unwind`: a panic in a model is logged and makes the
//!   instance fatal, it never unwinds into the master;
//! - start values from modelDescription.xml are applied by the glue (at instantiation and
//!   reset), so the XML stays the single source of truth;
//! - FMU states (get/set/free, serialize/deserialize) hold the glue's own state (time, state
//!   machine, experiment) and a clone of the model, so restoring one reproduces a trajectory
//!   bit for bit; serialized states are framed by [`codec`] with magic, version, GUID, length
//!   and checksum.
//!
//! There is no global mutable state: everything lives in the heap object behind the
//! `fmi2Component`, so independent instances on different threads never interact.
//!
//! Panic containment needs `panic = "unwind"` (the workspace's profiles say so explicitly);
//! with `panic = "abort"` a model panic would abort the master's process instead.
//!
//! # Example
//!
//! A real FMU crate gets `MODEL_INFO` and the `vr` constants from its build script
//! (`model_description::codegen::build_script("modelDescription.xml")`, then
//! `include!(concat!(env!("OUT_DIR"), "/model_description.rs"))`); they are spelled out here
//! so the example compiles on its own.
//!
//! ```no_run
//! use fmi2::export::{Decoder, DecodeError, Encoder, InstantiateContext, Model, StepError};
//! use fmi2::vars::{Causality, Initial, ModelInfo, StartValue, VarDesc, VarType, Variability};
//!
//! mod vr { pub const U: u32 = 0; pub const X: u32 = 1; }
//! static VARIABLES: &[VarDesc] = &[
//!     VarDesc { name: "u", vr: vr::U, var_type: VarType::Real, causality: Causality::Input,
//!               variability: Variability::Continuous, initial: None,
//!               start: Some(StartValue::Real(0.0)), unit: None, min: None, max: None },
//!     VarDesc { name: "x", vr: vr::X, var_type: VarType::Real, causality: Causality::Output,
//!               variability: Variability::Continuous, initial: Some(Initial::Calculated),
//!               start: None, unit: None, min: None, max: None },
//! ];
//! const MODEL_INFO: ModelInfo = ModelInfo {
//!     model_name: "Integrator", model_identifier: "Integrator",
//!     guid: "{0d7a7f5e-0000-4000-8000-000000000001}", variables: VARIABLES,
//!     by_vr: [&[]; 4], // generated FMUs get a lookup index; empty means scan
//! };
//!
//! #[derive(Clone)]
//! struct Integrator { u: f64, x: f64 }
//!
//! impl Model for Integrator {
//!     const INFO: ModelInfo = MODEL_INFO;
//!     fn instantiate(_: &InstantiateContext) -> Result<Self, String> {
//!         Ok(Integrator { u: 0.0, x: 0.0 })
//!     }
//!     fn exit_initialization(&mut self) -> Result<(), String> { Ok(()) }
//!     fn do_step(&mut self, _t: f64, h: f64) -> Result<(), StepError> {
//!         self.x += h * self.u;
//!         Ok(())
//!     }
//!     fn get_real(&self, r: u32) -> Result<f64, String> {
//!         match r { vr::U => Ok(self.u), vr::X => Ok(self.x), _ => Err(format!("no Real {r}")) }
//!     }
//!     fn set_real(&mut self, r: u32, v: f64) -> Result<(), String> {
//!         match r { vr::U => { self.u = v; Ok(()) } _ => Err(format!("cannot set {r}")) }
//!     }
//!     fn serialize(&self, e: &mut Encoder) { e.f64(self.u); e.f64(self.x); }
//!     fn deserialize(&mut self, d: &mut Decoder<'_>) -> Result<(), DecodeError> {
//!         self.u = d.f64()?;
//!         self.x = d.f64()?;
//!         Ok(())
//!     }
//! }
//!
//! fmi2::export_fmu!(Integrator);
//! # fn main() {}
//! ```
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod codec;
pub mod ffi;
mod instance;
pub mod logger;
pub mod state;
#[cfg(feature = "testing")]
pub mod testing;
pub mod uri;

use std::fmt;
use std::path::{Path, PathBuf};

pub use codec::{Decode, DecodeError, Decoder, Encode, Encoder};
pub use instance::{FORMAT_VERSION, STATE_MAGIC, TIME_TOLERANCE_ULPS};
pub use logger::{Category, Logger, LOG_ALL, LOG_CATEGORY_NAMES};
pub use state::{Func, MachineState};

use crate::vars::ModelInfo;

/// A co-simulation model. Implement this and invoke [`export_fmu!`](crate::export_fmu).
///
/// The glue guarantees, before calling any method:
/// - the call is allowed in the current state of the FMI state machine;
/// - a value reference passed to `get_*`/`set_*` names a variable of that base type in
///   [`Model::INFO`] (Enumerations go through the Integer methods), and a `set_*` is allowed
///   for that variable in the current state (e.g. a fixed parameter is never set after
///   initialization, an output never);
/// - a Real being set is finite and within the variable's `min`/`max`; an Integer within its
///   `min`/`max`; a String is valid UTF-8;
/// - `do_step` gets a finite `t` equal to the end of the previous step (within
///   [`TIME_TOLERANCE_ULPS`]) and a finite `h > 0`.
///
/// Methods report failures as `Err(message)`; the glue turns them into fmi2Error and logs the
/// message prefixed with the FMI function and the variable name, so the message need only say
/// what is wrong ("must be > 0, got -1"). A panic is caught and turns the instance fatal.
pub trait Model: Clone + Send + 'static {
    /// The variable table generated from the FMU's modelDescription.xml.
    const INFO: ModelInfo;

    /// Version of the layout written by [`Model::serialize`]. Bump it when the layout changes
    /// without the GUID changing, so old serialized states are rejected instead of misread.
    const STATE_VERSION: u32 = 1;

    /// A new instance with arbitrary values for its parameters and inputs: the glue applies
    /// every start value from modelDescription.xml right after this returns (through
    /// `set_*`), and checks that each constant's `get_*` matches its start value.
    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String>;

    /// `fmi2Reset`: back to the freshly instantiated state (start values are applied again by
    /// the glue afterwards). The default re-instantiates; override it if instantiation is
    /// expensive (e.g. reads large resource files) and the model can reset in place.
    fn reset(&mut self, ctx: &InstantiateContext) -> Result<(), String> {
        *self = Self::instantiate(ctx)?;
        Ok(())
    }

    /// `fmi2SetupExperiment`, after the glue has checked the arguments. Most models don't care.
    fn setup_experiment(&mut self, _experiment: &Experiment) -> Result<(), String> {
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    fn enter_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: validate the parameters (an error should name the
    /// parameter) and compute the initial state.
    fn exit_initialization(&mut self) -> Result<(), String>;

    /// `fmi2DoStep`: advance from `t` to `t + h` with the inputs held constant. On `Err`, the
    /// model's state may be left anywhere: the master can only continue through
    /// `fmi2SetFMUstate` or `fmi2Reset`.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError>;

    /// `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Result<f64, String>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;

    /// Integer and Enumeration variables. The default is for models that have none (the glue
    /// never calls it then, since no value reference can match).
    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        Err(missing("get_integer", vr))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), String> {
        Err(missing("set_integer", vr))
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        Err(missing("get_boolean", vr))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), String> {
        Err(missing("set_boolean", vr))
    }
    fn get_string(&self, vr: u32) -> Result<String, String> {
        Err(missing("get_string", vr))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), String> {
        Err(missing("set_string", vr))
    }

    /// Writes every piece of state a trajectory depends on (parameters, inputs, states,
    /// counters). Use the [`Encoder`]'s typed methods; the glue adds the framing.
    fn serialize(&self, out: &mut Encoder);

    /// Reads back what [`Model::serialize`] wrote, into `self` — a clone of the live model,
    /// so context that isn't state (logger, loaded resources) is kept. Must overwrite
    /// everything `serialize` wrote.
    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError>;
}

fn missing(method: &str, vr: u32) -> String {
    format!("the model declares variable {vr} but does not implement Model::{method}")
}

/// Why `do_step` did not complete.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StepError {
    /// The step was rejected (e.g. a solver did not converge): fmi2Discard, state
    /// stepFailed. `fmi2GetRealStatus(fmi2LastSuccessfulTime)` reports the start of the step.
    Discard(String),
    /// The model wants the simulation to end (e.g. it reached a terminal condition): fmi2Discard,
    /// state stepFailed, and `fmi2GetBooleanStatus(fmi2Terminated)` becomes true.
    Terminate(String),
    /// The model failed: fmi2Error, state error.
    Error(String),
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::Discard(m) => write!(f, "step rejected: {m}"),
            StepError::Terminate(m) => write!(f, "model requests termination: {m}"),
            StepError::Error(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for StepError {}

/// The arguments of `fmi2SetupExperiment`, checked: times finite, `stop_time >= start_time`,
/// tolerance finite and positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    /// What an instance uses if the master never calls fmi2SetupExperiment: start at 0, no
    /// stop time, no tolerance.
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// What a model learns at instantiation. Kept by the glue for [`Model::reset`].
#[derive(Clone, Debug)]
pub struct InstantiateContext {
    instance_name: String,
    resource_location: Option<String>,
    resource_dir: Result<PathBuf, String>,
    visible: bool,
    logger: Logger,
}

impl InstantiateContext {
    /// A context as `fmi2Instantiate` builds it; public so models can be exercised outside an
    /// FMU. `resource_location` is the raw `fmuResourceLocation` URI.
    pub fn new(instance_name: &str, resource_location: Option<&str>, logger: Logger) -> Self {
        let resource_dir = match resource_location {
            None => Err("the master passed no fmuResourceLocation".to_string()),
            Some(uri) => uri::file_uri_to_path(uri),
        };
        InstantiateContext {
            instance_name: instance_name.to_string(),
            resource_location: resource_location.map(str::to_string),
            resource_dir,
            visible: false,
            logger,
        }
    }

    /// A context with no resources and a logger that drops everything.
    pub fn detached(instance_name: &str) -> Self {
        InstantiateContext::new(instance_name, None, Logger::detached())
    }

    pub(crate) fn with_visible(mut self, visible: bool) -> Self {
        self.visible = visible;
        self
    }

    pub fn instance_name(&self) -> &str {
        &self.instance_name
    }

    /// `fmuResourceLocation` as the master passed it.
    pub fn resource_location(&self) -> Option<&str> {
        self.resource_location.as_deref()
    }

    /// The FMU's `resources` directory, decoded from the `file:` URI (percent-decoding
    /// included). `Err` explains why there is none; a model that needs resources should fail
    /// instantiation with it, one that doesn't can ignore it.
    pub fn resource_dir(&self) -> Result<&Path, String> {
        self.resource_dir.as_deref().map_err(Clone::clone)
    }

    /// The `visible` argument of fmi2Instantiate (interactive mode requested).
    pub fn visible(&self) -> bool {
        self.visible
    }

    /// The master's logger for this instance. Models may clone and keep it.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }
}

/// Emits the 34 `fmi2*` C symbols of an FMI 2.0 co-simulation FMU for `$model`
/// (a type implementing [`export::Model`](crate::export::Model)). Invoke once per cdylib.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__export_fmu_fns! { $model;
            fmi2GetTypesPlatform() -> *const ::std::ffi::c_char
                => get_types_platform[];
            fmi2GetVersion() -> *const ::std::ffi::c_char
                => get_version[];
            fmi2SetDebugLogging(
                c: $crate::abi::fmi2Component,
                logging_on: $crate::abi::fmi2Boolean,
                n_categories: usize,
                categories: *const $crate::abi::fmi2String,
            ) -> $crate::abi::fmi2Status => set_debug_logging[$model];
            fmi2Instantiate(
                instance_name: $crate::abi::fmi2String,
                fmu_type: $crate::abi::fmi2Type,
                fmu_guid: $crate::abi::fmi2String,
                fmu_resource_location: $crate::abi::fmi2String,
                functions: *const $crate::abi::fmi2CallbackFunctions,
                visible: $crate::abi::fmi2Boolean,
                logging_on: $crate::abi::fmi2Boolean,
            ) -> $crate::abi::fmi2Component => instantiate[$model];
            fmi2FreeInstance(c: $crate::abi::fmi2Component) -> () => free_instance[$model];
            fmi2SetupExperiment(
                c: $crate::abi::fmi2Component,
                tolerance_defined: $crate::abi::fmi2Boolean,
                tolerance: $crate::abi::fmi2Real,
                start_time: $crate::abi::fmi2Real,
                stop_time_defined: $crate::abi::fmi2Boolean,
                stop_time: $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => setup_experiment[$model];
            fmi2EnterInitializationMode(c: $crate::abi::fmi2Component) -> $crate::abi::fmi2Status
                => enter_initialization_mode[$model];
            fmi2ExitInitializationMode(c: $crate::abi::fmi2Component) -> $crate::abi::fmi2Status
                => exit_initialization_mode[$model];
            fmi2Terminate(c: $crate::abi::fmi2Component) -> $crate::abi::fmi2Status
                => terminate[$model];
            fmi2Reset(c: $crate::abi::fmi2Component) -> $crate::abi::fmi2Status => reset[$model];
            fmi2GetReal(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => get_real[$model];
            fmi2GetInteger(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::abi::fmi2Integer,
            ) -> $crate::abi::fmi2Status => get_integer[$model];
            fmi2GetBoolean(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::abi::fmi2Boolean,
            ) -> $crate::abi::fmi2Status => get_boolean[$model];
            fmi2GetString(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *mut $crate::abi::fmi2String,
            ) -> $crate::abi::fmi2Status => get_string[$model];
            fmi2SetReal(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => set_real[$model];
            fmi2SetInteger(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::abi::fmi2Integer,
            ) -> $crate::abi::fmi2Status => set_integer[$model];
            fmi2SetBoolean(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::abi::fmi2Boolean,
            ) -> $crate::abi::fmi2Status => set_boolean[$model];
            fmi2SetString(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                value: *const $crate::abi::fmi2String,
            ) -> $crate::abi::fmi2Status => set_string[$model];
            fmi2GetFMUstate(
                c: $crate::abi::fmi2Component,
                state: *mut $crate::abi::fmi2FMUstate,
            ) -> $crate::abi::fmi2Status => get_fmu_state[$model];
            fmi2SetFMUstate(
                c: $crate::abi::fmi2Component,
                state: $crate::abi::fmi2FMUstate,
            ) -> $crate::abi::fmi2Status => set_fmu_state[$model];
            fmi2FreeFMUstate(
                c: $crate::abi::fmi2Component,
                state: *mut $crate::abi::fmi2FMUstate,
            ) -> $crate::abi::fmi2Status => free_fmu_state[$model];
            fmi2SerializedFMUstateSize(
                c: $crate::abi::fmi2Component,
                state: $crate::abi::fmi2FMUstate,
                size: *mut usize,
            ) -> $crate::abi::fmi2Status => serialized_fmu_state_size[$model];
            fmi2SerializeFMUstate(
                c: $crate::abi::fmi2Component,
                state: $crate::abi::fmi2FMUstate,
                serialized_state: *mut $crate::abi::fmi2Byte,
                size: usize,
            ) -> $crate::abi::fmi2Status => serialize_fmu_state[$model];
            fmi2DeSerializeFMUstate(
                c: $crate::abi::fmi2Component,
                serialized_state: *const $crate::abi::fmi2Byte,
                size: usize,
                state: *mut $crate::abi::fmi2FMUstate,
            ) -> $crate::abi::fmi2Status => de_serialize_fmu_state[$model];
            fmi2GetDirectionalDerivative(
                c: $crate::abi::fmi2Component,
                v_unknown_ref: *const $crate::abi::fmi2ValueReference,
                n_unknown: usize,
                v_known_ref: *const $crate::abi::fmi2ValueReference,
                n_known: usize,
                dv_known: *const $crate::abi::fmi2Real,
                dv_unknown: *mut $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => get_directional_derivative[$model];
            fmi2SetRealInputDerivatives(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                order: *const $crate::abi::fmi2Integer,
                value: *const $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => set_real_input_derivatives[$model];
            fmi2GetRealOutputDerivatives(
                c: $crate::abi::fmi2Component,
                vr: *const $crate::abi::fmi2ValueReference,
                nvr: usize,
                order: *const $crate::abi::fmi2Integer,
                value: *mut $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => get_real_output_derivatives[$model];
            fmi2DoStep(
                c: $crate::abi::fmi2Component,
                current_communication_point: $crate::abi::fmi2Real,
                communication_step_size: $crate::abi::fmi2Real,
                no_set_fmu_state_prior_to_current_point: $crate::abi::fmi2Boolean,
            ) -> $crate::abi::fmi2Status => do_step[$model];
            fmi2CancelStep(c: $crate::abi::fmi2Component) -> $crate::abi::fmi2Status
                => cancel_step[$model];
            fmi2GetStatus(
                c: $crate::abi::fmi2Component,
                kind: $crate::abi::fmi2StatusKind,
                value: *mut $crate::abi::fmi2Status,
            ) -> $crate::abi::fmi2Status => get_status[$model];
            fmi2GetRealStatus(
                c: $crate::abi::fmi2Component,
                kind: $crate::abi::fmi2StatusKind,
                value: *mut $crate::abi::fmi2Real,
            ) -> $crate::abi::fmi2Status => get_real_status[$model];
            fmi2GetIntegerStatus(
                c: $crate::abi::fmi2Component,
                kind: $crate::abi::fmi2StatusKind,
                value: *mut $crate::abi::fmi2Integer,
            ) -> $crate::abi::fmi2Status => get_integer_status[$model];
            fmi2GetBooleanStatus(
                c: $crate::abi::fmi2Component,
                kind: $crate::abi::fmi2StatusKind,
                value: *mut $crate::abi::fmi2Boolean,
            ) -> $crate::abi::fmi2Status => get_boolean_status[$model];
            fmi2GetStringStatus(
                c: $crate::abi::fmi2Component,
                kind: $crate::abi::fmi2StatusKind,
                value: *mut $crate::abi::fmi2String,
            ) -> $crate::abi::fmi2Status => get_string_status[$model];
        }
    };
}

/// Implementation detail of [`export_fmu!`]: one `#[no_mangle]` forwarder per function.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmu_fns {
    ($model:ty; $(
        $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) -> $ret:ty => $target:ident [$($generic:ty)?];
    )*) => {$(
        /// FMI 2.0 co-simulation entry point, forwarding to `fmi2::export::ffi`.
        ///
        /// # Safety
        /// Pointer arguments must satisfy the FMI 2.0.4 standard for this function (valid for
        /// the given lengths, or NULL where the glue reports NULL as an error).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
            // SAFETY: the caller upholds the FMI 2.0 contract, which is what `ffi` requires.
            unsafe { $crate::export::ffi::$target::<$($generic)?>($($arg),*) }
        }
    )*};
}
