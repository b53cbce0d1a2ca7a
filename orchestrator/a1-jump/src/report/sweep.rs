//! The sweep report: success rate with its interval, success against gap and payload
//! (binned), the gap × payload map of outcomes, landing errors, failure reasons, and per
//! failed course a link to its run report with the commands that write it. A 3D sweep's
//! report adds each course's lateral drift against its yaw and the feet that came down off
//! their stone.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use rayon::prelude::*;
use run_report::page::table;
use run_report::plot::{esc, short, BarChart, Point, Scatter};
use run_report::{FmuCache, Page, ReportError, Run, Section};
use serde_json::Value;

use crate::sweep::table::{split, Layout};

/// Bins of the binned success plots.
const BINS: usize = 6;

/// One row of sweep.csv, as the report uses it.
#[derive(Clone, Debug, PartialEq)]
pub struct CourseRow {
    /// Course index.
    pub course: usize,
    /// Its gaps (m).
    pub gaps_m: Vec<f64>,
    /// Payload (kg), if drawn.
    pub payload_kg: Option<f64>,
    /// Succeeded.
    pub success: bool,
    /// Failure kind (empty on success).
    pub failure: String,
    /// Failure reason.
    pub reason: String,
    /// 3D sweeps: the course's lateral results, when it has them.
    pub three_d: Option<Row3D>,
}

/// A course's 3D columns.
#[derive(Clone, Debug, PartialEq)]
pub struct Row3D {
    /// Largest |trunk y| (m).
    pub max_abs_base_y_m: f64,
    /// Largest |yaw| (rad).
    pub max_abs_yaw_rad: f64,
    /// First non-foot contact (s).
    pub first_non_foot_contact_s: Option<f64>,
    /// Feet of the failed jump off their stone (`FL@4`).
    pub feet_off: Vec<String>,
}

/// Reads sweep.csv; a malformed row names its line and column.
pub fn read_rows(path: &Path) -> Result<Vec<CourseRow>, ReportError> {
    let text = std::fs::read_to_string(path).map_err(|e| ReportError::io(path, e))?;
    let bad = |line: usize, column: usize, what: String| ReportError::Data {
        path: path.to_path_buf(),
        line,
        column,
        what,
    };
    let mut lines = text.lines();
    let Some(layout) = lines.next().and_then(Layout::of_header) else {
        return Err(bad(1, 1, "not a sweep.csv header".into()));
    };
    let header: Vec<&str> = layout.header().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or(usize::MAX);
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        let n = i + 2;
        if line.trim().is_empty() {
            continue;
        }
        let f = split(line);
        if f.len() != header.len() {
            return Err(bad(
                n,
                1,
                format!("{} fields, expected {}", f.len(), header.len()),
            ));
        }
        let get = |name: &str| f[col(name)].as_str();
        let course = get("course")
            .parse()
            .map_err(|_| bad(n, col("course") + 1, format!("course {:?}", get("course"))))?;
        let gaps_m = get("gaps_m")
            .split(';')
            .filter(|s| !s.is_empty())
            .map(|s| s.parse::<f64>())
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| bad(n, col("gaps_m") + 1, format!("gaps_m {:?}", get("gaps_m"))))?;
        let payload_kg = match get("payload_mass_kg") {
            "" => None,
            s => Some(s.parse().map_err(|_| {
                bad(
                    n,
                    col("payload_mass_kg") + 1,
                    format!("payload_mass_kg {s:?}"),
                )
            })?),
        };
        let success = match get("success") {
            "true" => true,
            "false" => false,
            s => return Err(bad(n, col("success") + 1, format!("success {s:?}"))),
        };
        let real = |name: &str| -> Result<Option<f64>, ReportError> {
            match get(name) {
                "" => Ok(None),
                s => s
                    .parse()
                    .map(Some)
                    .map_err(|_| bad(n, col(name) + 1, format!("{name} {s:?}"))),
            }
        };
        let three_d = if layout == Layout::Extended {
            match (real("max_abs_base_y_m")?, real("max_abs_yaw_rad")?) {
                (Some(y), Some(yaw)) => Some(Row3D {
                    max_abs_base_y_m: y,
                    max_abs_yaw_rad: yaw,
                    first_non_foot_contact_s: real("first_non_foot_contact_s")?,
                    feet_off: get("feet_off")
                        .split(';')
                        .filter(|s| !s.is_empty())
                        .map(str::to_string)
                        .collect(),
                }),
                _ => None,
            }
        } else {
            None
        };
        rows.push(CourseRow {
            course,
            gaps_m,
            payload_kg,
            success,
            failure: get("failure").to_string(),
            reason: get("reason").to_string(),
            three_d,
        });
    }
    Ok(rows)
}

