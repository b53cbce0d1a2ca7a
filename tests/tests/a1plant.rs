//! The packaged A1Plant FMU through our importer, as a master sees it: parameter errors name
//! the variable, bad torques are refused without touching the state, FMU states reproduce a
//! trajectory bit for bit, and the communication step never changes the physics.

use fmi_master::{Fmu, Instance};
use tests::fmu;

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("A1Plant has no variable {name}"))
        .value_reference
}

fn open() -> Fmu {
    Fmu::open(fmu("A1Plant")).unwrap_or_else(|e| panic!("{e}"))
}

fn init(fmu: &Fmu, name: &str, set: impl FnOnce(&mut Instance)) -> Result<Instance, String> {
    let mut inst = fmu
        .instantiate(name, false, true)
        .map_err(|e| e.to_string())?;
    inst.setup_experiment(None, 0.0, None)
        .map_err(|e| e.to_string())?;
    inst.enter_initialization_mode()
        .map_err(|e| e.to_string())?;
    set(&mut inst);
    inst.exit_initialization_mode().map_err(|e| e.to_string())?;
    Ok(inst)
}

fn real(inst: &Instance, r: u32) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[r], &mut v)
        .unwrap_or_else(|e| panic!("{e}"));
    v[0]
}

/// Two stones 0.7 m apart; a PD holds the standing pose through the joint torque inputs.
fn course(fmu: &Fmu, inst: &mut Instance) {
    let c = vr(fmu, "stone_count");
    inst.set_integer(&[c], &[2])
        .unwrap_or_else(|e| panic!("{e}"));
    for (i, (x, l, h)) in [(-0.5, 1.0, 0.0), (0.7, 0.5, 0.05)].into_iter().enumerate() {
        let vrs = [
            vr(fmu, &format!("stone[{i}].x")),
            vr(fmu, &format!("stone[{i}].length")),
            vr(fmu, &format!("stone[{i}].height")),
        ];
        inst.set_real(&vrs, &[x, l, h])
            .unwrap_or_else(|e| panic!("{e}"));
    }
}

const JOINTS: [&str; 4] = ["front_hip", "front_knee", "rear_hip", "rear_knee"];

/// One communication step of `h` with a joint PD (per-motor gains) towards the standing pose.
fn pd_step(fmu: &Fmu, inst: &mut Instance, t: f64, h: f64) {
    let q_ref = [0.9, -1.8, 0.9, -1.8];
    let mut tau = [0.0; 4];
    for (j, name) in JOINTS.iter().enumerate() {
        let q = real(inst, vr(fmu, &format!("q_{name}")));
        let dq = real(inst, vr(fmu, &format!("dq_{name}")));
        tau[j] = 40.0 * (q_ref[j] - q) - 1.0 * dq;
    }
    let inputs: Vec<u32> = JOINTS
        .iter()
        .map(|n| vr(fmu, &format!("tau_{n}")))
        .collect();
    inst.set_real(&inputs, &tau)
        .unwrap_or_else(|e| panic!("{e}"));
    inst.do_step(t, h, true).unwrap_or_else(|e| panic!("{e}"));
}

fn state_vector(fmu: &Fmu, inst: &Instance) -> Vec<u64> {
    [
        "base_x",
        "base_z",
        "base_pitch",
        "base_vx",
        "base_vz",
        "base_pitch_rate",
    ]
    .iter()
    .map(|n| n.to_string())
    .chain(
        JOINTS
            .iter()
            .flat_map(|j| [format!("q_{j}"), format!("dq_{j}")]),
    )
    .map(|n| real(inst, vr(fmu, &n)).to_bits())
    .collect()
}

