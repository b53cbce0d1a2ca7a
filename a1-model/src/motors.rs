//! The A1's twelve motors and how the sagittal model's four joint pairs map onto them.
//!
//! Motor order is the Unitree SDK's: legs `FR, FL, RR, RL`, each `abduction, thigh, calf`
//! (`_0, _1, _2` in the SDK), so motor `3 leg + joint`. The planar joints
//! `[front hip, front knee, rear hip, rear knee]` use the thigh and calf motors' axis and sign
//! (rotation about +y, Unitree URDF / MuJoCo Menagerie convention), so a pair's planar command
//! goes unchanged to its right and its left motor, and a pair's planar state is the mean of
//! the two. The abduction motors, which the planar model does not have, are held at 0 by a
//! joint PD. This is the mapping the A1Bridge FMU and the 3D plant both use; it is plain data
//! so both can share it without sharing anything else.

/// Number of motors.
pub const MOTORS: usize = 12;

/// Leg names in the SDK's order.
pub const LEG_NAMES: [&str; 4] = ["FR", "FL", "RR", "RL"];

/// Joint names of one leg, in the SDK's order.
pub const JOINT_NAMES: [&str; 3] = ["abduction", "thigh", "calf"];

/// Motor names `{leg}_{joint}` in motor order (the FMU variable suffixes).
pub const MOTOR_NAMES: [&str; MOTORS] = [
    "FR_abduction",
    "FR_thigh",
    "FR_calf",
    "FL_abduction",
    "FL_thigh",
    "FL_calf",
    "RR_abduction",
    "RR_thigh",
    "RR_calf",
    "RL_abduction",
    "RL_thigh",
    "RL_calf",
];

/// The joint each motor drives in MuJoCo Menagerie's `unitree_a1/a1.xml`, in motor order.
pub const MENAGERIE_JOINT_NAMES: [&str; MOTORS] = [
    "FR_hip_joint",
    "FR_thigh_joint",
    "FR_calf_joint",
    "FL_hip_joint",
    "FL_thigh_joint",
    "FL_calf_joint",
    "RR_hip_joint",
    "RR_thigh_joint",
    "RR_calf_joint",
    "RL_hip_joint",
    "RL_thigh_joint",
    "RL_calf_joint",
];

/// Peak motor torque of the A1 (N m), Unitree's specification and Menagerie's `forcerange`.
pub const MOTOR_TORQUE_LIMIT_N_M: f64 = 33.5;

/// Default abduction hold gain (N m/rad): a 5 N m disturbance moves the hip by 0.125 rad.
pub const DEFAULT_ABDUCTION_KP_N_M_PER_RAD: f64 = 40.0;

/// Default abduction hold damping (N m s/rad).
pub const DEFAULT_ABDUCTION_KD_N_M_S_PER_RAD: f64 = 1.0;

/// The motor of `(leg, joint)`: leg in [`LEG_NAMES`] order, joint 0 abduction, 1 thigh, 2 calf.
pub const fn motor(leg: usize, joint: usize) -> usize {
    3 * leg + joint
}

/// The abduction motors.
pub const ABDUCTION_MOTORS: [usize; 4] = [motor(0, 0), motor(1, 0), motor(2, 0), motor(3, 0)];

/// The two motors `(right, left)` of planar joint `k` (`[front hip, front knee, rear hip,
/// rear knee]`, `k < 4`).
pub const fn pair_motors(k: usize) -> (usize, usize) {
    let (right, left) = if k < 2 { (0, 1) } else { (2, 3) };
    let joint = 1 + k % 2;
    (motor(right, joint), motor(left, joint))
}

/// The legs `(right, left)` of sagittal foot `f` (0 front, 1 rear), in [`LEG_NAMES`] order.
pub const fn pair_legs(f: usize) -> (usize, usize) {
    if f == 0 {
        (0, 1)
    } else {
        (2, 3)
    }
}

/// One motor's low-level command as the A1's driver takes it: a torque and a joint PD that the
/// driver closes itself, `τ = τ_cmd + K_p (q_d − q) + K_d (q̇_d − q̇)`, before saturation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorCommand {
    /// `τ_cmd` (N m).
    pub tau_n_m: f64,
    /// `q_d` (rad).
    pub q_des_rad: f64,
    /// `q̇_d` (rad/s).
    pub dq_des_rad_s: f64,
    /// `K_p` (N m/rad).
    pub kp_n_m_per_rad: f64,
    /// `K_d` (N m s/rad).
    pub kd_n_m_s_per_rad: f64,
}

impl MotorCommand {
    /// A joint PD holding `q_des_rad` at rest, no feed-forward torque.
    pub const fn hold(q_des_rad: f64, kp_n_m_per_rad: f64, kd_n_m_s_per_rad: f64) -> Self {
        Self {
            tau_n_m: 0.0,
            q_des_rad,
            dq_des_rad_s: 0.0,
            kp_n_m_per_rad,
            kd_n_m_s_per_rad,
        }
    }

    /// The driver's torque at joint angle `q_rad` and rate `dq_rad_s`, before saturation (N m).
    #[inline]
    pub fn torque_n_m(&self, q_rad: f64, dq_rad_s: f64) -> f64 {
        self.tau_n_m
            + self.kp_n_m_per_rad * (self.q_des_rad - q_rad)
            + self.kd_n_m_s_per_rad * (self.dq_des_rad_s - dq_rad_s)
    }

