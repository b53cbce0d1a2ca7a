//! What a gait optimization is asked to do: the contact schedule, the boundary
//! conditions and every constant of problem (2) that is a design choice rather
//! than a robot parameter. Robot parameters come from [`crate::model`].

use serde::{Deserialize, Serialize};

use crate::model::{GaitModel, NJ, NQ, NTH};

/// Contact state of a phase: which feet the ground holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stance {
    /// Front feet on their stone point (2b).
    pub front: bool,
    /// Rear feet on their stone point (2c).
    pub rear: bool,
}

impl Stance {
    /// Whether leg `l` (0 front, 1 rear) is held.
    pub fn has(&self, l: usize) -> bool {
        if l == 0 {
            self.front
        } else {
            self.rear
        }
    }
}

/// One phase of the contact schedule.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Phase {
    /// Name, for people reading the files.
    pub name: String,
    /// Which feet are on the ground.
    pub stance: Stance,
    /// Number of integration steps (of `dt`) in the phase.
    pub steps: usize,
}

impl Phase {
    fn new(name: &str, front: bool, rear: bool, steps: usize) -> Self {
        Self {
            name: name.into(),
            stance: Stance { front, rear },
            steps,
        }
    }
}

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

/// The design constants of problem (2). Defaults are documented field by field.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// Knot spacing (s): 10 ms, as in the CasADi reference.
    pub dt: f64,
    /// Joint-angle weight `w_q` of the cost: 200 (the paper's `w_τ = 0.005 w_q = 1`).
    pub w_q: f64,
    /// Torque weight `w_τ`: 1.
    pub w_tau: f64,
    /// `q_J,ref` of the cost: the standing pose `(0.9, −1.8, 0.9, −1.8)` rad
    /// (issue 3's standing pose, feet straight below the hips).
    pub q_ref: [f64; NJ],
    /// (2j) minimum normal force per sagittal foot pair in contact (N): 0.
    pub f_min: f64,
    /// (2j) maximum normal force per sagittal foot pair (N): 6 m g. Touchdown
    /// in a rigid transcription is an impulse spread over one 10 ms step, so
    /// this bound also limits the landing velocity of the feet.
    pub f_max_body_weights: f64,
    /// (2k) friction coefficient the optimizer assumes: 0.6 (the plant's
    /// ground has 0.8).
    pub mu: f64,
    /// (2f) number of knots before touchdown with zero joint velocity: 10.
    pub prelanding_knots: usize,
    /// (2l) clearance of knees, hips and the trunk box above the stone tops
    /// beyond their collision radii (m): 0.02.
    pub terrain_clearance: f64,
    /// (2l) minimal trunk-frame x distance between a front-leg point (knee or
    /// foot centre) and a rear-leg point, beyond their radii (m): 0.02.
    pub leg_separation: f64,
    /// (2l) trunk-frame margin of knees and feet below the trunk box, beyond
    /// their radii (m): 0.
    pub trunk_margin: f64,
    /// Joint-acceleration regularization `w_a` (cost units per (rad/s²)² s):
    /// the cost gets `Σ_k w_a dt ‖q̈_J,k‖²` ([`crate::transcription`]).
    /// 1e-2: a joint accelerating at 1000 rad/s² for one 10 ms step costs as
    /// much as a 0.7 rad deviation from `q_J,ref` at one knot. It removes the
    /// within-step leg velocity reversals (up to 42 rad/s per step at the
    /// 21 rad/s limits, unregularized) and raises the paper's cost by 2–3 %.
    pub w_acc: f64,
    /// Contact-force-rate regularization `w_f`: the cost gets
    /// `Σ w_f ‖(f_k+1 − f_k)/(m g)‖²` over consecutive stance knots of each
    /// foot pair and `w_f ‖f_K/(m g)‖²` at its last knot before lift-off
    /// ([`crate::transcription`]). 300: a change of one body weight between
    /// two knots costs as much as a 1.2 rad joint deviation at one knot. It
    /// spreads the take-off push over several steps (peak rear force
    /// 0.29–0.47 kN instead of 0.48–0.61 kN) for 3–7 % more of the paper's
    /// cost, and brings the plant replay's landings from up to 4.4 cm to
    /// within 1.9 cm of their targets.
    pub w_force_rate: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            dt: 0.01,
            w_q: 200.0,
            w_tau: 1.0,
            q_ref: [0.9, -1.8, 0.9, -1.8],
            f_min: 0.0,
            f_max_body_weights: 6.0,
            mu: 0.6,
            prelanding_knots: 10,
            terrain_clearance: 0.02,
            leg_separation: 0.02,
            trunk_margin: 0.0,
            w_acc: 1e-2,
            w_force_rate: 300.0,
        }
    }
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
