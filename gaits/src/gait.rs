//! The gait data file: one optimized gait with everything needed to use it and
//! to trust it (versioned serde JSON under `gaits/library/`).
//!
//! Time grid (format version 2, central differences, see
//! [`crate::transcription`]): knots `t_k = k dt`, `k = 0..=N`, carry `q_k`
//! and the foot positions; `q̇_k` is the mean velocity of the step *before*
//! knot `k`, `(q_k − q_{k−1})/dt`, i.e. the velocity at `t_k − dt/2` (`q̇_0`
//! that of the step before the gait: the flight for periodic and stop gaits,
//! rest for the start gait); the torques and contact forces `τ_k`, `f_k`,
//! `k = 0..N−1`, act over `[t_k − dt/2, t_k + dt/2]`. Format version 1 had
//! backward-Euler semantics (`q̇_k` the velocity at `t_k`, `τ_k` over
//! `[t_k, t_{k+1}]`) and is refused.

use std::path::Path;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::model::{GaitModel, NJ, NQ};
use crate::problem::{Phase, Settings, Stance};
use crate::sqp::SolveStats;

/// Version of the file layout; bumped on any incompatible change. 2: central
/// differences (the meaning of `q̇`, `τ` and `f` on the grid, see the module
/// docs), `settings.w_acc`, `regularization`, `integration`.
pub const FORMAT_VERSION: u32 = 2;

/// What [`Gait::integration`] says for this transcription.
pub const INTEGRATION: &str = "central differences: q_{k+1} = q_k + dt v_{k+1}; \
     M(q_k)(v_{k+1} - v_k)/dt + h(q_k, (v_k + v_{k+1})/2) = S tau_k + J(q_k)^T f_k; \
     v_k is the velocity at t_k - dt/2, tau_k and f_k act over [t_k - dt/2, t_k + dt/2]";

/// The command that regenerates every library file.
pub const REGENERATE_COMMAND: &str = "cargo run --release -p gaits --bin gaitgen -- all";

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
    /// (`settings.w_acc`, [`crate::transcription`]).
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

    /// Parses `text` (named `path` in errors) and checks it against `model`.
    pub fn from_json(text: &str, path: &str, model: &GaitModel) -> Result<Self, GaitError> {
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

    /// Reads and checks the file at `path`.
    pub fn load(path: &Path, model: &GaitModel) -> Result<Self, GaitError> {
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
