//! A stepping-stone course: from the stone-to-stone distances and heights a user writes to
//! the stones' geometry and the FMU parameters that carry it.
//!
//! Geometry (x forward, metres): the feet's targets on stone `i` are centred on the stone,
//! at `c_i ± foot_spacing / 2`, with `c_0 = 0` (where the plant stands the robot by default)
//! and `c_{i+1} = c_i + distances[i]`: a distance is the jump from one stone's foot targets
//! to the next's. Middle stones are `stone_length` long and centred on `c_i`. The first stone
//! keeps its front edge at `c_0 + stone_length / 2` and extends backwards to
//! `first_stone_length`; the last keeps its back edge at `c_N - stone_length / 2` and
//! extends forwards to `last_stone_length`, so the robot has room to stand at both ends.
//! Heights are of the stone tops relative to the first stone (which is at 0).
//!
//! Blocks are boxes put on a stone (the paper's experiment, Fig. 10: a 5 cm box under the
//! front feet at the start). Like the heights they are the plant's alone: the controller's
//! map keeps the stone whole. The plant's terrain is a list of disjoint stones, so a block
//! splits its stone into pieces (before it, the block, after it; [`Course::plant_stones`]),
//! with the course stone each piece belongs to, which maps the plant's stone index (its
//! `stone_*` outputs) back to the course's.

/// One stone, the type the plant's terrain and the controller's map share: its back edge
/// `x_start_m`, `length_m`, and `top_z_m`, here relative to the first stone's top.
pub use a1_model::terrain::Stone;

/// A box on a stone, the plant's only (m): it starts at `x`, and its top is `height` above
/// the top of the stone it stands on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Block {
    /// Back edge, world x (m).
    pub x: f64,
    /// Length along x (m).
    pub length: f64,
    /// Top above the top of its stone (m).
    pub height: f64,
}

/// A course as written in a scenario (metres).
#[derive(Clone, Debug, PartialEq)]
pub struct Course {
    /// Stone-to-stone distances, one per jump.
    pub distances: Vec<f64>,
    /// Heights of stones 1..=N relative to stone 0; empty means all level.
    pub heights: Vec<f64>,
    /// Length of the middle stones (m).
    pub stone_length: f64,
    /// Length of the first stone, extending backwards (m): room to stand.
    pub first_stone_length: f64,
    /// Length of the last stone, extending forwards (m): room to stand.
    pub last_stone_length: f64,
    /// Distance between the front and rear feet's targets on a stone.
    pub foot_spacing: f64,
    /// Boxes on stones, in x order (plant only).
    pub blocks: Vec<Block>,
}

/// Default stone length (m), from the course description.
pub const STONE_LENGTH: f64 = a1_model::terrain::STONE_LENGTH_M;
/// Default length of the first and last stones (m).
pub const END_STONE_LENGTH: f64 = a1_model::terrain::END_STONE_LENGTH_M;
/// Front-to-rear foot distance in the standing pose: the A1's hip spacing (2 × 0.183 m),
/// the feet standing under the hips.
pub const FOOT_SPACING: f64 = a1_model::terrain::FOOT_SPACING_M;
/// Shortest plant stone a block leaves beside it (m); shorter slivers are dropped.
const MIN_PIECE: f64 = 1e-6;

impl Course {
    /// The number of jumps (= landing stones).
    pub fn jumps(&self) -> usize {
        self.distances.len()
    }

