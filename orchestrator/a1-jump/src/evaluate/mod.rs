//! Judging a jumping run: did the robot land on every stone, and how well.
//!
//! The evaluator is fed the plant's signals at every plant tick ([`PlantSample`], or
//! [`PlantSample3D`] from a 3D plant) and the MPC's at every MPC tick ([`MpcSample`]), and
//! produces a [`Summary`] (summary.json and a few sentences). A planar run has two feet,
//! front and rear (A1Plant's sagittal legs); a 3D run has four, FR, FL (the front pair) and
//! RR, RL (the rear pair), each judged on its own. Rules:
//!
//! - the robot starts on stone 0; a foot's touchdown (contact rising edge) on stone `s`
//!   counts as a landing on `s` when `s` is the next stone; when every foot has landed on
//!   it, the stone is landed;
//! - a touchdown with stone index -1 (ground, a side face, the gap) or on a stone other than
//!   the current or the next one is a failure ("missed stone"), and so is a foot coming back
//!   down on the current stone after a flight (every foot off the ground for at least
//!   [`MIN_FLIGHT`]: a jump too short, the paper's Fig. 10b); a touchdown on the current
//!   stone without a flight is a re-touch (contact chatter, a foot repositioned);
//! - 3D only: a touchdown whose foot centre is beyond a stone's side (|y| > stone_width / 2,
//!   the stones being centred on y = 0) while its x is within a stone's x extent is a
//!   failure "off stone k sideways" ([`FailureKind::OffStoneSideways`]), wherever in the
//!   run it happens (a landing, a re-touch, a step off the last stone);
//! - every foot's first touchdown after a flight is recorded with its error to its target
//!   on the next stone ([`Touchdown`]), also when it missed;
//! - once every stone is landed there is no next target: a foot coming down after a flight,
//!   or on another stone, is a hop after the last stone (a failure), with no landing error;
//! - a collision flag (non-foot contact) or the fallen flag ends the run as a failure at its
//!   first sample;
//! - success: every stone landed by every foot, no collision, no fall, and at the end every
//!   foot in contact on the last stone with |v| < [`STILL_SPEED`] and each angular rate
//!   (pitch; in 3D also roll and yaw) below [`STILL_PITCH_RATE`];
//! - the landing error of jump `j` is a foot's x at its touchdown on stone `j` minus its
//!   target (the course's `front_target(j)`, and `foot_spacing` behind it for the rear); in
//!   3D a [`Landing`]'s front and rear errors are each pair's mean, its feet are in
//!   [`Landing::feet`];
//! - blocks split stones for the plant ([`Course::plant_stones`]); the plant's stone
//!   indices are mapped back to the course's;
//! - |Fx/Fz| is taken over MPC ticks where Fz > [`MIN_FZ`] (a foot without load has no
//!   friction ratio).

mod describe;
pub mod signals;
mod three_d;

use serde::Serialize;

use crate::course::{Course, Stone};
use fmi_master::Spread;

pub use three_d::{Foot3D, Motion3D, PlantSample3D, FEET_3D};

/// Trunk speed below which the robot counts as standing still (m/s).
pub const STILL_SPEED: f64 = 0.05;
/// Angular rate below which the robot counts as standing still (rad/s): the pitch rate, and
/// in 3D the roll and yaw rates too.
pub const STILL_PITCH_RATE: f64 = 0.2;
/// Normal force above which a foot's friction ratio is counted (N).
pub const MIN_FZ: f64 = 1.0;
/// Time with every foot off the ground that makes a flight (s): longer than contact chatter
/// at lift-off (a few ms), far shorter than a jump's flight (0.3 s).
pub const MIN_FLIGHT: f64 = 0.03;

