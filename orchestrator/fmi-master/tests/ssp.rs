//! SSP 1.0 systems as other tools write them: one using only the standard (default
//! namespace, typed connectors, inline and external parameter sets, a linear
//! transformation), the same as a .ssp archive, one in libcosim/OSP's dialect, and broken
//! files whose errors must name the file, line, element and attribute.
#![cfg(target_os = "linux")]

mod common;

use std::fs;
use std::path::Path;

use fmi_master::Literal;
use fmi_master::Overrides;
use fmi_master::Rational;
use fmi_master::{execute, load, RunOptions};
use fmi_master::{ConnectorKind, SystemDescription};

/// Standard SSP only: no annotation of ours, so periods come from a scenario.
const STANDARD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    name="lags" version="1.0" generationTool="hand">
  <System name="root">
    <Connectors/>
    <Elements>
      <Component name="A" source="resources/FirstOrder.fmu" type="application/x-fmu-sharedlibrary">
        <Connectors>
          <Connector name="u" kind="input"><ssc:Real/></Connector>
          <Connector name="y" kind="output"><ssc:Real/></Connector>
        </Connectors>
        <ParameterBindings>
          <ParameterBinding>
            <ParameterValues>
              <ssv:ParameterSet version="1.0" name="inline">
                <ssv:Parameters>
                  <ssv:Parameter name="T"><ssv:Real value="0.5" unit="s"/></ssv:Parameter>
                  <ssv:Parameter name="u"><ssv:Real value="1"/></ssv:Parameter>
                  <ssv:Parameter name="label"><ssv:String value="first"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ParameterValues>
          </ParameterBinding>
          <ParameterBinding source="b.ssv"/>
        </ParameterBindings>
        <ElementGeometry x1="0" y1="0" x2="10" y2="10"/>
      </Component>
      <Component name="B" source="resources/FirstOrder.fmu">
        <Connectors>
          <Connector name="u" kind="input"><ssc:Real/></Connector>
          <Connector name="y" kind="output"><ssc:Real/></Connector>
        </Connectors>
      </Component>
    </Elements>
    <Connections>
      <Connection startElement="A" startConnector="y" endElement="B" endConnector="u">
        <ssc:LinearTransformation factor="2" offset="1"/>
        <ConnectionGeometry pointsX="1 2" pointsY="3 4"/>
      </Connection>
    </Connections>
    <Annotations>
      <ssc:Annotation type="com.example.tool"><whatever xmlns="urn:x"/></ssc:Annotation>
    </Annotations>
  </System>
  <DefaultExperiment startTime="0" stopTime="0.25"/>
</SystemStructureDescription>
"#;

const SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="b">
  <ssv:Parameters>
    <ssv:Parameter name="k"><ssv:Real value="3"/></ssv:Parameter>
    <ssv:Parameter name="d"><ssv:Real value="0.25"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

fn standard_folder(dir: &Path) -> std::path::PathBuf {
    let sys = dir.join("lags");
    fs::create_dir_all(sys.join("resources")).unwrap();
    fs::copy(
        common::fmu("FirstOrder"),
        sys.join("resources/FirstOrder.fmu"),
    )
    .unwrap();
    fs::write(sys.join("SystemStructure.ssd"), STANDARD).unwrap();
    fs::write(sys.join("b.ssv"), SSV).unwrap();
    sys
}

fn check_standard(s: &SystemDescription) {
    assert_eq!(s.name, "lags");
    assert_eq!(s.system_name, "root");
    assert_eq!(s.components.len(), 2);
    let a = &s.components[0];
    assert_eq!(a.name, "A");
    assert!(a.fmu.ends_with("resources/FirstOrder.fmu"));
    assert!(a.fmu.is_file(), "{}", a.fmu.display());
    assert_eq!(a.connectors.len(), 2);
    assert_eq!(a.connectors[0].kind, ConnectorKind::Input);
    assert_eq!(a.period, None);
    let names: Vec<&str> = a.parameters.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["T", "u", "label", "k", "d"]);
    assert_eq!(a.parameters[0].value, Literal::Float(0.5));
    assert_eq!(a.parameters[2].value, Literal::Text("first".into()));
    // The origin of an external parameter is its .ssv file and line.
    let origin = a.parameters[3].origin.to_string();
    assert!(origin.contains("b.ssv:5"), "{origin}");
    assert_eq!(s.connections.len(), 1);
    assert_eq!(s.connections[0].linear, Some((2.0, 1.0)));
    assert_eq!(s.stop_time, Rational::parse("0.25").ok());
}