    /// Checks what the geometry needs; the message names the field.
    pub fn check(&self) -> Result<(), String> {
        if self.distances.is_empty() {
            return Err("distances: a course needs at least one jump".into());
        }
        if !self.heights.is_empty() && self.heights.len() != self.distances.len() {
            return Err(format!(
                "heights: {} values for {} jumps; give one height per landing stone",
                self.heights.len(),
                self.distances.len()
            ));
        }
        for (name, v) in [
            ("stone_length", self.stone_length),
            ("first_stone_length", self.first_stone_length),
            ("last_stone_length", self.last_stone_length),
            ("foot_spacing", self.foot_spacing),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name}: must be a positive length, got {v}"));
            }
        }
        if self.foot_spacing > self.stone_length {
            return Err(format!(
                "foot_spacing: {} m does not fit on a {} m stone",
                self.foot_spacing, self.stone_length
            ));
        }
        for (i, d) in self.distances.iter().enumerate() {
            if !(d.is_finite() && *d > self.stone_length) {
                return Err(format!(
                    "distances[{i}]: {d} m must exceed the stone length {} m, or the stones \
                     would overlap",
                    self.stone_length
                ));
            }
        }
        if let Some((i, h)) = self
            .heights
            .iter()
            .enumerate()
            .find(|(_, h)| !h.is_finite())
        {
            return Err(format!("heights[{i}]: {h} is not a height"));
        }
        self.check_blocks()
    }

    fn check_blocks(&self) -> Result<(), String> {
        let stones = self.stones();
        let mut previous_end = f64::NEG_INFINITY;
        for (i, b) in self.blocks.iter().enumerate() {
            for (name, v) in [("x", b.x), ("length", b.length), ("height", b.height)] {
                if !v.is_finite() {
                    return Err(format!("blocks[{i}].{name}: {v} is not a length"));
                }
            }
            if b.length <= 0.0 || b.height <= 0.0 {
                return Err(format!(
                    "blocks[{i}]: length and height must be positive, got {} m and {} m",
                    b.length, b.height
                ));
            }
            if b.x < previous_end {
                return Err(format!(
                    "blocks[{i}].x: {} m overlaps or precedes the block before it (ending at {} \
                     m); give blocks in x order",
                    b.x, previous_end
                ));
            }
            previous_end = b.x + b.length;
            if !stones
                .iter()
                .any(|s| b.x >= s.x_start_m && b.x + b.length <= s.x_end_m())
            {
                return Err(format!(
                    "blocks[{i}]: [{}, {}] m does not lie on a single stone",
                    b.x,
                    b.x + b.length
                ));
            }
        }
        // How many stones the FMUs hold is theirs to say: a course beyond the bound FMU's
        // `stone[*]` arrays fails where its parameters are applied, naming the variable.
        Ok(())
    }

    /// The plant's terrain: the stones, each split around the blocks on it, and for each
    /// piece the index of the course stone it belongs to.
    pub fn plant_stones(&self) -> (Vec<Stone>, Vec<usize>) {
        let mut pieces = Vec::new();
        let mut owner = Vec::new();
        for (i, s) in self.stones().into_iter().enumerate() {
            let end = s.x_end_m();
            let mut x = s.x_start_m;
            let mut push = |x0: f64, x1: f64, height: f64| {
                // A sliver left by rounding (a block flush with a stone's edge) is no
                // terrain.
                if x1 - x0 > MIN_PIECE {
                    // Pieces touch: x0 + length must not pass x1 by an ulp, or the plant
                    // would see an overlap.
                    let mut length = x1 - x0;
                    while x0 + length > x1 {
                        length = f64::from_bits(length.to_bits() - 1);
                    }
                    pieces.push(Stone::new(x0, length, height));
                    owner.push(i);
                }
            };
            for b in self
                .blocks
                .iter()
                .filter(|b| b.x >= s.x_start_m && b.x + b.length <= end)
            {
                push(x, b.x, s.top_z_m);
                push(b.x, b.x + b.length, s.top_z_m + b.height);
                x = b.x + b.length;
            }
            push(x, end, s.top_z_m);
        }
        (pieces, owner)
    }

    /// Centre of the foot targets on each stone, `c_0 ..= c_N`.
    pub fn target_centres(&self) -> Vec<f64> {
        let mut c = Vec::with_capacity(self.distances.len() + 1);
        let mut x = 0.0;
        c.push(x);
        for d in &self.distances {
            x += d;
            c.push(x);
        }
        c
    }

    /// Where the front feet should land on stone `i`.
    pub fn front_target(&self, i: usize) -> Option<f64> {
        self.target_centres()
            .get(i)
            .map(|c| c + self.foot_spacing / 2.0)
    }

    /// The stones as the controller knows them (blocks not split out), `0 ..= N`.
    pub fn stones(&self) -> Vec<Stone> {
        let centres = self.target_centres();
        let last = centres.len() - 1;
        let half = self.stone_length / 2.0;
        centres
            .iter()
            .enumerate()
            .map(|(i, &c)| {
                let height = if i == 0 {
                    0.0
                } else {
                    self.heights.get(i - 1).copied().unwrap_or(0.0)
                };
                let (x, length) = if i == 0 {
                    (c + half - self.first_stone_length, self.first_stone_length)
                } else if i == last {
                    (c - half, self.last_stone_length)
                } else {
                    (c - half, self.stone_length)
                };
                Stone::new(x, length, height)
            })
            .collect()
    }
}

