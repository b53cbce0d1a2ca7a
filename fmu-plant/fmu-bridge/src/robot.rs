//! The robot side of the link: what an A1 reports, built from a planar simulation's signals.
//! The emulator and the tests use it, so both speak exactly the wire format the bridge reads.
//!
//! A real A1 reports joint encoders, an IMU and foot force sensors, never its base position;
//! [`low_state`] writes exactly those: the planar joint of a pair on both its motors, the
//! abduction motors at 0 (the physics is planar), the IMU as a pure-pitch quaternion, the
//! gyroscope's y and the accelerometer's x and z (plus a constant bias), the orientation with
//! a pitch error (the emulator's seeded bias plus white noise), and each physical
//! foot's sensor as half its sagittal pair's contact force magnitude, in newtons (plus noise).
//!
//! [`low_state_3d`] is the same for a 3D simulation: every motor's own angle, rate and torque,
//! the trunk's quaternion (with the same pitch error, about the body's y axis), all three gyro
//! and accelerometer axes, and each foot's own contact force magnitude.

use a1_model::motors::MOTORS;

use crate::mapping::pair_slots;
use crate::orientation::{pitch_quaternion, quaternion_product, zyx_rpy};
use crate::wire::{LowState, MODE_SERVO};

/// What a planar simulation gives the robot's sensors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sensed {
    /// Pitch (rad).
    pub pitch_rad: f64,
    /// Pitch rate (rad/s).
    pub pitch_rate_rad_s: f64,
    /// Specific force in the trunk frame `(x, z)` (m/s²).
    pub accel_body_m_s2: [f64; 2],
    /// Joint angles `[front hip, front knee, rear hip, rear knee]` (rad).
    pub q_rad: [f64; 4],
    /// Joint rates (rad/s).
    pub dq_rad_s: [f64; 4],
    /// Torque each motor applied (N m).
    pub tau_n_m: [f64; 4],
    /// Ground force on each sagittal foot pair, world `(x, z)` (N).
    pub foot_force_n: [[f64; 2]; 2],
}

/// Sensor imperfections the emulator adds beyond the plant's own white noise.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorErrors {
    /// Accelerometer bias `(x, z)` (m/s²).
    pub accel_bias_m_s2: [f64; 2],
    /// Gyroscope bias (rad/s).
    pub gyro_bias_rad_s: f64,
    /// Noise on each of the four foot sensors this step (N).
    pub foot_force_noise_n: [f64; 4],
    /// Error of the orientation the IMU reports this step (rad about +y): its quaternion and
    /// `rpy` say `pitch + this`. (The accelerometer and gyroscope are not affected: they
    /// measure in the true trunk frame.)
    pub pitch_error_rad: f64,
}

fn to_i16(v: f64) -> i16 {
    v.round().clamp(f64::from(i16::MIN), f64::from(i16::MAX)) as i16
}

/// The `LowState` of `s` at robot time `tick_us`, echoing command `echo` in `reserve`.
pub fn low_state(s: &Sensed, e: &SensorErrors, tick_us: u32, echo: u32) -> LowState {
    let mut out = LowState {
        tick: tick_us,
        reserve: echo,
        ..LowState::default()
    };
    let reported_pitch = s.pitch_rad + e.pitch_error_rad;
    out.imu.quaternion = pitch_quaternion(reported_pitch);
    out.imu.rpy_rad = [0.0, reported_pitch as f32, 0.0];
    out.imu.gyroscope_rad_s = [0.0, (s.pitch_rate_rad_s + e.gyro_bias_rad_s) as f32, 0.0];
    out.imu.accelerometer_m_s2 = [
        (s.accel_body_m_s2[0] + e.accel_bias_m_s2[0]) as f32,
        0.0,
        (s.accel_body_m_s2[1] + e.accel_bias_m_s2[1]) as f32,
    ];
    for k in 0..4 {
        let (r, l) = pair_slots(k);
        for slot in [r, l] {
            let m = &mut out.motor[slot];
            m.mode = MODE_SERVO;
            m.q_rad = s.q_rad[k] as f32;
            m.dq_rad_s = s.dq_rad_s[k] as f32;
            m.tau_est_n_m = s.tau_n_m[k] as f32;
            m.q_raw_rad = m.q_rad;
            m.dq_raw_rad_s = m.dq_rad_s;
        }
    }
    for a in crate::mapping::ABDUCTION_SLOTS {
        out.motor[a].mode = MODE_SERVO;
    }
    for leg in 0..4 {
        let pair = leg / 2; // FR, FL front; RR, RL rear
        let f = s.foot_force_n[pair];
        let per_foot = 0.5 * f[0].hypot(f[1]);
        out.foot_force[leg] = to_i16(per_foot + e.foot_force_noise_n[leg]);
        out.foot_force_est[leg] = to_i16(per_foot);
    }
    out
}

