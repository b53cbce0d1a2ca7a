//! `validate`: everything that can be checked without running an FMU's code.
//!
//! For a system (or scenario): every FMU present and readable; SSP connectors, connections,
//! parameters and logged variables resolved against the FMUs' interfaces, with types,
//! causality and units matching; every input connected (or else named); every period exact
//! and the common time base within binary64's exact range; the evaluation order at
//! initialization and at a tick where every component is due, or the algebraic loop.
//! For a single FMU: that it opens and is a co-simulation FMU, with its interface summary.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::bind;
use crate::import::{Fmu, OpenOptions, UnpackedFmu};
use crate::input::InputFile;
use crate::interface;
use crate::master::{evaluation_order, Timing};
use crate::run::{check_replacements, load, Loaded, PrepareError};
use crate::system::Overrides;
use crate::task::Task;

/// What `validate` found.
#[derive(Debug, Default)]
pub struct Report {
    /// What was found, in order.
    pub lines: Vec<String>,
    /// What keeps the system from running.
    pub errors: Vec<String>,
    /// What runs but is probably not meant (e.g. a latency off the destination's grid).
    pub warnings: Vec<String>,
}

impl Report {
    /// No errors.
    pub fn ok(&self) -> bool {
        self.errors.is_empty()
    }

    /// The report as printed, errors and warnings last.
    pub fn render(&self) -> String {
        let mut s = String::new();
        for l in &self.lines {
            s.push_str(l);
            s.push('\n');
        }
        for w in &self.warnings {
            s.push_str(&format!("warning: {w}\n"));
        }
        for e in &self.errors {
            s.push_str(&format!("error: {e}\n"));
        }
        s.push_str(&if self.ok() {
            format!("valid ({} warnings)\n", self.warnings.len())
        } else {
            format!(
                "invalid: {} errors, {} warnings\n",
                self.errors.len(),
                self.warnings.len()
            )
        });
        s
    }
}

