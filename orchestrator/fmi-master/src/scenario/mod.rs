//! Scenario files (TOML): what a run needs beyond the SSP system. A user tries a new course
//! by editing one of these.
//!
//! ```toml
//! system = "loop"                # SSP folder, .ssd or .ssp, relative to this file
//! stop_time = 12                 # s; exact: 12, 12.5, "1/30" all work
//! # start_time = 0
//!
//! [components.Controller]
//! period = "1/30"                # overrides the system's annotation
//! # fmu = "other.fmu"            # like --replace
//!
//! [[connections]]                # options on connections of the system
//! from = "Controller.u"
//! to = "Plant.u"
//! latency = "0.005"              # s; or delay = true (one period of the source)
//!
//! [parameters.Plant]
//! friction = 0.8
//! "joint[0].q0" = -0.75
//!
//! [log]
//! period = "1/1000"              # default: the fastest component's period
//! decimation = 10                # keep every 10th row
//! variables = { Plant = ["base_*", "joint*"], Controller = ["*"] }
//!
//! # [course] ...                 # any other table belongs to a task (see `task`), which
//! #                              # turns it into parameter bindings and an evaluation
//! ```
//!
//! Unknown fields are errors, and every error names the file, the line and the field.

use std::collections::BTreeMap;
use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::origin::{line_of, Origin};
use crate::task::{ScenarioSource, Task, TaskSetup};
use crate::time::Rational;
use crate::value::Literal;

/// An error in a scenario file.
#[derive(Debug, thiserror::Error)]
#[error("{}:{}: {}{message}", file.display(), line.map_or("?".to_string(), |l| l.to_string()), field.as_ref().map(|f| format!("field `{f}`: ")).unwrap_or_default())]
pub struct ScenarioError {
    /// The file.
    pub file: PathBuf,
    /// The line (1-based), when the error has one.
    pub line: Option<usize>,
    /// The dotted field, e.g. `log.decimation`.
    pub field: Option<String>,
    /// What is wrong.
    pub message: String,
}

/// A scenario, checked and with exact times.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The scenario file.
    pub file: PathBuf,
    /// The file's text, kept for run.json.
    pub text: String,
    /// The system, resolved against the scenario's folder.
    pub system: PathBuf,
    /// `start_time` (s), replacing the SSP's.
    pub start_time: Option<Rational>,
    /// `stop_time` (s), replacing the SSP's.
    pub stop_time: Option<Rational>,
    /// `[components.NAME]`.
    pub components: BTreeMap<String, ComponentOverride>,
    /// `[[connections]]`.
    pub connections: Vec<ConnectionOption>,
    /// (component, variable, value, origin), in file order per component.
    pub parameters: Vec<(String, String, Literal, Origin)>,
    /// `[log]`.
    pub log: LogSpec,
    /// What each task made of its sections, in the order the tasks were given.
    pub tasks: Vec<(&'static str, TaskSetup)>,
}

/// `[components.NAME]`: what a scenario changes about a component.
#[derive(Clone, Debug, Default)]
pub struct ComponentOverride {
    /// Its communication period (s), replacing the SSP's annotation.
    pub period: Option<(Rational, Origin)>,
    /// Another FMU with the same interface (like `--replace`).
    pub fmu: Option<(PathBuf, Origin)>,
}

/// `[[connections]]`: options on a connection of the system.
#[derive(Clone, Debug)]
pub struct ConnectionOption {
    /// (component, variable) of the source.
    pub from: (String, String),
    /// (component, variable) of the destination.
    pub to: (String, String),
    /// A delay of one period of the source.
    pub delay: bool,
    /// A latency (s).
    pub latency: Option<Rational>,
    /// Where it is written.
    pub origin: Origin,
}

/// Which variables go to the CSV, how often.
#[derive(Clone, Debug, Default)]
pub struct LogSpec {
    /// The output period (s); default the fastest component's.
    pub period: Option<(Rational, Origin)>,
    /// Keep every n-th output row (>= 1).
    pub decimation: u32,
    /// (component, name or glob, origin).
    pub variables: Vec<(String, String, Origin)>,
}

// ---- the file's shape ---------------------------------------------------------------------

