//! The 3D plant: MuJoCo stepping with the motor driver's PD closed at every MuJoCo step, the
//! contact bookkeeping of a communication step, and its exact signals.
//!
//! A communication step `h` is `n = h / Δt` MuJoCo steps (`n` a whole number). Before each,
//! every motor's torque `τ = τ_cmd + K_p (q_d − q) + K_d (q̇_d − q̇)` is computed from the
//! current joint state and saturated at ±33.5 N m into `ctrl`, as the A1's motor driver (and
//! A1Plant's internal step) closes it; then `mj_step`. Nothing depends on where communication
//! points fall, so the MuJoCo trajectory is the one of a bare `mj_step` loop with the same PD
//! (`tests/plant3d_oracle.rs` checks it bit for bit against MuJoCo's Python bindings).

use a1_model::motors::MOTOR_TORQUE_LIMIT_N_M;
use a1_model::motors::{MotorCommand, MOTORS, MOTOR_NAMES};
use mujoco_rs::prelude::{MjtObjBase, MjtWarning};
use mujoco_rs::wrappers::mj_auxiliary::MjContact;
use std::sync::Arc;

use mujoco_rs::prelude::MjModel;

use crate::config::{Integrator, Plant3dConfig};
use crate::error::Plant3dError;
use crate::guard::{self, Data};
use crate::scene::{self, GeomRole, SceneIds};
use crate::truth::{mat_of_quat, mul, mul_t, rpy_of_quat, rpy_rates, FootTruth, Truth3d};

/// MuJoCo's full integration state (`mjSTATE_INTEGRATION`: time, qpos, qvel, act, history,
/// plugin state, ctrl and the other user inputs, and the warm start of the constraint solver):
/// restoring it reproduces a trajectory bit for bit.
pub const STATE_INTEGRATION: u32 = mujoco_rs::mujoco_c::mjtState::mjSTATE_INTEGRATION as u32;

/// Most MuJoCo steps the accelerometer output averages.
pub const IMU_WINDOW_CAPACITY: usize = 32;

/// The accelerometer output's averaging window (s), as A1Plant's.
pub const IMU_WINDOW_S: f64 = 1.0e-3;

/// MuJoCo warnings that mean the step's physics is wrong: divergence (MuJoCo then resets the
/// data to the model's reference pose) or a full arena (contacts or constraints dropped).
const FATAL_WARNINGS: [(MjtWarning, &str); 5] = [
    (
        MjtWarning::mjWARN_BADQACC,
        "bad acceleration (the simulation diverged)",
    ),
    (
        MjtWarning::mjWARN_BADQVEL,
        "bad velocity (the simulation diverged)",
    ),
    (
        MjtWarning::mjWARN_BADQPOS,
        "bad position (the simulation diverged)",
    ),
    (
        MjtWarning::mjWARN_CONTACTFULL,
        "MuJoCo's contact buffer is full",
    ),
    (
        MjtWarning::mjWARN_CNSTRFULL,
        "MuJoCo's constraint buffer is full",
    ),
];

/// What evolves besides MuJoCo's integration state: the latches and records of the last
/// communication step, and the accelerometer's window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bookkeeping {
    /// MuJoCo steps since the start; time = `steps × Δt`.
    pub steps: u64,
    /// Latched fall.
    pub fallen: bool,
    /// A non-foot robot geom touched the terrain during the last communication step.
    pub collision: bool,
    /// Deepest robot–terrain penetration during the last communication step (m).
    pub max_penetration_m: f64,
    /// Torques of the last MuJoCo step (N m).
    pub applied_torques_n_m: [f64; MOTORS],
    /// Trunk-frame specific force of each of the last window's steps, step `k` in slot
    /// `k % window`.
    pub accel_window: [[f64; 3]; IMU_WINDOW_CAPACITY],
    /// Filled slots of the window (saturates at the window).
    pub accel_count: u32,
}

impl Default for Bookkeeping {
    fn default() -> Self {
        Self {
            steps: 0,
            fallen: false,
            collision: false,
            max_penetration_m: 0.0,
            applied_torques_n_m: [0.0; MOTORS],
            accel_window: [[0.0; 3]; IMU_WINDOW_CAPACITY],
            accel_count: 0,
        }
    }
}

