//! The sagittal model's four joint pairs ↔ the A1's twelve motors.
//!
//! Motor slots (the SDK's order): `FR_0 FR_1 FR_2 FL_0 FL_1 FL_2 RR_0 RR_1 RR_2 RL_0 RL_1 RL_2`
//! (`_0` hip abduction, `_1` hip/thigh, `_2` knee/calf), slots 12..20 unused. The planar model's
//! joints `[front hip, front knee, rear hip, rear knee]` use the same axis and sign as the
//! thigh and calf motors (both follow the Unitree URDF / MuJoCo Menagerie convention: rotation
//! about +y, a positive hip angle swings the leg backward, the knee is negative when bent), so
//! the mapping is the identity per motor, with left and right legs sharing one command:
//!
//! - commands: the planar input of a pair goes unchanged to its left and its right motor (the
//!   plant's inputs are already per motor: torque, `q_des`, `dq_des`, `K_p`, `K_d`);
//! - the abduction motors get `q = 0, dq = 0, tau = 0` and the joint PD
//!   `K_p = abduction_kp`, `K_d = abduction_kd` (XML defaults 40 N m/rad and 1 N m s/rad: a
//!   5 N m disturbance moves the hip by 0.125 rad at most). The emulator's physics is planar
//!   and has no abduction dynamics, so these gains are untested on a moving robot;
//! - states: a pair's angle, rate and torque are the mean of its left and right motors; their
//!   largest left/right difference is reported (`joint_asymmetry`), since a planar controller
//!   cannot see it;
//! - foot forces: a sagittal foot's normal force is the sum of its left and right sensors.

use crate::wire::{LowState, MotorCmd, MODE_SERVO, MOTOR_SLOTS, POS_STOP_F};

/// Motors the A1 uses.
pub const MOTORS: usize = 12;
/// Legs in the SDK's order.
pub const LEGS: [&str; 4] = ["FR", "FL", "RR", "RL"];

/// Slot of `(leg, joint)`: leg 0..4 in [`LEGS`] order, joint 0 abduction, 1 hip, 2 knee.
pub const fn slot(leg: usize, joint: usize) -> usize {
    3 * leg + joint
}

/// The two motor slots `(right, left)` of planar joint `k` (`[front hip, front knee, rear
/// hip, rear knee]`).
pub const fn pair_slots(k: usize) -> (usize, usize) {
    let (right, left) = if k < 2 { (0, 1) } else { (2, 3) };
    let joint = 1 + k % 2;
    (slot(right, joint), slot(left, joint))
}

/// Abduction slots.
pub const ABDUCTION_SLOTS: [usize; 4] = [slot(0, 0), slot(1, 0), slot(2, 0), slot(3, 0)];

/// A planar command, per motor, `[front hip, front knee, rear hip, rear knee]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanarCommand {
    /// Feed-forward torque per motor (N m).
    pub tau_n_m: [f64; 4],
    /// Position setpoint (rad).
    pub q_des_rad: [f64; 4],
    /// Velocity setpoint (rad/s).
    pub dq_des_rad_s: [f64; 4],
    /// Position gain per motor (N m/rad).
    pub kp_n_m_per_rad: [f64; 4],
    /// Velocity gain per motor (N m s/rad).
    pub kd_n_m_s_per_rad: [f64; 4],
}

/// The twelve motor commands of a planar command with the abduction joints held at 0.
pub fn motor_commands(
    cmd: &PlanarCommand,
    abduction_kp: f64,
    abduction_kd: f64,
) -> [MotorCmd; MOTOR_SLOTS] {
    let mut out = [MotorCmd::default(); MOTOR_SLOTS];
    for k in 0..4 {
        let m = MotorCmd {
            mode: MODE_SERVO,
            q_rad: cmd.q_des_rad[k] as f32,
            dq_rad_s: cmd.dq_des_rad_s[k] as f32,
            tau_n_m: cmd.tau_n_m[k] as f32,
            kp_n_m_per_rad: cmd.kp_n_m_per_rad[k] as f32,
            kd_n_m_s_per_rad: cmd.kd_n_m_s_per_rad[k] as f32,
        };
        let (r, l) = pair_slots(k);
        out[r] = m;
        out[l] = m;
    }
    for s in ABDUCTION_SLOTS {
        out[s] = MotorCmd {
            mode: MODE_SERVO,
            q_rad: 0.0,
            dq_rad_s: 0.0,
            tau_n_m: 0.0,
            kp_n_m_per_rad: abduction_kp as f32,
            kd_n_m_s_per_rad: abduction_kd as f32,
        };
    }
    out
}

/// Damping mode on all twelve motors: no torque, no position loop (`q = PosStopF`), `K_d`.
pub fn damping_commands(kd_n_m_s_per_rad: f64) -> [MotorCmd; MOTOR_SLOTS] {
    let mut out = [MotorCmd::default(); MOTOR_SLOTS];
    for m in out.iter_mut().take(MOTORS) {
        *m = MotorCmd {
            mode: MODE_SERVO,
            q_rad: POS_STOP_F,
            dq_rad_s: 0.0,
            tau_n_m: 0.0,
            kp_n_m_per_rad: 0.0,
            kd_n_m_s_per_rad: kd_n_m_s_per_rad as f32,
        };
    }
    out
}