/// The sweep report page of `dir` (sweep.csv, sweep.json, courses/).
pub fn page(dir: &Path) -> Result<Page, ReportError> {
    let rows = read_rows(&dir.join("sweep.csv"))?;
    let stats = run_report::read_json(&dir.join("sweep.json"))?;
    let mut page = Page::new(&format!(
        "Sweep report: {}",
        stats.get("spec_file").and_then(Value::as_str).unwrap_or("")
    ));
    let successes = rows.iter().filter(|r| r.success).count();
    let interval = stats
        .get("wilson_95")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_f64).collect::<Vec<_>>())
        .filter(|a| a.len() == 2);
    let mut lead = format!(
        "{successes} of {} courses succeeded ({:.1} %",
        rows.len(),
        100.0 * successes as f64 / rows.len().max(1) as f64
    );
    if let Some(w) = &interval {
        let _ = write!(
            lead,
            "; 95 % Wilson interval {:.1}–{:.1} %",
            100.0 * w[0],
            100.0 * w[1]
        );
    }
    lead.push_str(").");
    if let Some(seed) = stats.get("seed") {
        let _ = write!(lead, " Seed {seed}.");
    }
    page.lead.push(lead);

    let mut sec = Section::new("outcomes", "Outcomes");
    // The largest gap of a course is what a course is hardest at.
    let max_gap = |r: &CourseRow| r.gaps_m.iter().copied().fold(f64::NAN, f64::max);
    let binned = |key: &dyn Fn(&CourseRow) -> Option<f64>, id: &str, title: &str, x: &str| {
        let vals: Vec<(f64, bool)> = rows
            .iter()
            .filter_map(|r| key(r).filter(|v| v.is_finite()).map(|v| (v, r.success)))
            .collect();
        let lo = vals.iter().map(|v| v.0).fold(f64::INFINITY, f64::min);
        let hi = vals.iter().map(|v| v.0).fold(f64::NEG_INFINITY, f64::max);
        let w = if hi > lo {
            (hi - lo) / BINS as f64
        } else {
            1.0
        };
        let mut n = [0usize; BINS];
        let mut ok = [0usize; BINS];
        for (v, s) in &vals {
            let b = (((v - lo) / w) as usize).min(BINS - 1);
            n[b] += 1;
            ok[b] += usize::from(*s);
        }
        BarChart {
            id: id.into(),
            title: title.into(),
            x_label: x.into(),
            y_label: "success rate (1)".into(),
            categories: (0..BINS)
                .map(|b| {
                    format!(
                        "{}–{} [{}]",
                        short(lo + w * b as f64),
                        short(lo + w * (b + 1) as f64),
                        n[b]
                    )
                })
                .collect(),
            groups: vec![(
                "success rate".into(),
                (0..BINS)
                    .map(|b| (n[b] > 0).then(|| ok[b] as f64 / n[b] as f64))
                    .collect(),
            )],
            limits: Vec::new(),
        }
        .svg()
    };
    let svg = binned(
        &|r| Some(max_gap(r)),
        "success-vs-gap",
        "Success against the course's largest gap [courses per bin]",
        "largest gap (m)",
    );
    page.figure(&mut sec, svg);
    if rows.iter().any(|r| r.payload_kg.is_some()) {
        let svg = binned(
            &|r| r.payload_kg,
            "success-vs-payload",
            "Success against payload [courses per bin]",
            "payload (kg)",
        );
        page.figure(&mut sec, svg);
    }
    let map = Scatter {
        id: "gap-payload-map".into(),
        title: "Outcome per course: largest gap × payload (click a failure for its report)".into(),
        x_label: "largest gap (m)".into(),
        y_label: "payload (kg)".into(),
        points: rows
            .iter()
            .map(|r| Point {
                x: max_gap(r),
                y: r.payload_kg.unwrap_or(0.0),
                colour: if r.success { 2 } else { 1 },
                title: format!(
                    "course {}: {}",
                    r.course,
                    if r.success {
                        "success".into()
                    } else {
                        format!("{}: {}", r.failure, r.reason)
                    }
                ),
                href: (!r.success).then(|| course_report(r.course)),
            })
            .collect(),
        legend: vec![(2, "success".into()), (1, "failure".into())],
    };
    page.figure(&mut sec, map.svg());
    // Landing errors from each course's summary.json; courses without one are counted.
    let mut errors: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut unread = 0;
    for r in &rows {
        let p = dir.join(format!("courses/{:05}/summary.json", r.course));
        match run_report::read_json(&p) {
            Ok(v) => {
                for l in v
                    .get("landings")
                    .and_then(Value::as_array)
                    .into_iter()
                    .flatten()
                {
                    for (k, key) in ["front_error_m", "rear_error_m"].iter().enumerate() {
                        if let Some(e) = l.get(*key).and_then(Value::as_f64) {
                            errors[k].push(e);
                        }
                    }
                }
            }
            Err(_) => unread += 1,
        }
    }
    let all = errors.iter().flatten().copied();
    let lo = all.clone().fold(f64::INFINITY, f64::min);
    let hi = all.fold(f64::NEG_INFINITY, f64::max);
    if hi >= lo {
        let bins = 12;
        let w = if hi > lo {
            (hi - lo) / bins as f64
        } else {
            0.01
        };
        let count = |v: &[f64]| {
            let mut c = vec![0usize; bins];
            for e in v {
                c[(((e - lo) / w) as usize).min(bins - 1)] += 1;
            }
            c.into_iter().map(|n| Some(n as f64)).collect()
        };
        let hist = BarChart {
            id: "landing-error-histogram".into(),
            title: "Landing errors over all landings".into(),
            x_label: "landing error, bin centre (m)".into(),
            y_label: "landings (1)".into(),
            categories: (0..bins)
                .map(|b| short(lo + w * (b as f64 + 0.5)))
                .collect(),
            groups: vec![
                ("front".into(), count(&errors[0])),
                ("rear".into(), count(&errors[1])),
            ],
            limits: Vec::new(),
        };
        page.figure(&mut sec, hist.svg());
    }
    if unread > 0 {
        let _ = write!(
            sec.html,
            r#"<p class="note">{unread} courses have no readable summary.json; their landings are not in the histogram.</p>"#
        );
    }
    page.sections.push(sec);
    if rows.iter().any(|r| r.three_d.is_some()) {
        let sec = three_d_section(&rows, &mut page);
        page.sections.push(sec);
    }

    let mut sec = Section::new("failures", "Failures");
    let mut kinds: BTreeMap<&str, usize> = BTreeMap::new();
    for r in rows.iter().filter(|r| !r.success) {
        *kinds.entry(r.failure.as_str()).or_default() += 1;
    }
    let kind_rows: Vec<Vec<String>> = kinds
        .iter()
        .map(|(k, n)| vec![esc(k), n.to_string()])
        .collect();
    sec.html
        .push_str(&table(&["failure", "courses"], &kind_rows));
    let shown = dir.display().to_string();
    let with_3d = rows.iter().any(|r| r.three_d.is_some());
    let failed: Vec<Vec<String>> = rows
        .iter()
        .filter(|r| !r.success)
        .map(|r| {
            let course = format!("{shown}/courses/{:05}", r.course);
            let mut row = vec![
                format!(r#"<a href="{}">{}</a>"#, esc(&course_report(r.course)), r.course),
                esc(&r.failure),
                esc(&r.reason),
            ];
            if with_3d {
                let t = r.three_d.as_ref();
                row.extend([
                    t.map_or("–".into(), |t| short(t.max_abs_base_y_m)),
                    t.map_or("–".into(), |t| short(t.max_abs_yaw_rad)),
                    t.map_or(String::new(), |t| esc(&t.feet_off.join(" "))),
                ]);
            }
            row.push(format!(
                "<code>orchestrator report {c}</code><br><code>orchestrator run {c}/scenario.toml --output {c} --report</code>",
                c = esc(&course)
            ));
            row
        })
        .collect();
    let mut header = vec!["course", "failure", "reason"];
    if with_3d {
        header.extend(["max |y| (m)", "max |yaw| (rad)", "feet off their stone"]);
    }
    header.push("commands");
    let _ = write!(
        sec.html,
        "<p>Each failed course links to its run report (<code>sweep --report</code> and <code>report</code> on a sweep folder write them); the first command writes it again from the course's results, the second reruns the course alone and writes it.</p>{}",
        table(&header, &failed)
    );
    page.sections.push(sec);
    let mut sec = Section::new("spec", "Spec");
    if let Some(spec) = stats.get("spec").and_then(Value::as_str) {
        let _ = write!(sec.html, "<pre>{}</pre>", esc(spec));
    }
    page.sections.push(sec);
    Ok(page)
}

