//! `--input input.csv`: time series applied to unconnected inputs, in FMPy's input-file
//! convention (a header row of names, the first column `time`, one row per sample, times
//! non-decreasing; a repeated time is a step in the signal).
//!
//! The values are those FMPy 0.3's `Input` class applies in `simulate_fmu`, computed with
//! the same floating-point operations so that a run agrees with FMPy's bit for bit at the
//! same communication points:
//!
//! - a Real input of variability `continuous` is interpolated linearly,
//!   `w0 * v0 + w1 * v1` with `w0 = (t1 - t) / (t1 - t0)` and `w1 = 1 - w0`; at a repeated
//!   time the value after the step is applied (the value before it in Initialization Mode);
//! - every other input (a discrete Real, Integer, Boolean) holds the last sample at or
//!   before `t`;
//! - a tunable parameter (FMPy's `Input` takes those too) is held like a discrete input and
//!   set at the same points: in Initialization Mode and before every step;
//! - before the first sample the first value holds, after the last the last;
//! - times are compared as Python's `math.isclose` does (relative 1e-9).
//!
//! Where the two masters differ: FMPy shortens a step to land on an input event when the
//! FMU can vary its step size; this master keeps its fixed grid, so a step in the signal
//! between two communication points takes effect at the next one. FMPy also records a row
//! *before* applying the inputs of that time, so an output with direct feedthrough shows
//! the previous step's input in FMPy's result and this time's input in ours.
//!
//! String inputs are refused (FMPy has no String setter for inputs either). Integer values
//! must be whole numbers in range and Boolean values 0 or 1 (or `true`/`false`); FMPy would
//! truncate, which hides a wrong column.

use std::path::{Path, PathBuf};

use model_description::{Causality, VarType, Variability};

use crate::bind::{Bound, VarInfo};
use crate::value::Value;

/// A parsed input file, not yet bound to a system.
#[derive(Clone, Debug)]
pub struct InputFile {
    /// The file.
    pub path: PathBuf,
    /// The sample times, in file order.
    pub time: Vec<f64>,
    /// One per column after `time`.
    pub columns: Vec<InputColumn>,
}

/// One column of an input file.
#[derive(Clone, Debug)]
pub struct InputColumn {
    /// The header's name (quotes removed).
    pub name: String,
    /// 1-based character column of the name in the header line.
    pub at: usize,
    /// One value per row.
    pub values: Vec<f64>,
    /// (line, character column) of each value, for messages about it.
    places: Vec<(usize, usize)>,
}

/// An input file that cannot be read or does not fit the system. The message starts with
/// `file:line:column:`.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct InputError(pub String);

fn err(path: &Path, line: usize, col: usize, what: impl std::fmt::Display) -> InputError {
    InputError(format!("{}:{line}:{col}: {what}", path.display()))
}

/// Splits a CSV line into (field, 1-based character column) pairs. Fields may be quoted with
/// `"` (as our results.csv and FMPy write names); a quoted field may hold commas.
fn fields(line: &str) -> Result<Vec<(String, usize)>, usize> {
    let mut out = Vec::new();
    let chars: Vec<char> = line.chars().collect();
    let mut i = 0;
    loop {
        let start = i;
        let mut field = String::new();
        // Leading blanks are not part of the value (FMPy's float() ignores them too).
        while i < chars.len() && (chars[i] == ' ' || chars[i] == '\t') {
            i += 1;
        }
        if i < chars.len() && chars[i] == '"' {
            i += 1;
            loop {
                match chars.get(i) {
                    None => return Err(start + 1),
                    Some('"') if chars.get(i + 1) == Some(&'"') => {
                        field.push('"');
                        i += 2;
                    }
                    Some('"') => {
                        i += 1;
                        break;
                    }
                    Some(&c) => {
                        field.push(c);
                        i += 1;
                    }
                }
            }
            while i < chars.len() && chars[i] != ',' {
                if !chars[i].is_whitespace() {
                    return Err(i + 1);
                }
                i += 1;
            }
        } else {
            while i < chars.len() && chars[i] != ',' {
                field.push(chars[i]);
                i += 1;
            }
            let trimmed = field.trim_end().len();
            field.truncate(trimmed);
        }
        out.push((field, start + 1));
        if i >= chars.len() {
            return Ok(out);
        }
        i += 1; // the comma
    }
}

