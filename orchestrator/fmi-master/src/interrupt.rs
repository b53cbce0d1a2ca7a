//! SIGINT, SIGTERM and SIGHUP during a run: the handler only records the signal; the run
//! loop sees it after the current tick, stops there, writes run.json with
//! `status: "interrupted"`, flushes results.csv and frees the instances, whose drop removes
//! the extracted FMUs. The CLI then exits with 128 + the signal's number (130, 143, 129).

use std::sync::atomic::{AtomicI32, Ordering};

static SIGNAL: AtomicI32 = AtomicI32::new(0);

extern "C" fn record(signal: libc::c_int) {
    // Only an atomic store: the one thing a signal handler may safely do here.
    SIGNAL.store(signal, Ordering::SeqCst);
}

/// Installs the handlers for SIGINT, SIGTERM and SIGHUP (once per process is enough).
pub fn catch_termination_signals() -> Result<(), String> {
    for (signal, name) in [
        (libc::SIGINT, "SIGINT"),
        (libc::SIGTERM, "SIGTERM"),
        (libc::SIGHUP, "SIGHUP"),
    ] {
        // SAFETY: a zeroed sigaction is a valid "no flags, empty mask" value; the handler
        // is an extern "C" fn that only stores to an atomic (async-signal-safe); the
        // pointers passed are valid for the calls.
        let r = unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = record as extern "C" fn(libc::c_int) as usize;
            action.sa_flags = libc::SA_RESTART;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(signal, &action, std::ptr::null_mut())
        };
        if r != 0 {
            return Err(format!(
                "cannot install the {name} handler: {}",
                std::io::Error::last_os_error()
            ));
        }
    }
    Ok(())
}

/// The signal received since the handlers were installed, if any.
pub fn pending() -> Option<i32> {
    match SIGNAL.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s),
    }
}

/// `SIGINT`, `SIGTERM`, `SIGHUP` or the number.
pub fn name(signal: i32) -> String {
    match signal {
        libc::SIGINT => "SIGINT".to_string(),
        libc::SIGTERM => "SIGTERM".to_string(),
        libc::SIGHUP => "SIGHUP".to_string(),
        s => format!("signal {s}"),
    }
}
