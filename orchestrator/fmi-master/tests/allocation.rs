//! The master allocates nothing on the heap per macro step once running (issue 15: "the
//! master and tracker: no allocation per tick"): not in `Master::step` (schedule, cached
//! plans, batched get/set, delay and latency lines), and not in a whole logged run, whose
//! allocation count must not grow with the number of ticks (results.csv rows are formatted
//! into a reused line and written in blocks).
//!
//! Counted with a global allocator in this test binary. The FMUs are the probe fixture (C,
//! `tests/fixtures/probe_fmu.c`): their own allocations go to libc, not through this
//! allocator, so the counts are the master's and the importer's alone. Only the counting
//! thread's allocations count (the harness allocates on its own threads meanwhile, e.g. to
//! report another test's result).

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;

use common::probe::{self, Comp, ProbeSpec};
use common::sim::Sim;
use fmi_master::{execute, load, Overrides, RunOptions};

struct Counting;

thread_local! {
    /// Whether this thread counts, and its count. Const-initialised and without a
    /// destructor, so the allocator can use them without allocating.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    if COUNTING.with(Cell::get) {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
    }
}

// SAFETY: forwards every call unchanged to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract for `alloc` is passed on as it is.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System.alloc`/`realloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: the caller's contract for `realloc` is passed on as it is.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by this thread while `f` runs.
fn allocations<T>(f: impl FnOnce() -> T) -> (T, usize) {
    ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    let r = f();
    COUNTING.with(|c| c.set(false));
    (r, ALLOCATIONS.with(Cell::get))
}

const SIGNALS: usize = 10;

/// Three probes in a ring of 10 signals each: two at 1 ms, one at 1/30 s (so the plans of
/// different due sets alternate, as the MPC and the 1 kHz components do), with a
/// latency line and a delay line among the connections.
fn ssd(stop: &str) -> String {
    let comps = [
        Comp {
            name: "P0",
            source: "probe.fmu",
            period: "0.001",
            parameters: &[],
        },
        Comp {
            name: "P1",
            source: "probe.fmu",
            period: "0.001",
            parameters: &[],
        },
        Comp {
            name: "P2",
            source: "probe.fmu",
            period: "1/30",
            parameters: &[],
        },
    ];
    let names = ["P0", "P1", "P2"];
    let mut conns: Vec<(String, String, &str)> = Vec::new();
    for (i, from) in names.iter().enumerate() {
        let to = names[(i + 1) % 3];
        for s in 0..SIGNALS {
            let annotation = match (i, s) {
                (0, 0) => "latency=\"0.003\"",
                // The ring has direct feedthrough everywhere: one delay breaks the loop.
                (2, _) => "delay=\"true\"",
                _ => "",
            };
            conns.push((
                format!("{from}.out[{s}]"),
                format!("{to}.in[{s}]"),
                annotation,
            ));
        }
    }
    let refs: Vec<(&str, &str, &str)> = conns
        .iter()
        .map(|(a, b, n)| (a.as_str(), b.as_str(), *n))
        .collect();
    probe::ssd(&comps, &refs, stop)
}

fn put_probe(dir: &Path) {
    probe::fmu(
        dir,
        "probe.fmu",
        &ProbeSpec {
            feedthrough: true,
            array: SIGNALS,
            unit: None,
        },
    );
}

#[test]
fn a_macro_step_allocates_nothing() {
    let sim = Sim::new(&ssd("1000"), put_probe);
    let mut master = sim
        .master(&[("P0", "out[0]"), ("P2", "out[3]")])
        .expect("the system builds");
    master
        .initialize(&sim.opened.bound.parameters)
        .expect("initializes");
    // Warm-up: the first ticks compile the plan of each due set (1 ms alone, and with the
    // 1/30 s component) and fill the lines; that may allocate, once.
    for _ in 0..200 {
        master.step().expect("steps");
    }
    let (steps, n) = allocations(|| {
        let mut steps = 0;
        for _ in 0..5000 {
            if master.step().expect("steps").is_some() {
                steps += 1;
            }
        }
        steps
    });
    assert_eq!(steps, 5000, "the run ended early");
    assert_eq!(
        n, 0,
        "{n} allocations in 5000 macro steps of a mixed-rate system"
    );
}

/// The allocations of a whole logged run of `stop` seconds (loading not counted).
fn run_allocations(stop: &str) -> (usize, usize) {
    let dir = tempfile::tempdir().unwrap();
    let sys = dir.path().join("sys");
    std::fs::create_dir(&sys).unwrap();
    put_probe(&sys);
    std::fs::write(sys.join("SystemStructure.ssd"), ssd(stop)).unwrap();
    let scenario = dir.path().join("s.toml");
    // Every tick logged: the CSV writer's per-row path at its busiest.
    std::fs::write(
        &scenario,
        "system = \"sys\"\n[log]\nperiod = \"1/1000\"\n\
         variables = { P0 = [\"out[*]\"], P1 = [\"out[*]\"], P2 = [\"out[*]\"] }\n",
    )
    .unwrap();
    let loaded = load(&scenario, &Overrides::default(), &[]).expect("the scenario loads");
    let options = RunOptions {
        output: dir.path().join("out"),
        real_time: None,
        fmu_logging: false,
    };
    let (outcome, n) = allocations(|| execute(&loaded, &options, &mut |_, _| {}));
    let outcome = outcome.expect("the run completes");
    let (_, rows) = fmi_master::read_csv(&outcome.results).unwrap();
    (n, rows.len())
}

#[test]
fn a_logged_run_allocates_the_same_for_any_length() {
    let (short, short_rows) = run_allocations("1");
    let (long, long_rows) = run_allocations("6");
    assert_eq!((short_rows, long_rows), (1001, 6001));
    // Set-up, the files and run.json cost the same in both (2692 allocations each when
    // this was written); nothing may scale with the 5000 extra ticks and rows. Slack of 2:
    // run.json holds wall-clock figures, whose digits can make a buffer double once more;
    // anything per tick or per row would be thousands.
    assert!(
        long <= short + 2,
        "a 6 s run allocates {long} times, a 1 s run {short}: {} more for 5000 more ticks",
        long - short
    );
}