/// The generic tables. Not `deny_unknown_fields`: the top-level keys are checked against
/// these and the tasks' sections first ([`check_keys`]), and a task's tables are its own.
#[derive(Deserialize)]
struct File {
    system: Spanned<String>,
    stop_time: Option<Spanned<TimeLit>>,
    start_time: Option<Spanned<TimeLit>>,
    #[serde(default)]
    components: BTreeMap<String, ComponentFile>,
    #[serde(default)]
    connections: Vec<Spanned<ConnectionFile>>,
    #[serde(default)]
    parameters: BTreeMap<String, BTreeMap<String, Spanned<ParamLit>>>,
    log: Option<LogFile>,
}

/// The generic top-level keys, in the order the error message lists them.
const KEYS: [&str; 7] = [
    "system",
    "stop_time",
    "start_time",
    "components",
    "connections",
    "parameters",
    "log",
];

#[derive(Deserialize)]
#[serde(
    untagged,
    expecting = "a time in seconds: a number (10, 2.5) or a string holding a decimal or a \
                 fraction (\"0.001\", \"1/30\")"
)]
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
        Ok(self.component_period(v, field)?.0)
    }

    /// A component's period and where it was written; a rounded decimal such as
    /// `0.0333333333333333` is read as its fraction (see [`Rational::parse_period`]) and the
    /// origin says so.
    fn component_period(
        &self,
        v: &Spanned<TimeLit>,
        field: &str,
    ) -> Result<(Rational, Origin), ScenarioError> {
        let parsed = match v.get_ref() {
            TimeLit::Int(_) => self.time(v, field).map(|r| (r, None))?,
            TimeLit::Float(x) => Rational::parse_period(&format!("{x}"))
                .map_err(|e| self.err(&v.span(), field, e.to_string()))?,
            TimeLit::Text(s) => {
                Rational::parse_period(s).map_err(|e| self.err(&v.span(), field, e.to_string()))?
            }
        };
        let (r, note) = parsed;
        if r.is_zero() {
            return Err(self.err(&v.span(), field, "a period must be > 0"));
        }
        let origin = match note {
            None => self.origin(&v.span(), field),
            Some(note) => self.origin(&v.span(), &format!("{field}: {note}")),
        };
        Ok((r, origin))
    }
}

