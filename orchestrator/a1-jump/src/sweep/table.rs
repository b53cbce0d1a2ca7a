//! `sweep.csv` and `sweep.json`: one row per course, and the statistics over the rows.
//!
//! The statistics are always computed from the rows as written (parsed back from their
//! text), in course order, so a merge of shards, which only has the shards' files, computes
//! exactly what the unsharded run did.
//!
//! A sweep of a 3D plant, or one with `[draw.parameters]`, has the [`Layout::Extended`]
//! columns: the planar ones, then the drawn parameters and the 3D results (empty for a
//! planar plant), then `wall_time_s`. Any other sweep's file is as it always was.

use std::collections::BTreeMap;

use fmi_master::Spread;
use serde::Serialize;

/// The columns every sweep.csv starts with.
macro_rules! planar_columns {
    () => {
        "course,gaps_m,heights_m,payload_mass_kg,payload_x_m,payload_z_m,\
friction_mu,latency_s,noise,success,stones_landed,stones_total,failure,reason,landings,\
rms_front_error_m,rms_rear_error_m,max_abs_torque_n_m"
    };
}

/// The header of a planar sweep's sweep.csv. `wall_time_s` is the only wall-clock column.
pub const HEADER: &str = concat!(planar_columns!(), ",wall_time_s");

/// The header of an extended sweep.csv ([`Layout::Extended`]): `parameters` are the
/// `[draw.parameters]` values (`Plant.joint_damping=0.1;...`); `feet_off` names each foot of
/// the failed jump that came down off its stone (`FL@4` = FL on jump 4), sideways or not.
pub const HEADER_EXTENDED: &str = concat!(
    planar_columns!(),
    ",parameters,max_abs_base_y_m,final_base_y_m,max_abs_yaw_rad,final_yaw_rad,\
max_abs_roll_rad,first_non_foot_contact_s,feet_off,wall_time_s"
);

/// Which columns a sweep.csv has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// [`HEADER`].
    Planar,
    /// [`HEADER_EXTENDED`].
    Extended,
}

impl Layout {
    /// Its header line.
    pub fn header(self) -> &'static str {
        match self {
            Layout::Planar => HEADER,
            Layout::Extended => HEADER_EXTENDED,
        }
    }

    /// The layout of a header line, if it is one of ours.
    pub fn of_header(line: &str) -> Option<Layout> {
        [Layout::Planar, Layout::Extended]
            .into_iter()
            .find(|l| l.header() == line.trim_end())
    }

    /// Its number of columns.
    pub fn columns(self) -> usize {
        self.header().split(',').count()
    }

    /// The position of column `name`.
    pub fn column(self, name: &str) -> Option<usize> {
        self.header().split(',').position(|c| c == name)
    }
}

/// Columns the statistics read, by position in [`HEADER`] (and [`HEADER_EXTENDED`], which
/// starts with the same columns).
const COURSE: usize = 0;
const SUCCESS: usize = 9;
const FAILURE: usize = 12;
const LANDINGS: usize = 14;
const RMS_FRONT: usize = 15;
const RMS_REAR: usize = 16;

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
    /// 3D sweeps only: lateral drift, yaw, non-foot contacts and feet off their stones.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub three_d: Option<Sweep3D>,
    /// The spec's text.
    pub spec: String,
    /// Set (and `complete: false` written) when a signal stopped the sweep: these files
    /// then hold the courses that finished, and say which did not.
    #[serde(flatten)]
    pub interruption: Option<Interruption>,
}

/// The 3D results over a sweep's courses (sweep.json `three_d`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Sweep3D {
    /// Courses with 3D results.
    pub courses: usize,
    /// Each course's largest |trunk y| (m): median, p99, max.
    pub max_abs_base_y_m: Option<Spread>,
    /// Each course's largest |yaw| (rad): median, p99, max.
    pub max_abs_yaw_rad: Option<Spread>,
    /// Courses with a non-foot contact.
    pub courses_with_non_foot_contact: usize,
    /// Per foot, the failed jumps it came down off its stone in.
    pub feet_off: BTreeMap<String, usize>,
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

