//! The master algorithm against real FMUs: exact multi-rate time, data-flow ordering with
//! feedthrough (checked against hand-written loops, bit for bit), algebraic loops and their
//! breaking, latency, and failures mid-run.
#![cfg(target_os = "linux")]

mod common;

use common::probe::{self, Comp, ProbeSpec};
use common::sim::Sim;
use fmi_master::{Master, RunError, ValueRef};

fn real(m: &Master, i: usize) -> f64 {
    match m.value(m.observed(i)) {
        ValueRef::Real(x) => x,
        other => panic!("not a Real: {other:?}"),
    }
}

fn int(m: &Master, i: usize) -> i32 {
    match m.value(m.observed(i)) {
        ValueRef::Int(x) => x,
        other => panic!("not an Integer: {other:?}"),
    }
}

/// Runs to the end, calling `each` after every tick.
fn run(sim: &Sim, m: &mut Master, mut each: impl FnMut(&Master, fmi_master::Due)) {
    m.initialize(&sim.opened.bound.parameters).unwrap();
    while let Some(due) = m.step().unwrap() {
        each(m, due);
    }
    m.terminate().unwrap();
}

#[test]
fn ten_seconds_give_exactly_300_and_10000_steps_at_exact_points() {
    let ssd = probe::ssd(
        &[
            Comp {
                name: "MPC",
                source: "mpc.fmu",
                period: "1/30",
                parameters: &[],
            },
            Comp {
                name: "Plant",
                source: "plant.fmu",
                period: "0.001",
                parameters: &[],
            },
        ],
        &[("Plant.x", "MPC.u", ""), ("MPC.y", "Plant.u", "")],
        "10",
    );
    let sim = Sim::new(&ssd, |dir| {
        probe::fmu(dir, "mpc.fmu", &ProbeSpec::default());
        probe::fmu(dir, "plant.fmu", &ProbeSpec::default());
    });
    let mut m = sim
        .master(&[
            ("MPC", "steps"),
            ("MPC", "bad_steps"),
            ("MPC", "t_last"),
            ("MPC", "h_last"),
            ("Plant", "steps"),
            ("Plant", "bad_steps"),
            ("Plant", "t_last"),
        ])
        .unwrap();
    // The probe checks every (t, h) against (k*num)/den and num/den, bit for bit.
    m.instance(0).set_integer(&[11, 12], &[1, 30]).unwrap();
    let (mut mpc_k, mut plant_k) = (0u64, 0u64);
    run(&sim, &mut m, |m, due| {
        let t = m.time(due.n);
        if due.is_due(0) {
            assert_eq!(
                t.to_bits(),
                (mpc_k as f64 / 30.0).to_bits(),
                "MPC tick {mpc_k}"
            );
            mpc_k += 1;
        }
        if due.is_due(1) {
            assert_eq!(
                t.to_bits(),
                (plant_k as f64 / 1000.0).to_bits(),
                "plant tick {plant_k}"
            );
            plant_k += 1;
        }
    });
    assert_eq!(
        (mpc_k, plant_k),
        (301, 10_001),
        "evaluations, the stop time included"
    );
    assert_eq!((m.steps(0), m.steps(1)), (300, 10_000));
    // What the FMUs themselves counted, read at the stop time.
    assert_eq!((int(&m, 0), int(&m, 1)), (300, 0));
    assert_eq!((int(&m, 4), int(&m, 5)), (10_000, 0));
    assert_eq!(real(&m, 2).to_bits(), (299.0f64 / 30.0).to_bits());
    assert_eq!(real(&m, 3).to_bits(), (1.0f64 / 30.0).to_bits());
    assert_eq!(real(&m, 6).to_bits(), (9999.0f64 / 1000.0).to_bits());
    assert_eq!(m.stop_time(), 10.0);
}

