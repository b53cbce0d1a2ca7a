//! Interoperability (issue 12): a single FMU run directly, as FMPy's and fmusim's users do
//! (item 4), and periods written as the rounded decimals a libcosim user writes (item 3).
#![cfg(target_os = "linux")]

#[path = "../fmi-master/tests/common/mod.rs"]
mod common;
mod support;

use std::fs;
use std::path::Path;
use std::process::Command;

use common::probe::{self, Comp};
use support::{orchestrator, text};

#[test]
fn a_single_fmu_runs_directly_with_step_stop_time_and_set() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::fmu("FirstOrder");
    let out = dir.path().join("o");
    let o = orchestrator(&[
        "run",
        fmu.to_str().unwrap(),
        "--stop-time",
        "0.5",
        "--step",
        "1/100",
        "--set",
        "k=2",
        "--set",
        "u=1",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    let csv = fs::read_to_string(out.join("results.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0].starts_with("\"time\",\"FirstOrder.x\",\"FirstOrder.y\""),
        "{}",
        lines[0]
    );
    // 0, 0.01, ..., 0.5: 51 rows and the header.
    assert_eq!(lines.len(), 52, "{csv}");
    // x(0.5) = k·u·(1 − e^(−0.5)) with T = 1, exactly as the FMU's discretization gives it.
    let last: Vec<&str> = lines[51].split(',').collect();
    assert_eq!(last[0], "0.5");
    let x: f64 = last[1].parse().unwrap();
    assert!(
        (x - 2.0 * (1.0 - (-0.5f64).exp())).abs() < 1e-12,
        "x(0.5) = {x}"
    );
    let record = fs::read_to_string(out.join("run.json")).unwrap();
    assert!(record.contains("\"FirstOrder.k\""), "{record}");
    assert!(record.contains("\"period_s\": \"0.01\""), "{record}");

    // Its DefaultExperiment when no step or stop time is given (stepSize 0.01, stop 10).
    let out2 = dir.path().join("o2");
    let o = orchestrator(&[
        "run",
        fmu.to_str().unwrap(),
        "--output",
        out2.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    let rows = fs::read_to_string(out2.join("results.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1002);

    // --step belongs to single FMUs; an unknown variable is named.
    let o = orchestrator(&[
        "run",
        fmu.to_str().unwrap(),
        "--set",
        "nope=1",
        "--output",
        dir.path().join("o3").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("nope"), "{}", text(&o.stderr));
}

/// One FirstOrder at `period` (as written in our annotation) feeding another at 1/1000 s.
fn pair(dir: &Path, period: &str) -> std::path::PathBuf {
    let sys = dir.join("pair");
    fs::create_dir_all(&sys).unwrap();
    fs::copy(common::fmu("FirstOrder"), sys.join("FirstOrder.fmu")).unwrap();
    let ssd = probe::ssd(
        &[
            Comp {
                name: "A",
                source: "FirstOrder.fmu",
                period,
                parameters: &[],
            },
            Comp {
                name: "B",
                source: "FirstOrder.fmu",
                period: "1/1000",
                parameters: &[],
            },
        ],
        &[("A.y", "B.u", "")],
        "1",
    );
    fs::write(sys.join("SystemStructure.ssd"), ssd).unwrap();
    sys
}

#[test]
fn a_rounded_decimal_period_is_read_as_its_fraction_and_others_are_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let sys = pair(dir.path(), "0.0333333333333333");
    let o = orchestrator(&["validate", sys.to_str().unwrap()]);
    let out = text(&o.stdout);
    assert!(o.status.success(), "{out}\n{}", text(&o.stderr));
    for needle in [
        "A: period 1/30 s = 100 ticks",
        "\"0.0333333333333333\" read as 1/30 s",
        "time base: 1/3000 s",
    ] {
        assert!(out.contains(needle), "{needle:?} not in:\n{out}");
    }
    let o = orchestrator(&[
        "run",
        sys.to_str().unwrap(),
        "--output",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "stderr: {}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("steps: A 30, B 1000"),
        "{}",
        text(&o.stdout)
    );

    // Not the rounded value of any fraction with a denominator up to 10^6: refused, naming
    // the file, its line, and the component.
    let sys = pair(&dir.path().join("bad"), "0.0333333333333334");
    for cmd in ["validate", "run"] {
        let o = orchestrator(&[cmd, sys.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{cmd}");
        let err = text(&o.stderr);
        for needle in [
            "SystemStructure.ssd:10",
            "component \"A\"",
            "0.0333333333333334",
            "1/30",
        ] {
            assert!(err.contains(needle), "{cmd}: {needle:?} not in:\n{err}");
        }
    }
}

#[test]
fn a_full_disk_leaves_whole_rows_a_valid_run_record_and_says_what_was_kept() {
    // RLIMIT_FSIZE stands for a full disk: writes past 2 MiB fail with EFBIG (SIGXFSZ is
    // ignored, as the shell passes on through exec). The FMU (640 KiB) still unpacks.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let cmd = format!(
        "trap '' XFSZ; ulimit -f 2048; exec '{}' run '{}' --stop-time 200 --step 0.001 --set u=1 --output '{}'",
        env!("CARGO_BIN_EXE_orchestrator"),
        common::fmu("FirstOrder").display(),
        out.display()
    );
    let o = Command::new("sh").arg("-c").arg(&cmd).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains("whole rows up to t = "), "{err}");
    assert!(err.contains("are kept"), "{err}");
    let csv = fs::read_to_string(out.join("results.csv")).unwrap();
    assert!(csv.ends_with('\n'), "results.csv is cut mid-line");
    let width = csv.lines().next().unwrap().split(',').count();
    assert!(csv.lines().all(|l| l.split(',').count() == width));
    let record = fs::read_to_string(out.join("run.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&record).expect("run.json is valid JSON");
    assert_eq!(v["outcome"]["status"], "failed");
}

#[test]
fn a_rerun_removes_the_earlier_runs_files_before_writing_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    fs::create_dir_all(&out).unwrap();
    for f in ["run.json", "summary.json", "results.csv"] {
        fs::write(out.join(f), "an earlier run").unwrap();
    }
    // Killed mid-run: none of the earlier run's files may be left beside this one's.
    let mut child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args([
            "run",
            common::fmu("FirstOrder").to_str().unwrap(),
            "--stop-time",
            "100000",
            "--output",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let csv = out.join("results.csv");
    let started = std::time::Instant::now();
    while !fs::read_to_string(&csv)
        .unwrap_or_default()
        .starts_with("\"time\"")
    {
        assert!(started.elapsed().as_secs() < 60, "the run never started");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !out.join("run.json").exists(),
        "the earlier run.json is left"
    );
    assert!(
        !out.join("summary.json").exists(),
        "the earlier summary.json is left"
    );
    assert!(fs::read_to_string(&csv).unwrap().starts_with("\"time\""));
}

#[test]
fn an_evaluation_role_naming_no_component_is_an_error_naming_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let root = common::workspace_root();
    let case1 = fs::read_to_string(root.join("scenarios/case1.toml"))
        .unwrap()
        .replace(
            "system = \"a1_jumping\"",
            &format!(
                "system = \"{}\"",
                root.join("scenarios/a1_jumping").display()
            ),
        );
    let scenario = dir.path().join("nope.toml");
    fs::write(
        &scenario,
        format!("{case1}\n[evaluate]\nplant = \"Nope\"\n"),
    )
    .unwrap();
    let line = case1.lines().count() + 3;
    let o = orchestrator(&[
        "run",
        scenario.to_str().unwrap(),
        "--stop-time",
        "0.01",
        "--output",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stdout));
    let err = text(&o.stderr);
    assert!(
        err.contains(&format!(
            "nope.toml:{line}: the evaluation reads component \"Nope\""
        )),
        "{err}"
    );
    assert!(
        !dir.path().join("o/results.csv").exists(),
        "nothing may run"
    );
}

#[test]
fn info_survives_a_huge_variable_name_and_a_closed_pipe() {
    // A 70,000-character name: FMI sets no limit, and padding a column to it used to panic.
    let dir = tempfile::tempdir().unwrap();
    let long = "v".repeat(70_000);
    let entries: Vec<(String, Vec<u8>)> = common::read_entries(&common::fmu("FirstOrder"))
        .into_iter()
        .map(|(name, bytes)| {
            if name == "modelDescription.xml" {
                let xml = String::from_utf8(bytes).unwrap();
                (
                    name,
                    xml.replace("name=\"label_echo\"", &format!("name=\"{long}\""))
                        .into_bytes(),
                )
            } else {
                (name, bytes)
            }
        })
        .collect();
    let refs: Vec<(&str, &[u8])> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    let fmu = dir.path().join("Long.fmu");
    common::write_zip(&fmu, &refs);
    let o = orchestrator(&["info", fmu.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains(&long));

    // The reader goes away after the first line (`| head -1`): no panic, exit 0.
    let mut child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["info", common::fmu("A1Plant").to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = text(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(o.status.success(), "{:?}: {err}", o.status);
}

#[test]
fn setting_a_connected_input_is_refused_naming_the_connection() {
    let dir = tempfile::tempdir().unwrap();
    let sys = pair(dir.path(), "1/30");
    let o = orchestrator(&[
        "run",
        sys.to_str().unwrap(),
        "--set",
        "B.u=5",
        "--output",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("command line (--set B.u=5)"), "{err}");
    assert!(err.contains("B.u: cannot be set"), "{err}");
    assert!(err.contains("A.y -> B.u"), "{err}");
    // An unconnected input still takes its value.
    let o = orchestrator(&[
        "run",
        sys.to_str().unwrap(),
        "--set",
        "A.u=5",
        "--output",
        dir.path().join("o2").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

#[test]
fn run_json_records_the_real_time_report_and_marks_wall_clock_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let o = orchestrator(&[
        "run",
        common::fmu("FirstOrder").to_str().unwrap(),
        "--stop-time",
        "0.1",
        "--real-time",
        "20",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(v["pacing"]["factor"], 20.0, "{v}");
    assert!(v["pacing"]["ticks"].as_u64().is_some_and(|n| n > 0), "{v}");
    assert!(v["pacing"]["jitter_p99_us"].is_number(), "{v}");
    assert_eq!(v["wall_clock_columns"], serde_json::json!([]));

    // The MPC's solve time is a wall-clock measurement: marked, so comparisons can drop it.
    let root = common::workspace_root();
    let out = dir.path().join("case1");
    let o = orchestrator(&[
        "run",
        root.join("scenarios/case1.toml").to_str().unwrap(),
        "--stop-time",
        "0.05",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert!(out.join("run.json").exists(), "{}", text(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(
        v["wall_clock_columns"],
        serde_json::json!(["MPC.solve_time_ms"]),
        "{v}"
    );
    assert!(v["pacing"].is_null());
}

#[test]
fn a_run_that_never_started_leaves_no_results_file_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    // T = 0 is refused at fmi2ExitInitializationMode: no row is ever computed.
    let o = orchestrator(&[
        "run",
        common::fmu("FirstOrder").to_str().unwrap(),
        "--set",
        "T=0",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("'T' must be > 0"), "{err}");
    assert!(
        err.contains("no results: it stopped before the first row"),
        "{err}"
    );
    assert!(!err.contains("results up to the error"), "{err}");
    assert!(!out.join("results.csv").exists());
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(v["outcome"]["status"], "failed");
    assert!(v["results"].is_null());
}

#[test]
fn a_folder_given_as_an_fmu_is_named_as_one() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("x.fmu");
    fs::create_dir_all(&folder).unwrap();
    for cmd in ["info", "run", "validate"] {
        let o = orchestrator(&[cmd, folder.to_str().unwrap()]);
        let all = format!("{}{}", text(&o.stdout), text(&o.stderr));
        assert!(!o.status.success(), "{cmd}");
        assert!(
            all.contains("it is a folder, not an .fmu file"),
            "{cmd}: {all}"
        );
        assert!(!all.contains("os error 22"), "{cmd}: {all}");
    }
}

#[test]
fn a_stop_time_before_the_start_time_names_the_files() {
    let dir = tempfile::tempdir().unwrap();
    let sys = pair(dir.path(), "1/30");
    let scenario = dir.path().join("late.toml");
    fs::write(
        &scenario,
        "system = \"pair\"\nstart_time = 5\nstop_time = 2\n",
    )
    .unwrap();
    let o = orchestrator(&["run", scenario.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(err.contains("late.toml (stop_time)"), "{err}");
    assert!(err.contains("before the start time 5 s (from"), "{err}");
    assert!(sys.exists());
}

/// FirstOrder.fmu with its binary replaced by `binary`.
fn with_binary(dir: &Path, name: &str, binary: &[u8]) -> std::path::PathBuf {
    let entries: Vec<(String, Vec<u8>)> = common::read_entries(&common::fmu("FirstOrder"))
        .into_iter()
        .map(|(n, b)| {
            if n.ends_with("FirstOrder.so") {
                (n, binary.to_vec())
            } else {
                (n, b)
            }
        })
        .collect();
    let refs: Vec<(&str, &[u8])> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    let fmu = dir.join(name);
    common::write_zip(&fmu, &refs);
    fmu
}

#[test]
fn a_binary_the_loader_refuses_or_without_fmi2_symbols_is_named_with_the_loaders_words() {
    let dir = tempfile::tempdir().unwrap();
    // Not an ELF file: dlerror() says why, and that text reaches the user.
    let garbage = with_binary(dir.path(), "garbage.fmu", b"not a shared object\n");
    for cmd in ["validate", "run", "info"] {
        let mut args = vec![cmd, garbage.to_str().unwrap()];
        if cmd == "info" {
            args.push("--check");
        }
        let o = orchestrator(&args);
        let all = format!("{}{}", text(&o.stdout), text(&o.stderr));
        assert!(!o.status.success(), "{cmd}: {all}");
        assert!(all.contains("dlopen failed: "), "{cmd}: {all}");
        assert!(
            all.contains("invalid ELF header") || all.contains("file too short"),
            "{cmd}: {all}"
        );
    }
    // A real shared object without the fmi2 functions: validate loads it as run does.
    let libm = fs::read("/lib/x86_64-linux-gnu/libm.so.6").unwrap();
    let plain = with_binary(dir.path(), "plain.fmu", &libm);
    let o = orchestrator(&["validate", plain.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stdout));
    let out = text(&o.stdout);
    assert!(out.contains("does not export fmi2"), "{out}");
}

#[test]
fn sigint_sigterm_and_sighup_stop_the_run_with_a_record_and_no_leftovers() {
    for (signal, code) in [("INT", 130), ("TERM", 143), ("HUP", 129)] {
        let dir = tempfile::tempdir().unwrap();
        let tmp = dir.path().join("tmp");
        fs::create_dir_all(&tmp).unwrap();
        let out = dir.path().join("o");
        let child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
            .args([
                "run",
                common::fmu("FirstOrder").to_str().unwrap(),
                "--stop-time",
                "100000",
                "--output",
                out.to_str().unwrap(),
            ])
            // The FMU is unpacked here, so what is left after the run can be seen.
            .env("TMPDIR", &tmp)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let csv = out.join("results.csv");
        let started = std::time::Instant::now();
        while fs::read_to_string(&csv).unwrap_or_default().lines().count() < 2 {
            assert!(started.elapsed().as_secs() < 60, "the run never started");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let sent = Command::new("kill")
            .arg(format!("-{signal}"))
            .arg(child.id().to_string())
            .status()
            .unwrap();
        assert!(sent.success());
        let o = child.wait_with_output().unwrap();
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(code), "SIG{signal}: {err}");
        assert!(
            err.contains(&format!("interrupted by SIG{signal}")),
            "{err}"
        );
        let v: serde_json::Value =
            serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
        assert_eq!(v["outcome"]["status"], "interrupted", "{v}");
        assert!(v["outcome"]["simulated_until_s"]
            .as_f64()
            .is_some_and(|t| t > 0.0));
        assert!(fs::read_to_string(&csv).unwrap().ends_with('\n'));
        let left: Vec<_> = fs::read_dir(&tmp).unwrap().collect();
        assert!(
            left.is_empty(),
            "SIG{signal}: left in the temp folder: {left:?}"
        );
    }
}

#[test]
fn a_failed_real_time_run_keeps_its_pacing_report_in_run_json() {
    let dir = tempfile::tempdir().unwrap();
    // k·u overflows once the input steps to 1e300 at t = 0.05 s: FirstOrder's fmi2DoStep
    // then returns fmi2Error, after five paced ticks.
    let input = dir.path().join("input.csv");
    fs::write(&input, "time,u\n0,0\n0.05,0\n0.05,1e300\n").unwrap();
    let out = dir.path().join("o");
    let o = orchestrator(&[
        "run",
        common::fmu("FirstOrder").to_str().unwrap(),
        "--stop-time",
        "0.1",
        "--set",
        "k=1e300",
        "--input",
        input.to_str().unwrap(),
        "--real-time",
        "20",
        "--output",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(
        text(&o.stderr).contains("non-finite"),
        "{}",
        text(&o.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(v["outcome"]["status"], "failed", "{v}");
    assert_eq!(v["outcome"]["failed_at_s"], 0.05, "{v}");
    assert_eq!(v["pacing"]["factor"], 20.0, "{v}");
    // The ticks at 0, 0.01, ..., 0.05 were paced before the step from 0.05 failed.
    assert_eq!(v["pacing"]["ticks"], 6, "{v}");
    assert!(v["pacing"]["overruns"].is_u64(), "{v}");
    assert!(v["pacing"]["jitter_p99_us"].is_number(), "{v}");
    assert_eq!(v["input"]["columns"]["FirstOrder.u"], "linear", "{v}");
}

#[test]
fn an_input_file_on_a_system_names_component_variables_and_refuses_connected_ones() {
    let dir = tempfile::tempdir().unwrap();
    let system = common::workspace_root().join("scenarios/a1_jumping");
    let cases = [
        // Driven by the Tracker: the connection is named.
        (
            "time,Plant.tau_front_hip\n0,1\n",
            ":1:6: column \"Plant.tau_front_hip\": Plant.tau_front_hip is driven by the \
             connection Tracker.tau_front_hip -> Plant.tau_front_hip",
        ),
        (
            "time,Nope.u\n0,1\n",
            ":1:6: column \"Nope.u\": the system has no component \"Nope\"",
        ),
        (
            "time,tau_front_hip\n0,1\n",
            ":1:6: column \"tau_front_hip\": expected COMPONENT.VARIABLE",
        ),
    ];
    for (k, (csv, expected)) in cases.iter().enumerate() {
        let input = dir.path().join(format!("in{k}.csv"));
        fs::write(&input, csv).unwrap();
        let o = orchestrator(&[
            "run",
            system.to_str().unwrap(),
            "--stop-time",
            "0.01",
            "--input",
            input.to_str().unwrap(),
            "--output",
            dir.path().join(format!("o{k}")).to_str().unwrap(),
        ]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        let want = format!("{}{expected}", input.display());
        assert!(err.contains(&want), "got  {err}\nwant {want}");
        assert!(!dir.path().join(format!("o{k}/results.csv")).exists());
    }
}

#[test]
fn validate_binds_an_input_file_as_run_does_for_an_fmu_and_for_a_system() {
    let dir = tempfile::tempdir().unwrap();
    // `validate TARGET --input CSV` with the CSV's text: (exit code, stdout and stderr).
    let validate = |target: &Path, csv_text: &str| {
        let csv = dir.path().join("input.csv");
        fs::write(&csv, csv_text).unwrap();
        let o = orchestrator(&[
            "validate",
            target.to_str().unwrap(),
            "--input",
            csv.to_str().unwrap(),
        ]);
        let all = format!("{}{}", text(&o.stdout), text(&o.stderr));
        (o.status.code(), all, csv)
    };
    let fmu = common::fmu("FirstOrder");
    let (code, out, _) = validate(&fmu, "time,u,k\n0,1,1\n0.25,1,1.5\n");
    assert_eq!(code, Some(0), "{out}");
    for needle in [
        "2 rows, t = 0.0 … 0.25 s",
        "FirstOrder.u (input Real): linear",
        "FirstOrder.k (parameter Real): hold",
    ] {
        assert!(out.contains(needle), "{needle:?} not in:\n{out}");
    }

    // An output column: refused with the file, line and column, as `run --input` refuses it.
    let (code, out, csv) = validate(&fmu, "time,y\n0,1\n");
    assert_eq!(code, Some(1), "{out}");
    let want = format!(
        "{}:1:6: column \"y\": FirstOrder.y is neither an input nor a tunable parameter",
        csv.display()
    );
    assert!(out.contains(&want), "{want:?} not in:\n{out}");

    // In a system: COMPONENT.VAR columns; an input driven by a connection is refused.
    let sys = pair(dir.path(), "1/100");
    let (code, out, _) = validate(&sys, "time,A.u,B.u\n0,1,2\n");
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("column \"B.u\": B.u is driven by the connection A.y -> B.u"),
        "{out}"
    );
    let (code, out, _) = validate(&sys, "time,A.u\n0,1\n");
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("A.u (input Real): linear"), "{out}");
}
