//! The A1's legs in 3D, with abduction: where each foot sphere's centre is relative to the
//! trunk, how fast the joints move it, and how fast its calf turns.
//!
//! Geometry of MuJoCo Menagerie's `unitree_a1/a1.xml` ([`a1_model::menagerie`]): hip
//! (abduction) joint at `(±0.183, ∓0.047, 0)` in the trunk frame, axis +x; thigh joint
//! `0.08505` m further out along y, axis +y; knee `0.2` m below it, axis +y; the foot centre
//! `0.2` m below the knee. Right legs (`FR`, `RR`) are at −y, left legs at +y (the mirror
//! image). So `r = h + R_x(a) (t + R_y(θ₁) (c + R_y(θ₂) d))`, with `a, θ₁, θ₂` the
//! abduction, thigh and calf motor angles in the SDK's sign (positive thigh swings the leg
//! backward, the planar model's convention).

use a1_model::menagerie::{
    CALF_BODY_POS_IN_THIGH_M, FOOT_POS_Z_IN_CALF_M, FRONT_HIP_BODY_POS_M, REAR_HIP_BODY_POS_M,
    THIGH_BODY_POS_IN_HIP_M,
};
use a1_model::motors::{motor, MOTORS};
use nalgebra::{Rotation3, Vector3};

/// Legs in the SDK's order `FR, FL, RR, RL`.
pub const LEGS: usize = 4;

/// Whether leg `leg` (SDK order) is on the right (−y) side.
pub const fn is_right(leg: usize) -> bool {
    leg % 2 == 0
}

/// The hip (abduction joint) of `leg` in the trunk frame (m).
pub fn hip_m(leg: usize) -> Vector3<f64> {
    let p = if leg < 2 {
        FRONT_HIP_BODY_POS_M
    } else {
        REAR_HIP_BODY_POS_M
    };
    // Menagerie's constants are the right legs'; the left ones are their mirror image.
    let side = if is_right(leg) { 1.0 } else { -1.0 };
    Vector3::new(p[0], side * p[1], p[2])
}

/// The thigh joint's offset from the hip along y (m), signed by side.
fn thigh_offset_m(leg: usize) -> Vector3<f64> {
    let side = if is_right(leg) { 1.0 } else { -1.0 };
    Vector3::new(
        THIGH_BODY_POS_IN_HIP_M[0],
        side * THIGH_BODY_POS_IN_HIP_M[1],
        THIGH_BODY_POS_IN_HIP_M[2],
    )
}

fn knee_m() -> Vector3<f64> {
    Vector3::from(CALF_BODY_POS_IN_THIGH_M)
}

fn foot_in_calf_m() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, FOOT_POS_Z_IN_CALF_M)
}

/// One leg's joint angles `[abduction, thigh, calf]` (rad) and rates (rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegJoints {
    /// Angles (rad).
    pub q_rad: [f64; 3],
    /// Rates (rad/s).
    pub dq_rad_s: [f64; 3],
}

impl LegJoints {
    /// Leg `leg`'s joints out of the twelve motors (SDK order).
    pub fn of(leg: usize, q_rad: &[f64; MOTORS], dq_rad_s: &[f64; MOTORS]) -> Self {
        Self {
            q_rad: [0, 1, 2].map(|j| q_rad[motor(leg, j)]),
            dq_rad_s: [0, 1, 2].map(|j| dq_rad_s[motor(leg, j)]),
        }
    }
}

/// What the joints of one leg say about its foot, in the trunk frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegState {
    /// Foot sphere centre relative to the trunk origin (m).
    pub foot_m: Vector3<f64>,
    /// Its velocity relative to the trunk from the joint rates alone (m/s).
    pub foot_velocity_m_s: Vector3<f64>,
    /// The calf's angular velocity relative to the trunk (rad/s).
    pub calf_angular_velocity_rad_s: Vector3<f64>,
}