/// A 3D sweep's section: each course's lateral drift against its yaw, and per foot the
/// failed jumps it came down off its stone in.
fn three_d_section(rows: &[CourseRow], page: &mut Page) -> Section {
    let mut sec = Section::new("three-d", "3D: lateral drift, yaw, feet off their stone");
    let with: Vec<(&CourseRow, &Row3D)> = rows
        .iter()
        .filter_map(|r| r.three_d.as_ref().map(|t| (r, t)))
        .collect();
    let contacts = with
        .iter()
        .filter(|(_, t)| t.first_non_foot_contact_s.is_some())
        .count();
    let _ = write!(
        sec.html,
        "<p>{} courses with 3D results; {contacts} of them had a non-foot contact.</p>",
        with.len()
    );
    let map = Scatter {
        id: "drift-yaw-map".into(),
        title:
            "Outcome per course: largest |trunk y| × largest |yaw| (click a failure for its report)"
                .into(),
        x_label: "largest |trunk y| (m)".into(),
        y_label: "largest |yaw| (rad)".into(),
        points: with
            .iter()
            .map(|(r, t)| Point {
                x: t.max_abs_base_y_m,
                y: t.max_abs_yaw_rad,
                colour: if r.success { 2 } else { 1 },
                title: format!(
                    "course {}: {}",
                    r.course,
                    if r.success {
                        "success".into()
                    } else {
                        format!("{}: {}", r.failure, r.reason)
                    }
                ),
                href: (!r.success).then(|| course_report(r.course)),
            })
            .collect(),
        legend: vec![(2, "success".into()), (1, "failure".into())],
    };
    page.figure(&mut sec, map.svg());
    let mut per_foot: BTreeMap<&str, usize> =
        crate::evaluate::FEET_3D.iter().map(|f| (*f, 0)).collect();
    for (_, t) in &with {
        for f in &t.feet_off {
            let foot = f.split('@').next().unwrap_or(f);
            if let Some(n) = per_foot.get_mut(foot) {
                *n += 1;
            }
        }
    }
    let feet: Vec<&str> = crate::evaluate::FEET_3D.to_vec();
    let bars = BarChart {
        id: "feet-off".into(),
        title: "Feet that came down off their stone in a failed jump".into(),
        x_label: "foot".into(),
        y_label: "failed jumps (1)".into(),
        categories: feet.iter().map(|f| f.to_string()).collect(),
        groups: vec![(
            "off their stone".into(),
            feet.iter().map(|f| Some(per_foot[f] as f64)).collect(),
        )],
        limits: Vec::new(),
    };
    page.figure(&mut sec, bars.svg());
    sec
}

