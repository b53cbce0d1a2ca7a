//! The packaged tracker and MPC on the 3D plant (`A1Plant3D.fmu`; `cargo xtask fmus`,
//! `$A1_FMU_DIR` overrides the folder), stepped together every 1 ms as the 3D system
//! (`scenarios/3d/a1_jumping_3d`) wires them, on the paper's Case I course:
//!
//! * the tracker's per-motor outputs with the lateral laws off drive the plant exactly as its
//!   planar inputs do (`a1_model::motors::from_planar` on both sides), bit for bit;
//! * with the laws on, the trunk stays on the course's centre line and heading, where without
//!   them it yaws off it and drifts sideways.
//!
//! Collisions are not judged here (the sagittal landings on the 3D plant's soft feet are the
//! subject of `soft_feet.rs` and of the scenarios); the runs are short of the first one.

#[path = "closed_loop/mod.rs"]
mod closed_loop;

use std::collections::HashMap;
use std::path::PathBuf;

use a1_model::motors::MOTOR_NAMES;
use closed_loop::Course;
use fmi_master::{Fmu, Instance};

fn fmu_path(name: &str) -> PathBuf {
    let dir = std::env::var_os("A1_FMU_DIR").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"),
        PathBuf::from,
    );
    let p = dir.join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

/// An instance with its variables by name.
struct Slave {
    inst: Instance,
    vr: HashMap<String, u32>,
}

impl Slave {
    fn new(fmu: &Fmu, name: &str) -> Self {
        let vr = fmu
            .model_description()
            .model_variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let inst = fmu.instantiate(name, false, false).expect("instantiates");
        Self { inst, vr }
    }

    fn vrs(&self, names: &[String]) -> Vec<u32> {
        names
            .iter()
            .map(|n| *self.vr.get(n).unwrap_or_else(|| panic!("no variable {n}")))
            .collect()
    }

    fn set_reals(&mut self, names: &[String], values: &[f64]) {
        let vrs = self.vrs(names);
        self.inst.set_real(&vrs, values).expect("set_real");
    }

    fn get_reals(&self, names: &[String]) -> Vec<f64> {
        let vrs = self.vrs(names);
        let mut v = vec![0.0; vrs.len()];
        self.inst.get_real(&vrs, &mut v).expect("get_real");
        v
    }

    fn set_bools(&mut self, names: &[String], values: &[bool]) {
        let vrs = self.vrs(names);
        self.inst.set_boolean(&vrs, values).expect("set_boolean");
    }

    fn get_bools(&self, names: &[String]) -> Vec<bool> {
        let vrs = self.vrs(names);
        let mut v = vec![false; vrs.len()];
        self.inst.get_boolean(&vrs, &mut v).expect("get_boolean");
        v
    }

    fn get_ints(&self, names: &[String]) -> Vec<i32> {
        let vrs = self.vrs(names);
        let mut v = vec![0; vrs.len()];
        self.inst.get_integer(&vrs, &mut v).expect("get_integer");
        v
    }

    fn set_ints(&mut self, names: &[String], values: &[i32]) {
        let vrs = self.vrs(names);
        self.inst.set_integer(&vrs, values).expect("set_integer");
    }
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// How the tracker drives the 3D plant.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Drive {
    /// The planar outputs into the plant's planar inputs (`per_motor_command = false`).
    Planar,
    /// The 60 per-motor outputs (`per_motor_command = true`), the lateral laws on or off.
    PerMotor { lateral: bool },
}

/// The three FMUs on Case I, wired as `scenarios/3d/a1_jumping_3d` wires them.
struct Loop {
    plant: Slave,
    tracker: Slave,
    mpc: Slave,
    drive: Drive,
    /// Plant → Tracker and MPC: the sagittal state.
    sagittal: Vec<String>,
    contacts: Vec<String>,
    /// Plant → Tracker: the 3D state the per-motor outputs read.
    three_d: Vec<String>,
    foot_contacts: Vec<String>,
    applied: Vec<String>,
    measured: Vec<String>,
    gait_reals: Vec<String>,
    gait_ints: Vec<String>,
    gait_bools: Vec<String>,
    forces: Vec<String>,
    planar_commands: Vec<String>,
    motor_commands: Vec<String>,
    _fmus: [Fmu; 3],
}

