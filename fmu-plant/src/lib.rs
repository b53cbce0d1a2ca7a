//! # fmu-plant — physics core of the simulated A1
//!
//! The plant of the stepping-stone jumping study (Nguyen, Bao, Nguyen):
//! the sagittal 5-link A1 of [`a1_model`] (paper eq. (1)) on a row of stepping
//! stones, with motors, joint stops and terrain contact, advanced with a fixed
//! internal step, and the `A1Plant` FMU around it ([`fmu`]: the value
//! references of `modelDescription/A1Plant.xml` mapped onto [`Plant`], its
//! [`MotorCommand`] inputs and [`PlantOutputs`]; `fmi2::export_fmu!` gives the
//! C ABI). The physics is plain data and functions that know nothing of FMI.
//!
//! ## Modules
//! * [`terrain`]: validated stepping stones over a floor at z = −1 m;
//! * [`collide`]: sphere/box vs. stone geometry (top faces, rounded edges,
//!   side faces, floor);
//! * [`contact`]: the contact force law;
//! * [`joints`]: motor saturation, joint stops, drivetrain losses;
//! * [`plant`]: configuration, state, integrator ([`Plant::do_step`]), the
//!   motor command with its driver-side joint PD ([`MotorCommand`]);
//! * [`noise`]: seeded sensor noise on the outputs ([`SensorNoise`]);
//! * [`outputs`]: the signals the FMU publishes ([`PlantOutputs`]);
//! * [`fmu`]: the FMI 2.0 co-simulation FMU `A1Plant`.
//!
//! ## Contact model and why
//! Compliant **Hunt–Crossley** normal force `f_n = max(0, k δ^1.5 (1 + d δ̇))`
//! with **stick–slip Coulomb friction** through a tangential anchor spring
//! and damper (on slip the spring's elongation is clipped onto the cone, the
//! elasto-plastic form, which makes the law converge in the step:
//! `tests/convergence.rs`), see [`contact`]. Reasons:
//! * the paper's simulator (Matlab Simscape Multibody) also uses a penalty
//!   (spring–damper) contact with stick–slip friction, so landing transients
//!   are comparable;
//! * the force is a smooth, explicit function of the state: no iterative
//!   solver, a fixed and tiny cost per internal step, and exact determinism;
//! * Hunt–Crossley damping scales with `δⁿ`, so there is no force jump at
//!   touch-down and no sticky pull at lift-off, and it dissipates energy on
//!   impact (never creates it: both the normal law and the friction anchor are
//!   passive);
//! * the anchor spring really sticks — a standing robot does not creep, which
//!   a viscous friction stand-in would not give.
//!
//! The price is stiffness: with `k = 3·10⁷ N/m^1.5` the foot mode is fast, so
//! the internal step is 0.1 ms (semi-implicit Euler). A time-stepping
//! complementarity/convex solve (MuJoCo, Drake) would allow larger steps but
//! needs an iterative solver whose convergence and determinism are harder to
//! guarantee in 20 µs per millisecond.
//!
//! Contact points: both feet (r = 0.02 m spheres), both knees (0.015 m), both
//! hips (0.04 m, the hip motor disc), and the four trunk-box corners (box
//! 0.361 × 0.114 m, paper Table I); stone top corners inside the trunk box
//! also push the trunk out. Every contact except the feet's is reported as a
//! `collision`; all of them receive forces (a robot hitting a stone with its
//! knee is physically stopped). Leg segments between those points are not
//! collision-checked.
//!
//! ```
//! use fmu_plant::{Plant, PlantConfig};
//! let mut plant = Plant::new(PlantConfig::default()).unwrap();
//! plant.do_step(1e-3, &[0.0; 4]).unwrap();
//! let out = plant.outputs();
//! assert!(out.foot_contact[0] && out.foot_contact[1]);
//! assert!(plant.do_step(1e-3, &[f64::NAN, 0.0, 0.0, 0.0]).is_err());
//! ```

#![deny(missing_docs)]

mod check;
pub mod collide;
pub mod contact;
pub mod fmu;
pub mod joints;
pub mod noise;
pub mod outputs;
pub mod plant;
pub mod terrain;

pub use contact::ContactParams;
pub use joints::{JointLimitParams, MotorParams, SpeedTorqueLimit};
pub use noise::SensorNoise;
pub use outputs::{Imu, PlantOutputs};
pub use plant::{
    initial_configuration, EnergyBreakdown, InitialPose, MotorCommand, Plant, PlantConfig,
    PlantError, PlantState, SubstepReport, DEFAULT_INTERNAL_STEP_S, IMU_WINDOW_CAPACITY,
    IMU_WINDOW_S, N_POINTS,
};
pub use terrain::{Stone, Terrain, TerrainError, MAX_STONES};
