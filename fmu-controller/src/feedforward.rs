//! The force feed-forward (10) and the torque sum (11).
//!
//! # Sign of (10)
//!
//! The forces of the MPC are ground reaction forces **on the robot** (they
//! enter (4a) with a plus sign). For a stance leg, the joint rows of the
//! full dynamics `M q̈ + h = S τ + J_cᵀ f` show that the joints produce the
//! reaction `f` by pushing the ground with `−f`: quasi-statically
//! `τ = −J_jᵀ f`, with `J_j` the world x–z Jacobian of the contact point with
//! respect to the leg's (hip, knee) angles. The paper's `J(q_j)ᵀ Rᵀ` is this
//! `J_jᵀ` (`J` in the body frame, `R` body → world, so `R J = J_j`); (10) as
//! printed has no minus sign, i.e. it reads `f` as the force the foot applies
//! to the ground. We implement
//!
//! `Δτ_MPC = −J_jᵀ (f*_MPC − f_d)` (10)
//!
//! which produces the change `f*_MPC − f_d` in the reaction on the robot; the
//! test `compensation_is_the_virtual_work_of_the_force_change` checks it
//! against finite differences of the kinematics.
//!
//! # Contact point
//!
//! The force acts on the calf at the lowest point of the foot sphere (centre
//! minus radius along world z, the contact point on a flat stone top), where
//! the plant applies it and where the gait optimiser's `τ_d` assumes it. Its
//! Jacobian is that of the calf's material point at that location.
//!
//! All torques here are **sagittal joint torques** `[front hip, front knee,
//! rear hip, rear knee]` (N m), each the sum over the left and right motors;
//! [`crate::pd::motor_commands`] halves and saturates them.

use a1_model::{JointVec, Leg, PlanarModel, Poses};
use nalgebra::{Matrix2, Vector2};

use crate::srb::{force_x_index, LegForces};

/// World position of `leg`'s contact point: the foot-sphere centre lowered by
/// the sphere radius (m).
pub fn contact_point(model: &PlanarModel, poses: &Poses, leg: Leg) -> Vector2<f64> {
    poses.foot(model, leg) - Vector2::new(0.0, model.geometry.foot_radius_m)
}

/// `J_j`: the world x–z Jacobian of `leg`'s contact point (as a point of the
/// calf) with respect to its `(hip, knee)` angles (m/rad).
pub fn contact_jacobian(model: &PlanarModel, poses: &Poses, leg: Leg) -> Matrix2<f64> {
    let j = poses.point_jacobian(model, leg.calf_body(), contact_point(model, poses, leg));
    Matrix2::new(
        j[(0, leg.hip_q())],
        j[(0, leg.knee_q())],
        j[(1, leg.hip_q())],
        j[(1, leg.knee_q())],
    )
}

/// Joint torques that make the ground push the robot with `forces`
/// (`[front x, front z, rear x, rear z]`, N) quasi-statically: `−J_jᵀ f` per leg.
pub fn joint_torques_for_reaction(
    model: &PlanarModel,
    poses: &Poses,
    forces: &LegForces,
) -> JointVec {
    let mut tau = JointVec::zeros();
    for leg in Leg::ALL {
        let c = force_x_index(leg.index());
        let f = Vector2::new(forces[c], forces[c + 1]);
        let t = -(contact_jacobian(model, poses, leg).transpose() * f);
        let k = 2 * leg.index();
        tau[k] = t.x;
        tau[k + 1] = t.y;
    }
    tau
}

/// `Δτ_MPC` of (10) at the configuration of `poses` for the MPC forces `f_mpc` and
/// the reference `f_d` (N); legs whose entries of both are zero get zero torque.
pub fn mpc_compensation(
    model: &PlanarModel,
    poses: &Poses,
    f_mpc: &LegForces,
    f_d: &LegForces,
) -> JointVec {
    joint_torques_for_reaction(model, poses, &(f_mpc - f_d))
}

/// (11): `τ_ff = Δτ_MPC + τ_d + τ_PD` (sagittal joint torques, N m).
pub fn feedforward_torque(delta_mpc: &JointVec, tau_d: &JointVec, tau_pd: &JointVec) -> JointVec {
    delta_mpc + tau_d + tau_pd
}

#[cfg(test)]
mod tests {
    use super::*;
    use a1_model::QVec;

    fn q() -> QVec {
        QVec::from([0.1, 0.28, -0.15, 0.75, -1.6, 1.05, -1.85])
    }

    #[test]
    fn compensation_is_the_virtual_work_of_the_force_change() {
        // Virtual work: for a joint displacement δq the contact point (a point
        // of the calf) moves by δp; the joints' work τ·δq must equal the work
        // −Δf·δp they do on the ground. δp by central differences of the
        // forward kinematics of that material point.
        let model = PlanarModel::nominal();
        let q = q();
        let poses = Poses::new(&model, &q);
        let f_mpc = LegForces::from([12.0, 95.0, -30.0, 140.0]);
        let f_d = LegForces::from([5.0, 80.0, -10.0, 150.0]);
        let tau = mpc_compensation(&model, &poses, &f_mpc, &f_d);
        let df = f_mpc - f_d;
        for leg in Leg::ALL {
            let b = leg.calf_body();
            let (c, s) = poses.cos_sin[b];
            let world = contact_point(&model, &poses, leg) - poses.origin[b];
            // Body-frame coordinates (inverse of a1-model's `rotate`).
            let local = Vector2::new(c * world.x - s * world.y, s * world.x + c * world.y);
            let at = |q: &QVec| Poses::new(&model, q).point(b, local);
            assert!((at(&q) - contact_point(&model, &poses, leg)).norm() < 1e-15);
            let f = Vector2::new(df[2 * leg.index()], df[2 * leg.index() + 1]);
            for (k, joint) in [leg.hip_q(), leg.knee_q()].into_iter().enumerate() {
                let h = 1e-6;
                let (mut a, mut m) = (q, q);
                a[joint] += h;
                m[joint] -= h;
                let dp = (at(&a) - at(&m)) / (2.0 * h);
                // Central differences: truncation h²|p'''| ~ 1e-13 m/rad, round-off
                // ε|p|/h ~ 1e-10 m/rad, times |Δf| ≤ 25 N: 1e-8 N m is safe.
                let virtual_work = -f.dot(&dp);
                assert!(
                    (tau[2 * leg.index() + k] - virtual_work).abs() < 1e-8,
                    "{leg:?} joint {k}"
                );
            }
        }
    }

    #[test]
    fn torque_sum_is_eleven() {
        let t = JointVec::from([1.0, -2.0, 3.0, -4.0]);
        let sum = feedforward_torque(&t, &JointVec::repeat(1.0), &JointVec::repeat(2.0));
        assert_eq!(sum, JointVec::from([4.0, 1.0, 6.0, -1.0]));
        // No force change, no compensation.
        let model = PlanarModel::nominal();
        let f = LegForces::from([3.0, 50.0, -2.0, 70.0]);
        let poses = Poses::new(&model, &q());
        assert_eq!(mpc_compensation(&model, &poses, &f, &f), JointVec::zeros());
    }
}
