//! The importer against a real FMU: the FirstOrder test FMU (tests/fmu-first-order),
//! x(t+h) = k·u + (x − k·u)·exp(−h/T), y = x + d·u.

mod common;

use std::path::Path;

use fmi_master::{CallErrorKind, Fmu, Instance, Status, StatusKind};

struct Vrs {
    u: u32,
    x: u32,
    y: u32,
    t: u32,
    k: u32,
    x0: u32,
    d: u32,
    steps: u32,
    at_rest: u32,
    label: u32,
}

fn vrs(fmu: &Fmu) -> Vrs {
    let md = fmu.model_description();
    let vr = |name: &str| {
        md.variable(name)
            .unwrap_or_else(|| panic!("FirstOrder has no variable {name:?}"))
            .value_reference
    };
    Vrs {
        u: vr("u"),
        x: vr("x"),
        y: vr("y"),
        t: vr("T"),
        k: vr("k"),
        x0: vr("x0"),
        d: vr("d"),
        steps: vr("steps"),
        at_rest: vr("at_rest"),
        label: vr("label"),
    }
}

fn open() -> Fmu {
    Fmu::open(common::fmu("FirstOrder")).unwrap()
}

/// Parameters set, initialised at t = 0.
fn initialised(fmu: &Fmu, name: &str, v: &Vrs, params: [f64; 4]) -> Instance {
    let mut inst = fmu.instantiate(name, false, false).unwrap();
    inst.set_real(&[v.t, v.k, v.x0, v.d], &params).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn steps_one_second_at_one_millisecond_like_the_analytic_solution() {
    let fmu = open();
    let v = vrs(&fmu);
    let (tau, k, x0, d, u) = (0.25, 2.0, 0.3, 0.5, 1.5);
    let mut inst = initialised(&fmu, "fo", &v, [tau, k, x0, d]);
    inst.set_real(&[v.u], &[u]).unwrap();
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for n in 0..1000 {
        inst.do_step(n as f64 * h, h, true).unwrap();
        let t = (n + 1) as f64 * h;
        let mut out = [0.0; 2];
        inst.get_real(&[v.x, v.y], &mut out).unwrap();
        let exact = k * u + (x0 - k * u) * (-t / tau).exp();
        worst = worst.max((out[0] - exact).abs());
        assert!(
            (out[1] - (out[0] + d * u)).abs() < 1e-15,
            "y must be x + d·u at t={t}"
        );
    }
    assert!(
        worst < 1e-12,
        "largest deviation from the analytic solution: {worst:e}"
    );

    let mut steps = [0];
    inst.get_integer(&[v.steps], &mut steps).unwrap();
    assert_eq!(steps[0], 1000);
    let mut at_rest = [true];
    inst.get_boolean(&[v.at_rest], &mut at_rest).unwrap();
    assert!(
        !at_rest[0],
        "x is still 4e-2 from k·u after four time constants"
    );
    let last = inst
        .get_real_status(StatusKind::LastSuccessfulTime)
        .unwrap();
    assert!((last - 1.0).abs() < 1e-12, "last successful time {last}");
    inst.terminate().unwrap();
}

/// One full run with a time-varying input; every output sample as bits.
fn run(fmu: &Fmu, name: &str) -> Vec<u64> {
    let v = vrs(fmu);
    let mut inst = initialised(fmu, name, &v, [0.1, 1.5, -0.2, 0.25]);
    let h = 1e-3;
    let mut samples = Vec::with_capacity(2000);
    for n in 0..1000 {
        let t = n as f64 * h;
        inst.set_real(&[v.u], &[(7.0 * t).sin()]).unwrap();
        inst.do_step(t, h, true).unwrap();
        let mut out = [0.0; 2];
        inst.get_real(&[v.x, v.y], &mut out).unwrap();
        samples.extend(out.map(f64::to_bits));
    }
    samples
}

#[test]
fn two_instances_on_two_threads_are_bit_identical() {
    let fmu = open();
    let reference = run(&fmu, "main");
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| run(&fmu, "thread-a"));
        let b = s.spawn(|| run(&fmu, "thread-b"));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(a, reference);
    assert_eq!(b, reference);
}

#[test]
fn an_instance_can_move_to_another_thread() {
    let fmu = open();
    let v = vrs(&fmu);
    let mut inst = initialised(&fmu, "mover", &v, [1.0, 1.0, 0.0, 0.0]);
    inst.set_real(&[v.u], &[1.0]).unwrap();
    let inst = std::thread::spawn(move || {
        inst.do_step(0.0, 0.5, true).unwrap();
        inst
    })
    .join()
    .unwrap();
    let mut x = [0.0];
    inst.get_real(&[v.x], &mut x).unwrap();
    assert!((x[0] - (1.0 - (-0.5f64).exp())).abs() < 1e-15);
}

#[test]
fn setting_an_output_fails_with_the_fmus_own_message() {
    let fmu = open();
    let v = vrs(&fmu);
    let mut inst = initialised(&fmu, "strict", &v, [1.0, 1.0, 0.0, 0.0]);
    inst.log().set_echo(None);
    let err = inst.set_real(&[v.y], &[1.0]).unwrap_err();
    assert_eq!(err.instance(), "strict");
    assert_eq!(err.function(), "fmi2SetReal");
    assert_eq!(err.status(), Some(Status::Error));
    assert!(!err.messages().is_empty(), "no message captured: {err}");
    let text = err.to_string();
    assert!(
        text.starts_with("instance \"strict\": fmi2SetReal: returned fmi2Error"),
        "{text}"
    );
    assert!(text.contains("the FMU logged: "), "{text}");
    // The same message is in the instance's log, from the FMU.
    let logged = inst.log().records();
    let captured = &err.messages()[0];
    assert!(
        logged
            .iter()
            .any(|r| r.from_fmu && r.message == captured.message),
        "{logged:?}"
    );
    assert!(captured.status >= Status::Error);
}

