//! Solving one gait end to end: problem → transcription → SQP → [`Gait`].
//! A solve that does not converge is an error carrying its statistics, so it
//! can never be written into the library.

use thiserror::Error;

use crate::model::{GaitModel, NJ, NQ};
use crate::problem::{Boundary, GaitSpec, KnotState, Schedule, Settings};
use crate::sqp::{Solution, SolveStats, Sqp, SqpSettings};
use crate::transcription::Transcription;
use gaits::gait::{Gait, GaitKind, Trajectory, FORMAT_VERSION, INTEGRATION};

/// A solve that did not produce a usable gait.
#[derive(Debug, Error)]
pub enum GenerateError {
    /// The SQP stopped without meeting its tolerances.
    #[error("{kind} gait D = {distance:.3} m did not converge: {stats}")]
    NotConverged {
        /// Kind of gait.
        kind: &'static str,
        /// Distance.
        distance: f64,
        /// What the solver reported.
        stats: Box<SolveStats>,
    },
    /// A warm start from a problem of another shape.
    #[error("warm start has {got} variables, the problem has {want}")]
    WarmStartShape {
        /// Length given.
        got: usize,
        /// Length needed.
        want: usize,
    },
}

/// A converged gait and the raw solution (for warm starts).
#[derive(Clone, Debug)]
pub struct Solved {
    /// The gait, ready to be written.
    pub gait: Gait,
    /// Scaled NLP variables and multipliers.
    pub solution: Solution,
}

/// The problem of one library gait. Start and stop gaits are built around the
/// initial state of the periodic gait of the same distance.
pub fn spec(kind: GaitKind, distance: f64, periodic: Option<&Gait>) -> GaitSpec {
    spec_with(kind, distance, periodic, Settings::default())
}

/// [`spec`] with other problem settings (e.g. another friction coefficient `mu`, for the
/// low-friction library).
pub fn spec_with(
    kind: GaitKind,
    distance: f64,
    periodic: Option<&Gait>,
    settings: Settings,
) -> GaitSpec {
    let schedule = Schedule::default();
    let state0 = periodic.map(|g| KnotState {
        q: g.trajectory.q[0],
        v: g.trajectory.v[0],
    });
    match (kind, state0) {
        (GaitKind::Start, Some(s)) => {
            let mut end = s;
            end.q[0] += distance;
            GaitSpec {
                boundary: Boundary::Start { end },
                phases: schedule.start(),
                settings,
            }
        }
        (GaitKind::Stop, Some(start)) => GaitSpec {
            boundary: Boundary::Stop { start },
            phases: schedule.stop(),
            settings,
        },
        _ => GaitSpec {
            settings,
            ..GaitSpec::periodic(distance)
        },
    }
}

/// Solves `spec` (from `warm` if given, else from the simple initial guess)
/// and packages the result. `command` is recorded in the file.
pub fn solve(
    model: &GaitModel,
    kind: GaitKind,
    distance: f64,
    spec: GaitSpec,
    warm: Option<&Solution>,
    settings: &SqpSettings,
    command: &str,
) -> Result<Solved, GenerateError> {
    let t = Transcription::new(model.clone(), spec);
    let (x0, y0) = match warm {
        Some(w) => {
            if w.x.len() != t.layout.n {
                return Err(GenerateError::WarmStartShape {
                    got: w.x.len(),
                    want: t.layout.n,
                });
            }
            (w.x.clone(), Some(w.y.as_slice()))
        }
        None => (t.initial_guess(), None),
    };
    let mut sqp = Sqp::new(&t, settings.clone());
    let solution = sqp.solve_warm(&x0, y0);
    if !solution.stats.converged() {
        return Err(GenerateError::NotConverged {
            kind: kind.name(),
            distance,
            stats: Box::new(solution.stats),
        });
    }
    let gait = package(&t, kind, distance, &solution, command);
    Ok(Solved { gait, solution })
}

/// The gait file contents of a solution of `t`.
pub fn package(
    t: &Transcription,
    kind: GaitKind,
    distance: f64,
    solution: &Solution,
    command: &str,
) -> Gait {
    let x = t.physical(&solution.x);
    let l = &t.layout;
    let n = t.steps();
    let dt = t.spec.settings.dt;
    let mut tr = Trajectory {
        t: (0..=n).map(|k| k as f64 * dt).collect(),
        stance: t.stances().to_vec(),
        q: Vec::with_capacity(n + 1),
        v: Vec::with_capacity(n + 1),
        tau: Vec::with_capacity(n),
        force: Vec::with_capacity(n),
        foot_centre: Vec::with_capacity(n + 1),
        foot_contact: Vec::with_capacity(n + 1),
    };
    for k in 0..=n {
        let q: [f64; NQ] = std::array::from_fn(|i| x[l.q[k] + i]);
        tr.q.push(q);
        tr.v.push(std::array::from_fn(|i| x[l.v[k] + i]));
        let p = t.model.points(&[q[2], q[3], q[4], q[5], q[6]]);
        let world = |o: [[f64; 2]; 2]| o.map(|a| [a[0] + q[0], a[1] + q[1]]);
        tr.foot_centre.push(world(p.foot));
        tr.foot_contact.push(world(p.contact));
        if k < n {
            tr.tau
                .push(std::array::from_fn::<f64, NJ, _>(|j| x[l.tau[k] + j]));
            let mut f = [[0.0; 2]; 2];
            for (leg, fl) in f.iter_mut().enumerate() {
                if let Some(o) = l.f[k][leg] {
                    *fl = [x[o], x[o + 1]];
                }
            }
            tr.force.push(f);
        }
    }
    Gait {
        format_version: FORMAT_VERSION,
        kind,
        distance_m: distance,
        model_fingerprint: t.model.fingerprint_hex(),
        command: command.into(),
        generator: format!("{} {}", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION")),
        dt_s: dt,
        integration: INTEGRATION.into(),
        foot_distance_m: t.stand.foot_distance,
        phases: t.spec.phases.clone(),
        settings: t.spec.settings.clone(),
        solver: solution.stats.clone(),
        cost: t.cost(&x),
        regularization: t.regularization(&x),
        trajectory: tr,
    }
}

/// Distances of the library's periodic gaits (m): the paper's 0.6–0.9 m plus
/// 0.5 and 1.0 m, so that a controller measuring slightly outside the paper's
/// range still interpolates.
pub const LIBRARY_DISTANCES: [f64; 6] = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0];

