//! `A1Bridge`: the bridge as an FMI 2.0 co-simulation FMU.
//!
//! The interface is `modelDescription/A1Bridge.xml`: every input and output of A1Plant, plus
//! the bridge's parameters and diagnostic locals. Until fmi2ExitInitializationMode the outputs
//! are the assumed standing start ([`Bridge::assumed_start`]); fmi2ExitInitializationMode opens
//! the UDP socket and waits for the first valid state (`connect_timeout`), which then defines
//! them; each fmi2DoStep sends the
//! command and takes the newest state; a stop (watchdog, limit, emergency stop) makes the step
//! return fmi2Discard with the reason, logged through the master's logger.
//!
//! FMU states (get/set, serialize) hold the inputs, parameters, the estimator, the counters and
//! the safety state; restoring one cannot rewind the robot, so it is only meaningful to retry
//! the bridge's own computation (a master's rollback of a bridge run is not a replay).

use std::collections::BTreeMap;

use a1_model::{A1Params, PlanarModel};
use fmi2::export::{
    Decode, DecodeError, Decoder, Encoder, InstantiateContext, Logger, Model, StepError,
};
use fmi2::vars::{Causality, VarType};

use crate::bridge::{Bridge, BridgeConfig, BridgeOutputs, Limits, LinkCounters, Safety};
use crate::estimator::EstimatorParams;
use crate::mapping::PlanarCommand;
use crate::transport::UdpTransport;

pub(crate) mod md {
    include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
}
use md::Inputs;
pub use md::{vr, MODEL_INFO, VARIABLES};

/// Stones the map can hold (the `stone[i]` array of the XML).
pub const STONE_CAPACITY: usize = md::array_len::STONE;
const STONE_FIELDS: u32 = 3;

/// The planar command the motor-command inputs hold (per motor, `a1_model::idx` joint order).
fn command(i: &Inputs) -> PlanarCommand {
    PlanarCommand {
        tau_n_m: [
            i.tau_front_hip,
            i.tau_front_knee,
            i.tau_rear_hip,
            i.tau_rear_knee,
        ],
        q_des_rad: [
            i.q_des_front_hip,
            i.q_des_front_knee,
            i.q_des_rear_hip,
            i.q_des_rear_knee,
        ],
        dq_des_rad_s: [
            i.dq_des_front_hip,
            i.dq_des_front_knee,
            i.dq_des_rear_hip,
            i.dq_des_rear_knee,
        ],
        kp_n_m_per_rad: [
            i.kp_front_hip,
            i.kp_front_knee,
            i.kp_rear_hip,
            i.kp_rear_knee,
        ],
        kd_n_m_s_per_rad: [
            i.kd_front_hip,
            i.kd_front_knee,
            i.kd_rear_hip,
            i.kd_rear_knee,
        ],
    }
}

fn is_real_parameter(r: u32) -> bool {
    VARIABLES
        .iter()
        .any(|v| v.vr == r && v.var_type == VarType::Real && v.causality == Causality::Parameter)
}

/// One A1Bridge instance.
#[derive(Clone)]
pub struct A1BridgeFmu {
    /// Real parameters by value reference (the glue applies the XML's start values).
    reals: BTreeMap<u32, f64>,
    stone_count: i32,
    init_on_first_stone: bool,
    e_stop: bool,
    robot_address: String,
    local_address: String,
    inputs: Inputs,
    bridge: Option<Bridge>,
    logger: Logger,
}

impl A1BridgeFmu {
    fn p(&self, r: u32) -> f64 {
        self.reals.get(&r).copied().unwrap_or(f64::NAN)
    }

