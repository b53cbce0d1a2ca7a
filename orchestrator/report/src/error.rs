//! What can go wrong reading a run: each error names the file, and where it can the line
//! and column.

use std::path::{Path, PathBuf};

/// An error of the report: a file that cannot be read, or that holds what it should not.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file cannot be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// A file's content is malformed.
    #[error("{}:{line}:{column}: {what}", path.display())]
    Data {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong.
        what: String,
    },
    /// A run folder without what a report needs.
    #[error("{}: {what}", path.display())]
    Missing {
        /// The file or folder.
        path: PathBuf,
        /// What is missing.
        what: String,
    },
}

impl ReportError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> ReportError {
        ReportError::Io {
            path: path.to_path_buf(),
            source,
        }
    }

    /// A JSON syntax or shape error in `path`.
    pub fn json(path: &Path, e: &serde_json::Error) -> ReportError {
        ReportError::Data {
            path: path.to_path_buf(),
            line: e.line(),
            column: e.column(),
            what: e.to_string(),
        }
    }
}
