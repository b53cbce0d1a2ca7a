//! A 3D run's section (summary.json has `three_d`): the lateral verdict, a top view (y
//! against x: the stones as rectangles of their width, the trunk's path, every foot where it
//! came down after a flight), each foot's landings, and the lateral drift, yaw and roll over
//! time. The side view (the animation) stays as it is: the plant's sagittal projections.

use std::fmt::Write as _;

use run_report::page::table;
use run_report::plot::{esc, short, Limit, Style, TimePlot};
use run_report::{Page, Run, Section};
use serde_json::Value;

use super::JumpSummary;
use crate::evaluate::FEET_3D;

/// Width of the top view (px).
const WIDTH: f64 = 1040.0;
/// Margins of the top view (px): room for the tick labels and the axis labels.
const LEFT: f64 = 64.0;
const RIGHT: f64 = 16.0;
const TOP: f64 = 44.0;
const BOTTOM: f64 = 44.0;
/// Largest drawing scale (px per m): a short course is not blown up.
const MAX_SCALE: f64 = 400.0;
/// Most vertices of the drawn trunk path: a 1 kHz log thinned to what 1040 px can show.
const PATH_POINTS: usize = 2000;

/// A foot's first touchdown after a flight, where it was.
#[derive(Clone, Debug, PartialEq)]
pub struct FootTouchdown {
    /// The jump (= the stone it should land on).
    pub jump: u64,
    /// FR, FL, RR or RL.
    pub foot: String,
    /// Simulated time (s).
    pub time_s: f64,
    /// The stone it touched, -1 for none.
    pub stone: i64,
    /// World x (m).
    pub x_m: f64,
    /// World y (m).
    pub y_m: f64,
    /// x minus its target (m).
    pub error_m: f64,
}

/// One foot's touchdown on a landed stone.
#[derive(Clone, Debug, PartialEq)]
pub struct FootLanding {
    /// The stone.
    pub stone: u64,
    /// FR, FL, RR or RL.
    pub foot: String,
    /// Simulated time (s).
    pub time_s: f64,
    /// x minus its target (m).
    pub x_error_m: f64,
    /// World y (m).
    pub y_m: f64,
}

/// summary.json's 3D part as the report reads it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary3D {
    /// Stone width (m).
    pub stone_width_m: f64,
    /// Largest |trunk y| (m).
    pub max_abs_base_y_m: f64,
    /// Final trunk y (m).
    pub final_base_y_m: f64,
    /// Largest |yaw| (rad).
    pub max_abs_yaw_rad: f64,
    /// Final yaw (rad).
    pub final_yaw_rad: f64,
    /// Largest |roll| (rad).
    pub max_abs_roll_rad: f64,
    /// Final roll (rad).
    pub final_roll_rad: f64,
    /// First non-foot contact (s).
    pub first_non_foot_contact_s: Option<f64>,
    /// Touchdowns with their place.
    pub touchdowns: Vec<FootTouchdown>,
    /// Per landed stone, each foot.
    pub landing_feet: Vec<FootLanding>,
}

