//! A whole run, as the CLI and the tests do it: load the system (and scenario), check it,
//! open the FMUs, run the master with the observers, and write `results.csv`, `run.json`
//! and, when the scenario's task evaluates runs, `summary.json` into the output folder.
//!
//! When the run stops on an error, the rows logged so far are flushed and run.json records
//! the error before any instance is freed; every instance is then freed.

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::bind::{self, Bound, VarInfo};
use crate::import::{Fmu, ImportError, OpenOptions, UnpackedFmu};
use crate::input::{InputError, InputFile};
use crate::interface;
use crate::master::{Master, MasterConfig, RunError, SlotRef};
use crate::observe::csv::CsvWriter;
use crate::observe::record::{self, RunRecord};
use crate::pacing::{Pacer, PacingReport};
use crate::scenario::{Scenario, ScenarioError};
use crate::ssp::{SspError, SystemDescription};
use crate::system::{is_scenario, Overrides, SpecError, SystemSpec};
use crate::task::{Evaluator, Report, Task};

/// A system loaded from its files, before any FMU is opened.
pub struct Loaded {
    /// The SSP system as read.
    pub system: SystemDescription,
    /// The scenario, when the target was one.
    pub scenario: Option<Scenario>,
    /// System, scenario and command line combined.
    pub spec: SystemSpec,
    /// `--input`: time series for unconnected inputs, bound when the run opens the FMUs.
    pub inputs: Option<InputFile>,
    /// The target was a single FMU: input columns name its variables whole.
    pub single_fmu: bool,
}

/// Why a system cannot be run (before any FMU is instantiated).
#[derive(Debug, thiserror::Error)]
pub enum PrepareError {
    /// The SSP system is invalid or unreadable.
    #[error(transparent)]
    Ssp(#[from] SspError),
    /// The scenario is invalid or unreadable.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A setting names something the system does not have.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// An FMU cannot be opened.
    #[error(transparent)]
    Import(#[from] ImportError),
    /// The `--input` file does not fit the system.
    #[error(transparent)]
    Input(#[from] InputError),
    /// Binding found these problems (each names its file and line).
    #[error("{}", problems.join("\n"))]
    Problems {
        /// One message per problem.
        problems: Vec<String>,
    },
    /// A `--replace` FMU does not have the interface of the one it replaces.
    #[error(
        "--replace {component}={}: refused, its interface differs from {expected}:\n  {}",
        fmu.display(),
        differences.join("\n  ")
    )]
    Replace {
        /// The component.
        component: String,
        /// The offered FMU.
        fmu: PathBuf,
        /// What its interface was compared with.
        expected: String,
        /// Each difference.
        differences: Vec<String>,
    },
}

/// Reads `target` (a scenario `.toml`, or a system: folder, `.ssd` or `.ssp`) and applies
/// the overrides.
/// `tasks` are the tasks whose scenario sections the master understands.
pub fn load(target: &Path, overrides: &Overrides, tasks: &[Task]) -> Result<Loaded, PrepareError> {
    if is_fmu(target) {
        return load_fmu(target, overrides, None);
    }
    let scenario = if is_scenario(target) {
        Some(Scenario::load(target, tasks)?)
    } else {
        None
    };
    let system_path = scenario
        .as_ref()
        .map_or(target.to_path_buf(), |s| s.system.clone());
    let system = SystemDescription::load(&system_path)?;
    let spec = SystemSpec::assemble(&system, scenario.as_ref(), overrides)?;
    Ok(Loaded {
        system,
        scenario,
        spec,
        inputs: None,
        single_fmu: false,
    })
}

/// Whether `target` names a single FMU (`.fmu`), which [`load`] runs as a system of one.
pub fn is_fmu(target: &Path) -> bool {
    target
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("fmu"))
}

/// A single FMU as a system of one component (see [`SystemDescription::single_fmu`]), run at
/// `step` (and where it was given) or its DefaultExperiment stepSize. A `--set` whose
/// component is empty names a variable of that FMU: variable names may contain dots
/// (`stone[0].x`), so the CLI cannot split them for a single FMU.
pub fn load_fmu(
    target: &Path,
    overrides: &Overrides,
    step: Option<(crate::time::Rational, crate::origin::Origin)>,
) -> Result<Loaded, PrepareError> {
    let unpacked = UnpackedFmu::open(target, &OpenOptions::default())?;
    let system = SystemDescription::single_fmu(target, unpacked.model_description(), step)?;
    let name = system
        .components
        .first()
        .map(|c| c.name.clone())
        .unwrap_or_default();
    let mut overrides = overrides.clone();
    for (var, _) in &mut overrides.set {
        if var.component.is_empty() {
            var.component = name.clone();
        }
    }
    let spec = SystemSpec::assemble(&system, None, &overrides)?;
    Ok(Loaded {
        system,
        scenario: None,
        spec,
        inputs: None,
        single_fmu: true,
    })
}

