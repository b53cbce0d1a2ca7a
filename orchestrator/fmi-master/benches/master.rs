//! The master's own overhead per 1 ms macro step, with three trivial FMUs and 30
//! connections (issue 5: at most 2 µs median).
//!
//! Method. The FMUs are the probe fixture (tests/fixtures/probe_fmu.c, compiled here): its
//! fmi2Get/SetReal copy values and its fmi2DoStep copies 64 doubles, so an FMU's own work is
//! a few nanoseconds. Three probes at 1 ms are wired in a ring, `out[i] -> in[i]` for 10
//! signals each, 30 connections. Two loops are timed:
//!
//! - `master`: `Master::step()`, one macro step per call: the schedule, the cached plan, 3
//!   fmi2GetReal (10 values each), 3 fmi2SetReal (10 values), NaN checks, 3 fmi2DoStep;
//! - `direct`: the same 9 FMI calls with the same values made by hand through the importer's
//!   `Instance` API, no master: the FMUs' time plus the FFI and importer cost of the calls.
//!
//! `master - direct` is the master's bookkeeping. Each figure is the median over 101
//! samples of the mean time per macro step in a batch of 2000 steps, after a warm-up.
//! A mixed-rate case (one probe at 1/30 s, so two plans alternate) is reported too.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use common::probe::{self, Comp, ProbeSpec};
use common::sim::Sim;
use fmi_master::Master;

const SIGNALS: usize = 10;
const SAMPLES: usize = 101;
const BATCH: usize = 2000;

fn system(periods: [&str; 3]) -> Sim {
    let names = ["P0", "P1", "P2"];
    let comps: Vec<Comp<'_>> = names
        .iter()
        .zip(periods)
        .map(|(name, period)| Comp {
            name,
            source: "probe.fmu",
            period,
            parameters: &[],
        })
        .collect();
    let mut conns: Vec<(String, String)> = Vec::new();
    for (i, from) in names.iter().enumerate() {
        let to = names[(i + 1) % 3];
        for s in 0..SIGNALS {
            conns.push((format!("{from}.out[{s}]"), format!("{to}.in[{s}]")));
        }
    }
    let conn_refs: Vec<(&str, &str, &str)> = conns
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str(), ""))
        .collect();
    // Long enough never to end during the benchmark.
    let ssd = probe::ssd(&comps, &conn_refs, "1000000");
    Sim::new(&ssd, |dir: &Path| {
        probe::fmu(
            dir,
            "probe.fmu",
            &ProbeSpec {
                feedthrough: true,
                array: SIGNALS,
                unit: None,
            },
        );
    })
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Median ns per call of `f` over the samples.
fn measure(mut f: impl FnMut()) -> f64 {
    for _ in 0..20_000 {
        f();
    }
    let samples = (0..SAMPLES)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..BATCH {
                f();
            }
            start.elapsed().as_nanos() as f64 / BATCH as f64
        })
        .collect();
    median(samples)
}

fn master_step(sim: &Sim) -> (f64, Master) {
    let mut m = sim.master(&[]).expect("the benchmark system builds");
    m.initialize(&sim.opened.bound.parameters)
        .expect("initializes");
    let ns = measure(|| {
        black_box(m.step().expect("steps"));
    });
    (ns, m)
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --benches` runs this once, quickly.
    let quick = !std::env::args().any(|a| a == "--bench");
    let sim = system(["0.001", "0.001", "0.001"]);
    assert_eq!(sim.opened.bound.connections.len(), 3 * SIGNALS);
    if quick {
        let mut m = sim.master(&[]).unwrap();
        m.initialize(&sim.opened.bound.parameters).unwrap();
        for _ in 0..100 {
            m.step().unwrap();
        }
        println!("master bench: smoke run ok (run `cargo bench -p fmi-master` to measure)");
        return;
    }

    let (master_ns, master) = master_step(&sim);
    drop(master);

    // The same FMI calls by hand, on fresh instances of the same FMU.
    let fmu = sim.opened.component_fmus(&sim.loaded.spec)[0];
    let mut instances: Vec<_> = (0..3)
        .map(|i| {
            let mut inst = fmu
                .instantiate(&format!("direct{i}"), false, false)
                .unwrap();
            inst.setup_experiment(None, 0.0, None).unwrap();
            inst.enter_initialization_mode().unwrap();
            inst.exit_initialization_mode().unwrap();
            inst
        })
        .collect();
    let outs: Vec<u32> = (0..SIGNALS as u32).map(|s| 200 + s).collect();
    let ins: Vec<u32> = (0..SIGNALS as u32).map(|s| 100 + s).collect();
    let mut values = [[0.0f64; SIGNALS]; 3];
    let mut k = 0u64;
    let direct_ns = measure(|| {
        let t = k as f64 / 1000.0;
        for (inst, v) in instances.iter().zip(values.iter_mut()) {
            inst.get_real(&outs, v).unwrap();
        }
        for (i, inst) in instances.iter_mut().enumerate() {
            let v = values[(i + 2) % 3];
            inst.set_real(&ins, &v).unwrap();
        }
        for inst in instances.iter_mut() {
            inst.do_step(t, 0.001, true).unwrap();
        }
        k += 1;
    });
    drop(instances);

    let mixed = system(["1/30", "0.001", "0.001"]);
    let (mixed_ns, _m) = master_step(&mixed);

    println!("3 probe FMUs at 1 ms, 30 connections (ring of 10 signals each):");
    println!("  master: Master::step()          median {master_ns:8.1} ns per macro step");
    println!("  direct: same 9 FMI calls by hand median {direct_ns:8.1} ns per macro step");
    println!(
        "  master overhead (master - direct): {:.1} ns = {:.3} us per 1 ms macro step (target <= 2 us)",
        master_ns - direct_ns,
        (master_ns - direct_ns) / 1000.0
    );
    println!(
        "mixed rates (P0 at 1/30 s, P1 and P2 at 1 ms): master median {mixed_ns:.1} ns per macro step"
    );
}
