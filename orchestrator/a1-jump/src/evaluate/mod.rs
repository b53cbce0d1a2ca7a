//! Judging a jumping run: did the robot land on every stone, and how well.
//!
//! The evaluator is fed the plant's signals at every plant tick ([`PlantSample`]) and the
//! MPC's at every MPC tick ([`MpcSample`]), and produces a [`Summary`] (summary.json and a
//! few sentences). Rules:
//!
//! - the robot starts on stone 0; a foot's touchdown (contact rising edge) on stone `s`
//!   counts as a landing on `s` when `s` is the next stone; when both feet have landed on
//!   it, the stone is landed;
//! - a touchdown with stone index -1 (ground, a side face, the gap) or on a stone other than
//!   the current or the next one is a failure ("missed stone"), and so is a foot coming back
//!   down on the current stone after a flight (both feet off the ground for at least
//!   [`MIN_FLIGHT`]: a jump too short, the paper's Fig. 10b); a touchdown on the current
//!   stone without a flight is a re-touch (contact chatter, a foot repositioned);
//! - every foot's first touchdown after a flight is recorded with its error to its target
//!   on the next stone ([`Touchdown`]), also when it missed;
//! - once every stone is landed there is no next target: a foot coming down after a flight,
//!   or on another stone, is a hop after the last stone (a failure), with no landing error;
//! - a collision flag or the fallen flag ends the run as a failure at its first sample;
//! - success: every stone landed by both feet, no collision, no fall, and at the end both
//!   feet in contact on the last stone with |v| < [`STILL_SPEED`] and |pitch rate| <
//!   [`STILL_PITCH_RATE`];
//! - the landing error of jump `j` is a foot's x at its touchdown on stone `j` minus its
//!   target (the course's `front_target(j)`, and `foot_spacing` behind it for the rear);
//! - blocks split stones for the plant ([`Course::plant_stones`]); the plant's stone
//!   indices are mapped back to the course's;
//! - |Fx/Fz| is taken over MPC ticks where Fz > [`MIN_FZ`] (a foot without load has no
//!   friction ratio).

pub mod signals;

use serde::Serialize;

use crate::course::Course;
use fmi_master::Spread;

/// Trunk speed below which the robot counts as standing still (m/s).
pub const STILL_SPEED: f64 = 0.05;
/// Pitch rate below which the robot counts as standing still (rad/s).
pub const STILL_PITCH_RATE: f64 = 0.2;
/// Normal force above which a foot's friction ratio is counted (N).
pub const MIN_FZ: f64 = 1.0;
/// Time with both feet off the ground that makes a flight (s): longer than contact chatter
/// at lift-off (a few ms), far shorter than a jump's flight (0.3 s).
pub const MIN_FLIGHT: f64 = 0.03;

/// The plant's signals at one of its ticks (per foot: `[front, rear]`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantSample {
    /// Simulated time (s).
    pub time: f64,
    /// Foot in contact with the terrain.
    pub contact: [bool; 2],
    /// Foot x in the world (m).
    pub foot_x: [f64; 2],
    /// The plant stone under each foot, -1 for none.
    pub stone: [i32; 2],
    /// A knee, hip or the trunk touched the terrain.
    pub collision: bool,
    /// The plant's latched fall flag.
    pub fallen: bool,
    /// Trunk velocity `[vx, vz]` (m/s).
    pub base_v: [f64; 2],
    /// Trunk pitch rate (rad/s).
    pub pitch_rate: f64,
    /// Motor torques `[front hip, front knee, rear hip, rear knee]` (N m).
    pub torque: [f64; 4],
}

/// The MPC's signals at one of its ticks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MpcSample {
    /// Simulated time (s).
    pub time: f64,
    /// `[[Fx, Fz] front, [Fx, Fz] rear]`.
    pub force: [[f64; 2]; 2],
    /// Wall time of its last QP solve (ms; not deterministic, only reported).
    pub solve_time_ms: f64,
}

/// What kind of failure ended a run: the categories a sweep counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureKind {
    /// A knee, hip or the trunk touched the terrain.
    Collision,
    /// The plant's fall flag.
    Fell,
    /// A foot touched down in a gap, on the floor or a stone's side.
    OffTheStones,
    /// A foot came back down on the stone it jumped from (a jump too short).
    CameBackDown,
    /// A foot landed on a stone other than the next one.
    WrongStone,
    /// The run ended before the last stone.
    Unfinished,
    /// All stones landed, then a flight: a hop on (or off) the last stone.
    HopAfterLast,
    /// All stones landed, but not standing still on the last one at the end.
    NotStill,
}