/// Checks each replaced component's new FMU against what it replaces: the original FMU's
/// inputs and outputs, or, when that FMU is not there, the SSP's connector declarations.
pub fn check_replacements(
    spec: &SystemSpec,
    offered: &dyn Fn(&Path) -> Option<Vec<interface::Port>>,
) -> Result<(), PrepareError> {
    for c in &spec.components {
        let Some(original) = &c.replaced else {
            continue;
        };
        let Some(new_ports) = offered(&c.fmu) else {
            continue; // the FMU itself fails to open, reported where it is opened
        };
        let (expected, ports) = match UnpackedFmu::open(original, &OpenOptions::default()) {
            Ok(fmu) => (
                original.display().to_string(),
                interface::ports(fmu.model_description()),
            ),
            Err(_) if !c.connectors.is_empty() => (
                format!(
                    "the connectors {} declares for {}",
                    spec.source.display(),
                    c.name
                ),
                interface::declared_ports(&c.connectors),
            ),
            Err(e) => {
                return Err(PrepareError::Problems {
                    problems: vec![format!(
                        "{}: cannot check the replacement of {}: the original FMU cannot be \
                         read ({e}) and the system declares no connectors for it",
                        c.fmu_origin, c.name
                    )],
                })
            }
        };
        let differences = interface::differences(&ports, &new_ports);
        if !differences.is_empty() {
            return Err(PrepareError::Replace {
                component: c.name.clone(),
                fmu: c.fmu.clone(),
                expected,
                differences,
            });
        }
    }
    Ok(())
}

/// Output settings of a run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Folder for results.csv, run.json and summary.json (created).
    pub output: PathBuf,
    /// `--real-time FACTOR`.
    pub real_time: Option<f64>,
    /// `loggingOn` for the FMUs.
    pub fmu_logging: bool,
}

/// What a completed run wrote and measured.
#[derive(Debug)]
pub struct Outcome {
    /// results.csv.
    pub results: PathBuf,
    /// run.json.
    pub record: PathBuf,
    /// The evaluator's report and where summary.json is.
    pub summary: Option<(Report, PathBuf)>,
    /// Why there is no summary, for a scenario whose task evaluates runs.
    pub evaluation_note: Option<String>,
    /// fmi2DoStep calls per component.
    pub steps: Vec<(String, u64)>,
    /// Rows written to results.csv.
    pub rows: u64,
    /// Simulated time (s).
    pub simulated_s: f64,
    /// Wall time of the run (s).
    pub wall_time_s: f64,
    /// With `--real-time`: how well the run kept to the clock.
    pub pacing: Option<PacingReport>,
    /// Binding warnings (each names its file and line).
    pub warnings: Vec<String>,
    /// Set when an FMU ended the run before the stop time.
    pub terminated_by: Option<record::TerminationRecord>,
}

/// Why a run did not complete.
#[derive(Debug, thiserror::Error)]
pub enum ExecuteError {
    /// It could not start.
    #[error(transparent)]
    Prepare(#[from] PrepareError),
    /// It stopped on an error; the results up to it and the run record were written.
    #[error(
        "{error}\n({}; {})",
        match results {
            Some(r) => format!("results up to the error: {}", r.display()),
            None => "no results: it stopped before the first row".to_string(),
        },
        match record_error {
            None => format!("run record: {}", record.display()),
            Some(e) => format!("run record {} NOT written: {e}", record.display()),
        }
    )]
    Stopped {
        /// The error, naming the component, call and time.
        error: Box<RunError>,
        /// results.csv, when it holds a row.
        results: Option<PathBuf>,
        /// run.json.
        record: PathBuf,
        /// Why run.json could not be written, if it could not.
        record_error: Option<String>,
    },
    /// SIGINT, SIGTERM or SIGHUP had arrived before the run started (a sweep's later
    /// courses): nothing was opened or written.
    #[error("interrupted by {} before the run started; nothing was written", crate::interrupt::name(*signal))]
    NotStarted {
        /// The signal's number.
        signal: i32,
    },
    /// An output file could not be written.
    #[error("cannot write {}: {error}", path.display())]
    Output {
        /// The file.
        path: PathBuf,
        /// Why.
        error: std::io::Error,
    },
}

