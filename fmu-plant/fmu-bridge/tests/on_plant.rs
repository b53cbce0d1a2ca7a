//! The bridge against the plant physics in process: a recorded trajectory with known truth (a
//! stand, a hop forward with a flight phase, a landing), sent through the wire format and an
//! in-memory link, so the estimator sees exactly what it would see from a robot.

use a1_model::PlanarModel;
use fmu_bridge::bridge::{Bridge, BridgeConfig, Limits, Safety};
use fmu_bridge::estimator::EstimatorParams;
use fmu_bridge::mapping::{planar_command, PlanarCommand};
use fmu_bridge::robot::{low_state, Sensed, SensorErrors};
use fmu_bridge::transport::{MemoryTransport, Transport};
use fmu_bridge::wire::LowCmd;
use fmu_plant::{MotorCommand, Plant, PlantConfig, PlantOutputs, SensorNoise};

fn config(estimator: EstimatorParams) -> BridgeConfig {
    let robot = a1_model::A1Params::nominal();
    BridgeConfig {
        // The test runs faster than real time; the watchdog is tested on its own below.
        watchdog_s: 10.0,
        connect_timeout_s: 1.0,
        damping_kd: 2.0,
        abduction_kp: 40.0,
        abduction_kd: 1.0,
        limits: Limits {
            torque_n_m: robot.motor_torque_limit_n_m,
            hip_range_rad: robot.hip_range_rad,
            knee_range_rad: robot.knee_range_rad,
            speed_rad_s: robot.motor_speed_limit_rad_s,
            kp_max: 200.0,
            kd_max: 20.0,
            joint_limit_margin_rad: 0.1,
            abduction_limit_rad: 0.5,
        },
        foot_force_scale: 1.0,
        foot_force_offset: 0.0,
        estimator,
        stones: vec![[-2.0, 20.0, 0.0]],
        start_x: None,
    }
}

fn sensed(o: &PlantOutputs) -> Sensed {
    Sensed {
        pitch_rad: o.imu.pitch_rad,
        pitch_rate_rad_s: o.imu.pitch_rate_rad_s,
        accel_body_m_s2: o.imu.accel_body_m_s2,
        q_rad: o.joint_angles_rad,
        dq_rad_s: o.joint_rates_rad_s,
        tau_n_m: o.applied_motor_torques_n_m,
        foot_force_n: o.foot_forces_n,
    }
}

const STAND: [f64; 4] = [0.9, -1.8, 0.9, -1.8];

/// The hop: stand, push off (legs extended, hips swung back), tuck, land, stand.
fn command(t: f64) -> PlanarCommand {
    let (q, kp, kd) = if (1.0..1.07).contains(&t) {
        ([1.0, -1.1, 1.0, -1.1], 100.0, 2.0)
    } else if (1.07..1.2).contains(&t) {
        ([0.8, -2.0, 0.8, -2.0], 40.0, 2.0)
    } else {
        (STAND, 50.0, 6.0)
    };
    PlanarCommand {
        q_des_rad: q,
        kp_n_m_per_rad: [kp; 4],
        kd_n_m_s_per_rad: [kd; 4],
        ..PlanarCommand::default()
    }
}

struct Run {
    truth: Vec<PlantOutputs>,
    est: Vec<[f64; 5]>,
    contact_est: Vec<[bool; 2]>,
}

