//! The 3D physics: MuJoCo Menagerie's A1 on MuJoCo through `fmu_plant_3d`'s API, with
//! A1Plant3D's default parameters and the scenario's course and start
//! ([`config::plant_config`]), behind the A1's wire format.
//!
//! Each motor takes its own command off the wire: the driver's PD is closed at every MuJoCo
//! step by the plant, as the A1's motor boards do; `PosStopF` (or any |q| > 10³ rad) turns a
//! motor's position loop off and `VelStopF` (|dq| > 10³ rad/s) its velocity loop, as the SDK
//! documents; a motor not in servo mode, or with a non-finite field, applies nothing. The
//! robot reports every motor's own angle, rate and torque, all three gyro and accelerometer
//! axes and its quaternion, and each foot's contact force magnitude as its sensor
//! ([`fmu_bridge::robot::low_state_3d`]). Sensor noise: the encoders and the gyroscope get
//! A1Plant3D's own seeded noise (`fmu_plant_3d::noise`, as the planar physics's plant adds
//! its), the accelerometer (the plant's 1 ms mean of the specific force, what an
//! oversampling IMU reports) the emulator's draws, as with the planar physics.

mod config;
mod truth;

use a1_model::motors::{MotorCommand, MOTORS};
use anyhow::{Context, Result};
use fmi_master::Literal;
use fmu_bridge::mapping::from_wire;
use fmu_bridge::robot::{low_state_3d, Sensed3d, SensorErrors};
use fmu_bridge::wire::{LowCmd, LowState, MODE_SERVO};
use fmu_plant_3d::noise::Channel;
use fmu_plant_3d::{menagerie_a1_xml, Plant3d, SensorNoise};

use crate::physics::{normal, Physics};
use crate::planar::PlantNoise;

/// Above this a setpoint is the SDK's "loop off" (`PosStopF` 2.146e9, `VelStopF` 16000).
const LOOP_OFF: f64 = 1e3;

/// The hosted 3D plant.
pub(crate) struct Mujoco {
    plant: Plant3d,
    cmd: [MotorCommand; MOTORS],
    noise: SensorNoise,
    acc_noise_m_s2: f64,
}

/// One motor's command as its driver applies it (see the module docs).
fn driver_command(m: &fmu_bridge::wire::MotorCmd) -> MotorCommand {
    let mut c = from_wire(m);
    if m.mode != MODE_SERVO || c.fields().iter().any(|(_, v)| !v.is_finite()) {
        return MotorCommand::default();
    }
    if c.q_des_rad.abs() > LOOP_OFF {
        c.q_des_rad = 0.0;
        c.kp_n_m_per_rad = 0.0;
    }
    if c.dq_des_rad_s.abs() > LOOP_OFF {
        c.dq_des_rad_s = 0.0;
        c.kd_n_m_s_per_rad = 0.0;
    }
    c.kp_n_m_per_rad = c.kp_n_m_per_rad.max(0.0);
    c.kd_n_m_s_per_rad = c.kd_n_m_s_per_rad.max(0.0);
    c
}

impl Mujoco {
    /// The plant of the scenario's Plant `parameters` (A1Plant3D's names and defaults), with
    /// `noise` on its encoders and gyroscope and `acc_noise_m_s2` on its accelerometer,
    /// damping at `damping_kd` until the first command.
    pub(crate) fn new(
        parameters: &[(String, Literal)],
        noise: PlantNoise,
        acc_noise_m_s2: f64,
        damping_kd: f64,
    ) -> Result<Mujoco> {
        let config = config::plant_config(parameters)?;
        let plant = Plant3d::new(config, menagerie_a1_xml())
            .context("building the 3D plant (fmu_plant_3d on MuJoCo)")?;
        let mut m = Mujoco {
            plant,
            cmd: [MotorCommand::default(); MOTORS],
            noise: SensorNoise {
                // The seed's bits as they are, as A1Plant3D takes its noise_seed.
                seed: u64::from(noise.seed as u32),
                joint_angle_std_rad: noise.joint_rad,
                joint_rate_std_rad_s: noise.joint_rate_rad_s,
                gyro_std_rad_s: noise.gyro_rad_s,
                accel_std_m_s2: 0.0,
            },
            acc_noise_m_s2,
        };
        m.damp(damping_kd);
        Ok(m)
    }

    fn draw(&self, std: f64, c: Channel) -> f64 {
        if std == 0.0 {
            0.0
        } else {
            std * fmu_plant_3d::noise::normal(&self.noise, self.plant.steps(), c)
        }
    }
}

