//! What `info` prints: an FMU's identity, capabilities, variables and output
//! dependencies, as plain aligned text.

use std::fmt::Write as _;

use model_description::{Initial, ModelDescription, Start, Unknown};

use crate::import::UnpackedFmu;

/// What loading the binary found, when `info --check` loaded it.
pub struct BinaryCheck {
    /// `fmi2GetTypesPlatform()` of the loaded binary.
    pub types_platform: String,
    /// `fmi2GetVersion()` of the loaded binary.
    pub version: String,
    /// How many FMI 2.0 co-simulation functions resolved.
    pub functions: usize,
}

/// Columns are padded to at most this many characters; a longer name (FMI sets no limit)
/// overflows its column. `format!` refuses widths above u16::MAX with a panic, so an
/// unbounded width would turn a 65,536-character variable name into a crash.
const MAX_PAD: usize = 80;

/// The whole report for one FMU.
pub fn describe(fmu: &UnpackedFmu, check: Option<&BinaryCheck>) -> String {
    let md = fmu.model_description();
    let mut out = String::new();

    let mut identity = vec![
        ("FMU", fmu.path().display().to_string()),
        ("Model name", md.model_name.clone()),
        ("FMI version", md.fmi_version.clone()),
        ("GUID", md.guid.clone()),
    ];
    for (label, value) in [
        ("Description", &md.description),
        ("Author", &md.author),
        ("Version", &md.version),
        ("Generation tool", &md.generation_tool),
        ("Naming", &md.variable_naming_convention),
    ] {
        if let Some(v) = value {
            identity.push((label, v.clone()));
        }
    }
    identity.push((
        "Co-simulation",
        match &md.co_simulation {
            Some(cs) => format!("modelIdentifier {}", cs.model_identifier),
            None => "no".to_string(),
        },
    ));
    identity.push((
        "Model exchange",
        match &md.model_exchange_identifier {
            Some(id) => format!("modelIdentifier {id}"),
            None => "no".to_string(),
        },
    ));
    if let Some(binary) = fmu.binary_relative_path() {
        let present = fmu.dir().join(&binary).is_file();
        identity.push((
            "Binary",
            format!("{binary} ({})", if present { "present" } else { "MISSING" }),
        ));
    }
    let platforms = fmu.platforms();
    identity.push((
        "Platforms",
        if platforms.is_empty() {
            "none".to_string()
        } else {
            platforms
                .iter()
                .map(|(p, files)| format!("{p} ({})", files.join(", ")))
                .collect::<Vec<_>>()
                .join("; ")
        },
    ));
    if let Some(check) = check {
        identity.push((
            "Binary check",
            format!(
                "loaded; {} functions resolved; fmi2GetVersion \"{}\"; fmi2GetTypesPlatform \"{}\"",
                check.functions, check.version, check.types_platform
            ),
        ));
    }
    if let Some(de) = &md.default_experiment {
        identity.push((
            "Default experiment",
            format!(
                "startTime {} stopTime {} tolerance {} stepSize {}",
                opt(de.start_time),
                opt(de.stop_time),
                opt(de.tolerance),
                opt(de.step_size)
            ),
        ));
    }
    if let Some(n) = md.number_of_event_indicators {
        identity.push(("Event indicators", n.to_string()));
    }
    let width = identity
        .iter()
        .map(|(l, _)| l.len())
        .max()
        .unwrap_or(0)
        .min(MAX_PAD);
    for (label, value) in &identity {
        let _ = writeln!(out, "{label:<width$}  {value}");
    }

    if let Some(cs) = &md.co_simulation {
        out.push_str("\nCapabilities\n");
        let flags = [
            ("needsExecutionTool", cs.needs_execution_tool),
            (
                "canHandleVariableCommunicationStepSize",
                cs.can_handle_variable_communication_step_size,
            ),
            ("canInterpolateInputs", cs.can_interpolate_inputs),
            ("canRunAsynchronuously", cs.can_run_asynchronuously),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                cs.can_be_instantiated_only_once_per_process,
            ),
            (
                "canNotUseMemoryManagementFunctions",
                cs.can_not_use_memory_management_functions,
            ),
            ("canGetAndSetFMUstate", cs.can_get_and_set_fmu_state),
            ("canSerializeFMUstate", cs.can_serialize_fmu_state),
            (
                "providesDirectionalDerivative",
                cs.provides_directional_derivative,
            ),
        ];
        let width = flags
            .iter()
            .map(|(n, _)| n.len())
            .max()
            .unwrap_or(0)
            .min(MAX_PAD);
        for (name, value) in flags {
            let _ = writeln!(out, "  {name:<width$}  {value}");
        }
        let _ = writeln!(
            out,
            "  {:<width$}  {}",
            "maxOutputDerivativeOrder", cs.max_output_derivative_order
        );
    }

    let _ = writeln!(out, "\nVariables ({})", md.model_variables.len());
    out.push_str(&variable_table(md));

    let structure = &md.model_structure;
    for (title, unknowns) in [
        ("Outputs", &structure.outputs),
        ("Derivatives", &structure.derivatives),
        ("Initial unknowns", &structure.initial_unknowns),
    ] {
        if unknowns.is_empty() && title != "Outputs" {
            continue;
        }
        let _ = writeln!(out, "\n{title} (ModelStructure, {})", unknowns.len());
        let names: Vec<String> = unknowns.iter().map(|u| name_at(md, u.index)).collect();
        let width = names
            .iter()
            .map(|n| n.chars().count())
            .max()
            .unwrap_or(0)
            .min(MAX_PAD);
        for (u, name) in unknowns.iter().zip(&names) {
            let _ = writeln!(out, "  {name:<width$}  depends on: {}", dependencies(md, u));
        }
    }
    out
}

