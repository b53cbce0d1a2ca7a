//! The run folder: `run.json` (what ran: FMUs, hashes, parameters, scenario, outcome) read
//! as JSON, without requiring every field, since older or failed runs may lack some.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use serde_json::Value;

use crate::error::ReportError;
use crate::table::Table;

/// A component of the run as run.json records it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ComponentRecord {
    /// Instance name.
    pub name: String,
    /// The FMU file as given.
    pub fmu: String,
    /// SHA-256 of the FMU file.
    pub sha256: String,
    /// The modelDescription's GUID.
    pub guid: String,
    /// Its model name.
    pub model_name: String,
    /// Communication period (s), as written.
    pub period_s: String,
    /// Steps taken.
    pub steps: Option<u64>,
}

/// A parameter the scenario or the command line set, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    /// `Component.variable`.
    pub variable: String,
    /// The value, as JSON text.
    pub value: String,
    /// The scenario line or option that set it.
    pub from: String,
}

/// A failure of the run itself (an FMU error), as opposed to a task's verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Simulated time (s).
    pub time_s: f64,
    /// In words.
    pub label: String,
}

/// One run folder, read.
#[derive(Debug)]
pub struct Run {
    /// The folder.
    pub dir: PathBuf,
    /// run.json as parsed.
    pub record: Value,
    /// results.csv.
    pub table: Table,
    /// The components.
    pub components: Vec<ComponentRecord>,
    /// Parameters set by the scenario or the command line.
    pub parameters_set: Vec<ParameterSet>,
    /// Units of the logged variables (`Component.variable` → unit), from the FMUs'
    /// modelDescription files where they can still be opened.
    pub units: BTreeMap<String, String>,
    /// Notes for the reader (an FMU that could not be opened for its units, ...).
    pub notes: Vec<String>,
    /// Each component's FMU, unpacked (a task may read its resources), by instance name.
    pub fmus: BTreeMap<String, Arc<fmi_master::UnpackedFmu>>,
    /// When and why the run failed, if it did: every plot marks it.
    pub failure: Option<Marker>,
}

/// FMUs unpacked once for many reports (a sweep's courses share their FMUs), keyed by the
/// file and its SHA-256 as run.json records them.
#[derive(Debug, Default)]
pub struct FmuCache(Mutex<HashMap<(String, String), Arc<fmi_master::UnpackedFmu>>>);

impl FmuCache {
    fn get(
        &self,
        c: &ComponentRecord,
    ) -> Result<Arc<fmi_master::UnpackedFmu>, fmi_master::ImportError> {
        let key = (c.fmu.clone(), c.sha256.clone());
        // A poisoned lock only means another report panicked; the map is still valid.
        if let Some(f) = self.0.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
            return Ok(f.clone());
        }
        let fmu = Arc::new(fmi_master::UnpackedFmu::open(
            Path::new(&c.fmu),
            &fmi_master::OpenOptions::default(),
        )?);
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(key, fmu.clone());
        Ok(fmu)
    }
}

impl Run {
    /// Reads `dir/run.json` and the results file it names.
    pub fn open(dir: &Path) -> Result<Run, ReportError> {
        Run::open_cached(dir, &FmuCache::default())
    }

    /// As [`Run::open`], unpacking each FMU only once over the runs that share `cache`.
    pub fn open_cached(dir: &Path, cache: &FmuCache) -> Result<Run, ReportError> {
        let record_path = dir.join("run.json");
        let record = read_json(&record_path)?;
        let results = record
            .get("results")
            .and_then(Value::as_str)
            .unwrap_or("results.csv");
        let table = Table::read(&dir.join(results))?;
        let components = record
            .get("components")
            .and_then(Value::as_array)
            .map(|cs| cs.iter().map(component).collect())
            .unwrap_or_default();
        let parameters_set = record
            .get("parameters_set")
            .and_then(Value::as_array)
            .map(|ps| {
                ps.iter()
                    .map(|p| ParameterSet {
                        variable: text(p, "variable"),
                        value: p.get("value").map(Value::to_string).unwrap_or_default(),
                        from: text(p, "from"),
                    })
                    .collect()
            })
            .unwrap_or_default();
        let outcome = record.get("outcome");
        let failure = outcome
            .and_then(|o| o.get("failed_at_s"))
            .and_then(Value::as_f64)
            .map(|t| Marker {
                time_s: t,
                label: outcome
                    .and_then(|o| o.get("error"))
                    .and_then(Value::as_str)
                    .unwrap_or("the run failed")
                    .to_string(),
            });
        let mut run = Run {
            dir: dir.to_path_buf(),
            record,
            table,
            components,
            parameters_set,
            units: BTreeMap::new(),
            notes: Vec::new(),
            fmus: BTreeMap::new(),
            failure,
        };
        run.read_units(cache);
        Ok(run)
    }

    /// The scenario file's text, if the run came from one.
    pub fn scenario_text(&self) -> Option<&str> {
        self.record
            .get("scenario")
            .and_then(|s| s.get("text"))
            .and_then(Value::as_str)
    }

    /// A parameter's value: set by the scenario, else the FMU's start value in run.json.
    pub fn parameter(&self, component: &str, variable: &str) -> Option<f64> {
        self.record
            .get("parameters")
            .and_then(|p| p.get(component))
            .and_then(|c| c.get(variable))
            .and_then(|v| v.as_f64().or_else(|| v.as_bool().map(f64::from)))
    }

    /// The unit of a logged variable, empty if none is declared.
    pub fn unit(&self, name: &str) -> &str {
        self.units.get(name).map_or("", String::as_str)
    }

    /// Units from each component's modelDescription, and the unpacked FMUs kept. The FMU
    /// paths in run.json are as given to the run (often relative to where it ran); an FMU
    /// that moved only costs its units.
    fn read_units(&mut self, cache: &FmuCache) {
        for c in &self.components {
            match cache.get(c) {
                Ok(fmu) => {
                    for v in &fmu.model_description().model_variables {
                        if let Some(u) = &v.unit {
                            self.units
                                .insert(format!("{}.{}", c.name, v.name), u.clone());
                        }
                    }
                    self.fmus.insert(c.name.clone(), fmu);
                }
                Err(e) => self.notes.push(format!(
                    "units of {} unknown: its FMU {} cannot be opened ({e})",
                    c.name, c.fmu
                )),
            }
        }
    }
}

/// Reads a JSON file; a syntax error names the file, line and column.
pub fn read_json(path: &Path) -> Result<Value, ReportError> {
    let text = std::fs::read_to_string(path).map_err(|e| ReportError::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| ReportError::json(path, &e))
}

fn text(v: &Value, key: &str) -> String {
    match v.get(key) {
        Some(Value::String(s)) => s.clone(),
        Some(Value::Null) | None => String::new(),
        Some(other) => other.to_string(),
    }
}

fn component(v: &Value) -> ComponentRecord {
    ComponentRecord {
        name: text(v, "name"),
        fmu: text(v, "fmu"),
        sha256: text(v, "sha256"),
        guid: text(v, "guid"),
        model_name: text(v, "model_name"),
        period_s: text(v, "period_s"),
        steps: v.get("steps").and_then(Value::as_u64),
    }
}
