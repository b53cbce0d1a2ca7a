//! One description of what to run, assembled from the SSP system, the scenario and the
//! command line, each setting remembering where it came from.
//!
//! Precedence, lowest first: SSP parameter bindings (inline and .ssv, in document order),
//! the bindings of the scenario's task sections (in task order), the scenario's
//! `[parameters]`, then `--set`. Periods:
//! the SSP annotation, then the scenario's `[components.X] period`. FMUs: the SSP `source`,
//! then the scenario's `fmu`, then `--replace`. The stop time: the SSP's DefaultExperiment,
//! the scenario, then `--stop-time`.

use std::path::{Path, PathBuf};

use crate::origin::Origin;
use crate::scenario::{LogSpec, Scenario};
use crate::ssp::{self, SystemDescription};
use crate::task::TaskEvaluator;
use crate::time::Rational;
use crate::value::Literal;

/// `COMPONENT.VARIABLE`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarRef {
    /// The component's name in the system.
    pub component: String,
    /// The FMU variable's name.
    pub variable: String,
}

impl std::fmt::Display for VarRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// A component to run.
#[derive(Clone, Debug)]
pub struct ComponentSpec {
    /// Its name in the system.
    pub name: String,
    /// Its FMU.
    pub fmu: PathBuf,
    /// Where that FMU was named.
    pub fmu_origin: Origin,
    /// The FMU the system itself names, when a scenario or `--replace` swapped it.
    pub replaced: Option<PathBuf>,
    /// Its communication period (s) and where it was set.
    pub period: Option<(Rational, Origin)>,
    /// The SSP's connector declarations, checked against the FMU.
    pub connectors: Vec<ssp::Connector>,
    /// Its `<ssd:Component>`.
    pub origin: Origin,
}

/// A connection to make.
#[derive(Clone, Debug)]
pub struct ConnectionSpec {
    /// The source output.
    pub from: VarRef,
    /// The destination input.
    pub to: VarRef,
    /// `(factor, offset)` of an SSP linear transformation.
    pub linear: Option<(f64, f64)>,
    /// A delay of one period of the source.
    pub delay: bool,
    /// A latency (s).
    pub latency: Option<Rational>,
    /// Where it (or its last option) was written.
    pub origin: Origin,
}

impl ConnectionSpec {
    /// `A.y -> B.u`.
    pub fn label(&self) -> String {
        format!("{} -> {}", self.from, self.to)
    }
}

/// A value for a parameter (or an unconnected input), set before initialization.
#[derive(Clone, Debug)]
pub struct ParameterSpec {
    /// The variable.
    pub target: VarRef,
    /// The value as written; converted to the variable's type when bound.
    pub value: Literal,
    /// Where it was written (the last binding of a variable wins).
    pub origin: Origin,
}

/// What the command line adds.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    /// `--stop-time T`.
    pub stop_time: Option<Rational>,
    /// `--replace NAME=FILE.fmu`.
    pub replace: Vec<(String, PathBuf)>,
    /// `--set COMPONENT.VAR=VALUE`.
    pub set: Vec<(VarRef, String)>,
}

/// Everything a run needs, from the system, the scenario and the command line.
#[derive(Clone, Debug)]
pub struct SystemSpec {
    /// The .ssd as named in messages.
    pub source: PathBuf,
    /// The system's name.
    pub name: String,
    /// Its components, in document order.
    pub components: Vec<ComponentSpec>,
    /// Its connections, in document order.
    pub connections: Vec<ConnectionSpec>,
    /// Parameter values in the order they apply (see the module docs).
    pub parameters: Vec<ParameterSpec>,
    /// Start time (s).
    pub start: Rational,
    /// Stop time (s) and where it was set.
    pub stop: Option<(Rational, Origin)>,
    /// What to log.
    pub log: LogSpec,
    /// The evaluator of the scenario's task, if it has one.
    pub evaluator: Option<TaskEvaluator>,
}

/// A setting that names something the system does not have.
#[derive(Debug, thiserror::Error)]
#[error("{origin}: {message}")]
pub struct SpecError {
    /// The setting.
    pub origin: Origin,
    /// What it names that is not there.
    pub message: String,
}

impl SystemSpec {
    /// The component of that name.
    pub fn component(&self, name: &str) -> Option<&ComponentSpec> {
        self.components.iter().find(|c| c.name == name)
    }