impl ExecuteError {
    /// The master's error, when the run stopped on one.
    pub fn run_error(&self) -> Option<&RunError> {
        match self {
            ExecuteError::Stopped { error, .. } => Some(error.as_ref()),
            _ => None,
        }
    }
}

/// The evaluator's signals resolved against the bound system: per group that is present,
/// the group's index, its component and where its first variable is among the observed.
struct Resolved {
    groups: Vec<(usize, usize, usize, usize)>,
}

/// Appends the evaluator's signals to `observed`, or says why there is no evaluation.
fn resolve_signals(
    evaluator: &dyn Evaluator,
    bound: &Bound,
    observed: &mut Vec<(usize, VarInfo)>,
) -> Result<Resolved, String> {
    let mut vars = Vec::new();
    let mut groups = Vec::new();
    for (g, group) in evaluator.signals().iter().enumerate() {
        let Some(c) = bound.component_index(&group.component) else {
            if group.optional {
                continue;
            }
            return Err(format!(
                "evaluation skipped: the system has no component {:?}",
                group.component
            ));
        };
        let first = observed.len() + vars.len();
        let mut found = Vec::with_capacity(group.variables.len());
        for name in &group.variables {
            match bound.variable(c, name) {
                Some(v) => found.push((c, v)),
                // An optional group is all or nothing: a component without one of its
                // variables is not the kind of component it is for.
                None if group.optional => break,
                None => {
                    return Err(format!(
                        "evaluation skipped: {} has no variable {name:?}",
                        bound.components[c].name
                    ))
                }
            }
        }
        if found.len() < group.variables.len() {
            continue;
        }
        vars.extend(found);
        groups.push((g, c, first, group.variables.len()));
    }
    observed.extend(vars);
    Ok(Resolved { groups })
}

/// A component the scenario's task must evaluate (a required signal group) that the system
/// does not have is the scenario's error, not a reason to skip the evaluation quietly.
fn check_roles(
    evaluator: &dyn Evaluator,
    bound: &Bound,
    scenario: Option<&Scenario>,
) -> Result<(), PrepareError> {
    let names: Vec<&str> = bound.components.iter().map(|c| c.name.as_str()).collect();
    let mut problems = Vec::new();
    for group in evaluator.signals() {
        if group.optional || bound.component_index(&group.component).is_some() {
            continue;
        }
        // The scenario names the role's component as a TOML string; its first mention is
        // where to fix it (the default roles name none, so then the file alone).
        let place = match scenario {
            Some(s) => {
                let quoted = format!("\"{}\"", group.component);
                match s.text.lines().position(|l| l.contains(&quoted)) {
                    Some(i) => format!("{}:{}", s.file.display(), i + 1),
                    None => s.file.display().to_string(),
                }
            }
            None => "the scenario".to_string(),
        };
        problems.push(format!(
            "{place}: the evaluation reads component {:?}, which the system does not have \
             (it has {})",
            group.component,
            names.join(", ")
        ));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(PrepareError::Problems { problems })
    }
}

/// A loaded system with its FMUs opened (binaries loaded, nothing instantiated) and bound.
pub struct Opened {
    /// One per FMU file; components naming the same file share it.
    pub fmus: HashMap<PathBuf, Fmu>,
    /// The system bound to the FMUs' interfaces.
    pub bound: Bound,
    /// Binding warnings.
    pub warnings: Vec<String>,
}

impl Opened {
    /// The FMU of each component, in order.
    pub fn component_fmus(&self, spec: &SystemSpec) -> Vec<&Fmu> {
        spec.components
            .iter()
            .filter_map(|c| self.fmus.get(&c.fmu))
            .collect()
    }
}

