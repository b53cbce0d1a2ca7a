//! Rigid-body dynamics of the planar tree (paper eq. (1)):
//!
//! `M(q) q̈ + C(q, q̇) q̇ + g(q) = S τ + J_cᵀ f_c`
//!
//! * [`PlanarModel::mass_matrix`]: composite-rigid-body algorithm (CRBA);
//! * [`PlanarModel::bias_forces`]: `h = C q̇ + g` by the recursive Newton–Euler
//!   algorithm (RNEA) with `q̈ = 0`;
//! * [`PlanarModel::forward_dynamics`]: `q̈ = M⁻¹ (Q − h)` by Cholesky;
//! * [`PlanarModel::constrained_dynamics`]: eq. (1) with stance feet held
//!   (`J_c q̈ + J̇_c q̇ = 0`), solved for `q̈` and `f_c`.
//!
//! All on fixed-size stack types: no heap allocation.

use nalgebra::{Cholesky, SMatrix, SVector, Vector2};
use thiserror::Error;

use crate::kinematics::{FootState, Poses, Twists};
use crate::model::{Joint, Leg, PlanarModel, QMat, QVec, A1_JOINTS, A1_PARENTS, NQ};
use crate::planar::{Force, Inertia, Motion, Xform};

/// Numerical failure of a dynamics solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Error)]
pub enum DynamicsError {
    /// `M(q)` was not numerically positive definite (non-finite state or
    /// degenerate parameters).
    #[error("mass matrix is not positive definite")]
    MassMatrixNotPositiveDefinite,
    /// The contact Delassus matrix `J M⁻¹ Jᵀ` is singular (e.g. a stance leg
    /// fully stretched).
    #[error("contact constraint matrix is singular")]
    SingularContactConstraint,
}

/// Which feet are held by eq. (1)'s contact constraints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stance {
    /// Front feet on the ground.
    pub front: bool,
    /// Rear feet on the ground.
    pub rear: bool,
}

impl Stance {
    /// Flight phase.
    pub const FLIGHT: Stance = Stance {
        front: false,
        rear: false,
    };
    /// Both legs on the ground.
    pub const DOUBLE: Stance = Stance {
        front: true,
        rear: true,
    };

    /// Whether `leg` is in stance.
    pub fn has(self, leg: Leg) -> bool {
        match leg {
            Leg::Front => self.front,
            Leg::Rear => self.rear,
        }
    }
}

/// Result of [`PlanarModel::constrained_dynamics`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstrainedSolution {
    /// Generalised accelerations.
    pub qdd: QVec,
    /// World contact forces on the feet `[front, rear]` (N, sagittal pair
    /// total); zero for legs not in stance.
    pub foot_forces: [Vector2<f64>; 2],
}

impl PlanarModel {
    /// Parent→child transforms of all bodies for configuration `q`. This is
    /// where all trigonometry of a configuration happens (one `sin_cos` per
    /// revolute joint); [`Poses::from_xforms`] and
    /// [`Self::mass_matrix_and_bias_from`] reuse it.
    #[inline]
    pub fn joint_xforms(&self, q: &QVec) -> [Xform; NQ] {
        if self.is_a1_tree() {
            self.joint_xforms_on(q, &A1_JOINTS)
        } else {
            self.joint_xforms_on(q, &self.joints())
        }
    }

    #[inline(always)]
    fn joint_xforms_on(&self, q: &QVec, joints: &[Joint; NQ]) -> [Xform; NQ] {
        let mut x = [Xform::IDENTITY; NQ];
        for (i, b) in self.bodies.iter().enumerate() {
            x[i] = joints[i].xform(q[i], b.placement);
        }
        x
    }

    /// Joint-space mass matrix `M(q)` (CRBA), including armature.
    pub fn mass_matrix(&self, q: &QVec) -> QMat {
        let x = self.joint_xforms(q);
        self.crba(&x)
    }

    fn crba(&self, x: &[Xform; NQ]) -> QMat {
        if self.is_a1_tree() {
            self.crba_on(x, &A1_JOINTS, &A1_PARENTS)
        } else {
            self.crba_on(x, &self.joints(), &self.parents())
        }
    }

