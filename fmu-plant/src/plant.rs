//! The simulated A1 plant: configuration, state and the fixed-step integrator.
//!
//! A communication step `h` is split into `n = h / Δt` internal steps of the
//! fixed size `Δt` ([`PlantConfig::internal_step_s`]); `n` must be a whole
//! number. Inputs (per-motor torque commands) are held over the communication
//! step, time is `substeps × Δt` with an integer counter, and nothing in an
//! internal step depends on where communication points fall. Hence simulating
//! with `h = 0.5 ms, 1 ms, 10 ms` gives bit-identical states at common times
//! whenever the inputs are the same.
//!
//! Internal step: semi-implicit (symplectic) Euler,
//! `q̇⁺ = q̇ + Δt M⁻¹(Sτ + Q_contact + Q_joint − h)`, `q⁺ = q + Δt q̇⁺`, with all
//! forces evaluated at the start of the step. Symplectic Euler has no secular
//! energy drift on the conservative part (its modified energy is conserved),
//! costs one dynamics evaluation per step, and with the default Δt = 0.1 ms
//! resolves the stiffest mode, a foot on a stone: at the ≈ 2 kN peak of a
//! 0.3 m drop the Hertz contact has k_lin = 1.5 F/δ ≈ 2.2·10⁶ N/m, and the
//! foot's effective mass is 0.37–0.75 kg over the stance poses, so
//! ω = √(k_lin/m) ≲ 2.5·10³ rad/s and ωΔt ≲ 0.25 (stability needs < 2); its
//! Hunt–Crossley damping c = d F ≈ 10³ N s/m gives cΔt/m ≈ 0.27. Joint stops:
//! ωΔt ≈ 0.04.

use crate::noise::SensorNoise;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use a1_model::actuation::planar_torque_from_motor;
use a1_model::linalg::{cholesky_factor, solve_factored};
use a1_model::{
    body, idx, Centroidal, DynamicsError, JointVec, Leg, ParamError, PlanarModel, PlantParams,
    Poses, QVec, Twists, NJ, NQ,
};

use crate::check::finite;
use crate::collide::{sphere_contacts, Feature, OrientedBox, MAX_SPHERE_CONTACTS};
use crate::contact::ContactParams;
use crate::joints::{check_step, coulomb_friction, damping_torque, JointLimitParams, MotorParams};
use crate::terrain::{Terrain, TerrainError};

/// What the plant's motors are told each communication step, per motor `[front hip, front
/// knee, rear hip, rear knee]`, as the A1's low-level command carries it: a torque and a joint
/// PD that the motor driver closes itself, at its own rate (here every internal step),
/// `τ = τ_cmd + K_p (q_d − q) + K_d (q̇_d − q̇)`, before saturation. Zero gains make it a pure
/// torque command.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorCommand {
    /// `τ_cmd` (N m).
    pub torque_n_m: [f64; NJ],
    /// `q_d` (rad).
    pub q_des_rad: [f64; NJ],
    /// `q̇_d` (rad/s).
    pub qd_des_rad_s: [f64; NJ],
    /// `K_p` (N m/rad, per motor).
    pub kp_n_m_per_rad: [f64; NJ],
    /// `K_d` (N m s/rad, per motor).
    pub kd_n_m_s_per_rad: [f64; NJ],
}

impl MotorCommand {
    /// A pure torque command.
    pub fn torque(torque_n_m: [f64; NJ]) -> Self {
        Self {
            torque_n_m,
            ..Self::default()
        }
    }

    /// Whether any PD gain is set (without one the command is the torque alone, bit for bit).
    pub fn has_pd(&self) -> bool {
        self.kp_n_m_per_rad
            .iter()
            .chain(&self.kd_n_m_s_per_rad)
            .any(|&g| g != 0.0)
    }

    /// The motor torque before saturation at joint state `st`.
    fn total(&self, ff: &JointVec, st: &PlantState) -> JointVec {
        JointVec::from_fn(|k, _| {
            let i = idx::JOINTS + k;
            ff[k]
                + self.kp_n_m_per_rad[k] * (self.q_des_rad[k] - st.q[i])
                + self.kd_n_m_s_per_rad[k] * (self.qd_des_rad_s[k] - st.qd[i])
        })
    }
}

/// Default internal step (s).
pub const DEFAULT_INTERNAL_STEP_S: f64 = 1.0e-4;