impl Summary3D {
    /// The 3D part of summary.json `v`, `None` for a planar run's.
    pub fn read(v: &Value) -> Option<Summary3D> {
        let m = v.get("three_d").filter(|m| m.is_object())?;
        let f = |v: &Value, k: &str| v.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN);
        let s = |v: &Value, k: &str| v.get(k).and_then(Value::as_str).unwrap_or("").to_string();
        let list = |k: &str| {
            v.get(k)
                .and_then(Value::as_array)
                .cloned()
                .unwrap_or_default()
        };
        let touchdowns = list("touchdowns")
            .iter()
            .filter(|t| t.get("x_m").is_some())
            .map(|t| FootTouchdown {
                jump: t.get("jump").and_then(Value::as_u64).unwrap_or(0),
                foot: s(t, "foot"),
                time_s: f(t, "time_s"),
                stone: t.get("stone").and_then(Value::as_i64).unwrap_or(-1),
                x_m: f(t, "x_m"),
                y_m: f(t, "y_m"),
                error_m: f(t, "error_m"),
            })
            .collect();
        let landing_feet = list("landings")
            .iter()
            .flat_map(|l| {
                let stone = l.get("stone").and_then(Value::as_u64).unwrap_or(0);
                l.get("feet")
                    .and_then(Value::as_array)
                    .cloned()
                    .unwrap_or_default()
                    .into_iter()
                    .map(move |ft| FootLanding {
                        stone,
                        foot: s(&ft, "foot"),
                        time_s: f(&ft, "time_s"),
                        x_error_m: f(&ft, "x_error_m"),
                        y_m: f(&ft, "y_m"),
                    })
            })
            .collect();
        Some(Summary3D {
            stone_width_m: f(m, "stone_width_m"),
            max_abs_base_y_m: f(m, "max_abs_base_y_m"),
            final_base_y_m: f(m, "final_base_y_m"),
            max_abs_yaw_rad: f(m, "max_abs_yaw_rad"),
            final_yaw_rad: f(m, "final_yaw_rad"),
            max_abs_roll_rad: f(m, "max_abs_roll_rad"),
            final_roll_rad: f(m, "final_roll_rad"),
            first_non_foot_contact_s: m.get("first_non_foot_contact_s").and_then(Value::as_f64),
            touchdowns,
            landing_feet,
        })
    }
}

/// The 3D section, for a run whose summary has one.
pub fn add(run: &Run, summary: &JumpSummary, page: &mut Page) {
    let Some(s) = &summary.three_d else {
        return;
    };
    let mut sec = Section::new("three-d", "3D: top view, lateral drift, yaw and roll");
    let contact = s
        .first_non_foot_contact_s
        .map_or("none".to_string(), |t| format!("first at {} s", short(t)));
    let _ = write!(
        sec.html,
        "<p>Stones {w} m wide (a foot must come down within ±{hw} m of y = 0). Trunk drift in y: \
         max |y| {} m, final {} m. Yaw: max |yaw| {} rad, final {} rad. Roll: max |roll| {} \
         rad, final {} rad. Non-foot contact: {contact}.</p>",
        short(s.max_abs_base_y_m),
        short(s.final_base_y_m),
        short(s.max_abs_yaw_rad),
        short(s.final_yaw_rad),
        short(s.max_abs_roll_rad),
        short(s.final_roll_rad),
        w = short(s.stone_width_m),
        hw = short(s.stone_width_m / 2.0),
    );
    match top_view(run, s) {
        Some(svg) => page.figure(&mut sec, svg),
        None => sec.html.push_str(
            r#"<p class="note">No top view: the trunk's path (Plant.base_x, Plant.base_y) is not logged.</p>"#,
        ),
    }
    let rows: Vec<Vec<String>> = s
        .landing_feet
        .iter()
        .map(|l| {
            vec![
                l.stone.to_string(),
                esc(&l.foot),
                num(l.time_s, 3),
                num(l.x_error_m, 4),
                num(l.y_m, 4),
            ]
        })
        .collect();
    if !rows.is_empty() {
        sec.html
            .push_str("<p>Each foot's landing on each landed stone:</p>");
        sec.html.push_str(&table(
            &["stone", "foot", "touchdown (s)", "x error (m)", "y (m)"],
            &rows,
        ));
    }
    for p in time_plots(run, s.stone_width_m) {
        page.figure(&mut sec, p.svg(run.failure.as_ref()));
    }
    page.sections.push(sec);
}

/// Lateral drift (the trunk's and the feet's y against the stones' edges) and yaw and roll.
fn time_plots(run: &Run, stone_width_m: f64) -> Vec<TimePlot> {
    let tab = &run.table;
    let t = tab.time();
    let mut drift = TimePlot::new("lateral-drift", "Lateral drift", "y (m)");
    if let Some(v) = tab.column("Plant.base_y") {
        drift = drift.line("Plant.base_y", t, v, Style::Actual, 0);
    }
    for (k, foot) in FEET_3D.iter().enumerate() {
        let name = format!("Plant.foot_{foot}_y");
        if let Some(v) = tab.column(&name) {
            drift = drift.line(&name, t, v, Style::Actual, k + 1);
        }
    }
    if stone_width_m.is_finite() {
        let h = stone_width_m / 2.0;
        drift.limits = vec![
            Limit {
                y: h,
                label: format!("stone edge +{} m", short(h)),
            },
            Limit {
                y: -h,
                label: format!("stone edge −{} m", short(h)),
            },
        ];
    }
    let mut angles = TimePlot::new("yaw-roll", "Trunk yaw and roll", "angle (rad)");
    for (name, colour) in [("Plant.base_yaw", 0), ("Plant.base_roll", 1)] {
        if let Some(v) = tab.column(name) {
            angles = angles.line(name, t, v, Style::Actual, colour);
        }
    }
    vec![drift, angles]
}

