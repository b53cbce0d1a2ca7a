//! Plots as generated SVG: time series (decimated for drawing), bar charts and scatter
//! plots, every one with labelled axes.
//!
//! Decimation keeps real samples: per pixel column the first, lowest, highest and last
//! sample, so the drawn line has the envelope of the data, and each drawn vertex is a row
//! of results.csv whose exact value the page's tooltip shows (`data-t`, `data-v`: the
//! shortest round-trip text of the binary64 values).

use std::fmt::Write as _;

use crate::record::Marker;

/// Drawing area of every plot (px); the report lays them out in a grid.
pub const WIDTH: f64 = 720.0;
/// Height of a time plot (px).
pub const HEIGHT: f64 = 260.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 16.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 46.0;
/// Samples kept per pixel column at most (first, min, max, last).
const PER_COLUMN: usize = 4;
/// Pixel columns per decimation bucket: 2 keeps lines smooth at a quarter of the vertices.
const COLUMN_PX: f64 = 2.0;

/// How a series is drawn: the classes the page's style sheet knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A measured or simulated signal: solid.
    Actual,
    /// A reference or plan: dashed.
    Reference,
    /// A controller's output: dotted.
    Command,
}

impl Style {
    fn class(self) -> &'static str {
        match self {
            Style::Actual => "actual",
            Style::Reference => "reference",
            Style::Command => "command",
        }
    }
}

/// One line of a time plot.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text (the CSV column, or a name of what was derived from it).
    pub name: String,
    /// Times (s).
    pub t: Vec<f64>,
    /// Values, one per time.
    pub v: Vec<f64>,
    /// Line style.
    pub style: Style,
    /// Colour index into the page's palette.
    pub colour: usize,
}

/// A shaded interval of the time axis (a contact phase).
#[derive(Clone, Debug, PartialEq)]
pub struct Band {
    /// Start (s).
    pub from: f64,
    /// End (s).
    pub to: f64,
    /// Style class (`band-front`, `band-rear`).
    pub class: &'static str,
}

/// A horizontal line: a limit.
#[derive(Clone, Debug, PartialEq)]
pub struct Limit {
    /// Value on the y axis.
    pub y: f64,
    /// Its label.
    pub label: String,
}

/// A time plot.
#[derive(Clone, Debug)]
pub struct TimePlot {
    /// Element id and figure file name.
    pub id: String,
    /// Title above the plot.
    pub title: String,
    /// Y-axis label with its unit, e.g. `z (m)`.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Shaded intervals.
    pub bands: Vec<Band>,
    /// Band legend entries (class, text).
    pub band_legend: Vec<(&'static str, String)>,
    /// Limits.
    pub limits: Vec<Limit>,
    /// Time range; the data's when `None`.
    pub x_range: Option<[f64; 2]>,
}

impl TimePlot {
    /// An empty plot.
    pub fn new(id: &str, title: &str, y_label: &str) -> TimePlot {
        TimePlot {
            id: id.to_string(),
            title: title.to_string(),
            y_label: y_label.to_string(),
            series: Vec::new(),
            bands: Vec::new(),
            band_legend: Vec::new(),
            limits: Vec::new(),
            x_range: None,
        }
    }

    /// Adds a line.
    pub fn line(mut self, name: &str, t: &[f64], v: &[f64], style: Style, colour: usize) -> Self {
        self.series.push(Series {
            name: name.to_string(),
            t: t.to_vec(),
            v: v.to_vec(),
            style,
            colour,
        });
        self
    }

