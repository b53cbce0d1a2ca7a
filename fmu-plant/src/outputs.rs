//! The plant's output signals, as the FMU will publish them.

use a1_model::{idx, Leg, PlanarModel, Poses, Twists, NJ};
use nalgebra::Vector2;

use crate::noise::{normal, Channel, SensorNoise};
use crate::plant::Plant;

/// IMU-like signals of the trunk.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Imu {
    /// Trunk pitch about +y (rad); positive is nose down.
    pub pitch_rad: f64,
    /// Pitch rate (gyro y) (rad/s).
    pub pitch_rate_rad_s: f64,
    /// Specific force at the trunk origin in trunk coordinates `(x, z)`, as an
    /// accelerometer reads it: `Rᵀ (a − g)`; `(0, +9.81)` at rest and level (m/s²).
    ///
    /// It is the **mean over the last 1 ms** ([`crate::plant::IMU_WINDOW_S`], the 10
    /// internal steps before the communication point at the default 0.1 ms step), each
    /// internal step's specific force taken in the trunk frame of that step: what an IMU
    /// whose accelerometer oversamples and averages (its anti-aliasing filter) reports at
    /// 1 kHz. The last internal step's value alone would alias the contact spikes of a
    /// touchdown (a 0.1 ms sample of a force that lasts a few ms), which a 1 kHz estimator
    /// then integrates into a velocity jump. The window is counted in internal steps, so the
    /// output does not depend on the communication step; before the first step it is the
    /// initial state's instantaneous value.
    pub accel_body_m_s2: [f64; 2],
}

/// All outputs at the current communication point.
///
/// Positions and velocities are of the current state; contact forces, contact
/// flags, the stone index and the applied torques are those of the last internal
/// step, the accelerometer the mean over the last 1 ms ([`Imu::accel_body_m_s2`]) (what the plant actually did to reach this state),
/// so they are not a feed-through of the inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantOutputs {
    /// Simulation time (s).
    pub time_s: f64,
    /// Trunk-origin position `(x, z)` in the world (m).
    pub base_position_m: [f64; 2],
    /// Trunk pitch (rad).
    pub base_pitch_rad: f64,
    /// Trunk-origin velocity (m/s).
    pub base_velocity_m_s: [f64; 2],
    /// Pitch rate (rad/s).
    pub base_pitch_rate_rad_s: f64,
    /// `[front hip, front knee, rear hip, rear knee]` (rad).
    pub joint_angles_rad: [f64; NJ],
    /// Joint rates (rad/s).
    pub joint_rates_rad_s: [f64; NJ],
    /// Foot sphere centres `[front, rear]`, world `(x, z)` (m).
    pub foot_positions_m: [[f64; 2]; 2],
    /// Foot sphere centre velocities (m/s).
    pub foot_velocities_m_s: [[f64; 2]; 2],
    /// Foot touching the terrain.
    pub foot_contact: [bool; 2],
    /// Terrain force on each sagittal foot (both physical feet together),
    /// world `(x, z)` (N).
    pub foot_forces_n: [[f64; 2]; 2],
    /// Index of the stone each foot stands on, −1 if none.
    pub foot_stone_index: [i32; 2],
    /// Trunk IMU.
    pub imu: Imu,
    /// Whole-body CoM (m).
    pub com_m: [f64; 2],
    /// CoM velocity (m/s).
    pub com_velocity_m_s: [f64; 2],
    /// Per-motor torques produced after saturation (N m).
    pub applied_motor_torques_n_m: [f64; NJ],
    /// A knee, hip or the trunk touched the terrain during the last
    /// communication step.
    pub collision: bool,
    /// Latched fall: something touched the floor, the trunk origin went below
    /// the lowest stone top, or |pitch| exceeded 90°.
    pub fallen: bool,
    /// Deepest penetration during the last communication step (m).
    pub max_penetration_m: f64,
}

impl Plant {
    /// Evaluates all outputs.
    pub fn outputs(&self) -> PlantOutputs {
        let st = self.state();
        let model = self.model();
        let last = self.last_substep();
        let poses = Poses::new(model, &st.q);
        let twists = Twists::new(model, &poses, &st.qd);
        let (com, com_vel) = com_and_velocity(model, &poses, &twists);
        let mut o = PlantOutputs {
            time_s: self.time_s(),
            base_position_m: [st.q[idx::X], st.q[idx::Z]],
            base_pitch_rad: st.q[idx::PITCH],
            base_velocity_m_s: [st.qd[idx::X], st.qd[idx::Z]],
            base_pitch_rate_rad_s: st.qd[idx::PITCH],
            com_m: [com.x, com.y],
            com_velocity_m_s: [com_vel.x, com_vel.y],
            collision: self.collision_in_last_step(),
            fallen: st.fallen,
            max_penetration_m: self.max_penetration_in_last_step_m(),
            ..PlantOutputs::default()
        };
        for k in 0..NJ {
            o.joint_angles_rad[k] = st.q[idx::JOINTS + k];
            o.joint_rates_rad_s[k] = st.qd[idx::JOINTS + k];
            o.applied_motor_torques_n_m[k] = last.motor_torque_n_m[k];
        }
        for leg in Leg::ALL {
            let l = leg.index();
            // Position and velocity as `FootState` computes them, without its Jacobian.
            let p = poses.foot(model, leg);
            let v = twists.point_velocity(&poses, leg.calf_body(), p);
            o.foot_positions_m[l] = [p.x, p.y];
            o.foot_velocities_m_s[l] = [v.x, v.y];
            o.foot_contact[l] = last.foot_contact[l];
            o.foot_forces_n[l] = [last.foot_force_n[l].x, last.foot_force_n[l].y];
            o.foot_stone_index[l] = last.foot_stone[l].map_or(-1, i32::from);
        }
        let accel_body_m_s2 = self.imu_mean_specific_force().unwrap_or_else(|| {
            // Before the first step: the initial probe's specific force a − g with
            // g = (0, −g), (a_x, a_z + g), rotated into the trunk frame by Rᵀ = [[c, −s], [s, c]].
            let (c_th, s_th) = poses.cos_sin[a1_model::body::TRUNK];
            let (fx, fz) = (last.qdd[idx::X], last.qdd[idx::Z] + model.gravity_m_s2);
            [c_th * fx - s_th * fz, s_th * fx + c_th * fz]
        });
        o.imu = Imu {
            pitch_rad: st.q[idx::PITCH],
            pitch_rate_rad_s: st.qd[idx::PITCH],
            accel_body_m_s2,
        };
        let noise = &self.config().sensor_noise;
        if noise.is_on() {
            add_noise(&mut o, noise, st.substeps);
        }
        o
    }
}

