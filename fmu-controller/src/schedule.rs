//! The jump state machine and gait scheduler of the 1 kHz tracker.
//!
//! A run is a chain of gait *segments*, each one interpolated gait `Q(D)`
//! (3a)–(3b) placed in the world at an origin:
//!
//! 1. **start** on the first stone: from standing still (after `settle_s` of
//!    standing, during which the reference is held at its first knot), double
//!    contact, rear-leg push, flight;
//! 2. **periodic** on each middle stone, beginning at the front touchdown:
//!    front-leg contact (the rear foot lands), double contact, rear-leg
//!    contact, flight;
//! 3. **stop** on the last stone, beginning at the front touchdown: front-leg
//!    contact, double contact to rest; then the robot stands ("done").
//!
//! # Measuring `D_step` and placing a segment
//!
//! At each front touchdown (and while standing before the start), the new
//! segment's origin is placed so that its reference front foot centre at the
//! first knot coincides with the **measured** front foot centre: the gait is
//! anchored where the robot actually stands, in x and in z (so an unknown stone
//! height is learned on touchdown, from the robot's own kinematics). Its
//! distance `D_step` is then measured from that foothold to the next stone's
//! front target (from the stone map, [`crate::stones`]): `D` solves
//! `origin_x + x_F,end(D) = target_x`, where `x_F,end(D)` is the front foot
//! centre at the interpolated gait's last knot (≈ `D − 0.02 m`; a fixed point
//! iteration, linear within a library bracket). The robot thus aims every
//! jump at the next target from where it really is, so landing errors do not
//! accumulate (with [`SchedulerConfig::distance_bias_m`] the solution plus that bias,
//! for a plant that jumps short of the gait). A `D` outside the library's range is clamped
//! (flagged), never extrapolated. The stop gait's `D` is that of the jump that arrived (the stop
//! gait starts from the periodic gait's state of the same `D`).
//!
//! The decision is taken at touchdown, i.e. before the new reference is
//! used: the paper's "prior to landing on the next stone" in the sense that
//! the flight, the pre-landing configuration and the swing-foot targets of the
//! landing were already fixed by the previous segment and its target.
//!
//! # Touchdown handling (re-timing)
//!
//! The paper re-solves the MPC "started with double contact" when all legs
//! have landed. Here the tracker makes the reference agree with the actual
//! contacts, and announces it:
//!
//! * **front touchdown** ends the flight whenever it happens (from
//!   `touchdown_window_s` before the pre-landing configuration on): earlier
//!   than planned on a higher stone, later on a lower one (until then the
//!   reference holds the gait's last knot, the pre-landing configuration);
//! * **rear touchdown** of a landing (scheduled 80 ms after the front one): if
//!   it comes early the reference jumps forward to the start of double
//!   contact; if it is late the reference is held at that instant (for at most
//!   `max_rear_wait_s`) until it lands;
//! * every such event increments the sequence number [`GaitCommand::seq`]. The
//!   MPC sees the contact change and the re-timed reference at its next tick;
//!   an MPC stepped faster than its period also re-solves immediately on a new
//!   `seq` (the paper's re-solve at touchdown).
//!
//! # Recovering from a short landing (a departure from the paper)
//!
//! A front landing more than [`SchedulerConfig::recover_short_m`] (4 cm) short of its
//! target on a middle stone is not followed by the next jump: the segment is a stop gait
//! instead, the robot comes to rest standing over the feet it has, and then starts again
//! from there with a start gait aimed at the next stone (after `settle_s` of standing, as
//! at the beginning). Short landings are what a blind step-up or an unknown payload leave
//! behind, and the rear foot of such a landing cannot come down a foot spacing behind the
//! front one on the stone: the next push-off would start cramped and fall short again, or
//! put a knee on a stone edge. The stop and start gaits are the library's own, so this
//! keeps the paper's structure (gait library, interpolation, MPC, tracking); each restart
//! costs about 0.8 s. Its measured effect is in `docs/controller.md`.
//!
//! # Slippery ground (a departure from the paper)
//!
//! With a second library planned for lower friction ([`Scheduler::with_low_friction`]), the
//! tracker's slip detector ([`crate::slip`]) can set [`ScheduleState::low_friction`]: the
//! segment playing switches to that library's gait of the same kind and distance, and every
//! later segment is placed from it. [`GaitCommand::low_friction`] tells the MPC which library
//! the gait comes from.
//!
//! With `retime` off only the front touchdown is handled (the segment chain
//! needs it) and the reference otherwise runs on its own clock: the baseline
//! the touchdown handling is measured against.
//!
//! # Determinism
//!
//! Time is counted in integer tracker samples; a state is a pure function of
//! the previous state and the sample's measurements.

