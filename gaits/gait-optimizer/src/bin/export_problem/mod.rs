//! `gaitgen export-problem`: the data of one library gait's problem (2) as JSON,
//! for the independent CasADi + IPOPT transcription `tests/python/ipopt_oracle.py`.
//!
//! Only *data* is written — model parameters, grid and contact schedule,
//! boundary conditions, bounds, cost and regularizer weights, the variable
//! layout and scales, the cold initial guess, the stored library solution and
//! (with `--solve`) this crate's SQP solve from that guess with its multipliers
//! and statistics. The constraint and cost *functions* are not: the oracle
//! writes them again from these numbers. A `reference` block carries this
//! crate's objective and constraint values at the guess and at the stored
//! solution, only so that the oracle can compare its own rows against them.
//!
//! The JSON is written by a small local writer (no new dependency): floats in
//! Rust's shortest round-trip form, infinite bounds as `null`.

use std::fmt::Write as _;
use std::path::Path;

use gait_optimizer::generate::{solve, spec};
use gait_optimizer::model::{BodyInertia, GaitModel, NJ, NQ};
use gait_optimizer::problem::Boundary;
use gait_optimizer::sqp::{Nlp, SqpSettings};
use gait_optimizer::transcription::Transcription;
use gaits::gait::{Gait, GaitKind};
use gaits::library::Library;

/// A JSON value.
pub enum J {
    /// A number (`null` if not finite).
    N(f64),
    /// An integer.
    I(i64),
    /// A boolean.
    B(bool),
    /// A string (written with `{:?}`, enough for the ASCII names used here).
    S(String),
    /// An array.
    A(Vec<J>),
    /// An object, keys in order.
    O(Vec<(&'static str, J)>),
    /// Null.
    Null,
}

impl J {
    fn nums(v: &[f64]) -> J {
        J::A(v.iter().map(|&x| J::N(x)).collect())
    }
    fn ints(v: &[usize]) -> J {
        J::A(v.iter().map(|&x| J::I(x as i64)).collect())
    }
    fn write(&self, out: &mut String) {
        match self {
            J::N(x) if x.is_finite() => {
                let _ = write!(out, "{x:?}");
            }
            J::N(_) | J::Null => out.push_str("null"),
            J::I(i) => {
                let _ = write!(out, "{i}");
            }
            J::B(b) => out.push_str(if *b { "true" } else { "false" }),
            J::S(s) => {
                let _ = write!(out, "{s:?}");
            }
            J::A(v) => {
                out.push('[');
                for (i, e) in v.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    e.write(out);
                }
                out.push(']');
            }
            J::O(v) => {
                out.push('{');
                for (i, (k, e)) in v.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    let _ = write!(out, "\n{k:?}:");
                    e.write(out);
                }
                out.push_str("\n}");
            }
        }
    }
}

fn inertia(b: &BodyInertia) -> J {
    J::O(vec![
        ("m", J::N(b.m)),
        ("hx", J::N(b.hx)),
        ("hz", J::N(b.hz)),
        ("io", J::N(b.io)),
    ])
}

fn pairs(p: &[[f64; 2]]) -> J {
    J::A(p.iter().map(|a| J::nums(a)).collect())
}

/// Physical NLP vector of a stored gait's trajectory in `t`'s layout.
fn stored_x(t: &Transcription, g: &Gait) -> Result<Vec<f64>, String> {
    let l = &t.layout;
    let tr = &g.trajectory;
    let n = t.steps();
    if tr.q.len() != n + 1 || tr.tau.len() != n || tr.stance.as_slice() != t.stances() {
        return Err("stored gait has another grid or contact schedule than the problem".into());
    }
    let mut x = vec![0.0; l.n];
    for k in 0..=n {
        x[l.q[k]..l.q[k] + NQ].copy_from_slice(&tr.q[k]);
        x[l.v[k]..l.v[k] + NQ].copy_from_slice(&tr.v[k]);
        if k < n {
            x[l.tau[k]..l.tau[k] + NJ].copy_from_slice(&tr.tau[k]);
            for leg in 0..2 {
                if let Some(o) = l.f[k][leg] {
                    x[o..o + 2].copy_from_slice(&tr.force[k][leg]);
                }
            }
        }
    }
    Ok(x)
}

