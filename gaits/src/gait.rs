//! The gait data file: one optimized gait with everything needed to use it and
//! to trust it (versioned serde JSON under `gaits/library/`).
//!
//! Time grid (format version 2, central differences, see
//! `gait_optimizer::transcription`): knots `t_k = k dt`, `k = 0..=N`, carry `q_k`
//! and the foot positions; `q̇_k` is the mean velocity of the step *before*
//! knot `k`, `(q_k − q_{k−1})/dt`, i.e. the velocity at `t_k − dt/2` (`q̇_0`
//! that of the step before the gait: the flight for periodic and stop gaits,
//! rest for the start gait); the torques and contact forces `τ_k`, `f_k`,
//! `k = 0..N−1`, act over `[t_k − dt/2, t_k + dt/2]`. Format version 1 had
//! backward-Euler semantics (`q̇_k` the velocity at `t_k`, `τ_k` over
//! `[t_k, t_{k+1}]`) and is refused.

use std::fmt;
use std::path::Path;

use a1_model::{A1Params, NJ, NQ};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Version of the file layout; bumped on any incompatible change. 2: central
/// differences (the meaning of `q̇`, `τ` and `f` on the grid, see the module
/// docs), `settings.w_acc`, `regularization`, `integration`.
pub const FORMAT_VERSION: u32 = 2;

/// What [`Gait::integration`] says for this transcription.
pub const INTEGRATION: &str = "central differences: q_{k+1} = q_k + dt v_{k+1}; \
     M(q_k)(v_{k+1} - v_k)/dt + h(q_k, (v_k + v_{k+1})/2) = S tau_k + J(q_k)^T f_k; \
     v_k is the velocity at t_k - dt/2, tau_k and f_k act over [t_k - dt/2, t_k + dt/2]";

/// The command that regenerates every library file.
pub const REGENERATE_COMMAND: &str = "cargo run --release -p gait-optimizer --bin gaitgen -- all";

/// Which kind of gait a file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GaitKind {
    /// A periodic jump (problem (2)).
    Periodic,
    /// From standing still into the periodic cycle of the same distance.
    Start,
    /// From the periodic cycle of the same distance to standing still.
    Stop,
}

impl GaitKind {
    /// File-name stem word.
    pub fn name(self) -> &'static str {
        match self {
            GaitKind::Periodic => "periodic",
            GaitKind::Start => "start",
            GaitKind::Stop => "stop",
        }
    }
}

/// The trajectory itself, in SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Knot times (s), `N + 1` values from 0.
    pub t: Vec<f64>,
    /// Stance of each step (`N` values).
    pub stance: Vec<Stance>,
    /// Generalized coordinates at the knots (`a1-model` order: x, z, pitch,
    /// front hip, front knee, rear hip, rear knee; m and rad).
    pub q: Vec<[f64; NQ]>,
    /// Generalized velocities (m/s, rad/s): `v[k]` is the mean velocity of the
    /// step ending at knot `k`, i.e. at `t_k − dt/2` (see the module docs).
    pub v: Vec<[f64; NQ]>,
    /// Sagittal joint torques at knots `0..N` (N m; both motors of a pair),
    /// acting over `[t_k − dt/2, t_k + dt/2]`.
    pub tau: Vec<[f64; NJ]>,
    /// Ground forces on the front and rear foot pairs at knots `0..N`, world
    /// `[x, z]` (N), over `[t_k − dt/2, t_k + dt/2]`; zero for a foot not in
    /// stance in step `k`.
    pub force: Vec<[[f64; 2]; 2]>,
    /// Foot-sphere centres at the knots, `[front, rear][x, z]` (m).
    pub foot_centre: Vec<[[f64; 2]; 2]>,
    /// Rolling contact reference points at the knots (what (2b)–(2d)
    /// constrain; the sphere touches the ground below its centre).
    pub foot_contact: Vec<[[f64; 2]; 2]>,
}

impl Trajectory {
    /// Number of steps `N`.
    pub fn steps(&self) -> usize {
        self.tau.len()
    }
}