use std::sync::Arc;

use a1_model::PlanarModel;
use gaits::gait::GaitKind;
use gaits::library::{Library, LibraryError};
use nalgebra::Vector2;
use thiserror::Error;

use crate::reference::{GaitPlayback, PlaybackError};
use crate::slip::SlipMonitor;
use crate::stones::StoneMap;

/// Bound on the placement fixed point of [`Scheduler`] (it converges in 3–5 passes).
const MAX_PLACEMENT_PASSES: usize = 12;

/// Default [`SchedulerConfig::recover_short_m`] (m). Thresholds of 2–5 cm land alike; 4 cm is
/// the largest of them, which pauses least.
pub const RECOVER_SHORT_M: f64 = 0.04;

/// Default [`SchedulerConfig::fall_drop_m`] (m): see [`SchedulerConfig::default`].
pub const FALL_DROP_M: f64 = 0.08;

/// Stable integer codes of the gait kinds on the FMU interface.
pub mod kind_code {
    /// Start gait (standing → first jump).
    pub const START: i32 = 1;
    /// Periodic gait.
    pub const PERIODIC: i32 = 2;
    /// Stop gait (last landing → standing).
    pub const STOP: i32 = 3;
}

/// Integer code of `kind` ([`kind_code`]).
pub fn kind_to_code(kind: GaitKind) -> i32 {
    match kind {
        GaitKind::Start => kind_code::START,
        GaitKind::Periodic => kind_code::PERIODIC,
        GaitKind::Stop => kind_code::STOP,
    }
}

/// The kind of integer code `code`.
pub fn kind_from_code(code: i32) -> Option<GaitKind> {
    match code {
        kind_code::START => Some(GaitKind::Start),
        kind_code::PERIODIC => Some(GaitKind::Periodic),
        kind_code::STOP => Some(GaitKind::Stop),
        _ => None,
    }
}

/// Why a run of jumps was abandoned ([`ScheduleState::failure`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The front feet touched down off the planned stone: on another stone, on the stone
    /// they left, or in a gap.
    MissedStone,
    /// The rear feet of a landing touched down off the stone the front feet landed on
    /// (typically back on the stone they left, after a short jump).
    RearMissedStone,
    /// With a foot on the ground the trunk sank more than [`SchedulerConfig::fall_drop_m`]
    /// below its reference: the legs are folding under the robot (a payload, a stone much
    /// lower than planned) and a knee or the trunk is about to meet the stone.
    TrunkTooLow,
}

impl Failure {
    /// Stable integer code for an FMU output (0 is "no failure").
    pub fn code(self) -> i32 {
        match self {
            Failure::MissedStone => 1,
            Failure::RearMissedStone => 2,
            Failure::TrunkTooLow => 3,
        }
    }

    /// The failure of integer code `code` (0 and unknown codes: none).
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(Failure::MissedStone),
            2 => Some(Failure::RearMissedStone),
            3 => Some(Failure::TrunkTooLow),
            _ => None,
        }
    }
}

/// What the MPC needs to know of the schedule (the Tracker → MPC signals).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitCommand {
    /// Gait kind.
    pub kind: GaitKind,
    /// Its distance `D` (m).
    pub distance_m: f64,
    /// Time in the gait (s, ≥ 0).
    pub time_s: f64,
    /// World position of the gait frame's origin (m).
    pub origin_m: Vector2<f64>,
    /// The reference is frozen at `time_s` (standing before the start or
    /// after the stop, waiting for a late rear touchdown): the MPC's horizon
    /// then holds it instead of running ahead.
    pub hold: bool,
    /// Incremented at every segment change and every touchdown event.
    pub seq: u32,
    /// The gait comes from the low-friction library (and the MPC's cone narrows to it).
    pub low_friction: bool,
}