/// Objective and constraints of scaled `y` as this crate evaluates them.
fn evaluation(t: &Transcription, y: &[f64]) -> J {
    let d = t.dims();
    let mut c = vec![0.0; d.m_eq + d.m_in];
    let obj = t.eval(y, &mut c);
    let x = t.physical(y);
    J::O(vec![
        ("objective", J::N(obj)),
        ("cost", J::N(t.cost(&x))),
        ("regularization", J::N(t.regularization(&x))),
        ("constraints", J::nums(&c)),
    ])
}

/// Builds the export of the `kind` gait of `distance`.
pub fn export(
    model: &GaitModel,
    kind: GaitKind,
    distance: f64,
    run_solve: bool,
) -> Result<String, String> {
    let dir = Library::default_dir();
    let load = |k: GaitKind| {
        Gait::load(&dir.join(Gait::file_name(k, distance)), &model.params)
            .map_err(|e| e.to_string())
    };
    let periodic = if kind == GaitKind::Periodic {
        None
    } else {
        Some(load(GaitKind::Periodic)?)
    };
    let sp = spec(kind, distance, periodic.as_ref());
    let t = Transcription::new(model.clone(), sp.clone());
    let st = &sp.settings;
    let n = t.steps();
    let l = &t.layout;
    let dims = t.dims();
    let (lo, hi) = t.bounds();
    let obj_scale = 1.0 / (n as f64 * st.w_tau * model.tau_max * model.tau_max);

    let m = model;
    let model_j = J::O(vec![
        ("fingerprint", J::S(m.fingerprint_hex())),
        ("gravity", J::N(m.gravity)),
        ("mass", J::N(m.mass)),
        ("weight", J::N(m.weight())),
        ("trunk", inertia(&m.trunk)),
        ("thigh", inertia(&m.thigh)),
        ("calf", inertia(&m.calf)),
        ("hip", pairs(&m.hip)),
        ("knee", J::nums(&m.knee)),
        ("foot", J::nums(&m.foot)),
        ("foot_radius", J::N(m.foot_radius)),
        ("knee_radius", J::N(m.knee_radius)),
        ("hip_radius", J::N(m.hip_radius)),
        ("trunk_half", J::nums(&m.trunk_half)),
        ("hip_range", J::nums(&m.hip_range)),
        ("knee_range", J::nums(&m.knee_range)),
        ("tau_max", J::N(m.tau_max)),
        ("qd_max", J::N(m.qd_max)),
    ]);
    let settings_j = J::O(vec![
        ("dt", J::N(st.dt)),
        ("w_q", J::N(st.w_q)),
        ("w_tau", J::N(st.w_tau)),
        ("q_ref", J::nums(&st.q_ref)),
        ("f_min", J::N(st.f_min)),
        ("f_max_body_weights", J::N(st.f_max_body_weights)),
        ("mu", J::N(st.mu)),
        ("prelanding_knots", J::I(st.prelanding_knots as i64)),
        ("terrain_clearance", J::N(st.terrain_clearance)),
        ("leg_separation", J::N(st.leg_separation)),
        ("trunk_margin", J::N(st.trunk_margin)),
        ("w_acc", J::N(st.w_acc)),
        ("w_force_rate", J::N(st.w_force_rate)),
    ]);
    let state = |s: &gait_optimizer::problem::KnotState| {
        J::O(vec![("q", J::nums(&s.q)), ("v", J::nums(&s.v))])
    };
    let boundary_j = match &sp.boundary {
        Boundary::Periodic { distance } => J::O(vec![
            ("kind", J::S("periodic".into())),
            ("distance", J::N(*distance)),
        ]),
        Boundary::Start { end } => J::O(vec![("kind", J::S("start".into())), ("end", state(end))]),
        Boundary::Stop { start } => {
            J::O(vec![("kind", J::S("stop".into())), ("start", state(start))])
        }
    };
    let phases_j = J::A(
        sp.phases
            .iter()
            .map(|p| {
                J::O(vec![
                    ("name", J::S(p.name.clone())),
                    ("front", J::B(p.stance.front)),
                    ("rear", J::B(p.stance.rear)),
                    ("steps", J::I(p.steps as i64)),
                ])
            })
            .collect(),
    );
    let stances_j = J::A(
        t.stances()
            .iter()
            .map(|s| J::A(vec![J::B(s.front), J::B(s.rear)]))
            .collect(),
    );
    let layout_j = J::O(vec![
        ("n", J::I(l.n as i64)),
        ("q", J::ints(&l.q)),
        ("v", J::ints(&l.v)),
        ("tau", J::ints(&l.tau)),
        (
            "f",
            J::A(
                l.f.iter()
                    .map(|fk| {
                        J::A(
                            fk.iter()
                                .map(|o| o.map_or(J::Null, |o| J::I(o as i64)))
                                .collect(),
                        )
                    })
                    .collect(),
            ),
        ),
    ]);
    let guess = t.initial_guess();
    let stored = load(kind).and_then(|g| {
        let x = stored_x(&t, &g)?;
        Ok((g, x))
    });
    let mut reference = vec![("at_initial_guess", evaluation(&t, &guess))];
    let stored_j = match &stored {
        Ok((g, x)) => {
            reference.push(("at_stored_solution", evaluation(&t, &t.scaled(x))));
            J::O(vec![
                ("x", J::nums(x)),
                ("cost", J::N(g.cost)),
                ("regularization", J::N(g.regularization)),
                ("objective", J::N(g.solver.objective)),
                ("iterations", J::I(g.solver.iterations as i64)),
                ("wall_time_s", J::N(g.solver.wall_time_s)),
                ("constraint_violation", J::N(g.solver.constraint_violation)),
            ])
        }
        Err(e) => J::O(vec![("error", J::S(e.clone()))]),
    };
    let mut top = vec![
        ("format", J::S("gait-optimizer problem export 1".into())),
        ("kind", J::S(kind.name().into())),
        ("distance", J::N(distance)),
        ("model", model_j),
        ("settings", settings_j),
        ("boundary", boundary_j),
        ("phases", phases_j),
        ("n_steps", J::I(n as i64)),
        ("stances", stances_j),
        ("stand_q", J::nums(&t.stand.q)),
        ("foot_distance", J::N(t.stand.foot_distance)),
        ("layout", layout_j),
        ("scales", J::nums(t.scales())),
        ("lower_bounds_scaled", J::nums(lo)),
        ("upper_bounds_scaled", J::nums(hi)),
        ("obj_scale", J::N(obj_scale)),
        (
            "dims",
            J::O(vec![
                ("n", J::I(dims.n as i64)),
                ("m_eq", J::I(dims.m_eq as i64)),
                ("m_in", J::I(dims.m_in as i64)),
            ]),
        ),
        ("initial_guess_x", J::nums(&t.physical(&guess))),
        ("stored", stored_j),
        ("reference", J::O(reference)),
    ];
    if run_solve {
        let settings = SqpSettings::default();
        let s = solve(model, kind, distance, sp, None, &settings, "export-problem")
            .map_err(|e| e.to_string())?;
        let x = t.physical(&s.solution.x);
        let st = &s.solution.stats;
        top.push((
            "sqp",
            J::O(vec![
                ("x", J::nums(&x)),
                ("y", J::nums(&s.solution.y)),
                ("cost", J::N(s.gait.cost)),
                ("regularization", J::N(s.gait.regularization)),
                ("objective", J::N(st.objective)),
                ("iterations", J::I(st.iterations as i64)),
                ("qp_iterations", J::I(st.qp_iterations as i64)),
                ("wall_time_s", J::N(st.wall_time_s)),
                ("constraint_violation", J::N(st.constraint_violation)),
                ("stationarity", J::N(st.stationarity)),
                ("status", J::S(format!("{:?}", st.status))),
                ("tol_feas", J::N(settings.tol_feas)),
                ("tol_opt", J::N(settings.tol_opt)),
            ]),
        ));
    }
    let mut out = String::new();
    J::O(top).write(&mut out);
    out.push('\n');
    Ok(out)
}

/// Writes [`export`] to `path` (`-` for stdout).
pub fn run(
    model: &GaitModel,
    kind: GaitKind,
    distance: f64,
    run_solve: bool,
    path: &Path,
) -> Result<(), String> {
    let s = export(model, kind, distance, run_solve)?;
    if path == Path::new("-") {
        print!("{s}");
        Ok(())
    } else {
        std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}
