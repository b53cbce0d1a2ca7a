//! The scheduler's gait choice for given stone maps: which gait, which `D_step`, where it is
//! placed, and how touchdowns re-time it. Driven with synthetic measurements (foot positions
//! and contact flags), no physics.

#[path = "closed_loop/mod.rs"]
mod closed_loop;

use std::sync::Arc;

use a1_model::PlanarModel;
use closed_loop::{library, Course, KnownCourse};
use fmu_controller::schedule::{
    kind_code, kind_to_code, Failure, ScheduleInput, ScheduleState, Scheduler, SchedulerConfig,
};
use fmu_controller::stones::{KnownStone, StoneMap};
use gaits::gait::GaitKind;
use gaits::library::Library;
use nalgebra::Vector2;

const MS: f64 = 1e-3;

fn scheduler(lib: &Arc<Library>, stones: StoneMap, retime: bool) -> Scheduler {
    let config = SchedulerConfig {
        retime,
        ..SchedulerConfig::default()
    };
    Scheduler::new(Arc::clone(lib), PlanarModel::nominal(), stones, config).expect("valid")
}

/// Where the segment's reference puts the front foot centre at its last knot (world x).
fn planned_front_landing(s: &ScheduleState) -> f64 {
    s.segment.origin_m.x + s.segment.playback.last_knot().foot_m[0].x
}

/// Feet standing at the front/rear x given, on a stone top at `z` (foot centres one radius up).
fn feet(front_x: f64, rear_x: f64, z: f64, contact: [bool; 2]) -> ScheduleInput {
    let r = PlanarModel::nominal().geometry.foot_radius_m;
    // The trunk a leg length (0.4 m) above the stone, higher than any reference puts it: these
    // tests are about the schedule, never about a trunk that sinks ("too low").
    ScheduleInput {
        foot_m: [Vector2::new(front_x, z + r), Vector2::new(rear_x, z + r)],
        trunk_m: Vector2::new(0.5 * (front_x + rear_x), z + 0.4),
        contact,
    }
}

/// Advances through samples with `input` until `until` holds (at most `limit` samples).
fn run_until(
    sch: &Scheduler,
    mut s: ScheduleState,
    input: &ScheduleInput,
    limit: usize,
    until: impl Fn(&ScheduleState) -> bool,
) -> ScheduleState {
    for _ in 0..limit {
        if until(&s) {
            return s;
        }
        s = sch.advance(&s, input, 1).expect("advances");
    }
    panic!("condition not reached in {limit} samples");
}

