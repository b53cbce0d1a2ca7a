//! The sagittal model's four joint pairs ↔ the A1's twelve motors, on the wire.
//!
//! The mapping itself is [`a1_model::motors`], the one the 3D plant uses too: a pair's planar
//! command goes unchanged to its right and its left thigh or calf motor, the abduction motors
//! are held at 0 by a joint PD (`abduction_kp`, `abduction_kd`, XML defaults 40 N m/rad and
//! 1 N m s/rad), and a pair's state is the mean of its two motors. This module is only its
//! wire edge: the f64 [`MotorCommand`]s become the SDK's f32 [`MotorCmd`]s (and back, on the
//! robot side), and what the planar controller cannot see is measured here: the largest
//! left/right angle difference of a pair (`joint_asymmetry`) and the largest |abduction|.
//!
//! Motor slots (the SDK's order): `FR_0 FR_1 FR_2 FL_0 FL_1 FL_2 RR_0 RR_1 RR_2 RL_0 RL_1 RL_2`
//! (`_0` hip abduction, `_1` hip/thigh, `_2` knee/calf), slots 12..20 unused. Foot forces: a
//! sagittal foot's normal force is the sum of its left and right sensors.

use a1_model::motors::{from_planar, planar_means, ABDUCTION_MOTORS, LEG_NAMES};
pub use a1_model::motors::{MotorCommand, PlanarCommand, MOTORS};

use crate::wire::{LowState, MotorCmd, MODE_SERVO, MOTOR_SLOTS, POS_STOP_F};

/// Legs in the SDK's order.
pub const LEGS: [&str; 4] = LEG_NAMES;

/// Slot of `(leg, joint)`: leg 0..4 in [`LEGS`] order, joint 0 abduction, 1 hip, 2 knee.
pub const fn slot(leg: usize, joint: usize) -> usize {
    a1_model::motors::motor(leg, joint)
}

/// The two motor slots `(right, left)` of planar joint `k` (`[front hip, front knee, rear
/// hip, rear knee]`).
pub const fn pair_slots(k: usize) -> (usize, usize) {
    a1_model::motors::pair_motors(k)
}

/// Abduction slots.
pub const ABDUCTION_SLOTS: [usize; 4] = ABDUCTION_MOTORS;

/// One motor's command as the SDK sends it: servo mode, each field rounded to f32.
pub fn to_wire(m: &MotorCommand) -> MotorCmd {
    MotorCmd {
        mode: MODE_SERVO,
        q_rad: m.q_des_rad as f32,
        dq_rad_s: m.dq_des_rad_s as f32,
        tau_n_m: m.tau_n_m as f32,
        kp_n_m_per_rad: m.kp_n_m_per_rad as f32,
        kd_n_m_s_per_rad: m.kd_n_m_s_per_rad as f32,
    }
}

/// One motor's command as a robot reads it off the wire (the mode is not part of it: a
/// driver in servo mode applies these fields, see [`is_damping`] for damping).
pub fn from_wire(m: &MotorCmd) -> MotorCommand {
    MotorCommand {
        tau_n_m: f64::from(m.tau_n_m),
        q_des_rad: f64::from(m.q_rad),
        dq_des_rad_s: f64::from(m.dq_rad_s),
        kp_n_m_per_rad: f64::from(m.kp_n_m_per_rad),
        kd_n_m_s_per_rad: f64::from(m.kd_n_m_s_per_rad),
    }
}

/// Twelve motor commands in the wire's twenty slots (the unused ones zero).
pub fn wire_commands(m: &[MotorCommand; MOTORS]) -> [MotorCmd; MOTOR_SLOTS] {
    let mut out = [MotorCmd::default(); MOTOR_SLOTS];
    for (o, c) in out.iter_mut().zip(m) {
        *o = to_wire(c);
    }
    out
}

