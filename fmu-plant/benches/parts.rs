//! The plant's internal step taken apart: each stage of `Plant::substep` timed
//! alone on the state of a standing robot, the output assembly, and a whole
//! communication step, all in thread CPU time. This is the per-part profile behind
//! the "Speed and cost curves" section of the README.
//!
//! Run with `cargo bench -p fmu-plant --bench parts`.

use std::hint::black_box;

#[path = "common/cpu.rs"]
mod cpu;

use a1_model::linalg::{cholesky_factor, solve_factored};
use a1_model::{Poses, QVec, Twists};
use criterion::{criterion_group, criterion_main, Criterion};
use fmu_plant::collide::sphere_contacts;
use fmu_plant::{Plant, PlantConfig};

/// Joint PD toward the standing pose, per motor (N m).
fn pd(plant: &Plant) -> [f64; 4] {
    let o = plant.outputs();
    let target = [0.9, -1.8, 0.9, -1.8];
    core::array::from_fn(|k| {
        60.0 * (target[k] - o.joint_angles_rad[k]) - 2.0 * o.joint_rates_rad_s[k]
    })
}

fn standing() -> Plant {
    let mut p = Plant::new(PlantConfig::default()).expect("default config is valid");
    for _ in 0..500 {
        let tau = pd(&p);
        p.do_step(1e-3, &tau).expect("standing is stable");
    }
    p
}

fn bench(c: &mut Criterion) {
    let plant = standing();
    let model = *plant.model();
    let st = *plant.state();
    let (q, qd) = (st.q, st.qd);
    let terrain = plant.config().terrain;
    let points = *plant.contact_points();

    let mut g = c.benchmark_group("substep parts");
    g.bench_function("joint_xforms (sin_cos)", |b| {
        b.iter_custom(|n| cpu::cpu_iter(n, || model.joint_xforms(black_box(&q))))
    });
    let x = model.joint_xforms(&q);
    g.bench_function("Poses::from_xforms", |b| {
        b.iter_custom(|n| {
            cpu::cpu_iter(n, || {
                Poses::from_xforms(&model, black_box(&q), black_box(&x))
            })
        })
    });
    let poses = Poses::from_xforms(&model, &q, &x);
    g.bench_function("Twists::new", |b| {
        b.iter_custom(|n| {
            cpu::cpu_iter(n, || Twists::new(&model, black_box(&poses), black_box(&qd)))
        })
    });
    g.bench_function("mass matrix (CRBA) + bias (RNEA)", |b| {
        b.iter_custom(|n| {
            cpu::cpu_iter(n, || {
                model.mass_matrix_and_bias_from(black_box(&x), black_box(&qd))
            })
        })
    });
    let (m, h) = model.mass_matrix_and_bias_from(&x, &qd);
    g.bench_function("Cholesky factor + solve", |b| {
        b.iter_custom(|n| {
            cpu::cpu_iter(n, || {
                let l = cholesky_factor(black_box(&m)).expect("spd");
                solve_factored(&l, black_box(&h))
            })
        })
    });
    g.bench_function("sphere_contacts, all 10 points", |b| {
        b.iter_custom(|n| {
            cpu::cpu_iter(n, || {
                let mut count = 0;
                for cp in &points {
                    let center = poses.point(cp.body, cp.local_m);
                    count += sphere_contacts(black_box(&terrain), center, cp.radius_m)
                        .iter()
                        .count();
                }
                count
            })
        })
    });
    let foot = &points[0];
    let center = poses.point(foot.body, foot.local_m);
    let contact = sphere_contacts(&terrain, center, foot.radius_m)
        .iter()
        .next()
        .copied()
        .expect("standing foot touches");
    g.bench_function("point_jacobian (one contact)", |b| {
        b.iter_custom(|n| {
            cpu::cpu_iter(n, || {
                let f = nalgebra::Vector2::new(1.0, 100.0);
                let j = poses.point_jacobian(&model, foot.body, black_box(contact.point));
                QVec::zeros() + j.transpose() * f
            })
        })
    });
    g.bench_function("outputs()", |b| {
        b.iter_custom(|n| cpu::cpu_iter(n, || black_box(&plant).outputs()))
    });
    g.finish();

    // A whole communication step, each from a clone of the standing state (a
    // fixed torque held in place would let the robot drift off its pose).
    let tau = pd(&plant);
    c.bench_function("do_step 1 ms, standing, CPU time", |b| {
        b.iter_custom(|n| {
            cpu::cpu_batched(n, &plant, |p| p.do_step(black_box(1e-3), black_box(&tau)))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
