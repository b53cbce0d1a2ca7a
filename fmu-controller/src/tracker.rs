//! The 1 kHz tracking law of Fig. 2: the scheduler's reference played back
//! into joint torques, per leg according to its role.
//!
//! * **Stance leg** (scheduled on the ground): (11),
//!   `τ_ff = Δτ_MPC + τ_d + τ_PD^joint`, with the joint PD (12) and
//!   `Δτ_MPC = −J_jᵀ (f*_MPC − f_d)` (10) at the current configuration
//!   ([`crate::feedforward`] explains the sign). `f*_MPC` and the `f_d` the MPC
//!   used are the MPC's last outputs, held between its ticks: the MPC asks for
//!   a *correction* of the reference force over its stage, so the correction is
//!   held while `τ_d` keeps following the gait at 1 kHz. The correction is only
//!   applied to a leg that is also measured in contact, and not at all with
//!   the MPC switched off (the paper's joint-PD-only baseline).
//! * **Swing leg** (in the air, away from a landing): `τ_d + τ_PD^joint`.
//! * **Landing leg** (from the start of the pre-landing configuration (2f)
//!   until its touchdown, and the rear leg of a landing until it is down): the
//!   Cartesian swing PD `J_fᵀ [K_p (p_f,d − p_f) + K_d (v_f,d − v_f)]` plus
//!   `τ_d`, driving the foot to its target on the stone. Along x the desired
//!   foot trajectory is the gait's own foot trajectory in the world, shifted so
//!   that it ends on the stone map's target (`p_f,d` "set at the beginning of a
//!   pre-landing configuration"); it stops at the target when the reference
//!   reaches its landing instant (a late touchdown waits there). Along z the
//!   desired foot is where the reference joint angles would put it on the
//!   measured trunk, so the leg keeps its pre-landing posture relative to the
//!   body: the stone height is unknown, and a world-z target would retract the
//!   leg above a lower stone instead of reaching for it.
//! * **Step-up floor** (a departure, [`StepClearance`]): from the take-off stone's
//!   front edge until just past the target stone's near edge the flying front
//!   foot is kept at least a clearance above the take-off foothold, by the
//!   Cartesian PD (the swing leg switches to it while the floor binds), so that it
//!   clears the edge of a stone higher than planned instead of meeting its face;
//!   the rear foot of a landing likewise stays above the front foothold (measured
//!   at the front touchdown) until it is past the landing stone's near edge.
//! * **Landing lead** (a departure, [`TrackerConfig::front_landing_lead_s`]): the
//!   landing front foot's desired x runs 30 ms ahead on the gait's foot trajectory, so
//!   it is over the target before the planned touchdown and comes down onto it. The
//!   stone height is unknown; a foot still travelling forward at touchdown lands short
//!   of its target by about the height error on a higher stone (and long on a lower
//!   one), and short under an unknown payload, whose flight is lower.
//! * **Rear landing follows the front** (a departure,
//!   [`TrackerConfig::rear_landing_follow`]): the rear foot of a landing aims halfway
//!   between its stone's target and one foot spacing behind where the front foot stands
//!   (measured; kept 5 cm inside the stone's rear edge), so that a short or long front landing does
//!   not leave the robot standing cramped or stretched for its next push-off.
//! * **Rear knee clearance** (a departure, [`TrackerConfig::rear_knee_clearance_m`]):
//!   after a step down of 7 cm or more (take-off and landing footholds both measured,
//!   so no stone height is assumed) the rear foot of a landing comes down at least 22 cm
//!   past the take-off stone's front edge, where its trailing knee would otherwise land.
//!
//! * **Stance torque waits for contact** (a departure,
//!   [`TrackerConfig::stance_torque_waits_for_contact`], off by default): the window of the rear
//!   leg's first stance knot opens half a knot (5 ms) before the planned rear touchdown, and
//!   the re-timing holds the reference there while it waits for a late one; its `τ_d` is the
//!   torque of a leg about to take the landing (the rear knees' jumps from 5 to 29 N m). On a
//!   leg still in the air it extends the knee at some 20 rad/s and drives the foot into the
//!   stone at 5 m/s instead of the 3–4 m/s the trunk's descent and rotation give it. On a rigid
//!   stone that costs nothing; on soft feet, which sink the further the faster they arrive
//!   (the 3D plant's: 4–5 cm), the shin beside the foot reaches the stone top. With the flag
//!   the landing leg keeps the last flight knot's torque (plus its Cartesian PD) until its foot
//!   is measured down.
//!
//! * **Rear landing reach** (a departure, [`TrackerConfig::rear_landing_reach_m`], 0 by
//!   default): from the front touchdown until the rear foot is down, the rear foot is aimed
//!   that far below where the reference posture puts it, so that it comes down earlier. After
//!   a front landing with the trunk pitched further nose down than planned (the 3D plant's
//!   jumps: 0.4–0.5 rad instead of 0.26) the front legs turn it nose up at 7–9 rad/s, and a
//!   rear hip that waits for the planned touchdown comes down at 3 m/s; a rear foot that
//!   reaches the stone some 20 ms earlier lands slower (about 3.8 instead of 4.3–5 m/s) and
//!   sinks less into soft feet. The rear floor over the stone's near edge still holds it up.
//!
//! * **Trunk impedance** (a departure, [`crate::impedance`]): between the MPC's 30 Hz
//!   solves the legs in stance and contact also push the trunk towards its reference
//!   height (upward only) and pitch, at 1 kHz, through the same `−J_jᵀ f` as (10).
//!
//! All torques are sagittal joint torques until [`crate::pd::motor_commands`]
//! halves them into per-motor commands and saturates them at ±33.5 N m.

