//! Bad parameters and resources are refused with messages naming them.

mod common;

use common::Fmu;
use fmi2::abi::fmi2OK;

#[track_caller]
fn init_fails_naming(params: &[(&str, f64)], needles: &[&str]) {
    let f = Fmu::new("bad");
    for &(n, v) in params {
        f.set(n, v);
    }
    let e = f.init().expect_err("the parameters must be refused");
    f.assert_logged(needles);
    drop(e);
}

#[test]
fn bad_parameters_are_refused_at_initialization_naming_them() {
    init_fails_naming(
        &[
            ("stone_count", 2.0),
            ("stone[1].x", 0.5),
            ("stone[1].length", 0.4),
        ],
        &["stone[1].x", "overlaps"],
    );
    init_fails_naming(
        &[
            ("stone_count", 2.0),
            ("stone[1].x", 1.5),
            ("stone[1].length", 0.0),
        ],
        &["stone[1].length", "> 0"],
    );
    init_fails_naming(&[("stone_width", 0.0)], &["stone_width"]);
    init_fails_naming(
        &[("stone[0].height", -1.5)],
        &["stone[0].height", "floor_z"],
    );
    init_fails_naming(&[("stone[0].length", 0.1)], &["stone 0", "does not fit"]);
}

#[test]
fn an_unknown_integrator_is_refused_naming_the_choices() {
    let f = Fmu::new("integrator");
    assert_eq!(f.set_string("integrator", "Verlet"), fmi2OK);
    assert!(f.init().is_err());
    f.assert_logged(&["integrator", "Verlet", "implicitfast", "RK4"]);
    for ok in ["Euler", "RK4", "implicit", "implicitfast"] {
        let f = Fmu::new(ok);
        assert_eq!(f.set_string("integrator", ok), fmi2OK);
        f.init().unwrap_or_else(|m| panic!("{ok}: {m}"));
        f.run(0.0, 1e-3, 20);
    }
}

#[test]
fn a_step_the_internal_step_does_not_divide_is_refused_naming_it() {
    let f = Fmu::initialized("h", &[("internal_step", 4e-4)]);
    assert_ne!(f.step(0.0, 1e-3), fmi2OK);
    f.assert_logged(&["internal_step", "whole multiple"]);
}

#[test]
fn missing_or_corrupt_resources_fail_instantiation_naming_the_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let e = Fmu::try_new("missing", dir.path())
        .err()
        .expect("must fail");
    assert!(e.any_contains(&["resources/a1.xml"]), "{:?}", e.messages());
    std::fs::write(dir.path().join("a1.xml"), "<mujoco><worldbody><body").expect("write");
    let e = Fmu::try_new("corrupt", dir.path())
        .err()
        .expect("must fail");
    assert!(e.any_contains(&["resources/a1.xml"]), "{:?}", e.messages());
    // Parsable MJCF that is not the A1: refused when the plant is built, naming what lacks.
    std::fs::write(
        dir.path().join("a1.xml"),
        "<mujoco><worldbody><body name='trunk'><freejoint/><geom size='0.1'/></body></worldbody></mujoco>",
    )
    .expect("write");
    let f =
        Fmu::try_new("other robot", dir.path()).unwrap_or_else(|s| panic!("{:?}", s.messages()));
    assert!(f.init().is_err());
    f.assert_logged(&["a1.xml", "FR_hip_joint"]);
}

#[test]
fn non_finite_per_motor_commands_are_refused_by_the_glue() {
    let f = Fmu::initialized("nan", &[("per_motor_command", 1.0)]);
    assert_ne!(f.try_set("tau_RL_calf", f64::NAN), fmi2OK);
    f.assert_logged(&["tau_RL_calf"]);
}