#[test]
fn a_standard_only_ssp_folder_parses_and_runs() {
    let dir = tempfile::tempdir().unwrap();
    let sys = standard_folder(dir.path());
    let s = SystemDescription::load(&sys).unwrap();
    check_standard(&s);

    // The standard has no period: the scenario gives them.
    let scenario = dir.path().join("s.toml");
    fs::write(
        &scenario,
        "system = \"lags\"\n[components.A]\nperiod = \"1/100\"\n[components.B]\nperiod = 0.01\n\
         [log]\nvariables = { A = [\"y\"], B = [\"u\", \"y\"] }\n",
    )
    .unwrap();
    let loaded = load(&scenario, &Overrides::default(), &[]).unwrap();
    let out = dir.path().join("out");
    let outcome = execute(
        &loaded,
        &RunOptions {
            output: out.clone(),
            real_time: None,
            fmu_logging: false,
        },
        &mut |_, _| {},
    )
    .unwrap();
    assert_eq!(
        outcome.steps,
        [("A".to_string(), 25), ("B".to_string(), 25)]
    );
    let (header, rows) = fmi_master::read_csv(&outcome.results).unwrap();
    assert_eq!(header, ["time", "A.y", "B.u", "B.y"]);
    assert_eq!(rows.len(), 26);
    for row in &rows {
        let ay: f64 = row[1].parse().unwrap();
        let bu: f64 = row[2].parse().unwrap();
        // The linear transformation of the connection.
        assert_eq!(bu.to_bits(), (2.0 * ay + 1.0).to_bits(), "{row:?}");
    }
    // Parameters from the inline set and the .ssv reached the FMU.
    let record: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(&outcome.record).unwrap()).unwrap();
    assert_eq!(record["parameters"]["A"]["T"], 0.5);
    assert_eq!(record["parameters"]["A"]["k"], 3.0);
    assert_eq!(record["parameters"]["A"]["label"], "first");
    assert_eq!(record["parameters"]["B"]["k"], 1.0);
    assert_eq!(record["components"][0]["period_s"], "0.01");
    assert_eq!(record["outcome"]["status"], "completed");
    assert_eq!(
        record["components"][0]["sha256"].as_str().unwrap().len(),
        64
    );
}

#[test]
fn the_same_system_as_an_ssp_archive() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fs::read(common::fmu("FirstOrder")).unwrap();
    let archive = dir.path().join("lags.ssp");
    common::write_zip(
        &archive,
        &[
            ("SystemStructure.ssd", STANDARD.as_bytes()),
            ("b.ssv", SSV.as_bytes()),
            ("resources/FirstOrder.fmu", &fmu),
        ],
    );
    let s = SystemDescription::load(&archive).unwrap();
    check_standard(&s);
    assert!(s
        .display
        .to_string_lossy()
        .contains("lags.ssp!/SystemStructure.ssd"));
}

/// In the style of libcosim's test systems: OSP annotations, array-like names.
const OSP: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription name="osp-example" version="1.0"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
    <ssd:System name="osp-instance" description="OSP style">
        <ssd:Elements>
            <ssd:Component name="Controller" source="Controller.fmu">
                <ssd:Connectors>
                    <ssd:Connector name="p.e[1]" kind="output"><ssc:Real/></ssd:Connector>
                    <ssd:Connector name="p.f[1]" kind="input"><ssc:Real/></ssd:Connector>
                </ssd:Connectors>
                <ssd:Annotations>
                    <ssc:Annotation type="com.opensimulationplatform">
                        <osp:StepSizeHint value="0.04"/>
                    </ssc:Annotation>
                </ssd:Annotations>
            </ssd:Component>
            <ssd:Component name="Crane" source="Crane.fmu">
                <ssd:Connectors>
                    <ssd:Connector name="p.e[1]" kind="input"><ssc:Real/></ssd:Connector>
                    <ssd:Connector name="p.f[1]" kind="output"><ssc:Real/></ssd:Connector>
                </ssd:Connectors>
                <ssd:ParameterBindings>
                    <ssd:ParameterBinding>
                        <ssd:ParameterValues>
                            <ssv:ParameterSet version="1.0" name="initialValues">
                                <ssv:Parameters>
                                    <ssv:Parameter name="Spring_Joint.k"><ssv:Real value="0.005"/></ssv:Parameter>
                                    <ssv:Parameter name="mt0_init"><ssv:Integer value="69"/></ssv:Parameter>
                                </ssv:Parameters>
                            </ssv:ParameterSet>
                        </ssd:ParameterValues>
                    </ssd:ParameterBinding>
                </ssd:ParameterBindings>
                <ssd:Annotations>
                    <ssc:Annotation type="com.opensimulationplatform">
                        <osp:StepSizeHint value="1e-4"/>
                    </ssc:Annotation>
                    <ssc:Annotation type="org.fmi-master" xmlns:m="urn:fmi-master:1">
                        <m:Component period="1/10000"/>
                    </ssc:Annotation>
                </ssd:Annotations>
            </ssd:Component>
        </ssd:Elements>
        <ssd:Connections>
            <ssd:Connection startElement="Controller" startConnector="p.e[1]" endElement="Crane" endConnector="p.e[1]"/>
            <ssd:Connection startElement="Crane" startConnector="p.f[1]" endElement="Controller" endConnector="p.f[1]"/>
        </ssd:Connections>
    </ssd:System>
    <ssd:DefaultExperiment>
        <ssd:Annotations>
            <ssc:Annotation type="com.opensimulationplatform">
                <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="1e-4"/></osp:Algorithm>
            </ssc:Annotation>
        </ssd:Annotations>
    </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#;

