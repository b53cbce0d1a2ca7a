//! The export glue with a test-only model that can do what a shipped FMU must not: reject or
//! refuse steps, warn, fail, block, and panic. Exported with `fmi2::export_fmu!` into this
//! test binary and driven through the generated C symbols.

use std::ffi::{CStr, CString};
use std::ptr;
use std::sync::atomic::{AtomicBool, Ordering};

use fmi2::abi::*;
use fmi2::export::testing::LogSink;
use fmi2::export::{
    DecodeError, Decoder, Encoder, Func, InstantiateContext, MachineState, Model, StepError,
};
use fmi2::vars::{
    Causality as C, Initial, ModelInfo, StartValue, VarDesc, VarType, Variability as V,
};

const GUID: &str = "{00000000-0000-4000-8000-0000000000aa}";

/// Defaults for the table below; each entry overrides what differs.
const BASE: VarDesc = VarDesc {
    name: "",
    vr: 0,
    var_type: VarType::Real,
    causality: C::Local,
    variability: V::Continuous,
    initial: None,
    start: None,
    unit: None,
    min: None,
    max: None,
};

static VARIABLES: &[VarDesc] = &[
    VarDesc {
        name: "u",
        vr: 0,
        causality: C::Input,
        start: Some(StartValue::Real(0.0)),
        min: Some(-10.0),
        max: Some(10.0),
        ..BASE
    },
    VarDesc {
        name: "y",
        vr: 1,
        causality: C::Output,
        initial: Some(Initial::Calculated),
        ..BASE
    },
    VarDesc {
        name: "mode",
        vr: 2,
        var_type: VarType::Integer,
        causality: C::Parameter,
        variability: V::Tunable,
        initial: Some(Initial::Exact),
        start: Some(StartValue::Integer(0)),
        min: Some(0.0),
        max: Some(9.0),
        ..BASE
    },
    VarDesc {
        name: "flag",
        vr: 3,
        var_type: VarType::Boolean,
        causality: C::Input,
        variability: V::Discrete,
        start: Some(StartValue::Boolean(false)),
        ..BASE
    },
    VarDesc {
        name: "c",
        vr: 4,
        causality: C::Output,
        variability: V::Constant,
        initial: Some(Initial::Exact),
        start: Some(StartValue::Real(42.0)),
        ..BASE
    },
    VarDesc {
        name: "name",
        vr: 5,
        var_type: VarType::String,
        causality: C::Parameter,
        variability: V::Fixed,
        initial: Some(Initial::Exact),
        start: Some(StartValue::String("probe")),
        ..BASE
    },
    VarDesc {
        name: "e",
        vr: 6,
        var_type: VarType::Enumeration,
        causality: C::Parameter,
        variability: V::Tunable,
        initial: Some(Initial::Exact),
        start: Some(StartValue::Integer(2)),
        min: Some(1.0),
        max: Some(3.0),
        ..BASE
    },
    VarDesc {
        name: "guess",
        vr: 7,
        initial: Some(Initial::Approx),
        start: Some(StartValue::Real(1.5)),
        ..BASE
    },
    VarDesc {
        name: "time",
        vr: 8,
        causality: C::Independent,
        ..BASE
    },
];

/// Lets the blocking mode's test observe and release a step in progress.
static ENTERED: AtomicBool = AtomicBool::new(false);
static RELEASE: AtomicBool = AtomicBool::new(false);

#[derive(Clone, Debug)]
struct Probe {
    u: f64,
    y: f64,
    mode: i32,
    flag: bool,
    name: String,
    e: i32,
    guess: f64,
    logger: fmi2::export::Logger,
}