#[test]
fn strings_round_trip_and_bad_arguments_are_refused_before_the_call() {
    let fmu = open();
    let v = vrs(&fmu);
    let mut inst = fmu.instantiate("strings", false, false).unwrap();
    // `label` is a fixed parameter: settable before initialization, readable from it on.
    inst.set_string(&[v.label], &["héllo wörld"]).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_eq!(inst.get_string(&[v.label]).unwrap(), vec!["héllo wörld"]);

    let before = inst.log().records().len();
    let err = inst.set_string(&[v.label], &["nul\0inside"]).unwrap_err();
    assert!(
        matches!(err.kind(), CallErrorKind::InvalidArgument(_)),
        "{err}"
    );
    assert!(err.to_string().contains("NUL"), "{err}");
    let err = inst.set_real(&[v.t, v.k], &[1.0]).unwrap_err();
    assert!(
        err.to_string().contains("2 value references but 1 values"),
        "{err}"
    );
    // Neither reached the FMU, so it had nothing to say.
    assert_eq!(inst.log().records().len(), before);
}

#[test]
fn a_call_in_the_wrong_state_is_an_error_with_the_fmus_reason() {
    let fmu = open();
    let v = vrs(&fmu);
    let inst = fmu.instantiate("early", false, false).unwrap();
    inst.log().set_echo(None);
    // FMI 2.0 allows no fmi2GetReal before initialization mode.
    let mut x = [0.0];
    let err = inst.get_real(&[v.x], &mut x).unwrap_err();
    assert_eq!(err.status(), Some(Status::Error));
    assert!(!err.messages().is_empty(), "{err}");
}

#[test]
fn fmu_state_round_trips_when_the_fmu_offers_it() {
    let fmu = open();
    let v = vrs(&fmu);
    let caps = fmu.co_simulation().clone();
    let mut inst = initialised(&fmu, "state", &v, [0.5, 1.0, 0.0, 0.0]);
    inst.set_real(&[v.u], &[1.0]).unwrap();
    inst.do_step(0.0, 0.1, false).unwrap();
    if !caps.can_get_and_set_fmu_state {
        let err = inst.get_fmu_state().unwrap_err();
        assert!(
            matches!(err.kind(), CallErrorKind::Unsupported { .. }),
            "{err}"
        );
        return;
    }
    let saved = inst.get_fmu_state().unwrap();
    let mut x_saved = [0.0];
    inst.get_real(&[v.x], &mut x_saved).unwrap();
    inst.do_step(0.1, 0.1, false).unwrap();
    inst.set_fmu_state(&saved).unwrap();
    let mut x = [0.0];
    inst.get_real(&[v.x], &mut x).unwrap();
    assert_eq!(x[0].to_bits(), x_saved[0].to_bits());

    if caps.can_serialize_fmu_state {
        let bytes = inst.serialize_fmu_state(&saved).unwrap();
        assert!(!bytes.is_empty());
        inst.do_step(0.1, 0.3, false).unwrap();
        let restored = inst.deserialize_fmu_state(&bytes).unwrap();
        inst.set_fmu_state(&restored).unwrap();
        inst.get_real(&[v.x], &mut x).unwrap();
        assert_eq!(x[0].to_bits(), x_saved[0].to_bits());
        inst.free_fmu_state(restored).unwrap();
    }

    // A state is tied to the instance that made it.
    let mut other = fmu.instantiate("other", false, false).unwrap();
    let err = other.set_fmu_state(&saved).unwrap_err();
    assert!(
        err.to_string().contains("belongs to another instance"),
        "{err}"
    );
    drop(saved); // freed by `inst` at its next state call or its drop
    let _again = inst.get_fmu_state().unwrap();
}

#[test]
fn instances_keep_the_library_and_folder_alive_after_the_fmu_is_dropped() {
    let fmu = open();
    let v = vrs(&fmu);
    let dir = fmu.dir().to_path_buf();
    let uri = fmu.resource_uri().to_string();
    assert!(uri.starts_with("file:///"), "{uri}");
    assert!(uri.ends_with("/resources/"), "{uri}");
    assert!(dir.join("resources").is_dir());
    assert_eq!(
        uri,
        fmi_master::directory_uri(&dir.join("resources")).unwrap()
    );

    let mut inst = initialised(&fmu, "survivor", &v, [1.0, 1.0, 0.0, 0.0]);
    drop(fmu);
    assert!(dir.exists(), "folder removed while an instance lives");
    inst.do_step(0.0, 0.01, true).unwrap();
    drop(inst);
    assert!(
        !Path::new(&dir).exists(),
        "folder not removed after the last instance"
    );
}

#[test]
fn reset_returns_to_instantiated() {
    let fmu = open();
    let v = vrs(&fmu);
    let mut inst = initialised(&fmu, "reset", &v, [1.0, 1.0, 0.0, 0.0]);
    inst.set_real(&[v.u], &[1.0]).unwrap();
    inst.do_step(0.0, 0.5, true).unwrap();
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut steps = [0];
    inst.get_integer(&[v.steps], &mut steps).unwrap();
    assert_eq!(steps[0], 0);
}