#[test]
fn an_hour_at_odd_rates_does_not_drift() {
    let ssd = probe::ssd(
        &[
            Comp {
                name: "A",
                source: "p.fmu",
                period: "1/7",
                parameters: &[],
            },
            Comp {
                name: "B",
                source: "p.fmu",
                period: "3/11",
                parameters: &[],
            },
        ],
        &[],
        "3600",
    );
    let sim = Sim::new(&ssd, |dir| {
        probe::fmu(dir, "p.fmu", &ProbeSpec::default());
    });
    let mut m = sim
        .master(&[
            ("A", "steps"),
            ("A", "bad_steps"),
            ("B", "steps"),
            ("B", "bad_steps"),
        ])
        .unwrap();
    m.instance(0).set_integer(&[11, 12], &[1, 7]).unwrap();
    m.instance(1).set_integer(&[11, 12], &[3, 11]).unwrap();
    run(&sim, &mut m, |_, _| {});
    // 3600 s = 25200 periods of 1/7 s; 3600 / (3/11) = 13200.
    assert_eq!((int(&m, 0), int(&m, 1)), (25_200, 0));
    assert_eq!((int(&m, 2), int(&m, 3)), (13_200, 0));
}

/// FirstOrder's exact step, written as the FMU computes it.
fn lag(x: f64, u: f64, k: f64, t_const: f64, h: f64) -> f64 {
    let target = k * u;
    target + (x - target) * (-h / t_const).exp()
}

#[test]
fn a_multirate_feedthrough_chain_matches_a_hand_written_closed_loop() {
    let fo = common::fmu("FirstOrder");
    let src = fo.to_str().unwrap();
    // A (1/30 s) -> B (1 ms) -> C (1 ms) through y = x + d*u, closed by C.x -> A.u.
    let params_a = [("T", "0.2"), ("k", "-2"), ("x0", "1"), ("d", "0.5")];
    let params_b = [("T", "0.05"), ("k", "1.5"), ("x0", "0"), ("d", "0.25")];
    let params_c = [("T", "0.1"), ("k", "1"), ("x0", "0.5"), ("d", "0.75")];
    let ssd = probe::ssd(
        &[
            Comp {
                name: "A",
                source: src,
                period: "1/30",
                parameters: &params_a,
            },
            Comp {
                name: "B",
                source: src,
                period: "1/1000",
                parameters: &params_b,
            },
            Comp {
                name: "C",
                source: src,
                period: "1/1000",
                parameters: &params_c,
            },
        ],
        &[("A.y", "B.u", ""), ("B.y", "C.u", ""), ("C.x", "A.u", "")],
        "1",
    );
    let sim = Sim::new(&ssd, |_| {});
    let mut m = sim
        .master(&[("A", "y"), ("B", "y"), ("C", "y"), ("C", "x"), ("A", "x")])
        .unwrap();

    // The hand-written loop, in ticks of 1/3000 s: A every 100, B and C every 3.
    let (ha, hb) = (1.0f64 / 30.0, 1.0f64 / 1000.0);
    let (mut xa, mut xb, mut xc) = (1.0f64, 0.0f64, 0.5f64);
    let (mut ya, mut yb, mut cx) = (0.0f64, 0.0f64, 0.0f64);
    let mut checked = 0;
    run(&sim, &mut m, |m, due| {
        let n = due.n;
        let (da, db) = (n % 100 == 0, n % 3 == 0);
        let mut yc = f64::NAN;
        if db {
            cx = xc; // C.x has no feedthrough: read first
        }
        let mut ua = f64::NAN;
        if da {
            ua = cx;
            ya = xa + 0.5 * ua;
        }
        let (mut ub, mut uc) = (f64::NAN, f64::NAN);
        if db {
            ub = ya;
            yb = xb + 0.25 * ub;
            uc = yb;
            yc = xc + 0.75 * uc;
        }
        if db {
            assert_eq!(real(m, 0).to_bits(), ya.to_bits(), "A.y at tick {n}");
            assert_eq!(real(m, 1).to_bits(), yb.to_bits(), "B.y at tick {n}");
            assert_eq!(real(m, 2).to_bits(), yc.to_bits(), "C.y at tick {n}");
            assert_eq!(real(m, 3).to_bits(), cx.to_bits(), "C.x at tick {n}");
            checked += 1;
        }
        if da && n + 100 <= 3000 {
            xa = lag(xa, ua, -2.0, 0.2, ha);
        }
        if db && n + 3 <= 3000 {
            xb = lag(xb, ub, 1.5, 0.05, hb);
            xc = lag(xc, uc, 1.0, 0.1, hb);
        }
    });
    assert_eq!(checked, 1001);
    assert_eq!(real(&m, 4).to_bits(), xa.to_bits());
}

