//! The one rule by which a gait is sampled between its knots, shared by the controller's
//! playback (`fmu-controller`) and the optimizer's open-loop replay (`gait-optimizer`), so
//! that what is replayed offline is what the robot is asked to track.
//!
//! The gaits satisfy central differences on knots `t_k = k dt` (format version 2,
//! [`crate::gait`]): knot `k` carries `q_k`, `q̇_k` is the mean velocity of the step *before*
//! it (the velocity at `t_k − dt/2`), and `τ_k`, `f_k` and the stance of step `k` act over
//! its window `[t_k − dt/2, t_k + dt/2)`. At an instant `t`:
//!
//! * `τ`, `f` and the stance are those of the step whose window holds `t`
//!   ([`GaitClock::window`]; zero-order hold centred on the knots: holding `τ_k` over
//!   `[t_k, t_{k+1})` instead delays every torque by half a step);
//! * `q(t)` and `q̇(t)` are linear between the knots ([`GaitClock::span`]), with the knot
//!   velocities the second-order estimates `q̂̇_k = (q̇_k + q̇_{k+1})/2` ([`knot_velocity`];
//!   the last knot extrapolates, `(3 q̇_N − q̇_{N−1})/2`). The step mean `q̇_{k+1}` as a rate
//!   reference is off by `a dt/2` inside a step, 5 rad/s at a take-off's 1000 rad/s², which a
//!   joint PD's D term turns into 20 N m of spurious torque;
//! * before the first knot the gait continues its step-mean velocity `q̇_0` for half a step:
//!   at `t = −dt/2` it is in the state `(q_0 − (dt/2) q̇_0, q̇_0)` ([`position_before`]) and
//!   moves linearly to knot 0 over `[−dt/2, 0]`. Earlier times are clamped to `−dt/2`, later
//!   ones to the last knot.
//!
//! The arithmetic is fixed (`(1 − w) a + w b`, the clock's rounding slack) because the
//! controller's results are held bit for bit by tests; callers that interpolate quantities
//! derived from the knots (CoM, feet) use [`GaitClock::span`] with their own data.

use a1_model::{NJ, NQ};
use thiserror::Error;

use crate::gait::Trajectory;

/// Tolerance on `t / dt` when locating a step window, so that a time computed as `k · 1 ms`
/// lands in the window it names despite its rounding (1e-7 of a step, far below one 1 ms
/// tick).
pub const GRID_SLACK: f64 = 1e-7;

/// A grid that cannot be sampled.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SamplerError {
    /// No step, or a non-positive or non-finite knot spacing.
    #[error("a gait grid needs at least one step and a positive knot spacing, got {steps} steps of {dt_s} s")]
    Grid {
        /// Number of steps.
        steps: usize,
        /// Knot spacing (s).
        dt_s: f64,
    },
    /// The trajectory's arrays do not fit its grid.
    #[error("the trajectory does not fit its grid: {0}")]
    Shape(&'static str),
}

/// Where an instant lies between the knots.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Span {
    /// In `[−dt/2, 0)`: `weight` 0 at the half-step-early state, 1 at knot 0.
    Before {
        /// Interpolation weight of knot 0.
        weight: f64,
    },
    /// Between knot `knot` (weight 0) and knot `knot + 1` (weight 1).
    Between {
        /// The earlier knot.
        knot: usize,
        /// Interpolation weight of the later knot.
        weight: f64,
    },
    /// The instant is NaN: the first knot, as it is.
    Undefined,
}

/// The time grid of one gait: `steps` steps of `dt_s` from `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitClock {
    dt_s: f64,
    steps: usize,
}

impl GaitClock {
    /// The grid of `steps` steps of `dt_s` (s).
    pub fn new(dt_s: f64, steps: usize) -> Result<Self, SamplerError> {
        if steps == 0 || !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(SamplerError::Grid { steps, dt_s });
        }
        Ok(Self { dt_s, steps })
    }

    /// Knot spacing (s).
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Number of steps `N`.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Index of the step whose window `[t_k − dt/2, t_k + dt/2)` holds `t_s`, clamped to the
    /// grid (NaN: the first).
    pub fn window(&self, t_s: f64) -> usize {
        let s = t_s / self.dt_s + 0.5 + GRID_SLACK;
        if s.is_nan() || s <= 0.0 {
            return 0;
        }
        // `as` saturates for huge values; min keeps it on the grid.
        (s.floor() as usize).min(self.steps - 1)
    }

    /// The knots around `t_s` (clamped to `[−dt/2, N dt]`) and the weight of the later one.
    pub fn span(&self, t_s: f64) -> Span {
        let n = self.steps;
        let s = (t_s / self.dt_s).clamp(-0.5, n as f64);
        if s.is_nan() {
            return Span::Undefined;
        }
        if s < 0.0 {
            return Span::Before {
                weight: 2.0 * (s + 0.5),
            };
        }
        let knot = (s.floor() as usize).min(n - 1);
        Span::Between {
            knot,
            weight: s - knot as f64,
        }
    }
}