/// Errors of configuration and stepping. Every input or parameter error names
/// the offending field.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum PlantError {
    /// Invalid robot, contact, joint or integrator parameter.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// Invalid terrain.
    #[error(transparent)]
    Terrain(#[from] TerrainError),
    /// A NaN or infinite torque command; the state was not changed.
    #[error("input `motor_torques_n_m[{index}]` must be finite, got {value}")]
    NonFiniteTorque {
        /// Motor index `[front hip, front knee, rear hip, rear knee]`.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A NaN or infinite joint-PD setpoint or gain in a [`MotorCommand`]; the state was not
    /// changed.
    #[error("motor command `{field}[{index}]` must be finite, got {value}")]
    NonFiniteCommand {
        /// The [`MotorCommand`] field.
        field: &'static str,
        /// Motor index `[front hip, front knee, rear hip, rear knee]`.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A NaN or infinite state value passed to [`Plant::set_state`].
    #[error("state `{name}[{index}]` must be finite, got {value}")]
    NonFiniteState {
        /// `q` or `qd`.
        name: &'static str,
        /// Coordinate index.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// The communication step is not a positive whole multiple of the internal step.
    #[error(
        "communication step {h_s} s is not a positive whole multiple of the internal step {dt_s} s"
    )]
    StepSize {
        /// Requested communication step.
        h_s: f64,
        /// Internal step.
        dt_s: f64,
    },
    /// The initial pose cannot be placed on the first stone.
    #[error("initial pose: {0}")]
    InitialPose(String),
    /// A dynamics solve failed.
    #[error("dynamics failed at t = {time_s} s: {source}")]
    Dynamics {
        /// Simulation time of the failing internal step.
        time_s: f64,
        /// Cause.
        source: DynamicsError,
    },
    /// The state became non-finite; the step was discarded.
    #[error("simulation diverged at t = {time_s} s; state left at the start of the step")]
    Diverged {
        /// Simulation time where it was detected.
        time_s: f64,
    },
}

/// Initial configuration of the robot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitialPose {
    /// `[front hip, front knee, rear hip, rear knee]` (rad).
    pub joint_angles_rad: [f64; 4],
    /// Trunk pitch (rad).
    pub pitch_rad: f64,
    /// Trunk-origin x (m); `None` centres the feet on the first stone.
    pub x_m: Option<f64>,
    /// Gap between the lower foot sphere and the stone top (m); 0 = touching.
    pub foot_clearance_m: f64,
}

impl Default for InitialPose {
    /// Menagerie's `home` keyframe pose (hip 0.9, knee −1.8 rad), feet touching.
    fn default() -> Self {
        Self {
            joint_angles_rad: [0.9, -1.8, 0.9, -1.8],
            pitch_rad: 0.0,
            x_m: None,
            foot_clearance_m: 0.0,
        }
    }
}

/// Everything that defines a plant instance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantConfig {
    /// Robot, payload and drivetrain.
    pub params: PlantParams,
    /// Stepping stones.
    pub terrain: Terrain,
    /// Contact law (same for all contact points).
    pub contact: ContactParams,
    /// Joint stops.
    pub joint_limits: JointLimitParams,
    /// Motor envelope.
    pub motor: MotorParams,
    /// Fixed internal step Δt (s).
    pub internal_step_s: f64,
    /// Start pose.
    pub initial: InitialPose,
    /// Noise on the sensor outputs (none by default).
    pub sensor_noise: SensorNoise,
}

impl Default for PlantConfig {
    fn default() -> Self {
        Self {
            params: PlantParams::nominal(),
            terrain: Terrain::flat_ground(),
            contact: ContactParams::DEFAULT,
            joint_limits: JointLimitParams::DEFAULT,
            motor: MotorParams::default(),
            internal_step_s: DEFAULT_INTERNAL_STEP_S,
            initial: InitialPose::default(),
            sensor_noise: SensorNoise::default(),
        }
    }
}

impl PlantConfig {
    /// Default configuration on `terrain`.
    pub fn on(terrain: Terrain) -> Self {
        Self {
            terrain,
            ..Self::default()
        }
    }