#[test]
fn each_jump_is_aimed_from_the_measured_foothold_at_the_next_target() {
    let lib = library();
    let course = Course::paper(false);
    let map = course.known();
    let sch = scheduler(&lib, map.clone(), true);
    let d = map.foot_spacing_m();
    // Standing on stone 0 with the feet on their targets.
    let stand = feet(
        course.front_target(0),
        course.rear_target(0),
        0.0,
        [true; 2],
    );
    let mut s = sch.initial(&stand).expect("initial");
    assert_eq!(s.segment.playback.kind(), GaitKind::Start);
    assert_eq!(s.segment.stone, 0);
    assert!(s.hold, "standing still before the start");
    // The start gait begins after settle_s, placed where the robot stands.
    s = run_until(&sch, s, &stand, 1000, |s| s.segment.ticks >= 0);
    assert!(!s.hold);
    // D solves "the reference front foot lands on the next target": exact to the fixed-point
    // iteration's round-off (the gait is linear in D within a library bracket).
    let target = map.front_target_m(1).expect("stone 1");
    assert!((planned_front_landing(&s) - target).abs() < 1e-9);
    // The measured distance is the stone distance up to the foot's rolling offset (mm).
    assert!((s.segment.playback.distance_m() - course.distances_m[0]).abs() < 5e-3);

    // Flight: no contact until the touchdown window, then the front foot lands 2 cm long,
    // 1 cm high (a stone height the robot did not know).
    let air = feet(0.0, 0.0, 0.5, [false; 2]);
    let t_pre = s.segment.playback.prelanding_s().expect("ends in flight");
    s = run_until(&sch, s, &air, 2000, |s| {
        s.gait_time_s(MS) >= t_pre - 0.05 + 1e-9
    });
    let seq = s.seq;
    let land = feet(target + 0.02, target - d, 0.01, [true, false]);
    s = sch.advance(&s, &land, 1).expect("touchdown");
    assert_eq!(s.segment.playback.kind(), GaitKind::Periodic);
    assert_eq!(s.segment.stone, 1);
    assert_eq!(s.segment.ticks, 0);
    assert_eq!(s.seq, seq + 1);
    assert_eq!(s.jumps, 1);
    let l = s.landing.expect("a landing is reported");
    assert_eq!((l.stone, l.leg), (1, 0));
    assert!((l.error_m - 0.02).abs() < 1e-12);
    // Anchored at the measured foothold, in x and z (the stone top at 1 cm)...
    let first = s.segment.playback.first_knot().foot_m[0];
    assert!((s.segment.origin_m + first - land.foot_m[0]).norm() < 1e-12);
    // The stone top in the gait frame is where the reference foot stands; interpolating `q`
    // (3b) moves the first-knot foot of an interpolated gait by < 1 mm off the stone top.
    assert!((s.segment.origin_m.y - 0.01).abs() < 1e-3);
    // ... and aimed at stone 2's target: 2 cm shorter than the stone distance.
    let target2 = map.front_target_m(2).expect("stone 2");
    assert!((planned_front_landing(&s) - target2).abs() < 1e-9);
    assert!((s.segment.playback.distance_m() - (course.distances_m[1] - 0.02)).abs() < 5e-3);
}

#[test]
fn the_last_landing_starts_the_stop_gait_with_the_arriving_distance() {
    let lib = library();
    // Two jumps: stone 0 → 1 → 2 (last).
    let course = Course {
        distances_m: vec![0.72, 0.81],
        ..Course::paper(false)
    };
    let map = course.known();
    let sch = scheduler(&lib, map.clone(), true);
    let stand = feet(
        course.front_target(0),
        course.rear_target(0),
        0.0,
        [true; 2],
    );
    let mut s = sch.initial(&stand).expect("initial");
    s = run_until(&sch, s, &stand, 1000, |s| s.segment.ticks >= 0);
    let air = feet(0.0, 0.0, 0.5, [false; 2]);
    for stone in 1..=2 {
        let t_pre = s.segment.playback.prelanding_s().expect("ends in flight");
        let arriving = s.segment.playback.distance_m();
        s = run_until(&sch, s, &air, 2000, |s| s.gait_time_s(MS) >= t_pre);
        let x = course.front_target(stone);
        s = sch
            .advance(&s, &feet(x, x - 0.366, 0.0, [true, false]), 1)
            .expect("touchdown");
        assert_eq!(s.segment.stone, stone);
        if stone == 2 {
            assert_eq!(s.segment.playback.kind(), GaitKind::Stop);
            assert_eq!(s.segment.playback.distance_m(), arriving);
        } else {
            assert_eq!(s.segment.playback.kind(), GaitKind::Periodic);
            // Rear lands on time; double contact and the take-off follow.
            let rear = feet(x, x - 0.366, 0.0, [true, true]);
            let t_rl = s.segment.playback.rear_landing_s().expect("landing");
            s = run_until(&sch, s, &air, 200, |s| s.gait_time_s(MS) >= t_rl - 1e-9);
            s = sch.advance(&s, &rear, 1).expect("rear");
            assert!(s.segment.rear_down);
        }
    }
    // The stop gait ends standing: done, reference held at its end.
    let x = course.front_target(2);
    let stand2 = feet(x, x - 0.366, 0.0, [true; 2]);
    s = run_until(&sch, s, &stand2, 2000, |s| s.done);
    assert!(s.hold);
    assert!(s.gait_time_s(MS) >= s.segment.playback.duration_s() - 1e-9);
    let cmd = s.command(MS);
    assert_eq!(kind_to_code(cmd.kind), kind_code::STOP);
}

