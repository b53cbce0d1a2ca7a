//! Drawing one course: its own ChaCha8 stream, `(seed, course index)`, so any course can be
//! drawn alone, shards are disjoint slices of the same courses and a sharded sweep equals
//! an unsharded one.
//!
//! The stream is `ChaCha8Rng::seed_from_u64(seed)` with `set_stream(index)` (ChaCha's 64-bit
//! nonce: 2^64 independent streams per seed). Uniforms take the top 53 bits of a `u64`;
//! normals are Box–Muller from two uniforms. These transforms are ours, written out here,
//! rather than `rand`'s distributions, whose values may change between `rand` versions: a
//! spec and a seed give the same courses for as long as ChaCha8 is ChaCha8.
//!
//! Order of draws within a course: every gap, then every height, then payload mass, x, z,
//! friction, latency, then the noise levels, each skipped when not in the spec (a `value`
//! draws nothing).

use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::spec::{Distribution, SweepSpec};

/// One drawn course's parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct CourseDraw {
    /// Its index in the sweep, 0-based.
    pub index: usize,
    /// Stone-to-stone distance of each jump (m).
    pub gaps_m: Vec<f64>,
    /// Landing stones' tops (m); empty when level.
    pub heights_m: Vec<f64>,
    /// Payload (kg, and m in the trunk frame), when drawn.
    pub payload: Option<[f64; 3]>,
    /// Friction coefficient, when drawn.
    pub friction_mu: Option<f64>,
    /// Actuation latency (s), rounded to whole milliseconds; `None` or 0 for none.
    pub latency_s: Option<f64>,
    /// Noise levels: (plant parameter, value).
    pub noise: Vec<(&'static str, f64)>,
    /// The plant's `noise_seed` for this course (drawn last, only when there is noise, so
    /// the other draws do not depend on it).
    pub noise_seed: i32,
}

/// The plant's period (s): a latency is rounded to it, since the master would round a
/// latency up to the destination's next tick anyway, and whole milliseconds keep the time
/// base small.
pub const LATENCY_GRID_S: f64 = 0.001;

struct Stream(ChaCha8Rng);

impl Stream {
    /// Uniform on [0, 1): the top 53 bits.
    fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    fn draw(&mut self, d: Distribution) -> f64 {
        match d {
            Distribution::Value(x) => x,
            Distribution::Uniform { low, high } => low + (high - low) * self.unit(),
            Distribution::Normal { mean, std } => {
                // Box–Muller; 1 - u keeps the logarithm finite.
                let u1 = 1.0 - self.unit();
                let u2 = self.unit();
                mean + std * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
            }
        }
    }
}

/// Course `index` of `spec`.
pub fn draw(spec: &SweepSpec, index: usize) -> CourseDraw {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    rng.set_stream(index as u64);
    let mut s = Stream(rng);
    let d = &spec.draws;
    let many = |dist: Option<Distribution>, s: &mut Stream| match dist {
        Some(dist) => (0..spec.jumps).map(|_| s.draw(dist)).collect(),
        None => Vec::new(),
    };
    let gaps_m = many(d.gap_m, &mut s);
    let heights_m = many(d.height_m, &mut s);
    let mut one = |dist: Option<Distribution>| dist.map(|dist| s.draw(dist));
    let mass = one(d.payload_mass_kg);
    let x = one(d.payload_x_m);
    let z = one(d.payload_z_m);
    let payload = (mass.is_some() || x.is_some() || z.is_some())
        .then(|| [mass.unwrap_or(0.0), x.unwrap_or(0.0), z.unwrap_or(0.0)]);
    let friction_mu = one(d.friction_mu);
    let latency_s =
        one(d.latency_s).map(|l| (l / LATENCY_GRID_S).round().max(0.0) * LATENCY_GRID_S);
    let noise = d
        .noise
        .iter()
        .map(|n| (n.parameter, one(Some(n.distribution)).unwrap_or(0.0)))
        .collect::<Vec<_>>();
    // 31 bits: any non-negative FMI Integer.
    let noise_seed = if noise.is_empty() {
        0
    } else {
        (s.0.next_u32() >> 1) as i32
    };
    CourseDraw {
        index,
        gaps_m,
        heights_m,
        payload,
        friction_mu,
        latency_s,
        noise,
        noise_seed,
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    fn spec(draw: &str) -> SweepSpec {
        SweepSpec::parse(
            Path::new("/x/s.toml"),
            format!(
                "system = \"s\"\nstop_time = 1\ncourses = 9\nseed = 7\njumps = 3\n[draw]\n{draw}"
            ),
        )
        .unwrap()
    }

    #[test]
    fn a_course_depends_only_on_seed_and_index() {
        let s = spec("gap_m = { uniform = [0.6, 0.9] }\nheight_m = { normal = [0.0, 0.02] }\n");
        let a: Vec<_> = (0..9).map(|i| draw(&s, i)).collect();
        // Any order, any subset: the same courses.
        for i in (0..9).rev() {
            assert_eq!(draw(&s, i), a[i]);
        }
        assert_ne!(a[0].gaps_m, a[1].gaps_m);
        for c in &a {
            assert!(c.gaps_m.iter().all(|g| (0.6..0.9).contains(g)), "{c:?}");
            assert_eq!(c.heights_m.len(), 3);
        }
        let mut other = s.clone();
        other.seed = 8;
        assert_ne!(draw(&other, 0), a[0]);
    }

    #[test]
    fn latency_is_rounded_to_whole_milliseconds() {
        let s = spec("gap_m = { value = 0.7 }\nlatency_s = { uniform = [0.0, 0.003] }\n");
        for i in 0..9 {
            let l = draw(&s, i).latency_s.unwrap();
            let ms = l / LATENCY_GRID_S;
            assert!(
                (ms - ms.round()).abs() < 1e-9 && (0.0..=3.0).contains(&ms),
                "{l}"
            );
        }
        assert_eq!(draw(&s, 0).gaps_m, vec![0.7; 3]);
    }
}