/// Validates a system or scenario. Files that cannot be parsed at all are an `Err`;
/// everything else goes into the report.
pub fn validate_system(
    target: &Path,
    overrides: &Overrides,
    tasks: &[Task],
) -> Result<Report, PrepareError> {
    let loaded = load(target, overrides, tasks)?;
    let spec = &loaded.spec;
    let mut r = Report::default();
    r.lines.push(format!(
        "system {:?} ({}): {} components, {} connections",
        spec.name,
        spec.source.display(),
        spec.components.len(),
        spec.connections.len()
    ));

    let mut unpacked: HashMap<PathBuf, UnpackedFmu> = HashMap::new();
    let mut missing = 0;
    for c in &spec.components {
        let period = c
            .period
            .as_ref()
            .map(|(p, _)| format!("period {p} s"))
            .unwrap_or_else(|| "no period".to_string());
        if !c.fmu.is_file() {
            missing += 1;
            r.errors.push(format!(
                "{}: component {}: FMU {} is missing",
                c.fmu_origin,
                c.name,
                c.fmu.display()
            ));
            r.lines.push(format!(
                "  {} = {} ({period}): MISSING",
                c.name,
                c.fmu.display()
            ));
            r.lines.extend(expected_interface(spec, c));
            continue;
        }
        if !unpacked.contains_key(&c.fmu) {
            match UnpackedFmu::open(&c.fmu, &OpenOptions::default()) {
                Ok(u) => {
                    unpacked.insert(c.fmu.clone(), u);
                }
                Err(e) => {
                    r.errors.push(format!("component {}: {e}", c.name));
                    r.lines.push(format!(
                        "  {} = {} ({period}): UNREADABLE",
                        c.name,
                        c.fmu.display()
                    ));
                    continue;
                }
            }
        }
        let md = unpacked[&c.fmu].model_description();
        r.lines.push(format!(
            "  {} = {} ({period}): {} {}, GUID {}",
            c.name,
            c.fmu.display(),
            md.model_name,
            if md.co_simulation.is_some() {
                "co-simulation"
            } else {
                "NOT co-simulation"
            },
            md.guid
        ));
    }
    if missing > 0 {
        r.lines.push(format!(
            "{missing} FMU(s) missing; the checks below that need them are skipped"
        ));
    }

    if let Err(e) = check_replacements(spec, &|path| {
        unpacked
            .get(path)
            .map(|u| interface::ports(u.model_description()))
    }) {
        r.errors.push(e.to_string());
    }

    let descriptions: Vec<Option<&model_description::ModelDescription>> = spec
        .components
        .iter()
        .map(|c| unpacked.get(&c.fmu).map(|u| u.model_description()))
        .collect();
    let (bound, problems) = bind::bind(spec, &descriptions);
    r.errors.extend(problems.errors);
    r.warnings.extend(problems.warnings);

    if let Some(bound) = bound {
        match Timing::of(&bound, &[bound.log_period]) {
            Ok(t) => {
                r.lines.push(format!(
                    "time base: 1/{} s; stop after {} ticks",
                    t.base.ticks_per_second(),
                    t.stop_ticks
                ));
                for (c, p) in bound.components.iter().zip(&t.periods) {
                    let h = c.period.to_f64();
                    let exact = if c.period.den().is_power_of_two() {
                        "exact in binary64"
                    } else {
                        "passed as the nearest binary64"
                    };
                    r.lines.push(format!(
                        "  {}: period {} s = {p} ticks; fmi2DoStep h = {h:?} ({exact})",
                        c.name, c.period
                    ));
                    // A decimal read as the fraction it rounds (Rational::parse_period)
                    // carries that in its origin: show where, and what it became.
                    if c.period_origin.to_string().contains(" read as ") {
                        r.lines.push(format!("    {}", c.period_origin));
                    }
                }
                for (conn, lat) in bound.connections.iter().zip(&t.latencies) {
                    let Some(lat) = lat else { continue };
                    let dest = &bound.components[conn.to.0];
                    let p = t.periods[conn.to.0];
                    let note = if lat % p == 0 {
                        String::new()
                    } else {
                        r.warnings.push(format!(
                            "{}: {}: the latency is not a multiple of {}'s period {} s; the \
                             value is picked up at its next tick after the latency",
                            conn.origin, conn.label, dest.name, dest.period
                        ));
                        " (rounded up to the receiver's ticks)".to_string()
                    };
                    r.lines.push(format!(
                        "  {}: latency {} s{note}",
                        conn.label,
                        conn.latency.map(|l| l.to_string()).unwrap_or_default()
                    ));
                }
            }
            Err(e) => r.errors.push(e.to_string()),
        }
        match evaluation_order(&bound) {
            Ok((init, step)) => {
                r.lines
                    .push("evaluation order at initialization:".to_string());
                r.lines.extend(
                    init.iter()
                        .enumerate()
                        .map(|(i, s)| format!("  {}. {s}", i + 1)),
                );
                r.lines.push(
                    "evaluation order at a tick where all are due (then all step):".to_string(),
                );
                r.lines.extend(
                    step.iter()
                        .enumerate()
                        .map(|(i, s)| format!("  {}. {s}", i + 1)),
                );
            }
            Err(e) => r.errors.push(e.to_string()),
        }
    }
    Ok(r)
}

/// `validate --input FILE`: the input file bound to the loaded system (or single FMU) as
/// `run --input` binds it — each column to an unconnected input or tunable parameter, with
/// how it is applied — without running anything. The system's own problems are the other
/// checks' to report; here they only stop the binding.
pub fn validate_input(loaded: &Loaded, file: &InputFile) -> Report {
    let mut r = Report::default();
    let spec = &loaded.spec;
    let mut unpacked: HashMap<PathBuf, UnpackedFmu> = HashMap::new();
    for c in &spec.components {
        if unpacked.contains_key(&c.fmu) {
            continue;
        }
        match UnpackedFmu::open(&c.fmu, &OpenOptions::default()) {
            Ok(u) => {
                unpacked.insert(c.fmu.clone(), u);
            }
            Err(e) => {
                r.errors.push(format!(
                    "{}: not bound: component {}: {e}",
                    file.path.display(),
                    c.name
                ));
                return r;
            }
        }
    }
    let descriptions: Vec<Option<&model_description::ModelDescription>> = spec
        .components
        .iter()
        .map(|c| unpacked.get(&c.fmu).map(|u| u.model_description()))
        .collect();
    let Some(bound) = bind::bind(spec, &descriptions).0 else {
        r.errors.push(format!(
            "{}: not bound: the system has errors",
            file.path.display()
        ));
        return r;
    };
    match file.bind(&bound, loaded.single_fmu) {
        Ok(signals) => {
            r.lines.push(format!(
                "input file {}: {} rows, t = {:?} … {:?} s",
                file.path.display(),
                file.time.len(),
                file.time.first().copied().unwrap_or(0.0),
                file.time.last().copied().unwrap_or(0.0),
            ));
            for s in &signals {
                r.lines.push(format!(
                    "  {}.{} ({} {}): {}",
                    bound.components[s.component].name,
                    s.var.name,
                    s.var.causality,
                    s.var.ty,
                    if s.continuous { "linear" } else { "hold" }
                ));
            }
        }
        Err(e) => r.errors.push(e.to_string()),
    }
    r
}

