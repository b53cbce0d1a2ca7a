//! `Stair`: a conformance test FMU after the Modelica Reference FMU of the same name.
//!
//! `counter` is 1 at the start time and steps up by one at every whole second after it. Once
//! it has reached `terminate_at`, the next fmi2DoStep ends the simulation: it returns
//! fmi2Discard with fmi2GetBooleanStatus(fmi2Terminated) = true and the time left at the
//! last completed step. With the defaults (stop 10 s, step 0.2 s) a master that honours
//! fmi2Terminated ends normally at 9 s with counter = 10, as FMPy does with the Reference FMU;
//! one that treats every Discard as a failure loses the run.

use fmi2::export::{
    DecodeError, Decoder, Encoder, Experiment, InstantiateContext, Model, StepError,
};

mod md {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}

pub use md::{vr, MODEL_INFO, VARIABLES};

/// Whole seconds within this many seconds of a step's end count as reached, so that steps of
/// 0.2 s summed in binary64 (8.999999999999998) still reach 9 s.
const EVENT_TOLERANCE_S: f64 = 1e-9;

/// One instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Stair {
    terminate_at: i32,
    counter: i32,
    start_time: f64,
}

impl Model for Stair {
    const INFO: fmi2::vars::ModelInfo = MODEL_INFO;

    fn instantiate(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Stair {
            terminate_at: 10,
            counter: 1,
            start_time: 0.0,
        })
    }

    fn setup_experiment(&mut self, experiment: &Experiment) -> Result<(), String> {
        self.start_time = experiment.start_time;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        self.counter = 1;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        if self.counter >= self.terminate_at {
            return Err(StepError::Terminate(format!(
                "counter = {} reached terminate_at = {} (t = {t} s)",
                self.counter, self.terminate_at
            )));
        }
        let seconds = (t + h - self.start_time + EVENT_TOLERANCE_S).floor();
        // The glue guarantees finite t and h; the counter saturates rather than wraps.
        self.counter = if seconds >= f64::from(i32::MAX - 1) {
            i32::MAX
        } else {
            1 + seconds.max(0.0) as i32
        };
        Ok(())
    }

    fn get_real(&self, r: u32) -> Result<f64, String> {
        Err(format!("no Real variable with value reference {r}"))
    }

    fn set_real(&mut self, r: u32, _v: f64) -> Result<(), String> {
        Err(format!("Real variable {r} cannot be set"))
    }

    fn get_integer(&self, r: u32) -> Result<i32, String> {
        match r {
            vr::TERMINATE_AT => Ok(self.terminate_at),
            vr::COUNTER => Ok(self.counter),
            _ => Err(format!("no Integer variable with value reference {r}")),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), String> {
        match r {
            vr::TERMINATE_AT => self.terminate_at = v,
            vr::COUNTER => self.counter = v,
            _ => return Err(format!("Integer variable {r} cannot be set")),
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Encoder) {
        out.i32(self.terminate_at);
        out.i32(self.counter);
        out.f64(self.start_time);
    }

    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.terminate_at = input.i32()?;
        self.counter = input.i32()?;
        self.start_time = input.f64()?;
        Ok(())
    }
}

fmi2::export_fmu!(Stair);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_whole_seconds_and_then_terminates() {
        let mut m = Stair::instantiate(&InstantiateContext::detached("t")).expect("instance");
        m.exit_initialization().expect("init");
        let mut t = 0.0;
        while m.do_step(t, 0.2).is_ok() {
            t += 0.2;
        }
        assert_eq!(m.counter, 10);
        assert!((t - 9.0).abs() < 1e-9, "terminated at {t}");
    }
}
