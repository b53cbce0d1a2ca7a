//! Gait playback: the interpolated gait `Q(D)` of (3a)–(3b) evaluated at any
//! time of its grid, for the 1 kHz tracker (`τ_d`, `q_J,d`, `q̇_J,d`, `f_d`)
//! and for the MPC (`x_d`, `f_d`, contact schedule, foot levers).
//!
//! # Time grid
//!
//! The library's gaits satisfy central differences on knots `t_k = k dt`
//! (`dt` = 10 ms, format version 2, see `gaits::gait`): knot `k` carries `q_k`
//! and the foot positions, `q̇_k` is the mean velocity of the step *before*
//! it (the velocity at `t_k − dt/2`), and the torque `τ_k`, the ground forces
//! `f_k` and the stance of knot `k` act over its window
//! `[t_k − dt/2, t_k + dt/2)`. Playback samples exactly that, with the rule of
//! [`gaits::sampler`] that the gaits' own plant replay uses too
//! (`gait_optimizer::replay`):
//!
//! * `q(t)` is linear between the knots, `q_k + (t − t_k) q̇_{k+1}`;
//! * `q̇(t)` is linear between the second-order knot velocities
//!   `q̂̇_k = (q̇_k + q̇_{k+1})/2` (the last knot extrapolates,
//!   `(3 q̇_N − q̇_{N−1})/2`); the step mean `q̇_{k+1}` as a rate reference is
//!   off by `a dt/2` inside a step, 5 rad/s at a take-off's 1000 rad/s², which
//!   the joint PD's D term would turn into 20 N m of spurious torque. The CoM
//!   and foot velocities are those of `q̂̇_k`;
//! * `τ`, `f` and the stance are those of the knot whose window holds `t`
//!   (zero-order hold centred on the knots: holding `τ_k` over
//!   `[t_k, t_{k+1})` instead delays every torque by half a step).
//!
//! Before the first knot the gait continues its step-mean velocity `q̇_0`
//! (rest for the start gait, the flight for periodic and stop gaits) for half
//! a step: at `t = −dt/2` it is at `(q_0 − (dt/2) q̇_0, q̇_0)`, and `q̇(t)`
//! ramps from `q̇_0` to `q̂̇_0` over `[−dt/2, 0]`; a standing robot holding the
//! start gait before its `t = 0` is at rest in the reference too. Earlier
//! times are clamped to `t = −dt/2`, later ones to the last knot.
//!
//! # Frames
//!
//! A gait lives in its own frame: the front foot's contact reference point at
//! the origin in front stance, the stone top at `z = 0`. The controller places
//! it in the world with an **origin** (world position of that frame's origin,
//! [`crate::schedule`] decides it at each touchdown); the joint references
//! are frame-free.
//!
//! The SRB quantities of the MPC are derived from the gait's `q`, `q̇` with the
//! controller's nominal model (no payload): CoM position and velocity from
//! [`a1_model::Centroidal`], trunk pitch and pitch rate, and the force levers
//! from the contact point (foot-sphere centre lowered by its radius, where
//! [`crate::feedforward`] applies the force) to the CoM.

use a1_model::{idx, Centroidal, FootState, JointVec, Leg, PlanarModel, Poses, QVec, Twists};
use gaits::gait::GaitKind;
use gaits::library::Reference;
use gaits::sampler::{knot_velocity, position_before, GaitClock, Span};
use nalgebra::Vector2;
use thiserror::Error;

use crate::horizon::ReferenceSample;
use crate::srb::{srb_state, LegForces};

/// A gait that cannot be played.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum PlaybackError {
    /// The trajectory has no step or its arrays disagree.
    #[error("gait {kind} D = {distance_m} m has an unusable trajectory: {what}")]
    Shape {
        /// Kind name.
        kind: &'static str,
        /// Distance (m).
        distance_m: f64,
        /// What is wrong.
        what: &'static str,
    },
}

