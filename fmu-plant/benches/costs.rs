//! Cost curves of the plant (issue 15, item 6): one 1 ms communication step
//! (10 internal steps) against the number of stepping stones (1, 8, 32 = the
//! FMU's capacity) and against the number of feet on the ground (0, 2, 4: the
//! sagittal model's two feet each stand for a left/right pair, so "2 feet" is
//! one sagittal foot in contact and "4 feet" both). Thread CPU time, each step
//! taken from a clone of the same start state.
//!
//! Run with `cargo bench -p fmu-plant --bench costs`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fmu_plant::{InitialPose, Plant, PlantConfig, Stone, Terrain};

#[path = "common/cpu.rs"]
mod cpu;

/// `n` stones of 0.5 m with 0.15 m gaps, tops alternating 0 / +0.05 m.
fn stones(n: usize) -> Terrain {
    let s: Vec<Stone> = (0..n)
        .map(|i| {
            let top = if i % 2 == 0 { 0.0 } else { 0.05 };
            Stone::new(-0.25 + 0.65 * i as f64, 0.5, top)
        })
        .collect();
    Terrain::new(&s).expect("valid terrain")
}

/// Standing on the first stone after 300 ms of joint PD (settled contacts).
fn settled(cfg: PlantConfig) -> Plant {
    let mut p = Plant::new(cfg).expect("valid");
    for _ in 0..300 {
        let o = p.outputs();
        let target = [0.9, -1.8, 0.9, -1.8];
        let tau: [f64; 4] = core::array::from_fn(|k| {
            60.0 * (target[k] - o.joint_angles_rad[k]) - 2.0 * o.joint_rates_rad_s[k]
        });
        p.do_step(1e-3, &tau).expect("stable");
    }
    p
}

fn bench(c: &mut Criterion) {
    let tau = [2.0, -8.0, 2.0, -8.0];
    let mut g = c.benchmark_group("plant do_step 1 ms vs stones (standing)");
    for n in [1usize, 8, 32] {
        let p = settled(PlantConfig::on(stones(n)));
        assert!(p.outputs().foot_contact.iter().all(|&c| c));
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter_custom(|iters| {
                cpu::cpu_batched(iters, p, |p| p.do_step(black_box(1e-3), black_box(&tau)))
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("plant do_step 1 ms vs feet on the ground (8 stones)");
    let terrain = stones(8);
    // 0: 5 cm above the stone, falling; 2: only the front feet touch; 4: standing.
    let flight = {
        let mut cfg = PlantConfig::on(terrain);
        cfg.initial = InitialPose {
            foot_clearance_m: 0.05,
            ..InitialPose::default()
        };
        Plant::new(cfg).expect("valid")
    };
    let standing = settled(PlantConfig::on(terrain));
    // The settled stance with the rear knee folded by 0.6 rad: rear feet lifted,
    // front feet still compressed on the stone.
    let front_only = {
        let mut p = standing.clone();
        let (q, qd) = (p.state().q, p.state().qd);
        let mut q = q;
        q[a1_model::idx::REAR_KNEE] -= 0.6;
        p.set_state(&q, &qd).expect("finite");
        p
    };
    for (feet, p) in [(0, &flight), (2, &front_only), (4, &standing)] {
        let contact = p.outputs().foot_contact;
        let n = 2 * contact.iter().filter(|&&c| c).count();
        assert_eq!(n, feet, "{contact:?}");
        g.bench_with_input(BenchmarkId::from_parameter(feet), p, |b, p| {
            b.iter_custom(|iters| {
                cpu::cpu_batched(iters, p, |p| p.do_step(black_box(1e-3), black_box(&tau)))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
