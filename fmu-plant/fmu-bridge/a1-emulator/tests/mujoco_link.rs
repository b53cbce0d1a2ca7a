//! The 3D physics behind the wire, end to end over loopback: the `a1-emulator` binary with
//! `--physics mujoco` and the A1Bridge FMU model (its FMI calls, without the C ABI) holding
//! the robot standing for half a second. The bridge decodes every state, the robot stands on
//! its four feet, the quaternion is a level unit one, the abduction PD holds the hips near 0,
//! and the emulator's truth log agrees with the bridge's 3D kinematics and Euler angles.

use std::net::UdpSocket;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use fmi2::export::{InstantiateContext, Model};
use fmi2::vars::{Causality, VarType};
use fmi_master::{Literal, Overrides};
use fmu_bridge::fmu::{A1BridgeFmu, VARIABLES};
use fmu_bridge::kinematics3d::{leg_state, LegJoints};
use fmu_bridge::orientation::{rotation, zyx_rpy};
use model_description::Value;
use nalgebra::Vector3;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("A1Bridge has no {name}"))
        .vr
}

/// The bridge model as fmi2Instantiate leaves it: every settable start value of the XML.
fn bridge() -> A1BridgeFmu {
    let mut b = A1BridgeFmu::instantiate(&InstantiateContext::detached("bridge")).unwrap();
    for v in VARIABLES {
        let Some(start) = v.start else { continue };
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        match (v.var_type, start) {
            (VarType::Real, Value::Real(x)) => b.set_real(v.vr, x).unwrap(),
            (VarType::Integer, Value::Integer(i)) => b.set_integer(v.vr, i).unwrap(),
            (VarType::Boolean, Value::Boolean(x)) => b.set_boolean(v.vr, x).unwrap(),
            (VarType::String, Value::String(s)) => b.set_string(v.vr, s).unwrap(),
            other => panic!("{}: start {other:?}", v.name),
        }
    }
    b
}

/// Kills the emulator if the test fails before it exits on its own.
struct Emulator(Child);