/// The plant's stones' x extents (m), from the run's parameters.
fn stones(run: &Run) -> Vec<(f64, f64)> {
    let n = run.parameter("Plant", "stone_count").unwrap_or(0.0) as usize;
    (0..n)
        .filter_map(|i| {
            Some((
                run.parameter("Plant", &format!("stone[{i}].x"))?,
                run.parameter("Plant", &format!("stone[{i}].length"))?,
            ))
        })
        .collect()
}

/// The top view: y against x at one scale for both axes, so a drift looks as large as it
/// is next to the stones. `None` without the trunk's path.
pub fn top_view(run: &Run, s: &Summary3D) -> Option<String> {
    let tab = &run.table;
    let (bx, by) = (tab.column("Plant.base_x")?, tab.column("Plant.base_y")?);
    let width = run
        .parameter("Plant", "stone_width")
        .filter(|w| w.is_finite() && *w > 0.0)
        .unwrap_or(s.stone_width_m);
    let half = if width.is_finite() { width / 2.0 } else { 0.5 };
    let stones = stones(run);
    let path: Vec<(f64, f64)> = bx
        .iter()
        .zip(by)
        .map(|(x, y)| (*x, *y))
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let feet: Vec<&FootTouchdown> = s
        .touchdowns
        .iter()
        .filter(|t| t.x_m.is_finite() && t.y_m.is_finite())
        .collect();
    let xs = stones
        .iter()
        .flat_map(|(x, l)| [*x, x + l])
        .chain(path.iter().map(|p| p.0))
        .chain(feet.iter().map(|t| t.x_m));
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if !(x0.is_finite() && x1 > x0) {
        return None;
    }
    let y_extent = path
        .iter()
        .map(|p| p.1.abs())
        .chain(feet.iter().map(|t| t.y_m.abs()))
        .fold(half, f64::max)
        + 0.1;
    let (x0, x1) = (x0 - 0.1, x1 + 0.1);
    let scale = ((WIDTH - LEFT - RIGHT) / (x1 - x0)).min(MAX_SCALE);
    let height = TOP + BOTTOM + 2.0 * y_extent * scale;
    let px = |x: f64| LEFT + (x - x0) * scale;
    let py = |y: f64| TOP + (y_extent - y) * scale;
    let mut svg = String::new();
    let _ = write!(
        svg,
        r##"<svg xmlns="http://www.w3.org/2000/svg" class="plot top-view" id="top-view" viewBox="0 0 {WIDTH} {height:.1}" width="{WIDTH}" height="{height:.1}" data-x0="{x0:?}" data-x1="{x1:?}" data-y-extent="{y_extent:?}" data-scale="{scale:?}"><style>{STYLE}</style><rect class="bg" width="{WIDTH}" height="{height:.1}"/><text class="title" x="{LEFT}" y="15">Top view: stones ({} m wide), trunk path, feet at their touchdowns after each flight</text>"##,
        short(width)
    );
    grid(&mut svg, [x0, x1], y_extent, &px, &py, height);
    for (k, (x, l)) in stones.iter().enumerate() {
        let _ = write!(
            svg,
            r#"<rect class="top-stone" data-stone="{k}" x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}"><title>plant stone {k}: x {} to {} m, y ±{} m</title></rect>"#,
            px(*x),
            py(half),
            l * scale,
            width * scale,
            short(*x),
            short(x + l),
            short(half)
        );
    }
    let _ = write!(
        svg,
        r#"<line class="centre" x1="{LEFT}" x2="{:.1}" y1="{:.1}" y2="{:.1}"/>"#,
        WIDTH - RIGHT,
        py(0.0),
        py(0.0)
    );
    let stride = path.len().div_ceil(PATH_POINTS).max(1);
    let points: Vec<String> = path
        .iter()
        .enumerate()
        .filter(|(i, _)| i % stride == 0 || i + 1 == path.len())
        .map(|(_, (x, y))| format!("{:.1},{:.1}", px(*x), py(*y)))
        .collect();
    let _ = write!(
        svg,
        r#"<polyline class="trunk-path" points="{}"><title>trunk path (Plant.base_x, Plant.base_y)</title></polyline>"#,
        points.join(" ")
    );
    for t in &feet {
        let k = FEET_3D.iter().position(|f| *f == t.foot).unwrap_or(0);
        let miss = if t.stone != t.jump as i64 {
            " miss"
        } else {
            ""
        };
        let _ = write!(
            svg,
            r#"<circle class="touchdown f{k}{miss}" data-foot="{}" data-jump="{}" data-x="{:?}" data-y="{:?}" cx="{:.1}" cy="{:.1}" r="3.5"><title>{} foot, jump {}, t = {} s: x {} m, y {} m, stone {}</title></circle>"#,
            esc(&t.foot),
            t.jump,
            t.x_m,
            t.y_m,
            px(t.x_m),
            py(t.y_m),
            esc(&t.foot),
            t.jump,
            short(t.time_s),
            short(t.x_m),
            short(t.y_m),
            t.stone
        );
    }
    let mut lx = WIDTH - RIGHT;
    for (k, foot) in FEET_3D.iter().enumerate().rev() {
        lx -= 48.0;
        let _ = write!(
            svg,
            r#"<circle class="touchdown f{k}" cx="{:.1}" cy="30" r="3.5"/><text class="legend" x="{:.1}" y="34">{foot}</text>"#,
            lx + 6.0,
            lx + 13.0
        );
    }
    svg.push_str("</svg>");
    Some(svg)
}

