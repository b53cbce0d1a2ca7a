//! The run record, `run.json`, written beside the results: enough to know exactly what ran
//! (each FMU's SHA-256 and GUID, every parameter value, the scenario, the master's version)
//! and how it went (start time, wall time, outcome).

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{self, Read};
use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

use serde::Serialize;
use sha2::{Digest, Sha256};

#[derive(Clone, Debug, Serialize)]
pub struct RunRecord {
    pub master: MasterInfo,
    /// UTC, ISO 8601.
    pub started_at: String,
    pub wall_time_s: f64,
    pub system: String,
    pub scenario: Option<ScenarioInfo>,
    pub start_time_s: f64,
    pub stop_time_s: f64,
    pub timebase_ticks_per_second: u64,
    pub components: Vec<ComponentRecord>,
    pub connections: Vec<ConnectionRecord>,
    /// Values read back from each FMU after initialization: component → variable → value.
    pub parameters: BTreeMap<String, BTreeMap<String, serde_json::Value>>,
    /// What the master set, with where each value came from.
    pub parameters_set: Vec<ParameterSetRecord>,
    pub results: Option<String>,
    /// The file of the String columns (strings.csv), kept apart so FMPy reads results.csv.
    pub string_results: Option<String>,
    /// results.csv columns holding wall-clock measurements (a variable whose description
    /// calls it "not deterministic", e.g. `MPC.solve_time_ms`): the only ones that differ
    /// between two runs, for comparisons to leave out.
    pub wall_clock_columns: Vec<String>,
    /// With `--real-time`: deadline overruns and release jitter.
    pub pacing: Option<crate::pacing::PacingReport>,
    /// `--input`: the file and its SHA-256, so a rerun can check it has the same inputs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<InputRecord>,
    pub outcome: Outcome,
}

/// The input file of a run.
#[derive(Clone, Debug, Serialize)]
pub struct InputRecord {
    pub file: String,
    pub sha256: String,
    /// The inputs applied, `COMPONENT.VARIABLE`: how, "linear" or "hold".
    pub columns: BTreeMap<String, &'static str>,
}

#[derive(Clone, Debug, Serialize)]
pub struct MasterInfo {
    pub name: &'static str,
    pub version: &'static str,
}

impl MasterInfo {
    pub fn this() -> MasterInfo {
        MasterInfo {
            name: env!("CARGO_PKG_NAME"),
            version: env!("CARGO_PKG_VERSION"),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct ScenarioInfo {
    pub file: String,
    pub text: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct ComponentRecord {
    pub name: String,
    pub fmu: String,
    pub sha256: String,
    pub guid: String,
    pub model_name: String,
    /// Exact, e.g. "1/30".
    pub period_s: String,
    pub steps: u64,
}

#[derive(Clone, Debug, Serialize)]
pub struct ConnectionRecord {
    pub connection: String,
    pub latency_s: Option<String>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ParameterSetRecord {
    pub variable: String,
    pub value: serde_json::Value,
    pub from: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    /// "completed" or "failed".
    pub status: &'static str,
    pub error: Option<String>,
    pub failed_component: Option<String>,
    pub failed_at_s: Option<f64>,
    /// Time of the last completed tick.
    pub simulated_until_s: f64,
    /// Set when an FMU ended the run itself (fmi2Discard with fmi2Terminated = true): the run
    /// completed, at that FMU's last successful time, before the stop time.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub terminated_by: Option<TerminationRecord>,
}

/// Which FMU ended the run and why.
#[derive(Clone, Debug, Serialize)]
pub struct TerminationRecord {
    /// The component whose FMU ended the run.
    pub component: String,
    /// Its fmi2LastSuccessfulTime, where the results end.
    pub at_s: f64,
    /// The communication point of the step it refused.
    pub step_from_s: f64,
    /// The calls and what the FMU logged with them.
    pub reason: String,
}

impl RunRecord {
    /// Writes the record atomically (see [`write_atomic`]).
    pub fn write(&self, path: &Path) -> io::Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(io::Error::other)?;
        write_atomic(path, (text + "\n").as_bytes())
    }
}

/// Writes `path` whole or not at all: into a temporary file beside it, synced, then renamed
/// over it. On a full disk the reader finds the previous file or none, never a cut one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    use std::io::Write;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    let result = (|| {
        let mut f = File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// SHA-256 of a file, lowercase hex.
pub fn sha256_file(path: &Path) -> io::Result<String> {
    let mut f = File::open(path)?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = f.read(&mut buf)?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// Now as `YYYY-MM-DDTHH:MM:SSZ` (UTC).
pub fn utc_now() -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    utc(secs)
}

fn utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Civil-from-days (Howard Hinnant's algorithm), proleptic Gregorian.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_formatting() {
        assert_eq!(utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(utc(1_700_000_000), "2023-11-14T22:13:20Z");
    }

    #[test]
    fn sha256_of_a_known_text() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("abc");
        std::fs::write(&p, "abc").unwrap();
        assert_eq!(
            sha256_file(&p).unwrap(),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
