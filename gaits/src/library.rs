//! The gait library and its interpolation (3a)–(3b): for a measured distance
//! `D` between the library distances `D*_i ≤ D ≤ D*_{i+1}`,
//! `γ = (D − D*_i)/(D*_{i+1} − D*_i)` (3a) and
//! `Q(D) = (1 − γ) Q*_i + γ Q*_{i+1}` (3b), knot by knot, for `q`, `q̇`, `τ`,
//! `f` and the foot positions. Every gait of one kind shares the time grid and
//! the contact schedule (checked at load), so the interpolated gait keeps them.
//! A distance outside the library's range is an error, never an extrapolation.

use std::path::{Path, PathBuf};

use a1_model::A1Params;
use thiserror::Error;

use crate::gait::{Gait, GaitError, GaitKind, Trajectory};

/// Why a reference cannot be produced.
#[derive(Debug, Error)]
pub enum LibraryError {
    /// A file could not be used.
    #[error(transparent)]
    Gait(#[from] GaitError),
    /// Listing the library folder failed.
    #[error("cannot list gait library folder {path}: {source}")]
    Dir {
        /// The folder.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// No gait of this kind.
    #[error("the gait library has no {0} gait")]
    Empty(&'static str),
    /// `D` outside the library range (or not finite).
    #[error(
        "jump distance {distance} m is outside the {kind} gait library range \
         [{min}, {max}] m; the library does not extrapolate"
    )]
    OutOfRange {
        /// Kind asked for.
        kind: &'static str,
        /// Distance asked for.
        distance: f64,
        /// Smallest library distance.
        min: f64,
        /// Largest library distance.
        max: f64,
    },
    /// Two gaits of one kind that cannot be interpolated.
    #[error("{kind} gaits D = {a} m and D = {b} m do not share {what}")]
    Misaligned {
        /// Kind.
        kind: &'static str,
        /// One distance.
        a: f64,
        /// The other.
        b: f64,
        /// What differs.
        what: &'static str,
    },
    /// Two gaits of one kind and distance.
    #[error("two {kind} gaits for D = {distance} m")]
    Duplicate {
        /// Kind.
        kind: &'static str,
        /// Distance.
        distance: f64,
    },
}

/// An interpolated reference `Q(D)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// Kind of gait.
    pub kind: GaitKind,
    /// Distance asked for (m).
    pub distance_m: f64,
    /// Bracketing library distances `[D*_i, D*_{i+1}]` (equal if exact).
    pub bracket_m: [f64; 2],
    /// `γ` of (3a).
    pub gamma: f64,
    /// Knot spacing (s).
    pub dt_s: f64,
    /// The interpolated trajectory (same grid and schedule as the library's).
    pub trajectory: Trajectory,
}

/// Gaits of each kind, sorted by distance.
#[derive(Clone, Debug, Default)]
pub struct Library {
    families: [Vec<Gait>; 3],
}

fn family_index(kind: GaitKind) -> usize {
    match kind {
        GaitKind::Periodic => 0,
        GaitKind::Start => 1,
        GaitKind::Stop => 2,
    }
}

fn lerp(a: f64, b: f64, g: f64) -> f64 {
    (1.0 - g) * a + g * b
}

fn lerp_arr<const N: usize>(a: &[f64; N], b: &[f64; N], g: f64) -> [f64; N] {
    std::array::from_fn(|i| lerp(a[i], b[i], g))
}

fn lerp_pair(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2], g: f64) -> [[f64; 2]; 2] {
    [lerp_arr(&a[0], &b[0], g), lerp_arr(&a[1], &b[1], g)]
}

