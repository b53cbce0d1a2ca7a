//! The bridge without FMI: a command goes out, the newest state comes in, the estimator turns
//! it into the plant's outputs, and the safety layer decides whether anything may be sent.
//!
//! Safety, in the order a step applies it:
//! 1. a latched stop (watchdog, joint limit, emergency stop) sends damping and fails the step;
//! 2. the emergency-stop input latches a stop;
//! 3. the command is limited: torque to ±`torque_limit`, `q_des` into the joint range,
//!    `dq_des` to ±`speed_limit`, gains into `[0, kp_max]`, `[0, kd_max]`; non-finite values
//!    are never sent (the step fails, damping is sent instead);
//! 4. after receiving, the link watchdog: no valid state for more than `watchdog` (wall
//!    clock) latches a stop; so does a measured joint outside its range by more than
//!    `joint_limit_margin`, or an abduction beyond `abduction_limit`.
//!
//! Every datagram is checked before use: length, level flag and CRC ([`crate::wire`]), finite
//! values, and a `tick` newer than the newest accepted one; a duplicated or out-of-order state
//! is counted and dropped, never applied.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use a1_model::motors::{pair_motors, MOTORS};
use a1_model::{Centroidal, FootState, Leg, PlanarModel, Poses, QVec, Twists};
use nalgebra::{Matrix2, Matrix3, Vector3};

use crate::estimator::{Estimate, Estimator, EstimatorParams, Measurement, StoneMap};
use crate::lateral::{LateralEstimate, LateralFilter, LateralMeasurement};
use crate::mapping::{
    damping_commands, foot_forces, motor_commands, planar_joints, PlanarCommand, PlanarJoints,
};
use crate::orientation::{quaternion_pitch, rotation, zyx_rates, zyx_rpy};
use crate::transport::Transport;
use crate::wire::{LowCmd, LowState, WireError};

/// Limits enforced before anything is sent (SI units, per motor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// |τ| (N m).
    pub torque_n_m: f64,
    /// Hip (thigh) range (rad).
    pub hip_range_rad: [f64; 2],
    /// Knee (calf) range (rad).
    pub knee_range_rad: [f64; 2],
    /// |dq_des| (rad/s).
    pub speed_rad_s: f64,
    /// Largest K_p (N m/rad).
    pub kp_max: f64,
    /// Largest K_d (N m s/rad).
    pub kd_max: f64,
    /// A measured joint this far outside its range stops the robot (rad).
    pub joint_limit_margin_rad: f64,
    /// A measured |abduction| beyond this stops the robot (rad).
    pub abduction_limit_rad: f64,
}

/// Everything the bridge is configured with.
#[derive(Clone, Debug)]
pub struct BridgeConfig {
    /// No valid state for longer than this stops the robot (s).
    pub watchdog_s: f64,
    /// How long [`Bridge::connect`] waits for the first state (s).
    pub connect_timeout_s: f64,
    /// K_d of damping mode (N m s/rad per motor).
    pub damping_kd: f64,
    /// Abduction hold K_p (N m/rad).
    pub abduction_kp: f64,
    /// Abduction hold K_d (N m s/rad).
    pub abduction_kd: f64,
    /// The limits.
    pub limits: Limits,
    /// Foot force sensor scale (N per count).
    pub foot_force_scale: f64,
    /// Foot force sensor offset (counts).
    pub foot_force_offset: f64,
    /// Estimator settings.
    pub estimator: EstimatorParams,
    /// The stones the estimator knows.
    pub stones: StoneMap,
    /// The trunk's start x (m); None: feet centred on the first stone.
    pub start_x: Option<f64>,
}

/// Link statistics.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LinkCounters {
    /// Commands sent.
    pub sent: u64,
    /// Datagrams received.
    pub received: u64,
    /// States accepted.
    pub accepted: u64,
    /// Dropped: bad CRC.
    pub crc_errors: u64,
    /// Dropped: wrong length, level flag or non-finite values.
    pub malformed: u64,
    /// Dropped: the same tick again.
    pub duplicates: u64,
    /// Dropped: older than the newest accepted.
    pub out_of_order: u64,
    /// Steps that received no new state.
    pub steps_without_state: u64,
    /// Steps whose command was limited.
    pub limited_commands: u64,
}