    /// CRBA on the topology `joints`/`parents` (the bodies' own, or the same as compile-time
    /// constants so that it unrolls; see [`PlanarModel::is_a1_tree`]).
    #[inline(always)]
    fn crba_on(
        &self,
        x: &[Xform; NQ],
        joints: &[Joint; NQ],
        parents: &[Option<usize>; NQ],
    ) -> QMat {
        let mut ic: [Inertia; NQ] = core::array::from_fn(|i| self.bodies[i].inertia);
        for i in (0..NQ).rev() {
            if let Some(p) = parents[i] {
                let child = ic[i].to_parent(&x[i]);
                ic[p] += child;
            }
        }
        let mut m = QMat::zeros();
        for i in 0..NQ {
            let mut f = ic[i].mul(joints[i].subspace());
            m[(i, i)] = joints[i].project(f) + self.armature[i];
            let mut j = i;
            while let Some(p) = parents[j] {
                f = x[j].apply_transpose(f);
                j = p;
                let v = joints[j].project(f);
                m[(i, j)] = v;
                m[(j, i)] = v;
            }
        }
        m
    }

    /// Inverse dynamics `M q̈ + C q̇ + g` (RNEA). Armature is included as a
    /// diagonal rotor inertia.
    pub fn inverse_dynamics(&self, q: &QVec, qd: &QVec, qdd: &QVec) -> QVec {
        let x = self.joint_xforms(q);
        self.rnea(&x, qd, qdd, self.gravity_m_s2)
    }

    /// Bias forces `h(q, q̇) = C(q, q̇) q̇ + g(q)`.
    pub fn bias_forces(&self, q: &QVec, qd: &QVec) -> QVec {
        self.inverse_dynamics(q, qd, &QVec::zeros())
    }

    /// Gravity forces `g(q)` alone.
    pub fn gravity_forces(&self, q: &QVec) -> QVec {
        self.inverse_dynamics(q, &QVec::zeros(), &QVec::zeros())
    }

    fn rnea(&self, x: &[Xform; NQ], qd: &QVec, qdd: &QVec, gravity: f64) -> QVec {
        if self.is_a1_tree() {
            self.rnea_on(x, qd, qdd, gravity, &A1_JOINTS, &A1_PARENTS)
        } else {
            self.rnea_on(x, qd, qdd, gravity, &self.joints(), &self.parents())
        }
    }

    /// RNEA on the topology `joints`/`parents` (see [`Self::crba_on`]).
    #[inline(always)]
    fn rnea_on(
        &self,
        x: &[Xform; NQ],
        qd: &QVec,
        qdd: &QVec,
        gravity: f64,
        joints: &[Joint; NQ],
        parents: &[Option<usize>; NQ],
    ) -> QVec {
        // Gravity enters as an upward acceleration of the world (Featherstone's
        // a₀ = −a_g), so no body needs a separate weight term.
        let world_acc = Motion::new(0.0, 0.0, gravity);
        let mut v = [Motion::ZERO; NQ];
        let mut a = [Motion::ZERO; NQ];
        let mut f = [Force::ZERO; NQ];
        for i in 0..NQ {
            let s = joints[i].subspace();
            let (vp, ap) = match parents[i] {
                Some(p) => (v[p], a[p]),
                None => (Motion::ZERO, world_acc),
            };
            let vj = s.scale(qd[i]);
            v[i] = x[i].apply(vp) + vj;
            a[i] = x[i].apply(ap) + s.scale(qdd[i]) + v[i].cross_motion(vj);
            let inertia = &self.bodies[i].inertia;
            f[i] = inertia.mul(a[i]) + v[i].cross_force(inertia.mul(v[i]));
        }
        let mut tau = QVec::zeros();
        for i in (0..NQ).rev() {
            tau[i] = joints[i].project(f[i]) + self.armature[i] * qdd[i];
            if let Some(p) = parents[i] {
                let fp = x[i].apply_transpose(f[i]);
                f[p] += fp;
            }
        }
        tau
    }

    /// `M(q)` and `h(q, q̇)` together, sharing the joint transforms.
    pub fn mass_matrix_and_bias(&self, q: &QVec, qd: &QVec) -> (QMat, QVec) {
        self.mass_matrix_and_bias_from(&self.joint_xforms(q), qd)
    }

    /// [`Self::mass_matrix_and_bias`] from precomputed [`Self::joint_xforms`].
    pub fn mass_matrix_and_bias_from(&self, x: &[Xform; NQ], qd: &QVec) -> (QMat, QVec) {
        (
            self.crba(x),
            self.rnea(x, qd, &QVec::zeros(), self.gravity_m_s2),
        )
    }