impl Library {
    /// The checked-in library folder of this crate (`gaits/library`).
    pub fn default_dir() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("library")
    }

    /// Loads every `*.json` gait in `dir`, refusing files optimized for other
    /// robot parameters than `model` (the message says how to regenerate).
    pub fn load_dir(dir: &Path, model: &A1Params) -> Result<Self, LibraryError> {
        let entries = std::fs::read_dir(dir).map_err(|source| LibraryError::Dir {
            path: dir.display().to_string(),
            source,
        })?;
        let mut paths: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .collect();
        // Directory order is not deterministic.
        paths.sort();
        let gaits = paths
            .iter()
            .map(|p| Gait::load(p, model))
            .collect::<Result<Vec<_>, _>>()?;
        Self::from_gaits(gaits)
    }

    /// Loads gaits from `(name, JSON text)` pairs (e.g. files embedded in an FMU).
    pub fn from_texts<'a>(
        texts: impl IntoIterator<Item = (&'a str, &'a str)>,
        model: &A1Params,
    ) -> Result<Self, LibraryError> {
        let gaits = texts
            .into_iter()
            .map(|(name, text)| Gait::from_json(text, name, model))
            .collect::<Result<Vec<_>, _>>()?;
        Self::from_gaits(gaits)
    }

    /// A library of already checked gaits; verifies that the gaits of each kind
    /// can be interpolated (same grid, same schedule).
    pub fn from_gaits(gaits: Vec<Gait>) -> Result<Self, LibraryError> {
        let mut lib = Library::default();
        for g in gaits {
            lib.families[family_index(g.kind)].push(g);
        }
        for fam in &mut lib.families {
            fam.sort_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
            for w in fam.windows(2) {
                let (a, b) = (&w[0], &w[1]);
                let kind = a.kind.name();
                let err = |what| LibraryError::Misaligned {
                    kind,
                    a: a.distance_m,
                    b: b.distance_m,
                    what,
                };
                if a.distance_m == b.distance_m {
                    return Err(LibraryError::Duplicate {
                        kind,
                        distance: a.distance_m,
                    });
                }
                if a.dt_s != b.dt_s || a.trajectory.t != b.trajectory.t {
                    return Err(err("the time grid"));
                }
                if a.phases != b.phases || a.trajectory.stance != b.trajectory.stance {
                    return Err(err("the contact schedule"));
                }
            }
        }
        Ok(lib)
    }

    /// The gaits of `kind`, sorted by distance.
    pub fn gaits(&self, kind: GaitKind) -> &[Gait] {
        &self.families[family_index(kind)]
    }

    /// `[min, max]` library distance of `kind`.
    pub fn range(&self, kind: GaitKind) -> Option<[f64; 2]> {
        let f = self.gaits(kind);
        Some([f.first()?.distance_m, f.last()?.distance_m])
    }

    /// `Q(D)` of (3a)–(3b) for `kind`.
    pub fn interpolate(&self, kind: GaitKind, distance: f64) -> Result<Reference, LibraryError> {
        let fam = self.gaits(kind);
        let [min, max] = self.range(kind).ok_or(LibraryError::Empty(kind.name()))?;
        // `!(a <= d <= b)` is also true for NaN.
        let inside = min <= distance && distance <= max;
        if !inside {
            return Err(LibraryError::OutOfRange {
                kind: kind.name(),
                distance,
                min,
                max,
            });
        }
        let i = fam
            .iter()
            .rposition(|g| g.distance_m <= distance)
            .unwrap_or(0);
        let (a, b) = if i + 1 < fam.len() {
            (&fam[i], &fam[i + 1])
        } else {
            (&fam[i], &fam[i])
        };
        let gamma = if a.distance_m == b.distance_m {
            0.0
        } else {
            // (3a)
            (distance - a.distance_m) / (b.distance_m - a.distance_m)
        };
        let (ta, tb) = (&a.trajectory, &b.trajectory);
        // (3b)
        let trajectory = Trajectory {
            t: ta.t.clone(),
            stance: ta.stance.clone(),
            q: ta
                .q
                .iter()
                .zip(&tb.q)
                .map(|(x, y)| lerp_arr(x, y, gamma))
                .collect(),
            v: ta
                .v
                .iter()
                .zip(&tb.v)
                .map(|(x, y)| lerp_arr(x, y, gamma))
                .collect(),
            tau: ta
                .tau
                .iter()
                .zip(&tb.tau)
                .map(|(x, y)| lerp_arr(x, y, gamma))
                .collect(),
            force: ta
                .force
                .iter()
                .zip(&tb.force)
                .map(|(x, y)| lerp_pair(x, y, gamma))
                .collect(),
            foot_centre: ta
                .foot_centre
                .iter()
                .zip(&tb.foot_centre)
                .map(|(x, y)| lerp_pair(x, y, gamma))
                .collect(),
            foot_contact: ta
                .foot_contact
                .iter()
                .zip(&tb.foot_contact)
                .map(|(x, y)| lerp_pair(x, y, gamma))
                .collect(),
        };
        Ok(Reference {
            kind,
            distance_m: distance,
            bracket_m: [a.distance_m, b.distance_m],
            gamma,
            dt_s: a.dt_s,
            trajectory,
        })
    }

    /// Periodic reference for distance `d` (m).
    pub fn periodic(&self, d: f64) -> Result<Reference, LibraryError> {
        self.interpolate(GaitKind::Periodic, d)
    }

    /// Start reference (standing → periodic cycle of distance `d`).
    pub fn start(&self, d: f64) -> Result<Reference, LibraryError> {
        self.interpolate(GaitKind::Start, d)
    }

    /// Stop reference (periodic cycle of distance `d` → standing).
    pub fn stop(&self, d: f64) -> Result<Reference, LibraryError> {
        self.interpolate(GaitKind::Stop, d)
    }
}
