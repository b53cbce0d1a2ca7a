//! Conformance FMUs under our master against FMPy's `simulate_fmu` at the same step (issue
//! 12): each FMU is run as `orchestrator run X.fmu --step H` does (a system of one, through
//! [`fmi_master::load_fmu`]), and its results.csv is compared with FMPy's result.
//!
//! Values are compared bit for bit. Times are compared to 4 ulp: FMPy's communication
//! points are `start + n·h` in binary64 (0.6000000000000001 for n = 3, h = 0.2), ours the
//! binary64 nearest the exact `n·h` (0.6); the FMUs here do not depend on that last bit.
//! FMPy records the final sample twice after an FMU terminates (once after the last step,
//! once more at fmi2LastSuccessfulTime with `force=True`); that repeat is dropped.
//! Strings are compared as text: ours come from strings.csv (results.csv holds numbers only).
//! Every FMU written for this set also passes `fmpy validate`.

use std::path::Path;
use std::process::Command;

use fmi_master::{execute, load_fmu, read_csv, Origin, Overrides, Rational, RunOptions, VarRef};
use serde_json::Value;
use tests::{fmu, python, workspace_root};

/// FMPy's rows: names (with `time` first) and values as JSON.
fn fmpy(fmu: &Path, step: &str, stop: &str) -> (Vec<String>, Vec<Vec<Value>>) {
    fmpy_with(fmu, step, stop, &[])
}