/// Whole-body CoM and its velocity: the same operations, in the same order, as
/// [`a1_model::Centroidal::new`] (so the same bits) without its energies and angular momentum.
fn com_and_velocity(
    model: &PlanarModel,
    poses: &Poses,
    twists: &Twists,
) -> (Vector2<f64>, Vector2<f64>) {
    let mut mass = 0.0;
    let mut first_moment = Vector2::zeros();
    let mut momentum = Vector2::zeros();
    for (b, body) in model.bodies.iter().enumerate() {
        let m = body.inertia.m;
        if m <= 0.0 {
            continue;
        }
        let c = poses.body_com(model, b);
        let v = twists.point_velocity(poses, b, c);
        mass += m;
        first_moment += m * c;
        momentum += m * v;
    }
    (first_moment / mass, momentum / mass)
}

/// The sensor noise of internal step `step` on the outputs a robot's encoders and IMU report;
/// the base pose and the contact signals stay exact (a test bench's truth).
fn add_noise(o: &mut PlantOutputs, noise: &SensorNoise, step: u64) {
    for k in 0..NJ {
        let c = k as u8;
        o.joint_angles_rad[k] +=
            noise.joint_angle_std_rad * normal(noise, step, Channel::JointAngle(c));
        o.joint_rates_rad_s[k] +=
            noise.joint_rate_std_rad_s * normal(noise, step, Channel::JointRate(c));
    }
    o.imu.pitch_rate_rad_s += noise.gyro_std_rad_s * normal(noise, step, Channel::Gyro);
    for a in 0..2 {
        o.imu.accel_body_m_s2[a] +=
            noise.accel_std_m_s2 * normal(noise, step, Channel::Accel(a as u8));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use a1_model::QVec;

    #[test]
    fn com_outputs_are_the_bits_of_centroidal() {
        let model = PlanarModel::nominal();
        let q = QVec::from([0.1, 0.32, 0.2, 0.7, -1.5, 1.1, -2.0]);
        let qd = QVec::from([0.4, -0.3, 1.2, -2.0, 3.5, 1.5, -0.7]);
        let poses = Poses::new(&model, &q);
        let twists = Twists::new(&model, &poses, &qd);
        let c = a1_model::Centroidal::new(&model, &poses, &twists, &qd);
        let (com, vel) = com_and_velocity(&model, &poses, &twists);
        assert_eq!(com, c.com_m);
        assert_eq!(vel, c.com_vel_m_s);
    }

    /// The accelerometer is the mean of the last 10 internal steps' specific forces, each in
    /// the trunk frame of its step, also across a touchdown (where the last step's value
    /// alone is the contact spike's sample).
    #[test]
    fn accelerometer_is_the_mean_over_the_last_millisecond() {
        use crate::{InitialPose, PlantConfig};
        let cfg = PlantConfig {
            initial: InitialPose {
                foot_clearance_m: 0.02,
                ..InitialPose::default()
            },
            ..PlantConfig::default()
        };
        let mut p = Plant::new(cfg).expect("valid");
        assert_eq!(p.imu_window(), 10);
        let g = p.model().gravity_m_s2;
        let mut samples = Vec::new();
        let mut touched = false;
        for _ in 0..1500 {
            let pitch = p.state().q[idx::PITCH];
            p.do_step(1e-4, &[0.0; 4]).expect("stable");
            let a = p.last_substep().qdd;
            let (s, c) = pitch.sin_cos();
            let (fx, fz) = (a[idx::X], a[idx::Z] + g);
            samples.push([c * fx - s * fz, s * fx + c * fz]);
            touched |= p.outputs().foot_contact.iter().any(|&c| c);
            if touched && samples.len() % 10 == 3 {
                let window = &samples[samples.len() - 10..];
                let mean = [0, 1].map(|k| window.iter().map(|v| v[k]).sum::<f64>() / 10.0);
                let got = p.outputs().imu.accel_body_m_s2;
                for k in 0..2 {
                    assert!((got[k] - mean[k]).abs() < 1e-9 * (1.0 + mean[k].abs()));
                }
            }
        }
        assert!(touched);
    }
}