    /// Unconstrained forward dynamics `q̈ = M⁻¹ (Q − h)` for the generalised
    /// force `Q` (`S τ + J_cᵀ f + ...`).
    pub fn forward_dynamics(
        &self,
        q: &QVec,
        qd: &QVec,
        generalized_force: &QVec,
    ) -> Result<QVec, DynamicsError> {
        let (m, h) = self.mass_matrix_and_bias(q, qd);
        crate::linalg::cholesky_solve(&m, &(generalized_force - h))
            .ok_or(DynamicsError::MassMatrixNotPositiveDefinite)
    }

    /// Eq. (1): forward dynamics with the feet of `stance` held fixed,
    /// returning `q̈` and the contact forces. With `Jc` the stacked stance-foot
    /// Jacobians, `(Jc M⁻¹ Jcᵀ) f = −J̇c q̇ − Jc M⁻¹ (Q − h)` and
    /// `q̈ = M⁻¹ (Q − h + Jcᵀ f)`.
    pub fn constrained_dynamics(
        &self,
        q: &QVec,
        qd: &QVec,
        generalized_force: &QVec,
        stance: Stance,
    ) -> Result<ConstrainedSolution, DynamicsError> {
        let (m, h) = self.mass_matrix_and_bias(q, qd);
        let chol = Cholesky::new(m).ok_or(DynamicsError::MassMatrixNotPositiveDefinite)?;
        let free = chol.solve(&(generalized_force - h));
        let poses = Poses::new(self, q);
        let twists = Twists::new(self, &poses, qd);
        // Fixed 4-row system; rows of swing legs become identity rows with zero
        // right-hand side so the solve stays fixed-size.
        let mut jc = SMatrix::<f64, 4, NQ>::zeros();
        let mut rhs = SVector::<f64, 4>::zeros();
        for leg in Leg::ALL {
            if stance.has(leg) {
                let foot = FootState::new(self, &poses, &twists, leg);
                let r = 2 * leg.index();
                jc.fixed_rows_mut::<2>(r).copy_from(&foot.jacobian);
                let acc_free = foot.jacobian * free + foot.bias_acceleration;
                rhs[r] = -acc_free.x;
                rhs[r + 1] = -acc_free.y;
            }
        }
        let minv_jt = chol.solve(&jc.transpose());
        let mut delassus = jc * minv_jt;
        for leg in Leg::ALL {
            if !stance.has(leg) {
                let r = 2 * leg.index();
                delassus[(r, r)] = 1.0;
                delassus[(r + 1, r + 1)] = 1.0;
            }
        }
        let f = Cholesky::new(delassus)
            .ok_or(DynamicsError::SingularContactConstraint)?
            .solve(&rhs);
        let qdd = free + minv_jt * f;
        Ok(ConstrainedSolution {
            qdd,
            foot_forces: [Vector2::new(f[0], f[1]), Vector2::new(f[2], f[3])],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::idx;

    fn state() -> (QVec, QVec) {
        (
            QVec::from([0.05, 0.3, 0.1, 0.8, -1.6, 1.0, -1.9]),
            QVec::from([0.3, -0.2, 0.5, 1.0, -2.0, -0.5, 1.5]),
        )
    }

    /// The compile-time topology (unrolled) and the one read from the bodies at run time give
    /// the same bits: same operations in the same order, only the branches differ.
    #[test]
    fn compile_time_topology_is_bit_identical_to_run_time_topology() {
        use core::hint::black_box;
        let m = PlanarModel::nominal();
        assert!(m.is_a1_tree());
        let (joints, parents) = (black_box(m.joints()), black_box(m.parents()));
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut r = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
        };
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for _ in 0..200 {
            let q = QVec::from_fn(|_, _| r());
            let qd = QVec::from_fn(|_, _| 4.0 * r());
            let qdd = QVec::from_fn(|_, _| 10.0 * r());
            let x = m.joint_xforms(&q);
            let xr = m.joint_xforms_on(&q, &joints);
            assert_eq!(x, xr);
            let a = m.crba(&x);
            let b = m.crba_on(&x, &joints, &parents);
            assert_eq!(bits(a.as_slice()), bits(b.as_slice()));
            let a = m.rnea(&x, &qd, &qdd, m.gravity_m_s2);
            let b = m.rnea_on(&x, &qd, &qdd, m.gravity_m_s2, &joints, &parents);
            assert_eq!(bits(a.as_slice()), bits(b.as_slice()));
            let a = m.rnea(&x, &qd, &QVec::zeros(), m.gravity_m_s2);
            let b = m.rnea_on(&x, &qd, &QVec::zeros(), m.gravity_m_s2, &joints, &parents);
            assert_eq!(bits(a.as_slice()), bits(b.as_slice()));
            let (pa, pb) = (
                Poses::from_xforms(&m, &q, &x),
                Poses::from_xforms_on(&q, &x, &joints, &parents),
            );
            let flat = |p: &Poses| {
                let mut v = p.angle.to_vec();
                for i in 0..NQ {
                    v.extend([p.cos_sin[i].0, p.cos_sin[i].1, p.origin[i].x, p.origin[i].y]);
                }
                v
            };
            assert_eq!(bits(&flat(&pa)), bits(&flat(&pb)));
            let (ta, tb) = (
                Twists::new(&m, &pa, &qd),
                Twists::new_on(&pa, &qd, &joints, &parents),
            );
            for i in 0..NQ {
                assert_eq!(ta.omega[i].to_bits(), tb.omega[i].to_bits());
                assert_eq!(
                    bits(ta.origin_vel[i].as_slice()),
                    bits(tb.origin_vel[i].as_slice())
                );
                assert_eq!(
                    bits(ta.origin_bias_acc[i].as_slice()),
                    bits(tb.origin_bias_acc[i].as_slice())
                );
            }
            let p = Vector2::new(r(), r());
            for b in 0..NQ {
                let ja = pa.point_jacobian(&m, b, p);
                let jb = pa.point_jacobian_on(b, p, &joints, &parents);
                assert_eq!(bits(ja.as_slice()), bits(jb.as_slice()));
            }
        }
    }

    #[test]
    fn mass_matrix_is_spd_and_matches_inverse_dynamics_columns() {
        let m = PlanarModel::nominal();
        let (q, qd) = state();
        let mm = m.mass_matrix(&q);
        assert!((mm - mm.transpose()).norm() < 1e-15);
        assert!(Cholesky::new(mm).is_some());
        // RNEA is linear in q̈: M e_k = ID(q, q̇, e_k) − h.
        let h = m.bias_forces(&q, &qd);
        for k in 0..NQ {
            let mut e = QVec::zeros();
            e[k] = 1.0;
            let col = m.inverse_dynamics(&q, &qd, &e) - h;
            assert!((col - mm.column(k)).norm() < 1e-13, "column {k}");
        }
        // Top-left translational block is the total mass.
        assert!((mm[(0, 0)] - 12.453).abs() < 1e-12 && (mm[(1, 1)] - 12.453).abs() < 1e-12);
    }

    #[test]
    fn gravity_force_is_weight_on_z() {
        let m = PlanarModel::nominal();
        let (q, _) = state();
        let g = m.gravity_forces(&q);
        assert!(g[idx::X].abs() < 1e-13);
        assert!((g[idx::Z] - 12.453 * 9.81).abs() < 1e-11);
    }

    #[test]
    fn free_fall_accelerates_at_g() {
        let m = PlanarModel::nominal();
        let (q, _) = state();
        let qdd = m
            .forward_dynamics(&q, &QVec::zeros(), &QVec::zeros())
            .expect("spd");
        assert!((qdd[idx::Z] + 9.81).abs() < 1e-12);
        assert!(qdd[idx::X].abs() < 1e-12);
        for k in idx::PITCH..NQ {
            assert!(qdd[k].abs() < 1e-11);
        }
    }

    #[test]
    fn constrained_dynamics_holds_stance_feet() {
        let m = PlanarModel::nominal();
        let (q, qd) = state();
        let mut tau = QVec::zeros();
        tau[idx::FRONT_KNEE] = 20.0;
        tau[idx::REAR_HIP] = -10.0;
        for stance in [
            Stance::DOUBLE,
            Stance {
                front: true,
                rear: false,
            },
            Stance::FLIGHT,
        ] {
            let sol = m
                .constrained_dynamics(&q, &qd, &tau, stance)
                .expect("solvable");
            let poses = Poses::new(&m, &q);
            let tw = Twists::new(&m, &poses, &qd);
            let mut qf = tau;
            for leg in Leg::ALL {
                let foot = FootState::new(&m, &poses, &tw, leg);
                let acc = foot.jacobian * sol.qdd + foot.bias_acceleration;
                if stance.has(leg) {
                    assert!(acc.norm() < 1e-10, "{leg:?} foot accelerates: {acc}");
                } else {
                    assert_eq!(sol.foot_forces[leg.index()], Vector2::zeros());
                }
                qf += foot.jacobian.transpose() * sol.foot_forces[leg.index()];
            }
            // Same q̈ as unconstrained dynamics with those forces applied.
            let free = m.forward_dynamics(&q, &qd, &qf).expect("spd");
            assert!((free - sol.qdd).norm() < 1e-10);
        }
    }
}