/// Everything that evolves in a [`Plant3d`]: with the configuration it was built from, this
/// reproduces the plant's future bit for bit ([`Plant3d::save_state`],
/// [`Plant3d::restore_state`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Plant3dState {
    /// MuJoCo's `mj_getState(…, mjSTATE_INTEGRATION)`.
    pub integration: Vec<f64>,
    /// The plant's own evolving values.
    pub bookkeeping: Bookkeeping,
    /// The signals at this point (they depend on the last step's contacts, which the
    /// integration state does not hold).
    pub truth: Truth3d,
}

/// The Unitree A1 in 3D on MuJoCo, on stepping stones.
///
/// Cloning copies the MuJoCo data (`mj_copyData`) and shares the compiled model.
#[derive(Clone, Debug)]
pub struct Plant3d {
    config: Plant3dConfig,
    ids: Arc<SceneIds>,
    data: Data,
    book: Bookkeeping,
    truth: Truth3d,
    imu_window: usize,
    lowest_top_z_m: f64,
    initial: Arc<Plant3dState>,
    /// Set after a MuJoCo error or divergence: the data is no longer trustworthy.
    failed: Option<String>,
    /// MuJoCo warnings of the last call, for a caller with a logger.
    warnings: Vec<String>,
    /// Steps as `mj_step1` + `mj_step2` (every integrator but RK4, which `mj_step2` does not
    /// have): the `mj_step1` of the state a communication step ends in computes the
    /// kinematics the outputs need, and is the next step's first `mj_step1`.
    split: bool,
    /// `mj_step1` (or `mj_forward`) has run on the current state.
    primed: bool,
}

impl Plant3d {
    /// Validates `config`, builds the scene from `a1_xml` (the text of Menagerie's
    /// `unitree_a1/a1.xml`, e.g. [`crate::menagerie_a1_xml`]) and places the robot in its
    /// initial pose, at rest.
    pub fn new(config: Plant3dConfig, a1_xml: &str) -> Result<Self, Plant3dError> {
        config.validate()?;
        let (model, ids) = scene::build(&config, a1_xml)?;
        let compile_warning = guard::take_warnings();
        let mut plant = Self::from_model(config, model, ids)?;
        if let Some((n, last)) = compile_warning {
            plant.warnings.insert(
                0,
                format!("MuJoCo ({n} warnings building the scene): {last}"),
            );
        }
        Ok(plant)
    }

    fn from_model(
        config: Plant3dConfig,
        model: Arc<MjModel>,
        ids: SceneIds,
    ) -> Result<Self, Plant3dError> {
        let data = Data::try_new(model)
            .map_err(|e| Plant3dError::Compile(format!("mj_makeData failed: {e}")))?;
        let imu_window = imu_window(config.internal_step_s);
        let config_split = config.integrator != Integrator::Rk4;
        let lowest_top_z_m = config.lowest_top_z_m();
        let mut plant = Self {
            config,
            ids: Arc::new(ids),
            data,
            book: Bookkeeping::default(),
            truth: Truth3d::default(),
            imu_window,
            lowest_top_z_m,
            initial: Arc::new(Plant3dState {
                integration: Vec::new(),
                bookkeeping: Bookkeeping::default(),
                truth: Truth3d::default(),
            }),
            failed: None,
            warnings: Vec::new(),
            split: config_split,
            primed: false,
        };
        plant.place()?;
        plant.probe()?;
        plant.initial = Arc::new(plant.save_state()?);
        Ok(plant)
    }