    /// [`Self::torque_n_m`] clipped to ±`limit_n_m` (a NaN stays NaN: callers check inputs).
    #[inline]
    pub fn saturated_torque_n_m(&self, q_rad: f64, dq_rad_s: f64, limit_n_m: f64) -> f64 {
        self.torque_n_m(q_rad, dq_rad_s)
            .clamp(-limit_n_m, limit_n_m)
    }

    /// The fields with their names, for checks that must name the offending one.
    pub fn fields(&self) -> [(&'static str, f64); 5] {
        [
            ("tau", self.tau_n_m),
            ("q_des", self.q_des_rad),
            ("dq_des", self.dq_des_rad_s),
            ("kp", self.kp_n_m_per_rad),
            ("kd", self.kd_n_m_s_per_rad),
        ]
    }
}

/// A planar command, per motor of each pair `[front hip, front knee, rear hip, rear knee]`.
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

impl PlanarCommand {
    /// Planar joint `k`'s command as one motor's.
    pub fn pair(&self, k: usize) -> MotorCommand {
        MotorCommand {
            tau_n_m: self.tau_n_m[k],
            q_des_rad: self.q_des_rad[k],
            dq_des_rad_s: self.dq_des_rad_s[k],
            kp_n_m_per_rad: self.kp_n_m_per_rad[k],
            kd_n_m_s_per_rad: self.kd_n_m_s_per_rad[k],
        }
    }
}

/// The twelve motor commands of a planar command: each pair's command to its right and left
/// motor, the abduction motors held at 0 by the PD `abduction_kp`, `abduction_kd`.
pub fn from_planar(
    cmd: &PlanarCommand,
    abduction_kp_n_m_per_rad: f64,
    abduction_kd_n_m_s_per_rad: f64,
) -> [MotorCommand; MOTORS] {
    let mut out = [MotorCommand::default(); MOTORS];
    for k in 0..4 {
        let (r, l) = pair_motors(k);
        out[r] = cmd.pair(k);
        out[l] = cmd.pair(k);
    }
    for a in ABDUCTION_MOTORS {
        out[a] = MotorCommand::hold(0.0, abduction_kp_n_m_per_rad, abduction_kd_n_m_s_per_rad);
    }
    out
}

/// The four planar joints' values of a per-motor quantity (angle, rate, torque): the mean of
/// each pair's right and left motor.
pub fn planar_means(per_motor: &[f64; MOTORS]) -> [f64; 4] {
    core::array::from_fn(|k| {
        let (r, l) = pair_motors(k);
        0.5 * (per_motor[r] + per_motor[l])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_motor_order() {
        for (leg, leg_name) in LEG_NAMES.iter().enumerate() {
            for (joint, joint_name) in JOINT_NAMES.iter().enumerate() {
                let m = motor(leg, joint);
                assert_eq!(MOTOR_NAMES[m], format!("{leg_name}_{joint_name}"));
                assert!(MENAGERIE_JOINT_NAMES[m].starts_with(leg_name));
            }
        }
        assert_eq!(pair_motors(0), (1, 4));
        assert_eq!(pair_motors(1), (2, 5));
        assert_eq!(pair_motors(2), (7, 10));
        assert_eq!(pair_motors(3), (8, 11));
        assert_eq!(ABDUCTION_MOTORS, [0, 3, 6, 9]);
    }

    #[test]
    fn a_planar_command_drives_both_sides_and_holds_abduction() {
        let cmd = PlanarCommand {
            tau_n_m: [1.0, 2.0, 3.0, 4.0],
            q_des_rad: [0.9, -1.8, 0.8, -1.7],
            dq_des_rad_s: [0.1, 0.2, 0.3, 0.4],
            kp_n_m_per_rad: [50.0, 60.0, 70.0, 80.0],
            kd_n_m_s_per_rad: [1.0, 2.0, 3.0, 4.0],
        };
        let m = from_planar(&cmd, 40.0, 1.0);
        for k in 0..4 {
            let (r, l) = pair_motors(k);
            assert_eq!(m[r], cmd.pair(k));
            assert_eq!(m[l], cmd.pair(k));
        }
        for a in ABDUCTION_MOTORS {
            assert_eq!(m[a], MotorCommand::hold(0.0, 40.0, 1.0));
        }
        let q: [f64; MOTORS] = core::array::from_fn(|i| i as f64);
        assert_eq!(planar_means(&q), [2.5, 3.5, 8.5, 9.5]);
    }

    #[test]
    fn the_driver_torque_is_the_pd_law_then_the_clip() {
        let c = MotorCommand {
            tau_n_m: 1.0,
            q_des_rad: 0.5,
            dq_des_rad_s: 1.0,
            kp_n_m_per_rad: 10.0,
            kd_n_m_s_per_rad: 2.0,
        };
        assert_eq!(c.torque_n_m(0.25, 0.5), 1.0 + 2.5 + 1.0);
        assert_eq!(c.saturated_torque_n_m(-10.0, 0.0, 33.5), 33.5);
        assert_eq!(c.saturated_torque_n_m(10.0, 0.0, 33.5), -33.5);
    }
}