/// The outputs, as A1Plant names them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BridgeOutputs {
    /// The estimate.
    pub estimate: Estimate,
    /// IMU pitch (rad).
    pub pitch_rad: f64,
    /// Gyro y (rad/s).
    pub pitch_rate_rad_s: f64,
    /// Accelerometer `(x, z)` (m/s²).
    pub accel_body_m_s2: [f64; 2],
    /// The planar joints.
    pub joints: PlanarJoints,
    /// Contact `[front, rear]`.
    pub contact: [bool; 2],
    /// Contact confidence.
    pub contact_confidence: [f64; 2],
    /// Measured normal force per foot pair (N).
    pub foot_force_sensor_n: [f64; 2],
    /// Quasi-static contact force estimate from the motor torques, world `(x, z)` (N).
    pub foot_force_n: [[f64; 2]; 2],
    /// Stone under each stance foot in the bridge's map (−1: none or not in contact).
    pub stone: [i32; 2],
    /// CoM and its velocity from the estimate (m, m/s).
    pub com_m: [f64; 2],
    /// CoM velocity.
    pub com_velocity_m_s: [f64; 2],
    /// Latched: |pitch| beyond 90° or the trunk below the lowest stone top.
    pub fallen: bool,
    /// Age of the newest state at the end of the step (s).
    pub state_age_s: f64,
    /// Round trip of the newest echoed command (s), 0 if none.
    pub rtt_s: f64,
    /// Robot clock of the newest accepted state (s).
    pub tick_s: f64,
    /// Roll, yaw and their rates from the IMU (Z-Y-X, as A1Plant3D's).
    pub attitude: Attitude3d,
    /// The lateral filter's estimate.
    pub lateral: LateralEstimate,
}

/// What only a 3D robot shows: roll and yaw (Z-Y-X Euler angles of the IMU's quaternion, as
/// A1Plant3D reports them) and their time derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Attitude3d {
    /// Roll about +x (rad).
    pub roll_rad: f64,
    /// Yaw about +z (rad).
    pub yaw_rad: f64,
    /// d(roll)/dt (rad/s).
    pub roll_rate_rad_s: f64,
    /// d(yaw)/dt (rad/s).
    pub yaw_rate_rad_s: f64,
}

/// Why the bridge stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum Safety {
    /// Commands are sent.
    Running,
    /// Damping only, since this reason.
    Stopped(String),
}

/// The bridge.
#[derive(Clone)]
pub struct Bridge {
    cfg: BridgeConfig,
    model: PlanarModel,
    link: Arc<Mutex<Box<dyn Transport>>>,
    estimator: Estimator,
    lateral: LateralFilter,
    counters: LinkCounters,
    seq: u32,
    last_tick: Option<u32>,
    last_state_at: Option<Instant>,
    sent_at: VecDeque<(u32, Instant)>,
    last_echo: u32,
    rtt_s: Vec<f64>,
    safety: Safety,
    out: BridgeOutputs,
    watchdog_events: u64,
}

impl std::fmt::Debug for Bridge {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Bridge")
            .field("counters", &self.counters)
            .field("safety", &self.safety)
            .finish_non_exhaustive()
    }
}

const RTT_WINDOW: usize = 256;

/// The joint angles the outputs assume before the first state arrives: A1Plant's default
/// start pose (the `init_q_*` start values of `modelDescription/A1Plant.xml`; a test holds
/// them equal).
pub const ASSUMED_STANDING_Q: [f64; 4] = [0.9, -1.8, 0.9, -1.8];