impl Model for Probe {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Probe",
        model_identifier: "Probe",
        guid: GUID,
        variables: VARIABLES,
        by_vr: [&[]; 4],
    };

    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Probe {
            u: f64::NAN,
            y: 0.0,
            mode: -1,
            flag: true,
            name: String::new(),
            e: 0,
            guess: 0.0,
            logger: ctx.logger().clone(),
        })
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        if self.name.is_empty() {
            return Err("parameter 'name' must not be empty".into());
        }
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), StepError> {
        match self.mode {
            1 => return Err(StepError::Discard("solver did not converge".into())),
            2 => return Err(StepError::Terminate("goal reached".into())),
            3 => return Err(StepError::Error("model failure".into())),
            4 => panic!("boom in do_step"),
            5 => self.logger.warning("50% of the budget used"),
            6 => {
                ENTERED.store(true, Ordering::SeqCst);
                while !RELEASE.load(Ordering::SeqCst) {
                    std::thread::yield_now();
                }
            }
            _ => {}
        }
        self.y += self.u * h;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Result<f64, String> {
        if self.mode == 8 {
            panic!("boom in get_real");
        }
        match vr {
            0 => Ok(self.u),
            1 => Ok(self.y),
            4 => Ok(42.0),
            7 => Ok(self.guess),
            _ => Err(format!("no Real {vr}")),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            0 => self.u = value,
            7 => self.guess = value,
            _ => return Err(format!("cannot set Real {vr}")),
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        match vr {
            2 => Ok(self.mode),
            6 => Ok(self.e),
            _ => Err(format!("no Integer {vr}")),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match vr {
            2 => self.mode = value,
            6 => self.e = value,
            _ => return Err(format!("cannot set Integer {vr}")),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        match vr {
            3 => Ok(self.flag),
            _ => Err(format!("no Boolean {vr}")),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        match vr {
            3 => self.flag = value,
            _ => return Err(format!("cannot set Boolean {vr}")),
        }
        Ok(())
    }

    fn get_string(&self, vr: u32) -> Result<String, String> {
        match vr {
            5 => Ok(self.name.clone()),
            _ => Err(format!("no String {vr}")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        match vr {
            5 => self.name = value.to_string(),
            _ => return Err(format!("cannot set String {vr}")),
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Encoder) {
        out.f64(self.u);
        out.f64(self.y);
        out.i32(self.mode);
        out.bool(self.flag);
        out.str(&self.name);
        out.i32(self.e);
        out.f64(self.guess);
    }

    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.u = input.f64()?;
        self.y = input.f64()?;
        self.mode = input.i32()?;
        self.flag = input.bool()?;
        self.name = input.str()?.to_string();
        self.e = input.i32()?;
        self.guess = input.f64()?;
        Ok(())
    }
}

fmi2::export_fmu!(Probe);

// ---- driver ----------------------------------------------------------------------------------

struct Inst {
    c: fmi2Component,
    sink: Box<LogSink>,
}

// SAFETY (tests): an instance moves between threads but is used by one at a time, except in
// the test that deliberately calls it concurrently to check the glue refuses that.
unsafe impl Send for Inst {}
// SAFETY: as above; the glue serializes access internally.
unsafe impl Sync for Inst {}

impl Inst {
    fn new() -> Inst {
        let sink = LogSink::new();
        let cb = sink.callbacks();
        let guid = CString::new(GUID).unwrap();
        // SAFETY: valid arguments; the sink outlives the instance.
        let c = unsafe {
            fmi2Instantiate(
                c"probe".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &cb,
                fmi2False,
                fmi2True,
            )
        };
        assert!(!c.is_null(), "{:?}", sink.messages());
        Inst { c, sink }
    }

    fn initialized() -> Inst {
        let i = Inst::new();
        // SAFETY: valid component.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(i.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
            assert_eq!(
                fmi2ExitInitializationMode(i.c),
                fmi2OK,
                "{:?}",
                i.sink.messages()
            );
        }
        i
    }

    fn set_mode(&self, mode: i32) -> fmi2Status {
        // SAFETY: one element each.
        unsafe { fmi2SetInteger(self.c, &2, 1, &mode) }
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: valid component.
        unsafe { fmi2DoStep(self.c, t, h, fmi2False) }
    }

    fn real(&self, vr: u32) -> (fmi2Status, f64) {
        let mut v = f64::NAN;
        // SAFETY: one element each.
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) };
        (s, v)
    }

    #[track_caller]
    fn assert_logged(&self, needles: &[&str]) {
        assert!(
            self.sink.any_contains(needles),
            "no message contains {needles:?}; log: {:#?}",
            self.sink.messages()
        );
    }

    /// A fresh instance driven into `state`.
    fn in_state(state: MachineState) -> Inst {
        let i = match state {
            MachineState::Instantiated => Inst::new(),
            MachineState::InitializationMode => {
                let i = Inst::new();
                // SAFETY: valid component.
                unsafe {
                    assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                    assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
                }
                i
            }
            MachineState::StepComplete => Inst::initialized(),
            MachineState::StepFailed => {
                let i = Inst::initialized();
                assert_eq!(i.set_mode(1), fmi2OK);
                assert_eq!(i.step(0.0, 0.1), fmi2Discard);
                i
            }
            MachineState::Terminated => {
                let i = Inst::initialized();
                // SAFETY: valid component.
                assert_eq!(unsafe { fmi2Terminate(i.c) }, fmi2OK);
                i
            }
            MachineState::Error => {
                let i = Inst::initialized();
                assert_eq!(i.step(0.0, 0.0), fmi2Error);
                i
            }
            MachineState::Fatal => {
                let i = Inst::initialized();
                assert_eq!(i.set_mode(4), fmi2OK);
                assert_eq!(i.step(0.0, 0.1), fmi2Fatal);
                i
            }
        };
        i.sink.take();
        i
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: freed exactly once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// Calls `func` with harmless arguments.
fn call(i: &Inst, func: Func) -> fmi2Status {
    let c = i.c;
    let mut st: fmi2FMUstate = ptr::null_mut();
    let mut status = 0;
    let mut real = 0.0;
    let mut int = 0;
    let mut string: fmi2String = ptr::null();
    let mut size = 0usize;
    // SAFETY: every pointer is valid, or NULL with length 0, or NULL where the glue must
    // reject it.
    unsafe {
        match func {
            Func::SetDebugLogging => fmi2SetDebugLogging(c, fmi2True, 0, ptr::null()),
            Func::FreeInstance => unreachable!(),
            Func::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            Func::EnterInitializationMode => fmi2EnterInitializationMode(c),
            Func::ExitInitializationMode => fmi2ExitInitializationMode(c),
            Func::Terminate => fmi2Terminate(c),
            Func::Reset => fmi2Reset(c),
            Func::GetReal => fmi2GetReal(c, ptr::null(), 0, ptr::null_mut()),
            Func::GetInteger => fmi2GetInteger(c, ptr::null(), 0, ptr::null_mut()),
            Func::GetBoolean => fmi2GetBoolean(c, ptr::null(), 0, ptr::null_mut()),
            Func::GetString => fmi2GetString(c, ptr::null(), 0, ptr::null_mut()),
            Func::SetReal => fmi2SetReal(c, ptr::null(), 0, ptr::null()),
            Func::SetInteger => fmi2SetInteger(c, ptr::null(), 0, ptr::null()),
            Func::SetBoolean => fmi2SetBoolean(c, ptr::null(), 0, ptr::null()),
            Func::SetString => fmi2SetString(c, ptr::null(), 0, ptr::null()),
            Func::GetFMUstate => fmi2GetFMUstate(c, &mut st),
            Func::SetFMUstate => fmi2SetFMUstate(c, ptr::null_mut()),
            Func::FreeFMUstate => fmi2FreeFMUstate(c, &mut st),
            Func::SerializedFMUstateSize => {
                fmi2SerializedFMUstateSize(c, ptr::null_mut(), &mut size)
            }
            Func::SerializeFMUstate => {
                fmi2SerializeFMUstate(c, ptr::null_mut(), ptr::null_mut(), 0)
            }
            Func::DeSerializeFMUstate => fmi2DeSerializeFMUstate(c, ptr::null(), 0, &mut st),
            Func::GetDirectionalDerivative => fmi2GetDirectionalDerivative(
                c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut(),
            ),
            Func::SetRealInputDerivatives => {
                fmi2SetRealInputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null())
            }
            Func::GetRealOutputDerivatives => {
                fmi2GetRealOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut())
            }
            Func::DoStep => fmi2DoStep(c, 0.0, 0.1, fmi2False),
            Func::CancelStep => fmi2CancelStep(c),
            Func::GetStatus => fmi2GetStatus(c, fmi2DoStepStatus, &mut status),
            Func::GetRealStatus => fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut real),
            Func::GetIntegerStatus => fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut int),
            Func::GetBooleanStatus => fmi2GetBooleanStatus(c, fmi2Terminated, &mut int),
            Func::GetStringStatus => fmi2GetStringStatus(c, fmi2PendingStatus, &mut string),
        }
    }
}

// ---- tests ------------------------------------------------------------------------------------

#[test]
fn every_function_in_every_state() {
    for state in MachineState::ALL {
        for func in Func::ALL {
            if func == Func::FreeInstance {
                continue;
            }
            let i = Inst::in_state(state);
            let s = call(&i, func);
            let ctx = format!("{} in {}", func.name(), state.name());
            if state == MachineState::Fatal {
                assert_eq!(s, fmi2Fatal, "{ctx}");
                i.assert_logged(&[func.name(), "fatal", "only fmi2FreeInstance"]);
            } else if func.allowed_in(state) {
                assert!(
                    !i.sink.any_contains(&["not allowed in state"]),
                    "{ctx}: {:?}",
                    i.sink.messages()
                );
                assert_ne!(s, fmi2Fatal, "{ctx}");
            } else {
                assert_eq!(s, fmi2Error, "{ctx}");
                i.assert_logged(&[func.name(), "not allowed in state", state.name()]);
            }
        }
    }
}

#[test]
fn a_panicking_step_is_contained_and_makes_the_instance_fatal() {
    let i = Inst::initialized();
    assert_eq!(i.set_mode(4), fmi2OK);
    assert_eq!(i.step(0.0, 0.1), fmi2Fatal);
    let rec = i
        .sink
        .records()
        .into_iter()
        .find(|r| r.status == fmi2Fatal)
        .expect("fatal logged");
    assert_eq!(rec.category, "logStatusFatal");
    assert!(
        rec.message().contains("fmi2DoStep: panic: boom in do_step"),
        "{}",
        rec.message()
    );
    // Everything but FreeInstance now answers fmi2Fatal, including Reset.
    // SAFETY: valid component.
    assert_eq!(unsafe { fmi2Reset(i.c) }, fmi2Fatal);
    assert_eq!(i.real(1).0, fmi2Fatal);
    // Drop frees it.
}

#[test]
fn a_panicking_getter_is_contained() {
    let i = Inst::initialized();
    assert_eq!(i.set_mode(8), fmi2OK);
    assert_eq!(i.real(0).0, fmi2Fatal);
    i.assert_logged(&["fmi2GetReal: panic: boom in get_real"]);
}

#[test]
fn a_rejected_step_is_discard_then_recoverable_through_an_fmu_state() {
    let i = Inst::initialized();
    let mut u = 2.0;
    // SAFETY: one element each.
    unsafe { assert_eq!(fmi2SetReal(i.c, &0, 1, &u), fmi2OK) };
    assert_eq!(i.step(0.0, 0.5), fmi2OK);
    let mut good: fmi2FMUstate = ptr::null_mut();
    // SAFETY: valid slot.
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut good), fmi2OK) };
    assert_eq!(i.set_mode(1), fmi2OK);
    assert_eq!(i.step(0.5, 0.5), fmi2Discard);
    i.assert_logged(&["fmi2DoStep", "rejected", "solver did not converge"]);
    let mut st = -1;
    let mut t = f64::NAN;
    let mut term = -1;
    // SAFETY: valid out pointers.
    unsafe {
        assert_eq!(fmi2GetStatus(i.c, fmi2DoStepStatus, &mut st), fmi2OK);
        assert_eq!(st, fmi2Discard);
        assert_eq!(
            fmi2GetRealStatus(i.c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert_eq!(fmi2GetBooleanStatus(i.c, fmi2Terminated, &mut term), fmi2OK);
    }
    assert_eq!(t, 0.5, "the rejected step did not advance time");
    assert_eq!(term, fmi2False);
    // No further step from stepFailed...
    assert_eq!(i.step(0.5, 0.5), fmi2Error);
    // ...but the earlier state brings it back to stepComplete.
    // SAFETY: a state of this instance.
    unsafe { assert_eq!(fmi2SetFMUstate(i.c, good), fmi2OK) };
    assert_eq!(i.step(0.5, 0.25), fmi2OK, "{:?}", i.sink.messages());
    assert_eq!(i.real(1), (fmi2OK, 2.0 * 0.5 + 2.0 * 0.25));
    u = 0.0;
    // SAFETY: one element each.
    unsafe { assert_eq!(fmi2SetReal(i.c, &0, 1, &u), fmi2OK) };
}

#[test]
fn a_termination_request_sets_the_terminated_status() {
    let i = Inst::initialized();
    assert_eq!(i.step(0.0, 1.0), fmi2OK);
    assert_eq!(i.set_mode(2), fmi2OK);
    assert_eq!(i.step(1.0, 1.0), fmi2Discard);
    i.assert_logged(&[
        "fmi2DoStep",
        "requests the end of the simulation",
        "goal reached",
    ]);
    let mut term = -1;
    let mut t = f64::NAN;
    // SAFETY: valid out pointers and component.
    unsafe {
        assert_eq!(fmi2GetBooleanStatus(i.c, fmi2Terminated, &mut term), fmi2OK);
        assert_eq!(
            fmi2GetRealStatus(i.c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert_eq!(fmi2Terminate(i.c), fmi2OK);
    }
    assert_eq!(term, fmi2True);
    assert_eq!(t, 1.0);
}

#[test]
fn a_model_error_is_fmi2error_and_state_error() {
    let i = Inst::initialized();
    assert_eq!(i.set_mode(3), fmi2OK);
    assert_eq!(i.step(0.0, 1.0), fmi2Error);
    i.assert_logged(&["fmi2DoStep", "failed: model failure"]);
    assert_eq!(i.step(0.0, 1.0), fmi2Error);
    i.assert_logged(&["fmi2DoStep: not allowed in state error"]);
}

#[test]
fn warnings_return_fmi2warning_and_respect_the_category_filter() {
    let i = Inst::initialized();
    assert_eq!(i.set_mode(5), fmi2OK);
    assert_eq!(i.step(0.0, 1.0), fmi2Warning);
    let w = i.sink.take();
    assert!(w.iter().any(|r| r.status == fmi2Warning
        && r.category == "logStatusWarning"
        && r.raw == "50%% of the budget used"));
    // Filtered out: not logged, but the status still says Warning.
    let cats = [c"logStatusWarning".as_ptr()];
    // SAFETY: an array of one string.
    unsafe {
        assert_eq!(
            fmi2SetDebugLogging(i.c, fmi2False, 1, cats.as_ptr()),
            fmi2OK
        )
    };
    assert_eq!(i.step(1.0, 1.0), fmi2Warning);
    assert!(i.sink.take().is_empty());
    // The next call without a warning is plain OK.
    assert_eq!(i.set_mode(0), fmi2OK);
    assert_eq!(i.step(2.0, 1.0), fmi2OK);
}

#[test]
fn a_call_while_another_runs_on_the_same_instance_is_refused() {
    let i = std::sync::Arc::new(Inst::initialized());
    assert_eq!(i.set_mode(6), fmi2OK);
    let stepper = {
        let i = i.clone();
        std::thread::spawn(move || i.step(0.0, 1.0))
    };
    while !ENTERED.load(Ordering::SeqCst) {
        std::thread::yield_now();
    }
    assert_eq!(i.real(1).0, fmi2Error);
    i.assert_logged(&["fmi2GetReal", "another call on this instance is running"]);
    RELEASE.store(true, Ordering::SeqCst);
    assert_eq!(stepper.join().expect("thread"), fmi2OK);
    // The refused call did not disturb the instance.
    assert_eq!(i.set_mode(0), fmi2OK);
    assert_eq!(i.step(1.0, 1.0), fmi2OK);
}

#[test]
fn booleans_integers_enumerations_and_strings() {
    let i = Inst::new();
    // Nonzero Booleans are true; what we return is exactly fmi2True.
    for (v, expect) in [(0, fmi2False), (1, fmi2True), (2, fmi2True), (-1, fmi2True)] {
        let mut out = 7;
        // SAFETY: one element each.
        unsafe {
            assert_eq!(fmi2SetBoolean(i.c, &3, 1, &v), fmi2OK);
            assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
            assert_eq!(fmi2GetBoolean(i.c, &3, 1, &mut out), fmi2OK);
            assert_eq!(fmi2Reset(i.c), fmi2OK);
        }
        assert_eq!(out, expect, "{v}");
    }
    // Integer and Enumeration ranges.
    // SAFETY: one element each.
    unsafe {
        assert_eq!(fmi2SetInteger(i.c, &2, 1, &10), fmi2Error);
        i.assert_logged(&["fmi2SetInteger", "'mode'", "above max=9"]);
        assert_eq!(fmi2Reset(i.c), fmi2OK);
        assert_eq!(fmi2SetInteger(i.c, &6, 1, &0), fmi2Error);
        i.assert_logged(&["fmi2SetInteger", "'e'", "below min=1"]);
        assert_eq!(fmi2Reset(i.c), fmi2OK);
        assert_eq!(fmi2SetInteger(i.c, &6, 1, &3), fmi2OK);
        // Real range from the table.
        assert_eq!(fmi2SetReal(i.c, &0, 1, &10.5), fmi2Error);
        i.assert_logged(&["fmi2SetReal", "'u'", "above max=10"]);
        assert_eq!(fmi2Reset(i.c), fmi2OK);
        // initial=approx: settable in instantiated only.
        assert_eq!(fmi2SetReal(i.c, &7, 1, &2.5), fmi2OK);
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_eq!(fmi2SetReal(i.c, &7, 1, &3.5), fmi2Error);
        i.assert_logged(&["'guess'", "initializationMode", "initial=exact"]);
        assert_eq!(fmi2Reset(i.c), fmi2OK);
        // Constants can never be set, and the model's value was checked against the XML.
        assert_eq!(fmi2SetReal(i.c, &4, 1, &1.0), fmi2Error);
        i.assert_logged(&["'c'", "constant"]);
        assert_eq!(fmi2Reset(i.c), fmi2OK);
        // Start values were applied over the model's placeholders.
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        let mut s: fmi2String = ptr::null();
        assert_eq!(fmi2GetString(i.c, &5, 1, &mut s), fmi2OK);
        assert_eq!(CStr::from_ptr(s).to_str(), Ok("probe"));
        let mut e = 0;
        assert_eq!(fmi2GetInteger(i.c, &6, 1, &mut e), fmi2OK);
        assert_eq!(e, 2);
    }
    assert_eq!(i.real(0), (fmi2OK, 0.0));
    assert_eq!(i.real(7), (fmi2OK, 1.5));
    assert_eq!(i.real(4), (fmi2OK, 42.0));
}

#[test]
fn exit_initialization_errors_name_the_parameter() {
    let i = Inst::new();
    // SAFETY: one NUL-terminated string.
    unsafe {
        let empty = c"".as_ptr();
        assert_eq!(fmi2SetString(i.c, &5, 1, &empty), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2Error);
    }
    i.assert_logged(&[
        "fmi2ExitInitializationMode",
        "parameter 'name' must not be empty",
    ]);
}

#[test]
fn a_component_of_another_fmu_is_rejected() {
    // An FMI component of a different model (different GUID) built on the same glue.
    let sink = LogSink::new();
    let cb = sink.callbacks();
    // SAFETY: valid arguments.
    let other = unsafe {
        fmi2::export::ffi::instantiate::<OtherGuid>(
            c"other".as_ptr(),
            fmi2CoSimulation,
            c"{other}".as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!other.is_null(), "{:?}", sink.messages());
    // SAFETY: the glue validates the component before use.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(other), fmi2Error);
        fmi2FreeInstance(other); // not ours: ignored
        assert_eq!(
            fmi2::export::ffi::enter_initialization_mode::<OtherGuid>(other),
            fmi2OK
        );
        fmi2::export::ffi::free_instance::<OtherGuid>(other);
    }
}

#[derive(Clone)]
struct OtherGuid(Probe);

impl Model for OtherGuid {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Other",
        model_identifier: "Other",
        guid: "{other}",
        variables: VARIABLES,
        by_vr: [&[]; 4],
    };
    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String> {
        Probe::instantiate(ctx).map(OtherGuid)
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        self.0.exit_initialization()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        self.0.do_step(t, h)
    }
    fn get_real(&self, vr: u32) -> Result<f64, String> {
        self.0.get_real(vr)
    }
    fn set_real(&mut self, vr: u32, v: f64) -> Result<(), String> {
        self.0.set_real(vr, v)
    }
    fn get_integer(&self, vr: u32) -> Result<i32, String> {
        self.0.get_integer(vr)
    }
    fn set_integer(&mut self, vr: u32, v: i32) -> Result<(), String> {
        self.0.set_integer(vr, v)
    }
    fn set_boolean(&mut self, vr: u32, v: bool) -> Result<(), String> {
        self.0.set_boolean(vr, v)
    }
    fn set_string(&mut self, vr: u32, v: &str) -> Result<(), String> {
        self.0.set_string(vr, v)
    }
    fn serialize(&self, out: &mut Encoder) {
        self.0.serialize(out)
    }
    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.0.deserialize(input)
    }
}

/// A model whose constant disagrees with its modelDescription start value.
#[derive(Clone)]
struct WrongConstant(Probe);

impl Model for WrongConstant {
    const INFO: ModelInfo = ModelInfo {
        model_name: "WrongConstant",
        model_identifier: "WrongConstant",
        guid: "{wrong-constant}",
        variables: VARIABLES,
        by_vr: [&[]; 4],
    };
    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String> {
        Probe::instantiate(ctx).map(WrongConstant)
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), StepError> {
        Ok(())
    }
    fn get_real(&self, vr: u32) -> Result<f64, String> {
        if vr == 4 {
            Ok(41.0)
        } else {
            self.0.get_real(vr)
        }
    }
    fn set_real(&mut self, vr: u32, v: f64) -> Result<(), String> {
        self.0.set_real(vr, v)
    }
    fn set_integer(&mut self, vr: u32, v: i32) -> Result<(), String> {
        self.0.set_integer(vr, v)
    }
    fn set_boolean(&mut self, vr: u32, v: bool) -> Result<(), String> {
        self.0.set_boolean(vr, v)
    }
    fn set_string(&mut self, vr: u32, v: &str) -> Result<(), String> {
        self.0.set_string(vr, v)
    }
    fn serialize(&self, out: &mut Encoder) {
        self.0.serialize(out)
    }
    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.0.deserialize(input)
    }
}

