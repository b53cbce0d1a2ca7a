//! Systems in SSP 1.0 form: a `SystemStructure.ssd` in a folder, or a `.ssp` archive holding
//! one at its root.
//!
//! What is read:
//! - `<ssd:Component name source>` of FMU type (`application/x-fmu-sharedlibrary`, the
//!   default), `source` relative to the .ssd's folder (the archive root for a .ssp);
//! - its `<ssd:Connectors>` (kind and type, with unit), checked against the FMU later;
//! - `<ssd:ParameterBindings>`: inline `<ssd:ParameterValues><ssv:ParameterSet>` and
//!   external `.ssv` files (`source`, relative to the .ssd), with an optional `prefix`
//!   prepended to every parameter name of the set;
//! - `<ssd:Connections>` between components, with an optional
//!   `<ssc:LinearTransformation factor offset>` on Real connections;
//! - `<ssd:DefaultExperiment startTime stopTime>`;
//! - each component's communication period from an annotation (below).
//!
//! ## Annotations of the master (type `org.fmi-master`)
//!
//! ```xml
//! <ssd:SystemStructureDescription ... xmlns:m="urn:fmi-master:1">
//!   <ssd:Component name="Controller" source="Controller.fmu">
//!     <ssd:Annotations>
//!       <ssc:Annotation type="org.fmi-master">
//!         <m:Component period="1/30"/>           <!-- exact: "1/30", "0.001", "1e-3" -->
//!       </ssc:Annotation>
//!     </ssd:Annotations>
//!   </ssd:Component>
//!   <ssd:Connection startElement="Controller" startConnector="u" endElement="Plant" endConnector="u">
//!     <ssd:Annotations>
//!       <ssc:Annotation type="org.fmi-master">
//!         <m:Connection latency="0.005"/>        <!-- or delay="true" -->
//!       </ssc:Annotation>
//!     </ssd:Annotations>
//!   </ssd:Connection>
//! ```
//!
//! `period` is the component's communication step in seconds, exact. `latency` delays the
//! connection by that many seconds; `delay="true"` by one period of the source component
//! (the unit delay that breaks an algebraic loop); see [`crate::master`].
//!
//! libcosim / OSP's `<ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint
//! value="0.001"/></ssc:Annotation>` on a component is read too, its value taken as the exact
//! decimal written; where both are present, ours wins.
//!
//! Not supported, and refused with the element named: nested `<ssd:System>`s, connections to
//! the system's own connectors, signal dictionaries, parameter mappings, and transformations
//! other than linear.

mod error;
mod ssd;
mod ssv;
mod xml;

use std::path::{Path, PathBuf};

use model_description::VarType;
use tempfile::TempDir;

pub use error::SspError;

use crate::origin::Origin;
use crate::time::Rational;
use crate::value::Literal;

/// The `type` of our own annotations.
pub const ANNOTATION_TYPE: &str = "org.fmi-master";
/// The namespace of the elements inside them (any prefix).
pub const ANNOTATION_NAMESPACE: &str = "urn:fmi-master:1";
/// The `type` of OSP's annotations.
pub const OSP_ANNOTATION_TYPE: &str = "com.opensimulationplatform";

/// A parsed system.
#[derive(Debug)]
pub struct SystemDescription {
    /// The .ssd file read (inside the extraction folder for a .ssp).
    pub ssd: PathBuf,
    /// How to name the .ssd in messages: the .ssp's path and the entry, or the .ssd's path.
    pub display: PathBuf,
    /// `name` of `<ssd:SystemStructureDescription>`.
    pub name: String,
    /// `name` of `<ssd:System>`.
    pub system_name: String,
    /// The FMU components, in document order.
    pub components: Vec<Component>,
    /// The connections, in document order.
    pub connections: Vec<Connection>,
    /// `<ssd:DefaultExperiment startTime>` (s).
    pub start_time: Option<Rational>,
    /// `<ssd:DefaultExperiment stopTime>` (s).
    pub stop_time: Option<Rational>,
    /// For a .ssp: the extraction folder, kept for as long as the FMU paths are used.
    _extracted: Option<TempDir>,
}

/// An `<ssd:Component>` of FMU type.
#[derive(Clone, Debug)]
pub struct Component {
    /// Its `name`.
    pub name: String,
    /// `source` as written.
    pub source: String,
    /// The FMU file it resolves to.
    pub fmu: PathBuf,
    /// Its `<ssd:Connectors>`.
    pub connectors: Vec<Connector>,
    /// Its communication period (s) from our annotation or OSP's, and where.
    pub period: Option<(Rational, Origin)>,
    /// Parameter values in the order the bindings give them (later ones win).
    pub parameters: Vec<Parameter>,
    /// The line of its element.
    pub line: usize,
}

/// `kind` of an `<ssd:Connector>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`.
    CalculatedParameter,
    /// `inout`.
    Inout,
}

impl ConnectorKind {
    fn parse(s: &str) -> Option<ConnectorKind> {
        Some(match s {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            "calculatedParameter" => ConnectorKind::CalculatedParameter,
            "inout" => ConnectorKind::Inout,
            _ => return None,
        })
    }

    /// As written in SSP.
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::Inout => "inout",
        }
    }
}

/// An `<ssd:Connector>` of a component.
#[derive(Clone, Debug)]
pub struct Connector {
    /// Its `name` (the FMU variable).
    pub name: String,
    /// Its `kind`.
    pub kind: ConnectorKind,
    /// The type element, when given (SSP allows leaving it to the FMU).
    pub var_type: Option<VarType>,
    /// The type's `unit`.
    pub unit: Option<String>,
    /// The line of its element.
    pub line: usize,
}

