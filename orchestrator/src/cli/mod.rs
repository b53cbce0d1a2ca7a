//! The subcommands. Exit codes: 0 success; 1 a run that completed but whose evaluation
//! failed, or an invalid system; 2 an error (message on stderr).

mod progress;
mod report;

pub use report::{write_run_report, write_sweep_report, ReportOptions};

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{anyhow, bail, Context, Result};

use a1_jump::sweep::{self, Shard, SweepOptions, SweepSpec};
use fmi_master::{
    catch_termination_signals, describe_fmu, execute, is_fmu, is_scenario, load, load_fmu,
    split_assignment, split_variable, validate_fmu, validate_input, validate_system, BinaryCheck,
    Fmu, InputFile, OpenOptions, Origin, Overrides, Rational, RunOptions, UnpackedFmu, VarRef,
};
use orchestrator::TASKS;

/// Writes to stdout. A reader that went away (`orchestrator info X.fmu | head -1`) is not an
/// error of ours: the rest of the output is dropped instead of panicking as `print!` would.
fn emit(text: &str) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r.context("cannot write to stdout"),
    }
}

macro_rules! say {
    ($($arg:tt)*) => { emit(&format!($($arg)*))? };
}

macro_rules! sayln {
    ($($arg:tt)*) => { emit(&format!("{}\n", format_args!($($arg)*)))? };
}

pub struct RunArgs {
    pub target: PathBuf,
    pub stop_time: Option<String>,
    pub step: Option<String>,
    pub output: Option<PathBuf>,
    pub replace: Vec<String>,
    pub real_time: Option<f64>,
    pub set: Vec<String>,
    pub input: Option<PathBuf>,
    pub fmu_logging: bool,
    /// Write report.html (and figures) after the run, also when it failed.
    pub report: Option<ReportOptions>,
}

fn overrides(stop_time: Option<&str>, replace: &[String], set: &[String]) -> Result<Overrides> {
    overrides_for(stop_time, replace, set, false)
}