/// Forward kinematics of leg `leg` (see the module docs).
pub fn leg_state(leg: usize, j: &LegJoints) -> LegState {
    let [a, t1, t2] = j.q_rad;
    let [da, dt1, dt2] = j.dq_rad_s;
    let ex = Vector3::x();
    let ey = Vector3::y();
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), a);
    let r1 = Rotation3::from_axis_angle(&Vector3::y_axis(), t1);
    let r2 = Rotation3::from_axis_angle(&Vector3::y_axis(), t2);
    let calf_part = r2 * foot_in_calf_m();
    let w = knee_m() + calf_part;
    let u = thigh_offset_m(leg) + r1 * w;
    // u̇: the thigh turns all of w, the knee turns the calf's part of it.
    let u_dot = dt1 * ey.cross(&(r1 * w)) + r1 * (dt2 * ey.cross(&calf_part));
    let rxu = rx * u;
    LegState {
        foot_m: hip_m(leg) + rxu,
        foot_velocity_m_s: da * ex.cross(&rxu) + rx * u_dot,
        calf_angular_velocity_rad_s: da * ex + rx * ((dt1 + dt2) * ey),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use a1_model::{FootState, Leg, PlanarModel, Poses, QVec, Twists};

    #[test]
    fn with_abduction_at_zero_it_is_the_planar_model_plus_the_hip_offsets() {
        let model = PlanarModel::nominal();
        let q = [0.9, -1.8, 0.7, -1.5];
        let dq = [1.0, -2.0, 0.5, 3.0];
        let qv = QVec::from([0.0, 0.0, 0.0, q[0], q[1], q[2], q[3]]);
        let qd = QVec::from([0.0, 0.0, 0.0, dq[0], dq[1], dq[2], dq[3]]);
        let poses = Poses::new(&model, &qv);
        let twists = Twists::new(&model, &poses, &qd);
        for leg in 0..LEGS {
            let pair = leg / 2; // FR, FL front; RR, RL rear
            let planar = FootState::new(&model, &poses, &twists, Leg::ALL[pair]);
            let s = leg_state(
                leg,
                &LegJoints {
                    q_rad: [0.0, q[2 * pair], q[2 * pair + 1]],
                    dq_rad_s: [0.0, dq[2 * pair], dq[2 * pair + 1]],
                },
            );
            let side = if is_right(leg) { -1.0 } else { 1.0 };
            assert!((s.foot_m.x - planar.position.x).abs() < 1e-12, "leg {leg}");
            assert!((s.foot_m.z - planar.position.y).abs() < 1e-12, "leg {leg}");
            assert!((s.foot_m.y - side * (0.047 + 0.08505)).abs() < 1e-12);
            assert!((s.foot_velocity_m_s.x - planar.velocity.x).abs() < 1e-12);
            assert!((s.foot_velocity_m_s.z - planar.velocity.y).abs() < 1e-12);
            assert_eq!(s.foot_velocity_m_s.y, 0.0);
        }
    }

    #[test]
    fn abduction_swings_the_foot_about_the_hip_axis() {
        // Leg straight down: the foot is 0.4 m below the thigh joint. A positive abduction of
        // the right front leg (about +x) turns −z towards +y: y grows by 0.4 sin a, z rises by
        // 0.4 (1 − cos a), and the thigh's offset turns with it.
        let a = 0.1f64;
        let s = leg_state(
            0,
            &LegJoints {
                q_rad: [a, 0.0, 0.0],
                dq_rad_s: [0.0; 3],
            },
        );
        let (sa, ca) = a.sin_cos();
        let want = Vector3::new(
            0.183,
            -0.047 + (-0.08505 * ca + 0.4 * sa),
            -0.08505 * sa - 0.4 * ca,
        );
        assert!((s.foot_m - want).norm() < 1e-12, "{:?}", s.foot_m);
    }

    #[test]
    fn the_velocities_are_the_derivatives_of_the_positions() {
        let h = 1e-6;
        for leg in 0..LEGS {
            let j = LegJoints {
                q_rad: [0.12 - 0.05 * leg as f64, 0.8, -1.6],
                dq_rad_s: [0.7, -1.3, 2.1],
            };
            let at = |s: f64| {
                leg_state(
                    leg,
                    &LegJoints {
                        q_rad: [0, 1, 2].map(|k| j.q_rad[k] + s * j.dq_rad_s[k]),
                        dq_rad_s: j.dq_rad_s,
                    },
                )
                .foot_m
            };
            let fd = (at(h) - at(-h)) / (2.0 * h);
            let v = leg_state(leg, &j).foot_velocity_m_s;
            assert!((fd - v).norm() < 1e-7, "leg {leg}: {fd:?} vs {v:?}");
        }
    }
}
