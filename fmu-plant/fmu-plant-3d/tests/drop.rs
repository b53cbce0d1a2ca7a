//! A robot dropped from a few centimetres lands and settles on its four feet; the planar
//! command of the FMU drives both sides of a pair and holds the abduction joints.

mod common;

use common::{hold, Fmu};
use fmu_plant_3d::{menagerie_a1_xml, InitialPose3d, Plant3d, Plant3dConfig};

#[test]
fn a_robot_dropped_from_ten_centimetres_settles_on_its_feet() {
    let config = Plant3dConfig {
        initial: InitialPose3d {
            foot_clearance_m: 0.10,
            ..InitialPose3d::default()
        },
        ..Plant3dConfig::default()
    };
    let mut plant = Plant3d::new(config, menagerie_a1_xml()).expect("plant");
    let z0 = plant.truth().base_position_m[2];
    assert!(
        plant.truth().feet.iter().all(|f| !f.contact),
        "in the air at first"
    );
    let cmd = hold(60.0, 2.0);
    let mut touched = false;
    for _ in 0..1500 {
        plant.step(1e-3, &cmd).expect("step");
        let t = plant.truth();
        touched |= t.feet.iter().any(|f| f.contact);
        assert!(!t.collision, "only the feet may touch the stone: {t:?}");
    }
    assert!(touched);
    let t = plant.truth();
    assert!(
        t.feet.iter().all(|f| f.contact && f.stone == Some(0)),
        "{:?}",
        t.feet
    );
    assert!(!t.fallen);
    // Standing height: the drop's 10 cm are gone, the legs hold the trunk well above the stone.
    let z = t.base_position_m[2];
    assert!(
        z > 0.2 && z < z0 - 0.08,
        "trunk at {z} m (dropped from {z0} m)"
    );
    let v: f64 = t
        .base_velocity_world_m_s
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt();
    assert!(v < 5e-3, "still moving at {v} m/s");
    assert!(
        t.base_rpy_rad[0].abs() < 0.02 && t.base_rpy_rad[1].abs() < 0.05,
        "{:?}",
        t.base_rpy_rad
    );
}

#[test]
fn the_planar_command_drives_both_sides_and_the_sagittal_outputs_are_their_means() {
    let f = Fmu::initialized("planar", &[("init_foot_clearance", 0.02)]);
    for (pair, q) in [
        ("front_hip", 0.9),
        ("front_knee", -1.8),
        ("rear_hip", 0.9),
        ("rear_knee", -1.8),
    ] {
        f.set(&format!("q_des_{pair}"), q);
        f.set(&format!("kp_{pair}"), 60.0);
        f.set(&format!("kd_{pair}"), 2.0);
    }
    f.run(0.0, 1e-3, 1000);
    assert_eq!(f.get("fallen"), 0.0);
    assert_eq!(f.get("collision"), 0.0);
    for leg in ["FR", "FL", "RR", "RL"] {
        assert_eq!(f.get(&format!("contact_{leg}")), 1.0, "{leg}");
        assert_eq!(f.get(&format!("stone_{leg}")), 0.0, "{leg}");
        // abduction_kp 40 N m/rad holds the hip within a few hundredths of a radian.
        let a = f.get(&format!("q_{leg}_abduction"));
        assert!(a.abs() < 0.05, "{leg} abduction at {a} rad");
    }
    let mean = |a: &str, b: &str| 0.5 * (f.get(a) + f.get(b));
    assert_eq!(f.get("q_front_hip"), mean("q_FR_thigh", "q_FL_thigh"));
    assert_eq!(f.get("dq_rear_knee"), mean("dq_RR_calf", "dq_RL_calf"));
    assert_eq!(
        f.get("tau_applied_front_knee"),
        mean("tau_applied_FR_calf", "tau_applied_FL_calf")
    );
    assert_eq!(
        f.get("force_front_z"),
        f.get("force_FR_z") + f.get("force_FL_z")
    );
    assert_eq!(f.get("foot_rear_x"), mean("foot_RR_x", "foot_RL_x"));
    assert_eq!(f.get("contact_front"), 1.0);
    assert_eq!(f.get("stone_rear"), 0.0);
    assert_eq!(f.get("imu_pitch"), f.get("base_pitch"));
    // At rest: the accelerometer reads +g up, the weight is on the feet.
    assert!(
        (f.get("imu_acc_z") - 9.81).abs() < 0.05,
        "{}",
        f.get("imu_acc_z")
    );
    let weight = f.get("force_front_z") + f.get("force_rear_z");
    assert!((weight - 12.453 * 9.81).abs() < 2.0, "{weight} N");
    assert!((f.get("base_qw").powi(2) - 1.0).abs() < 1e-3);
}

#[test]
fn a_missed_stone_is_a_fall() {
    // Started 30 cm past the end of a short stone: the robot drops to the floor.
    let f = Fmu::initialized(
        "fall",
        &[
            ("stone[0].length", 0.6),
            ("init_on_first_stone", 0.0),
            ("init_x", 0.8),
        ],
    );
    f.run(0.0, 1e-3, 700);
    assert_eq!(f.get("fallen"), 1.0);
    assert_eq!(f.get("contact_front"), 1.0, "the feet stand on the floor");
    assert_eq!(f.get("stone_front"), -1.0, "the floor is no stone");
}