/// Validates one FMU file without running its code.
pub fn validate_fmu(path: &Path) -> Report {
    let mut r = Report::default();
    match UnpackedFmu::open(path, &OpenOptions::default()) {
        Err(e) => r.errors.push(e.to_string()),
        Ok(u) => {
            let md = u.model_description();
            r.lines.push(format!(
                "{}: {} (FMI {}), GUID {}",
                path.display(),
                md.model_name,
                md.fmi_version,
                md.guid
            ));
            match &md.co_simulation {
                None => r.errors.push(format!(
                    "{}: not a co-simulation FMU (no <CoSimulation>)",
                    path.display()
                )),
                Some(_) => match u.binary_relative_path() {
                    Some(bin) if !u.dir().join(&bin).is_file() => r.errors.push(format!(
                        "{}: no binary for this platform ({bin} is missing)",
                        path.display()
                    )),
                    // Load it as `run` does (dlopen, every fmi2 co-simulation function, the
                    // types platform and version): a binary lacking the fmi2 symbols, or
                    // one the loader refuses, is no valid FMU.
                    _ => match Fmu::open(path) {
                        Ok(fmu) => r.lines.push(format!(
                            "  binary loads: {} FMI 2.0 co-simulation functions, \
                             fmi2GetTypesPlatform {:?}, fmi2GetVersion {:?}",
                            fmi2::abi::CS_FUNCTION_NAMES.len(),
                            fmu.types_platform(),
                            fmu.version()
                        )),
                        Err(e) => r.errors.push(e.to_string()),
                    },
                },
            }
            let ports = interface::ports(md);
            r.lines.push(format!(
                "  {} inputs, {} outputs",
                ports.iter().filter(|p| p.causality == "input").count(),
                ports.iter().filter(|p| p.causality == "output").count()
            ));
            if md
                .default_experiment
                .as_ref()
                .and_then(|d| d.step_size)
                .is_none()
            {
                r.warnings.push(format!(
                    "{}: no DefaultExperiment stepSize; a system must give its period",
                    path.display()
                ));
            }
        }
    }
    r
}

/// What the system expects of a component whose FMU is missing: the inputs and outputs its
/// connectors declare and the parameters the system and scenario set.
fn expected_interface(
    spec: &crate::system::SystemSpec,
    c: &crate::system::ComponentSpec,
) -> Vec<String> {
    let list = |kind: crate::ssp::ConnectorKind| -> Vec<String> {
        c.connectors
            .iter()
            .filter(|k| k.kind == kind)
            .map(|k| match k.var_type {
                Some(t) => format!("{} ({t})", k.name),
                None => k.name.clone(),
            })
            .collect()
    };
    let mut params: Vec<&str> = Vec::new();
    for p in spec
        .parameters
        .iter()
        .filter(|p| p.target.component == c.name)
    {
        if !params.contains(&p.target.variable.as_str()) {
            params.push(&p.target.variable);
        }
    }
    let mut out = Vec::new();
    for (what, names) in [
        ("inputs", list(crate::ssp::ConnectorKind::Input)),
        ("outputs", list(crate::ssp::ConnectorKind::Output)),
    ] {
        if !names.is_empty() {
            out.push(format!(
                "      expected {what} ({}): {}",
                names.len(),
                names.join(", ")
            ));
        }
    }
    if !params.is_empty() {
        out.push(format!(
            "      expected parameters ({}): {}",
            params.len(),
            params.join(", ")
        ));
    }
    out
}
