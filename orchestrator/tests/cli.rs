//! `orchestrator info`: what it prints for a real FMU, and how it fails.

// The master's test helpers (test FMUs, SSP writers), shared rather than copied.
#[path = "../fmi-master/tests/common/mod.rs"]
mod common;

use std::process::Command;

fn orchestrator(args: &[&std::ffi::OsStr]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(args)
        .output()
        .expect("cannot run the orchestrator binary")
}

#[test]
fn info_prints_identity_variables_and_dependencies() {
    let path = common::fmu("FirstOrder");
    let out = orchestrator(&["info".as_ref(), "--check".as_ref(), path.as_os_str()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for needle in [
        "Model name",
        "FirstOrder",
        "GUID",
        "FMI version         2.0",
        "Co-simulation       modelIdentifier FirstOrder",
        "34 functions resolved",
        "canGetAndSetFMUstate",
        "name",
        "causality",
        "variability",
        "Outputs (ModelStructure",
    ] {
        assert!(stdout.contains(needle), "missing {needle:?} in:\n{stdout}");
    }
    // Every variable has its row; y's dependencies name u (its direct feedthrough).
    for name in [
        "u", "x", "y", "T", "k", "x0", "d", "steps", "at_rest", "label",
    ] {
        assert!(
            stdout
                .lines()
                .any(|l| l.split_whitespace().next() == Some(name)),
            "no row for {name} in:\n{stdout}"
        );
    }
    let y_deps = stdout
        .lines()
        .find(|l| l.trim_start().starts_with("y ") && l.contains("depends on"))
        .unwrap_or_else(|| panic!("no dependency line for y in:\n{stdout}"));
    assert!(y_deps.contains("depends on: u"), "{y_deps}");
}

#[test]
fn info_on_a_broken_file_prints_error_file_what_and_exits_2() {
    let scratch = tempfile::tempdir().unwrap();
    let path = scratch.path().join("broken.fmu");
    std::fs::write(&path, b"not a zip").unwrap();
    let out = orchestrator(&["info".as_ref(), path.as_os_str()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with(&format!(
            "error: {}: not a valid zip archive",
            path.display()
        )),
        "{stderr}"
    );
    assert!(out.stdout.is_empty());

    let missing = scratch.path().join("missing.fmu");
    let out = orchestrator(&["info".as_ref(), missing.as_os_str()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with(&format!(
            "error: {}: cannot read the file",
            missing.display()
        )),
        "{stderr}"
    );
}
