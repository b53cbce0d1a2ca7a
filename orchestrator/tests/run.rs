//! The `run` and `validate` commands end to end: reproducible results, the run record,
//! `--replace` checks, `--set` and `--stop-time`, a failure mid-run, and error messages that
//! name the file, line and field.
#![cfg(target_os = "linux")]

// The master's test helpers (test FMUs, SSP writers), shared rather than copied.
#[path = "../fmi-master/tests/common/mod.rs"]
mod common;
mod support;

use std::fs;
use std::path::{Path, PathBuf};

use common::probe::{self, Comp, ProbeSpec};
use support::{orchestrator, text};

/// Three FirstOrder lags in a chain at two rates, and a scenario running it for 2 s.
fn chain(dir: &Path) -> PathBuf {
    let sys = dir.join("chain");
    fs::create_dir_all(&sys).unwrap();
    fs::copy(common::fmu("FirstOrder"), sys.join("FirstOrder.fmu")).unwrap();
    let pa = [("T", "0.2"), ("k", "-2"), ("x0", "1")];
    let ssd = probe::ssd(
        &[
            Comp {
                name: "A",
                source: "FirstOrder.fmu",
                period: "1/30",
                parameters: &pa,
            },
            Comp {
                name: "B",
                source: "FirstOrder.fmu",
                period: "1/1000",
                parameters: &[],
            },
            Comp {
                name: "C",
                source: "FirstOrder.fmu",
                period: "1/1000",
                parameters: &[("T", "0.05")],
            },
        ],
        &[("A.y", "B.u", ""), ("B.y", "C.u", ""), ("C.x", "A.u", "")],
        "1",
    );
    fs::write(sys.join("SystemStructure.ssd"), ssd).unwrap();
    let scenario = dir.join("chain.toml");
    fs::write(
        &scenario,
        r#"# a test scenario
system = "chain"
stop_time = 2

[parameters.B]
k = 1.5

[log]
period = "1/1000"
decimation = 5
variables = { A = ["x", "y"], B = ["*"], C = ["y", "steps"] }
"#,
    )
    .unwrap();
    scenario
}

/// A system that has nothing to do with jumping (FirstOrder lags in an SSP), as a scenario
/// and as a bare .ssd, runs through the same CLI with no jump evaluation, no note about one
/// and no warning: the jumping task only acts on scenarios with its tables.
#[test]
fn a_system_without_a_course_runs_with_no_evaluation_and_no_warning() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let ssd = dir.path().join("chain/SystemStructure.ssd");
    for (target, out) in [(&scenario, "scenario"), (&ssd, "ssd")] {
        let out = dir.path().join(out);
        let o = orchestrator(&[
            "run",
            target.to_str().unwrap(),
            "--stop-time",
            "0.5",
            "--output",
            out.to_str().unwrap(),
        ]);
        let (stdout, stderr) = (text(&o.stdout), text(&o.stderr));
        assert_eq!(o.status.code(), Some(0), "{stdout}{stderr}");
        assert!(stdout.starts_with("completed:"), "{stdout}");
        for word in ["evaluation", "stone", "summary", "warning"] {
            assert!(
                !stdout.to_lowercase().contains(word) && !stderr.to_lowercase().contains(word),
                "{target:?}: {word:?} in\n{stdout}{stderr}"
            );
        }
        assert!(out.join("results.csv").is_file());
        assert!(!out.join("summary.json").exists());
    }
    let o = orchestrator(&["validate", scenario.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stdout));
    assert!(!text(&o.stdout).contains("warning:"), "{}", text(&o.stdout));
}