    /// Checks every parameter (the terrain is validated on construction).
    pub fn validate(&self) -> Result<(), PlantError> {
        self.params.validate()?;
        self.contact.validate()?;
        self.joint_limits.validate()?;
        check_step(self.internal_step_s)?;
        const NAMES: [&str; NJ] = [
            "initial.joint_angles_rad[0]",
            "initial.joint_angles_rad[1]",
            "initial.joint_angles_rad[2]",
            "initial.joint_angles_rad[3]",
        ];
        for (name, a) in NAMES.iter().zip(self.initial.joint_angles_rad) {
            finite(name, a)?;
        }
        finite("initial.pitch_rad", self.initial.pitch_rad)?;
        if let Some(x) = self.initial.x_m {
            finite("initial.x_m", x)?;
        }
        crate::check::non_negative("initial.foot_clearance_m", self.initial.foot_clearance_m)?;
        Ok(())
    }
}

/// What a contact point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointKind {
    /// Foot sphere.
    Foot(Leg),
    /// Knee.
    Knee(Leg),
    /// Hip motor around the thigh joint.
    Hip(Leg),
    /// Trunk box corner (0..4, order of [`OrientedBox::corners`]).
    TrunkCorner(u8),
}

/// A sphere (radius 0 for trunk corners) rigidly attached to a body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPoint {
    /// What it is.
    pub kind: PointKind,
    /// Body index in the model tree.
    pub body: usize,
    /// Centre in the body frame (m).
    pub local_m: Vector2<f64>,
    /// Radius (m).
    pub radius_m: f64,
}

/// Number of contact points: 2 feet, 2 knees, 2 hips, 4 trunk corners.
pub const N_POINTS: usize = 10;

fn contact_points(model: &PlanarModel) -> [ContactPoint; N_POINTS] {
    let g = &model.geometry;
    let p = |kind, body, local_m, radius_m| ContactPoint {
        kind,
        body,
        local_m,
        radius_m,
    };
    let (hx, hz) = (g.trunk_half_extents_m.x, g.trunk_half_extents_m.y);
    [
        p(
            PointKind::Foot(Leg::Front),
            body::FRONT_CALF,
            g.foot_in_calf_m,
            g.foot_radius_m,
        ),
        p(
            PointKind::Foot(Leg::Rear),
            body::REAR_CALF,
            g.foot_in_calf_m,
            g.foot_radius_m,
        ),
        p(
            PointKind::Knee(Leg::Front),
            body::FRONT_CALF,
            Vector2::zeros(),
            g.knee_radius_m,
        ),
        p(
            PointKind::Knee(Leg::Rear),
            body::REAR_CALF,
            Vector2::zeros(),
            g.knee_radius_m,
        ),
        p(
            PointKind::Hip(Leg::Front),
            body::FRONT_THIGH,
            Vector2::zeros(),
            g.hip_radius_m,
        ),
        p(
            PointKind::Hip(Leg::Rear),
            body::REAR_THIGH,
            Vector2::zeros(),
            g.hip_radius_m,
        ),
        p(
            PointKind::TrunkCorner(0),
            body::TRUNK,
            Vector2::new(hx, hz),
            0.0,
        ),
        p(
            PointKind::TrunkCorner(1),
            body::TRUNK,
            Vector2::new(hx, -hz),
            0.0,
        ),
        p(
            PointKind::TrunkCorner(2),
            body::TRUNK,
            Vector2::new(-hx, hz),
            0.0,
        ),
        p(
            PointKind::TrunkCorner(3),
            body::TRUNK,
            Vector2::new(-hx, -hz),
            0.0,
        ),
    ]
}

/// Friction anchor of one (contact point, terrain feature) pair.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Anchor {
    pub(crate) feature: Option<Feature>,
    pub(crate) elongation_m: f64,
}

/// Integrated state. Deterministic: equal states and inputs give bit-equal
/// successors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState {
    /// Generalised coordinates (see [`a1_model::idx`]).
    pub q: QVec,
    /// Generalised velocities.
    pub qd: QVec,
    /// Internal steps taken since the start; time = `substeps × Δt`.
    pub substeps: u64,
    /// Latched: the robot has fallen (see [`crate::outputs::PlantOutputs::fallen`]).
    pub fallen: bool,
    pub(crate) anchors: [[Anchor; MAX_SPHERE_CONTACTS]; N_POINTS],
    /// The accelerometer's oversampling: the trunk-frame specific force of each of the last
    /// [`Plant::imu_window`] internal steps, step `substeps` in slot `substeps % window`.
    pub(crate) accel_window: [[f64; 2]; IMU_WINDOW_CAPACITY],
    /// How many slots of [`Self::accel_window`] hold a step (saturates at the window).
    pub(crate) accel_count: u32,
    /// The slot of the next step, `substeps % window` (kept as a counter: no division).
    pub(crate) accel_slot: u32,
}

