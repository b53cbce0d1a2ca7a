//! What a gait optimization is asked to do: the contact schedule, the boundary
//! conditions and every constant of problem (2) that is a design choice rather
//! than a robot parameter. Robot parameters come from [`crate::model`].

use serde::{Deserialize, Serialize};

pub use gaits::gait::{Phase, Settings, Stance};

use crate::model::{GaitModel, NJ, NQ, NTH};

/// A full state at one knot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KnotState {
    /// Generalized coordinates.
    pub q: [f64; NQ],
    /// Generalized velocities.
    pub v: [f64; NQ],
}

/// Boundary conditions, i.e. which kind of gait.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Boundary {
    /// (2a): the final state is the initial one moved forward by `distance`.
    Periodic {
        /// Jump distance `D` (m).
        distance: f64,
    },
    /// From rest in the standing pose (feet at `[0, 0]` and `[−d, 0]`) to the
    /// fixed state `end` (the periodic gait's initial state moved by its `D`).
    Start {
        /// Final state.
        end: KnotState,
    },
    /// From the fixed state `start` (a periodic gait's initial state) to rest
    /// in the standing pose; the last step is a static equilibrium.
    Stop {
        /// Initial state.
        start: KnotState,
    },
}

/// Phase durations of the periodic gait, in steps of `dt`. They are fixed
/// (not optimized) and shared by every periodic gait, so that gaits of
/// different `D` have aligned time grids and the same contact schedule, which
/// interpolation (3b) needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Schedule {
    /// Front-leg contact (steps): 8 → 80 ms, from front touchdown to rear touchdown.
    pub front: usize,
    /// Double contact (steps): 15 → 150 ms.
    pub double: usize,
    /// Rear-leg contact (steps): 10 → 100 ms, until take-off.
    pub rear: usize,
    /// Flight (steps): 30 → 300 ms, ending at the next front touchdown.
    pub flight: usize,
    /// Start gait: standing double contact before the rear-leg push (steps): 30.
    pub start_double: usize,
    /// Stop gait: double contact to rest after the rear touchdown (steps): 40.
    pub stop_double: usize,
}

impl Default for Schedule {
    fn default() -> Self {
        Self {
            front: 8,
            double: 15,
            rear: 10,
            flight: 30,
            start_double: 30,
            stop_double: 40,
        }
    }
}

impl Schedule {
    /// Phases of a periodic jump: front-leg contact, double contact, rear-leg
    /// contact, flight (paper Fig. 3).
    pub fn periodic(&self) -> Vec<Phase> {
        vec![
            Phase::new("front-leg contact", true, false, self.front),
            Phase::new("double contact", true, true, self.double),
            Phase::new("rear-leg contact", false, true, self.rear),
            Phase::new("flight", false, false, self.flight),
        ]
    }

    /// Phases of the start gait: standing double contact, rear-leg push,
    /// flight to the first periodic touchdown.
    pub fn start(&self) -> Vec<Phase> {
        vec![
            Phase::new("double contact (from rest)", true, true, self.start_double),
            Phase::new("rear-leg contact", false, true, self.rear),
            Phase::new("flight", false, false, self.flight),
        ]
    }

    /// Phases of the stop gait: front-leg contact after the last touchdown,
    /// then double contact until rest.
    pub fn stop(&self) -> Vec<Phase> {
        vec![
            Phase::new("front-leg contact", true, false, self.front),
            Phase::new("double contact (to rest)", true, true, self.stop_double),
        ]
    }
}

/// One optimization problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GaitSpec {
    /// Boundary conditions.
    pub boundary: Boundary,
    /// Contact schedule.
    pub phases: Vec<Phase>,
    /// Design constants.
    pub settings: Settings,
}

impl GaitSpec {
    /// Periodic gait of distance `distance` with the default schedule and settings.
    pub fn periodic(distance: f64) -> Self {
        Self {
            boundary: Boundary::Periodic { distance },
            phases: Schedule::default().periodic(),
            settings: Settings::default(),
        }
    }

    /// Number of integration steps `N` (knots `0..=N`).
    pub fn steps(&self) -> usize {
        self.phases.iter().map(|p| p.steps).sum()
    }

    /// Stance of each step.
    pub fn step_stances(&self) -> Vec<Stance> {
        self.phases
            .iter()
            .flat_map(|p| std::iter::repeat_n(p.stance, p.steps))
            .collect()
    }
}

/// The standing pose and the foot distance it defines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandingPose {
    /// Standing configuration with the front contact point at `[0, 0]`.
    pub q: [f64; NQ],
    /// `d` of (2c): distance from the front to the rear contact point (m).
    pub foot_distance: f64,
}

impl StandingPose {
    /// Trunk level, joints at `q_ref`, front contact point at the origin. With
    /// equal thigh and calf lengths and hip = −knee/2, each foot is straight
    /// below its hip, so `d` equals the hip spacing of the model.
    pub fn new(model: &GaitModel, q_ref: &[f64; NJ]) -> Self {
        let th: [f64; NTH] = [0.0, q_ref[0], q_ref[1], q_ref[2], q_ref[3]];
        let p = model.points(&th);
        let q = [
            -p.contact[0][0],
            -p.contact[0][1],
            0.0,
            q_ref[0],
            q_ref[1],
            q_ref[2],
            q_ref[3],
        ];
        Self {
            q,
            foot_distance: p.contact[0][0] - p.contact[1][0],
        }
    }
}