    /// The bridge configuration the parameters describe; errors name the parameter.
    pub fn config(&self) -> Result<BridgeConfig, String> {
        let count = usize::try_from(self.stone_count)
            .ok()
            .filter(|&n| (1..=STONE_CAPACITY).contains(&n))
            .ok_or_else(|| {
                format!(
                    "parameter 'stone_count' = {} must be between 1 and {STONE_CAPACITY}",
                    self.stone_count
                )
            })?;
        let stones = (0..count as u32)
            .map(|i| {
                let at = vr::STONE_0_X + STONE_FIELDS * i;
                [self.p(at), self.p(at + 1), self.p(at + 2)]
            })
            .collect();
        let on = self.p(vr::CONTACT_FORCE_ON);
        let off = self.p(vr::CONTACT_FORCE_OFF);
        if off >= on {
            return Err(format!(
                "parameter 'contact_force_off' = {off} N must be below 'contact_force_on' = {on} N"
            ));
        }
        let robot = A1Params::nominal();
        Ok(BridgeConfig {
            watchdog_s: self.p(vr::WATCHDOG),
            connect_timeout_s: self.p(vr::CONNECT_TIMEOUT),
            damping_kd: self.p(vr::DAMPING_KD),
            abduction_kp: self.p(vr::ABDUCTION_KP),
            abduction_kd: self.p(vr::ABDUCTION_KD),
            limits: Limits {
                torque_n_m: self.p(vr::TORQUE_LIMIT).min(robot.motor_torque_limit_n_m),
                hip_range_rad: robot.hip_range_rad,
                knee_range_rad: robot.knee_range_rad,
                speed_rad_s: self.p(vr::SPEED_LIMIT).min(robot.motor_speed_limit_rad_s),
                kp_max: self.p(vr::KP_MAX),
                kd_max: self.p(vr::KD_MAX),
                joint_limit_margin_rad: self.p(vr::JOINT_LIMIT_MARGIN),
                abduction_limit_rad: self.p(vr::ABDUCTION_LIMIT),
            },
            foot_force_scale: self.p(vr::FOOT_FORCE_SCALE),
            foot_force_offset: self.p(vr::FOOT_FORCE_OFFSET),
            estimator: EstimatorParams {
                position_process_noise: self.p(vr::KF_POSITION_NOISE),
                accel_noise: self.p(vr::KF_ACCEL_NOISE),
                foot_process_noise: self.p(vr::KF_FOOT_NOISE),
                kinematics_position_noise: self.p(vr::KF_KINEMATICS_NOISE),
                kinematics_velocity_noise: self.p(vr::KF_VELOCITY_NOISE),
                foot_height_noise: self.p(vr::KF_FOOT_HEIGHT_NOISE),
                swing_inflation: self.p(vr::KF_SWING_INFLATION),
                velocity_gate: self.p(vr::KF_VELOCITY_GATE),
                settle_s: self.p(vr::KF_SETTLE),
                accel_bias_noise: self.p(vr::KF_ACCEL_BIAS_NOISE),
                accel_bias_prior: self.p(vr::KF_ACCEL_BIAS_PRIOR),
                slip_reset_m_s: self.p(vr::KF_SLIP_RESET),
                slide_tau_s: self.p(vr::KF_SLIDE_TAU),
                contact_tangential_stiffness_n_per_m: self.p(vr::KF_CONTACT_STIFFNESS),
                friction_coefficient: self.p(vr::KF_FRICTION),
                foot_rolling: self.p(vr::KF_FOOT_ROLLING),
                force_on_n: on,
                force_off_n: off,
            },
            stones,
            start_x: (!self.init_on_first_stone).then_some(self.p(vr::INIT_X)),
        })
    }

    /// The outputs: the bridge's, or before it connected the assumed start
    /// ([`Bridge::assumed_start`]).
    fn outputs(&self) -> Result<BridgeOutputs, String> {
        match &self.bridge {
            Some(b) => Ok(*b.outputs()),
            None => Ok(Bridge::assumed_start(
                &self.config()?,
                &PlanarModel::nominal(),
            )),
        }
    }
}

impl Model for A1BridgeFmu {
    const INFO: fmi2::vars::ModelInfo = MODEL_INFO;

