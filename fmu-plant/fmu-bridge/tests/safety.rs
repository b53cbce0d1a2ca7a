//! The bridge's safety layer over an in-memory link: watchdog, packet checks, limits, e-stop.

use std::time::{Duration, Instant};

use a1_model::PlanarModel;
use fmu_bridge::bridge::{Bridge, BridgeConfig, Limits, Safety};
use fmu_bridge::estimator::EstimatorParams;
use fmu_bridge::mapping::{is_damping, pair_slots, PlanarCommand};
use fmu_bridge::robot::{low_state, Sensed, SensorErrors};
use fmu_bridge::transport::{MemoryTransport, Transport};
use fmu_bridge::wire::{LowCmd, LowState};

fn config() -> BridgeConfig {
    let robot = a1_model::A1Params::nominal();
    BridgeConfig {
        watchdog_s: 0.010,
        connect_timeout_s: 0.5,
        damping_kd: 2.0,
        abduction_kp: 40.0,
        abduction_kd: 1.0,
        limits: Limits {
            torque_n_m: 33.5,
            hip_range_rad: robot.hip_range_rad,
            knee_range_rad: robot.knee_range_rad,
            speed_rad_s: 21.0,
            kp_max: 200.0,
            kd_max: 20.0,
            joint_limit_margin_rad: 0.1,
            abduction_limit_rad: 0.5,
        },
        foot_force_scale: 1.0,
        foot_force_offset: 0.0,
        estimator: EstimatorParams::default(),
        stones: vec![[-2.0, 20.0, 0.0]],
        start_x: None,
    }
}

fn standing() -> Sensed {
    Sensed {
        accel_body_m_s2: [0.0, 9.81],
        q_rad: [0.9, -1.8, 0.9, -1.8],
        foot_force_n: [[0.0, 60.0], [0.0, 60.0]],
        ..Sensed::default()
    }
}

fn state(tick: u32) -> LowState {
    low_state(&standing(), &SensorErrors::default(), tick, 0)
}

fn connected() -> (Bridge, MemoryTransport) {
    let (a, mut robot) = MemoryTransport::pair();
    let mut b = Bridge::new(config(), PlanarModel::nominal(), Box::new(a));
    robot.send(&state(1000).encode()).unwrap();
    b.connect().unwrap();
    commands(&mut robot); // the damping sent while connecting
    (b, robot)
}

fn commands(robot: &mut MemoryTransport) -> Vec<LowCmd> {
    let mut buf = [0u8; 2048];
    let mut out = Vec::new();
    while let Some(n) = robot.try_recv(&mut buf).unwrap() {
        out.push(LowCmd::decode(&buf[..n]).unwrap());
    }
    out
}

#[test]
fn connect_times_out_with_a_message_and_sends_only_damping_meanwhile() {
    let (a, mut robot) = MemoryTransport::pair();
    let mut cfg = config();
    cfg.connect_timeout_s = 0.02;
    let mut b = Bridge::new(cfg, PlanarModel::nominal(), Box::new(a));
    let err = b.connect().unwrap_err();
    assert!(err.contains("no valid LowState"), "{err}");
    let sent = commands(&mut robot);
    assert!(sent.len() >= 10, "{} commands in 20 ms", sent.len());
    assert!(sent.iter().all(|c| c.motor[..12].iter().all(is_damping)));
}

