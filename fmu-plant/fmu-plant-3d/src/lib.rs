//! # fmu-plant-3d — the A1 in 3D on MuJoCo
//!
//! The plant of the stepping-stone jumping study in three dimensions: MuJoCo Menagerie's
//! Unitree A1 (`resources/a1.xml`, shipped verbatim) on MuJoCo 3.17.0, with 12 torque motors
//! whose joint PD is closed at every MuJoCo step, on stepping stones (boxes) over a floor.
//! It is two things:
//! - the FMU `A1Plant3D` ([`fmu`], interface `modelDescription/A1Plant3D.xml`): a drop-in for
//!   the planar `A1Plant` (every A1Plant input and output with the same name, type, unit and
//!   meaning as a sagittal projection) plus 3D outputs and per-motor commands;
//! - a Rust library for the robot emulator: [`Plant3d`] steps the physics with twelve
//!   [`MotorCommand`]s and reports [`Truth3d`]; [`menagerie_a1_xml`] is the shipped model.
//!
//! Modules: [`config`] (what defines a plant, defaults and why), [`scene`] (the MjSpec edits
//! and the course), [`plant`] (stepping, contacts, state save/restore), [`truth`] (signals
//! and their sagittal view), [`noise`] (the FMU's sensor noise), [`fmu`]; `guard` keeps
//! MuJoCo's fatal errors from ending the process.
//!
//! Joint damping defaults to 0.1 N m s/rad, not Menagerie's 2 (1 on abduction): that lumped
//! value would cost 40 N m at the 20 rad/s of a jump, more than the 33.5 N m motor has
//! ([`config::DEFAULT_JOINT_DAMPING_N_M_S_PER_RAD`]).
//!
//! Binaries of this crate find libmujoco through RUNPATH: the FMU beside itself (the archive
//! carries the library), tests and benches in `target/mujoco/lib` (see build.rs). A crate that
//! links this one needs the same for its own test binaries.
//!
//! ```no_run
//! use fmu_plant_3d::{menagerie_a1_xml, MotorCommand, Plant3d, Plant3dConfig};
//! let mut plant = Plant3d::new(Plant3dConfig::default(), menagerie_a1_xml())?;
//! let hold = [0.0, 0.9, -1.8].map(|q| MotorCommand::hold(q, 60.0, 2.0));
//! let cmd: [MotorCommand; 12] = core::array::from_fn(|m| hold[m % 3]);
//! plant.step(1e-3, &cmd)?;
//! assert!(plant.truth().feet.iter().all(|f| f.contact));
//! # Ok::<(), fmu_plant_3d::Plant3dError>(())
//! ```

#![deny(missing_docs)]

pub mod config;
mod error;
pub mod fmu;
mod guard;
pub mod noise;
pub mod plant;
pub mod scene;
pub mod truth;

pub use a1_model::motors::{self, MotorCommand, PlanarCommand, MOTORS};
pub use a1_model::terrain::Stone;
pub use config::{InitialPose3d, Integrator, Payload3d, Plant3dConfig, MAX_STONES};
pub use error::Plant3dError;
pub use noise::SensorNoise;
pub use plant::{Bookkeeping, Plant3d, Plant3dState, STATE_INTEGRATION};
pub use truth::{FootTruth, Sagittal, Truth3d};

/// The text of MuJoCo Menagerie's `unitree_a1/a1.xml` as this crate ships it
/// (`resources/a1.xml`; BSD-3-Clause, Unitree Robotics, see `resources/SOURCE.md`), so that
/// library users need no resource directory. The FMU reads the same file from its resources.
pub fn menagerie_a1_xml() -> &'static str {
    include_str!("../resources/a1.xml")
}

/// The version of the MuJoCo library linked at run time (`3.17.0` for the shipped one).
pub fn mujoco_version() -> &'static str {
    mujoco_rs::mujoco_version()
}
