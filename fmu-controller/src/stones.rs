//! The stepping-stone map as the robot knows it, and the foot targets on it.
//!
//! The controller knows where each stone starts along x and how long it is —
//! not how high it is (the paper's Case II: "the height perturbation is
//! unknown to the robot"). Stones are ordered along x and do not overlap.
//!
//! # Foot targets
//!
//! The gait library's feet stand `d` apart (`foot_spacing_m`, 0.366 m, see
//! `gaits/library/README.md`), the front foot ahead. On stone `i` the feet's
//! targets are centred on its *landing zone*: the first
//! `min(length, landing_zone_m)` of the stone (0.5 m by default, the paper's
//! stone length). A stone of that length therefore has its targets centred on
//! it; a longer stone (the last one of a course, long enough to stand on) is
//! landed on near its rear edge, where the robot arrives, instead of being
//! aimed at its middle. Targets are for the foot-sphere **centres** (what the
//! plant reports as `foot_*_x`), front at `c_i + d/2`, rear at `c_i − d/2`.

use thiserror::Error;

/// One stone as the controller knows it: its x extent, not its height (the shared
/// [`a1_model::terrain::Stone`] without `top_z_m`, see [`a1_model::terrain`]).
pub type KnownStone = a1_model::terrain::StoneSpan;

