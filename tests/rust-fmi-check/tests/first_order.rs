//! Loads and steps the FirstOrder test FMU through rust-fmi and checks the analytic solution.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.value_reference)
        .unwrap_or_else(|| panic!("rust-fmi sees no variable '{name}'"))
}

#[test]
fn first_order_matches_its_analytic_solution_under_rust_fmi() {
    let path = rust_fmi_check::fmu_path("FirstOrder");
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask fmus` first",
        path.display()
    );
    let import: Fmi2Import = fmi::import::from_path(&path).expect("rust-fmi loads the FMU");
    let (u, x, t_const, k, x0) = (
        vr(&import, "u"),
        vr(&import, "x"),
        vr(&import, "T"),
        vr(&import, "k"),
        vr(&import, "x0"),
    );
    let mut inst = import
        .instantiate_cs("rust-fmi", false, true)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    let (tau, gain, start) = (0.25, 2.0, 0.5);
    inst.set_real(&[t_const, k, x0], &[tau, gain, start])
        .expect("parameters");
    inst.exit_initialization_mode().expect("exit init");

    let (h, input) = (1e-3, 1.5);
    let mut t = 0.0;
    for n in 0..1000 {
        inst.set_real(&[u], &[input]).expect("set u");
        inst.do_step(t, h, true).expect("do_step");
        t = (n + 1) as f64 * h;
        let mut out = [0.0];
        inst.get_real(&[x], &mut out).expect("get x");
        let exact = gain * input + (start - gain * input) * (-t / tau).exp();
        // The FMU integrates exactly (x(t+h) = ku + (x-ku)e^{-h/T}); the only error is the
        // rounding of 1000 products, a few ulps of |x| ~ 3.
        assert!(
            (out[0] - exact).abs() < 1e-12,
            "t={t}: {} vs {exact}",
            out[0]
        );
    }
    inst.terminate().expect("terminate");
}

/// Every packaged FMU loads, initializes with its defaults and steps under rust-fmi.
#[test]
fn every_packaged_fmu_steps_under_rust_fmi() {
    let dir = rust_fmi_check::fmu_path("x")
        .parent()
        .map(std::path::Path::to_path_buf)
        .expect("an FMU folder");
    let mut fmus: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask fmus` first", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    assert!(!fmus.is_empty(), "no FMU in {}", dir.display());
    for path in fmus {
        let import: Fmi2Import = fmi::import::from_path(&path)
            .unwrap_or_else(|e| panic!("{}: rust-fmi cannot load it: {e}", path.display()));
        let mut inst = import
            .instantiate_cs("rust-fmi", false, true)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("enter init");
        if path.file_stem().is_some_and(|s| s == "A1Bridge") {
            // The hardware bridge needs a robot on its link; without one, initialization
            // must fail cleanly (after its connect_timeout), not hang or crash. Its run over
            // loopback is tests/tests/bridge.rs in the workspace.
            assert!(
                inst.exit_initialization_mode().is_err(),
                "{}: initialized without a robot",
                path.display()
            );
            continue;
        }
        inst.exit_initialization_mode().expect("exit init");
        let h = 1e-3;
        for n in 0..100 {
            inst.do_step(n as f64 * h, h, true)
                .unwrap_or_else(|e| panic!("{}: step {n}: {e:?}", path.display()));
        }
        inst.terminate().expect("terminate");
    }
}
