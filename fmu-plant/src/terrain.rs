//! Stepping-stone terrain in the sagittal plane.
//!
//! Each stone is a rectangle `[x_start, x_start + length] × [floor, top]`: a
//! column standing on the floor. Between stones the ground falls away to the
//! floor (default z = −1 m), so a missed stone is a fall. Stones are kept in a
//! fixed-capacity array (no allocation) sorted by x, which makes "which stones
//! can a body at x touch" a binary search.

use core::ops::Range;

use thiserror::Error;

/// Maximum number of stones: the FMU's `stone[i]` parameter array in `A1Plant.xml`, so that
/// every terrain the FMU can describe fits and the capacity is written in one place.
pub const MAX_STONES: usize = crate::fmu::STONE_CAPACITY;
// Contacts and snapshots name a stone by a u16 index.
const _: () = assert!(MAX_STONES <= u16::MAX as usize);
/// Default floor height (m).
pub const DEFAULT_FLOOR_Z_M: f64 = -1.0;

/// One stepping stone: the type the course, the plant and the controller share.
pub use a1_model::terrain::Stone;

/// Rejected terrain description.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum TerrainError {
    /// No stone given; the robot needs one to start on.
    #[error("terrain needs at least one stone")]
    NoStones,
    /// More stones than [`MAX_STONES`].
    #[error("terrain has {count} stones, capacity is {capacity}")]
    TooManyStones {
        /// Given count.
        count: usize,
        /// Capacity.
        capacity: usize,
    },
    /// A NaN or infinite number.
    #[error("terrain `{field}` must be finite, got {value}")]
    NotFinite {
        /// Field, e.g. `stones[2].top_z_m`.
        field: String,
        /// Offending value.
        value: f64,
    },
    /// A non-positive stone length.
    #[error("terrain `stones[{index}].length_m` must be > 0, got {value}")]
    NonPositiveLength {
        /// Stone index.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A stone top at or below the floor.
    #[error("terrain `stones[{index}].top_z_m` = {top} must be above the floor at {floor}")]
    TopBelowFloor {
        /// Stone index.
        index: usize,
        /// Its top.
        top: f64,
        /// The floor.
        floor: f64,
    },
    /// Stones out of order or overlapping.
    #[error(
        "terrain `stones[{index}].x_start_m` = {x_start} overlaps or precedes stones[{}] ending at {previous_end} (stones must be sorted by x and not overlap)",
        index - 1
    )]
    Overlap {
        /// Index of the later stone.
        index: usize,
        /// Its start.
        x_start: f64,
        /// End of the previous stone.
        previous_end: f64,
    },
}

/// Validated terrain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terrain {
    stones: [Stone; MAX_STONES],
    count: usize,
    floor_z_m: f64,
    lowest_top_z_m: f64,
    highest_top_z_m: f64,
}

impl Terrain {
    /// Stones over the default floor at z = −1 m.
    pub fn new(stones: &[Stone]) -> Result<Self, TerrainError> {
        Self::with_floor(stones, DEFAULT_FLOOR_Z_M)
    }

    /// Stones over a floor at `floor_z_m`.
    pub fn with_floor(stones: &[Stone], floor_z_m: f64) -> Result<Self, TerrainError> {
        if !floor_z_m.is_finite() {
            return Err(TerrainError::NotFinite {
                field: "floor_z_m".into(),
                value: floor_z_m,
            });
        }
        if stones.is_empty() {
            return Err(TerrainError::NoStones);
        }
        if stones.len() > MAX_STONES {
            return Err(TerrainError::TooManyStones {
                count: stones.len(),
                capacity: MAX_STONES,
            });
        }
        let mut lowest = f64::INFINITY;
        let mut highest = f64::NEG_INFINITY;
        for (i, s) in stones.iter().enumerate() {
            for (name, v) in [
                ("x_start_m", s.x_start_m),
                ("length_m", s.length_m),
                ("top_z_m", s.top_z_m),
            ] {
                if !v.is_finite() {
                    return Err(TerrainError::NotFinite {
                        field: format!("stones[{i}].{name}"),
                        value: v,
                    });
                }
            }
            if s.length_m <= 0.0 {
                return Err(TerrainError::NonPositiveLength {
                    index: i,
                    value: s.length_m,
                });
            }
            if s.top_z_m <= floor_z_m {
                return Err(TerrainError::TopBelowFloor {
                    index: i,
                    top: s.top_z_m,
                    floor: floor_z_m,
                });
            }
            if i > 0 && s.x_start_m < stones[i - 1].x_end_m() {
                return Err(TerrainError::Overlap {
                    index: i,
                    x_start: s.x_start_m,
                    previous_end: stones[i - 1].x_end_m(),
                });
            }
            lowest = lowest.min(s.top_z_m);
            highest = highest.max(s.top_z_m);
        }
        let mut arr = [Stone::default(); MAX_STONES];
        arr[..stones.len()].copy_from_slice(stones);
        Ok(Self {
            stones: arr,
            count: stones.len(),
            floor_z_m,
            lowest_top_z_m: lowest,
            highest_top_z_m: highest,
        })
    }