#[test]
fn a_jump_beyond_the_library_is_clamped_and_flagged() {
    let lib = library();
    let [_, max] = lib.range(GaitKind::Start).expect("start gaits");
    let stones = [
        KnownStone {
            x_start_m: -0.75,
            length_m: 1.0,
        },
        // 1.3 m between the targets: beyond the 1.0 m library.
        KnownStone {
            x_start_m: 1.05,
            length_m: 1.0,
        },
    ];
    let map = StoneMap::new(&stones, 0.366, 0.5).expect("valid");
    let sch = scheduler(&lib, map, true);
    let s = sch
        .initial(&feet(0.183, -0.183, 0.0, [true; 2]))
        .expect("initial");
    assert!(s.segment.clamped);
    assert_eq!(s.segment.playback.distance_m(), max);
}

/// Standing on stone 0 with the feet on their targets, through the start gait's settling and
/// its flight, to the start of its pre-landing configuration.
fn to_first_prelanding(sch: &Scheduler, course: &Course) -> ScheduleState {
    let stand = feet(
        course.front_target(0),
        course.rear_target(0),
        0.0,
        [true; 2],
    );
    let s = sch.initial(&stand).expect("initial");
    let s = run_until(sch, s, &stand, 1000, |s| s.segment.ticks >= 0);
    let t_pre = s.segment.playback.prelanding_s().expect("flight");
    let air = feet(0.0, 0.0, 0.5, [false; 2]);
    run_until(sch, s, &air, 2000, |s| s.gait_time_s(MS) >= t_pre)
}

/// A scheduler at the front touchdown of a periodic gait (gait time 0).
fn landed(retime: bool) -> (Scheduler, ScheduleState, ScheduleInput) {
    let lib = library();
    let course = Course::paper(false);
    let sch = scheduler(&lib, course.known(), retime);
    let mut s = to_first_prelanding(&sch, &course);
    let x = course.front_target(1);
    let front_only = feet(x, x - 0.366, 0.0, [true, false]);
    s = sch.advance(&s, &front_only, 1).expect("touchdown");
    assert_eq!(s.segment.ticks, 0);
    (sch, s, front_only)
}

#[test]
fn an_early_rear_touchdown_moves_the_reference_to_double_contact() {
    let (sch, mut s, front_only) = landed(true);
    for _ in 0..50 {
        s = sch.advance(&s, &front_only, 1).expect("front stance");
    }
    assert_eq!(s.segment.ticks, 50);
    let seq = s.seq;
    let mut both = front_only;
    both.contact = [true, true];
    s = sch.advance(&s, &both, 1).expect("rear down");
    // Rear landed at 51 ms instead of 80 ms: the reference jumps to double contact and the
    // MPC is told (a new seq).
    assert_eq!(s.segment.ticks, 80);
    assert!(s.segment.rear_down);
    assert_eq!(s.seq, seq + 1);
    assert_eq!(s.landing.map(|l| l.leg), Some(1));
    // Without re-timing the reference keeps its own clock.
    let (sch, mut s, front_only) = landed(false);
    for _ in 0..50 {
        s = sch.advance(&s, &front_only, 1).expect("front stance");
    }
    s = sch.advance(&s, &both, 1).expect("rear down");
    assert_eq!(s.segment.ticks, 51);
}

#[test]
fn a_late_rear_touchdown_holds_the_reference_for_at_most_the_wait() {
    let (sch, mut s, front_only) = landed(true);
    let wait = (sch.config().max_rear_wait_s / MS).round() as i64;
    for _ in 0..80 {
        s = sch.advance(&s, &front_only, 1).expect("front stance");
    }
    assert_eq!(s.segment.ticks, 80);
    // No rear contact: held at the start of double contact...
    for k in 1..=wait {
        s = sch.advance(&s, &front_only, 1).expect("waiting");
        assert_eq!(s.segment.ticks, 80, "sample {k}");
        assert!(s.hold);
    }
    // ... then the reference runs on from where it was frozen, the foot still in the air.
    s = sch.advance(&s, &front_only, 1).expect("gave up");
    assert!(!s.hold);
    assert_eq!(s.segment.ticks, 81);
    // A rear touchdown during the hold releases it at once.
    let (sch, mut s, front_only) = landed(true);
    for _ in 0..90 {
        s = sch.advance(&s, &front_only, 1).expect("front stance");
    }
    assert!(s.hold);
    let mut both = front_only;
    both.contact = [true, true];
    s = sch.advance(&s, &both, 1).expect("rear down");
    assert!(!s.hold && s.segment.rear_down);
    s = sch.advance(&s, &both, 1).expect("double");
    assert_eq!(s.segment.ticks, 81);
}