impl FailureKind {
    /// Every kind, in the order reports list them.
    pub const ALL: [FailureKind; 8] = [
        FailureKind::Collision,
        FailureKind::Fell,
        FailureKind::OffTheStones,
        FailureKind::CameBackDown,
        FailureKind::WrongStone,
        FailureKind::Unfinished,
        FailureKind::HopAfterLast,
        FailureKind::NotStill,
    ];

    /// Its name in summary.json and sweep.csv.
    pub fn name(self) -> &'static str {
        match self {
            FailureKind::Collision => "collision",
            FailureKind::Fell => "fell",
            FailureKind::OffTheStones => "off_the_stones",
            FailureKind::CameBackDown => "came_back_down",
            FailureKind::WrongStone => "wrong_stone",
            FailureKind::Unfinished => "unfinished",
            FailureKind::HopAfterLast => "hop_after_last",
            FailureKind::NotStill => "not_still",
        }
    }
}

/// Why a run failed, and when.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Failure {
    /// The category.
    pub kind: FailureKind,
    /// In words, naming the stone and the foot.
    pub reason: String,
    /// Simulated time of the event (s).
    pub time_s: f64,
}

/// A stone landed by both feet.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Landing {
    /// The course stone.
    pub stone: usize,
    /// Time of the front foot's touchdown.
    pub time_s: f64,
    /// Front foot x at touchdown minus its target (m).
    pub front_error_m: f64,
    /// Rear foot x at touchdown minus its target (m).
    pub rear_error_m: f64,
}

/// A foot's first touchdown after a flight, wherever it came down.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Touchdown {
    /// The jump (= the stone it should land on).
    pub jump: usize,
    /// `"front"` or `"rear"`.
    pub foot: &'static str,
    /// Simulated time (s).
    pub time_s: f64,
    /// The course stone it touched, -1 for none.
    pub stone: i32,
    /// Its x minus its target on stone `jump` (m).
    pub error_m: f64,
}

/// The verdict on a jumping run (summary.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Every stone landed, no collision or fall, standing still at the end.
    pub success: bool,
    /// Landing stones of the course.
    pub stones_total: usize,
    /// Stones landed by both feet, in order.
    pub stones_landed: usize,
    /// The first failure, if any.
    pub failure: Option<Failure>,
    /// One per landed stone.
    pub landings: Vec<Landing>,
    /// Every foot's first touchdown after a flight.
    pub touchdowns: Vec<Touchdown>,
    /// `[front hip, front knee, rear hip, rear knee]`.
    pub max_abs_torque_n_m: [f64; 4],
    /// Largest friction ratio of the MPC's loaded feet, when there is an MPC.
    pub max_abs_fx_over_fz: Option<f64>,
    /// The MPC's solve times (wall clock, ms).
    pub mpc_solve_time_ms: Option<Spread>,
    /// Both feet on the last stone, at rest, at the end.
    pub standing_still_at_end: bool,
    /// Simulated time of the run (s).
    pub simulated_time_s: f64,
    /// Wall time of the run (s).
    pub wall_time_s: f64,
    /// Simulated over wall time.
    pub real_time_factor: f64,
}

/// The rules of the module docs, applied sample by sample.
pub struct Evaluator {
    course: Course,
    /// Course stone of each plant stone (blocks split stones for the plant).
    course_stone: Vec<usize>,
    current: usize,
    /// Which feet have landed on the next stone.
    landed: [bool; 2],
    /// Since when both feet are off the ground.
    air_since: Option<f64>,
    /// A flight happened since the last landed stone.
    flown: bool,
    /// Time and error of each foot's landing on the next stone.
    pending: [Option<(f64, f64)>; 2],
    previous: Option<PlantSample>,
    failure: Option<Failure>,
    landings: Vec<Landing>,
    touchdowns: Vec<Touchdown>,
    max_torque: [f64; 4],
    max_ratio: Option<f64>,
    solve_times: Vec<f64>,
}

impl Evaluator {
    /// Judges a run of `course`, which starts on stone 0.
    pub fn new(course: &Course) -> Evaluator {
        Evaluator {
            course: course.clone(),
            course_stone: course.plant_stones().1,
            current: 0,
            landed: [false; 2],
            air_since: None,
            flown: false,
            pending: [None, None],
            previous: None,
            failure: None,
            landings: Vec::new(),
            touchdowns: Vec::new(),
            max_torque: [0.0; 4],
            max_ratio: None,
            solve_times: Vec::new(),
        }
    }

    fn fail(&mut self, time: f64, kind: FailureKind, reason: String) {
        if self.failure.is_none() {
            self.failure = Some(Failure {
                kind,
                reason,
                time_s: time,
            });
        }
    }