/// [`fmpy`] with start values (`NAME=VALUE`, FMPy's `start_values`).
fn fmpy_with(
    fmu: &Path,
    step: &str,
    stop: &str,
    sets: &[(&str, &str)],
) -> (Vec<String>, Vec<Vec<Value>>) {
    let script = workspace_root().join("tests/python/conformance.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(fmu)
        .arg(step)
        .arg(stop)
        .args(sets.iter().map(|(n, v)| format!("{n}={v}")))
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    assert!(
        out.status.success(),
        "{}: FMPy failed: {}\n{}",
        fmu.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).expect("FMPy's output is JSON");
    let names = json["names"]
        .as_array()
        .expect("names")
        .iter()
        .map(|n| n.as_str().expect("a name").to_string())
        .collect();
    let rows = json["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .map(|r| r.as_array().expect("a row").clone())
        .collect();
    (names, rows)
}

/// Our run of `fmu` at `step` until `stop`; returns the outcome, the CSV header and the
/// rows.
fn ours(
    fmu: &Path,
    step: &str,
    stop: &str,
    out: &Path,
) -> (fmi_master::Outcome, Vec<String>, Vec<Vec<String>>) {
    ours_with(fmu, step, stop, out, &[])
}

/// [`ours`] with `--set NAME=VALUE` for each of `sets`.
fn ours_with(
    fmu: &Path,
    step: &str,
    stop: &str,
    out: &Path,
    sets: &[(&str, &str)],
) -> (fmi_master::Outcome, Vec<String>, Vec<Vec<String>>) {
    let overrides = Overrides {
        stop_time: Some(Rational::parse(stop).expect("stop")),
        set: sets
            .iter()
            .map(|(n, v)| {
                (
                    VarRef {
                        component: String::new(),
                        variable: n.to_string(),
                    },
                    v.to_string(),
                )
            })
            .collect(),
        ..Overrides::default()
    };
    let step = (
        Rational::parse(step).expect("step"),
        Origin::CommandLine(format!("--step {step}")),
    );
    let loaded = load_fmu(fmu, &overrides, Some(step)).unwrap_or_else(|e| panic!("{e}"));
    let outcome = execute(
        &loaded,
        &RunOptions {
            output: out.to_path_buf(),
            real_time: None,
            fmu_logging: false,
        },
        &mut |_, _| {},
    )
    .unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    let (header, rows) = read_csv(&out.join("results.csv")).expect("results.csv");
    (outcome, header, rows)
}

/// Our strings.csv beside results.csv in `out` (header and rows), empty if there is none.
fn strings(out: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let path = out.join("strings.csv");
    if path.exists() {
        read_csv(&path).expect("strings.csv")
    } else {
        (Vec::new(), Vec::new())
    }
}

/// Compares our rows with FMPy's, column by FMPy's column name (`Component.name` on our side).
fn compare(component: &str, ours: (&[String], &[Vec<String>]), fmpy: (&[String], &[Vec<Value>])) {
    compare_all(component, ours, (&[], &[]), fmpy);
}

/// [`compare`] with our String columns (strings.csv, same rows as results.csv): FMPy's
/// String values are compared with them as text.
fn compare_all(
    component: &str,
    ours: (&[String], &[Vec<String>]),
    ours_strings: (&[String], &[Vec<String>]),
    fmpy: (&[String], &[Vec<Value>]),
) {
    let (header, rows) = ours;
    let (names, mut expected) = (fmpy.0, fmpy.1.to_vec());
    if expected.len() >= 2 && expected[expected.len() - 1] == expected[expected.len() - 2] {
        expected.pop();
    }
    assert_eq!(
        rows.len(),
        expected.len(),
        "{component}: {} rows, FMPy {}",
        rows.len(),
        expected.len()
    );
    for (j, name) in names.iter().enumerate() {
        let col = if name == "time" {
            "time".to_string()
        } else {
            format!("{component}.{name}")
        };
        if expected.first().is_some_and(|r| r[j].is_string()) {
            let (sheader, srows) = ours_strings;
            let k = sheader
                .iter()
                .position(|h| *h == col)
                .unwrap_or_else(|| panic!("{component}: no column {col} in {sheader:?}"));
            assert_eq!(srows.len(), expected.len(), "{component}: strings.csv rows");
            for (i, (mine, theirs)) in srows.iter().zip(&expected).enumerate() {
                assert_eq!(
                    Some(mine[k].as_str()),
                    theirs[j].as_str(),
                    "{component}: row {i}, {col}"
                );
            }
            continue;
        }
        let k = header
            .iter()
            .position(|h| *h == col)
            .unwrap_or_else(|| panic!("{component}: no column {col} in {header:?}"));
        for (i, (mine, theirs)) in rows.iter().zip(&expected).enumerate() {
            let a: f64 = mine[k].parse().unwrap_or(f64::NAN);
            let b = theirs[j].as_f64().unwrap_or(f64::NAN);
            let ok = if name == "time" {
                (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0)
            } else {
                a.to_bits() == b.to_bits()
            };
            assert!(ok, "{component}: row {i}, {col}: ours {a:?}, FMPy {b:?}");
        }
    }
}

#[test]
fn stair_ends_itself_at_9_s_with_counter_10_as_under_fmpy() {
    let stair = fmu("Stair");
    let dir = tempfile::tempdir().expect("temp dir");
    let (outcome, header, rows) = ours(&stair, "0.2", "10", dir.path());
    let (names, expected) = fmpy(&stair, "0.2", "10");
    compare("Stair", (&header, &rows), (&names, &expected));
    // The run completed at the FMU's last successful time, kept its last row, and says why.
    assert_eq!(outcome.simulated_s, 9.0);
    let last = rows.last().expect("rows");
    assert_eq!(last[0], "9.0");
    assert_eq!(last[1], "10");
    let end = outcome.terminated_by.expect("terminated_by");
    assert_eq!(end.component, "Stair");
    assert_eq!(end.at_s, 9.0);
    let record: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("run.json")).expect("run.json"),
    )
    .expect("run.json is JSON");
    assert_eq!(record["outcome"]["status"], "completed");
    assert_eq!(record["outcome"]["terminated_by"]["at_s"], 9.0);
    assert!(record["outcome"]["terminated_by"]["reason"]
        .as_str()
        .is_some_and(|r| r.contains("fmi2Terminated")));
}

#[test]
fn first_order_matches_fmpy_bit_for_bit_at_a_binary_exact_step() {
    // h = 1/64 is exact in binary64 and so is every n·h: both masters make the same calls.
    let lag = fmu("FirstOrder");
    let dir = tempfile::tempdir().expect("temp dir");
    let (_, header, rows) = ours(&lag, "0.015625", "1", dir.path());
    let (sheader, srows) = strings(dir.path());
    let (names, expected) = fmpy(&lag, "0.015625", "1");
    compare_all(
        "FirstOrder",
        (&header, &rows),
        (&sheader, &srows),
        (&names, &expected),
    );
}

