//! What the CLI tests share: running the `orchestrator` binary and reading its output.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs the built `orchestrator` binary with `args`.
pub fn orchestrator(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(args)
        .output()
        .expect("cannot run the orchestrator binary")
}

/// A process's output as text (lossy).
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}
