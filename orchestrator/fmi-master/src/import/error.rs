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

    /// What went wrong.
    pub fn kind(&self) -> &ImportErrorKind {
        &self.kind
    }

    /// What went wrong, owned.
    pub fn into_kind(self) -> ImportErrorKind {
        *self.kind
    }
}

/// Why an entry name of the archive cannot be extracted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnsafePath {
    /// The name is empty.
    Empty,
    /// Not UTF-8.
    NotUtf8,
    /// It holds a NUL byte.
    Nul,
    /// An absolute path.
    Absolute,
    /// A Windows drive prefix.
    DrivePrefix,
    /// A `..` component.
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

/// What went wrong opening, loading or instantiating an FMU.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ImportErrorKind {
    /// The .fmu file cannot be read.
    #[error("cannot read the file: {0}")]
    Read(io::Error),
    /// It is not a zip archive.
    #[error("not a valid zip archive: {0}")]
    Zip(zip::result::ZipError),
    /// An entry cannot be read.
    #[error("cannot read entry {entry:?}: {error}")]
    Entry {
        /// The entry name.
        entry: String,
        /// The underlying error.
        error: zip::result::ZipError,
    },
    /// An entry cannot be decompressed.
    #[error("cannot decompress entry {entry:?}: {error}")]
    Decompress {
        /// The entry name.
        entry: String,
        /// The underlying error.
        error: io::Error,
    },
    /// An entry name would escape the extraction folder (zip slip).
    #[error("unsafe entry {entry:?} rejected: {reason}")]
    UnsafeEntry {
        /// The entry name.
        entry: String,
        /// Why.
        reason: UnsafePath,
    },
    /// An entry is a symbolic link.
    #[error("entry {entry:?} is a symbolic link; links are not extracted from an FMU")]
    Symlink {
        /// The entry name.
        entry: String,
    },
    /// An entry is a device, FIFO or other special file.
    #[error("entry {entry:?} is not a regular file or folder (unix mode {mode:o})")]
    SpecialFile {
        /// The entry name.
        entry: String,
        /// Its unix mode.
        mode: u32,
    },
    /// Two entries have the same name.
    #[error("entry {entry:?} appears more than once")]
    DuplicateEntry {
        /// The entry name.
        entry: String,
    },
    /// More entries than [`crate::Limits`] allow.
    #[error("the archive has {count} entries, more than the limit of {limit}")]
    TooManyEntries {
        /// How many.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// The declared uncompressed size passes the limit.
    #[error(
        "the entries declare {declared} bytes uncompressed, more than the limit of {limit} \
         bytes (a zip bomb?)"
    )]
    DeclaredTooLarge {
        /// The size it declared (bytes).
        declared: u64,
        /// The limit.
        limit: u64,
    },
    /// The actual uncompressed size passed the limit.
    #[error(
        "uncompressed contents passed the limit of {limit} bytes while extracting entry \
         {entry:?}, which declared {declared} bytes (a zip bomb?)"
    )]
    TooLarge {
        /// The entry name.
        entry: String,
        /// The size it declared (bytes).
        declared: u64,
        /// The limit.
        limit: u64,
    },
    /// An entry expands more than the ratio limit allows.
    #[error(
        "entry {entry:?} expands more than {limit}:1 ({compressed} compressed bytes had already \
         produced {expanded}; a zip bomb?)"
    )]
    CompressionRatio {
        /// The entry name.
        entry: String,
        /// Compressed bytes read.
        compressed: u64,
        /// Bytes produced from them.
        expanded: u64,
        /// The limit.
        limit: u64,
    },
    /// The private extraction folder cannot be created.
    #[error("cannot create a temporary folder in {}: {error}", dir.display())]
    TempDir {
        /// The parent folder.
        dir: PathBuf,
        /// The underlying error.
        error: io::Error,
    },
    /// An entry cannot be written to the extraction folder.
    #[error("cannot extract entry {entry:?} to {}: {error}", path.display())]
    Extract {
        /// The entry name.
        entry: String,
        /// The target path.
        path: PathBuf,
        /// The underlying error.
        error: io::Error,
    },
    /// No modelDescription.xml at the archive root.
    #[error("the archive has no modelDescription.xml at its root")]
    MissingModelDescription,
    /// The extracted modelDescription.xml cannot be read.
    #[error("cannot read the extracted modelDescription.xml: {0}")]
    ReadModelDescription(io::Error),
    /// modelDescription.xml is not UTF-8.
    #[error("modelDescription.xml is not UTF-8 (invalid byte at offset {offset})")]
    ModelDescriptionEncoding {
        /// The byte offset of the first invalid byte.
        offset: usize,
    },
    /// modelDescription.xml is invalid (the parser names element, attribute and line).
    #[error("modelDescription.xml: {0}")]
    ModelDescription(ParseError),
    /// The FMU has no co-simulation interface.
    #[error(
        "not a co-simulation FMU: modelDescription.xml has no <CoSimulation> element{}",
        model_exchange
            .as_ref()
            .map(|id| format!(" (it is ModelExchange-only, modelIdentifier {id:?})"))
            .unwrap_or_default()
    )]
    NotCoSimulation {
        /// Its ModelExchange modelIdentifier, when it has one.
        model_exchange: Option<String>,
    },
    /// The modelIdentifier cannot name a binary.
    #[error(
        "modelDescription.xml: <CoSimulation> attribute 'modelIdentifier': {0:?} is not a C \
         identifier, so it cannot name a binary"
    )]
    ModelIdentifier(String),
    /// The GUID cannot be passed to C.
    #[error(
        "modelDescription.xml: <fmiModelDescription> attribute 'guid': contains a NUL \
         character, which cannot be passed to fmi2Instantiate"
    )]
    GuidNul,
    /// No binary for this platform.
    #[error(
        "no binary for this platform: {expected} is missing ({})",
        platforms_note(available)
    )]
    MissingBinary {
        /// What was expected.
        expected: String,
        /// The platforms it has binaries for.
        available: Vec<String>,
    },
    /// The binary cannot be loaded.
    #[error("cannot load {}: {}", library.display(), loader_text(error))]
    LoadLibrary {
        /// The binary.
        library: PathBuf,
        /// The underlying error.
        error: libloading::Error,
    },
    /// The binary lacks FMI 2.0 functions.
    #[error("{library} does not export {}", missing.join(", "))]
    MissingSymbols {
        /// The binary.
        library: String,
        /// The functions it lacks.
        missing: Vec<&'static str>,
    },
    /// A version or platform query returned what FMI 2.0 forbids.
    #[error("{function} returned {found:?} where FMI 2.0 requires {expected:?}")]
    Abi {
        /// The FMI function.
        function: &'static str,
        /// What it returned.
        found: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The resources folder has no file URI.
    #[error("cannot express the resources folder {} as a file URI", .0.display())]
    ResourceLocation(PathBuf),
    /// An earlier call into this FMU returned fmi2Fatal.
    #[error(
        "cannot create instance {instance:?}: an earlier call into this FMU returned \
         fmi2Fatal, after which FMI 2.0 allows no further calls"
    )]
    AfterFatal {
        /// The instance name.
        instance: String,
    },
    /// The instance name cannot be passed to C.
    #[error("instance name {0:?} contains a NUL character")]
    InstanceName(String),
    /// A second instance of an FMU that allows only one per process.
    #[error(
        "cannot create instance {instance:?}: the FMU sets canBeInstantiatedOnlyOncePerProcess \
         and another instance is alive"
    )]
    AlreadyInstantiated {
        /// The instance name.
        instance: String,
    },
    /// fmi2Instantiate returned NULL.
    #[error(
        "fmi2Instantiate returned NULL for instance {instance:?} (GUID {guid} from \
         modelDescription.xml; a GUID mismatch between the XML and the binary is the usual \
         cause){}",
        messages_note(messages)
    )]
    Instantiate {
        /// The instance name.
        instance: String,
        /// The GUID passed.
        guid: String,
        /// What the FMU logged meanwhile.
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

    /// The instance the call was made on.
    pub fn instance(&self) -> &str {
        &self.instance
    }

    /// The FMI function, e.g. `fmi2DoStep`.
    pub fn function(&self) -> &'static str {
        self.function
    }

    /// What went wrong.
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

