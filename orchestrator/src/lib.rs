//! `orchestrator`: the workspace's co-simulation command line, which wires the generic
//! master (`fmi-master`) and the A1 jumping task (`a1-jump`) together.
//!
//! The master runs any FMI 2.0 / SSP system; the one thing this crate adds is the list of
//! tasks whose scenario tables the CLI understands, [`TASKS`]. A scenario with a `[course]`
//! is judged as a jump; any other system runs with no evaluation. Tests and tools that want
//! to load scenarios exactly as the CLI does pass [`TASKS`] to [`fmi_master::load`].
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use fmi_master::Task;

/// The tasks the CLI registers with the master.
pub const TASKS: &[Task] = &[a1_jump::TASK];