    /// The SVG, with `failure` marked as a vertical line when given.
    pub fn svg(&self, failure: Option<&Marker>) -> String {
        let finite = |x: &f64| x.is_finite();
        let [x0, x1] = self.x_range.unwrap_or_else(|| {
            let ts = self.series.iter().flat_map(|s| s.t.iter().copied());
            span(ts.filter(finite)).unwrap_or([0.0, 1.0])
        });
        let [x0, x1] = widen([x0, x1]);
        let ys = self
            .series
            .iter()
            .flat_map(|s| {
                s.t.iter()
                    .zip(&s.v)
                    .filter(|(t, _)| **t >= x0 && **t <= x1)
                    .map(|(_, v)| *v)
            })
            .chain(self.limits.iter().map(|l| l.y))
            .filter(finite);
        let [y0, y1] = nice_span(span(ys).unwrap_or([0.0, 1.0]));
        let frame = Frame::new([x0, x1], [y0, y1], HEIGHT);
        let mut s = String::new();
        frame.open(&mut s, "plot time-plot", &self.id, &self.title);
        for b in &self.bands {
            let (a, z) = (b.from.max(x0), b.to.min(x1));
            if z > a {
                let _ = write!(
                    s,
                    r#"<rect class="{}" x="{:.1}" y="{TOP}" width="{:.1}" height="{:.1}"/>"#,
                    b.class,
                    frame.px(a),
                    frame.px(z) - frame.px(a),
                    frame.inner_h()
                );
            }
        }
        frame.axes(&mut s, "time (s)", &self.y_label);
        for l in &self.limits {
            let y = frame.py(l.y);
            let _ = write!(
                s,
                r#"<line class="limit" x1="{LEFT}" x2="{:.1}" y1="{y:.1}" y2="{y:.1}"/><text class="limit-label" x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
                WIDTH - RIGHT,
                WIDTH - RIGHT - 4.0,
                y - 3.0,
                esc(&l.label)
            );
        }
        for (k, series) in self.series.iter().enumerate() {
            series_path(&mut s, &frame, series, k);
        }
        if let Some(m) = failure {
            frame.failure(&mut s, m);
        }
        let mut legend: Vec<(String, String)> = self
            .series
            .iter()
            .map(|r| (format!("c{} {}", r.colour, r.style.class()), r.name.clone()))
            .collect();
        legend.extend(
            self.band_legend
                .iter()
                .map(|(c, t)| (format!("{c} swatch"), t.clone())),
        );
        frame.legend(&mut s, &legend);
        s.push_str("</svg>");
        s
    }
}

/// A bar chart: categories along x, one bar per group in each.
#[derive(Clone, Debug)]
pub struct BarChart {
    /// Element id and figure file name.
    pub id: String,
    /// Title.
    pub title: String,
    /// X-axis label.
    pub x_label: String,
    /// Y-axis label with unit.
    pub y_label: String,
    /// Category labels.
    pub categories: Vec<String>,
    /// `(name, value per category)`; `None` draws no bar.
    pub groups: Vec<(String, Vec<Option<f64>>)>,
    /// Limits.
    pub limits: Vec<Limit>,
}

impl BarChart {
    /// The SVG.
    pub fn svg(&self) -> String {
        let n = self.categories.len().max(1) as f64;
        let ys = self
            .groups
            .iter()
            .flat_map(|(_, v)| v.iter().flatten().copied())
            .chain([0.0])
            .chain(self.limits.iter().map(|l| l.y))
            .filter(|y| y.is_finite());
        let [y0, y1] = nice_span(span(ys).unwrap_or([0.0, 1.0]));
        let frame = Frame::new([0.0, n], [y0, y1], HEIGHT);
        let mut s = String::new();
        frame.open(&mut s, "plot bar-chart", &self.id, &self.title);
        frame.axes_y(&mut s, &self.y_label);
        let _ = write!(
            s,
            r#"<text class="axis-label x-label" x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            LEFT + frame.inner_w() / 2.0,
            HEIGHT - 6.0,
            esc(&self.x_label)
        );
        let g = self.groups.len().max(1) as f64;
        let slot = frame.inner_w() / n;
        let bar = slot * 0.8 / g;
        let zero = frame.py(0.0_f64.clamp(y0, y1));
        for (c, label) in self.categories.iter().enumerate() {
            let cx = LEFT + slot * (c as f64 + 0.5);
            let _ = write!(
                s,
                r#"<text class="tick" x="{cx:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                TOP + frame.inner_h() + 14.0,
                esc(label)
            );
            for (k, (name, values)) in self.groups.iter().enumerate() {
                let Some(v) = values.get(c).copied().flatten() else {
                    continue;
                };
                let y = frame.py(v);
                let x = LEFT + slot * c as f64 + slot * 0.1 + bar * k as f64;
                let _ = write!(
                    s,
                    r#"<rect class="bar c{k}" x="{x:.1}" y="{:.1}" width="{bar:.1}" height="{:.1}" data-v="{v:?}"><title>{} {}: {}</title></rect>"#,
                    y.min(zero),
                    (y - zero).abs().max(0.5),
                    esc(name),
                    esc(label),
                    short(v)
                );
            }
        }
        for l in &self.limits {
            let y = frame.py(l.y);
            let _ = write!(
                s,
                r#"<line class="limit" x1="{LEFT}" x2="{:.1}" y1="{y:.1}" y2="{y:.1}"/><text class="limit-label" x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
                WIDTH - RIGHT,
                WIDTH - RIGHT - 4.0,
                y - 3.0,
                esc(&l.label)
            );
        }
        let legend: Vec<(String, String)> = self
            .groups
            .iter()
            .enumerate()
            .map(|(k, (name, _))| (format!("c{k} swatch"), name.clone()))
            .collect();
        frame.legend(&mut s, &legend);
        s.push_str("</svg>");
        s
    }
}

/// A point of a scatter plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// X value.
    pub x: f64,
    /// Y value.
    pub y: f64,
    /// Colour index.
    pub colour: usize,
    /// Tooltip.
    pub title: String,
    /// Link target, if the point links somewhere.
    pub href: Option<String>,
}