    fn instantiate(ctx: &InstantiateContext) -> Result<Self, String> {
        Ok(Self {
            reals: BTreeMap::new(),
            stone_count: 0,
            init_on_first_stone: true,
            e_stop: false,
            robot_address: String::new(),
            local_address: String::new(),
            inputs: Inputs::default(),
            bridge: None,
            logger: ctx.logger().clone(),
        })
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let cfg = self.config()?;
        let link = UdpTransport::open(&self.local_address, &self.robot_address).map_err(|e| {
            format!(
                "cannot open the link (local_address '{}', robot_address '{}'): {e}",
                self.local_address, self.robot_address
            )
        })?;
        let what = link.describe_short();
        let mut bridge = Bridge::new(cfg, PlanarModel::nominal(), Box::new(link));
        bridge.connect()?;
        self.logger
            .event(&format!("connected: {what}, first state received"));
        self.bridge = Some(bridge);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), StepError> {
        let bridge = self
            .bridge
            .as_mut()
            .ok_or_else(|| StepError::Error("not connected".into()))?;
        let was_running = *bridge.safety() == Safety::Running;
        match bridge.step(&command(&self.inputs), self.e_stop) {
            Ok(()) => Ok(()),
            Err(why) => {
                if was_running {
                    self.logger
                        .warning(&format!("A1Bridge stops the robot: {why}"));
                }
                Err(StepError::Discard(why))
            }
        }
    }

    fn terminate(&mut self) -> Result<(), String> {
        if let Some(b) = &self.bridge {
            let c = b.counters();
            let mut rtt: Vec<f64> = b.round_trips_s().to_vec();
            rtt.sort_by(f64::total_cmp);
            let q = |p: f64| {
                if rtt.is_empty() {
                    f64::NAN
                } else {
                    rtt[((rtt.len() - 1) as f64 * p).round() as usize] * 1e3
                }
            };
            self.logger.event(&format!(
                "link: {} sent, {} received, {} accepted, {} bad CRC, {} malformed, {} \
                 duplicated, {} out of order, {} steps without a new state, {} limited \
                 commands; round trip median {:.3} ms, p99 {:.3} ms ({} samples)",
                c.sent,
                c.received,
                c.accepted,
                c.crc_errors,
                c.malformed,
                c.duplicates,
                c.out_of_order,
                c.steps_without_state,
                c.limited_commands,
                q(0.5),
                q(0.99),
                rtt.len()
            ));
        }
        Ok(())
    }