    /// The course stone of the plant's stone index (-1, off the stones, stays -1).
    fn course_stone(&self, plant_stone: i32) -> i32 {
        usize::try_from(plant_stone)
            .ok()
            .and_then(|i| self.course_stone.get(i))
            .map_or(-1, |&c| c as i32)
    }

    /// One plant tick.
    pub fn plant(&mut self, s: &PlantSample) {
        let s = &PlantSample {
            stone: s.stone.map(|p| self.course_stone(p)),
            ..*s
        };
        for (m, t) in self.max_torque.iter_mut().zip(s.torque) {
            if t.abs() > *m || t.is_nan() {
                *m = t.abs();
            }
        }
        if s.collision {
            self.fail(
                s.time,
                FailureKind::Collision,
                "collision: a knee, hip or the trunk touched the terrain".into(),
            );
        }
        if s.fallen {
            self.fail(s.time, FailureKind::Fell, "the robot fell".into());
        }
        let last = self.course.jumps();
        let previous = self.previous.replace(*s);
        let Some(prev) = previous else {
            return;
        };
        // After a failure only the touchdowns of the jump in flight are still recorded (a
        // missed jump's other foot).
        if self.failure.is_some() && !self.flown {
            return;
        }
        if s.contact == [false, false] {
            let since = *self.air_since.get_or_insert(s.time);
            self.flown |= s.time - since >= MIN_FLIGHT;
        } else {
            self.air_since = None;
        }
        for foot in 0..2 {
            if !s.contact[foot] || prev.contact[foot] {
                continue;
            }
            let stone = s.stone[foot];
            let name = signals::FEET[foot];
            let next = self.current + 1;
            if next > last {
                // Every stone is landed: there is no next target, so no landing error; a
                // flight now is a hop on (or off) the last stone, not a missed stone.
                if self.failure.is_none() && (self.flown || stone != self.current as i32) {
                    let on = match stone {
                        s if s < 0 => "off the stones".to_string(),
                        s if s == self.current as i32 => format!("on the last stone {s}"),
                        s => format!("on stone {s}"),
                    };
                    self.fail(
                        s.time,
                        FailureKind::HopAfterLast,
                        format!(
                            "after landing all {last} stones the robot hopped: the {name} foot \
                             came back down {on}"
                        ),
                    );
                }
                continue;
            }
            let target = self.course.front_target(next).unwrap_or(f64::NAN)
                - if foot == 0 {
                    0.0
                } else {
                    self.course.foot_spacing
                };
            let error = s.foot_x[foot] - target;
            let landing = self.flown && !self.landed[foot];
            if landing {
                self.touchdowns.push(Touchdown {
                    jump: next,
                    foot: name,
                    time_s: s.time,
                    stone,
                    error_m: error,
                });
            }
            if self.failure.is_some() {
                self.landed[foot] = true;
                continue;
            }
            if stone < 0 {
                self.fail(
                    s.time,
                    FailureKind::OffTheStones,
                    format!("missed stone {next}: the {name} foot touched down off the stones"),
                );
                return;
            }
            let stone = stone as usize;
            if stone == self.current {
                if landing {
                    self.landed[foot] = true;
                    self.fail(
                        s.time,
                        FailureKind::CameBackDown,
                        format!(
                            "missed stone {next}: the {name} foot came back down on stone \
                             {stone}, {error:+.3} m from its target"
                        ),
                    );
                    return;
                }
                continue; // a re-touch on the stone it stands on
            }
            if stone != next || next > last {
                self.fail(
                    s.time,
                    FailureKind::WrongStone,
                    format!("the {name} foot landed on stone {stone}, expected stone {next}"),
                );
                return;
            }
            self.landed[foot] = true;
            self.pending[foot] = Some((s.time, error));
        }
        if self.failure.is_none() && self.landed == [true, true] {
            let stone = self.current + 1;
            let [front, rear] = std::mem::take(&mut self.pending);
            let (time, front_error) = front.unwrap_or((s.time, f64::NAN));
            self.landings.push(Landing {
                stone,
                time_s: time,
                front_error_m: front_error,
                rear_error_m: rear.map_or(f64::NAN, |(_, e)| e),
            });
            self.current = stone;
            self.landed = [false, false];
            self.flown = false;
        }
    }

    /// One MPC tick.
    pub fn mpc(&mut self, s: &MpcSample) {
        for [fx, fz] in s.force {
            if fz > MIN_FZ {
                let r = (fx / fz).abs();
                self.max_ratio = Some(self.max_ratio.map_or(r, |m: f64| m.max(r)));
            }
        }
        if s.solve_time_ms.is_finite() {
            self.solve_times.push(s.solve_time_ms);
        }
    }

