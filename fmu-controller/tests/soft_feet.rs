//! The two sagittal departures for a plant with soft feet (the 3D plant's sink 4–5 cm under a
//! landing): a jump distance bias that plans the trunk's flight longer while the feet keep
//! their targets, and a landing rear leg that waits for its contact before it takes the
//! gait's stance torque. Both are off by default; driven with synthetic measurements, no
//! physics.

#[path = "closed_loop/mod.rs"]
mod closed_loop;

use std::sync::Arc;

use a1_model::{idx, PlanarModel, QVec};
use closed_loop::{library, Course, KnownCourse};
use fmu_controller::schedule::{ScheduleInput, ScheduleState, Scheduler, SchedulerConfig};
use fmu_controller::srb::LegForces;
use fmu_controller::tracker::{LegMode, Tracker, TrackerConfig, TrackerInput};
use nalgebra::Vector2;

const MS: f64 = 1e-3;

/// Feet at the front/rear x given on a stone top at z = 0, the trunk well above them.
fn feet(front_x: f64, rear_x: f64, contact: [bool; 2]) -> ScheduleInput {
    let r = PlanarModel::nominal().geometry.foot_radius_m;
    ScheduleInput {
        foot_m: [Vector2::new(front_x, r), Vector2::new(rear_x, r)],
        trunk_m: Vector2::new(0.5 * (front_x + rear_x), 0.4),
        contact,
    }
}

fn run_until(
    sch: &Scheduler,
    mut s: ScheduleState,
    input: &ScheduleInput,
    until: impl Fn(&ScheduleState) -> bool,
) -> ScheduleState {
    for _ in 0..3000 {
        if until(&s) {
            return s;
        }
        s = sch.advance(&s, input, 1).expect("advances");
    }
    panic!("condition not reached");
}

/// From standing on stone 0 to the front touchdown on stone 1, with `config`.
fn landed_on_stone_1(config: SchedulerConfig) -> (Scheduler, ScheduleState, Course) {
    let course = Course::paper(false);
    let sch = Scheduler::new(
        Arc::clone(&library()),
        PlanarModel::nominal(),
        course.known(),
        config,
    )
    .expect("valid");
    let stand = feet(course.front_target(0), course.rear_target(0), [true; 2]);
    let s = sch.initial(&stand).expect("initial");
    let s = run_until(&sch, s, &stand, |s| s.segment.ticks >= 0);
    let t_pre = s.segment.playback.prelanding_s().expect("flight");
    let air = feet(0.0, 0.0, [false; 2]);
    let s = run_until(&sch, s, &air, |s| s.gait_time_s(MS) >= t_pre);
    let x = course.front_target(1);
    let s = sch
        .advance(&s, &feet(x, x - 0.366, [true, false]), 1)
        .expect("touchdown");
    (sch, s, course)
}

/// The world x where the segment's reference puts the front foot at its last knot.
fn planned_front_landing(s: &ScheduleState) -> f64 {
    s.segment.origin_m.x + s.segment.playback.last_knot().foot_m[0].x
}

#[test]
fn the_distance_bias_lengthens_the_jump_not_the_landing() {
    let bias = 0.03;
    let (_, plain, course) = landed_on_stone_1(SchedulerConfig::default());
    let (_, biased, _) = landed_on_stone_1(SchedulerConfig {
        distance_bias_m: bias,
        ..SchedulerConfig::default()
    });
    // Anchored on the same measured foothold (the origin moves with the gait's first-knot foot
    // by under a millimetre across the library)...
    assert!((plain.segment.origin_m - biased.segment.origin_m).norm() < 1e-3);
    // ... the reference jumps `bias` further and its front foot ends that far past the target,
    // which the tracker's landing shift takes back.
    let d = biased.segment.playback.distance_m() - plain.segment.playback.distance_m();
    assert!((d - bias).abs() < 2e-3, "{d}");
    let target = course.front_target(2);
    assert!((planned_front_landing(&plain) - target).abs() < 1e-9);
    assert!((planned_front_landing(&biased) - target - bias).abs() < 1e-9);
    // At the end of that jump's flight the landing front foot is aimed at the target itself.
    let (sch, s, _) = landed_on_stone_1(SchedulerConfig {
        distance_bias_m: bias,
        ..SchedulerConfig::default()
    });
    let end = s.segment.playback.duration_s();
    let air = feet(0.0, 0.0, [false; 2]);
    let s = run_until(&sch, s, &air, |s| s.gait_time_s(MS) >= end - MS - 1e-9);
    let out = torques_at(&sch, &s, false, false);
    assert_eq!(out.leg_mode[0], LegMode::Landing);
    let aim = out.foot_target_m[0].expect("a landing front foot has a target");
    assert!((aim.x - target).abs() < 1e-9, "{} vs {target}", aim.x);
}