/// An `<ssd:Connection>` between two components.
#[derive(Clone, Debug)]
pub struct Connection {
    /// `startElement`: the source component.
    pub start_element: String,
    /// `startConnector`: its output.
    pub start_connector: String,
    /// `endElement`: the destination component.
    pub end_element: String,
    /// `endConnector`: its input.
    pub end_connector: String,
    /// `<ssc:LinearTransformation>`: `end = factor * start + offset`.
    pub linear: Option<(f64, f64)>,
    /// Our annotation's `delay="true"`.
    pub delay: bool,
    /// Our annotation's `latency` (s).
    pub latency: Option<Rational>,
    /// The line of its element.
    pub line: usize,
}

#[derive(Clone, Debug)]
pub struct Parameter {
    pub name: String,
    pub value: Literal,
    pub origin: Origin,
}

impl SystemDescription {
    /// Loads a system from a folder holding `SystemStructure.ssd`, an `.ssd` file, or an
    /// `.ssp` archive.
    pub fn load(path: &Path) -> Result<SystemDescription, SspError> {
        if path.is_dir() {
            let ssd = path.join("SystemStructure.ssd");
            if !ssd.is_file() {
                return Err(SspError::file(
                    path,
                    "this folder has no SystemStructure.ssd, so it is not an SSP system",
                ));
            }
            return ssd::parse_file(&ssd, ssd.clone(), None);
        }
        if !path.is_file() {
            return Err(SspError::file(path, "no such file or folder"));
        }
        let is_ssp = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
        if !is_ssp {
            return ssd::parse_file(path, path.to_path_buf(), None);
        }
        let dir = tempfile::Builder::new()
            .prefix("fmi-master-ssp-")
            .tempdir()
            .map_err(|e| SspError::file(path, format!("cannot create a temporary folder: {e}")))?;
        crate::import::archive::extract(path, dir.path(), &crate::import::Limits::default())
            .map_err(|e| SspError::file(path, format!("cannot extract the archive: {e}")))?;
        let ssd = dir.path().join("SystemStructure.ssd");
        if !ssd.is_file() {
            return Err(SspError::file(
                path,
                "the archive has no SystemStructure.ssd at its root",
            ));
        }
        let display = PathBuf::from(format!("{}!/SystemStructure.ssd", path.display()));
        ssd::parse_file(&ssd, display, Some(dir))
    }

    /// A system of one FMU and nothing else, as FMPy's and fmusim's users simulate one: the
    /// component is named after the FMU's model identifier, its period is `step` or else the
    /// FMU's DefaultExperiment stepSize, and the start and stop times are its
    /// DefaultExperiment's. `path` stands for the system in messages.
    pub fn single_fmu(
        path: &Path,
        md: &model_description::ModelDescription,
        step: Option<(Rational, Origin)>,
    ) -> Result<SystemDescription, SspError> {
        let Some(cs) = &md.co_simulation else {
            return Err(SspError::file(
                path,
                "not a co-simulation FMU (no <CoSimulation> in its modelDescription.xml)",
            ));
        };
        let experiment = md.default_experiment.clone().unwrap_or_default();
        let decimal = |what: &str, x: Option<f64>| -> Result<Option<Rational>, SspError> {
            x.map(|x| {
                Rational::from_f64_decimal(x).map_err(|e| {
                    SspError::file(
                        path,
                        format!("modelDescription.xml DefaultExperiment {what}: {e}"),
                    )
                })
            })
            .transpose()
        };
        let period = match step {
            Some(s) => s,
            None => {
                let Some(h) = experiment.step_size else {
                    return Err(SspError::file(
                        path,
                        "no step size: its modelDescription.xml has no DefaultExperiment \
                         stepSize; give --step H",
                    ));
                };
                // `{h}` is the shortest decimal that reads back as `h`: what the XML said.
                let (r, note) = Rational::parse_period(&format!("{h}")).map_err(|e| {
                    SspError::file(
                        path,
                        format!("modelDescription.xml DefaultExperiment stepSize: {e}"),
                    )
                })?;
                if r.is_zero() {
                    return Err(SspError::file(
                        path,
                        "modelDescription.xml DefaultExperiment stepSize is 0; give --step H",
                    ));
                }
                let what = match note {
                    Some(n) => format!("DefaultExperiment stepSize: {n}"),
                    None => "DefaultExperiment stepSize".to_string(),
                };
                (
                    r,
                    Origin::file(&path.join("modelDescription.xml"), None, what),
                )
            }
        };
        let component = Component {
            name: cs.model_identifier.clone(),
            source: path.display().to_string(),
            fmu: path.to_path_buf(),
            connectors: Vec::new(),
            period: Some(period),
            parameters: Vec::new(),
            line: 0,
        };
        Ok(SystemDescription {
            ssd: path.to_path_buf(),
            display: path.to_path_buf(),
            name: md.model_name.clone(),
            system_name: md.model_name.clone(),
            components: vec![component],
            connections: Vec::new(),
            start_time: decimal("startTime", experiment.start_time)?,
            stop_time: decimal("stopTime", experiment.stop_time)?,
            _extracted: None,
        })
    }

    /// The component of that name.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// The folder FMU sources and .ssv files are relative to.
    pub fn base_dir(&self) -> &Path {
        self.ssd.parent().unwrap_or(Path::new("."))
    }
}