#[test]
fn watchdog_fires_within_its_time_and_latches_damping() {
    let (mut b, mut robot) = connected();
    let cmd = PlanarCommand {
        tau_n_m: [1.0; 4],
        ..PlanarCommand::default()
    };
    // States every millisecond: no stop.
    for k in 0..20u32 {
        robot.send(&state(2000 + 1000 * k).encode()).unwrap();
        b.step(&cmd, false).unwrap();
        std::thread::sleep(Duration::from_millis(1));
    }
    let live = commands(&mut robot);
    assert!(live.iter().all(|c| !is_damping(&c.motor[1])));
    // The link is cut: the step that finds the newest state older than 10 ms fails.
    let cut = Instant::now();
    let err = loop {
        match b.step(&cmd, false) {
            Ok(()) => std::thread::sleep(Duration::from_micros(500)),
            Err(e) => break e,
        }
        assert!(cut.elapsed() < Duration::from_millis(100), "no watchdog");
    };
    let fired_after = cut.elapsed();
    assert!(err.contains("watchdog"), "{err}");
    // Fired after 10 ms since the last state (which came up to a step before the cut), on the
    // first step past it: the steps are 0.5 ms apart, the upper bound leaves 15 ms for the
    // scheduler of a loaded test machine.
    assert!(fired_after >= Duration::from_millis(8), "{fired_after:?}");
    assert!(fired_after < Duration::from_millis(25), "{fired_after:?}");
    assert_eq!(b.watchdog_events(), 1);
    let last = commands(&mut robot);
    assert!(last.last().unwrap().motor[..12].iter().all(is_damping));
    // Latched: states coming back do not resume commands.
    robot.send(&state(100_000).encode()).unwrap();
    let again = b.step(&cmd, false).unwrap_err();
    assert!(again.contains("stopped"), "{again}");
    assert!(commands(&mut robot)
        .iter()
        .all(|c| c.motor[..12].iter().all(is_damping)));
    assert!(matches!(b.safety(), Safety::Stopped(_)));
}

#[test]
fn corrupt_duplicated_and_old_states_are_counted_and_never_applied() {
    let (mut b, mut robot) = connected();
    let cmd = PlanarCommand::default();
    let mut moved = standing();
    moved.q_rad[0] = 1.2;
    let good = low_state(&moved, &SensorErrors::default(), 3000, 0).encode();
    let mut corrupt = good;
    corrupt[100] ^= 0x01;
    robot.send(&corrupt).unwrap();
    robot.send(&good[..500]).unwrap();
    b.step(&cmd, false).unwrap();
    // Nothing applied: still the first state's joint.
    assert!((b.outputs().joints.q_rad[0] - 0.9).abs() < 1e-6);
    robot.send(&good).unwrap();
    robot.send(&good).unwrap(); // duplicate
    robot.send(&state(2000).encode()).unwrap(); // older than 3000
    b.step(&cmd, false).unwrap();
    assert!((b.outputs().joints.q_rad[0] - 1.2).abs() < 1e-6);
    let c = b.counters();
    assert_eq!(
        (
            c.crc_errors,
            c.malformed,
            c.duplicates,
            c.out_of_order,
            c.accepted
        ),
        (1, 1, 1, 1, 2)
    );
    // A non-finite value with a valid CRC is refused too.
    let mut nan = moved;
    nan.q_rad[1] = f64::NAN;
    robot
        .send(&low_state(&nan, &SensorErrors::default(), 4000, 0).encode())
        .unwrap();
    b.step(&cmd, false).unwrap();
    assert_eq!(b.counters().malformed, 2);
    assert!(b.outputs().joints.q_rad[1].is_finite());
}

#[test]
fn limits_are_enforced_before_sending_and_the_e_stop_latches() {
    let (mut b, mut robot) = connected();
    let cmd = PlanarCommand {
        tau_n_m: [50.0, -50.0, 10.0, 0.0],
        q_des_rad: [5.0, 0.0, 0.9, -3.0],
        dq_des_rad_s: [30.0, 0.0, 0.0, -30.0],
        kp_n_m_per_rad: [500.0, 50.0, 50.0, 50.0],
        kd_n_m_s_per_rad: [50.0, 2.0, 2.0, 2.0],
    };
    robot.send(&state(2000).encode()).unwrap();
    b.step(&cmd, false).unwrap();
    let sent = commands(&mut robot);
    let m = &sent.last().unwrap().motor;
    let robot_params = a1_model::A1Params::nominal();
    let (fh, _) = pair_slots(0);
    let (fk, _) = pair_slots(1);
    let (rk, _) = pair_slots(3);
    assert_eq!(m[fh].tau_n_m, 33.5);
    assert_eq!(m[fk].tau_n_m, -33.5);
    assert_eq!(
        f64::from(m[fh].q_rad),
        robot_params.hip_range_rad[1] as f32 as f64
    );
    assert_eq!(
        f64::from(m[fk].q_rad),
        robot_params.knee_range_rad[1] as f32 as f64
    );
    assert_eq!(
        f64::from(m[rk].q_rad),
        robot_params.knee_range_rad[0] as f32 as f64
    );
    assert_eq!((m[fh].dq_rad_s, m[rk].dq_rad_s), (21.0, -21.0));
    assert_eq!(
        (m[fh].kp_n_m_per_rad, m[fh].kd_n_m_s_per_rad),
        (200.0, 20.0)
    );
    assert_eq!(b.counters().limited_commands, 1);
    // Non-finite commands are never sent.
    let mut bad = PlanarCommand::default();
    bad.tau_n_m[2] = f64::NAN;
    let err = b.step(&bad, false).unwrap_err();
    assert!(err.contains("non-finite"), "{err}");
    assert!(commands(&mut robot)
        .iter()
        .all(|c| c.motor[..12].iter().all(is_damping)));

    let (mut b, mut robot) = connected();
    robot.send(&state(2000).encode()).unwrap();
    let err = b.step(&PlanarCommand::default(), true).unwrap_err();
    assert!(err.contains("emergency stop"));
    assert!(b.step(&PlanarCommand::default(), false).is_err());
    assert!(commands(&mut robot)
        .iter()
        .all(|c| c.motor[..12].iter().all(is_damping)));
}

