//! Narrow-phase geometry between robot primitives and the terrain.
//!
//! * spheres (feet, knees, hips, and zero-radius trunk corners) against stone
//!   rectangles and the floor: the closest point of the rectangle gives the
//!   normal, so a sphere over a stone's top corner sees a rounded edge whose
//!   normal turns continuously from the top face to the side face;
//! * stone top corners inside the trunk box (the belly landing on an edge);
//! * trunk box vs stone overlap (separating-axis test) for collision reports.

use nalgebra::Vector2;

use crate::terrain::Terrain;

/// What a contact touches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// The floor.
    Floor,
    /// Stone `i`.
    Stone(u16),
}

/// One penetrating contact between a robot primitive and the terrain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Touched feature.
    pub feature: Feature,
    /// Unit normal pointing out of the terrain, into the robot.
    pub normal: Vector2<f64>,
    /// Penetration depth (m), > 0.
    pub depth_m: f64,
    /// Deepest point of the robot primitive (on its surface), where the force
    /// acts (m).
    pub point: Vector2<f64>,
}

/// Most contacts one sphere can have at once (a stone side, a second stone's
/// side across a narrow gap, the floor).
pub const MAX_SPHERE_CONTACTS: usize = 3;

/// Fixed-capacity contact list.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSet {
    items: [Option<Contact>; MAX_SPHERE_CONTACTS],
}

impl ContactSet {
    /// Empty set.
    pub const EMPTY: ContactSet = ContactSet {
        items: [None; MAX_SPHERE_CONTACTS],
    };

    /// Adds `c`; when full, keeps the deepest contacts (deterministically).
    pub fn push(&mut self, c: Contact) {
        for slot in self.items.iter_mut() {
            if slot.is_none() {
                *slot = Some(c);
                return;
            }
        }
        let mut shallowest = 0;
        for (k, slot) in self.items.iter().enumerate() {
            if let (Some(a), Some(b)) = (slot, self.items[shallowest]) {
                if a.depth_m < b.depth_m {
                    shallowest = k;
                }
            }
        }
        if let Some(s) = self.items[shallowest] {
            if c.depth_m > s.depth_m {
                self.items[shallowest] = Some(c);
            }
        }
    }

    /// Iterates over the contacts.
    pub fn iter(&self) -> impl Iterator<Item = &Contact> {
        self.items.iter().flatten()
    }

    /// Whether there is no contact.
    pub fn is_empty(&self) -> bool {
        self.items.iter().all(Option::is_none)
    }
}

/// Sphere of `radius` at `center` against a stone rectangle
/// `[x0, x1] × [floor, top]` (its bottom face is on the floor and never
/// reached from outside).
fn sphere_rect(
    center: Vector2<f64>,
    radius: f64,
    x0: f64,
    x1: f64,
    floor: f64,
    top: f64,
) -> Option<(Vector2<f64>, f64)> {
    let closest = Vector2::new(center.x.clamp(x0, x1), center.y.clamp(floor, top));
    let d = center - closest;
    let dist2 = d.norm_squared();
    if dist2 > 0.0 {
        if dist2 >= radius * radius {
            return None;
        }
        let dist = dist2.sqrt();
        return Some((d / dist, radius - dist));
    }
    // Centre inside the stone (deep penetration): push out through the nearest
    // of the top and side faces.
    let to_top = top - center.y;
    let to_left = center.x - x0;
    let to_right = x1 - center.x;
    let (n, dist) = if to_top <= to_left && to_top <= to_right {
        (Vector2::new(0.0, 1.0), to_top)
    } else if to_left <= to_right {
        (Vector2::new(-1.0, 0.0), to_left)
    } else {
        (Vector2::new(1.0, 0.0), to_right)
    };
    Some((n, radius + dist))
}