fn loop_system(annotation: &str) -> String {
    let fo = common::fmu("FirstOrder");
    let src = fo.to_str().unwrap().to_string();
    let pa = [("T", "0.1"), ("k", "1"), ("x0", "1"), ("d", "0.5")];
    let pb = [("T", "0.2"), ("k", "-1"), ("x0", "0"), ("d", "0.5")];
    probe::ssd(
        &[
            Comp {
                name: "A",
                source: &src,
                period: "0.01",
                parameters: &pa,
            },
            Comp {
                name: "B",
                source: &src,
                period: "0.01",
                parameters: &pb,
            },
        ],
        &[("A.y", "B.u", ""), ("B.y", "A.u", annotation)],
        "0.5",
    )
}

#[test]
fn an_algebraic_loop_is_reported_with_its_variables() {
    let sim = Sim::new(&loop_system(""), |_| {});
    let err = sim.master(&[]).unwrap_err();
    let RunError::Loop(l) = &err else {
        panic!("not a loop error: {err}");
    };
    let mut vars = l.variables.clone();
    vars.sort();
    assert_eq!(vars, ["A.u", "A.y", "B.u", "B.y"]);
    // In data-flow order: each output is followed by the input it feeds.
    let i = l.variables.iter().position(|v| v == "A.y").unwrap();
    assert_eq!(l.variables[(i + 1) % 4], "B.u");
    let msg = err.to_string();
    assert!(msg.contains("algebraic loop"), "{msg}");
    assert!(
        msg.contains("A.y -> B.u") && msg.contains("B.y -> A.u"),
        "{msg}"
    );
    assert!(msg.contains("delay = true"), "{msg}");
}

#[test]
fn a_unit_delay_breaks_the_loop_with_the_expected_values() {
    let sim = Sim::new(&loop_system("delay=\"true\""), |_| {});
    let mut m = sim.master(&[("A", "y"), ("B", "y"), ("A", "u")]).unwrap();
    let h = 0.01f64;
    let (mut xa, mut xb) = (1.0f64, 0.0f64);
    // Initialization: A.u keeps its start value 0; B.y(init) feeds the delay.
    let ya0 = xa + 0.5 * 0.0;
    let mut prev = xb + 0.5 * ya0;
    let mut ticks = 0;
    run(&sim, &mut m, |m, due| {
        let ua = prev;
        let ya = xa + 0.5 * ua;
        let yb = xb + 0.5 * ya;
        assert_eq!(real(m, 2).to_bits(), ua.to_bits(), "A.u at tick {ticks}");
        assert_eq!(real(m, 0).to_bits(), ya.to_bits(), "A.y at tick {ticks}");
        assert_eq!(real(m, 1).to_bits(), yb.to_bits(), "B.y at tick {ticks}");
        prev = yb;
        if !due.last {
            xa = lag(xa, ua, 1.0, 0.1, h);
            xb = lag(xb, ya, -1.0, 0.2, h);
        }
        ticks += 1;
    });
    assert_eq!(ticks, 51);
}

#[test]
fn latency_delivers_the_sample_five_ticks_later() {
    let ssd = probe::ssd(
        &[
            Comp {
                name: "Src",
                source: "p.fmu",
                period: "0.001",
                parameters: &[],
            },
            Comp {
                name: "Dst",
                source: "p.fmu",
                period: "0.001",
                parameters: &[],
            },
        ],
        &[("Src.t_last", "Dst.u", "latency=\"0.005\"")],
        "0.1",
    );
    let sim = Sim::new(&ssd, |dir| {
        probe::fmu(dir, "p.fmu", &ProbeSpec::default());
    });
    let mut m = sim.master(&[("Dst", "u"), ("Src", "t_last")]).unwrap();
    let mut seen = Vec::new();
    run(&sim, &mut m, |m, _| seen.push((real(m, 0), real(m, 1))));
    for (n, (u, _)) in seen.iter().enumerate() {
        // Src.t_last at tick m is (m-1)/1000 (0 at tick 0); Dst sees tick n-5's sample.
        let expect = if n < 6 { 0.0 } else { (n - 6) as f64 / 1000.0 };
        assert_eq!(u.to_bits(), expect.to_bits(), "tick {n}");
    }
    assert_eq!(seen.len(), 101);
}

