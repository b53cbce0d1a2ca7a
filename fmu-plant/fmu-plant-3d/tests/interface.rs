//! A1Plant3D swaps in for A1Plant: every input and output of `A1Plant.xml` exists in
//! `A1Plant3D.xml` with the same name, type, causality, variability and unit, and the 3D
//! additions are all there.

use fmu_plant_3d::motors::{LEG_NAMES, MOTOR_NAMES};
use model_description::{Causality, ModelDescription, VarType};

fn parse(name: &str) -> ModelDescription {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    model_description::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_a1plant_input_and_output_is_in_a1plant3d_alike() {
    let planar = parse("A1Plant.xml");
    let spatial = parse("A1Plant3D.xml");
    let mut checked = 0;
    for v in planar
        .model_variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Input | Causality::Output))
    {
        let w = spatial
            .variable(&v.name)
            .unwrap_or_else(|| panic!("A1Plant3D.xml lacks {}", v.name));
        assert_eq!(w.var_type, v.var_type, "{}", v.name);
        assert_eq!(w.causality, v.causality, "{}", v.name);
        assert_eq!(w.variability, v.variability, "{}", v.name);
        assert_eq!(w.unit, v.unit, "{}", v.name);
        assert_eq!(w.start, v.start, "{}", v.name);
        checked += 1;
    }
    assert_eq!(checked, 20 + 45, "A1Plant's 20 inputs and 45 outputs");
}

#[test]
fn the_shared_parameters_keep_their_names_types_and_units() {
    let planar = parse("A1Plant.xml");
    let spatial = parse("A1Plant3D.xml");
    // A1Plant's contact-law and joint-friction parameters have no meaning in MuJoCo.
    let absent = [
        "contact_stiffness",
        "contact_exponent",
        "contact_dissipation",
        "contact_tangential_stiffness",
        "contact_tangential_damping",
        "joint_friction",
    ];
    for v in planar
        .model_variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        if absent.contains(&v.name.as_str()) {
            assert!(spatial.variable(&v.name).is_none(), "{}", v.name);
            continue;
        }
        let w = spatial
            .variable(&v.name)
            .unwrap_or_else(|| panic!("A1Plant3D.xml lacks parameter {}", v.name));
        assert_eq!(
            (w.var_type, w.causality),
            (v.var_type, v.causality),
            "{}",
            v.name
        );
        assert_eq!(w.unit, v.unit, "{}", v.name);
    }
}

#[test]
fn the_3d_variables_are_declared() {
    let md = parse("A1Plant3D.xml");
    let has = |name: &str, t: VarType, c: Causality| {
        let v = md
            .variable(name)
            .unwrap_or_else(|| panic!("A1Plant3D.xml lacks {name}"));
        assert_eq!((v.var_type, v.causality), (t, c), "{name}");
    };
    use Causality::{Input, Output, Parameter};
    use VarType::{Boolean, Integer, Real};
    for n in [
        "base_y",
        "base_vy",
        "base_roll",
        "base_yaw",
        "base_roll_rate",
        "base_yaw_rate",
        "base_pitch_rate",
        "base_qw",
        "base_qx",
        "base_qy",
        "base_qz",
    ] {
        has(n, Real, Output);
    }
    for m in MOTOR_NAMES {
        for p in ["tau", "q_des", "dq_des", "kp", "kd"] {
            has(&format!("{p}_{m}"), Real, Input);
        }
        for p in ["q", "dq", "tau_applied"] {
            has(&format!("{p}_{m}"), Real, Output);
        }
    }
    for l in LEG_NAMES {
        for a in ["x", "y", "z"] {
            has(&format!("foot_{l}_{a}"), Real, Output);
            has(&format!("force_{l}_{a}"), Real, Output);
        }
        has(&format!("contact_{l}"), Boolean, Output);
        has(&format!("stone_{l}"), Integer, Output);
    }
    for n in [
        "stone_width",
        "trunk_com_offset_x",
        "trunk_com_offset_y",
        "joint_frictionloss",
        "init_yaw",
        "init_y",
        "abduction_kp",
        "abduction_kd",
    ] {
        has(n, Real, Parameter);
    }
    has("per_motor_command", Boolean, Parameter);
    has("integrator", VarType::String, Parameter);
    // Every unit used is declared.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/A1Plant3D.xml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    let declared: Vec<String> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("<Unit name=\""))
        .filter_map(|l| l.split('"').next())
        .map(str::to_owned)
        .collect();
    for v in &md.model_variables {
        if let Some(u) = &v.unit {
            assert!(declared.contains(u), "{}: unit {u} is not declared", v.name);
        }
    }
}
