//! Reading and writing variables by value reference, and the derivative functions.

use std::ffi::{CStr, CString};
use std::ptr;

use fmi2::abi;

use super::{fmi_bool, Instance};
use crate::import::error::{CallError, CallErrorKind};

impl Instance {
    /// `fmi2GetReal`: `values[i]` of `vrs[i]`.
    pub fn get_real(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), CallError> {
        const F: &str = "fmi2GetReal";
        self.same_len(F, vrs.len(), values.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; both slices hold `vrs.len()` elements.
            unsafe { (f.get_real)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }
        })
    }

    /// `fmi2GetInteger`: `values[i]` of `vrs[i]`.
    pub fn get_integer(&self, vrs: &[u32], values: &mut [i32]) -> Result<(), CallError> {
        const F: &str = "fmi2GetInteger";
        self.same_len(F, vrs.len(), values.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; both slices hold `vrs.len()` elements.
            unsafe { (f.get_integer)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }
        })
    }

    /// `fmi2GetBoolean`: `values[i]` of `vrs[i]`.
    pub fn get_boolean(&self, vrs: &[u32], values: &mut [bool]) -> Result<(), CallError> {
        const F: &str = "fmi2GetBoolean";
        self.same_len(F, vrs.len(), values.len())?;
        let mut raw = vec![abi::fmi2False; vrs.len()];
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `vrs` and `raw` hold `vrs.len()` elements.
            unsafe { (f.get_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr()) }
        })?;
        for (out, r) in values.iter_mut().zip(raw) {
            *out = r != abi::fmi2False;
        }
        Ok(())
    }

    /// The strings are copied out at once: FMI 2.0 keeps the FMU's pointers valid only until
    /// the next call.
    pub fn get_string(&self, vrs: &[u32]) -> Result<Vec<String>, CallError> {
        const F: &str = "fmi2GetString";
        let mut raw: Vec<abi::fmi2String> = vec![ptr::null(); vrs.len()];
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `vrs` and `raw` hold `vrs.len()` elements.
            unsafe { (f.get_string)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr()) }
        })?;
        vrs.iter()
            .zip(raw)
            .map(|(vr, p)| {
                if p.is_null() {
                    return Err(self.bad_output(F, format!("NULL for String value reference {vr}")));
                }
                // SAFETY: a non-NULL fmi2String from a successful fmi2GetString is a
                // NUL-terminated string valid until the next call into this instance.
                let s = unsafe { CStr::from_ptr(p) };
                s.to_str().map(str::to_owned).map_err(|e| {
                    self.bad_output(
                        F,
                        format!("a string that is not UTF-8 for value reference {vr} ({e})"),
                    )
                })
            })
            .collect()
    }

    /// `fmi2SetReal`: `vrs[i]` to `values[i]`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallError> {
        const F: &str = "fmi2SetReal";
        self.same_len(F, vrs.len(), values.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; both slices hold `vrs.len()` elements.
            unsafe { (f.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
        })
    }

    /// `fmi2SetInteger`: `vrs[i]` to `values[i]`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        const F: &str = "fmi2SetInteger";
        self.same_len(F, vrs.len(), values.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; both slices hold `vrs.len()` elements.
            unsafe { (f.set_integer)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
        })
    }

    /// `fmi2SetBoolean`: `vrs[i]` to `values[i]`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), CallError> {
        const F: &str = "fmi2SetBoolean";
        self.same_len(F, vrs.len(), values.len())?;
        let raw: Vec<abi::fmi2Boolean> = values.iter().map(|&b| fmi_bool(b)).collect();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `vrs` and `raw` hold `vrs.len()` elements.
            unsafe { (f.set_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr()) }
        })
    }

    /// `fmi2SetString`: `vrs[i]` to `values[i]` (no NUL characters).
    pub fn set_string<S: AsRef<str>>(
        &mut self,
        vrs: &[u32],
        values: &[S],
    ) -> Result<(), CallError> {
        const F: &str = "fmi2SetString";
        self.same_len(F, vrs.len(), values.len())?;
        let owned = vrs
            .iter()
            .zip(values)
            .map(|(vr, v)| {
                CString::new(v.as_ref()).map_err(|_| {
                    self.invalid(
                        F,
                        format!("the value for value reference {vr} contains a NUL character"),
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let pointers: Vec<abi::fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; `vrs` and `pointers` hold `vrs.len()` elements,
            // the strings kept alive by `owned` for the call.
            unsafe { (f.set_string)(c, vrs.as_ptr(), vrs.len(), pointers.as_ptr()) }
        })
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J · dv_known` for the given unknowns and
    /// knowns.
    pub fn get_directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), CallError> {
        const F: &str = "fmi2GetDirectionalDerivative";
        self.require(
            F,
            self.capabilities.provides_directional_derivative,
            "providesDirectionalDerivative",
        )?;
        self.same_len(F, knowns.len(), dv_known.len())?;
        self.same_len(F, unknowns.len(), dv_unknown.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; each pointer/length pair comes from one slice.
            unsafe {
                (f.get_directional_derivative)(
                    c,
                    unknowns.as_ptr(),
                    unknowns.len(),
                    knowns.as_ptr(),
                    knowns.len(),
                    dv_known.as_ptr(),
                    dv_unknown.as_mut_ptr(),
                )
            }
        })
    }

    /// `fmi2SetRealInputDerivatives` (only for an FMU that declares `canInterpolateInputs`).
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), CallError> {
        const F: &str = "fmi2SetRealInputDerivatives";
        self.require(
            F,
            self.capabilities.can_interpolate_inputs,
            "canInterpolateInputs",
        )?;
        self.same_len(F, vrs.len(), orders.len())?;
        self.same_len(F, vrs.len(), values.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; all three slices hold `vrs.len()` elements.
            unsafe {
                (f.set_real_input_derivatives)(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    orders.as_ptr(),
                    values.as_ptr(),
                )
            }
        })
    }

    /// `fmi2GetRealOutputDerivatives` (only for an FMU that declares `maxOutputDerivativeOrder` > 0).
    pub fn get_real_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<(), CallError> {
        const F: &str = "fmi2GetRealOutputDerivatives";
        if self.capabilities.max_output_derivative_order == 0 {
            return Err(CallError::new(
                &self.name,
                F,
                CallErrorKind::Unsupported {
                    capability: "maxOutputDerivativeOrder",
                },
            ));
        }
        self.same_len(F, vrs.len(), orders.len())?;
        self.same_len(F, vrs.len(), values.len())?;
        self.call(F, |f, c| {
            // SAFETY: the instance invariants; all three slices hold `vrs.len()` elements.
            unsafe {
                (f.get_real_output_derivatives)(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    orders.as_ptr(),
                    values.as_mut_ptr(),
                )
            }
        })
    }
}
