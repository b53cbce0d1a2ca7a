//! FMU states: fmi2Get/SetFMUstate and fmi2(De)SerializeFMUstate reproduce a trajectory bit
//! for bit, and instances in one process do not interact.

mod common;

use common::{rich_command, Fmu};
use fmi2::abi::fmi2OK;
use fmu_plant_3d::motors::{JOINT_NAMES, LEG_NAMES};

const H: f64 = 1e-3;

/// Puts the rich command of time `t` on the per-motor inputs.
fn command(f: &Fmu, t: f64) {
    let cmd = rich_command(t);
    for (leg, l) in LEG_NAMES.iter().enumerate() {
        for (joint, j) in JOINT_NAMES.iter().enumerate() {
            let c = cmd[3 * leg + joint];
            f.set(&format!("tau_{l}_{j}"), c.tau_n_m);
            f.set(&format!("q_des_{l}_{j}"), c.q_des_rad);
            f.set(&format!("dq_des_{l}_{j}"), c.dq_des_rad_s);
            f.set(&format!("kp_{l}_{j}"), c.kp_n_m_per_rad);
            f.set(&format!("kd_{l}_{j}"), c.kd_n_m_s_per_rad);
        }
    }
}

/// Steps `n` times from step index `k0` under the rich command; every step's outputs.
fn drive(f: &Fmu, k0: usize, n: usize) -> Vec<Vec<u64>> {
    (k0..k0 + n)
        .map(|k| {
            let t = k as f64 * H;
            command(f, t);
            assert_eq!(f.step(t, H), fmi2OK, "t = {t}: {:?}", f.sink.messages());
            f.outputs()
        })
        .collect()
}

fn per_motor(name: &str) -> Fmu {
    Fmu::initialized(
        name,
        &[("per_motor_command", 1.0), ("init_foot_clearance", 0.01)],
    )
}

#[test]
fn get_step_set_step_repeats_the_outputs_bit_for_bit() {
    let f = per_motor("a");
    drive(&f, 0, 850);
    let st = f.get_state();
    let before = f.outputs();
    // Across the push, the flight and the landing: contacts change, the warm start matters.
    let first = drive(&f, 850, 450);
    assert_eq!(f.set_state(st), fmi2OK, "{:?}", f.sink.messages());
    assert_eq!(f.outputs(), before, "outputs right after fmi2SetFMUstate");
    let second = drive(&f, 850, 450);
    assert_eq!(first, second);
    f.free_state(st);
}

#[test]
fn a_serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let a = per_motor("a");
    drive(&a, 0, 900);
    let st = a.get_state();
    let bytes = a.serialize(st);
    a.free_state(st);
    let expected = drive(&a, 900, 500);

    // A fresh instance with default parameters: the state carries them.
    let b = Fmu::initialized("b", &[]);
    let (s, st) = b.deserialize(&bytes);
    assert_eq!(s, fmi2OK, "{:?}", b.sink.messages());
    assert_eq!(b.set_state(st), fmi2OK, "{:?}", b.sink.messages());
    b.free_state(st);
    assert_eq!(b.get("per_motor_command"), 1.0);
    assert_eq!(drive(&b, 900, 500), expected);

    // A corrupted state is refused and names the problem.
    let mut bad = bytes.clone();
    let n = bad.len();
    bad.truncate(n - 9);
    let (s, _) = b.deserialize(&bad);
    assert_ne!(s, fmi2OK);
}

#[test]
fn two_instances_in_one_process_give_identical_results() {
    let a = per_motor("a");
    let b = per_motor("b");
    for k in 0..1200 {
        let t = k as f64 * H;
        command(&a, t);
        command(&b, t);
        assert_eq!(a.step(t, H), fmi2OK);
        // Interleaved: instance b steps while a's outputs are read.
        let oa = a.outputs();
        assert_eq!(b.step(t, H), fmi2OK);
        assert_eq!(oa, b.outputs(), "t = {t}");
    }
    // And on threads.
    let runs: Vec<Vec<Vec<u64>>> = std::thread::scope(|s| {
        let h: Vec<_> = ["c", "d"]
            .iter()
            .map(|n| s.spawn(move || drive(&per_motor(n), 0, 600)))
            .collect();
        h.into_iter().map(|j| j.join().expect("thread")).collect()
    });
    assert_eq!(runs[0], runs[1]);
}

#[test]
fn the_communication_step_does_not_change_the_trajectory() {
    // Two MuJoCo steps per 1 ms, or per 2 x 0.5 ms, with the command held: the same bits.
    let a = per_motor("a");
    let b = per_motor("b");
    for k in 0..400 {
        let t = k as f64 * H;
        command(&a, t);
        command(&b, t);
        assert_eq!(a.step(t, H), fmi2OK);
        assert_eq!(b.step(t, 0.5 * H), fmi2OK);
        assert_eq!(
            b.step(t + 0.5 * H, 0.5 * H),
            fmi2OK,
            "{:?}",
            b.sink.messages()
        );
    }
    for name in [
        "base_x",
        "base_z",
        "base_qy",
        "q_FR_thigh",
        "dq_RL_calf",
        "imu_acc_z",
    ] {
        assert_eq!(a.get(name).to_bits(), b.get(name).to_bits(), "{name}");
    }
}

#[test]
fn sensor_noise_is_reproduced_by_a_rollback_and_spares_the_base_pose() {
    let noisy = Fmu::initialized(
        "noisy",
        &[
            ("per_motor_command", 1.0),
            ("init_foot_clearance", 0.01),
            ("joint_noise_std", 0.01),
            ("imu_gyro_noise_std", 0.02),
            ("noise_seed", 7.0),
        ],
    );
    let exact = per_motor("exact");
    drive(&noisy, 0, 300);
    drive(&exact, 0, 300);
    let st = noisy.get_state();
    let first = drive(&noisy, 300, 50);
    assert_eq!(noisy.set_state(st), fmi2OK);
    assert_eq!(
        drive(&noisy, 300, 50),
        first,
        "the noise is a function of the step"
    );
    noisy.free_state(st);
    drive(&exact, 300, 50);
    // The same physics: the noise is on the outputs only.
    for name in [
        "base_x",
        "base_z",
        "base_qy",
        "dq_FR_thigh",
        "force_FR_z",
        "imu_acc_z",
    ] {
        assert_eq!(
            noisy.get(name).to_bits(),
            exact.get(name).to_bits(),
            "{name}"
        );
    }
    for name in [
        "q_FR_thigh",
        "q_front_hip",
        "imu_pitch_rate",
        "imu_roll_rate",
    ] {
        let d = noisy.get(name) - exact.get(name);
        assert!(d != 0.0 && d.abs() < 0.2, "{name}: noise {d}");
    }
}

#[test]
fn reset_starts_over_like_a_fresh_instance() {
    let a = per_motor("a");
    let fresh = drive(&a, 0, 200);
    assert_eq!(a.reset(), fmi2OK, "{:?}", a.sink.messages());
    a.set("per_motor_command", 1.0);
    a.set("init_foot_clearance", 0.01);
    a.init().unwrap_or_else(|m| panic!("{m}"));
    assert_eq!(drive(&a, 0, 200), fresh);
}