/// Whether a motor command is damping (no torque, no stiffness, some damping).
pub fn is_damping(m: &MotorCmd) -> bool {
    m.tau_n_m == 0.0 && m.kp_n_m_per_rad == 0.0 && m.kd_n_m_s_per_rad > 0.0
}

/// The planar joints of a state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanarJoints {
    /// Mean angle of each pair (rad).
    pub q_rad: [f64; 4],
    /// Mean rate (rad/s).
    pub dq_rad_s: [f64; 4],
    /// Mean estimated torque per motor (N m).
    pub tau_est_n_m: [f64; 4],
    /// Largest |right − left| angle difference over the pairs (rad).
    pub asymmetry_rad: f64,
    /// Largest |abduction angle| (rad).
    pub abduction_max_rad: f64,
}

/// Collapses the twelve motors to the four planar joints.
pub fn planar_joints(s: &LowState) -> PlanarJoints {
    let mut p = PlanarJoints::default();
    for k in 0..4 {
        let (r, l) = pair_slots(k);
        let (mr, ml) = (&s.motor[r], &s.motor[l]);
        p.q_rad[k] = 0.5 * (f64::from(mr.q_rad) + f64::from(ml.q_rad));
        p.dq_rad_s[k] = 0.5 * (f64::from(mr.dq_rad_s) + f64::from(ml.dq_rad_s));
        p.tau_est_n_m[k] = 0.5 * (f64::from(mr.tau_est_n_m) + f64::from(ml.tau_est_n_m));
        p.asymmetry_rad = p
            .asymmetry_rad
            .max((f64::from(mr.q_rad) - f64::from(ml.q_rad)).abs());
    }
    for a in ABDUCTION_SLOTS {
        p.abduction_max_rad = p.abduction_max_rad.max(f64::from(s.motor[a].q_rad).abs());
    }
    p
}

/// Normal force per sagittal foot `[front, rear]` (N) from the four sensors: `scale` N per
/// count after subtracting `offset` counts, left plus right.
pub fn foot_forces(s: &LowState, scale: f64, offset: f64) -> [f64; 2] {
    let f = |k: usize| (f64::from(s.foot_force[k]) - offset) * scale;
    [f(0) + f(1), f(2) + f(3)]
}

/// Pitch (rad, positive nose down, about +y) of a `(w, x, y, z)` quaternion:
/// `atan2(2 (w y − z x), 1 − 2 (x² + y²))`, exact over the whole circle for a rotation in the
/// sagittal plane (the Z-Y-X Euler `asin` form would fold pitches beyond ±90°); with roll and
/// yaw present it is the pitch of the body x axis in the x–z plane, approximately.
pub fn quaternion_pitch(q: [f32; 4]) -> f64 {
    let [w, x, y, z] = q.map(f64::from);
    (2.0 * (w * y - z * x)).atan2(1.0 - 2.0 * (x * x + y * y))
}

