//! What can go wrong importing an FMU ([`ImportError`]) and calling one ([`CallError`]).
//!
//! Both render as one self-contained line that names the FMU (or the instance) first, in the
//! style of ripgrep's errors, so a log line or a CLI message needs nothing else to be acted on.
//! The details stay available as public fields for callers that match on them.

use std::fmt;
use std::io;
use std::path::{Path, PathBuf};

use model_description::ParseError;

use super::logger::LogRecord;
use super::status::Status;

/// Opening, loading or instantiating an FMU failed.
#[derive(Debug, thiserror::Error)]
#[error("{}: {kind}", fmu.display())]
pub struct ImportError {
    fmu: PathBuf,
    // Boxed: the kinds carry parser errors and log records, and this travels in every
    // `Result` of the import path.
    kind: Box<ImportErrorKind>,
}

impl ImportError {
    pub(crate) fn new(fmu: &Path, kind: ImportErrorKind) -> ImportError {
        ImportError {
            fmu: fmu.to_path_buf(),
            kind: Box::new(kind),
        }
    }

    /// The `.fmu` file at fault.
    pub fn fmu(&self) -> &Path {
        &self.fmu
    }

    pub fn kind(&self) -> &ImportErrorKind {
        &self.kind
    }

    pub fn into_kind(self) -> ImportErrorKind {
        *self.kind
    }
}

/// Why an entry name of the archive cannot be extracted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnsafePath {
    Empty,
    NotUtf8,
    Nul,
    Absolute,
    DrivePrefix,
    ParentDir,
}

impl fmt::Display for UnsafePath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            UnsafePath::Empty => "the name is empty",
            UnsafePath::NotUtf8 => "the name is not valid UTF-8",
            UnsafePath::Nul => "the name contains a NUL byte",
            UnsafePath::Absolute => "the name is an absolute path",
            UnsafePath::DrivePrefix => "the name starts with a drive prefix",
            UnsafePath::ParentDir => "the name has a '..' component that could leave the folder",
        })
    }
}

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ImportErrorKind {
    #[error("cannot read the file: {0}")]
    Read(io::Error),
    #[error("not a valid zip archive: {0}")]
    Zip(zip::result::ZipError),
    #[error("cannot read entry {entry:?}: {error}")]
    Entry {
        entry: String,
        error: zip::result::ZipError,
    },
    #[error("cannot decompress entry {entry:?}: {error}")]
    Decompress { entry: String, error: io::Error },
    #[error("unsafe entry {entry:?} rejected: {reason}")]
    UnsafeEntry { entry: String, reason: UnsafePath },
    #[error("entry {entry:?} is a symbolic link; links are not extracted from an FMU")]
    Symlink { entry: String },
    #[error("entry {entry:?} is not a regular file or folder (unix mode {mode:o})")]
    SpecialFile { entry: String, mode: u32 },
    #[error("entry {entry:?} appears more than once")]
    DuplicateEntry { entry: String },
    #[error("the archive has {count} entries, more than the limit of {limit}")]
    TooManyEntries { count: usize, limit: usize },
    #[error(
        "the entries declare {declared} bytes uncompressed, more than the limit of {limit} \
         bytes (a zip bomb?)"
    )]
    DeclaredTooLarge { declared: u64, limit: u64 },
    #[error(
        "uncompressed contents passed the limit of {limit} bytes while extracting entry \
         {entry:?}, which declared {declared} bytes (a zip bomb?)"
    )]
    TooLarge {
        entry: String,
        declared: u64,
        limit: u64,
    },
    #[error(
        "entry {entry:?} expands more than {limit}:1 ({compressed} compressed bytes had already \
         produced {expanded}; a zip bomb?)"
    )]
    CompressionRatio {
        entry: String,
        compressed: u64,
        expanded: u64,
        limit: u64,
    },
    #[error("cannot create a temporary folder in {}: {error}", dir.display())]
    TempDir { dir: PathBuf, error: io::Error },
    #[error("cannot extract entry {entry:?} to {}: {error}", path.display())]
    Extract {
        entry: String,
        path: PathBuf,
        error: io::Error,
    },
    #[error("the archive has no modelDescription.xml at its root")]
    MissingModelDescription,
    #[error("cannot read the extracted modelDescription.xml: {0}")]
    ReadModelDescription(io::Error),
    #[error("modelDescription.xml is not UTF-8 (invalid byte at offset {offset})")]
    ModelDescriptionEncoding { offset: usize },
    #[error("modelDescription.xml: {0}")]
    ModelDescription(ParseError),
    #[error(
        "not a co-simulation FMU: modelDescription.xml has no <CoSimulation> element{}",
        model_exchange
            .as_ref()
            .map(|id| format!(" (it is ModelExchange-only, modelIdentifier {id:?})"))
            .unwrap_or_default()
    )]
    NotCoSimulation { model_exchange: Option<String> },
    #[error(
        "modelDescription.xml: <CoSimulation> attribute 'modelIdentifier': {0:?} is not a C \
         identifier, so it cannot name a binary"
    )]
    ModelIdentifier(String),
    #[error(
        "modelDescription.xml: <fmiModelDescription> attribute 'guid': contains a NUL \
         character, which cannot be passed to fmi2Instantiate"
    )]
    GuidNul,
    #[error(
        "no binary for this platform: {expected} is missing ({})",
        platforms_note(available)
    )]
    MissingBinary {
        expected: String,
        available: Vec<String>,
    },
    #[error("cannot load {}: {error}", library.display())]
    LoadLibrary {
        library: PathBuf,
        error: libloading::Error,
    },
    #[error("{library} does not export {}", missing.join(", "))]
    MissingSymbols {
        library: String,
        missing: Vec<&'static str>,
    },
    #[error("{function} returned {found:?} where FMI 2.0 requires {expected:?}")]
    Abi {
        function: &'static str,
        found: String,
        expected: &'static str,
    },
    #[error("cannot express the resources folder {} as a file URI", .0.display())]
    ResourceLocation(PathBuf),
    #[error(
        "cannot create instance {instance:?}: an earlier call into this FMU returned \
         fmi2Fatal, after which FMI 2.0 allows no further calls"
    )]
    AfterFatal { instance: String },
    #[error("instance name {0:?} contains a NUL character")]
    InstanceName(String),
    #[error(
        "cannot create instance {instance:?}: the FMU sets canBeInstantiatedOnlyOncePerProcess \
         and another instance is alive"
    )]
    AlreadyInstantiated { instance: String },
    #[error(
        "fmi2Instantiate returned NULL for instance {instance:?} (GUID {guid} from \
         modelDescription.xml; a GUID mismatch between the XML and the binary is the usual \
         cause){}",
        messages_note(messages)
    )]
    Instantiate {
        instance: String,
        guid: String,
        messages: Vec<LogRecord>,
    },
}