impl Loop {
    fn new(drive: Drive, stop_time_s: f64) -> Self {
        let course = Course::paper(false);
        let fmus = [
            Fmu::open(fmu_path("A1Plant3D")).expect("A1Plant3D"),
            Fmu::open(fmu_path("A1JumpTracker")).expect("A1JumpTracker"),
            Fmu::open(fmu_path("A1JumpMPC")).expect("A1JumpMPC"),
        ];
        let mut plant = Slave::new(&fmus[0], "Plant");
        let mut tracker = Slave::new(&fmus[1], "Tracker");
        let mut mpc = Slave::new(&fmus[2], "MPC");
        let stones = course.stones();
        let n = vec![stones.len() as i32];
        plant.set_ints(&names(&["stone_count"]), &n);
        tracker.set_ints(&names(&["stone_count"]), &n);
        for (i, s) in stones.iter().enumerate() {
            let (x, l) = (format!("stone[{i}].x"), format!("stone[{i}].length"));
            plant.set_reals(
                &[x.clone(), l.clone(), format!("stone[{i}].height")],
                &[s.x_start_m, s.length_m, s.top_z_m],
            );
            tracker.set_reals(&[x, l], &[s.x_start_m, s.length_m]);
        }
        plant.set_bools(&names(&["init_on_first_stone"]), &[false]);
        plant.set_reals(&names(&["init_x"]), &[0.0]);
        plant.set_bools(
            &names(&["per_motor_command"]),
            &[matches!(drive, Drive::PerMotor { .. })],
        );
        // The 3D system's sagittal settings for soft feet.
        tracker.set_bools(
            &names(&["stance_torque_waits_for_contact", "lateral_control"]),
            &[true, drive == Drive::PerMotor { lateral: true }],
        );
        tracker.set_reals(&names(&["jump_distance_bias"]), &[0.03]);
        for s in [&mut plant, &mut tracker, &mut mpc] {
            s.inst
                .setup_experiment(None, 0.0, Some(stop_time_s))
                .expect("setup");
            s.inst.enter_initialization_mode().expect("enter init");
            s.inst.exit_initialization_mode().expect("exit init");
        }
        let joints = ["front_hip", "front_knee", "rear_hip", "rear_knee"];
        let mut sagittal = names(&[
            "base_x",
            "base_z",
            "base_pitch",
            "base_vx",
            "base_vz",
            "base_pitch_rate",
        ]);
        sagittal.extend(joints.map(|j| format!("q_{j}")));
        sagittal.extend(joints.map(|j| format!("dq_{j}")));
        let mut three_d = names(&[
            "base_y",
            "base_vy",
            "base_roll",
            "base_yaw",
            "base_roll_rate",
            "base_yaw_rate",
        ]);
        three_d.extend(MOTOR_NAMES.map(|m| format!("q_{m}")));
        let fields = ["tau", "q_des", "dq_des", "kp", "kd"];
        Self {
            plant,
            tracker,
            mpc,
            drive,
            sagittal,
            contacts: names(&["contact_front", "contact_rear"]),
            three_d,
            foot_contacts: names(&["contact_FR", "contact_FL", "contact_RR", "contact_RL"]),
            applied: joints.map(|j| format!("tau_applied_{j}")).to_vec(),
            measured: joints.map(|j| format!("tau_measured_{j}")).to_vec(),
            gait_reals: names(&[
                "jump_distance",
                "gait_time",
                "gait_origin_x",
                "gait_origin_z",
            ]),
            gait_ints: names(&["gait_kind", "gait_seq"]),
            gait_bools: names(&["gait_hold", "gait_low_friction"]),
            forces: ["f", "f_ref"]
                .iter()
                .flat_map(|f| {
                    ["front_x", "front_z", "rear_x", "rear_z"].map(|c| format!("{f}_{c}"))
                })
                .collect(),
            planar_commands: fields
                .iter()
                .flat_map(|f| joints.map(|j| format!("{f}_{j}")))
                .collect(),
            motor_commands: MOTOR_NAMES
                .iter()
                .flat_map(|m| fields.map(|f| format!("{f}_{m}")))
                .collect(),
            _fmus: fmus,
        }
    }