/// The tracker's torques at gait time `t_s` of the periodic segment `s`, the robot posed as the
/// reference there, the rear foot `rear_down` or not.
fn torques_at(
    sch: &Scheduler,
    s: &ScheduleState,
    wait_for_contact: bool,
    rear_down: bool,
) -> fmu_controller::tracker::TrackerOutput {
    let tracker = Tracker::new(
        sch.clone(),
        TrackerConfig {
            stance_torque_waits_for_contact: wait_for_contact,
            ..TrackerConfig::default()
        },
    );
    let t = s.gait_time_s(MS);
    let knot = s.segment.playback.knot_at(t);
    let mut q: QVec = knot.q;
    q[idx::X] += s.segment.origin_m.x;
    q[idx::Z] += s.segment.origin_m.y;
    let input = TrackerInput {
        q,
        qd: knot.v,
        contact: [true, rear_down],
        mpc_force_n: LegForces::zeros(),
        mpc_reference_force_n: LegForces::zeros(),
    };
    tracker.law(s, &input)
}

#[test]
fn a_landing_rear_leg_in_the_air_keeps_its_flight_torque() {
    let (sch, s, course) = landed_on_stone_1(SchedulerConfig::default());
    let p = Arc::clone(&s.segment.playback);
    let t_rl = p
        .rear_landing_s()
        .expect("a periodic gait lands its rear feet");
    // 3 ms before the planned rear touchdown: inside the first rear stance knot's window.
    let x = course.front_target(1);
    let front_only = feet(x, x - 0.366, [true, false]);
    let s = run_until(&sch, s, &front_only, |s| {
        s.gait_time_s(MS) >= t_rl - 3.0 * MS - 1e-9
    });
    let t = s.gait_time_s(MS);
    let stance = p.joint_reference(t);
    assert!(
        stance.stance[1],
        "the reference has the rear leg in stance at {t}"
    );
    let flight = p.joint_reference(t_rl - p.dt_s()).tau_n_m;
    assert!(!p.joint_reference(t_rl - p.dt_s()).stance[1]);
    // The stance torque is much larger than the flight torque it follows: what the flag is for.
    assert!(
        (stance.tau_n_m[3] - flight[3]).abs() > 10.0,
        "{stance:?} / {flight}"
    );

    let as_scheduled = torques_at(&sch, &s, false, false);
    let waiting = torques_at(&sch, &s, true, false);
    assert_eq!(as_scheduled.leg_mode[1], LegMode::Landing);
    assert_eq!(waiting.leg_mode[1], LegMode::Landing);
    // The same Cartesian PD on both: the rear torques differ by exactly τ_d's change...
    for j in [2, 3] {
        let d = as_scheduled.joint_torque_n_m[j] - waiting.joint_torque_n_m[j];
        assert!(
            (d - (stance.tau_n_m[j] - flight[j])).abs() < 1e-9,
            "joint {j}: {d}"
        );
    }
    // ... and the front leg, in stance, is not touched.
    for j in [0, 1] {
        assert_eq!(
            as_scheduled.joint_torque_n_m[j],
            waiting.joint_torque_n_m[j]
        );
    }
    // Once the rear foot is measured down, the flag changes nothing.
    let down_plain = torques_at(&sch, &s, false, true);
    let down_waiting = torques_at(&sch, &s, true, true);
    assert_eq!(down_plain.joint_torque_n_m, down_waiting.joint_torque_n_m);
    // Nor before the rear stance window opens.
    let mut early = s.clone();
    early.segment.ticks = (0.5 * t_rl / MS).round() as i64;
    let a = torques_at(&sch, &early, false, false);
    let b = torques_at(&sch, &early, true, false);
    assert_eq!(a.joint_torque_n_m, b.joint_torque_n_m);
}

#[test]
fn the_rear_landing_reach_aims_the_rear_foot_below_its_posture() {
    let (sch, s, course) = landed_on_stone_1(SchedulerConfig::default());
    let t_rl = s.segment.playback.rear_landing_s().expect("a rear landing");
    // 10 ms before the planned rear touchdown, past the rear floor over the near edge.
    let x = course.front_target(1);
    let front_only = feet(x, x - 0.366, [true, false]);
    let s = run_until(&sch, s, &front_only, |s| {
        s.gait_time_s(MS) >= t_rl - 10.0 * MS - 1e-9
    });
    let aim = |reach: f64, rear_down: bool| {
        let tracker = Tracker::new(
            sch.clone(),
            TrackerConfig {
                rear_landing_reach_m: reach,
                ..TrackerConfig::default()
            },
        );
        let t = s.gait_time_s(MS);
        let knot = s.segment.playback.knot_at(t);
        let mut q: QVec = knot.q;
        q[idx::X] += s.segment.origin_m.x;
        q[idx::Z] += s.segment.origin_m.y;
        let out = tracker.law(
            &s,
            &TrackerInput {
                q,
                qd: knot.v,
                contact: [true, rear_down],
                mpc_force_n: LegForces::zeros(),
                mpc_reference_force_n: LegForces::zeros(),
            },
        );
        (out.leg_mode[1], out.foot_target_m[1])
    };
    let (mode, posture) = aim(0.0, false);
    assert_eq!(mode, LegMode::Landing);
    let (_, reaching) = aim(0.04, false);
    let (posture, reaching) = (posture.expect("aimed"), reaching.expect("aimed"));
    assert!(
        (posture.y - reaching.y - 0.04).abs() < 1e-12,
        "{posture} / {reaching}"
    );
    assert_eq!(posture.x, reaching.x);
}
