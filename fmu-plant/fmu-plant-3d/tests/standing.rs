//! A robot placed on its first stone with its joint PD holding the initial pose stands still.

use fmu_plant_3d::{menagerie_a1_xml, MotorCommand, Plant3d, Plant3dConfig, MOTORS};

/// The joint PD holding the default pose (abduction 0, thigh 0.9, calf -1.8 rad).
fn hold(kp: f64, kd: f64) -> [MotorCommand; MOTORS] {
    let q = [0.0, 0.9, -1.8];
    core::array::from_fn(|m| MotorCommand::hold(q[m % 3], kp, kd))
}

#[test]
fn a_standing_robot_drifts_less_than_a_millimetre_in_two_seconds() {
    let mut plant = Plant3d::new(Plant3dConfig::default(), menagerie_a1_xml()).expect("plant");
    let cmd = hold(80.0, 2.0);
    // Settle first: the feet start touching, the soft contact sinks them a little.
    for _ in 0..500 {
        plant.step(1e-3, &cmd).expect("step");
    }
    let start = plant.truth().base_position_m;
    for _ in 0..2000 {
        plant.step(1e-3, &cmd).expect("step");
    }
    let t = plant.truth();
    for k in 0..3 {
        let drift = (t.base_position_m[k] - start[k]).abs();
        assert!(
            drift < 1e-3,
            "axis {k}: drift {drift} m ({:?} -> {:?})",
            start,
            t.base_position_m
        );
    }
    assert!(!t.fallen && !t.collision, "{t:?}");
    assert!(
        t.feet.iter().all(|f| f.contact && f.stone == Some(0)),
        "{:?}",
        t.feet
    );
    let weight: f64 = t.feet.iter().map(|f| f.force_n[2]).sum();
    let mass = plant.model().totalmass();
    assert!(
        (weight - mass * 9.81).abs() < 0.02 * mass * 9.81,
        "{weight} N for {mass} kg"
    );
}
