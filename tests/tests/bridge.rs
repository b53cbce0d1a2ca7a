//! The packaged A1Bridge FMU: the A1Plant interface, and a short run over UDP loopback against a
//! robot thread speaking the A1's wire format, ending with the link watchdog.

use std::net::UdpSocket;
use std::time::{Duration, Instant};

use fmi_master::{port_differences, ports, Fmu, OpenOptions, UnpackedFmu};
use fmu_bridge::robot::{low_state, Sensed, SensorErrors};
use fmu_bridge::wire::LowCmd;
use tests::fmu;

#[test]
fn a1bridge_offers_exactly_the_a1plant_inputs_and_outputs() {
    let plant = UnpackedFmu::open(fmu("A1Plant"), &OpenOptions::default()).unwrap();
    let bridge = UnpackedFmu::open(fmu("A1Bridge"), &OpenOptions::default()).unwrap();
    let d = port_differences(
        &ports(plant.model_description()),
        &ports(bridge.model_description()),
    );
    assert!(d.is_empty(), "{d:#?}");
}

fn vr(f: &Fmu, name: &str) -> u32 {
    f.model_description()
        .model_variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no {name}"))
        .value_reference
}

/// A robot standing still: answers whoever commands it, every millisecond, for `live`.
fn robot(live: Duration) -> (String, std::thread::JoinHandle<Vec<LowCmd>>) {
    let sock = UdpSocket::bind("127.0.0.1:0").unwrap();
    sock.set_nonblocking(true).unwrap();
    let addr = sock.local_addr().unwrap().to_string();
    let h = std::thread::spawn(move || {
        let s = Sensed {
            accel_body_m_s2: [0.0, 9.81],
            q_rad: [0.9, -1.8, 0.9, -1.8],
            foot_force_n: [[0.0, 55.0], [0.0, 67.0]],
            ..Sensed::default()
        };
        let start = Instant::now();
        let mut peer = None;
        let mut cmds = Vec::new();
        let mut buf = [0u8; 2048];
        let mut tick = 0u32;
        while start.elapsed() < live {
            while let Ok((n, from)) = sock.recv_from(&mut buf) {
                peer = Some(from);
                if let Ok(c) = LowCmd::decode(&buf[..n]) {
                    cmds.push(c);
                }
            }
            if let Some(p) = peer {
                tick += 1000;
                let _ = sock.send_to(
                    &low_state(&s, &SensorErrors::default(), tick, 0).encode(),
                    p,
                );
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        cmds
    });
    (addr, h)
}

#[test]
fn bridge_runs_over_loopback_and_its_watchdog_discards_the_step() {
    let f = Fmu::open(fmu("A1Bridge")).unwrap();
    let (addr, robot) = robot(Duration::from_millis(300));
    let mut inst = f.instantiate("bridge", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_string(&[vr(&f, "robot_address")], &[addr.as_str()])
        .unwrap();
    // 50 ms: the robot thread must not trip the watchdog by being descheduled on a loaded
    // test machine before the test cuts it.
    inst.set_real(&[vr(&f, "watchdog")], &[0.05]).unwrap();
    inst.set_real(&[vr(&f, "kp_front_hip")], &[50.0]).unwrap();
    inst.set_real(&[vr(&f, "q_des_front_hip")], &[0.9]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    let start = Instant::now();
    let err = loop {
        match inst.do_step(t, 1e-3, true) {
            Ok(()) => t += 1e-3,
            Err(e) => break e,
        }
        assert!(start.elapsed() < Duration::from_secs(2), "no watchdog");
        std::thread::sleep(Duration::from_millis(1));
    };
    // It ran while the robot answered, then stopped on the watchdog.
    assert!(t > 0.1, "only {t} s before {err}");
    let text: Vec<String> = err.messages().iter().map(|m| m.message.clone()).collect();
    assert!(
        text.iter().any(|m| m.contains("watchdog")),
        "{err}: {text:?}"
    );
    let mut fired = [false];
    inst.get_boolean(&[vr(&f, "watchdog_fired")], &mut fired)
        .unwrap();
    assert!(fired[0]);
    // Standing on stone 0 of the XML's default map: a trunk height of a standing A1.
    let mut z = [0.0];
    inst.get_real(&[vr(&f, "base_z")], &mut z).unwrap();
    assert!((0.2..0.35).contains(&z[0]), "base_z {}", z[0]);
    let cmds = robot.join().unwrap();
    let servo: Vec<&LowCmd> = cmds
        .iter()
        .filter(|c| c.motor[1].kp_n_m_per_rad == 50.0)
        .collect();
    assert!(servo.len() > 50, "{} commands with the PD", servo.len());
    // Both front hips got the command, the abduction its hold.
    assert_eq!(servo[0].motor[1], servo[0].motor[4]);
    assert_eq!(servo[0].motor[0].kp_n_m_per_rad, 40.0);
}

#[test]
fn the_bridge_assumes_the_plants_default_start_pose_before_its_first_state() {
    let plant = UnpackedFmu::open(fmu("A1Plant"), &OpenOptions::default()).unwrap();
    let md = plant.model_description();
    for (k, j) in ["front_hip", "front_knee", "rear_hip", "rear_knee"]
        .iter()
        .enumerate()
    {
        let v = md
            .model_variables
            .iter()
            .find(|v| v.name == format!("init_q_{j}"))
            .unwrap();
        let start = match &v.start {
            Some(model_description::Start::Real(x)) => *x,
            other => panic!("init_q_{j}: {other:?}"),
        };
        assert_eq!(
            start,
            fmu_bridge::bridge::ASSUMED_STANDING_Q[k],
            "init_q_{j}"
        );
    }
}