#[test]
fn starts_standing_on_the_first_stone_with_outputs_defined_in_initialization() {
    let fmu = open();
    let mut inst = fmu
        .instantiate("a", false, true)
        .unwrap_or_else(|e| panic!("{e}"));
    inst.setup_experiment(None, 0.0, None)
        .unwrap_or_else(|e| panic!("{e}"));
    inst.enter_initialization_mode()
        .unwrap_or_else(|e| panic!("{e}"));
    // The standard lets a master read outputs (InitialUnknowns) before initialization ends.
    let z = real(&inst, vr(&fmu, "foot_front_z"));
    assert!(
        (z - 0.02).abs() < 1e-3,
        "front foot centre one radius above stone 0: {z}"
    );
    inst.exit_initialization_mode()
        .unwrap_or_else(|e| panic!("{e}"));
    // Feet start exactly touching (zero force); let the PD carry the weight for 50 ms.
    for k in 0..50 {
        pd_step(&fmu, &mut inst, k as f64 * 1e-3, 1e-3);
    }
    let mut stones = [0; 2];
    inst.get_integer(
        &[vr(&fmu, "stone_front"), vr(&fmu, "stone_rear")],
        &mut stones,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(stones, [0, 0]);
    let mut flags = [false; 3];
    inst.get_boolean(
        &[
            vr(&fmu, "contact_front"),
            vr(&fmu, "contact_rear"),
            vr(&fmu, "fallen"),
        ],
        &mut flags,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(flags, [true, true, false]);
}

#[test]
fn bad_parameters_are_refused_naming_the_variable() {
    let fmu = open();
    // Overlapping stones pass every per-variable check and fail at ExitInitializationMode.
    let e = init(&fmu, "overlap", |inst| {
        course(&fmu, inst);
        inst.set_real(&[vr(&fmu, "stone[1].x")], &[0.2])
            .unwrap_or_else(|e| panic!("{e}"));
    })
    .expect_err("overlapping stones");
    assert!(e.contains("'stone[1].x' = 0.2 overlaps"), "{e}");
    // Above capacity, negative mass and NaN are refused as they are set, naming the variable.
    let mut inst = fmu
        .instantiate("b", false, true)
        .unwrap_or_else(|e| panic!("{e}"));
    let e = inst
        .set_integer(&[vr(&fmu, "stone_count")], &[40])
        .expect_err("capacity");
    assert!(e.to_string().contains("stone_count"), "{e}");
    let mut inst = fmu
        .instantiate("c", false, true)
        .unwrap_or_else(|e| panic!("{e}"));
    let e = inst
        .set_real(&[vr(&fmu, "payload_mass")], &[-1.0])
        .expect_err("negative mass");
    assert!(e.to_string().contains("payload_mass"), "{e}");
    let mut inst = fmu
        .instantiate("d", false, true)
        .unwrap_or_else(|e| panic!("{e}"));
    let e = inst
        .set_real(&[vr(&fmu, "friction_mu")], &[f64::NAN])
        .expect_err("NaN");
    assert!(e.to_string().contains("friction_mu"), "{e}");
}

#[test]
fn a_nan_torque_is_refused_and_the_state_is_unchanged() {
    let fmu = open();
    let mut inst = init(&fmu, "nan", |inst| course(&fmu, inst)).unwrap_or_else(|e| panic!("{e}"));
    pd_step(&fmu, &mut inst, 0.0, 1e-3);
    let before = state_vector(&fmu, &inst);
    let e = inst
        .set_real(&[vr(&fmu, "tau_front_knee")], &[f64::NAN])
        .expect_err("NaN torque");
    assert!(e.to_string().contains("tau_front_knee"), "{e}");
    assert_eq!(state_vector(&fmu, &inst), before);
}

#[test]
fn fmu_state_round_trips_reproduce_the_trajectory_bit_for_bit() {
    let fmu = open();
    let mut inst = init(&fmu, "s", |inst| course(&fmu, inst)).unwrap_or_else(|e| panic!("{e}"));
    let h = 1e-3;
    for k in 0..200 {
        pd_step(&fmu, &mut inst, k as f64 * h, h);
    }
    let saved = inst.get_fmu_state().unwrap_or_else(|e| panic!("{e}"));
    let bytes = inst
        .serialize_fmu_state(&saved)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut reference = Vec::new();
    for k in 200..400 {
        pd_step(&fmu, &mut inst, k as f64 * h, h);
        reference.push(state_vector(&fmu, &inst));
    }
    // Roll back in the same instance, and restore into a fresh one from the bytes.
    inst.set_fmu_state(&saved).unwrap_or_else(|e| panic!("{e}"));
    let mut other = init(&fmu, "t", |_| {}).unwrap_or_else(|e| panic!("{e}"));
    let restored = other
        .deserialize_fmu_state(&bytes)
        .unwrap_or_else(|e| panic!("{e}"));
    other
        .set_fmu_state(&restored)
        .unwrap_or_else(|e| panic!("{e}"));
    for (k, expect) in (200..400).zip(&reference) {
        pd_step(&fmu, &mut inst, k as f64 * h, h);
        pd_step(&fmu, &mut other, k as f64 * h, h);
        assert_eq!(
            &state_vector(&fmu, &inst),
            expect,
            "rollback diverged at step {k}"
        );
        assert_eq!(
            &state_vector(&fmu, &other),
            expect,
            "restore diverged at step {k}"
        );
    }
}

#[test]
fn the_communication_step_does_not_change_the_physics() {
    // Zero torque: the robot sags onto its joint stops and the contact is busy, with inputs
    // equal for every step size, so 0.5, 1 and 10 ms must agree bit for bit at common times.
    let fmu = open();
    let mut runs = Vec::new();
    for h in [5e-4_f64, 1e-3, 1e-2] {
        let mut inst = init(&fmu, "r", |inst| course(&fmu, inst)).unwrap_or_else(|e| panic!("{e}"));
        let n = (0.5 / h).round() as usize;
        let every = (1e-2 / h).round() as usize;
        let mut samples = Vec::new();
        for k in 0..n {
            inst.do_step(k as f64 * h, h, true)
                .unwrap_or_else(|e| panic!("{e}"));
            if (k + 1) % every == 0 {
                samples.push(state_vector(&fmu, &inst));
            }
        }
        runs.push(samples);
    }
    assert_eq!(runs[0].len(), 50);
    assert_eq!(runs[0], runs[1], "0.5 ms vs 1 ms");
    assert_eq!(runs[1], runs[2], "1 ms vs 10 ms");
}
