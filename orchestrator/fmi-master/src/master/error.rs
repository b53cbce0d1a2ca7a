//! Why a run stopped.

use crate::import::{CallError, ImportError};
use crate::origin::Origin;
use crate::time::TimeError;

/// A cycle of direct feedthrough through connections.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "algebraic loop{}: {} -> {}; break it with `delay = true` (or a latency) on one of \
     these connections: {}",
    if *init { " during initialization" } else { "" },
    variables.join(" -> "),
    variables.first().map(String::as_str).unwrap_or(""),
    connections.join(", ")
)]
pub struct LoopError {
    pub init: bool,
    /// The variables around the loop in data-flow order, `A.y`, `B.u`, `B.z`, `A.u`.
    pub variables: Vec<String>,
    /// The connections on it, `A.y -> B.u`, ...
    pub connections: Vec<String>,
}

/// Why a run stopped.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// An FMI call failed; the error names the instance, the function and the status, with
    /// what the FMU logged.
    #[error("{}: {source}", when(*time))]
    Call {
        /// Simulated time (s); `None` during initialization.
        time: Option<f64>,
        /// The call's error.
        #[source]
        source: CallError,
    },
    /// A NaN reached a connection.
    #[error("{}: {message}", when(*time))]
    NotANumber {
        /// Simulated time (s); `None` during initialization.
        time: Option<f64>,
        /// The connection and the components.
        message: String,
    },
    /// An FMU could not be instantiated.
    #[error("{0}")]
    Import(#[from] ImportError),
    /// A parameter value was refused.
    #[error("{origin}: {message}")]
    Parameter {
        /// Where the value was set.
        origin: Origin,
        /// Why it was refused.
        message: String,
    },
    /// The periods, latencies or stop time have no exact common time base.
    #[error("{0}")]
    Time(#[from] TimeError),
    /// An algebraic loop.
    #[error(transparent)]
    Loop(#[from] LoopError),
    /// The master was built from inconsistent parts (e.g. an FMU missing for a component).
    #[error("{0}")]
    Setup(String),
    /// SIGINT, SIGTERM or SIGHUP arrived; the run stopped after the tick at `time`.
    #[error("interrupted by {} at t = {time:?} s", crate::interrupt::name(*signal))]
    Interrupted {
        /// The signal's number.
        signal: i32,
        /// The last tick completed (s).
        time: f64,
    },
    /// An observer's output could not be written.
    #[error("cannot write {}: {error}", path.display())]
    Output {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        error: std::io::Error,
    },
}

fn when(time: Option<f64>) -> String {
    match time {
        Some(t) => format!("at t = {t:?} s"),
        None => "during initialization".to_string(),
    }
}

impl RunError {
    /// The component at fault, when one is.
    pub fn component(&self) -> Option<&str> {
        match self {
            RunError::Call { source, .. } => Some(source.instance()),
            _ => None,
        }
    }

    /// The simulated time of the error, when it has one.
    pub fn time(&self) -> Option<f64> {
        match self {
            RunError::Call { time, .. } => *time,
            RunError::NotANumber { time, .. } => *time,
            RunError::Interrupted { time, .. } => Some(*time),
            _ => None,
        }
    }
}