/// Writes the run report of every failed course (`courses/NNNNN/report.html`, what the
/// sweep report links to), in parallel, each FMU unpacked once for all. Returns the courses
/// written and, per course that could not be, why (a course folder may have been removed).
pub fn write_failed_course_reports(
    dir: &Path,
) -> Result<(usize, Vec<(usize, ReportError)>), ReportError> {
    let rows = read_rows(&dir.join("sweep.csv"))?;
    let cache = FmuCache::default();
    let results: Vec<(usize, Result<(), ReportError>)> = rows
        .par_iter()
        .filter(|r| !r.success)
        .map(|r| {
            let course = dir.join(format!("courses/{:05}", r.course));
            let written = Run::open_cached(&course, &cache)
                .and_then(|mut run| super::page(&mut run)?.write(&course.join("report.html")));
            (r.course, written)
        })
        .collect();
    let written = results.iter().filter(|r| r.1.is_ok()).count();
    let errors = results
        .into_iter()
        .filter_map(|(c, r)| r.err().map(|e| (c, e)))
        .collect();
    Ok((written, errors))
}

/// A course's run report, relative to the sweep's report.
fn course_report(course: usize) -> String {
    format!("courses/{course:05}/report.html")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::table::{HEADER, HEADER_EXTENDED};

    const PLANAR: &str = "0,0.7;0.8,,,,,,,,false,1,2,off_stone_sideways,\"FL foot off stone 2 sideways\",1,0.01,0.02,20.0";

    fn write(dir: &Path, header: &str, rows: &[String]) {
        let mut csv = format!("{header}\n");
        for r in rows {
            csv.push_str(r);
            csv.push('\n');
        }
        std::fs::write(dir.join("sweep.csv"), csv).unwrap();
        std::fs::write(
            dir.join("sweep.json"),
            r#"{"spec_file": "s.toml", "seed": 1, "wilson_95": [0.1, 0.9], "spec": "x"}"#,
        )
        .unwrap();
    }

    #[test]
    fn a_3d_sweep_gets_its_drift_yaw_map_and_feet_off() {
        let dir = tempfile::tempdir().unwrap();
        let rows = [
            format!("{PLANAR},Plant.stone_width=0.8,0.42,0.3,0.25,0.2,0.05,,FL@2;RL@2,1.0"),
            format!(
                "{},Plant.stone_width=0.9,0.1,0.05,0.02,0.01,0.01,4.2,,1.0",
                PLANAR.replacen("0,", "1,", 1)
            ),
        ];
        write(dir.path(), HEADER_EXTENDED, &rows);
        let r = read_rows(&dir.path().join("sweep.csv")).unwrap();
        let t = r[0].three_d.clone().unwrap();
        assert_eq!((t.max_abs_base_y_m, t.max_abs_yaw_rad), (0.42, 0.25));
        assert_eq!(t.feet_off, ["FL@2", "RL@2"]);
        assert_eq!(
            r[1].three_d.as_ref().unwrap().first_non_foot_contact_s,
            Some(4.2)
        );
        let html = page(dir.path()).unwrap().html();
        let map = &html[html
            .find(r#"id="drift-yaw-map""#)
            .expect("the drift × yaw map")..];
        assert_eq!(
            map[..map.find("</svg>").unwrap()]
                .matches("<circle class=\"dot")
                .count(),
            2
        );
        assert!(html.contains(r#"id="feet-off""#));
        assert!(html.contains("max |yaw| (rad)"));
        assert!(html.contains("1 of them had a non-foot contact"));
        // A malformed 3D number names its line and column.
        let bad = [format!("{PLANAR},,x,0.3,0.25,0.2,0.05,,,1.0")];
        write(dir.path(), HEADER_EXTENDED, &bad);
        let e = read_rows(&dir.path().join("sweep.csv"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(":2:20"), "{e}");
    }

    #[test]
    fn a_planar_sweep_has_no_3d_section() {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), HEADER, &[format!("{PLANAR},1.0")]);
        let r = read_rows(&dir.path().join("sweep.csv")).unwrap();
        assert_eq!(r[0].three_d, None);
        let html = page(dir.path()).unwrap().html();
        assert!(!html.contains("drift-yaw-map"));
        assert!(!html.contains("max |yaw| (rad)"));
    }
}
