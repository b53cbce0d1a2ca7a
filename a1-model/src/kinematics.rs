//! World-frame kinematics of the planar tree: body poses, points (hips, knees,
//! feet, link CoMs), point Jacobians `J(q)` and the velocity-product terms
//! `J̇(q, q̇) q̇` that eq. (1) needs for contact constraints.
//!
//! Everything is in world x–z coordinates. A point `p` on body `b` moves with
//! `ṗ = J_p(q) q̇`; for a revolute ancestor joint `j` the Jacobian column is
//! `ŷ × (p − o_j) = (p_z − o_jz, −(p_x − o_jx))` and for a prismatic one the
//! joint axis in world coordinates.

use nalgebra::{SMatrix, Vector2};

use crate::model::{body, Joint, Leg, PlanarModel, QVec, A1_JOINTS, A1_PARENTS, NQ};
use crate::planar::{rotate, y_cross, Xform};

/// 2×7 Jacobian of a world point's x–z velocity.
pub type PointJacobian = SMatrix<f64, 2, NQ>;

/// Absolute poses of all tree bodies for one configuration `q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Poses {
    /// Absolute body angle about +y (rad).
    pub angle: [f64; NQ],
    /// `(cos, sin)` of [`Self::angle`].
    pub cos_sin: [(f64, f64); NQ],
    /// Body frame origin in the world (m).
    pub origin: [Vector2<f64>; NQ],
}

impl Poses {
    /// Forward kinematics.
    pub fn new(model: &PlanarModel, q: &QVec) -> Self {
        Self::from_xforms(model, q, &model.joint_xforms(q))
    }

    /// Forward kinematics from precomputed [`PlanarModel::joint_xforms`] of `q`
    /// (no trigonometry: absolute orientations are composed from the joint
    /// rotations, `R(a)R(b) = R(a + b)`).
    pub fn from_xforms(model: &PlanarModel, q: &QVec, x: &[Xform; NQ]) -> Self {
        if model.is_a1_tree() {
            Self::from_xforms_on(q, x, &A1_JOINTS, &A1_PARENTS)
        } else {
            Self::from_xforms_on(q, x, &model.joints(), &model.parents())
        }
    }

    /// [`Self::from_xforms`] on the topology `joints`/`parents` (the model's own or the
    /// same as constants, see `PlanarModel::is_a1_tree`).
    #[inline(always)]
    pub(crate) fn from_xforms_on(
        q: &QVec,
        x: &[Xform; NQ],
        joints: &[Joint; NQ],
        parents: &[Option<usize>; NQ],
    ) -> Self {
        let mut angle = [0.0; NQ];
        let mut cos_sin = [(1.0, 0.0); NQ];
        let mut origin = [Vector2::zeros(); NQ];
        for i in 0..NQ {
            let (pa, (pc, ps), po) = match parents[i] {
                Some(p) => (angle[p], cos_sin[p], origin[p]),
                None => (0.0, (1.0, 0.0), Vector2::zeros()),
            };
            // The joint transform's translation is the child origin in parent
            // coordinates (placement plus any prismatic displacement).
            origin[i] = po + rotate(pc, ps, Vector2::new(x[i].px, x[i].pz));
            let (jc, js) = (x[i].c, x[i].s);
            cos_sin[i] = (pc * jc - ps * js, ps * jc + pc * js);
            angle[i] = match joints[i] {
                Joint::Ry => pa + q[i],
                _ => pa,
            };
        }
        Self {
            angle,
            cos_sin,
            origin,
        }
    }

    /// World position of the point `local` (body-frame coordinates) of body `b`.
    #[inline]
    pub fn point(&self, b: usize, local: Vector2<f64>) -> Vector2<f64> {
        let (c, s) = self.cos_sin[b];
        self.origin[b] + rotate(c, s, local)
    }

    /// Jacobian of the world point `p` rigidly attached to body `b`.
    pub fn point_jacobian(&self, model: &PlanarModel, b: usize, p: Vector2<f64>) -> PointJacobian {
        if model.is_a1_tree() {
            self.point_jacobian_on(b, p, &A1_JOINTS, &A1_PARENTS)
        } else {
            self.point_jacobian_on(b, p, &model.joints(), &model.parents())
        }
    }

    #[inline(always)]
    pub(crate) fn point_jacobian_on(
        &self,
        b: usize,
        p: Vector2<f64>,
        joints: &[Joint; NQ],
        parents: &[Option<usize>; NQ],
    ) -> PointJacobian {
        let mut j = PointJacobian::zeros();
        let mut k = Some(b);
        while let Some(i) = k {
            let col = match joints[i] {
                Joint::Ry => y_cross(p - self.origin[i]),
                Joint::Px | Joint::Pz => {
                    let (c, s) = parents[i].map_or((1.0, 0.0), |pa| self.cos_sin[pa]);
                    let axis = if joints[i] == Joint::Px {
                        Vector2::new(1.0, 0.0)
                    } else {
                        Vector2::new(0.0, 1.0)
                    };
                    rotate(c, s, axis)
                }
            };
            j[(0, i)] = col.x;
            j[(1, i)] = col.y;
            k = parents[i];
        }
        j
    }

