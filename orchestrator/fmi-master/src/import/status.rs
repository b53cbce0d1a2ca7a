//! `fmi2Status` and `fmi2StatusKind` as Rust enums.

use std::fmt;

use fmi2::abi;

/// What an FMI function reported. The ABI carries it as a C `int`; [`Status::from_raw`]
/// refuses values outside the standard's range rather than trusting the FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// `fmi2OK`.
    Ok,
    /// `fmi2Warning`: done, but look at the log.
    Warning,
    /// `fmi2Discard`: the step was not completed (e.g. rejected by the FMU).
    Discard,
    /// `fmi2Error`: the instance may not be used further except to free it.
    Error,
    /// `fmi2Fatal`: no further calls to any instance of the FMU.
    Fatal,
    /// `fmi2Pending`: an asynchronous step is running.
    Pending,
}

impl Status {
    /// The status of a C value, `None` outside the standard's range.
    pub fn from_raw(raw: abi::fmi2Status) -> Option<Status> {
        Some(match raw {
            abi::fmi2OK => Status::Ok,
            abi::fmi2Warning => Status::Warning,
            abi::fmi2Discard => Status::Discard,
            abi::fmi2Error => Status::Error,
            abi::fmi2Fatal => Status::Fatal,
            abi::fmi2Pending => Status::Pending,
            _ => return None,
        })
    }

    /// As the C ABI carries it.
    pub fn to_raw(self) -> abi::fmi2Status {
        match self {
            Status::Ok => abi::fmi2OK,
            Status::Warning => abi::fmi2Warning,
            Status::Discard => abi::fmi2Discard,
            Status::Error => abi::fmi2Error,
            Status::Fatal => abi::fmi2Fatal,
            Status::Pending => abi::fmi2Pending,
        }
    }

    /// The name the standard's header gives it, e.g. `fmi2Error`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// `fmi2StatusKind`: which status the `fmi2Get*Status` functions are asked about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StatusKind {
    /// `fmi2DoStepStatus`.
    DoStep,
    /// `fmi2PendingStatus`.
    Pending,
    /// `fmi2LastSuccessfulTime`.
    LastSuccessfulTime,
    /// `fmi2Terminated`.
    Terminated,
}

impl StatusKind {
    /// As the C ABI carries it.
    pub fn to_raw(self) -> abi::fmi2StatusKind {
        match self {
            StatusKind::DoStep => abi::fmi2DoStepStatus,
            StatusKind::Pending => abi::fmi2PendingStatus,
            StatusKind::LastSuccessfulTime => abi::fmi2LastSuccessfulTime,
            StatusKind::Terminated => abi::fmi2Terminated,
        }
    }

    /// The name the standard's header gives it.
    pub fn as_str(self) -> &'static str {
        match self {
            StatusKind::DoStep => "fmi2DoStepStatus",
            StatusKind::Pending => "fmi2PendingStatus",
            StatusKind::LastSuccessfulTime => "fmi2LastSuccessfulTime",
            StatusKind::Terminated => "fmi2Terminated",
        }
    }
}

impl fmt::Display for StatusKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raw_round_trip_and_out_of_range() {
        for s in [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ] {
            assert_eq!(Status::from_raw(s.to_raw()), Some(s));
        }
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(Status::from_raw(-1), None);
    }
}