impl Bridge {
    /// A bridge on `link`.
    pub fn new(cfg: BridgeConfig, model: PlanarModel, link: Box<dyn Transport>) -> Self {
        let estimator = Estimator::new(cfg.estimator, model, cfg.stones.clone());
        let lateral = LateralFilter::new(cfg.estimator);
        Self {
            cfg,
            model,
            link: Arc::new(Mutex::new(link)),
            estimator,
            lateral,
            counters: LinkCounters::default(),
            seq: 0,
            last_tick: None,
            last_state_at: None,
            sent_at: VecDeque::with_capacity(RTT_WINDOW),
            last_echo: 0,
            rtt_s: Vec::new(),
            safety: Safety::Running,
            out: BridgeOutputs::default(),
            watchdog_events: 0,
        }
    }

    /// The link statistics.
    pub fn counters(&self) -> LinkCounters {
        self.counters
    }

    /// Times the watchdog fired (0 or 1: it latches).
    pub fn watchdog_events(&self) -> u64 {
        self.watchdog_events
    }

    /// Whether the robot is stopped, and why.
    pub fn safety(&self) -> &Safety {
        &self.safety
    }

    /// The outputs.
    pub fn outputs(&self) -> &BridgeOutputs {
        &self.out
    }

    /// The state estimator (for diagnostics).
    pub fn estimator(&self) -> &Estimator {
        &self.estimator
    }

    /// The lateral filter (for diagnostics).
    pub fn lateral(&self) -> &LateralFilter {
        &self.lateral
    }

    /// Every round trip measured (s), in order.
    pub fn round_trips_s(&self) -> &[f64] {
        &self.rtt_s
    }

    /// The estimator's covariance diagonal of `[p_x, p_z, v_x, v_z]` as standard deviations.
    pub fn estimate_std(&self) -> [f64; 4] {
        self.out.estimate.std
    }

    fn send(&mut self, cmd: LowCmd) -> Result<(), String> {
        let mut cmd = cmd;
        self.seq = self.seq.wrapping_add(1);
        cmd.reserve = self.seq;
        let bytes = cmd.encode();
        let now = Instant::now();
        if self.sent_at.len() == RTT_WINDOW {
            self.sent_at.pop_front();
        }
        self.sent_at.push_back((self.seq, now));
        self.counters.sent += 1;
        let mut link = self
            .link
            .lock()
            .map_err(|_| "the link's lock is poisoned".to_string())?;
        link.send(&bytes)
            .map_err(|e| format!("sending to {}: {e}", link.describe()))
    }

    fn send_damping(&mut self) -> Result<(), String> {
        let cmd = LowCmd {
            motor: damping_commands(self.cfg.damping_kd),
            ..LowCmd::default()
        };
        self.send(cmd)
    }

    /// Drains the link; returns whether a new state was accepted.
    fn receive(&mut self) -> Result<bool, String> {
        let mut buf = [0u8; 2048];
        let mut fresh = false;
        loop {
            let got = {
                let mut link = self
                    .link
                    .lock()
                    .map_err(|_| "the link's lock is poisoned".to_string())?;
                link.try_recv(&mut buf)
                    .map_err(|e| format!("receiving from {}: {e}", link.describe()))?
            };
            let Some(n) = got else { break };
            self.counters.received += 1;
            let Some(bytes) = buf.get(..n) else {
                self.counters.malformed += 1; // longer than any state
                continue;
            };
            let state = match LowState::decode(bytes) {
                Ok(s) => s,
                Err(WireError::Crc { .. }) => {
                    self.counters.crc_errors += 1;
                    continue;
                }
                Err(_) => {
                    self.counters.malformed += 1;
                    continue;
                }
            };
            if !state.is_finite() {
                self.counters.malformed += 1;
                continue;
            }
            let dt_s = match self.last_tick {
                Some(last) => {
                    let d = state.tick.wrapping_sub(last) as i32;
                    if d == 0 {
                        self.counters.duplicates += 1;
                        continue;
                    }
                    if d < 0 {
                        self.counters.out_of_order += 1;
                        continue;
                    }
                    f64::from(d) * 1e-6
                }
                None => 0.0,
            };
            self.accept(&state, dt_s);
            fresh = true;
        }
        Ok(fresh)
    }