/// Scheduler design constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SchedulerConfig {
    /// Tracker sample period (s); 1 ms.
    pub period_s: f64,
    /// Standing time before the start gait (s).
    pub settle_s: f64,
    /// Touchdown re-timing of the rear landing (see the module docs).
    pub retime: bool,
    /// Longest hold waiting for a late rear touchdown (s).
    pub max_rear_wait_s: f64,
    /// A front touchdown is accepted from this long before the pre-landing
    /// configuration on (s).
    pub touchdown_window_s: f64,
    /// How far the trunk may sink below its reference while a foot is on the ground before
    /// the run is abandoned as [`Failure::TrunkTooLow`] (m).
    pub fall_drop_m: f64,
    /// Centre the stop gait on the measured feet at its rear touchdown (see
    /// [`Scheduler::advance`]).
    pub recentre_stop: bool,
    /// A front landing more than this short of its target on a middle stone is finished as
    /// a stop, and the robot starts again from standing there (m; 0: never; see the module
    /// docs, "Recovering from a short landing").
    pub recover_short_m: f64,
    /// Added to every aimed `D_step` (m; 0: the distance that lands the reference front foot on
    /// the target, as before). The landing feet still aim at the stone targets (the tracker's
    /// landing shift takes the bias up), so only the trunk's flight is planned longer: for a
    /// plant whose push-off falls short of the gait's (soft feet, joint friction and rotor
    /// inertia the gait library was not planned with), on which the trunk would otherwise
    /// arrive behind its feet, the legs reaching forward to the targets.
    pub distance_bias_m: f64,
}

impl Default for SchedulerConfig {
    /// 1 ms, 0.2 s of standing, re-timing on with at most 30 ms of waiting
    /// (a 5 cm lower stone delays a 1.5 m/s descent by about 30 ms), front
    /// touchdowns accepted from 50 ms before the pre-landing configuration
    /// (a 6 cm higher stone advances it by about 40 ms), a restart after a
    /// front landing more than 4 cm short.
    fn default() -> Self {
        Self {
            period_s: 1e-3,
            settle_s: 0.2,
            retime: true,
            max_rear_wait_s: 0.03,
            touchdown_window_s: 0.05,
            fall_drop_m: FALL_DROP_M,
            recentre_stop: true,
            recover_short_m: RECOVER_SHORT_M,
            distance_bias_m: 0.0,
        }
    }
}

/// A scheduler that cannot be built or cannot continue.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ScheduleError {
    /// A configuration value out of its domain.
    #[error("scheduler parameter {name} is {value}")]
    Config {
        /// Name.
        name: &'static str,
        /// Value.
        value: f64,
    },
    /// The gait library cannot provide a gait.
    #[error("gait library: {0}")]
    Library(String),
    /// A gait cannot be played.
    #[error(transparent)]
    Playback(#[from] PlaybackError),
}

impl From<LibraryError> for ScheduleError {
    fn from(e: LibraryError) -> Self {
        ScheduleError::Library(e.to_string())
    }
}

/// One measured landing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Landing {
    /// The stone landed on (index in the map).
    pub stone: usize,
    /// Which foot: 0 front, 1 rear.
    pub leg: usize,
    /// Measured foot-centre x at touchdown (m).
    pub foot_x_m: f64,
    /// `foot_x − target` (m).
    pub error_m: f64,
}

/// The gait segment being played.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// The interpolated gait.
    pub playback: Arc<GaitPlayback>,
    /// World position of its frame origin (m).
    pub origin_m: Vector2<f64>,
    /// The stone the robot stands on (its stance stone).
    pub stone: usize,
    /// Gait time in samples; negative while standing before the start.
    pub ticks: i64,
    /// The landing's rear foot is down (true for gaits without a landing).
    pub rear_down: bool,
    /// Samples spent holding for a late rear touchdown.
    pub wait_ticks: i64,
    /// `D` was clamped to the library range.
    pub clamped: bool,
    /// Measured foothold height (front foot centre, world z, m) on the stone this
    /// segment's landing took off from; `None` for a segment that did not begin with a
    /// landing. With [`Segment::foothold_z_m`] it gives the step down of the landing.
    pub takeoff_foothold_z_m: Option<f64>,
    /// A stop that recovers from a short landing: a start follows it.
    pub restart: bool,
    /// Its gait comes from the low-friction library ([`Scheduler::with_low_friction`]).
    pub low_friction: bool,
}