/// The library command's procedure for one distance: the periodic gait from
/// the simple initial guess, then its start and stop gaits from theirs. Every
/// gait is solved from the simple guess so that each file can be regenerated
/// on its own and matches bit for bit.
pub fn library_gaits(
    model: &GaitModel,
    distance: f64,
    settings: &SqpSettings,
    command: &str,
) -> Vec<Result<Solved, GenerateError>> {
    library_gaits_with(model, distance, Settings::default(), settings, command)
}

/// [`library_gaits`] with other problem settings (`problem`).
pub fn library_gaits_with(
    model: &GaitModel,
    distance: f64,
    problem: Settings,
    settings: &SqpSettings,
    command: &str,
) -> Vec<Result<Solved, GenerateError>> {
    let mut out = Vec::new();
    let periodic = solve(
        model,
        GaitKind::Periodic,
        distance,
        spec_with(GaitKind::Periodic, distance, None, problem.clone()),
        None,
        settings,
        command,
    );
    let base = periodic.as_ref().ok().map(|p| p.gait.clone());
    out.push(periodic);
    if let Some(p) = base {
        for kind in [GaitKind::Start, GaitKind::Stop] {
            let sp = spec_with(kind, distance, Some(&p), problem.clone());
            out.push(solve(model, kind, distance, sp, None, settings, command));
        }
    }
    out
}

/// One line of the performance report.
#[derive(Clone, Debug)]
pub struct BenchRow {
    /// Periodic gait distance (m).
    pub distance: f64,
    /// Statistics from the simple initial guess.
    pub cold: SolveStats,
    /// Statistics warm-started from the neighbouring library gait, with its
    /// distance.
    pub warm: Option<(f64, SolveStats)>,
}

impl BenchRow {
    /// Column header of [`BenchRow`]'s `Display`.
    pub const HEADER: &'static str =
        " D (m) |  iter    QP it   cold s |   from  iter    QP it   warm s";
}

impl std::fmt::Display for BenchRow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let flag = |s: &SolveStats| if s.converged() { "" } else { " NOT CONVERGED" };
        let c = &self.cold;
        write!(
            f,
            "{:>6.2} | {:>5} {:>8} {:>8.3} | ",
            self.distance, c.iterations, c.qp_iterations, c.wall_time_s
        )?;
        match &self.warm {
            Some((d0, w)) => write!(
                f,
                "{d0:>6.2} {:>5} {:>8} {:>8.3}{}{}",
                w.iterations,
                w.qp_iterations,
                w.wall_time_s,
                flag(c),
                flag(w)
            ),
            None => write!(f, "{:>6} {:>5} {:>8} {:>8}{}", "-", "-", "-", "-", flag(c)),
        }
    }
}

/// Solves every library periodic gait cold, then warm-started from the
/// solution of the previous distance (the warm start keeps the neighbour's
/// variables and multipliers and shifts the base `x` to the new distance).
pub fn bench(model: &GaitModel, settings: &SqpSettings) -> Vec<BenchRow> {
    let mut rows = Vec::new();
    let mut prev: Option<(f64, Solution)> = None;
    for &d in &LIBRARY_DISTANCES {
        let cold = solve(
            model,
            GaitKind::Periodic,
            d,
            spec(GaitKind::Periodic, d, None),
            None,
            settings,
            "bench",
        );
        let cold_stats = match &cold {
            Ok(s) => s.solution.stats.clone(),
            Err(GenerateError::NotConverged { stats, .. }) => (**stats).clone(),
            Err(_) => continue,
        };
        let warm = prev.as_ref().and_then(|(d0, sol)| {
            let t = Transcription::new(model.clone(), spec(GaitKind::Periodic, d, None));
            let w = shifted_warm_start(&t, sol, d - d0);
            let r = solve(
                model,
                GaitKind::Periodic,
                d,
                spec(GaitKind::Periodic, d, None),
                Some(&w),
                settings,
                "bench",
            );
            match r {
                Ok(s) => Some((*d0, s.solution.stats)),
                Err(GenerateError::NotConverged { stats, .. }) => Some((*d0, *stats)),
                Err(_) => None,
            }
        });
        if let Ok(s) = cold {
            prev = Some((d, s.solution));
        }
        rows.push(BenchRow {
            distance: d,
            cold: cold_stats,
            warm,
        });
    }
    rows
}

/// A neighbouring periodic solution moved to a distance `delta` longer: the
/// base `x` of knot `k` gains `delta·k/N` and every base `ẋ` gains
/// `delta/T`, so the periodicity (2a) of the new distance holds at the start.
pub fn shifted_warm_start(t: &Transcription, sol: &Solution, delta: f64) -> Solution {
    let mut x = t.physical(&sol.x);
    let n = t.steps();
    let duration = n as f64 * t.spec.settings.dt;
    for k in 0..=n {
        x[t.layout.q[k]] += delta * k as f64 / n as f64;
        x[t.layout.v[k]] += delta / duration;
    }
    Solution {
        x: t.scaled(&x),
        y: sol.y.clone(),
        stats: sol.stats.clone(),
    }
}
