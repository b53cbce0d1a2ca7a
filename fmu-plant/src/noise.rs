//! Sensor noise of the plant's outputs: what a real robot's joint encoders and IMU add to the
//! state a controller reads.
//!
//! The draw is [`a1_model::noise`]'s, a pure function of `(seed, internal step, channel)`
//! shared with the 3D plant; this module numbers A1Plant's noisy output channels.

pub use a1_model::noise::SensorNoise;

/// The output channels that carry noise, each with its own draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Channel {
    /// Joint angle `k` of `[front hip, front knee, rear hip, rear knee]`.
    JointAngle(u8),
    /// Joint rate `k`.
    JointRate(u8),
    /// IMU pitch rate.
    Gyro,
    /// IMU specific force, trunk x (0) or z (1).
    Accel(u8),
}

impl Channel {
    fn index(self) -> u64 {
        match self {
            Channel::JointAngle(k) => u64::from(k),
            Channel::JointRate(k) => 4 + u64::from(k),
            Channel::Gyro => 8,
            Channel::Accel(a) => 9 + u64::from(a),
        }
    }
}

/// Channels per internal step (the stride of the counter).
const CHANNELS: u64 = 16;

/// A standard normal draw for `channel` at internal step `step`.
pub(crate) fn normal(noise: &SensorNoise, step: u64, channel: Channel) -> f64 {
    noise.normal(step, CHANNELS, channel.index())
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
            let a = normal(&n, k, Channel::JointAngle(0));
            let b = normal(&n, k, Channel::JointRate(0));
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
            normal(&n, 123, Channel::Gyro).to_bits(),
            normal(&n, 123, Channel::Gyro).to_bits()
        );
        assert_ne!(
            normal(&n, 123, Channel::Gyro),
            normal(&m, 123, Channel::Gyro)
        );
        assert_ne!(
            normal(&n, 123, Channel::Gyro),
            normal(&n, 124, Channel::Gyro)
        );
    }
}