/// `single`: the target is one FMU, so `--set VAR=VALUE` names its variable whole (names may
/// hold dots) and the component is left empty for [`fmi_master::load_fmu`] to fill in.
fn overrides_for(
    stop_time: Option<&str>,
    replace: &[String],
    set: &[String],
    single: bool,
) -> Result<Overrides> {
    let stop_time = stop_time
        .map(|t| Rational::parse(t).map_err(|e| anyhow!("--stop-time: {e}")))
        .transpose()?;
    let replace = replace
        .iter()
        .map(|r| {
            split_assignment(r)
                .map(|(n, f)| (n.to_string(), PathBuf::from(f)))
                .ok_or_else(|| anyhow!("--replace {r:?}: expected NAME=FILE.fmu"))
        })
        .collect::<Result<Vec<_>>>()?;
    let set = set
        .iter()
        .map(|s| {
            let (target, value) = split_assignment(s)
                .ok_or_else(|| anyhow!("--set {s:?}: expected COMPONENT.VAR=VALUE"))?;
            if single {
                return Ok((
                    VarRef {
                        component: String::new(),
                        variable: target.to_string(),
                    },
                    value.to_string(),
                ));
            }
            let (component, variable) = split_variable(target)
                .ok_or_else(|| anyhow!("--set {s:?}: {target:?} is not COMPONENT.VAR"))?;
            Ok((
                VarRef {
                    component,
                    variable,
                },
                value.to_string(),
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Overrides {
        stop_time,
        replace,
        set,
    })
}

fn default_output(target: &Path) -> PathBuf {
    let stem = target
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".to_string());
    Path::new("results").join(stem)
}

pub fn run(args: RunArgs) -> Result<ExitCode> {
    if let Some(f) = args.real_time {
        if !(f.is_finite() && f > 0.0) {
            bail!("--real-time {f}: the factor must be a positive number");
        }
    }
    let single = is_fmu(&args.target);
    let overrides = overrides_for(args.stop_time.as_deref(), &args.replace, &args.set, single)?;
    let loaded = if single {
        let step = args
            .step
            .as_deref()
            .map(|h| {
                let (r, _) = Rational::parse_period(h).map_err(|e| anyhow!("--step {h}: {e}"))?;
                if r.is_zero() {
                    bail!("--step {h}: the step must be > 0");
                }
                Ok((r, Origin::CommandLine(format!("--step {h}"))))
            })
            .transpose()?;
        load_fmu(&args.target, &overrides, step)?
    } else {
        if let Some(h) = &args.step {
            bail!(
                "--step {h}: only for a single FMU; a system's periods are in its SSP \
                 annotations or the scenario's [components.NAME] period"
            );
        }
        load(&args.target, &overrides, TASKS)?
    };
    let mut loaded = loaded;
    if let Some(path) = &args.input {
        loaded.inputs = Some(InputFile::load(path)?);
    }
    let options = RunOptions {
        output: args.output.unwrap_or_else(|| default_output(&args.target)),
        real_time: args.real_time,
        fmu_logging: args.fmu_logging,
    };
    // From here on SIGINT, SIGTERM and SIGHUP stop the run after its current tick, with
    // run.json written and the instances and extracted FMUs freed.
    catch_termination_signals().map_err(|e| anyhow!(e))?;
    let mut bar = progress::Progress::new(std::io::stdout().is_terminal());
    let outcome = execute(&loaded, &options, &mut |t, stop| bar.update(t, stop));
    bar.finish();
    if let Err(e) = &outcome {
        let signal = match (e, e.run_error()) {
            (_, Some(fmi_master::RunError::Interrupted { signal, .. }))
            | (fmi_master::ExecuteError::NotStarted { signal }, _) => Some(*signal),
            _ => None,
        };
        if let Some(signal) = signal {
            eprintln!("{e}");
            return Ok(ExitCode::from(
                u8::try_from(128 + signal).unwrap_or(u8::MAX),
            ));
        }
    }
    let outcome = match (outcome, &args.report) {
        // A failed run still has its run record and the results up to the failure: its
        // report is where to look at the failure. The run's error is the one returned.
        (Err(e), Some(report)) => {
            if options.output.join("run.json").is_file() {
                if let Err(r) = write_run_report(&options.output, report) {
                    eprintln!("error: the report of the failed run: {r:#}");
                }
            }
            return Err(e.into());
        }
        (outcome, _) => outcome?,
    };
    for w in &outcome.warnings {
        eprintln!("warning: {w}");
    }
    sayln!(
        "completed: {:.6} s simulated in {:.3} s ({} rows in {}; run record {})",
        outcome.simulated_s,
        outcome.wall_time_s,
        outcome.rows,
        outcome.results.display(),
        outcome.record.display()
    );
    let steps: Vec<String> = outcome
        .steps
        .iter()
        .map(|(n, s)| format!("{n} {s}"))
        .collect();
    sayln!("steps: {}", steps.join(", "));
    if let Some(end) = &outcome.terminated_by {
        sayln!(
            "ended by {} at t = {} s: {}",
            end.component,
            end.at_s,
            end.reason
        );
    }
    if let Some(p) = &outcome.pacing {
        sayln!("{}", p.describe());
    }
    if let Some(note) = &outcome.evaluation_note {
        sayln!("{note}");
    }
    let mut code = ExitCode::SUCCESS;
    if let Some((report, path)) = &outcome.summary {
        say!("{}", report.text);
        sayln!("(summary: {})", path.display());
        if !report.success {
            code = ExitCode::from(1);
        }
    }
    if let Some(report) = &args.report {
        write_run_report(&options.output, report)?;
    }
    Ok(code)
}

pub fn info(path: &Path, check: bool) -> Result<()> {
    let options = OpenOptions::default();
    let binary = if check {
        let fmu = Fmu::open_with(path, &options)?;
        Some(BinaryCheck {
            types_platform: fmu.types_platform().to_string(),
            version: fmu.version().to_string(),
            functions: fmi2::abi::CS_FUNCTION_NAMES.len(),
        })
    } else {
        None
    };
    let unpacked = UnpackedFmu::open(path, &options)?;
    say!("{}", describe_fmu(&unpacked, binary.as_ref()));
    Ok(())
}

pub fn validate(
    target: &Path,
    replace: &[String],
    set: &[String],
    input: Option<&Path>,
) -> Result<ExitCode> {
    let is_fmu = target
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("fmu"));
    let overrides = overrides_for(None, replace, set, is_fmu)?;
    let mut report = if is_fmu {
        validate_fmu(target)
    } else {
        validate_system(target, &overrides, TASKS).with_context(|| {
            if is_scenario(target) {
                "the scenario cannot be read".to_string()
            } else {
                "the system cannot be read".to_string()
            }
        })?
    };
    if let Some(path) = input {
        let file = InputFile::load(path)?;
        // Loaded again as `run` loads it (a single FMU as a one-component system), so the
        // binding is exactly the run's.
        let loaded = if is_fmu {
            load_fmu(target, &overrides, None)
        } else {
            load(target, &overrides, TASKS)
        };
        match loaded {
            Ok(loaded) => {
                let r = validate_input(&loaded, &file);
                report.lines.extend(r.lines);
                report.errors.extend(r.errors);
                report.warnings.extend(r.warnings);
            }
            // The checks above have reported why it does not load.
            Err(e) => report
                .errors
                .push(format!("{}: not bound: {e}", path.display())),
        }
    }
    say!("{}", report.render());
    Ok(if report.ok() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

pub struct SweepArgs {
    pub spec: PathBuf,
    pub output: Option<PathBuf>,
    pub shard: Option<String>,
    pub jobs: Option<usize>,
    pub replace: Vec<String>,
    pub report: bool,
}

pub fn sweep(args: SweepArgs) -> Result<ExitCode> {
    let spec = SweepSpec::load(&args.spec)?;
    let shard = args
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(|e| anyhow!(e))?;
    if args.jobs == Some(0) {
        bail!("-j 0: give at least one thread");
    }
    let replace = overrides(None, &args.replace, &[])?.replace;
    let output = args.output.unwrap_or_else(|| {
        let base = default_output(&args.spec);
        match shard {
            Some(s) => base.join(format!("shard-{}-of-{}", s.k, s.n)),
            None => base,
        }
    });
    let options = SweepOptions {
        output,
        shard,
        threads: args.jobs,
        replace,
    };
    // Ctrl-C, SIGTERM or SIGHUP: every course's run loop polls fmi-master's flag and stops
    // after its current tick (run.json marked `interrupted`), the courses not yet started do
    // not start, and the sweep writes what finished, marked incomplete (a1_jump::sweep).
    catch_termination_signals().map_err(|e| anyhow!(e))?;
    let bar = progress::Courses::new(std::io::stderr().is_terminal());
    let outcome = sweep::run(&spec, &options, &|done, total| bar.update(done, total));
    bar.finish();
    let outcome = outcome?;
    if let Some(i) = &outcome.summary.interruption {
        let total =
            i.courses_finished.len() + i.courses_interrupted.len() + i.courses_not_run.len();
        eprintln!(
            "interrupted by {}: {} of {total} courses finished; {} and {} hold them (marked \
             incomplete)",
            i.interrupted_by,
            i.courses_finished.len(),
            outcome.csv.display(),
            outcome.json.display()
        );
        let signal = fmi_master::pending_signal().unwrap_or(2);
        return Ok(ExitCode::from(
            u8::try_from(128 + signal).unwrap_or(u8::MAX),
        ));
    }
    say!("{}", outcome.describe());
    if args.report {
        write_sweep_report(&options.output)?;
    }
    Ok(ExitCode::SUCCESS)
}

pub fn sweep_merge(shards: &[PathBuf], output: &Path) -> Result<ExitCode> {
    let outcome = sweep::merge(shards, output)?;
    say!("{}", outcome.describe());
    Ok(ExitCode::SUCCESS)
}