    fn accept(&mut self, s: &LowState, dt_s: f64) {
        let now = Instant::now();
        self.counters.accepted += 1;
        self.last_tick = Some(s.tick);
        self.last_state_at = Some(now);
        if s.reserve != 0 && s.reserve.wrapping_sub(self.last_echo) as i32 > 0 {
            self.last_echo = s.reserve;
            if let Some((_, at)) = self.sent_at.iter().find(|(q, _)| *q == s.reserve) {
                let rtt = (now - *at).as_secs_f64();
                self.rtt_s.push(rtt);
                self.out.rtt_s = rtt;
            }
        }
        let joints = planar_joints(s);
        let force = foot_forces(s, self.cfg.foot_force_scale, self.cfg.foot_force_offset);
        let m = Measurement {
            dt_s,
            pitch_rad: quaternion_pitch(s.imu.quaternion),
            pitch_rate_rad_s: f64::from(s.imu.gyroscope_rad_s[1]),
            accel_body_m_s2: [
                f64::from(s.imu.accelerometer_m_s2[0]),
                f64::from(s.imu.accelerometer_m_s2[2]),
            ],
            joint_angles_rad: joints.q_rad,
            joint_rates_rad_s: joints.dq_rad_s,
            foot_force_n: force,
            joint_torques_n_m: joints
                .tau_est_n_m
                .map(a1_model::actuation::planar_torque_from_motor),
        };
        self.estimator.update(&m, self.cfg.start_x);
        // The 3D part: roll and yaw, and the lateral filter on the twelve motors and four feet.
        let quaternion = s.imu.quaternion.map(f64::from);
        let rpy = zyx_rpy(quaternion);
        let gyro = Vector3::from(s.imu.gyroscope_rad_s.map(f64::from));
        let rates = zyx_rates(rpy, gyro);
        let attitude = Attitude3d {
            roll_rad: rpy[0],
            yaw_rad: rpy[2],
            roll_rate_rad_s: rates[0],
            yaw_rate_rad_s: rates[2],
        };
        let (scale, offset) = (self.cfg.foot_force_scale, self.cfg.foot_force_offset);
        self.lateral.update(&LateralMeasurement {
            dt_s,
            rotation: rotation(quaternion),
            gyro_rad_s: gyro,
            accel_body_m_s2: Vector3::from(s.imu.accelerometer_m_s2.map(f64::from)),
            q_rad: core::array::from_fn(|i| f64::from(s.motor[i].q_rad)),
            dq_rad_s: core::array::from_fn(|i| f64::from(s.motor[i].dq_rad_s)),
            foot_force_n: s.foot_force.map(|c| (f64::from(c) - offset) * scale),
        });
        self.refresh(&m, joints, attitude);
        self.out.tick_s = f64::from(s.tick) * 1e-6;
    }