    /// Flat ground: one 20 m stone from x = −2 m with its top at z = 0.
    pub fn flat_ground() -> Self {
        Self {
            stones: {
                let mut a = [Stone::default(); MAX_STONES];
                a[0] = Stone::new(-2.0, 20.0, 0.0);
                a
            },
            count: 1,
            floor_z_m: DEFAULT_FLOOR_Z_M,
            lowest_top_z_m: 0.0,
            highest_top_z_m: 0.0,
        }
    }

    /// The stones, sorted by x.
    #[inline]
    pub fn stones(&self) -> &[Stone] {
        &self.stones[..self.count]
    }

    /// Floor height (m).
    #[inline]
    pub fn floor_z_m(&self) -> f64 {
        self.floor_z_m
    }

    /// Lowest stone top (m).
    #[inline]
    pub fn lowest_top_z_m(&self) -> f64 {
        self.lowest_top_z_m
    }

    /// Highest stone top (m): nothing above it can touch the terrain.
    #[inline]
    pub fn highest_top_z_m(&self) -> f64 {
        self.highest_top_z_m
    }

    /// Indices of the stones whose x extent intersects `[x_lo, x_hi]`.
    #[inline]
    pub fn stones_in(&self, x_lo: f64, x_hi: f64) -> Range<usize> {
        let s = self.stones();
        let first = s.partition_point(|st| st.x_end_m() < x_lo);
        let last = first + s[first..].partition_point(|st| st.x_start_m <= x_hi);
        first..last
    }

    /// The stone whose x extent contains `x`, if any.
    pub fn stone_at(&self, x: f64) -> Option<usize> {
        let r = self.stones_in(x, x);
        (!r.is_empty()).then_some(r.start)
    }

    /// Terrain surface height under `x`: the stone top, or the floor in a gap.
    pub fn height_at(&self, x: f64) -> f64 {
        self.stone_at(x)
            .map_or(self.floor_z_m, |i| self.stones[i].top_z_m)
    }
}

impl Default for Terrain {
    fn default() -> Self {
        Self::flat_ground()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_the_problem() {
        assert_eq!(Terrain::new(&[]), Err(TerrainError::NoStones));
        let e = Terrain::new(&[Stone::new(0.0, 0.5, 0.0), Stone::new(0.4, 0.3, 0.0)]);
        assert!(matches!(e, Err(TerrainError::Overlap { index: 1, .. })));
        let e = Terrain::new(&[Stone::new(0.0, -0.5, 0.0)]);
        assert!(matches!(
            e,
            Err(TerrainError::NonPositiveLength { index: 0, .. })
        ));
        let e = Terrain::new(&[Stone::new(0.0, 0.5, 0.0), Stone::new(1.0, 0.5, f64::NAN)]);
        match e {
            Err(TerrainError::NotFinite { field, .. }) => assert_eq!(field, "stones[1].top_z_m"),
            other => panic!("{other:?}"),
        }
        let e = Terrain::new(&[Stone::new(0.0, 0.5, -1.5)]);
        assert!(matches!(
            e,
            Err(TerrainError::TopBelowFloor { index: 0, .. })
        ));
        let many = [Stone::new(0.0, 0.1, 0.0); MAX_STONES + 1];
        assert_eq!(
            Terrain::new(&many),
            Err(TerrainError::TooManyStones {
                count: MAX_STONES + 1,
                capacity: MAX_STONES
            })
        );
        // Touching stones are allowed.
        assert!(Terrain::new(&[Stone::new(0.0, 0.5, 0.0), Stone::new(0.5, 0.5, 0.1)]).is_ok());
    }

    #[test]
    fn lookup_finds_stones_and_gaps() {
        let t = Terrain::new(&[
            Stone::new(-0.5, 1.0, 0.0),
            Stone::new(1.2, 0.3, 0.05),
            Stone::new(2.0, 0.3, -0.04),
        ])
        .expect("valid");
        assert_eq!(t.stone_at(0.0), Some(0));
        assert_eq!(t.stone_at(1.0), None);
        assert_eq!(t.stone_at(1.3), Some(1));
        assert_eq!(t.stones_in(0.4, 1.25), 0..2);
        assert_eq!(t.stones_in(1.6, 1.9), 2..2);
        assert_eq!(t.stones_in(3.0, 4.0), 3..3);
        assert_eq!(t.height_at(1.7), -1.0);
        assert_eq!(t.height_at(2.1), -0.04);
        assert_eq!(t.lowest_top_z_m(), -0.04);
    }
}
