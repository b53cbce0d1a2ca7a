//! The plant converges as its internal step shrinks.
//!
//! The contact law is a continuous-time model (Hunt–Crossley normal force,
//! stick–slip friction on an anchor spring and damper) integrated by
//! symplectic Euler, so halving `Δt` must roughly halve the error of a
//! trajectory against a much finer step. This catches a law whose discrete
//! form is not a discretisation of that model: before a slipping contact's
//! anchor was clipped onto the cone instead of re-set to carry the whole
//! force (`ContactParams::friction`), the trunk of the dropped robot below
//! ended 5.5 mm (0.1 ms step) and 3.4 mm (0.05 ms) from the 0.0125 ms result,
//! and the bouncing one 27 mm and 31 mm: the error did not shrink with the
//! step.

mod common;

use common::{single_stone, Pd, STAND};
use fmu_plant::{InitialPose, Plant, PlantConfig};

/// Trunk `[x, z, pitch]` (m, m, rad) after 1 s: the robot released 5 cm above
/// the stone on its PD-held legs, the PD targets swinging by `amp_rad`
/// (which makes the feet slip and stick again), the PD evaluated every 1 ms
/// as a controller would.
fn trunk_after_1_s(dt_s: f64, amp_rad: f64) -> [f64; 3] {
    let mut cfg = PlantConfig::on(single_stone());
    cfg.internal_step_s = dt_s;
    cfg.initial = InitialPose {
        foot_clearance_m: 0.05,
        ..InitialPose::default()
    };
    let mut plant = Plant::new(cfg).expect("valid configuration");
    let mut pd = Pd::standing();
    let w = 2.0 * std::f64::consts::PI;
    for k in 0..1000 {
        let t = k as f64 * 1e-3;
        pd.target_rad = [
            STAND[0] + amp_rad * (3.0 * w * t).sin(),
            STAND[1] + amp_rad * (2.0 * w * t).sin(),
            STAND[2] - amp_rad * (3.0 * w * t).sin(),
            STAND[3] + amp_rad * ((2.5 * w * t).cos() - 1.0),
        ];
        let tau = pd.torques(&plant);
        plant.do_step(1e-3, &tau).expect("stable");
    }
    let o = plant.outputs();
    [o.base_position_m[0], o.base_position_m[1], o.base_pitch_rad]
}

/// Largest component of the difference, with pitch weighted by a lever of
/// 0.2 m (half the trunk length) so that all three are in metres.
fn distance_m(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0])
        .abs()
        .max((a[1] - b[1]).abs())
        .max(0.2 * (a[2] - b[2]).abs())
}

#[test]
fn a_dropped_robot_converges_with_first_order_in_the_step() {
    let reference = trunk_after_1_s(1.25e-5, 0.0);
    let e_100 = distance_m(trunk_after_1_s(1e-4, 0.0), reference);
    let e_50 = distance_m(trunk_after_1_s(5e-5, 0.0), reference);
    eprintln!("drop: error at 0.1 ms {e_100:.2e} m, at 0.05 ms {e_50:.2e} m");
    // Measured 4.0e-5 and 1.7e-5 m. First order against a reference at 1/8
    // of the coarse step: e(Δt) ≈ C (Δt − Δt_ref), so e(Δt/2)/e(Δt) ≈ 3/7;
    // 0.6 leaves room for the impact's few discrete contact events.
    assert!(
        e_100 < 1e-4,
        "0.1 ms step {e_100:.2e} m from the converged drop"
    );
    assert!(
        e_50 < 0.6 * e_100,
        "halving the step: {e_100:.2e} → {e_50:.2e} m"
    );
}

#[test]
fn slipping_and_sticking_feet_converge() {
    let reference = trunk_after_1_s(1.25e-5, 0.3);
    let e_100 = distance_m(trunk_after_1_s(1e-4, 0.3), reference);
    let e_25 = distance_m(trunk_after_1_s(2.5e-5, 0.3), reference);
    eprintln!("bouncing: error at 0.1 ms {e_100:.2e} m, at 0.025 ms {e_25:.2e} m");
    // Measured 1.25 and 0.29 mm (27 and 3.7 mm before the anchor fix).
    // Stick–slip transitions are discrete events, so the error is first order
    // only between them and not monotone in Δt (0.25 / 0.2 ms: 1.7 / 2.0 mm):
    // asserted are convergence (a quarter of the step, well under half the
    // error) and an error at the default step below a tenth of the 20 mm foot
    // radius, far below the landing errors the controller is judged by.
    assert!(
        e_100 < 2e-3,
        "0.1 ms step {e_100:.2e} m from the converged run"
    );
    assert!(
        e_25 < 0.5 * e_100,
        "0.1 → 0.025 ms: {e_100:.2e} → {e_25:.2e} m"
    );
}
