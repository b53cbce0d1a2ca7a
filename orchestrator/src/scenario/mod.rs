//! Scenario files (TOML): what a run needs beyond the SSP system. A user tries a new course
//! by editing one of these.
//!
//! ```toml
//! system = "a1_jumping"          # SSP folder, .ssd or .ssp, relative to this file
//! stop_time = 12                 # s; exact: 12, 12.5, "1/30" all work
//! # start_time = 0
//!
//! [course]                       # the stepping stones, metres (see `course`)
//! distances = [0.67, 0.78]       # stone-to-stone, one per jump
//! heights = [-0.04, 0.0]         # optional: landing stones' tops relative to the first
//! # stone_length = 0.5           # first_stone_length / last_stone_length = 1.0
//! # foot_spacing = 0.366
//! # blocks = [{ x = 0.1, length = 0.15, height = 0.05 }]  # boxes on stones, plant only
//! # plant = "Plant"              # gets the stones with heights
//! # known_to = ["Tracker"]       # get the stones without heights
//!
//! [payload]                      # on the plant only: the controller does not know it
//! mass = 2.0                     # kg; x, z (m, trunk frame) default 0
//!
//! [components.MPC]
//! period = "1/30"                # overrides the system's annotation
//! # fmu = "other.fmu"            # like --replace
//!
//! [[connections]]                # options on connections of the system
//! from = "MPC.f_front_z"
//! to = "Tracker.f_front_z"
//! latency = "0.005"              # s; or delay = true (one period of the source)
//!
//! [parameters.Plant]
//! friction = 0.8
//! "stone[0].x" = -0.75
//!
//! [log]
//! period = "1/1000"              # default: the fastest component's period
//! decimation = 10                # keep every 10th row
//! variables = { Plant = ["base_*", "foot_*"], MPC = ["*"] }
//!
//! [evaluate]                     # which components play which role (these are defaults)
//! plant = "Plant"
//! tracker = "Tracker"
//! mpc = "MPC"
//! ```
//!
//! Unknown fields are errors, and every error names the file, the line and the field.

pub mod course;

use std::collections::BTreeMap;
use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

pub use course::Course;

use crate::origin::{line_of, Origin};
use crate::time::Rational;
use crate::value::Literal;

/// An error in a scenario file.
#[derive(Debug, thiserror::Error)]
#[error("{}:{}: {}{message}", file.display(), line.map_or("?".to_string(), |l| l.to_string()), field.as_ref().map(|f| format!("field `{f}`: ")).unwrap_or_default())]
pub struct ScenarioError {
    pub file: PathBuf,
    pub line: Option<usize>,
    pub field: Option<String>,
    pub message: String,
}

/// A scenario, checked and with exact times.
#[derive(Clone, Debug)]
pub struct Scenario {
    pub file: PathBuf,
    /// The file's text, kept for run.json.
    pub text: String,
    /// The system, resolved against the scenario's folder.
    pub system: PathBuf,
    pub start_time: Option<Rational>,
    pub stop_time: Option<Rational>,
    pub course: Option<CourseSpec>,
    pub payload: Option<Payload>,
    pub components: BTreeMap<String, ComponentOverride>,
    pub connections: Vec<ConnectionOption>,
    /// (component, variable, value, origin), in file order per component.
    pub parameters: Vec<(String, String, Literal, Origin)>,
    pub log: LogSpec,
    pub roles: Roles,
}

#[derive(Clone, Debug)]
pub struct CourseSpec {
    pub course: Course,
    pub plant: String,
    pub known_to: Vec<String>,
    pub origin: Origin,
}

#[derive(Clone, Debug)]
pub struct Payload {
    pub mass: f64,
    pub x: f64,
    pub z: f64,
    pub component: String,
    pub origin: Origin,
}

#[derive(Clone, Debug, Default)]
pub struct ComponentOverride {
    pub period: Option<(Rational, Origin)>,
    pub fmu: Option<(PathBuf, Origin)>,
}

#[derive(Clone, Debug)]
pub struct ConnectionOption {
    pub from: (String, String),
    pub to: (String, String),
    pub delay: bool,
    pub latency: Option<Rational>,
    pub origin: Origin,
}

/// Which variables go to the CSV, how often.
#[derive(Clone, Debug, Default)]
pub struct LogSpec {
    pub period: Option<(Rational, Origin)>,
    pub decimation: u32,
    /// (component, name or glob, origin).
    pub variables: Vec<(String, String, Origin)>,
}

/// The components the evaluation reads, by role.
#[derive(Clone, Debug)]
pub struct Roles {
    pub plant: String,
    pub tracker: String,
    pub mpc: String,
}

