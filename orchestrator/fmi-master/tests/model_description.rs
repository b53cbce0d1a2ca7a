//! A broken modelDescription.xml is refused with the FMU's path and the parser's element,
//! attribute and line.

mod common;

use common::{kind, minimal_xml, Scratch};
use fmi_master::{ImportErrorKind, UnpackedFmu};

fn open_with_xml(xml: &[u8]) -> (ImportErrorKind, String, Scratch) {
    let scratch = Scratch::new();
    let archive = scratch.path("broken.fmu");
    common::write_zip(&archive, &[("modelDescription.xml", xml)]);
    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    assert!(
        message.starts_with(&archive.display().to_string()),
        "the message must name the FMU: {message}"
    );
    scratch.assert_extraction_root_empty();
    (kind, message, scratch)
}

#[test]
fn missing_guid_names_element_attribute_and_line() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables/>
  <ModelStructure/>
</fmiModelDescription>
"#;
    let (kind, message, _s) = open_with_xml(xml.as_bytes());
    let ImportErrorKind::ModelDescription(e) = kind else {
        panic!("expected ModelDescription, got {kind:?}");
    };
    assert_eq!(e.element.as_deref(), Some("fmiModelDescription"));
    assert_eq!(e.attribute.as_deref(), Some("guid"));
    assert_eq!(e.line, Some(2));
    assert!(
        message.contains("modelDescription.xml: line 2"),
        "{message}"
    );
    assert!(message.contains("guid"), "{message}");
}

#[test]
fn scalar_variable_without_value_reference_names_its_line() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="ok" valueReference="0" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="broken" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#;
    let (kind, message, _s) = open_with_xml(xml.as_bytes());
    let ImportErrorKind::ModelDescription(e) = kind else {
        panic!("expected ModelDescription, got {kind:?}");
    };
    assert_eq!(e.element.as_deref(), Some("ScalarVariable"));
    assert_eq!(e.attribute.as_deref(), Some("valueReference"));
    assert_eq!(e.line, Some(6));
    assert!(message.contains("line 6"), "{message}");
}

#[test]
fn text_that_is_not_xml_is_refused_with_a_line() {
    let (kind, message, _s) = open_with_xml(b"this is not XML at all\n<<<");
    let ImportErrorKind::ModelDescription(e) = kind else {
        panic!("expected ModelDescription, got {kind:?}");
    };
    assert!(e.line.is_some(), "{e:?}");
    assert!(message.contains("modelDescription.xml: line"), "{message}");
}

#[test]
fn unclosed_element_is_refused() {
    let xml = minimal_xml("M", "{1}").replace("</fmiModelDescription>", "");
    let (kind, message, _s) = open_with_xml(xml.as_bytes());
    assert!(
        matches!(kind, ImportErrorKind::ModelDescription(_)),
        "{kind:?}"
    );
    assert!(message.contains("modelDescription.xml: "), "{message}");
}

#[test]
fn non_utf8_file_names_the_offset() {
    let mut xml = minimal_xml("M", "{1}").into_bytes();
    let at = xml.len() - 30;
    xml[at] = 0xff;
    let (kind, message, _s) = open_with_xml(&xml);
    assert!(
        matches!(kind, ImportErrorKind::ModelDescriptionEncoding { offset } if offset == at),
        "{kind:?}"
    );
    assert!(message.contains("not UTF-8"), "{message}");
}

#[test]
fn archive_without_model_description_says_so() {
    let scratch = Scratch::new();
    let archive = scratch.path("empty.fmu");
    common::write_zip(&archive, &[("resources/readme.txt", b"hi")]);
    let (kind, message) = kind(UnpackedFmu::open(&archive, &scratch.options()));
    assert!(
        matches!(kind, ImportErrorKind::MissingModelDescription),
        "{kind:?}"
    );
    assert!(message.contains("no modelDescription.xml"), "{message}");
}

#[test]
fn model_exchange_only_fmu_is_refused_on_load() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
  <ModelExchange modelIdentifier="OnlyME"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>
"#;
    let scratch = Scratch::new();
    let archive = scratch.path("me.fmu");
    common::write_zip(&archive, &[("modelDescription.xml", xml.as_bytes())]);
    // Inspecting it is fine; loading it as a co-simulation FMU is not.
    let unpacked = UnpackedFmu::open(&archive, &scratch.options()).unwrap();
    assert_eq!(
        unpacked
            .model_description()
            .model_exchange_identifier
            .as_deref(),
        Some("OnlyME")
    );
    let (kind, message) = kind(unpacked.load());
    assert!(
        matches!(&kind, ImportErrorKind::NotCoSimulation { model_exchange: Some(id) } if id == "OnlyME"),
        "{kind:?}"
    );
    assert!(message.contains("ModelExchange-only"), "{message}");
    assert!(message.contains("<CoSimulation>"), "{message}");
    scratch.assert_extraction_root_empty();
}
