//! Where an FMU's log messages go: the Rust half of the logger callback.
//!
//! The FMU calls `fmi_master_logger` (C, in `csrc/fmi2_logger.c`), which formats the printf-style
//! message and calls [`sink`] with the finished text. `componentEnvironment` is the address of
//! the instance's boxed [`LoggerEnv`], so every message lands in that instance's
//! [`InstanceLog`]: a bounded, thread-safe buffer the master reads, optionally echoed to stderr.
//!
//! FMI 2.0.4 §2.1.5: a message may name a variable by its value reference, `#<t><vr>#` with
//! `t` one of `r`, `i`, `b`, `s` (Real, Integer/Enumeration, Boolean, String), and writes a
//! literal `#` as `##`. The log replaces the references it knows by the variable names
//! ([`VariableNames`]); an unknown or malformed one is kept as written.

use std::collections::{HashMap, VecDeque};
use std::ffi::{c_char, c_int, c_void, CStr};
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use fmi2::abi;

use super::status::Status;
use model_description::{ModelDescription, VarType};

/// Variable names by (type letter of §2.1.5, value reference), for the log's `#r123#`
/// substitution. The first name of aliases wins, as in the file.
#[derive(Debug, Default)]
pub struct VariableNames(HashMap<(char, u32), String>);

impl VariableNames {
    /// The names of every variable of `md`.
    pub fn of(md: &ModelDescription) -> VariableNames {
        let mut map = HashMap::new();
        for v in &md.model_variables {
            let t = match v.var_type {
                VarType::Real => 'r',
                VarType::Integer | VarType::Enumeration => 'i',
                VarType::Boolean => 'b',
                VarType::String => 's',
            };
            map.entry((t, v.value_reference))
                .or_insert_with(|| v.name.clone());
        }
        VariableNames(map)
    }

    /// `message` with its `#<t><vr>#` references replaced by names and `##` by `#`.
    pub fn expand(&self, message: &str) -> String {
        if !message.contains('#') {
            return message.to_string();
        }
        let mut out = String::with_capacity(message.len());
        let mut rest = message;
        while let Some(at) = rest.find('#') {
            out.push_str(&rest[..at]);
            let after = &rest[at + 1..];
            if let Some(tail) = after.strip_prefix('#') {
                out.push('#');
                rest = tail;
                continue;
            }
            let name = after.find('#').and_then(|end| {
                let body = &after[..end];
                let mut chars = body.chars();
                let t = chars.next()?;
                let digits = chars.as_str();
                if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
                    return None;
                }
                let vr: u32 = digits.parse().ok()?;
                self.0.get(&(t, vr)).map(|n| (n, end))
            });
            match name {
                Some((n, end)) => {
                    out.push_str(n);
                    rest = &after[end + 1..];
                }
                None => {
                    out.push('#');
                    rest = after;
                }
            }
        }
        out.push_str(rest);
        out
    }
}

/// Records kept per instance; older ones are dropped (and counted) beyond this, so an FMU
/// logging every step with nobody reading cannot grow the master without bound.
pub const LOG_CAPACITY: usize = 10_000;

extern "C" {
    // The variadic entry point in csrc/fmi2_logger.c, passed to the FMU as its logger.
    fn fmi_master_logger(
        env: abi::fmi2ComponentEnvironment,
        instance: abi::fmi2String,
        status: abi::fmi2Status,
        category: abi::fmi2String,
        message: abi::fmi2String,
        ...
    );
}

/// The logger to put in `fmi2CallbackFunctions`.
pub(crate) fn callback() -> abi::fmi2CallbackLogger {
    fmi_master_logger
}

type SinkFn = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    len: usize,
    truncated: c_int,
);

/// What `componentEnvironment` points at. `#[repr(C)]` with the sink first: the C shim reads
/// that field (struct `fmi_master_logger_env`). Boxed by the instance so its address is stable
/// for as long as the FMU may call back.
#[repr(C)]
pub(crate) struct LoggerEnv {
    sink: SinkFn,
    log: Arc<InstanceLog>,
}

impl LoggerEnv {
    pub(crate) fn new(log: Arc<InstanceLog>) -> Box<LoggerEnv> {
        Box::new(LoggerEnv { sink, log })
    }
}

/// Receives every formatted message from the C shim.
///
/// A panic must not unwind into the FMU's C frames, so everything runs under `catch_unwind`;
/// a message that could not be recorded is lost rather than taking the process down.
unsafe extern "C" fn sink(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    len: usize,
    truncated: c_int,
) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the shim only calls the sink with the `componentEnvironment` our instance
        // passed to fmi2Instantiate, which is a live `Box<LoggerEnv>` until after
        // fmi2FreeInstance returns; only shared access is taken.
        let env = unsafe { &*(env as *const LoggerEnv) };
        let text = if message.is_null() || len == 0 {
            String::new()
        } else {
            // SAFETY: the shim passes `len` formatted bytes at `message`, valid for the
            // duration of this call.
            let bytes = unsafe { std::slice::from_raw_parts(message.cast::<u8>(), len) };
            String::from_utf8_lossy(bytes).into_owned()
        };
        let category = if category.is_null() {
            String::new()
        } else {
            // SAFETY: a non-NULL category is the FMU's NUL-terminated fmi2String, valid for
            // the duration of the logger call.
            unsafe { CStr::from_ptr(category) }
                .to_string_lossy()
                .into_owned()
        };
        // The FMU's own idea of the instance name is ignored: the log belongs to the
        // instance whose environment pointer came back, which is the name the master knows.
        env.log
            .push_from_fmu(status, category, text, truncated != 0);
    }));
}