/// What a 3D simulation gives the robot's sensors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sensed3d {
    /// Trunk orientation `(w, x, y, z)`, body → world.
    pub quaternion_wxyz: [f64; 4],
    /// Body-frame angular velocity (rad/s).
    pub gyro_rad_s: [f64; 3],
    /// Specific force in the trunk frame (m/s²).
    pub accel_body_m_s2: [f64; 3],
    /// Motor angles, SDK order (rad).
    pub q_rad: [f64; MOTORS],
    /// Motor rates (rad/s).
    pub dq_rad_s: [f64; MOTORS],
    /// Torque each motor applied (N m).
    pub tau_n_m: [f64; MOTORS],
    /// Magnitude of the ground force on each foot, SDK leg order (N).
    pub foot_force_n: [f64; 4],
}

/// The `LowState` of a 3D simulation's `s` at robot time `tick_us`, echoing command `echo`.
/// The errors are those of [`low_state`]: the orientation turned by `pitch_error_rad` about
/// the body's y axis (for a pure pitch exactly what [`low_state`] reports), the gyroscope's
/// bias on y, the accelerometer's on x and z, each foot sensor's noise.
pub fn low_state_3d(s: &Sensed3d, e: &SensorErrors, tick_us: u32, echo: u32) -> LowState {
    let mut out = LowState {
        tick: tick_us,
        reserve: echo,
        ..LowState::default()
    };
    let (se, ce) = (0.5 * e.pitch_error_rad).sin_cos();
    let q = quaternion_product(s.quaternion_wxyz, [ce, 0.0, se, 0.0]);
    out.imu.quaternion = q.map(|v| v as f32);
    out.imu.rpy_rad = zyx_rpy(q).map(|v| v as f32);
    let g = s.gyro_rad_s;
    out.imu.gyroscope_rad_s = [g[0], g[1] + e.gyro_bias_rad_s, g[2]].map(|v| v as f32);
    let a = s.accel_body_m_s2;
    out.imu.accelerometer_m_s2 = [
        a[0] + e.accel_bias_m_s2[0],
        a[1],
        a[2] + e.accel_bias_m_s2[1],
    ]
    .map(|v| v as f32);
    for i in 0..MOTORS {
        let m = &mut out.motor[i];
        m.mode = MODE_SERVO;
        m.q_rad = s.q_rad[i] as f32;
        m.dq_rad_s = s.dq_rad_s[i] as f32;
        m.tau_est_n_m = s.tau_n_m[i] as f32;
        m.q_raw_rad = m.q_rad;
        m.dq_raw_rad_s = m.dq_rad_s;
    }
    for leg in 0..4 {
        let f = s.foot_force_n[leg];
        out.foot_force[leg] = to_i16(f + e.foot_force_noise_n[leg]);
        out.foot_force_est[leg] = to_i16(f);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mapping::{foot_forces, planar_joints};
    use crate::orientation::quaternion_pitch;

    #[test]
    fn the_bridge_reads_back_what_the_robot_reports() {
        let s = Sensed {
            pitch_rad: -0.12,
            pitch_rate_rad_s: 0.5,
            accel_body_m_s2: [0.3, 9.7],
            q_rad: [0.9, -1.8, 0.8, -1.7],
            dq_rad_s: [1.0, -2.0, 3.0, -4.0],
            tau_n_m: [5.0, -6.0, 7.0, -8.0],
            foot_force_n: [[30.0, 40.0], [0.0, 100.0]],
        };
        let e = SensorErrors {
            accel_bias_m_s2: [0.1, -0.2],
            gyro_bias_rad_s: 0.01,
            foot_force_noise_n: [0.0; 4],
            pitch_error_rad: 0.0,
        };
        let st = LowState::decode(&low_state(&s, &e, 1234, 9).encode()).unwrap();
        assert_eq!((st.tick, st.reserve), (1234, 9));
        assert!((quaternion_pitch(st.imu.quaternion) - s.pitch_rad).abs() < 1e-6);
        assert!((f64::from(st.imu.gyroscope_rad_s[1]) - 0.51).abs() < 1e-6);
        assert!((f64::from(st.imu.accelerometer_m_s2[2]) - 9.5).abs() < 1e-5);
        let j = planar_joints(&st);
        for k in 0..4 {
            assert!((j.q_rad[k] - s.q_rad[k]).abs() < 1e-6);
            assert!((j.tau_est_n_m[k] - s.tau_n_m[k]).abs() < 1e-6);
        }
        assert_eq!(j.asymmetry_rad, 0.0);
        // |(30, 40)| = 50 N per pair, 25 N per foot; 100 N rear.
        assert_eq!(foot_forces(&st, 1.0, 0.0), [50.0, 100.0]);
    }

    #[test]
    fn the_orientation_carries_its_pitch_error_and_nothing_else_does() {
        let s = Sensed {
            pitch_rad: 0.2,
            pitch_rate_rad_s: 0.5,
            accel_body_m_s2: [0.3, 9.7],
            ..Sensed::default()
        };
        let e = SensorErrors {
            pitch_error_rad: 0.01,
            ..SensorErrors::default()
        };
        let st = LowState::decode(&low_state(&s, &e, 1, 0).encode()).unwrap();
        assert!((quaternion_pitch(st.imu.quaternion) - 0.21).abs() < 1e-6);
        assert!((f64::from(st.imu.rpy_rad[1]) - 0.21).abs() < 1e-6);
        assert!((f64::from(st.imu.gyroscope_rad_s[1]) - 0.5).abs() < 1e-6);
        assert!((f64::from(st.imu.accelerometer_m_s2[0]) - 0.3).abs() < 1e-6);
    }

    #[test]
    fn a_3d_state_reaches_the_bridge_motor_by_motor() {
        use crate::orientation::{quaternion_pitch, zyx_quaternion, zyx_rpy};
        let rpy = [0.05, -0.12, 0.3];
        let s = Sensed3d {
            quaternion_wxyz: zyx_quaternion(rpy),
            gyro_rad_s: [0.1, 0.5, -0.2],
            accel_body_m_s2: [0.3, -0.4, 9.7],
            q_rad: core::array::from_fn(|i| 0.1 * i as f64 - 0.5),
            dq_rad_s: core::array::from_fn(|i| 1.0 - 0.25 * i as f64),
            tau_n_m: core::array::from_fn(|i| 2.0 * i as f64 - 9.0),
            foot_force_n: [30.0, 40.4, 0.0, 55.6],
        };
        let e = SensorErrors {
            accel_bias_m_s2: [0.1, -0.2],
            gyro_bias_rad_s: 0.01,
            foot_force_noise_n: [1.0, 0.0, 0.0, -1.0],
            pitch_error_rad: 0.0,
        };
        let st = LowState::decode(&low_state_3d(&s, &e, 77, 5).encode()).unwrap();
        assert_eq!((st.tick, st.reserve), (77, 5));
        let back = zyx_rpy(st.imu.quaternion.map(f64::from));
        for k in 0..3 {
            assert!((back[k] - rpy[k]).abs() < 1e-6, "{back:?}");
            assert!((f64::from(st.imu.rpy_rad[k]) - rpy[k]).abs() < 1e-6);
        }
        for (k, want) in [0.1, 0.51, -0.2].into_iter().enumerate() {
            assert!((f64::from(st.imu.gyroscope_rad_s[k]) - want).abs() < 1e-6);
        }
        for (k, want) in [0.4, -0.4, 9.5].into_iter().enumerate() {
            assert!((f64::from(st.imu.accelerometer_m_s2[k]) - want).abs() < 1e-5);
        }
        for i in 0..MOTORS {
            assert_eq!(st.motor[i].q_rad, s.q_rad[i] as f32);
            assert_eq!(st.motor[i].dq_rad_s, s.dq_rad_s[i] as f32);
            assert_eq!(st.motor[i].tau_est_n_m, s.tau_n_m[i] as f32);
        }
        assert_eq!(st.foot_force, [31, 40, 0, 55]);
        // The pitch error turns the reported orientation about the body's y axis: for a pure
        // pitch, exactly as the planar state reports it.
        let e = SensorErrors {
            pitch_error_rad: 0.01,
            ..SensorErrors::default()
        };
        let s = Sensed3d {
            quaternion_wxyz: zyx_quaternion([0.0, 0.2, 0.0]),
            ..Sensed3d::default()
        };
        let st = low_state_3d(&s, &e, 1, 0);
        assert!((quaternion_pitch(st.imu.quaternion) - 0.21).abs() < 1e-6);
    }
}
