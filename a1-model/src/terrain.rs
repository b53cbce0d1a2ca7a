//! Stepping stones: the one stone type shared by the course a scenario describes, the plant's
//! terrain and the controller's map, and the paper's course geometry.
//!
//! A stone is a column `[x_start, x_start + length] × [floor, top]` in the sagittal plane
//! ([`Stone`]). The controller knows where a stone starts and how long it is but not how high
//! it is (the paper's Case II: "the height perturbation is unknown to the robot"), so its map
//! holds [`StoneSpan`]s, the x extent alone: a type without the height, rather than an
//! `Option`, makes a controller that reads a stone height unrepresentable instead of relying
//! on it to ignore a value it was handed.

use serde::{Deserialize, Serialize};

/// One stepping stone (m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stone {
    /// x of the stone's rear (left) face (m).
    pub x_start_m: f64,
    /// Length along x (m), > 0.
    pub length_m: f64,
    /// Height of the top face (m, world z), above the floor.
    pub top_z_m: f64,
}

impl Stone {
    /// A stone from `x_start_m` over `length_m` with its top at `top_z_m`.
    pub const fn new(x_start_m: f64, length_m: f64, top_z_m: f64) -> Self {
        Self {
            x_start_m,
            length_m,
            top_z_m,
        }
    }

    /// x of the front (right) face (m).
    #[inline]
    pub fn x_end_m(&self) -> f64 {
        self.x_start_m + self.length_m
    }

    /// What the robot knows of the stone: its x extent.
    pub fn span(&self) -> StoneSpan {
        StoneSpan {
            x_start_m: self.x_start_m,
            length_m: self.length_m,
        }
    }
}

/// The x extent of a stone, without its height: a stone as the controller knows it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StoneSpan {
    /// x of the stone's rear edge (m).
    pub x_start_m: f64,
    /// Length along x (m), > 0.
    pub length_m: f64,
}

impl StoneSpan {
    /// x of the front edge (m).
    #[inline]
    pub fn x_end_m(&self) -> f64 {
        self.x_start_m + self.length_m
    }
}

/// The paper's stone-to-stone distances `L_d` of Cases I–III (m).
pub const PAPER_DISTANCES_M: [f64; 10] =
    [0.67, 0.78, 0.71, 0.79, 0.63, 0.77, 0.70, 0.86, 0.67, 0.80];
/// The paper's Case II heights of stones 1..=10 relative to the first stone (m).
pub const PAPER_HEIGHTS_M: [f64; 10] = [-0.04, 0.0, 0.05, 0.03, 0.0, -0.06, 0.04, 0.0, -0.05, 0.0];
/// Front-to-rear foot-target spacing on a stone (m): the gait library's `d`, the A1's hip
/// spacing (2 × 0.183 m) with the feet standing under the hips.
pub const FOOT_SPACING_M: f64 = 0.366;
/// The paper's stone length (m).
pub const STONE_LENGTH_M: f64 = 0.5;
/// Length of the first and last stones (m): long enough to stand on.
pub const END_STONE_LENGTH_M: f64 = 1.0;

/// A course of stones in a row: foot targets centred on stones of `stone_length_m` at
/// `c_0 = 0`, `c_{i+1} = c_i + L_i`; the first and last stones `end_length_m` long,
/// extending outwards (the robot starts and stops on them).
#[derive(Clone, Debug, PartialEq)]
pub struct Course {
    /// Stone-to-stone distances `L_i`, one per jump (m).
    pub distances_m: Vec<f64>,
    /// Heights of stones 1..=N relative to stone 0 (m); missing ones are level.
    pub heights_m: Vec<f64>,
    /// Length of the inner stones (m).
    pub stone_length_m: f64,
    /// Length of the first and last stones (m).
    pub end_length_m: f64,
}

impl Course {
    /// The paper's course: Cases I and III level, Case II (`heights`) with its heights.
    pub fn paper(heights: bool) -> Self {
        Self {
            distances_m: PAPER_DISTANCES_M.to_vec(),
            heights_m: if heights {
                PAPER_HEIGHTS_M.to_vec()
            } else {
                Vec::new()
            },
            stone_length_m: STONE_LENGTH_M,
            end_length_m: END_STONE_LENGTH_M,
        }
    }

    /// Centres `c_i` of the foot targets on each stone (m).
    pub fn centres(&self) -> Vec<f64> {
        let mut c = vec![0.0];
        for d in &self.distances_m {
            c.push(c[c.len() - 1] + d);
        }
        c
    }

    /// Front-foot target on stone `i`, `c_i + d/2` (m).
    pub fn front_target(&self, i: usize) -> f64 {
        self.centres()[i] + 0.5 * FOOT_SPACING_M
    }

    /// Rear-foot target on stone `i`, `c_i − d/2` (m).
    pub fn rear_target(&self, i: usize) -> f64 {
        self.centres()[i] - 0.5 * FOOT_SPACING_M
    }

    /// The stones, the first one's top at z = 0.
    pub fn stones(&self) -> Vec<Stone> {
        let c = self.centres();
        let last = c.len() - 1;
        let half = 0.5 * self.stone_length_m;
        c.iter()
            .enumerate()
            .map(|(i, &ci)| {
                let h = if i == 0 {
                    0.0
                } else {
                    self.heights_m.get(i - 1).copied().unwrap_or(0.0)
                };
                let (x, l) = if i == 0 {
                    (ci + half - self.end_length_m, self.end_length_m)
                } else if i == last {
                    (ci - half, self.end_length_m)
                } else {
                    (ci - half, self.stone_length_m)
                };
                Stone::new(x, l, h)
            })
            .collect()
    }

    /// What the controller knows of the stones: their spans.
    pub fn spans(&self) -> Vec<StoneSpan> {
        self.stones().iter().map(Stone::span).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_course_centres_targets_on_its_inner_stones() {
        let c = Course::paper(true);
        let s = c.stones();
        assert_eq!(s.len(), 11);
        // The first stone ends half a stone beyond its targets' centre, the last one starts
        // half a stone before it; both are 1 m long.
        assert_eq!(s[0].x_end_m(), 0.25);
        assert_eq!(s[10].length_m, 1.0);
        let mid = 0.5 * (s[3].x_start_m + s[3].x_end_m());
        assert!((mid - c.centres()[3]).abs() < 1e-12);
        assert_eq!(s[3].top_z_m, PAPER_HEIGHTS_M[2]);
        assert!((c.front_target(0) - c.rear_target(0) - FOOT_SPACING_M).abs() < 1e-15);
        assert_eq!(c.spans()[3], s[3].span());
        assert_eq!(s[3].span().x_end_m(), s[3].x_end_m());
    }
}