/// All contacts of a sphere with the terrain.
pub fn sphere_contacts(terrain: &Terrain, center: Vector2<f64>, radius: f64) -> ContactSet {
    let mut set = ContactSet::EMPTY;
    // Fast path for the common case of a body above every stone top (the
    // floor is below all tops).
    if center.y - radius >= terrain.highest_top_z_m() {
        return set;
    }
    let floor = terrain.floor_z_m();
    let stones = terrain.stones();
    for i in terrain.stones_in(center.x - radius, center.x + radius) {
        let s = &stones[i];
        if let Some((n, depth)) =
            sphere_rect(center, radius, s.x_start_m, s.x_end_m(), floor, s.top_z_m)
        {
            set.push(Contact {
                // MAX_STONES fits in u16 (asserted at compile time in `terrain`).
                feature: Feature::Stone(i as u16),
                normal: n,
                depth_m: depth,
                point: center - radius * n,
            });
        }
    }
    let floor_depth = floor - (center.y - radius);
    if floor_depth > 0.0 {
        let n = Vector2::new(0.0, 1.0);
        set.push(Contact {
            feature: Feature::Floor,
            normal: n,
            depth_m: floor_depth,
            point: center - radius * n,
        });
    }
    set
}

/// Oriented box in the plane: centre, body x-axis `(c, −s)` and z-axis
/// `(s, c)` for pitch θ (`c = cos θ`, `s = sin θ`), half extents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientedBox {
    /// Centre (m).
    pub center: Vector2<f64>,
    /// Unit body x-axis in the world.
    pub axis_x: Vector2<f64>,
    /// Unit body z-axis in the world.
    pub axis_z: Vector2<f64>,
    /// Half length and half height (m).
    pub half: Vector2<f64>,
}

impl OrientedBox {
    /// Box centred at `center`, pitched by `(cos θ, sin θ)`.
    pub fn new(center: Vector2<f64>, cos_sin: (f64, f64), half: Vector2<f64>) -> Self {
        let (c, s) = cos_sin;
        Self {
            center,
            axis_x: Vector2::new(c, -s),
            axis_z: Vector2::new(s, c),
            half,
        }
    }

    /// The four corners, in the order (+x+z, +x−z, −x+z, −x−z) of the body frame.
    pub fn corners(&self) -> [Vector2<f64>; 4] {
        let ex = self.axis_x * self.half.x;
        let ez = self.axis_z * self.half.y;
        [
            self.center + ex + ez,
            self.center + ex - ez,
            self.center - ex + ez,
            self.center - ex - ez,
        ]
    }

    /// If `p` is strictly inside, the shortest way out: `(outward unit
    /// normal of the nearest face, depth)`.
    pub fn penetration_of_point(&self, p: Vector2<f64>) -> Option<(Vector2<f64>, f64)> {
        let d = p - self.center;
        let u = d.dot(&self.axis_x);
        let w = d.dot(&self.axis_z);
        let gx = self.half.x - u.abs();
        let gz = self.half.y - w.abs();
        if gx <= 0.0 || gz <= 0.0 {
            return None;
        }
        if gz <= gx {
            Some((self.axis_z * w.signum(), gz))
        } else {
            Some((self.axis_x * u.signum(), gx))
        }
    }

