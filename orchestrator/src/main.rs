//! `orchestrator`: the co-simulation master's command line (`fmi-master` with the jumping
//! task registered).
//!
//! Each subcommand is a variant of [`Command`] handled in `cli`; errors come back as
//! `anyhow::Error` whose message already names the file, and are printed as
//! `error: <file>: <what>` with exit code 2.

#![forbid(unsafe_code)]

mod cli;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "orchestrator",
    version,
    about = "Multi-rate FMI 2.0 co-simulation master"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (.toml), a system (SSP folder, .ssd or .ssp) or a single FMU (.fmu).
    Run {
        /// The scenario, system or FMU.
        target: PathBuf,
        /// Stop time in seconds, exact (e.g. 10, 2.5, 1/3).
        #[arg(long, value_name = "T")]
        stop_time: Option<String>,
        /// A single FMU's communication step in seconds [default: its DefaultExperiment
        /// stepSize].
        #[arg(long, value_name = "H")]
        step: Option<String>,
        /// Folder for results.csv, run.json and summary.json [default: results/<name>].
        #[arg(long, value_name = "DIR")]
        output: Option<PathBuf>,
        /// Swap a component's FMU for another with the same inputs and outputs.
        #[arg(long, value_name = "NAME=FILE.fmu")]
        replace: Vec<String>,
        /// Pace the run against the wall clock, FACTOR times faster than real time.
        #[arg(long, value_name = "FACTOR", num_args = 0..=1, default_missing_value = "1")]
        real_time: Option<f64>,
        /// Give a parameter (or an unconnected input) a value; for a single FMU, VAR=VALUE.
        #[arg(long, value_name = "COMPONENT.VAR=VALUE")]
        set: Vec<String>,
        /// Drive unconnected inputs and tunable parameters from a CSV file (FMPy's input file:
        /// a header `time,VAR,...`, one row per sample; continuous Reals interpolated linearly,
        /// others held). In a system the columns are COMPONENT.VAR.
        #[arg(long, value_name = "FILE.csv")]
        input: Option<PathBuf>,
        /// Pass loggingOn=true to the FMUs (their messages go to stderr).
        #[arg(long)]
        fmu_logging: bool,
        /// Write OUTPUT/report.html after the run (also after a failed one).
        #[arg(long)]
        report: bool,
        /// With --report: also write each figure as an SVG file in DIR.
        #[arg(long, value_name = "DIR", requires = "report")]
        figures: Option<PathBuf>,
        /// With --report: also write the robot's motion as an animated SVG (SMIL) FILE.
        #[arg(long, value_name = "FILE", requires = "report")]
        animated_svg: Option<PathBuf>,
        /// With --report: also write results.csv as an MCAP FILE (opens in Foxglove).
        #[arg(long, value_name = "FILE", requires = "report")]
        mcap: Option<PathBuf>,
    },
    /// Write RUN_DIR/report.html: plots, animation (jumping runs) and provenance of a run,
    /// or the report of a sweep folder.
    Report {
        /// A run's output folder (run.json, results.csv) or a sweep's (sweep.csv).
        run_dir: PathBuf,
        /// Also write each figure as an SVG file in DIR.
        #[arg(long, value_name = "DIR")]
        figures: Option<PathBuf>,
        /// Also write the robot's motion as an animated SVG (SMIL) FILE, for a README.
        #[arg(long, value_name = "FILE")]
        animated_svg: Option<PathBuf>,
        /// Also write results.csv as an MCAP FILE (opens in Foxglove).
        #[arg(long, value_name = "FILE")]
        mcap: Option<PathBuf>,
    },
    /// Print an FMU's identity, capabilities, variables and output dependencies.
    Info {
        /// The .fmu file.
        fmu: PathBuf,
        /// Also load the binary for this platform and resolve every FMI 2.0 function
        /// (this runs the FMU's library initialisers).
        #[arg(long)]
        check: bool,
    },
    /// Run a Monte Carlo sweep of jumping courses drawn from SPEC.toml, or merge shards.
    Sweep(SweepArgs),
    /// Check a system, scenario or FMU without running it: connections, types, causality,
    /// units, periods, the evaluation order and any algebraic loop.
    Validate {
        /// The scenario, system or .fmu.
        target: PathBuf,
        /// As for `run`: check the system with this replacement.
        #[arg(long, value_name = "NAME=FILE.fmu")]
        replace: Vec<String>,
        /// As for `run`.
        #[arg(long, value_name = "COMPONENT.VAR=VALUE")]
        set: Vec<String>,
        /// As for `run`: check that the input file binds (its columns, how each is applied).
        #[arg(long, value_name = "FILE.csv")]
        input: Option<PathBuf>,
    },
}

#[derive(Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// The sweep specification (see scenarios/sweeps/).
    #[arg(required = true)]
    spec: Option<PathBuf>,
    /// Folder for sweep.csv, sweep.json and courses/ [default: results/<name>, or
    /// results/<name>/shard-K-of-N].
    #[arg(long, value_name = "DIR")]
    output: Option<PathBuf>,
    /// Run only the K-th of N disjoint slices (K from 0): courses i with i % N == K.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Worker threads [default: one per core].
    #[arg(short = 'j', long = "jobs", value_name = "THREADS")]
    jobs: Option<usize>,
    /// As for `run`: swap a component's FMU in every course.
    #[arg(long, value_name = "NAME=FILE.fmu")]
    replace: Vec<String>,
    /// Write OUTPUT/report.html: success rate, outcomes against gap and payload, errors.
    #[arg(long)]
    report: bool,
}

#[derive(Subcommand)]
enum SweepCommand {
    /// Combine shard outputs into what the unsharded sweep writes.
    Merge {
        /// The shards' output folders.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// Folder for the merged sweep.csv and sweep.json.
        #[arg(long, value_name = "DIR")]
        output: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run {
            target,
            stop_time,
            step,
            output,
            replace,
            real_time,
            set,
            input,
            fmu_logging,
            report,
            figures,
            animated_svg,
            mcap,
        } => cli::run(cli::RunArgs {
            target,
            stop_time,
            step,
            output,
            replace,
            real_time,
            set,
            input,
            fmu_logging,
            report: report.then_some(cli::ReportOptions {
                figures,
                animated_svg,
                mcap,
            }),
        }),
        Command::Report {
            run_dir,
            figures,
            animated_svg,
            mcap,
        } => {
            if run_dir.join("sweep.csv").is_file() && !run_dir.join("run.json").is_file() {
                cli::write_sweep_report(&run_dir).map(|_| ExitCode::SUCCESS)
            } else {
                cli::write_run_report(
                    &run_dir,
                    &cli::ReportOptions {
                        figures,
                        animated_svg,
                        mcap,
                    },
                )
                .map(|_| ExitCode::SUCCESS)
            }
        }
        Command::Sweep(args) => match args.command {
            Some(SweepCommand::Merge { shards, output }) => cli::sweep_merge(&shards, &output),
            None => cli::sweep(cli::SweepArgs {
                spec: args.spec.unwrap_or_default(),
                output: args.output,
                shard: args.shard,
                jobs: args.jobs,
                replace: args.replace,
                report: args.report,
            }),
        },
        Command::Info { fmu, check } => cli::info(&fmu, check).map(|()| ExitCode::SUCCESS),
        Command::Validate {
            target,
            replace,
            set,
            input,
        } => cli::validate(&target, &replace, &set, input.as_deref()),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
