//! Outputs in Initialization Mode (issue 12, item 1). FMI 2.0 lets a master read outputs with
//! `initial="calculated"` between fmi2EnterInitializationMode and fmi2ExitInitializationMode
//! and expects them computed from the values set so far; masters that exchange values there
//! (FMPy's container FMU, libcosim) take their first step from what they read.
//!
//! The test does that exchange over the shipped system's connections, in the FMUs' dependency
//! order (Plant → Tracker → MPC → Tracker), and checks that every connected output read in
//! Initialization Mode is, bit for bit, what the same instance reports at the first
//! communication point after fmi2ExitInitializationMode with no value changed in between,
//! and that the controller's answer is a real one (gait 1, forces carrying the robot's weight).

use std::collections::BTreeMap;

use fmi_master::{Fmu, Instance, SystemDescription};
use model_description::VarType;

/// One value of any FMI type, compared bit for bit.
#[derive(Clone, Debug, PartialEq)]
enum V {
    Real(u64),
    Int(i32),
    Bool(bool),
    Str(String),
}

fn fail<T>(inst: &Instance, name: &str, e: fmi_master::CallError) -> T {
    panic!("{}: get {name}: {e}", inst.name())
}

fn get(fmu: &Fmu, inst: &Instance, name: &str) -> V {
    let var = fmu
        .model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("{}: no variable {name}", fmu.path().display()));
    let vr = [var.value_reference];
    match var.var_type {
        VarType::Real => {
            let mut v = [0.0];
            inst.get_real(&vr, &mut v)
                .unwrap_or_else(|e| fail(inst, name, e));
            V::Real(v[0].to_bits())
        }
        VarType::Integer | VarType::Enumeration => {
            let mut v = [0];
            inst.get_integer(&vr, &mut v)
                .unwrap_or_else(|e| fail(inst, name, e));
            V::Int(v[0])
        }
        VarType::Boolean => {
            let mut v = [false];
            inst.get_boolean(&vr, &mut v)
                .unwrap_or_else(|e| fail(inst, name, e));
            V::Bool(v[0])
        }
        VarType::String => {
            let mut v = inst.get_string(&vr).unwrap_or_else(|e| fail(inst, name, e));
            V::Str(v.remove(0))
        }
    }
}

fn set(fmu: &Fmu, inst: &mut Instance, name: &str, v: &V) {
    let var = fmu
        .model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("{}: no variable {name}", fmu.path().display()));
    let vr = [var.value_reference];
    let r = match v {
        V::Real(b) => inst.set_real(&vr, &[f64::from_bits(*b)]),
        V::Int(i) => inst.set_integer(&vr, &[*i]),
        V::Bool(b) => inst.set_boolean(&vr, &[*b]),
        V::Str(s) => inst.set_string(&vr, &[s.as_str()]),
    };
    r.unwrap_or_else(|e| panic!("{}: set {name}: {e}", inst.name()));
}

fn real(v: &V) -> f64 {
    match v {
        V::Real(b) => f64::from_bits(*b),
        other => panic!("not a Real: {other:?}"),
    }
}

#[test]
fn the_controllers_compute_their_outputs_in_initialization_mode() {
    let root = tests::workspace_root();
    let ssd =
        SystemDescription::load(&root.join("scenarios/a1_jumping")).expect("the system loads");
    let names = [
        ("Plant", "A1Plant"),
        ("Tracker", "A1JumpTracker"),
        ("MPC", "A1JumpMPC"),
    ];
    let mut fmus = BTreeMap::new();
    let mut insts = BTreeMap::new();
    for (comp, model) in names {
        let fmu = Fmu::open(tests::fmu(model)).expect("opens");
        let mut inst = fmu.instantiate(comp, false, true).expect("instantiates");
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("enter init");
        fmus.insert(comp, fmu);
        insts.insert(comp, inst);
    }
    // The exchange in dependency order: the plant's state to the tracker, the tracker's
    // schedule to the MPC, the MPC's forces back to the tracker, then the torques are read.
    let mut read: BTreeMap<(String, String), V> = BTreeMap::new();
    for (from, to) in [("Plant", "Tracker"), ("Tracker", "MPC"), ("MPC", "Tracker")] {
        for c in ssd
            .connections
            .iter()
            .filter(|c| c.start_element == from && c.end_element == to)
        {
            let v = get(&fmus[from], &insts[from], &c.start_connector);
            let dst = insts.get_mut(to).expect("component");
            set(&fmus[to], dst, &c.end_connector, &v);
            read.insert((from.to_string(), c.start_connector.clone()), v);
        }
    }
    for c in ssd
        .connections
        .iter()
        .filter(|c| c.start_element == "Tracker")
    {
        let v = get(&fmus["Tracker"], &insts["Tracker"], &c.start_connector);
        read.insert(("Tracker".to_string(), c.start_connector.clone()), v);
    }
    let at = |comp: &str, name: &str| read[&(comp.to_string(), name.to_string())].clone();
    // A real answer, not the zeros of an unevaluated output: the start gait, and MPC forces
    // carrying the standing robot (about 12 kg over two sagittal legs).
    assert_eq!(at("Tracker", "gait_kind"), V::Int(1));
    let fz = real(&at("MPC", "f_front_z")) + real(&at("MPC", "f_rear_z"));
    assert!(
        fz > 50.0,
        "vertical MPC force in Initialization Mode: {fz} N"
    );
    assert!(real(&at("Tracker", "tau_front_hip")) != 0.0);

    for inst in insts.values_mut() {
        inst.exit_initialization_mode().expect("exit init");
    }
    let mut differ = Vec::new();
    for ((comp, name), v) in &read {
        let after = get(&fmus[comp.as_str()], &insts[comp.as_str()], name);
        if &after != v {
            differ.push(format!(
                "{comp}.{name}: {v:?} in Initialization Mode, {after:?} at t = 0"
            ));
        }
    }
    assert!(
        differ.is_empty(),
        "outputs read in Initialization Mode differ from t = 0:\n{}",
        differ.join("\n")
    );
}

#[test]
fn an_output_read_before_initialization_mode_is_not_computed() {
    // FMI 2.0 allows no output read in the Instantiated state: the glue refuses it, so the
    // model's on-demand evaluation is never reached with parameters still being set.
    let fmu = Fmu::open(tests::fmu("A1JumpTracker")).expect("opens");
    let inst = fmu
        .instantiate("Tracker", false, true)
        .expect("instantiates");
    let vr = fmu
        .model_description()
        .variable("tau_front_hip")
        .expect("variable")
        .value_reference;
    let mut v = [0.0];
    assert!(inst.get_real(&[vr], &mut v).is_err());
}
