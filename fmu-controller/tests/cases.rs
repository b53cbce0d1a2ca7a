//! The paper's Cases I–III in closed loop with the plant physics (in process, no FMI; the
//! FMU-level loop is `fmu_loop.rs`): start standing on the first stone, jump the ten gaps
//! L_d = [67, 78, 71, 79, 63, 77, 70, 86, 67, 80] cm, end standing still on the last stone,
//! with the same controller settings for all three cases.
//!
//! What is asserted is what a user of the controller depends on:
//! * the run succeeds by the orchestrator's rules (every stone landed by both feet, the
//!   right stone each time, no knee/hip/trunk collision, no fall, standing still at the end);
//! * every foot centre lands within its 0.5 m stone, whose edges are `0.25 − 0.183 =
//!   0.067 m` beyond the front target and behind the rear target and `0.25 + 0.183 =
//!   0.433 m` on the other side of each (both foot pairs stand on one stone): a front foot
//!   may land short and a rear foot long by more than 0.067 m and still be on the stone
//!   (a jump onto a stone 10 cm higher than the controller knows lands about 7 cm short);
//! * motor commands within ±33.5 N m (exact: they are clipped), MPC forces inside the 0.6
//!   cone (exact up to round-off: the MPC clips its output onto (7c));
//! * the run is deterministic (bit-identical repeated).
//!
//! The printed report carries the landing errors and the RMS tracking errors over the
//! contact phases (the paper's Figs. 5, 6, 9).

#[path = "closed_loop/mod.rs"]
mod closed_loop;

use closed_loop::{library, report, run, RunConfig, RunResult};

/// Distance from a foot target to the nearer edge of a 0.5 m stone (m): beyond the front
/// target, behind the rear target.
const NEAR_EDGE_M: f64 = 0.25 - 0.183;
/// Distance from a foot target to the farther edge (m).
const FAR_EDGE_M: f64 = 0.25 + 0.183;

fn check(name: &str, r: &RunResult) {
    println!("{}", report(name, r));
    assert!(r.success, "{name}: {:?}", r.failure);
    assert_eq!(r.landings.len(), 10, "{name}: ten landings");
    for (j, l) in r.landings.iter().enumerate() {
        assert!(
            (-FAR_EDGE_M..NEAR_EDGE_M).contains(&l.front_error_m)
                && (-NEAR_EDGE_M..FAR_EDGE_M).contains(&l.rear_error_m),
            "{name}: jump {} landed {:+.3} / {:+.3} m from its targets",
            j + 1,
            l.front_error_m,
            l.rear_error_m
        );
    }
    assert!(r.max_motor_torque_n_m <= 33.5, "{name}: torque limit");
    assert!(
        r.max_friction_ratio <= 0.6 + 1e-9,
        "{name}: friction cone {}",
        r.max_friction_ratio
    );
    assert!(r.standing_still);
    // The tracker's own account agrees: every jump counted, done, no failure flagged.
    assert_eq!(
        r.tracker_failure, None,
        "{name}: the tracker flagged a failure"
    );
    assert!(r.tracker_finished, "{name}: the tracker is not done");
    assert_eq!(r.tracker_jumps, 10, "{name}: the tracker's jump count");
}

#[test]
fn case_i_random_distances() {
    let lib = library();
    let cfg = RunConfig::case(1);
    let r = run(&cfg, &lib);
    check("Case I", &r);
    // Deterministic: the same inputs give the same trajectory, bit for bit.
    let again = run(&cfg, &lib);
    assert_eq!(r.landings, again.landings);
    assert_eq!(r.final_q, again.final_q);
}

#[test]
fn case_ii_unknown_stone_heights() {
    let lib = library();
    check("Case II", &run(&RunConfig::case(2), &lib));
}

#[test]
fn case_iii_unknown_payload() {
    let lib = library();
    check("Case III", &run(&RunConfig::case(3), &lib));
}