    /// One millisecond at `t`: the exchange in dependency order, then a step of all three.
    /// Returns the plant's trunk state `[x, y, z, roll, pitch, yaw]` before the step.
    fn step(&mut self, t: f64, h: f64) -> [f64; 6] {
        let state = self.plant.get_reals(&self.sagittal);
        let contact = self.plant.get_bools(&self.contacts);
        let three_d = self.plant.get_reals(&self.three_d);
        let feet = self.plant.get_bools(&self.foot_contacts);
        let applied = self.plant.get_reals(&self.applied);
        let tr = &mut self.tracker;
        tr.set_reals(&self.sagittal, &state);
        tr.set_bools(&self.contacts, &contact);
        tr.set_reals(&self.three_d, &three_d);
        tr.set_bools(&self.foot_contacts, &feet);
        tr.set_reals(&self.measured, &applied);
        let gait = tr.get_reals(&self.gait_reals);
        let ints = tr.get_ints(&self.gait_ints);
        let bools = tr.get_bools(&self.gait_bools);
        let mpc = &mut self.mpc;
        mpc.set_reals(&self.sagittal, &state);
        mpc.set_bools(&self.contacts, &contact);
        mpc.set_reals(&self.gait_reals, &gait);
        mpc.set_ints(&self.gait_ints, &ints);
        mpc.set_bools(&self.gait_bools, &bools);
        let f = mpc.get_reals(&self.forces);
        self.tracker.set_reals(&self.forces, &f);
        let commands = match self.drive {
            Drive::Planar => &self.planar_commands,
            Drive::PerMotor { .. } => &self.motor_commands,
        };
        let cmd = self.tracker.get_reals(commands);
        self.plant.set_reals(commands, &cmd);
        let pose = self.plant.get_reals(&names(&[
            "base_x",
            "base_y",
            "base_z",
            "base_roll",
            "base_pitch",
            "base_yaw",
        ]));
        for s in [&mut self.plant, &mut self.tracker, &mut self.mpc] {
            s.inst.do_step(t, h, true).expect("doStep");
        }
        pose.try_into().expect("six values")
    }

    fn stones_landed(&self) -> i32 {
        self.tracker.get_ints(&names(&["jumps"]))[0]
    }
}

/// The trunk pose every millisecond of `stop_time_s` and the jumps the tracker counted.
fn run(drive: Drive, stop_time_s: f64) -> (Vec<[f64; 6]>, i32) {
    let mut lp = Loop::new(drive, stop_time_s);
    let h = 1e-3;
    let steps = (stop_time_s / h).round() as u64;
    let poses = (0..steps).map(|i| lp.step(i as f64 * h, h)).collect();
    (poses, lp.stones_landed())
}

#[test]
fn per_motor_outputs_without_the_laws_drive_the_3d_plant_as_its_planar_inputs() {
    let (planar, _) = run(Drive::Planar, 1.5);
    let (per_motor, jumps) = run(Drive::PerMotor { lateral: false }, 1.5);
    assert!(jumps >= 1, "the start jump landed");
    // Bit for bit: both sides map a pair's command to its two motors and hold the abduction
    // motors with the same PD.
    assert_eq!(planar, per_motor);
}

#[test]
fn the_lateral_laws_keep_the_trunk_on_the_course() {
    // 4.5 s: the start jump and six landings, short of Case I's first rear-shin contact on
    // the soft feet (5.3 s with these settings).
    let t = 4.5;
    let (with, jumps) = run(Drive::PerMotor { lateral: true }, t);
    let (without, _) = run(Drive::PerMotor { lateral: false }, t);
    assert!(jumps >= 6, "{jumps} jumps");
    let worst = |poses: &[[f64; 6]], k: usize| poses.iter().map(|p| p[k].abs()).fold(0.0, f64::max);
    // Without the laws the 4 mm offset of the trunk's centre of mass and the jumps' small
    // asymmetries turn the robot and walk it off the centre line ...
    assert!(worst(&without, 5) > 0.05, "yaw {}", worst(&without, 5));
    assert!(worst(&without, 1) > 0.1, "y {}", worst(&without, 1));
    // ... with them it stays on it within a centimetre, its heading within a degree.
    assert!(worst(&with, 1) < 0.01, "y {}", worst(&with, 1));
    assert!(worst(&with, 5) < 0.0175, "yaw {}", worst(&with, 5));
    assert!(worst(&with, 3) < 0.1, "roll {}", worst(&with, 3));
    // And it went as far.
    assert!((with.last().unwrap()[0] - without.last().unwrap()[0]).abs() < 0.1);
}
