//! The planar rules on synthetic two-foot series (front, rear), as A1Plant gives them.

use super::*;
use crate::course;

fn course(jumps: usize) -> Course {
    Course {
        distances: vec![0.7; jumps],
        heights: vec![],
        stone_length: course::STONE_LENGTH,
        first_stone_length: 1.0,
        last_stone_length: 1.0,
        foot_spacing: course::FOOT_SPACING,
        blocks: vec![],
    }
}

/// A synthetic log: standing on stone 0, then each jump: flight, front lands
/// (with `errors[j]`), rear lands; then standing still.
fn log(c: &Course, errors: &[f64]) -> Vec<PlantSample> {
    let mut out = Vec::new();
    let mut t = 0.0;
    let mut push = |s: PlantSample| {
        out.push(PlantSample { time: t, ..s });
        t += 0.001;
    };
    let stand = |stone: usize| PlantSample {
        contact: [true, true],
        stone: [stone as i32; 2],
        foot_x: [
            c.front_target(stone).unwrap(),
            c.front_target(stone).unwrap() - c.foot_spacing,
        ],
        torque: [5.0, -10.0, 5.0, -10.0],
        ..PlantSample::default()
    };
    push(stand(0));
    for (j, e) in errors.iter().enumerate() {
        let stone = j + 1;
        let mut flight = stand(j);
        flight.contact = [false, false];
        flight.stone = [-1, -1];
        flight.base_v = [1.5, 0.5];
        flight.torque[1] = -30.0;
        // 50 ms of flight.
        for _ in 0..50 {
            push(flight);
        }
        let mut front = flight;
        front.contact = [true, false];
        front.stone = [stone as i32, -1];
        front.foot_x[0] = c.front_target(stone).unwrap() + e;
        push(front);
        let mut both = stand(stone);
        both.foot_x[0] = front.foot_x[0];
        both.foot_x[1] -= 0.5 * e;
        push(both);
    }
    push(stand(errors.len()));
    out
}

fn run(c: &Course, samples: &[PlantSample]) -> Summary {
    let mut e = Evaluator::new(c);
    for s in samples {
        e.plant(s);
    }
    e.mpc(&MpcSample {
        time: 0.0,
        force: [[10.0, 100.0], [-30.0, 60.0]],
        solve_time_ms: 0.2,
    });
    // A foot without load does not count towards the friction ratio.
    e.mpc(&MpcSample {
        time: 1.0 / 30.0,
        force: [[5.0, 0.5], [0.0, 50.0]],
        solve_time_ms: 0.4,
    });
    e.finish(1.0, 0.1)
}

#[test]
fn a_clean_run_succeeds_with_its_landing_errors() {
    let c = course(3);
    let s = run(&c, &log(&c, &[0.01, -0.02, 0.005]));
    assert!(s.success, "{s:?}");
    assert_eq!((s.stones_landed, s.stones_total), (3, 3));
    let errs: Vec<f64> = s.landings.iter().map(|l| l.front_error_m).collect();
    for (a, b) in errs.iter().zip([0.01, -0.02, 0.005]) {
        assert!((a - b).abs() < 1e-12, "{errs:?}");
    }
    let rear: Vec<f64> = s.landings.iter().map(|l| l.rear_error_m).collect();
    for (a, b) in rear.iter().zip([-0.005, 0.01, -0.0025]) {
        assert!((a - b).abs() < 1e-12, "{rear:?}");
    }
    // Every landing foot's touchdown, front first.
    assert_eq!(s.touchdowns.len(), 6);
    assert_eq!((s.touchdowns[2].jump, s.touchdowns[2].foot), (2, "front"));
    assert_eq!(s.touchdowns[3].stone, 2);
    assert_eq!(s.max_abs_torque_n_m, [5.0, 30.0, 5.0, 10.0]);
    assert_eq!(s.max_abs_fx_over_fz, Some(0.5));
    let t = s.mpc_solve_time_ms.unwrap();
    assert_eq!((t.median, t.max), (0.2, 0.4));
    assert!((s.real_time_factor - 10.0).abs() < 1e-12);
    assert!(s.describe().starts_with("Success"));
}

#[test]
fn a_foot_in_the_gap_is_a_missed_stone() {
    let c = course(3);
    let mut samples = log(&c, &[0.0, 0.0, 0.0]);
    // Jump 2's front touchdown is on nothing.
    let i = samples
        .iter()
        .position(|s| s.contact == [true, false] && s.stone[0] == 2)
        .unwrap();
    samples[i].stone[0] = -1;
    samples.truncate(i + 1);
    let s = run(&c, &samples);
    assert!(!s.success);
    assert_eq!(s.stones_landed, 1);
    let f = s.failure.unwrap();
    assert!(f.reason.contains("missed stone 2"), "{}", f.reason);
    assert_eq!(f.time_s, samples[i].time);
}

#[test]
fn collision_fall_and_early_end_are_failures() {
    let c = course(2);
    let mut samples = log(&c, &[0.0, 0.0]);
    samples[3].collision = true;
    let s = run(&c, &samples);
    assert!(s.failure.unwrap().reason.starts_with("collision"));

    let mut samples = log(&c, &[0.0, 0.0]);
    let last = samples.len() - 1;
    samples[last].fallen = true;
    assert!(run(&c, &samples).failure.unwrap().reason.contains("fell"));

    let samples = log(&c, &[0.0, 0.0]);
    // Standing, 50 ms of flight, front, both: jump 1 ends at sample 52.
    let s = run(&c, &samples[..54]);
    assert!(s.failure.unwrap().reason.contains("after 1 of 2"));

    // Landing everywhere but still moving at the end.
    let mut samples = log(&c, &[0.0, 0.0]);
    let last = samples.len() - 1;
    samples[last].base_v = [0.3, 0.0];
    let s = run(&c, &samples);
    assert_eq!(s.stones_landed, 2);
    assert!(!s.standing_still_at_end);
    assert!(s.failure.unwrap().reason.contains("standing still"));
}