impl Physics for Mujoco {
    fn describe(&self) -> String {
        format!(
            "MuJoCo {} A1 (3D physics, A1Plant3D's defaults)",
            fmu_plant_3d::mujoco_version()
        )
    }

    fn columns(&self) -> Vec<String> {
        let mut names = Vec::new();
        truth::record(
            self.plant.truth(),
            &self.cmd,
            self.plant.config().stone_width_m,
            &mut |n, _| names.push(n.to_string()),
        );
        names
    }

    fn command(&mut self, cmd: &LowCmd) {
        self.cmd = core::array::from_fn(|i| driver_command(&cmd.motor[i]));
    }

    fn damp(&mut self, kd_n_m_s_per_rad: f64) {
        self.cmd = [MotorCommand::hold(0.0, 0.0, kd_n_m_s_per_rad); MOTORS];
    }

    fn step(&mut self, t_s: f64, h_s: f64) -> Result<()> {
        self.plant
            .step(h_s, &self.cmd)
            .with_context(|| format!("3D plant step at t = {t_s:.3} s"))
    }

    fn low_state(
        &mut self,
        errors: &SensorErrors,
        stepping: bool,
        unit: &mut dyn FnMut() -> f64,
        tick_us: u32,
        echo: u32,
    ) -> Result<LowState> {
        let t = *self.plant.truth();
        let n = self.noise;
        let mut accel = t.accelerometer_m_s2;
        if stepping {
            for a in &mut accel {
                *a += self.acc_noise_m_s2 * normal(unit);
            }
        }
        let s = Sensed3d {
            quaternion_wxyz: t.base_quat_wxyz,
            gyro_rad_s: core::array::from_fn(|a| {
                t.base_angular_velocity_body_rad_s[a]
                    + self.draw(n.gyro_std_rad_s, Channel::Gyro(a as u8))
            }),
            accel_body_m_s2: accel,
            q_rad: core::array::from_fn(|m| {
                t.joint_angles_rad[m]
                    + self.draw(n.joint_angle_std_rad, Channel::MotorAngle(m as u8))
            }),
            dq_rad_s: core::array::from_fn(|m| {
                t.joint_rates_rad_s[m]
                    + self.draw(n.joint_rate_std_rad_s, Channel::MotorRate(m as u8))
            }),
            tau_n_m: t.applied_torques_n_m,
            foot_force_n: t.feet.map(|f| {
                let [x, y, z] = f.force_n;
                (x * x + y * y + z * z).sqrt()
            }),
        };
        Ok(low_state_3d(&s, errors, tick_us, echo))
    }

    fn row(&self, out: &mut String) -> Result<()> {
        use std::fmt::Write as _;
        truth::record(
            self.plant.truth(),
            &self.cmd,
            self.plant.config().stone_width_m,
            &mut |_, v| {
                let _ = write!(out, ",{v}");
            },
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_bridge::wire::{MotorCmd, POS_STOP_F, VEL_STOP_F};

    #[test]
    fn the_driver_turns_loops_off_as_the_sdk_says() {
        let servo = |q: f32, dq: f32| MotorCmd {
            mode: MODE_SERVO,
            q_rad: q,
            dq_rad_s: dq,
            tau_n_m: 1.5,
            kp_n_m_per_rad: 40.0,
            kd_n_m_s_per_rad: 2.0,
        };
        let c = driver_command(&servo(0.5, 0.25));
        assert_eq!((c.q_des_rad, c.kp_n_m_per_rad, c.tau_n_m), (0.5, 40.0, 1.5));
        let c = driver_command(&servo(POS_STOP_F, 0.25));
        assert_eq!((c.q_des_rad, c.kp_n_m_per_rad), (0.0, 0.0));
        assert_eq!((c.dq_des_rad_s, c.kd_n_m_s_per_rad), (0.25, 2.0));
        let c = driver_command(&servo(0.5, VEL_STOP_F));
        assert_eq!((c.dq_des_rad_s, c.kd_n_m_s_per_rad), (0.0, 0.0));
        assert_eq!(
            driver_command(&servo(f32::NAN, 0.0)),
            MotorCommand::default()
        );
        let stopped = MotorCmd {
            mode: fmu_bridge::wire::MODE_STOP,
            ..servo(0.5, 0.0)
        };
        assert_eq!(driver_command(&stopped), MotorCommand::default());
    }
}