fn number(text: &str) -> Option<f64> {
    match text {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => text.parse::<f64>().ok(),
    }
}

impl InputFile {
    /// Reads and checks `path`: header, one value per column in every row, finite numbers,
    /// finite non-decreasing times.
    pub fn load(path: &Path) -> Result<InputFile, InputError> {
        let bytes = std::fs::read(path)
            .map_err(|e| InputError(format!("{}: cannot read: {e}", path.display())))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            InputError(format!("{}:{line}: not UTF-8", path.display()))
        })?;
        Self::parse(path, &text)
    }

    /// As [`InputFile::load`], from the file's text.
    pub fn parse(path: &Path, text: &str) -> Result<InputFile, InputError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l)))
            .filter(|(_, l)| !l.trim().is_empty());
        let Some((header_line, header)) = lines.next() else {
            return Err(InputError(format!(
                "{}: empty; expected a header row `time,NAME,...` and rows of values",
                path.display()
            )));
        };
        let names = fields(header)
            .map_err(|col| err(path, header_line, col, "unterminated quoted name"))?;
        let (first, first_at) = &names[0];
        if first != "time" {
            return Err(err(
                path,
                header_line,
                *first_at,
                format!("the first column must be \"time\", not {first:?}"),
            ));
        }
        let mut columns: Vec<InputColumn> = Vec::new();
        for (name, at) in &names[1..] {
            if name.is_empty() {
                return Err(err(path, header_line, *at, "empty column name"));
            }
            if let Some(c) = columns.iter().find(|c| &c.name == name) {
                return Err(err(
                    path,
                    header_line,
                    *at,
                    format!("column {name:?} appears twice (first at column {})", c.at),
                ));
            }
            columns.push(InputColumn {
                name: name.clone(),
                at: *at,
                values: Vec::new(),
                places: Vec::new(),
            });
        }
        let mut time: Vec<f64> = Vec::new();
        for (line, row) in lines {
            let values = fields(row).map_err(|col| err(path, line, col, "unterminated quote"))?;
            if values.len() != names.len() {
                let col = values.last().map_or(1, |v| v.1);
                return Err(err(
                    path,
                    line,
                    col,
                    format!(
                        "{} values, the header has {} columns",
                        values.len(),
                        names.len()
                    ),
                ));
            }
            for (k, (value, col)) in values.iter().enumerate() {
                let name = &names[k].0;
                let x = number(value).ok_or_else(|| {
                    err(
                        path,
                        line,
                        *col,
                        format!("column {name:?}: {value:?} is not a number"),
                    )
                })?;
                if !x.is_finite() {
                    return Err(err(
                        path,
                        line,
                        *col,
                        format!("column {name:?}: {value:?} is not a finite number"),
                    ));
                }
                if k == 0 {
                    if let Some(&prev) = time.last() {
                        if x < prev {
                            return Err(err(
                                path,
                                line,
                                *col,
                                format!(
                                    "time {value} is before the previous row's {prev:?}; \
                                     times must not decrease"
                                ),
                            ));
                        }
                    }
                    time.push(x);
                } else {
                    columns[k - 1].values.push(x);
                    columns[k - 1].places.push((line, *col));
                }
            }
        }
        if time.is_empty() {
            return Err(err(path, header_line, 1, "a header but no rows of values"));
        }
        Ok(InputFile {
            path: path.to_path_buf(),
            time,
            columns,
        })
    }

    /// Binds the columns to unconnected inputs of `bound`. `single`: the system is one FMU
    /// and the columns name its variables whole; otherwise they are `COMPONENT.VAR`.
    pub fn bind(&self, bound: &Bound, single: bool) -> Result<Vec<InputSignal>, InputError> {
        let mut signals = Vec::new();
        for col in &self.columns {
            let here = |what: String| {
                err(
                    &self.path,
                    1,
                    col.at,
                    format!("column {:?}: {what}", col.name),
                )
            };
            let (c, var_name) = if single {
                (0, col.name.clone())
            } else {
                let (component, variable) = crate::scenario::split_variable(&col.name)
                    .ok_or_else(|| here("expected COMPONENT.VARIABLE".to_string()))?;
                let c = bound
                    .component_index(&component)
                    .ok_or_else(|| here(format!("the system has no component {component:?}")))?;
                (c, variable)
            };
            let comp = bound
                .components
                .get(c)
                .ok_or_else(|| here("the system has no component".to_string()))?;
            let var = bound.variable(c, &var_name).ok_or_else(|| {
                let inputs: Vec<&str> = comp
                    .description
                    .model_variables
                    .iter()
                    .filter(|v| {
                        v.causality == Causality::Input || v.variability == Variability::Tunable
                    })
                    .map(|v| v.name.as_str())
                    .collect();
                here(format!(
                    "{} has no variable {var_name:?} (its inputs and tunable parameters: {})",
                    comp.name,
                    if inputs.is_empty() {
                        "none".to_string()
                    } else {
                        inputs.join(", ")
                    }
                ))
            })?;
            // FMPy's `Input` takes inputs and tunable parameters (held, never interpolated).
            if var.causality != Causality::Input && var.variability != Variability::Tunable {
                return Err(here(format!(
                    "{}.{} is neither an input nor a tunable parameter (causality \"{}\", \
                     variability \"{}\")",
                    comp.name, var.name, var.causality, var.variability
                )));
            }
            if let Some(conn) = bound
                .connections
                .iter()
                .find(|k| k.to.0 == c && k.to.1.vr == var.vr && k.to.1.ty == var.ty)
            {
                return Err(here(format!(
                    "{}.{} is driven by the connection {}",
                    comp.name, var.name, conn.label
                )));
            }
            if let Some(p) = bound
                .parameters
                .iter()
                .find(|p| p.component == c && p.var.vr == var.vr && p.var.ty == var.ty)
            {
                return Err(here(format!(
                    "{}.{} is also given a value by {}; give it one way",
                    comp.name, var.name, p.origin
                )));
            }
            match var.ty {
                VarType::String => {
                    return Err(here(format!(
                        "{}.{} is a String; an input file gives numbers only",
                        comp.name, var.name
                    )))
                }
                VarType::Integer | VarType::Enumeration => {
                    for (x, (line, at)) in col.values.iter().zip(&col.places) {
                        if x.fract() != 0.0 || *x < f64::from(i32::MIN) || *x > f64::from(i32::MAX)
                        {
                            return Err(err(
                                &self.path,
                                *line,
                                *at,
                                format!(
                                    "column {:?}: {x} is not an Integer for {}.{}",
                                    col.name, comp.name, var.name
                                ),
                            ));
                        }
                    }
                }
                VarType::Boolean => {
                    for (x, (line, at)) in col.values.iter().zip(&col.places) {
                        if *x != 0.0 && *x != 1.0 {
                            return Err(err(
                                &self.path,
                                *line,
                                *at,
                                format!(
                                    "column {:?}: {x} is not a Boolean (0, 1, false, true) \
                                     for {}.{}",
                                    col.name, comp.name, var.name
                                ),
                            ));
                        }
                    }
                }
                VarType::Real => {}
            }
            signals.push(InputSignal {
                component: c,
                continuous: var.ty == VarType::Real && var.variability == Variability::Continuous,
                var,
                time: self.time.clone(),
                values: col.values.clone(),
            });
        }
        Ok(signals)
    }
}

