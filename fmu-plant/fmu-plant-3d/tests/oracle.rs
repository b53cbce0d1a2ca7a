//! The MuJoCo oracle: the FMU (through its C functions) against MuJoCo's own stepping in
//! Python (PyPI `mujoco==3.17.0`, `tests/python/plant3d_oracle.py`) on the same compiled model
//! (written as MJB, so both load the identical mjModel), from the same initial state, under
//! the same motor commands held over each communication step, with the PD closed in Python
//! before every mj_step the same way: qpos and qvel agree bit for bit at every millisecond.
//!
//! Two command sequences:
//!
//! - Case I's: the first 2.5 s of `scenarios/3d/case1.toml` as the master ran it (the
//!   committed log `tests/golden/plant3d_case1_commands.*`, checked against a fresh run by
//!   `tests/tests/plant3d_case1_log.rs`): standing, the start jump, its landing and two
//!   periodic jumps, on Case I's stones, through the FMU's planar inputs (A1Bridge's mapping,
//!   which the Python side does from the joint names on its own). The FMU's state after every
//!   step is also held to the master's run (hashes in the log), so the replay is that run.
//! - a synthetic one (`common::rich_command`) through the 60 per-motor inputs, which Case I
//!   does not use: an abduction wiggle (Case I holds abduction at 0), a crouch, a full-torque
//!   push into a flight phase, a tuck, a landing; under implicitfast, RK4 and Euler (Case I
//!   runs implicitfast only).
//!
//! Python is `$A1_PYTHON`, else the workspace's `target/venv` (made by `cargo xtask venv`).
//! Without either, the Python half is skipped with a message, except under `CI`, where it
//! fails.

mod common;
#[path = "../../../tests/tests/plant3d_replay/mod.rs"]
mod replay;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{rich_command, Fmu};
use fmi2::abi::fmi2OK;
use fmu_plant_3d::motors::{JOINT_NAMES, LEG_NAMES, MENAGERIE_JOINT_NAMES, MOTOR_NAMES};
use fmu_plant_3d::{
    menagerie_a1_xml, InitialPose3d, Integrator, Plant3d, Plant3dConfig, Stone, MAX_STONES,
};
use serde_json::{json, Value};

const H: f64 = 1e-3;
const STEPS: usize = 2000;

fn python() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("A1_PYTHON") {
        return Some(PathBuf::from(p));
    }
    let venv = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/venv/bin/python");
    if venv.exists() {
        return Some(venv);
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "the MuJoCo oracle needs Python with mujoco==3.17.0: set A1_PYTHON (CI must run it)"
    );
    None
}

fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The FMU's qpos and qvel, assembled from its outputs (no noise: exact).
fn state(f: &Fmu) -> (Vec<f64>, Vec<f64>) {
    let names = replay::state_outputs();
    let all: Vec<f64> = names.iter().map(|n| f.get(n)).collect();
    let (qpos, qvel) = all.split_at(replay::QPOS_LEN);
    (qpos.to_vec(), qvel.to_vec())
}

/// The compiled scene the FMU builds for `config`, as MJB in `dir`.
fn mjb(config: Plant3dConfig, dir: &Path) -> (Plant3d, PathBuf) {
    let plant = Plant3d::new(config, menagerie_a1_xml()).expect("plant");
    let path = dir.join("scene.mjb");
    plant.model().save_to_file(&path).expect("mj_saveModel");
    (plant, path)
}

