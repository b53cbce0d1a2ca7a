//! The 3D rules on synthetic four-foot series (FR, FL, RR, RL), as A1Plant3D gives them.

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

/// The feet's y when the trunk stands on y = 0 (m), about under the A1's hips.
const FOOT_Y: [f64; 4] = [-0.13, 0.13, -0.13, 0.13];

/// Standing on `stone` with every foot on its target, the trunk drifted by `y` (m) and
/// turned by `yaw` (rad).
fn stand(c: &Course, stone: usize, y: f64, yaw: f64) -> PlantSample3D {
    let front = c.front_target(stone).unwrap();
    let x = [front, front, front - c.foot_spacing, front - c.foot_spacing];
    PlantSample3D {
        planar: PlantSample {
            torque: [5.0, -10.0, 5.0, -10.0],
            ..PlantSample::default()
        },
        feet: [0, 1, 2, 3].map(|k| Foot3D {
            contact: true,
            x: x[k],
            y: FOOT_Y[k] + y,
            stone: stone as i32,
        }),
        base_y: y,
        yaw,
        roll: 0.01,
        stone_width: 1.0,
        ..PlantSample3D::default()
    }
}

/// A synthetic 3D log: standing on stone 0, then per jump 50 ms of flight and the feet
/// coming down one by one (FR, FL, RR, RL, 1 ms apart) with x errors `errors[j]` (the front
/// pair) and -errors[j] / 2 (the rear), the trunk drifting 2 cm and turning 0.01 rad per
/// jump; then standing still.
fn log(c: &Course, errors: &[f64]) -> Vec<PlantSample3D> {
    let mut out = Vec::new();
    let mut t = 0.0;
    let mut push = |mut s: PlantSample3D| {
        s.planar.time = t;
        out.push(s);
        t += 0.001;
    };
    push(stand(c, 0, 0.0, 0.0));
    for (j, e) in errors.iter().enumerate() {
        let stone = j + 1;
        let (y, yaw) = (0.02 * stone as f64, 0.01 * stone as f64);
        let mut s = stand(c, j, y, yaw);
        for f in &mut s.feet {
            f.contact = false;
            f.stone = -1;
        }
        s.planar.base_v = [1.5, 0.5];
        s.base_vy = 0.05;
        for _ in 0..50 {
            push(s);
        }
        let landed = stand(c, stone, y, yaw);
        for k in 0..4 {
            let mut foot = landed.feet[k];
            foot.x += if k < 2 { *e } else { -0.5 * e };
            s.feet[k] = foot;
            push(s);
        }
    }
    let mut end = stand(
        c,
        errors.len(),
        0.02 * errors.len() as f64,
        0.01 * errors.len() as f64,
    );
    for (k, f) in end.feet.iter_mut().enumerate() {
        f.x += if k < 2 {
            errors[errors.len() - 1]
        } else {
            -0.5 * errors[errors.len() - 1]
        };
    }
    push(end);
    out
}

fn run(c: &Course, samples: &[PlantSample3D]) -> Summary {
    let mut e = Evaluator::new(c);
    for s in samples {
        e.plant_3d(s);
    }
    e.finish(1.0, 0.1)
}

/// The first sample where `foot` touches down on `stone`.
fn touchdown(samples: &[PlantSample3D], foot: usize, stone: i32) -> usize {
    (1..samples.len())
        .find(|&i| {
            samples[i].feet[foot].contact
                && !samples[i - 1].feet[foot].contact
                && samples[i].feet[foot].stone == stone
        })
        .unwrap()
}

#[test]
fn a_clean_3d_run_succeeds_with_every_foots_landing() {
    let c = course(3);
    let s = run(&c, &log(&c, &[0.01, -0.02, 0.005]));
    assert!(s.success, "{s:?}");
    assert_eq!((s.stones_landed, s.stones_total), (3, 3));
    // Every foot's first touchdown of every jump, with its x and y.
    assert_eq!(s.touchdowns.len(), 12);
    let feet: Vec<&str> = s.touchdowns[..4].iter().map(|t| t.foot).collect();
    assert_eq!(feet, FEET_3D);
    let fl = &s.touchdowns[1];
    assert_eq!(fl.y_m, Some(0.13 + 0.02));
    assert!((fl.x_m.unwrap() - (c.front_target(1).unwrap() + 0.01)).abs() < 1e-12);
    // The pairs' means, and each foot on its own.
    let l = &s.landings[1];
    assert!((l.front_error_m - -0.02).abs() < 1e-12, "{l:?}");
    assert!((l.rear_error_m - 0.01).abs() < 1e-12, "{l:?}");
    let feet = l.feet.as_ref().unwrap();
    assert_eq!(feet.len(), 4);
    assert_eq!(feet[3].foot, "RL");
    assert!((feet[3].x_error_m - 0.01).abs() < 1e-12);
    assert!((feet[0].y_m - (-0.13 + 0.04)).abs() < 1e-12);
    // The front pair's first touchdown is the landing's time.
    assert_eq!(l.time_s, feet[0].time_s);
    assert!(feet[1].time_s > feet[0].time_s);
    assert!(s.standing_still_at_end);
    let text = s.describe();
    assert!(text.starts_with("Success"), "{text}");
    assert!(text.contains("all four feet"), "{text}");
    assert!(
        text.contains("FL landing x error / y per jump (m): +0.010/+0.150"),
        "{text}"
    );
}