    /// Trunk-origin position (= `(q_x, q_z)`).
    pub fn trunk_origin(&self) -> Vector2<f64> {
        self.origin[body::TRUNK]
    }

    /// Thigh (hip pitch) joint position of `leg`.
    pub fn hip(&self, leg: Leg) -> Vector2<f64> {
        self.origin[leg.thigh_body()]
    }

    /// Knee position of `leg`.
    pub fn knee(&self, leg: Leg) -> Vector2<f64> {
        self.origin[leg.calf_body()]
    }

    /// Foot sphere centre of `leg`.
    pub fn foot(&self, model: &PlanarModel, leg: Leg) -> Vector2<f64> {
        self.point(leg.calf_body(), model.geometry.foot_in_calf_m)
    }

    /// Centre of mass of body `b`, or its origin if massless.
    pub fn body_com(&self, model: &PlanarModel, b: usize) -> Vector2<f64> {
        let local = model.bodies[b].inertia.com().unwrap_or_else(Vector2::zeros);
        self.point(b, local)
    }
}

/// Body velocities and velocity-product ("bias") accelerations for `(q, q̇)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twists {
    /// Absolute angular velocity of each body about +y (rad/s).
    pub omega: [f64; NQ],
    /// World velocity of each body origin (m/s).
    pub origin_vel: [Vector2<f64>; NQ],
    /// World acceleration of each body origin when `q̈ = 0` (m/s²).
    pub origin_bias_acc: [Vector2<f64>; NQ],
}

impl Twists {
    /// Velocity kinematics on top of `poses`.
    pub fn new(model: &PlanarModel, poses: &Poses, qd: &QVec) -> Self {
        if model.is_a1_tree() {
            Self::new_on(poses, qd, &A1_JOINTS, &A1_PARENTS)
        } else {
            Self::new_on(poses, qd, &model.joints(), &model.parents())
        }
    }

    /// [`Self::new`] on the topology `joints`/`parents`.
    #[inline(always)]
    pub(crate) fn new_on(
        poses: &Poses,
        qd: &QVec,
        joints: &[Joint; NQ],
        parents: &[Option<usize>; NQ],
    ) -> Self {
        let mut omega = [0.0; NQ];
        let mut origin_vel = [Vector2::zeros(); NQ];
        let mut origin_bias_acc = [Vector2::zeros(); NQ];
        for i in 0..NQ {
            let (pw, (pc, ps), po, pv, pa) = match parents[i] {
                Some(p) => (
                    omega[p],
                    poses.cos_sin[p],
                    poses.origin[p],
                    origin_vel[p],
                    origin_bias_acc[p],
                ),
                None => (
                    0.0,
                    (1.0, 0.0),
                    Vector2::zeros(),
                    Vector2::zeros(),
                    Vector2::zeros(),
                ),
            };
            let r = poses.origin[i] - po;
            let transport = pw * y_cross(r);
            match joints[i] {
                Joint::Ry => {
                    omega[i] = pw + qd[i];
                    origin_vel[i] = pv + transport;
                    // d/dt(ω_p ŷ×r) with ω̇_p = 0: ω_p ŷ×ṙ.
                    origin_bias_acc[i] = pa + pw * y_cross(origin_vel[i] - pv);
                }
                Joint::Px | Joint::Pz => {
                    let axis = if joints[i] == Joint::Px {
                        Vector2::new(1.0, 0.0)
                    } else {
                        Vector2::new(0.0, 1.0)
                    };
                    let slide = rotate(pc, ps, axis) * qd[i];
                    omega[i] = pw;
                    origin_vel[i] = pv + transport + slide;
                    // Transport term plus the rotation of the sliding direction
                    // (Coriolis); both vanish here because the base is not rotating.
                    origin_bias_acc[i] =
                        pa + pw * y_cross(origin_vel[i] - pv) + pw * y_cross(slide);
                }
            }
        }
        Self {
            omega,
            origin_vel,
            origin_bias_acc,
        }
    }

    /// World velocity of the world point `p` attached to body `b`.
    #[inline]
    pub fn point_velocity(&self, poses: &Poses, b: usize, p: Vector2<f64>) -> Vector2<f64> {
        self.origin_vel[b] + self.omega[b] * y_cross(p - poses.origin[b])
    }