/// One knot with the quantities derived from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Knot {
    /// Generalized coordinates (gait frame).
    pub q: QVec,
    /// Generalized velocities at the knot, `(q̇_k + q̇_{k+1})/2` (see the
    /// module docs).
    pub v: QVec,
    /// Whole-body CoM, nominal model (m, gait frame).
    pub com_m: Vector2<f64>,
    /// CoM velocity (m/s).
    pub com_vel_m_s: Vector2<f64>,
    /// Foot-sphere centres `[front, rear]` (m, gait frame).
    pub foot_m: [Vector2<f64>; 2],
    /// Foot-sphere centre velocities (m/s).
    pub foot_vel_m_s: [Vector2<f64>; 2],
}

impl Knot {
    /// `(1 − w) self + w other`, the order of [`gaits::sampler::lerp`].
    fn lerp(&self, other: &Knot, w: f64) -> Knot {
        let l2 = |a: Vector2<f64>, b: Vector2<f64>| a * (1.0 - w) + b * w;
        Knot {
            q: self.q * (1.0 - w) + other.q * w,
            v: self.v * (1.0 - w) + other.v * w,
            com_m: l2(self.com_m, other.com_m),
            com_vel_m_s: l2(self.com_vel_m_s, other.com_vel_m_s),
            foot_m: [
                l2(self.foot_m[0], other.foot_m[0]),
                l2(self.foot_m[1], other.foot_m[1]),
            ],
            foot_vel_m_s: [
                l2(self.foot_vel_m_s[0], other.foot_vel_m_s[0]),
                l2(self.foot_vel_m_s[1], other.foot_vel_m_s[1]),
            ],
        }
    }
}

/// What acts over one knot's window `[t_k − dt/2, t_k + dt/2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Step {
    tau: JointVec,
    force: LegForces,
    stance: [bool; 2],
}

/// What the tracker plays back at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointReference {
    /// `q_J,d` (rad).
    pub q_rad: JointVec,
    /// `q̇_J,d` (rad/s).
    pub qd_rad_s: JointVec,
    /// `τ_d`, sagittal joint torques (N m).
    pub tau_n_m: JointVec,
    /// `f_d`, world ground forces on the robot `[front x, z, rear x, z]` (N).
    pub force_n: LegForces,
    /// Scheduled stance `[front, rear]`.
    pub stance: [bool; 2],
}

/// An interpolated gait ready to be sampled.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitPlayback {
    kind: GaitKind,
    distance_m: f64,
    clock: GaitClock,
    prelanding_knots: usize,
    /// The state half a step before the first knot (see the module docs).
    before: Knot,
    knots: Vec<Knot>,
    steps: Vec<Step>,
}