/// One message in an instance's log.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogRecord {
    /// Position in the instance's log, counting from 0 and never reused.
    pub seq: u64,
    /// The status the FMU logged it with.
    pub status: Status,
    /// The FMU's category (`"fmi-master"` for the master's own notes).
    pub category: String,
    /// The text, `#r123#` references replaced by variable names.
    pub message: String,
    /// The FMU's message was longer than the shim keeps (1 MiB) and was cut.
    pub truncated: bool,
    /// `false` for the master's own notes, e.g. that a call returned fmi2Warning.
    pub from_fmu: bool,
}

impl fmt::Display for LogRecord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.status)?;
        if !self.category.is_empty() {
            write!(f, " [{}]", self.category)?;
        }
        write!(f, ": {}", self.message)?;
        if self.truncated {
            f.write_str(" [truncated]")?;
        }
        Ok(())
    }
}

/// The messages one instance has logged, shared between the FMU (writing from whichever
/// thread it calls the logger on) and the master (reading).
#[derive(Debug)]
pub struct InstanceLog {
    instance: String,
    names: Arc<VariableNames>,
    inner: Mutex<LogInner>,
    /// The lowest status echoed to stderr, as `Status as u8`; [`ECHO_OFF`] for none.
    echo: AtomicU8,
}

const ECHO_OFF: u8 = u8::MAX;

#[derive(Debug, Default)]
struct LogInner {
    records: VecDeque<LogRecord>,
    next_seq: u64,
    dropped: u64,
}

impl InstanceLog {
    pub(crate) fn new(instance: &str, names: Arc<VariableNames>) -> InstanceLog {
        InstanceLog {
            instance: instance.to_string(),
            names,
            inner: Mutex::new(LogInner::default()),
            echo: AtomicU8::new(echo_code(Some(Status::Warning))),
        }
    }

    /// The instance whose log this is.
    pub fn instance(&self) -> &str {
        &self.instance
    }

    /// Echo records at or above `level` to stderr as `[instance] status [category]: text`
    /// (default: fmi2Warning and worse); `None` keeps the log silent.
    pub fn set_echo(&self, level: Option<Status>) {
        self.echo.store(echo_code(level), Ordering::Relaxed);
    }

    /// A copy of every record still held.
    pub fn records(&self) -> Vec<LogRecord> {
        self.lock().records.iter().cloned().collect()
    }

    /// Removes and returns every record held.
    pub fn take(&self) -> Vec<LogRecord> {
        self.lock().records.drain(..).collect()
    }

    /// How many records were dropped because the log was full.
    pub fn dropped(&self) -> u64 {
        self.lock().dropped
    }

    /// The sequence number the next record will get; with [`InstanceLog::since`] this
    /// collects what one call logged.
    pub(crate) fn next_seq(&self) -> u64 {
        self.lock().next_seq
    }

    /// The records from `seq` on that are still held.
    pub(crate) fn since(&self, seq: u64) -> Vec<LogRecord> {
        self.lock()
            .records
            .iter()
            .filter(|r| r.seq >= seq)
            .cloned()
            .collect()
    }

    fn push_from_fmu(&self, raw_status: c_int, category: String, message: String, truncated: bool) {
        let message = self.names.expand(&message);
        let (status, message) = match Status::from_raw(raw_status) {
            Some(s) => (s, message),
            // Keep the message and say what was wrong with it rather than drop either.
            None => (
                Status::Error,
                format!("(logged with invalid fmi2Status {raw_status}) {message}"),
            ),
        };
        self.push(status, category, message, truncated, true);
    }

    /// A note from the master itself, e.g. that a call returned fmi2Warning.
    pub(crate) fn note(&self, status: Status, message: String) {
        self.push(status, "fmi-master".to_string(), message, false, false);
    }

    fn push(
        &self,
        status: Status,
        category: String,
        message: String,
        truncated: bool,
        from_fmu: bool,
    ) {
        let mut inner = self.lock();
        let record = LogRecord {
            seq: inner.next_seq,
            status,
            category,
            message,
            truncated,
            from_fmu,
        };
        inner.next_seq += 1;
        let echo = self.echo.load(Ordering::Relaxed);
        let line = (echo != ECHO_OFF && status as u8 >= echo)
            .then(|| format!("[{}] {record}", self.instance));
        if inner.records.len() >= LOG_CAPACITY {
            inner.records.pop_front();
            inner.dropped += 1;
        }
        inner.records.push_back(record);
        // Printed after the lock is released: stderr may block, and other threads of the
        // FMU may be logging too.
        drop(inner);
        if let Some(line) = line {
            eprintln!("{line}");
        }
    }

