//! # fmu-controller
//!
//! The jumping controller of Nguyen, Bao, Nguyen, *Continuous Jumping for
//! Legged Robots on Stepping Stones via Trajectory Optimization and MPC*,
//! Section IV, as a library; the FMUs `A1JumpMPC` (30 Hz) and `A1JumpTracker`
//! (1 kHz) are thin FMI wrappers around it.
//!
//! * [`srb`]: the planar single-rigid-body model (4)–(5) and its exact
//!   discretization (6); sign conventions;
//! * [`horizon`]: the per-tick horizon of references ([`Stage`]) and its
//!   construction with the take-off hold and dominant last-stage weights;
//! * [`qp`]: the condensed dense QP (8)–(9) with (7c)–(7d);
//! * [`solve`]: the MPC tick on clarabel ([`Mpc`]), reuse across ticks,
//!   budget and fallback;
//! * [`feedforward`]: `Δτ_MPC` (10) and `τ_ff` (11);
//! * [`impedance`]: the 1 kHz trunk impedance between MPC solves (a departure);
//! * [`pd`]: the joint PD (12), the Cartesian swing PD and motor saturation;
//! * [`stones`]: the stone map as the robot knows it and the foot targets;
//! * [`reference`](mod@reference): playback of an interpolated gait `Q(D)` (3a)–(3b);
//! * [`schedule`]: the jump state machine and gait scheduler (start,
//!   periodic, stop gaits; `D_step`; touchdown re-timing);
//! * [`slip`]: slip detection from the measured torques and foot kinematics, which switches
//!   the scheduler (and the MPC) to the low-friction library (a departure);
//! * [`tracker`]: the 1 kHz law, (11) for stance legs, joint PD for swing
//!   legs, the Cartesian PD for landing legs;
//! * [`lateral`]: on a 3D robot, per-motor commands with lateral, roll and yaw laws on top of
//!   the sagittal ones (a departure: the paper is sagittal);
//! * [`gait_mpc`]: the MPC posed on the gait reference (what the MPC FMU runs);
//! * [`clock`]: the controllers' own sample clocks inside a co-simulation.
//!
//! Units are SI; world frame x forward, z up, pitch about +y (positive nose
//! down), as in [`a1_model`] and the plant. Forces are ground reactions on
//! the robot, per sagittal foot (left + right).
//!
//! # The two FMUs and what passes between them
//!
//! `A1JumpTracker` (1 kHz, `fmu-tracker/`) owns the jump: the scheduler
//! ([`schedule`]) chains the start, periodic and stop gaits over the stone map,
//! measures `D_step` at every touchdown from where the front foot actually is
//! to the next stone's target, and re-times the reference to the actual rear
//! touchdown; the law ([`tracker`]) turns the reference into torques.
//! `A1JumpMPC` (30 Hz, `fmu-mpc/`) runs [`gait_mpc`]. Both carry the gait
//! library (`gaits/library`, the FMUs' `resources/`) and refuse one made for
//! other robot parameters.
//!
//! The tracker tells the MPC *which* reference is being played rather than
//! streaming it: `gait_kind`, `jump_distance`, `gait_time`, `gait_origin_x/z`,
//! `gait_hold`, `gait_seq`, and `gait_low_friction`, which of the two libraries it comes
//! from (the main one, or `low_friction/`, planned for μ = 0.5, that the tracker's slip
//! detector [`slip`] switches to). Eight scalars instead of a horizon of
//! `N × (states, forces, contacts, levers)`, no coupling to the horizon length
//! or stage timing of a particular MPC, and a contract any replacement (another
//! solver, language or computer) can implement from documented files: read the
//! library JSON, interpolate (3a)–(3b), sample as [`reference`](mod@reference) does. The MPC
//! returns `f*_MPC` and the `f_d` it used, so the tracker applies exactly the
//! correction `f*_MPC − f_d` the MPC chose for its stage (10), whatever the
//! MPC's own stage sampling.
//!
//! # Design decisions
//!
//! Each is described with its measured effect in `docs/controller.md`; the measurements
//! themselves are logged in `docs/experiments/`.
//!
//! * **Joint PD in the motors** — the tracker sends the PD (12) as per-motor setpoints and
//!   gains ([`tracker::JointPdCommand`]) and the motors close it at their own rate, as the
//!   A1's do, so an actuation latency delays only setpoints and feed-forward; closed here,
//!   across 1 ms of latency, it destabilizes the swing legs and the stance contact.
//! * **State reference** — the gait's states come from the full 7-DoF model
//!   (legs are 40 % of the mass), so the SRB model of (5) fed `F_d` drifts off
//!   `X_d`. Two references are implemented ([`gait_mpc::StateReference`]):
//!   the paper's `X_d`, and the SRB rollout of the gait's forces from the
//!   gait's state now (zero deviation, zero correction). `X_d` is the default:
//!   with the current library (central-difference gaits, `gaits` format 2),
//!   whose SRB mismatch is small, it lands more of the closed-loop runs of
//!   `examples/course.rs --sweep` than the rollout.
//! * **Anchoring** — each gait is placed at the measured foothold (x and z), so
//!   an unknown stone height is learned at touchdown; each jump is aimed from
//!   there at the next target, so landing errors do not accumulate.
//! * **Touchdown handling** — the paper re-solves the MPC "started with double
//!   contact" when all legs have landed. The tracker re-times the reference to
//!   the actual rear touchdown (early: jump to double contact; late: hold, at
//!   most 30 ms) and increments `gait_seq`; the MPC sees the contact change and
//!   the re-timed reference at its next tick. The MPC FMU can also re-solve
//!   at once on a new `gait_seq` when the master steps it faster than its
//!   period (`resolve_on_event`). It is off by default: with the MPC stepped
//!   every 1 ms the extra solve does not help Case I
//!   (`course -- 1 --ms-grid --resolve`).
//! * **Landing legs** — Cartesian PD to the target along x on the gait's own
//!   foot trajectory shifted onto the target; along z the reference posture on
//!   the measured trunk (a world-z target would retract the leg above a lower
//!   stone).
//! * **Sample clocks** — both controllers run on their own clocks ([`clock`]),
//!   so they behave the same under a multi-rate master and under a single-rate
//!   one (FMPy).
//!
//! ```
//! use fmu_controller::{ForceLimits, Mpc, MpcSettings, Stage, StageWeights, SrbParams, SrbState};
//! use nalgebra::Vector2;
//! # fn main() -> Result<(), fmu_controller::MpcError> {
//! let srb = SrbParams::new(12.453, 0.25)?;
//! let mut mpc = Mpc::new(srb, MpcSettings::default())?;
//! let g = 9.81;
//! let x0 = SrbState::from([0.0, 0.3, 0.0, 0.0, 0.0, 0.0, g]);
//! let half = 0.5 * srb.mass_kg * g; // each foot carries half the weight
//! let stage = Stage {
//!     duration_s: 1.0 / 30.0,
//!     contact: [true, true],
//!     foot_from_com_m: [Vector2::new(0.18, -0.3), Vector2::new(-0.18, -0.3)],
//!     limits: ForceLimits::paper(0.0, 400.0),
//!     state_ref: x0,
//!     force_ref_n: [0.0, half, 0.0, half].into(),
//!     weights: StageWeights::bryson(0.01, 0.05, 0.1, 0.5, 10.0),
//! };
//! let out = mpc.solve(&x0, &[stage; 10])?;
//! assert!(!out.fallback);
//! // Standing still on the reference: the MPC asks for the reference forces.
//! assert!((out.force_n - out.reference_force_n).amax() < 1e-3);
//! # Ok(())
//! # }
//! ```

#![deny(missing_docs)]

pub mod clock;
pub mod error;
pub mod feedforward;
pub mod gait_mpc;
pub mod horizon;
pub mod impedance;
pub mod lateral;
pub mod pd;
pub mod qp;
pub mod reference;
pub mod resources;
pub mod schedule;
pub mod slip;
pub mod solve;
pub mod srb;
pub mod stones;
pub mod tracker;

pub use error::MpcError;
pub use horizon::{
    FootMeasurement, ForceLimits, HorizonPlan, HorizonSource, ReferenceSample, Stage, StageWeights,
    PAPER_FRICTION_COEFFICIENT,
};
pub use qp::CondensedQp;
pub use solve::{Mpc, MpcOutput, MpcSettings, QpStatus};
pub use srb::{srb_state, DiscreteStep, LegForces, SrbParams, SrbState};