#[test]
fn lateral_drift_yaw_and_roll_are_reported() {
    let c = course(3);
    let mut samples = log(&c, &[0.0, 0.0, 0.0]);
    // A sway to the right and back during jump 2, and a yaw swing.
    let i = samples.len() / 2;
    samples[i].base_y = -0.2;
    samples[i].yaw = -0.3;
    samples[i].roll = 0.05;
    let s = run(&c, &samples);
    let m = s.three_d.clone().unwrap();
    assert_eq!(m.stone_width_m, 1.0);
    assert_eq!(m.max_abs_base_y_m, 0.2);
    assert!((m.final_base_y_m - 0.06).abs() < 1e-12, "{m:?}");
    assert_eq!(m.max_abs_yaw_rad, 0.3);
    assert!((m.final_yaw_rad - 0.03).abs() < 1e-12, "{m:?}");
    assert_eq!((m.max_abs_roll_rad, m.final_roll_rad), (0.05, 0.01));
    assert_eq!(m.first_non_foot_contact_s, None);
    assert!((m.max_abs_foot_y_at_touchdown_m.unwrap() - 0.19).abs() < 1e-12);
    let text = s.describe();
    assert!(
        text.contains("Lateral drift of the trunk: max |y| 0.200 m, final y +0.060 m"),
        "{text}"
    );
    assert!(
        text.contains("Yaw: max |yaw| 0.300 rad, final +0.030 rad"),
        "{text}"
    );
    assert!(text.contains("No non-foot contact."), "{text}");
    // A yaw still turning at the end is not standing still.
    let mut samples = log(&c, &[0.0, 0.0, 0.0]);
    samples.last_mut().unwrap().yaw_rate = 0.5;
    let s = run(&c, &samples);
    assert_eq!(s.failure.unwrap().kind, FailureKind::NotStill);
}

#[test]
fn a_foot_off_its_stone_sideways_fails_with_that_reason() {
    let c = course(3);
    let mut samples = log(&c, &[0.0, 0.0, 0.0]);
    // Jump 2: FL comes down beyond the stone's side; the plant finds no stone under it.
    let i = touchdown(&samples, 1, 2);
    for s in &mut samples[i..] {
        s.feet[1].y = 0.53;
        s.feet[1].stone = -1;
    }
    let s = run(&c, &samples);
    assert!(!s.success);
    assert_eq!(s.stones_landed, 1);
    let f = s.failure.clone().unwrap();
    assert_eq!(f.kind, FailureKind::OffStoneSideways);
    assert_eq!(f.kind.name(), "off_stone_sideways");
    assert_eq!(
        f.reason,
        "FL foot off stone 2 sideways (y = 0.530 m, stone half-width 0.500 m)"
    );
    assert_eq!(f.time_s, samples[i].planar.time);
    // The jump's other feet are still recorded; FL's touchdown has its y.
    let jump2: Vec<(&str, Option<f64>)> = s
        .touchdowns
        .iter()
        .filter(|t| t.jump == 2)
        .map(|t| (t.foot, t.y_m))
        .collect();
    assert_eq!(jump2.len(), 4, "{jump2:?}");
    assert_eq!(jump2[1], ("FL", Some(0.53)));
    let text = s.describe();
    assert!(
        text.contains("FL foot off the stones at y = +0.530 m"),
        "{text}"
    );

    // A narrower stone: the same foot 0.45 m out is off a 0.8 m stone, even where the plant
    // still has it touching the edge.
    let mut samples = log(&c, &[0.0, 0.0, 0.0]);
    for s in &mut samples {
        s.stone_width = 0.8;
    }
    let i = touchdown(&samples, 1, 2);
    samples[i].feet[1].y = 0.45;
    let f = run(&c, &samples).failure.unwrap();
    assert_eq!(f.kind, FailureKind::OffStoneSideways);
    assert!(
        f.reason.contains("stone half-width 0.400 m"),
        "{}",
        f.reason
    );
    // 0.35 m out on the 0.8 m stone is on it.
    samples[i].feet[1].y = 0.35;
    assert!(run(&c, &samples).success);
}

