//! Importing FMI 2.0 co-simulation FMUs.
//!
//! ```text
//! UnpackedFmu::open(path, &options)   archive checked and extracted, modelDescription parsed
//!     .load()                         -> Fmu: binary loaded, all fmi2* functions resolved
//! Fmu::instantiate(name, ..)          -> Instance: the safe API over one fmi2Component
//! ```
//!
//! An [`Instance`] may move to another thread but not be shared between threads, which is
//! what FMI 2.0 allows of an instance:
//!
//! ```
//! fn sendable<T: Send>() {}
//! sendable::<fmi_master::Instance>();
//! sendable::<fmi_master::FmuState>();
//! ```
//!
//! ```compile_fail
//! fn shareable<T: Sync>() {}
//! shareable::<fmi_master::Instance>();
//! ```
//!
//! Modules: [`archive`] (safe extraction and its limits), `library` (the binary and its
//! function table), `logger` (the FMU's log messages; its C half is `csrc/fmi2_logger.c`),
//! `instance` (the call machinery and lifecycle, with `values` for variable access and `state` for
//! FMU states), `status`, `uri` (`fmuResourceLocation`), `error`.

pub mod archive;
mod error;
mod fmu;
mod instance;
mod library;
mod logger;
mod status;
mod uri;

pub use archive::Limits;
pub use error::{CallError, CallErrorKind, ImportError, ImportErrorKind, UnsafePath};
pub use fmu::{Fmu, OpenOptions, UnpackedFmu};
pub use instance::{FmuState, Instance};
pub use library::{LIBRARY_SUFFIX, PLATFORM};
pub use logger::{InstanceLog, LogRecord, VariableNames, LOG_CAPACITY};
pub use status::{Status, StatusKind};
pub use uri::directory_uri;