#[test]
fn two_runs_of_a_scenario_write_identical_results_and_a_full_record() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let s = scenario.to_str().unwrap();
    let mut csvs = Vec::new();
    for out in ["one", "two"] {
        let out = dir.path().join(out);
        let o = orchestrator(&["run", s, "--output", out.to_str().unwrap()]);
        assert!(o.status.success(), "stderr: {}", text(&o.stderr));
        let stdout = text(&o.stdout);
        assert!(stdout.contains("steps: A 60, B 2000, C 2000"), "{stdout}");
        csvs.push(fs::read(out.join("results.csv")).unwrap());
    }
    assert_eq!(csvs[0], csvs[1], "the two runs differ");

    let (header, rows) = fmi_master::read_csv(&dir.path().join("one/results.csv")).unwrap();
    assert_eq!(&header[..4], ["time", "A.x", "A.y", "B.T"]);
    assert!(header.contains(&"C.steps".to_string()));
    // 2 s at 1 ms, every 5th row: 401 rows including t = 0 and t = 2.
    assert_eq!(rows.len(), 401);
    assert_eq!(rows[0][0], "0.0");
    assert_eq!(rows[1][0], "0.005");
    assert_eq!(rows[400][0], "2.0");
    let first = fs::read_to_string(dir.path().join("one/results.csv")).unwrap();
    assert!(
        first.starts_with("\"time\",\"A.x\",\"A.y\""),
        "FMPy's header layout"
    );

    let record: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.path().join("one/run.json")).unwrap())
            .unwrap();
    // The master library that ran it (the CLI is a thin layer over it).
    assert_eq!(record["master"]["name"], "fmi-master");
    assert_eq!(record["master"]["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(record["outcome"]["status"], "completed");
    assert_eq!(record["timebase_ticks_per_second"], 3000);
    let components = record["components"].as_array().unwrap();
    assert_eq!(components.len(), 3);
    assert_eq!(components[0]["period_s"], "1/30");
    assert_eq!(components[0]["steps"], 60);
    assert_eq!(
        components[0]["guid"],
        "{6f1c1f53-2b0e-4c55-9d3e-1a7f0f5e2b01}"
    );
    let sha = components[0]["sha256"].as_str().unwrap();
    assert_eq!(
        sha,
        fmi_master::sha256_file(&dir.path().join("chain/FirstOrder.fmu")).unwrap()
    );
    assert_eq!(record["parameters"]["B"]["k"], 1.5);
    assert_eq!(record["parameters"]["A"]["x0"], 1.0);
    assert_eq!(record["parameters"]["C"]["T"], 0.05);
    assert!(record["scenario"]["text"]
        .as_str()
        .unwrap()
        .contains("a test scenario"));
    assert!(record["started_at"].as_str().unwrap().ends_with('Z'));
    assert!(record["wall_time_s"].as_f64().unwrap() > 0.0);
    let set = record["parameters_set"].as_array().unwrap();
    let from = set.iter().find(|p| p["variable"] == "B.k").unwrap()["from"]
        .as_str()
        .unwrap();
    assert!(from.contains("chain.toml:6"), "{from}");
}

#[test]
fn set_and_stop_time_override_the_files() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let out = dir.path().join("o");
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
        "--stop-time",
        "1/3",
        "--set",
        "B.k=0.5",
        "--set",
        "A.label=hello",
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("steps: A 10, B 333, C 333"),
        "{}",
        text(&o.stdout)
    );
    let record: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(record["parameters"]["B"]["k"], 0.5);
    assert_eq!(record["parameters"]["A"]["label"], "hello");

    let o = orchestrator(&["run", scenario.to_str().unwrap(), "--set", "B.kk=1"]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("command line (--set B.kk=1)") && e.contains("did you mean \"k\""),
        "{e}"
    );
}

#[test]
fn replace_refuses_an_fmu_with_another_interface_and_lists_the_differences() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let other = probe::fmu(dir.path(), "probe.fmu", &ProbeSpec::default());
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--replace",
        &format!("B={}", other.display()),
        "--output",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    for needle in [
        "--replace B=",
        "refused",
        "FirstOrder.fmu",
        "missing output at_rest (Boolean)",
        "missing output label_echo (String)",
        "extra output t_last (Real)",
        "extra output bad_steps (Integer)",
    ] {
        assert!(e.contains(needle), "{needle:?} not in:\n{e}");
    }
    assert!(
        !dir.path().join("o/results.csv").exists(),
        "nothing may run"
    );

    // The same interface is accepted.
    let copy = dir.path().join("copy.fmu");
    fs::copy(common::fmu("FirstOrder"), &copy).unwrap();
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--replace",
        &format!("B={}", copy.display()),
        "--stop-time",
        "0.1",
        "--output",
        dir.path().join("o2").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    let record = fs::read_to_string(dir.path().join("o2/run.json")).unwrap();
    assert!(record.contains("copy.fmu"), "{record}");
}