    /// Puts the robot in the initial pose (see [`crate::InitialPose3d`]): abduction 0, both
    /// sides of a pair at the pair's angle, trunk at yaw and pitch, the lowest foot
    /// `foot_clearance_m` above stone 0's top, the feet centred in x on it unless `x_m` is
    /// given.
    fn place(&mut self) -> Result<(), Plant3dError> {
        let ids = Arc::clone(&self.ids);
        let init = self.config.initial;
        guard::reset(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        let (sy, cy) = (0.5 * init.yaw_rad).sin_cos();
        let (sp, cp) = (0.5 * init.pitch_rad).sin_cos();
        {
            let qpos = self.data.qpos_mut();
            let f = ids.free_qpos;
            qpos[f..f + 3].copy_from_slice(&[0.0; 3]);
            // q_z(yaw) q_y(pitch): ZYX Euler angles with zero roll.
            qpos[f + 3..f + 7].copy_from_slice(&[cy * cp, -sy * sp, cy * sp, sy * cp]);
            for (m, &adr) in ids.joint_qpos.iter().enumerate() {
                let joint = m % 3;
                let pair = if m < 6 { 0 } else { 2 };
                qpos[adr] = match joint {
                    0 => 0.0,
                    1 => init.joint_angles_rad[pair],
                    _ => init.joint_angles_rad[pair + 1],
                };
            }
        }
        self.data.qvel_mut().fill(0.0);
        guard::kinematics(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        let feet: [[f64; 3]; 4] = core::array::from_fn(|l| self.data.geom_xpos()[ids.foot_geom[l]]);
        let stone = self.config.stones[0];
        let x = match init.x_m {
            Some(x) => x,
            None => {
                let mean_x = feet.iter().map(|p| p[0]).sum::<f64>() / 4.0;
                let x = stone.x_start_m + 0.5 * stone.length_m - mean_x;
                let (lo, hi) = feet
                    .iter()
                    .map(|p| p[0])
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                        (a.min(v), b.max(v))
                    });
                if lo + x < stone.x_start_m || hi + x > stone.x_end_m() {
                    return Err(Plant3dError::InitialPose(format!(
                        "the feet span {:.3} m in x, which does not fit on stone 0 of length \
                         {:.3} m",
                        hi - lo,
                        stone.length_m
                    )));
                }
                x
            }
        };
        let lowest = feet.iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
        let z = stone.top_z_m + ids.foot_radius_m + init.foot_clearance_m - lowest;
        let f = ids.free_qpos;
        let qpos = self.data.qpos_mut();
        qpos[f] = x;
        qpos[f + 1] = init.y_m;
        qpos[f + 2] = z;
        if let Some(c) = ids.carrier_qpos {
            // The carrier starts where the trunk is, so the weld starts satisfied.
            qpos[c..c + 3].copy_from_slice(&[x, z, init.pitch_rad]);
        }
        if let Some(bad) = qpos.iter().position(|v| !v.is_finite()) {
            return Err(Plant3dError::InitialPose(format!("non-finite qpos[{bad}]")));
        }
        Ok(())
    }

