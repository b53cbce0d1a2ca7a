//! `fmi-master`: a multi-rate co-simulation master for FMI 2.0 co-simulation FMUs, which
//! knows its FMUs only through FMI and SSP.
//!
//! A run is an SSP 1.0 system (`SystemStructure.ssd`, folder or `.ssp`) and optionally a
//! scenario (TOML: stop time, periods, connection latencies, parameters, logging). The
//! master opens and checks the FMUs (the importer: safe unzip, modelDescription, libloading,
//! a logger shim), binds the system to their interfaces, and steps them at exact rational
//! rates in dependency order with zero-order hold, writing `results.csv` (FMPy's layout) and
//! `run.json` (hashes, GUIDs, parameters).
//!
//! What a particular experiment adds (a course to jump, a verdict on the run) plugs in as a
//! [`Task`]: scenario tables it turns into parameter [`Binding`]s, and an [`Evaluator`] that
//! reads named signals and writes `summary.json`. The workspace's `orchestrator` CLI wires
//! this crate and its robot-jumping task together; any other system runs with no task at
//! all, through the same CLI.
//!
//! Entry points: [`load`] then [`execute`] for a whole run, [`validate_system`] /
//! [`validate_fmu`] for checks, [`Fmu`] / [`Instance`] to drive one FMU by hand, [`Master`]
//! to step a bound system yourself.
#![deny(missing_docs)]

mod bind;
mod import;
mod info;
mod input;
mod interface;
mod interrupt;
mod master;
mod observe;
mod origin;
mod pacing;
mod run;
mod scenario;
mod ssp;
mod stats;
mod system;
mod task;
mod time;
mod validate;
mod value;

pub use bind::{bind, Bound, BoundComponent, BoundConnection, BoundParameter, Problems, VarInfo};
pub use import::{
    directory_uri, CallError, CallErrorKind, Fmu, FmuState, ImportError, ImportErrorKind, Instance,
    InstanceLog, Limits, LogRecord, OpenOptions, Status, StatusKind, UnpackedFmu, UnsafePath,
    VariableNames, LIBRARY_SUFFIX, LOG_CAPACITY, PLATFORM,
};
pub use info::{describe as describe_fmu, BinaryCheck};
pub use input::{InputError, InputFile, InputSignal};
pub use interface::{declared_ports, differences as port_differences, ports, Port};
pub use interrupt::{catch_termination_signals, name as signal_name, pending as pending_signal};
pub use master::{
    evaluation_order, Due, Master, MasterConfig, RunError, SlotRef, Termination, Timing, ValueRef,
};
pub use observe::csv::read as read_csv;
pub use observe::record::{sha256_file, write_atomic, TerminationRecord};
pub use origin::Origin;
pub use pacing::PacingReport;
pub use run::{
    check_replacements, execute, is_fmu, load, load_fmu, open, ExecuteError, Loaded, Opened,
    Outcome, PrepareError, RunOptions,
};
pub use scenario::{
    split_variable, ComponentOverride, ConnectionOption, LogSpec, Scenario, ScenarioError,
};
pub use ssp::{Component, Connection, Connector, ConnectorKind, SspError, SystemDescription};
pub use stats::{quantile, Spread};
pub use system::{
    is_scenario, split_assignment, ComponentSpec, ConnectionSpec, Overrides, ParameterSpec,
    SpecError, SystemSpec, VarRef,
};
pub use task::{
    Binding, Evaluator, EvaluatorFactory, Report, ScenarioSource, SignalGroup, Task, TaskEvaluator,
    TaskSetup,
};
pub use time::{Rational, TimeError, Timebase};
pub use validate::{validate_fmu, validate_input, validate_system, Report as ValidationReport};
pub use value::{Literal, Value};