/// The dotted name of the field at byte `offset` (the key of its line, under the last table
/// header above it), for parse errors whose span points at a key or a value.
pub(crate) fn field_at(text: &str, offset: usize) -> Option<String> {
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

/// For a "missing field" error whose span starts at `offset`: the line of the table that
/// lacks the field and the table's dotted name (`None` for the top level, which starts at
/// line 1). A table header `[a.b]` / `[[a]]` names itself; an inline table names its key.
pub(crate) fn missing_table(text: &str, offset: usize) -> (usize, Option<String>) {
    let offset = offset.min(text.len());
    if offset == 0 && !text.trim_start().starts_with('[') {
        return (1, None);
    }
    (line_of(text, offset), field_at(text, offset))
}

/// `"Comp.var"` split at the first dot (variable names may hold dots, component names not).
pub fn split_variable(s: &str) -> Option<(String, String)> {
    let (c, v) = s.split_once('.')?;
    if c.is_empty() || v.is_empty() {
        return None;
    }
    Some((c.to_string(), v.to_string()))
}

fn whole_file(path: &Path, message: String) -> ScenarioError {
    ScenarioError {
        file: path.to_path_buf(),
        line: None,
        field: None,
        message,
    }
}

/// Refuses a top-level key that is neither generic nor a task's section, naming its line;
/// returns the keys present.
fn check_keys(
    path: &Path,
    text: &str,
    tasks: &[Task],
) -> Result<std::collections::BTreeSet<String>, ScenarioError> {
    let keys: BTreeMap<Spanned<String>, serde::de::IgnoredAny> =
        toml::from_str(text).map_err(|e| {
            let span = e.span();
            ScenarioError {
                file: path.to_path_buf(),
                line: span.as_ref().map(|s| line_of(text, s.start)),
                field: span.as_ref().and_then(|s| field_at(text, s.start)),
                message: e.message().to_string(),
            }
        })?;
    let mut present = std::collections::BTreeSet::new();
    for key in keys.keys() {
        let name = key.get_ref();
        let known = KEYS.contains(&name.as_str())
            || tasks.iter().any(|t| t.sections.contains(&name.as_str()));
        if !known {
            let expected: Vec<String> = KEYS
                .iter()
                .copied()
                .chain(tasks.iter().flat_map(|t| t.sections.iter().copied()))
                .map(|k| format!("`{k}`"))
                .collect();
            return Err(ScenarioError {
                file: path.to_path_buf(),
                line: Some(line_of(text, key.span().start)),
                field: Some(name.clone()),
                message: format!(
                    "unknown field `{name}`, expected one of {}",
                    expected.join(", ")
                ),
            });
        }
        present.insert(name.clone());
    }
    Ok(present)
}

impl Scenario {
    /// Reads a scenario; `tasks` are the tasks whose sections it may hold.
    pub fn load(path: &Path, tasks: &[Task]) -> Result<Scenario, ScenarioError> {
        let whole = |message: String| ScenarioError {
            file: path.to_path_buf(),
            line: None,
            field: None,
            message,
        };
        let text = fs::read_to_string(path).map_err(|e| whole(format!("cannot read: {e}")))?;
        Scenario::parse(path, text, tasks)
    }

    /// Parses scenario text as if read from `path` (relative paths resolve against its folder).
    pub fn parse(path: &Path, text: String, tasks: &[Task]) -> Result<Scenario, ScenarioError> {
        let cx = Ctx {
            file: path,
            text: &text,
        };
        let present = check_keys(path, &text, tasks)?;
        let file: File = toml::from_str(&text).map_err(|e| {
            // A missing key has no place in the file: toml's span is then the table that
            // lacks it (its `[header]`, an inline `{ ... }`, or 0..0 for the top level),
            // which is where to add it; the field named is that table, not the key that
            // happens to start there (which named an unrelated first key, `stop_time`).
            let missing = e.message().starts_with("missing field");
            let span = e.span();
            let (line, field) = match span {
                Some(s) if missing => {
                    let (line, table) = missing_table(&text, s.start);
                    (Some(line), table)
                }
                Some(s) => (Some(line_of(&text, s.start)), field_at(&text, s.start)),
                None => (None, None),
            };
            ScenarioError {
                file: path.to_path_buf(),
                line,
                field,
                message: if e.message() == "missing field `system`" {
                    "missing field `system`: name the SSP system to run (a folder, .ssd or \
                     .ssp), e.g. system = \"a1_jumping\""
                        .to_string()
                } else {
                    e.message().to_string()
                },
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

        let mut components = BTreeMap::new();
        for (name, c) in &file.components {
            let period = c
                .period
                .as_ref()
                .map(|v| {
                    let field = format!("components.{name}.period");
                    cx.component_period(v, &field)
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

        let source = ScenarioSource {
            file: path,
            text: &text,
        };
        let mut setups = Vec::new();
        let mut evaluator: Option<&'static str> = None;
        for task in tasks {
            if !task.sections.iter().any(|s| present.contains(*s)) {
                continue;
            }
            let setup = (task.load)(&source)?;
            if setup.evaluator.is_some() {
                if let Some(other) = evaluator {
                    return Err(whole_file(
                        path,
                        format!(
                            "both the {other} and the {} task would evaluate this run; a \
                             scenario takes the sections of one evaluating task",
                            task.name
                        ),
                    ));
                }
                evaluator = Some(task.name);
            }
            setups.push((task.name, setup));
        }

        Ok(Scenario {
            file: path.to_path_buf(),
            system,
            start_time,
            stop_time,
            components,
            connections,
            parameters,
            log,
            tasks: setups,
            text,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::{ParameterSpec, VarRef};
    use crate::task::TaskSetup;
    use crate::value::Literal;

    /// A task owning `[gain]`: `k` becomes the parameter `Plant.k`.
    fn gain_task(source: &ScenarioSource<'_>) -> Result<TaskSetup, ScenarioError> {
        #[derive(Deserialize)]
        struct File {
            gain: Spanned<Gain>,
        }
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Gain {
            k: f64,
        }
        let f: File = source.parse()?;
        let span = f.gain.span();
        if f.gain.get_ref().k < 0.0 {
            return Err(source.error(&span, "gain.k", "must be >= 0"));
        }
        Ok(TaskSetup {
            bindings: vec![ParameterSpec {
                target: VarRef {
                    component: "Plant".into(),
                    variable: "k".into(),
                },
                value: Literal::Float(f.gain.get_ref().k),
                origin: source.origin(&span, "gain"),
            }],
            evaluator: None,
        })
    }

    const GAIN: Task = Task {
        name: "gain",
        sections: &["gain"],
        load: gain_task,
    };

    fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        Scenario::parse(Path::new("/x/s.toml"), text.to_string(), &[GAIN])
    }

    #[test]
    fn a_missing_system_is_named_without_blaming_another_field() {
        let e = parse("stop_time = 10\n").expect_err("refused");
        let text = e.to_string();
        assert!(text.contains("missing field `system`"), "{text}");
        assert!(!text.contains("stop_time"), "{text}");
    }

    #[test]
    fn a_missing_field_names_the_line_of_the_table_that_lacks_it() {
        let cases: &[(&str, &str)] = &[
            // The top level starts at line 1, whatever its first key is.
            (
                "# note\nstop_time = 10\n",
                "/x/s.toml:1: missing field `system`",
            ),
            (
                "system = \"s\"\n\n[[connections]]\nfrom = \"A.y\"\n",
                "/x/s.toml:3: field `connections`: missing field `to`",
            ),
            (
                "system = \"s\"\nstop_time = 1\nconnections = [{ from = \"A.y\" }]\n",
                "/x/s.toml:3: field `connections`: missing field `to`",
            ),
            // A task's section, read by the task through ScenarioSource::parse.
            (
                "system = \"s\"\nstop_time = 1\n\n[gain]\n",
                "/x/s.toml:4: field `gain`: missing field `k`",
            ),
        ];
        for (text, expected) in cases {
            let e = parse(text).expect_err(text).to_string();
            assert!(
                e.starts_with(expected),
                "{text:?}:\n got  {e}\n want {expected}"
            );
        }
    }

    #[test]
    fn a_time_of_the_wrong_type_says_which_forms_are_accepted() {
        let e = parse("system = \"s\"\nstop_time = true\n").expect_err("refused");
        let text = e.to_string();
        assert!(text.contains("/x/s.toml:2"), "{text}");
        assert!(text.contains("\"1/30\""), "{text}");
        assert!(!text.contains("untagged"), "{text}");
    }

    #[test]
    fn a_full_scenario_parses_with_exact_times() {
        let s = parse(
            r#"
system = "sys"
stop_time = 10.5
[gain]
k = 2.0
[components.MPC]
period = "1/30"
[[connections]]
from = "MPC.f"
to = "Plant.f"
latency = 0.005

[parameters.Plant]
k = 2
"joint[0].x" = -0.5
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
        let (task, setup) = &s.tasks[0];
        assert_eq!(*task, "gain");
        assert_eq!(setup.bindings[0].value, Literal::Float(2.0));
        assert!(setup.bindings[0]
            .origin
            .to_string()
            .starts_with("/x/s.toml:4"));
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
        assert!(origin.starts_with("/x/s.toml:14"), "{origin}");
    }

    #[test]
    fn a_scenario_without_task_sections_has_no_task() {
        let s = parse("system = \"s\"\nstop_time = 1\n").unwrap();
        assert!(s.tasks.is_empty());
    }

    #[test]
    fn errors_name_file_line_and_field() {
        let e = parse("system = \"s\"\n\n[gain]\nkk = 1.0\n").unwrap_err();
        let m = e.to_string();
        assert_eq!(e.line, Some(4), "{m}");
        assert!(m.starts_with("/x/s.toml:4: field `gain.kk`"), "{m}");

        // A table nobody owns.
        let e = parse("system = \"s\"\n\n[course]\ndistances = [1.0]\n").unwrap_err();
        assert_eq!(e.line, Some(3), "{e}");
        assert_eq!(e.field.as_deref(), Some("course"), "{e}");
        assert!(e.to_string().contains("`gain`"), "{e}");

        // A value of the wrong type: the field is the key, not the value.
        let e = parse("system = \"s\"\n[log]\ndecimation = \"x\"\n").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert_eq!(e.field.as_deref(), Some("log.decimation"), "{e}");

        let e = parse("system = \"s\"\n[components.M]\nperiod = \"1/0\"\n").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert_eq!(e.field.as_deref(), Some("components.M.period"));

        let e = parse("system = \"s\"\n[gain]\nk = -1.0\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("gain.k"), "{e}");

        let e = parse("system = \"s\"\n[log]\ndecimation = 0\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("log.decimation"));
        assert_eq!(e.line, Some(3));

        let e = parse("system = \"s\"\nstop_time = \"ten\"\n").unwrap_err();
        assert_eq!(e.field.as_deref(), Some("stop_time"));
        assert_eq!(e.line, Some(2));
    }
}
