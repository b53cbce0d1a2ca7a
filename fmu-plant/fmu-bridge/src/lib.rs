//! # fmu-bridge: the A1Bridge FMU
//!
//! The hardware swap-in for the A1Plant FMU: the same inputs and outputs, but the motor
//! commands go to a Unitree A1 over its low-level UDP interface and the outputs come from what
//! the robot reports. A real A1 reports joint encoders, an IMU and foot force sensors only, so
//! the trunk's position and velocity and the contact flags are estimated here.
//!
//! - [`wire`]: `LowCmd` / `LowState` of `unitree_legged_sdk` 3.2, by hand, with the SDK's CRC;
//! - [`transport`]: the datagram link behind a trait (UDP; in-memory for tests);
//! - [`mapping`]: four planar joint pairs ↔ twelve motors, abduction held at 0 (the shared
//!   [`a1_model::motors`] mapping at the wire's edge);
//! - [`orientation`]: pitch, and roll and yaw with their rates, from the IMU;
//! - [`kinematics3d`], [`lateral`]: the legs in 3D with abduction, and the lateral (y) part of
//!   the Kalman filter on all four feet;
//! - [`estimator`]: the Cheetah 3 linear Kalman filter (IMU + stance-leg kinematics) and
//!   contact from foot force with hysteresis;
//! - [`robot`]: the robot side, what an A1 reports from a planar or a 3D simulation (emulator,
//!   tests);
//! - [`bridge`]: one step of the link with the watchdog, the limits and the packet checks;
//! - [`fmu`]: the FMI 2.0 export (`modelDescription/A1Bridge.xml`).
//!
//! The `a1-emulator` binary (`fmu-plant/fmu-bridge/a1-emulator`) is the robot on the other end
//! of the link for tests and `cargo xtask bridge`. None of this has been tried on a physical
//! robot.
#![deny(missing_docs)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod bridge;
pub mod estimator;
pub mod fmu;
pub mod kinematics3d;
pub mod lateral;
pub mod mapping;
pub mod orientation;
pub mod robot;
pub mod transport;
pub mod wire;
