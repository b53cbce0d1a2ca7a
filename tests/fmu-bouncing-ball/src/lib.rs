//! `BouncingBall`: a conformance test FMU after the Modelica Reference FMU of the same name,
//! in co-simulation as the Reference FMUs do it.
//!
//! `der(h) = v`, `der(v) = g`. fmi2DoStep integrates with forward Euler at a fixed internal
//! step of [`FIXED_SOLVER_STEP`] (1 ms), as many internal steps as fit in the communication
//! step. After each internal step the event indicator `z = h` (1 while at rest, `h == 0 &&
//! v == 0`, so a resting ball raises no events) is compared with its value before the step;
//! a sign change (`z <= 0` on one side, `> 0` on the other) is a state event, handled as the
//! Reference FMU's eventUpdate: if `h <= 0` then `h = 0`, `v = |v·e|`, and below `v_min` the
//! ball stops: `v = 0`, `g = 0`.
//!
//! Internal time is `start + n·FIXED_SOLVER_STEP` with `n` counted, so it does not drift
//! with the number of communication steps.

use fmi2::export::{
    DecodeError, Decoder, Encoder, Experiment, InstantiateContext, Model, StepError,
};

mod md {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}

pub use md::{vr, MODEL_INFO, VARIABLES};

/// The internal forward-Euler step (s).
pub const FIXED_SOLVER_STEP: f64 = 1e-3;

/// A communication point within this many seconds past an internal step's end still takes
/// that internal step (0.01 s steps summed in binary64 fall a few ulp short).
const TIME_TOLERANCE_S: f64 = 1e-9;

/// One instance.
#[derive(Clone, Debug, PartialEq)]
pub struct BouncingBall {
    h: f64,
    v: f64,
    g: f64,
    e: f64,
    v_min: f64,
    start_time: f64,
    /// Internal steps taken since the start time.
    n: u64,
}

impl BouncingBall {
    fn event_indicator(&self) -> f64 {
        if self.h == 0.0 && self.v == 0.0 {
            1.0
        } else {
            self.h
        }
    }

    fn event_update(&mut self) {
        if self.h <= 0.0 {
            self.h = 0.0;
            self.v = (self.v * self.e).abs();
            if self.v < self.v_min {
                // At rest.
                self.v = 0.0;
                self.g = 0.0;
            }
        }
    }

    fn fixed_step(&mut self) {
        let before = self.event_indicator();
        let (dh, dv) = (self.v, self.g);
        self.h += FIXED_SOLVER_STEP * dh;
        self.v += FIXED_SOLVER_STEP * dv;
        self.n += 1;
        let after = self.event_indicator();
        if (before <= 0.0 && after > 0.0) || (before > 0.0 && after <= 0.0) {
            self.event_update();
        }
    }
}

impl Model for BouncingBall {
    const INFO: fmi2::vars::ModelInfo = MODEL_INFO;

    fn instantiate(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(BouncingBall {
            h: 1.0,
            v: 0.0,
            g: -9.81,
            e: 0.7,
            v_min: 0.1,
            start_time: 0.0,
            n: 0,
        })
    }

    fn setup_experiment(&mut self, experiment: &Experiment) -> Result<(), String> {
        self.start_time = experiment.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        self.n = 0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        let end = t + h + TIME_TOLERANCE_S;
        while self.start_time + (self.n + 1) as f64 * FIXED_SOLVER_STEP <= end {
            self.fixed_step();
        }
        Ok(())
    }

    fn get_real(&self, r: u32) -> Result<f64, String> {
        Ok(match r {
            vr::H => self.h,
            vr::V => self.v,
            vr::G => self.g,
            vr::E => self.e,
            vr::V_MIN => self.v_min,
            _ => return Err(format!("no Real variable with value reference {r}")),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), String> {
        match r {
            vr::H => self.h = v,
            vr::V => self.v = v,
            vr::G => self.g = v,
            vr::E => self.e = v,
            vr::V_MIN => self.v_min = v,
            _ => return Err(format!("Real variable {r} cannot be set")),
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Encoder) {
        out.f64(self.h);
        out.f64(self.v);
        out.f64(self.g);
        out.f64(self.e);
        out.f64(self.v_min);
        out.f64(self.start_time);
        out.u64(self.n);
    }

    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.h = input.f64()?;
        self.v = input.f64()?;
        self.g = input.f64()?;
        self.e = input.f64()?;
        self.v_min = input.f64()?;
        self.start_time = input.f64()?;
        self.n = input.u64()?;
        Ok(())
    }
}

fmi2::export_fmu!(BouncingBall);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounces_with_restitution_and_comes_to_rest() {
        let mut m = BouncingBall::instantiate(&InstantiateContext::detached("t")).expect("ok");
        m.exit_initialization().expect("init");
        let mut bounces = 0;
        let mut t = 0.0;
        for _ in 0..1000 {
            let v = m.v;
            m.do_step(t, 0.01).expect("step");
            t += 0.01;
            if v < 0.0 && m.v > 0.0 {
                bounces += 1;
            }
            assert!(m.h >= 0.0 || m.v < 0.0, "h = {} at {t}", m.h);
        }
        assert!(bounces >= 3, "{bounces} bounces");
        assert_eq!((m.h, m.v, m.g), (0.0, 0.0, 0.0), "at rest after 10 s");
        assert_eq!(m.n, 10_000);
    }
}
