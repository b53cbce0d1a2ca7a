//! Sensor noise of the FMU's outputs: what a real robot's joint encoders and IMU add to the
//! state a controller reads.
//!
//! The same definition as the planar A1Plant's (`fmu-plant/src/noise.rs`, re-implemented here
//! because this crate cannot depend on that cdylib): a pure function of
//! `(seed, MuJoCo step, channel)`, SplitMix64's finalizer as a counter-based hash and
//! Box–Muller for the normal draw, so the plant keeps no generator state, a rollback with
//! fmi2SetFMUstate reproduces the noise bit for bit, and all standard deviations default to
//! 0 (outputs bit-identical to no noise). The channel numbering is this FMU's own (it has
//! more channels); the step is MuJoCo's step count.

/// Standard deviations of the additive, white, Gaussian output noise, and its seed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorNoise {
    /// Seed of the noise sequence.
    pub seed: u64,
    /// Joint-encoder angle noise on `q_*` (rad).
    pub joint_angle_std_rad: f64,
    /// Joint-rate noise on `dq_*` (rad/s).
    pub joint_rate_std_rad_s: f64,
    /// Gyroscope noise on each IMU rate axis (rad/s).
    pub gyro_std_rad_s: f64,
    /// Accelerometer noise on each IMU specific-force axis (m/s²).
    pub accel_std_m_s2: f64,
}

/// The output channels that carry noise, each with its own draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    /// Planar joint angle `k` of `[front hip, front knee, rear hip, rear knee]`.
    PlanarAngle(u8),
    /// Planar joint rate `k`.
    PlanarRate(u8),
    /// Gyro axis `a` (trunk x, y, z).
    Gyro(u8),
    /// Accelerometer axis `a` (trunk x, y, z).
    Accel(u8),
    /// Angle of motor `m` (SDK order).
    MotorAngle(u8),
    /// Rate of motor `m`.
    MotorRate(u8),
}

impl Channel {
    fn index(self) -> u64 {
        match self {
            Channel::PlanarAngle(k) => u64::from(k),
            Channel::PlanarRate(k) => 4 + u64::from(k),
            Channel::Gyro(a) => 8 + u64::from(a),
            Channel::Accel(a) => 11 + u64::from(a),
            Channel::MotorAngle(m) => 16 + u64::from(m),
            Channel::MotorRate(m) => 28 + u64::from(m),
        }
    }
}

/// Channels per step (the stride of the counter).
const CHANNELS: u64 = 64;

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

    /// A standard normal draw for `channel` at step `step`.
    pub fn normal(&self, step: u64, channel: Channel) -> f64 {
        let counter = step.wrapping_mul(CHANNELS).wrapping_add(channel.index());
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
            let a = n.normal(k, Channel::MotorAngle(3));
            let b = n.normal(k, Channel::MotorRate(3));
            s1 += a;
            s2 += a * a;
            cross += a * b;
        }
        let mf = m as f64;
        let mean = s1 / mf;
        let var = s2 / mf - mean * mean;
        // 5-sigma bounds: mean 1/sqrt(m), variance sqrt(2/m), correlation 1/sqrt(m).
        assert!(mean.abs() < 0.012, "mean {mean}");
        assert!((var - 1.0).abs() < 0.016, "variance {var}");
        assert!((cross / mf).abs() < 0.012, "correlation {}", cross / mf);
    }

    #[test]
    fn channels_do_not_collide() {
        let mut seen = std::collections::BTreeSet::new();
        for k in 0..4 {
            assert!(seen.insert(Channel::PlanarAngle(k).index()));
            assert!(seen.insert(Channel::PlanarRate(k).index()));
        }
        for a in 0..3 {
            assert!(seen.insert(Channel::Gyro(a).index()));
            assert!(seen.insert(Channel::Accel(a).index()));
        }
        for m in 0..12 {
            assert!(seen.insert(Channel::MotorAngle(m).index()));
            assert!(seen.insert(Channel::MotorRate(m).index()));
        }
        assert!(seen.iter().all(|&c| c < CHANNELS));
    }
}
