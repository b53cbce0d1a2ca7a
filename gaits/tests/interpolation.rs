//! Interpolation (3a)–(3b) over the checked-in library.

use a1_model::{A1Params, NQ};
use gaits::gait::{Gait, GaitKind};
use gaits::library::{Library, LibraryError};

fn library() -> Library {
    Library::load_dir(&Library::default_dir(), &A1Params::nominal())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The stored gait of `kind` and distance `d`.
fn stored(kind: GaitKind, d: f64) -> Gait {
    let path = Library::default_dir().join(Gait::file_name(kind, d));
    Gait::load(&path, &A1Params::nominal()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn library_distances_reproduce_the_stored_gaits_exactly() {
    let lib = library();
    for kind in [GaitKind::Periodic, GaitKind::Start, GaitKind::Stop] {
        for g in lib.gaits(kind) {
            let r = lib
                .interpolate(kind, g.distance_m)
                .unwrap_or_else(|e| panic!("{e}"));
            // γ is exactly 0 or 1 there, and (1 − 0)·a + 0·b = a in floating point.
            assert_eq!(r.trajectory, g.trajectory, "{kind:?} {}", g.distance_m);
        }
    }
}

#[test]
fn between_library_distances_is_the_convex_combination_on_the_same_grid() {
    let lib = library();
    let d = 0.73;
    let r = lib.periodic(d).unwrap_or_else(|e| panic!("{e}"));
    let a = stored(GaitKind::Periodic, 0.7);
    let b = stored(GaitKind::Periodic, 0.8);
    assert_eq!(r.bracket_m, [0.7, 0.8]);
    let gamma = (d - 0.7) / (0.8 - 0.7); // (3a)
    assert_eq!(r.gamma, gamma);
    assert_eq!(r.trajectory.t, a.trajectory.t, "time grid kept");
    assert_eq!(
        r.trajectory.stance, a.trajectory.stance,
        "contact schedule kept"
    );
    for k in 0..r.trajectory.q.len() {
        for i in 0..NQ {
            let want = (1.0 - gamma) * a.trajectory.q[k][i] + gamma * b.trajectory.q[k][i];
            assert_eq!(r.trajectory.q[k][i], want); // (3b)
        }
    }
    for k in 0..r.trajectory.tau.len() {
        for l in 0..2 {
            for ax in 0..2 {
                let want = (1.0 - gamma) * a.trajectory.force[k][l][ax]
                    + gamma * b.trajectory.force[k][l][ax];
                assert_eq!(r.trajectory.force[k][l][ax], want);
            }
        }
    }
    // Linear boundary conditions survive interpolation: the interpolated
    // periodic gait advances by D to round-off.
    let n = r.trajectory.q.len() - 1;
    let advance = r.trajectory.q[n][0] - r.trajectory.q[0][0];
    assert!((advance - d).abs() < 1e-7, "advance {advance}");
}

#[test]
fn distances_outside_the_library_are_errors_not_extrapolations() {
    let lib = library();
    let [min, max] = lib.range(GaitKind::Periodic).expect("periodic gaits");
    assert!(min <= 0.6 && max >= 0.9, "paper range covered");
    for d in [min - 0.01, max + 1e-9, f64::NAN, f64::INFINITY] {
        for kind in [GaitKind::Periodic, GaitKind::Start, GaitKind::Stop] {
            match lib.interpolate(kind, d) {
                Err(LibraryError::OutOfRange { distance, .. }) => {
                    assert!(distance.is_nan() || distance == d);
                }
                other => panic!("D = {d}: expected an out-of-range error, got {other:?}"),
            }
        }
    }
    let msg = lib
        .periodic(2.0)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(msg.contains("does not extrapolate"), "{msg}");
    // Every paper distance in [0.6, 0.9] m works for every kind.
    for i in 0..=30 {
        let d = 0.6 + 0.01 * i as f64;
        for kind in [GaitKind::Periodic, GaitKind::Start, GaitKind::Stop] {
            assert!(lib.interpolate(kind, d.min(0.9)).is_ok(), "{kind:?} {d}");
        }
    }
}

#[test]
fn gaits_with_different_schedules_are_refused_together() {
    let a = stored(GaitKind::Periodic, 0.6);
    let mut b = stored(GaitKind::Periodic, 0.7);
    b.trajectory.stance[0].rear = !b.trajectory.stance[0].rear;
    match Library::from_gaits(vec![a, b]) {
        Err(LibraryError::Misaligned { what, .. }) => assert_eq!(what, "the contact schedule"),
        other => panic!("expected misalignment, got {other:?}"),
    }
}