    fn refresh(&mut self, m: &Measurement, joints: PlanarJoints, attitude: Attitude3d) {
        let e = self.estimator.estimate();
        let c = self.estimator.contact;
        let j = joints.q_rad;
        let dj = joints.dq_rad_s;
        let p = e.base_position_m;
        let v = e.base_velocity_m_s;
        let q = QVec::from([p[0], p[1], m.pitch_rad, j[0], j[1], j[2], j[3]]);
        let qd = QVec::from([v[0], v[1], m.pitch_rate_rad_s, dj[0], dj[1], dj[2], dj[3]]);
        let poses = Poses::new(&self.model, &q);
        let twists = Twists::new(&self.model, &poses, &qd);
        let cen = Centroidal::new(&self.model, &poses, &twists, &qd);
        let mut force = [[0.0; 2]; 2];
        let mut stone = [-1; 2];
        for leg in Leg::ALL {
            let l = leg.index();
            if !c.contact[l] {
                continue;
            }
            let f = FootState::new(&self.model, &poses, &twists, leg);
            let jj = Matrix2::new(
                f.jacobian[(0, leg.hip_q())],
                f.jacobian[(0, leg.knee_q())],
                f.jacobian[(1, leg.hip_q())],
                f.jacobian[(1, leg.knee_q())],
            );
            // Joint torques of the pair balance the ground force: τ + Jᵀ F = 0.
            let tau = nalgebra::Vector2::new(
                a1_model::actuation::planar_torque_from_motor(joints.tau_est_n_m[2 * l]),
                a1_model::actuation::planar_torque_from_motor(joints.tau_est_n_m[2 * l + 1]),
            );
            if let Some(inv) = jj.transpose().try_inverse() {
                let fw = -(inv * tau);
                force[l] = [fw.x, fw.y];
            }
            let fx = e.foot_positions_m[l][0];
            stone[l] = self
                .cfg
                .stones
                .iter()
                .position(|s| fx >= s[0] && fx <= s[0] + s[1])
                .map_or(-1, |i| i as i32);
        }
        let lowest_top = self
            .cfg
            .stones
            .iter()
            .map(|s| s[2])
            .fold(f64::INFINITY, f64::min);
        let fallen = self.out.fallen
            || m.pitch_rad.abs() > std::f64::consts::FRAC_PI_2
            || (lowest_top.is_finite() && p[1] < lowest_top);
        self.out = BridgeOutputs {
            estimate: e,
            pitch_rad: m.pitch_rad,
            pitch_rate_rad_s: m.pitch_rate_rad_s,
            accel_body_m_s2: m.accel_body_m_s2,
            joints,
            contact: c.contact,
            contact_confidence: c.confidence,
            foot_force_sensor_n: m.foot_force_n,
            foot_force_n: force,
            stone,
            com_m: [cen.com_m.x, cen.com_m.y],
            com_velocity_m_s: [cen.com_vel_m_s.x, cen.com_vel_m_s.y],
            fallen,
            state_age_s: self.out.state_age_s,
            rtt_s: self.out.rtt_s,
            tick_s: self.out.tick_s,
            attitude,
            lateral: self.lateral.estimate(),
        };
    }

    /// The outputs before any state arrived (FMI initialization mode): the robot assumed
    /// standing level on its start stone in [`ASSUMED_STANDING_Q`], both feet loaded, at rest.
    pub fn assumed_start(cfg: &BridgeConfig, model: &PlanarModel) -> BridgeOutputs {
        let (link, _) = crate::transport::MemoryTransport::pair();
        let mut b = Bridge::new(cfg.clone(), *model, Box::new(link));
        let m = Measurement {
            dt_s: 0.0,
            pitch_rad: 0.0,
            pitch_rate_rad_s: 0.0,
            accel_body_m_s2: [0.0, model.gravity_m_s2],
            joint_angles_rad: ASSUMED_STANDING_Q,
            joint_rates_rad_s: [0.0; 4],
            foot_force_n: [cfg.estimator.force_on_n + 1.0; 2],
            joint_torques_n_m: [0.0; 4],
        };
        b.estimator.update(&m, cfg.start_x);
        let mut q = [0.0; MOTORS];
        for (k, angle) in ASSUMED_STANDING_Q.iter().enumerate() {
            let (r, l) = pair_motors(k);
            q[r] = *angle;
            q[l] = *angle;
        }
        b.lateral.update(&LateralMeasurement {
            dt_s: 0.0,
            rotation: Matrix3::identity(),
            gyro_rad_s: Vector3::zeros(),
            accel_body_m_s2: Vector3::new(0.0, 0.0, model.gravity_m_s2),
            q_rad: q,
            dq_rad_s: [0.0; MOTORS],
            foot_force_n: [0.5 * cfg.estimator.force_on_n + 1.0; 4],
        });
        let joints = PlanarJoints {
            q_rad: ASSUMED_STANDING_Q,
            ..PlanarJoints::default()
        };
        b.refresh(&m, joints, Attitude3d::default());
        b.out
    }