/// Opens every FMU, checks replacements and binds the system.
pub fn open(spec: &SystemSpec) -> Result<Opened, PrepareError> {
    let mut fmus: HashMap<PathBuf, Fmu> = HashMap::new();
    let mut problems = Vec::new();
    for c in &spec.components {
        if fmus.contains_key(&c.fmu) {
            continue;
        }
        if !c.fmu.is_file() {
            problems.push(format!(
                "{}: component {}: FMU {} not found",
                c.fmu_origin,
                c.name,
                c.fmu.display()
            ));
            continue;
        }
        match Fmu::open(&c.fmu) {
            Ok(f) => {
                fmus.insert(c.fmu.clone(), f);
            }
            Err(e) => problems.push(format!("component {}: {e}", c.name)),
        }
    }
    if !problems.is_empty() {
        return Err(PrepareError::Problems { problems });
    }
    check_replacements(spec, &|path| {
        fmus.get(path)
            .map(|f| interface::ports(f.model_description()))
    })?;
    let descriptions: Vec<Option<&model_description::ModelDescription>> = spec
        .components
        .iter()
        .map(|c| fmus.get(&c.fmu).map(|f| f.model_description()))
        .collect();
    let (bound, problems) = bind::bind(spec, &descriptions);
    let Some(bound) = bound else {
        return Err(PrepareError::Problems {
            problems: problems.errors,
        });
    };
    Ok(Opened {
        fmus,
        bound,
        warnings: problems.warnings,
    })
}

/// A write error of results.csv, with what the file still holds.
fn kept_note(error: std::io::Error, (rows, last): (u64, Option<f64>)) -> std::io::Error {
    let kept = match last {
        Some(t) => format!("{rows} whole rows up to t = {t:?} s are kept"),
        None => "only the header is kept".to_string(),
    };
    std::io::Error::new(error.kind(), format!("{error}; {kept}"))
}