impl Drop for Emulator {
    fn drop(&mut self) {
        if self.0.try_wait().ok().flatten().is_none() {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}

/// The truth log as (header, rows).
fn truth(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let (h, rows) = fmi_master::read_csv(path).unwrap();
    let rows = rows
        .iter()
        .map(|r| r.iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    (h, rows)
}

#[test]
fn the_bridge_holds_the_3d_robot_standing_over_loopback() {
    let scenario = workspace().join("scenarios/case1.toml");
    let dir = tempfile::tempdir().unwrap();
    let truth_path = dir.path().join("truth.csv");
    let port = UdpSocket::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let robot = format!("127.0.0.1:{port}");
    let mut emulator = Emulator(
        Command::new(env!("CARGO_BIN_EXE_a1-emulator"))
            .args(["run", "--physics", "mujoco", "--listen", &robot])
            .arg("--scenario")
            .arg(&scenario)
            .arg("--truth")
            .arg(&truth_path)
            // Generous: a test machine may be busy; standing does not need a tight watchdog.
            .args([
                "--watchdog",
                "0.5",
                "--idle-exit",
                "0.3",
                "--max-time",
                "2.0",
            ])
            .stdin(Stdio::null())
            .spawn()
            .unwrap(),
    );

    // The bridge gets the scenario's course and start, as the orchestrator gives the Plant.
    let loaded = fmi_master::load(&scenario, &Overrides::default(), orchestrator::TASKS).unwrap();
    let mut b = bridge();
    for p in loaded
        .spec
        .parameters
        .iter()
        .filter(|p| p.target.component == "Plant")
    {
        let r = vr(&p.target.variable);
        match &p.value {
            Literal::Float(x) => b.set_real(r, *x).unwrap(),
            Literal::Int(i) if p.target.variable == "stone_count" => {
                b.set_integer(r, i32::try_from(*i).unwrap()).unwrap();
            }
            Literal::Int(i) => b.set_real(r, *i as f64).unwrap(),
            Literal::Bool(x) => b.set_boolean(r, *x).unwrap(),
            Literal::Text(t) => panic!("{} = {t}", p.target.variable),
        }
    }
    b.set_string(vr("robot_address"), &robot).unwrap();
    b.set_real(vr("watchdog"), 0.5).unwrap();
    // The emulator compiles its MuJoCo scene first.
    b.set_real(vr("connect_timeout"), 30.0).unwrap();
    for (j, q) in [
        ("front_hip", 0.9),
        ("front_knee", -1.8),
        ("rear_hip", 0.9),
        ("rear_knee", -1.8),
    ] {
        b.set_real(vr(&format!("q_des_{j}")), q).unwrap();
        b.set_real(vr(&format!("kp_{j}")), 60.0).unwrap();
        b.set_real(vr(&format!("kd_{j}")), 2.0).unwrap();
    }
    b.exit_initialization().unwrap();

    let start = Instant::now();
    let steps: u32 = 500;
    for k in 0..steps {
        b.do_step(f64::from(k) * 1e-3, 1e-3)
            .unwrap_or_else(|e| panic!("step {k}: {e:?}"));
        let next = start + Duration::from_millis(u64::from(k) + 1);
        if let Some(wait) = next.checked_duration_since(Instant::now()) {
            std::thread::sleep(wait);
        }
    }
    let get = |name: &str| b.get_real(vr(name)).unwrap();
    let geti = |name: &str| b.get_integer(vr(name)).unwrap();
    // Every state decoded: no bad CRC, nothing malformed, most steps had a new one.
    assert_eq!(geti("link_crc_errors"), 0);
    assert_eq!(geti("link_malformed"), 0);
    let accepted = geti("link_accepted");
    assert!(
        u32::try_from(accepted).unwrap() > steps / 2,
        "{accepted} states in {steps} steps"
    );
    // Standing: trunk height of a standing A1, level, not turned, no sideways drift.
    let z = get("base_z");
    assert!((0.2..0.35).contains(&z), "base_z {z}");
    for name in ["base_pitch", "base_roll", "base_yaw"] {
        assert!(get(name).abs() < 0.05, "{name} {}", get(name));
    }
    assert!(get("base_y").abs() < 0.01, "base_y {}", get("base_y"));
    assert!(get("joint_asymmetry") < 0.05, "{}", get("joint_asymmetry"));
    assert!(b.get_boolean(vr("contact_front")).unwrap());
    assert!(b.get_boolean(vr("contact_rear")).unwrap());
    b.terminate().unwrap();
    drop(b);

    // The emulator stops a moment after the commands do.
    let waited = Instant::now();
    let status = loop {
        if let Some(s) = emulator.0.try_wait().unwrap() {
            break s;
        }
        assert!(
            waited.elapsed() < Duration::from_secs(20),
            "the emulator did not stop"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert!(status.success(), "a1-emulator: {status}");

    let (h, rows) = truth(&truth_path);
    let col = |n: &str| {
        h.iter()
            .position(|c| c == n)
            .unwrap_or_else(|| panic!("no column {n}"))
    };
    assert!(rows.len() > 300, "{} truth rows", rows.len());
    let last = rows.last().unwrap();
    // The quaternion is a unit one, near level; the truth's Euler angles are its Z-Y-X ones.
    let q = ["base_qw", "base_qx", "base_qy", "base_qz"].map(|n| last[col(n)]);
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-9, "|q| = {norm}");
    assert!(q[0] > 0.99, "{q:?}");
    let rpy = zyx_rpy(q);
    for (k, n) in ["base_roll", "base_pitch", "base_yaw"].iter().enumerate() {
        assert!((rpy[k] - last[col(n)]).abs() < 1e-12, "{n}");
    }
    // The abduction PD holds every hip near 0 on the 3D robot.
    for leg in ["FR", "FL", "RR", "RL"] {
        let a = last[col(&format!("q_{leg}_abduction"))];
        assert!(a.abs() < 0.05, "{leg} abduction {a} rad");
        assert_eq!(last[col(&format!("contact_{leg}"))], 1.0, "{leg} contact");
        assert_eq!(last[col(&format!("kp_{leg}_abduction"))], 40.0);
    }
    // The bridge's 3D leg kinematics put every foot where MuJoCo has it (the truth's exact
    // joint angles and trunk pose).
    let r = rotation(q);
    let p = Vector3::new(
        last[col("base_x")],
        last[col("base_y")],
        last[col("base_z")],
    );
    let motor = |leg: &str, j: &str| last[col(&format!("q_{leg}_{j}"))];
    for (l, leg) in ["FR", "FL", "RR", "RL"].iter().enumerate() {
        let joints = LegJoints {
            q_rad: [
                motor(leg, "abduction"),
                motor(leg, "thigh"),
                motor(leg, "calf"),
            ],
            dq_rad_s: [0.0; 3],
        };
        let foot = p + r * leg_state(l, &joints).foot_m;
        let want = Vector3::new(
            last[col(&format!("foot_{leg}_x"))],
            last[col(&format!("foot_{leg}_y"))],
            last[col(&format!("foot_{leg}_z"))],
        );
        assert!(
            (foot - want).norm() < 1e-6,
            "{leg}: kinematics {foot:?}, MuJoCo {want:?}"
        );
    }
}