use a1_model::{idx, A1Params, FootState, JointVec, Leg, PlanarModel, Poses, QVec, Twists};
use nalgebra::Vector2;

use crate::feedforward::{contact_point, joint_torques_for_reaction, mpc_compensation};
use crate::impedance::{trunk_forces, TrunkError, TrunkImpedance};
use crate::pd::{joint_pd, motor_commands, swing_pd, CartesianGains, JointGains, MotorCommands};
use crate::reference::{GaitPlayback, JointReference};
use crate::schedule::{GaitCommand, ScheduleError, ScheduleInput, ScheduleState, Scheduler};
use crate::slip::{SlipDetector, SlipSample};
use crate::srb::LegForces;
use crate::stones::{KnownStone, StoneMap};

/// Gains of the tracker (sagittal joint torques: both motors of a pair).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackerGains {
    /// Joint PD (12) of stance legs.
    pub stance: JointGains,
    /// Joint PD of swing legs.
    pub swing: JointGains,
    /// Cartesian PD of landing legs.
    pub cartesian: CartesianGains,
}

impl Default for TrackerGains {
    /// Per sagittal joint (twice the per-motor values): stance `K_p = 100 N m/rad`,
    /// `K_d = 12 N m s/rad`; swing `K_p = 120 N m/rad`, `K_d = 9 N m s/rad`; Cartesian
    /// `K_p = 3000 N/m`, `K_d = 30 N s/m` per sagittal foot pair. Tuned in closed loop with
    /// the plant (`examples/course.rs --sweep`, then `examples/montecarlo.rs` on random
    /// courses with unknown heights, payload and actuation latency): the stance stiffness is
    /// a compromise between tracking the gait's joint trajectory (softer legs let the landing
    /// impact push the body off the reference) and complying when the body is off it (a
    /// stiffer leg drives a foot off the ground after an early touchdown); the high stance
    /// damping absorbs a landing on a stone lower than planned; the swing damping keeps the
    /// retracted legs from ringing in flight, which disturbs the trunk pitch; the stiff
    /// Cartesian PD keeps a landing foot on its target and its knee off a stone edge when the
    /// stone is higher or lower than planned.
    /// Damping that high is only possible with the PD closed by the motor drivers
    /// ([`JointPdCommand`]): closed by the tracker across a 1 ms actuation delay, even a
    /// third of it (the former `K_d = 4`) destabilizes the legs.
    fn default() -> Self {
        Self {
            stance: JointGains {
                kp_n_m_per_rad: JointVec::repeat(100.0),
                kd_n_m_s_per_rad: JointVec::repeat(12.0),
            },
            swing: JointGains {
                kp_n_m_per_rad: JointVec::repeat(120.0),
                kd_n_m_s_per_rad: JointVec::repeat(9.0),
            },
            cartesian: CartesianGains {
                kp_n_per_m: Vector2::repeat(3000.0),
                kd_n_s_per_m: Vector2::repeat(30.0),
            },
        }
    }
}

/// Over this x distance past the take-off stone's front edge the step-up floor rises to its
/// height (m).
const FLOOR_RISE_M: f64 = 0.05;

/// How far past the landing stone's near edge the rear foot's floor starts to come down,
/// and over how much further x it is gone (m): the rear target is 6.7 cm past the edge.
const REAR_RELEASE_FROM_M: f64 = 0.02;
const REAR_RELEASE_OVER_M: f64 = 0.03;

/// The stone a jump leaves and the one it aims at, as the controller knows them.
fn stones_of(map: &StoneMap, stone: usize) -> Option<(KnownStone, KnownStone)> {
    let all = map.stones();
    Some((*all.get(stone)?, *all.get(stone + 1)?))
}

