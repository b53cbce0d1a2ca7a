//! `a1-jump`: the Unitree A1 continuous-jumping task, as an extension of the generic
//! `fmi-master`.
//!
//! It owns the scenario tables `[course]` (stepping stones), `[payload]` and `[evaluate]`
//! ([`sections`]); turns a course into the plant's terrain parameters and the controller's
//! stone map, and a payload into the plant's payload parameters ([`course`]); and judges a
//! run from the plant's and the MPC's signals, asked for by name ([`evaluate`], fed through
//! [`observer`]). It knows the A1 FMUs only through those parameter and signal names; the
//! master knows nothing of stones. Register it with the master as [`TASK`].
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod course;
pub mod evaluate;
pub mod observer;
pub mod report;
pub mod sections;
pub mod sweep;

use fmi_master::{Report, ScenarioError, ScenarioSource, Task, TaskSetup};

pub use course::{Block, Course, Stone};
pub use evaluate::Summary;
pub use sections::{CourseSpec, JumpSections, Payload, Roles};

/// The jumping task, for [`fmi_master::load`].
pub const TASK: Task = Task {
    name: "jumping",
    sections: &["course", "payload", "evaluate"],
    load,
};

fn load(source: &ScenarioSource<'_>) -> Result<TaskSetup, ScenarioError> {
    Ok(sections::read(source)?.setup())
}

/// The jump evaluation in a run's report, if the report is one.
pub fn summary(report: &Report) -> Option<&Summary> {
    report.detail.downcast_ref::<Summary>()
}