/// The statistics of `rows` (sweep.csv lines of `layout` without the header).
pub fn statistics(rows: &[String], layout: Layout) -> Result<Stats, String> {
    let mut s = Stats::default();
    let mut sum_sq = [0.0f64; 2];
    let mut three_d = ThreeDColumns::default();
    let columns = layout.columns();
    for (i, line) in rows.iter().enumerate() {
        let f = split(line);
        if f.len() != columns {
            return Err(format!(
                "row {}: {} columns, expected {columns}",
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
        if layout == Layout::Extended {
            three_d.add(&f, i + 1)?;
        }
    }
    if s.landings > 0 {
        s.rms = Some(sum_sq.map(|q| (q / s.landings as f64).sqrt()));
    }
    s.three_d = three_d.finish();
    Ok(s)
}

/// The 3D columns of the rows, gathered.
#[derive(Default)]
struct ThreeDColumns {
    drift: Vec<f64>,
    yaw: Vec<f64>,
    contacts: usize,
    feet_off: BTreeMap<String, usize>,
}

impl ThreeDColumns {
    fn add(&mut self, f: &[String], row: usize) -> Result<(), String> {
        let col = |name: &str| {
            Layout::Extended
                .column(name)
                .and_then(|c| f.get(c))
                .map_or("", String::as_str)
        };
        let number = |name: &str| -> Result<Option<f64>, String> {
            match col(name) {
                "" => Ok(None),
                v => v
                    .parse()
                    .map(Some)
                    .map_err(|_| format!("row {row}: {name} {v:?} is not a number")),
            }
        };
        // A planar plant's row has none of them; an errored course's neither.
        let Some(drift) = number("max_abs_base_y_m")? else {
            return Ok(());
        };
        self.drift.push(drift);
        if let Some(yaw) = number("max_abs_yaw_rad")? {
            self.yaw.push(yaw);
        }
        if number("first_non_foot_contact_s")?.is_some() {
            self.contacts += 1;
        }
        for foot in col("feet_off").split(';').filter(|s| !s.is_empty()) {
            let name = foot.split('@').next().unwrap_or(foot);
            *self.feet_off.entry(name.to_string()).or_default() += 1;
        }
        Ok(())
    }

    fn finish(self) -> Option<Sweep3D> {
        (!self.drift.is_empty()).then(|| Sweep3D {
            courses: self.drift.len(),
            max_abs_base_y_m: Spread::of(&self.drift),
            max_abs_yaw_rad: Spread::of(&self.yaw),
            courses_with_non_foot_contact: self.contacts,
            feet_off: self.feet_off,
        })
    }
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
    /// The 3D columns' statistics, when any row has them.
    pub three_d: Option<Sweep3D>,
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

    #[test]
    fn the_extended_header_is_the_planar_one_with_columns_before_the_wall_clock() {
        let planar: Vec<&str> = HEADER.split(',').collect();
        let extended: Vec<&str> = HEADER_EXTENDED.split(',').collect();
        assert_eq!(planar.len(), 19);
        assert_eq!(extended[..18], planar[..18]);
        assert_eq!(extended.last(), Some(&"wall_time_s"));
        assert_eq!(Layout::of_header(HEADER), Some(Layout::Planar));
        assert_eq!(Layout::of_header(HEADER_EXTENDED), Some(Layout::Extended));
        assert_eq!(Layout::of_header("course,x"), None);
        assert_eq!(Layout::Extended.column("feet_off"), Some(25));
    }

    #[test]
    fn the_3d_columns_are_gathered() {
        let planar = "0,0.7,,,,,,,,false,0,1,off_stone_sideways,why,0,,,10.0";
        let rows = [
            format!("{planar},Plant.joint_damping=0.1,0.3,0.2,0.1,-0.1,0.05,,FL@1;RL@1,1.0"),
            format!("{planar},Plant.joint_damping=0.2,0.1,0.05,0.2,0.2,0.01,3.5,,1.0"),
            // An errored course: no 3D results.
            format!("{planar},Plant.joint_damping=0.3,,,,,,,,1.0"),
        ];
        let s = statistics(&rows, Layout::Extended).unwrap();
        let t = s.three_d.unwrap();
        assert_eq!(t.courses, 2);
        assert_eq!(t.max_abs_base_y_m.unwrap().max, 0.3);
        assert_eq!(t.max_abs_yaw_rad.unwrap().max, 0.2);
        assert_eq!(t.courses_with_non_foot_contact, 1);
        assert_eq!(t.feet_off.get("FL"), Some(&1));
        assert_eq!(t.feet_off.get("RL"), Some(&1));
        // Planar rows have no such columns, and the wrong layout is an error naming the row.
        assert!(statistics(&rows, Layout::Planar)
            .unwrap_err()
            .starts_with("row 1:"));
        let bad = format!("{planar},,x,,,,,,,1.0");
        assert!(statistics(&[bad], Layout::Extended)
            .unwrap_err()
            .contains("max_abs_base_y_m \"x\""));
    }
}