#[test]
fn a_joint_beyond_its_range_stops_the_robot() {
    let (mut b, mut robot) = connected();
    let mut s = standing();
    s.q_rad[1] = -0.5; // knee range ends at -0.916 rad, margin 0.1
    robot
        .send(&low_state(&s, &SensorErrors::default(), 2000, 0).encode())
        .unwrap();
    let err = b.step(&PlanarCommand::default(), false).unwrap_err();
    assert!(err.contains("joint limit"), "{err}");
}

/// The hip abduction motors get the configured joint PD (the FMU's `abduction_kp`,
/// `abduction_kd`) around 0 rad, with no feed-forward, on all four legs, whatever the planar
/// command does; the A1's motor controller then applies `Kp (0 − q) + Kd (0 − dq)`.
#[test]
fn abduction_pd_gains_reach_all_four_abduction_motors() {
    let (a, mut robot) = MemoryTransport::pair();
    let mut cfg = config();
    cfg.abduction_kp = 55.0;
    cfg.abduction_kd = 1.5;
    let mut b = Bridge::new(cfg, PlanarModel::nominal(), Box::new(a));
    robot.send(&state(1000).encode()).unwrap();
    b.connect().unwrap();
    commands(&mut robot);
    let cmd = PlanarCommand {
        tau_n_m: [5.0, -5.0, 5.0, -5.0],
        q_des_rad: [0.9, -1.8, 0.9, -1.8],
        kp_n_m_per_rad: [80.0; 4],
        kd_n_m_s_per_rad: [3.0; 4],
        ..PlanarCommand::default()
    };
    robot.send(&state(2000).encode()).unwrap();
    b.step(&cmd, false).unwrap();
    let sent = commands(&mut robot);
    let last = sent.last().expect("a command was sent");
    for slot in fmu_bridge::mapping::ABDUCTION_SLOTS {
        let m = &last.motor[slot];
        assert_eq!(m.mode, fmu_bridge::wire::MODE_SERVO, "slot {slot}");
        assert_eq!(
            (m.q_rad, m.dq_rad_s, m.tau_n_m),
            (0.0, 0.0, 0.0),
            "slot {slot}"
        );
        assert_eq!(
            (m.kp_n_m_per_rad, m.kd_n_m_s_per_rad),
            (55.0, 1.5),
            "slot {slot}"
        );
        // What the motor applies at 0.05 rad, 0.2 rad/s of abduction: a restoring torque.
        let (q, dq) = (0.05f32, 0.2f32);
        let tau =
            m.tau_n_m + m.kp_n_m_per_rad * (m.q_rad - q) + m.kd_n_m_s_per_rad * (m.dq_rad_s - dq);
        assert!(
            (tau - (-55.0 * 0.05 - 1.5 * 0.2)).abs() < 1e-5,
            "slot {slot}: {tau}"
        );
    }
    // The planar joints still get their own gains.
    let (r, l) = pair_slots(0);
    assert_eq!(last.motor[r].kp_n_m_per_rad, 80.0);
    assert_eq!(last.motor[l].kp_n_m_per_rad, 80.0);
}