/// The quaternion of a pure pitch `θ` about +y.
pub fn pitch_quaternion(theta_rad: f64) -> [f32; 4] {
    let (s, c) = (0.5 * theta_rad).sin_cos();
    [c as f32, 0.0, s as f32, 0.0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::LowCmd;

    #[test]
    fn slots_follow_the_sdk_order() {
        assert_eq!(pair_slots(0), (1, 4)); // front hip: FR_1, FL_1
        assert_eq!(pair_slots(1), (2, 5)); // front knee: FR_2, FL_2
        assert_eq!(pair_slots(2), (7, 10)); // rear hip: RR_1, RL_1
        assert_eq!(pair_slots(3), (8, 11)); // rear knee: RR_2, RL_2
        assert_eq!(ABDUCTION_SLOTS, [0, 3, 6, 9]);
        let mut all: Vec<usize> = (0..4)
            .flat_map(|k| [pair_slots(k).0, pair_slots(k).1])
            .collect();
        all.extend(ABDUCTION_SLOTS);
        all.sort_unstable();
        assert_eq!(all, (0..12).collect::<Vec<_>>());
    }

    #[test]
    fn planar_command_reaches_both_sides_and_abduction_is_held() {
        let cmd = PlanarCommand {
            tau_n_m: [1.0, -2.0, 3.0, -4.0],
            q_des_rad: [0.9, -1.8, 0.8, -1.7],
            dq_des_rad_s: [0.1, 0.2, 0.3, 0.4],
            kp_n_m_per_rad: [50.0, 51.0, 52.0, 53.0],
            kd_n_m_s_per_rad: [6.0, 7.0, 8.0, 9.0],
        };
        let m = motor_commands(&cmd, 40.0, 1.0);
        for k in 0..4 {
            let (r, l) = pair_slots(k);
            assert_eq!(m[r], m[l]);
            assert_eq!(f64::from(m[r].tau_n_m), cmd.tau_n_m[k]);
            assert_eq!(m[r].q_rad, cmd.q_des_rad[k] as f32);
            assert_eq!(f64::from(m[r].kp_n_m_per_rad), cmd.kp_n_m_per_rad[k]);
            assert_eq!(f64::from(m[r].kd_n_m_s_per_rad), cmd.kd_n_m_s_per_rad[k]);
            assert_eq!(m[r].mode, MODE_SERVO);
        }
        for a in ABDUCTION_SLOTS {
            assert_eq!(
                (
                    m[a].q_rad,
                    m[a].tau_n_m,
                    m[a].kp_n_m_per_rad,
                    m[a].kd_n_m_s_per_rad
                ),
                (0.0, 0.0, 40.0, 1.0)
            );
        }
        for s in &m[12..] {
            assert_eq!(*s, MotorCmd::default());
        }
        // And it survives the wire.
        let wire = LowCmd {
            motor: m,
            ..LowCmd::default()
        };
        assert_eq!(LowCmd::decode(&wire.encode()).unwrap().motor, m);
    }

    #[test]
    fn twelve_motors_collapse_to_four_planar_joints() {
        let mut s = LowState::default();
        for k in 0..4 {
            let (r, l) = pair_slots(k);
            s.motor[r].q_rad = 1.0 + k as f32;
            s.motor[l].q_rad = 1.2 + k as f32;
            s.motor[r].dq_rad_s = -1.0;
            s.motor[l].dq_rad_s = -3.0;
            s.motor[r].tau_est_n_m = 4.0;
            s.motor[l].tau_est_n_m = 6.0;
        }
        s.motor[6].q_rad = -0.05;
        s.foot_force = [10, 20, 30, 40];
        let p = planar_joints(&s);
        for k in 0..4 {
            assert!((p.q_rad[k] - (1.1 + k as f64)).abs() < 1e-6);
            assert_eq!(p.dq_rad_s[k], -2.0);
            assert_eq!(p.tau_est_n_m[k], 5.0);
        }
        assert!((p.asymmetry_rad - 0.2).abs() < 1e-6);
        assert!((p.abduction_max_rad - 0.05).abs() < 1e-8);
        assert_eq!(foot_forces(&s, 0.5, 2.0), [13.0, 33.0]);
    }

    #[test]
    fn damping_has_no_torque_and_no_stiffness() {
        let d = damping_commands(2.0);
        assert!(d[..12].iter().all(is_damping));
        assert!(d[12..].iter().all(|m| *m == MotorCmd::default()));
        assert!(!is_damping(
            &motor_commands(&PlanarCommand::default(), 40.0, 1.0)[1]
        ));
    }

    #[test]
    fn pitch_survives_the_quaternion() {
        for th in [-3.0, -1.2, -0.3, 0.0, 0.136, 1.0, 1.8, 3.1] {
            assert!(
                (quaternion_pitch(pitch_quaternion(th)) - th).abs() < 1e-6,
                "{th}"
            );
        }
    }
}

/// The robot side of [`motor_commands`]: the planar command of twelve motor commands, each pair
/// the mean of its right and left motor (identical when a bridge sent them). An emulator with a
/// planar physics applies this.
pub fn planar_command(m: &[MotorCmd; MOTOR_SLOTS]) -> PlanarCommand {
    let mut c = PlanarCommand::default();
    for k in 0..4 {
        let (r, l) = pair_slots(k);
        let mean = |f: fn(&MotorCmd) -> f32| 0.5 * (f64::from(f(&m[r])) + f64::from(f(&m[l])));
        c.tau_n_m[k] = mean(|x| x.tau_n_m);
        c.q_des_rad[k] = mean(|x| x.q_rad);
        c.dq_des_rad_s[k] = mean(|x| x.dq_rad_s);
        c.kp_n_m_per_rad[k] = mean(|x| x.kp_n_m_per_rad);
        c.kd_n_m_s_per_rad[k] = mean(|x| x.kd_n_m_s_per_rad);
    }
    c
}

#[cfg(test)]
mod round_trip {
    use super::*;

    #[test]
    fn planar_command_round_trips_through_twelve_motors() {
        let cmd = PlanarCommand {
            tau_n_m: [1.5, -2.25, 3.0, -4.5],
            q_des_rad: [0.875, -1.75, 0.75, -1.625],
            dq_des_rad_s: [0.125, 0.25, 0.375, 0.5],
            kp_n_m_per_rad: [50.0, 51.0, 52.0, 53.0],
            kd_n_m_s_per_rad: [6.0, 7.0, 8.0, 9.5],
        };
        // Values exact in f32 come back exactly.
        assert_eq!(planar_command(&motor_commands(&cmd, 40.0, 1.0)), cmd);
    }
}
