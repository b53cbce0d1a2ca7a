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
//!
//! A `[draw.parameters]` entry draws from a stream of its own: ChaCha8 keyed by the seed and
//! the entry's name (`ChaCha8Rng::from_seed`: the seed's 8 little-endian bytes, the FNV-1a
//! hash of the name, `a1-param`, zeros), `set_stream(index)` again. So an entry changes no
//! other draw: a spec's courses with parameter draws added (a 3D sweep) are its courses
//! without them, the same gaps, heights and payloads, and each entry's values do not depend
//! on which other entries there are.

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
    /// `[draw.parameters]`: (component, variable, value), in the spec's name order.
    pub parameters: Vec<(String, String, f64)>,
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

/// FNV-1a, 64 bits: a name's part of its stream's key, fixed here (not `Hash`, whose
/// values Rust does not promise to keep).
fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The stream of parameter `name` for course `index` (see the module docs).
fn parameter_stream(seed: u64, name: &str, index: usize) -> Stream {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&fnv1a_64(name.as_bytes()).to_le_bytes());
    key[16..24].copy_from_slice(b"a1-param");
    let mut rng = ChaCha8Rng::from_seed(key);
    rng.set_stream(index as u64);
    Stream(rng)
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
    let parameters = d
        .parameters
        .iter()
        .map(|p| {
            let v = parameter_stream(spec.seed, &p.name(), index).draw(p.distribution);
            (p.component.clone(), p.variable.clone(), v)
        })
        .collect();
    CourseDraw {
        index,
        gaps_m,
        heights_m,
        payload,
        friction_mu,
        latency_s,
        noise,
        noise_seed,
        parameters,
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

    /// The first course of seed 7 as drawn before parameter draws existed, with and without
    /// one: they must not have moved any planar draw.
    #[test]
    fn planar_draws_are_as_they_were() {
        let planar = "gap_m = { uniform = [0.6, 0.9] }\nheight_m = { uniform = [-0.06, 0.06] }\n\
                      payload_mass_kg = { uniform = [0.0, 2.0] }\n";
        let a = draw(&spec(planar), 0);
        let with = spec(&format!(
            "{planar}[draw.parameters]\n\"Plant.joint_damping\" = {{ uniform = [0.0, 0.5] }}\n"
        ));
        let b = draw(&with, 0);
        assert_eq!(
            (&a.gaps_m, &a.heights_m, a.payload),
            (&b.gaps_m, &b.heights_m, b.payload)
        );
        assert!(a.parameters.is_empty());
        assert_eq!(b.parameters.len(), 1);
        // As the draws before [draw.parameters] gave them (printed by that code).
        assert_eq!(
            a.gaps_m,
            [0.6473388291061858, 0.6503968088316304, 0.811282838410937]
        );
        assert_eq!(
            a.heights_m,
            [
                0.027208955605591806,
                0.012151081834114105,
                -0.016876275730944898
            ]
        );
        assert_eq!(a.payload, Some([0.1661190536068895, 0.0, 0.0]));
    }

    #[test]
    fn parameter_draws_have_streams_of_their_own() {
        let one = spec(
            "gap_m = { value = 0.7 }\n[draw.parameters]\n\
             \"Plant.joint_damping\" = { uniform = [0.0, 0.5] }\n",
        );
        let two = spec(
            "gap_m = { value = 0.7 }\n[draw.parameters]\n\
             \"Plant.joint_damping\" = { uniform = [0.0, 0.5] }\n\
             \"Plant.init_yaw\" = { uniform = [-0.05, 0.05] }\n",
        );
        let damping = |s: &SweepSpec, i: usize| {
            draw(s, i)
                .parameters
                .into_iter()
                .find(|p| p.1 == "joint_damping")
                .map(|p| p.2)
                .unwrap()
        };
        let values: Vec<f64> = (0..9).map(|i| damping(&one, i)).collect();
        // Another entry beside it changes none of its values.
        assert_eq!(values, (0..9).map(|i| damping(&two, i)).collect::<Vec<_>>());
        assert!(values.iter().all(|v| (0.0..0.5).contains(v)), "{values:?}");
        assert!(values.windows(2).all(|w| w[0] != w[1]), "{values:?}");
        let c = draw(&two, 3);
        assert_eq!(c.parameters[0].1, "init_yaw");
        assert!(c.parameters[0].2.abs() <= 0.05);
        // Two names, two streams: not the same values scaled.
        let yaw: Vec<f64> = (0..9).map(|i| draw(&two, i).parameters[0].2).collect();
        let scaled: Vec<f64> = values.iter().map(|v| v / 0.5 * 0.1 - 0.05).collect();
        assert_ne!(yaw, scaled);
        assert_eq!(fnv1a_64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a_64(b"a"), 0xaf63_dc4c_8601_ec8c);
    }
}
