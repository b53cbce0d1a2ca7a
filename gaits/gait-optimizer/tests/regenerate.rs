//! Regenerating library gaits reproduces the checked-in files, and files made
//! for another model are refused with the regenerate command in the message.

mod common;

use gait_optimizer::generate::{solve, spec};
use gait_optimizer::model::GaitModel;
use gait_optimizer::sqp::SqpSettings;
use gaits::gait::{Gait, GaitError, GaitKind, FORMAT_VERSION, REGENERATE_COMMAND};

/// Two solutions of one problem that both meet the solver tolerances
/// (violation 1e-8, stationarity 1e-6) differ by at most about those
/// tolerances over the curvature; the solve is also deterministic, so the same
/// build reproduces the file bit for bit. 1e-6 in SI units is asserted (1e-6·m g
/// for forces).
fn assert_matches(stored: &Gait, fresh: &Gait) {
    let (a, b) = (&stored.trajectory, &fresh.trajectory);
    eprintln!(
        "{:?} {}: bit-identical to the file: {}",
        stored.kind,
        stored.distance_m,
        a == b
    );
    assert_eq!(a.t, b.t);
    assert_eq!(a.stance, b.stance);
    let close = |x: f64, y: f64, tol: f64, what: &str| {
        assert!(
            (x - y).abs() <= tol,
            "{what}: stored {x} vs regenerated {y}"
        );
    };
    for k in 0..a.q.len() {
        for i in 0..7 {
            close(a.q[k][i], b.q[k][i], 1e-6, "q");
            close(a.v[k][i], b.v[k][i], 1e-6, "v");
        }
    }
    let w = GaitModel::nominal().weight();
    for k in 0..a.tau.len() {
        for j in 0..4 {
            close(a.tau[k][j], b.tau[k][j], 1e-6 * 67.0, "tau");
        }
        for l in 0..2 {
            for ax in 0..2 {
                close(a.force[k][l][ax], b.force[k][l][ax], 1e-6 * w, "force");
            }
        }
    }
    close(stored.cost, fresh.cost, 1e-6 * stored.cost, "cost");
}

#[test]
fn regenerating_the_0_6_m_periodic_and_stop_gaits_matches_their_files() {
    let model = GaitModel::nominal();
    let settings = SqpSettings::default();
    let d = 0.6;
    let stored = common::stored(GaitKind::Periodic, d);
    let fresh = solve(
        &model,
        GaitKind::Periodic,
        d,
        spec(GaitKind::Periodic, d, None),
        None,
        &settings,
        REGENERATE_COMMAND,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_matches(&stored, &fresh.gait);
    let stored_stop = common::stored(GaitKind::Stop, d);
    let sp = spec(GaitKind::Stop, d, Some(&stored));
    let fresh_stop = solve(
        &model,
        GaitKind::Stop,
        d,
        sp,
        None,
        &settings,
        REGENERATE_COMMAND,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_matches(&stored_stop, &fresh_stop.gait);
    assert_eq!(fresh_stop.gait.command, REGENERATE_COMMAND);
}

/// The command a stored file names is the one that regenerates it, so that it cannot go stale
/// when the crate that makes the files moves.
#[test]
fn every_stored_file_names_the_current_regenerate_command() {
    for (path, gait) in common::stored_gaits() {
        assert_eq!(gait.command, REGENERATE_COMMAND, "{path}");
    }
}

#[test]
fn solving_twice_is_bit_identical() {
    let model = GaitModel::nominal();
    let settings = SqpSettings::default();
    let p = common::stored(GaitKind::Periodic, 0.7);
    let run = || {
        solve(
            &model,
            GaitKind::Stop,
            0.7,
            spec(GaitKind::Stop, 0.7, Some(&p)),
            None,
            &settings,
            "t",
        )
        .unwrap_or_else(|e| panic!("{e}"))
    };
    let (a, b) = (run(), run());
    assert_eq!(a.solution.x, b.solution.x);
    assert_eq!(a.solution.y, b.solution.y);
    assert_eq!(a.gait.trajectory, b.gait.trajectory);
}

#[test]
fn a_gait_for_another_model_is_refused_with_the_regenerate_command() {
    let path =
        gaits::library::Library::default_dir().join(Gait::file_name(GaitKind::Periodic, 0.7));
    let text = std::fs::read_to_string(&path).expect("stored gait");
    // The same file against a robot with a heavier calf.
    let mut params = a1_model::A1Params::nominal();
    params.calf.mass_kg *= 1.01;
    let other = GaitModel::from_params(&params).expect("valid parameters");
    match Gait::from_json(&text, "periodic_0.70.json", &other.params) {
        Err(e @ GaitError::ModelMismatch { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains(REGENERATE_COMMAND), "{msg}");
            assert!(msg.contains(&other.fingerprint_hex()), "{msg}");
        }
        other => panic!("expected a model mismatch, got {other:?}"),
    }
    // An older (version 1: backward-Euler semantics) or a future format
    // version is refused with the same advice.
    let current = format!("\"format_version\": {FORMAT_VERSION}");
    assert!(
        text.contains(&current),
        "stored file is not version {FORMAT_VERSION}"
    );
    for v in [FORMAT_VERSION - 1, 99] {
        let other = text.replacen(&current, &format!("\"format_version\": {v}"), 1);
        let err = Gait::from_json(&other, "x.json", &GaitModel::nominal().params)
            .err()
            .map(|e| e.to_string());
        assert!(
            err.as_ref().is_some_and(|m| m.contains(REGENERATE_COMMAND)),
            "version {v}: {err:?}"
        );
    }
}

#[test]
fn a_solve_that_does_not_converge_is_an_error_not_a_gait() {
    let model = GaitModel::nominal();
    let settings = SqpSettings {
        max_iter: 2,
        ..SqpSettings::default()
    };
    let r = solve(
        &model,
        GaitKind::Periodic,
        0.7,
        spec(GaitKind::Periodic, 0.7, None),
        None,
        &settings,
        "t",
    );
    match r {
        Err(e) => assert!(e.to_string().contains("NOT CONVERGED"), "{e}"),
        Ok(_) => panic!("two iterations cannot converge"),
    }
}

/// The low-friction library (`gaits/library/low_friction`) is the main one's problem with the
/// friction cone (2k) at μ = 0.5, and its files say how to regenerate them.
#[test]
fn the_low_friction_library_regenerates_from_its_files_command() {
    let model = GaitModel::nominal();
    let dir = gaits::library::Library::default_dir().join("low_friction");
    let d = 0.6;
    let path = dir.join(Gait::file_name(GaitKind::Periodic, d));
    let stored = Gait::load(&path, &model.params).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(stored.settings.mu, 0.5);
    let command = format!("{REGENERATE_COMMAND} --mu 0.5 --out gaits/library/low_friction");
    assert_eq!(stored.command, command);
    let problem = gait_optimizer::problem::Settings {
        mu: 0.5,
        ..Default::default()
    };
    let fresh = solve(
        &model,
        GaitKind::Periodic,
        d,
        gait_optimizer::generate::spec_with(GaitKind::Periodic, d, None, problem),
        None,
        &SqpSettings::default(),
        &command,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_matches(&stored, &fresh.gait);
    for e in std::fs::read_dir(&dir).expect("low_friction/ exists") {
        let p = e.expect("entry").path();
        let g = Gait::load(&p, &model.params).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(g.command, command, "{}", p.display());
        assert_eq!(g.settings.mu, 0.5, "{}", p.display());
    }
}