    fn lock(&self) -> MutexGuard<'_, LogInner> {
        // A panic while holding the lock leaves at worst a half-pushed record; the log is
        // still worth reading.
        self.inner.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

fn echo_code(level: Option<Status>) -> u8 {
    match level {
        Some(s) => s as u8,
        None => ECHO_OFF,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CString;

    fn env_for(log: &Arc<InstanceLog>) -> Box<LoggerEnv> {
        LoggerEnv::new(log.clone())
    }

    #[test]
    fn shim_formats_printf_arguments() {
        let log = Arc::new(InstanceLog::new("inst", Arc::default()));
        log.set_echo(None);
        let env = env_for(&log);
        let fmt = CString::new("x=%d y=%s z=%.3f").unwrap();
        let arg = CString::new("abc").unwrap();
        let cat = CString::new("logAll").unwrap();
        // SAFETY: the environment is a live LoggerEnv; the format matches its arguments.
        unsafe {
            fmi_master_logger(
                &*env as *const LoggerEnv as *mut c_void,
                std::ptr::null(),
                abi::fmi2Warning,
                cat.as_ptr(),
                fmt.as_ptr(),
                42 as c_int,
                arg.as_ptr(),
                1.5f64,
            );
        }
        let records = log.records();
        assert_eq!(records.len(), 1);
        assert_eq!(records[0].message, "x=42 y=abc z=1.500");
        assert_eq!(records[0].category, "logAll");
        assert_eq!(records[0].status, Status::Warning);
        assert!(!records[0].truncated);
    }

    #[test]
    fn long_messages_survive_whole_and_huge_ones_are_cut() {
        let log = Arc::new(InstanceLog::new("inst", Arc::default()));
        log.set_echo(None);
        let env = env_for(&log);
        let fmt = CString::new("%s").unwrap();
        let long = CString::new("a".repeat(100_000)).unwrap();
        let huge = CString::new("b".repeat((1 << 20) + 10)).unwrap();
        for arg in [&long, &huge] {
            // SAFETY: as above.
            unsafe {
                fmi_master_logger(
                    &*env as *const LoggerEnv as *mut c_void,
                    std::ptr::null(),
                    abi::fmi2OK,
                    std::ptr::null(),
                    fmt.as_ptr(),
                    arg.as_ptr(),
                );
            }
        }
        let records = log.records();
        assert_eq!(records[0].message.len(), 100_000);
        assert!(!records[0].truncated);
        assert_eq!(records[1].message.len(), 1 << 20);
        assert!(records[1].truncated);
        assert_eq!(records[1].category, "");
    }

    #[test]
    fn invalid_status_is_kept_and_said() {
        let log = InstanceLog::new("inst", Arc::default());
        log.set_echo(None);
        log.push_from_fmu(17, "c".into(), "hello".into(), false);
        let r = &log.records()[0];
        assert_eq!(r.status, Status::Error);
        assert!(r.message.contains("invalid fmi2Status 17"));
        assert!(r.message.ends_with("hello"));
    }

    #[test]
    fn value_references_in_messages_become_names() {
        let md = model_description::parse(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="x_alias" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="0" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/><Unknown index="2"/></Outputs></ModelStructure>
</fmiModelDescription>"#,
        )
        .expect("parses");
        let names = VariableNames::of(&md);
        assert_eq!(names.expand("#r3# = 2, #i3# = 1, #b0#"), "x = 2, n = 1, on");
        // `##` is a literal `#`; unknown or malformed references stay as written.
        assert_eq!(
            names.expand("step ##4: #r9# #q3# #r# #r3"),
            "step #4: #r9# #q3# #r# #r3"
        );
        assert_eq!(names.expand("no references"), "no references");
        // Through the log.
        let log = Arc::new(InstanceLog::new("inst", Arc::new(names)));
        log.set_echo(None);
        log.push_from_fmu(0, "c".into(), "#r3# out of range".into(), false);
        assert_eq!(log.records()[0].message, "x out of range");
    }

    #[test]
    fn capacity_drops_oldest_and_counts() {
        let log = InstanceLog::new("inst", Arc::default());
        log.set_echo(None);
        for i in 0..LOG_CAPACITY + 5 {
            log.note(Status::Ok, i.to_string());
        }
        let records = log.records();
        assert_eq!(records.len(), LOG_CAPACITY);
        assert_eq!(records[0].message, "5");
        assert_eq!(log.dropped(), 5);
        assert_eq!(log.since(LOG_CAPACITY as u64 + 3).len(), 2);
    }
}
