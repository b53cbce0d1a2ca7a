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

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// An FMI call failed; the error names the instance, the function and the status, with
    /// what the FMU logged.
    #[error("{}: {source}", when(*time))]
    Call {
        time: Option<f64>,
        #[source]
        source: CallError,
    },
    #[error("{}: {message}", when(*time))]
    NotANumber { time: Option<f64>, message: String },
    #[error("{0}")]
    Import(#[from] ImportError),
    #[error("{origin}: {message}")]
    Parameter { origin: Origin, message: String },
    #[error("{0}")]
    Time(#[from] TimeError),
    #[error(transparent)]
    Loop(#[from] LoopError),
    #[error("{0}")]
    Setup(String),
    #[error("cannot write {}: {error}", path.display())]
    Output {
        path: std::path::PathBuf,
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

    pub fn time(&self) -> Option<f64> {
        match self {
            RunError::Call { time, .. } => *time,
            RunError::NotANumber { time, .. } => *time,
            _ => None,
        }
    }
}