/// Runs `tests/python/plant3d_oracle.py` on `mjb` and `spec`; its qpos and qvel per step.
fn mujoco_in_python(python: &Path, mjb: &Path, spec: &Value) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let input = mjb.with_file_name("input.json");
    std::fs::write(&input, serde_json::to_vec(spec).expect("json")).expect("write");
    let script = workspace_root().join("tests/python/plant3d_oracle.py");
    let out = Command::new(python)
        .arg(&script)
        .arg(mjb)
        .arg(&input)
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", python.display()));
    assert!(
        out.status.success(),
        "{}: {}",
        script.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let theirs: Value = serde_json::from_slice(&out.stdout).expect("oracle JSON");
    assert_eq!(theirs["mujoco"], fmu_plant_3d::mujoco_version());
    let rows = |key: &str| -> Vec<Vec<f64>> {
        theirs[key]
            .as_array()
            .unwrap_or_else(|| panic!("no {key}"))
            .iter()
            .map(|r| {
                r.as_array()
                    .expect("row")
                    .iter()
                    .map(|x| x.as_f64().expect("number"))
                    .collect()
            })
            .collect()
    };
    (rows("qpos"), rows("qvel"))
}

/// Ours and theirs, bit for bit at every step (step `k` ends at `(k + 1) H`).
fn assert_identical(ours: &[(Vec<f64>, Vec<f64>)], qpos: &[Vec<f64>], qvel: &[Vec<f64>]) {
    assert_eq!((qpos.len(), qvel.len()), (ours.len(), ours.len()), "steps");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (k, (p, v)) in ours.iter().enumerate() {
        let t = (k + 1) as f64 * H;
        assert_eq!(bits(p), bits(&qpos[k]), "qpos at t = {t} s");
        assert_eq!(bits(v), bits(&qvel[k]), "qvel at t = {t} s");
    }
}

#[test]
fn the_fmu_steps_exactly_as_mujoco_does_in_python() {
    oracle(Integrator::ImplicitFast, STEPS);
}

/// RK4 goes through `mj_step` (the plant splits every other integrator into `mj_step1` and
/// `mj_step2`); Euler is the other split one. Their first 1.2 s: standing, crouch, push, flight.
#[test]
fn the_other_integrators_step_exactly_as_mujoco_does_too() {
    oracle(Integrator::Rk4, 1200);
    oracle(Integrator::Euler, 1200);
}

fn oracle(integrator: Integrator, steps: usize) {
    let Some(python) = python() else {
        eprintln!("SKIPPED: the MuJoCo oracle needs A1_PYTHON (Python with mujoco==3.17.0)");
        return;
    };
    let dir = tempfile::tempdir().expect("tempdir");
    let clearance = 0.01;
    let (_, mjb) = mjb(
        Plant3dConfig {
            initial: InitialPose3d {
                foot_clearance_m: clearance,
                ..InitialPose3d::default()
            },
            integrator,
            ..Plant3dConfig::default()
        },
        dir.path(),
    );

    let f = Fmu::new("oracle");
    f.set("per_motor_command", 1.0);
    f.set("init_foot_clearance", clearance);
    assert_eq!(f.set_string("integrator", integrator.name()), fmi2OK);
    f.init().unwrap_or_else(|m| panic!("{m}"));
    let (qpos0, _) = state(&f);
    let mut commands = Vec::new();
    let mut ours = Vec::new();
    let (mut airborne, mut top) = (false, f64::NEG_INFINITY);
    for k in 0..steps {
        let t = k as f64 * H;
        let cmd = rich_command(t);
        for (leg, l) in LEG_NAMES.iter().enumerate() {
            for (joint, j) in JOINT_NAMES.iter().enumerate() {
                let c = cmd[3 * leg + joint];
                f.set(&format!("tau_{l}_{j}"), c.tau_n_m);
                f.set(&format!("q_des_{l}_{j}"), c.q_des_rad);
                f.set(&format!("dq_des_{l}_{j}"), c.dq_des_rad_s);
                f.set(&format!("kp_{l}_{j}"), c.kp_n_m_per_rad);
                f.set(&format!("kd_{l}_{j}"), c.kd_n_m_s_per_rad);
            }
        }
        assert_eq!(f.step(t, H), fmi2OK, "t = {t}: {:?}", f.sink.messages());
        commands.push(
            cmd.iter()
                .map(|c| {
                    json!([
                        c.tau_n_m,
                        c.q_des_rad,
                        c.dq_des_rad_s,
                        c.kp_n_m_per_rad,
                        c.kd_n_m_s_per_rad
                    ])
                })
                .collect::<Vec<_>>(),
        );
        airborne |= t > 0.8 && !any_contact(&f);
        top = top.max(f.get("base_z"));
        ours.push(state(&f));
    }
    assert!(
        airborne,
        "the push must lift every foot off the stone (a flight phase)"
    );
    if steps == STEPS {
        assert_eq!(f.get("fallen"), 0.0, "the robot lands and stands");
    }

    let spec = json!({
        "qpos0": qpos0,
        "substeps": 2,
        "joints": MENAGERIE_JOINT_NAMES,
        "commands": commands,
    });
    let (qpos, qvel) = mujoco_in_python(&python, &mjb, &spec);
    assert_identical(&ours, &qpos, &qvel);
    eprintln!(
        "{}: bit-identical to MuJoCo {} over {steps} ms; trunk apex {top:.3} m",
        integrator.name(),
        fmu_plant_3d::mujoco_version()
    );
}