/// Tracker settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackerConfig {
    /// Gains.
    pub gains: TrackerGains,
    /// Apply `Δτ_MPC` (off: the paper's joint-PD-only baseline).
    pub mpc_enabled: bool,
    /// The landing front foot's world-z clearance floor for blind step-ups (`None`: the
    /// foot follows the reference posture all the way down, as before).
    pub step_clearance: Option<StepClearance>,
    /// How far ahead in time (s) the landing front foot's desired x runs on the gait's
    /// foot trajectory, so that it reaches the target's x before the planned touchdown and
    /// comes down onto it (0: the trajectory as planned). At the planned touchdown instant
    /// the foot is where the gait puts it, so the landing posture is the planned one; only
    /// a touchdown earlier or later than planned finds the foot nearer its target.
    pub front_landing_lead_s: f64,
    /// How far (0–1) the rear foot of a landing moves its target from the stone's rear
    /// target towards one foot spacing behind where the front foot stands (measured; 0: the
    /// stone's target, as before). After a front landing short of its target (a higher
    /// stone, a long jump, payload) the stone's target leaves the feet closer together than
    /// the gait stands, and the next push-off from that cramped stance is weak and pitched.
    pub rear_landing_follow: f64,
    /// Closest the moved rear target comes to the stone's rear edge (m); the stone's own
    /// target, 6.7 cm from the edge, is never moved back beyond it.
    pub rear_landing_edge_margin_m: f64,
    /// After a step down (see [`TrackerConfig::rear_knee_step_down_m`]) the rear foot of a
    /// landing comes down at least this far (m) past the front edge of the stone it took off
    /// from (0: off). The A1's rear knee trails its foot, by 16–20 cm in a landing
    /// compressed by payload; with a narrow gap it then meets the front corner of a higher
    /// take-off stone.
    pub rear_knee_clearance_m: f64,
    /// Step down (m, take-off foothold minus landing foothold, both measured) from which
    /// [`TrackerConfig::rear_knee_clearance_m`] applies.
    pub rear_knee_step_down_m: f64,
    /// The rear leg of a landing keeps the gait's last flight torque until its foot is down,
    /// instead of the stance torque `τ_d` its reference already plays (false: `τ_d` as
    /// scheduled, as before). See the module docs, "Stance torque waits for contact".
    pub stance_torque_waits_for_contact: bool,
    /// How far (m) below the posture's foot height the rear foot of a landing is aimed from
    /// the front touchdown on (0: the posture, as before). See the module docs, "Rear landing
    /// reach".
    pub rear_landing_reach_m: f64,
    /// The 1 kHz trunk impedance on the legs in contact ([`crate::impedance`]; `None`: the
    /// MPC's held correction alone, as in the paper).
    pub trunk_impedance: Option<TrunkImpedance>,
    /// The slip detector that switches the scheduler to its low-friction library
    /// ([`crate::slip`]; without such a library it never fires).
    pub slip: SlipDetector,
}

impl Default for TrackerConfig {
    fn default() -> Self {
        Self {
            gains: TrackerGains::default(),
            mpc_enabled: true,
            step_clearance: Some(StepClearance::default()),
            // 30 ms: longer leads land the front feet more accurately but lose courses
            // (docs/controller.md).
            front_landing_lead_s: 0.03,
            // Halfway, no nearer than 5 cm to the stone's rear edge: following fully or
            // three quarters lands the same, and the margin keeps the rear foot on the stone.
            rear_landing_follow: 0.5,
            rear_landing_edge_margin_m: 0.05,
            // 22 cm past the edge, from 7 cm of step down: clears the trailing knee of a
            // compressed landing without moving landings that step down less.
            rear_knee_clearance_m: 0.22,
            rear_knee_step_down_m: 0.07,
            stance_torque_waits_for_contact: false,
            rear_landing_reach_m: 0.0,
            trunk_impedance: Some(TrunkImpedance::default()),
            slip: SlipDetector::default(),
        }
    }
}

/// A floor under the flying front foot, in the world, so that it clears the front edge of
/// a stone higher than planned (the controller does not know stone heights, only their x
/// ranges).
///
/// The gaits are planned for level stones; from a stone lower than the next one by 12–16 cm
/// their front foot, coming down along a diagonal as the body flies on, can meet the next
/// stone's edge or face instead of its top (a touchdown off the stone: the run stops). The
/// floor keeps the foot at least `clearance_m` above the foot height planned for the landing
/// (the take-off stone's top, where the segment was anchored on the measured foothold) from
/// the take-off stone's front edge until the foot's desired x is `release_from_m` past the
/// target stone's near edge, then lowers it linearly to nothing over `release_over_m`.
/// Beyond that the foot follows the reference posture as before, free to reach down to a
/// lower stone. The floor is released early on purpose: held until the foot nears its
/// target, a contact on a higher stone is delayed towards the planned touchdown instant,
/// when the trunk is on its level-planned descent and the retracted leg's knee, below its
/// foot, meets the stone top (docs/controller.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepClearance {
    /// Height of the floor above the planned landing foot height (m).
    pub clearance_m: f64,
    /// How far past the target stone's near edge the floor starts to come down (m).
    pub release_from_m: f64,
    /// Over how much further x it comes down to nothing (m).
    pub release_over_m: f64,
    /// Height of the rear foot's floor above the front foothold while a landing's rear foot
    /// comes in over the stone's near edge (m; 0: none). After a step-up the rear foot,
    /// following the posture on a trunk the front touchdown stopped low, could catch that
    /// edge.
    pub rear_clearance_m: f64,
}

impl Default for StepClearance {
    /// 16 cm above the take-off foothold's foot centre (the foot sphere clears the edge of a
    /// stone up to 16 cm higher, the largest step between stones of U(−8, 8) cm), released
    /// from the near edge over 7 cm; the rear foot's floor 2 cm. Neighbouring heights and
    /// release points land about as many courses: the floor is not finely tuned.
    fn default() -> Self {
        Self {
            clearance_m: 0.16,
            release_from_m: 0.0,
            release_over_m: 0.07,
            rear_clearance_m: 0.02,
        }
    }
}

