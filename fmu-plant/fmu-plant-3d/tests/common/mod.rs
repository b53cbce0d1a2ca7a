//! Drives the A1Plant3D FMU through its exported C symbols, as a master would, and shared
//! command builders.
#![allow(dead_code)] // each test binary uses a different subset

use std::ffi::CString;
use std::path::Path;
use std::ptr;

use fmi2::abi::*;
use fmi2::export::testing::LogSink;
use fmi2::vars::VarType;
use fmu_plant_3d::fmu;
use fmu_plant_3d::{MotorCommand, MOTORS};

/// The joint PD holding the default pose (abduction 0, thigh 0.9, calf −1.8 rad).
pub fn hold(kp: f64, kd: f64) -> [MotorCommand; MOTORS] {
    let q = [0.0, 0.9, -1.8];
    core::array::from_fn(|m| MotorCommand::hold(q[m % 3], kp, kd))
}

/// `file://` URI of a directory (no percent-encoding needed for the paths the tests use).
pub fn file_uri(dir: &Path) -> String {
    format!("file://{}", dir.display())
}

/// The crate's own resource directory (holding `a1.xml`).
pub fn resources() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")
}

/// The value reference and type of a variable of `A1Plant3D.xml`.
pub fn var(name: &str) -> (u32, VarType) {
    fmu::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .map(|v| (v.vr, v.var_type))
        .unwrap_or_else(|| panic!("A1Plant3D.xml has no variable {name}"))
}

/// One instance plus the sink recording its log messages. Freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub sink: Box<LogSink>,
}

impl Fmu {
    /// Instantiated with the crate's resources, logging on.
    pub fn new(name: &str) -> Fmu {
        Self::try_new(name, &resources()).unwrap_or_else(|sink| {
            panic!("instantiate: {:?}", sink.messages());
        })
    }

    /// Instantiated with `resources` as the resource directory.
    pub fn try_new(name: &str, resources: &Path) -> Result<Fmu, Box<LogSink>> {
        let sink = LogSink::new();
        let cb = sink.callbacks();
        let name = CString::new(name).expect("name");
        let guid = CString::new(fmu::MODEL_INFO.guid).expect("guid");
        let uri = CString::new(file_uri(resources)).expect("uri");
        // SAFETY: FFI edge: valid NUL-terminated strings and callbacks; the sink outlives the
        // instance (both owned by Fmu).
        let c = unsafe {
            fmu::fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &cb,
                fmi2False,
                fmi2True,
            )
        };
        if c.is_null() {
            Err(sink)
        } else {
            Ok(Fmu { c, sink })
        }
    }

    /// Instantiated, parameters set, set up at t = 0 and initialized.
    pub fn initialized(name: &str, params: &[(&str, f64)]) -> Fmu {
        let f = Fmu::new(name);
        for &(n, v) in params {
            f.set(n, v);
        }
        f.init().unwrap_or_else(|m| panic!("{m}"));
        f
    }

    /// Setup, enter and exit initialization; the log on failure.
    pub fn init(&self) -> Result<(), String> {
        // SAFETY: FFI edge: a valid component.
        let s = unsafe { fmu::fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0) };
        if s != fmi2OK {
            return Err(format!("setup: {:?}", self.sink.messages()));
        }
        // SAFETY: FFI edge: a valid component.
        if unsafe { fmu::fmi2EnterInitializationMode(self.c) } != fmi2OK {
            return Err(format!("enter: {:?}", self.sink.messages()));
        }
        // SAFETY: FFI edge: a valid component.
        if unsafe { fmu::fmi2ExitInitializationMode(self.c) } != fmi2OK {
            return Err(format!("exit: {:?}", self.sink.messages()));
        }
        Ok(())
    }

    /// Sets a Real, Integer or Boolean variable by name (Booleans and Integers from `v`).
    pub fn set(&self, name: &str, v: f64) {
        let s = self.try_set(name, v);
        assert_eq!(s, fmi2OK, "set {name} = {v}: {:?}", self.sink.messages());
    }

    pub fn try_set(&self, name: &str, v: f64) -> fmi2Status {
        let (r, t) = var(name);
        // SAFETY: FFI edge: one-element arrays.
        unsafe {
            match t {
                VarType::Real => fmu::fmi2SetReal(self.c, &r, 1, &v),
                VarType::Integer => fmu::fmi2SetInteger(self.c, &r, 1, &(v as i32)),
                VarType::Boolean => {
                    fmu::fmi2SetBoolean(self.c, &r, 1, &fmi2Boolean::from(v != 0.0))
                }
                _ => panic!("{name}: not a number"),
            }
        }
    }

    pub fn set_string(&self, name: &str, v: &str) -> fmi2Status {
        let (r, _) = var(name);
        let s = CString::new(v).expect("string");
        let p = s.as_ptr();
        // SAFETY: FFI edge: one-element arrays; the string lives across the call.
        unsafe { fmu::fmi2SetString(self.c, &r, 1, &p) }
    }

    /// Any numeric variable by name, as f64 (Booleans 0/1).
    pub fn get(&self, name: &str) -> f64 {
        let (r, t) = var(name);
        self.get_vr(r, t)
    }

    pub fn get_vr(&self, r: u32, t: VarType) -> f64 {
        // SAFETY: FFI edge: one-element arrays.
        let (s, v) = unsafe {
            match t {
                VarType::Real => {
                    let mut x = f64::NAN;
                    (fmu::fmi2GetReal(self.c, &r, 1, &mut x), x)
                }
                VarType::Integer => {
                    let mut x = 0;
                    (fmu::fmi2GetInteger(self.c, &r, 1, &mut x), f64::from(x))
                }
                VarType::Boolean => {
                    let mut x = 0;
                    (fmu::fmi2GetBoolean(self.c, &r, 1, &mut x), f64::from(x))
                }
                _ => panic!("vr {r}: not a number"),
            }
        };
        assert_eq!(s, fmi2OK, "get vr {r}: {:?}", self.sink.messages());
        v
    }

    /// Every numeric output, in XML order, as bits.
    pub fn outputs(&self) -> Vec<u64> {
        fmu::VARIABLES
            .iter()
            .filter(|v| {
                v.causality == fmi2::vars::Causality::Output && v.var_type != VarType::String
            })
            .map(|v| self.get_vr(v.vr, v.var_type).to_bits())
            .collect()
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: FFI edge: a valid component.
        unsafe { fmu::fmi2DoStep(self.c, t, h, fmi2True) }
    }

    /// `n` steps of `h` from `t0`, which must all succeed.
    pub fn run(&self, t0: f64, h: f64, n: usize) {
        for k in 0..n {
            let t = t0 + k as f64 * h;
            assert_eq!(
                self.step(t, h),
                fmi2OK,
                "step at {t}: {:?}",
                self.sink.messages()
            );
        }
    }

    pub fn reset(&self) -> fmi2Status {
        // SAFETY: FFI edge: a valid component.
        unsafe { fmu::fmi2Reset(self.c) }
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut st: fmi2FMUstate = ptr::null_mut();
        // SAFETY: FFI edge: a valid out slot.
        let s = unsafe { fmu::fmi2GetFMUstate(self.c, &mut st) };
        assert_eq!(s, fmi2OK, "{:?}", self.sink.messages());
        st
    }

    pub fn set_state(&self, st: fmi2FMUstate) -> fmi2Status {
        // SAFETY: FFI edge: a valid component; the FMU checks the state pointer.
        unsafe { fmu::fmi2SetFMUstate(self.c, st) }
    }

    pub fn free_state(&self, mut st: fmi2FMUstate) {
        // SAFETY: FFI edge: a valid slot holding a state of this instance.
        let s = unsafe { fmu::fmi2FreeFMUstate(self.c, &mut st) };
        assert_eq!(s, fmi2OK);
    }

    pub fn serialize(&self, st: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        // SAFETY: FFI edge: a valid out pointer and a buffer of exactly `size` bytes.
        unsafe {
            let s = fmu::fmi2SerializedFMUstateSize(self.c, st, &mut size);
            assert_eq!(s, fmi2OK, "{:?}", self.sink.messages());
            let mut buf = vec![0u8; size];
            let s = fmu::fmi2SerializeFMUstate(self.c, st, buf.as_mut_ptr().cast(), size);
            assert_eq!(s, fmi2OK, "{:?}", self.sink.messages());
            buf
        }
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut st: fmi2FMUstate = ptr::null_mut();
        // SAFETY: FFI edge: a buffer of `bytes.len()` bytes and a valid out slot.
        let s = unsafe {
            fmu::fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut st)
        };
        (s, st)
    }

    /// Fails with the whole log if no message contains all of `needles`.
    #[track_caller]
    pub fn assert_logged(&self, needles: &[&str]) {
        assert!(
            self.sink.any_contains(needles),
            "no message contains {needles:?}; log: {:#?}",
            self.sink.messages()
        );
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: FFI edge: the component came from fmi2Instantiate and is freed exactly once.
        unsafe { fmu::fmi2FreeInstance(self.c) }
    }
}