fn platforms_note(available: &[String]) -> String {
    if available.is_empty() {
        "the FMU has no binaries at all; source-only FMUs are not supported".to_string()
    } else {
        format!("the FMU has binaries for: {}", available.join(", "))
    }
}

/// `; the FMU logged: ...` for an error line, or nothing when it logged nothing.
pub(crate) fn messages_note(messages: &[LogRecord]) -> String {
    if messages.is_empty() {
        return "; the FMU logged nothing".to_string();
    }
    let mut note = String::from("; the FMU logged: ");
    for (i, m) in messages.iter().enumerate() {
        if i > 0 {
            note.push_str(" | ");
        }
        note.push_str(&m.to_string());
    }
    note
}

/// An FMI function of an instance failed, or was not called because it could not succeed.
#[derive(Debug, thiserror::Error)]
#[error("instance {instance:?}: {function}: {kind}")]
pub struct CallError {
    instance: String,
    function: &'static str,
    kind: CallErrorKind,
}

impl CallError {
    pub(crate) fn new(instance: &str, function: &'static str, kind: CallErrorKind) -> CallError {
        CallError {
            instance: instance.to_string(),
            function,
            kind,
        }
    }

    pub fn instance(&self) -> &str {
        &self.instance
    }

    /// The FMI function, e.g. `fmi2DoStep`.
    pub fn function(&self) -> &'static str {
        self.function
    }

    pub fn kind(&self) -> &CallErrorKind {
        &self.kind
    }

    /// The status the FMU returned, when it returned one.
    pub fn status(&self) -> Option<Status> {
        match &self.kind {
            CallErrorKind::Status { status, .. } => Some(*status),
            _ => None,
        }
    }

    /// What the FMU logged during the failed call (empty when the call was never made).
    pub fn messages(&self) -> &[LogRecord] {
        match &self.kind {
            CallErrorKind::Status { messages, .. }
            | CallErrorKind::InvalidStatus { messages, .. } => messages,
            _ => &[],
        }
    }
}

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CallErrorKind {
    #[error("returned {status}{}", messages_note(messages))]
    Status {
        status: Status,
        messages: Vec<LogRecord>,
    },
    #[error(
        "returned {raw}, which is not an fmi2Status{}",
        messages_note(messages)
    )]
    InvalidStatus { raw: i32, messages: Vec<LogRecord> },
    #[error("not called: {0}")]
    InvalidArgument(String),
    #[error(
        "not called: an earlier call into this FMU returned fmi2Fatal, after which FMI 2.0 \
         allows no further calls to any of its instances"
    )]
    AfterFatal,
    #[error("not called: modelDescription.xml declares {capability}=\"false\"")]
    Unsupported { capability: &'static str },
    #[error("returned {what}")]
    BadOutput { what: String },
}
