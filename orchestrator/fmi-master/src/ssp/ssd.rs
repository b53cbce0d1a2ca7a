//! `SystemStructure.ssd`: the element tree walked into a [`SystemDescription`].

use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};

use model_description::VarType;
use tempfile::TempDir;

use super::error::SspError;
use super::xml::{self, Element, SspElement};
use super::{
    ssv, Component, Connection, Connector, ConnectorKind, SystemDescription, ANNOTATION_TYPE,
    OSP_ANNOTATION_TYPE,
};
use crate::origin::Origin;
use crate::time::Rational;

const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";

/// Reads the .ssd at `ssd`; messages name it `display`.
pub(super) fn parse_file(
    ssd: &Path,
    display: PathBuf,
    extracted: Option<TempDir>,
) -> Result<SystemDescription, SspError> {
    let bytes = fs::read(ssd).map_err(|e| SspError::file(&display, format!("cannot read: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        SspError::file(
            &display,
            format!(
                "not UTF-8 (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    let root = xml::read(&display, &text)?;
    let reader = Reader {
        display: &display,
        base: ssd.parent().unwrap_or(Path::new(".")),
    };
    let mut system = reader.system_structure(&root)?;
    system.ssd = ssd.to_path_buf();
    system.display = display.clone();
    system._extracted = extracted;
    Ok(system)
}

struct Reader<'a> {
    /// The .ssd as named in messages.
    display: &'a Path,
    /// The folder sources are relative to.
    base: &'a Path,
}

impl Reader<'_> {
    fn err(&self, e: &Element, attribute: Option<&str>, message: &str) -> SspError {
        e.error(self.display, attribute, message)
    }

    fn system_structure(&self, root: &Element) -> Result<SystemDescription, SspError> {
        if root.name != "SystemStructureDescription" {
            return Err(self.err(
                root,
                None,
                "the root element must be <ssd:SystemStructureDescription>",
            ));
        }
        let name = root.required(self.display, "name")?.to_string();
        let version = root.required(self.display, "version")?;
        if !(version.starts_with("1.") || version.starts_with("2.")) {
            return Err(self.err(
                root,
                Some("version"),
                &format!("{version:?} is not an SSP version this master reads (1.0)"),
            ));
        }
        let system = root
            .child(self.display, "System")?
            .ok_or_else(|| self.err(root, None, "has no <ssd:System>"))?;
        let (start_time, stop_time) = match root.child(self.display, "DefaultExperiment")? {
            Some(de) => (
                self.optional_time(de, "startTime")?,
                self.optional_time(de, "stopTime")?,
            ),
            None => (None, None),
        };
        let system_name = system.required(self.display, "name")?.to_string();

        for unsupported in ["SignalDictionaries", "ParameterBindings"] {
            if let Some(e) = system.child(self.display, unsupported)? {
                if !e.children.is_empty() {
                    return Err(self.err(
                        e,
                        None,
                        "system-level signal dictionaries and parameter bindings are not \
                         supported; bind parameters on each component",
                    ));
                }
            }
        }

        let mut components = Vec::new();
        if let Some(elements) = system.child(self.display, "Elements")? {
            let mut names = HashSet::new();
            for e in &elements.children {
                match e.name.as_str() {
                    "Component" => {
                        let c = self.component(e)?;
                        if !names.insert(c.name.clone()) {
                            return Err(self.err(
                                e,
                                Some("name"),
                                &format!("a second component named {:?}", c.name),
                            ));
                        }
                        components.push(c);
                    }
                    "System" => {
                        return Err(self.err(
                            e,
                            None,
                            "nested systems are not supported; flatten the system into one \
                             <ssd:System>",
                        ))
                    }
                    "SignalDictionaryReference" => {
                        return Err(self.err(e, None, "signal dictionaries are not supported"))
                    }
                    _ => {}
                }
            }
        }

        let mut connections = Vec::new();
        if let Some(list) = system.child(self.display, "Connections")? {
            let mut ends = HashSet::new();
            for e in list.children_named("Connection") {
                let c = self.connection(e, &components)?;
                if !ends.insert((c.end_element.clone(), c.end_connector.clone())) {
                    return Err(self.err(
                        e,
                        Some("endConnector"),
                        &format!(
                            "{}.{} already has a connection into it; an input takes one source",
                            c.end_element, c.end_connector
                        ),
                    ));
                }
                connections.push(c);
            }
        }

        Ok(SystemDescription {
            ssd: PathBuf::new(),
            display: PathBuf::new(),
            name,
            system_name,
            components,
            connections,
            start_time,
            stop_time,
            _extracted: None,
        })
    }

    fn optional_time(&self, e: &Element, key: &str) -> Result<Option<Rational>, SspError> {
        e.attr(key)
            .map(|text| Rational::parse(text).map_err(|x| self.err(e, Some(key), &x.to_string())))
            .transpose()
    }

    fn component(&self, e: &Element) -> Result<Component, SspError> {
        let name = e.required(self.display, "name")?.to_string();
        let source = e.required(self.display, "source")?.to_string();
        if let Some(ty) = e.attr("type") {
            if ty != FMU_TYPE {
                return Err(self.err(
                    e,
                    Some("type"),
                    &format!("{ty:?}: only FMUs ({FMU_TYPE}) are supported as components"),
                ));
            }
        }
        if let Some(imp) = e.attr("implementation") {
            if !matches!(imp, "any" | "CoSimulation") {
                return Err(self.err(
                    e,
                    Some("implementation"),
                    &format!("{imp:?}: this master runs FMUs as co-simulation slaves"),
                ));
            }
        }
        let fmu = self.resolve_source(e, "source", &source)?;

        let mut connectors = Vec::new();
        if let Some(list) = e.child(self.display, "Connectors")? {
            let mut names = HashSet::new();
            for c in list.children_named("Connector") {
                let connector = self.connector(c)?;
                if !names.insert(connector.name.clone()) {
                    return Err(self.err(
                        c,
                        Some("name"),
                        &format!("a second connector named {:?}", connector.name),
                    ));
                }
                connectors.push(connector);
            }
        }

        let mut parameters = Vec::new();
        if let Some(bindings) = e.child(self.display, "ParameterBindings")? {
            for b in bindings.children_named("ParameterBinding") {
                self.binding(b, &mut parameters)?;
            }
        }

        let mut ours = None;
        let mut osp = None;
        if let Some(annotations) = e.child(self.display, "Annotations")? {
            for a in annotations.children_named("Annotation") {
                match a.required(self.display, "type")? {
                    ANNOTATION_TYPE => {
                        for c in ours_only(a.children_named("Component")) {
                            let text = c.required(self.display, "period")?;
                            ours = Some(self.period_at(c, "period", text, &name)?);
                        }
                    }
                    OSP_ANNOTATION_TYPE => {
                        for h in a.children_named("StepSizeHint") {
                            let text = h.required(self.display, "value")?;
                            osp = Some(self.period_at(h, "value", text, &name)?);
                        }
                    }
                    _ => {}
                }
            }
        }

        Ok(Component {
            name,
            source,
            fmu,
            connectors,
            period: ours.or(osp),
            parameters,
            line: e.line,
        })
    }

    fn origin(&self, e: &Element, attribute: &str) -> Origin {
        Origin::file(
            self.display,
            Some(e.line),
            format!("<{}> {attribute}", e.qname),
        )
    }

    /// A period attribute and where it was written; a rounded decimal read as its fraction
    /// (see [`Rational::parse_period`]) says so in the origin, which `validate` prints.
    fn period_at(
        &self,
        e: &Element,
        key: &str,
        text: &str,
        component: &str,
    ) -> Result<(Rational, Origin), SspError> {
        let (r, note) = Rational::parse_period(text)
            .map_err(|x| self.err(e, Some(key), &format!("component {component:?}: {x}")))?;
        if r.is_zero() {
            return Err(self.err(e, Some(key), "a communication period must be > 0"));
        }
        let origin = match note {
            None => self.origin(e, key),
            Some(note) => Origin::file(
                self.display,
                Some(e.line),
                format!("<{}> {key}: {note}", e.qname),
            ),
        };
        Ok((r, origin))
    }

    fn resolve_source(&self, e: &Element, key: &str, source: &str) -> Result<PathBuf, SspError> {
        let path = match source.split_once(':') {
            // A URI scheme (longer than one letter, so a Windows drive is not one).
            Some((scheme, rest)) if scheme.len() > 1 && !scheme.contains('/') => {
                if scheme != "file" {
                    return Err(self.err(
                        e,
                        Some(key),
                        &format!("{source:?}: only relative paths and file: URIs are supported"),
                    ));
                }
                rest.strip_prefix("//").unwrap_or(rest)
            }
            _ => source,
        };
        if path.is_empty() {
            return Err(self.err(e, Some(key), "is empty"));
        }
        Ok(normalize(&self.base.join(path)))
    }

    fn connector(&self, c: &Element) -> Result<Connector, SspError> {
        let name = c.required(self.display, "name")?.to_string();
        let kind_text = c.required(self.display, "kind")?;
        let kind = ConnectorKind::parse(kind_text).ok_or_else(|| {
            self.err(
                c,
                Some("kind"),
                &format!(
                    "{kind_text:?} is not one of input, output, parameter, \
                     calculatedParameter, inout"
                ),
            )
        })?;
        let mut var_type = None;
        let mut unit = None;
        for t in &c.children {
            let ty = match t.name.as_str() {
                "Real" => VarType::Real,
                "Integer" => VarType::Integer,
                "Boolean" => VarType::Boolean,
                "String" => VarType::String,
                "Enumeration" => VarType::Enumeration,
                "Binary" => {
                    return Err(self.err(t, None, "Binary connectors are not supported"));
                }
                _ => continue,
            };
            if var_type.is_some() {
                return Err(self.err(t, None, "a connector has one type element"));
            }
            var_type = Some(ty);
            unit = t.attr("unit").map(str::to_string);
        }
        Ok(Connector {
            name,
            kind,
            var_type,
            unit,
            line: c.line,
        })
    }

    fn binding(&self, b: &Element, out: &mut Vec<super::Parameter>) -> Result<(), SspError> {
        if let Some(ty) = b.attr("type") {
            if ty != "application/x-ssp-parameter-set" {
                return Err(self.err(
                    b,
                    Some("type"),
                    &format!("{ty:?}: only SSP parameter sets are supported"),
                ));
            }
        }
        if let Some(base) = b.attr("sourceBase") {
            if base != "SSD" {
                return Err(self.err(
                    b,
                    Some("sourceBase"),
                    &format!("{base:?}: only sources relative to the SSD are supported"),
                ));
            }
        }
        if let Some(m) = b.child(self.display, "ParameterMapping")? {
            return Err(self.err(m, None, "parameter mappings are not supported"));
        }
        let prefix = b.attr("prefix").unwrap_or("");
        let inline = b.child(self.display, "ParameterValues")?;
        match (b.attr("source"), inline) {
            (Some(_), Some(v)) => Err(self.err(
                v,
                None,
                "a binding has either a source or inline values, not both",
            )),
            (Some(source), None) => {
                let file = self.resolve_source(b, "source", source)?;
                let display = self.display.parent().unwrap_or(Path::new("")).join(source);
                ssv::read_file(&file, &display, prefix, out)
            }
            (None, Some(values)) => {
                let set = values
                    .child(self.display, "ParameterSet")?
                    .ok_or_else(|| self.err(values, None, "has no <ssv:ParameterSet>"))?;
                ssv::parameter_set(self.display, set, prefix, out)
            }
            (None, None) => Err(self.err(
                b,
                None,
                "has neither a source attribute nor <ssd:ParameterValues>",
            )),
        }
    }

    fn connection(&self, e: &Element, components: &[Component]) -> Result<Connection, SspError> {
        let element = |key: &str| -> Result<String, SspError> {
            match e.attr(key) {
                Some(v) => Ok(v.to_string()),
                None => Err(self.err(
                    e,
                    Some(key),
                    "is missing: connections to the system's own connectors are not supported",
                )),
            }
        };
        let start_element = element("startElement")?;
        let end_element = element("endElement")?;
        let start_connector = e.required(self.display, "startConnector")?.to_string();
        let end_connector = e.required(self.display, "endConnector")?.to_string();
        for (el_key, el, con_key, con) in [
            (
                "startElement",
                &start_element,
                "startConnector",
                &start_connector,
            ),
            ("endElement", &end_element, "endConnector", &end_connector),
        ] {
            let Some(component) = components.iter().find(|c| &c.name == el) else {
                let known: Vec<&str> = components.iter().map(|c| c.name.as_str()).collect();
                return Err(self.err(
                    e,
                    Some(el_key),
                    &format!(
                        "no component named {el:?} (the system has: {})",
                        known.join(", ")
                    ),
                ));
            };
            // Components that declare no connectors leave them to the FMU's interface.
            if !component.connectors.is_empty()
                && !component.connectors.iter().any(|c| &c.name == con)
            {
                return Err(self.err(
                    e,
                    Some(con_key),
                    &format!(
                        "component {el:?} (line {}) declares no connector {con:?}",
                        component.line
                    ),
                ));
            }
        }

        let mut linear = None;
        for t in &e.children {
            match t.name.as_str() {
                "LinearTransformation" => {
                    let num = |key: &str, default: f64| -> Result<f64, SspError> {
                        match t.attr(key) {
                            None => Ok(default),
                            Some(v) => v.trim().parse::<f64>().map_err(|_| {
                                self.err(t, Some(key), &format!("{v:?} is not a number"))
                            }),
                        }
                    };
                    linear = Some((num("factor", 1.0)?, num("offset", 0.0)?));
                }
                "BooleanMappingTransformation"
                | "IntegerMappingTransformation"
                | "EnumerationMappingTransformation" => {
                    return Err(self.err(
                        t,
                        None,
                        "only <ssc:LinearTransformation> is supported on connections",
                    ))
                }
                _ => {}
            }
        }

        let mut delay = false;
        let mut latency = None;
        if let Some(annotations) = e.child(self.display, "Annotations")? {
            for a in annotations.children_named("Annotation") {
                if a.required(self.display, "type")? != ANNOTATION_TYPE {
                    continue;
                }
                for c in ours_only(a.children_named("Connection")) {
                    if let Some(d) = c.attr("delay") {
                        delay = match d {
                            "true" | "1" => true,
                            "false" | "0" => false,
                            _ => {
                                return Err(self.err(
                                    c,
                                    Some("delay"),
                                    &format!("{d:?} is not a boolean"),
                                ))
                            }
                        };
                    }
                    if let Some(l) = c.attr("latency") {
                        latency = Some(
                            Rational::parse(l)
                                .map_err(|x| self.err(c, Some("latency"), &x.to_string()))?,
                        );
                    }
                }
            }
        }

        Ok(Connection {
            start_element,
            start_connector,
            end_element,
            end_connector,
            linear,
            delay,
            latency,
            line: e.line,
        })
    }
}

/// Our annotation's elements: in our namespace, or in none (a file that forgot to declare it).
fn ours_only<'a>(it: impl Iterator<Item = &'a Element>) -> impl Iterator<Item = &'a Element> {
    it.filter(|e| {
        e.namespace
            .as_deref()
            .is_none_or(|n| n == super::ANNOTATION_NAMESPACE)
    })
}

/// Removes `.` and resolves `..` against the preceding component, without touching the file
/// system, so messages show `scenarios/../target/x.fmu` as `target/x.fmu`.
fn normalize(path: &Path) -> PathBuf {
    use std::path::Component as C;
    let mut out: Vec<C<'_>> = Vec::new();
    for c in path.components() {
        match c {
            C::CurDir => {}
            C::ParentDir if matches!(out.last(), Some(C::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    if out.is_empty() {
        return PathBuf::from(".");
    }
    out.iter().collect()
}