/// The planar plant's signals at one of its ticks (per foot: `[front, rear]`).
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
    /// A knee, hip or the trunk touched the terrain (in 3D: any non-foot contact).
    Collision,
    /// The plant's fall flag.
    Fell,
    /// A foot touched down in a gap, on the floor or a stone's side.
    OffTheStones,
    /// 3D: a foot came down beyond a stone's side (|y| > stone_width / 2).
    OffStoneSideways,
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
    pub const ALL: [FailureKind; 9] = [
        FailureKind::Collision,
        FailureKind::Fell,
        FailureKind::OffTheStones,
        FailureKind::OffStoneSideways,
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
            FailureKind::OffStoneSideways => "off_stone_sideways",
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

/// A stone landed by every foot.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Landing {
    /// The course stone.
    pub stone: usize,
    /// Time of the front foot's touchdown (3D: the front pair's first).
    pub time_s: f64,
    /// Front foot x at touchdown minus its target (m); 3D: the front pair's mean.
    pub front_error_m: f64,
    /// Rear foot x at touchdown minus its target (m); 3D: the rear pair's mean.
    pub rear_error_m: f64,
    /// 3D only: each foot's touchdown on the stone, FR, FL, RR, RL.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feet: Option<Vec<FootLanding>>,
}

/// One foot's touchdown on a landed stone (3D).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FootLanding {
    /// `"FR"`, `"FL"`, `"RR"` or `"RL"`.
    pub foot: &'static str,
    /// Simulated time (s).
    pub time_s: f64,
    /// Its x minus its target (m).
    pub x_error_m: f64,
    /// Its y in the world (m); the stones are centred on y = 0.
    pub y_m: f64,
}

/// A foot's first touchdown after a flight, wherever it came down.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Touchdown {
    /// The jump (= the stone it should land on).
    pub jump: usize,
    /// `"front"` or `"rear"`; 3D: `"FR"`, `"FL"`, `"RR"` or `"RL"`.
    pub foot: &'static str,
    /// Simulated time (s).
    pub time_s: f64,
    /// The course stone it touched, -1 for none.
    pub stone: i32,
    /// Its x minus its target on stone `jump` (m).
    pub error_m: f64,
    /// 3D only: its x in the world (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x_m: Option<f64>,
    /// 3D only: its y in the world (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y_m: Option<f64>,
}

/// The verdict on a jumping run (summary.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Every stone landed, no collision or fall, standing still at the end.
    pub success: bool,
    /// Landing stones of the course.
    pub stones_total: usize,
    /// Stones landed by every foot, in order.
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
    /// Every foot on the last stone, at rest, at the end.
    pub standing_still_at_end: bool,
    /// Simulated time of the run (s).
    pub simulated_time_s: f64,
    /// Wall time of the run (s).
    pub wall_time_s: f64,
    /// Simulated over wall time.
    pub real_time_factor: f64,
    /// 3D runs only: lateral drift, yaw, roll, non-foot contact.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub three_d: Option<Motion3D>,
}

/// One plant tick as the rules see it: the first `feet` entries of the per-foot arrays
/// are used (2 planar, 4 in 3D), stones already mapped to the course's.
#[derive(Clone, Copy, Debug)]
struct Tick {
    time: f64,
    feet: usize,
    contact: [bool; 4],
    x: [f64; 4],
    /// 3D only.
    y: Option<[f64; 4]>,
    stone: [i32; 4],
    collision: bool,
    fallen: bool,
    /// |v| of the trunk (m/s).
    speed: f64,
    /// Largest |angular rate| of the trunk (rad/s).
    rate: f64,
}

/// The rules of the module docs, applied sample by sample.
pub struct Evaluator {
    course: Course,
    /// The course's stones, for the x extent a sideways foot is beside.
    stones: Vec<Stone>,
    /// Course stone of each plant stone (blocks split stones for the plant).
    course_stone: Vec<usize>,
    current: usize,
    /// Which feet have landed on the next stone.
    landed: [bool; 4],
    /// Since when every foot is off the ground.
    air_since: Option<f64>,
    /// A flight happened since the last landed stone.
    flown: bool,
    /// Time, x error and y of each foot's landing on the next stone.
    pending: [Option<(f64, f64, f64)>; 4],
    previous: Option<Tick>,
    failure: Option<Failure>,
    landings: Vec<Landing>,
    touchdowns: Vec<Touchdown>,
    max_torque: [f64; 4],
    max_ratio: Option<f64>,
    solve_times: Vec<f64>,
    /// 3D runs: the stone half-width (m) and the run's lateral statistics.
    motion: Option<three_d::MotionStats>,
}

