//! The motor-driver joint PD (`MotorCommand`) and the sensor noise, against what a user of
//! the plant depends on: a PD closed by the motors holds the robot like the same PD closed
//! outside at the internal rate; zero gains are a pure torque command bit for bit; noise sits
//! on the reported signals only, with the configured spread, reproducibly from its seed.

mod common;

use common::{above_stone, Pd, STAND};

/// The robot settled on its stone under the standing PD.
fn standing_plant() -> fmu_plant::Plant {
    above_stone(0.0)
}
use fmu_plant::{MotorCommand, SensorNoise};

#[test]
fn zero_gains_are_the_torque_command_bit_for_bit() {
    let mut a = standing_plant();
    let mut b = standing_plant();
    let pd = Pd::standing();
    for _ in 0..500 {
        let tau = pd.torques(&a);
        a.do_step(1e-3, &tau).expect("step");
        let cmd = MotorCommand {
            q_des_rad: [0.3; 4],
            qd_des_rad_s: [1.0; 4],
            ..MotorCommand::torque(tau)
        };
        b.do_step_command(1e-3, &cmd).expect("step");
        assert_eq!(a.state(), b.state());
    }
}

#[test]
fn the_motor_pd_holds_the_standing_robot_like_a_pd_at_the_internal_rate() {
    // The same per-motor PD two ways: closed by the motors at every 0.1 ms internal step,
    // and closed outside with a 0.1 ms communication step. They are the same law on the same
    // state, so they agree to round-off.
    let pd = Pd::standing();
    let mut motors = standing_plant();
    let mut outside = standing_plant();
    let cmd = MotorCommand {
        torque_n_m: [0.0; 4],
        q_des_rad: STAND,
        qd_des_rad_s: [0.0; 4],
        kp_n_m_per_rad: [pd.kp_n_m_per_rad; 4],
        kd_n_m_s_per_rad: [pd.kd_n_m_s_per_rad; 4],
    };
    for _ in 0..1000 {
        motors.do_step_command(1e-3, &cmd).expect("step");
        for _ in 0..10 {
            let tau = pd.torques(&outside);
            outside.do_step(1e-4, &tau).expect("step");
        }
    }
    let (a, b) = (motors.state(), outside.state());
    let dq = (a.q - b.q).amax();
    assert!(dq < 1e-9, "trajectories differ by {dq:e}");
    // And it stands, each joint off its target by the static sag of a P gain under the
    // robot's weight: about 4.5 N m per knee motor over K_p = 60 N m/rad is 0.075 rad.
    for (k, target) in STAND.iter().enumerate() {
        let q = motors.outputs().joint_angles_rad[k];
        assert!((q - target).abs() < 0.1, "joint {k} at {q}");
    }
}

#[test]
fn a_non_finite_pd_command_is_refused_and_changes_nothing() {
    let mut p = standing_plant();
    let before = *p.state();
    let cmd = MotorCommand {
        kp_n_m_per_rad: [10.0; 4],
        q_des_rad: [0.0, f64::NAN, 0.0, 0.0],
        ..MotorCommand::default()
    };
    let e = p.do_step_command(1e-3, &cmd).expect_err("NaN setpoint");
    assert!(e.to_string().contains("q_des_rad[1]"), "{e}");
    assert_eq!(*p.state(), before);
}

fn noisy_plant(seed: u64) -> fmu_plant::Plant {
    let mut cfg = *standing_plant().config();
    cfg.sensor_noise = SensorNoise {
        seed,
        joint_angle_std_rad: 0.002,
        joint_rate_std_rad_s: 0.05,
        gyro_std_rad_s: 0.01,
        accel_std_m_s2: 0.1,
    };
    fmu_plant::Plant::new(cfg).expect("plant")
}

#[test]
fn sensor_noise_has_its_spread_leaves_the_physics_alone_and_repeats_from_its_seed() {
    let mut clean = standing_plant();
    let mut noisy = noisy_plant(3);
    let mut again = noisy_plant(3);
    let mut other = noisy_plant(4);
    let hold = MotorCommand::torque([0.0; 4]);
    let (mut s, mut n) = (0.0, 0usize);
    let mut differs = false;
    for _ in 0..2000 {
        for p in [&mut clean, &mut noisy, &mut again, &mut other] {
            p.do_step_command(1e-3, &hold).expect("step");
        }
        // The physics does not see the noise.
        assert_eq!(clean.state(), noisy.state());
        let (c, o) = (clean.outputs(), noisy.outputs());
        assert_eq!(o, again.outputs(), "same seed, same noise");
        differs |= o != other.outputs();
        for k in 0..4 {
            let e = o.joint_angles_rad[k] - c.joint_angles_rad[k];
            s += e * e;
            n += 1;
        }
        assert_eq!(
            o.base_position_m, c.base_position_m,
            "the base pose stays exact"
        );
    }
    assert!(differs, "another seed gives other noise");
    // 8000 draws: the sample standard deviation is within 3 % (5 standard errors) of 2 mrad.
    let std = (s / n as f64).sqrt();
    assert!((std - 0.002).abs() < 0.002 * 0.04, "joint noise std {std}");
}
