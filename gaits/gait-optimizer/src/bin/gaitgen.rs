//! `gaitgen`: regenerates the gait library and measures the optimizer.
//!
//! * `gaitgen all [--out DIR]` solves every library gait (periodic, start and
//!   stop for each distance) and writes the converged ones; a gait that does
//!   not converge is reported with its statistics, not written, and makes the
//!   command fail.
//! * `gaitgen one --kind periodic --distance 0.75 [--out FILE]` solves one gait
//!   (start/stop gaits need the periodic file of that distance in the library).
//! * `gaitgen bench` prints iterations and time per periodic gait, cold and
//!   warm-started from the neighbouring distance.
//! * `gaitgen export-problem --kind periodic --distance 0.6 --out p.json [--solve]`
//!   writes the data of that gait's problem (2) as JSON for the CasADi + IPOPT
//!   oracle `tests/python/ipopt_oracle.py` (with `--solve`, also this SQP's
//!   solve from the cold guess, its multipliers and wall time).

mod export_problem;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use gait_optimizer::generate::{
    bench, library_gaits_with, solve, spec, BenchRow, LIBRARY_DISTANCES,
};
use gait_optimizer::model::GaitModel;
use gait_optimizer::sqp::SqpSettings;
use gaits::gait::{Gait, GaitKind, REGENERATE_COMMAND};
use gaits::library::Library;

#[derive(Parser)]
#[command(about = "Trajectory optimization of the A1 jumping gait library")]
struct Cli {
    /// Print one line per SQP iteration.
    #[arg(long, global = true)]
    verbose: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Kind {
    Periodic,
    Start,
    Stop,
}

#[derive(Subcommand)]
enum Command {
    /// Regenerate every library file.
    All {
        /// Output folder (default: the crate's library/ folder).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Friction coefficient of the friction cone (2k) instead of the default 0.55; the
        /// low-friction library is `--mu 0.5 --out gaits/library/low_friction`.
        #[arg(long)]
        mu: Option<f64>,
    },
    /// Solve one gait.
    One {
        /// Gait kind.
        #[arg(long, value_enum)]
        kind: Kind,
        /// Jump distance (m).
        #[arg(long)]
        distance: f64,
        /// Write the gait here (default: print statistics only).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Print iterations and time per periodic gait.
    Bench,
    /// Write one gait's problem data (not its functions) as JSON.
    ExportProblem {
        /// Gait kind.
        #[arg(long, value_enum, default_value = "periodic")]
        kind: Kind,
        /// Jump distance (m).
        #[arg(long)]
        distance: f64,
        /// Output file (`-` for stdout).
        #[arg(long, default_value = "-")]
        out: PathBuf,
        /// Also solve from the cold initial guess and include the solution.
        #[arg(long)]
        solve: bool,
    },
}

fn write(gait: &Gait, path: &std::path::Path) -> Result<(), String> {
    std::fs::write(path, gait.to_json() + "\n")
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let model = GaitModel::nominal();
    let settings = SqpSettings {
        verbose: cli.verbose,
        ..SqpSettings::default()
    };
    match cli.command {
        Command::All { out, mu } => {
            let mut problem = gait_optimizer::problem::Settings::default();
            let mut command = REGENERATE_COMMAND.to_string();
            if let Some(mu) = mu {
                if !(mu.is_finite() && mu > 0.0) {
                    eprintln!("--mu must be a positive number, got {mu}");
                    return ExitCode::FAILURE;
                }
                problem.mu = mu;
                command = format!("{REGENERATE_COMMAND} --mu {mu}");
                if let Some(dir) = &out {
                    command += &format!(" --out {}", dir.display());
                }
            }
            let dir = out.unwrap_or_else(Library::default_dir);
            if let Err(e) = std::fs::create_dir_all(&dir) {
                eprintln!("cannot create {}: {e}", dir.display());
                return ExitCode::FAILURE;
            }
            let mut failed = 0;
            for &d in &LIBRARY_DISTANCES {
                for r in library_gaits_with(&model, d, problem.clone(), &settings, &command) {
                    match r {
                        Ok(s) => {
                            let path = dir.join(Gait::file_name(s.gait.kind, d));
                            println!("{:<22} {}", Gait::file_name(s.gait.kind, d), s.gait.solver);
                            if let Err(e) = write(&s.gait, &path) {
                                eprintln!("{e}");
                                failed += 1;
                            }
                        }
                        Err(e) => {
                            eprintln!("{e} (not written)");
                            failed += 1;
                        }
                    }
                }
            }
            if failed > 0 {
                eprintln!("{failed} gait(s) failed");
                return ExitCode::FAILURE;
            }
            ExitCode::SUCCESS
        }
        Command::One {
            kind,
            distance,
            out,
        } => {
            let kind = match kind {
                Kind::Periodic => GaitKind::Periodic,
                Kind::Start => GaitKind::Start,
                Kind::Stop => GaitKind::Stop,
            };
            let periodic = if kind == GaitKind::Periodic {
                None
            } else {
                let path =
                    Library::default_dir().join(Gait::file_name(GaitKind::Periodic, distance));
                match Gait::load(&path, &model.params) {
                    Ok(g) => Some(g),
                    Err(e) => {
                        eprintln!("{e}");
                        return ExitCode::FAILURE;
                    }
                }
            };
            let command = format!(
                "cargo run --release -p gait-optimizer --bin gaitgen -- one --kind {} --distance {distance}",
                kind.name()
            );
            let sp = spec(kind, distance, periodic.as_ref());
            match solve(&model, kind, distance, sp, None, &settings, &command) {
                Ok(s) => {
                    println!("{}", s.gait.solver);
                    println!("cost {:.6}", s.gait.cost);
                    if let Some(p) = out {
                        if let Err(e) = write(&s.gait, &p) {
                            eprintln!("{e}");
                            return ExitCode::FAILURE;
                        }
                    }
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("{e} (not written)");
                    ExitCode::FAILURE
                }
            }
        }
        Command::ExportProblem {
            kind,
            distance,
            out,
            solve,
        } => {
            let kind = match kind {
                Kind::Periodic => GaitKind::Periodic,
                Kind::Start => GaitKind::Start,
                Kind::Stop => GaitKind::Stop,
            };
            match export_problem::run(&model, kind, distance, solve, &out) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("{e}");
                    ExitCode::FAILURE
                }
            }
        }
        Command::Bench => {
            let sp = spec(GaitKind::Periodic, LIBRARY_DISTANCES[0], None);
            println!(
                "periodic gaits, {} knots of {} ms",
                sp.steps() + 1,
                sp.settings.dt * 1e3
            );
            println!("{}", BenchRow::HEADER);
            for r in bench(&model, &settings) {
                println!("{r}");
            }
            ExitCode::SUCCESS
        }
    }
}