/// Second-order velocity estimate at knot `k` from the step means `v` around it
/// (`v.len() = N + 1`, `k ≤ N`, `N ≥ 1`): `(v_k + v_{k+1})/2`, at the last knot
/// `(3 v_N − v_{N−1})/2`.
pub fn knot_velocity<const M: usize>(v: &[[f64; M]], k: usize) -> [f64; M] {
    let n = v.len() - 1;
    if k < n {
        std::array::from_fn(|i| (v[k][i] + v[k + 1][i]) * 0.5)
    } else {
        std::array::from_fn(|i| (v[n][i] * 3.0 - v[n - 1][i]) * 0.5)
    }
}

/// The position half a step before knot 0, `q_0 − (dt/2) q̇_0`, from which the gait moves
/// with its step-mean velocity `q̇_0` to `q_0`.
pub fn position_before<const M: usize>(q0: &[f64; M], v0: &[f64; M], dt_s: f64) -> [f64; M] {
    std::array::from_fn(|i| q0[i] - v0[i] * (0.5 * dt_s))
}

/// `(1 − w) a + w b`, component by component, in the order the controller's playback uses.
pub fn lerp<const M: usize>(a: &[f64; M], b: &[f64; M], w: f64) -> [f64; M] {
    std::array::from_fn(|i| a[i] * (1.0 - w) + b[i] * w)
}

/// A trajectory ready to be sampled at any instant: its knots, their velocity estimates and
/// the half-step-early state.
#[derive(Clone, Debug, PartialEq)]
pub struct TrajectorySampler {
    clock: GaitClock,
    q: Vec<[f64; NQ]>,
    v: Vec<[f64; NQ]>,
    before: ([f64; NQ], [f64; NQ]),
    tau: Vec<[f64; NJ]>,
}

impl TrajectorySampler {
    /// Prepares `trajectory`, on knots `dt_s` apart, for sampling.
    pub fn new(trajectory: &Trajectory, dt_s: f64) -> Result<Self, SamplerError> {
        let n = trajectory.steps();
        let clock = GaitClock::new(dt_s, n)?;
        if trajectory.q.len() != n + 1 || trajectory.v.len() != n + 1 {
            return Err(SamplerError::Shape("knot arrays do not have N + 1 entries"));
        }
        let v = (0..=n).map(|k| knot_velocity(&trajectory.v, k)).collect();
        let (q0, v0) = (&trajectory.q[0], &trajectory.v[0]);
        Ok(Self {
            clock,
            q: trajectory.q.clone(),
            v,
            before: (position_before(q0, v0, dt_s), *v0),
            tau: trajectory.tau.clone(),
        })
    }

    /// The grid.
    pub fn clock(&self) -> &GaitClock {
        &self.clock
    }

    /// Configuration and velocity at `t_s` (see the module docs).
    pub fn state_at(&self, t_s: f64) -> ([f64; NQ], [f64; NQ]) {
        match self.clock.span(t_s) {
            Span::Before { weight } => (
                lerp(&self.before.0, &self.q[0], weight),
                lerp(&self.before.1, &self.v[0], weight),
            ),
            Span::Between { knot, weight } => (
                lerp(&self.q[knot], &self.q[knot + 1], weight),
                lerp(&self.v[knot], &self.v[knot + 1], weight),
            ),
            Span::Undefined => (self.q[0], self.v[0]),
        }
    }

    /// The torques `τ_k` of the step whose window holds `t_s` (N m).
    pub fn tau_at(&self, t_s: f64) -> [f64; NJ] {
        self.tau[self.clock.window(t_s)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tick_on_a_window_boundary_belongs_to_the_window_it_starts() {
        let c = GaitClock::new(0.01, 63).expect("grid");
        assert_eq!(c.window(75.0 * 1e-3), 8);
        assert_eq!(c.window(74.0 * 1e-3), 7);
        assert_eq!(c.window(-1.0), 0);
        assert_eq!(c.window(f64::NAN), 0);
        assert_eq!(c.window(1e300), 62);
    }

    #[test]
    fn spans_clamp_to_the_grid() {
        let c = GaitClock::new(0.01, 4).expect("grid");
        assert_eq!(c.span(-1.0), Span::Before { weight: 0.0 });
        assert_eq!(c.span(-0.0025), Span::Before { weight: 0.5 });
        assert_eq!(
            c.span(1.0),
            Span::Between {
                knot: 3,
                weight: 1.0
            }
        );
        assert_eq!(c.span(f64::NAN), Span::Undefined);
        assert!(GaitClock::new(0.0, 4).is_err());
        assert!(GaitClock::new(0.01, 0).is_err());
    }

    #[test]
    fn knot_velocities_are_second_order_and_the_last_extrapolates() {
        let v = [[0.0], [2.0], [4.0]];
        assert_eq!(knot_velocity(&v, 0), [1.0]);
        assert_eq!(knot_velocity(&v, 1), [3.0]);
        assert_eq!(knot_velocity(&v, 2), [5.0]);
        assert_eq!(position_before(&[1.0], &[2.0], 0.01), [0.99]);
    }
}