/// A scatter plot with a legend per colour.
#[derive(Clone, Debug)]
pub struct Scatter {
    /// Element id and figure file name.
    pub id: String,
    /// Title.
    pub title: String,
    /// X-axis label with unit.
    pub x_label: String,
    /// Y-axis label with unit.
    pub y_label: String,
    /// The points.
    pub points: Vec<Point>,
    /// `(colour, text)`.
    pub legend: Vec<(usize, String)>,
}

impl Scatter {
    /// The SVG.
    pub fn svg(&self) -> String {
        let fin = |x: &f64| x.is_finite();
        let [x0, x1] =
            nice_span(span(self.points.iter().map(|p| p.x).filter(fin)).unwrap_or([0.0, 1.0]));
        let [y0, y1] =
            nice_span(span(self.points.iter().map(|p| p.y).filter(fin)).unwrap_or([0.0, 1.0]));
        let frame = Frame::new([x0, x1], [y0, y1], HEIGHT);
        let mut s = String::new();
        frame.open(&mut s, "plot scatter", &self.id, &self.title);
        frame.axes(&mut s, &self.x_label, &self.y_label);
        for p in self
            .points
            .iter()
            .filter(|p| p.x.is_finite() && p.y.is_finite())
        {
            let dot = format!(
                r#"<circle class="dot c{}" cx="{:.1}" cy="{:.1}" r="4" data-x="{:?}" data-y="{:?}"><title>{}</title></circle>"#,
                p.colour,
                frame.px(p.x),
                frame.py(p.y),
                p.x,
                p.y,
                esc(&p.title)
            );
            match &p.href {
                Some(h) => {
                    let _ = write!(s, r#"<a href="{}">{dot}</a>"#, esc(h));
                }
                None => s.push_str(&dot),
            }
        }
        let legend: Vec<(String, String)> = self
            .legend
            .iter()
            .map(|(c, t)| (format!("c{c} swatch"), t.clone()))
            .collect();
        frame.legend(&mut s, &legend);
        s.push_str("</svg>");
        s
    }
}

/// The mapping from data to pixels and the common SVG parts.
struct Frame {
    x: [f64; 2],
    y: [f64; 2],
    height: f64,
}

impl Frame {
    fn new(x: [f64; 2], y: [f64; 2], height: f64) -> Frame {
        Frame {
            x: widen(x),
            y: widen(y),
            height,
        }
    }
    fn inner_w(&self) -> f64 {
        WIDTH - LEFT - RIGHT
    }
    fn inner_h(&self) -> f64 {
        self.height - TOP - BOTTOM
    }
    fn px(&self, x: f64) -> f64 {
        LEFT + (x - self.x[0]) / (self.x[1] - self.x[0]) * self.inner_w()
    }
    fn py(&self, y: f64) -> f64 {
        TOP + (self.y[1] - y) / (self.y[1] - self.y[0]) * self.inner_h()
    }

