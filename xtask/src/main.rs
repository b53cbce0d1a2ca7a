//! `cargo xtask`: the project's build chores, in Rust so they need nothing but cargo.
//!
//! - `cargo xtask fmus`  builds every FMU in release mode and packages `target/fmu/<Model>.fmu`;
//! - `cargo xtask mujoco` unpacks libmujoco (PyPI's `mujoco` wheel) into `target/mujoco`, which
//!   the 3D plant links against; every task that builds runs it first;
//! - `cargo xtask venv`  creates `target/venv`, the Python environment with FMPy and Pinocchio
//!   that the tests use as external oracles;
//! - `cargo xtask test`  the whole test suite (venv, headless Chromium for the report's
//!   browser test, FMUs, `cargo test --workspace`, the rust-fmi cross-check);
//! - `cargo xtask run`   builds everything and runs the main job;
//! - `cargo xtask bridge` Case I through the A1Bridge FMU and the `a1-emulator` robot over
//!   loopback, in real time, evaluated on the emulator's ground truth.
#![forbid(unsafe_code)]

mod bridge;
mod browser;
mod fmus;
mod mujoco;
mod run;
mod venv;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use anyhow::{bail, Context, Result};

const USAGE: &str = "usage: cargo xtask <fmus|venv|mujoco|test|run|bridge|help>

  fmus   build every FMU (release) and package target/fmu/<Model>.fmu
  venv   create target/venv with the Python packages in tests/python/requirements.txt
  mujoco unpack libmujoco and its headers from PyPI's mujoco wheel into target/mujoco
         (every other task does this first; a plain cargo build needs it once)
  test   run the whole test suite (what CI runs)
  run    build everything and run the main job
  bridge Case I through A1Bridge.fmu and a1-emulator over loopback in real time
         [--physics planar|mujoco] [--loss P] [--latency S] [--jitter S] [--cut-at S] [--seed N] [--stop-time T]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmus") => fmus::package_all(&workspace_root()).map(|_| ()),
        Some("venv") => venv::ensure(&workspace_root()).map(|_| ()),
        Some("mujoco") => mujoco::ensure(&workspace_root()).map(|_| ()),
        Some("test") => run::test(&workspace_root()),
        Some("run") => run::main_job(&workspace_root(), &args[1..]),
        Some("bridge") => bridge::bridge(&workspace_root(), &args[1..]),
        Some("help") | Some("-h") | Some("--help") | None => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(anyhow::anyhow!("unknown task '{other}'\n\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root: xtask lives one level below it.
fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

/// Runs a command with inherited stdio; fails naming the command if it fails.
fn run_cmd(cmd: &mut Command) -> Result<()> {
    let shown = format!("{cmd:?}");
    let status = cmd
        .status()
        .with_context(|| format!("cannot start {shown}"))?;
    if !status.success() {
        bail!("{shown} failed with {status}");
    }
    Ok(())
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}