impl StepClearance {
    /// The floor's height above the planned landing foot height and its rate of change with
    /// the foot's x, `past_m` beyond the target stone's near edge; `None` once released.
    fn floor(&self, past_m: f64) -> Option<(f64, f64)> {
        let end = self.release_from_m + self.release_over_m;
        if past_m >= end {
            return None;
        }
        if past_m <= self.release_from_m || self.release_over_m <= 0.0 {
            return Some((self.clearance_m, 0.0));
        }
        let w = (end - past_m) / self.release_over_m;
        Some((
            self.clearance_m * w,
            -self.clearance_m / self.release_over_m,
        ))
    }
}

/// What the schedule depends on each sample: the robot's measurements, never the MPC's
/// forces, so the Tracker → MPC → Tracker chain is not an algebraic loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensed {
    /// `q` (m, rad), world frame.
    pub q: QVec,
    /// `q̇` (m/s, rad/s).
    pub qd: QVec,
    /// Contact flags `[front, rear]`.
    pub contact: [bool; 2],
    /// Measured sagittal joint torques (N m, both motors of a pair; the motors' torque
    /// estimates), for the slip detector. Zeros (not measured) never fire it.
    pub joint_torque_n_m: JointVec,
}

/// What the tracker measures each sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackerInput {
    /// `q` (m, rad), world frame.
    pub q: QVec,
    /// `q̇` (m/s, rad/s).
    pub qd: QVec,
    /// Contact flags `[front, rear]`.
    pub contact: [bool; 2],
    /// `f*_MPC` (N), the MPC's last output.
    pub mpc_force_n: LegForces,
    /// The `f_d` the MPC used for it (N).
    pub mpc_reference_force_n: LegForces,
}

/// The role of a leg this sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LegMode {
    /// On the ground: (11).
    Stance,
    /// In the air: joint PD.
    Swing,
    /// Landing: Cartesian PD to the target.
    Landing,
}

impl LegMode {
    /// Integer code for an FMU output: 0 stance, 1 swing, 2 landing.
    pub fn code(self) -> i32 {
        match self {
            LegMode::Stance => 0,
            LegMode::Swing => 1,
            LegMode::Landing => 2,
        }
    }
}

/// The joint PD part of a sample's torques, as setpoints and gains, for a motor driver that
/// closes the PD loop itself (the A1's motor boards do, at their own rate, from `LowCmd`'s
/// `q`, `dq`, `Kp`, `Kd` and `tau`): `τ = τ_ff + K_p (q_d − q) + K_d (q̇_d − q̇)`, all
/// sagittal (both motors of a pair).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointPdCommand {
    /// `τ_ff`: everything but the joint PD (N m, sagittal): the gait's `τ_d`, `Δτ_MPC` and
    /// the Cartesian PD of landing legs.
    pub feedforward_n_m: JointVec,
    /// `q_J,d` (rad).
    pub q_des_rad: JointVec,
    /// `q̇_J,d` (rad/s).
    pub qd_des_rad_s: JointVec,
    /// `K_p` per joint (N m/rad, sagittal); 0 for a landing leg.
    pub kp_n_m_per_rad: JointVec,
    /// `K_d` per joint (N m s/rad, sagittal); 0 for a landing leg.
    pub kd_n_m_s_per_rad: JointVec,
}

/// A [`JointPdCommand`] as each motor of a pair is told it: half the sagittal feed-forward
/// (saturated) and half the sagittal gains, the setpoints as they are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorPdCommand {
    /// `τ_ff` per motor, saturated at the motor limit.
    pub feedforward: MotorCommands,
    /// `q_d` (rad).
    pub q_des_rad: [f64; 4],
    /// `q̇_d` (rad/s).
    pub qd_des_rad_s: [f64; 4],
    /// `K_p` per motor (N m/rad).
    pub kp_n_m_per_rad: [f64; 4],
    /// `K_d` per motor (N m s/rad).
    pub kd_n_m_s_per_rad: [f64; 4],
}

impl JointPdCommand {
    /// The per-motor command for `robot`'s motors.
    pub fn per_motor(&self, robot: &A1Params) -> MotorPdCommand {
        let pair = a1_model::model::LEGS_PER_SAGITTAL_LEG;
        MotorPdCommand {
            feedforward: motor_commands(&self.feedforward_n_m, robot),
            q_des_rad: self.q_des_rad.into(),
            qd_des_rad_s: self.qd_des_rad_s.into(),
            kp_n_m_per_rad: (self.kp_n_m_per_rad / pair).into(),
            kd_n_m_s_per_rad: (self.kd_n_m_s_per_rad / pair).into(),
        }
    }

    /// The sagittal torque this command gives at the joint state `q`, `q̇`.
    pub fn torque_n_m(&self, q_rad: &JointVec, qd_rad_s: &JointVec) -> JointVec {
        self.feedforward_n_m
            + self.kp_n_m_per_rad.component_mul(&(self.q_des_rad - q_rad))
            + self
                .kd_n_m_s_per_rad
                .component_mul(&(self.qd_des_rad_s - qd_rad_s))
    }
}