impl Segment {
    /// Measured foothold height on this segment's stone (front foot centre at the first
    /// knot, world z, m): where the segment was anchored.
    pub fn foothold_z_m(&self) -> f64 {
        self.origin_m.y + self.playback.first_knot().foot_m[0].y
    }
}

/// The scheduler's state after a sample.
#[derive(Clone, Debug, PartialEq)]
pub struct ScheduleState {
    /// Current segment.
    pub segment: Segment,
    /// Event counter ([`GaitCommand::seq`]).
    pub seq: u32,
    /// Standing after a stop gait: on the last stone, or where a failed landing left the
    /// robot ([`ScheduleState::failure`]). The jumps are complete when this is set and there is
    /// no failure ([`ScheduleState::finished`]).
    pub done: bool,
    /// Why the jumps were abandoned, if they were: the robot then stops where it is (a stop
    /// gait placed at the measured foothold) instead of jumping on.
    pub failure: Option<Failure>,
    /// The reference is frozen this sample.
    pub hold: bool,
    /// Landing measured at this sample, if any.
    pub landing: Option<Landing>,
    /// Jumps whose front touchdown has happened.
    pub jumps: u32,
    /// A stance foot slid ([`crate::slip`]): the segment playing was switched to the
    /// low-friction library ([`Scheduler::switch_segment_to_low_friction`]) and every segment
    /// placed from now on comes from it, if the scheduler has one. Latched for the rest of
    /// the run.
    pub low_friction: bool,
    /// The slip detector's accumulators.
    pub slip: SlipMonitor,
}

impl ScheduleState {
    /// Standing on the last stone after every planned landing.
    pub fn finished(&self) -> bool {
        self.done && self.failure.is_none()
    }

    /// Gait time (s, ≥ 0).
    pub fn gait_time_s(&self, period_s: f64) -> f64 {
        self.segment.ticks.max(0) as f64 * period_s
    }

    /// The MPC's view.
    pub fn command(&self, period_s: f64) -> GaitCommand {
        let p = &self.segment.playback;
        GaitCommand {
            kind: p.kind(),
            distance_m: p.distance_m(),
            time_s: self.gait_time_s(period_s),
            origin_m: self.segment.origin_m,
            hold: self.hold,
            seq: self.seq,
            low_friction: self.segment.low_friction,
        }
    }
}

/// What the scheduler measures each sample (world frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScheduleInput {
    /// Foot-sphere centres `[front, rear]` (m).
    pub foot_m: [Vector2<f64>; 2],
    /// Trunk (base) position `[x, z]` (m).
    pub trunk_m: Vector2<f64>,
    /// Contact flags `[front, rear]`.
    pub contact: [bool; 2],
}

/// The scheduler: library, stone map and rules (immutable); the evolving
/// part is a [`ScheduleState`].
#[derive(Clone, Debug)]
pub struct Scheduler {
    library: Arc<Library>,
    low_friction: Option<Arc<Library>>,
    model: PlanarModel,
    stones: StoneMap,
    config: SchedulerConfig,
    prelanding_knots: usize,
}

