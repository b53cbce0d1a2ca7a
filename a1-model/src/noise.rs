//! Sensor noise of a simulated A1's outputs: what a real robot's joint encoders and IMU add to
//! the state a controller reads. Shared by the planar plant (A1Plant) and the 3D plant
//! (A1Plant3D), which number their output channels each in its own way.
//!
//! The noise is a pure function of `(seed, step, channel)`: a counter-based generator
//! (SplitMix64's finalizer as the hash, Box–Muller for the normal draw) rather than a stream
//! generator, so a plant keeps no generator state. Rolling an FMU back with fmi2SetFMUstate and
//! stepping again reproduces the same noise bit for bit, and the same seed gives the same run
//! on every master. All standard deviations default to 0: no noise, outputs bit-identical to
//! a plant without it.

/// Standard deviations of the additive, white, Gaussian output noise, and its seed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorNoise {
    /// Seed of the noise sequence.
    pub seed: u64,
    /// Joint-encoder angle noise on `q_*` (rad).
    pub joint_angle_std_rad: f64,
    /// Joint-rate noise on `dq_*` (rad/s).
    pub joint_rate_std_rad_s: f64,
    /// Gyroscope noise on each IMU rate axis the plant reports (rad/s).
    pub gyro_std_rad_s: f64,
    /// Accelerometer noise on each IMU specific-force axis (m/s²).
    pub accel_std_m_s2: f64,
}

impl SensorNoise {
    /// Whether any noise is configured.
    pub fn is_on(&self) -> bool {
        [
            self.joint_angle_std_rad,
            self.joint_rate_std_rad_s,
            self.gyro_std_rad_s,
            self.accel_std_m_s2,
        ]
        .iter()
        .any(|&s| s != 0.0)
    }

    /// A standard normal draw for output channel `channel` (below `channels_per_step`) at
    /// plant step `step`: draw number `step · channels_per_step + channel` of the sequence.
    pub fn normal(&self, step: u64, channels_per_step: u64, channel: u64) -> f64 {
        let counter = step.wrapping_mul(channels_per_step).wrapping_add(channel);
        let a = mix(self.seed ^ mix(counter.wrapping_mul(2)));
        let b = mix(self.seed ^ mix(counter.wrapping_mul(2).wrapping_add(1)));
        // Uniforms in (0, 1] and [0, 1) from the top 53 bits.
        let u1 = ((a >> 11) as f64 + 1.0) / (1u64 << 53) as f64;
        let u2 = (b >> 11) as f64 / (1u64 << 53) as f64;
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// SplitMix64's output function: a bijective 64-bit mix with full avalanche.
fn mix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_standard_normal_and_independent_across_channels() {
        let n = SensorNoise {
            seed: 7,
            ..SensorNoise::default()
        };
        let m = 200_000u64;
        let (mut s1, mut s2, mut cross) = (0.0, 0.0, 0.0);
        for k in 0..m {
            let a = n.normal(k, 16, 0);
            let b = n.normal(k, 16, 4);
            s1 += a;
            s2 += a * a;
            cross += a * b;
        }
        let mf = m as f64;
        let mean = s1 / mf;
        let var = s2 / mf - mean * mean;
        // Standard errors: mean 1/sqrt(m) = 0.0022, variance sqrt(2/m) = 0.0032,
        // correlation 1/sqrt(m): 5 sigma bounds.
        assert!(mean.abs() < 0.012, "mean {mean}");
        assert!((var - 1.0).abs() < 0.016, "variance {var}");
        assert!((cross / mf).abs() < 0.012, "correlation {}", cross / mf);
    }

    #[test]
    fn the_same_seed_and_step_give_the_same_draw_and_other_seeds_differ() {
        let n = SensorNoise {
            seed: 1,
            ..SensorNoise::default()
        };
        let m = SensorNoise { seed: 2, ..n };
        assert_eq!(
            n.normal(123, 16, 8).to_bits(),
            n.normal(123, 16, 8).to_bits()
        );
        assert_ne!(n.normal(123, 16, 8), m.normal(123, 16, 8));
        assert_ne!(n.normal(123, 16, 8), n.normal(124, 16, 8));
    }

    #[test]
    fn a_draw_is_fixed_by_seed_step_and_channel() {
        // Pins the sequence: plants' noisy outputs (and sweeps drawing noise) depend on it.
        let n = SensorNoise {
            seed: 1,
            ..SensorNoise::default()
        };
        assert_eq!(n.normal(5, 16, 3).to_bits(), n.normal(0, 16, 83).to_bits());
    }
}