/// The tracker's result at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackerOutput {
    /// Per-motor commands, saturated.
    pub motor: MotorCommands,
    /// Sagittal joint torques before saturation (N m).
    pub joint_torque_n_m: JointVec,
    /// `Δτ_MPC` as applied (N m).
    pub mpc_torque_n_m: JointVec,
    /// The reference played back.
    pub reference: JointReference,
    /// Role of `[front, rear]`.
    pub leg_mode: [LegMode; 2],
    /// Desired foot-centre positions of landing legs (m, world).
    pub foot_target_m: [Option<Vector2<f64>>; 2],
    /// What the MPC is told.
    pub command: GaitCommand,
    /// The same torques split into feed-forward and joint PD.
    pub joint_pd: JointPdCommand,
}

/// The tracker: scheduler plus law.
#[derive(Clone, Debug)]
pub struct Tracker {
    scheduler: Scheduler,
    config: TrackerConfig,
    model: PlanarModel,
    robot: A1Params,
}

/// Foot-sphere centres of `q` (m, world).
pub fn foot_centres(model: &PlanarModel, q: &QVec) -> [Vector2<f64>; 2] {
    let poses = Poses::new(model, q);
    [poses.foot(model, Leg::Front), poses.foot(model, Leg::Rear)]
}

impl Tracker {
    /// A tracker for the nominal A1 (the controller never sees the payload).
    pub fn new(scheduler: Scheduler, config: TrackerConfig) -> Self {
        Self {
            scheduler,
            config,
            model: PlanarModel::nominal(),
            robot: A1Params::nominal(),
        }
    }

    /// The scheduler.
    pub fn scheduler(&self) -> &Scheduler {
        &self.scheduler
    }

    /// The settings.
    pub fn config(&self) -> &TrackerConfig {
        &self.config
    }

    /// The nominal sagittal model the law computes with.
    pub fn model(&self) -> &PlanarModel {
        &self.model
    }

    fn schedule_input(&self, q: &QVec, contact: [bool; 2]) -> ScheduleInput {
        ScheduleInput {
            foot_m: foot_centres(&self.model, q),
            trunk_m: Vector2::new(q[idx::X], q[idx::Z]),
            contact,
        }
    }

    /// The schedule at the first sample.
    pub fn initial(&self, q: &QVec, contact: [bool; 2]) -> Result<ScheduleState, ScheduleError> {
        self.scheduler.initial(&self.schedule_input(q, contact))
    }

    /// The schedule `samples` samples after `prev`, given this sample's measurements. When the
    /// slip detector fires it latches [`ScheduleState::low_friction`] and switches the segment
    /// playing to the low-friction library ([`Scheduler::switch_segment_to_low_friction`]);
    /// every later segment comes from that library too.
    pub fn advance(
        &self,
        prev: &ScheduleState,
        sensed: &Sensed,
        samples: i64,
    ) -> Result<ScheduleState, ScheduleError> {
        let input = self.schedule_input(&sensed.q, sensed.contact);
        let mut s = self.scheduler.advance(prev, &input, samples)?;
        if !s.low_friction && self.scheduler.low_friction_library().is_some() {
            let stones = self.scheduler.stones();
            let r = self.model.geometry.foot_radius_m;
            let sample = SlipSample {
                q: &sensed.q,
                qd: &sensed.qd,
                contact: sensed.contact,
                on_top: input.foot_m.map(|f| stones.inside(f.x, r)),
                joint_torque_n_m: &sensed.joint_torque_n_m,
                dt_s: samples as f64 * self.scheduler.config().period_s,
            };
            s.low_friction = s.slip.observe(&self.config.slip, &self.model, &sample);
            if s.low_friction {
                // At once, not at the next touchdown: the slide is found 60–100 ms into a
                // push-off, and the rest of that push-off decides the landing.
                self.scheduler.switch_segment_to_low_friction(&mut s)?;
            }
        }
        Ok(s)
    }

    fn leg_modes(&self, s: &ScheduleState, t: f64, stance: [bool; 2]) -> [LegMode; 2] {
        if s.done {
            return [LegMode::Stance; 2];
        }
        let p = &s.segment.playback;
        let prelanding = p.prelanding_s().is_some_and(|t_pre| t >= t_pre);
        let mut modes = [LegMode::Stance; 2];
        for (l, mode) in modes.iter_mut().enumerate() {
            *mode = if stance[l] {
                LegMode::Stance
            } else if prelanding {
                LegMode::Landing
            } else {
                LegMode::Swing
            };
        }
        if let Some(t_rl) = p.rear_landing_s() {
            let waiting = self.scheduler.config().retime && !s.segment.rear_down;
            if t < t_rl || waiting {
                modes[1] = LegMode::Landing;
            }
        }
        modes
    }