impl Default for Roles {
    fn default() -> Roles {
        Roles {
            plant: "Plant".into(),
            tracker: "Tracker".into(),
            mpc: "MPC".into(),
        }
    }
}

// ---- the file's shape ---------------------------------------------------------------------

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    system: Spanned<String>,
    stop_time: Option<Spanned<TimeLit>>,
    start_time: Option<Spanned<TimeLit>>,
    course: Option<Spanned<CourseFile>>,
    payload: Option<Spanned<PayloadFile>>,
    #[serde(default)]
    components: BTreeMap<String, ComponentFile>,
    #[serde(default)]
    connections: Vec<Spanned<ConnectionFile>>,
    #[serde(default)]
    parameters: BTreeMap<String, BTreeMap<String, Spanned<ParamLit>>>,
    log: Option<LogFile>,
    evaluate: Option<RolesFile>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum TimeLit {
    Int(i64),
    Float(f64),
    Text(String),
}

#[derive(Deserialize)]
#[serde(untagged)]
enum ParamLit {
    Bool(bool),
    Int(i64),
    Float(f64),
    Text(String),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CourseFile {
    distances: Vec<f64>,
    #[serde(default)]
    heights: Vec<f64>,
    stone_length: Option<f64>,
    first_stone_length: Option<f64>,
    last_stone_length: Option<f64>,
    foot_spacing: Option<f64>,
    #[serde(default)]
    blocks: Vec<BlockFile>,
    plant: Option<String>,
    known_to: Option<Vec<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BlockFile {
    x: f64,
    length: f64,
    height: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PayloadFile {
    mass: f64,
    #[serde(default)]
    x: f64,
    #[serde(default)]
    z: f64,
    component: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ComponentFile {
    period: Option<Spanned<TimeLit>>,
    fmu: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ConnectionFile {
    from: Spanned<String>,
    to: Spanned<String>,
    #[serde(default)]
    delay: bool,
    latency: Option<Spanned<TimeLit>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LogFile {
    period: Option<Spanned<TimeLit>>,
    decimation: Option<Spanned<i64>>,
    #[serde(default)]
    variables: BTreeMap<String, Spanned<Vec<String>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RolesFile {
    plant: Option<String>,
    tracker: Option<String>,
    mpc: Option<String>,
}

// ---- loading ------------------------------------------------------------------------------

struct Ctx<'a> {
    file: &'a Path,
    text: &'a str,
}

impl Ctx<'_> {
    fn line(&self, span: &Range<usize>) -> usize {
        line_of(self.text, span.start)
    }

    fn err(&self, span: &Range<usize>, field: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError {
            file: self.file.to_path_buf(),
            line: Some(self.line(span)),
            field: Some(field.to_string()),
            message: message.into(),
        }
    }

    fn origin(&self, span: &Range<usize>, field: &str) -> Origin {
        Origin::file(self.file, Some(self.line(span)), field)
    }

    fn time(&self, v: &Spanned<TimeLit>, field: &str) -> Result<Rational, ScenarioError> {
        let r = match v.get_ref() {
            TimeLit::Int(i) => u64::try_from(*i)
                .map(Rational::integer)
                .map_err(|_| format!("{i} is negative")),
            TimeLit::Float(x) => Rational::from_f64_decimal(*x).map_err(|e| e.to_string()),
            TimeLit::Text(s) => Rational::parse(s).map_err(|e| e.to_string()),
        };
        r.map_err(|m| self.err(&v.span(), field, m))
    }

    fn period(&self, v: &Spanned<TimeLit>, field: &str) -> Result<Rational, ScenarioError> {
        let r = self.time(v, field)?;
        if r.is_zero() {
            return Err(self.err(&v.span(), field, "a period must be > 0"));
        }
        Ok(r)
    }
}

/// The dotted name of the field at byte `offset` (the key of its line, under the last table
/// header above it), for parse errors whose span points at a key or a value.
fn field_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = &text[line_start..line_end];
    let clean = |s: &str| s.trim().trim_matches('"').to_string();
    let table = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|l| clean(l.trim_start_matches('[').split(']').next().unwrap_or("")));
    let key = if line.trim_start().starts_with('[') {
        return Some(clean(
            line.trim().trim_start_matches('[').split(']').next()?,
        ));
    } else if let Some(eq) = line.find('=') {
        clean(&line[..eq])
    } else {
        return table;
    };
    if key.is_empty() {
        return table;
    }
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key,
    })
}

/// `"Comp.var"` split at the first dot (variable names may hold dots, component names not).
pub fn split_variable(s: &str) -> Option<(String, String)> {
    let (c, v) = s.split_once('.')?;
    if c.is_empty() || v.is_empty() {
        return None;
    }
    Some((c.to_string(), v.to_string()))
}

impl Scenario {
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let whole = |message: String| ScenarioError {
            file: path.to_path_buf(),
            line: None,
            field: None,
            message,
        };
        let text = fs::read_to_string(path).map_err(|e| whole(format!("cannot read: {e}")))?;
        Scenario::parse(path, text)
    }