impl Scheduler {
    /// A scheduler over `library` for the course `stones`.
    pub fn new(
        library: Arc<Library>,
        model: PlanarModel,
        stones: StoneMap,
        config: SchedulerConfig,
    ) -> Result<Self, ScheduleError> {
        let positive = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ScheduleError::Config { name, value: v })
            }
        };
        let non_negative = |name, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(ScheduleError::Config { name, value: v })
            }
        };
        positive("period_s", config.period_s)?;
        non_negative("settle_s", config.settle_s)?;
        non_negative("max_rear_wait_s", config.max_rear_wait_s)?;
        non_negative("touchdown_window_s", config.touchdown_window_s)?;
        non_negative("recover_short_m", config.recover_short_m)?;
        let prelanding_knots = library
            .gaits(GaitKind::Periodic)
            .first()
            .map(|g| g.settings.prelanding_knots)
            .ok_or_else(|| ScheduleError::Library("no periodic gait".into()))?;
        for kind in [GaitKind::Start, GaitKind::Periodic, GaitKind::Stop] {
            if library.range(kind).is_none() {
                return Err(ScheduleError::Library(format!("no {} gait", kind.name())));
            }
        }
        Ok(Self {
            library,
            low_friction: None,
            model,
            stones,
            config,
            prelanding_knots,
        })
    }

    /// The scheduler with a second library, planned for lower friction, that segments come
    /// from once [`ScheduleState::low_friction`] is set. It must cover the same distances
    /// with the same pre-landing knots, so a switch never changes what the stone map allows.
    pub fn with_low_friction(mut self, library: Arc<Library>) -> Result<Self, ScheduleError> {
        for kind in [GaitKind::Start, GaitKind::Periodic, GaitKind::Stop] {
            if library.range(kind) != self.library.range(kind) {
                return Err(ScheduleError::Library(format!(
                    "the low-friction library's {} gaits cover {:?} m, the library's {:?} m",
                    kind.name(),
                    library.range(kind),
                    self.library.range(kind)
                )));
            }
        }
        let knots = library
            .gaits(GaitKind::Periodic)
            .first()
            .map(|g| g.settings.prelanding_knots);
        if knots != Some(self.prelanding_knots) {
            return Err(ScheduleError::Library(format!(
                "the low-friction library has {knots:?} pre-landing knots, the library {}",
                self.prelanding_knots
            )));
        }
        self.low_friction = Some(library);
        Ok(self)
    }

    /// The low-friction library, if there is one.
    pub fn low_friction_library(&self) -> Option<&Arc<Library>> {
        self.low_friction.as_ref()
    }

    /// Switches the segment playing to the low-friction library's gait of the same kind and
    /// distance, at the same gait time and origin (the two gaits solve the same problem but
    /// for the friction cone (2k), so they share their boundary conditions and differ mostly
    /// in the forces), so that the push-off under way already respects the lower cone. No-op without a
    /// low-friction library or when the segment already comes from it.
    pub fn switch_segment_to_low_friction(
        &self,
        s: &mut ScheduleState,
    ) -> Result<(), ScheduleError> {
        if s.segment.low_friction || self.low_friction.is_none() {
            return Ok(());
        }
        let p = &s.segment.playback;
        let playback = self.playback(p.kind(), p.distance_m(), true)?;
        s.segment.playback = Arc::new(playback);
        s.segment.low_friction = true;
        s.seq = s.seq.wrapping_add(1);
        Ok(())
    }

    /// Whether a segment placed with the low-friction flag `want` comes from the
    /// low-friction library.
    fn uses_low(&self, want: bool) -> bool {
        want && self.low_friction.is_some()
    }

    fn library_for(&self, low_friction: bool) -> &Arc<Library> {
        match (&self.low_friction, low_friction) {
            (Some(l), true) => l,
            _ => &self.library,
        }
    }

    /// The stone map.
    pub fn stones(&self) -> &StoneMap {
        &self.stones
    }

    /// The configuration.
    pub fn config(&self) -> &SchedulerConfig {
        &self.config
    }

    /// The library.
    pub fn library(&self) -> &Arc<Library> {
        &self.library
    }

    /// `Q(D)` ready to play, from the low-friction library if `low_friction` (and the
    /// scheduler has one).
    pub fn playback(
        &self,
        kind: GaitKind,
        distance_m: f64,
        low_friction: bool,
    ) -> Result<GaitPlayback, ScheduleError> {
        let r = self
            .library_for(low_friction)
            .interpolate(kind, distance_m)?;
        Ok(GaitPlayback::new(&r, self.prelanding_knots, &self.model)?)
    }

    fn ticks(&self, t_s: f64) -> i64 {
        (t_s / self.config.period_s).round() as i64
    }

    /// With a foot on the ground, the trunk more than `fall_drop_m` below the reference's.
    fn trunk_too_low(&self, s: &ScheduleState, input: &ScheduleInput) -> bool {
        if !(input.contact[0] || input.contact[1]) {
            return false;
        }
        let seg = &s.segment;
        let t = seg.ticks as f64 * self.config.period_s;
        let reference_z = seg.origin_m.y + seg.playback.knot_at(t).q[a1_model::idx::Z];
        input.trunk_m.y < reference_z - self.config.fall_drop_m
    }

    /// Places a segment of `kind` with its first-knot front foot centre at the
    /// measured `front_m`, aimed at the front target of `target_stone`
    /// (`None`: keep `distance_m`, for the stop gait), from the low-friction library if `low`.
    fn place(
        &self,
        low: bool,
        kind: GaitKind,
        front_m: Vector2<f64>,
        target_stone: Option<usize>,
        distance_m: f64,
    ) -> Result<(GaitPlayback, Vector2<f64>, bool), ScheduleError> {
        let [lo, hi] = self
            .library_for(low)
            .range(kind)
            .ok_or_else(|| ScheduleError::Library(format!("no {} gait", kind.name())))?;
        let target = target_stone.and_then(|s| self.stones.front_target_m(s));
        let mut d = distance_m.clamp(lo, hi);
        let mut clamped = !(lo..=hi).contains(&distance_m);
        let mut playback = self.playback(kind, d, low)?;
        let Some(target) = target else {
            let origin = front_m - playback.first_knot().foot_m[0];
            return Ok((playback, origin, clamped));
        };
        // The origin depends (weakly: millimetres across the library) on the gait through its
        // first-knot foot position, and `x_F,end(D) − D` on `D` likewise, so the fixed point
        // "origin from the gait, D from the origin" contracts by about 100 per pass; iterate
        // to round-off, with a bound for safety (a non-contraction would be a broken library).
        for _ in 0..MAX_PLACEMENT_PASSES {
            let origin = front_m - playback.first_knot().foot_m[0];
            let end = playback.last_knot().foot_m[0].x - playback.distance_m();
            let raw = target - origin.x - end + self.config.distance_bias_m;
            clamped = !(lo..=hi).contains(&raw);
            let next = raw.clamp(lo, hi);
            let converged = (next - d).abs() <= 1e-12;
            d = next;
            playback = self.playback(kind, d, low)?;
            if converged {
                break;
            }
        }
        let origin = front_m - playback.first_knot().foot_m[0];
        Ok((playback, origin, clamped))
    }

    /// A start gait on `stone`, placed at the measured front foot `front_m` and aimed at the
    /// next stone (`guess_m`: the first `D` of the placement), held for `settle_s` of
    /// standing before it begins.
    fn standing_start(
        &self,
        low: bool,
        front_m: Vector2<f64>,
        stone: usize,
        guess_m: f64,
    ) -> Result<Segment, ScheduleError> {
        let (playback, origin_m, clamped) =
            self.place(low, GaitKind::Start, front_m, Some(stone + 1), guess_m)?;
        Ok(Segment {
            playback: Arc::new(playback),
            origin_m,
            stone,
            ticks: -self.ticks(self.config.settle_s),
            rear_down: true,
            wait_ticks: 0,
            clamped,
            takeoff_foothold_z_m: None,
            restart: false,
            low_friction: low,
        })
    }

    /// The state at the first sample: standing on the stone under the front
    /// foot, the start gait placed where the robot stands and held for
    /// `settle_s`.
    pub fn initial(&self, input: &ScheduleInput) -> Result<ScheduleState, ScheduleError> {
        let stone = self.stones.nearest_stone(input.foot_m[0].x);
        let guess = self.library.range(GaitKind::Start).map_or(0.7, |r| r[0]);
        Ok(ScheduleState {
            segment: self.standing_start(false, input.foot_m[0], stone, guess)?,
            seq: 0,
            done: false,
            failure: None,
            hold: true,
            landing: None,
            jumps: 0,
            low_friction: false,
            slip: SlipMonitor::default(),
        })
    }

    /// The state `samples` samples after `prev` (normally 1), given this
    /// sample's measurements.
    pub fn advance(
        &self,
        prev: &ScheduleState,
        input: &ScheduleInput,
        samples: i64,
    ) -> Result<ScheduleState, ScheduleError> {
        let mut s = prev.clone();
        s.landing = None;
        s.hold = false;
        let low = self.uses_low(s.low_friction);
        let seg = &mut s.segment;
        let p = Arc::clone(&seg.playback);
        let period = self.config.period_s;

        if s.done {
            seg.ticks += samples;
            s.hold = true;
            if s.failure.is_none() && self.trunk_too_low(&s, input) {
                // Fell while standing: nothing left to abandon but the claim of success.
                s.failure = Some(Failure::TrunkTooLow);
            }
            return Ok(s);
        }

        // Standing before the start. The robot settles onto its stone in the
        // first milliseconds, so the start gait is placed again, where it
        // stands, at the sample it begins.
        if seg.ticks < 0 {
            seg.ticks += samples;
            if seg.ticks < 0 {
                s.hold = true;
                return Ok(s);
            }
            let (playback, origin_m, clamped) = self.place(
                low,
                GaitKind::Start,
                input.foot_m[0],
                Some(seg.stone + 1),
                p.distance_m(),
            )?;
            seg.playback = Arc::new(playback);
            seg.origin_m = origin_m;
            seg.clamped = clamped;
            seg.low_friction = low;
            s.seq = s.seq.wrapping_add(1);
            return Ok(s);
        }

        seg.ticks += samples;
        let t = seg.ticks as f64 * period;

        // Rear touchdown of a landing.
        if let (false, Some(t_rl)) = (seg.rear_down, p.rear_landing_s()) {
            let rl_ticks = self.ticks(t_rl);
            if input.contact[1] {
                seg.rear_down = true;
                s.seq = s.seq.wrapping_add(1);
                if s.failure.is_none() && self.stones.stone_at(input.foot_m[1].x) != Some(seg.stone)
                {
                    // Straddling two stones (or with a foot in a gap) the next jump has no
                    // foothold: finish this landing as a stop and stand.
                    let (playback, origin_m, clamped) =
                        self.place(low, GaitKind::Stop, input.foot_m[0], None, p.distance_m())?;
                    seg.playback = Arc::new(playback);
                    seg.origin_m = origin_m;
                    seg.clamped = clamped;
                    seg.low_friction = low;
                    seg.ticks = 0;
                    seg.wait_ticks = 0;
                    s.failure = Some(Failure::RearMissedStone);
                    return Ok(s);
                }
                if let Some(target) = self.stones.rear_target_m(seg.stone) {
                    s.landing = Some(Landing {
                        stone: seg.stone,
                        leg: 1,
                        foot_x_m: input.foot_m[1].x,
                        error_m: input.foot_m[1].x - target,
                    });
                }
                // Re-timed: double contact starts at this sample, whether the rear
                // came early or the reference was held waiting for it.
                if self.config.retime && (seg.ticks < rl_ticks || seg.wait_ticks > 0) {
                    seg.ticks = rl_ticks;
                }
                // Coming to rest, the robot stands over the feet it has: the stop gait was
                // anchored at the front foot, and after a short or long landing its standing
                // reference puts the rear foot up to a landing error away from where it is
                // (off the stone's rear edge after a short one). Centre the reference on the
                // measured feet instead; each leg then takes half the error.
                if self.config.recentre_stop && p.kind() == GaitKind::Stop {
                    let k = p.knot_at(seg.ticks as f64 * period);
                    let planned = 0.5 * (k.foot_m[0].x + k.foot_m[1].x) + seg.origin_m.x;
                    let measured = 0.5 * (input.foot_m[0].x + input.foot_m[1].x);
                    seg.origin_m.x += measured - planned;
                }
            } else if self.config.retime && seg.ticks >= rl_ticks {
                seg.wait_ticks += seg.ticks - rl_ticks;
                if seg.wait_ticks <= self.ticks(self.config.max_rear_wait_s) {
                    seg.ticks = rl_ticks;
                    s.hold = true;
                } else {
                    // Waited long enough: run on with the foot still in the air.
                    seg.rear_down = true;
                }
            }
        }

        // Front touchdown ends a jump.
        if let Some(t_pre) = p.prelanding_s() {
            let open = t >= t_pre - self.config.touchdown_window_s;
            if open && input.contact[0] {
                let stone = seg.stone + 1;
                // Where the front feet really are: a touchdown off the planned stone (short
                // onto the stone left, long, or into a gap) ends the run of jumps; the robot
                // stops there rather than aim the next jump from a foothold it does not have.
                if self.stones.stone_at(input.foot_m[0].x) != Some(stone) {
                    let (playback, origin_m, clamped) =
                        self.place(low, GaitKind::Stop, input.foot_m[0], None, p.distance_m())?;
                    s.segment = Segment {
                        rear_down: playback.rear_landing_s().is_none(),
                        playback: Arc::new(playback),
                        origin_m,
                        stone: self.stones.stone_at(input.foot_m[0].x).unwrap_or(seg.stone),
                        ticks: 0,
                        wait_ticks: 0,
                        clamped,
                        takeoff_foothold_z_m: None,
                        restart: false,
                        low_friction: low,
                    };
                    s.failure = Some(Failure::MissedStone);
                    s.seq = s.seq.wrapping_add(1);
                    return Ok(s);
                }
                let last = stone >= self.stones.last();
                let recover = self.config.recover_short_m;
                let short = self
                    .stones
                    .front_target_m(stone)
                    .is_some_and(|x| input.foot_m[0].x - x < -recover);
                let restart = !last && recover > 0.0 && short;
                let (kind, target) = if last || restart {
                    (GaitKind::Stop, None)
                } else {
                    (GaitKind::Periodic, Some(stone + 1))
                };
                let (playback, origin_m, clamped) =
                    self.place(low, kind, input.foot_m[0], target, p.distance_m())?;
                let rear_down = playback.rear_landing_s().is_none();
                s.landing = self.stones.front_target_m(stone).map(|target| Landing {
                    stone,
                    leg: 0,
                    foot_x_m: input.foot_m[0].x,
                    error_m: input.foot_m[0].x - target,
                });
                let takeoff_foothold_z_m = Some(s.segment.foothold_z_m());
                s.segment = Segment {
                    playback: Arc::new(playback),
                    origin_m,
                    stone,
                    ticks: 0,
                    rear_down,
                    wait_ticks: 0,
                    clamped,
                    takeoff_foothold_z_m,
                    restart,
                    low_friction: low,
                };
                s.seq = s.seq.wrapping_add(1);
                s.jumps += 1;
                return Ok(s);
            }
        }

        // The legs folding under the robot: stand up where it is (the stop gait's final,
        // standing knot at the measured foothold) instead of playing on into a knee or trunk
        // collision.
        if s.failure.is_none() && self.trunk_too_low(&s, input) {
            let (playback, origin_m, clamped) =
                self.place(low, GaitKind::Stop, input.foot_m[0], None, p.distance_m())?;
            let end = self.ticks(playback.duration_s());
            s.segment = Segment {
                playback: Arc::new(playback),
                origin_m,
                stone: self
                    .stones
                    .stone_at(input.foot_m[0].x)
                    .unwrap_or(s.segment.stone),
                ticks: end,
                rear_down: true,
                wait_ticks: 0,
                clamped,
                takeoff_foothold_z_m: None,
                restart: false,
                low_friction: low,
            };
            s.failure = Some(Failure::TrunkTooLow);
            s.seq = s.seq.wrapping_add(1);
            s.done = true;
            s.hold = true;
            return Ok(s);
        }

        // The stop gait's end: stand.
        if !p.ends_in_flight() && t >= p.duration_s() && s.segment.rear_down {
            if s.segment.restart && s.failure.is_none() {
                // Recovered from a short landing: stand, then start again from here.
                s.segment =
                    self.standing_start(low, input.foot_m[0], s.segment.stone, p.distance_m())?;
                s.seq = s.seq.wrapping_add(1);
                s.hold = true;
                return Ok(s);
            }
            s.done = true;
            s.hold = true;
        }
        Ok(s)
    }
}