    /// Waits for the first state (sending damping commands every millisecond meanwhile, so the
    /// robot's own watchdog sees a live link), up to `connect_timeout`.
    pub fn connect(&mut self) -> Result<(), String> {
        let start = Instant::now();
        let timeout = Duration::from_secs_f64(self.cfg.connect_timeout_s);
        let mut next_send = start;
        loop {
            let now = Instant::now();
            if now >= next_send {
                self.send_damping()?;
                next_send = now + Duration::from_millis(1);
            }
            if self.receive()? {
                return Ok(());
            }
            if now - start > timeout {
                let link = self
                    .link
                    .lock()
                    .map_or("the link".to_string(), |l| l.describe());
                return Err(format!(
                    "no valid LowState on {link} within {:.3} s (is the robot, or a1-emulator, \
                     running? {} datagrams received, {} with a bad CRC, {} malformed)",
                    self.cfg.connect_timeout_s,
                    self.counters.received,
                    self.counters.crc_errors,
                    self.counters.malformed
                ));
            }
            std::thread::sleep(Duration::from_micros(200));
        }
    }

    fn stop(&mut self, reason: String) -> String {
        self.safety = Safety::Stopped(reason.clone());
        reason
    }

    fn limited(&mut self, cmd: &PlanarCommand) -> Result<PlanarCommand, String> {
        let l = self.cfg.limits;
        let mut out = *cmd;
        let mut clamped = false;
        let mut clamp = |v: &mut f64, lo: f64, hi: f64, what: &str, k: usize| {
            if !v.is_finite() {
                return Err(format!("non-finite {what}[{k}] = {v}"));
            }
            let c = v.clamp(lo, hi);
            clamped |= c != *v;
            *v = c;
            Ok(())
        };
        for k in 0..4 {
            let range = if k % 2 == 0 {
                l.hip_range_rad
            } else {
                l.knee_range_rad
            };
            clamp(&mut out.tau_n_m[k], -l.torque_n_m, l.torque_n_m, "tau", k)?;
            clamp(&mut out.q_des_rad[k], range[0], range[1], "q_des", k)?;
            clamp(
                &mut out.dq_des_rad_s[k],
                -l.speed_rad_s,
                l.speed_rad_s,
                "dq_des",
                k,
            )?;
            clamp(&mut out.kp_n_m_per_rad[k], 0.0, l.kp_max, "kp", k)?;
            clamp(&mut out.kd_n_m_s_per_rad[k], 0.0, l.kd_max, "kd", k)?;
        }
        if clamped {
            self.counters.limited_commands += 1;
        }
        Ok(out)
    }

    /// One communication step: send `cmd` (limited), receive the newest state, check the
    /// watchdog and the joint limits. `Err` is a stop (damping has been sent): the message
    /// says why; every later step fails the same way.
    pub fn step(&mut self, cmd: &PlanarCommand, e_stop: bool) -> Result<(), String> {
        if let Safety::Stopped(why) = &self.safety {
            let why = format!("robot stopped (damping): {why}");
            self.send_damping()?;
            self.receive()?;
            return Err(why);
        }
        if e_stop {
            self.send_damping()?;
            return Err(self.stop("emergency stop".into()));
        }
        let cmd = match self.limited(cmd) {
            Ok(c) => c,
            Err(e) => {
                self.send_damping()?;
                return Err(self.stop(format!("refused command: {e}")));
            }
        };
        self.send(LowCmd {
            motor: motor_commands(&cmd, self.cfg.abduction_kp, self.cfg.abduction_kd),
            ..LowCmd::default()
        })?;
        if !self.receive()? {
            self.counters.steps_without_state += 1;
        }
        let age = self
            .last_state_at
            .map_or(f64::INFINITY, |t| t.elapsed().as_secs_f64());
        self.out.state_age_s = age;
        if age > self.cfg.watchdog_s {
            self.watchdog_events += 1;
            self.send_damping()?;
            return Err(self.stop(format!(
                "link watchdog: no valid state for {:.1} ms (limit {:.1} ms); {} dropped with a \
                 bad CRC, {} out of order, {} duplicated",
                age * 1e3,
                self.cfg.watchdog_s * 1e3,
                self.counters.crc_errors,
                self.counters.out_of_order,
                self.counters.duplicates
            )));
        }
        let l = self.cfg.limits;
        let j = self.out.joints;
        for k in 0..4 {
            let range = if k % 2 == 0 {
                l.hip_range_rad
            } else {
                l.knee_range_rad
            };
            let q = j.q_rad[k];
            if q < range[0] - l.joint_limit_margin_rad || q > range[1] + l.joint_limit_margin_rad {
                self.send_damping()?;
                return Err(self.stop(format!(
                    "joint limit: joint {k} at {q:.3} rad, range [{:.3}, {:.3}] rad",
                    range[0], range[1]
                )));
            }
        }
        if j.abduction_max_rad > l.abduction_limit_rad {
            self.send_damping()?;
            return Err(self.stop(format!(
                "abduction limit: {:.3} rad, limit {:.3} rad",
                j.abduction_max_rad, l.abduction_limit_rad
            )));
        }
        Ok(())
    }
}

