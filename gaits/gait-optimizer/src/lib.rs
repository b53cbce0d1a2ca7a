//! The trajectory optimizer of Nguyen, Bao, Nguyen (Section III): periodic, start and stop
//! jumps optimized offline on the full-body dynamics (problem (2)) and written as the versioned
//! data files of the `gaits` crate (`gaits/library/`). The FMUs depend only on `gaits` (format,
//! loading, interpolation (3a)–(3b), sampling); this crate depends on it and adds everything
//! that makes or checks the files: the SQP, the transcription, the `gaitgen` binary, replay.
//!
//! # Formulation (problem (2))
//!
//! * **Model**: `a1-model`'s 7-DoF sagittal A1, `q = [x, z, pitch, fh, fk, rh, rk]`, written
//!   again generically over the scalar in [`model`] so that it can be differentiated, and tested
//!   identical to `a1-model` (`tests/model_matches_a1.rs`).
//! * **Grid**: knots every `dt = 10 ms`; the periodic gait has 63 steps (64 knots):
//!   front-leg contact 8 steps, double contact 15, rear-leg contact 10, flight 30 (fixed,
//!   shared by all distances so that interpolation keeps grid and schedule; see
//!   [`problem::Schedule`]).
//! * **Variables**: `q_k, q̇_k` at every knot, joint torques `τ_k` and the ground forces of the
//!   feet in contact over every step (≈ 1,240 variables for a periodic gait).
//! * **Dynamics (1), (2e)**: central differences (second order),
//!   `q_{k+1} = q_k + dt q̇_{k+1}` and
//!   `M(q_k)(q̇_{k+1} − q̇_k)/dt + h(q_k, (q̇_k + q̇_{k+1})/2) = S τ_k + Σ J_c(q_k)ᵀ f_k`, contacts
//!   held on positions at every stance knot ([`transcription`]).
//! * **Feet (2b)–(2d)**: the rolling contact point of each foot sphere at `[0, 0]` (front) and
//!   `[−d, 0]` (rear) while in contact, `z ≥ 0` otherwise; `d` = 0.366 m, the foot spacing of
//!   the standing pose (feet below the hips, [`problem::StandingPose`]).
//! * **Periodicity (2a)**, **pre-landing (2f)** (zero joint velocity on the last 10 knots),
//!   **limits (2g)–(2j)** as variable bounds, **friction (2k)** `|f_x| ≤ 0.6 f_z` as linear
//!   rows, **geometry (2l)**: knees, hips and the trunk box stay 2 cm above the stone tops
//!   (beyond their collision radii), knees and feet stay below the trunk box, and front-leg
//!   knee/foot stay ahead of rear-leg knee/foot in the trunk frame.
//! * **Cost**: `Σ_k w_q ‖q_J,k − q_J,ref‖² + w_τ ‖τ_k‖²`, `w_q = 200`, `w_τ = 1`
//!   (`w_τ = 0.005 w_q`), `q_J,ref` the standing pose, plus a small joint-acceleration
//!   regularization `Σ_k w_a dt ‖q̈_J,k‖²`, `w_a = 1e-2` (reported separately).
//!
//! Start and stop gaits use the same transcription with other boundary conditions
//! ([`problem::Boundary`]). The solver is [`sqp`]; [`generate`] runs a whole solve and
//! packages it as a [`gaits::gait::Gait`]. `cargo run --release -p gait-optimizer --bin
//! gaitgen -- all` regenerates every file; `... -- bench` (or `cargo bench -p
//! gait-optimizer`) prints iterations and times. [`replay`] plays stored gaits in a plant
//! (`cargo run --release -p gait-optimizer --example replay` for the `fmu-plant` physics).

#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod convexify;
pub mod generate;
pub mod model;
pub mod problem;
pub mod replay;
pub mod sparse;
pub mod sqp;
pub mod transcription;