#[test]
fn validate_prints_the_order_and_finds_loops() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let o = orchestrator(&["validate", scenario.to_str().unwrap()]);
    let out = text(&o.stdout);
    assert!(o.status.success(), "{out}\n{}", text(&o.stderr));
    for needle in [
        "3 components, 3 connections",
        "time base: 1/3000 s; stop after 6000 ticks",
        "A: period 1/30 s = 100 ticks; fmi2DoStep h = 0.03333333333333333 (passed as the nearest binary64)",
        "evaluation order at a tick where all are due",
        "1. get C: x",
        "2. set A: u",
        "valid (0 warnings)",
    ] {
        assert!(out.contains(needle), "{needle:?} not in:\n{out}");
    }

    // Close the loop through feedthrough: C.y -> A.u.
    let ssd = dir.path().join("chain/SystemStructure.ssd");
    let text_ssd = fs::read_to_string(&ssd).unwrap();
    fs::write(
        &ssd,
        text_ssd.replace(
            "startElement=\"C\" startConnector=\"x\"",
            "startElement=\"C\" startConnector=\"y\"",
        ),
    )
    .unwrap();
    let o = orchestrator(&["validate", scenario.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let out = text(&o.stdout);
    assert!(out.contains("algebraic loop"), "{out}");
    assert!(out.contains("C.y -> A.u"), "{out}");

    // The scenario breaks it with a unit delay on the named connection.
    let t = fs::read_to_string(&scenario).unwrap();
    fs::write(
        &scenario,
        format!("{t}\n[[connections]]\nfrom = \"C.y\"\nto = \"A.u\"\ndelay = true\n"),
    )
    .unwrap();
    let o = orchestrator(&["validate", scenario.to_str().unwrap()]);
    let out = text(&o.stdout);
    assert!(o.status.success(), "{out}");
    assert!(out.contains("set A: u (buffered)"), "{out}");
    assert!(out.contains("C.y -> A.u: latency 0.001 s"), "{out}");
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--stop-time",
        "0.1",
        "--output",
        dir.path().join("d").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));

    // A single FMU.
    let o = orchestrator(&["validate", common::fmu("FirstOrder").to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stdout));
    assert!(
        text(&o.stdout).contains("1 inputs, 5 outputs"),
        "{}",
        text(&o.stdout)
    );
}

