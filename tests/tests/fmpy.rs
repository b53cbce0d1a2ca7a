//! Third-party validation: every packaged FMU passes `fmpy validate`, simulates under
//! `fmpy.simulate_fmu` with default inputs, and our importer reproduces FMPy's outputs bit for
//! bit when it makes the same calls (same communication points, same step sizes). A1Bridge
//! needs a robot at the other end of its link, so it is validated only; its run is in
//! `tests/tests/bridge.rs`.

use std::process::Command;

use fmi_master::Fmu;
use model_description::{Causality, VarType};
use serde_json::Value;
use tests::{model_description, packaged_fmus, python, workspace_root};

struct FmpyRun {
    time: Vec<f64>,
    do_steps: Vec<(f64, f64)>,
    outputs: Vec<(String, Vec<f64>)>,
}

fn run_fmpy(fmu: &std::path::Path, stop: f64, interval: f64) -> FmpyRun {
    let script = workspace_root().join("tests/python/fmpy_check.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(fmu)
        .arg(format!("{stop:?}"))
        .arg(format!("{interval:?}"))
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    assert!(
        out.status.success(),
        "{}: FMPy failed: {}\n{}",
        fmu.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let json: Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{}: FMPy output is not JSON: {e}", fmu.display()));
    let problems = json["problems"].as_array().cloned().unwrap_or_default();
    assert!(
        problems.is_empty(),
        "{}: fmpy validate: {problems:?}",
        fmu.display()
    );
    let floats = |v: &Value| -> Vec<f64> {
        v.as_array()
            .unwrap_or_else(|| panic!("{}: not an array: {v}", fmu.display()))
            .iter()
            .map(|x| match x {
                Value::Bool(b) => f64::from(u8::from(*b)),
                other => other.as_f64().unwrap_or(f64::NAN),
            })
            .collect()
    };
    let time = floats(&json["time"]);
    let outputs = json["outputs"]
        .as_object()
        .unwrap_or_else(|| panic!("{}: no outputs in FMPy's result", fmu.display()))
        .iter()
        .filter(|(_, v)| {
            v.as_array()
                .is_some_and(|a| a.iter().all(|x| !x.is_string()))
        })
        .map(|(k, v)| (k.clone(), floats(v)))
        .collect();
    let do_steps = json["do_steps"]
        .as_array()
        .unwrap_or_else(|| panic!("{}: FMPy's doStep calls were not captured", fmu.display()))
        .iter()
        .map(|c| {
            let pair = floats(c);
            assert_eq!(pair.len(), 2, "{}: bad doStep record {c}", fmu.display());
            (pair[0], pair[1])
        })
        .collect();
    FmpyRun {
        time,
        do_steps,
        outputs,
    }
}

fn fmpy_validate_only(fmu: &std::path::Path) {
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
fn fmpy_validates_and_simulates_every_fmu_and_our_importer_agrees() {
    for path in packaged_fmus() {
        let md = model_description(&path);
        if md.model_name == "A1Bridge" {
            // It needs a robot on the other end of its link: validated only (its run over
            // loopback is tests/tests/bridge.rs).
            fmpy_validate_only(&path);
            continue;
        }
        let de = md.default_experiment.clone().unwrap_or_default();
        let stop = de.stop_time.unwrap_or(1.0);
        let interval = de.step_size.unwrap_or(1e-3);
        let fmpy = run_fmpy(&path, stop, interval);

        // The same calls through our importer: exactly the fmi2DoStep arguments FMPy used.
        let fmu = Fmu::open(&path).unwrap_or_else(|e| panic!("{e}"));
        let mut inst = fmu
            .instantiate("ours", false, false)
            .unwrap_or_else(|e| panic!("{e}"));
        inst.setup_experiment(None, 0.0, Some(stop))
            .unwrap_or_else(|e| panic!("{e}"));
        inst.enter_initialization_mode()
            .unwrap_or_else(|e| panic!("{e}"));
        inst.exit_initialization_mode()
            .unwrap_or_else(|e| panic!("{e}"));
        let outputs: Vec<_> = md
            .model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output && v.var_type != VarType::String)
            .collect();
        let sample = |inst: &fmi_master::Instance| -> Vec<f64> {
            outputs
                .iter()
                .map(|v| {
                    let vr = [v.value_reference];
                    match v.var_type {
                        VarType::Real => {
                            let mut x = [0.0];
                            inst.get_real(&vr, &mut x).map(|_| x[0])
                        }
                        VarType::Integer | VarType::Enumeration => {
                            let mut x = [0];
                            inst.get_integer(&vr, &mut x).map(|_| f64::from(x[0]))
                        }
                        _ => {
                            let mut x = [false];
                            inst.get_boolean(&vr, &mut x)
                                .map(|_| f64::from(u8::from(x[0])))
                        }
                    }
                    .unwrap_or_else(|e| panic!("{e}"))
                })
                .collect()
        };
        let mut rows = vec![sample(&inst)];
        let mut terminated = false;
        for &(t, h) in &fmpy.do_steps {
            match inst.do_step(t, h, true) {
                Ok(()) => {}
                // An FMU that ends the simulation itself (Stair): FMPy samples once more at
                // fmi2LastSuccessfulTime and stops.
                Err(e) if e.status() == Some(fmi_master::Status::Discard) => {
                    let ended = inst
                        .get_boolean_status(fmi_master::StatusKind::Terminated)
                        .unwrap_or_else(|e| panic!("{e}"));
                    assert!(
                        ended,
                        "{}: fmi2Discard without fmi2Terminated: {e}",
                        path.display()
                    );
                    terminated = true;
                }
                Err(e) => panic!("{e}"),
            }
            rows.push(sample(&inst));
            if terminated {
                break;
            }
        }
        let time = &fmpy.time;
        assert_eq!(
            rows.len(),
            time.len(),
            "{}: FMPy recorded {} rows for {} steps",
            path.display(),
            time.len(),
            fmpy.do_steps.len()
        );
        assert!(
            terminated || fmpy.time.len() as f64 >= stop / interval,
            "{}: FMPy stopped early at {:?}",
            path.display(),
            fmpy.time.last()
        );
        for (i, v) in outputs.iter().enumerate() {
            // Wall-clock measurements (e.g. the MPC's solve time) differ between any two runs;
            // the FMUs mark them "not deterministic" in their description.
            if v.description
                .as_deref()
                .is_some_and(|d| d.contains("not deterministic"))
            {
                continue;
            }
            let (_, theirs) = fmpy
                .outputs
                .iter()
                .find(|(name, _)| *name == v.name)
                .unwrap_or_else(|| panic!("{}: FMPy did not record {}", path.display(), v.name));
            for (row, (ours, theirs)) in rows.iter().zip(theirs).enumerate() {
                // Same binary, same calls, same inputs: identical bits, not just close.
                assert_eq!(
                    ours[i].to_bits(),
                    theirs.to_bits(),
                    "{}: {} at t={}: ours {} vs FMPy {}",
                    path.display(),
                    v.name,
                    time[row],
                    ours[i],
                    theirs
                );
            }
        }
    }
}