/// A jump the library cannot make: the third gap is 1.3 m (the library ends at 1.0 m, so the
/// jump is clamped and falls short). The tracker must see that its front feet came down off
/// the planned stone, say so (`failure`, not `done`), not count the jump, and stop there
/// instead of jumping on from a foothold it does not have.
#[test]
fn a_missed_stone_is_detected_and_the_robot_stops() {
    use fmu_controller::schedule::Failure;
    let lib = library();
    let mut cfg = RunConfig::case(1);
    cfg.course.distances_m[2] = 1.3;
    cfg.stop_on_failure = false;
    let r = run(&cfg, &lib);
    assert!(!r.success, "a 1.3 m gap cannot be jumped");
    let shown = report("1.3 m gap", &r);
    let (t, why) = r
        .tracker_failure
        .expect("the tracker flags the missed stone");
    // The clamped 1.0 m jump brings the front feet onto the near edge of the third stone and
    // the rear feet down short of it: the rear touchdown off the stone is flagged, or, first,
    // the trunk sinking as the rear of the robot drops into the gap.
    assert!(
        matches!(
            why,
            Failure::MissedStone | Failure::RearMissedStone | Failure::TrunkTooLow
        ),
        "{why:?}"
    );
    assert_eq!(r.stones_landed, 2, "{shown}");
    // At the third landing, after two landings of about 0.6 s each.
    assert!((1.5..3.5).contains(&t), "flagged at t = {t:.3} s: {shown}");
    assert!(!r.tracker_finished, "a failed run is never done");
    assert!(r.tracker_jumps <= 3, "{shown}");
}

/// Case `case` run as configured and with the setting that `knob` picks set to 0; both must
/// succeed, and the setting must be on by default.
fn with_and_without(
    case: u32,
    knob: impl Fn(&mut RunConfig) -> &mut f64,
) -> (RunResult, RunResult) {
    with_and_without_in(RunConfig::case(case), knob)
}

/// As [`with_and_without`], from the configuration `cfg`.
fn with_and_without_in(
    mut cfg: RunConfig,
    knob: impl Fn(&mut RunConfig) -> &mut f64,
) -> (RunResult, RunResult) {
    let lib = library();
    assert!(*knob(&mut cfg) > 0.0, "on by default");
    let with = run(&cfg, &lib);
    *knob(&mut cfg) = 0.0;
    let without = run(&cfg, &lib);
    assert!(
        with.success && without.success,
        "{:?} {:?}",
        with.failure,
        without.failure
    );
    (with, without)
}

/// Root mean square of the front landing errors (m).
fn front_rms_m(r: &RunResult) -> f64 {
    let n = r.landings.len().max(1) as f64;
    (r.landings
        .iter()
        .map(|l| l.front_error_m.powi(2))
        .sum::<f64>()
        / n)
        .sqrt()
}

/// Under Case III's unknown 2 kg the flight is lower than planned and the front feet touch
/// down early. With the landing lead (the front foot over its target 30 ms before the planned
/// touchdown) they land on their targets: RMS 1.0 cm measured, against 3.6 cm (all ten
/// short, 2–7 cm) with the foot on the gait's own path. The bound of 2 cm is twice the
/// measured figure; the no-lead run must be at least twice as far off, so a lead that
/// stopped acting would fail the test.
#[test]
fn the_landing_lead_puts_the_front_feet_on_target_under_an_unknown_payload() {
    // The lead alone: without it every landing is short, and the restart after a short
    // landing (on by default) would pause the run at most stones until it runs out of time.
    let mut cfg = RunConfig::case(3);
    cfg.scheduler.recover_short_m = 0.0;
    let (with, without) = with_and_without_in(cfg, |c| &mut c.tracker.front_landing_lead_s);
    let (a, b) = (front_rms_m(&with), front_rms_m(&without));
    assert!(a < 0.02, "with the lead: front RMS {:.1} cm", a * 100.0);
    assert!(
        b > 2.0 * a,
        "without the lead {:.1} cm, with {:.1} cm",
        b * 100.0,
        a * 100.0
    );
    assert!(
        without.landings.iter().all(|l| l.front_error_m < 0.0),
        "without the lead every landing is short"
    );
}