    fn open(&self, s: &mut String, class: &str, id: &str, title: &str) {
        let _ = write!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" class="{class}" id="{}" viewBox="0 0 {WIDTH} {h}" width="{WIDTH}" height="{h}" data-x0="{:?}" data-x1="{:?}" data-left="{LEFT}" data-right="{:.1}"><style>{}</style><rect class="bg" width="{WIDTH}" height="{h}"/><text class="title" x="{LEFT}" y="15">{}</text>"#,
            esc(id),
            self.x[0],
            self.x[1],
            WIDTH - RIGHT,
            SVG_STYLE,
            esc(title),
            h = self.height,
        );
    }

    fn axes(&self, s: &mut String, x_label: &str, y_label: &str) {
        let bottom = TOP + self.inner_h();
        for t in ticks(self.x) {
            let x = self.px(t);
            let _ = write!(
                s,
                r#"<line class="grid" x1="{x:.1}" x2="{x:.1}" y1="{TOP}" y2="{bottom:.1}"/><text class="tick" x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                bottom + 14.0,
                short(t)
            );
        }
        let _ = write!(
            s,
            r#"<text class="axis-label x-label" x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            LEFT + self.inner_w() / 2.0,
            self.height - 6.0,
            esc(x_label)
        );
        self.axes_y(s, y_label);
    }

    fn axes_y(&self, s: &mut String, y_label: &str) {
        for t in ticks(self.y) {
            let y = self.py(t);
            let _ = write!(
                s,
                r#"<line class="grid" x1="{LEFT}" x2="{:.1}" y1="{y:.1}" y2="{y:.1}"/><text class="tick" x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
                WIDTH - RIGHT,
                LEFT - 4.0,
                y + 4.0,
                short(t)
            );
        }
        let cy = TOP + self.inner_h() / 2.0;
        let _ = write!(
            s,
            r#"<rect class="frame" x="{LEFT}" y="{TOP}" width="{:.1}" height="{:.1}"/><text class="axis-label y-label" x="14" y="{cy:.1}" text-anchor="middle" transform="rotate(-90 14 {cy:.1})">{}</text>"#,
            self.inner_w(),
            self.inner_h(),
            esc(y_label)
        );
    }

    fn failure(&self, s: &mut String, m: &Marker) {
        if !(m.time_s >= self.x[0] && m.time_s <= self.x[1]) {
            return;
        }
        let x = self.px(m.time_s);
        let _ = write!(
            s,
            r#"<g class="failure-marker" data-t="{:?}"><line x1="{x:.1}" x2="{x:.1}" y1="{TOP}" y2="{:.1}"/><text x="{:.1}" y="{:.1}">failure at {} s<title>{}</title></text></g>"#,
            m.time_s,
            TOP + self.inner_h(),
            x + 3.0,
            TOP + 12.0,
            short(m.time_s),
            esc(&m.label)
        );
    }

    fn legend(&self, s: &mut String, entries: &[(String, String)]) {
        // Right-aligned in the row under the title; each entry's width from its text length,
        // which is close enough for the page's sans-serif at 11 px.
        let mut x = WIDTH - RIGHT;
        let mut parts = Vec::new();
        for (class, text) in entries.iter().rev() {
            let w = 22.0 + 6.2 * text.chars().count() as f64;
            x -= w;
            parts.push(format!(
                r#"<g class="legend-entry"><line class="{class}" x1="{:.1}" x2="{:.1}" y1="28" y2="28"/><text class="legend" x="{:.1}" y="32">{}</text></g>"#,
                x,
                x + 16.0,
                x + 19.0,
                esc(text)
            ));
        }
        for p in parts.iter().rev() {
            s.push_str(p);
        }
    }
}

