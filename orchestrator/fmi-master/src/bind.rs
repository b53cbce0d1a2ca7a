//! Binding a [`SystemSpec`] to the FMUs' modelDescriptions: every name resolved to a value
//! reference and type, every connection, parameter, period and logged variable checked.
//! Nothing of an FMU is executed here, so `validate` runs it on FMUs it does not trust.
//!
//! All problems are collected rather than stopping at the first, so one `validate` lists
//! everything to fix.

use std::collections::HashMap;

use model_description::{Causality, ModelDescription, ScalarVariable, VarType, Variability};

use crate::observe::glob;
use crate::origin::Origin;
use crate::system::{SystemSpec, VarRef};
use crate::time::Rational;
use crate::value::Value;

/// What the master needs of one variable.
#[derive(Clone, Debug, PartialEq)]
pub struct VarInfo {
    /// Its name.
    pub name: String,
    /// Its value reference.
    pub vr: u32,
    /// Its type.
    pub ty: VarType,
    /// Its causality.
    pub causality: Causality,
    /// Its variability.
    pub variability: Variability,
    /// 1-based index in ModelVariables.
    pub index: usize,
    /// Its declared unit.
    pub unit: Option<String>,
}

impl VarInfo {
    /// From the modelDescription's variable.
    pub fn of(v: &ScalarVariable) -> VarInfo {
        VarInfo {
            name: v.name.clone(),
            vr: v.value_reference,
            ty: v.var_type,
            causality: v.causality,
            variability: v.variability,
            index: v.index,
            unit: v.unit.clone(),
        }
    }
}

/// A component bound to its FMU's modelDescription.
#[derive(Clone, Debug)]
pub struct BoundComponent {
    /// Its name in the system.
    pub name: String,
    /// Its FMU.
    pub fmu: std::path::PathBuf,
    /// Its communication period (s).
    pub period: Rational,
    /// Where the period was set.
    pub period_origin: Origin,
    /// The FMU's modelDescription.
    pub description: ModelDescription,
}

/// A connection between two bound variables, type and causality checked.
#[derive(Clone, Debug)]
pub struct BoundConnection {
    /// (component index, variable) of the output.
    pub from: (usize, VarInfo),
    /// (component index, variable) of the input.
    pub to: (usize, VarInfo),
    /// `(factor, offset)` applied to a Real value on the way.
    pub linear: Option<(f64, f64)>,
    /// How long after the source's sample the value reaches the input: `None` for a direct
    /// connection; `delay = true` is one period of the source component.
    pub latency: Option<Rational>,
    /// `A.y -> B.u`, for messages.
    pub label: String,
    /// Where it was declared.
    pub origin: Origin,
}

/// A parameter value converted to its variable's type.
#[derive(Clone, Debug)]
pub struct BoundParameter {
    /// The component's index.
    pub component: usize,
    /// The variable.
    pub var: VarInfo,
    /// The value.
    pub value: Value,
    /// Where it was set (the last setting).
    pub origin: Origin,
}

/// A system bound to its FMUs: everything checked that can be checked before instantiation.
#[derive(Clone, Debug)]
pub struct Bound {
    /// The components, in system order.
    pub components: Vec<BoundComponent>,
    /// The connections.
    pub connections: Vec<BoundConnection>,
    /// One value per variable, the last setting winning, in the order first set.
    pub parameters: Vec<BoundParameter>,
    /// The CSV's columns after time.
    pub log_columns: Vec<(usize, VarInfo)>,
    /// The CSV's period (s).
    pub log_period: Rational,
    /// Keep every n-th CSV row.
    pub decimation: u32,
    /// Start time (s).
    pub start: Rational,
    /// Stop time (s); `None` when nothing set one.
    pub stop: Option<Rational>,
}

impl Bound {
    /// The index of the component of that name.
    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// Component `component`'s variable of that name (`component` from this system).
    pub fn variable(&self, component: usize, name: &str) -> Option<VarInfo> {
        self.components[component]
            .description
            .variable(name)
            .map(VarInfo::of)
    }
}