    /// Parses scenario text as if read from `path` (relative paths resolve against its folder).
    pub fn parse(path: &Path, text: String) -> Result<Scenario, ScenarioError> {
        let cx = Ctx {
            file: path,
            text: &text,
        };
        let file: File = toml::from_str(&text).map_err(|e| {
            let span = e.span();
            let field = span.as_ref().and_then(|s| field_at(&text, s.start));
            ScenarioError {
                file: path.to_path_buf(),
                line: span.map(|s| line_of(&text, s.start)),
                field,
                message: e.message().to_string(),
            }
        })?;
        let base = path.parent().unwrap_or(Path::new("."));

        let system = base.join(file.system.get_ref());
        let stop_time = file
            .stop_time
            .as_ref()
            .map(|v| cx.time(v, "stop_time"))
            .transpose()?;
        let start_time = file
            .start_time
            .as_ref()
            .map(|v| cx.time(v, "start_time"))
            .transpose()?;

        let course = match &file.course {
            None => None,
            Some(c) => {
                let span = c.span();
                let c = c.get_ref();
                let course = Course {
                    distances: c.distances.clone(),
                    heights: c.heights.clone(),
                    stone_length: c.stone_length.unwrap_or(course::STONE_LENGTH),
                    first_stone_length: c.first_stone_length.unwrap_or(course::END_STONE_LENGTH),
                    last_stone_length: c.last_stone_length.unwrap_or(course::END_STONE_LENGTH),
                    foot_spacing: c.foot_spacing.unwrap_or(course::FOOT_SPACING),
                    blocks: c
                        .blocks
                        .iter()
                        .map(|b| course::Block {
                            x: b.x,
                            length: b.length,
                            height: b.height,
                        })
                        .collect(),
                };
                course.check().map_err(|m| {
                    let (field, message) = m.split_once(": ").unwrap_or(("", &m));
                    cx.err(&span, &format!("course.{field}"), message)
                })?;
                Some(CourseSpec {
                    course,
                    plant: c.plant.clone().unwrap_or_else(|| "Plant".into()),
                    known_to: c.known_to.clone().unwrap_or_else(|| vec!["Tracker".into()]),
                    origin: cx.origin(&span, "course"),
                })
            }
        };

        let payload = match &file.payload {
            None => None,
            Some(p) => {
                let span = p.span();
                let p = p.get_ref();
                if !(p.mass.is_finite() && p.mass >= 0.0) {
                    return Err(cx.err(&span, "payload.mass", format!("{} is not a mass", p.mass)));
                }
                Some(Payload {
                    mass: p.mass,
                    x: p.x,
                    z: p.z,
                    component: p.component.clone().unwrap_or_else(|| "Plant".into()),
                    origin: cx.origin(&span, "payload"),
                })
            }
        };

        let mut components = BTreeMap::new();
        for (name, c) in &file.components {
            let period = c
                .period
                .as_ref()
                .map(|v| {
                    let field = format!("components.{name}.period");
                    Ok::<_, ScenarioError>((cx.period(v, &field)?, cx.origin(&v.span(), &field)))
                })
                .transpose()?;
            let fmu = c.fmu.as_ref().map(|f| {
                (
                    base.join(f.get_ref()),
                    cx.origin(&f.span(), &format!("components.{name}.fmu")),
                )
            });
            components.insert(name.clone(), ComponentOverride { period, fmu });
        }

        let mut connections = Vec::new();
        for (i, c) in file.connections.iter().enumerate() {
            let span = c.span();
            let c = c.get_ref();
            let end = |v: &Spanned<String>, key: &str| {
                split_variable(v.get_ref()).ok_or_else(|| {
                    cx.err(
                        &v.span(),
                        &format!("connections[{i}].{key}"),
                        format!("{:?} is not COMPONENT.VARIABLE", v.get_ref()),
                    )
                })
            };
            let latency = c
                .latency
                .as_ref()
                .map(|v| cx.time(v, &format!("connections[{i}].latency")))
                .transpose()?;
            connections.push(ConnectionOption {
                from: end(&c.from, "from")?,
                to: end(&c.to, "to")?,
                delay: c.delay,
                latency,
                origin: cx.origin(&span, &format!("connections[{i}]")),
            });
        }

        let mut parameters = Vec::new();
        for (component, vars) in &file.parameters {
            for (var, v) in vars {
                let literal = match v.get_ref() {
                    ParamLit::Bool(b) => Literal::Bool(*b),
                    ParamLit::Int(i) => Literal::Int(*i),
                    ParamLit::Float(x) => Literal::Float(*x),
                    ParamLit::Text(s) => Literal::Text(s.clone()),
                };
                parameters.push((
                    component.clone(),
                    var.clone(),
                    literal,
                    cx.origin(&v.span(), &format!("parameters.{component}.{var}")),
                ));
            }
        }

        let mut log = LogSpec {
            decimation: 1,
            ..LogSpec::default()
        };
        if let Some(l) = &file.log {
            if let Some(p) = &l.period {
                log.period = Some((
                    cx.period(p, "log.period")?,
                    cx.origin(&p.span(), "log.period"),
                ));
            }
            if let Some(d) = &l.decimation {
                log.decimation = u32::try_from(*d.get_ref())
                    .ok()
                    .filter(|d| *d > 0)
                    .ok_or_else(|| {
                        cx.err(&d.span(), "log.decimation", "must be a whole number >= 1")
                    })?;
            }
            for (component, patterns) in &l.variables {
                let origin = cx.origin(&patterns.span(), &format!("log.variables.{component}"));
                for p in patterns.get_ref() {
                    log.variables
                        .push((component.clone(), p.clone(), origin.clone()));
                }
            }
        }

        let mut roles = Roles::default();
        if let Some(r) = &file.evaluate {
            if let Some(p) = &r.plant {
                roles.plant = p.clone();
            }
            if let Some(t) = &r.tracker {
                roles.tracker = t.clone();
            }
            if let Some(m) = &r.mpc {
                roles.mpc = m.clone();
            }
        }

        Ok(Scenario {
            file: path.to_path_buf(),
            system,
            start_time,
            stop_time,
            course,
            payload,
            components,
            connections,
            parameters,
            log,
            roles,
            text,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        Scenario::parse(Path::new("/x/s.toml"), text.to_string())
    }

    #[test]
    fn a_full_scenario_parses_with_exact_times() {
        let s = parse(
            r#"
system = "sys"
stop_time = 10.5
[course]
distances = [0.67, 0.78]
heights = [0.01, -0.02]
[payload]
mass = 2.0
[components.MPC]
period = "1/30"
[[connections]]
from = "MPC.f"
to = "Tracker.f"
latency = 0.005
[parameters.Plant]
k = 2
"stone[0].x" = -0.5
flag = true
[log]
period = 0.01
decimation = 2
variables = { Plant = ["x*"] }
"#,
        )
        .unwrap();
        assert_eq!(s.system, Path::new("/x/sys"));
        assert_eq!(s.stop_time, Rational::parse("10.5").ok());
        assert_eq!(
            s.components["MPC"].period.as_ref().unwrap().0,
            Rational::new(1, 30).unwrap()
        );
        assert_eq!(s.connections[0].latency, Rational::parse("0.005").ok());
        assert_eq!(s.course.as_ref().unwrap().course.jumps(), 2);
        assert_eq!(s.payload.as_ref().unwrap().mass, 2.0);
        assert_eq!(s.parameters.len(), 3);
        assert_eq!(s.log.decimation, 2);
        assert_eq!(
            s.log.period.as_ref().unwrap().0,
            Rational::new(1, 100).unwrap()
        );
        let origin = s
            .parameters
            .iter()
            .find(|p| p.1 == "k")
            .unwrap()
            .3
            .to_string();
        assert!(origin.starts_with("/x/s.toml:16"), "{origin}");
    }

    #[test]
    fn errors_name_file_line_and_field() {
        let e = parse("system = \"s\"\n\n[course]\ndistnces = [1.0]\n").unwrap_err();
        let m = e.to_string();
        assert_eq!(e.line, Some(4), "{m}");
        assert!(m.starts_with("/x/s.toml:4: field `course.distnces`"), "{m}");

        // A value of the wrong type: the field is the key, not the value.
        let e = parse("system = \"s\"\n[log]\ndecimation = \"x\"\n").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert_eq!(e.field.as_deref(), Some("log.decimation"), "{e}");

        let e = parse("system = \"s\"\n[components.M]\nperiod = \"1/0\"\n").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert_eq!(e.field.as_deref(), Some("components.M.period"));

        let e = parse("system = \"s\"\n[course]\ndistances = [0.7, 0.2]\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("course.distances[1]"), "{e}");

        let e = parse("system = \"s\"\n[log]\ndecimation = 0\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("log.decimation"));
        assert_eq!(e.line, Some(3));

        let e = parse("system = \"s\"\nstop_time = \"ten\"\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("stop_time"));
        assert_eq!(e.line, Some(2));
    }
}
