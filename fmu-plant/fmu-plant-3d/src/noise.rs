//! Sensor noise of the FMU's outputs: what a real robot's joint encoders and IMU add to the
//! state a controller reads.
//!
//! The draw is [`a1_model::noise`]'s, the planar A1Plant's too: a pure function of
//! `(seed, MuJoCo step, channel)`, so a rollback with fmi2SetFMUstate reproduces the noise bit
//! for bit and all standard deviations default to 0 (outputs bit-identical to no noise). This
//! module numbers A1Plant3D's noisy output channels (more than A1Plant's); the step is
//! MuJoCo's step count.

pub use a1_model::noise::SensorNoise;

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

/// A standard normal draw for `channel` at MuJoCo step `step`.
pub fn normal(noise: &SensorNoise, step: u64, channel: Channel) -> f64 {
    noise.normal(step, CHANNELS, channel.index())
}

#[cfg(test)]
mod tests {
    use super::*;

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
