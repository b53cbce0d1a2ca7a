//! The library API the robot emulator uses: the scene is Menagerie's A1 with the configured
//! edits, bad commands are refused naming the motor, and a saved state continues bit for bit
//! in another plant.

mod common;

use common::{hold, rich_command};
use fmu_plant_3d::motors::MOTOR_TORQUE_LIMIT_N_M;
use fmu_plant_3d::{
    menagerie_a1_xml, MotorCommand, Payload3d, Plant3d, Plant3dConfig, Plant3dError, Stone,
};
use mujoco_rs::prelude::{MjtBias, MjtObjBase};

fn plant(config: Plant3dConfig) -> Plant3d {
    Plant3d::new(config, menagerie_a1_xml()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_scene_is_menageries_a1_with_torque_motors_and_the_configured_course() {
    let config = Plant3dConfig {
        stones: vec![Stone::new(-0.5, 1.0, 0.0), Stone::new(0.8, 0.3, 0.05)],
        friction_mu: 0.55,
        joint_damping_n_m_s_per_rad: 0.3,
        joint_armature_kg_m2: 0.02,
        joint_frictionloss_n_m: 0.1,
        ..Plant3dConfig::default()
    };
    let p = plant(config);
    let m = p.model();
    assert_eq!(m.ffi().nu, 12);
    for a in 0..12 {
        assert_eq!(m.actuator_gainprm()[a][0], 1.0, "gain of actuator {a}");
        assert_eq!(
            m.actuator_biastype()[a],
            MjtBias::mjBIAS_NONE,
            "bias of actuator {a}"
        );
        assert_eq!(
            m.actuator_ctrlrange()[a],
            [-MOTOR_TORQUE_LIMIT_N_M, MOTOR_TORQUE_LIMIT_N_M]
        );
    }
    // The 12 hinge dofs after the free joint's 6.
    for d in 6..18 {
        assert_eq!(m.dof_damping()[d], 0.3);
        assert_eq!(m.dof_armature()[d], 0.02);
        assert_eq!(m.dof_frictionloss()[d], 0.1);
    }
    for (k, s) in [(0, 0.0), (1, 0.05)] {
        let g = m
            .name_to_id(MjtObjBase::mjOBJ_GEOM, &format!("stone_{k}"))
            .expect("stone geom");
        assert_eq!(m.geom_friction()[g], [0.55, 0.02, 0.01]);
        assert_eq!(m.geom_priority()[g], 2);
        // Top face at the stone's height, bottom on the floor.
        let top = m.geom_pos()[g][2] + m.geom_size()[g][2];
        assert!((top - s).abs() < 1e-12, "stone {k} top at {top}");
    }
    // Menagerie's options and contact settings are kept; only timestep and integrator are set.
    let opt = m.opt();
    assert_eq!(
        opt.cone,
        mujoco_rs::mujoco_c::mjtCone::mjCONE_ELLIPTIC as i32
    );
    assert_eq!(opt.impratio, 100.0);
    assert_eq!(opt.timestep, 5e-4);
    assert_eq!(
        opt.integrator,
        mujoco_rs::mujoco_c::mjtIntegrator::mjINT_IMPLICITFAST as i32
    );
    let foot = m
        .geom_bodyid()
        .iter()
        .zip(m.geom_priority())
        .filter(|(b, _)| **b != 0)
        .filter(|(_, p)| **p == 1)
        .count();
    assert_eq!(foot, 4, "Menagerie's four feet keep priority 1");
    for g in 0..m.ffi().ngeom as usize {
        if m.geom_bodyid()[g] != 0 {
            assert_eq!(
                m.geom_margin()[g],
                0.001,
                "robot geom {g}: Menagerie's margin"
            );
        }
    }
    // Menagerie's trunk CoM, 4.1 mm off the mid-plane, and its mass: 12.453 kg in all.
    let trunk = m
        .name_to_id(MjtObjBase::mjOBJ_BODY, "trunk")
        .expect("trunk");
    assert_eq!(m.body_ipos()[trunk], [0.0, 0.0041, -0.0005]);
    assert!((m.totalmass() - 12.453).abs() < 1e-9, "{}", m.totalmass());
}

#[test]
fn payload_and_trunk_com_offset_change_the_mass_distribution() {
    let base = plant(Plant3dConfig::default());
    let loaded = plant(Plant3dConfig {
        payload: Payload3d {
            mass_kg: 2.0,
            position_m: [0.1, 0.05],
        },
        trunk_com_offset_m: [0.01, -0.002],
        ..Plant3dConfig::default()
    });
    assert!((loaded.model().totalmass() - base.model().totalmass() - 2.0).abs() < 1e-9);
    let m = loaded.model();
    let trunk = m
        .name_to_id(MjtObjBase::mjOBJ_BODY, "trunk")
        .expect("trunk");
    let ipos = m.body_ipos()[trunk];
    assert!(
        (ipos[0] - 0.01).abs() < 1e-15 && (ipos[1] - 0.0021).abs() < 1e-15,
        "{ipos:?}"
    );
    let payload = m
        .name_to_id(MjtObjBase::mjOBJ_BODY, "payload")
        .expect("payload");
    assert_eq!(m.body_pos()[payload], [0.1, 0.0, 0.05]);
    // The whole-body CoM moves forward with the payload.
    assert!(loaded.truth().com_m[0] > base.truth().com_m[0] + 0.01);
}

#[test]
fn bad_commands_and_step_sizes_are_refused_and_change_nothing() {
    let mut p = plant(Plant3dConfig::default());
    p.step(1e-3, &hold(60.0, 2.0)).expect("step");
    let before = *p.truth();
    let mut cmd = hold(60.0, 2.0);
    cmd[7].kd_n_m_s_per_rad = f64::NAN;
    match p.step(1e-3, &cmd) {
        Err(e @ Plant3dError::NonFiniteCommand { .. }) => {
            let text = e.to_string();
            assert!(text.contains("RR_thigh") && text.contains("kd"), "{text}");
        }
        other => panic!("{other:?}"),
    }
    let e = p.step(7e-4, &hold(60.0, 2.0)).expect_err("not a multiple");
    assert!(e.to_string().contains("internal_step"), "{e}");
    assert_eq!(*p.truth(), before);
    assert_eq!(p.steps(), 2);
}

#[test]
fn a_saved_state_continues_bit_for_bit_in_another_plant() {
    let mut a = plant(Plant3dConfig::default());
    for k in 0..880 {
        a.step(1e-3, &rich_command(k as f64 * 1e-3)).expect("step");
    }
    let saved = a.save_state().expect("save");
    let mut b = plant(Plant3dConfig::default());
    b.restore_state(&saved).expect("restore");
    assert_eq!(b.truth(), a.truth());
    for k in 880..1400 {
        let cmd = rich_command(k as f64 * 1e-3);
        a.step(1e-3, &cmd).expect("a");
        b.step(1e-3, &cmd).expect("b");
        assert_eq!(a.truth(), b.truth(), "t = {} s", (k + 1) as f64 * 1e-3);
    }
    // reset() is the initial state again.
    let fresh = plant(Plant3dConfig::default());
    b.reset().expect("reset");
    assert_eq!(b.truth(), fresh.truth());
    assert_eq!(b.steps(), 0);
}

#[test]
fn the_truth_of_a_standing_robot_is_consistent() {
    let mut p = plant(Plant3dConfig::default());
    for _ in 0..800 {
        p.step(1e-3, &hold(60.0, 2.0)).expect("step");
    }
    let t = p.truth();
    // At rest the accelerometer reads gravity's reaction in the trunk frame: Rᵀ (0, 0, g).
    let acc = t.accelerometer_m_s2;
    let r = fmu_plant_3d::truth::mat_of_quat(&t.base_quat_wxyz);
    let expected = fmu_plant_3d::truth::mul_t(&r, &[0.0, 0.0, 9.81]);
    for k in 0..3 {
        assert!(
            (acc[k] - expected[k]).abs() < 0.02,
            "{acc:?} vs {expected:?}"
        );
    }
    let s = t.sagittal();
    assert_eq!(s.foot_contact, [true, true]);
    assert_eq!(s.foot_stone_index, [0, 0]);
    for f in &t.feet {
        // Each foot carries a quarter of the weight, give or take the trunk's CoM offset.
        assert!(f.force_n[2] > 20.0 && f.force_n[2] < 40.0, "{f:?}");
        assert!(f.position_m[2] > 0.0 && f.position_m[2] < 0.02, "{f:?}");
    }
    // MotorCommand's PD law is the plant's: the applied torque is what it says, saturated.
    let c = MotorCommand::hold(0.9, 60.0, 2.0);
    let tau = c.saturated_torque_n_m(t.joint_angles_rad[1], t.joint_rates_rad_s[1], 33.5);
    assert!(
        (tau - t.applied_torques_n_m[1]).abs() < 0.05,
        "{tau} vs {:?}",
        t.applied_torques_n_m
    );
}