/// One gait file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gait {
    /// [`FORMAT_VERSION`] of the writer.
    pub format_version: u32,
    /// Kind of gait.
    pub kind: GaitKind,
    /// Jump distance `D` (m): of the periodic cycle the gait belongs to.
    pub distance_m: f64,
    /// `a1-model` fingerprint of the robot parameters it was optimized for.
    pub model_fingerprint: String,
    /// The command that made it.
    pub command: String,
    /// Crate that made it, with its version.
    pub generator: String,
    /// Knot spacing (s).
    pub dt_s: f64,
    /// The integration scheme the trajectory satisfies ([`INTEGRATION`]).
    pub integration: String,
    /// Foot distance `d` of (2c) (m).
    pub foot_distance_m: f64,
    /// Contact schedule.
    pub phases: Vec<Phase>,
    /// Design constants of the problem.
    pub settings: Settings,
    /// Solver statistics of the solve that produced it.
    pub solver: SolveStats,
    /// The paper's cost `Σ w_q ‖q_J − q_J,ref‖² + w_τ ‖τ‖²`.
    pub cost: f64,
    /// The joint-acceleration regularization that was minimized with it
    /// (`settings.w_acc`, `gait_optimizer::transcription`).
    pub regularization: f64,
    /// The trajectory.
    pub trajectory: Trajectory,
}

/// Why a gait file cannot be used.
#[derive(Debug, Error)]
pub enum GaitError {
    /// I/O error.
    #[error("cannot read gait file {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// Malformed JSON or fields.
    #[error("gait file {path} is not a valid gait: {source}")]
    Parse {
        /// The file.
        path: String,
        /// The error.
        source: serde_json::Error,
    },
    /// Written by an incompatible version.
    #[error(
        "gait file {path} has format version {found}, this build reads version {expected}; \
         regenerate the library with `{REGENERATE_COMMAND}`"
    )]
    Version {
        /// The file.
        path: String,
        /// Version in the file.
        found: u32,
        /// Supported version.
        expected: u32,
    },
    /// Optimized for different robot parameters.
    #[error(
        "gait file {path} was optimized for model parameters {found}, but the current A1 model \
         is {expected}; regenerate the library with `{REGENERATE_COMMAND}`"
    )]
    ModelMismatch {
        /// The file.
        path: String,
        /// Fingerprint in the file.
        found: String,
        /// Fingerprint of the current model.
        expected: String,
    },
    /// The arrays do not fit the time grid.
    #[error("gait file {path} is inconsistent: {what}")]
    Inconsistent {
        /// The file.
        path: String,
        /// What is wrong.
        what: String,
    },
}

impl Gait {
    /// Library file name, e.g. `periodic_0.70.json`.
    pub fn file_name(kind: GaitKind, distance: f64) -> String {
        format!("{}_{:.2}.json", kind.name(), distance)
    }

    /// Serialized JSON (pretty, deterministic field order).
    pub fn to_json(&self) -> String {
        // Serializing plain data into a String cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_else(|e| unreachable!("{e}"))
    }

    /// Parses `text` (named `path` in errors) and checks that it was optimized
    /// for the robot parameters `model`.
    pub fn from_json(text: &str, path: &str, model: &A1Params) -> Result<Self, GaitError> {
        // Read the version first so that an old file gets the version message
        // rather than a field error.
        #[derive(Deserialize)]
        struct Header {
            format_version: u32,
        }
        let header: Header = serde_json::from_str(text).map_err(|source| GaitError::Parse {
            path: path.into(),
            source,
        })?;
        if header.format_version != FORMAT_VERSION {
            return Err(GaitError::Version {
                path: path.into(),
                found: header.format_version,
                expected: FORMAT_VERSION,
            });
        }
        let gait: Gait = serde_json::from_str(text).map_err(|source| GaitError::Parse {
            path: path.into(),
            source,
        })?;
        let expected = model.fingerprint_hex();
        if gait.model_fingerprint != expected {
            return Err(GaitError::ModelMismatch {
                path: path.into(),
                found: gait.model_fingerprint,
                expected,
            });
        }
        gait.check_shape(path)?;
        Ok(gait)
    }