#[test]
fn a_failure_mid_run_keeps_what_was_logged_and_says_where() {
    let dir = tempfile::tempdir().unwrap();
    let sys = dir.path().join("sys");
    fs::create_dir_all(&sys).unwrap();
    probe::fmu(&sys, "p.fmu", &ProbeSpec::default());
    let ssd = probe::ssd(
        &[
            Comp {
                name: "Bad",
                source: "p.fmu",
                period: "0.001",
                parameters: &[("fail_time", "0.25")],
            },
            Comp {
                name: "Good",
                source: "p.fmu",
                period: "0.001",
                parameters: &[],
            },
        ],
        &[("Bad.y", "Good.u", "")],
        "1",
    );
    fs::write(sys.join("SystemStructure.ssd"), ssd).unwrap();
    let out = dir.path().join("o");
    let o = orchestrator(&[
        "run",
        sys.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    for needle in [
        "at t = 0.25 s",
        "instance \"Bad\"",
        "fmi2DoStep",
        "fmi2Error",
        "failing on purpose at t=0.25",
        "results up to the error",
    ] {
        assert!(e.contains(needle), "{needle:?} not in:\n{e}");
    }
    let (_, rows) = fmi_master::read_csv(&out.join("results.csv")).unwrap();
    // Rows for t = 0 .. 0.25 (the failing tick's values were read before its step).
    assert_eq!(rows.len(), 251);
    assert_eq!(rows.last().unwrap()[0], "0.25");
    let record: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(record["outcome"]["status"], "failed");
    assert_eq!(record["outcome"]["failed_component"], "Bad");
    assert_eq!(record["outcome"]["failed_at_s"], 0.25);
    assert!(record["outcome"]["error"]
        .as_str()
        .unwrap()
        .contains("fmi2Error"));
}

#[test]
fn scenario_errors_name_file_line_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let t = fs::read_to_string(&scenario).unwrap();
    fs::write(&scenario, t.replace("decimation = 5", "decimation = 0")).unwrap();
    let o = orchestrator(&["run", scenario.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(e.contains("chain.toml:10: field `log.decimation`"), "{e}");

    fs::write(&scenario, t.replace("[parameters.B]", "[parameters.Q]")).unwrap();
    let o = orchestrator(&["run", scenario.to_str().unwrap()]);
    let e = text(&o.stderr);
    assert!(
        e.contains("chain.toml:6 (parameters.Q.k)") && e.contains("no component \"Q\""),
        "{e}"
    );
}

#[test]
fn real_time_paces_the_run_and_reports_jitter() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = chain(dir.path());
    let out = dir.path().join("rt");
    let started = std::time::Instant::now();
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--stop-time",
        "0.2",
        "--real-time",
        "4",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    // 0.2 s simulated at 4x real time takes at least 50 ms of wall time.
    assert!(started.elapsed() >= std::time::Duration::from_millis(50));
    let stdout = text(&o.stdout);
    // 201 ticks of 1 ms and A's 4 ticks at k/30 s between them.
    assert!(stdout.contains("real time x4: 205 ticks"), "{stdout}");
    assert!(
        stdout.contains("deadline overruns") && stdout.contains("jitter median"),
        "{stdout}"
    );
    let o = orchestrator(&["run", scenario.to_str().unwrap(), "--real-time", "-1"]);
    assert_eq!(o.status.code(), Some(2));
}

/// The shipped A1 system and the paper's three cases load; `validate` passes against the
/// packaged plant and controller FMUs, and names each missing FMU with the interface expected
/// of it when they are not packaged.
#[test]
fn the_shipped_scenarios_load_and_validate_reports_what_is_missing() {
    use fmi_master::{load, Overrides, ScenarioSource};
    let scenarios = common::workspace_root().join("scenarios");
    for case in ["case1", "case2", "case3"] {
        let path = scenarios.join(format!("{case}.toml"));
        let loaded = load(&path, &Overrides::default(), orchestrator::TASKS)
            .unwrap_or_else(|e| panic!("{e}"));
        let spec = &loaded.spec;
        let names: Vec<&str> = spec.components.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["Plant", "Tracker", "MPC"]);
        let periods: Vec<String> = spec
            .components
            .iter()
            .map(|c| c.period.as_ref().unwrap().0.to_string())
            .collect();
        assert_eq!(periods, ["0.001", "0.001", "1/30"]);
        // The loop's 67, and for the slip detector the four measured torques and gait_low_friction.
        assert_eq!(spec.connections.len(), 72);
        let scenario_text = fs::read_to_string(&path).unwrap();
        let sections = a1_jump::sections::read(&ScenarioSource {
            file: &path,
            text: &scenario_text,
        })
        .unwrap();
        let course = &sections.course.as_ref().unwrap().course;
        assert!(spec.evaluator.is_some(), "a course is judged");
        assert_eq!(course.jumps(), 10);
        assert!((course.target_centres()[10] - 7.38).abs() < 1e-9);
        let value = |c: &str, v: &str| parameter(spec, c, v);
        use fmi_master::Literal;
        assert_eq!(value("Plant", "stone_count"), Some(Literal::Int(11)));
        assert_eq!(value("Tracker", "stone_count"), Some(Literal::Int(11)));
        assert_eq!(
            value("Tracker", "stone[3].height"),
            None,
            "the controller must not know heights"
        );
        let h3 = value("Plant", "stone[3].height");
        match case {
            "case2" => assert_eq!(h3, Some(Literal::Float(0.05))),
            _ => assert_eq!(h3, Some(Literal::Float(0.0))),
        }
        let payload = value("Plant", "payload_mass");
        match case {
            "case3" => assert_eq!(payload, Some(Literal::Float(2.0))),
            _ => assert_eq!(payload, None),
        }

        let o = orchestrator(&["validate", path.to_str().unwrap()]);
        let out = text(&o.stdout);
        for (name, fmu) in [
            ("Plant", "A1Plant.fmu"),
            ("Tracker", "A1JumpTracker.fmu"),
            ("MPC", "A1JumpMPC.fmu"),
        ] {
            let c = spec.component(name).unwrap();
            if !c.fmu.is_file() {
                assert_eq!(o.status.code(), Some(1), "{out}");
                assert!(
                    out.contains(&format!("{fmu} (period")) && out.contains("MISSING"),
                    "{out}"
                );
                assert!(out.contains(&format!("component {name}: FMU")), "{out}");
            }
        }
        if spec.components.iter().all(|c| c.fmu.is_file()) {
            assert_eq!(o.status.code(), Some(0), "{out}{}", text(&o.stderr));
            // The one warning a planar system has: the tracker's inputs for a 3D plant's state
            // (trunk y, roll, yaw, the 12 joints, the four feet), which only the 3D system
            // connects, keep their start values.
            let warnings: Vec<&str> = out.lines().filter(|l| l.starts_with("warning:")).collect();
            assert!(
                warnings
                    .iter()
                    .all(|w| w.contains("inputs of Tracker are not connected")
                        && w.contains("base_y Real(0.0)")
                        && w.contains("q_RL_calf Real(0.0)")),
                "{out}"
            );
            assert!(warnings.len() <= 1, "{out}");
            assert!(
                out.contains(&format!("valid ({} warnings)", warnings.len())),
                "{out}"
            );
        } else {
            assert!(out.contains("expected parameters"), "{out}");
        }
    }
}

/// The box experiment: the plant's terrain has the box as a stone of its own (the start
/// stone split around it), the controller's map keeps two whole stones and no heights, and
/// the controller's landing zone is the course's stone length.
#[test]
fn the_box_experiment_gives_the_box_to_the_plant_only() {
    use fmi_master::{load, Literal, Overrides};
    let path = common::workspace_root().join("scenarios/experiment_box.toml");
    let loaded =
        load(&path, &Overrides::default(), orchestrator::TASKS).unwrap_or_else(|e| panic!("{e}"));
    let spec = &loaded.spec;
    let value = |c: &str, v: &str| parameter(spec, c, v);
    let float = |c: &str, v: &str| match value(c, v) {
        Some(Literal::Float(x)) => x,
        other => panic!("{c}.{v}: {other:?}"),
    };
    assert_eq!(value("Plant", "stone_count"), Some(Literal::Int(3)));
    assert_eq!(value("Tracker", "stone_count"), Some(Literal::Int(2)));
    // Ground behind the box, the box (5 cm) under the front feet, the landing stone.
    assert_eq!(float("Plant", "stone[0].height"), 0.0);
    assert_eq!(float("Plant", "stone[1].height"), 0.05);
    assert_eq!(float("Plant", "stone[2].height"), 0.0);
    let front_feet = 0.183;
    let box_x = float("Plant", "stone[1].x");
    assert!(box_x < front_feet && front_feet < box_x + float("Plant", "stone[1].length"));
    // The controller's start stone is the whole of it, box included.
    let start_end = float("Tracker", "stone[0].x") + float("Tracker", "stone[0].length");
    let box_end = box_x + float("Plant", "stone[1].length");
    assert!((start_end - box_end).abs() < 1e-6);
    assert_eq!(value("Tracker", "stone[1].height"), None);
    assert_eq!(value("Tracker", "landing_zone"), Some(Literal::Float(0.58)));
    assert_eq!(float("Plant", "init_pitch"), -0.137);
}

/// The value `component.variable` gets (the last binding wins, as in the master).
fn parameter(
    spec: &fmi_master::SystemSpec,
    component: &str,
    variable: &str,
) -> Option<fmi_master::Literal> {
    spec.parameters
        .iter()
        .rev()
        .find(|p| p.target.component == component && p.target.variable == variable)
        .map(|p| p.value.clone())
}