#[test]
fn fmpy_reads_our_results_csv_and_strings_go_beside_it() {
    // FirstOrder has a String output (label_echo): FMPy's read_csv converts every field to a
    // number, so Strings are written to strings.csv instead.
    let lag = fmu("FirstOrder");
    let dir = tempfile::tempdir().expect("temp dir");
    let (_, header, rows) = ours(&lag, "0.1", "1", dir.path());
    assert!(
        !header.iter().any(|h| h.ends_with("label_echo")),
        "{header:?}"
    );
    let (sheader, srows) = read_csv(&dir.path().join("strings.csv")).expect("strings.csv");
    assert_eq!(sheader, ["time", "FirstOrder.label_echo"]);
    assert_eq!(srows.len(), rows.len());
    assert_eq!(srows[0][1], "first-order lag");
    let record: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("run.json")).expect("run.json"),
    )
    .expect("JSON");
    assert_eq!(record["string_results"], "strings.csv");

    let check = "import sys, fmpy.util as u\n\
                 r = u.read_csv(sys.argv[1])\n\
                 print(len(r), ','.join(r.dtype.names))\n";
    let o = Command::new(python())
        .arg("-c")
        .arg(check)
        .arg(dir.path().join("results.csv"))
        .output()
        .expect("python runs");
    assert!(
        o.status.success(),
        "fmpy.util.read_csv refused results.csv: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.starts_with(&format!("{} time,FirstOrder.x,", rows.len())),
        "{out}"
    );
}