impl GaitPlayback {
    /// Prepares `reference` (from `gaits::Library::interpolate`) for playback;
    /// `prelanding_knots` is its (2f) count (the library's
    /// `settings.prelanding_knots`), `model` the controller's nominal model.
    pub fn new(
        reference: &Reference,
        prelanding_knots: usize,
        model: &PlanarModel,
    ) -> Result<Self, PlaybackError> {
        let tr = &reference.trajectory;
        let n = tr.steps();
        let bad = |what| PlaybackError::Shape {
            kind: reference.kind.name(),
            distance_m: reference.distance_m,
            what,
        };
        if n == 0 {
            return Err(bad("no step"));
        }
        if tr.q.len() != n + 1 || tr.v.len() != n + 1 {
            return Err(bad("knot arrays do not have N + 1 entries"));
        }
        if tr.force.len() != n || tr.stance.len() != n {
            return Err(bad("step arrays do not have N entries"));
        }
        let clock =
            GaitClock::new(reference.dt_s, n).map_err(|_| bad("knot spacing is not positive"))?;
        let derive = |q: QVec, v: QVec| {
            let poses = Poses::new(model, &q);
            let twists = Twists::new(model, &poses, &v);
            let c = Centroidal::new(model, &poses, &twists, &v);
            let foot = |leg| FootState::new(model, &poses, &twists, leg);
            let (f, r) = (foot(Leg::Front), foot(Leg::Rear));
            Knot {
                q,
                v,
                com_m: c.com_m,
                com_vel_m_s: c.com_vel_m_s,
                foot_m: [f.position, r.position],
                foot_vel_m_s: [f.velocity, r.velocity],
            }
        };
        let knots = (0..=n)
            .map(|k| derive(QVec::from(tr.q[k]), QVec::from(knot_velocity(&tr.v, k))))
            .collect();
        let before = derive(
            QVec::from(position_before(&tr.q[0], &tr.v[0], reference.dt_s)),
            QVec::from(tr.v[0]),
        );
        let steps = (0..n)
            .map(|k| {
                let f = tr.force[k];
                Step {
                    tau: JointVec::from(tr.tau[k]),
                    force: LegForces::from([f[0][0], f[0][1], f[1][0], f[1][1]]),
                    stance: [tr.stance[k].front, tr.stance[k].rear],
                }
            })
            .collect();
        Ok(Self {
            kind: reference.kind,
            distance_m: reference.distance_m,
            clock,
            prelanding_knots,
            before,
            knots,
            steps,
        })
    }

    /// Kind of gait.
    pub fn kind(&self) -> GaitKind {
        self.kind
    }

    /// Its distance `D` (m).
    pub fn distance_m(&self) -> f64 {
        self.distance_m
    }

    /// Knot spacing (s).
    pub fn dt_s(&self) -> f64 {
        self.clock.dt_s()
    }

    /// Duration `T = N dt` (s).
    pub fn duration_s(&self) -> f64 {
        self.steps.len() as f64 * self.dt_s()
    }

    /// First knot.
    pub fn first_knot(&self) -> &Knot {
        &self.knots[0]
    }

    /// Last knot.
    pub fn last_knot(&self) -> &Knot {
        &self.knots[self.knots.len() - 1]
    }

    /// Whether the gait ends in flight (start and periodic gaits; the stop
    /// gait ends standing).
    pub fn ends_in_flight(&self) -> bool {
        self.steps
            .last()
            .is_some_and(|s| s.stance == [false, false])
    }

    /// Take-off: the end of the last stance knot's window, `(k + 1/2) dt`,
    /// for a gait that ends in flight (s).
    pub fn takeoff_s(&self) -> Option<f64> {
        if !self.ends_in_flight() {
            return None;
        }
        let last = self
            .steps
            .iter()
            .rposition(|s| s.stance != [false, false])?;
        Some((last as f64 + 0.5) * self.dt_s())
    }

    /// Start of the pre-landing configuration (2f): the last
    /// `prelanding_knots` knots before touchdown, for a gait ending in
    /// flight (s).
    pub fn prelanding_s(&self) -> Option<f64> {
        if !self.ends_in_flight() {
            return None;
        }
        let k = self.steps.len().saturating_sub(self.prelanding_knots);
        Some(k as f64 * self.dt_s())
    }

    /// The first knot with the rear foot on the ground, if the gait begins
    /// without it (periodic and stop gaits: the rear touchdown of the
    /// landing, 80 ms after the front one) (s). Its foot is on the stone at
    /// that knot; the landing impulse is spread over the knot's window.
    pub fn rear_landing_s(&self) -> Option<f64> {
        if self.steps[0].stance[1] {
            return None;
        }
        let k = self.steps.iter().position(|s| s.stance[1])?;
        Some(k as f64 * self.dt_s())
    }

    /// Index of the knot whose window `[t_k − dt/2, t_k + dt/2)` holds `t`
    /// (clamped to the grid).
    fn step_index(&self, t_s: f64) -> usize {
        self.clock.window(t_s)
    }

    /// Scheduled stance `[front, rear]` at `t`.
    pub fn stance_at(&self, t_s: f64) -> [bool; 2] {
        self.steps[self.step_index(t_s)].stance
    }