/// Most internal steps the accelerometer output averages (its window is 1 ms, so this is
/// reached only with an internal step below 1/32 ms).
pub const IMU_WINDOW_CAPACITY: usize = 32;

/// The accelerometer output's averaging window (s): an IMU's anti-aliasing filter.
pub const IMU_WINDOW_S: f64 = 1.0e-3;

/// What happened during one internal step (evaluated at its start state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SubstepReport {
    /// Generalised acceleration used for the step.
    pub qdd: QVec,
    /// Total terrain force on each foot, world frame (N), `[front, rear]`.
    pub foot_force_n: [Vector2<f64>; 2],
    /// Foot touching the terrain.
    pub foot_contact: [bool; 2],
    /// Deepest stone touched by each foot.
    pub foot_stone: [Option<u16>; 2],
    /// Foot contact slipping.
    pub foot_slipping: [bool; 2],
    /// Deepest penetration of each foot (m).
    pub foot_penetration_m: [f64; 2],
    /// Motor torque actually produced, per motor (N m).
    pub motor_torque_n_m: JointVec,
    /// Deepest penetration of any contact (m).
    pub max_penetration_m: f64,
    /// A knee, hip or the trunk touched the terrain.
    pub collision: bool,
    /// Something touched the floor.
    pub floor_contact: bool,
}

/// The plant: configuration, model, state and last step report.
#[derive(Clone, Debug)]
pub struct Plant {
    config: PlantConfig,
    model: PlanarModel,
    points: [ContactPoint; N_POINTS],
    pub(crate) state: PlantState,
    initial_state: PlantState,
    pub(crate) last: SubstepReport,
    pub(crate) step_collision: bool,
    pub(crate) step_max_penetration_m: f64,
    /// [`Plant::imu_window`], fixed by the configuration.
    imu_window: usize,
}

impl Plant {
    /// Validates `config` and places the robot in its initial pose.
    pub fn new(config: PlantConfig) -> Result<Self, PlantError> {
        config.validate()?;
        let model = PlanarModel::from_plant(&config.params)?;
        let q = initial_configuration(&model, &config.terrain, &config.initial)?;
        let state = PlantState {
            q,
            qd: QVec::zeros(),
            substeps: 0,
            fallen: false,
            anchors: [[Anchor::default(); MAX_SPHERE_CONTACTS]; N_POINTS],
            accel_window: [[0.0; 2]; IMU_WINDOW_CAPACITY],
            accel_count: 0,
            accel_slot: 0,
        };
        let mut plant = Self {
            config,
            points: contact_points(&model),
            model,
            state,
            initial_state: state,
            last: SubstepReport::default(),
            step_collision: false,
            step_max_penetration_m: 0.0,
            imu_window: imu_window(config.internal_step_s),
        };
        plant.probe()?;
        Ok(plant)
    }

    /// Evaluates (without integrating) an internal step with zero command, so
    /// that outputs are defined before the first step.
    fn probe(&mut self) -> Result<(), PlantError> {
        let mut scratch = self.state;
        self.last = self.substep(&mut scratch, &JointVec::zeros())?;
        self.step_collision = self.last.collision;
        self.step_max_penetration_m = self.last.max_penetration_m;
        Ok(())
    }

    /// Back to the initial state at t = 0.
    pub fn reset(&mut self) -> Result<(), PlantError> {
        self.state = self.initial_state;
        self.probe()
    }

    /// Overwrites position and velocity (time kept); friction anchors and the
    /// fallen latch are cleared. Non-finite values are rejected.
    pub fn set_state(&mut self, q: &QVec, qd: &QVec) -> Result<(), PlantError> {
        for (name, v) in [("q", q), ("qd", qd)] {
            if let Some((index, value)) =
                v.iter().copied().enumerate().find(|(_, x)| !x.is_finite())
            {
                return Err(PlantError::NonFiniteState { name, index, value });
            }
        }
        let previous = self.state;
        self.state.q = *q;
        self.state.qd = *qd;
        self.state.fallen = false;
        self.state.anchors = [[Anchor::default(); MAX_SPHERE_CONTACTS]; N_POINTS];
        self.state.accel_window = [[0.0; 2]; IMU_WINDOW_CAPACITY];
        self.state.accel_count = 0;
        if let Err(e) = self.probe() {
            self.state = previous;
            return Err(e);
        }
        Ok(())
    }

