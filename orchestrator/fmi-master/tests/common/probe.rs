//! The probe test FMU (tests/fixtures/probe_fmu.c): compiled once per test binary with the
//! system C compiler and packaged under modelDescriptions written here, plus helpers to
//! write SSP systems around FMUs.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use fmi_master::{LIBRARY_SUFFIX, PLATFORM};

/// The compiled fixture library, built once per test process.
pub fn library() -> &'static [u8] {
    static LIB: OnceLock<Vec<u8>> = OnceLock::new();
    LIB.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("probe.so");
        // Included rather than found by path: the CLI's tests share this module.
        let source = dir.path().join("probe_fmu.c");
        std::fs::write(&source, include_str!("../fixtures/probe_fmu.c")).unwrap();
        let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
        let status = Command::new(&compiler)
            .args(["-shared", "-fPIC", "-O2", "-o"])
            .arg(&out)
            .arg(&source)
            .arg("-lm")
            .status()
            .unwrap_or_else(|e| panic!("cannot run the C compiler {compiler:?} (set CC): {e}"));
        assert!(
            status.success(),
            "{compiler} failed on {}",
            source.display()
        );
        std::fs::read(&out).unwrap()
    })
}

/// How a probe's modelDescription declares it.
#[derive(Clone, Debug)]
pub struct ProbeSpec {
    /// `y` depends directly on `u` (as the C code computes it); `false` declares it does
    /// not, which is only honest with gain = 0.
    pub feedthrough: bool,
    /// Number of `in[i]`/`out[i]` pairs declared.
    pub array: usize,
    /// Unit of `u` and `y` (to provoke unit mismatches).
    pub unit: Option<&'static str>,
}

impl Default for ProbeSpec {
    fn default() -> ProbeSpec {
        ProbeSpec {
            feedthrough: true,
            array: 0,
            unit: None,
        }
    }
}