impl Evaluator {
    /// Judges a run of `course`, which starts on stone 0.
    pub fn new(course: &Course) -> Evaluator {
        Evaluator {
            course: course.clone(),
            stones: course.stones(),
            course_stone: course.plant_stones().1,
            current: 0,
            landed: [false; 4],
            air_since: None,
            flown: false,
            pending: [None; 4],
            previous: None,
            failure: None,
            landings: Vec::new(),
            touchdowns: Vec::new(),
            max_torque: [0.0; 4],
            max_ratio: None,
            solve_times: Vec::new(),
            motion: None,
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

    fn track_torque(&mut self, torque: [f64; 4]) {
        for (m, t) in self.max_torque.iter_mut().zip(torque) {
            if t.abs() > *m || t.is_nan() {
                *m = t.abs();
            }
        }
    }

    /// One plant tick of a planar plant. A run is planar or 3D: its first sample decides.
    pub fn plant(&mut self, s: &PlantSample) {
        if self.previous.is_some_and(|p| p.feet != 2) {
            return;
        }
        self.track_torque(s.torque);
        let stone = s.stone.map(|p| self.course_stone(p));
        self.judge(Tick {
            time: s.time,
            feet: 2,
            contact: [s.contact[0], s.contact[1], false, false],
            x: [s.foot_x[0], s.foot_x[1], f64::NAN, f64::NAN],
            y: None,
            stone: [stone[0], stone[1], -1, -1],
            collision: s.collision,
            fallen: s.fallen,
            speed: s.base_v[0].hypot(s.base_v[1]),
            rate: s.pitch_rate.abs(),
        });
    }

    /// One plant tick of a 3D plant (four feet judged on their own; see the module docs).
    pub fn plant_3d(&mut self, s: &PlantSample3D) {
        if self.previous.is_some_and(|p| p.feet != 4) {
            return;
        }
        let p = &s.planar;
        self.track_torque(p.torque);
        self.motion
            .get_or_insert_with(|| three_d::MotionStats::new(s.stone_width))
            .add(s);
        let [vx, vz] = p.base_v;
        self.judge(Tick {
            time: p.time,
            feet: 4,
            contact: s.feet.map(|f| f.contact),
            x: s.feet.map(|f| f.x),
            y: Some(s.feet.map(|f| f.y)),
            stone: s.feet.map(|f| self.course_stone(f.stone)),
            collision: p.collision,
            fallen: p.fallen,
            speed: (vx * vx + s.base_vy * s.base_vy + vz * vz).sqrt(),
            rate: three_d::largest_abs([p.pitch_rate, s.roll_rate, s.yaw_rate]),
        });
    }

    /// The foot's name in reasons and touchdowns.
    fn foot_name(feet: usize, foot: usize) -> &'static str {
        if feet == 4 {
            FEET_3D[foot]
        } else {
            signals::FEET[foot]
        }
    }

    /// The foot's pair: 0 front, 1 rear.
    fn pair(feet: usize, foot: usize) -> usize {
        if feet == 4 {
            foot / 2
        } else {
            foot
        }
    }

    /// 3D: the reason a touchdown of `foot` is off a stone sideways, if it is: beyond the
    /// stones' half-width while within a stone's x extent (beyond it as well, the foot
    /// missed in x, which the planar rules name).
    fn off_sideways(&self, s: &Tick, foot: usize) -> Option<String> {
        let y = s.y?[foot];
        let half = self.motion.as_ref()?.half_width_m();
        // A NaN y is no evidence of a foot off the side.
        (y.abs() > half).then_some(())?;
        let x = s.x[foot];
        let k = self
            .stones
            .iter()
            .position(|st| x >= st.x_start_m && x <= st.x_end_m())?;
        Some(format!(
            "{} foot off stone {k} sideways (y = {y:.3} m, stone half-width {half:.3} m)",
            Self::foot_name(s.feet, foot)
        ))
    }

    fn judge(&mut self, s: Tick) {
        let n = s.feet;
        if s.collision {
            let reason = if n == 4 {
                "non-foot contact: the trunk, a hip, thigh or calf touched the terrain"
            } else {
                "collision: a knee, hip or the trunk touched the terrain"
            };
            self.fail(s.time, FailureKind::Collision, reason.into());
        }
        if s.fallen {
            self.fail(s.time, FailureKind::Fell, "the robot fell".into());
        }
        let last = self.course.jumps();
        let previous = self.previous.replace(s);
        let Some(prev) = previous else {
            return;
        };
        // After a failure only the touchdowns of the jump in flight are still recorded (a
        // missed jump's other feet).
        if self.failure.is_some() && !self.flown {
            return;
        }
        if s.contact[..n].iter().all(|c| !c) {
            let since = *self.air_since.get_or_insert(s.time);
            self.flown |= s.time - since >= MIN_FLIGHT;
        } else {
            self.air_since = None;
        }
        for foot in 0..n {
            if !s.contact[foot] || prev.contact[foot] {
                continue;
            }
            let stone = s.stone[foot];
            let name = Self::foot_name(n, foot);
            let next = self.current + 1;
            if next > last {
                if self.failure.is_none() {
                    if let Some(reason) = self.off_sideways(&s, foot) {
                        self.fail(s.time, FailureKind::OffStoneSideways, reason);
                        continue;
                    }
                }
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
                - if Self::pair(n, foot) == 0 {
                    0.0
                } else {
                    self.course.foot_spacing
                };
            let error = s.x[foot] - target;
            let y = s.y.map(|y| y[foot]);
            let landing = self.flown && !self.landed[foot];
            if landing {
                self.touchdowns.push(Touchdown {
                    jump: next,
                    foot: name,
                    time_s: s.time,
                    stone,
                    error_m: error,
                    x_m: y.map(|_| s.x[foot]),
                    y_m: y,
                });
            }
            if self.failure.is_some() {
                self.landed[foot] = true;
                continue;
            }
            if let Some(reason) = self.off_sideways(&s, foot) {
                self.landed[foot] |= landing;
                self.fail(s.time, FailureKind::OffStoneSideways, reason);
                return;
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
            let now = (s.time, error, y.unwrap_or(f64::NAN));
            if n == 4 {
                // A 3D landing is each foot's first touchdown on the stone, as its
                // Touchdown says; a bounce before the other feet are down does not move it.
                self.pending[foot].get_or_insert(now);
            } else {
                // Planar runs keep what they always kept (their summaries are blessed): the
                // last touchdown before both feet are down.
                self.pending[foot] = Some(now);
            }
        }
        if self.failure.is_none() && self.landed[..n].iter().all(|l| *l) {
            self.land(&s);
        }
    }

    /// Every foot is on the next stone: record the landing and make it the current stone.
    fn land(&mut self, s: &Tick) {
        let n = s.feet;
        let stone = self.current + 1;
        let pending = std::mem::take(&mut self.pending);
        // A pair's feet: planar, one foot each, whose values are taken as they are.
        let pair = |p: usize| -> Vec<(f64, f64, f64)> {
            (0..n)
                .filter(|&f| Self::pair(n, f) == p)
                .map(|f| pending[f].unwrap_or((s.time, f64::NAN, f64::NAN)))
                .collect()
        };
        let mean = |v: &[(f64, f64, f64)]| match v {
            [] => f64::NAN,
            [one] => one.1,
            [first, rest @ ..] => rest.iter().fold(first.1, |a, b| a + b.1) / v.len() as f64,
        };
        let (front, rear) = (pair(0), pair(1));
        let time = front.iter().map(|f| f.0).fold(f64::INFINITY, f64::min);
        let feet = (n == 4).then(|| {
            (0..n)
                .map(|f| {
                    let (time_s, x_error_m, y_m) =
                        pending[f].unwrap_or((s.time, f64::NAN, f64::NAN));
                    FootLanding {
                        foot: FEET_3D[f],
                        time_s,
                        x_error_m,
                        y_m,
                    }
                })
                .collect()
        });
        self.landings.push(Landing {
            stone,
            time_s: time,
            front_error_m: mean(&front),
            rear_error_m: mean(&rear),
            feet,
        });
        self.current = stone;
        self.landed = [false; 4];
        self.flown = false;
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
            let n = s.feet;
            s.contact[..n].iter().all(|c| *c)
                && s.stone[..n].iter().all(|&st| st == total as i32)
                && s.speed < STILL_SPEED
                && s.rate < STILL_PITCH_RATE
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
        let three_d = self.motion.map(|m| m.finish(&self.touchdowns));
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
            three_d,
        }
    }
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_3d;