fn variable_table(md: &ModelDescription) -> String {
    let header = [
        "name",
        "vr",
        "type",
        "causality",
        "variability",
        "initial",
        "start",
        "unit",
        "description",
    ];
    let rows: Vec<[String; 9]> = md
        .model_variables
        .iter()
        .map(|v| {
            let initial = match v.initial {
                Some(i) => i.to_string(),
                None => match Initial::default_for(v.causality, v.variability) {
                    Some(i) => format!("({i})"),
                    None => "-".to_string(),
                },
            };
            [
                v.name.clone(),
                v.value_reference.to_string(),
                v.var_type.to_string(),
                v.causality.to_string(),
                v.variability.to_string(),
                initial,
                v.start
                    .as_ref()
                    .map(start)
                    .unwrap_or_else(|| "-".to_string()),
                v.unit.clone().unwrap_or_else(|| "-".to_string()),
                v.description.clone().unwrap_or_default(),
            ]
        })
        .collect();
    let mut widths = header.map(str::len);
    for row in &rows {
        for (w, cell) in widths.iter_mut().zip(row) {
            *w = (*w).max(cell.chars().count()).min(MAX_PAD);
        }
    }
    let mut out = String::new();
    let mut line = |cells: &[&str]| {
        let mut text = String::from(" ");
        for (i, cell) in cells.iter().enumerate() {
            // The last column is free text: no padding after it.
            if i + 1 == cells.len() {
                let _ = write!(text, " {cell}");
            } else {
                let _ = write!(text, " {cell:<w$}", w = widths[i]);
            }
        }
        out.push_str(text.trim_end());
        out.push('\n');
    };
    line(&header);
    for row in &rows {
        let cells: Vec<&str> = row.iter().map(String::as_str).collect();
        line(&cells);
    }
    out
}

fn start(s: &Start) -> String {
    match s {
        Start::Real(x) => real(*x),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => format!("{s:?}"),
    }
}

fn opt(x: Option<f64>) -> String {
    x.map(real).unwrap_or_else(|| "-".to_string())
}

/// Shortest round-trip form; exponent notation where plain digits would run long
/// (`1e-6`, not `0.000001`; `1e300`, not three hundred digits).
fn real(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e15).contains(&magnitude) {
        x.to_string()
    } else {
        format!("{x:e}")
    }
}

fn name_at(md: &ModelDescription, index: usize) -> String {
    match md.variable_at(index) {
        Some(v) => v.name.clone(),
        None => format!("#{index}"),
    }
}

fn dependencies(md: &ModelDescription, u: &Unknown) -> String {
    let Some(deps) = &u.dependencies else {
        return "all knowns (no dependencies attribute)".to_string();
    };
    if deps.is_empty() {
        return "nothing".to_string();
    }
    deps.iter()
        .enumerate()
        .map(|(i, &d)| {
            let name = name_at(md, d);
            match u.dependencies_kind.as_ref().and_then(|k| k.get(i)) {
                Some(kind) => format!("{name} ({kind})"),
                None => name,
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::real;

    #[test]
    fn reals_read_like_the_xml() {
        assert_eq!(real(0.0), "0");
        assert_eq!(real(1.0), "1");
        assert_eq!(real(0.5), "0.5");
        assert_eq!(real(1e-6), "1e-6");
        assert_eq!(real(-2.5e20), "-2.5e20");
        assert_eq!(real(f64::INFINITY), "inf");
    }
}