/// Runs `seconds` of the hop, the robot one millisecond ahead of the bridge as on a link.
fn run(seconds: f64, noise: bool, estimator: EstimatorParams) -> Run {
    let mut cfg = PlantConfig::default();
    if noise {
        cfg.sensor_noise = SensorNoise {
            seed: 7,
            joint_angle_std_rad: 1e-3,
            joint_rate_std_rad_s: 0.05,
            gyro_std_rad_s: 0.01,
            accel_std_m_s2: 0.2,
        };
    }
    let mut plant = Plant::new(cfg).unwrap();
    let (bridge_end, mut robot_end) = MemoryTransport::pair();
    let mut bridge = Bridge::new(
        config(estimator),
        PlanarModel::nominal(),
        Box::new(bridge_end),
    );
    let errors = SensorErrors {
        accel_bias_m_s2: if noise { [0.05, -0.05] } else { [0.0; 2] },
        gyro_bias_rad_s: 0.0,
        foot_force_noise_n: [0.0; 4],
        // A constant tilt error of the reported orientation, as the emulator's default bound.
        pitch_error_rad: if noise { 0.005 } else { 0.0 },
    };
    let mut applied = MotorCommand::default();
    let mut echo = 0;
    let mut buf = [0u8; 2048];
    // The accelerometer as a1-emulator builds it: the mean specific force over the
    // millisecond, from the trunk's velocity change (the plant's own imu_acc is its last
    // 0.1 ms substep's, which at a touchdown samples the contact spike), plus the plant's
    // accelerometer noise when there is noise.
    let g = a1_model::A1Params::nominal().gravity_m_s2;
    let acc_std = if noise { 0.2 } else { 0.0 };
    let send_state =
        |robot_end: &mut MemoryTransport, o: &PlantOutputs, v_prev: Option<[f64; 2]>, echo: u32| {
            let tick = (o.time_s * 1e6).round() as u32;
            let mut s = sensed(o);
            if let Some(vp) = v_prev {
                let v = o.base_velocity_m_s;
                let f = [(v[0] - vp[0]) / 1e-3, (v[1] - vp[1]) / 1e-3 + g];
                let (sn, c) = s.pitch_rad.sin_cos();
                // White, uniform with standard deviation acc_std (Knuth's multiplicative hash of
                // the tick and the axis).
                let white = |axis: u32| {
                    let h = (tick / 1000)
                        .wrapping_mul(2 * axis + 1)
                        .wrapping_mul(2_654_435_761);
                    (f64::from(h) / f64::from(u32::MAX) * 2.0 - 1.0) * 3f64.sqrt() * acc_std
                };
                s.accel_body_m_s2 = [
                    c * f[0] - sn * f[1] + white(0),
                    sn * f[0] + c * f[1] + white(1),
                ];
            }
            robot_end
                .send(&low_state(&s, &errors, tick, echo).encode())
                .unwrap();
        };
    send_state(&mut robot_end, &plant.outputs(), None, 0);
    bridge.connect().unwrap();
    let mut out = Run {
        truth: Vec::new(),
        est: Vec::new(),
        contact_est: Vec::new(),
    };
    let steps = (seconds * 1000.0).round() as usize;
    for i in 0..steps {
        let t = i as f64 * 1e-3;
        bridge.step(&command(t), false).unwrap();
        // The robot: the newest command, one physics millisecond, its state.
        while let Some(n) = robot_end.try_recv(&mut buf).unwrap() {
            let c = LowCmd::decode(&buf[..n]).unwrap();
            echo = c.reserve;
            let p = planar_command(&c.motor);
            applied = MotorCommand {
                torque_n_m: p.tau_n_m,
                q_des_rad: p.q_des_rad,
                qd_des_rad_s: p.dq_des_rad_s,
                kp_n_m_per_rad: p.kp_n_m_per_rad,
                kd_n_m_s_per_rad: p.kd_n_m_s_per_rad,
            };
        }
        let v_prev = plant.outputs().base_velocity_m_s;
        plant.do_step_command(1e-3, &applied).unwrap();
        let o = plant.outputs();
        send_state(&mut robot_end, &o, Some(v_prev), echo);
        let b = bridge.outputs();
        // The bridge's outputs are of the state before this physics step.
        if i > 0 {
            let e = &b.estimate;
            out.est.push([
                e.base_position_m[0],
                e.base_position_m[1],
                b.pitch_rad,
                e.base_velocity_m_s[0],
                e.base_velocity_m_s[1],
            ]);
            out.contact_est.push(b.contact);
        }
        out.truth.push(o);
    }
    out.truth.pop();
    assert_eq!(*bridge.safety(), Safety::Running);
    assert_eq!(bridge.counters().crc_errors, 0);
    out
}

struct Errors {
    rms: [f64; 5],
    max: [f64; 5],
}

fn errors(r: &Run) -> Errors {
    let mut sq = [0.0; 5];
    let mut max = [0.0f64; 5];
    for (o, e) in r.truth.iter().zip(&r.est) {
        let t = [
            o.base_position_m[0],
            o.base_position_m[1],
            o.base_pitch_rad,
            o.base_velocity_m_s[0],
            o.base_velocity_m_s[1],
        ];
        for k in 0..5 {
            let d = e[k] - t[k];
            sq[k] += d * d;
            max[k] = max[k].max(d.abs());
        }
    }
    let n = r.est.len() as f64;
    Errors {
        rms: sq.map(|s| (s / n).sqrt()),
        max,
    }
}

/// The filter with point contacts: no tangential contact deflection and no friction-cone
/// check (the filter these bounds were measured on).
fn point_contacts() -> EstimatorParams {
    EstimatorParams {
        contact_tangential_stiffness_n_per_m: 0.0,
        friction_coefficient: 0.0,
        ..EstimatorParams::default()
    }
}