    /// Knot quantities interpolated linearly at `t` (clamped to
    /// `[−dt/2, T]`, see the module docs).
    pub fn knot_at(&self, t_s: f64) -> Knot {
        match self.clock.span(t_s) {
            Span::Before { weight } => self.before.lerp(&self.knots[0], weight),
            Span::Between { knot, weight } => self.knots[knot].lerp(&self.knots[knot + 1], weight),
            Span::Undefined => self.knots[0],
        }
    }

    /// The tracker's reference at `t`.
    pub fn joint_reference(&self, t_s: f64) -> JointReference {
        let k = self.knot_at(t_s);
        let step = &self.steps[self.step_index(t_s)];
        JointReference {
            q_rad: JointVec::from_fn(|j, _| k.q[idx::JOINTS + j]),
            qd_rad_s: JointVec::from_fn(|j, _| k.v[idx::JOINTS + j]),
            tau_n_m: step.tau,
            force_n: step.force,
            stance: step.stance,
        }
    }

    /// The MPC's reference at `t`, placed in the world at `origin_m`:
    /// `x_d = [CoM; pitch; CoM velocity; pitch rate; g]`, the step's force and
    /// stance, and the levers from the CoM to the contact points (foot centre
    /// lowered by `foot_radius_m`).
    pub fn srb_sample(
        &self,
        t_s: f64,
        origin_m: Vector2<f64>,
        foot_radius_m: f64,
        gravity_m_s2: f64,
    ) -> ReferenceSample {
        let k = self.knot_at(t_s);
        let step = &self.steps[self.step_index(t_s)];
        let lowered = Vector2::new(0.0, foot_radius_m);
        ReferenceSample {
            state: srb_state(
                k.com_m + origin_m,
                k.q[idx::PITCH],
                k.com_vel_m_s,
                k.v[idx::PITCH],
                gravity_m_s2,
            ),
            force_n: step.force,
            contact: step.stance,
            foot_from_com_m: [
                k.foot_m[0] - lowered - k.com_m,
                k.foot_m[1] - lowered - k.com_m,
            ],
        }
    }