    /// Desired position and velocity of a landing foot (world).
    fn landing_target(
        &self,
        s: &ScheduleState,
        t: f64,
        leg: Leg,
        q: &QVec,
        qd: &QVec,
        r: &JointReference,
    ) -> (Vector2<f64>, Vector2<f64>) {
        let seg = &s.segment;
        let p = &seg.playback;
        let stones = self.scheduler.stones();
        let o = seg.origin_m;
        let l = leg.index();
        // Along x: the reference foot trajectory in the world, shifted to end
        // on the target, held from its landing instant on.
        let (target, landing_t) = match (leg, p.rear_landing_s()) {
            (Leg::Rear, Some(t_rl)) if t < t_rl || !seg.rear_down => {
                (self.rear_landing_target(s, q), t_rl)
            }
            (Leg::Front, _) => (stones.front_target_m(seg.stone + 1), p.duration_s()),
            (Leg::Rear, _) => (stones.rear_target_m(seg.stone + 1), p.duration_s()),
        };
        let lead = match leg {
            Leg::Front => self.config.front_landing_lead_s,
            Leg::Rear => 0.0,
        };
        let t_x = t + lead;
        let now = p.knot_at(t_x.min(landing_t));
        let land = p.knot_at(landing_t);
        let planned_x = match (leg, landing_t < p.duration_s()) {
            // The rear foot of a jump lands in the next segment, `d` behind
            // the front one.
            (Leg::Rear, false) => o.x + land.foot_m[Leg::Front.index()].x - stones.foot_spacing_m(),
            _ => o.x + land.foot_m[l].x,
        };
        let shift = target.map_or(0.0, |x| x - planned_x);
        let x_d = o.x + now.foot_m[l].x + shift;
        let vx_d = if t_x < landing_t {
            now.foot_vel_m_s[l].x
        } else {
            0.0
        };
        // Along z: the reference posture on the measured trunk, kept above the step-up
        // floor.
        let hold = self.posture_foot(leg, q, qd, r);
        let (mut z_d, mut vz_d) = (hold.position.y, hold.velocity.y);
        // Rear landing reach: only in the landing of this segment, after the front touchdown.
        if let (Leg::Rear, Some(t_rl)) = (leg, p.rear_landing_s()) {
            if t < t_rl || !seg.rear_down {
                z_d -= self.config.rear_landing_reach_m;
            }
        }
        let floor = match leg {
            Leg::Front => self.front_floor(s, t, x_d, vx_d),
            Leg::Rear => self.rear_floor(s, t, x_d, vx_d),
        };
        if let Some((z_f, vz_f)) = floor {
            if z_f > z_d {
                (z_d, vz_d) = (z_f, vz_f);
            }
        }
        (Vector2::new(x_d, z_d), Vector2::new(vx_d, vz_d))
    }

    /// Target x of the rear foot of a landing ([`TrackerConfig::rear_landing_follow`]): the
    /// stone's rear target moved by that fraction towards one foot spacing behind the
    /// front foot (measured, on the ground: the rear foot of a landing comes down after the
    /// front), but not nearer the stone's rear edge than
    /// [`TrackerConfig::rear_landing_edge_margin_m`]. `None` without a stone.
    fn rear_landing_target(&self, s: &ScheduleState, q: &QVec) -> Option<f64> {
        let seg = &s.segment;
        let stones = self.scheduler.stones();
        let target = stones.rear_target_m(seg.stone)?;
        let w = self.config.rear_landing_follow;
        if w <= 0.0 {
            return Some(target);
        }
        let stone = stones.stones().get(seg.stone)?;
        let front = foot_centres(&self.model, q)[Leg::Front.index()].x;
        let spaced = front - stones.foot_spacing_m();
        let lowest = (stone.x_start_m + self.config.rear_landing_edge_margin_m).min(target);
        let x = (target + w * (spaced - target)).max(lowest);
        Some(x.max(self.rear_knee_floor(s).unwrap_or(f64::NEG_INFINITY)))
    }

    /// The least x of the rear foot of a landing that keeps its trailing knee off the front
    /// edge of the stone it took off from ([`TrackerConfig::rear_knee_clearance_m`]); `None`
    /// when the landing is not a step down or there is no such stone.
    fn rear_knee_floor(&self, s: &ScheduleState) -> Option<f64> {
        let seg = &s.segment;
        let c = self.config.rear_knee_clearance_m;
        let from = seg.takeoff_foothold_z_m?;
        if c <= 0.0 || from - seg.foothold_z_m() < self.config.rear_knee_step_down_m {
            return None;
        }
        let prev = self
            .scheduler
            .stones()
            .stones()
            .get(seg.stone.checked_sub(1)?)?;
        Some(prev.x_end_m() + c)
    }

    /// The gait's torque in the last knot window before its rear touchdown
    /// ([`TrackerConfig::stance_torque_waits_for_contact`]); `None` if the gait has no rear
    /// landing.
    fn rear_flight_torque(&self, p: &GaitPlayback) -> Option<JointVec> {
        let t_rl = p.rear_landing_s()?;
        Some(p.joint_reference((t_rl - p.dt_s()).max(0.0)).tau_n_m)
    }

