//! In-process closed loop: the plant physics (`fmu_plant::Plant`), the 1 kHz
//! tracker and the 30 Hz MPC of this crate, with the timing of the
//! co-simulation master (exact rational rates, zero-order hold between ticks,
//! dependency order within a tick), but no FMI. Shared by the closed-loop
//! tests and the `course` example.
//!
//! Timing, as the master runs the SSD system `scenarios/a1_jumping`: the plant
//! and the tracker step every 1 ms; the MPC ticks at `k/30` s. A tick that
//! falls on a millisecond (every third, `k/30 = 100 k/3` ms) sees the plant and
//! tracker outputs of that instant; the others fall between milliseconds and
//! see the outputs held from the millisecond before. The tracker reads the
//! MPC's held outputs at each of its samples. With `resolve_on_touchdown`, the
//! MPC also solves at a tracker sample whose schedule sequence number changed
//! (the MPC FMU does this when stepped every 1 ms).
#![allow(dead_code)]

use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;

use a1_model::{idx, PlanarModel, Poses, QVec, Twists};
use fmu_controller::gait_mpc::{GaitMpc, GaitMpcSettings, MeasuredRobot};
use fmu_controller::schedule::{ScheduleState, Scheduler, SchedulerConfig};
use fmu_controller::srb::{LegForces, SrbState};
use fmu_controller::stones::StoneMap;
use fmu_controller::tracker::{Sensed, Tracker, TrackerConfig, TrackerInput};
use fmu_controller::Stage;
use fmu_plant::{InitialPose, MotorCommand, Plant, PlantConfig, Terrain};
use gaits::library::Library;

/// The course: the shared geometry of `a1_model::terrain` (the paper's distances and
/// heights, targets centred on 0.5 m stones, 1 m first and last stones).
pub use a1_model::terrain::{Course, FOOT_SPACING_M};

/// What the controller knows of a course.
pub trait KnownCourse {
    /// The stone map: x extents, not the heights.
    fn known(&self) -> StoneMap;
}

impl KnownCourse for Course {
    fn known(&self) -> StoneMap {
        StoneMap::new(&self.spans(), FOOT_SPACING_M, self.stone_length_m).expect("valid course")
    }
}

/// When the MPC solves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MpcTiming {
    /// At exactly `k/30` s, as the master runs the SSD system (module docs).
    Exact,
    /// At the first millisecond at or after `k/30` s, with that millisecond's inputs: the
    /// MPC FMU stepped every 1 ms by a single-rate master.
    MillisecondGrid,
}

/// One closed-loop experiment.
#[derive(Clone, Debug)]
pub struct RunConfig {
    pub course: Course,
    /// Payload on the trunk origin (kg), unknown to the controller.
    pub payload_kg: f64,
    /// Ground friction of the plant.
    pub ground_mu: f64,
    pub tracker: TrackerConfig,
    pub scheduler: SchedulerConfig,
    pub mpc: GaitMpcSettings,
    pub resolve_on_touchdown: bool,
    pub mpc_timing: MpcTiming,
    /// Initial trunk x (m); 0 puts the feet on their targets.
    pub initial_x_m: f64,
    /// The plant's internal step (s); the plant's default unless an experiment changes it.
    pub plant_step_s: f64,
    pub stop_time_s: f64,
    /// Stop simulating once the run has failed.
    pub stop_on_failure: bool,
    /// Record a trace row every this many milliseconds (0: none).
    pub trace_every_ms: u64,
    /// Record every MPC problem (state and horizon) posed, for the QP bench.
    pub record_qps: bool,
    /// Actuation latency (ms): the torques the tracker computes at `t` reach the plant at
    /// `t + latency` (what `latency` on the four Tracker → Plant connections does).
    pub actuation_latency_ms: usize,
    /// Sensing latency (ms): the controllers see the plant's outputs this old (a Jacobi-style
    /// master at a 1 ms step is 1 ms, also on the MPC's outputs).
    pub sensing_latency_ms: usize,
    /// The joint PD is closed by the motor drivers on the plant's current state (as the
    /// A1's motor boards do); only `τ_ff`, setpoints and gains pass the latency.
    pub motor_pd: bool,
    /// Noise on the plant's sensor outputs.
    pub sensor_noise: fmu_plant::SensorNoise,
    /// The low-friction library the slip detector switches to (`None`: no switch), as the
    /// controller FMUs load it from `resources/low_friction/`.
    pub low_friction: Option<Arc<Library>>,
    /// The slip detector reads the plant's measured motor torques (the FMUs'
    /// `tau_applied_*` → `tau_measured_*` connections); off, it reads zeros and never fires.
    pub measured_torques: bool,
    /// Standard deviation of white noise on each measured motor torque (N m, per motor; a
    /// real `tauEst` comes from the motor current), seeded by the course: deterministic.
    pub torque_noise_n_m: f64,
}

