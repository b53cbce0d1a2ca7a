//! An error in an SSP file, with the file, line, element and attribute.

use std::fmt;
use std::path::{Path, PathBuf};

/// An error in an SSP file.
#[derive(Debug, thiserror::Error)]
pub struct SspError {
    /// The file (for a .ssp, the archive and the entry).
    pub file: PathBuf,
    /// The line (1-based), when known.
    pub line: Option<usize>,
    /// The element as written, e.g. `ssd:Connection`.
    pub element: Option<String>,
    /// The attribute at fault.
    pub attribute: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl SspError {
    pub(crate) fn at(
        file: &Path,
        line: Option<usize>,
        element: Option<&str>,
        attribute: Option<&str>,
        message: &str,
    ) -> SspError {
        SspError {
            file: file.to_path_buf(),
            line,
            element: element.map(str::to_string),
            attribute: attribute.map(str::to_string),
            message: message.to_string(),
        }
    }

    pub(crate) fn file(file: &Path, message: impl Into<String>) -> SspError {
        SspError {
            file: file.to_path_buf(),
            line: None,
            element: None,
            attribute: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for SspError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        f.write_str(": ")?;
        if let Some(e) = &self.element {
            write!(f, "<{e}>: ")?;
        }
        if let Some(a) = &self.attribute {
            write!(f, "attribute '{a}': ")?;
        }
        f.write_str(&self.message)
    }
}
