//! Where a setting came from (a file and line, or the command line), so that any error
//! about it can send the user to the place to fix.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where a setting came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A line of a file, with the element or field there (e.g. `<ssv:Parameter name="k">` or
    /// `parameters.Plant.k`).
    File {
        /// The file.
        file: PathBuf,
        /// Its line (1-based), when known.
        line: Option<usize>,
        /// The element or field there.
        what: String,
    },
    /// A command-line option, e.g. `--set Plant.k=2`.
    CommandLine(String),
    /// Set by the master itself from something else (e.g. the course of a scenario).
    Derived(String),
}

impl Origin {
    /// A place in a file.
    pub fn file(file: &Path, line: Option<usize>, what: impl Into<String>) -> Origin {
        Origin::File {
            file: file.to_path_buf(),
            line,
            what: what.into(),
        }
    }
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::File { file, line, what } => {
                write!(f, "{}", file.display())?;
                if let Some(line) = line {
                    write!(f, ":{line}")?;
                }
                if !what.is_empty() {
                    write!(f, " ({what})")?;
                }
                Ok(())
            }
            Origin::CommandLine(arg) => write!(f, "command line ({arg})"),
            Origin::Derived(from) => write!(f, "{from}"),
        }
    }
}

/// 1-based line of a byte offset in `text`.
pub fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}
