//! The optimizer's generic formulation ([`gait_optimizer::model`]) against `a1-model`'s CRBA/RNEA and
//! kinematics at random states. Both are exact formulations of the same tree evaluated in
//! different operation orders, so they agree to rounding: 1e-12 relative to the magnitudes
//! involved (forces up to ~1e3 N, so ~1e-10 absolute is allowed there).

use a1_model::{Leg, PlanarModel, Poses, QVec};
use gait_optimizer::model::{GaitModel, NQ};

/// Deterministic xorshift so the test states are reproducible.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn state(&mut self) -> QVec {
        QVec::from_fn(|i, _| match i {
            0 | 1 => self.uniform(-1.0, 1.0),
            2 => self.uniform(-1.0, 1.0),
            _ => self.uniform(-2.5, 2.5),
        })
    }
}

fn arr(v: &QVec) -> [f64; NQ] {
    std::array::from_fn(|i| v[i])
}

#[test]
fn inverse_dynamics_mass_matrix_and_bias_match_a1_model() {
    let gm = GaitModel::nominal();
    let pm = PlanarModel::nominal();
    let mut rng = Rng(0x9e3779b97f4a7c15);
    for _ in 0..200 {
        let q = rng.state();
        let v = QVec::from_fn(|_, _| rng.uniform(-10.0, 10.0));
        let a = QVec::from_fn(|_, _| rng.uniform(-50.0, 50.0));
        let ours = gm.inverse_dynamics(&arr(&q), &arr(&v), &arr(&a), gm.gravity);
        let theirs = pm.inverse_dynamics(&q, &v, &a);
        let scale = theirs.amax().max(1.0);
        for i in 0..NQ {
            assert!(
                (ours[i] - theirs[i]).abs() <= 1e-12 * scale,
                "ID[{i}]: {} vs {}",
                ours[i],
                theirs[i]
            );
        }
        // M(q) column by column: ID with unit acceleration, no velocity, no gravity.
        let m = pm.mass_matrix(&q);
        for j in 0..NQ {
            let mut e = [0.0; NQ];
            e[j] = 1.0;
            let col = gm.inverse_dynamics(&arr(&q), &[0.0; NQ], &e, 0.0);
            for i in 0..NQ {
                assert!((col[i] - m[(i, j)]).abs() <= 1e-13, "M[{i},{j}]");
            }
        }
        let h = pm.bias_forces(&q, &v);
        let ours_h = gm.inverse_dynamics(&arr(&q), &arr(&v), &[0.0; NQ], gm.gravity);
        for i in 0..NQ {
            assert!(
                (ours_h[i] - h[i]).abs() <= 1e-12 * h.amax().max(1.0),
                "h[{i}]"
            );
        }
    }
}

#[test]
fn kinematics_and_contact_jacobian_match_a1_model() {
    let gm = GaitModel::nominal();
    let pm = PlanarModel::nominal();
    let mut rng = Rng(0x2545f4914f6cdd1d);
    for _ in 0..200 {
        let q = rng.state();
        let th = [q[2], q[3], q[4], q[5], q[6]];
        let pts = gm.points(&th);
        let poses = Poses::new(&pm, &q);
        let base = [q[0], q[1]];
        for (l, leg) in Leg::ALL.into_iter().enumerate() {
            let pairs = [
                (pts.hip[l], poses.hip(leg)),
                (pts.knee[l], poses.knee(leg)),
                (pts.foot[l], poses.foot(&pm, leg)),
            ];
            for (ours, theirs) in pairs {
                for k in 0..2 {
                    assert!((ours[k] + base[k] - theirs[k]).abs() < 1e-14);
                }
            }
            // J_cᵀ f of the contact point = a1-model's point Jacobian of the
            // material point at the bottom of the foot sphere.
            let foot = poses.foot(&pm, leg);
            let bottom = foot - nalgebra::Vector2::new(0.0, gm.foot_radius);
            let jac = poses.point_jacobian(&pm, leg.calf_body(), bottom);
            let f = [rng.uniform(-300.0, 300.0), rng.uniform(0.0, 600.0)];
            let gen = gm.contact_force(&th, l, f);
            let theirs = jac.transpose() * nalgebra::Vector2::new(f[0], f[1]);
            for i in 0..NQ {
                assert!((gen[i] - theirs[i]).abs() < 1e-12, "Jc^T f [{i}]");
            }
        }
    }
}
