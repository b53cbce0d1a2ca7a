//! # a1-model
//!
//! The one Unitree A1 model shared by the plant, the trajectory optimiser and
//! the controller of the "Continuous Jumping for Legged Robots on Stepping
//! Stones via Trajectory Optimization and MPC" reference implementation: the
//! paper's 5-link sagittal model (Sec. III.A, eq. (1)).
//!
//! * [`params`]: the parameter set ([`A1Params`]), payload and drivetrain
//!   extras of the plant ([`PlantParams`]), validation and fingerprint;
//!   [`menagerie`] holds the raw MuJoCo Menagerie numbers they come from;
//! * [`model`]: the planar kinematic tree, coordinate indices [`idx`];
//! * [`planar`]: planar spatial algebra (`[ω_y, v_x, v_z]`);
//! * [`kinematics`]: poses, foot/knee/hip positions, Jacobians, `J̇ q̇`;
//! * [`dynamics`]: CRBA `M(q)`, RNEA `h(q, q̇)`, forward and
//!   contact-constrained dynamics;
//! * [`centroidal`]: CoM, momentum, energy;
//! * [`linalg`]: fixed-size Cholesky for `M(q)`;
//! * [`actuation`]: per-motor ↔ sagittal torques;
//! * [`motors`]: the twelve motors (SDK order), their command and the planar ↔ 12-motor
//!   mapping the bridge and the 3D plant share;
//! * [`terrain`]: the stepping-stone type shared by the course, the plant's
//!   terrain and the controller's map, and the paper's course geometry.
//!
//! Units are SI throughout; angles in rad about +y (MuJoCo A1 convention: a
//! positive angle tips a frame's x-axis down, so positive pitch is nose down
//! and a positive hip angle swings the leg backward).
//!
//! ```
//! use a1_model::{PlanarModel, QVec, Centroidal};
//! let model = PlanarModel::nominal();
//! let q = QVec::from([0.0, 0.3, 0.0, 0.9, -1.8, 0.9, -1.8]);
//! let qdd = model.forward_dynamics(&q, &QVec::zeros(), &QVec::zeros()).unwrap();
//! assert!((qdd[1] + 9.81).abs() < 1e-12); // free fall
//! let c = Centroidal::at(&model, &q, &QVec::zeros());
//! assert!((c.mass_kg - 12.453).abs() < 1e-12);
//! ```

#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod actuation;
pub mod centroidal;
pub mod dynamics;
pub mod hash;
pub mod kinematics;
pub mod linalg;
pub mod menagerie;
pub mod model;
pub mod motors;
pub mod noise;
pub mod params;
pub mod planar;
pub mod terrain;

pub use centroidal::Centroidal;
pub use dynamics::{ConstrainedSolution, DynamicsError, Stance};
pub use kinematics::{FootState, PointJacobian, Poses, Twists};
pub use model::{body, idx, JointVec, Leg, PlanarModel, QMat, QVec, NJ, NQ};
pub use params::{A1Params, Drivetrain, LinkInertia, ParamError, Payload, PlantParams};