#[test]
fn a_short_jump_back_onto_the_same_stone_is_a_miss_with_both_errors() {
    let c = course(1);
    let mut samples = log(&c, &[-0.05]);
    // The rear feet come back down on stone 0, 0.3 m short of their target.
    let i = samples
        .iter()
        .position(|s| s.contact == [true, true] && s.stone == [1, 1])
        .unwrap();
    samples[i].stone[1] = 0;
    samples[i].foot_x[1] -= 0.3;
    samples.truncate(i + 1);
    let s = run(&c, &samples);
    let f = s.failure.clone().unwrap();
    assert_eq!(f.time_s, samples[i].time);
    assert!(
        f.reason
            .contains("missed stone 1: the rear foot came back down on stone 0"),
        "{}",
        f.reason
    );
    assert_eq!(s.stones_landed, 0);
    assert_eq!(s.touchdowns.len(), 2);
    assert!((s.touchdowns[0].error_m - -0.05).abs() < 1e-12);
    assert!((s.touchdowns[1].error_m - (0.025 - 0.3)).abs() < 1e-12);
    let text = s.describe();
    assert!(text.contains("rear foot on stone 0"), "{text}");
    // The rear feet first (the run fails there): the front feet's touchdown that follows
    // is still recorded.
    let mut samples = log(&c, &[-0.05]);
    let i = samples
        .iter()
        .position(|s| s.contact == [true, false] && s.stone[0] == 1)
        .unwrap();
    samples[i].contact = [false, true];
    samples[i].stone = [-1, 0];
    samples[i].foot_x[1] -= 0.3;
    samples[i + 1].stone[1] = 0;
    let s = run(&c, &samples);
    assert!(s
        .failure
        .unwrap()
        .reason
        .contains("rear foot came back down"));
    let feet: Vec<_> = s.touchdowns.iter().map(|t| (t.foot, t.stone)).collect();
    assert_eq!(feet, [("rear", 0), ("front", 1)]);
    assert!(s.landings.is_empty());
    assert_eq!(s.stones_landed, 0);
    assert!((s.touchdowns[1].error_m - -0.05).abs() < 1e-12);
    // Without a flight (a foot lifted and put back while the other stands) it is a
    // re-touch.
    let mut samples = log(&c, &[0.0]);
    let mut lifted = samples[0];
    lifted.contact = [true, false];
    lifted.stone = [0, -1];
    samples.insert(1, lifted);
    for (k, s) in samples.iter_mut().enumerate() {
        s.time = k as f64 * 0.001;
    }
    assert!(run(&c, &samples).success);
}

#[test]
fn block_pieces_count_as_their_stone() {
    let mut c = course(1);
    // A box under the front feet on stone 0: plant stones 0 (ground), 1 (box), 2 (stone 1).
    c.blocks = vec![course::Block {
        x: 0.1,
        length: 0.15,
        height: 0.05,
    }];
    let mut samples = log(&c, &[0.0]);
    for s in &mut samples {
        s.stone = s.stone.map(|p| match p {
            0 => 1,
            1 => 2,
            other => other,
        });
    }
    let s = run(&c, &samples);
    assert!(s.success, "{s:?}");
    assert_eq!(s.landings[0].stone, 1);
}

/// Issue 11's false report: a run that landed every stone and then hopped on the last one
/// was "missed stone 11 ... NaN m from its target". It is a hop, named as one, no NaN.
#[test]
fn a_hop_after_the_last_stone_is_named_without_nan() {
    let c = course(2);
    let mut samples = log(&c, &[0.0, 0.0]);
    let standing = *samples.last().unwrap();
    let mut t = standing.time;
    let mut push = |s: PlantSample, samples: &mut Vec<PlantSample>| {
        t += 0.001;
        samples.push(PlantSample { time: t, ..s });
    };
    let mut flight = standing;
    flight.contact = [false, false];
    flight.stone = [-1, -1];
    for _ in 0..50 {
        push(flight, &mut samples);
    }
    push(standing, &mut samples);
    let s = run(&c, &samples);
    assert_eq!(s.stones_landed, 2);
    let f = s.failure.clone().unwrap();
    assert_eq!(f.kind, FailureKind::HopAfterLast, "{}", f.reason);
    assert!(
        f.reason.contains("after landing all 2 stones"),
        "{}",
        f.reason
    );
    let text = s.describe();
    assert!(!text.contains("NaN"), "{text}");
    assert!(s.touchdowns.iter().all(|t| t.error_m.is_finite()));
}

#[test]
fn skipping_a_stone_is_named() {
    let c = course(3);
    let mut samples = log(&c, &[0.0, 0.0, 0.0]);
    let i = samples
        .iter()
        .position(|s| s.contact == [true, false] && s.stone[0] == 1)
        .unwrap();
    samples[i].stone[0] = 2;
    let s = run(&c, &samples);
    assert!(s
        .failure
        .unwrap()
        .reason
        .contains("landed on stone 2, expected stone 1"));
}