    /// `J̇ q̇` of the world point `p` attached to body `b`: its acceleration at
    /// `q̈ = 0`, the centripetal term `−ω_b² (p − o_b)` on top of the origin's.
    #[inline]
    pub fn point_bias_acceleration(
        &self,
        poses: &Poses,
        b: usize,
        p: Vector2<f64>,
    ) -> Vector2<f64> {
        let w = self.omega[b];
        self.origin_bias_acc[b] - w * w * (p - poses.origin[b])
    }
}

/// Foot quantities of one leg bundled for contact constraints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootState {
    /// Foot sphere centre (m).
    pub position: Vector2<f64>,
    /// Its velocity (m/s).
    pub velocity: Vector2<f64>,
    /// `J` (2×7).
    pub jacobian: PointJacobian,
    /// `J̇ q̇` (m/s²).
    pub bias_acceleration: Vector2<f64>,
}

impl FootState {
    /// Evaluates the foot of `leg` at `(q, q̇)`.
    pub fn new(model: &PlanarModel, poses: &Poses, twists: &Twists, leg: Leg) -> Self {
        let b = leg.calf_body();
        let p = poses.foot(model, leg);
        Self {
            position: p,
            velocity: twists.point_velocity(poses, b, p),
            jacobian: poses.point_jacobian(model, b, p),
            bias_acceleration: twists.point_bias_acceleration(poses, b, p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::idx;

    fn stand() -> QVec {
        QVec::from([0.1, 0.3, 0.0, 0.9, -1.8, 0.9, -1.8])
    }

    #[test]
    fn standing_pose_puts_feet_under_hips() {
        let m = PlanarModel::nominal();
        let p = Poses::new(&m, &stand());
        for leg in Leg::ALL {
            let foot = p.foot(&m, leg);
            let hip = p.hip(leg);
            // hip 0.9 and knee −1.8 with equal link lengths: foot straight below.
            assert!((foot.x - hip.x).abs() < 1e-15, "{leg:?}");
            let depth = 2.0 * 0.2 * 0.9_f64.cos();
            assert!((hip.y - foot.y - depth).abs() < 1e-15);
            // Knee points backward (A1 knees bend rearward).
            assert!(p.knee(leg).x < hip.x);
        }
        assert!((p.hip(Leg::Front).x - 0.283).abs() < 1e-15);
    }

    #[test]
    fn positive_pitch_lowers_the_nose_and_positive_hip_swings_foot_back() {
        let m = PlanarModel::nominal();
        let mut q = QVec::zeros();
        q[idx::PITCH] = 0.2;
        let p = Poses::new(&m, &q);
        assert!(p.hip(Leg::Front).y < 0.0 && p.hip(Leg::Rear).y > 0.0);
        let mut q = QVec::zeros();
        q[idx::FRONT_HIP] = 0.3;
        let p = Poses::new(&m, &q);
        assert!(p.foot(&m, Leg::Front).x < p.hip(Leg::Front).x);
    }

    #[test]
    fn jacobian_and_bias_match_finite_differences() {
        let m = PlanarModel::nominal();
        let q = QVec::from([0.2, 0.35, 0.15, 0.7, -1.5, 1.1, -2.0]);
        let qd = QVec::from([0.4, -0.3, 1.2, -2.0, 3.5, 1.5, -0.7]);
        let f = |q: &QVec| {
            let p = Poses::new(&m, q);
            p.foot(&m, Leg::Rear)
        };
        let poses = Poses::new(&m, &q);
        let tw = Twists::new(&m, &poses, &qd);
        let foot = FootState::new(&m, &poses, &tw, Leg::Rear);
        // Central differences: truncation O(h²)·|p'''| ≈ 1e-12, round-off
        // ≈ ε/h ≈ 2e-10, so 1e-8 is a safe bound.
        let h = 1e-6;
        for k in 0..NQ {
            let mut a = q;
            let mut b = q;
            a[k] += h;
            b[k] -= h;
            let d = (f(&a) - f(&b)) / (2.0 * h);
            assert!((d - foot.jacobian.column(k)).norm() < 1e-8, "column {k}");
        }
        assert!((foot.jacobian * qd - foot.velocity).norm() < 1e-14);
        // J̇ q̇ = d/dt (J q̇) at fixed q̇ along q(t) = q + t q̇.
        let jq = |q: &QVec| {
            let p = Poses::new(&m, q);
            let b = Leg::Rear.calf_body();
            p.point_jacobian(&m, b, p.foot(&m, Leg::Rear)) * qd
        };
        let d = (jq(&(q + qd * h)) - jq(&(q - qd * h))) / (2.0 * h);
        assert!((d - foot.bias_acceleration).norm() < 1e-7);
    }
}