/// `fmpy validate` on a packaged FMU: no problems (every unit declared, structure consistent).
fn fmpy_validates(fmu: &Path) {
    let out = Command::new(python())
        .args([
            "-c",
            "import sys; from fmpy.validation import validate_fmu; p = validate_fmu(sys.argv[1]); print(p); sys.exit(1 if p else 0)",
        ])
        .arg(fmu)
        .output()
        .unwrap_or_else(|e| panic!("cannot run python: {e}"));
    assert!(
        out.status.success(),
        "{}: fmpy validate: {}{}",
        fmu.display(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn feedthrough_of_every_type_matches_fmpy_with_defaults_and_with_every_value_set() {
    let ft = fmu("Feedthrough");
    fmpy_validates(&ft);

    let dir = tempfile::tempdir().expect("temp dir");
    let (_, header, rows) = ours(&ft, "0.5", "2", dir.path());
    let (sheader, srows) = strings(dir.path());
    let (names, expected) = fmpy(&ft, "0.5", "2");
    assert_eq!(
        names,
        [
            "time",
            "real_output",
            "integer_output",
            "boolean_output",
            "string_output"
        ]
    );
    compare_all(
        "Feedthrough",
        (&header, &rows),
        (&sheader, &srows),
        (&names, &expected),
    );
    // The start values went through: 0.1 to the last bit, the String with its comma and quotes.
    assert_eq!(rows[0][1], "0.1");
    assert_eq!(rows[0][2], "-3");
    assert_eq!(rows[0][3], "1");
    assert_eq!(srows[0][1], "feed, \"through\"");

    // Every parameter and input set, by both masters, to values that catch a lost bit or
    // character: a subnormal, a sum at the edge of fmi2Integer, a negation, non-ASCII and CSV's
    // special characters.
    let sets = [
        ("real_offset", "0.2"),
        ("integer_offset", "2147483000"),
        ("boolean_invert", "true"),
        ("string_prefix", "<ü> "),
        ("real_input", "4.9e-324"),
        ("integer_input", "647"),
        ("boolean_input", "true"),
        ("string_input", "x,\"y\""),
    ];
    let dir = tempfile::tempdir().expect("temp dir");
    let (_, header, rows) = ours_with(&ft, "0.5", "2", dir.path(), &sets);
    let (sheader, srows) = strings(dir.path());
    let (names, expected) = fmpy_with(&ft, "0.5", "2", &sets);
    compare_all(
        "Feedthrough",
        (&header, &rows),
        (&sheader, &srows),
        (&names, &expected),
    );
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[4][1].parse::<f64>().ok(), Some(0.2 + 4.9e-324));
    assert_eq!(rows[4][2], "2147483647");
    assert_eq!(rows[4][3], "0");
    assert_eq!(srows[4][1], "<ü> x,\"y\"");
}

#[test]
fn resource_reads_its_file_through_fmu_resource_location_as_under_fmpy() {
    let res = fmu("Resource");
    fmpy_validates(&res);
    let dir = tempfile::tempdir().expect("temp dir");
    let (_, header, rows) = ours(&res, "0.25", "1", dir.path());
    let (names, expected) = fmpy(&res, "0.25", "1");
    compare("Resource", (&header, &rows), (&names, &expected));
    // The number in resources/value.txt, correctly rounded: e.
    assert_eq!(rows.len(), 5);
    assert!(rows
        .iter()
        .all(|r| r[1].parse::<f64>().ok() == Some(std::f64::consts::E)));
}

#[test]
fn resource_without_its_file_refuses_to_instantiate_naming_it_under_both_masters() {
    use std::io::{Read, Write};
    // The same FMU with resources/ left out.
    let res = fmu("Resource");
    let dir = tempfile::tempdir().expect("temp dir");
    let stripped = dir.path().join("Resource.fmu");
    {
        let mut src = zip::ZipArchive::new(std::fs::File::open(&res).expect("open")).expect("zip");
        let mut dst = zip::ZipWriter::new(std::fs::File::create(&stripped).expect("create"));
        for i in 0..src.len() {
            let mut entry = src.by_index(i).expect("entry");
            let name = entry.name().expect("entry name").to_string();
            if name.starts_with("resources/") {
                continue;
            }
            let mut data = Vec::new();
            entry.read_to_end(&mut data).expect("read");
            dst.start_file(name.as_str(), zip::write::SimpleFileOptions::default())
                .expect("start");
            dst.write_all(&data).expect("write");
        }
        dst.finish().expect("finish");
    }

    let overrides = Overrides::default();
    let loaded = load_fmu(&stripped, &overrides, None).unwrap_or_else(|e| panic!("{e}"));
    let out = dir.path().join("out");
    let err = execute(
        &loaded,
        &RunOptions {
            output: out.clone(),
            real_time: None,
            fmu_logging: false,
        },
        &mut |_, _| {},
    )
    .expect_err("the run must fail")
    .to_string();
    assert!(
        err.contains("fmi2Instantiate") && err.contains("resources/value.txt"),
        "{err}"
    );
    assert!(!out.join("results.csv").exists());

    let o = Command::new(python())
        .arg(workspace_root().join("tests/python/conformance.py"))
        .arg(&stripped)
        .args(["0.25", "1"])
        .output()
        .expect("python runs");
    assert!(!o.status.success(), "FMPy ran an FMU without its resource");
    // FMPy prints the FMU's log on stdout and the exception on stderr.
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stdout.contains("resources/value.txt") && stderr.contains("Failed to instantiate"),
        "{stdout}\n{stderr}"
    );
}

#[test]
fn bouncing_ball_bounces_and_rests_as_under_fmpy() {
    let ball = fmu("BouncingBall");
    fmpy_validates(&ball);
    // h = 0.01 is not exact in binary64, so the two masters' communication points differ in
    // the last bits; the FMU's internal 1 ms grid (counted, not summed) is the same for both.
    let dir = tempfile::tempdir().expect("temp dir");
    let (_, header, rows) = ours(&ball, "0.01", "3", dir.path());
    let (names, expected) = fmpy(&ball, "0.01", "3");
    assert_eq!(names, ["time", "h", "v"]);
    compare("BouncingBall", (&header, &rows), (&names, &expected));
    assert_eq!(rows.len(), 301);
    let h: Vec<f64> = rows.iter().map(|r| r[1].parse().expect("h")).collect();
    let v: Vec<f64> = rows.iter().map(|r| r[2].parse().expect("v")).collect();
    // State events: the velocity turns from falling to rising several times, and the ball
    // never goes (visibly) below the floor.
    let bounces = v.windows(2).filter(|w| w[0] < 0.0 && w[1] > 0.0).count();
    assert!(bounces >= 4, "{bounces} bounces");
    assert!(h.iter().all(|&x| x > -0.1), "{h:?}");
    // At rest at the end, as the Reference FMU: h = 0, v = 0 (g switched off).
    assert_eq!((h[300], v[300]), (0.0, 0.0));
}
