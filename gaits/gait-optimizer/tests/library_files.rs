//! Verification of every stored gait independent of the optimizer: its
//! torques and forces are pushed through `a1-model`'s own dynamics (CRBA/RNEA,
//! point Jacobians, forward dynamics) with the files' central-difference
//! semantics (`gaits::gait`), and every limit (2g)–(2k) is checked.
//!
//! Tolerances: the optimizer's rows are satisfied to `tol_feas` = 1e-8 in their
//! scaled units (dynamics rows divided by the weight m g, kinematic rows by dt,
//! foot rows in metres), so the physical defects are bounded by 1e-8·m g
//! (≈ 1.2e-6 N) for eq. (1), 1e-8·dt for the position update and 1e-8 m for the
//! feet; round-off between the two dynamics implementations is below 1e-10.

mod common;

use a1_model::{A1Params, Leg, PlanarModel, Poses, QVec};
use gait_optimizer::model::{GaitModel, NQ};
use gait_optimizer::problem::StandingPose;
use gaits::gait::{GaitKind, INTEGRATION};
use nalgebra::{SymmetricEigen, Vector2};

const TOL_FEAS: f64 = 1e-8;

fn qv(a: &[f64; NQ]) -> QVec {
    QVec::from_column_slice(a)
}

#[test]
fn stored_gaits_satisfy_a1_model_dynamics_at_every_knot() {
    let pm = PlanarModel::nominal();
    let gm = GaitModel::nominal();
    let weight = gm.weight();
    let r = pm.geometry.foot_radius_m;
    for (name, g) in common::stored_gaits() {
        assert!(
            g.solver.converged(),
            "{name}: stored solve did not converge"
        );
        assert_eq!(
            g.integration, INTEGRATION,
            "{name}: other integration scheme"
        );
        let tr = &g.trajectory;
        let h = g.dt_s;
        let mut worst_dyn: f64 = 0.0;
        let mut worst_v: f64 = 0.0;
        for k in 0..tr.steps() {
            let (q0, q1, v0, v1) = (
                qv(&tr.q[k]),
                qv(&tr.q[k + 1]),
                qv(&tr.v[k]),
                qv(&tr.v[k + 1]),
            );
            // Position update: v_{k+1} is the mean velocity of step k.
            let dq = (q1 - q0) / h - v1;
            assert!(
                dq.amax() <= TOL_FEAS * 1.01,
                "{name} step {k}: q defect {}",
                dq.amax()
            );
            // Central differences at knot k: generalized force S τ + Σ J_cᵀ f
            // with a1-model's point Jacobian of the material point at the
            // bottom of each foot sphere, at q_k.
            let poses = Poses::new(&pm, &q0);
            let mut gen = QVec::zeros();
            for j in 0..4 {
                gen[3 + j] = tr.tau[k][j];
            }
            for (l, leg) in Leg::ALL.into_iter().enumerate() {
                let f = tr.force[k][l];
                if !tr.stance[k].has(l) {
                    assert_eq!(f, [0.0, 0.0], "{name}: force on a foot in the air");
                    continue;
                }
                let bottom = poses.foot(&pm, leg) - Vector2::new(0.0, r);
                let jac = poses.point_jacobian(&pm, leg.calf_body(), bottom);
                gen += jac.transpose() * Vector2::new(f[0], f[1]);
            }
            let v_mid = (v0 + v1) * 0.5;
            let (m, bias) = pm.mass_matrix_and_bias(&q0, &v_mid);
            let residual = m * (v1 - v0) / h + bias - gen;
            worst_dyn = worst_dyn.max(residual.amax());
            assert!(
                residual.amax() <= TOL_FEAS * weight * 1.01 + 1e-10,
                "{name} step {k}: dynamics defect {} N",
                residual.amax()
            );
            // The same through forward dynamics: the acceleration a1-model
            // gives at (q_k, v̄_k) under the stored torques and forces, times
            // dt, is the stored velocity change within dt ‖M⁻¹‖ ‖residual‖.
            let acc = pm
                .forward_dynamics(&q0, &v_mid, &gen)
                .expect("M is positive definite");
            let v_pred = v0 + acc * h;
            let lmin = SymmetricEigen::new(m).eigenvalues.min();
            let bound = h / lmin * residual.norm() * 1.01 + 1e-12;
            let dv = (v_pred - v1).norm();
            worst_v = worst_v.max(dv);
            assert!(
                dv <= bound,
                "{name} step {k}: velocity defect {dv} > {bound}"
            );
        }
        eprintln!("{name}: worst dynamics defect {worst_dyn:.2e} N, velocity {worst_v:.2e} m/s");
    }
}