    /// The verdict after the last sample.
    pub fn finish(mut self, simulated_time_s: f64, wall_time_s: f64) -> Summary {
        let total = self.course.jumps();
        let still = self.previous.is_some_and(|s| {
            s.contact == [true, true]
                && s.stone == [total as i32, total as i32]
                && s.base_v[0].hypot(s.base_v[1]) < STILL_SPEED
                && s.pitch_rate.abs() < STILL_PITCH_RATE
        });
        let end = self.previous.map_or(simulated_time_s, |s| s.time);
        if self.failure.is_none() {
            if self.current < total {
                self.fail(
                    end,
                    FailureKind::Unfinished,
                    format!("the run ended after {} of {total} stones", self.current),
                );
            } else if !still {
                self.fail(
                    end,
                    FailureKind::NotStill,
                    "not standing still on the last stone at the end".into(),
                );
            }
        }
        Summary {
            success: self.failure.is_none(),
            stones_total: total,
            stones_landed: self.current,
            failure: self.failure,
            landings: self.landings,
            max_abs_torque_n_m: self.max_torque,
            max_abs_fx_over_fz: self.max_ratio,
            mpc_solve_time_ms: Spread::of(&self.solve_times),
            touchdowns: self.touchdowns,
            standing_still_at_end: still,
            simulated_time_s,
            wall_time_s,
            real_time_factor: if wall_time_s > 0.0 {
                simulated_time_s / wall_time_s
            } else {
                f64::INFINITY
            },
        }
    }
}

impl Summary {
    /// The summary in a few sentences.
    pub fn describe(&self) -> String {
        let mut s = String::new();
        if self.success {
            s.push_str(&format!(
                "Success: the robot landed on all {} stones with both feet, with no collision \
                 and no fall, and stands still on the last stone.\n",
                self.stones_total
            ));
        } else if let Some(f) = &self.failure {
            s.push_str(&format!(
                "Failure at t = {:.3} s: {}. Stones landed: {} of {}.\n",
                f.time_s, f.reason, self.stones_landed, self.stones_total
            ));
        }
        if !self.landings.is_empty() {
            let errs: Vec<String> = self
                .landings
                .iter()
                .map(|l| format!("{:+.3}", l.front_error_m))
                .collect();
            s.push_str(&format!(
                "Front-foot landing error per jump (m): {}.\n",
                errs.join(", ")
            ));
            let errs: Vec<String> = self
                .landings
                .iter()
                .map(|l| format!("{:+.3}", l.rear_error_m))
                .collect();
            s.push_str(&format!(
                "Rear-foot landing error per jump (m): {}.\n",
                errs.join(", ")
            ));
        }
        // Where the feet of an unfinished jump came down.
        let unfinished: Vec<String> = self
            .touchdowns
            .iter()
            .filter(|t| t.jump > self.stones_landed)
            .map(|t| {
                let on = if t.stone < 0 {
                    "off the stones".to_string()
                } else {
                    format!("on stone {}", t.stone)
                };
                format!(
                    "{} foot {on} at t = {:.3} s, {:+.3} m from its target on stone {}",
                    t.foot, t.time_s, t.error_m, t.jump
                )
            })
            .collect();
        if !unfinished.is_empty() {
            s.push_str(&format!(
                "Touchdowns of the unfinished jump: {}.\n",
                unfinished.join("; ")
            ));
        }
        s.push_str(&format!(
            "Max |torque| per motor (N m): front hip {:.1}, front knee {:.1}, rear hip {:.1}, \
             rear knee {:.1}.\n",
            self.max_abs_torque_n_m[0],
            self.max_abs_torque_n_m[1],
            self.max_abs_torque_n_m[2],
            self.max_abs_torque_n_m[3]
        ));
        if let Some(r) = self.max_abs_fx_over_fz {
            s.push_str(&format!("Max |Fx/Fz| of the MPC forces: {r:.3}.\n"));
        }
        if let Some(t) = &self.mpc_solve_time_ms {
            s.push_str(&format!(
                "MPC solve time: median {:.3} ms, p99 {:.3} ms, max {:.3} ms.\n",
                t.median, t.p99, t.max
            ));
        }
        s.push_str(&format!(
            "Simulated {:.3} s in {:.3} s of wall time ({:.1}x real time).\n",
            self.simulated_time_s, self.wall_time_s, self.real_time_factor
        ));
        s
    }
}

#[cfg(test)]
mod tests {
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
}