fn failing_system(nan: bool) -> Sim {
    let params: Vec<(&str, &str)> = if nan {
        vec![("nan_time", "0.005")]
    } else {
        vec![("fail_time", "0.0105")]
    };
    let ssd = probe::ssd(
        &[
            Comp {
                name: "Bad",
                source: "bad.fmu",
                period: "0.001",
                parameters: &params,
            },
            Comp {
                name: "Good",
                source: "good.fmu",
                period: "0.001",
                parameters: &[],
            },
        ],
        &[("Bad.y", "Good.u", "")],
        "1",
    );
    Sim::new(&ssd, |dir| {
        probe::fmu(dir, "bad.fmu", &ProbeSpec::default());
        probe::fmu(dir, "good.fmu", &ProbeSpec::default());
    })
}

/// Runs until the error; returns it, with the libraries' (freed, alive) counters after the
/// master is dropped.
fn run_to_failure(sim: &Sim, status: i32) -> (RunError, (i32, i32), (i32, i32)) {
    let mut m = sim.master(&[]).unwrap();
    m.instance(0).set_integer(&[8], &[status]).unwrap();
    m.initialize(&sim.opened.bound.parameters).unwrap();
    let err = loop {
        match m.step() {
            Ok(Some(_)) => {}
            Ok(None) => panic!("the run did not fail"),
            Err(e) => break e,
        }
    };
    let _ = m.terminate();
    drop(m);
    let fmus = sim.opened.component_fmus(&sim.loaded.spec);
    (
        err,
        probe::counters(fmus[0].dir()),
        probe::counters(fmus[1].dir()),
    )
}

#[test]
fn an_error_mid_run_names_component_call_and_time_and_frees_everything() {
    for (status, name) in [(3, "fmi2Error"), (2, "fmi2Discard")] {
        let sim = failing_system(false);
        let (err, bad, good) = run_to_failure(&sim, status);
        let msg = err.to_string();
        assert_eq!(err.component(), Some("Bad"), "{msg}");
        assert_eq!(err.time(), Some(0.011), "{msg}");
        for needle in [
            "at t = 0.011 s",
            "\"Bad\"",
            "fmi2DoStep",
            name,
            "failing on purpose",
        ] {
            assert!(msg.contains(needle), "{needle:?} not in {msg}");
        }
        assert_eq!(bad, (1, 0), "Bad's instance freed");
        assert_eq!(good, (1, 0), "Good's instance freed");
    }
}

#[test]
fn a_fatal_error_abandons_that_fmu_but_frees_the_others() {
    let sim = failing_system(false);
    let (err, bad, good) = run_to_failure(&sim, 4);
    assert!(err.to_string().contains("fmi2Fatal"), "{err}");
    // FMI 2.0 allows no call at all after fmi2Fatal, fmi2FreeInstance included.
    assert_eq!(bad, (0, 1));
    assert_eq!(good, (1, 0));
}

#[test]
fn a_nan_on_a_connection_stops_the_run_naming_it() {
    let sim = failing_system(true);
    let (err, bad, good) = run_to_failure(&sim, 3);
    let msg = err.to_string();
    assert_eq!(err.time(), Some(0.005), "{msg}");
    assert!(msg.contains("NaN on connection Bad.y -> Good.u"), "{msg}");
    assert_eq!((bad, good), ((1, 0), (1, 0)));
}

#[test]
fn the_plan_follows_feedthrough_not_components() {
    // Plant -> Ctrl -> Plant is a component cycle, but the plant's x has no feedthrough.
    let ssd = probe::ssd(
        &[
            Comp {
                name: "Plant",
                source: "p.fmu",
                period: "0.001",
                parameters: &[],
            },
            Comp {
                name: "Ctrl",
                source: "p.fmu",
                period: "0.001",
                parameters: &[],
            },
        ],
        &[("Plant.x", "Ctrl.u", ""), ("Ctrl.y", "Plant.u", "")],
        "0.01",
    );
    let sim = Sim::new(&ssd, |dir| {
        probe::fmu(dir, "p.fmu", &ProbeSpec::default());
    });
    let m = sim.master(&[]).unwrap();
    let order = m.describe_plan(&[true, true]).unwrap();
    assert_eq!(
        order,
        ["get Plant: x", "set Ctrl: u", "get Ctrl: y", "set Plant: u"]
    );
}
