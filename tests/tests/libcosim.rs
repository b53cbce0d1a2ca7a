//! The shipped SSP system under libcosim (libcosimpy, pinned in tests/python/requirements.txt),
//! loaded as shipped: `from_ssp_file` with no step size, so libcosim takes the file's
//! osp:StepSizeHint and osp:FixedStepAlgorithm (1 ms for every component; 1/30 s has no
//! integer-nanosecond form, and the MPC FMU keeps its own 30 Hz clock). libcosim exchanges
//! values Jacobi-style, every component a step behind the others.
//!
//! Case I runs with the parameters our master set for it (its run.json's `parameters_set`:
//! the course's stones), and must land all ten jumps, as under our master. libcosim loads the
//! FMUs the .ssd names (`target/fmu`), so this test checks those.

use std::process::Command;

use fmi_master::{execute, load, Overrides, RunOptions};
use serde_json::Value;
use tests::{jumping_fmus, python, workspace_root};

#[test]
fn case_i_lands_all_ten_jumps_in_libcosim_from_the_shipped_ssp() {
    let root = workspace_root();
    let scenario = root.join("scenarios/case1.toml");
    let overrides = Overrides {
        replace: jumping_fmus(),
        ..Overrides::default()
    };
    let loaded = load(&scenario, &overrides, orchestrator::TASKS).unwrap_or_else(|e| panic!("{e}"));
    let out = tempfile::tempdir().expect("temp dir");
    execute(
        &loaded,
        &RunOptions {
            output: out.path().to_path_buf(),
            real_time: None,
            fmu_logging: false,
        },
        &mut |_, _| {},
    )
    .unwrap_or_else(|e| panic!("{e}"));

    let script = root.join("tests/python/libcosim_run.py");
    let o = Command::new(python())
        .arg(&script)
        .arg(root.join("scenarios/a1_jumping"))
        .arg("15")
        .arg("--params")
        .arg(out.path().join("run.json"))
        .args([
            "Tracker.jumps",
            "Tracker.done",
            "Tracker.failed",
            "Plant.fallen",
            "Plant.collision",
            "MPC.solve_count",
        ])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "libcosim failed ({}):\n{stdout}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    let line = stdout
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT line in:\n{stdout}"));
    let r: Value = serde_json::from_str(line).expect("JSON");
    assert_eq!(
        r["time_s"].as_f64().map(|t| (t - 15.0).abs() < 1e-9),
        Some(true),
        "{r}"
    );
    let v = &r["values"];
    assert_eq!(v["Tracker.jumps"], 10, "{r}");
    assert_eq!(v["Tracker.done"], true, "{r}");
    assert_eq!(v["Tracker.failed"], false, "{r}");
    assert_eq!(v["Plant.fallen"], false, "{r}");
    assert_eq!(v["Plant.collision"], false, "{r}");
    // Stepped every 1 ms, the MPC still solves at 30 Hz: at 0, 1/30, ..., 15 s.
    assert_eq!(v["MPC.solve_count"], 451, "{r}");
}