#[test]
fn filter_tracks_a_recorded_hop_with_known_truth() {
    for noise in [false, true] {
        let r = run(2.5, noise, point_contacts());
        // The trajectory is worth testing on: a flight phase and a forward displacement.
        let flight = r
            .truth
            .iter()
            .filter(|o| !o.foot_contact[0] && !o.foot_contact[1])
            .count();
        let x0 = r.truth[0].base_position_m[0];
        let dx = r.truth.last().unwrap().base_position_m[0] - x0;
        let e = errors(&r);
        eprintln!(
            "noise {noise}: flight {flight} ms, dx {dx:.3} m; RMS x {:.4} z {:.4} m, pitch {:.5} rad, vx {:.3} vz {:.3} m/s; max x {:.4} z {:.4} m pitch {:.5} rad vx {:.3} vz {:.3}",
            e.rms[0], e.rms[1], e.rms[2], e.rms[3], e.rms[4], e.max[0], e.max[1], e.max[2], e.max[3], e.max[4]
        );
        assert!(flight >= 50, "only {flight} ms of flight");
        assert!(dx.abs() > 0.05, "moved only {dx} m");
        // Contact detection agrees with the truth except around touchdown and lift-off.
        let disagree = r
            .truth
            .iter()
            .zip(&r.contact_est)
            .filter(|(o, c)| o.foot_contact != **c)
            .count();
        eprintln!("contact disagreement: {disagree} ms");
        // Bounds: about 1.5-2x what was measured (2026-12-18, with the accelerometer-trusting
        // filter, the sliding-foot detector and the bias state: RMS x 0.22 / 0.30 cm without /
        // with noise, max 0.69 / 0.87 cm; z RMS 0.01 / 0.06 cm, max 0.02 / 0.20 cm; contact
        // 12 ms off the truth, at the transitions). Before them (the filter that failed Case I
        // through the bridge) the same hop gave x RMS 9.8 cm, max 15.1 cm: its push-off
        // spins the calves while the contact slides, and the filter followed the feet.
        assert!(
            e.rms[0] < 0.006 && e.max[0] < 0.015,
            "x: RMS {} max {}",
            e.rms[0],
            e.max[0]
        );
        assert!(
            e.rms[1] < 0.002 && e.max[1] < 0.005,
            "z: RMS {} max {}",
            e.rms[1],
            e.max[1]
        );
        // Pitch is the IMU's, through an f32 quaternion.
        // With noise, the reported orientation carries a 0.005 rad tilt error.
        let tilt = if noise { 0.005 } else { 0.0 };
        assert!((e.max[2] - tilt).abs() < 1e-5, "pitch {}", e.max[2]);
        assert!(e.rms[3] < 0.02 && e.rms[4] < 0.01, "v: {:?}", &e.rms[3..]);
        assert!(disagree < 30, "{disagree} ms of wrong contact");
        // Standing again, z is exact again; x keeps the flight's drift (position is not
        // observable from the legs), measured −0.3 / −0.1 cm (8.0 / 7.5 cm before).
        let (o, est) = (r.truth.last().unwrap(), r.est.last().unwrap());
        eprintln!("final x error {:.3} m", est[0] - o.base_position_m[0]);
        assert!((est[0] - o.base_position_m[0]).abs() < 0.01);
        assert!((est[1] - o.base_position_m[1]).abs() < 0.003);
    }
}

/// The default filter (tangential contact deflection from the joint torques, friction-cone
/// check) on the same hop: worse than with point contacts here, where it made Case I through
/// the bridge succeed. The hop's push-off is a step to `kp` = 100 (no controller), during
/// which the quasi-static force from the joint torques lags the plant's contact force (leg
/// inertia: its error drifts from +15 to −4 N over the 20 ms of push-off, ~+0.03 m/s of
/// deflection rate), so the take-off velocity comes out +0.02 m/s (point contacts: +0.003).
#[test]
fn default_filter_on_the_recorded_hop() {
    for noise in [false, true] {
        let e = errors(&run(2.5, noise, EstimatorParams::default()));
        eprintln!(
            "noise {noise}: RMS x {:.4} z {:.4} m, vx {:.3} m/s; max x {:.4} z {:.4} m",
            e.rms[0], e.rms[1], e.rms[3], e.max[0], e.max[1]
        );
        // About 1.25x what was measured (2026-12-18): RMS x 0.64 / 0.80 cm, max x 1.92 / 2.25
        // cm, z max 0.56 / 0.86 cm without / with noise (point contacts: RMS x 0.22 / 0.30 cm,
        // max x 0.69 / 0.87 cm, z max 0.02 / 0.20 cm).
        assert!(
            e.rms[0] < 0.010 && e.max[0] < 0.028,
            "x: RMS {} max {}",
            e.rms[0],
            e.max[0]
        );
        assert!(e.max[1] < 0.011, "z max {}", e.max[1]);
    }
}

#[test]
fn without_the_slip_gate_the_take_off_velocity_is_dragged_off() {
    // The gate on the point-contact filter. (On the default filter the gate makes no such
    // difference on this hop: max x 1.7 cm gated, 0.6 cm ungated, measured 2026-12-18.)
    let gate = |velocity_gate| EstimatorParams {
        velocity_gate,
        ..point_contacts()
    };
    let gated = errors(&run(1.6, false, gate(3.0)));
    let ungated = errors(&run(1.6, false, gate(0.0)));
    eprintln!(
        "max x error: gated {:.3} m, ungated {:.3} m",
        gated.max[0], ungated.max[0]
    );
    // Measured 1.3 against 0.3 cm (28.7 against 14.9 cm before the sliding-foot detector).
    assert!(ungated.max[0] > 1.5 * gated.max[0]);
}