    /// Reads and checks the file at `path` against the robot parameters `model`.
    pub fn load(path: &Path, model: &A1Params) -> Result<Self, GaitError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| GaitError::Io {
            path: name.clone(),
            source,
        })?;
        Self::from_json(&text, &name, model)
    }

    fn check_shape(&self, path: &str) -> Result<(), GaitError> {
        let tr = &self.trajectory;
        let n = tr.tau.len();
        let steps: usize = self.phases.iter().map(|p| p.steps).sum();
        let bad = |what: String| GaitError::Inconsistent {
            path: path.into(),
            what,
        };
        if n == 0 || steps != n {
            return Err(bad(format!(
                "{n} torque samples for {steps} scheduled steps"
            )));
        }
        for (name, len, want) in [
            ("t", tr.t.len(), n + 1),
            ("q", tr.q.len(), n + 1),
            ("v", tr.v.len(), n + 1),
            ("foot_centre", tr.foot_centre.len(), n + 1),
            ("foot_contact", tr.foot_contact.len(), n + 1),
            ("force", tr.force.len(), n),
            ("stance", tr.stance.len(), n),
        ] {
            if len != want {
                return Err(bad(format!("`{name}` has {len} entries, expected {want}")));
            }
        }
        let dt_ok = self.dt_s.is_finite() && self.dt_s > 0.0;
        if !dt_ok || !self.distance_m.is_finite() {
            return Err(bad("non-positive dt or non-finite distance".into()));
        }
        Ok(())
    }
}

/// Contact state of a phase: which feet the ground holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stance {
    /// Front feet on their stone point (2b).
    pub front: bool,
    /// Rear feet on their stone point (2c).
    pub rear: bool,
}

impl Stance {
    /// Whether leg `l` (0 front, 1 rear) is held.
    pub fn has(&self, l: usize) -> bool {
        if l == 0 {
            self.front
        } else {
            self.rear
        }
    }
}

/// One phase of the contact schedule.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Phase {
    /// Name, for people reading the files.
    pub name: String,
    /// Which feet are on the ground.
    pub stance: Stance,
    /// Number of integration steps (of `dt`) in the phase.
    pub steps: usize,
}

impl Phase {
    /// A phase named `name` of `steps` steps holding the front and/or rear feet.
    pub fn new(name: &str, front: bool, rear: bool, steps: usize) -> Self {
        Self {
            name: name.into(),
            stance: Stance { front, rear },
            steps,
        }
    }
}

/// The design constants of problem (2). Defaults are documented field by field.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// Knot spacing (s): 10 ms, as in the CasADi reference.
    pub dt: f64,
    /// Joint-angle weight `w_q` of the cost: 200 (the paper's `w_τ = 0.005 w_q = 1`).
    pub w_q: f64,
    /// Torque weight `w_τ`: 1.
    pub w_tau: f64,
    /// `q_J,ref` of the cost: the standing pose `(0.9, −1.8, 0.9, −1.8)` rad
    /// (issue 3's standing pose, feet straight below the hips).
    pub q_ref: [f64; NJ],
    /// (2j) minimum normal force per sagittal foot pair in contact (N): 0.
    pub f_min: f64,
    /// (2j) maximum normal force per sagittal foot pair (N): 6 m g. Touchdown
    /// in a rigid transcription is an impulse spread over one 10 ms step, so
    /// this bound also limits the landing velocity of the feet.
    pub f_max_body_weights: f64,
    /// (2k) friction coefficient the optimizer assumes: 0.55 (the plant's
    /// ground has 0.8 by default; `hard.toml` draws 0.5–0.9). 0.6 until 2026-12-22:
    /// with 0.55 the hard sweep lands 64.0 % instead of 58.5 % (README, "Robust
    /// jumping"); 0.5 costs more on the other courses than it gains at low friction.
    pub mu: f64,
    /// (2f) number of knots before touchdown with zero joint velocity: 10.
    pub prelanding_knots: usize,
    /// (2l) clearance of knees, hips and the trunk box above the stone tops
    /// beyond their collision radii (m): 0.02.
    pub terrain_clearance: f64,
    /// (2l) minimal trunk-frame x distance between a front-leg point (knee or
    /// foot centre) and a rear-leg point, beyond their radii (m): 0.02.
    pub leg_separation: f64,
    /// (2l) trunk-frame margin of knees and feet below the trunk box, beyond
    /// their radii (m): 0.
    pub trunk_margin: f64,
    /// Joint-acceleration regularization `w_a` (cost units per (rad/s²)² s):
    /// the cost gets `Σ_k w_a dt ‖q̈_J,k‖²` (`gait_optimizer::transcription`).
    /// 1e-2: a joint accelerating at 1000 rad/s² for one 10 ms step costs as
    /// much as a 0.7 rad deviation from `q_J,ref` at one knot. It removes the
    /// within-step leg velocity reversals (up to 42 rad/s per step at the
    /// 21 rad/s limits, unregularized) and raises the paper's cost by 2–3 %.
    pub w_acc: f64,
    /// Contact-force-rate regularization `w_f`: the cost gets
    /// `Σ w_f ‖(f_k+1 − f_k)/(m g)‖²` over consecutive stance knots of each
    /// foot pair and `w_f ‖f_K/(m g)‖²` at its last knot before lift-off
    /// (`gait_optimizer::transcription`). 300: a change of one body weight between
    /// two knots costs as much as a 1.2 rad joint deviation at one knot. It
    /// spreads the take-off push over several steps (peak rear force
    /// 0.29–0.47 kN instead of 0.48–0.61 kN) for 3–7 % more of the paper's
    /// cost, and brought the plant replay's landings from up to 4.4 cm to
    /// within 1.9 cm of their targets (measured before the plant's friction
    /// anchor fix of 2026-12-22; the periodic gaits now replay 2–4 cm long,
    /// `gait-optimizer/tests/plant_replay.rs`).
    pub w_force_rate: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            dt: 0.01,
            w_q: 200.0,
            w_tau: 1.0,
            q_ref: [0.9, -1.8, 0.9, -1.8],
            f_min: 0.0,
            f_max_body_weights: 6.0,
            mu: 0.55,
            prelanding_knots: 10,
            terrain_clearance: 0.02,
            leg_separation: 0.02,
            trunk_margin: 0.0,
            w_acc: 1e-2,
            w_force_rate: 300.0,
        }
    }
}

