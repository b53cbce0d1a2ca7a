//! `sweep.csv` and `sweep.json`: one row per course, and the statistics over the rows.
//!
//! The statistics are always computed from the rows as written (parsed back from their
//! text), in course order, so a merge of shards, which only has the shards' files, computes
//! exactly what the unsharded run did.

use std::collections::BTreeMap;

use serde::Serialize;

/// The header of sweep.csv. `wall_time_s` is the only wall-clock column.
pub const HEADER: &str = "course,gaps_m,heights_m,payload_mass_kg,payload_x_m,payload_z_m,\
friction_mu,latency_s,noise,success,stones_landed,stones_total,failure,reason,landings,\
rms_front_error_m,rms_rear_error_m,max_abs_torque_n_m,wall_time_s";

/// Columns the statistics read, by position in [`HEADER`].
const COURSE: usize = 0;
const SUCCESS: usize = 9;
const FAILURE: usize = 12;
const LANDINGS: usize = 14;
const RMS_FRONT: usize = 15;
const RMS_REAR: usize = 16;
/// Number of columns.
pub const COLUMNS: usize = 19;

/// A CSV field: quoted when it holds a comma, a quote or a line break.
pub fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A number in its shortest round-trip form; empty for none.
pub fn number(x: Option<f64>) -> String {
    x.map(|x| format!("{x:?}")).unwrap_or_default()
}

/// Splits one CSV line (RFC 4180 quoting).
pub fn split(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// The 95 % Wilson score interval of `successes` out of `n`; `None` for `n = 0`.
pub fn wilson_95(successes: usize, n: usize) -> Option<[f64; 2]> {
    if n == 0 {
        return None;
    }
    // The 0.975 quantile of the standard normal.
    const Z: f64 = 1.959_963_984_540_054;
    let n = n as f64;
    let p = successes as f64 / n;
    let z2 = Z * Z;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    Some([(centre - half).max(0.0), (centre + half).min(1.0)])
}

/// sweep.json.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SweepSummary {
    /// The spec file as given.
    pub spec_file: String,
    /// The seed of the courses' streams.
    pub seed: u64,
    /// Courses in the whole sweep.
    pub courses: usize,
    /// `"K/N"` for a shard's own output, `null` for a whole sweep (also a merged one).
    pub shard: Option<String>,
    /// Courses in these files.
    pub courses_run: usize,
    /// Courses that succeeded.
    pub successes: usize,
    /// `successes / courses_run`.
    pub success_rate: Option<f64>,
    /// 95 % Wilson score interval of the success rate.
    pub wilson_95: Option<[f64; 2]>,
    /// Failed courses per failure kind.
    pub failures: BTreeMap<String, usize>,
    /// Landings (stones landed by both feet) over all courses.
    pub landings: usize,
    /// RMS of the front feet's landing errors over all landings (m).
    pub rms_front_landing_error_m: Option<f64>,
    /// RMS of the rear feet's landing errors over all landings (m).
    pub rms_rear_landing_error_m: Option<f64>,
    /// The spec's text.
    pub spec: String,
    /// Set (and `complete: false` written) when a signal stopped the sweep: these files
    /// then hold the courses that finished, and say which did not.
    #[serde(flatten)]
    pub interruption: Option<Interruption>,
}

/// What a sweep stopped by SIGINT, SIGTERM or SIGHUP kept, as sweep.json reports it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Interruption {
    /// Always `false`: the key a reader checks.
    pub complete: bool,
    /// The signal's name, e.g. `SIGINT`.
    pub interrupted_by: String,
    /// Courses whose rows are in sweep.csv.
    pub courses_finished: Vec<usize>,
    /// Courses stopped mid-run (their run.json says `interrupted`; no row).
    pub courses_interrupted: Vec<usize>,
    /// Courses that never started.
    pub courses_not_run: Vec<usize>,
}

/// A row's course index, for ordering and for checking that shards are disjoint.
pub fn course_of(line: &str) -> Option<usize> {
    split(line).get(COURSE)?.parse().ok()
}

/// The statistics of `rows` (sweep.csv lines without the header).
pub fn statistics(rows: &[String]) -> Result<Stats, String> {
    let mut s = Stats::default();
    let mut sum_sq = [0.0f64; 2];
    for (i, line) in rows.iter().enumerate() {
        let f = split(line);
        if f.len() != COLUMNS {
            return Err(format!(
                "row {}: {} columns, expected {COLUMNS}",
                i + 1,
                f.len()
            ));
        }
        let bad = |what: &str| format!("row {}: {what} {:?} is not valid", i + 1, line);
        match f[SUCCESS].as_str() {
            "true" => s.successes += 1,
            "false" => *s.failures.entry(f[FAILURE].clone()).or_default() += 1,
            _ => return Err(bad("success")),
        }
        let n: usize = f[LANDINGS].parse().map_err(|_| bad("landings"))?;
        if n > 0 {
            for (k, col) in [RMS_FRONT, RMS_REAR].into_iter().enumerate() {
                let rms: f64 = f[col].parse().map_err(|_| bad("rms"))?;
                sum_sq[k] += n as f64 * rms * rms;
            }
        }
        s.landings += n;
        s.rows += 1;
    }
    if s.landings > 0 {
        s.rms = Some(sum_sq.map(|q| (q / s.landings as f64).sqrt()));
    }
    Ok(s)
}

/// What [`statistics`] counts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Rows.
    pub rows: usize,
    /// Successful courses.
    pub successes: usize,
    /// Failures per kind.
    pub failures: BTreeMap<String, usize>,
    /// Landings.
    pub landings: usize,
    /// RMS landing error `[front, rear]` (m).
    pub rms: Option<[f64; 2]>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_matches_the_hand_computed_value() {
        // 8 of 10: p = 0.8, z = 1.96: centre (0.8 + z²/20) / (1 + z²/10) = 0.71674,
        // half-width z sqrt(0.016 + z²/400) / (1 + z²/10) = 0.22658.
        let [lo, hi] = wilson_95(8, 10).unwrap();
        assert!((lo - 0.4902).abs() < 1e-4, "{lo}");
        assert!((hi - 0.9433).abs() < 1e-4, "{hi}");
        // All successes: the upper bound is 1, the lower n / (n + z²).
        let [lo, hi] = wilson_95(200, 200).unwrap();
        assert_eq!(hi, 1.0);
        assert!((lo - 200.0 / (200.0 + 1.959_963_984_540_054f64.powi(2))).abs() < 1e-12);
        assert_eq!(wilson_95(0, 0), None);
    }

    #[test]
    fn csv_fields_round_trip() {
        let reason = "missed stone 3: the rear foot came back down on stone 2, -0.1 m \"short\"";
        let line = format!("1,{},x", field(reason));
        assert_eq!(split(&line), ["1", reason, "x"]);
        assert_eq!(number(Some(0.1)), "0.1");
        assert_eq!(number(None), "");
    }
}