pub fn xml(spec: &ProbeSpec) -> String {
    let unit = spec
        .unit
        .map(|u| format!(" unit=\"{u}\""))
        .unwrap_or_default();
    let mut vars = String::new();
    let mut add = |s: String| vars.push_str(&s);
    add(format!(
        r#"<ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"{unit}/></ScalarVariable>"#
    ));
    add(format!(
        r#"<ScalarVariable name="y" valueReference="1" causality="output" variability="continuous"><Real{unit}/></ScalarVariable>"#
    ));
    for (name, vr) in [("x", 2), ("t_last", 3), ("h_last", 4)] {
        add(format!(
            r#"<ScalarVariable name="{name}" valueReference="{vr}" causality="output" variability="continuous"><Real/></ScalarVariable>"#
        ));
    }
    for (name, vr, start) in [
        ("gain", 5, "1"),
        ("fail_time", 6, "-1"),
        ("nan_time", 7, "-1"),
    ] {
        add(format!(
            r#"<ScalarVariable name="{name}" valueReference="{vr}" causality="parameter" variability="tunable"><Real start="{start}"/></ScalarVariable>"#
        ));
    }
    add(r#"<ScalarVariable name="fail_status" valueReference="8" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>"#.to_string());
    for (name, vr) in [("steps", 9), ("bad_steps", 10)] {
        add(format!(
            r#"<ScalarVariable name="{name}" valueReference="{vr}" causality="output" variability="discrete"><Integer/></ScalarVariable>"#
        ));
    }
    for (name, vr, start) in [("num", 11, "1"), ("den", 12, "1000")] {
        add(format!(
            r#"<ScalarVariable name="{name}" valueReference="{vr}" causality="parameter" variability="fixed"><Integer start="{start}"/></ScalarVariable>"#
        ));
    }
    for i in 0..spec.array {
        add(format!(
            r#"<ScalarVariable name="in[{i}]" valueReference="{}" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>"#,
            100 + i
        ));
    }
    for i in 0..spec.array {
        add(format!(
            r#"<ScalarVariable name="out[{i}]" valueReference="{}" causality="output" variability="continuous"><Real/></ScalarVariable>"#,
            200 + i
        ));
    }
    // Indices: 1 u, 2 y, 3 x, 4 t_last, 5 h_last, 10 steps, 11 bad_steps, then the arrays.
    let y_deps = if spec.feedthrough { "1" } else { "" };
    let mut outputs = format!(r#"<Unknown index="2" dependencies="{y_deps}"/>"#);
    for i in [3, 4, 5, 10, 11] {
        outputs.push_str(&format!(r#"<Unknown index="{i}" dependencies=""/>"#));
    }
    for i in 0..spec.array {
        outputs.push_str(&format!(
            r#"<Unknown index="{}" dependencies=""/>"#,
            14 + spec.array + i
        ));
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Probe" guid="{{probe}}">
  <CoSimulation modelIdentifier="Probe" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>{vars}</ModelVariables>
  <ModelStructure><Outputs>{outputs}</Outputs><InitialUnknowns>{outputs}</InitialUnknowns></ModelStructure>
</fmiModelDescription>
"#
    )
}

/// Writes `dir/<file>` as a probe FMU declared by `spec`.
pub fn fmu(dir: &Path, file: &str, spec: &ProbeSpec) -> PathBuf {
    let path = dir.join(file);
    let binary = format!("binaries/{PLATFORM}/Probe.{LIBRARY_SUFFIX}");
    super::write_zip(
        &path,
        &[
            ("modelDescription.xml", xml(spec).as_bytes()),
            (binary.as_str(), library()),
        ],
    );
    path
}

/// How often fmi2FreeInstance ran, and how many instances are alive, in the copy of the
/// library an FMU at `fmu_dir` (its extraction folder) loaded. dlopen of the same file
/// returns the same copy.
pub fn counters(extracted: &Path) -> (i32, i32) {
    let path = extracted.join(format!("binaries/{PLATFORM}/Probe.{LIBRARY_SUFFIX}"));
    // SAFETY: the fixture's own library; the symbols are `int f(void)`.
    unsafe {
        let lib = libloading::Library::new(&path).unwrap();
        let freed: libloading::Symbol<'_, unsafe extern "C" fn() -> i32> =
            lib.get(b"probe_free_count").unwrap();
        let alive: libloading::Symbol<'_, unsafe extern "C" fn() -> i32> =
            lib.get(b"probe_alive").unwrap();
        (freed(), alive())
    }
}

/// A component of a test system.
pub struct Comp<'a> {
    pub name: &'a str,
    pub source: &'a str,
    pub period: &'a str,
    /// `(name, Real value)` parameters bound inline.
    pub parameters: &'a [(&'a str, &'a str)],
}

/// An SSD in our dialect: components with a period annotation, connections
/// `("A.y", "B.u", annotation attributes)`.
pub fn ssd(comps: &[Comp<'_>], connections: &[(&str, &str, &str)], stop: &str) -> String {
    let mut s = String::from(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription name="test" version="1.0"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:m="urn:fmi-master:1">
  <ssd:System name="test">
    <ssd:Elements>
"#,
    );
    for c in comps {
        s.push_str(&format!(
            "      <ssd:Component name=\"{}\" source=\"{}\">\n",
            c.name, c.source
        ));
        if !c.parameters.is_empty() {
            s.push_str(
                "        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>\n",
            );
            s.push_str("          <ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n");
            for (n, v) in c.parameters {
                s.push_str(&format!(
                    "            <ssv:Parameter name=\"{n}\"><ssv:Real value=\"{v}\"/></ssv:Parameter>\n"
                ));
            }
            s.push_str("          </ssv:Parameters></ssv:ParameterSet>\n");
            s.push_str(
                "        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n",
            );
        }
        s.push_str(&format!(
            "        <ssd:Annotations><ssc:Annotation type=\"org.fmi-master\"><m:Component period=\"{}\"/></ssc:Annotation></ssd:Annotations>\n      </ssd:Component>\n",
            c.period
        ));
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (from, to, annotation) in connections {
        let (fc, fv) = from.split_once('.').unwrap();
        let (tc, tv) = to.split_once('.').unwrap();
        s.push_str(&format!(
            "      <ssd:Connection startElement=\"{fc}\" startConnector=\"{fv}\" endElement=\"{tc}\" endConnector=\"{tv}\""
        ));
        if annotation.is_empty() {
            s.push_str("/>\n");
        } else {
            s.push_str(&format!(
                "><ssd:Annotations><ssc:Annotation type=\"org.fmi-master\"><m:Connection {annotation}/></ssc:Annotation></ssd:Annotations></ssd:Connection>\n"
            ));
        }
    }
    s.push_str(&format!(
        "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{stop}\"/>\n</ssd:SystemStructureDescription>\n"
    ));
    s
}