/// A stone map the controller refuses.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum StoneMapError {
    /// Fewer than two stones: nothing to jump to. (How many an FMU can be given is its
    /// parameter array's length in its modelDescription.)
    #[error("stone_count is {0}; a course needs at least 2 stones")]
    Count(usize),
    /// A non-finite or non-positive length, or a non-finite position.
    #[error("stone[{index}].{field} is {value}; must be finite (and > 0 for a length)")]
    Value {
        /// Stone index.
        index: usize,
        /// `x` or `length`.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// Stone `index` starts before stone `index − 1` ends.
    #[error("stone[{index}] starts at {x_m} m, before stone[{}] ends at {end_m} m", .index - 1)]
    Overlap {
        /// The later stone.
        index: usize,
        /// Its start (m).
        x_m: f64,
        /// The previous stone's end (m).
        end_m: f64,
    },
    /// A design length that is not finite and positive.
    #[error("{name} is {value}; must be finite and > 0")]
    Geometry {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
}

/// The known stones and the target rule.
#[derive(Clone, Debug, PartialEq)]
pub struct StoneMap {
    stones: Vec<KnownStone>,
    foot_spacing_m: f64,
    landing_zone_m: f64,
}

impl StoneMap {
    /// Checks and stores a map: at least 2 stones, finite, positive lengths,
    /// ordered along x without overlap.
    pub fn new(
        stones: &[KnownStone],
        foot_spacing_m: f64,
        landing_zone_m: f64,
    ) -> Result<Self, StoneMapError> {
        if stones.len() < 2 {
            return Err(StoneMapError::Count(stones.len()));
        }
        for (name, value) in [
            ("foot_spacing", foot_spacing_m),
            ("landing_zone", landing_zone_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(StoneMapError::Geometry { name, value });
            }
        }
        for (index, s) in stones.iter().enumerate() {
            if !s.x_start_m.is_finite() {
                return Err(StoneMapError::Value {
                    index,
                    field: "x",
                    value: s.x_start_m,
                });
            }
            if !(s.length_m.is_finite() && s.length_m > 0.0) {
                return Err(StoneMapError::Value {
                    index,
                    field: "length",
                    value: s.length_m,
                });
            }
            if index > 0 {
                let end_m = stones[index - 1].x_end_m();
                if s.x_start_m < end_m {
                    return Err(StoneMapError::Overlap {
                        index,
                        x_m: s.x_start_m,
                        end_m,
                    });
                }
            }
        }
        Ok(Self {
            stones: stones.to_vec(),
            foot_spacing_m,
            landing_zone_m,
        })
    }

    /// The stones.
    pub fn stones(&self) -> &[KnownStone] {
        &self.stones
    }

    /// Number of stones.
    pub fn len(&self) -> usize {
        self.stones.len()
    }

    /// Never true: a map has at least two stones.
    pub fn is_empty(&self) -> bool {
        self.stones.is_empty()
    }

    /// Index of the last stone (where the robot stops).
    pub fn last(&self) -> usize {
        self.stones.len() - 1
    }

    /// Front-to-rear foot distance `d` (m).
    pub fn foot_spacing_m(&self) -> f64 {
        self.foot_spacing_m
    }

    /// Centre `c_i` of the feet's targets on stone `i` (m); `None` past the
    /// last stone.
    pub fn target_centre_m(&self, i: usize) -> Option<f64> {
        let s = self.stones.get(i)?;
        Some(s.x_start_m + 0.5 * s.length_m.min(self.landing_zone_m))
    }

    /// Target of the front foot-sphere centre on stone `i` (m).
    pub fn front_target_m(&self, i: usize) -> Option<f64> {
        Some(self.target_centre_m(i)? + 0.5 * self.foot_spacing_m)
    }

    /// Target of the rear foot-sphere centre on stone `i` (m).
    pub fn rear_target_m(&self, i: usize) -> Option<f64> {
        Some(self.target_centre_m(i)? - 0.5 * self.foot_spacing_m)
    }

    /// The stone whose x extent contains `x_m`, if any.
    pub fn stone_at(&self, x_m: f64) -> Option<usize> {
        self.stones
            .iter()
            .position(|s| s.x_start_m <= x_m && x_m <= s.x_end_m())
    }

    /// Whether `x_m` lies on a stone at least `margin_m` inside both of its edges.
    pub fn inside(&self, x_m: f64, margin_m: f64) -> bool {
        self.stones
            .iter()
            .any(|s| s.x_start_m + margin_m <= x_m && x_m <= s.x_end_m() - margin_m)
    }

    /// The stone nearest to `x_m` along x (distance 0 inside a stone).
    pub fn nearest_stone(&self, x_m: f64) -> usize {
        let gap = |s: &KnownStone| (s.x_start_m - x_m).max(x_m - s.x_end_m()).max(0.0);
        let mut best = 0;
        for (i, s) in self.stones.iter().enumerate() {
            if gap(s) < gap(&self.stones[best]) {
                best = i;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn course() -> StoneMap {
        // A first stone of 1 m ending at 0.25, two 0.5 m stones, a last 1 m one.
        let s = [
            KnownStone {
                x_start_m: -0.75,
                length_m: 1.0,
            },
            KnownStone {
                x_start_m: 0.42,
                length_m: 0.5,
            },
            KnownStone {
                x_start_m: 1.2,
                length_m: 0.5,
            },
            KnownStone {
                x_start_m: 1.91,
                length_m: 1.0,
            },
        ];
        StoneMap::new(&s, 0.366, 0.5).expect("valid map")
    }

    #[test]
    fn targets_are_centred_on_the_landing_zone() {
        let m = course();
        // Middle stones: centred on the stone.
        assert!((m.target_centre_m(1).unwrap() - 0.67).abs() < 1e-15);
        assert!((m.front_target_m(2).unwrap() - (1.45 + 0.183)).abs() < 1e-15);
        assert!((m.rear_target_m(2).unwrap() - (1.45 - 0.183)).abs() < 1e-15);
        // The long last stone is landed on near its rear edge.
        assert!((m.target_centre_m(3).unwrap() - 2.16).abs() < 1e-15);
        assert_eq!(m.target_centre_m(4), None);
        assert_eq!(m.last(), 3);
    }

    #[test]
    fn lookups_and_refusals() {
        let m = course();
        assert_eq!(m.stone_at(0.5), Some(1));
        assert_eq!(m.stone_at(0.3), None);
        assert_eq!(m.nearest_stone(0.3), 0);
        assert_eq!(m.nearest_stone(0.4), 1);
        let one = [KnownStone {
            x_start_m: 0.0,
            length_m: 1.0,
        }];
        assert_eq!(
            StoneMap::new(&one, 0.366, 0.5),
            Err(StoneMapError::Count(1))
        );
        let overlap = [
            KnownStone {
                x_start_m: 0.0,
                length_m: 1.0,
            },
            KnownStone {
                x_start_m: 0.9,
                length_m: 1.0,
            },
        ];
        assert!(matches!(
            StoneMap::new(&overlap, 0.366, 0.5),
            Err(StoneMapError::Overlap { index: 1, .. })
        ));
        let bad = [
            KnownStone {
                x_start_m: 0.0,
                length_m: 1.0,
            },
            KnownStone {
                x_start_m: 2.0,
                length_m: f64::NAN,
            },
        ];
        assert!(matches!(
            StoneMap::new(&bad, 0.366, 0.5),
            Err(StoneMapError::Value {
                index: 1,
                field: "length",
                ..
            })
        ));
    }
}