/// Grid lines, tick labels and the axis labels, with their units.
fn grid(
    svg: &mut String,
    [x0, x1]: [f64; 2],
    y_extent: f64,
    px: &dyn Fn(f64) -> f64,
    py: &dyn Fn(f64) -> f64,
    height: f64,
) {
    let bottom = height - BOTTOM;
    // Whole multiples of the step, so the ticks do not drift by accumulated rounding.
    let x_step = if x1 - x0 > 4.0 { 1.0 } else { 0.5 };
    for k in (x0 / x_step).ceil() as i64..=(x1 / x_step).floor() as i64 {
        let x = k as f64 * x_step;
        let _ = write!(
            svg,
            r#"<line class="grid" x1="{0:.1}" x2="{0:.1}" y1="{TOP}" y2="{bottom:.1}"/><text class="tick" x="{0:.1}" y="{1:.1}" text-anchor="middle">{2}</text>"#,
            px(x),
            bottom + 14.0,
            short(x)
        );
    }
    let y_step = if y_extent > 1.0 { 0.5 } else { 0.25 };
    let n = (y_extent / y_step).floor() as i64;
    for k in -n..=n {
        let y = k as f64 * y_step;
        let _ = write!(
            svg,
            r#"<line class="grid" x1="{LEFT}" x2="{0:.1}" y1="{1:.1}" y2="{1:.1}"/><text class="tick" x="{2:.1}" y="{3:.1}" text-anchor="end">{4}</text>"#,
            WIDTH - RIGHT,
            py(y),
            LEFT - 4.0,
            py(y) + 4.0,
            short(y)
        );
    }
    let cy = (TOP + bottom) / 2.0;
    let _ = write!(
        svg,
        r#"<rect class="frame" x="{LEFT}" y="{TOP}" width="{:.1}" height="{:.1}"/><text class="axis-label x-label" x="{:.1}" y="{:.1}" text-anchor="middle">x (m)</text><text class="axis-label y-label" x="14" y="{cy:.1}" text-anchor="middle" transform="rotate(-90 14 {cy:.1})">y (m)</text>"#,
        WIDTH - LEFT - RIGHT,
        bottom - TOP,
        LEFT + (WIDTH - LEFT - RIGHT) / 2.0,
        height - 6.0
    );
}