/// Whether any of the four feet touches something.
fn any_contact(f: &Fmu) -> bool {
    LEG_NAMES
        .iter()
        .any(|l| f.get(&format!("contact_{l}")) != 0.0)
}

/// The plant configuration Case I's Plant parameters describe (the rest at the defaults,
/// which are `A1Plant3D.xml`'s). Only the parameters Case I sets are mapped; any other
/// fails here rather than leaving the MJB for Python different from the FMU's scene.
fn case1_config(parameters: &[(String, Value)]) -> Plant3dConfig {
    let number = |name: &str, v: &Value| {
        v.as_f64()
            .unwrap_or_else(|| panic!("Plant.{name} = {v}: not a number"))
    };
    let mut count = None;
    let mut stones = [[f64::NAN; 3]; MAX_STONES];
    let (mut on_first_stone, mut init_x) = (true, 0.0);
    for (name, v) in parameters {
        if let Some(rest) = name.strip_prefix("stone[") {
            let (i, field) = rest
                .split_once("].")
                .unwrap_or_else(|| panic!("Plant.{name}: not a stone field"));
            let i: usize = i.parse().expect("a stone index");
            let k = ["x", "length", "height"]
                .iter()
                .position(|f| *f == field)
                .unwrap_or_else(|| panic!("Plant.{name}: not a stone field"));
            stones[i][k] = number(name, v);
            continue;
        }
        match name.as_str() {
            "stone_count" => count = Some(number(name, v) as usize),
            "init_on_first_stone" => {
                on_first_stone = v
                    .as_bool()
                    .unwrap_or_else(|| panic!("Plant.{name} = {v}: not a Boolean"));
            }
            "init_x" => init_x = number(name, v),
            // The FMU's choice of command inputs, no part of the physics (the log's run sets
            // it to false after the system's true; the FMU below takes both in order).
            "per_motor_command" => {}
            _ => panic!(
                "the Case I log sets Plant.{name}, which this oracle does not map onto \
                 Plant3dConfig: add it to case1_config"
            ),
        }
    }
    let count = count.expect("Case I sets stone_count");
    Plant3dConfig {
        stones: stones[..count]
            .iter()
            .map(|[x, l, h]| {
                assert!(
                    x.is_finite() && l.is_finite() && h.is_finite(),
                    "a stone unset"
                );
                Stone::new(*x, *l, *h)
            })
            .collect(),
        initial: InitialPose3d {
            x_m: (!on_first_stone).then_some(init_x),
            ..InitialPose3d::default()
        },
        ..Plant3dConfig::default()
    }
}