/// The world z of the trunk in the reference at the state's gait time.
fn reference_trunk_z(s: &ScheduleState) -> f64 {
    let t = s.gait_time_s(MS);
    s.segment.origin_m.y + s.segment.playback.knot_at(t).q[a1_model::idx::Z]
}

#[test]
fn a_trunk_sinking_below_its_reference_abandons_the_jumps_and_stands() {
    let (sch, mut s, front_only) = landed(true);
    let drop = sch.config().fall_drop_m;
    for _ in 0..20 {
        s = sch.advance(&s, &front_only, 1).expect("front stance");
    }
    // Just within the allowed drop: the landing goes on.
    let mut low = front_only;
    low.trunk_m.y = reference_trunk_z(&s) - 0.9 * drop;
    s = sch.advance(&s, &low, 1).expect("sinking");
    assert_eq!(s.failure, None);
    assert!(!s.done);
    // Beyond it: abandoned, standing (done, held) where the front foot is, the MPC told.
    let seq = s.seq;
    low.trunk_m.y = reference_trunk_z(&s) - 1.1 * drop;
    s = sch.advance(&s, &low, 1).expect("too low");
    assert_eq!(s.failure, Some(Failure::TrunkTooLow));
    assert_eq!(Failure::from_code(3), Some(Failure::TrunkTooLow));
    assert!(s.done && s.hold && !s.finished());
    assert_eq!(s.seq, seq + 1);
    assert_eq!(s.segment.playback.kind(), GaitKind::Stop);
    let front_at = s.segment.origin_m.x + s.segment.playback.first_knot().foot_m[0].x;
    assert!((front_at - front_only.foot_m[0].x).abs() < 1e-12);
    // In flight (no foot on the ground) a low trunk is no evidence of a fall.
    let (sch, s, front_only) = landed(true);
    let mut air = front_only;
    air.contact = [false; 2];
    air.trunk_m.y = -1.0;
    let s = sch.advance(&s, &air, 1).expect("in the air");
    assert_eq!(s.failure, None);
}

#[test]
fn the_stop_gait_stands_centred_on_the_measured_feet() {
    // One jump onto the last stone, the front feet landing 5 cm short and the rear feet
    // 6 cm closer behind them than the gait's spacing (a short, pitched landing).
    let lib = library();
    let course = Course {
        distances_m: vec![0.72],
        ..Course::paper(false)
    };
    for recentre in [true, false] {
        let config = SchedulerConfig {
            recentre_stop: recentre,
            ..SchedulerConfig::default()
        };
        let sch = Scheduler::new(
            Arc::clone(&lib),
            PlanarModel::nominal(),
            course.known(),
            config,
        )
        .expect("valid");
        let mut s = to_first_prelanding(&sch, &course);
        let x = course.front_target(1) - 0.05;
        let rear_x = x - 0.366;
        s = sch
            .advance(&s, &feet(x, rear_x, 0.0, [true, false]), 1)
            .expect("front touchdown");
        assert_eq!(s.segment.playback.kind(), GaitKind::Stop);
        // The rear foot lands 6 cm closer to the front than the gait's spacing.
        let p = &s.segment.playback;
        let at_rear_landing = p.knot_at(p.rear_landing_s().expect("a landing"));
        let rear_x = x - at_rear_landing.foot_m[0].x + at_rear_landing.foot_m[1].x + 0.06;
        let both = feet(x, rear_x, 0.0, [true, true]);
        let before = s.segment.origin_m.x;
        s = run_until(&sch, s, &both, 200, |s| s.segment.rear_down);
        let k = s.segment.playback.knot_at(s.gait_time_s(MS));
        let planned_mid = s.segment.origin_m.x + 0.5 * (k.foot_m[0].x + k.foot_m[1].x);
        let measured_mid = 0.5 * (x + rear_x);
        assert_eq!(s.failure, None, "rear foot on the stone");
        if recentre {
            assert!(
                (planned_mid - measured_mid).abs() < 1e-9,
                "{planned_mid} {measured_mid}"
            );
        } else {
            assert_eq!(s.segment.origin_m.x, before);
        }
    }
}

