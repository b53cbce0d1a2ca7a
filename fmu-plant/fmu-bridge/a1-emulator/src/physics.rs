//! What the emulator's loop needs from a physics: take the wire's commands, step, report what
//! the robot's sensors read as a `LowState`, and write its ground truth.
//!
//! Two physics sit behind it: [`crate::planar`] hosts the packaged A1Plant FMU (the sagittal
//! model, the default), [`crate::mujoco`] the A1 in 3D on MuJoCo (`fmu_plant_3d`).

use anyhow::Result;
use fmu_bridge::robot::SensorErrors;
use fmu_bridge::wire::{LowCmd, LowState};

/// A physics behind the A1's wire format.
pub(crate) trait Physics {
    /// What it is, for the log.
    fn describe(&self) -> String;
    /// The names of its ground-truth columns (after the emulator's own).
    fn columns(&self) -> Vec<String>;
    /// Applies a valid command from the wire from the next step on.
    fn command(&mut self, cmd: &LowCmd);
    /// Damping on every motor from the next step on: no torque, no stiffness, `kd` (N m s/rad).
    fn damp(&mut self, kd_n_m_s_per_rad: f64);
    /// One step of `h_s` from physics time `t_s`.
    fn step(&mut self, t_s: f64, h_s: f64) -> Result<()>;
    /// What the robot reports now, with the emulator's sensor `errors`; `stepping` is whether
    /// the physics has started (before, the robot stands and its accelerometer reads the
    /// plant's own value), `unit` the emulator's seeded uniform draws in `[0, 1)`.
    fn low_state(
        &mut self,
        errors: &SensorErrors,
        stepping: bool,
        unit: &mut dyn FnMut() -> f64,
        tick_us: u32,
        echo: u32,
    ) -> Result<LowState>;
    /// Appends its ground-truth values, each after a comma, in [`Physics::columns`] order.
    fn row(&self, out: &mut String) -> Result<()>;
}

/// A standard normal draw from uniform draws (Box–Muller).
pub(crate) fn normal(unit: &mut dyn FnMut() -> f64) -> f64 {
    let u1 = unit().max(1e-300);
    let u2 = unit();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
