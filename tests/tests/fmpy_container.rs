//! The shipped system as an FMPy container FMU (`fmpy.container_fmu`, FMPy 0.3.32), built by
//! `tests/python/fmpy_container.py` from the .ssd: Plant, Tracker and MPC from `target/fmu`,
//! Case I's parameters (our run.json's `parameters_set`) as the container's parameters, run
//! by `fmpy.simulate_fmu` at 1 ms.
//!
//! The container has one fixed step for every FMU, so the MPC is stepped every 1 ms and keeps
//! its own 30 Hz clock (1/30 s is not a multiple of 1 ms). A state output reaches its
//! destination before the destination steps from the same time (checked below with two
//! FirstOrder FMUs in a container), so this is not the every-connection-a-step-late exchange
//! of `scenarios/latency/case1_jacobi.toml`, and the comparison below is with our default
//! run, which it stays close to (case1_jacobi's trunk path is up to 18 cm away from it).

use std::process::Command;

use fmi_master::{execute, load, read_csv, Overrides, RunOptions};
use serde_json::Value;
use tests::{fmu_dir, jumping_fmus, python, workspace_root};

fn column(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<(f64, f64)> {
    let j = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter()
        .map(|r| {
            let num = |s: &str| s.parse::<f64>().unwrap_or_else(|e| panic!("{s}: {e}"));
            (num(&r[0]), num(&r[j]))
        })
        .collect()
}

#[test]
fn case_i_lands_all_ten_jumps_as_an_fmpy_container_fmu() {
    let root = workspace_root();
    let overrides = Overrides {
        replace: jumping_fmus(),
        ..Overrides::default()
    };
    let loaded = load(
        &root.join("scenarios/case1.toml"),
        &overrides,
        orchestrator::TASKS,
    )
    .unwrap_or_else(|e| panic!("{e}"));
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

    let csv = out.path().join("container.csv");
    let script = root.join("tests/python/fmpy_container.py");
    let o = Command::new(python())
        .arg(&script)
        .arg(root.join("scenarios/a1_jumping/SystemStructure.ssd"))
        .arg(out.path().join("run.json"))
        .arg(fmu_dir())
        .args(["15", "0.001"])
        .arg(&csv)
        .args([
            "Tracker.jumps",
            "Tracker.done",
            "Tracker.failed",
            "Plant.fallen",
            "Plant.collision",
            "MPC.solve_count",
            "Plant.base_x",
            "Plant.base_z",
            "Tracker.gait_seq",
        ])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "the container failed ({}):\n{stdout}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    let line = stdout
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT line in:\n{stdout}"));
    let r: Value = serde_json::from_str(line).expect("JSON");
    assert_eq!(r["time_s"], 15.0, "{r}");
    assert_eq!(r["rows"], 15001, "{r}");
    let v = &r["values"];
    assert_eq!(v["Tracker.jumps"], 10, "{r}");
    assert_eq!(v["Tracker.done"], true, "{r}");
    assert_eq!(v["Tracker.failed"], false, "{r}");
    assert_eq!(v["Plant.fallen"], false, "{r}");
    assert_eq!(v["Plant.collision"], false, "{r}");
    // Stepped every 1 ms, the MPC still solves at 30 Hz: at 0, 1/30, ..., 15 s.
    assert_eq!(v["MPC.solve_count"], 451, "{r}");

    // The trunk's path against our master's. The two exchanges differ by the container's
    // one-step lag on the controllers' outputs, and the scheduler re-times each landing to
    // the measured touchdowns (a late rear touchdown is waited for up to `max_rear_wait` =
    // 30 ms), so a re-timing decision can flip between the two runs and the same gait then
    // runs some tens of milliseconds apart. Compared at equal times that shows as distance
    // (measured 2026-12-22: 5.9 cm in x, the last two jumps each about 30 ms shorter in the
    // container; 1.1 cm in x and 0.6 cm in z on 2026-12-18, when no decision flipped), so
    // timing and path are checked apart. Timing: the same schedule events (`gait_seq`
    // counts every segment change and touchdown), each interval between them as long as
    // ours within the 30 ms wait plus our 10 ms logging step (measured: 34 ms at most). Path: every point of our
    // trunk's (x, z) path within 5 cm of the container's path near the same time (measured
    // 2.7 cm); 5 cm would be a different gait.
    let (ours_h, ours_rows) = read_csv(&out.path().join("results.csv")).expect("results.csv");
    let (theirs_h, theirs_rows) = read_csv(&csv).expect("container.csv");
    let events = |h: &[String], rows: &[Vec<String>]| -> Vec<f64> {
        column(h, rows, "Tracker.gait_seq")
            .windows(2)
            .filter(|w| w[1].1 > w[0].1)
            .map(|w| w[1].0)
            .collect()
    };
    let (ours_l, theirs_l) = (events(&ours_h, &ours_rows), events(&theirs_h, &theirs_rows));
    assert_eq!(
        ours_l.len(),
        theirs_l.len(),
        "{ours_l:?} against {theirs_l:?}"
    );
    assert!(ours_l.len() >= 10, "{ours_l:?}");
    let lengths = |l: &[f64]| -> Vec<f64> { l.windows(2).map(|w| w[1] - w[0]).collect() };
    let shift = lengths(&ours_l)
        .iter()
        .zip(lengths(&theirs_l))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "events: ours {ours_l:?}, container {theirs_l:?}: intervals differ by at most {shift:.3} s"
    );
    assert!(
        shift <= 0.04,
        "an interval between events {shift:.3} s longer or shorter than ours"
    );

    let path = |h: &[String], rows: &[Vec<String>]| -> Vec<(f64, f64, f64)> {
        column(h, rows, "Plant.base_x")
            .into_iter()
            .zip(column(h, rows, "Plant.base_z"))
            .map(|((t, x), (_, z))| (t, x, z))
            .collect()
    };
    let (ours, theirs) = (path(&ours_h, &ours_rows), path(&theirs_h, &theirs_rows));
    assert_eq!(ours.len(), 1501);
    let mut worst: f64 = 0.0;
    for &(t, x, z) in &ours {
        let near = theirs
            .iter()
            .filter(|p| (p.0 - t).abs() <= 0.2)
            .map(|p| (p.1 - x).hypot(p.2 - z))
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(near);
    }
    eprintln!("trunk path: every point within {worst:.4} m of the container's");
    assert!(
        worst < 0.05,
        "our trunk path leaves the container's by {worst} m"
    );
}

/// The exchange the note above describes: in a container of two FirstOrder FMUs with
/// A.x -> B.u, B's input at t is A's x(t), not x(t - h). Python recomputes B.x for both
/// cases with FirstOrder's own formula; the container's B.x must be the first (to rounding:
/// Python's and the FMU's `exp` may differ in the last bit) and differ from the second.
#[test]
fn the_container_hands_a_state_output_over_without_a_step_of_delay() {
    let script = workspace_root().join("tests/python/fmpy_container_exchange.py");
    let o = Command::new(python())
        .arg(&script)
        .arg(tests::fmu("FirstOrder"))
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let floats = |k: &str| -> Vec<f64> {
        r[k].as_array()
            .unwrap_or_else(|| panic!("{k}: {r}"))
            .iter()
            .map(|x| x.as_f64().expect("number"))
            .collect()
    };
    let (bx, fresh, late) = (floats("Bx"), floats("fresh"), floats("late"));
    assert_eq!(bx.len(), 6, "{r}");
    for k in 0..bx.len() {
        assert!((bx[k] - fresh[k]).abs() <= 1e-15, "row {k}: {r}");
    }
    assert!((bx[3] - late[3]).abs() > 1e-3, "{r}");
}
