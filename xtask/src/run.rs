//! The two commands the README promises: the whole test suite, and the main job.

use std::path::Path;
use std::process::Command;

use anyhow::{bail, Result};

use crate::fmus::{package_all, target_dir};
use crate::{browser, cargo, mujoco, run_cmd, venv};

/// `cargo xtask test`: everything CI checks, in one command.
pub fn test(root: &Path) -> Result<()> {
    // Style first: it is the cheapest failure. MuJoCo before anything compiles the 3D plant.
    mujoco::ensure(root)?;
    run_cmd(cargo().current_dir(root).args(["fmt", "--all", "--check"]))?;
    run_cmd(suite_cargo().current_dir(root).args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]))?;
    let python = venv::ensure(root)?;
    let chromium = browser::ensure()?;
    package_all(root)?;
    let fmu_dir = target_dir(root).join("fmu");

    println!("xtask: cargo test --workspace");
    let mut test = suite_cargo();
    test.current_dir(root)
        .args(["test", "--workspace", "--all-targets"])
        .env("A1_PYTHON", &python)
        .env("A1_FMU_DIR", &fmu_dir);
    if let Some(c) = &chromium {
        test.env("A1_CHROMIUM", c);
    }
    run_cmd(&mut test)?;
    // Doc tests are not part of --all-targets.
    run_cmd(
        suite_cargo()
            .current_dir(root)
            .args(["test", "--workspace", "--doc"]),
    )?;

    rust_fmi_check(root, &fmu_dir)
}

/// rust-fmi (the `fmi` crate) as an independent importer of our FMUs. It needs libclang at
/// build time (bindgen), so it lives outside the workspace; CI installs libclang and runs it,
/// and a machine without libclang says it skipped it instead of failing the whole suite.
fn rust_fmi_check(root: &Path, fmu_dir: &Path) -> Result<()> {
    let manifest = root.join("tests/rust-fmi-check/Cargo.toml");
    if !manifest.exists() {
        return Ok(());
    }
    if !libclang_available() {
        if std::env::var_os("CI").is_some() {
            bail!("libclang is missing, and CI must run the rust-fmi cross-check: install it (Debian: apt-get install libclang-dev)");
        }
        println!("xtask: SKIPPED the rust-fmi cross-check: libclang not found (Debian: apt-get install libclang-dev)");
        return Ok(());
    }
    println!("xtask: rust-fmi cross-check");
    run_cmd(
        suite_cargo()
            .current_dir(root)
            .arg("test")
            .arg("--manifest-path")
            .arg(&manifest)
            .env("A1_FMU_DIR", fmu_dir)
            .env("CARGO_TARGET_DIR", target_dir(root).join("rust-fmi-check")),
    )
}

/// Cargo for the suite's one-off builds: no incremental compilation, whose caches (2 GB on a
/// fresh clone) only pay back on the edit-rebuild loop a full suite run is not.
fn suite_cargo() -> Command {
    let mut c = cargo();
    c.env("CARGO_INCREMENTAL", "0");
    c
}

fn libclang_available() -> bool {
    if let Some(p) = std::env::var_os("LIBCLANG_PATH") {
        return Path::new(&p).exists();
    }
    let Ok(dirs) = std::fs::read_dir("/usr/lib") else {
        return false;
    };
    let mut candidates: Vec<_> = dirs
        .flatten()
        .filter(|d| d.file_name().to_string_lossy().starts_with("llvm-"))
        .map(|d| d.path().join("lib"))
        .collect();
    candidates.push("/usr/lib/x86_64-linux-gnu".into());
    candidates.iter().any(|dir| {
        std::fs::read_dir(dir).is_ok_and(|entries| {
            entries
                .flatten()
                .any(|e| e.file_name().to_string_lossy().starts_with("libclang.so"))
        })
    })
}

/// `cargo xtask run`: build the FMUs and run the main job, the paper's Case I: ten jumps over
/// stepping stones at the paper's fixed distances, through our multi-rate master, with its evaluation
/// (results and the run report, `report.html`, in `target/case1/`). Extra arguments go to
/// `orchestrator run`.
pub fn main_job(root: &Path, args: &[String]) -> Result<()> {
    package_all(root)?;
    let out = target_dir(root).join("case1");
    run_cmd(
        cargo()
            .current_dir(root)
            .args([
                "run",
                "--quiet",
                "--release",
                "-p",
                "orchestrator",
                "--",
                "run",
            ])
            .arg(root.join("scenarios/case1.toml"))
            .arg("--output")
            .arg(&out)
            .arg("--report")
            .args(args),
    )
}