#[test]
fn stepping_off_the_last_stone_sideways_fails() {
    let c = course(1);
    let mut samples = log(&c, &[0.0]);
    let mut end = *samples.last().unwrap();
    end.planar.time += 0.001;
    end.feet[3].contact = false;
    samples.push(end);
    end.planar.time += 0.001;
    end.feet[3] = Foot3D {
        contact: true,
        y: -0.6,
        stone: -1,
        ..end.feet[3]
    };
    samples.push(end);
    let f = run(&c, &samples).failure.unwrap();
    assert_eq!(f.kind, FailureKind::OffStoneSideways, "{}", f.reason);
    assert!(
        f.reason.starts_with("RL foot off stone 1 sideways"),
        "{}",
        f.reason
    );
}

#[test]
fn a_foot_short_in_x_is_off_the_stones_not_sideways() {
    let c = course(2);
    let mut samples = log(&c, &[0.0, 0.0]);
    let i = touchdown(&samples, 2, 2);
    // RR in the gap behind stone 2, and beyond the side too: a miss in x first.
    samples[i].feet[2].x -= 0.2;
    samples[i].feet[2].y = 0.7;
    samples[i].feet[2].stone = -1;
    let f = run(&c, &samples).failure.unwrap();
    assert_eq!(f.kind, FailureKind::OffTheStones);
    assert_eq!(
        f.reason,
        "missed stone 2: the RR foot touched down off the stones"
    );
}

#[test]
fn a_non_foot_contact_fails_and_is_timed() {
    let c = course(2);
    let mut samples = log(&c, &[0.0, 0.0]);
    samples[30].planar.collision = true;
    samples[80].planar.collision = true;
    let s = run(&c, &samples);
    let f = s.failure.clone().unwrap();
    assert_eq!(f.kind, FailureKind::Collision);
    assert!(f.reason.starts_with("non-foot contact"), "{}", f.reason);
    assert_eq!(f.time_s, samples[30].planar.time);
    let m = s.three_d.clone().unwrap();
    assert_eq!(m.first_non_foot_contact_s, Some(samples[30].planar.time));
    assert!(s
        .describe()
        .contains("Non-foot contact first at t = 0.030 s"));
}

#[test]
fn a_planar_summary_has_none_of_the_3d_fields() {
    let c = course(1);
    let mut e = Evaluator::new(&c);
    let front = c.front_target(0).unwrap();
    e.plant(&PlantSample {
        contact: [true, true],
        foot_x: [front, front - c.foot_spacing],
        ..PlantSample::default()
    });
    let json = serde_json::to_string(&e.finish(1.0, 1.0)).unwrap();
    for key in ["three_d", "\"feet\"", "\"x_m\"", "\"y_m\""] {
        assert!(!json.contains(key), "{key} in {json}");
    }
    // A 3D one has them.
    let s = run(&c, &log(&c, &[0.0]));
    let json = serde_json::to_string(&s).unwrap();
    for key in [
        "three_d",
        "\"feet\"",
        "\"x_m\"",
        "\"y_m\"",
        "max_abs_base_y_m",
    ] {
        assert!(json.contains(key), "{key} not in {json}");
    }
}

#[test]
fn a_bounce_before_the_other_feet_are_down_keeps_the_first_touchdown() {
    let c = course(1);
    let mut samples = log(&c, &[0.02]);
    // FR lifts and comes down again 1 cm further on before FL lands.
    let i = touchdown(&samples, 0, 1);
    let mut lifted = samples[i];
    lifted.feet[0].contact = false;
    let mut again = samples[i];
    again.feet[0].x += 0.01;
    samples.splice(i + 1..i + 1, [lifted, again]);
    for (k, s) in samples.iter_mut().enumerate() {
        s.planar.time = k as f64 * 0.001;
    }
    let s = run(&c, &samples);
    assert!(s.success, "{:?}", s.failure);
    let fr = &s.landings[0].feet.as_ref().unwrap()[0];
    assert!((fr.x_error_m - 0.02).abs() < 1e-12, "{fr:?}");
    assert_eq!(fr.time_s, samples[i].planar.time);
}
