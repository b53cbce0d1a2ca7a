//! The jumping loop under a third-party master: FMPy steps the three packaged FMUs every
//! 1 ms along the SSP system's connections (`tests/python/fmpy_closed_loop.py`, no code of
//! ours on the master side), with the parameters our master applied. The plant's trajectory
//! over Case I must be our master's **bit for bit** when ours runs the same single-rate
//! schedule (the MPC component stepped every 1 ms; the MPC FMU still solves at 30 Hz on its
//! own clock): the FMUs behave the same whoever drives them, and a user's FMPy run of the
//! system jumps the course as ours does.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use fmi_master::Overrides;
use fmi_master::{execute, load, RunOptions};
use tests::{fmu_dir, jumping_fmus, python, workspace_root};

/// Case I for 9 s (the ten jumps and the stop) with every component at 1/1000 s.
fn single_rate_case1(dir: &Path) -> PathBuf {
    let root = workspace_root();
    let case1 = std::fs::read_to_string(root.join("scenarios/case1.toml")).expect("case1.toml");
    let system = root.join("scenarios/a1_jumping");
    let mut text = String::new();
    for line in case1.lines() {
        if line.starts_with("system = ") {
            text.push_str(&format!("system = {:?}\n", system.display().to_string()));
        } else if line.starts_with("stop_time = ") {
            text.push_str("stop_time = 9\n");
        } else {
            text.push_str(line);
            text.push('\n');
        }
    }
    text.push_str("\n[components.MPC]\nperiod = \"1/1000\"\n");
    let path = dir.join("case1_single_rate.toml");
    std::fs::write(&path, text).expect("scenario written");
    path
}

/// `time` and every column of a CSV, by header name (quotes stripped), parsed as f64.
fn read_csv(path: &Path) -> HashMap<String, Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .expect("a header")
        .split(',')
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); header.len()];
    for (n, line) in lines.enumerate() {
        for (i, cell) in line.split(',').enumerate() {
            let x = cell
                .parse::<f64>()
                .unwrap_or_else(|_| panic!("{}:{}: {cell:?}", path.display(), n + 2));
            cols[i].push(x);
        }
    }
    header.into_iter().zip(cols).collect()
}

#[test]
fn fmpy_as_the_master_reproduces_our_case_i_bit_for_bit() {
    let dir = std::env::temp_dir().join(format!("a1-fmpy-loop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let scenario = single_rate_case1(&dir);
    let overrides = Overrides {
        replace: jumping_fmus(),
        ..Overrides::default()
    };
    let loaded = load(&scenario, &overrides, orchestrator::TASKS).unwrap_or_else(|e| panic!("{e}"));
    let ours = dir.join("ours");
    let options = RunOptions {
        output: ours.clone(),
        real_time: None,
        fmu_logging: false,
    };
    let outcome = execute(&loaded, &options, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let (report, _) = outcome.summary.expect("evaluated");
    let summary = a1_jump::summary(&report).expect("a jump evaluation");
    assert!(
        summary.success,
        "our single-rate run: {:?}",
        summary.failure
    );
    assert_eq!(summary.stones_landed, 10);

    let theirs = dir.join("fmpy.csv");
    let script = workspace_root().join("tests/python/fmpy_closed_loop.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(workspace_root().join("scenarios/a1_jumping/SystemStructure.ssd"))
        .arg(ours.join("run.json"))
        .arg(fmu_dir())
        .args(["9", "1/1000", "10"])
        .arg(&theirs)
        .output()
        .expect("python runs");
    assert!(
        out.status.success(),
        "fmpy_closed_loop.py failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let a = read_csv(&ours.join("results.csv"));
    let b = read_csv(&theirs);
    assert_eq!(a["time"], b["time"], "the same communication points");
    assert_eq!(a["time"].len(), 901);
    let mut compared = 0;
    for (name, ours) in a.iter().filter(|(n, _)| n.starts_with("Plant.")) {
        let Some(fmpy) = b.get(name) else { continue };
        for (k, (x, y)) in ours.iter().zip(fmpy).enumerate() {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{name} at t = {} s: ours {x}, FMPy's {y}",
                a["time"][k]
            );
        }
        compared += 1;
    }
    // base (6), feet (8), contact (2), stone (2), collision, fallen.
    assert_eq!(compared, 20, "plant columns compared");
    let _ = std::fs::remove_dir_all(&dir);
}
