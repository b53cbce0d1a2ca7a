//! Bad inputs and parameters are rejected with errors naming the field, and
//! a rejected step leaves the state untouched.

mod common;

use a1_model::{ParamError, QVec};
use common::above_stone;
use fmu_plant::{Plant, PlantConfig, PlantError, Stone, Terrain, TerrainError, MAX_STONES};

#[test]
fn nan_torque_is_an_error_and_leaves_the_state_unchanged() {
    let mut p = above_stone(0.0);
    p.do_step(1e-3, &[1.0, -5.0, 1.0, -5.0]).expect("fine");
    let before = *p.state();
    let out_before = p.outputs();
    for (i, bad) in [(0, f64::NAN), (2, f64::INFINITY), (3, f64::NEG_INFINITY)] {
        let mut tau = [0.0; 4];
        tau[i] = bad;
        match p.do_step(1e-3, &tau) {
            Err(PlantError::NonFiniteTorque { index, .. }) => assert_eq!(index, i),
            other => panic!("expected NonFiniteTorque, got {other:?}"),
        }
        let msg = p.do_step(1e-3, &tau).expect_err("still bad").to_string();
        assert!(msg.contains(&format!("motor_torques_n_m[{i}]")), "{msg}");
    }
    assert_eq!(*p.state(), before);
    assert_eq!(p.outputs(), out_before);
}

#[test]
fn torque_commands_are_saturated_at_the_motor_limit() {
    let mut p = above_stone(0.0);
    p.do_step(1e-3, &[100.0, -100.0, 20.0, -33.5])
        .expect("fine");
    assert_eq!(
        p.outputs().applied_motor_torques_n_m,
        [33.5, -33.5, 20.0, -33.5]
    );
}

#[test]
fn parameter_errors_name_the_parameter() {
    let mut cfg = PlantConfig::default();
    cfg.params.robot.calf.mass_kg = -0.2;
    let e = Plant::new(cfg).expect_err("negative mass");
    assert_eq!(
        e,
        PlantError::Param(ParamError::NotPositive {
            name: "robot.calf.mass_kg",
            value: -0.2
        })
    );
    assert!(e.to_string().contains("robot.calf.mass_kg"));

    let mut cfg = PlantConfig::default();
    cfg.params.payload.mass_kg = f64::NAN;
    assert!(Plant::new(cfg)
        .expect_err("NaN")
        .to_string()
        .contains("payload.mass_kg"));

    let mut cfg = PlantConfig::default();
    cfg.contact.friction_coefficient = -0.1;
    assert!(Plant::new(cfg)
        .expect_err("negative μ")
        .to_string()
        .contains("contact.friction_coefficient"));

    let cfg = PlantConfig {
        internal_step_s: 0.0,
        ..PlantConfig::default()
    };
    assert!(Plant::new(cfg)
        .expect_err("zero step")
        .to_string()
        .contains("internal_step_s"));

    let mut cfg = PlantConfig::default();
    cfg.initial.joint_angles_rad[1] = f64::NAN;
    assert!(Plant::new(cfg)
        .expect_err("NaN pose")
        .to_string()
        .contains("initial.joint_angles_rad[1]"));
}

#[test]
fn terrain_errors_name_the_stone() {
    let e =
        Terrain::new(&[Stone::new(0.0, 1.0, 0.0), Stone::new(0.9, 0.5, 0.0)]).expect_err("overlap");
    assert!(matches!(e, TerrainError::Overlap { index: 1, .. }));
    assert!(e.to_string().contains("stones[1].x_start_m"), "{e}");
    let many = vec![Stone::new(0.0, 0.01, 0.0); MAX_STONES + 1];
    let e = Terrain::new(&many).expect_err("too many");
    assert!(
        e.to_string().contains(&format!("capacity is {MAX_STONES}")),
        "{e}"
    );
    let e = Terrain::new(&[Stone::new(0.0, f64::NAN, 0.0)]).expect_err("NaN");
    assert!(e.to_string().contains("stones[0].length_m"), "{e}");
    // A first stone too short for both feet cannot host the default start.
    let short = Terrain::new(&[Stone::new(0.0, 0.2, 0.0)]).expect("valid terrain");
    assert!(matches!(
        Plant::new(PlantConfig::on(short)),
        Err(PlantError::InitialPose(_))
    ));
}

#[test]
fn set_state_rejects_non_finite_values() {
    let mut p = above_stone(0.0);
    let before = *p.state();
    let mut q = before.q;
    q[4] = f64::NAN;
    match p.set_state(&q, &QVec::zeros()) {
        Err(PlantError::NonFiniteState {
            name: "q",
            index: 4,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    assert_eq!(*p.state(), before);
}

#[test]
fn reset_returns_to_the_initial_state() {
    let mut p = above_stone(0.1);
    let initial = *p.state();
    for _ in 0..200 {
        p.do_step(1e-3, &[0.0; 4]).expect("fine");
    }
    assert_ne!(*p.state(), initial);
    p.reset().expect("reset");
    assert_eq!(*p.state(), initial);
    assert_eq!(p.time_s(), 0.0);
}

#[test]
fn imu_reads_gravity_rotated_into_the_trunk_frame() {
    // Free fall: the accelerometer reads zero specific force.
    let mut p = above_stone(0.5);
    p.do_step(1e-3, &[0.0; 4]).expect("fine");
    let a = p.outputs().imu.accel_body_m_s2;
    assert!(a[0].abs() < 1e-9 && a[1].abs() < 1e-9, "{a:?}");
    // At rest on the ground with the trunk pitched: start pitched with tilted
    // PD targets so that the robot settles clearly tilted (it ends nose-up at
    // θ* ≈ −0.1 rad); the accelerometer must read g (−sin θ*, cos θ*).
    let tilt = 0.2;
    let mut cfg = PlantConfig::default();
    cfg.initial.pitch_rad = tilt;
    cfg.initial.joint_angles_rad = [0.9 - tilt, -1.8, 0.9 - tilt, -1.8];
    let mut p = Plant::new(cfg).expect("valid");
    let pd = common::Pd {
        target_rad: [0.9 - tilt, -1.8, 0.9 - tilt, -1.8],
        ..common::Pd::standing()
    };
    for _ in 0..3000 {
        let tau = pd.torques(&p);
        p.do_step(1e-3, &tau).expect("stable");
    }
    let o = p.outputs();
    let th = o.imu.pitch_rad;
    let g = 9.81;
    eprintln!(
        "settled pitch {th:.4} rad, accelerometer {:?}",
        o.imu.accel_body_m_s2
    );
    assert!(th.abs() > 0.05, "robot stands tilted");
    assert!(o.foot_contact[0] && o.foot_contact[1]);
    // Residual sway accelerations are ≲ 1e-2 m/s² after 3 s.
    assert!((o.imu.accel_body_m_s2[0] + g * th.sin()).abs() < 0.05);
    assert!((o.imu.accel_body_m_s2[1] - g * th.cos()).abs() < 0.05);
}