/// One bound column: what to set, and its samples.
#[derive(Clone, Debug)]
pub struct InputSignal {
    /// The component's index in the bound system.
    pub component: usize,
    /// The input.
    pub var: VarInfo,
    /// Interpolated linearly (continuous Real) or held (all else).
    pub continuous: bool,
    time: Vec<f64>,
    values: Vec<f64>,
}

/// Python's `math.isclose(a, b)` with its defaults (rel_tol = 1e-9, abs_tol = 0), which
/// FMPy uses to compare times.
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl InputSignal {
    /// The value at `time`; `after_event`: at a repeated time, the value after the step
    /// (FMPy applies `after_event = False` in Initialization Mode and `True` before a step).
    pub fn at(&self, time: f64, after_event: bool) -> f64 {
        let (t, v) = (&self.time, &self.values);
        let n = t.len();
        if n < 2 {
            return v[0];
        }
        // numpy.searchsorted(t, time), side "left".
        let mut i0 = t.partition_point(|&x| x < time);
        if i0 == 0 {
            return v[0];
        }
        if i0 == n {
            return v[n - 1];
        }
        if !self.continuous {
            let mut i = i0 - 1;
            if after_event {
                while i + 1 < n && (t[i + 1] < time || isclose(time, t[i + 1])) {
                    i += 1;
                }
            }
            return v[i];
        }
        if isclose(time, t[i0]) && i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
            if after_event {
                while i0 < n - 1 && isclose(t[i0], t[i0 + 1]) {
                    i0 += 1;
                }
            }
            return v[i0];
        }
        // t[i0 - 1] < time <= t[i0], so t1 > t0.
        let (t0, t1, v0, v1) = (t[i0 - 1], t[i0], v[i0 - 1], v[i0]);
        let w0 = (t1 - time) / (t1 - t0);
        let w1 = 1.0 - w0;
        w0 * v0 + w1 * v1
    }

    /// The value at `time` as the input's type.
    pub fn value(&self, time: f64, after_event: bool) -> Value {
        let x = self.at(time, after_event);
        match self.var.ty {
            // Checked whole and in range when bound.
            VarType::Integer | VarType::Enumeration => Value::Integer(x as i32),
            VarType::Boolean => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signal(t: &[f64], v: &[f64], continuous: bool) -> InputSignal {
        InputSignal {
            component: 0,
            var: VarInfo {
                name: "u".into(),
                vr: 0,
                ty: VarType::Real,
                causality: Causality::Input,
                variability: if continuous {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                },
                index: 1,
                unit: None,
            },
            continuous,
            time: t.to_vec(),
            values: v.to_vec(),
        }
    }

    #[test]
    fn continuous_inputs_interpolate_and_take_the_value_after_a_step() {
        let s = signal(&[0.0, 1.0, 1.0, 2.0], &[0.0, 1.0, 5.0, 7.0], true);
        assert_eq!(s.at(-1.0, true), 0.0);
        assert_eq!(s.at(0.25, true), 0.25);
        assert_eq!(s.at(1.0, false), 1.0);
        assert_eq!(s.at(1.0, true), 5.0);
        assert_eq!(s.at(1.5, true), 6.0);
        assert_eq!(s.at(3.0, true), 7.0);
    }

    #[test]
    fn discrete_inputs_hold_the_last_sample() {
        let s = signal(&[0.0, 1.0, 2.0], &[3.0, 4.0, 5.0], false);
        assert_eq!(s.at(0.5, true), 3.0);
        assert_eq!(s.at(1.0, true), 4.0);
        assert_eq!(s.at(1.0, false), 3.0);
        assert_eq!(s.at(1.9, true), 4.0);
    }

    #[test]
    fn errors_name_the_file_line_and_column() {
        let p = Path::new("in.csv");
        let e = InputFile::parse(p, "time,u\n0,1\n0.5,x\n").unwrap_err();
        assert_eq!(e.0, "in.csv:3:5: column \"u\": \"x\" is not a number");
        let e = InputFile::parse(p, "time,u\n0,1\n1,2,3\n").unwrap_err();
        assert!(e.0.starts_with("in.csv:3:5: 3 values"), "{}", e.0);
        let e = InputFile::parse(p, "t,u\n0,1\n").unwrap_err();
        assert!(e.0.starts_with("in.csv:1:1: the first column"), "{}", e.0);
        let e = InputFile::parse(p, "time,u\n1,1\n0.5,2\n").unwrap_err();
        assert!(e.0.starts_with("in.csv:3:1: time 0.5 is before"), "{}", e.0);
        let e = InputFile::parse(p, "time,u,u\n0,1,2\n").unwrap_err();
        assert!(
            e.0.starts_with("in.csv:1:8: column \"u\" appears twice"),
            "{}",
            e.0
        );
        let e = InputFile::parse(p, "time,u\n").unwrap_err();
        assert!(e.0.contains("no rows"), "{}", e.0);
        let ok = InputFile::parse(p, "\"time\",\"u\"\r\n0, 1.5\r\n").unwrap();
        assert_eq!(ok.columns[0].values, vec![1.5]);
    }
}
