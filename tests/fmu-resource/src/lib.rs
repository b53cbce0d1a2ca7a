//! `Resource`: a conformance test FMU after the Modelica Reference FMU of the same name.
//!
//! At fmi2Instantiate it reads `value.txt` from the FMU's `resources/` folder, found through
//! the `fmuResourceLocation` URI the master passes, and outputs the number in it (the first
//! line that is neither blank nor a `#` comment) as `value`. If the master passes no usable
//! location, or the file is missing or holds no number, instantiation fails: the glue logs
//! the message (naming the file) as fmi2Error and fmi2Instantiate returns NULL.

use std::path::Path;

use fmi2::export::{DecodeError, Decoder, Encoder, InstantiateContext, Model, StepError};

mod md {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}

pub use md::{vr, MODEL_INFO, VARIABLES};

/// The file read at instantiation, relative to the FMU's `resources/` folder.
pub const FILE: &str = "value.txt";

/// One instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Resource {
    value: f64,
}

/// The number in `resources/value.txt`; the error names the file and what is wrong with it.
pub fn read_value(resources: &Path) -> Result<f64, String> {
    let path = resources.join(FILE);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read resource {}: {e}", path.display()))?;
    let line = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .ok_or_else(|| format!("resource {} holds no number", path.display()))?;
    let value: f64 = line
        .parse()
        .map_err(|e| format!("resource {}: {line:?} is not a number: {e}", path.display()))?;
    if !value.is_finite() {
        return Err(format!(
            "resource {}: {line:?} is not a finite number",
            path.display()
        ));
    }
    Ok(value)
}

impl Model for Resource {
    const INFO: fmi2::vars::ModelInfo = MODEL_INFO;

    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String> {
        let dir = ctx.resource_dir()?;
        Ok(Resource {
            value: read_value(dir)?,
        })
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), StepError> {
        Ok(())
    }

    fn get_real(&self, r: u32) -> Result<f64, String> {
        match r {
            vr::VALUE => Ok(self.value),
            _ => Err(format!("no Real variable with value reference {r}")),
        }
    }

    fn set_real(&mut self, r: u32, _v: f64) -> Result<(), String> {
        Err(format!("Real variable {r} cannot be set"))
    }

    fn serialize(&self, out: &mut Encoder) {
        out.f64(self.value);
    }

    fn deserialize(&mut self, input: &mut Decoder<'_>) -> Result<(), DecodeError> {
        self.value = input.f64()?;
        Ok(())
    }
}

fmi2::export_fmu!(Resource);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_shipped_file() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
        assert_eq!(read_value(&dir), Ok(std::f64::consts::E));
    }

    #[test]
    fn a_missing_file_or_location_is_an_error_naming_it() {
        let e = read_value(Path::new("/nonexistent")).unwrap_err();
        assert!(e.contains("/nonexistent/value.txt"), "{e}");
        let e = Resource::instantiate(&InstantiateContext::detached("t")).unwrap_err();
        assert!(e.contains("fmuResourceLocation"), "{e}");
    }
}