/// The twelve motor commands of the wire's first twelve slots.
pub fn motors_from_wire(m: &[MotorCmd; MOTOR_SLOTS]) -> [MotorCommand; MOTORS] {
    core::array::from_fn(|i| from_wire(&m[i]))
}

/// The twelve motor commands of a planar command with the abduction joints held at 0, on the
/// wire.
pub fn motor_commands(
    cmd: &PlanarCommand,
    abduction_kp: f64,
    abduction_kd: f64,
) -> [MotorCmd; MOTOR_SLOTS] {
    wire_commands(&from_planar(cmd, abduction_kp, abduction_kd))
}

/// Damping mode on all twelve motors: no torque, no position loop (`q = PosStopF`), `K_d`.
pub fn damping_commands(kd_n_m_s_per_rad: f64) -> [MotorCmd; MOTOR_SLOTS] {
    let mut out = [MotorCmd::default(); MOTOR_SLOTS];
    for m in out.iter_mut().take(MOTORS) {
        *m = MotorCmd {
            mode: MODE_SERVO,
            q_rad: POS_STOP_F,
            dq_rad_s: 0.0,
            tau_n_m: 0.0,
            kp_n_m_per_rad: 0.0,
            kd_n_m_s_per_rad: kd_n_m_s_per_rad as f32,
        };
    }
    out
}

/// Whether a motor command is damping (no torque, no stiffness, some damping).
pub fn is_damping(m: &MotorCmd) -> bool {
    m.tau_n_m == 0.0 && m.kp_n_m_per_rad == 0.0 && m.kd_n_m_s_per_rad > 0.0
}

/// The planar joints of a state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanarJoints {
    /// Mean angle of each pair (rad).
    pub q_rad: [f64; 4],
    /// Mean rate (rad/s).
    pub dq_rad_s: [f64; 4],
    /// Mean estimated torque per motor (N m).
    pub tau_est_n_m: [f64; 4],
    /// Largest |right − left| angle difference over the pairs (rad).
    pub asymmetry_rad: f64,
    /// Largest |abduction angle| (rad).
    pub abduction_max_rad: f64,
}

/// Collapses the twelve motors to the four planar joints.
pub fn planar_joints(s: &LowState) -> PlanarJoints {
    let field = |f: fn(&crate::wire::MotorState) -> f32| -> [f64; MOTORS] {
        core::array::from_fn(|i| f64::from(f(&s.motor[i])))
    };
    let q = field(|m| m.q_rad);
    let mut p = PlanarJoints {
        q_rad: planar_means(&q),
        dq_rad_s: planar_means(&field(|m| m.dq_rad_s)),
        tau_est_n_m: planar_means(&field(|m| m.tau_est_n_m)),
        ..PlanarJoints::default()
    };
    for k in 0..4 {
        let (r, l) = pair_slots(k);
        p.asymmetry_rad = p.asymmetry_rad.max((q[r] - q[l]).abs());
    }
    for a in ABDUCTION_SLOTS {
        p.abduction_max_rad = p.abduction_max_rad.max(q[a].abs());
    }
    p
}

/// Normal force per sagittal foot `[front, rear]` (N) from the four sensors: `scale` N per
/// count after subtracting `offset` counts, left plus right.
pub fn foot_forces(s: &LowState, scale: f64, offset: f64) -> [f64; 2] {
    let f = |k: usize| (f64::from(s.foot_force[k]) - offset) * scale;
    [f(0) + f(1), f(2) + f(3)]
}

