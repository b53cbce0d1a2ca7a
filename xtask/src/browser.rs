//! Headless Chromium for the report's browser test (`tests/tests/report.rs`), found on the
//! PATH or installed from Debian's `chromium` package the first time, as the Python venv is
//! created: so `cargo xtask test` stays the one command a fresh machine needs.

use std::path::PathBuf;
use std::process::Command;

use anyhow::{bail, Result};

use crate::run_cmd;

/// Chromium's path; `None` (with the reason printed) where it cannot be installed, which
/// is an error in CI, where the browser test must run.
pub fn ensure() -> Result<Option<PathBuf>> {
    if let Some(p) = std::env::var_os("A1_CHROMIUM") {
        return Ok(Some(PathBuf::from(p)));
    }
    if let Some(p) = find() {
        return Ok(Some(p));
    }
    let why = match install() {
        Ok(()) => match find() {
            Some(p) => return Ok(Some(p)),
            None => "apt-get installed chromium, but it is not on the PATH".to_string(),
        },
        Err(e) => format!("{e:#}"),
    };
    if std::env::var_os("CI").is_some() {
        bail!("chromium is missing and CI must run the browser test: {why}");
    }
    println!("xtask: the browser test will be SKIPPED: no chromium ({why}; Debian: apt-get install chromium)");
    Ok(None)
}

fn find() -> Option<PathBuf> {
    find_program("chromium")
}

/// `apt-get install chromium`, as root only: xtask never asks for a password.
fn install() -> Result<()> {
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    if !root {
        bail!("not root, so not installing it");
    }
    if find_program("apt-get").is_none() {
        bail!("no apt-get on this system");
    }
    println!("xtask: installing chromium (apt-get) for the browser test");
    run_cmd(Command::new("apt-get").args(["update", "-qq"]))?;
    run_cmd(
        Command::new("apt-get")
            .args(["install", "-y", "-qq", "chromium"])
            .env("DEBIAN_FRONTEND", "noninteractive"),
    )
}

fn find_program(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}