/// RMS over the landings of how far the feet stand from the gait's spacing (m): the front
/// error less the rear error, the stones' two targets being one spacing apart.
fn spacing_rms_m(r: &RunResult) -> f64 {
    let n = r.landings.len().max(1) as f64;
    let sq: f64 = r
        .landings
        .iter()
        .map(|l| (l.front_error_m - l.rear_error_m).powi(2))
        .sum();
    (sq / n).sqrt()
}

/// After a short front landing (Case II's jump onto a stone 8 cm higher than known lands
/// about 6 cm short) the rear foot aims halfway towards one spacing behind the front
/// feet instead of at its stone's target, so the robot does not stand cramped for its
/// next push-off. Measured: spacing RMS 2.8 cm with the stone's target, 1.6 cm following;
/// after the short landing the rear foot lands 1.4 cm behind its target instead of 0.7 cm
/// in front of it. Asserted: the spacing RMS at most 85 % of the unfollowed one, and every
/// rear foot after a front landing more than 3 cm short behind its target.
#[test]
fn the_rear_landing_follows_a_short_front_landing() {
    let (with, without) = with_and_without(2, |c| &mut c.tracker.rear_landing_follow);
    let (a, b) = (spacing_rms_m(&with), spacing_rms_m(&without));
    assert!(
        a <= 0.85 * b,
        "spacing RMS {:.1} cm following, {:.1} cm not",
        a * 100.0,
        b * 100.0
    );
    let short: Vec<_> = with
        .landings
        .iter()
        .filter(|l| l.front_error_m < -0.03)
        .collect();
    assert!(!short.is_empty(), "Case II has a short landing");
    for l in short {
        assert!(
            l.rear_error_m < 0.0,
            "front {:+.3}, rear {:+.3} m",
            l.front_error_m,
            l.rear_error_m
        );
    }
}

/// A hard course with a step down onto a near stone (course 17 of `montecarlo --seed 5`
/// with `hard.toml`'s ranges, as drawn): its fourth jump goes 12.5 cm down across a gap of
/// 9 cm with 1.9 kg of unknown payload. The landing compresses the rear leg so far that its
/// knee trails the foot by 16 cm, level with the take-off stone's top: aimed at its stone's
/// target (6.7 cm inside the edge), the rear knee lands on that stone's front corner. With
/// the knee clearance the rear foot comes down at least 22 cm past the corner and the course
/// is landed. Asserted: success with it; without it, a rear-knee collision on that landing
/// at the take-off stone's front edge (within 4 cm: the knee's radius and the corner's
/// distance from the knee centre).
#[test]
fn the_rear_knee_clears_the_edge_of_a_higher_take_off_stone() {
    let lib = library();
    let mut cfg = RunConfig::case(1);
    let distances_m = vec![
        0.6661299175372459,
        0.8121944070689713,
        0.7641839164510167,
        0.5919882472796721,
        0.879665222536955,
        0.7141164978230415,
        0.7754489989894072,
        0.6428380696912661,
        0.7699827099195107,
        0.6080547340863754,
    ];
    let heights_m = vec![
        -0.03506674038486308,
        -0.00037745302393427105,
        0.057230831855403716,
        -0.06827727001339984,
        -0.07313247644394785,
        -0.05354772871508457,
        -0.07059975639528622,
        0.03262477796500261,
        -0.03179128146871703,
        -0.014535151700974261,
    ];
    // The take-off stone of the fourth jump is stone 3; its front edge is half a stone past
    // its centre.
    let edge = distances_m[..3].iter().sum::<f64>() + 0.25;
    cfg.course = a1_model::terrain::Course {
        distances_m,
        heights_m,
        stone_length_m: 0.5,
        end_length_m: 1.0,
    };
    cfg.payload_kg = 1.9174609053937157;
    cfg.ground_mu = 0.85042632378257;
    cfg.stop_time_s = 11.0;
    assert!(cfg.tracker.rear_knee_clearance_m > 0.0, "on by default");
    let with = run(&cfg, &lib);
    assert!(with.success, "{}", report("with the knee clearance", &with));
    cfg.tracker.rear_knee_clearance_m = 0.0;
    let without = run(&cfg, &lib);
    let shown = report("without", &without);
    let (_, why) = without.failure.as_ref().expect(&shown);
    let at = why
        .strip_prefix("collision: Knee(Rear) at (")
        .and_then(|r| r.split(',').next())
        .and_then(|x| x.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("a rear-knee collision: {shown}"));
    assert!((at - edge).abs() < 0.04, "at x = {at:.3} m: {shown}");
    assert_eq!(without.stones_landed, 4, "{shown}");
}