    /// Where the reference joint angles put `leg`'s foot on the measured trunk (world).
    fn posture_foot(&self, leg: Leg, q: &QVec, qd: &QVec, r: &JointReference) -> FootState {
        let mut qh = *q;
        let mut vh = *qd;
        for j in 0..4 {
            qh[idx::JOINTS + j] = r.q_rad[j];
            vh[idx::JOINTS + j] = r.qd_rad_s[j];
        }
        let poses = Poses::new(&self.model, &qh);
        let twists = Twists::new(&self.model, &poses, &vh);
        FootState::new(&self.model, &poses, &twists, leg)
    }

    /// The step-up floor ([`StepClearance`]) under the front foot of a jump in flight, at
    /// desired foot x `x_m` moving at `vx_m_s`: world height and rate (m, m/s). `None`
    /// outside a flight, before the foot has left the take-off stone, or without a target.
    fn front_floor(&self, s: &ScheduleState, t: f64, x_m: f64, vx_m_s: f64) -> Option<(f64, f64)> {
        let c = self.config.step_clearance?;
        let seg = &s.segment;
        let p = &seg.playback;
        if t < p.takeoff_s()? {
            return None;
        }
        if !x_m.is_finite() {
            return None;
        }
        let (takeoff, target) = stones_of(self.scheduler.stones(), seg.stone)?;
        // Over its own stone the foot is as high as planned above a top the robot stands
        // on; the floor rises over the first centimetres past that stone's front edge, so
        // the target does not step.
        let (rise, drise_dx) = match (x_m - takeoff.x_end_m()) / FLOOR_RISE_M {
            u if u <= 0.0 => return None,
            u if u < 1.0 => (u, 1.0 / FLOOR_RISE_M),
            _ => (1.0, 0.0),
        };
        let (h, dh_dx) = c.floor(x_m - target.x_start_m)?;
        // The planned landing foot height: the gait frame's stone top (z = 0) is the take-off
        // stone's top, where the segment was anchored on the measured foothold.
        let z_land = seg.origin_m.y + p.last_knot().foot_m[Leg::Front.index()].y;
        let rate = dh_dx * rise + h * drise_dx;
        Some((z_land + h * rise, rate * vx_m_s))
    }

    /// The floor under the rear foot of a landing ([`StepClearance::rear_clearance_m`]): the
    /// front foothold's height plus the clearance until the foot's desired x `x_m` is
    /// [`REAR_RELEASE_FROM_M`] past the near edge of the stone the front feet landed on,
    /// released over [`REAR_RELEASE_OVER_M`]; world height and rate (m, m/s). The front
    /// foothold is measured (the segment is anchored on it at the front touchdown), so this
    /// is the stone's own height as the robot's kinematics found it, not a given one.
    fn rear_floor(&self, s: &ScheduleState, t: f64, x_m: f64, vx_m_s: f64) -> Option<(f64, f64)> {
        let c = self.config.step_clearance?;
        if c.rear_clearance_m <= 0.0 || !x_m.is_finite() {
            return None;
        }
        let seg = &s.segment;
        let p = &seg.playback;
        if t >= p.rear_landing_s()? && seg.rear_down {
            return None;
        }
        let stone = self.scheduler.stones().stones().get(seg.stone)?;
        let past = x_m - stone.x_start_m;
        let end = REAR_RELEASE_FROM_M + REAR_RELEASE_OVER_M;
        if past >= end {
            return None;
        }
        let foothold = seg.foothold_z_m();
        if past <= REAR_RELEASE_FROM_M {
            return Some((foothold + c.rear_clearance_m, 0.0));
        }
        let w = (end - past) / REAR_RELEASE_OVER_M;
        let rate = -c.rear_clearance_m / REAR_RELEASE_OVER_M * vx_m_s;
        Some((foothold + c.rear_clearance_m * w, rate))
    }

    /// The Cartesian target of a flying front foot that the swing leg's joint reference
    /// would put below the step-up floor: the posture's x, the floor's z.
    fn swing_lift(
        &self,
        s: &ScheduleState,
        t: f64,
        q: &QVec,
        qd: &QVec,
        r: &JointReference,
    ) -> Option<(Vector2<f64>, Vector2<f64>)> {
        self.config.step_clearance?;
        let hold = self.posture_foot(Leg::Front, q, qd, r);
        let (z_f, vz_f) = self.front_floor(s, t, hold.position.x, hold.velocity.x)?;
        (z_f > hold.position.y).then(|| {
            (
                Vector2::new(hold.position.x, z_f),
                Vector2::new(hold.velocity.x, vz_f),
            )
        })
    }