#[test]
fn stored_gaits_respect_feet_periodicity_and_limits() {
    let pm = PlanarModel::nominal();
    let params = A1Params::nominal();
    let gm = GaitModel::nominal();
    let r = pm.geometry.foot_radius_m;
    let tau_max = 2.0 * params.motor_torque_limit_n_m;
    let lim = 1e-6;
    for (name, g) in common::stored_gaits() {
        let tr = &g.trajectory;
        let n = tr.steps();
        let st = &g.settings;
        let stand = StandingPose::new(&gm, &st.q_ref);
        assert_eq!(g.foot_distance_m, stand.foot_distance);
        let targets = [[0.0, 0.0], [-g.foot_distance_m, 0.0]];
        for k in 0..=n {
            let q = qv(&tr.q[k]);
            let poses = Poses::new(&pm, &q);
            for (l, leg) in Leg::ALL.into_iter().enumerate() {
                // Rolling contact reference point from a1-model's foot centre.
                let c = poses.foot(&pm, leg);
                let phi = poses.angle[leg.calf_body()];
                let p = [c.x - r * phi, c.y - r];
                assert!((c.x - tr.foot_centre[k][l][0]).abs() < 1e-12, "{name}");
                assert!((p[0] - tr.foot_contact[k][l][0]).abs() < 1e-12, "{name}");
                let on = (k > 0 && tr.stance[k - 1].has(l)) || (k < n && tr.stance[k].has(l));
                let fixed_end = k == n && g.kind != GaitKind::Stop;
                if on && !fixed_end {
                    // (2b), (2c).
                    for a in 0..2 {
                        assert!(
                            (p[a] - targets[l][a]).abs() <= TOL_FEAS * 1.01,
                            "{name} knot {k}: foot {l} off its stone point"
                        );
                    }
                } else {
                    // (2d).
                    assert!(
                        p[1] >= -lim,
                        "{name} knot {k}: foot {l} below the ground ({})",
                        p[1]
                    );
                }
            }
            for j in 0..4 {
                // (2g), (2h).
                let range = if j % 2 == 0 {
                    params.hip_range_rad
                } else {
                    params.knee_range_rad
                };
                let qj = tr.q[k][3 + j];
                assert!(
                    qj >= range[0] - lim && qj <= range[1] + lim,
                    "{name} knot {k}: joint {j} = {qj}"
                );
                assert!(
                    tr.v[k][3 + j].abs() <= params.motor_speed_limit_rad_s + lim,
                    "{name} knot {k}: speed"
                );
            }
        }
        for k in 0..n {
            for j in 0..4 {
                // (2i).
                assert!(
                    tr.tau[k][j].abs() <= tau_max + lim,
                    "{name} step {k}: torque {}",
                    tr.tau[k][j]
                );
            }
            for l in 0..2 {
                let [fx, fz] = tr.force[k][l];
                if tr.stance[k].has(l) {
                    // (2j), (2k).
                    assert!(fz >= st.f_min - lim, "{name} step {k}: fz {fz}");
                    assert!(
                        fz <= st.f_max_body_weights * gm.weight() + lim,
                        "{name} step {k}: fz {fz}"
                    );
                    assert!(
                        fx.abs() <= st.mu * fz + lim,
                        "{name} step {k}: friction {fx} vs {fz}"
                    );
                }
            }
        }
        // (2f): joint velocities zero over the last knots before touchdown.
        if g.kind != GaitKind::Stop {
            for k in (n + 1 - st.prelanding_knots)..=n {
                for j in 0..4 {
                    assert!(tr.v[k][3 + j].abs() <= TOL_FEAS, "{name} knot {k}: (2f)");
                }
            }
        }
        match g.kind {
            GaitKind::Periodic => {
                // (2a).
                for i in 0..NQ {
                    let shift = if i == 0 { g.distance_m } else { 0.0 };
                    assert!(
                        (tr.q[n][i] - tr.q[0][i] - shift).abs() <= TOL_FEAS * 1.01,
                        "{name}: (2a) q[{i}]"
                    );
                    assert!(
                        (tr.v[n][i] - tr.v[0][i]).abs() <= TOL_FEAS * 1.01,
                        "{name}: (2a) v[{i}]"
                    );
                }
            }
            GaitKind::Start => {
                // Starts at rest in the standing pose, ends on the periodic cycle.
                assert!(tr.v[0].iter().all(|v| v.abs() <= TOL_FEAS));
                let p = common::stored(GaitKind::Periodic, g.distance_m);
                for i in 0..NQ {
                    let shift = if i == 0 { g.distance_m } else { 0.0 };
                    assert!((tr.q[n][i] - p.trajectory.q[0][i] - shift).abs() <= TOL_FEAS);
                    assert!((tr.v[n][i] - p.trajectory.v[0][i]).abs() <= TOL_FEAS);
                }
                for i in 0..NQ {
                    assert!(
                        (tr.q[0][i] - stand.q[i]).abs() <= 1e-6,
                        "{name}: start pose q[{i}]"
                    );
                }
            }
            GaitKind::Stop => {
                // Starts on the periodic cycle, ends at rest in the standing pose.
                let p = common::stored(GaitKind::Periodic, g.distance_m);
                assert!(
                    tr.q[0] == p.trajectory.q[0]
                        || (0..NQ).all(|i| (tr.q[0][i] - p.trajectory.q[0][i]).abs() <= TOL_FEAS)
                );
                assert!(tr.v[n]
                    .iter()
                    .chain(&tr.v[n - 1])
                    .all(|v| v.abs() <= TOL_FEAS));
                for i in 0..NQ {
                    assert!(
                        (tr.q[n][i] - stand.q[i]).abs() <= 1e-6,
                        "{name}: final pose q[{i}]"
                    );
                }
            }
        }
    }
}

#[test]
fn library_holds_the_paper_distances_for_every_kind() {
    let gaits = common::stored_gaits();
    for kind in [GaitKind::Periodic, GaitKind::Start, GaitKind::Stop] {
        for d in [0.6, 0.7, 0.8, 0.9] {
            assert!(
                gaits
                    .iter()
                    .any(|(_, g)| g.kind == kind && (g.distance_m - d).abs() < 1e-12),
                "no {kind:?} gait for D = {d}"
            );
        }
    }
}