/// A hard course (in-process Monte Carlo seed 5, course 0: 1.3 kg of payload, friction 0.70,
/// 1 ms of actuation latency) whose third jump goes up 12 cm onto a stone the robot does not
/// know is higher: its front feet come down early, 13–17 cm short, and the rear feet, kept on
/// the stone, land cramped behind them. Jumping on from there, the robot falls short again
/// and puts a front knee on the stone; with the restart (the scheduler's `recover_short_m`) it
/// stops on that stone, starts again from standing, and lands the course. Asserted: success
/// with it, with at least one pause (more than 1 s between two landings, against 0.5–0.7 s
/// for a jump); without it, a collision after the third landing.
#[test]
fn a_short_landing_is_recovered_by_stopping_and_starting_again() {
    let lib = library();
    let mut cfg = RunConfig::case(1);
    cfg.course = a1_model::terrain::Course {
        distances_m: vec![
            0.8110451143108739,
            0.9169510069736762,
            0.7821994186829677,
            0.9280230021697801,
            0.807882172780723,
            0.8107876051006627,
            0.9066091676361918,
            0.6456087993044606,
            0.9230038053366014,
            0.5584551566691226,
        ],
        heights_m: vec![
            0.02995290713008128,
            -0.06434452862450496,
            0.06023136861833568,
            0.0008474030712837116,
            -0.03988421878439809,
            -0.02670199686703139,
            0.008287196529689955,
            0.008767598869172152,
            0.06794475883025546,
            -0.01786932929616796,
        ],
        stone_length_m: 0.5,
        end_length_m: 1.0,
    };
    cfg.payload_kg = 1.2706385974374734;
    cfg.ground_mu = 0.6991967147930528;
    cfg.actuation_latency_ms = 1;
    cfg.stop_time_s = 11.0;
    assert!(cfg.scheduler.recover_short_m > 0.0, "on by default");
    let with = run(&cfg, &lib);
    let shown = report("with the restart", &with);
    assert!(with.success, "{shown}");
    let longest = with
        .landings
        .windows(2)
        .map(|w| w[1].time_s - w[0].time_s)
        .fold(0.0, f64::max);
    assert!(longest > 1.0, "a pause: {shown}");
    cfg.scheduler.recover_short_m = 0.0;
    let without = run(&cfg, &lib);
    let shown = report("without", &without);
    let (_, why) = without.failure.as_ref().expect(&shown);
    assert!(why.starts_with("collision"), "{shown}");
    assert_eq!(without.stones_landed, 3, "{shown}");
}

