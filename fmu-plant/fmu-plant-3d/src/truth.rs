//! The plant's exact signals at a communication point ([`Truth3d`]) and their sagittal
//! projections (what A1Plant's outputs mean in 3D).
//!
//! Positions, orientations and velocities are of the current state. Contact flags and forces,
//! the stone indices and the applied torques are those of the last MuJoCo step (the forces the
//! plant actually applied to reach this state, as A1Plant reports them); `collision` and
//! `max_penetration_m` cover the whole last communication step; the accelerometer is the mean
//! over the last 1 ms.

use a1_model::motors::{pair_legs, planar_means, MOTORS};

/// One foot.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootTruth {
    /// Foot sphere centre, world (m).
    pub position_m: [f64; 3],
    /// Foot sphere centre velocity, world (m/s).
    pub velocity_m_s: [f64; 3],
    /// Touching a stone or the floor (an active MuJoCo contact: penetrating or carrying force).
    pub contact: bool,
    /// Force of the terrain on the foot, world (N).
    pub force_n: [f64; 3],
    /// The stone it touches (the contact with the largest normal force), if any.
    pub stone: Option<usize>,
}

/// Everything the plant knows about itself at a communication point, exact (no sensor noise).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Truth3d {
    /// Simulation time (s): MuJoCo steps × timestep.
    pub time_s: f64,
    /// Trunk-origin position, world (m).
    pub base_position_m: [f64; 3],
    /// Trunk orientation quaternion `(w, x, y, z)`, body to world.
    pub base_quat_wxyz: [f64; 4],
    /// ZYX Euler angles `(roll, pitch, yaw)` of the trunk (rad).
    pub base_rpy_rad: [f64; 3],
    /// Time derivatives of [`Self::base_rpy_rad`] (rad/s).
    pub base_rpy_rate_rad_s: [f64; 3],
    /// Trunk-origin velocity, world frame (m/s).
    pub base_velocity_world_m_s: [f64; 3],
    /// Trunk-origin velocity in the trunk frame (m/s).
    pub base_velocity_body_m_s: [f64; 3],
    /// Trunk angular velocity, world frame (rad/s).
    pub base_angular_velocity_world_rad_s: [f64; 3],
    /// Trunk angular velocity in the trunk frame (rad/s): what a gyroscope reads.
    pub base_angular_velocity_body_rad_s: [f64; 3],
    /// Specific force at the trunk origin in the trunk frame, `Rᵀ (a − g)` (m/s²): the mean
    /// over the MuJoCo steps of the last 1 ms, each in the trunk frame of its step (an IMU's
    /// oversampling, as A1Plant's); `(0, 0, +9.81)` at rest and level. Before the first step,
    /// the initial state's instantaneous value.
    pub accelerometer_m_s2: [f64; 3],
    /// Joint angles, motor order (rad).
    pub joint_angles_rad: [f64; MOTORS],
    /// Joint rates, motor order (rad/s).
    pub joint_rates_rad_s: [f64; MOTORS],
    /// Motor torques after saturation in the last MuJoCo step, motor order (N m).
    pub applied_torques_n_m: [f64; MOTORS],
    /// Feet FR, FL, RR, RL.
    pub feet: [FootTruth; 4],
    /// Whole-body CoM, world (m).
    pub com_m: [f64; 3],
    /// Whole-body CoM velocity, world (m/s).
    pub com_velocity_m_s: [f64; 3],
    /// A robot geom other than a foot touched a stone or the floor during the last
    /// communication step.
    pub collision: bool,
    /// Latched: a robot geom touched the floor, the trunk origin went below the lowest stone
    /// top, or the trunk turned over (its z axis pointing down: |pitch| or |roll| past 90°).
    pub fallen: bool,
    /// Deepest robot–terrain penetration during the last communication step (m).
    pub max_penetration_m: f64,
}

/// The sagittal view of a [`Truth3d`]: A1Plant's outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sagittal {
    /// `[front hip, front knee, rear hip, rear knee]`: mean of the pair (rad).
    pub joint_angles_rad: [f64; 4],
    /// Mean rates (rad/s).
    pub joint_rates_rad_s: [f64; 4],
    /// Mean applied torques (N m).
    pub applied_torques_n_m: [f64; 4],
    /// Front and rear: mean of the pair's foot centres, world `(x, z)` (m).
    pub foot_positions_m: [[f64; 2]; 2],
    /// Mean of the pair's foot velocities, world `(x, z)` (m/s).
    pub foot_velocities_m_s: [[f64; 2]; 2],
    /// Either foot of the pair in contact.
    pub foot_contact: [bool; 2],
    /// The pair's summed terrain forces, world `(x, z)` (N).
    pub foot_forces_n: [[f64; 2]; 2],
    /// The stone under the pair's foot with the larger normal force, −1 if none.
    pub foot_stone_index: [i32; 2],
}

