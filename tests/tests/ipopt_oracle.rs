//! Issue 15 item 5, check (a): the stored 0.6 m periodic gait is a KKT point of its problem (2)
//! for IPOPT. `gaitgen export-problem` writes the problem's data (no functions);
//! `tests/python/ipopt_oracle.py` transcribes it again in CasADi — dynamics by Lagrange's
//! equations from Pinocchio's composition of the Menagerie inertias, none of the Rust code —
//! checks that its rows equal the Rust rows at the cold guess and at the stored solution, and
//! starts IPOPT at the stored primal point (IPOPT estimates its own multipliers). IPOPT must
//! stop within a few iterations with the objective unchanged to 1e-6 relative and the
//! violation within the SQP's 1e-8. Check (b), both solvers from the cold guess, is the
//! README's documented command (it takes about a minute).
//!
//! `gaitgen` is `$GAITGEN`, else the newer of `target/{release,debug}/gaitgen` (`cargo xtask
//! test` builds the debug one); a binary older than the optimizer's sources is refused.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Instant, SystemTime};

use serde_json::Value;
use tests::{python, workspace_root};

fn newest_mtime(dir: &Path) -> SystemTime {
    let mut newest = SystemTime::UNIX_EPOCH;
    for e in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let e = e.expect("directory entry");
        let p = e.path();
        let t = if p.is_dir() {
            newest_mtime(&p)
        } else {
            e.metadata()
                .and_then(|m| m.modified())
                .unwrap_or(SystemTime::UNIX_EPOCH)
        };
        newest = newest.max(t);
    }
    newest
}

fn gaitgen() -> PathBuf {
    if let Some(p) = std::env::var_os("GAITGEN") {
        return PathBuf::from(p);
    }
    let root = workspace_root();
    let sources = ["gaits/gait-optimizer/src", "gaits/src", "a1-model/src"]
        .iter()
        .map(|d| newest_mtime(&root.join(d)))
        .max()
        .expect("three source folders");
    let best = ["target/release/gaitgen", "target/debug/gaitgen"]
        .iter()
        .map(|p| root.join(p))
        .filter_map(|p| {
            let t = std::fs::metadata(&p).and_then(|m| m.modified()).ok()?;
            Some((t, p))
        })
        .max();
    match best {
        Some((t, p)) if t >= sources => p,
        _ => panic!(
            "no gaitgen binary newer than the optimizer's sources: run \
             `cargo build --release -p gait-optimizer --bin gaitgen` (or set GAITGEN)"
        ),
    }
}

fn num(v: &Value, path: &str) -> f64 {
    let mut cur = v;
    for k in path.split('.') {
        cur = &cur[k];
    }
    cur.as_f64()
        .unwrap_or_else(|| panic!("oracle report has no number at {path}: {v}"))
}

#[test]
fn stored_periodic_gait_is_a_kkt_point_for_ipopt() {
    let start = Instant::now();
    let dir = tempfile::tempdir().expect("temp dir");
    let problem = dir.path().join("periodic_0.60.json");
    let out = Command::new(gaitgen())
        .args([
            "export-problem",
            "--kind",
            "periodic",
            "--distance",
            "0.6",
            "--out",
        ])
        .arg(&problem)
        .output()
        .expect("run gaitgen export-problem");
    assert!(
        out.status.success(),
        "gaitgen export-problem failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let script = workspace_root().join("tests/python/ipopt_oracle.py");
    let out = Command::new(python())
        .arg(&script)
        .args(["check-kkt", "--primal-only"])
        .arg(&problem)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    let stderr = String::from_utf8_lossy(&out.stderr);
    let rep: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "oracle printed no JSON ({e}): {}\n{stderr}",
            String::from_utf8_lossy(&out.stdout)
        )
    });
    assert!(rep.get("error").is_none(), "oracle failed: {rep}\n{stderr}");
    eprintln!("{stderr}");

    // The oracle's problem is ours: same parameters, same rows, same objective.
    for body in ["trunk", "thigh", "calf", "geometry", "mass"] {
        let d = num(&rep, &format!("identity.model_param_max_diff.{body}"));
        assert!(
            d <= 1e-12,
            "{body} parameters differ from a1-model's by {d}"
        );
    }
    let d = num(&rep, "identity.inverse_dynamics_vs_pinocchio_rnea_max_abs");
    assert!(
        d <= 1e-9,
        "CasADi inverse dynamics differs from pinocchio.rnea by {d}"
    );
    for at in ["at_initial_guess", "at_stored_solution"] {
        let rows = num(&rep, &format!("identity.{at}.rows_max_abs_diff"));
        let obj = num(&rep, &format!("identity.{at}.objective_rel_diff"));
        assert!(
            rows <= 1e-9,
            "{at}: oracle rows differ from the Rust rows by {rows}"
        );
        assert!(obj <= 1e-12, "{at}: objectives differ by {obj} relative");
    }

    // Check (a).
    let r = &rep["ipopt_from_stored"];
    let iters = r["iterations"].as_u64().expect("iterations");
    let rel = num(r, "objective_rel_change");
    let viol = num(r, "constraint_violation");
    assert_eq!(
        r["success"],
        Value::Bool(true),
        "IPOPT did not succeed: {r}"
    );
    assert!(
        iters <= 10,
        "IPOPT needed {iters} iterations from the stored solution"
    );
    assert!(rel <= 1e-6, "IPOPT changed the objective by {rel} relative");
    assert!(viol <= 1e-8, "IPOPT ended with violation {viol}");
    assert_eq!(rep["pass"], Value::Bool(true), "{rep}");
    eprintln!(
        "check (a): IPOPT {iters} iteration(s), objective change {rel:.1e} relative, \
         violation {viol:.1e}; whole test {:.1} s",
        start.elapsed().as_secs_f64()
    );
}
