//! The bridge's roll, yaw and their rates, end to end: LowStates of a 3D robot turning along a
//! known quaternion sequence, through the wire, to the bridge's outputs.

use a1_model::motors::{pair_motors, MOTORS};
use a1_model::PlanarModel;
use fmu_bridge::bridge::{Bridge, BridgeConfig, Limits};
use fmu_bridge::estimator::EstimatorParams;
use fmu_bridge::mapping::PlanarCommand;
use fmu_bridge::orientation::{quaternion_pitch, quaternion_product, rotation, zyx_quaternion};
use fmu_bridge::robot::{low_state_3d, Sensed3d, SensorErrors};
use fmu_bridge::transport::{MemoryTransport, Transport};
use nalgebra::Vector3;

fn config() -> BridgeConfig {
    let robot = a1_model::A1Params::nominal();
    BridgeConfig {
        // The test drives the link itself, one state per step: no wall-clock watchdog.
        watchdog_s: 60.0,
        connect_timeout_s: 0.5,
        damping_kd: 2.0,
        abduction_kp: 40.0,
        abduction_kd: 1.0,
        limits: Limits {
            torque_n_m: 33.5,
            hip_range_rad: robot.hip_range_rad,
            knee_range_rad: robot.knee_range_rad,
            speed_rad_s: 21.0,
            kp_max: 200.0,
            kd_max: 20.0,
            joint_limit_margin_rad: 0.1,
            abduction_limit_rad: 0.5,
        },
        foot_force_scale: 1.0,
        foot_force_offset: 0.0,
        estimator: EstimatorParams::default(),
        stones: vec![[-2.0, 20.0, 0.0]],
        start_x: None,
    }
}

/// Roll, pitch and yaw (Z-Y-X) at `t`: all three moving, yaw past ±π/2.
fn rpy(t: f64) -> [f64; 3] {
    [0.15 * (4.0 * t).sin(), 0.1 + 0.05 * t, 1.2 * t]
}

/// The robot's sensors with its trunk at `rpy(t)`, the gyro its body rate, legs as standing.
fn sensed(t: f64) -> Sensed3d {
    let q = zyx_quaternion(rpy(t));
    let h = 1e-6;
    let (q0, q1) = (zyx_quaternion(rpy(t - h)), zyx_quaternion(rpy(t + h)));
    let dq = [0, 1, 2, 3].map(|i| (q1[i] - q0[i]) / (2.0 * h));
    // ω_body = 2 q* q̇ (vector part).
    let w = quaternion_product([q[0], -q[1], -q[2], -q[3]], dq);
    let accel = rotation(q).transpose() * Vector3::new(0.0, 0.0, 9.81);
    let mut joints = [0.0; MOTORS];
    for (k, angle) in [0.9, -1.8, 0.9, -1.8].into_iter().enumerate() {
        let (r, l) = pair_motors(k);
        joints[r] = angle;
        joints[l] = angle;
    }
    Sensed3d {
        quaternion_wxyz: q,
        gyro_rad_s: [2.0 * w[1], 2.0 * w[2], 2.0 * w[3]],
        accel_body_m_s2: [accel.x, accel.y, accel.z],
        q_rad: joints,
        foot_force_n: [30.0; 4],
        ..Sensed3d::default()
    }
}

#[test]
fn roll_and_yaw_follow_a_known_quaternion_sequence() {
    let (a, mut robot) = MemoryTransport::pair();
    let mut b = Bridge::new(config(), PlanarModel::nominal(), Box::new(a));
    let e = SensorErrors::default();
    robot
        .send(&low_state_3d(&sensed(0.0), &e, 1000, 0).encode())
        .unwrap();
    b.connect().unwrap();
    let cmd = PlanarCommand {
        q_des_rad: [0.9, -1.8, 0.9, -1.8],
        kp_n_m_per_rad: [50.0; 4],
        kd_n_m_s_per_rad: [2.0; 4],
        ..PlanarCommand::default()
    };
    let mut worst = [0.0f64; 4];
    for k in 1..=1500u32 {
        let t = f64::from(k) * 1e-3;
        let s = sensed(t);
        robot
            .send(&low_state_3d(&s, &e, 1000 * (k + 1), 0).encode())
            .unwrap();
        b.step(&cmd, false).unwrap();
        let o = b.outputs();
        let want = rpy(t);
        let h = 1e-6;
        let rate = |i: usize| (rpy(t + h)[i] - rpy(t - h)[i]) / (2.0 * h);
        for (w, (got, want)) in worst.iter_mut().zip([
            (o.attitude.roll_rad, want[0]),
            (o.attitude.yaw_rad, want[2]),
            (o.attitude.roll_rate_rad_s, rate(0)),
            (o.attitude.yaw_rate_rad_s, rate(2)),
        ]) {
            // Yaw wraps at ±π.
            let d = (got - want + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            *w = w.max(d.abs());
        }
        // The planar outputs are what they always were: the pitch of the quaternion as sent.
        let sent = low_state_3d(&s, &e, 0, 0).imu.quaternion;
        assert_eq!(o.pitch_rad, quaternion_pitch(sent), "t = {t}");
        assert_eq!(o.pitch_rate_rad_s, f64::from(s.gyro_rad_s[1] as f32));
    }
    // The quaternion and the gyro cross the wire as f32: ~1e-7 relative.
    assert!(worst[0] < 1e-6 && worst[1] < 1e-6, "angles {worst:?}");
    assert!(worst[2] < 1e-5 && worst[3] < 1e-5, "rates {worst:?}");
    // The sequence went past a yaw of π/2: not only small angles were checked.
    assert!(b.outputs().attitude.yaw_rad > 1.5 || b.outputs().attitude.yaw_rad < -1.5);
}