impl Bridge {
    /// Writes what an FMU state restores: estimator, counters, sequence numbers, safety.
    pub fn save(&self, out: &mut fmi2::export::Encoder) {
        for s in [self.estimator.snapshot(), self.lateral.snapshot()] {
            out.usize(s.len());
            for v in s {
                out.f64(v);
            }
        }
        let c = &self.counters;
        for v in [
            c.sent,
            c.received,
            c.accepted,
            c.crc_errors,
            c.malformed,
            c.duplicates,
            c.out_of_order,
            c.steps_without_state,
            c.limited_commands,
            self.watchdog_events,
        ] {
            out.u64(v);
        }
        out.u32(self.seq);
        out.bool(self.last_tick.is_some());
        out.u32(self.last_tick.unwrap_or(0));
        out.u32(self.last_echo);
        match &self.safety {
            Safety::Running => out.bool(false),
            Safety::Stopped(why) => {
                out.bool(true);
                out.str(why);
            }
        }
        out.bool(self.out.fallen);
    }

    /// Reads back [`Bridge::save`]. The link and the wall-clock times stay the live ones: a
    /// robot cannot be rewound.
    pub fn restore(
        &mut self,
        d: &mut fmi2::export::Decoder<'_>,
    ) -> Result<(), fmi2::export::DecodeError> {
        let n = d.usize()?;
        let mut s = Vec::with_capacity(n.min(Estimator::SNAPSHOT_LEN));
        for _ in 0..n {
            s.push(d.f64()?);
        }
        if !self.estimator.restore(&s) {
            return Err(d.error("estimator state of the wrong size"));
        }
        let n = d.usize()?;
        let mut s = Vec::with_capacity(n.min(LateralFilter::SNAPSHOT_LEN));
        for _ in 0..n {
            s.push(d.f64()?);
        }
        if !self.lateral.restore(&s) {
            return Err(d.error("lateral filter state of the wrong size"));
        }
        let mut v = [0u64; 10];
        for x in &mut v {
            *x = d.u64()?;
        }
        self.counters = LinkCounters {
            sent: v[0],
            received: v[1],
            accepted: v[2],
            crc_errors: v[3],
            malformed: v[4],
            duplicates: v[5],
            out_of_order: v[6],
            steps_without_state: v[7],
            limited_commands: v[8],
        };
        self.watchdog_events = v[9];
        self.seq = d.u32()?;
        let has_tick = d.bool()?;
        let tick = d.u32()?;
        self.last_tick = has_tick.then_some(tick);
        self.last_echo = d.u32()?;
        self.safety = if d.bool()? {
            Safety::Stopped(d.str()?.to_string())
        } else {
            Safety::Running
        };
        self.out.fallen = d.bool()?;
        Ok(())
    }
}