/// A hard course on slippery ground (in-process Monte Carlo seed 5, course 4: friction 0.505,
/// 0.37 kg of payload, 2 ms of actuation latency, unknown heights from −5 to +8 cm). The gaits
/// planned for 0.55 ask for more friction than the ground has: a stance foot slides, the
/// tracker's slip detector switches to the low-friction library (and the MPC's cone to 0.5),
/// and the robot lands the course. Without the low-friction library, a front knee meets a
/// stone after the fifth landing.
#[test]
fn slippery_ground_is_noticed_and_jumped_with_the_low_friction_library() {
    let lib = library();
    let mut cfg = RunConfig::case(1);
    cfg.course = a1_model::terrain::Course {
        distances_m: vec![
            0.6603812669743575,
            0.6037892285572092,
            0.7420349543471282,
            0.7163871552265202,
            0.7487031509272856,
            0.9354523331615654,
            0.7161682610509813,
            0.559198671859602,
            0.697523952419479,
            0.8552623240426868,
        ],
        heights_m: vec![
            -0.04826372918580491,
            0.0653785565121298,
            0.07820922866909973,
            0.04611051077376761,
            0.050209690257289205,
            0.0584513833653109,
            0.04940607707884663,
            0.06585679761499848,
            -0.022785602676405753,
            0.04346147046273982,
        ],
        stone_length_m: 0.5,
        end_length_m: 1.0,
    };
    cfg.payload_kg = 0.36585933219991384;
    cfg.ground_mu = 0.505335801362566;
    cfg.actuation_latency_ms = 2;
    cfg.stop_time_s = 11.0;
    assert!(cfg.low_friction.is_some(), "on by default");
    let with = run(&cfg, &lib);
    let shown = report("with the switch", &with);
    assert!(with.success, "{shown}");
    let at = with.slip_at_s.expect("the slip detector fires");
    // It revealed the ground: the first slide's friction estimate is below the gate and
    // within the estimate's bias (+0.06–0.08 on the hard courses) of the true 0.505.
    let mu = with.slip_estimates[0];
    assert!((0.45..0.7).contains(&mu), "estimate {mu}: {shown}");
    cfg.low_friction = None;
    let without = run(&cfg, &lib);
    let shown = report("without", &without);
    let (t, why) = without.failure.as_ref().expect(&shown);
    assert!(why.starts_with("collision"), "{shown}");
    assert!(
        *t > at,
        "the switch came before the failure it avoids: {at} s, {t} s"
    );
    assert_eq!(without.stones_landed, 5, "{shown}");
}

/// A course of `latency.toml` (course 174: μ 0.8, 0.52 kg, 2 ms of latency) whose third jump
/// lands 18 cm short on a stone 10 cm higher than the one it left. Pushing back from that
/// landing, the front foot creeps about 1.2 cm back over 0.2 s, with a force ratio of 0.65:
/// good ground near its μ, not slippery ground. Summed over the whole push that creep passed
/// 2 cm, the detector switched to the low-friction library, and a front knee met the next
/// stone; with the slide's 0.2 s memory it does not fire and the robot lands all ten stones.
#[test]
fn a_slow_creep_on_good_ground_is_not_taken_for_slippery_ground() {
    let lib = library();
    let mut cfg = RunConfig::case(1);
    cfg.course = a1_model::terrain::Course {
        distances_m: vec![
            0.7749446776966316,
            0.7615148842354715,
            0.851673741545645,
            0.8519159140964425,
            0.6654598890513652,
            0.7011089732018079,
            0.828174178935826,
            0.7150821426919268,
            0.7261808378104605,
            0.7359738186824918,
        ],
        heights_m: vec![
            0.053598047769958246,
            -0.04996715132926017,
            0.05479348065016988,
            0.03158771739544594,
            -0.05961187291760481,
            0.0099757513140602,
            -0.01911128781804089,
            0.03048477204385773,
            0.024087363705740217,
            0.025719408690695347,
        ],
        stone_length_m: 0.5,
        end_length_m: 1.0,
    };
    cfg.payload_kg = 0.5202230079610881;
    cfg.actuation_latency_ms = 2;
    cfg.stop_time_s = 15.0;
    let with = run(&cfg, &lib);
    let shown = report("with the memory", &with);
    assert!(with.success, "{shown}");
    assert_eq!(with.slip_at_s, None, "{shown}");
    cfg.tracker.slip.memory_s = f64::INFINITY;
    let summed = run(&cfg, &lib);
    let shown = report("summed", &summed);
    assert!(summed.slip_at_s.is_some(), "{shown}");
    assert!(!summed.success, "{shown}");
}
