//! `orchestrator run X.fmu --input input.csv` against FMPy 0.3's `simulate_fmu(input=...)`
//! with the same file read by FMPy's own reader, on the test FMUs at a step of 1/8 s (exact
//! in binary, so both masters make the same fmi2DoStep calls).
//!
//! What must agree bit for bit: every row's time, every output without direct feedthrough,
//! and the value of each input applied before each step (linear interpolation of a
//! continuous Real between samples off the grid, the value after a repeated time, holding
//! of Integer and Boolean inputs, the first and last values outside the table).
//! What differs by design: FMPy records a row after a step and before it sets the inputs of
//! that time, so an output with direct feedthrough shows the previous step's input there;
//! ours shows this time's. For a pure feedthrough, our row k is FMPy's row k + 1.

use std::path::Path;
use std::process::Command;

use fmi_master::{execute, load_fmu, read_csv, InputFile, Origin, Overrides, Rational, RunOptions};
use serde_json::Value;
use tests::{fmu, python, workspace_root};

const STEP: &str = "1/8";
const STOP: &str = "3/2";

struct Fmpy {
    time: Vec<f64>,
    outputs: serde_json::Map<String, Value>,
    applied: serde_json::Map<String, Value>,
}

fn bits(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| f64::from_bits(x.as_i64().unwrap_or_else(|| panic!("not bits: {x}")) as u64))
        .collect()
}

fn fmpy(fmu: &Path, csv: &Path) -> Fmpy {
    let script = workspace_root().join("tests/python/fmpy_input.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(fmu)
        .arg(csv)
        .arg("1.5")
        .arg("0.125")
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    assert!(
        out.status.success(),
        "FMPy failed: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout).expect("FMPy's JSON");
    Fmpy {
        time: bits(&json["time"]),
        outputs: json["outputs"].as_object().expect("outputs").clone(),
        applied: json["applied"].as_object().expect("applied").clone(),
    }
}

/// Our run with `--input csv`: the CSV header and the columns as f64 by name.
fn ours(fmu: &Path, csv: &Path, out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let overrides = Overrides {
        stop_time: Some(Rational::parse(STOP).expect("stop")),
        ..Overrides::default()
    };
    let step = (
        Rational::parse(STEP).expect("step"),
        Origin::CommandLine(format!("--step {STEP}")),
    );
    let mut loaded = load_fmu(fmu, &overrides, Some(step)).unwrap_or_else(|e| panic!("{e}"));
    loaded.inputs = Some(InputFile::load(csv).unwrap_or_else(|e| panic!("{e}")));
    execute(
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
    let columns = (0..header.len())
        .map(|j| {
            rows.iter()
                .map(|r| {
                    r[j].parse::<f64>()
                        .unwrap_or_else(|e| panic!("{}: {e}", r[j]))
                })
                .collect()
        })
        .collect();
    (header, columns)
}

fn column<'a>(header: &[String], columns: &'a [Vec<f64>], name: &str) -> &'a [f64] {
    let j = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    &columns[j]
}

fn same_bits(what: &str, a: &[f64], b: &[f64]) {
    assert_eq!(
        a.len(),
        b.len(),
        "{what}: {} rows against {}",
        a.len(),
        b.len()
    );
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(
            x.to_bits(),
            y.to_bits(),
            "{what}, row {k}: {x:?} against {y:?}"
        );
    }
}

/// FirstOrder's rows: the same times, and the same state `x` and step count (its outputs
/// without direct feedthrough), bit for bit.
fn same_time_and_state(header: &[String], cols: &[Vec<f64>], reference: &Fmpy) {
    same_bits("time", column(header, cols, "time"), &reference.time);
    for name in ["x", "steps"] {
        same_bits(
            name,
            column(header, cols, &format!("FirstOrder.{name}")),
            &bits(&reference.outputs[name]),
        );
    }
}

#[test]
fn first_order_input_file_matches_fmpy_bit_for_bit() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Samples off the 1/8 s grid (interpolated), a step at 0.5 (on the grid, so FMPy does
    // not shorten a step to reach it), and a last value held after 1.1 s.
    let csv = dir.path().join("input.csv");
    std::fs::write(&csv, "time,u\n0,0\n0.3,1\n0.5,1\n0.5,-2\n1.1,0.7\n").expect("csv");
    let fmu = fmu("FirstOrder");
    let reference = fmpy(&fmu, &csv);
    let (header, cols) = ours(&fmu, &csv, &dir.path().join("out"));

    // The outputs without direct feedthrough (y and at_rest depend on u: see below).
    same_time_and_state(&header, &cols, &reference);
    // The inputs themselves: y = x + d·u with d = 0.5, so our y gives back the u we set at
    // each row's time, which must be the value FMPy sets before stepping from there.
    let u = bits(&reference.applied["u"]);
    let x = column(&header, &cols, "FirstOrder.x");
    let y = column(&header, &cols, "FirstOrder.y");
    for k in 0..u.len() {
        assert_eq!(
            y[k].to_bits(),
            (x[k] + 0.5 * u[k]).to_bits(),
            "our y, row {k}"
        );
    }
    // FMPy's y at row k > 0 carries the input of row k - 1 (read before the new input).
    let fy = bits(&reference.outputs["y"]);
    for k in 1..u.len() {
        assert_eq!(
            fy[k].to_bits(),
            (x[k] + 0.5 * u[k - 1]).to_bits(),
            "FMPy's y, row {k}"
        );
    }
    // Not a flat signal: the interpolated values, the step and the hold all show up.
    // Row 2 is t = 0.25, between the samples at 0 (u = 0) and 0.3 (u = 1).
    let w0: f64 = (0.3 - 0.25) / (0.3 - 0.0);
    assert_eq!(u[2].to_bits(), (w0 * 0.0 + (1.0 - w0) * 1.0).to_bits());
    assert!(u.contains(&-2.0) && u.last() == Some(&0.7), "{u:?}");
}

