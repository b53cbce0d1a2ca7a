//! The packaged controller FMUs through the project's importer, one at a time: the MPC's own
//! sample clock under any communication step, its answer to a command it cannot serve, the
//! tracker's refusal of a bad stone map, and the dependency structure the master relies on.
//! Needs `cargo xtask fmus` (or `$A1_FMU_DIR`).

use std::path::PathBuf;

use fmi_master::{Fmu, Instance};

fn fmu_path(name: &str) -> PathBuf {
    let dir = std::env::var_os("A1_FMU_DIR").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"),
        PathBuf::from,
    );
    let p = dir.join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description()
        .variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

fn real(fmu: &Fmu, inst: &Instance, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(fmu, name)], &mut v)
        .unwrap_or_else(|e| panic!("{e}"));
    v[0]
}

fn int(fmu: &Fmu, inst: &Instance, name: &str) -> i32 {
    let mut v = [0];
    inst.get_integer(&[vr(fmu, name)], &mut v)
        .unwrap_or_else(|e| panic!("{e}"));
    v[0]
}

fn boolean(fmu: &Fmu, inst: &Instance, name: &str) -> bool {
    let mut v = [false];
    inst.get_boolean(&[vr(fmu, name)], &mut v)
        .unwrap_or_else(|e| panic!("{e}"));
    v[0]
}

