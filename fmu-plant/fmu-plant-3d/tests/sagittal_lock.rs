//! The sagittal lock (a diagnosis mode): the trunk welded to a carrier that slides in x and z
//! and turns about y. A command that yaws, rolls and pushes the free robot sideways must leave
//! the locked robot in the plane, while x, z and pitch still move.

mod common;

use common::hold;
use fmu_plant_3d::{menagerie_a1_xml, MotorCommand, Plant3d, Plant3dConfig, MOTORS};

/// Holds the stance and twists it: the right legs' thighs pushed one way, the left the
/// other way, and the abduction motors driven apart, for 0.5 s.
fn twisting(t_s: f64) -> [MotorCommand; MOTORS] {
    let mut cmd = hold(60.0, 2.0);
    let s = (8.0 * t_s).sin();
    for (m, c) in cmd.iter_mut().enumerate() {
        let (leg, joint) = (m / 3, m % 3);
        let right = leg == 0 || leg == 2;
        match joint {
            0 => c.tau_n_m = if right { 6.0 } else { 3.0 } * s,
            1 => c.tau_n_m = if right { 8.0 } else { -8.0 },
            _ => {}
        }
    }
    cmd
}

/// Runs 0.5 s of the twisting command; returns the largest |y|, |roll|, |yaw| and the range
/// of x and pitch.
fn run(lock: bool) -> ([f64; 3], [f64; 2]) {
    let config = Plant3dConfig {
        sagittal_lock: lock,
        ..Plant3dConfig::default()
    };
    let mut p = Plant3d::new(config, menagerie_a1_xml()).unwrap_or_else(|e| panic!("{e}"));
    let t0 = *p.truth();
    let mut max = [0.0f64; 3];
    let mut range = [0.0f64; 2];
    for k in 0..500 {
        p.step(1e-3, &twisting(k as f64 * 1e-3))
            .unwrap_or_else(|e| panic!("{e}"));
        let t = p.truth();
        max[0] = max[0].max((t.base_position_m[1] - t0.base_position_m[1]).abs());
        max[1] = max[1].max(t.base_rpy_rad[0].abs());
        max[2] = max[2].max(t.base_rpy_rad[2].abs());
        range[0] = range[0].max((t.base_position_m[0] - t0.base_position_m[0]).abs());
        range[1] = range[1].max((t.base_rpy_rad[1] - t0.base_rpy_rad[1]).abs());
    }
    (max, range)
}

#[test]
fn the_lock_keeps_the_trunk_in_the_sagittal_plane_and_leaves_x_z_pitch_free() {
    let (free, _) = run(false);
    // The command does twist the free robot: the lock has something to hold.
    assert!(
        free[1] > 5e-3 || free[2] > 5e-3,
        "free robot: |roll| {:.2e}, |yaw| {:.2e} rad",
        free[1],
        free[2]
    );
    let (locked, moved) = run(true);
    // The weld is a stiff soft constraint (time constant 2 ms, solimp 0.99–0.999): what is
    // left of y, roll and yaw is its compliance under the legs' moments (tens of N m here),
    // a tenth of a degree, against the free robot's degrees.
    assert!(locked[0] < 1e-4, "locked |y| {:.2e} m", locked[0]);
    assert!(locked[1] < 3e-3, "locked |roll| {:.2e} rad", locked[1]);
    assert!(locked[2] < 3e-3, "locked |yaw| {:.2e} rad", locked[2]);
    assert!(
        locked[1] < 0.1 * free[1].max(free[2]) && locked[2] < 0.1 * free[1].max(free[2]),
        "the lock must hold roll and yaw to a tenth of the free robot's"
    );
    // The thighs' push still moves the trunk in the plane.
    assert!(
        moved[0] > 1e-4 || moved[1] > 1e-3,
        "x {:.2e} m, pitch {:.2e} rad",
        moved[0],
        moved[1]
    );
}

#[test]
fn the_lock_refuses_a_start_yaw() {
    let mut config = Plant3dConfig {
        sagittal_lock: true,
        ..Plant3dConfig::default()
    };
    config.initial.yaw_rad = 0.01;
    let e = Plant3d::new(config, menagerie_a1_xml())
        .err()
        .map(|e| e.to_string());
    assert!(
        e.as_deref().is_some_and(|m| m.contains("sagittal_lock")),
        "{e:?}"
    );
}