#[test]
fn a_model_missing_a_setter_fails_instantiation_naming_it() {
    #[derive(Clone)]
    struct NoIntegers(Probe);
    impl Model for NoIntegers {
        const INFO: ModelInfo = ModelInfo {
            model_name: "NoIntegers",
            model_identifier: "NoIntegers",
            guid: "{no-integers}",
            variables: VARIABLES,
            by_vr: [&[]; 4],
        };
        fn instantiate(ctx: &InstantiateContext) -> Result<Self, String> {
            Probe::instantiate(ctx).map(NoIntegers)
        }
        fn exit_initialization(&mut self) -> Result<(), String> {
            Ok(())
        }
        fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), StepError> {
            Ok(())
        }
        fn get_real(&self, vr: u32) -> Result<f64, String> {
            self.0.get_real(vr)
        }
        fn set_real(&mut self, vr: u32, v: f64) -> Result<(), String> {
            self.0.set_real(vr, v)
        }
        fn serialize(&self, out: &mut Encoder) {
            self.0.serialize(out)
        }
        fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
            self.0.deserialize(input)
        }
    }
    let sink = LogSink::new();
    let cb = sink.callbacks();
    // SAFETY: valid arguments.
    let c = unsafe {
        fmi2::export::ffi::instantiate::<NoIntegers>(
            c"x".as_ptr(),
            fmi2CoSimulation,
            c"{no-integers}".as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(
        sink.any_contains(&["'mode'", "does not implement Model::set_integer"]),
        "{:?}",
        sink.messages()
    );
}

#[test]
fn a_constant_that_disagrees_with_the_xml_fails_instantiation() {
    let sink = LogSink::new();
    let cb = sink.callbacks();
    // SAFETY: valid arguments.
    let c = unsafe {
        fmi2::export::ffi::instantiate::<WrongConstant>(
            c"wrong".as_ptr(),
            fmi2CoSimulation,
            c"{wrong-constant}".as_ptr(),
            ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(
        sink.any_contains(&["fmi2Instantiate", "constant variable 'c'", "start value"]),
        "{:?}",
        sink.messages()
    );
}

#[test]
fn instantiate_context_decodes_the_resource_location() {
    let ctx = InstantiateContext::new(
        "x",
        Some("file:///tmp/my%20fmu/resources/"),
        fmi2::export::Logger::detached(),
    );
    assert_eq!(ctx.instance_name(), "x");
    assert_eq!(
        ctx.resource_dir().map(|p| p.to_path_buf()),
        Ok(std::path::PathBuf::from("/tmp/my fmu/resources/"))
    );
    assert_eq!(
        ctx.resource_location(),
        Some("file:///tmp/my%20fmu/resources/")
    );
    let none = InstantiateContext::detached("y");
    assert!(none
        .resource_dir()
        .unwrap_err()
        .contains("no fmuResourceLocation"));
}

#[test]
fn the_independent_variable_is_the_glue_clock() {
    let i = Inst::initialized();
    assert_eq!(i.real(8), (fmi2OK, 0.0));
    assert_eq!(i.step(0.0, 0.25), fmi2OK);
    assert_eq!(i.step(0.25, 0.5), fmi2OK);
    assert_eq!(i.real(8), (fmi2OK, 0.75));
    // SAFETY: one element each.
    assert_eq!(unsafe { fmi2SetReal(i.c, &8, 1, &1.0) }, fmi2Error);
    i.assert_logged(&["fmi2SetReal", "'time'", "independent variable"]);
}