/// An MPC instance fed a robot standing still on its start gait (the gait's first knot,
/// placed so that the trunk origin is at x = 0), with `resolve_on_event` as given.
fn standing_mpc(fmu: &Fmu, resolve_on_event: bool, jump_distance: f64) -> Instance {
    let mut inst = fmu.instantiate("MPC", false, true).expect("instantiates");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("init");
    inst.set_boolean(&[vr(fmu, "resolve_on_event")], &[resolve_on_event])
        .expect("parameter");
    // The rollout reference: zero deviation, zero correction (asserted below).
    inst.set_integer(&[vr(fmu, "state_reference")], &[1])
        .expect("parameter");
    // The start gait's first knot: trunk at (−0.201, 0.2686) in the gait frame.
    let reals = [
        ("base_x", 0.0),
        ("base_z", 0.2686),
        ("q_front_hip", 0.9),
        ("q_front_knee", -1.8),
        ("q_rear_hip", 0.9),
        ("q_rear_knee", -1.8),
        ("jump_distance", jump_distance),
        // Half a step before the first knot, where the start gait is at rest (its velocity at
        // the first knot is already that of the first step's acceleration).
        ("gait_time", -0.005),
        ("gait_origin_x", 0.201),
        ("gait_origin_z", 0.0),
    ];
    for (n, v) in reals {
        inst.set_real(&[vr(fmu, n)], &[v]).expect("input");
    }
    inst.set_integer(&[vr(fmu, "gait_kind")], &[1])
        .expect("input");
    inst.set_boolean(
        &[
            vr(fmu, "contact_front"),
            vr(fmu, "contact_rear"),
            vr(fmu, "gait_hold"),
        ],
        &[true, true, true],
    )
    .expect("input");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

#[test]
fn the_mpc_solves_at_30_hz_whatever_the_communication_step() {
    let fmu = Fmu::open(fmu_path("A1JumpMPC")).expect("opens");
    // Stepped every 1 ms for 1 s: solves at 0, 34, 67, 100, ... ms (the first communication
    // point at or after each k/30 s), 31 in [0, 1] s, as many as stepped at 1/30 s.
    let mut fine = standing_mpc(&fmu, false, 0.67);
    let mut times = Vec::new();
    let mut last = -1;
    let mut at_100ms = None;
    for i in 0..=1000u32 {
        let t = f64::from(i) * 1e-3;
        let n = int(&fmu, &fine, "solve_count");
        if n != last {
            times.push(real(&fmu, &fine, "sample_time"));
            last = n;
        }
        if i == 100 {
            at_100ms = Some(real(&fmu, &fine, "f_front_z"));
        }
        if i < 1000 {
            fine.do_step(t, 1e-3, true).expect("step");
        }
    }
    assert_eq!(times.len(), 31);
    assert_eq!(int(&fmu, &fine, "solve_count"), 31);
    for (k, t) in times.iter().enumerate() {
        let due = k as f64 / 30.0;
        assert!(*t >= due - 1e-9 && *t < due + 1e-3, "sample {k} at {t} s");
    }
    // Stepped at its period: one solve per step, at k/30 s exactly.
    let mut coarse = standing_mpc(&fmu, false, 0.67);
    for k in 0..30u32 {
        let t = f64::from(k) / 30.0;
        // The FMU's time is the previous point plus the step: k/30 within rounding.
        assert!((real(&fmu, &coarse, "sample_time") - t).abs() < 1e-12);
        if k == 3 {
            // 3/30 s = 100 ms, where the 1 ms master also solved, with the same inputs: the
            // same answer, bit for bit.
            assert_eq!(Some(real(&fmu, &coarse, "f_front_z")), at_100ms);
        }
        coarse.do_step(t, 1.0 / 30.0, true).expect("step");
    }
    assert_eq!(int(&fmu, &coarse, "solve_count"), 31);
    // On the reference (the inputs are the gait's first knot to 0.1 mm), the rollout MPC
    // asks for the reference forces: no correction beyond what 0.1 mm of position error
    // is worth (well under 1 N with 2 cm accepted per 72 N), solved, not a fallback.
    for f in ["f_front_x", "f_front_z", "f_rear_x", "f_rear_z"] {
        let d = real(&fmu, &coarse, f) - real(&fmu, &coarse, &f.replace("f_", "f_ref_"));
        assert!(d.abs() < 1.0, "{f}: correction {d} N");
    }
    assert!(real(&fmu, &coarse, "f_rear_z") > 0.0);
    assert!(!boolean(&fmu, &coarse, "fallback"));
    assert!(int(&fmu, &coarse, "qp_status") >= 0);
}

#[test]
fn a_new_gait_seq_between_samples_triggers_a_solve() {
    let fmu = Fmu::open(fmu_path("A1JumpMPC")).expect("opens");
    let mut inst = standing_mpc(&fmu, true, 0.67);
    let seq = vr(&fmu, "gait_seq");
    for i in 0..20u32 {
        let t = f64::from(i) * 1e-3;
        if i == 10 {
            inst.set_integer(&[seq], &[1]).expect("input");
            assert_eq!(int(&fmu, &inst, "solve_count"), 2);
            assert_eq!(int(&fmu, &inst, "mpc_seq"), 1);
            assert!((real(&fmu, &inst, "sample_time") - t).abs() < 1e-12);
        }
        inst.do_step(t, 1e-3, true).expect("step");
    }
    // Only the sample at 0 and the event: the next sample is at 1/30 s.
    assert_eq!(int(&fmu, &inst, "solve_count"), 2);
}

#[test]
fn a_gait_command_the_library_cannot_serve_gives_no_correction_and_never_nan() {
    let fmu = Fmu::open(fmu_path("A1JumpMPC")).expect("opens");
    // 5 m is outside the library (0.5–1.0 m).
    let inst = standing_mpc(&fmu, false, 5.0);
    assert!(boolean(&fmu, &inst, "fallback"));
    assert_eq!(int(&fmu, &inst, "qp_status"), -7);
    for f in ["f_front_x", "f_front_z", "f_rear_x", "f_rear_z"] {
        assert_eq!(real(&fmu, &inst, f), 0.0);
        assert_eq!(real(&fmu, &inst, &f.replace("f_", "f_ref_")), 0.0);
    }
    let log = inst.log().records();
    assert!(
        log.iter().any(|r| r.message.contains("outside")),
        "the reason is logged: {log:?}"
    );
}

/// A tracker instance in Initialization Mode, its parameters at their defaults.
fn tracker_in_initialization() -> (Fmu, Instance) {
    let fmu = Fmu::open(fmu_path("A1JumpTracker")).expect("opens");
    let mut inst = fmu
        .instantiate("Tracker", false, true)
        .expect("instantiates");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("init");
    (fmu, inst)
}

#[test]
fn a_bad_stone_map_fails_initialization_naming_the_parameter() {
    let (fmu, mut inst) = tracker_in_initialization();
    // Stone 1 starts inside stone 0 (which ends at 0.25 m).
    inst.set_real(&[vr(&fmu, "stone[1].x")], &[0.1])
        .expect("parameter");
    let e = inst.exit_initialization_mode().expect_err("refused");
    let text = format!("{e} {:?}", inst.log().records());
    assert!(text.contains("stone[1]"), "{text}");
}

#[test]
fn the_schedule_outputs_do_not_depend_on_the_mpc_forces() {
    // Tracker → MPC → Tracker is no algebraic loop only if the schedule the MPC reads does
    // not depend on the forces the MPC produces; the torques do depend on them.
    let fmu = Fmu::open(fmu_path("A1JumpTracker")).expect("opens");
    let md = fmu.model_description();
    let name = |i: usize| {
        md.variable_at(i)
            .map(|v| v.name.clone())
            .unwrap_or_default()
    };
    for u in &md.model_structure.outputs {
        let out = name(u.index);
        let deps: Vec<String> = u
            .dependencies
            .as_ref()
            .expect("dependencies declared")
            .iter()
            .map(|&i| name(i))
            .collect();
        let on_forces = deps.iter().any(|d| d.starts_with("f_"));
        let on_state = deps.iter().any(|d| d == "q_front_knee");
        assert!(on_state, "{out} depends on the plant state");
        if out.starts_with("tau_") {
            assert!(on_forces, "{out} depends on the MPC forces");
        }
        if out.starts_with("gait_") || out == "jump_distance" {
            assert!(!on_forces, "{out} must not depend on the MPC forces");
        }
        // The per-motor commands (`tau_FR_abduction`, ...) also read the 3D state.
        if ["_FR_", "_FL_", "_RR_", "_RL_"]
            .iter()
            .any(|l| out.contains(l))
        {
            for d in ["base_yaw", "base_roll_rate", "q_RL_calf", "contact_FL"] {
                assert!(deps.iter().any(|x| x == d), "{out} depends on {d}");
            }
        }
    }
    let mpc = Fmu::open(fmu_path("A1JumpMPC")).expect("opens");
    let md = mpc.model_description();
    let f = md.variable("f_front_z").expect("declared");
    let i = md
        .model_variables
        .iter()
        .position(|v| v.name == f.name)
        .expect("indexed")
        + 1;
    let u = md
        .model_structure
        .outputs
        .iter()
        .find(|u| u.index == i)
        .expect("an output");
    let deps = u.dependencies.as_ref().expect("declared");
    for input in ["base_z", "gait_time", "contact_front"] {
        let j = md
            .model_variables
            .iter()
            .position(|v| v.name == input)
            .expect("input")
            + 1;
        assert!(deps.contains(&j), "f_front_z depends on {input}");
    }
}

#[test]
fn landing_parameters_out_of_range_are_refused_naming_the_parameter() {
    for (name, bad) in [
        ("front_landing_lead", 0.5),
        ("rear_landing_follow", 1.5),
        ("rear_landing_edge_margin", -0.1),
        ("trunk_kp_height", -1.0),
        ("trunk_max_pitch_force", f64::NAN),
        ("rear_knee_clearance", 0.6),
        ("rear_knee_step_down", f64::INFINITY),
        ("recover_short", -0.01),
        ("slip_distance", 0.6),
        ("slip_settle", -0.01),
        ("slip_load", -1.0),
        ("slip_max_friction", f64::NAN),
        ("slip_memory", 0.0),
        ("jump_distance_bias", 0.2),
        ("rear_landing_reach", 0.2),
        ("lateral_max_tangential", 1.5),
        ("lateral_max_normal", -0.1),
        ("yaw_kp", -1.0),
        ("abduction_kd", f64::NAN),
    ] {
        let (fmu, mut inst) = tracker_in_initialization();
        let text = match inst.set_real(&[vr(&fmu, name)], &[bad]) {
            Err(e) => format!("{e} {:?}", inst.log().records()),
            Ok(()) => {
                let e = inst.exit_initialization_mode().expect_err("refused");
                format!("{e} {:?}", inst.log().records())
            }
        };
        assert!(text.contains(name), "{name}: {text}");
    }
}