/// Opens the FMUs, binds the system to them and runs it.
pub fn execute(
    loaded: &Loaded,
    options: &RunOptions,
    progress: &mut dyn FnMut(f64, f64),
) -> Result<Outcome, ExecuteError> {
    // Once a termination signal has arrived no run starts: a sweep's remaining courses end
    // here at once instead of each unpacking and initializing its FMUs to stop at tick 0.
    if let Some(signal) = crate::interrupt::pending() {
        return Err(ExecuteError::NotStarted { signal });
    }
    let spec = &loaded.spec;
    let opened = open(spec)?;
    let bound = &opened.bound;
    let warnings = opened.warnings.clone();
    if let Some(e) = &spec.evaluator {
        check_roles(&*(e.make)(), bound, loaded.scenario.as_ref())?;
    }
    let inputs = match &loaded.inputs {
        Some(file) => file
            .bind(bound, loaded.single_fmu)
            .map_err(PrepareError::from)?,
        None => Vec::new(),
    };
    // Binding warned that these inputs keep their start value; the input file drives them.
    let driven: Vec<String> = inputs
        .iter()
        .map(|s| {
            format!(
                "input {}.{} is not connected",
                bound.components[s.component].name, s.var.name
            )
        })
        .collect();
    let warnings: Vec<String> = warnings
        .into_iter()
        .filter(|w| !driven.iter().any(|d| w.contains(d.as_str())))
        .collect();

    fs::create_dir_all(&options.output).map_err(|error| ExecuteError::Output {
        path: options.output.clone(),
        error,
    })?;
    let results = options.output.join("results.csv");
    let record_path = options.output.join("run.json");
    let summary_path = options.output.join("summary.json");
    // An earlier run's files go together, before anything of this run is written: a folder
    // never holds one run's run.json beside another's results.csv, even after a crash.
    let strings_path = options.output.join(crate::observe::csv::STRINGS_FILE);
    for stale in [&record_path, &summary_path, &results, &strings_path] {
        match fs::remove_file(stale) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(error) => {
                return Err(ExecuteError::Output {
                    path: stale.clone(),
                    error,
                })
            }
        }
    }

    let mut observed = bound.log_columns.clone();
    let ncols = observed.len();
    let mut evaluation_note = None;
    let mut evaluator = spec.evaluator.as_ref().map(|e| (e.make)());
    let resolved = match evaluator.as_deref() {
        None => None,
        Some(ev) => match resolve_signals(ev, bound, &mut observed) {
            Ok(r) => Some(r),
            Err(note) => {
                evaluation_note = Some(note);
                evaluator = None;
                None
            }
        },
    };

    let fmu_refs = opened.component_fmus(spec);
    let started_at = record::utc_now();
    let wall = Instant::now();
    let mut record = RunRecord {
        master: record::MasterInfo::this(),
        started_at,
        wall_time_s: 0.0,
        system: spec.source.display().to_string(),
        scenario: loaded.scenario.as_ref().map(|s| record::ScenarioInfo {
            file: s.file.display().to_string(),
            text: s.text.clone(),
        }),
        start_time_s: spec.start.to_f64(),
        stop_time_s: bound.stop.map_or(f64::NAN, |s| s.to_f64()),
        timebase_ticks_per_second: 0,
        components: Vec::new(),
        connections: bound
            .connections
            .iter()
            .map(|c| record::ConnectionRecord {
                connection: c.label.clone(),
                latency_s: c.latency.map(|l| l.to_string()),
            })
            .collect(),
        parameters: Default::default(),
        parameters_set: bound
            .parameters
            .iter()
            .map(|p| record::ParameterSetRecord {
                variable: format!("{}.{}", bound.components[p.component].name, p.var.name),
                value: crate::value::value_json(&p.value),
                from: p.origin.to_string(),
            })
            .collect(),
        results: Some("results.csv".to_string()),
        string_results: bound
            .log_columns
            .iter()
            .any(|(_, v)| v.ty == model_description::VarType::String)
            .then(|| crate::observe::csv::STRINGS_FILE.to_string()),
        wall_clock_columns: bound
            .log_columns
            .iter()
            .filter(|(c, v)| {
                bound.components[*c]
                    .description
                    .model_variables
                    .iter()
                    .find(|m| m.value_reference == v.vr && m.var_type == v.ty)
                    .and_then(|m| m.description.as_deref())
                    .is_some_and(|d| d.contains("not deterministic"))
            })
            .map(|(c, v)| format!("{}.{}", bound.components[*c].name, v.name))
            .collect(),
        pacing: None,
        input: match &loaded.inputs {
            Some(file) => Some(record::InputRecord {
                file: file.path.display().to_string(),
                sha256: record::sha256_file(&file.path).map_err(|error| ExecuteError::Output {
                    path: file.path.clone(),
                    error,
                })?,
                columns: inputs
                    .iter()
                    .map(|s| {
                        (
                            format!("{}.{}", bound.components[s.component].name, s.var.name),
                            if s.continuous { "linear" } else { "hold" },
                        )
                    })
                    .collect(),
            }),
            None => None,
        },
        outcome: record::Outcome {
            status: "failed",
            error: None,
            failed_component: None,
            failed_at_s: None,
            simulated_until_s: spec.start.to_f64(),
            terminated_by: None,
        },
    };
    for (c, b) in spec.components.iter().zip(&bound.components) {
        let sha256 = record::sha256_file(&c.fmu).map_err(|error| ExecuteError::Output {
            path: c.fmu.clone(),
            error,
        })?;
        record.components.push(record::ComponentRecord {
            name: c.name.clone(),
            fmu: c.fmu.display().to_string(),
            sha256,
            guid: b.description.guid.clone(),
            model_name: b.description.model_name.clone(),
            period_s: b.period.to_string(),
            steps: 0,
        });
    }

    let clocks = [bound.log_period];
    let names: Vec<String> = bound.log_columns[..ncols]
        .iter()
        .map(|(c, v)| format!("{}.{}", bound.components[*c].name, v.name))
        .collect();

    // `rows`: rows in results.csv. With none the run never produced a result, and a
    // header-only file would only pass for one: it is removed, and the message says so.
    // `pacing`: a failed or interrupted real-time run keeps its pacing report (overruns,
    // jitter): how the clock was kept up to the failure may be why it failed.
    let stopped = |error: RunError,
                   record: &mut RunRecord,
                   simulated: f64,
                   rows: u64,
                   pacing: Option<PacingReport>| {
        record.pacing = pacing;
        if rows == 0 {
            let _ = fs::remove_file(&results);
            let _ = fs::remove_file(&strings_path);
            record.results = None;
            record.string_results = None;
        }
        if matches!(error, RunError::Interrupted { .. }) {
            record.outcome.status = "interrupted";
        }
        record.outcome.error = Some(error.to_string());
        record.outcome.failed_component = error.component().map(str::to_string);
        record.outcome.failed_at_s = error.time();
        record.outcome.simulated_until_s = simulated;
        record.wall_time_s = wall.elapsed().as_secs_f64();
        let record_error = record.write(&record_path).err().map(|e| e.to_string());
        ExecuteError::Stopped {
            error: Box::new(error),
            results: (rows > 0).then(|| results.clone()),
            record: record_path.clone(),
            record_error,
        }
    };

    let mut master = match Master::new(MasterConfig {
        bound,
        fmus: fmu_refs,
        observed: &observed,
        clocks: &clocks,
        fmu_logging: options.fmu_logging,
    }) {
        Ok(m) => m,
        Err(e) => return Err(stopped(e, &mut record, spec.start.to_f64(), 0, None)),
    };
    master.set_inputs(inputs);
    record.timebase_ticks_per_second = master.timebase().ticks_per_second();
    let columns: Vec<SlotRef> = (0..ncols).map(|i| master.observed(i)).collect();
    let mut csv =
        CsvWriter::create(&results, &names, columns, bound.decimation).map_err(|error| {
            ExecuteError::Output {
                path: results.clone(),
                error,
            }
        })?;
    // Per resolved group: its index, its component, and its observed slots.
    let eval_slots: Vec<(usize, usize, Vec<SlotRef>)> = resolved
        .map(|r| {
            r.groups
                .iter()
                .map(|&(g, c, first, n)| {
                    (
                        g,
                        c,
                        (first..first + n).map(|i| master.observed(i)).collect(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    let mut values = Vec::new();
    let mut pacer = options
        .real_time
        .map(|f| Pacer::new(f, master.start_time()));
    let stop = master.stop_time();
    let mut simulated = master.start_time();

    let result: Result<(), RunError> = (|| {
        master.initialize(&bound.parameters)?;
        for (component, variable, value) in master.parameter_values()? {
            record
                .parameters
                .entry(component)
                .or_default()
                .insert(variable, crate::value::value_json(&value));
        }
        let mut observed_tick = None;
        loop {
            if let (Some(p), Some(t)) = (pacer.as_mut(), master.next_time()) {
                p.wait_for(t);
            }
            let due = match master.step() {
                Ok(Some(due)) => due,
                Ok(None) => break,
                Err(e) => {
                    // The failing tick's values were read before its step failed: keep them.
                    if let Some(due) = master.evaluated().filter(|d| Some(d.n) != observed_tick) {
                        let t = master.time(due.n);
                        simulated = t;
                        let _ = csv.last(t, &master);
                    }
                    return Err(e);
                }
            };
            observed_tick = Some(due.n);
            let t = master.time(due.n);
            simulated = t;
            let written = if due.clock(0) {
                csv.offer(t, &master)
            } else {
                Ok(())
            }
            .and_then(|()| {
                if due.last {
                    csv.last(t, &master)
                } else {
                    Ok(())
                }
            });
            written.map_err(|error| RunError::Output {
                path: results.clone(),
                error: kept_note(error, csv.kept()),
            })?;
            if let Some(ev) = evaluator.as_mut() {
                for (g, c, slots) in &eval_slots {
                    if due.is_due(*c) {
                        values.clear();
                        values.extend(slots.iter().map(|s| master.real(*s)));
                        ev.sample(*g, t, &values);
                    }
                }
            }
            if let Some(end) = master.termination() {
                let at = end.at_s;
                master.read_at_termination()?;
                simulated = at;
                csv.last(at, &master).map_err(|error| RunError::Output {
                    path: results.clone(),
                    error,
                })?;
                progress(at, stop);
                break;
            }
            progress(t, stop);
            if let Some(signal) = crate::interrupt::pending() {
                return Err(RunError::Interrupted { signal, time: t });
            }
        }
        master.terminate()
    })();

    for (i, c) in record.components.iter_mut().enumerate() {
        c.steps = master.steps(i);
    }
    let flushed = csv.flush().map_err(|e| kept_note(e, csv.kept()));
    if let Err(e) = result {
        drop(master);
        let pacing = pacer.as_ref().map(|p| p.report());
        return Err(stopped(e, &mut record, simulated, csv.kept().0, pacing));
    }
    flushed.map_err(|error| ExecuteError::Output {
        path: results.clone(),
        error,
    })?;
    let terminated_by = master.termination().map(|end| record::TerminationRecord {
        component: end.component.clone(),
        at_s: end.at_s,
        step_from_s: end.step_from_s,
        reason: format!(
            "fmi2DoStep from t = {} s returned fmi2Discard and fmi2GetBooleanStatus(fmi2Terminated) \
             is true{}",
            end.step_from_s,
            if end.message.is_empty() {
                String::new()
            } else {
                format!(": {}", end.message)
            }
        ),
    });
    let steps: Vec<(String, u64)> = (0..bound.components.len())
        .map(|i| (bound.components[i].name.clone(), master.steps(i)))
        .collect();
    drop(master);

    let wall_time_s = wall.elapsed().as_secs_f64();
    record.wall_time_s = wall_time_s;
    record.pacing = pacer.as_ref().map(|p| p.report());
    record.outcome = record::Outcome {
        status: "completed",
        error: None,
        failed_component: None,
        failed_at_s: None,
        simulated_until_s: simulated,
        terminated_by: terminated_by.clone(),
    };
    record
        .write(&record_path)
        .map_err(|error| ExecuteError::Output {
            path: record_path.clone(),
            error,
        })?;
    let summary = match evaluator {
        Some(ev) => {
            let report = ev.finish(simulated - spec.start.to_f64(), wall_time_s);
            record::write_atomic(&summary_path, format!("{}\n", report.json).as_bytes()).map_err(
                |error| ExecuteError::Output {
                    path: summary_path.clone(),
                    error,
                },
            )?;
            Some((report, summary_path))
        }
        None => None,
    };
    Ok(Outcome {
        results,
        record: record_path,
        summary,
        evaluation_note,
        steps,
        rows: csv.rows(),
        simulated_s: simulated - spec.start.to_f64(),
        wall_time_s,
        pacing: pacer.map(|p| p.report()),
        warnings,
        terminated_by,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::SignalGroup;

    /// An evaluator that only asks.
    struct Asks(Vec<SignalGroup>);

    impl Evaluator for Asks {
        fn signals(&self) -> Vec<SignalGroup> {
            self.0.clone()
        }
        fn sample(&mut self, _: usize, _: f64, _: &[f64]) {}
        fn finish(self: Box<Self>, _: f64, _: f64) -> Report {
            Report {
                success: true,
                text: String::new(),
                json: String::new(),
                detail: Box::new(()),
            }
        }
    }

    /// One component `C` with outputs `a` and `b`, bound without its FMU file.
    fn bound() -> Bound {
        let dir = tempfile::tempdir().unwrap();
        let sys = dir.path().join("sys");
        fs::create_dir(&sys).unwrap();
        fs::write(
            sys.join("SystemStructure.ssd"),
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription name="t" version="1.0"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="t"><ssd:Elements><ssd:Component name="C" source="c.fmu"/></ssd:Elements></ssd:System>
</ssd:SystemStructureDescription>"#,
        )
        .unwrap();
        let loaded = load(&sys, &Overrides::default(), &[]).unwrap();
        let md = model_description::parse(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="c" guid="{g}">
  <CoSimulation modelIdentifier="c"/>
  <DefaultExperiment stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="b" valueReference="1" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/><Unknown index="2"/></Outputs></ModelStructure>
</fmiModelDescription>"#,
        )
        .unwrap();
        let (bound, problems) = bind::bind(&loaded.spec, &[Some(&md)]);
        bound.unwrap_or_else(|| panic!("{:?}", problems.errors))
    }

    fn group(variables: &[&str], optional: bool) -> SignalGroup {
        SignalGroup {
            component: "C".into(),
            variables: variables.iter().map(|v| v.to_string()).collect(),
            optional,
        }
    }

    #[test]
    fn an_optional_group_missing_a_variable_is_skipped_and_a_required_one_is_not() {
        let b = bound();
        let mut observed = Vec::new();
        let asks = Asks(vec![
            group(&["a", "no_such"], true),
            group(&["b", "a"], false),
            group(&["b"], true),
        ]);
        let r = resolve_signals(&asks, &b, &mut observed).unwrap();
        // Group 0 is left out whole: nothing of it is observed, the others keep their places.
        assert_eq!(r.groups, vec![(1, 0, 0, 2), (2, 0, 2, 1)]);
        let names: Vec<&str> = observed.iter().map(|(_, v)| v.name.as_str()).collect();
        assert_eq!(names, ["b", "a", "b"]);

        let mut observed = Vec::new();
        let asks = Asks(vec![group(&["a", "no_such"], false)]);
        let e = resolve_signals(&asks, &b, &mut observed).err().unwrap();
        assert!(e.contains("C has no variable \"no_such\""), "{e}");
    }
}