    /// The torques at this sample for schedule state `s` (from
    /// [`Tracker::advance`]).
    pub fn law(&self, s: &ScheduleState, input: &TrackerInput) -> TrackerOutput {
        let period = self.scheduler.config().period_s;
        let t = s.gait_time_s(period);
        let p = &s.segment.playback;
        let r = p.joint_reference(t);
        let (q, qd) = (&input.q, &input.qd);
        let qj = JointVec::from_fn(|j, _| q[idx::JOINTS + j]);
        let qdj = JointVec::from_fn(|j, _| qd[idx::JOINTS + j]);
        let mut modes = self.leg_modes(s, t, r.stance);
        // Before the pre-landing configuration the flying front leg plays its joint
        // reference, unless that would put the foot below the step-up floor: then it is a
        // landing leg whose Cartesian PD holds the posture's x and the floor.
        let lift = match modes[Leg::Front.index()] {
            LegMode::Swing => self.swing_lift(s, t, q, qd, &r),
            _ => None,
        };
        if lift.is_some() {
            modes[Leg::Front.index()] = LegMode::Landing;
        }
        let g = &self.config.gains;
        let stance_pd = joint_pd(&g.stance, &r.q_rad, &qj, &r.qd_rad_s, &qdj);
        let swing_pd_t = joint_pd(&g.swing, &r.q_rad, &qj, &r.qd_rad_s, &qdj);
        let poses = Poses::new(&self.model, q);
        // (10) Δτ_MPC = −J_jᵀ (f*_MPC − f_d).
        let delta = if self.config.mpc_enabled {
            mpc_compensation(
                &self.model,
                &poses,
                &input.mpc_force_n,
                &input.mpc_reference_force_n,
            )
        } else {
            JointVec::zeros()
        };
        // The trunk impedance's forces, through the same −J_jᵀ; none in the paper's
        // joint-PD-only baseline (MPC off).
        let impedance = self
            .config
            .trunk_impedance
            .filter(|_| self.config.mpc_enabled && !s.done);
        let trunk = match impedance {
            Some(gains) => {
                let on = [0, 1].map(|l| modes[l] == LegMode::Stance && input.contact[l]);
                let knot = p.knot_at(t);
                let error = TrunkError {
                    height_m: s.segment.origin_m.y + knot.q[idx::Z] - q[idx::Z],
                    height_rate_m_s: knot.v[idx::Z] - qd[idx::Z],
                    pitch_rad: q[idx::PITCH] - knot.q[idx::PITCH],
                    pitch_rate_rad_s: qd[idx::PITCH] - knot.v[idx::PITCH],
                };
                let span = contact_point(&self.model, &poses, Leg::Front).x
                    - contact_point(&self.model, &poses, Leg::Rear).x;
                let f = trunk_forces(&gains, &error, on, span);
                joint_torques_for_reaction(&self.model, &poses, &f)
            }
            None => JointVec::zeros(),
        };
        let mut tau = JointVec::zeros();
        let mut applied = JointVec::zeros();
        let mut targets = [None; 2];
        let mut pd = JointPdCommand {
            feedforward_n_m: JointVec::zeros(),
            q_des_rad: r.q_rad,
            qd_des_rad_s: r.qd_rad_s,
            kp_n_m_per_rad: JointVec::zeros(),
            kd_n_m_s_per_rad: JointVec::zeros(),
        };
        for leg in Leg::ALL {
            let l = leg.index();
            let (h, k) = (2 * l, 2 * l + 1);
            match modes[l] {
                LegMode::Stance => {
                    let on_ground = input.contact[l];
                    for j in [h, k] {
                        let d = if on_ground { delta[j] } else { 0.0 };
                        applied[j] = d;
                        // Zero unless the leg is in contact (`trunk_forces`).
                        let d = d + trunk[j];
                        tau[j] = r.tau_n_m[j] + stance_pd[j] + d;
                        pd.feedforward_n_m[j] = r.tau_n_m[j] + d;
                        pd.kp_n_m_per_rad[j] = g.stance.kp_n_m_per_rad[j];
                        pd.kd_n_m_s_per_rad[j] = g.stance.kd_n_m_s_per_rad[j];
                    }
                }
                LegMode::Swing => {
                    for j in [h, k] {
                        tau[j] = r.tau_n_m[j] + swing_pd_t[j];
                        pd.feedforward_n_m[j] = r.tau_n_m[j];
                        pd.kp_n_m_per_rad[j] = g.swing.kp_n_m_per_rad[j];
                        pd.kd_n_m_s_per_rad[j] = g.swing.kd_n_m_s_per_rad[j];
                    }
                }
                LegMode::Landing => {
                    let (p_d, v_d) = match (leg, lift) {
                        (Leg::Front, Some(lifted)) => lifted,
                        _ => self.landing_target(s, t, leg, q, qd, &r),
                    };
                    let c = swing_pd(&self.model, q, qd, leg, p_d, v_d, &g.cartesian);
                    let tau_d = match (self.config.stance_torque_waits_for_contact, leg) {
                        (true, Leg::Rear) if r.stance[l] && !input.contact[l] => {
                            self.rear_flight_torque(p).unwrap_or(r.tau_n_m)
                        }
                        _ => r.tau_n_m,
                    };
                    tau[h] = tau_d[h] + c[0];
                    tau[k] = tau_d[k] + c[1];
                    pd.feedforward_n_m[h] = tau[h];
                    pd.feedforward_n_m[k] = tau[k];
                    targets[l] = Some(p_d);
                }
            }
        }
        TrackerOutput {
            motor: motor_commands(&tau, &self.robot),
            joint_torque_n_m: tau,
            mpc_torque_n_m: applied,
            reference: r,
            leg_mode: modes,
            foot_target_m: targets,
            command: s.command(period),
            joint_pd: pd,
        }
    }
}