    /// Mean of the reference force over `[t0, t1]` (N), exact for the
    /// piecewise-constant windows (the first and last extend beyond the
    /// grid); the force at `t0` if the interval is empty.
    pub fn mean_force(&self, t0_s: f64, t1_s: f64) -> LegForces {
        let first = self.step_index(t0_s);
        // Also an empty interval for NaN times.
        if t1_s.partial_cmp(&t0_s) != Some(std::cmp::Ordering::Greater) {
            return self.steps[first].force;
        }
        let last = self.step_index(t1_s);
        let mut sum = LegForces::zeros();
        for k in first..=last {
            // The first window also covers everything before the grid.
            let a = if k == 0 {
                t0_s
            } else {
                ((k as f64 - 0.5) * self.dt_s()).max(t0_s)
            };
            let b = ((k as f64 + 0.5) * self.dt_s()).min(t1_s);
            if k == self.steps.len() - 1 {
                // The last step also covers everything after the grid (clamp).
                let b = t1_s;
                sum += self.steps[k].force * (b - a).max(0.0);
            } else if b > a {
                sum += self.steps[k].force * (b - a);
            }
        }
        sum / (t1_s - t0_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use a1_model::A1Params;
    use gaits::library::Library;

    fn library() -> Library {
        Library::load_dir(&Library::default_dir(), &A1Params::nominal()).expect("library loads")
    }

    #[test]
    fn periodic_gait_timing_matches_its_schedule() {
        let lib = library();
        let model = PlanarModel::nominal();
        let g = GaitPlayback::new(&lib.periodic(0.73).expect("in range"), 10, &model)
            .expect("playable");
        // Front 80 ms, double 150 ms, rear 100 ms, flight 300 ms (gaits README).
        assert!((g.duration_s() - 0.63).abs() < 1e-12);
        // Take-off at the end of the last stance knot's window (knot 32).
        assert!((g.takeoff_s().expect("flight") - 0.325).abs() < 1e-12);
        assert!((g.prelanding_s().expect("flight") - 0.53).abs() < 1e-12);
        assert!((g.rear_landing_s().expect("rear lands") - 0.08).abs() < 1e-12);
        assert_eq!(g.stance_at(0.0), [true, false]);
        // A time computed in 1 ms ticks lands in the window it names: the
        // rear foot's first stance knot is t = 80 ms, its window starts 5 ms
        // earlier.
        assert_eq!(g.stance_at(75.0 * 1e-3), [true, true]);
        assert_eq!(g.stance_at(74.0 * 1e-3), [true, false]);
        assert_eq!(g.stance_at(0.3), [false, true]);
        assert_eq!(g.stance_at(0.5), [false, false]);
        // Periodicity (2a): the last knot is the first one moved by D.
        let (a, b) = (g.first_knot(), g.last_knot());
        assert!((b.q[idx::X] - a.q[idx::X] - 0.73).abs() < 1e-9);
        assert!((b.com_m.x - a.com_m.x - 0.73).abs() < 1e-9);
        // Pre-landing (2f): joints still on the last 10 knots.
        let r = g.joint_reference(0.6);
        assert!(r.qd_rad_s.amax() < 1e-6);
    }

    #[test]
    fn samples_interpolate_knots_and_hold_steps() {
        let lib = library();
        let model = PlanarModel::nominal();
        let g =
            GaitPlayback::new(&lib.start(0.7).expect("in range"), 10, &model).expect("playable");
        assert_eq!(g.rear_landing_s(), None);
        let (k3, k4) = (g.knot_at(0.03), g.knot_at(0.04));
        let mid = g.knot_at(0.035);
        assert!((mid.q - (k3.q + k4.q) * 0.5).amax() < 1e-12);
        // Clamped outside the grid.
        // Before the grid: at rest in the first configuration (the start
        // gait's step-mean velocity before its first knot is zero), ramping
        // to the first knot's velocity over the last half step.
        let early = g.knot_at(-1.0);
        assert!((early.q - g.first_knot().q).amax() < 1e-15);
        assert!(early.v.amax() < 1e-15);
        assert_eq!(g.knot_at(-0.005), early);
        let ramp = g.knot_at(-0.0025);
        assert!((ramp.v - g.first_knot().v * 0.5).amax() < 1e-12);
        assert_eq!(g.knot_at(5.0), *g.last_knot());
        // The mean force over whole windows is their average; the first
        // window extends before the grid.
        let m = g.mean_force(-0.005, 0.015);
        let f0 = g.joint_reference(0.0).force_n;
        let f1 = g.joint_reference(0.01).force_n;
        assert!((m - (f0 + f1) * 0.5).amax() < 1e-9);
        let m = g.mean_force(-0.1, 0.005);
        assert!((m - f0).amax() < 1e-9);
        // Knot velocities are the mean of the step velocities around them.
        let tr = &lib.start(0.7).expect("in range").trajectory;
        let v3 = (QVec::from(tr.v[3]) + QVec::from(tr.v[4])) * 0.5;
        assert!((k3.v - v3).amax() < 1e-12);
        // SRB sample placed in the world.
        let o = Vector2::new(2.0, 0.05);
        let s = g.srb_sample(0.0, o, 0.02, 9.81);
        assert!((s.state[0] - (g.first_knot().com_m.x + 2.0)).abs() < 1e-12);
        assert!((s.state[1] - (g.first_knot().com_m.y + 0.05)).abs() < 1e-12);
        // Standing: the contact points are on the stone top (z = 0) below the CoM.
        assert!((s.foot_from_com_m[0].y + g.first_knot().com_m.y).abs() < 1e-9);
    }
}