/// What went wrong in one FMI call.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CallErrorKind {
    /// The FMU returned an error status.
    #[error("returned {status}{}", messages_note(messages))]
    Status {
        /// The status.
        status: Status,
        /// What the FMU logged meanwhile.
        messages: Vec<LogRecord>,
    },
    /// The FMU returned a number that is no fmi2Status.
    #[error(
        "returned {raw}, which is not an fmi2Status{}",
        messages_note(messages)
    )]
    InvalidStatus {
        /// The number returned.
        raw: i32,
        /// What the FMU logged meanwhile.
        messages: Vec<LogRecord>,
    },
    /// The call was refused before reaching the FMU: an argument is invalid.
    #[error("not called: {0}")]
    InvalidArgument(String),
    /// An earlier call into this FMU returned fmi2Fatal.
    #[error(
        "not called: an earlier call into this FMU returned fmi2Fatal, after which FMI 2.0 \
         allows no further calls to any of its instances"
    )]
    AfterFatal,
    /// The call needs a capability the FMU declares it lacks.
    #[error("not called: modelDescription.xml declares {capability}=\"false\"")]
    Unsupported {
        /// The capability attribute.
        capability: &'static str,
    },
    /// The FMU returned something unusable (e.g. a NULL string).
    #[error("returned {what}")]
    BadOutput {
        /// What was wrong.
        what: String,
    },
}

/// libloading's message with the loader's own text: its Display says only "dlopen failed",
/// and dlerror()'s words (`undefined symbol: _Py_NoneStruct`, `invalid ELF header`) are in
/// the source, which is what tells the user what the binary needs.
fn loader_text(error: &libloading::Error) -> String {
    match std::error::Error::source(error) {
        Some(cause) => format!("{error}: {cause}"),
        None => error.to_string(),
    }
}