    /// Combines the system, the scenario and the command line (see the module docs for
    /// which wins).
    pub fn assemble(
        system: &SystemDescription,
        scenario: Option<&Scenario>,
        overrides: &Overrides,
    ) -> Result<SystemSpec, SpecError> {
        let ssd = system.display.as_path();
        let mut components: Vec<ComponentSpec> = system
            .components
            .iter()
            .map(|c| ComponentSpec {
                name: c.name.clone(),
                fmu: c.fmu.clone(),
                fmu_origin: Origin::file(
                    ssd,
                    Some(c.line),
                    format!("<ssd:Component name={:?}> source", c.name),
                ),
                replaced: None,
                period: c.period.clone(),
                connectors: c.connectors.clone(),
                origin: Origin::file(
                    ssd,
                    Some(c.line),
                    format!("<ssd:Component name={:?}>", c.name),
                ),
            })
            .collect();
        let mut connections: Vec<ConnectionSpec> = system
            .connections
            .iter()
            .map(|c| ConnectionSpec {
                from: VarRef {
                    component: c.start_element.clone(),
                    variable: c.start_connector.clone(),
                },
                to: VarRef {
                    component: c.end_element.clone(),
                    variable: c.end_connector.clone(),
                },
                linear: c.linear,
                delay: c.delay,
                latency: c.latency,
                origin: Origin::file(ssd, Some(c.line), "<ssd:Connection>"),
            })
            .collect();
        let mut parameters: Vec<ParameterSpec> = Vec::new();
        for c in &system.components {
            for p in &c.parameters {
                parameters.push(ParameterSpec {
                    target: VarRef {
                        component: c.name.clone(),
                        variable: p.name.clone(),
                    },
                    value: p.value.clone(),
                    origin: p.origin.clone(),
                });
            }
        }
        let mut start = system.start_time.unwrap_or(Rational::ZERO);
        let mut start_origin = Origin::file(ssd, None, "<ssd:DefaultExperiment> startTime");
        let mut stop = system.stop_time.map(|s| {
            (
                s,
                Origin::file(ssd, None, "<ssd:DefaultExperiment> stopTime"),
            )
        });
        let mut log = LogSpec {
            decimation: 1,
            ..LogSpec::default()
        };
        let mut evaluator = None;

        let unknown = |origin: &Origin, name: &str| SpecError {
            origin: origin.clone(),
            message: format!(
                "the system {} has no component {name:?} (it has: {})",
                ssd.display(),
                system
                    .components
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        };

        if let Some(s) = scenario {
            if let Some(t) = s.start_time {
                start = t;
                start_origin = Origin::file(&s.file, None, "start_time");
            }
            if let Some(t) = s.stop_time {
                stop = Some((t, Origin::file(&s.file, None, "stop_time")));
            }
            for (name, o) in &s.components {
                let Some(c) = components.iter_mut().find(|c| &c.name == name) else {
                    let origin = o
                        .period
                        .as_ref()
                        .map(|p| p.1.clone())
                        .or_else(|| o.fmu.as_ref().map(|f| f.1.clone()))
                        .unwrap_or_else(|| {
                            Origin::file(&s.file, None, format!("components.{name}"))
                        });
                    return Err(unknown(&origin, name));
                };
                if let Some(p) = &o.period {
                    c.period = Some(p.clone());
                }
                if let Some((fmu, origin)) = &o.fmu {
                    c.replaced = Some(c.fmu.clone());
                    c.fmu = fmu.clone();
                    c.fmu_origin = origin.clone();
                }
            }
            for opt in &s.connections {
                let found = connections.iter_mut().find(|c| {
                    c.from.component == opt.from.0
                        && c.from.variable == opt.from.1
                        && c.to.component == opt.to.0
                        && c.to.variable == opt.to.1
                });
                let Some(c) = found else {
                    return Err(SpecError {
                        origin: opt.origin.clone(),
                        message: format!(
                            "the system has no connection {}.{} -> {}.{}",
                            opt.from.0, opt.from.1, opt.to.0, opt.to.1
                        ),
                    });
                };
                c.delay = opt.delay;
                c.latency = opt.latency;
                c.origin = opt.origin.clone();
            }
            for (task, setup) in &s.tasks {
                for b in &setup.bindings {
                    if !components.iter().any(|c| c.name == b.target.component) {
                        return Err(unknown(&b.origin, &b.target.component));
                    }
                    parameters.push(b.clone());
                }
                if let Some(make) = &setup.evaluator {
                    evaluator = Some(TaskEvaluator {
                        task,
                        make: make.clone(),
                    });
                }
            }
            for (component, variable, value, origin) in &s.parameters {
                if !components.iter().any(|c| &c.name == component) {
                    return Err(unknown(origin, component));
                }
                parameters.push(ParameterSpec {
                    target: VarRef {
                        component: component.clone(),
                        variable: variable.clone(),
                    },
                    value: value.clone(),
                    origin: origin.clone(),
                });
            }
            for (component, _, origin) in &s.log.variables {
                if !components.iter().any(|c| &c.name == component) {
                    return Err(unknown(origin, component));
                }
            }
            log = s.log.clone();
        }

        for (name, fmu) in &overrides.replace {
            let origin = Origin::CommandLine(format!("--replace {name}={}", fmu.display()));
            let Some(c) = components.iter_mut().find(|c| &c.name == name) else {
                return Err(unknown(&origin, name));
            };
            c.replaced = Some(c.fmu.clone());
            c.fmu = fmu.clone();
            c.fmu_origin = origin;
        }
        for (target, value) in &overrides.set {
            let origin = Origin::CommandLine(format!("--set {target}={value}"));
            if !components.iter().any(|c| c.name == target.component) {
                return Err(unknown(&origin, &target.component));
            }
            parameters.push(ParameterSpec {
                target: target.clone(),
                value: Literal::Text(value.clone()),
                origin,
            });
        }
        if let Some(t) = overrides.stop_time {
            stop = Some((t, Origin::CommandLine(format!("--stop-time {t}"))));
        }
        if let Some((t, origin)) = &stop {
            let before = u128::from(t.num()) * u128::from(start.den())
                < u128::from(start.num()) * u128::from(t.den());
            if before {
                return Err(SpecError {
                    origin: origin.clone(),
                    message: format!(
                        "the stop time {t} s is before the start time {start} s (from \
                         {start_origin})"
                    ),
                });
            }
        }

        Ok(SystemSpec {
            source: system.display.clone(),
            name: system.name.clone(),
            components,
            connections,
            parameters,
            start,
            stop,
            log,
            evaluator,
        })
    }
}

/// `NAME=VALUE` split at the first `=`.
pub fn split_assignment(arg: &str) -> Option<(&str, &str)> {
    let (a, b) = arg.split_once('=')?;
    (!a.is_empty()).then_some((a, b))
}

/// Whether a path names a scenario file (by extension) rather than a system.
pub fn is_scenario(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
}
