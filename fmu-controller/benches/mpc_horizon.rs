//! Cost curve of the MPC tick against the horizon length (issue 15, item 6):
//! `N = 5, 10, 15, 20` stages of the default 1/30 s, on the same three problem
//! sets as `mpc_qp` (double stance, rear-leg take-off, a horizon through
//! flight; 64 perturbed states each around the synthetic jump reference of
//! `tests/common`). The horizon is a public parameter: `MpcSettings::stages`
//! for the solver and the `HorizonPlan` the problems are built with.
//!
//! Reported per (N, set): force variables in contact, median and p99 of the
//! tick's wall time over the ticks that were not preempted (Linux schedstat),
//! the mean thread CPU time per tick, and clarabel's median iterations.
//!
//! Run with `cargo bench -p fmu-controller --bench mpc_horizon`.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::time::Instant;

use fmu_controller::{Mpc, MpcSettings, SrbState, Stage};

const PROBLEMS: u64 = 64;
const ROUNDS: usize = 20;

/// `(on-CPU ns, run-queue wait ns)` of this thread (Linux schedstat).
fn schedstat() -> Option<(u64, u64)> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let mut f = s.split_whitespace().map(|v| v.parse::<u64>().ok());
    Some((f.next()??, f.next()??))
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i]
}

fn main() {
    let srb = common::srb();
    let reference = common::Reference::new(&srb);
    let sets: [(&str, f64, f64); 3] = [
        ("stance (both legs)", 0.0, common::TAKEOFF_S),
        ("take-off (rear leg)", 0.40, common::TAKEOFF_S),
        ("through flight", 0.45, common::END_S),
    ];
    println!(
        "MPC tick against the horizon N; {PROBLEMS} problems × {ROUNDS} rounds per set; times of non-preempted ticks"
    );
    println!(
        "{:>3} {:<20} {:>5} {:>12} {:>12} {:>12} {:>6}",
        "N", "set", "vars", "median µs", "p99 µs", "CPU/tick µs", "iters"
    );
    for n in [5usize, 10, 15, 20] {
        let settings = MpcSettings {
            stages: n,
            ..MpcSettings::default()
        };
        for (name, now, takeoff) in sets {
            let problems: Vec<(SrbState, Vec<Stage>)> = (0..PROBLEMS)
                .map(|seed| common::problem(&reference, n, now, takeoff, seed))
                .collect();
            let Ok(mut mpc) = Mpc::new(srb, settings) else {
                eprintln!("MPC setup failed for N = {n}");
                return;
            };
            let active = problems[0]
                .1
                .iter()
                .map(|s| 2 * s.contact.iter().filter(|c| **c).count())
                .sum::<usize>();
            let mut undisturbed = Vec::with_capacity(problems.len() * ROUNDS);
            let mut all = Vec::with_capacity(problems.len() * ROUNDS);
            let mut iters = Vec::with_capacity(problems.len());
            let mut cpu_ns = 0u64;
            let mut timed = 0usize;
            for round in 0..=ROUNDS {
                for (x, st) in &problems {
                    let before = schedstat();
                    let start = Instant::now();
                    let out = mpc.solve(black_box(x), black_box(st));
                    let elapsed = start.elapsed().as_secs_f64();
                    let after = schedstat();
                    let Ok(out) = out else {
                        eprintln!("malformed bench problem");
                        return;
                    };
                    if round == 0 {
                        iters.push(out.iterations);
                        continue;
                    }
                    all.push(elapsed);
                    if let (Some(b), Some(a)) = (before, after) {
                        cpu_ns += a.0 - b.0;
                        timed += 1;
                        if a.1 == b.1 {
                            undisturbed.push(elapsed);
                        }
                    }
                }
            }
            // Without schedstat (not Linux) every tick counts.
            let times = if undisturbed.is_empty() {
                &mut all
            } else {
                &mut undisturbed
            };
            times.sort_by(f64::total_cmp);
            iters.sort_unstable();
            println!(
                "{n:>3} {name:<20} {active:>5} {:>12.1} {:>12.1} {:>12.1} {:>6}",
                1e6 * percentile(times, 0.5),
                1e6 * percentile(times, 0.99),
                cpu_ns as f64 * 1e-3 / timed.max(1) as f64,
                iters[iters.len() / 2],
            );
        }
    }
}