    /// Number of internal steps in a communication step of `h_s`.
    pub fn substeps_for(&self, h_s: f64) -> Result<u64, PlantError> {
        let dt = self.config.internal_step_s;
        let err = PlantError::StepSize { h_s, dt_s: dt };
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(err);
        }
        let n = (h_s / dt).round();
        // 1e-9 relative: accepts the rounding of decimal step sizes (0.001 /
        // 0.0001 = 10.000000000000002) and nothing that is really off-grid.
        if n < 1.0 || (n * dt - h_s).abs() > 1e-9 * h_s || n > u32::MAX as f64 {
            return Err(err);
        }
        Ok(n as u64)
    }

    /// Advances by `h_s` holding the per-motor torque commands
    /// `[front hip, front knee, rear hip, rear knee]` (N m). On error the state
    /// is unchanged.
    pub fn do_step(&mut self, h_s: f64, motor_torques_n_m: &[f64; NJ]) -> Result<(), PlantError> {
        self.do_step_command(h_s, &MotorCommand::torque(*motor_torques_n_m))
    }

    /// Advances by `h_s` holding the per-motor commands `cmd`, whose joint PD is closed at
    /// every internal step on the current joint state (the motor driver's loop). On error the
    /// state is unchanged.
    pub fn do_step_command(&mut self, h_s: f64, cmd: &MotorCommand) -> Result<(), PlantError> {
        for (index, &value) in cmd.torque_n_m.iter().enumerate() {
            if !value.is_finite() {
                return Err(PlantError::NonFiniteTorque { index, value });
            }
        }
        let pd = cmd.has_pd();
        if pd {
            for (field, values) in [
                ("q_des_rad", &cmd.q_des_rad),
                ("qd_des_rad_s", &cmd.qd_des_rad_s),
                ("kp_n_m_per_rad", &cmd.kp_n_m_per_rad),
                ("kd_n_m_s_per_rad", &cmd.kd_n_m_s_per_rad),
            ] {
                if let Some((index, &value)) =
                    values.iter().enumerate().find(|(_, v)| !v.is_finite())
                {
                    return Err(PlantError::NonFiniteCommand {
                        field,
                        index,
                        value,
                    });
                }
            }
        }
        let n = self.substeps_for(h_s)?;
        let ff = JointVec::from(cmd.torque_n_m);
        let mut st = self.state;
        let mut last = self.last;
        let mut collision = false;
        let mut max_pen: f64 = 0.0;
        for _ in 0..n {
            let tau = if pd { cmd.total(&ff, &st) } else { ff };
            last = self.substep(&mut st, &tau)?;
            collision |= last.collision;
            max_pen = max_pen.max(last.max_penetration_m);
        }
        if !(st.q.iter().chain(st.qd.iter()).all(|v| v.is_finite())) {
            return Err(PlantError::Diverged {
                time_s: st.substeps as f64 * self.config.internal_step_s,
            });
        }
        self.state = st;
        self.last = last;
        self.step_collision = collision;
        self.step_max_penetration_m = max_pen;
        Ok(())
    }

    fn substep(&self, st: &mut PlantState, cmd: &JointVec) -> Result<SubstepReport, PlantError> {
        let model = &self.model;
        let cfg = &self.config;
        let dt = cfg.internal_step_s;
        let robot = &cfg.params.robot;
        let time_s = st.substeps as f64 * dt;
        // All trigonometry of this step, shared by kinematics and dynamics.
        let xforms = model.joint_xforms(&st.q);
        let poses = Poses::from_xforms(model, &st.q, &xforms);
        let twists = Twists::new(model, &poses, &st.qd);
        let (mass, bias) = model.mass_matrix_and_bias_from(&xforms, &st.qd);
        // Factorised first: the factorisation is a chain of dependent square roots and
        // divisions, and the force evaluation below does not depend on it, so the processor
        // overlaps the two (same operations, same results, less waiting).
        let factor = cholesky_factor(&mass).ok_or(PlantError::Dynamics {
            time_s,
            source: DynamicsError::MassMatrixNotPositiveDefinite,
        })?;
        let mut rep = SubstepReport::default();
        let mut gf = QVec::zeros();

        // Motors, joint stops, drivetrain.
        for k in 0..NJ {
            let i = idx::JOINTS + k;
            let (q, qd) = (st.q[i], st.qd[i]);
            let tau = cfg.motor.saturate(
                cmd[k],
                qd,
                robot.motor_torque_limit_n_m,
                robot.motor_speed_limit_rad_s,
            );
            rep.motor_torque_n_m[k] = tau;
            let range = if k % 2 == 0 {
                robot.hip_range_rad
            } else {
                robot.knee_range_rad
            };
            gf[i] = planar_torque_from_motor(tau)
                + cfg.joint_limits.torque(range, q, qd)
                + damping_torque(&cfg.params.drivetrain, qd);
        }

        // Sphere contacts with friction anchors. The anchor elongation is
        // integrated with the contact point's current slip velocity before the
        // friction law is evaluated (ds/dt = v_t), so a persisting contact
        // needs no extra pass after the velocity update.
        for (pi, cp) in self.points.iter().enumerate() {
            let center = poses.point(cp.body, cp.local_m);
            // Most points are above every stone most of the time: skip the
            // narrow phase (and its contact-set copy) for them.
            if center.y - cp.radius_m >= cfg.terrain.highest_top_z_m() {
                st.anchors[pi] = [Anchor::default(); MAX_SPHERE_CONTACTS];
                continue;
            }
            let contacts = sphere_contacts(&cfg.terrain, center, cp.radius_m);
            if contacts.is_empty() {
                st.anchors[pi] = [Anchor::default(); MAX_SPHERE_CONTACTS];
                continue;
            }
            let mut next = [Anchor::default(); MAX_SPHERE_CONTACTS];
            for (slot, c) in next.iter_mut().zip(contacts.iter()) {
                let v = twists.point_velocity(&poses, cp.body, c.point);
                let n = c.normal;
                let t = Vector2::new(n.y, -n.x);
                let vt = t.dot(&v);
                let f_n = cfg.contact.normal_force(c.depth_m, -n.dot(&v));
                let previous = st.anchors[pi]
                    .iter()
                    .find(|a| a.feature == Some(c.feature))
                    .map_or(0.0, |a| a.elongation_m);
                let fr = cfg.contact.friction(f_n, previous + vt * dt, vt);
                *slot = Anchor {
                    feature: Some(c.feature),
                    elongation_m: fr.anchor_m,
                };
                let force = n * f_n + t * fr.force_n;
                gf += poses.point_jacobian(model, cp.body, c.point).transpose() * force;
                rep.max_penetration_m = rep.max_penetration_m.max(c.depth_m);
                rep.floor_contact |= c.feature == Feature::Floor;
                match cp.kind {
                    PointKind::Foot(leg) => {
                        let l = leg.index();
                        rep.foot_force_n[l] += force;
                        rep.foot_contact[l] = true;
                        rep.foot_slipping[l] |= fr.slipping;
                        if c.depth_m > rep.foot_penetration_m[l] {
                            rep.foot_penetration_m[l] = c.depth_m;
                            rep.foot_stone[l] = match c.feature {
                                Feature::Stone(i) => Some(i),
                                Feature::Floor => None,
                            };
                        }
                    }
                    _ => rep.collision = true,
                }
            }
            st.anchors[pi] = next;
        }

        // Stone top corners inside the trunk box (belly on an edge):
        // frictionless Hunt–Crossley push along the nearest face normal.
        let (tc, ts) = poses.cos_sin[body::TRUNK];
        let trunk = OrientedBox::new(
            poses.origin[body::TRUNK],
            (tc, ts),
            model.geometry.trunk_half_extents_m,
        );
        let reach = (trunk.axis_x.x * trunk.half.x).abs() + (trunk.axis_z.x * trunk.half.y).abs();
        let stones = cfg.terrain.stones();
        for s in cfg
            .terrain
            .stones_in(trunk.center.x - reach, trunk.center.x + reach)
        {
            let stone = &stones[s];
            for corner in [
                Vector2::new(stone.x_start_m, stone.top_z_m),
                Vector2::new(stone.x_end_m(), stone.top_z_m),
            ] {
                if let Some((out, depth)) = trunk.penetration_of_point(corner) {
                    let n = -out;
                    let v = twists.point_velocity(&poses, body::TRUNK, corner);
                    let f_n = cfg.contact.normal_force(depth, -n.dot(&v));
                    gf += poses.point_jacobian(model, body::TRUNK, corner).transpose() * (n * f_n);
                    rep.max_penetration_m = rep.max_penetration_m.max(depth);
                    rep.collision = true;
                }
            }
            if !rep.collision
                && trunk.overlaps_rect(
                    stone.x_start_m,
                    stone.x_end_m(),
                    cfg.terrain.floor_z_m(),
                    stone.top_z_m,
                )
            {
                rep.collision = true;
            }
        }

        // Dynamics and symplectic Euler.
        let mut qdd = solve_factored(&factor, &(gf - bias));
        let tc = planar_torque_from_motor(cfg.params.drivetrain.coulomb_friction_n_m);
        if tc > 0.0 {
            let (_, dqdd) = coulomb_friction(&factor, &st.qd, &qdd, dt, tc);
            qdd += dqdd;
        }
        let qd_new = st.qd + qdd * dt;
        let q_new = st.q + qd_new * dt;

        // The accelerometer's sample of this step: specific force a − g with g = (0, −g),
        // (a_x, a_z + g), in the trunk frame of the step's start, Rᵀ = [[c, −s], [s, c]].
        // Bookkeeping only: nothing integrated reads it.
        let window = self.imu_window as u32;
        let (c_th, s_th) = poses.cos_sin[body::TRUNK];
        let (fx, fz) = (qdd[idx::X], qdd[idx::Z] + model.gravity_m_s2);
        st.accel_window[st.accel_slot as usize] = [c_th * fx - s_th * fz, s_th * fx + c_th * fz];
        st.accel_slot = if st.accel_slot + 1 >= window {
            0
        } else {
            st.accel_slot + 1
        };
        st.accel_count = (st.accel_count + 1).min(window);

        st.q = q_new;
        st.qd = qd_new;
        st.substeps += 1;
        rep.qdd = qdd;
        let pitch = st.q[idx::PITCH];
        st.fallen |= rep.floor_contact
            || st.q[idx::Z] < cfg.terrain.lowest_top_z_m()
            || pitch.abs() > core::f64::consts::FRAC_PI_2;
        Ok(rep)
    }

    /// Internal steps the accelerometer output averages: [`IMU_WINDOW_S`] of them (10 at the
    /// default 0.1 ms), at least 1, at most [`IMU_WINDOW_CAPACITY`].
    pub fn imu_window(&self) -> usize {
        self.imu_window
    }

    /// The accelerometer: the mean trunk-frame specific force over the last
    /// [`Self::imu_window`] internal steps (fewer right after the start, a reset or
    /// [`Self::set_state`]), or, before any step, the one the initial probe evaluated.
    pub(crate) fn imu_mean_specific_force(&self) -> Option<[f64; 2]> {
        let st = &self.state;
        if st.accel_count == 0 {
            return None;
        }
        // Summed over the slots in index order: the slots' contents at a given time do not
        // depend on the communication step, so neither do the bits of the mean.
        let mut sum = [0.0; 2];
        for a in &st.accel_window[..self.imu_window()] {
            sum[0] += a[0];
            sum[1] += a[1];
        }
        let n = f64::from(st.accel_count);
        Some([sum[0] / n, sum[1] / n])
    }

    /// Configuration in use.
    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// The plant's rigid-body model (with payload and armature).
    pub fn model(&self) -> &PlanarModel {
        &self.model
    }

    /// Current state.
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    /// Report of the last internal step.
    pub fn last_substep(&self) -> &SubstepReport {
        &self.last
    }

    /// Whether a collision happened during the last communication step.
    pub fn collision_in_last_step(&self) -> bool {
        self.step_collision
    }

    /// Deepest penetration during the last communication step (m).
    pub fn max_penetration_in_last_step_m(&self) -> f64 {
        self.step_max_penetration_m
    }

    /// Simulation time (s).
    pub fn time_s(&self) -> f64 {
        self.state.substeps as f64 * self.config.internal_step_s
    }

    /// CoM, momentum and energy of the current state.
    pub fn centroidal(&self) -> Centroidal {
        Centroidal::at(&self.model, &self.state.q, &self.state.qd)
    }

    /// The contact points.
    pub fn contact_points(&self) -> &[ContactPoint; N_POINTS] {
        &self.points
    }

    /// Mechanical energy of the current state, including the energy stored in
    /// the compliant elements (contact springs, friction anchors, joint stops).
    /// Every element of the plant is passive, so without motor work this total
    /// can only decrease (up to the integrator's O(Δt) energy error).
    pub fn energy(&self) -> EnergyBreakdown {
        let model = &self.model;
        let cfg = &self.config;
        let st = &self.state;
        let c = self.centroidal();
        let poses = Poses::new(model, &st.q);
        let mut contact = 0.0;
        for cp in &self.points {
            let center = poses.point(cp.body, cp.local_m);
            for k in sphere_contacts(&cfg.terrain, center, cp.radius_m).iter() {
                contact += cfg.contact.normal_potential_j(k.depth_m);
            }
        }
        let (tc, ts) = poses.cos_sin[body::TRUNK];
        let trunk = OrientedBox::new(
            poses.origin[body::TRUNK],
            (tc, ts),
            model.geometry.trunk_half_extents_m,
        );
        for stone in cfg.terrain.stones() {
            for corner in [
                Vector2::new(stone.x_start_m, stone.top_z_m),
                Vector2::new(stone.x_end_m(), stone.top_z_m),
            ] {
                if let Some((_, depth)) = trunk.penetration_of_point(corner) {
                    contact += cfg.contact.normal_potential_j(depth);
                }
            }
        }
        let kt = cfg.contact.tangential_stiffness_n_per_m;
        let anchor: f64 = st
            .anchors
            .iter()
            .flatten()
            .filter(|a| a.feature.is_some())
            .map(|a| 0.5 * kt * a.elongation_m * a.elongation_m)
            .sum();
        let robot = &cfg.params.robot;
        let kl = cfg.joint_limits.stiffness_n_m_per_rad;
        let mut stops = 0.0;
        for k in 0..NJ {
            let q = st.q[idx::JOINTS + k];
            let r = if k % 2 == 0 {
                robot.hip_range_rad
            } else {
                robot.knee_range_rad
            };
            let e = (q - r[1]).max(r[0] - q).max(0.0);
            stops += 0.5 * kl * e * e;
        }
        EnergyBreakdown {
            kinetic_j: c.kinetic_energy_j,
            potential_j: c.potential_energy_j,
            contact_elastic_j: contact,
            anchor_elastic_j: anchor,
            joint_stop_elastic_j: stops,
        }
    }
}