impl RunConfig {
    pub fn case(n: u32) -> Self {
        Self {
            course: Course::paper(n == 2),
            payload_kg: if n == 3 { 2.0 } else { 0.0 },
            ground_mu: 0.8,
            tracker: TrackerConfig::default(),
            scheduler: SchedulerConfig::default(),
            mpc: GaitMpcSettings::default(),
            resolve_on_touchdown: false,
            mpc_timing: MpcTiming::Exact,
            initial_x_m: 0.0,
            plant_step_s: fmu_plant::DEFAULT_INTERNAL_STEP_S,
            stop_time_s: 9.0,
            stop_on_failure: true,
            trace_every_ms: 0,
            record_qps: false,
            actuation_latency_ms: 0,
            sensing_latency_ms: 0,
            motor_pd: true,
            sensor_noise: fmu_plant::SensorNoise::default(),
            low_friction: Some(low_friction_library()),
            measured_torques: true,
            torque_noise_n_m: 0.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandingRecord {
    pub stone: usize,
    pub time_s: f64,
    pub front_error_m: f64,
    pub rear_error_m: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TraceRow {
    pub t: f64,
    pub q: [f64; 7],
    pub com: [f64; 2],
    pub com_ref: [f64; 2],
    pub pitch_ref: f64,
    pub contact: [bool; 2],
    pub mode: [i32; 2],
    pub tau: [f64; 4],
    pub f_mpc: [f64; 4],
    pub f_ref: [f64; 4],
    pub gait_t: f64,
    pub seq: u32,
    pub foot: [[f64; 2]; 2],
}

/// State error at a take-off: measured minus reference, `[CoM x, CoM z,
/// pitch, CoM vx, CoM vz, pitch rate]` (m, rad, m/s, rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TakeoffError {
    pub time_s: f64,
    pub error: [f64; 6],
}

#[derive(Clone, Debug, Default)]
pub struct RunResult {
    /// When the tracker's slip detector switched to the low-friction library, if it did.
    pub slip_at_s: Option<f64>,
    /// The friction coefficient each slide past the detector's distance revealed (fired or
    /// not), in order.
    pub slip_estimates: Vec<f64>,
    pub takeoffs: Vec<TakeoffError>,
    pub success: bool,
    pub failure: Option<(f64, String)>,
    pub landings: Vec<LandingRecord>,
    pub stones_landed: usize,
    pub max_motor_torque_n_m: f64,
    pub max_friction_ratio: f64,
    pub mpc_fallbacks: usize,
    pub mpc_solves: usize,
    pub solve_times_s: Vec<f64>,
    /// RMS over contact phases of CoM x, CoM z (m) and pitch (rad) errors.
    pub rms_com_x_m: f64,
    pub rms_com_z_m: f64,
    pub rms_pitch_rad: f64,
    pub standing_still: bool,
    pub simulated_s: f64,
    pub wall_s: f64,
    /// Wall time inside the plant, the tracker (schedule + law) and the MPC ticks (s).
    pub wall_plant_s: f64,
    pub wall_tracker_s: f64,
    pub wall_mpc_s: f64,
    pub trace: Vec<TraceRow>,
    /// The MPC problems posed, if recorded: `(x_t, horizon)`.
    pub qps: Vec<(SrbState, Vec<Stage>)>,
    pub final_q: [f64; 7],
    /// The tracker's own verdict: when it abandoned the jumps, and why.
    pub tracker_failure: Option<(f64, fmu_controller::schedule::Failure)>,
    /// The tracker's `done` at the end: standing on the last stone after every landing.
    pub tracker_finished: bool,
    /// The tracker's jump count at the end.
    pub tracker_jumps: u32,
}

/// The low-friction library the slip detector switches to (`gaits/library/low_friction`, as
/// the controller FMUs ship it).
pub fn low_friction_library() -> Arc<Library> {
    static L: std::sync::OnceLock<Arc<Library>> = std::sync::OnceLock::new();
    Arc::clone(L.get_or_init(|| {
        Arc::new(
            fmu_controller::resources::load_low_friction_library(&Library::default_dir())
                .expect("the low-friction library loads")
                .expect("gaits/library/low_friction exists"),
        )
    }))
}

pub fn library() -> Arc<Library> {
    Arc::new(
        // LIB_DIR: another library, for the examples' experiments with regenerated gaits.
        Library::load_dir(
            &std::env::var("LIB_DIR")
                .map_or_else(|_| Library::default_dir(), std::path::PathBuf::from),
            &a1_model::A1Params::nominal(),
        )
        .expect("the gait library loads"),
    )
}

fn robot_q(plant: &Plant) -> (QVec, QVec) {
    let st = plant.state();
    (st.q, st.qd)
}

/// Runs one experiment.
pub fn run(cfg: &RunConfig, library: &Arc<Library>) -> RunResult {
    let wall = Instant::now();
    let course = &cfg.course;
    let stones = course.stones();
    let terrain = Terrain::new(&stones).expect("valid terrain");
    let mut pc = PlantConfig::on(terrain);
    pc.params.payload.mass_kg = cfg.payload_kg;
    pc.contact.friction_coefficient = cfg.ground_mu;
    pc.sensor_noise = cfg.sensor_noise;
    pc.internal_step_s = cfg.plant_step_s;
    // Feet on their targets: the trunk origin midway between them.
    pc.initial = InitialPose {
        x_m: Some(cfg.initial_x_m),
        ..InitialPose::default()
    };
    let mut plant = Plant::new(pc).expect("valid plant");

    let mut scheduler = Scheduler::new(
        Arc::clone(library),
        PlanarModel::nominal(),
        course.known(),
        cfg.scheduler,
    )
    .expect("valid scheduler");
    let mut mpc = GaitMpc::new(Arc::clone(library), cfg.mpc).expect("valid MPC");
    if let Some(low) = &cfg.low_friction {
        scheduler = scheduler
            .with_low_friction(Arc::clone(low))
            .expect("the low-friction library matches");
        mpc = mpc.with_low_friction(Arc::clone(low));
    }
    let tracker = Tracker::new(scheduler, cfg.tracker);
    let model = PlanarModel::nominal();

    let mut res = RunResult::default();
    let period_ms = 1e-3;
    let steps = (cfg.stop_time_s / period_ms).round() as u64;
    let (mut mpc_force, mut mpc_ref) = (LegForces::zeros(), LegForces::zeros());
    let mut next_mpc: u64 = 0; // index k of the next MPC tick at k/30 s
    let mut state: Option<ScheduleState> = None;
    let mut prev_seq = 0;
    // Held values of the previous millisecond (what an MPC tick between
    // milliseconds sees).
    let mut held: Option<(MeasuredRobot, fmu_controller::schedule::GaitCommand)> = None;
    let mut prev_contact = [true, true];
    let mut current_stone = 0usize;
    let mut landed = [false, false];
    let mut pending: (f64, f64, f64) = (0.0, f64::NAN, f64::NAN);
    let (mut se_x, mut se_z, mut se_p, mut n_rms) = (0.0, 0.0, 0.0, 0u64);
    let last_stone = stones.len() - 1;
    // Delay lines: what the controllers sense, what the plant is actuated with, and the
    // MPC's outputs as the tracker sees them (the sensing latency applies to every input).
    let mut sensed: VecDeque<(MeasuredRobot, a1_model::JointVec)> = VecDeque::new();
    let mut noise = Gaussian::seeded(
        course
            .distances_m
            .iter()
            .fold(0x9e37_79b9_7f4a_7c15, |h: u64, d| {
                h.rotate_left(7) ^ d.to_bits()
            }),
    );
    let mut actuated: VecDeque<([f64; 4], fmu_controller::tracker::JointPdCommand)> =
        VecDeque::new();
    let mut mpc_seen: VecDeque<(LegForces, LegForces)> = VecDeque::new();

    for i in 0..=steps {
        let t = i as f64 * period_ms;
        let (q_true, qd_true) = robot_q(&plant);
        let out = plant.outputs();
        let contact_true = out.foot_contact;
        // What the controllers read: the plant's outputs, noise included.
        let (mut q_out, mut qd_out) = (q_true, qd_true);
        for k in 0..4 {
            q_out[idx::JOINTS + k] = out.joint_angles_rad[k];
            qd_out[idx::JOINTS + k] = out.joint_rates_rad_s[k];
        }
        // The motors' torque estimates, per sagittal pair.
        let tau_measured = if cfg.measured_torques {
            let mut tau = a1_model::JointVec::from(out.applied_motor_torques_n_m);
            if cfg.torque_noise_n_m > 0.0 {
                for t in tau.iter_mut() {
                    *t += cfg.torque_noise_n_m * noise.normal();
                }
            }
            tau * a1_model::model::LEGS_PER_SAGITTAL_LEG
        } else {
            a1_model::JointVec::zeros()
        };
        sensed.push_back((
            MeasuredRobot {
                q: q_out,
                qd: qd_out,
                contact: contact_true,
            },
            tau_measured,
        ));
        while sensed.len() > cfg.sensing_latency_ms + 1 {
            sensed.pop_front();
        }
        let (robot, joint_torque_n_m) = sensed[0];
        let (q, qd, contact) = (robot.q, robot.qd, robot.contact);

        // Tracker schedule at t (depends on the plant only).
        let clock = Instant::now();
        let s = match &state {
            None => tracker.initial(&q, contact),
            Some(prev) => tracker.advance(
                prev,
                &Sensed {
                    q,
                    qd,
                    contact,
                    joint_torque_n_m,
                },
                1,
            ),
        }
        .expect("schedule advances");
        if s.low_friction && res.slip_at_s.is_none() {
            res.slip_at_s = Some(t);
        }
        let previous = state.as_ref().and_then(|p| p.slip.friction_estimate);
        if let (Some(mu), true) = (s.slip.friction_estimate, state.is_some()) {
            if previous.map(f64::to_bits) != Some(mu.to_bits()) {
                res.slip_estimates.push(mu);
            }
        }
        let cmd = s.command(1e-3);
        res.wall_tracker_s += clock.elapsed().as_secs_f64();
        let clock = Instant::now();

        // MPC ticks due in (t − 1 ms, t].
        let mut solve = |robot: &MeasuredRobot,
                         cmd: &fmu_controller::schedule::GaitCommand,
                         res: &mut RunResult| {
            let o = mpc.tick(robot, cmd).expect("MPC tick");
            if cfg.record_qps {
                res.qps.push((mpc.measure(robot).0, mpc.stages().to_vec()));
            }
            res.mpc_solves += 1;
            res.mpc_fallbacks += usize::from(o.fallback);
            if o.iterations > 0 {
                res.solve_times_s.push(o.solve_time_s);
            }
            for leg in 0..2 {
                let (fx, fz) = (o.force_n[2 * leg], o.force_n[2 * leg + 1]);
                if fz > 1.0 {
                    res.max_friction_ratio = res.max_friction_ratio.max((fx / fz).abs());
                }
            }
            (o.force_n, o.reference_force_n)
        };
        // Tick k is at k/30 s = 100k/3 ms: due by millisecond i when 100k <= 3i, exactly on
        // it when 100k = 3i.
        while 100 * next_mpc <= 3 * i {
            let on_time = 100 * next_mpc == 3 * i;
            let (r, c) = match (on_time, cfg.mpc_timing, held) {
                (false, MpcTiming::Exact, Some(h)) => h,
                _ => (robot, cmd),
            };
            (mpc_force, mpc_ref) = solve(&r, &c, &mut res);
            next_mpc += 1;
        }
        if cfg.resolve_on_touchdown && state.is_some() && cmd.seq != prev_seq {
            (mpc_force, mpc_ref) = solve(&robot, &cmd, &mut res);
        }
        prev_seq = cmd.seq;
        res.wall_mpc_s += clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        mpc_seen.push_back((mpc_force, mpc_ref));
        while mpc_seen.len() > cfg.sensing_latency_ms + 1 {
            mpc_seen.pop_front();
        }
        let input = TrackerInput {
            q,
            qd,
            contact,
            mpc_force_n: mpc_seen[0].0,
            mpc_reference_force_n: mpc_seen[0].1,
        };
        let o = tracker.law(&s, &input);
        res.wall_tracker_s += clock.elapsed().as_secs_f64();

        // Evaluation (the orchestrator's rules).
        for m in o.motor.motor_torque_n_m.iter() {
            res.max_motor_torque_n_m = res.max_motor_torque_n_m.max(m.abs());
        }
        if res.failure.is_none() {
            if out.collision {
                res.failure = Some((t, format!("collision: {}", colliding(&plant))));
            } else if out.fallen {
                res.failure = Some((t, "fell".into()));
            }
        }
        if i > 0 && res.failure.is_none() {
            for foot in 0..2 {
                if !contact_true[foot] || prev_contact[foot] {
                    continue;
                }
                let st = out.foot_stone_index[foot];
                let next = current_stone + 1;
                if st < 0 {
                    res.failure = Some((
                        t,
                        format!("foot {foot} touched down off the stones (next {next})"),
                    ));
                    break;
                }
                let st = st as usize;
                if st == current_stone {
                    continue;
                }
                if st != next {
                    res.failure = Some((
                        t,
                        format!("foot {foot} landed on stone {st}, expected {next}"),
                    ));
                    break;
                }
                landed[foot] = true;
                let ci = st;
                let x = out.foot_positions_m[foot][0];
                if foot == 0 {
                    pending.0 = t;
                    pending.1 = x - course.front_target(ci);
                } else {
                    pending.2 = x - course.rear_target(ci);
                }
            }
            if landed == [true, true] {
                current_stone += 1;
                res.landings.push(LandingRecord {
                    stone: current_stone,
                    time_s: pending.0,
                    front_error_m: pending.1,
                    rear_error_m: pending.2,
                });
                landed = [false, false];
            }
        }
        prev_contact = contact_true;

        // Tracking error over contact phases of the jumps.
        let seg = &s.segment;
        let gt = s.gait_time_s(1e-3);
        let stance = seg.playback.stance_at(gt);
        let in_contact_phase = !s.done && seg.ticks >= 0 && (stance[0] || stance[1]);
        let (q, qd) = (&q_true, &qd_true);
        let poses = Poses::new(&model, q);
        let twists = Twists::new(&model, &poses, qd);
        let com = a1_model::Centroidal::new(&model, &poses, &twists, qd).com_m;
        let k = seg.playback.knot_at(gt);
        let com_ref = k.com_m + seg.origin_m;
        if let Some(t_to) = seg.playback.takeoff_s() {
            let prev_t = gt - 1e-3;
            if seg.ticks >= 0 && prev_t < t_to - 1e-9 && gt >= t_to - 1e-9 {
                let c = a1_model::Centroidal::new(&model, &poses, &twists, qd);
                res.takeoffs.push(TakeoffError {
                    time_s: t,
                    error: [
                        c.com_m.x - com_ref.x,
                        c.com_m.y - com_ref.y,
                        q[idx::PITCH] - k.q[idx::PITCH],
                        c.com_vel_m_s.x - k.com_vel_m_s.x,
                        c.com_vel_m_s.y - k.com_vel_m_s.y,
                        qd[idx::PITCH] - k.v[idx::PITCH],
                    ],
                });
            }
        }
        if in_contact_phase && res.failure.is_none() {
            se_x += (com.x - com_ref.x).powi(2);
            se_z += (com.y - com_ref.y).powi(2);
            se_p += (q[idx::PITCH] - k.q[idx::PITCH]).powi(2);
            n_rms += 1;
        }
        if cfg.trace_every_ms > 0 && i % cfg.trace_every_ms == 0 {
            res.trace.push(TraceRow {
                t,
                q: q_true.into(),
                com: com.into(),
                com_ref: com_ref.into(),
                pitch_ref: k.q[idx::PITCH],
                contact,
                mode: [o.leg_mode[0].code(), o.leg_mode[1].code()],
                tau: o.motor.motor_torque_n_m.into(),
                f_mpc: mpc_force.into(),
                f_ref: mpc_ref.into(),
                gait_t: gt,
                seq: cmd.seq,
                foot: out.foot_positions_m,
            });
        }
        if res.tracker_failure.is_none() {
            res.tracker_failure = s.failure.map(|f| (t, f));
        }
        res.tracker_finished = s.finished();
        res.tracker_jumps = s.jumps;
        held = Some((robot, cmd));
        state = Some(s);

        if cfg.stop_on_failure && res.failure.is_some() {
            res.simulated_s = t;
            break;
        }
        if i == steps {
            res.simulated_s = t;
            break;
        }
        actuated.push_back((o.motor.motor_torque_n_m.into(), o.joint_pd));
        while actuated.len() > cfg.actuation_latency_ms + 1 {
            actuated.pop_front();
        }
        // What the plant's motors are told, as the tracker FMU sends it.
        let command = if cfg.motor_pd {
            let m = actuated[0].1.per_motor(&a1_model::A1Params::nominal());
            MotorCommand {
                torque_n_m: m.feedforward.motor_torque_n_m.into(),
                q_des_rad: m.q_des_rad,
                qd_des_rad_s: m.qd_des_rad_s,
                kp_n_m_per_rad: m.kp_n_m_per_rad,
                kd_n_m_s_per_rad: m.kd_n_m_s_per_rad,
            }
        } else {
            MotorCommand::torque(actuated[0].0)
        };
        let clock = Instant::now();
        let stepped = plant.do_step_command(period_ms, &command);
        res.wall_plant_s += clock.elapsed().as_secs_f64();
        if let Err(e) = stepped {
            res.failure = Some((t, format!("plant: {e}")));
            res.simulated_s = t;
            break;
        }
    }
    let out = plant.outputs();
    res.final_q = plant.state().q.into();
    res.stones_landed = current_stone;
    res.standing_still = out.foot_contact == [true, true]
        && out.foot_stone_index == [last_stone as i32, last_stone as i32]
        && out.base_velocity_m_s[0].hypot(out.base_velocity_m_s[1]) < 0.05
        && out.base_pitch_rate_rad_s.abs() < 0.2;
    if res.failure.is_none() {
        if res.stones_landed < course.distances_m.len() {
            res.failure = Some((
                res.simulated_s,
                format!(
                    "ended after {} of {} stones",
                    res.stones_landed,
                    course.distances_m.len()
                ),
            ));
        } else if !res.standing_still {
            res.failure = Some((res.simulated_s, "not standing still at the end".into()));
        }
    }
    res.success = res.failure.is_none();
    if n_rms > 0 {
        let n = n_rms as f64;
        res.rms_com_x_m = (se_x / n).sqrt();
        res.rms_com_z_m = (se_z / n).sqrt();
        res.rms_pitch_rad = (se_p / n).sqrt();
    }
    res.wall_s = wall.elapsed().as_secs_f64();
    res
}

/// Standard normal draws from a seeded xorshift64* generator (Box–Muller), for the
/// harness's torque-noise experiment.
struct Gaussian(u64);

impl Gaussian {
    fn seeded(seed: u64) -> Self {
        Self(seed.max(1))
    }

    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        // 53 random bits in (0, 1].
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// Which non-foot contact points are (nearly) touching the terrain: a description for a
/// failure message.
fn colliding(plant: &Plant) -> String {
    let model = plant.model();
    let poses = Poses::new(model, &plant.state().q);
    let terrain = &plant.config().terrain;
    let mut hits = Vec::new();
    for cp in plant.contact_points() {
        if matches!(cp.kind, fmu_plant::plant::PointKind::Foot(_)) {
            continue;
        }
        let p = poses.point(cp.body, cp.local_m);
        let near = terrain.stones_in(p.x - cp.radius_m, p.x + cp.radius_m);
        let top = terrain.stones()[near]
            .iter()
            .map(|s| s.top_z_m)
            .fold(f64::NEG_INFINITY, f64::max);
        if p.y - cp.radius_m < top + 0.005 {
            hits.push(format!("{:?} at ({:.3}, {:.3})", cp.kind, p.x, p.y));
        }
    }
    if hits.is_empty() {
        "knee, hip or trunk (none within 5 mm now)".into()
    } else {
        hits.join(", ")
    }
}

/// A short report of a run.
pub fn report(name: &str, r: &RunResult) -> String {
    let errs: Vec<String> = r
        .landings
        .iter()
        .map(|l| format!("{:+.1}", 100.0 * l.front_error_m))
        .collect();
    let rear: Vec<String> = r
        .landings
        .iter()
        .map(|l| format!("{:+.1}", 100.0 * l.rear_error_m))
        .collect();
    let mut med = r.solve_times_s.clone();
    med.sort_by(f64::total_cmp);
    let pct = |p: f64| {
        if med.is_empty() {
            f64::NAN
        } else {
            med[((med.len() - 1) as f64 * p).round() as usize] * 1e3
        }
    };
    let to: Vec<String> = r
        .takeoffs
        .iter()
        .map(|e| {
            format!(
                "[{:+.1} {:+.1} cm {:+.1} deg {:+.2} {:+.2} m/s {:+.2} rad/s]",
                100.0 * e.error[0],
                100.0 * e.error[1],
                e.error[2].to_degrees(),
                e.error[3],
                e.error[4],
                e.error[5]
            )
        })
        .collect();
    format!(
        "{name}: success {} ({}), stones {}/{}\n  take-off errors: {}\n  front landing errors (cm): [{}]\n  rear landing errors (cm): [{}]\n  RMS over contact phases: CoM x {:.2} cm, CoM z {:.2} cm, pitch {:.2} deg\n  max |motor torque| {:.2} N m, max |Fx/Fz| {:.3}, MPC solves {} (fallbacks {}), solve median {:.3} ms p99 {:.3} ms\n  simulated {:.2} s in {:.2} s wall ({:.0}x real time): plant {:.3} s, tracker {:.3} s, MPC {:.3} s",
        r.success,
        r.failure
            .as_ref()
            .map_or("ok".to_string(), |(t, w)| format!("t = {t:.3} s: {w}")),
        r.stones_landed,
        10,
        to.join(" "),
        errs.join(", "),
        rear.join(", "),
        100.0 * r.rms_com_x_m,
        100.0 * r.rms_com_z_m,
        r.rms_pitch_rad.to_degrees(),
        r.max_motor_torque_n_m,
        r.max_friction_ratio,
        r.mpc_solves,
        r.mpc_fallbacks,
        pct(0.5),
        pct(0.99),
        r.simulated_s,
        r.wall_s,
        r.simulated_s / r.wall_s.max(1e-9),
        r.wall_plant_s,
        r.wall_tracker_s,
        r.wall_mpc_s,
    )
}

/// The environment variable `name` as a number, if it is set to one.
fn env_f64(name: &str) -> Option<f64> {
    std::env::var(name).ok().and_then(|v| v.parse::<f64>().ok())
}

/// Whether the environment variable `name` is set (to anything).
fn env_flag(name: &str) -> bool {
    std::env::var(name).is_ok()
}

/// `*slot = $name` when the variable is set to a number.
fn set(name: &str, slot: &mut f64) {
    if let Some(v) = env_f64(name) {
        *slot = v;
    }
}

/// Tuning overrides from the environment (names as in the FMU parameters), for the
/// examples' parameter scans.
pub fn env_overrides(cfg: &mut RunConfig) {
    if env_flag("RESOLVE") {
        cfg.resolve_on_touchdown = true;
    }
    if env_flag("TRACKER_PD") {
        cfg.motor_pd = false;
    }
    if env_flag("NO_RECENTRE") {
        cfg.scheduler.recentre_stop = false;
    }
    if env_flag("MPC_OFF") {
        cfg.tracker.mpc_enabled = false;
    }
    if env_flag("NO_SLIP") {
        cfg.low_friction = None;
    }
    set("SLIP_DIST", &mut cfg.tracker.slip.distance_m);
    set("SLIP_SETTLE", &mut cfg.tracker.slip.settle_s);
    set("SLIP_FZ", &mut cfg.tracker.slip.min_load_n);
    set("SLIP_MU", &mut cfg.tracker.slip.max_friction);
    set("SLIP_MEMORY", &mut cfg.tracker.slip.memory_s);
    set("TAU_NOISE", &mut cfg.torque_noise_n_m);
    set("SLIP_CONE", &mut cfg.mpc.low_friction_mu);
    if env_flag("NO_STEP_CLEAR") {
        cfg.tracker.step_clearance = None;
    }
    set("FALL_DROP", &mut cfg.scheduler.fall_drop_m);
    set("RECOVER", &mut cfg.scheduler.recover_short_m);
    set("TD_WINDOW", &mut cfg.scheduler.touchdown_window_s);
    set("WAIT", &mut cfg.scheduler.max_rear_wait_s);
    set("FRONT_LEAD", &mut cfg.tracker.front_landing_lead_s);
    if env_flag("NO_TRUNK_IMPEDANCE") {
        cfg.tracker.trunk_impedance = None;
    }
    if let Some(t) = cfg.tracker.trunk_impedance.as_mut() {
        set("TI_K", &mut t.kp_height_n_per_m);
        set("TI_D", &mut t.kd_height_n_s_per_m);
        set("TI_MAX", &mut t.max_force_n);
        set("TI_KP", &mut t.kp_pitch_n_m_per_rad);
        set("TI_DP", &mut t.kd_pitch_n_m_s_per_rad);
    }
    set("REAR_FOLLOW", &mut cfg.tracker.rear_landing_follow);
    set("REAR_MARGIN", &mut cfg.tracker.rear_landing_edge_margin_m);
    set("KNEE_CLEAR", &mut cfg.tracker.rear_knee_clearance_m);
    set("KNEE_STEP", &mut cfg.tracker.rear_knee_step_down_m);
    if let Some(c) = cfg.tracker.step_clearance.as_mut() {
        set("STEP_CLEAR", &mut c.clearance_m);
        set("STEP_RELEASE_FROM", &mut c.release_from_m);
        set("STEP_RELEASE_OVER", &mut c.release_over_m);
        set("REAR_CLEAR", &mut c.rear_clearance_m);
    }
    // Gains: one value for every joint (or both axes).
    let g = &mut cfg.tracker.gains;
    for (name, slot) in [
        ("KP_STANCE", &mut g.stance.kp_n_m_per_rad),
        ("KD_STANCE", &mut g.stance.kd_n_m_s_per_rad),
        ("KP_SWING", &mut g.swing.kp_n_m_per_rad),
        ("KD_SWING", &mut g.swing.kd_n_m_s_per_rad),
    ] {
        if let Some(v) = env_f64(name) {
            *slot = nalgebra::Vector4::repeat(v);
        }
    }
    for (name, slot) in [
        ("KP_CART", &mut g.cartesian.kp_n_per_m),
        ("KD_CART", &mut g.cartesian.kd_n_s_per_m),
    ] {
        if let Some(v) = env_f64(name) {
            *slot = nalgebra::Vector2::repeat(v);
        }
    }
    let weights = [
        "SIG_POS",
        "SIG_PITCH",
        "SIG_VEL",
        "SIG_RATE",
        "SIG_F",
        "TERMINAL",
        "START_SIG_RATE",
    ];
    if weights.iter().any(|n| env_f64(n).is_some()) {
        // Defaults of `GaitMpcSettings::default`.
        let s = [
            env_f64("SIG_POS").unwrap_or(0.02),
            env_f64("SIG_PITCH").unwrap_or(0.2),
            env_f64("SIG_VEL").unwrap_or(0.1),
            env_f64("SIG_RATE").unwrap_or(1.4),
            env_f64("SIG_F").unwrap_or(72.0),
        ];
        let w = fmu_controller::StageWeights::bryson(s[0], s[1], s[2], s[3], s[4]);
        let rate =
            env_f64("START_SIG_RATE").unwrap_or(fmu_controller::gait_mpc::START_SIGMA_PITCH_RATE);
        let start = fmu_controller::StageWeights::bryson(s[0], s[1], s[2], rate, s[4]);
        let factor = env_f64("TERMINAL").unwrap_or(3.0);
        cfg.mpc.plan.weights = w;
        cfg.mpc.plan.terminal_weights = w.scaled(factor);
        cfg.mpc.start_weights = [start, start.scaled(factor)];
    }
    set("MPC_MU", &mut cfg.mpc.plan.limits.friction_coefficient);
    // An oracle for a friction estimate: the MPC's cone this far below the ground's μ (at
    // most the library's 0.6).
    if let Some(m) = env_f64("MPC_MU_ORACLE") {
        cfg.mpc.plan.limits.friction_coefficient = (cfg.ground_mu - m).min(0.6);
    }
    set("FZ_MAX", &mut cfg.mpc.plan.limits.fz_max_n);
    if let Some(v) = env_f64("STAGES") {
        cfg.mpc.plan.stages = v as usize;
        cfg.mpc.solver.stages = v as usize;
    }
    set("JOINT_NOISE", &mut cfg.sensor_noise.joint_angle_std_rad);
    set(
        "JOINT_RATE_NOISE",
        &mut cfg.sensor_noise.joint_rate_std_rad_s,
    );
    set("MU", &mut cfg.ground_mu);
    set("PAYLOAD", &mut cfg.payload_kg);
    set("X0", &mut cfg.initial_x_m);
    set("PLANT_DT", &mut cfg.plant_step_s);
}