/// The robot side of [`motor_commands`]: the planar command of twelve motor commands, each pair
/// the mean of its right and left motor (identical when a bridge sent them). An emulator with a
/// planar physics applies this.
pub fn planar_command(m: &[MotorCmd; MOTOR_SLOTS]) -> PlanarCommand {
    let motors = motors_from_wire(m);
    let field = |f: fn(&MotorCommand) -> f64| -> [f64; 4] {
        planar_means(&core::array::from_fn(|i| f(&motors[i])))
    };
    PlanarCommand {
        tau_n_m: field(|x| x.tau_n_m),
        q_des_rad: field(|x| x.q_des_rad),
        dq_des_rad_s: field(|x| x.dq_des_rad_s),
        kp_n_m_per_rad: field(|x| x.kp_n_m_per_rad),
        kd_n_m_s_per_rad: field(|x| x.kd_n_m_s_per_rad),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::LowCmd;

    #[test]
    fn slots_follow_the_sdk_order() {
        assert_eq!(pair_slots(0), (1, 4)); // front hip: FR_1, FL_1
        assert_eq!(pair_slots(1), (2, 5)); // front knee: FR_2, FL_2
        assert_eq!(pair_slots(2), (7, 10)); // rear hip: RR_1, RL_1
        assert_eq!(pair_slots(3), (8, 11)); // rear knee: RR_2, RL_2
        assert_eq!(ABDUCTION_SLOTS, [0, 3, 6, 9]);
        let mut all: Vec<usize> = (0..4)
            .flat_map(|k| [pair_slots(k).0, pair_slots(k).1])
            .collect();
        all.extend(ABDUCTION_SLOTS);
        all.sort_unstable();
        assert_eq!(all, (0..12).collect::<Vec<_>>());
    }

    #[test]
    fn planar_command_reaches_both_sides_and_abduction_is_held() {
        let cmd = PlanarCommand {
            tau_n_m: [1.0, -2.0, 3.0, -4.0],
            q_des_rad: [0.9, -1.8, 0.8, -1.7],
            dq_des_rad_s: [0.1, 0.2, 0.3, 0.4],
            kp_n_m_per_rad: [50.0, 51.0, 52.0, 53.0],
            kd_n_m_s_per_rad: [6.0, 7.0, 8.0, 9.0],
        };
        let m = motor_commands(&cmd, 40.0, 1.0);
        for k in 0..4 {
            let (r, l) = pair_slots(k);
            assert_eq!(m[r], m[l]);
            assert_eq!(f64::from(m[r].tau_n_m), cmd.tau_n_m[k]);
            assert_eq!(m[r].q_rad, cmd.q_des_rad[k] as f32);
            assert_eq!(f64::from(m[r].kp_n_m_per_rad), cmd.kp_n_m_per_rad[k]);
            assert_eq!(f64::from(m[r].kd_n_m_s_per_rad), cmd.kd_n_m_s_per_rad[k]);
            assert_eq!(m[r].mode, MODE_SERVO);
        }
        for a in ABDUCTION_SLOTS {
            assert_eq!(
                (
                    m[a].q_rad,
                    m[a].tau_n_m,
                    m[a].kp_n_m_per_rad,
                    m[a].kd_n_m_s_per_rad
                ),
                (0.0, 0.0, 40.0, 1.0)
            );
        }
        for s in &m[12..] {
            assert_eq!(*s, MotorCmd::default());
        }
        // And it survives the wire.
        let wire = LowCmd {
            motor: m,
            ..LowCmd::default()
        };
        assert_eq!(LowCmd::decode(&wire.encode()).unwrap().motor, m);
    }

    #[test]
    fn twelve_motors_collapse_to_four_planar_joints() {
        let mut s = LowState::default();
        for k in 0..4 {
            let (r, l) = pair_slots(k);
            s.motor[r].q_rad = 1.0 + k as f32;
            s.motor[l].q_rad = 1.2 + k as f32;
            s.motor[r].dq_rad_s = -1.0;
            s.motor[l].dq_rad_s = -3.0;
            s.motor[r].tau_est_n_m = 4.0;
            s.motor[l].tau_est_n_m = 6.0;
        }
        s.motor[6].q_rad = -0.05;
        s.foot_force = [10, 20, 30, 40];
        let p = planar_joints(&s);
        for k in 0..4 {
            assert!((p.q_rad[k] - (1.1 + k as f64)).abs() < 1e-6);
            assert_eq!(p.dq_rad_s[k], -2.0);
            assert_eq!(p.tau_est_n_m[k], 5.0);
        }
        assert!((p.asymmetry_rad - 0.2).abs() < 1e-6);
        assert!((p.abduction_max_rad - 0.05).abs() < 1e-8);
        assert_eq!(foot_forces(&s, 0.5, 2.0), [13.0, 33.0]);
    }

    #[test]
    fn damping_has_no_torque_and_no_stiffness() {
        let d = damping_commands(2.0);
        assert!(d[..12].iter().all(is_damping));
        assert!(d[12..].iter().all(|m| *m == MotorCmd::default()));
        assert!(!is_damping(
            &motor_commands(&PlanarCommand::default(), 40.0, 1.0)[1]
        ));
    }

    /// The bridge's mapping before it moved onto `a1_model::motors`, frozen here: the planar
    /// path must send exactly these bytes and read exactly these values.
    mod before {
        use crate::wire::{LowState, MotorCmd, MODE_SERVO, MOTOR_SLOTS};

        pub fn motor_commands(
            cmd: &super::PlanarCommand,
            kp: f64,
            kd: f64,
        ) -> [MotorCmd; MOTOR_SLOTS] {
            let mut out = [MotorCmd::default(); MOTOR_SLOTS];
            for k in 0..4 {
                let m = MotorCmd {
                    mode: MODE_SERVO,
                    q_rad: cmd.q_des_rad[k] as f32,
                    dq_rad_s: cmd.dq_des_rad_s[k] as f32,
                    tau_n_m: cmd.tau_n_m[k] as f32,
                    kp_n_m_per_rad: cmd.kp_n_m_per_rad[k] as f32,
                    kd_n_m_s_per_rad: cmd.kd_n_m_s_per_rad[k] as f32,
                };
                let (r, l) = super::pair_slots(k);
                out[r] = m;
                out[l] = m;
            }
            for s in super::ABDUCTION_SLOTS {
                out[s] = MotorCmd {
                    mode: MODE_SERVO,
                    q_rad: 0.0,
                    dq_rad_s: 0.0,
                    tau_n_m: 0.0,
                    kp_n_m_per_rad: kp as f32,
                    kd_n_m_s_per_rad: kd as f32,
                };
            }
            out
        }

        pub fn planar_q(s: &LowState) -> ([f64; 4], [f64; 4], [f64; 4], f64) {
            let (mut q, mut dq, mut tau, mut asym) = ([0.0; 4], [0.0; 4], [0.0; 4], 0.0f64);
            for k in 0..4 {
                let (r, l) = super::pair_slots(k);
                let (mr, ml) = (&s.motor[r], &s.motor[l]);
                q[k] = 0.5 * (f64::from(mr.q_rad) + f64::from(ml.q_rad));
                dq[k] = 0.5 * (f64::from(mr.dq_rad_s) + f64::from(ml.dq_rad_s));
                tau[k] = 0.5 * (f64::from(mr.tau_est_n_m) + f64::from(ml.tau_est_n_m));
                asym = asym.max((f64::from(mr.q_rad) - f64::from(ml.q_rad)).abs());
            }
            (q, dq, tau, asym)
        }
    }

    /// Deterministic values that are not exact in f32 (so rounding differences would show).
    fn awkward(seed: u32, k: usize) -> f64 {
        let x = f64::from(seed) * 0.618_033_988_749_894_9 + k as f64 * 0.414_213_562_373_095;
        (x.fract() - 0.5) * 7.3
    }

    #[test]
    fn the_planar_path_is_bit_identical_to_the_mapping_before_a1_model_motors() {
        for seed in 0..200 {
            let cmd = PlanarCommand {
                tau_n_m: core::array::from_fn(|k| awkward(seed, k)),
                q_des_rad: core::array::from_fn(|k| awkward(seed, k + 4)),
                dq_des_rad_s: core::array::from_fn(|k| awkward(seed, k + 8)),
                kp_n_m_per_rad: core::array::from_fn(|k| 30.0 * awkward(seed, k + 12).abs()),
                kd_n_m_s_per_rad: core::array::from_fn(|k| awkward(seed, k + 16).abs()),
            };
            let (kp, kd) = (40.0 + awkward(seed, 20), 1.0 + awkward(seed, 21).abs());
            let now = motor_commands(&cmd, kp, kd);
            let then = before::motor_commands(&cmd, kp, kd);
            // Compared as bytes on the wire: NaN-free, and -0.0 ≠ 0.0 would show.
            let enc = |m| {
                LowCmd {
                    motor: m,
                    ..LowCmd::default()
                }
                .encode()
            };
            assert_eq!(enc(now), enc(then), "seed {seed}");
            let mut s = LowState::default();
            for (i, m) in s.motor.iter_mut().take(MOTORS).enumerate() {
                m.q_rad = awkward(seed, 30 + i) as f32;
                m.dq_rad_s = awkward(seed, 50 + i) as f32;
                m.tau_est_n_m = awkward(seed, 70 + i) as f32;
            }
            let p = planar_joints(&s);
            let (q, dq, tau, asym) = before::planar_q(&s);
            assert_eq!(
                (p.q_rad, p.dq_rad_s, p.tau_est_n_m, p.asymmetry_rad),
                (q, dq, tau, asym),
                "seed {seed}"
            );
        }
    }

    #[test]
    fn the_bridge_sends_the_shared_mapping_rounded_to_f32() {
        let cmd = PlanarCommand {
            tau_n_m: [1.1, -2.2, 3.3, -4.4],
            q_des_rad: [0.91, -1.81, 0.81, -1.71],
            dq_des_rad_s: [0.11, 0.21, 0.31, 0.41],
            kp_n_m_per_rad: [50.5, 51.5, 52.5, 53.5],
            kd_n_m_s_per_rad: [6.1, 7.1, 8.1, 9.1],
        };
        let shared = from_planar(&cmd, 40.3, 1.7);
        let wire = motor_commands(&cmd, 40.3, 1.7);
        let back = motors_from_wire(&wire);
        for i in 0..MOTORS {
            for ((name, want), (_, got)) in shared[i].fields().into_iter().zip(back[i].fields()) {
                assert_eq!(got, f64::from(want as f32), "motor {i} {name}");
            }
            assert_eq!(wire[i].mode, MODE_SERVO);
        }
        // Twelve arbitrary motor commands (a 3D controller's) survive the wire the same way.
        let twelve: [MotorCommand; MOTORS] = core::array::from_fn(|i| MotorCommand {
            tau_n_m: 0.25 * i as f64,
            q_des_rad: -0.5 + 0.125 * i as f64,
            dq_des_rad_s: 0.0625 * i as f64,
            kp_n_m_per_rad: 10.0 + i as f64,
            kd_n_m_s_per_rad: 0.5 * i as f64,
        });
        assert_eq!(motors_from_wire(&wire_commands(&twelve)), twelve);
        assert!(wire_commands(&twelve)[MOTORS..]
            .iter()
            .all(|m| *m == MotorCmd::default()));
    }

    #[test]
    fn planar_command_round_trips_through_twelve_motors() {
        let cmd = PlanarCommand {
            tau_n_m: [1.5, -2.25, 3.0, -4.5],
            q_des_rad: [0.875, -1.75, 0.75, -1.625],
            dq_des_rad_s: [0.125, 0.25, 0.375, 0.5],
            kp_n_m_per_rad: [50.0, 51.0, 52.0, 53.0],
            kd_n_m_s_per_rad: [6.0, 7.0, 8.0, 9.5],
        };
        // Values exact in f32 come back exactly.
        assert_eq!(planar_command(&motor_commands(&cmd, 40.0, 1.0)), cmd);
    }
}
