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
