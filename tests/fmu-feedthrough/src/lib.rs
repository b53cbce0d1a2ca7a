//! `Feedthrough`: a conformance test FMU after the Modelica Reference FMU of the same name.
//!
//! One input, one parameter and one output of each FMI 2.0 type, the output a direct function
//! of the input (no state, no time):
//!
//! - `real_output = real_input + real_offset`
//! - `integer_output = integer_input + integer_offset` (an overflowing sum is an error naming
//!   both variables, never a wrapped value)
//! - `boolean_output = boolean_input != boolean_invert`
//! - `string_output = string_prefix + string_input`
//!
//! With the default parameters every output equals its input. The input start values are
//! chosen to catch a master that loses a bit or a character on the way: 0.1 (not exact in
//! binary), a negative Integer, `true`, and a String with a comma and double quotes (CSV's
//! two special characters).

use fmi2::export::{DecodeError, Decoder, Encoder, InstantiateContext, Model, StepError};

mod md {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}

pub use md::{vr, MODEL_INFO, VARIABLES};

/// One instance. Values are placeholders until the glue applies the XML's start values right
/// after [`Model::instantiate`].
#[derive(Clone, Debug, PartialEq)]
pub struct Feedthrough {
    real_offset: f64,
    integer_offset: i32,
    boolean_invert: bool,
    string_prefix: String,
    real_input: f64,
    integer_input: i32,
    boolean_input: bool,
    string_input: String,
}

impl Feedthrough {
    fn integer_output(&self) -> Result<i32, String> {
        self.integer_input
            .checked_add(self.integer_offset)
            .ok_or_else(|| {
                format!(
                    "integer_input + integer_offset = {} + {} does not fit an fmi2Integer",
                    self.integer_input, self.integer_offset
                )
            })
    }
}

impl Model for Feedthrough {
    const INFO: fmi2::vars::ModelInfo = MODEL_INFO;

    fn instantiate(_ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Feedthrough {
            real_offset: 0.0,
            integer_offset: 0,
            boolean_invert: false,
            string_prefix: String::new(),
            real_input: 0.0,
            integer_input: 0,
            boolean_input: false,
            string_input: String::new(),
        })
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), StepError> {
        // No state: the outputs are computed when they are read.
        Ok(())
    }

    fn get_real(&self, r: u32) -> Result<f64, String> {
        Ok(match r {
            vr::REAL_OFFSET => self.real_offset,
            vr::REAL_INPUT => self.real_input,
            vr::REAL_OUTPUT => self.real_input + self.real_offset,
            _ => return Err(format!("no Real variable with value reference {r}")),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), String> {
        match r {
            vr::REAL_OFFSET => self.real_offset = v,
            vr::REAL_INPUT => self.real_input = v,
            _ => return Err(format!("Real variable {r} cannot be set")),
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, String> {
        match r {
            vr::INTEGER_OFFSET => Ok(self.integer_offset),
            vr::INTEGER_INPUT => Ok(self.integer_input),
            vr::INTEGER_OUTPUT => self.integer_output(),
            _ => Err(format!("no Integer variable with value reference {r}")),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), String> {
        match r {
            vr::INTEGER_OFFSET => self.integer_offset = v,
            vr::INTEGER_INPUT => self.integer_input = v,
            _ => return Err(format!("Integer variable {r} cannot be set")),
        }
        Ok(())
    }

    fn get_boolean(&self, r: u32) -> Result<bool, String> {
        match r {
            vr::BOOLEAN_INVERT => Ok(self.boolean_invert),
            vr::BOOLEAN_INPUT => Ok(self.boolean_input),
            vr::BOOLEAN_OUTPUT => Ok(self.boolean_input != self.boolean_invert),
            _ => Err(format!("no Boolean variable with value reference {r}")),
        }
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), String> {
        match r {
            vr::BOOLEAN_INVERT => self.boolean_invert = v,
            vr::BOOLEAN_INPUT => self.boolean_input = v,
            _ => return Err(format!("Boolean variable {r} cannot be set")),
        }
        Ok(())
    }

    fn get_string(&self, r: u32) -> Result<String, String> {
        match r {
            vr::STRING_PREFIX => Ok(self.string_prefix.clone()),
            vr::STRING_INPUT => Ok(self.string_input.clone()),
            vr::STRING_OUTPUT => Ok(format!("{}{}", self.string_prefix, self.string_input)),
            _ => Err(format!("no String variable with value reference {r}")),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), String> {
        match r {
            vr::STRING_PREFIX => self.string_prefix = v.to_string(),
            vr::STRING_INPUT => self.string_input = v.to_string(),
            _ => return Err(format!("String variable {r} cannot be set")),
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Encoder) {
        out.f64(self.real_offset);
        out.i32(self.integer_offset);
        out.bool(self.boolean_invert);
        out.str(&self.string_prefix);
        out.f64(self.real_input);
        out.i32(self.integer_input);
        out.bool(self.boolean_input);
        out.str(&self.string_input);
    }

    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.real_offset = input.f64()?;
        self.integer_offset = input.i32()?;
        self.boolean_invert = input.bool()?;
        self.string_prefix = input.str()?.to_string();
        self.real_input = input.f64()?;
        self.integer_input = input.i32()?;
        self.boolean_input = input.bool()?;
        self.string_input = input.str()?.to_string();
        Ok(())
    }
}

fmi2::export_fmu!(Feedthrough);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_follow_inputs_and_parameters() {
        let mut m = Feedthrough::instantiate(&InstantiateContext::detached("t")).expect("instance");
        m.set_real(vr::REAL_INPUT, 0.1).expect("set");
        m.set_real(vr::REAL_OFFSET, 0.2).expect("set");
        m.set_integer(vr::INTEGER_INPUT, -3).expect("set");
        m.set_integer(vr::INTEGER_OFFSET, 10).expect("set");
        m.set_boolean(vr::BOOLEAN_INPUT, true).expect("set");
        m.set_boolean(vr::BOOLEAN_INVERT, true).expect("set");
        m.set_string(vr::STRING_PREFIX, "a").expect("set");
        m.set_string(vr::STRING_INPUT, "b").expect("set");
        m.exit_initialization().expect("init");
        m.do_step(0.0, 0.5).expect("step");
        assert_eq!(m.get_real(vr::REAL_OUTPUT), Ok(0.1 + 0.2));
        assert_eq!(m.get_integer(vr::INTEGER_OUTPUT), Ok(7));
        assert_eq!(m.get_boolean(vr::BOOLEAN_OUTPUT), Ok(false));
        assert_eq!(m.get_string(vr::STRING_OUTPUT), Ok("ab".to_string()));
    }

    #[test]
    fn an_overflowing_integer_sum_is_an_error_naming_both_variables() {
        let mut m = Feedthrough::instantiate(&InstantiateContext::detached("t")).expect("instance");
        m.set_integer(vr::INTEGER_INPUT, i32::MAX).expect("set");
        m.set_integer(vr::INTEGER_OFFSET, 1).expect("set");
        let e = m.get_integer(vr::INTEGER_OUTPUT).unwrap_err();
        assert!(
            e.contains("integer_input") && e.contains("integer_offset"),
            "{e}"
        );
    }
}