    /// Separating-axis overlap test with the axis-aligned rectangle
    /// `[x0, x1] × [z0, z1]`.
    pub fn overlaps_rect(&self, x0: f64, x1: f64, z0: f64, z1: f64) -> bool {
        let rc = Vector2::new(0.5 * (x0 + x1), 0.5 * (z0 + z1));
        let rh = Vector2::new(0.5 * (x1 - x0), 0.5 * (z1 - z0));
        let d = rc - self.center;
        let ex = self.axis_x * self.half.x;
        let ez = self.axis_z * self.half.y;
        // World axes: box projection radius is |ex·a| + |ez·a|.
        let box_rx = ex.x.abs() + ez.x.abs();
        let box_rz = ex.y.abs() + ez.y.abs();
        if d.x.abs() >= box_rx + rh.x || d.y.abs() >= box_rz + rh.y {
            return false;
        }
        // Box axes: rectangle projection radius is rh.x |a.x| + rh.y |a.z|.
        for (axis, h) in [(self.axis_x, self.half.x), (self.axis_z, self.half.y)] {
            let rect_r = rh.x * axis.x.abs() + rh.y * axis.y.abs();
            if d.dot(&axis).abs() >= h + rect_r {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::Stone;

    fn terrain() -> Terrain {
        Terrain::new(&[Stone::new(0.0, 1.0, 0.0), Stone::new(1.5, 0.5, 0.1)]).expect("valid")
    }

    #[test]
    fn sphere_on_top_face() {
        let c = sphere_contacts(&terrain(), Vector2::new(0.5, 0.019), 0.02);
        let v: Vec<_> = c.iter().collect();
        assert_eq!(v.len(), 1);
        assert_eq!(v[0].feature, Feature::Stone(0));
        assert_eq!(v[0].normal, Vector2::new(0.0, 1.0));
        assert!((v[0].depth_m - 0.001).abs() < 1e-15);
        assert!((v[0].point.y - (-0.001)).abs() < 1e-15);
    }

    #[test]
    fn sphere_on_rounded_edge_has_tilted_normal() {
        // Centre beyond the front edge at x = 1.0, slightly above the top.
        let c = sphere_contacts(&terrain(), Vector2::new(1.01, 0.01), 0.02);
        let k = c.iter().next().copied().expect("touches the corner");
        let d = (0.01f64 * 0.01 + 0.01 * 0.01).sqrt();
        assert!((k.depth_m - (0.02 - d)).abs() < 1e-15);
        assert!(k.normal.x > 0.0 && k.normal.y > 0.0);
        assert!((k.normal.x - k.normal.y).abs() < 1e-15, "45° at the corner");
    }

    #[test]
    fn sphere_against_side_face_and_floor() {
        // Left face of stone 1 at x = 1.5, below its top.
        let c = sphere_contacts(&terrain(), Vector2::new(1.49, 0.0), 0.02);
        let k = c.iter().next().copied().expect("touches the side");
        assert_eq!(k.feature, Feature::Stone(1));
        assert_eq!(k.normal, Vector2::new(-1.0, 0.0));
        // In the gap, at the floor.
        let c = sphere_contacts(&terrain(), Vector2::new(1.2, -0.99), 0.02);
        let k = c.iter().next().copied().expect("touches the floor");
        assert_eq!(k.feature, Feature::Floor);
        assert!((k.depth_m - 0.01).abs() < 1e-12);
        // Deep inside a stone: out through the nearest face.
        let c = sphere_contacts(&terrain(), Vector2::new(0.99, -0.5), 0.02);
        let k = c.iter().next().copied().expect("inside");
        assert_eq!(k.normal, Vector2::new(1.0, 0.0));
        assert!((k.depth_m - 0.03).abs() < 1e-12);
    }

    #[test]
    fn box_tests() {
        let b = OrientedBox::new(
            Vector2::new(0.0, 0.1),
            (1.0, 0.0),
            Vector2::new(0.18, 0.057),
        );
        assert!(b.overlaps_rect(-1.0, 1.0, -1.0, 0.05));
        assert!(!b.overlaps_rect(-1.0, 1.0, -1.0, 0.04));
        // Pitched 45°: the lowest corner dips to 0.1 − (0.18 + 0.057)/√2.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let b = OrientedBox::new(Vector2::new(0.0, 0.1), (h, h), Vector2::new(0.18, 0.057));
        let low = 0.1 - (0.18 + 0.057) * h;
        assert!(b.overlaps_rect(-1.0, 1.0, -1.0, low + 1e-6));
        assert!(!b.overlaps_rect(-1.0, 1.0, -1.0, low - 1e-6));
        let lowest = b
            .corners()
            .iter()
            .map(|c| c.y)
            .fold(f64::INFINITY, f64::min);
        assert!((lowest - low).abs() < 1e-15);
        // Point inside near the bottom face.
        let flat = OrientedBox::new(
            Vector2::new(0.0, 0.1),
            (1.0, 0.0),
            Vector2::new(0.18, 0.057),
        );
        let (n, d) = flat
            .penetration_of_point(Vector2::new(0.1, 0.05))
            .expect("inside");
        assert_eq!(n, Vector2::new(0.0, -1.0));
        assert!((d - 0.007).abs() < 1e-12);
        assert!(flat.penetration_of_point(Vector2::new(0.3, 0.1)).is_none());
    }
}