#[test]
fn a_short_landing_on_a_middle_stone_stops_and_starts_again_from_there() {
    // Paper course (stones 0 … 10): the front feet land on stone 1 more than the recovery
    // threshold short of their target, or just within it.
    let lib = library();
    let course = Course::paper(false);
    let map = course.known();
    let recover = SchedulerConfig::default().recover_short_m;
    assert!(recover > 0.0, "on by default");
    for (short, restarts) in [(recover + 0.005, true), (recover - 0.005, false)] {
        let sch = scheduler(&lib, map.clone(), true);
        let mut s = to_first_prelanding(&sch, &course);
        let x = course.front_target(1) - short;
        s = sch
            .advance(&s, &feet(x, x - 0.3, 0.0, [true, false]), 1)
            .expect("touchdown");
        assert_eq!(s.jumps, 1);
        assert_eq!(s.segment.stone, 1);
        assert!((s.landing.expect("reported").error_m + short).abs() < 1e-12);
        if !restarts {
            assert_eq!(s.segment.playback.kind(), GaitKind::Periodic);
            assert!(!s.segment.restart);
            continue;
        }
        // The landing is finished as a stop, not followed by the next jump...
        assert_eq!(s.segment.playback.kind(), GaitKind::Stop);
        assert!(s.segment.restart);
        // ... the rear feet land cramped, 0.3 m behind the front ones, and the robot comes
        // to rest there without claiming to be done or to have failed ...
        let stand = feet(x, x - 0.3, 0.0, [true; 2]);
        let seq = s.seq;
        s = run_until(&sch, s, &stand, 3000, |s| {
            s.segment.playback.kind() == GaitKind::Start
        });
        assert!(!s.done);
        assert_eq!(s.failure, None);
        assert!(s.seq > seq);
        // ... and starts again from stone 1 after settling, aimed from where it stands at
        // stone 2's front target.
        assert_eq!(s.segment.stone, 1);
        assert!(!s.segment.restart);
        assert!(s.hold && s.segment.ticks < 0, "standing before the start");
        s = run_until(&sch, s, &stand, 1000, |s| s.segment.ticks >= 0);
        let first = s.segment.playback.first_knot().foot_m[0];
        assert!((s.segment.origin_m + first - stand.foot_m[0]).norm() < 1e-12);
        let target2 = map.front_target_m(2).expect("stone 2");
        assert!((planned_front_landing(&s) - target2).abs() < 1e-9);
        assert_eq!(s.jumps, 1, "a restart is not a jump");
    }
}

#[test]
fn a_short_landing_on_the_last_stone_just_stops() {
    // Onto the last stone the stop gait ends the run whatever the landing error.
    let lib = library();
    let course = Course {
        distances_m: vec![0.72],
        ..Course::paper(false)
    };
    let sch = scheduler(&lib, course.known(), true);
    let mut s = to_first_prelanding(&sch, &course);
    let x = course.front_target(1) - 0.1;
    s = sch
        .advance(&s, &feet(x, x - 0.3, 0.0, [true, false]), 1)
        .expect("touchdown");
    assert_eq!(s.segment.playback.kind(), GaitKind::Stop);
    assert!(!s.segment.restart);
    let stand = feet(x, x - 0.3, 0.0, [true; 2]);
    s = run_until(&sch, s, &stand, 3000, |s| s.done);
    assert!(s.finished());
}