/// How a solve ended.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ExitStatus {
    /// All convergence tolerances met.
    Converged,
    /// Iteration limit reached first.
    MaxIterations,
    /// The line search could not decrease the merit function.
    LineSearchFailed,
    /// The elastic QP converged to a point that minimizes infeasibility
    /// without reaching feasibility.
    LocallyInfeasible,
    /// A QP subproblem failed (clarabel's status).
    QpFailed(String),
    /// The problem produced a non-finite value.
    NonFinite,
}

impl fmt::Display for ExitStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExitStatus::Converged => write!(f, "converged"),
            ExitStatus::MaxIterations => write!(f, "NOT CONVERGED (iteration limit)"),
            ExitStatus::LineSearchFailed => write!(f, "NOT CONVERGED (line search failed)"),
            ExitStatus::LocallyInfeasible => write!(f, "NOT CONVERGED (locally infeasible)"),
            ExitStatus::QpFailed(s) => write!(f, "NOT CONVERGED (QP failed: {s})"),
            ExitStatus::NonFinite => write!(f, "NOT CONVERGED (non-finite value)"),
        }
    }
}

/// What every solve reports.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolveStats {
    /// Exit status.
    pub status: ExitStatus,
    /// SQP iterations (QPs solved for steps, not counting corrections).
    pub iterations: usize,
    /// Interior-point iterations summed over all QPs.
    pub qp_iterations: usize,
    /// Second-order corrections accepted.
    pub soc_steps: usize,
    /// Iterations whose QP was solved in elastic mode.
    pub elastic_steps: usize,
    /// Iterations that used the exact (augmented) Hessian.
    pub exact_hessian_steps: usize,
    /// Wall time of the solve (s). The only non-deterministic figure.
    pub wall_time_s: f64,
    /// Final max-norm constraint violation (in the NLP's constraint units).
    pub constraint_violation: f64,
    /// Final scaled stationarity.
    pub stationarity: f64,
    /// Final objective value (the NLP's, i.e. scaled).
    pub objective: f64,
}

impl SolveStats {
    /// Whether the solve met its tolerances.
    pub fn converged(&self) -> bool {
        self.status == ExitStatus::Converged
    }
}

impl fmt::Display for SolveStats {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {} iterations ({} exact-Hessian, {} QP iterations, {} SOC, {} elastic), \
             {:.3} s, violation {:.2e}, stationarity {:.2e}, objective {:.6e}",
            self.status,
            self.iterations,
            self.exact_hessian_steps,
            self.qp_iterations,
            self.soc_steps,
            self.elastic_steps,
            self.wall_time_s,
            self.constraint_violation,
            self.stationarity,
            self.objective
        )
    }
}
