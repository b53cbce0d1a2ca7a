//! Ctrl-C during `orchestrator sweep`: the courses that finished stay in sweep.csv, sweep.json
//! is recomputed from them and marked incomplete with what ran, the courses not yet started
//! do not start, and the incomplete output cannot be merged as if it were whole.
#![cfg(target_os = "linux")]

#[path = "../fmi-master/tests/common/mod.rs"]
mod common;
mod support;

use std::fs;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use support::{orchestrator, text};

const COURSES: usize = 12;

#[test]
fn sigint_during_a_sweep_keeps_the_finished_courses_and_marks_the_sweep_incomplete() {
    let dir = tempfile::tempdir().unwrap();
    let system = common::workspace_root().join("scenarios/a1_jumping");
    let spec = dir.path().join("small.toml");
    fs::write(
        &spec,
        format!(
            "system = {:?}\nstop_time = 5\ncourses = {COURSES}\nseed = 3\njumps = 2\n\
             [draw]\ngap_m = {{ uniform = [0.60, 0.90] }}\n\
             [parameters.Plant]\ninit_on_first_stone = false\ninit_x = 0.0\n",
            system.display().to_string()
        ),
    )
    .unwrap();
    let out = dir.path().join("o");
    let child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["sweep", spec.to_str().unwrap(), "-j", "2", "--output"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for two courses to finish (their summary.json written), then interrupt.
    let courses = out.join("courses");
    let summaries = || {
        fs::read_dir(&courses)
            .map(|d| {
                d.filter_map(Result::ok)
                    .filter(|e| e.path().join("summary.json").is_file())
                    .count()
            })
            .unwrap_or(0)
    };
    let started = Instant::now();
    while summaries() < 2 {
        assert!(
            started.elapsed() < Duration::from_secs(300),
            "no course finished"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted by SIGINT"), "{err}");

    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(v["complete"], false, "{v}");
    assert_eq!(v["interrupted_by"], "SIGINT", "{v}");
    let list = |k: &str| -> Vec<usize> {
        v[k].as_array()
            .unwrap_or_else(|| panic!("{k}: {v}"))
            .iter()
            .map(|x| x.as_u64().unwrap() as usize)
            .collect()
    };
    let (finished, interrupted, not_run) = (
        list("courses_finished"),
        list("courses_interrupted"),
        list("courses_not_run"),
    );
    assert!(finished.len() >= 2, "{v}");
    assert!(
        !not_run.is_empty(),
        "the signal came early; courses should remain: {v}"
    );
    let mut all: Vec<usize> = [finished.clone(), interrupted.clone(), not_run.clone()].concat();
    all.sort_unstable();
    assert_eq!(
        all,
        (0..COURSES).collect::<Vec<_>>(),
        "each course once: {v}"
    );
    assert_eq!(v["courses_run"], finished.len(), "{v}");

    // sweep.csv: exactly the finished courses, each with its run's summary on disk.
    let csv = fs::read_to_string(out.join("sweep.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    let in_csv: Vec<usize> = rows
        .iter()
        .map(|r| r.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(in_csv, finished, "{csv}");
    assert!(!csv.contains("interrupted"), "{csv}");
    for c in &finished {
        assert!(courses.join(format!("{c:05}/summary.json")).is_file());
    }
    // A course interrupted mid-run has its own run record saying so; one not started has none.
    for c in &interrupted {
        let r: serde_json::Value = serde_json::from_str(
            &fs::read_to_string(courses.join(format!("{c:05}/run.json"))).unwrap(),
        )
        .unwrap();
        assert_eq!(r["outcome"]["status"], "interrupted", "{r}");
    }
    for c in &not_run {
        assert!(
            !courses.join(format!("{c:05}/run.json")).exists(),
            "course {c}"
        );
    }

    // Merging it as a shard is refused: the merged file would not say it is partial.
    let m = orchestrator(&[
        "sweep",
        "merge",
        out.to_str().unwrap(),
        "--output",
        dir.path().join("m").to_str().unwrap(),
    ]);
    assert_eq!(m.status.code(), Some(2));
    assert!(
        text(&m.stderr).contains("this shard was interrupted"),
        "{}",
        text(&m.stderr)
    );
}