#[test]
fn osp_step_size_hints_are_read_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = dir.path().join("SystemStructure.ssd");
    fs::write(&ssd, OSP).unwrap();
    let s = SystemDescription::load(dir.path()).unwrap();
    assert_eq!(s.components.len(), 2);
    let (p, origin) = s.components[0].period.clone().unwrap();
    assert_eq!(p, Rational::new(1, 25).unwrap());
    assert!(origin.to_string().contains("osp:StepSizeHint"), "{origin}");
    // Ours wins over OSP's where both are given.
    let (p, origin) = s.components[1].period.clone().unwrap();
    assert_eq!(p, Rational::new(1, 10_000).unwrap());
    assert!(origin.to_string().contains("m:Component"), "{origin}");
    assert_eq!(s.components[1].parameters[1].value, Literal::Int(69));
    assert_eq!(s.connections[1].start_connector, "p.f[1]");
    assert_eq!(s.stop_time, None);
}

/// 1-based line of the first occurrence of `needle`.
fn line(text: &str, needle: &str) -> usize {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in the text"));
    text[..at].lines().count() + usize::from(text[..at].ends_with('\n'))
}

fn error_of(ssd: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    SystemDescription::load(dir.path()).unwrap_err().to_string()
}

#[test]
fn broken_files_are_refused_naming_file_line_element_and_attribute() {
    let l = line(OSP, r#"<ssd:Component name="Crane" "#);
    let e = error_of(&OSP.replace(r#"<ssd:Component name="Crane" "#, "<ssd:Component "));
    let want = format!(
        "SystemStructure.ssd:{l}: <ssd:Component>: attribute 'name': required attribute is missing"
    );
    assert!(e.contains(&want), "{e}");

    let l = line(OSP, r#"endElement="Crane""#);
    let e = error_of(&OSP.replace(r#"endElement="Crane""#, r#"endElement="Kran""#));
    let want =
        format!(":{l}: <ssd:Connection>: attribute 'endElement': no component named \"Kran\"");
    assert!(e.contains(&want), "{e}");

    let e = error_of(&OSP.replace(r#"endConnector="p.e[1]""#, r#"endConnector="p.e[2]""#));
    assert!(
        e.contains("attribute 'endConnector'") && e.contains("declares no connector \"p.e[2]\""),
        "{e}"
    );

    let l = line(OSP, r#"value="0.04""#);
    let e = error_of(&OSP.replace(r#"value="0.04""#, r#"value="fast""#));
    let want = format!(
        ":{l}: <osp:StepSizeHint>: attribute 'value': component \"Controller\": \"fast\" is not a time"
    );
    assert!(e.contains(&want), "{e}");

    let e = error_of(&OSP.replace(
        "<ssd:Component name=\"Controller\"",
        "<ssd:System name=\"sub\"/><ssd:Component name=\"Controller\"",
    ));
    assert!(
        e.contains("<ssd:System>") && e.contains("nested systems are not supported"),
        "{e}"
    );

    let e = error_of(&OSP.replace(
        "</ssd:Connectors>\n                <ssd:Annotations>",
        "</ssd:Connectorz>\n                <ssd:Annotations>",
    ));
    assert!(
        e.contains("SystemStructure.ssd:") && e.contains("not well-formed XML"),
        "{e}"
    );

    let e = error_of(&STANDARD.replace(
        "<ParameterBinding source=\"b.ssv\"/>",
        "<ParameterBinding source=\"missing.ssv\"/>",
    ));
    assert!(e.contains("missing.ssv: cannot read"), "{e}");
}
