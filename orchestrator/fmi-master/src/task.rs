//! The extension point: what a task (a kind of experiment run on some system) adds to the
//! master, as plain data and functions.
//!
//! The master knows FMUs only through FMI and SSP. A task adds two things a scenario file
//! may ask for:
//!
//! 1. **sections**: top-level tables of the scenario (say `[course]`) that the task owns.
//!    When a scenario has one of them, the master calls [`Task::load`] with the scenario's
//!    text; the task parses its tables and returns parameter [`Binding`]s, which the master
//!    applies after the SSP's own bindings and before the scenario's `[parameters]` (so a
//!    user can still override any of them), and optionally an evaluator;
//! 2. **an evaluator** ([`Evaluator`]): it names the signals it reads, by component and
//!    variable ([`SignalGroup`]); the master resolves them against the bound FMUs, feeds the
//!    values at each of that component's ticks, and at the end writes the evaluator's
//!    [`Report`] as `summary.json`.
//!
//! A scenario without any task's section runs with no evaluation and no note about one.
//! A task whose evaluator asks for a signal the system does not have gets a note in the
//! run's outcome (why there is no evaluation), never an error: the run itself is valid.

use std::any::Any;
use std::fmt;
use std::ops::Range;
use std::path::Path;
use std::sync::Arc;

use serde::de::DeserializeOwned;

use crate::origin::{line_of, Origin};
use crate::scenario::{field_at, ScenarioError};
use crate::system::ParameterSpec;

/// A parameter value a task derives from its sections: `target` gets `value`, and any error
/// about it names `origin` (the line of the section in the scenario).
pub type Binding = ParameterSpec;

/// Makes a fresh evaluator for one run (a scenario may be run many times).
pub type EvaluatorFactory = Arc<dyn Fn() -> Box<dyn Evaluator> + Send + Sync>;

/// The evaluator a scenario's task gives a run, with the task's name.
#[derive(Clone)]
pub struct TaskEvaluator {
    /// The task's name.
    pub task: &'static str,
    /// A fresh evaluator per run.
    pub make: EvaluatorFactory,
}

impl fmt::Debug for TaskEvaluator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "TaskEvaluator({})", self.task)
    }
}

/// A task the master can be extended with.
#[derive(Clone, Copy, Debug)]
pub struct Task {
    /// A short name, for messages.
    pub name: &'static str,
    /// The top-level scenario tables it owns; no two tasks may own the same one.
    pub sections: &'static [&'static str],
    /// Reads the task's sections from a scenario that has at least one of them.
    pub load: fn(&ScenarioSource<'_>) -> Result<TaskSetup, ScenarioError>,
}

/// What a task makes of its sections of one scenario.
#[derive(Clone, Default)]
pub struct TaskSetup {
    /// Parameter values, in the order they are applied.
    pub bindings: Vec<Binding>,
    /// The run's evaluator, if the task judges runs.
    pub evaluator: Option<EvaluatorFactory>,
}

impl fmt::Debug for TaskSetup {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TaskSetup")
            .field("bindings", &self.bindings)
            .field("evaluator", &self.evaluator.is_some())
            .finish()
    }
}

/// A scenario file as a task sees it: its path and text, and helpers that turn spans into
/// errors and origins naming the file, line and field.
pub struct ScenarioSource<'a> {
    /// The scenario file.
    pub file: &'a Path,
    /// Its text.
    pub text: &'a str,
}

impl ScenarioSource<'_> {
    /// Deserializes the whole file into `T`. `T` should ignore the tables it does not own
    /// (no `deny_unknown_fields` at its top level) and deny unknown fields inside its own.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, ScenarioError> {
        toml::from_str(self.text).map_err(|e| {
            let span = e.span();
            // A missing field's span is the table that lacks it (see `missing_table`).
            let (line, field) = match span {
                Some(s) if e.message().starts_with("missing field") => {
                    let (line, table) = crate::scenario::missing_table(self.text, s.start);
                    (Some(line), table)
                }
                Some(s) => (
                    Some(line_of(self.text, s.start)),
                    field_at(self.text, s.start),
                ),
                None => (None, None),
            };
            ScenarioError {
                file: self.file.to_path_buf(),
                line,
                field,
                message: e.message().to_string(),
            }
        })
    }

    /// The line of a byte offset (1-based).
    pub fn line(&self, span: &Range<usize>) -> usize {
        line_of(self.text, span.start)
    }

    /// An error at `span`, about `field` (dotted, e.g. `course.distances[2]`).
    pub fn error(
        &self,
        span: &Range<usize>,
        field: &str,
        message: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError {
            file: self.file.to_path_buf(),
            line: Some(self.line(span)),
            field: Some(field.to_string()),
            message: message.into(),
        }
    }

    /// Where a setting at `span` came from.
    pub fn origin(&self, span: &Range<usize>, field: &str) -> Origin {
        Origin::file(self.file, Some(self.line(span)), field)
    }
}

/// Signals an evaluator reads from one component, sampled at that component's ticks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SignalGroup {
    /// The component's name in the system.
    pub component: String,
    /// Its variables, in the order [`Evaluator::sample`] receives them.
    pub variables: Vec<String>,
    /// When the system has no such component, or the component lacks any of these
    /// variables, skip this group (instead of the evaluation): the evaluator then gets no
    /// samples of it, which is how it learns what kind of component it has.
    pub optional: bool,
}

/// Judges a run from the signals it asks for.
pub trait Evaluator: Send {
    /// The signals it reads. Asked once, before the run.
    fn signals(&self) -> Vec<SignalGroup>;

    /// The values of group `group` (an index into [`Evaluator::signals`]) at a tick of its
    /// component, at simulated time `time_s`. Booleans are 0 or 1, integers exact. Groups
    /// due at the same tick come in the order of [`Evaluator::signals`].
    fn sample(&mut self, group: usize, time_s: f64, values: &[f64]);

    /// The verdict, after the last tick: `simulated_s` of simulated time in `wall_time_s`.
    fn finish(self: Box<Self>, simulated_s: f64, wall_time_s: f64) -> Report;
}

/// An evaluator's verdict.
pub struct Report {
    /// Whether the run did what the task asks (the CLI exits with 1 otherwise).
    pub success: bool,
    /// The verdict in a few sentences, for the terminal.
    pub text: String,
    /// `summary.json`'s content.
    pub json: String,
    /// The task's own typed summary, for its callers (downcast it).
    pub detail: Box<dyn Any + Send>,
}

impl fmt::Debug for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Report")
            .field("success", &self.success)
            .field("text", &self.text)
            .finish_non_exhaustive()
    }
}