    /// Evaluates the initial state (`mj_forward`, zero torque) so that contacts, forces and
    /// the accelerometer are defined before the first step.
    fn probe(&mut self) -> Result<(), Plant3dError> {
        for &a in &self.ids.actuator {
            self.data.ctrl_mut()[a] = 0.0;
        }
        guard::forward(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        guard::subtree_vel(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        // mj_forward computed all that mj_step1 would.
        self.primed = true;
        self.book = Bookkeeping::default();
        let mut scan = ContactScan::default();
        scan.add(&self.data, &self.ids);
        self.book.collision = scan.collision;
        self.book.max_penetration_m = scan.max_penetration_m;
        self.book.fallen = scan.floor || self.turned_over_or_low();
        let accel = self.specific_force();
        let feet = foot_contacts(&self.data, &self.ids);
        self.truth = self.evaluate(&feet, Some(accel));
        Ok(())
    }

    fn mujoco_error(&mut self, message: String) -> Plant3dError {
        let e = Plant3dError::MuJoCo {
            time_s: self.time_s(),
            message,
        };
        self.failed = Some(e.to_string());
        e
    }

    /// Number of MuJoCo steps in a communication step of `h_s`.
    pub fn steps_for(&self, h_s: f64) -> Result<u64, Plant3dError> {
        let dt = self.config.internal_step_s;
        let err = Plant3dError::StepSize { h_s, dt_s: dt };
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(err);
        }
        let n = (h_s / dt).round();
        // 1e-9 relative: accepts the rounding of decimal step sizes (0.001 / 0.0005) and
        // nothing that is really off-grid.
        if n < 1.0 || (n * dt - h_s).abs() > 1e-9 * h_s || n > f64::from(u32::MAX) {
            return Err(err);
        }
        Ok(n as u64)
    }

    /// Advances by `h_s` (a whole multiple of the MuJoCo timestep) holding the twelve motor
    /// commands `cmd` (motor order, see [`a1_model::motors`]), whose PD is closed at every
    /// MuJoCo step. A non-finite command or a bad step size is refused before anything
    /// changes; after a MuJoCo error or a divergence the plant refuses to continue (restore a
    /// saved state).
    pub fn step(&mut self, h_s: f64, cmd: &[MotorCommand; MOTORS]) -> Result<(), Plant3dError> {
        if let Some(why) = &self.failed {
            return Err(Plant3dError::Failed(why.clone()));
        }
        for (m, c) in cmd.iter().enumerate() {
            if let Some((field, value)) = c.fields().into_iter().find(|(_, v)| !v.is_finite()) {
                return Err(Plant3dError::NonFiniteCommand {
                    field,
                    motor: MOTOR_NAMES[m],
                    value,
                });
            }
        }
        let n = self.steps_for(h_s)?;
        self.warnings.clear();
        let ids = Arc::clone(&self.ids);
        let mut scan = ContactScan::default();
        let mut tau = [0.0; MOTORS];
        let mut feet = [FootTruth::default(); 4];
        for i in 0..n {
            {
                let qpos = self.data.qpos();
                let qvel = self.data.qvel();
                for m in 0..MOTORS {
                    tau[m] = cmd[m].saturated_torque_n_m(
                        qpos[ids.joint_qpos[m]],
                        qvel[ids.joint_dof[m]],
                        MOTOR_TORQUE_LIMIT_N_M,
                    );
                }
            }
            let ctrl = self.data.ctrl_mut();
            for m in 0..MOTORS {
                ctrl[ids.actuator[m]] = tau[m];
            }
            let before = self.fatal_warning_counts();
            self.mujoco_step()?;
            self.book.steps += 1;
            if let Some(w) = guard::take_warnings() {
                self.warnings
                    .push(format!("MuJoCo ({} warnings): {}", w.0, w.1));
            }
            let after = self.fatal_warning_counts();
            if let Some(k) = (0..FATAL_WARNINGS.len()).find(|&k| after[k] != before[k]) {
                let e = Plant3dError::Diverged {
                    time_s: self.time_s(),
                    message: FATAL_WARNINGS[k].1.into(),
                };
                self.failed = Some(e.to_string());
                return Err(e);
            }
            scan.add(&self.data, &ids);
            if i + 1 == n {
                feet = foot_contacts(&self.data, &ids);
            }
            let sample = self.specific_force();
            let window = self.imu_window as u64;
            // The slot of step k (counted from 1) is (k - 1) % window: the window's contents at
            // a given time do not depend on the communication step.
            let slot = ((self.book.steps - 1) % window) as usize;
            self.book.accel_window[slot] = sample;
            self.book.accel_count = (self.book.accel_count + 1).min(window as u32);
            self.book.fallen |= scan.floor || self.turned_over_or_low();
        }
        self.book.applied_torques_n_m = tau;
        self.book.collision = scan.collision;
        self.book.max_penetration_m = scan.max_penetration_m;
        if self.split {
            guard::step1(&mut self.data).map_err(|m| self.mujoco_error(m))?;
            self.primed = true;
            guard::subtree_vel(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        } else {
            guard::kinematics(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        }
        self.truth = self.evaluate(&feet, None);
        Ok(())
    }

    /// One MuJoCo step with the `ctrl` already set: `mj_step1` (unless it already ran on this
    /// state) and `mj_step2`, or `mj_step` for RK4. Both are the same computation in the same
    /// order as `mj_step` (`tests/oracle.rs` checks the bits against MuJoCo's `mj_step`).
    fn mujoco_step(&mut self) -> Result<(), Plant3dError> {
        if self.split {
            if !self.primed {
                guard::step1(&mut self.data).map_err(|m| self.mujoco_error(m))?;
            }
            self.primed = false;
            guard::step2(&mut self.data).map_err(|m| self.mujoco_error(m))
        } else {
            guard::step(&mut self.data).map_err(|m| self.mujoco_error(m))
        }
    }

    /// MuJoCo's counters of the warnings in [`FATAL_WARNINGS`].
    fn fatal_warning_counts(&self) -> [i32; FATAL_WARNINGS.len()] {
        let w = self.data.warning();
        FATAL_WARNINGS.map(|(k, _)| w[k as usize].number)
    }

    /// The trunk turned over (its z axis below the horizontal) or its origin is below the
    /// lowest stone top: A1Plant's |pitch| > 90° and z checks in 3D.
    fn turned_over_or_low(&self) -> bool {
        let f = self.ids.free_qpos;
        let q = self.data.qpos();
        let [_, x, y, _] = [q[f + 3], q[f + 4], q[f + 5], q[f + 6]];
        q[f + 2] < self.lowest_top_z_m || 1.0 - 2.0 * (x * x + y * y) < 0.0
    }

    /// Trunk-frame specific force of the last MuJoCo step (its start's orientation and
    /// acceleration: what the step integrated).
    fn specific_force(&self) -> [f64; 3] {
        let d = self.ids.free_dof;
        let qacc = self.data.qacc();
        let g = self.data.model_opt().gravity;
        let a = [qacc[d] - g[0], qacc[d + 1] - g[1], qacc[d + 2] - g[2]];
        mul_t(&self.data.xmat()[self.ids.trunk_body], &a)
    }

    /// The signals of the current state, with the last MuJoCo step's foot contacts `feet`;
    /// `accel` overrides the accelerometer window (the initial probe).
    fn evaluate(&self, feet: &[FootTruth; 4], accel: Option<[f64; 3]>) -> Truth3d {
        let ids = &self.ids;
        let d = &self.data;
        let qpos = d.qpos();
        let qvel = d.qvel();
        let (fq, fv) = (ids.free_qpos, ids.free_dof);
        let quat = [qpos[fq + 3], qpos[fq + 4], qpos[fq + 5], qpos[fq + 6]];
        let r = mat_of_quat(&quat);
        let v_world = [qvel[fv], qvel[fv + 1], qvel[fv + 2]];
        let w_body = [qvel[fv + 3], qvel[fv + 4], qvel[fv + 5]];
        let rpy = rpy_of_quat(&quat);
        let mut t = Truth3d {
            time_s: self.time_s(),
            base_position_m: [qpos[fq], qpos[fq + 1], qpos[fq + 2]],
            base_quat_wxyz: quat,
            base_rpy_rad: rpy,
            base_rpy_rate_rad_s: rpy_rates(&rpy, &w_body),
            base_velocity_world_m_s: v_world,
            base_velocity_body_m_s: mul_t(&r, &v_world),
            base_angular_velocity_world_rad_s: mul(&r, &w_body),
            base_angular_velocity_body_rad_s: w_body,
            accelerometer_m_s2: accel.unwrap_or_else(|| self.accel_mean()),
            applied_torques_n_m: self.book.applied_torques_n_m,
            com_m: d.subtree_com()[0],
            com_velocity_m_s: d.subtree_linvel()[0],
            collision: self.book.collision,
            fallen: self.book.fallen,
            max_penetration_m: self.book.max_penetration_m,
            ..Truth3d::default()
        };
        for m in 0..MOTORS {
            t.joint_angles_rad[m] = qpos[ids.joint_qpos[m]];
            t.joint_rates_rad_s[m] = qvel[ids.joint_dof[m]];
        }
        for (leg, foot) in t.feet.iter_mut().enumerate() {
            let g = ids.foot_geom[leg];
            let vel = d.object_velocity(MjtObjBase::mjOBJ_GEOM, g, false);
            *foot = FootTruth {
                position_m: d.geom_xpos()[g],
                velocity_m_s: [vel[3], vel[4], vel[5]],
                ..feet[leg]
            };
        }
        t
    }

    fn accel_mean(&self) -> [f64; 3] {
        let n = self.book.accel_count.max(1);
        // Summed over the slots in index order: at a given time the slots hold the same steps
        // whatever the communication step, so the bits of the mean do not depend on it.
        let mut sum = [0.0; 3];
        for a in &self.book.accel_window[..(self.book.accel_count as usize).min(self.imu_window)] {
            for k in 0..3 {
                sum[k] += a[k];
            }
        }
        sum.map(|s| s / f64::from(n))
    }

    /// The signals at the current communication point.
    pub fn truth(&self) -> &Truth3d {
        &self.truth
    }

    /// The configuration in use.
    pub fn config(&self) -> &Plant3dConfig {
        &self.config
    }

    /// The compiled MuJoCo model (stones, payload and motors included): e.g.
    /// `plant.model().save_to_file("scene.mjb")` for MuJoCo's own tools.
    pub fn model(&self) -> &MjModel {
        self.data.model()
    }

    /// The MuJoCo data (read-only: changing it behind the plant would break its bookkeeping).
    pub fn data(&self) -> &mujoco_rs::prelude::MjData<Arc<MjModel>> {
        &self.data
    }

    /// MuJoCo steps taken since the start.
    pub fn steps(&self) -> u64 {
        self.book.steps
    }

    /// Simulation time (s): MuJoCo steps × timestep (an integer count, so it does not drift
    /// with the number of communication steps).
    pub fn time_s(&self) -> f64 {
        self.book.steps as f64 * self.config.internal_step_s
    }

    /// MuJoCo's warnings during the last [`Self::step`], or while building the plant (they do
    /// not stop it).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Why the plant refuses to step, if it does.
    pub fn failure(&self) -> Option<&str> {
        self.failed.as_deref()
    }

    /// Everything that evolves, for [`Self::restore_state`] on a plant built from the same
    /// configuration (this one or another instance).
    pub fn save_state(&self) -> Result<Plant3dState, Plant3dError> {
        if let Some(why) = &self.failed {
            return Err(Plant3dError::Failed(why.clone()));
        }
        let integration = guard::get_state(&self.data, STATE_INTEGRATION)
            .map_err(|m| Plant3dError::State(format!("mj_getState: {m}")))?;
        Ok(Plant3dState {
            integration,
            bookkeeping: self.book,
            truth: self.truth,
        })
    }

    /// Restores what [`Self::save_state`] saved (on a plant of the same configuration); the
    /// continuation is bit-identical to the saved plant's. Clears a failure.
    pub fn restore_state(&mut self, state: &Plant3dState) -> Result<(), Plant3dError> {
        let need = self.data.model().state_size(STATE_INTEGRATION);
        if state.integration.len() != need {
            return Err(Plant3dError::State(format!(
                "the saved MuJoCo state has {} numbers, this plant's model needs {need} (saved \
                 from another configuration?)",
                state.integration.len()
            )));
        }
        if let Some(i) = state.integration.iter().position(|v| v.is_nan()) {
            return Err(Plant3dError::State(format!(
                "the saved MuJoCo state holds NaN at {i}"
            )));
        }
        let window = self.imu_window as u32;
        if state.bookkeeping.accel_count > window {
            return Err(Plant3dError::State(format!(
                "the saved accelerometer window holds {} steps, the window is {window}",
                state.bookkeeping.accel_count
            )));
        }
        // A clean arena first: a failed step may have left MuJoCo's stack marks behind.
        guard::reset(&mut self.data).map_err(|m| self.mujoco_error(m))?;
        guard::set_state(&mut self.data, &state.integration, STATE_INTEGRATION)
            .map_err(|m| self.mujoco_error(m))?;
        self.primed = false;
        if self.split {
            // What the saved plant's last mj_step1 computed, from the same state: the same bits.
            guard::step1(&mut self.data).map_err(|m| self.mujoco_error(m))?;
            self.primed = true;
        }
        self.book = state.bookkeeping;
        self.truth = state.truth;
        self.failed = None;
        self.warnings.clear();
        Ok(())
    }

    /// Back to the initial state at t = 0.
    pub fn reset(&mut self) -> Result<(), Plant3dError> {
        let initial = Arc::clone(&self.initial);
        self.restore_state(&initial)
    }
}

/// [`IMU_WINDOW_S`] in MuJoCo steps of `dt_s`, within `1..=IMU_WINDOW_CAPACITY`.
fn imu_window(dt_s: f64) -> usize {
    let n = (IMU_WINDOW_S / dt_s).round();
    if n >= IMU_WINDOW_CAPACITY as f64 {
        IMU_WINDOW_CAPACITY
    } else if n >= 1.0 {
        n as usize
    } else {
        1
    }
}

/// Robot–terrain contacts of MuJoCo steps, accumulated over a communication step.
#[derive(Clone, Copy, Debug, Default)]
struct ContactScan {
    collision: bool,
    floor: bool,
    max_penetration_m: f64,
}

/// What touched the terrain in a contact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Toucher {
    /// The foot of leg `0..4`.
    Foot(usize),
    /// Any other robot geom: a collision.
    Body,
}

/// A robot–terrain contact of the last MuJoCo step: who touched what, whether the robot geom
/// is the contact's first geom, and the contact force in the contact frame.
struct Touch {
    toucher: Toucher,
    terrain: GeomRole,
    robot_first: bool,
    force: [f64; 6],
}

/// Classifies contact `i` of the last MuJoCo step, if it is an active robot–terrain contact
/// (in the constraint set, and penetrating or pushing).
///
/// Menagerie's lower shin capsule ends at the foot centre, inside the foot sphere; under the
/// foot's soft contact (its solimp 0.015 1 0.031 lets a standing foot sink about 17 mm) the
/// capsule's end touches the stone too and carries about 1 % of the load. A shin contact inside
/// the foot sphere is therefore the foot's (its force is the foot's, it is no collision); one
/// outside it (a knee, a shin on an edge) is a collision.
fn touch(d: &Data, ids: &SceneIds, i: usize, c: &MjContact) -> Option<Touch> {
    let role = |g: i32| {
        usize::try_from(g)
            .ok()
            .and_then(|g| ids.geom_role.get(g).copied())
            .unwrap_or(GeomRole::Other)
    };
    let (a, b) = (role(c.geom[0]), role(c.geom[1]));
    let terrain = |r: GeomRole| matches!(r, GeomRole::Stone(_) | GeomRole::Floor);
    let (robot, terrain, robot_first) = if terrain(b) && !terrain(a) {
        (a, b, true)
    } else if terrain(a) && !terrain(b) {
        (b, a, false)
    } else {
        return None;
    };
    let toucher = match robot {
        GeomRole::Foot(leg) => Toucher::Foot(usize::from(leg)),
        GeomRole::Shin(leg) => {
            let leg = usize::from(leg);
            let centre = d.geom_xpos()[ids.foot_geom[leg]];
            let r2: f64 = (0..3).map(|k| (c.pos[k] - centre[k]).powi(2)).sum();
            if r2 <= ids.foot_radius_m * ids.foot_radius_m {
                Toucher::Foot(leg)
            } else {
                Toucher::Body
            }
        }
        GeomRole::Robot => Toucher::Body,
        _ => return None,
    };
    if c.exclude != 0 || c.efc_address < 0 {
        return None;
    }
    let force = d.contact_force(i);
    (c.dist < 0.0 || force[0] > 0.0).then_some(Touch {
        toucher,
        terrain,
        robot_first,
        force,
    })
}

impl ContactScan {
    fn add(&mut self, d: &Data, ids: &SceneIds) {
        for (i, c) in d.contact().iter().enumerate() {
            let Some(t) = touch(d, ids, i, c) else {
                continue;
            };
            self.max_penetration_m = self.max_penetration_m.max(-c.dist);
            self.floor |= t.terrain == GeomRole::Floor;
            self.collision |= t.toucher == Toucher::Body;
        }
    }
}

/// Each foot's terrain contacts of the last MuJoCo step: flag, world force on the foot, and
/// the stone of its largest normal force.
fn foot_contacts(d: &Data, ids: &SceneIds) -> [FootTruth; 4] {
    let mut feet = [FootTruth::default(); 4];
    let mut best = [f64::NEG_INFINITY; 4];
    for (i, c) in d.contact().iter().enumerate() {
        let Some(Touch {
            toucher: Toucher::Foot(leg),
            terrain,
            robot_first,
            force: f,
        }) = touch(d, ids, i, c)
        else {
            continue;
        };
        // The contact force acts on geom[1] along the frame's axes (normal from geom[0] to
        // geom[1]); the foot gets its reaction when it is geom[0].
        let fr = &c.frame;
        let sign = if robot_first { -1.0 } else { 1.0 };
        let foot = &mut feet[leg];
        foot.contact = true;
        for k in 0..3 {
            foot.force_n[k] += sign * (f[0] * fr[k] + f[1] * fr[3 + k] + f[2] * fr[6 + k]);
        }
        if f[0] > best[leg] {
            best[leg] = f[0];
            foot.stone = match terrain {
                GeomRole::Stone(s) => Some(usize::from(s)),
                _ => None,
            };
        }
    }
    feet
}