/// The top view's own classes (the plots' style sheet is the report crate's).
const STYLE: &str = "text{font:11px sans-serif;fill:#222}.title{font-weight:bold;font-size:12px}\
.bg{fill:#fff}.frame{fill:none;stroke:#444}.grid{stroke:#e4e4e4}.tick{fill:#555}\
.axis-label{font-size:12px}.top-stone{fill:#ccc;stroke:#666;stroke-width:1}\
.centre{stroke:#999;stroke-dasharray:4 4}.trunk-path{fill:none;stroke:#345;stroke-width:1.5}\
.touchdown{stroke:#000;stroke-width:.6}.touchdown.miss{stroke:#d00;stroke-width:2}\
.f0{fill:#1f77b4}.f1{fill:#d62728}.f2{fill:#2ca02c}.f3{fill:#9467bd}";

fn num(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!(r#"<span class="num">{v:+.digits$}</span>"#)
    } else {
        "–".into()
    }
}

#[cfg(test)]
mod tests {
    use std::fmt::Write as _;
    use std::path::Path;

    use crate::course::{self, Course};
    use crate::evaluate::{Evaluator, Foot3D, PlantSample3D};

    /// One jump of 0.7 m onto 0.8 m wide stones, FL coming down 0.45 m out (off the side):
    /// the samples, the course.
    fn jump() -> (Vec<PlantSample3D>, Course) {
        let c = Course {
            distances: vec![0.7],
            heights: vec![],
            stone_length: course::STONE_LENGTH,
            first_stone_length: 1.0,
            last_stone_length: 1.0,
            foot_spacing: course::FOOT_SPACING,
            blocks: vec![],
        };
        let feet_on = |stone: usize, contact: bool| {
            let front = c.front_target(stone).unwrap_or(f64::NAN);
            let x = [front, front, front - c.foot_spacing, front - c.foot_spacing];
            [0, 1, 2, 3].map(|k| Foot3D {
                contact,
                x: x[k],
                y: [-0.13, 0.13, -0.13, 0.13][k],
                stone: if contact { stone as i32 } else { -1 },
            })
        };
        let mut out = Vec::new();
        for i in 0..56 {
            let t = i as f64 * 0.001;
            let mut s = PlantSample3D {
                feet: feet_on(0, i == 0),
                base_y: 0.05 * t / 0.055,
                yaw: 0.02 * t,
                roll: -0.01,
                stone_width: 0.8,
                ..PlantSample3D::default()
            };
            s.planar.time = t;
            s.planar.base_v = [0.7 / 0.055, 0.0];
            if i > 50 {
                let landed = feet_on(1, true);
                let down = (i - 50).min(4);
                s.feet[..down].copy_from_slice(&landed[..down]);
                s.feet[1].y = 0.45;
                s.feet[1].stone = -1;
            }
            out.push(s);
        }
        (out, c)
    }

    /// A run folder as the master writes it: run.json (the stones as parameters),
    /// results.csv and the evaluator's summary.json; `three_d` false drops its 3D part.
    fn run_dir(dir: &Path, three_d: bool) {
        let (samples, c) = jump();
        let mut e = Evaluator::new(&c);
        for s in &samples {
            e.plant_3d(s);
        }
        let mut summary = serde_json::to_value(e.finish(0.055, 0.01)).unwrap();
        if !three_d {
            summary.as_object_mut().unwrap().remove("three_d");
        }
        std::fs::write(dir.join("summary.json"), summary.to_string()).unwrap();
        let mut plant = serde_json::Map::new();
        let (stones, _) = c.plant_stones();
        plant.insert("stone_count".into(), stones.len().into());
        for (i, s) in stones.iter().enumerate() {
            plant.insert(format!("stone[{i}].x"), s.x_start_m.into());
            plant.insert(format!("stone[{i}].length"), s.length_m.into());
        }
        plant.insert("stone_width".into(), 0.8.into());
        let record = serde_json::json!({ "parameters": { "Plant": plant }, "components": [] });
        std::fs::write(dir.join("run.json"), record.to_string()).unwrap();
        let mut csv = String::from(
            "time,Plant.base_x,Plant.base_y,Plant.base_yaw,Plant.base_roll,Plant.foot_FL_y\n",
        );
        for (i, s) in samples.iter().enumerate() {
            let _ = writeln!(
                csv,
                "{:?},{:?},{:?},{:?},{:?},{:?}",
                s.planar.time,
                0.7 * i as f64 / 55.0,
                s.base_y,
                s.yaw,
                s.roll,
                s.feet[1].y
            );
        }
        std::fs::write(dir.join("results.csv"), csv).unwrap();
    }