/// A deterministic, rich command over `t_s` (2 s): standing PD, a crouch, a jump-like push at
/// the torque limit, a tuck in flight and a landing PD, with a lateral abduction wiggle and a
/// front/rear asymmetry so that every motor and all three dimensions move.
pub fn rich_command(t_s: f64) -> [MotorCommand; MOTORS] {
    let stand = [0.0, 0.9, -1.8];
    let crouch = [0.0, 1.2, -2.4];
    let tuck = [0.0, 1.1, -2.2];
    core::array::from_fn(|m| {
        let (leg, joint) = (m / 3, m % 3);
        let side = if leg % 2 == 0 { -1.0 } else { 1.0 };
        let front = leg < 2;
        let wiggle = 0.15 * side * (2.0 * std::f64::consts::PI * 3.0 * t_s).sin();
        if t_s < 0.4 {
            let q = if joint == 0 { wiggle } else { stand[joint] };
            MotorCommand::hold(q, 60.0, 2.0)
        } else if t_s < 0.8 {
            let a = (t_s - 0.4) / 0.4;
            let q = stand[joint] + a * (crouch[joint] - stand[joint]);
            MotorCommand::hold(if joint == 0 { wiggle } else { q }, 80.0, 2.5)
        } else if t_s < 0.86 {
            // The push: the legs extend towards a straight pose with a feed-forward torque
            // on the knees, the rear a little harder (a small forward hop).
            let extended = [0.0, 0.7, -1.1];
            let ff = match joint {
                0 => 0.0,
                1 => 0.0,
                _ => {
                    if front {
                        8.0
                    } else {
                        9.0
                    }
                }
            };
            MotorCommand {
                tau_n_m: ff,
                q_des_rad: extended[joint],
                dq_des_rad_s: 0.0,
                kp_n_m_per_rad: 35.0,
                kd_n_m_s_per_rad: 1.0,
            }
        } else if t_s < 1.0 {
            MotorCommand::hold(tuck[joint], 50.0, 1.5)
        } else {
            let q = if joint == 0 {
                0.5 * wiggle
            } else {
                stand[joint]
            };
            MotorCommand::hold(q, 70.0, 2.5)
        }
    })
}