fn series_path(s: &mut String, frame: &Frame, series: &Series, k: usize) {
    let keep = decimate(&series.t, &series.v, frame.x, frame.inner_w());
    let mut d = String::new();
    let mut ts = String::new();
    let mut vs = String::new();
    let mut pen_down = false;
    for &i in &keep {
        let (t, v) = (series.t[i], series.v[i]);
        if !v.is_finite() {
            pen_down = false;
            continue;
        }
        let (x, y) = (frame.px(t), frame.py(v));
        let _ = write!(d, "{}{x:.1} {y:.1}", if pen_down { "L" } else { "M" });
        pen_down = true;
        let sep = if ts.is_empty() { "" } else { " " };
        let _ = write!(ts, "{sep}{t:?}");
        let _ = write!(vs, "{sep}{v:?}");
    }
    let _ = write!(
        s,
        r#"<path class="series c{} {}" data-series="{k}" data-name="{}" d="{d}" data-t="{ts}" data-v="{vs}"/>"#,
        series.colour,
        series.style.class(),
        esc(&series.name)
    );
}

/// Indices of the samples drawn: all of them when they fit, else per bucket of
/// [`COLUMN_PX`] pixels the first, min, max and last (in time order). Samples outside the
/// x range are dropped.
pub fn decimate(t: &[f64], v: &[f64], x: [f64; 2], width_px: f64) -> Vec<usize> {
    let inside: Vec<usize> = (0..t.len().min(v.len()))
        .filter(|&i| t[i] >= x[0] && t[i] <= x[1])
        .collect();
    let buckets = (width_px / COLUMN_PX).ceil().max(1.0) as usize;
    if inside.len() <= buckets * PER_COLUMN {
        return inside;
    }
    let mut out = Vec::with_capacity(buckets * PER_COLUMN);
    let scale = buckets as f64 / (x[1] - x[0]);
    let mut start = 0;
    while start < inside.len() {
        let b = ((t[inside[start]] - x[0]) * scale).floor() as i64;
        let mut end = start;
        while end < inside.len() && ((t[inside[end]] - x[0]) * scale).floor() as i64 == b {
            end += 1;
        }
        let chunk = &inside[start..end];
        let mut pick = vec![chunk[0], chunk[chunk.len() - 1]];
        // A NaN in the bucket is kept so the line breaks where the data does.
        if let Some(&n) = chunk.iter().find(|&&i| v[i].is_nan()) {
            pick.push(n);
        }
        let finite = chunk.iter().copied().filter(|&i| v[i].is_finite());
        if let Some(lo) = finite.clone().min_by(|&a, &b| v[a].total_cmp(&v[b])) {
            pick.push(lo);
        }
        if let Some(hi) = finite.max_by(|&a, &b| v[a].total_cmp(&v[b])) {
            pick.push(hi);
        }
        pick.sort_unstable();
        pick.dedup();
        out.extend(pick);
        start = end;
    }
    out
}

fn span(values: impl Iterator<Item = f64>) -> Option<[f64; 2]> {
    values.fold(None, |acc, v| match acc {
        None => Some([v, v]),
        Some([a, b]) => Some([a.min(v), b.max(v)]),
    })
}

/// A span with room: a flat signal gets ±1 (or ±10 %) so it is drawn mid-plot.
fn widen([a, b]: [f64; 2]) -> [f64; 2] {
    if b > a {
        [a, b]
    } else if a == 0.0 {
        [-1.0, 1.0]
    } else {
        let d = a.abs() * 0.1;
        [a - d, a + d]
    }
}

/// The span rounded out to tick steps, with 5 % headroom.
fn nice_span(s: [f64; 2]) -> [f64; 2] {
    let [a, b] = widen(s);
    let pad = (b - a) * 0.05;
    let step = tick_step(b - a + 2.0 * pad);
    [
        ((a - pad) / step).floor() * step,
        ((b + pad) / step).ceil() * step,
    ]
}