    /// The value of attribute `name` in the first tag of `s`.
    fn attr<'a>(s: &'a str, name: &str) -> Option<&'a str> {
        let tag = &s[..s.find('>')?];
        let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(&tag[at..at + tag[at..].find('"')?])
    }

    /// Every element of `svg` that starts with `open` (e.g. `<circle class="touchdown`).
    fn elements<'a>(svg: &'a str, open: &str) -> Vec<&'a str> {
        svg.match_indices(open).map(|(i, _)| &svg[i..]).collect()
    }

    fn number(s: Option<&str>) -> f64 {
        s.and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
    }

    #[test]
    fn a_3d_run_gets_a_top_view_with_the_stones_the_path_and_every_touchdown() {
        let dir = tempfile::tempdir().unwrap();
        run_dir(dir.path(), true);
        let mut run = run_report::Run::open(dir.path()).unwrap();
        let html = super::super::page(&mut run).unwrap().html();
        let at = html.find(r#"<svg xmlns="http://www.w3.org/2000/svg" class="plot top-view""#);
        let svg = &html[at.expect("a top view")..];
        let svg = &svg[..svg.find("</svg>").unwrap()];
        let scale = number(attr(svg, "data-scale"));
        let x0 = number(attr(svg, "data-x0"));
        assert!(scale > 0.0, "{svg}");
        assert!(svg.contains(">x (m)<") && svg.contains(">y (m)<"));
        // Both stones, 0.8 m wide at the view's one scale.
        let stones = elements(svg, r#"<rect class="top-stone""#);
        assert_eq!(stones.len(), 2);
        for s in &stones {
            assert!((number(attr(s, "height")) - 0.8 * scale).abs() < 0.1, "{s}");
        }
        assert!((number(attr(stones[1], "x")) - (64.0 + (0.45 - x0) * scale)).abs() < 0.1);
        // The four feet where the summary has them; FL, off the side, marked a miss.
        let feet = elements(svg, r#"<circle class="touchdown"#)
            .into_iter()
            .filter(|e| attr(e, "data-foot").is_some())
            .collect::<Vec<_>>();
        let names: Vec<&str> = feet.iter().filter_map(|e| attr(e, "data-foot")).collect();
        assert_eq!(names, ["FR", "FL", "RR", "RL"]);
        assert_eq!(attr(feet[1], "class"), Some("touchdown f1 miss"));
        assert_eq!(number(attr(feet[1], "data-y")), 0.45);
        assert_eq!(attr(feet[0], "class"), Some("touchdown f0"));
        let cx = number(attr(feet[0], "cx"));
        let x = number(attr(feet[0], "data-x"));
        assert!((cx - (64.0 + (x - x0) * scale)).abs() < 0.1, "{cx} {x}");
        // The trunk's path, every row of this short log.
        let path = elements(svg, r#"<polyline class="trunk-path""#);
        assert_eq!(attr(path[0], "points").unwrap().split(' ').count(), 56);
        // The verdict, the feet's table and the time plots.
        assert!(html.contains("Stones 0.8 m wide"), "no 3D verdict");
        assert!(html.contains("off_stone_sideways"));
        for id in ["lateral-drift", "yaw-roll"] {
            assert!(html.contains(&format!(r#"id="{id}""#)), "no {id}");
        }
        assert!(html.contains("stone edge +0.4 m"));
    }

    #[test]
    fn a_planar_run_has_no_3d_section() {
        let dir = tempfile::tempdir().unwrap();
        run_dir(dir.path(), false);
        let mut run = run_report::Run::open(dir.path()).unwrap();
        let html = super::super::page(&mut run).unwrap().html();
        assert!(!html.contains("top-view"));
        assert!(!html.contains("lateral-drift"));
    }
}