    fn get_real(&self, r: u32) -> Result<f64, String> {
        if let Some(v) = self.inputs.real(r) {
            return Ok(*v);
        }
        if let Some(v) = self.reals.get(&r) {
            return Ok(*v);
        }
        let o = self.outputs()?;
        let e = &o.estimate;
        let j = &o.joints;
        Ok(match r {
            vr::BASE_X => e.base_position_m[0],
            vr::BASE_Z => e.base_position_m[1],
            vr::BASE_PITCH => o.pitch_rad,
            vr::BASE_VX => e.base_velocity_m_s[0],
            vr::BASE_VZ => e.base_velocity_m_s[1],
            vr::BASE_PITCH_RATE => o.pitch_rate_rad_s,
            vr::Q_FRONT_HIP => j.q_rad[0],
            vr::Q_FRONT_KNEE => j.q_rad[1],
            vr::Q_REAR_HIP => j.q_rad[2],
            vr::Q_REAR_KNEE => j.q_rad[3],
            vr::DQ_FRONT_HIP => j.dq_rad_s[0],
            vr::DQ_FRONT_KNEE => j.dq_rad_s[1],
            vr::DQ_REAR_HIP => j.dq_rad_s[2],
            vr::DQ_REAR_KNEE => j.dq_rad_s[3],
            vr::FOOT_FRONT_X => e.foot_positions_m[0][0],
            vr::FOOT_FRONT_Z => e.foot_positions_m[0][1],
            vr::FOOT_REAR_X => e.foot_positions_m[1][0],
            vr::FOOT_REAR_Z => e.foot_positions_m[1][1],
            vr::FOOT_FRONT_VX => e.foot_velocities_m_s[0][0],
            vr::FOOT_FRONT_VZ => e.foot_velocities_m_s[0][1],
            vr::FOOT_REAR_VX => e.foot_velocities_m_s[1][0],
            vr::FOOT_REAR_VZ => e.foot_velocities_m_s[1][1],
            vr::FORCE_FRONT_X => o.foot_force_n[0][0],
            vr::FORCE_FRONT_Z => o.foot_force_n[0][1],
            vr::FORCE_REAR_X => o.foot_force_n[1][0],
            vr::FORCE_REAR_Z => o.foot_force_n[1][1],
            vr::IMU_PITCH => o.pitch_rad,
            vr::IMU_PITCH_RATE => o.pitch_rate_rad_s,
            vr::IMU_ACC_X => o.accel_body_m_s2[0],
            vr::IMU_ACC_Z => o.accel_body_m_s2[1],
            vr::COM_X => o.com_m[0],
            vr::COM_Z => o.com_m[1],
            vr::COM_VX => o.com_velocity_m_s[0],
            vr::COM_VZ => o.com_velocity_m_s[1],
            vr::TAU_APPLIED_FRONT_HIP => j.tau_est_n_m[0],
            vr::TAU_APPLIED_FRONT_KNEE => j.tau_est_n_m[1],
            vr::TAU_APPLIED_REAR_HIP => j.tau_est_n_m[2],
            vr::TAU_APPLIED_REAR_KNEE => j.tau_est_n_m[3],
            vr::MAX_PENETRATION => 0.0,
            vr::EST_STD_X => e.std[0],
            vr::EST_STD_Z => e.std[1],
            vr::EST_STD_VX => e.std[2],
            vr::EST_STD_VZ => e.std[3],
            vr::CONTACT_CONFIDENCE_FRONT => o.contact_confidence[0],
            vr::CONTACT_CONFIDENCE_REAR => o.contact_confidence[1],
            vr::FOOT_FORCE_SENSOR_FRONT => o.foot_force_sensor_n[0],
            vr::FOOT_FORCE_SENSOR_REAR => o.foot_force_sensor_n[1],
            vr::JOINT_ASYMMETRY => j.asymmetry_rad,
            vr::LINK_STATE_AGE => o.state_age_s,
            vr::LINK_RTT => o.rtt_s,
            vr::LINK_TICK => o.tick_s,
            vr::BASE_Y => o.lateral.base_y_m,
            vr::BASE_VY => o.lateral.base_vy_m_s,
            vr::BASE_ROLL => o.attitude.roll_rad,
            vr::BASE_YAW => o.attitude.yaw_rad,
            vr::BASE_ROLL_RATE => o.attitude.roll_rate_rad_s,
            vr::BASE_YAW_RATE => o.attitude.yaw_rate_rad_s,
            vr::EST_STD_Y => o.lateral.std[0],
            vr::EST_STD_VY => o.lateral.std[1],
            _ => return Err(format!("no Real variable with value reference {r}")),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), String> {
        if let Some(slot) = self.inputs.real_mut(r) {
            *slot = v;
            return Ok(());
        }
        if is_real_parameter(r) {
            if self.bridge.is_some() {
                return Err("parameters cannot change once the bridge has connected".into());
            }
            self.reals.insert(r, v);
            return Ok(());
        }
        Err(format!("Real variable {r} cannot be set"))
    }

    fn get_integer(&self, r: u32) -> Result<i32, String> {
        if r == vr::STONE_COUNT {
            return Ok(self.stone_count);
        }
        let o = self.outputs()?;
        let c = self
            .bridge
            .as_ref()
            .map_or(LinkCounters::default(), Bridge::counters);
        let n = |x: u64| i32::try_from(x).unwrap_or(i32::MAX);
        Ok(match r {
            vr::STONE_FRONT => o.stone[0],
            vr::STONE_REAR => o.stone[1],
            vr::LINK_SENT => n(c.sent),
            vr::LINK_RECEIVED => n(c.received),
            vr::LINK_ACCEPTED => n(c.accepted),
            vr::LINK_CRC_ERRORS => n(c.crc_errors),
            vr::LINK_MALFORMED => n(c.malformed),
            vr::LINK_DUPLICATES => n(c.duplicates),
            vr::LINK_OUT_OF_ORDER => n(c.out_of_order),
            vr::LINK_STEPS_WITHOUT_STATE => n(c.steps_without_state),
            vr::LINK_LIMITED_COMMANDS => n(c.limited_commands),
            _ => return Err(format!("no Integer variable with value reference {r}")),
        })
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), String> {
        match r {
            vr::STONE_COUNT if self.bridge.is_none() => {
                self.stone_count = v;
                Ok(())
            }
            _ => Err(format!("Integer variable {r} cannot be set")),
        }
    }

    fn get_boolean(&self, r: u32) -> Result<bool, String> {
        match r {
            vr::INIT_ON_FIRST_STONE => return Ok(self.init_on_first_stone),
            vr::E_STOP => return Ok(self.e_stop),
            _ => {}
        }
        let o = self.outputs()?;
        let b = self.bridge.as_ref();
        Ok(match r {
            vr::CONTACT_FRONT => o.contact[0],
            vr::CONTACT_REAR => o.contact[1],
            vr::COLLISION => false,
            vr::FALLEN => o.fallen,
            vr::WATCHDOG_FIRED => b.is_some_and(|b| b.watchdog_events() > 0),
            vr::STOPPED => b.is_some_and(|b| *b.safety() != Safety::Running),
            _ => return Err(format!("no Boolean variable with value reference {r}")),
        })
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), String> {
        match r {
            vr::E_STOP => self.e_stop = v,
            vr::INIT_ON_FIRST_STONE if self.bridge.is_none() => self.init_on_first_stone = v,
            _ => return Err(format!("Boolean variable {r} cannot be set")),
        }
        Ok(())
    }

    fn get_string(&self, r: u32) -> Result<String, String> {
        match r {
            vr::ROBOT_ADDRESS => Ok(self.robot_address.clone()),
            vr::LOCAL_ADDRESS => Ok(self.local_address.clone()),
            _ => Err(format!("no String variable with value reference {r}")),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), String> {
        match r {
            vr::ROBOT_ADDRESS => self.robot_address = v.to_string(),
            vr::LOCAL_ADDRESS => self.local_address = v.to_string(),
            _ => return Err(format!("String variable {r} cannot be set")),
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Encoder) {
        out.usize(self.reals.len());
        for (r, v) in &self.reals {
            out.u32(*r);
            out.f64(*v);
        }
        out.i32(self.stone_count);
        out.bool(self.init_on_first_stone);
        out.bool(self.e_stop);
        out.str(&self.robot_address);
        out.str(&self.local_address);
        out.put(&self.inputs);
        match &self.bridge {
            Some(b) => {
                out.bool(true);
                b.save(out);
            }
            None => out.bool(false),
        }
    }

    fn deserialize(&mut self, d: &mut Decoder<'_>) -> Result<(), DecodeError> {
        let n = d.usize()?;
        let mut reals = BTreeMap::new();
        for _ in 0..n {
            let r = d.u32()?;
            let v = d.f64()?;
            if !is_real_parameter(r) {
                return Err(d.error(format!("{r} is not a Real parameter")));
            }
            reals.insert(r, v);
        }
        let stone_count = d.i32()?;
        let init_on_first_stone = d.bool()?;
        let e_stop = d.bool()?;
        let robot_address = d.str()?.to_string();
        let local_address = d.str()?.to_string();
        let inputs = Inputs::decode(d)?;
        let has_bridge = d.bool()?;
        match (&mut self.bridge, has_bridge) {
            (Some(b), true) => b.restore(d)?,
            (None, false) => {}
            _ => {
                return Err(d.error(
                    "the state was saved with a different connection state (connected or not) \
                     than this instance has",
                ))
            }
        }
        self.reals = reals;
        self.stone_count = stone_count;
        self.init_on_first_stone = init_on_first_stone;
        self.e_stop = e_stop;
        self.robot_address = robot_address;
        self.local_address = local_address;
        self.inputs = inputs;
        Ok(())
    }
}

fmi2::export_fmu!(A1BridgeFmu);