#[test]
fn after_a_slip_every_new_segment_comes_from_the_low_friction_library() {
    let lib = library();
    let low = closed_loop::low_friction_library();
    let course = Course::paper(false);
    let map = course.known();
    let sch = scheduler(&lib, map.clone(), true)
        .with_low_friction(Arc::clone(&low))
        .expect("the libraries match");
    let d = map.foot_spacing_m();
    let stand = feet(
        course.front_target(0),
        course.rear_target(0),
        0.0,
        [true; 2],
    );
    let mut s = sch.initial(&stand).expect("initial");
    s = run_until(&sch, s, &stand, 1000, |s| s.segment.ticks >= 0);
    assert!(!s.segment.low_friction && !s.command(MS).low_friction);
    // The tracker's slip detector latches the flag during the start gait's push-off; the
    // segment playing keeps its gait, the next one is planned for low friction.
    s.low_friction = true;
    let air = feet(0.0, 0.0, 0.5, [false; 2]);
    let t_pre = s.segment.playback.prelanding_s().expect("ends in flight");
    s = run_until(&sch, s, &air, 2000, |s| {
        s.gait_time_s(MS) >= t_pre - 0.05 + 1e-9
    });
    assert!(!s.command(MS).low_friction, "the start gait plays on");
    let target = map.front_target_m(1).expect("stone 1");
    s = sch
        .advance(&s, &feet(target, target - d, 0.0, [true, false]), 1)
        .expect("touchdown");
    assert_eq!(s.segment.playback.kind(), GaitKind::Periodic);
    assert!(s.segment.low_friction && s.command(MS).low_friction);
    let dist = s.segment.playback.distance_m();
    let from_low = sch
        .playback(GaitKind::Periodic, dist, true)
        .expect("low-friction gait");
    let from_main = sch
        .playback(GaitKind::Periodic, dist, false)
        .expect("main gait");
    let peak = |p: &fmu_controller::reference::GaitPlayback| {
        (0..=300)
            .map(|k| p.mean_force(k as f64 * MS, k as f64 * MS).abs().max())
            .fold(0.0, f64::max)
    };
    assert_eq!(peak(&s.segment.playback), peak(&from_low));
    assert_ne!(peak(&from_low), peak(&from_main), "the libraries differ");
    // Aimed at the next target like any other segment.
    let target2 = map.front_target_m(2).expect("stone 2");
    assert!((planned_front_landing(&s) - target2).abs() < 1e-9);

    // What the tracker does when its detector fires mid-segment: the gait playing is
    // switched at once, at the same time and origin, and the MPC is told (a new `seq`).
    let plain = scheduler(&lib, map.clone(), true);
    let mut p = plain.initial(&stand).expect("initial");
    p = run_until(&plain, p, &stand, 1000, |s| s.segment.ticks >= 50);
    let with_low = sch.clone();
    let (ticks, origin, seq, dist) = (
        p.segment.ticks,
        p.segment.origin_m,
        p.seq,
        p.segment.playback.distance_m(),
    );
    with_low
        .switch_segment_to_low_friction(&mut p)
        .expect("switches");
    assert!(p.segment.low_friction && p.command(MS).low_friction);
    assert_eq!(p.segment.playback.kind(), GaitKind::Start);
    assert_eq!(p.segment.playback.distance_m(), dist);
    assert_eq!((p.segment.ticks, p.segment.origin_m), (ticks, origin));
    assert_eq!(p.seq, seq + 1);
    let low_start = with_low
        .playback(GaitKind::Start, dist, true)
        .expect("low-friction start");
    assert_eq!(peak(&p.segment.playback), peak(&low_start));
    with_low
        .switch_segment_to_low_friction(&mut p)
        .expect("no-op");
    assert_eq!(p.seq, seq + 1, "switching twice changes nothing");

    // A scheduler without a low-friction library ignores the flag.
    assert!(plain.low_friction_library().is_none());
    let mut p = plain.initial(&stand).expect("initial");
    p.low_friction = true;
    p = run_until(&plain, p, &stand, 1000, |s| s.segment.ticks >= 0);
    assert!(!p.segment.low_friction && !p.command(MS).low_friction);
}