impl Truth3d {
    /// Sagittal projections, as A1Plant defines its outputs.
    pub fn sagittal(&self) -> Sagittal {
        let mut s = Sagittal {
            joint_angles_rad: planar_means(&self.joint_angles_rad),
            joint_rates_rad_s: planar_means(&self.joint_rates_rad_s),
            applied_torques_n_m: planar_means(&self.applied_torques_n_m),
            ..Sagittal::default()
        };
        for f in 0..2 {
            let (r, l) = pair_legs(f);
            let (a, b) = (&self.feet[r], &self.feet[l]);
            s.foot_positions_m[f] = [
                0.5 * (a.position_m[0] + b.position_m[0]),
                0.5 * (a.position_m[2] + b.position_m[2]),
            ];
            s.foot_velocities_m_s[f] = [
                0.5 * (a.velocity_m_s[0] + b.velocity_m_s[0]),
                0.5 * (a.velocity_m_s[2] + b.velocity_m_s[2]),
            ];
            s.foot_contact[f] = a.contact || b.contact;
            s.foot_forces_n[f] = [a.force_n[0] + b.force_n[0], a.force_n[2] + b.force_n[2]];
            let normal = |x: &FootTruth| {
                if x.stone.is_some() {
                    x.force_n[2]
                } else {
                    f64::MIN
                }
            };
            let stone = if normal(a) >= normal(b) {
                a.stone
            } else {
                b.stone
            };
            s.foot_stone_index[f] = stone.and_then(|i| i32::try_from(i).ok()).unwrap_or(-1);
        }
        s
    }
}

/// ZYX Euler angles `(roll, pitch, yaw)` of the unit quaternion `(w, x, y, z)`.
pub fn rpy_of_quat(q: &[f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = *q;
    let roll = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let pitch = (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin();
    let yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    [roll, pitch, yaw]
}

/// Time derivatives of the ZYX Euler angles `rpy` for the body-frame angular velocity
/// `omega_body` (singular at |pitch| = 90°, where yaw and roll are not defined).
pub fn rpy_rates(rpy: &[f64; 3], omega_body: &[f64; 3]) -> [f64; 3] {
    let (sr, cr) = rpy[0].sin_cos();
    let cp = rpy[1].cos();
    let tp = rpy[1].tan();
    let [p, q, r] = *omega_body;
    [
        p + (sr * q + cr * r) * tp,
        cr * q - sr * r,
        (sr * q + cr * r) / cp,
    ]
}

/// The rotation matrix (row-major, body to world) of the unit quaternion `(w, x, y, z)`.
pub fn mat_of_quat(q: &[f64; 4]) -> [f64; 9] {
    let [w, x, y, z] = *q;
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

/// `R v` for a row-major 3×3 `r`.
pub fn mul(r: &[f64; 9], v: &[f64; 3]) -> [f64; 3] {
    [
        r[0] * v[0] + r[1] * v[1] + r[2] * v[2],
        r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
        r[6] * v[0] + r[7] * v[1] + r[8] * v[2],
    ]
}

/// `Rᵀ v` for a row-major 3×3 `r`.
pub fn mul_t(r: &[f64; 9], v: &[f64; 3]) -> [f64; 3] {
    [
        r[0] * v[0] + r[3] * v[1] + r[6] * v[2],
        r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
        r[2] * v[0] + r[5] * v[1] + r[8] * v[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_angles_round_trip_through_the_quaternion() {
        let (roll, pitch, yaw) = (0.1_f64, -0.4_f64, 2.0_f64);
        let (sr, cr) = (0.5 * roll).sin_cos();
        let (sp, cp) = (0.5 * pitch).sin_cos();
        let (sy, cy) = (0.5 * yaw).sin_cos();
        // q = q_z(yaw) q_y(pitch) q_x(roll).
        let q = [
            cy * cp * cr + sy * sp * sr,
            cy * cp * sr - sy * sp * cr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
        ];
        let rpy = rpy_of_quat(&q);
        for (a, b) in rpy.iter().zip([roll, pitch, yaw]) {
            assert!((a - b).abs() < 1e-14, "{rpy:?}");
        }
        // A pure pitch rate about the body y axis at zero roll is the pitch rate.
        let rates = rpy_rates(&[0.0, 0.3, 0.0], &[0.0, 1.5, 0.0]);
        assert_eq!(rates, [0.0, 1.5, 0.0]);
        let r = mat_of_quat(&q);
        let v = [0.3, -0.2, 0.9];
        let back = mul_t(&r, &mul(&r, &v));
        for k in 0..3 {
            assert!((back[k] - v[k]).abs() < 1e-15);
        }
    }
}
