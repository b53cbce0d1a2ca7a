//! The MuJoCo oracle: the FMU (through its C functions) against MuJoCo's own stepping in
//! Python (PyPI `mujoco==3.17.0`, `tests/python/plant3d_oracle.py`) on the same compiled model
//! (written as MJB, so both load the identical mjModel), from the same initial state, under
//! the same 2 s motor command sequence with the PD closed in Python before every mj_step the
//! same way: qpos and qvel agree bit for bit at every millisecond.
//!
//! The command sequence is deterministic and rich (`common::rich_command`): standing with an
//! abduction wiggle, a crouch, a full-torque push into a flight phase, a tuck, a landing.
//!
//! Python is `$A1_PYTHON`, else the workspace's `target/venv` (made by `cargo xtask venv`).
//! Without either the test is skipped with a message, except under `CI`, where it fails.

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::{rich_command, Fmu};
use fmi2::abi::fmi2OK;
use fmu_plant_3d::motors::{JOINT_NAMES, LEG_NAMES, MENAGERIE_JOINT_NAMES, MOTOR_NAMES};
use fmu_plant_3d::{menagerie_a1_xml, InitialPose3d, Integrator, Plant3d, Plant3dConfig};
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

/// The FMU's qpos and qvel, assembled from its outputs (no noise: exact).
fn state(f: &Fmu) -> (Vec<f64>, Vec<f64>) {
    let mut qpos: Vec<f64> = [
        "base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz",
    ]
    .iter()
    .map(|n| f.get(n))
    .collect();
    let mut qvel: Vec<f64> = [
        "base_vx",
        "base_vy",
        "base_vz",
        "imu_roll_rate",
        "imu_pitch_rate",
        "imu_yaw_rate",
    ]
    .iter()
    .map(|n| f.get(n))
    .collect();
    for m in MOTOR_NAMES {
        qpos.push(f.get(&format!("q_{m}")));
        qvel.push(f.get(&format!("dq_{m}")));
    }
    (qpos, qvel)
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
    // The scene the FMU compiles for these parameters, as MJB.
    let plant = Plant3d::new(
        Plant3dConfig {
            initial: InitialPose3d {
                foot_clearance_m: clearance,
                ..InitialPose3d::default()
            },
            integrator,
            ..Plant3dConfig::default()
        },
        menagerie_a1_xml(),
    )
    .expect("plant");
    let mjb = dir.path().join("scene.mjb");
    plant.model().save_to_file(&mjb).expect("mj_saveModel");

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
        airborne |= t > 0.8
            && ["FR", "FL", "RR", "RL"]
                .iter()
                .all(|l| f.get(&format!("contact_{l}")) == 0.0);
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

    let input = dir.path().join("input.json");
    let spec = json!({
        "qpos0": qpos0,
        "substeps": 2,
        "joints": MENAGERIE_JOINT_NAMES,
        "commands": commands,
    });
    std::fs::write(&input, serde_json::to_vec(&spec).expect("json")).expect("write");
    let script =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/python/plant3d_oracle.py");
    let out = Command::new(&python)
        .arg(&script)
        .arg(&mjb)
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
    let (qpos, qvel) = (rows("qpos"), rows("qvel"));
    assert_eq!(qpos.len(), steps);
    for k in 0..steps {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&ours[k].0),
            bits(&qpos[k]),
            "qpos at t = {} s",
            (k + 1) as f64 * H
        );
        assert_eq!(
            bits(&ours[k].1),
            bits(&qvel[k]),
            "qvel at t = {} s",
            (k + 1) as f64 * H
        );
    }
    eprintln!(
        "{}: bit-identical to MuJoCo {} over {steps} ms; trunk apex {top:.3} m",
        integrator.name(),
        theirs["mujoco"]
    );
}