#[test]
fn the_fmu_replays_case1_as_the_master_ran_it_and_as_mujoco_steps_it() {
    assert_eq!(replay::MOTOR_NAMES, MOTOR_NAMES, "the log's motor order");
    let log = replay::Log::read(&workspace_root()).unwrap_or_else(|e| {
        panic!("{e}; make the log with `{}`", replay::REGENERATE);
    });
    let h = replay::step_s();

    // The FMU as the master drove it: Case I's parameters (per_motor_command off, as there),
    // the planar inputs set before each step and held over it.
    let f = Fmu::new("case1");
    for (name, v) in &log.parameters {
        let x = match v {
            Value::Bool(b) => f64::from(u8::from(*b)),
            v => v
                .as_f64()
                .unwrap_or_else(|| panic!("Plant.{name} = {v}: not a number")),
        };
        f.set(name, x);
    }
    f.init().unwrap_or_else(|m| panic!("{m}"));
    assert_eq!(f.get("per_motor_command"), 0.0, "Case I drives the pairs");
    let (qpos0, _) = state(&f);
    let mut ours = Vec::new();
    let (mut flights, mut landings, mut airborne) = (0, 0, false);
    for (k, cmd) in log.commands.iter().enumerate() {
        for (name, x) in replay::COLUMNS.iter().zip(cmd) {
            f.set(name, *x);
        }
        let t = replay::time_s(k);
        assert_eq!(f.step(t, h), fmi2OK, "t = {t}: {:?}", f.sink.messages());
        if k < 200 {
            assert!(
                LEG_NAMES
                    .iter()
                    .all(|l| f.get(&format!("contact_{l}")) != 0.0),
                "Case I stands for its first 0.2 s (t = {t})"
            );
        }
        let contact = any_contact(&f);
        flights += usize::from(!airborne && !contact);
        landings += usize::from(airborne && contact);
        airborne = !contact;
        ours.push(state(&f));
    }
    // The start jump and two periodic ones, each landed (then the log ends in a third
    // periodic flight), and the robot up.
    assert!(
        flights >= 3 && landings >= 3,
        "{flights} flights, {landings} landings"
    );
    assert_eq!(f.get("fallen"), 0.0, "fallen");

    // MuJoCo in Python first, so that a stale log (the hashes below) cannot hide a mismatch.
    let python = python();
    if let Some(python) = &python {
        let dir = tempfile::tempdir().expect("tempdir");
        let (plant, mjb) = mjb(case1_config(&log.parameters), dir.path());
        let substeps = plant.steps_for(h).expect("a step on the MuJoCo grid");
        let spec = json!({
            "qpos0": qpos0,
            "substeps": substeps,
            "planar": {
                "columns": replay::COLUMNS,
                "abduction_kp": f.get("abduction_kp"),
                "abduction_kd": f.get("abduction_kd"),
                "commands": log.commands,
            },
        });
        let (qpos, qvel) = mujoco_in_python(python, &mjb, &spec);
        assert_identical(&ours, &qpos, &qvel);
    } else {
        eprintln!("SKIPPED the Python half: the MuJoCo oracle needs A1_PYTHON (Python with mujoco==3.17.0)");
    }

    // The replay is the master's run, bit for bit at every step.
    let flat: Vec<Vec<f64>> = ours
        .iter()
        .map(|(p, v)| [&p[..], &v[..]].concat())
        .collect();
    let hashes = replay::block_hashes(&flat);
    assert_eq!(hashes.len(), log.state_hashes.len(), "state blocks");
    for (b, (got, master)) in hashes.iter().zip(&log.state_hashes).enumerate() {
        let ms = replay::BLOCK_STEPS;
        assert_eq!(
            got,
            master,
            "the FMU's state in ({}, {}] ms is not the master's Case I run's: the replay does \
             not drive the Plant as the master did, or the log is stale (`{}`)",
            b * ms,
            (b + 1) * ms,
            replay::REGENERATE
        );
    }
    eprintln!(
        "Case I: the FMU is the master's run{} over {} ms ({flights} flights, {landings} \
         landings)",
        match python {
            Some(_) => format!(
                " and bit-identical to MuJoCo {}",
                fmu_plant_3d::mujoco_version()
            ),
            None => String::new(),
        },
        log.commands.len()
    );
}