#[test]
fn a_tunable_parameter_column_is_held_and_matches_fmpy_bit_for_bit() {
    let dir = tempfile::tempdir().expect("tempdir");
    // FirstOrder's gain k is a tunable parameter: FMPy's Input sets it like a discrete
    // input (held, not interpolated). Its changes are on the 1/8 s grid (FMPy shortens a
    // step to reach an input event off it); between the samples at 0.25 and 0.75 the grid
    // points must see 1.5 held, not a ramp to 2.
    let csv = dir.path().join("input.csv");
    std::fs::write(&csv, "time,u,k\n0,1,1\n0.25,1,1.5\n0.75,1,2\n1,1,0.25\n").expect("csv");
    let fmu = fmu("FirstOrder");
    let reference = fmpy(&fmu, &csv);
    let (header, cols) = ours(&fmu, &csv, &dir.path().join("out"));
    same_time_and_state(&header, &cols, &reference);
    // What FMPy applied: held values, never a ramp between samples.
    let k = bits(&reference.applied["k"]);
    let time = column(&header, &cols, "time");
    for (t, k) in time.iter().zip(&k) {
        let want = match *t {
            t if t < 0.25 => 1.0,
            t if t < 0.75 => 1.5,
            t if t < 1.0 => 2.0,
            _ => 0.25,
        };
        assert_eq!(*k, want, "k at t = {t}");
    }
    // The column had its effect: without it (k = 1 throughout) x differs.
    let plain = dir.path().join("plain.csv");
    std::fs::write(&plain, "time,u\n0,1\n1,1\n").expect("csv");
    let (h2, c2) = ours(&fmu, &plain, &dir.path().join("out_plain"));
    let (x, x_plain) = (
        column(&header, &cols, "FirstOrder.x"),
        column(&h2, &c2, "FirstOrder.x"),
    );
    assert!(
        x.iter().zip(x_plain).any(|(a, b)| a != b),
        "the gain column changed nothing"
    );
}

#[test]
fn feedthrough_inputs_of_every_numeric_type_match_fmpy_one_row_apart() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Integer and Boolean columns change on the grid; the Real column between it.
    let csv = dir.path().join("input.csv");
    std::fs::write(
        &csv,
        "time,real_input,integer_input,boolean_input\n\
         0,1.5,4,0\n\
         0.2,2.5,4,0\n\
         0.625,-1,7,1\n\
         1,-1,-2,1\n\
         1.25,3,-2,0\n",
    )
    .expect("csv");
    let fmu = fmu("Feedthrough");
    let reference = fmpy(&fmu, &csv);
    let (header, cols) = ours(&fmu, &csv, &dir.path().join("out"));
    same_bits("time", column(&header, &cols, "time"), &reference.time);
    for name in ["real_output", "integer_output", "boolean_output"] {
        let ours = column(&header, &cols, &format!("Feedthrough.{name}"));
        let theirs = bits(&reference.outputs[name]);
        let n = ours.len();
        same_bits(
            &format!("{name} (ours k, FMPy's k + 1)"),
            &ours[..n - 1],
            &theirs[1..],
        );
        let distinct: std::collections::BTreeSet<u64> = ours.iter().map(|x| x.to_bits()).collect();
        assert!(distinct.len() >= 2, "{name} never changes: {ours:?}");
    }
}

#[test]
fn an_input_file_that_does_not_fit_is_refused_naming_line_and_column() {
    let dir = tempfile::tempdir().expect("tempdir");
    let fmu = fmu("Feedthrough");
    let overrides = Overrides::default();
    let cases = [
        (
            "time,real_input\n0,1\n0.5,abc\n",
            ":3:5: column \"real_input\": \"abc\" is not a number",
        ),
        (
            "time,integer_input\n0,1\n0.5,1.5\n",
            ":3:5: column \"integer_input\": 1.5 is not an Integer",
        ),
        (
            "time,boolean_input\n0,2\n",
            ":2:3: column \"boolean_input\": 2 is not a Boolean",
        ),
        (
            "time,string_input\n0,1\n",
            ":1:6: column \"string_input\": Feedthrough.string_input is a String",
        ),
        (
            "time,real_output\n0,1\n",
            ":1:6: column \"real_output\": Feedthrough.real_output is neither an input nor a \
             tunable parameter (causality \"output\"",
        ),
        (
            "time,nope\n0,1\n",
            ":1:6: column \"nope\": Feedthrough has no variable \"nope\"",
        ),
    ];
    for (k, (text, expected)) in cases.iter().enumerate() {
        let csv = dir.path().join(format!("in{k}.csv"));
        std::fs::write(&csv, text).expect("csv");
        let mut loaded = load_fmu(&fmu, &overrides, None).expect("load");
        let error = match InputFile::load(&csv) {
            Err(e) => e.to_string(),
            Ok(file) => {
                loaded.inputs = Some(file);
                let options = RunOptions {
                    output: dir.path().join(format!("out{k}")),
                    real_time: None,
                    fmu_logging: false,
                };
                execute(&loaded, &options, &mut |_, _| {})
                    .err()
                    .unwrap_or_else(|| panic!("{text:?} was accepted"))
                    .to_string()
            }
        };
        let want = format!("{}{expected}", csv.display());
        assert!(
            error.starts_with(&want),
            "{text:?}:\n got  {error}\n want {want}…"
        );
    }
}