/// Errors (the system cannot run) and warnings (it can, but look).
#[derive(Clone, Debug, Default)]
pub struct Problems {
    /// Each names its file and line.
    pub errors: Vec<String>,
    /// Each names its file and line.
    pub warnings: Vec<String>,
}

impl Problems {
    fn error(&mut self, origin: &Origin, message: impl std::fmt::Display) {
        self.errors.push(format!("{origin}: {message}"));
    }

    fn warn(&mut self, origin: &Origin, message: impl std::fmt::Display) {
        self.warnings.push(format!("{origin}: {message}"));
    }
}

/// Binds `spec` to `descriptions` (one per component, in order; `None` where the FMU could
/// not be read, which is reported by the caller).
pub fn bind(
    spec: &SystemSpec,
    descriptions: &[Option<&ModelDescription>],
) -> (Option<Bound>, Problems) {
    let mut p = Problems::default();
    let mut components = Vec::new();
    let index: HashMap<&str, usize> = spec
        .components
        .iter()
        .enumerate()
        .map(|(i, c)| (c.name.as_str(), i))
        .collect();

    for (c, md) in spec.components.iter().zip(descriptions) {
        let Some(md) = md else { continue };
        if md.co_simulation.is_none() {
            p.error(
                &c.fmu_origin,
                format!(
                    "{}: not a co-simulation FMU (no <CoSimulation> in its modelDescription)",
                    c.fmu.display()
                ),
            );
        }
        let period = match &c.period {
            Some(p) => Some(p.clone()),
            None => match md.default_experiment.as_ref().and_then(|d| d.step_size) {
                // `{h}` is the shortest decimal that reads back as `h`: what the XML said.
                Some(h) => match Rational::parse_period(&format!("{h}")) {
                    Ok((r, note)) if !r.is_zero() => {
                        p.warn(
                            &c.origin,
                            format!(
                                "component {:?} has no period annotation; using its FMU's \
                                 DefaultExperiment stepSize {r} s",
                                c.name
                            ),
                        );
                        Some((
                            r,
                            Origin::Derived(format!(
                                "{} DefaultExperiment stepSize{}",
                                c.fmu.display(),
                                note.map(|n| format!(": {n}")).unwrap_or_default()
                            )),
                        ))
                    }
                    _ => None,
                },
                None => None,
            },
        };
        let Some((period, period_origin)) = period else {
            p.error(
                &c.origin,
                format!(
                    "component {:?} has no communication period: add <m:Component \
                     period=\"...\"/> in an org.fmi-master annotation, an osp:StepSizeHint, \
                     or `[components.{}] period` in the scenario",
                    c.name, c.name
                ),
            );
            continue;
        };
        if let Some(cs) = &md.co_simulation {
            if !cs.can_handle_variable_communication_step_size {
                let fixed = md.default_experiment.as_ref().and_then(|d| d.step_size);
                if fixed.is_some_and(|h| h != period.to_f64()) {
                    p.warn(
                        &period_origin,
                        format!(
                            "{:?} declares canHandleVariableCommunicationStepSize=\"false\" and \
                             a stepSize of {:?} s, but is run at {period} s",
                            c.name,
                            fixed.unwrap_or_default()
                        ),
                    );
                }
            }
        }
        check_connectors(&mut p, c, md);
        components.push(BoundComponent {
            name: c.name.clone(),
            fmu: c.fmu.clone(),
            period,
            period_origin,
            description: (*md).clone(),
        });
    }
    let all_read = components.len() == spec.components.len();

    // Only name lookups are possible when a component failed to load or has no period.
    let md_of = |name: &str| -> Option<(usize, &ModelDescription)> {
        let i = *index.get(name)?;
        descriptions[i].map(|md| (i, md))
    };
    let lookup = |p: &mut Problems, r: &VarRef, origin: &Origin| -> Option<(usize, VarInfo)> {
        let Some((i, md)) = md_of(&r.component) else {
            if !index.contains_key(r.component.as_str()) {
                p.error(origin, format!("no component {:?}", r.component));
            }
            return None;
        };
        match md.variable(&r.variable) {
            Some(v) => Some((i, VarInfo::of(v))),
            None => {
                p.error(
                    origin,
                    format!(
                        "{}: {} has no variable {:?}{}",
                        r,
                        spec.components[i].fmu.display(),
                        r.variable,
                        suggestion(md, &r.variable)
                    ),
                );
                None
            }
        }
    };

    let mut connections = Vec::new();
    // FMI 2.0 value references are unique per base type only: an Integer and a Boolean may
    // share a number, so the type is part of the key.
    let mut connected_inputs: HashMap<(usize, u32, VarType), String> = HashMap::new();
    for c in &spec.connections {
        let from = lookup(&mut p, &c.from, &c.origin);
        let to = lookup(&mut p, &c.to, &c.origin);
        let (Some(from), Some(to)) = (from, to) else {
            continue;
        };
        let label = c.label();
        if from.1.causality != Causality::Output {
            p.error(
                &c.origin,
                format!(
                    "{label}: the source {} has causality {}, not output",
                    c.from, from.1.causality
                ),
            );
        }
        if to.1.causality != Causality::Input {
            p.error(
                &c.origin,
                format!(
                    "{label}: the destination {} has causality {}, not input",
                    c.to, to.1.causality
                ),
            );
        }
        let int_like = |t: VarType| matches!(t, VarType::Integer | VarType::Enumeration);
        if from.1.ty != to.1.ty && !(int_like(from.1.ty) && int_like(to.1.ty)) {
            p.error(
                &c.origin,
                format!("{label}: types differ ({} -> {})", from.1.ty, to.1.ty),
            );
        }
        if let (Some(a), Some(b)) = (&from.1.unit, &to.1.unit) {
            if a != b {
                p.error(
                    &c.origin,
                    format!("{label}: units differ ({a} -> {b}); this master converts no units"),
                );
            }
        }
        if c.linear.is_some() && from.1.ty != VarType::Real {
            p.error(
                &c.origin,
                format!("{label}: a linear transformation needs Real variables"),
            );
        }
        if c.delay && c.latency.is_some() {
            p.error(
                &c.origin,
                format!("{label}: give either delay = true or a latency, not both"),
            );
        }
        if let Some(previous) =
            connected_inputs.insert((to.0, to.1.vr, base_type(to.1.ty)), label.clone())
        {
            p.error(
                &c.origin,
                format!("{label}: {} is already fed by {previous}", c.to),
            );
        }
        let latency = if c.delay {
            components
                .iter()
                .find(|b| b.name == c.from.component)
                .map(|b| b.period)
        } else {
            c.latency.filter(|l| !l.is_zero())
        };
        connections.push(BoundConnection {
            from,
            to,
            linear: c.linear,
            latency,
            label,
            origin: c.origin.clone(),
        });
    }

    // Inputs left unconnected keep their start values; worth knowing, not fatal. One warning
    // per component: a plant with 60 optional per-motor inputs says so once, not 60 times.
    for (i, c) in spec.components.iter().enumerate() {
        let Some(md) = descriptions[i] else { continue };
        let start = |v: &ScalarVariable| {
            v.start
                .as_ref()
                .map(|s| format!(" {s:?}"))
                .unwrap_or_else(|| " (none declared)".to_string())
        };
        let unconnected: Vec<_> = md
            .model_variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .filter(|v| {
                !connected_inputs.contains_key(&(i, v.value_reference, base_type(v.var_type)))
                    && !spec
                        .parameters
                        .iter()
                        .any(|s| s.target.component == c.name && s.target.variable == v.name)
            })
            .collect();
        match unconnected.as_slice() {
            [] => {}
            [v] => p.warn(
                &c.origin,
                format!(
                    "input {}.{} is not connected; it keeps its start value{}",
                    c.name,
                    v.name,
                    start(v)
                ),
            ),
            vs => p.warn(
                &c.origin,
                format!(
                    "{} inputs of {} are not connected; they keep their start values: {}",
                    vs.len(),
                    c.name,
                    vs.iter()
                        .map(|v| format!("{}{}", v.name, start(v)))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ),
        }
    }

    // Parameters: the last setting of a variable wins, keeping the first one's position.
    let mut parameters: Vec<BoundParameter> = Vec::new();
    for s in &spec.parameters {
        let Some((i, var)) = lookup(&mut p, &s.target, &s.origin) else {
            continue;
        };
        let settable = match var.causality {
            Causality::Parameter => var.variability != Variability::Constant,
            Causality::Input => true,
            _ => false,
        };
        if !settable {
            p.error(
                &s.origin,
                format!(
                    "{}: cannot be set: it is a {} {} variable (only parameters and inputs \
                     can be given values)",
                    s.target, var.variability, var.causality
                ),
            );
            continue;
        }
        // A value for a connected input would be overwritten by the connection at the first
        // tick and have no effect, while run.json listed it as applied.
        if var.causality == Causality::Input {
            if let Some(label) = connected_inputs.get(&(i, var.vr, base_type(var.ty))) {
                p.error(
                    &s.origin,
                    format!(
                        "{}: cannot be set: it is an input driven by the connection {label}, \
                         which overwrites it at every step (set the source, or drop the \
                         connection)",
                        s.target
                    ),
                );
                continue;
            }
        }
        let value = match s.value.to_value(var.ty) {
            Ok(v) => v,
            Err(m) => {
                p.error(&s.origin, format!("{}: {m}", s.target));
                continue;
            }
        };
        if let Value::Real(x) = value {
            if !x.is_finite() {
                p.error(
                    &s.origin,
                    format!("{}: {x} is not a finite value", s.target),
                );
                continue;
            }
        }
        let bound = BoundParameter {
            component: i,
            var,
            value,
            origin: s.origin.clone(),
        };
        match parameters
            .iter_mut()
            .find(|q| q.component == i && q.var.vr == bound.var.vr && q.var.ty == bound.var.ty)
        {
            Some(q) => *q = bound,
            None => parameters.push(bound),
        }
    }

    // Logged variables: all outputs when the scenario names none.
    let mut log_columns: Vec<(usize, VarInfo)> = Vec::new();
    let push_column = |cols: &mut Vec<(usize, VarInfo)>, i: usize, v: &ScalarVariable| {
        if !cols
            .iter()
            .any(|(j, w)| *j == i && w.vr == v.value_reference && w.ty == v.var_type)
        {
            cols.push((i, VarInfo::of(v)));
        }
    };
    if spec.log.variables.is_empty() {
        for (i, md) in descriptions.iter().enumerate() {
            if let Some(md) = md {
                for v in md
                    .model_variables
                    .iter()
                    .filter(|v| v.causality == Causality::Output)
                {
                    push_column(&mut log_columns, i, v);
                }
            }
        }
    } else {
        for (component, pattern, origin) in &spec.log.variables {
            let Some((i, md)) = md_of(component) else {
                if !index.contains_key(component.as_str()) {
                    p.error(origin, format!("no component {component:?}"));
                }
                continue;
            };
            let mut matched = false;
            for v in &md.model_variables {
                if glob::matches(pattern, &v.name) {
                    matched = true;
                    push_column(&mut log_columns, i, v);
                }
            }
            if !matched {
                let what = if glob::is_pattern(pattern) {
                    format!("the pattern {pattern:?} matches no variable of {component}")
                } else {
                    format!(
                        "{component} has no variable {pattern:?}{}",
                        suggestion(md, pattern)
                    )
                };
                p.error(origin, what);
            }
        }
    }

    let fastest = components.iter().map(|c| c.period).min_by(|a, b| {
        (u128::from(a.num()) * u128::from(b.den()))
            .cmp(&(u128::from(b.num()) * u128::from(a.den())))
    });
    let log_period = match (&spec.log.period, fastest) {
        (Some((r, _)), _) => *r,
        (None, Some(f)) => f,
        (None, None) => Rational::integer(1),
    };

    if !all_read || !p.errors.is_empty() {
        return (None, p);
    }
    (
        Some(Bound {
            components,
            connections,
            parameters,
            log_columns,
            log_period,
            decimation: spec.log.decimation.max(1),
            start: spec.start,
            stop: spec.stop.as_ref().map(|s| s.0),
        }),
        p,
    )
}

/// The SSP's connector declarations against the FMU's variables.
fn check_connectors(p: &mut Problems, c: &crate::system::ComponentSpec, md: &ModelDescription) {
    for k in &c.connectors {
        let origin = match &c.origin {
            Origin::File { file, .. } => Origin::file(
                file,
                Some(k.line),
                format!("<ssd:Connector name={:?}>", k.name),
            ),
            other => other.clone(),
        };
        let Some(v) = md.variable(&k.name) else {
            p.error(
                &origin,
                format!(
                    "connector {}.{}: {} has no variable {:?}{}",
                    c.name,
                    k.name,
                    c.fmu.display(),
                    k.name,
                    suggestion(md, &k.name)
                ),
            );
            continue;
        };
        use crate::ssp::ConnectorKind as K;
        let kind_ok = match k.kind {
            K::Input => v.causality == Causality::Input,
            K::Output => v.causality == Causality::Output,
            K::Parameter => v.causality == Causality::Parameter,
            K::CalculatedParameter => v.causality == Causality::CalculatedParameter,
            K::Inout => matches!(v.causality, Causality::Input | Causality::Output),
        };
        if !kind_ok {
            p.error(
                &origin,
                format!(
                    "connector {}.{}: declared kind {} but the FMU's variable has causality {}",
                    c.name,
                    k.name,
                    k.kind.as_str(),
                    v.causality
                ),
            );
        }
        if let Some(t) = k.var_type {
            if t != v.var_type {
                p.error(
                    &origin,
                    format!(
                        "connector {}.{}: declared {t} but the FMU's variable is {}",
                        c.name, k.name, v.var_type
                    ),
                );
            }
        }
        if let (Some(a), Some(b)) = (&k.unit, &v.unit) {
            if a != b {
                p.error(
                    &origin,
                    format!(
                        "connector {}.{}: declared unit {a} but the FMU's variable has unit {b}",
                        c.name, k.name
                    ),
                );
            }
        }
    }
}

/// `" (did you mean \"x\"?)"` when a variable with a close name exists.
fn suggestion(md: &ModelDescription, name: &str) -> String {
    let lower = name.to_lowercase();
    md.model_variables
        .iter()
        .map(|v| (edit_distance(&lower, &v.name.to_lowercase()), &v.name))
        .filter(|(d, n)| *d <= 2.max(name.len() / 4) && *n != name)
        .min()
        .map(|(_, n)| format!(" (did you mean {n:?}?)"))
        .unwrap_or_default()
}

fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut cur = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The inputs (1-based variable indices) an output depends on directly, per its
/// ModelStructure entry: `<Outputs>` in step mode, `<InitialUnknowns>` (falling back to
/// `<Outputs>`) during initialization. Variables that are not outputs depend on all inputs,
/// which is the safe reading for locals and parameters.
pub fn input_dependencies(md: &ModelDescription, var_index: usize, init: bool) -> Vec<usize> {
    let inputs = || -> Vec<usize> {
        md.model_variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.index)
            .collect()
    };
    let find = |list: &[model_description::Unknown]| {
        list.iter()
            .find(|u| u.index == var_index)
            .map(|u| u.dependencies.clone())
    };
    let entry = if init {
        find(&md.model_structure.initial_unknowns).or_else(|| find(&md.model_structure.outputs))
    } else {
        find(&md.model_structure.outputs)
    };
    match entry {
        Some(Some(deps)) => deps
            .into_iter()
            .filter(|&d| {
                md.variable_at(d)
                    .is_some_and(|v| v.causality == Causality::Input)
            })
            .collect(),
        // No dependencies attribute: "depends on all knowns", so on every input.
        Some(None) | None => inputs(),
    }
}

/// The base type whose value-reference space a variable lives in (Enumerations share
/// Integer's, FMI 2.0.4 section 2.2.7).
fn base_type(ty: VarType) -> VarType {
    match ty {
        VarType::Enumeration => VarType::Integer,
        t => t,
    }
}