/// Energy bookkeeping of a plant state (J). Potential energy is `m g z_com`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyBreakdown {
    /// Kinetic energy including rotors.
    pub kinetic_j: f64,
    /// Gravitational potential energy.
    pub potential_j: f64,
    /// Hunt–Crossley spring energy `k δⁿ⁺¹/(n+1)` of all contacts.
    pub contact_elastic_j: f64,
    /// Friction anchor spring energy `½ k_t s²`.
    pub anchor_elastic_j: f64,
    /// Joint-stop spring energy `½ k e²`.
    pub joint_stop_elastic_j: f64,
}

impl EnergyBreakdown {
    /// Sum of all terms.
    pub fn total_j(&self) -> f64 {
        self.kinetic_j
            + self.potential_j
            + self.contact_elastic_j
            + self.anchor_elastic_j
            + self.joint_stop_elastic_j
    }
}

/// [`IMU_WINDOW_S`] in internal steps of `dt_s`, within `1..=IMU_WINDOW_CAPACITY`.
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

/// Places the robot in `pose` on the first stone: feet centred on it (unless
/// `pose.x_m` is given) and the lower foot `foot_clearance_m` above its top.
pub fn initial_configuration(
    model: &PlanarModel,
    terrain: &Terrain,
    pose: &InitialPose,
) -> Result<QVec, PlantError> {
    let j = pose.joint_angles_rad;
    let mut q = QVec::from([0.0, 0.0, pose.pitch_rad, j[0], j[1], j[2], j[3]]);
    let poses = Poses::new(model, &q);
    let feet = [poses.foot(model, Leg::Front), poses.foot(model, Leg::Rear)];
    let stone = terrain.stones()[0];
    let r = model.geometry.foot_radius_m;
    let x = match pose.x_m {
        Some(x) => x,
        None => {
            let mid = stone.x_start_m + 0.5 * stone.length_m;
            let x = mid - 0.5 * (feet[0].x + feet[1].x);
            for f in feet {
                let fx = f.x + x;
                if fx < stone.x_start_m || fx > stone.x_end_m() {
                    return Err(PlantError::InitialPose(format!(
                        "feet span {:.3} m does not fit on stones[0] of length {:.3} m",
                        (feet[0].x - feet[1].x).abs(),
                        stone.length_m
                    )));
                }
            }
            x
        }
    };
    let lowest = feet[0].y.min(feet[1].y);
    q[idx::X] = x;
    q[idx::Z] = stone.top_z_m + r + pose.foot_clearance_m - lowest;
    for k in 0..NQ {
        if !q[k].is_finite() {
            return Err(PlantError::InitialPose(format!("non-finite q[{k}]")));
        }
    }
    Ok(q)
}