/// The plant's stone parameters for these stones (issue 3's A1Plant interface):
/// `stone_count` (Integer) and `stone[i].x`, `stone[i].length`, `stone[i].height` (Real).
/// This is the one place that knows those names.
pub fn plant_stone_parameters(stones: &[Stone]) -> Vec<(String, fmi_master::Literal)> {
    use fmi_master::Literal;
    let mut p = vec![("stone_count".to_string(), Literal::Int(stones.len() as i64))];
    for (i, s) in stones.iter().enumerate() {
        p.push((format!("stone[{i}].x"), Literal::Float(s.x_start_m)));
        p.push((format!("stone[{i}].length"), Literal::Float(s.length_m)));
        p.push((format!("stone[{i}].height"), Literal::Float(s.top_z_m)));
    }
    p
}

/// The stone map as the controller knows it (issue 6: x positions and lengths, not the
/// heights): `stone_count`, `stone[i].x`, `stone[i].length`, and `landing_zone` = the
/// course's `stone_length`: the controller centres its foot targets on the first
/// `landing_zone` of a stone, which puts them where the course does (centred on a middle
/// stone, `stone_length / 2` from the last stone's back edge) for any stone length.
pub fn known_stone_parameters(
    stones: &[Stone],
    stone_length: f64,
) -> Vec<(String, fmi_master::Literal)> {
    use fmi_master::Literal;
    let mut p = vec![
        ("stone_count".to_string(), Literal::Int(stones.len() as i64)),
        ("landing_zone".to_string(), Literal::Float(stone_length)),
    ];
    for (i, s) in stones.iter().enumerate() {
        p.push((format!("stone[{i}].x"), Literal::Float(s.x_start_m)));
        p.push((format!("stone[{i}].length"), Literal::Float(s.length_m)));
    }
    p
}