fn tick_step(range: f64) -> f64 {
    let raw = range / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f < 1.5 {
        1.0
    } else if f < 3.0 {
        2.0
    } else if f < 7.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn ticks([a, b]: [f64; 2]) -> Vec<f64> {
    let step = tick_step(b - a);
    let first = (a / step).ceil() as i64;
    let last = (b / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick or tooltip number: at most 4 significant digits, no `-0`.
pub fn short(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let s = if v.abs() >= 1e5 || v.abs() < 1e-3 {
        format!("{v:.2e}")
    } else {
        let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
        let s = format!("{v:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    s
}

/// Escapes text for SVG and HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The style inside every SVG, so a figure file looks as it does in the page.
const SVG_STYLE: &str =
    "text{font:11px sans-serif;fill:#222}.title{font-weight:bold;font-size:12px}\
.bg{fill:#fff}.frame{fill:none;stroke:#444}.grid{stroke:#e4e4e4}.tick{fill:#555}\
.axis-label{font-size:12px}path.series{fill:none;stroke-width:1.3}\
.reference{stroke-dasharray:6 3}.command{stroke-dasharray:2 2}\
.c0{stroke:#1f77b4;fill:#1f77b4}.c1{stroke:#d62728;fill:#d62728}.c2{stroke:#2ca02c;fill:#2ca02c}\
.c3{stroke:#9467bd;fill:#9467bd}.c4{stroke:#ff7f0e;fill:#ff7f0e}.c5{stroke:#8c564b;fill:#8c564b}\
.c6{stroke:#17becf;fill:#17becf}.c7{stroke:#7f7f7f;fill:#7f7f7f}\
path.series.c0,path.series.c1,path.series.c2,path.series.c3,path.series.c4,path.series.c5,\
path.series.c6,path.series.c7{fill:none}\
.swatch{stroke-width:8}.band-front{fill:#1f77b4;stroke:#1f77b4;opacity:.10}\
.band-rear{fill:#d62728;stroke:#d62728;opacity:.10}\
.limit{stroke:#000;stroke-dasharray:4 4}.limit-label{fill:#000}\
.failure-marker line{stroke:#c00;stroke-width:2}.failure-marker text{fill:#c00;font-weight:bold}\
.bar{stroke:none}.dot{stroke:#fff;stroke-width:.5}";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_ends() {
        let t: Vec<f64> = (0..10_000).map(|i| i as f64 * 1e-3).collect();
        let mut v: Vec<f64> = t.iter().map(|t| (t * 3.0).sin()).collect();
        v[5_000] = 42.0;
        let keep = decimate(&t, &v, [0.0, 10.0], 600.0);
        assert!(keep.len() <= 300 * 4, "{}", keep.len());
        assert!(keep.contains(&5_000) && keep.contains(&0) && keep.contains(&9_999));
        assert!(keep.windows(2).all(|w| w[0] < w[1]));
        // Short series are drawn whole.
        assert_eq!(
            decimate(&t[..100], &v[..100], [0.0, 10.0], 600.0).len(),
            100
        );
    }

    #[test]
    fn ticks_are_round_and_inside() {
        assert_eq!(
            ticks([0.0, 15.0]),
            [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0]
        );
        let s = nice_span([-33.5, 33.5]);
        assert!(s[0] <= -33.5 && s[1] >= 33.5);
        assert_eq!(short(0.30000000000000004), "0.3");
        assert_eq!(short(-12.5), "-12.5");
    }

    #[test]
    fn a_time_plot_has_labels_its_data_and_the_failure() {
        let t = [0.0, 0.5, 1.0];
        let p = TimePlot::new("p", "P", "z (m)").line(
            "a.z",
            &t,
            &[1.0, 2.5, f64::NAN],
            Style::Actual,
            0,
        );
        let m = Marker {
            time_s: 0.5,
            label: "x".into(),
        };
        let svg = p.svg(Some(&m));
        assert!(svg.contains(">time (s)</text>") && svg.contains(">z (m)</text>"));
        assert!(
            svg.contains(r#"data-t="0.0 0.5" data-v="1.0 2.5""#),
            "{svg}"
        );
        assert!(svg.contains(r#"class="failure-marker" data-t="0.5""#));
    }
}