/// The payload parameters of the plant: `payload_mass` (kg) and its position on the trunk,
/// `payload_x`, `payload_z` (m, trunk frame).
pub fn payload_parameters(mass: f64, x: f64, z: f64) -> Vec<(String, fmi_master::Literal)> {
    use fmi_master::Literal;
    vec![
        ("payload_mass".to_string(), Literal::Float(mass)),
        ("payload_x".to_string(), Literal::Float(x)),
        ("payload_z".to_string(), Literal::Float(z)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Course {
        Course {
            distances: [67, 78, 71, 79, 63, 77, 70, 86, 67, 80]
                .iter()
                .map(|cm| f64::from(*cm) / 100.0)
                .collect(),
            heights: vec![],
            stone_length: STONE_LENGTH,
            first_stone_length: END_STONE_LENGTH,
            last_stone_length: END_STONE_LENGTH,
            foot_spacing: FOOT_SPACING,
            blocks: vec![],
        }
    }

    #[test]
    fn a_block_splits_its_stone_for_the_plant_only() {
        let mut c = paper();
        // The paper's experiment: a 5 cm box under the front feet on the first stone, which
        // ends at 0.25 m.
        c.blocks = vec![Block {
            x: 0.1,
            length: 0.15,
            height: 0.05,
        }];
        c.check().unwrap();
        let (pieces, owner) = c.plant_stones();
        assert_eq!(pieces.len(), 12);
        assert_eq!(&owner[..3], &[0, 0, 1]);
        assert_eq!(owner[11], 10);
        assert!((pieces[0].x_start_m - -0.75).abs() < 1e-15);
        assert!(pieces[0].x_end_m() <= 0.1);
        assert_eq!((pieces[1].x_start_m, pieces[1].top_z_m), (0.1, 0.05));
        assert!(pieces[1].x_end_m() <= 0.25);
        assert_eq!(pieces[2], c.stones()[1]);
        // The controller's map is unchanged.
        assert_eq!(c.stones(), paper().stones());
        // A block in the middle of a stone makes three pieces.
        c.blocks[0].x = 0.0;
        c.blocks[0].length = 0.1;
        assert_eq!(c.plant_stones().0.len(), 13);
        assert_eq!(c.plant_stones().0[2].top_z_m, 0.0);
    }

    #[test]
    fn bad_blocks_are_refused_naming_the_field() {
        let block = |x: f64, length: f64, height: f64| Block { x, length, height };
        let mut c = paper();
        c.blocks = vec![block(0.2, 0.2, 0.05)];
        assert!(c.check().unwrap_err().contains("single stone"));
        c.blocks = vec![block(0.0, 0.1, -0.05)];
        assert!(c.check().unwrap_err().starts_with("blocks[0]"));
        c.blocks = vec![block(0.0, 0.1, 0.05), block(0.05, 0.1, 0.05)];
        assert!(c.check().unwrap_err().starts_with("blocks[1].x"));
        c.blocks = vec![block(f64::NAN, 0.1, 0.05)];
        assert!(c.check().unwrap_err().starts_with("blocks[0].x"));
    }

    #[test]
    fn stones_follow_the_distances_with_targets_centred() {
        let c = paper();
        c.check().unwrap();
        let stones = c.stones();
        assert_eq!(stones.len(), 11);
        let centres = c.target_centres();
        assert!((centres[10] - 7.38).abs() < 1e-12);
        // Middle stones are centred on their targets.
        for i in 1..10 {
            let s = stones[i];
            assert!((s.x_start_m + s.length_m / 2.0 - centres[i]).abs() < 1e-12);
            assert_eq!(s.length_m, 0.5);
        }
        // The end stones are longer, outwards.
        assert!((stones[0].x_start_m - (0.25 - 1.0)).abs() < 1e-12);
        assert_eq!(stones[0].length_m, 1.0);
        assert!((stones[10].x_start_m - (7.38 - 0.25)).abs() < 1e-12);
        assert_eq!(stones[10].length_m, 1.0);
        // Gaps are distance - stone length, never overlaps.
        for i in 0..10 {
            let gap = stones[i + 1].x_start_m - stones[i].x_end_m();
            assert!((gap - (c.distances[i] - 0.5)).abs() < 1e-12);
        }
    }

    #[test]
    fn heights_are_relative_to_the_first_stone() {
        let mut c = paper();
        c.heights = [-4, 0, 5, 3, 0, -6, 4, 0, -5, 0]
            .iter()
            .map(|cm| f64::from(*cm) / 100.0)
            .collect();
        c.check().unwrap();
        let s = c.stones();
        assert_eq!(s[0].top_z_m, 0.0);
        assert_eq!(s[1].top_z_m, -0.04);
        assert_eq!(s[3].top_z_m, 0.05);
    }

    #[test]
    fn the_parameter_mapping_names_every_stone() {
        let s = paper().stones();
        let p = plant_stone_parameters(&s);
        assert_eq!(p.len(), 1 + 3 * 11);
        assert_eq!(p[0], ("stone_count".into(), fmi_master::Literal::Int(11)));
        assert_eq!(p[1].0, "stone[0].x");
        assert_eq!(p[33].0, "stone[10].height");
        let k = known_stone_parameters(&s, STONE_LENGTH);
        assert!(k.iter().all(|(n, _)| !n.contains("height")));
        assert!(k.contains(&("landing_zone".into(), fmi_master::Literal::Float(0.5))));
    }

    #[test]
    fn bad_courses_are_refused_naming_the_field() {
        let mut c = paper();
        c.heights = vec![0.0; 3];
        assert!(c.check().unwrap_err().starts_with("heights"));
        let mut c = paper();
        c.distances[2] = 0.4;
        assert!(c.check().unwrap_err().starts_with("distances[2]"));
    }
}
