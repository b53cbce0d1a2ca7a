//! Loading the binary: a missing platform, a library without the FMI functions, a
//! modelIdentifier that tries to leave `binaries/`, and a GUID the binary does not know.

mod common;

use std::fs;

use common::{kind, minimal_xml, Scratch};
use fmi_master::{Fmu, ImportErrorKind, UnpackedFmu, PLATFORM};

#[test]
fn missing_binary_lists_the_platforms_the_fmu_has() {
    let scratch = Scratch::new();
    let archive = scratch.path("windows-only.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/win64/M.dll", b"MZ"),
            ("binaries/darwin64/M.dylib", b"\xcf\xfa\xed\xfe"),
        ],
    );
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::MissingBinary {
            expected,
            available,
        } => {
            assert_eq!(expected, format!("binaries/{PLATFORM}/M.so"));
            assert_eq!(available, vec!["darwin64 (M.dylib)", "win64 (M.dll)"]);
        }
        other => panic!("expected MissingBinary, got {other:?}"),
    }
    assert!(
        message.contains(&format!("binaries/{PLATFORM}/M.so is missing")),
        "{message}"
    );
    assert!(message.contains("win64 (M.dll)"), "{message}");
    assert!(
        message.starts_with(&archive.display().to_string()),
        "{message}"
    );
    scratch.assert_extraction_root_empty();
}

#[test]
fn source_only_fmu_says_it_has_no_binaries() {
    let scratch = Scratch::new();
    let archive = scratch.path("source.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("sources/M.c", b"int x;"),
        ],
    );
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    assert!(
        matches!(&kind, ImportErrorKind::MissingBinary { available, .. } if available.is_empty()),
        "{kind:?}"
    );
    assert!(message.contains("no binaries at all"), "{message}");
}

/// A real shared library that is not an FMU: the C maths library, under the model
/// identifier's name.
fn system_library() -> Vec<u8> {
    let candidates = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
        "/lib/aarch64-linux-gnu/libm.so.6",
        "/usr/lib/aarch64-linux-gnu/libm.so.6",
        "/lib64/libm.so.6",
        "/usr/lib64/libm.so.6",
        "/lib/libm.so.6",
        "/usr/lib/libm.so.6",
    ];
    for c in candidates {
        if let Ok(bytes) = fs::read(c) {
            return bytes;
        }
    }
    panic!("no libm.so.6 in any of {candidates:?}");
}

#[test]
fn library_without_the_fmi_functions_names_the_missing_symbols() {
    let scratch = Scratch::new();
    let archive = scratch.path("libm.fmu");
    let xml = minimal_xml("NotAnFmu", "{1}");
    let libm = system_library();
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/NotAnFmu.so", &libm),
        ],
    );
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::MissingSymbols { library, missing } => {
            assert_eq!(library, "NotAnFmu.so");
            assert_eq!(missing, fmi2::abi::CS_FUNCTION_NAMES);
        }
        other => panic!("expected MissingSymbols, got {other:?}"),
    }
    assert!(
        message.contains("NotAnFmu.so does not export fmi2GetTypesPlatform, fmi2GetVersion"),
        "{message}"
    );
    assert!(message.contains("fmi2DoStep"), "{message}");
    scratch.assert_extraction_root_empty();
}

#[test]
fn garbage_binary_reports_the_loader_error() {
    let scratch = Scratch::new();
    let archive = scratch.path("garbage.fmu");
    let xml = minimal_xml("M", "{1}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/M.so", b"not an ELF file"),
        ],
    );
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    assert!(
        matches!(kind, ImportErrorKind::LoadLibrary { .. }),
        "{kind:?}"
    );
    assert!(message.contains("cannot load"), "{message}");
    assert!(message.contains("M.so"), "{message}");
}

#[test]
fn model_identifier_cannot_point_outside_binaries() {
    let scratch = Scratch::new();
    let archive = scratch.path("traversal.fmu");
    let xml = minimal_xml("M", "{1}").replace(
        r#"<CoSimulation modelIdentifier="M"/>"#,
        r#"<CoSimulation modelIdentifier="../../resources/evil"/>"#,
    );
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            ("resources/evil.so", b"x"),
        ],
    );
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    assert!(
        matches!(kind, ImportErrorKind::ModelIdentifier(_)),
        "{kind:?}"
    );
    assert!(message.contains("modelIdentifier"), "{message}");
}

/// The FirstOrder package with its modelDescription's GUID replaced.
fn first_order_with_guid(scratch: &Scratch, guid: &str) -> std::path::PathBuf {
    let original = common::fmu("FirstOrder");
    let entries = common::read_entries(&original);
    let archive = scratch.path("wrong-guid.fmu");
    let unpacked = UnpackedFmu::open(&original, &scratch.options()).unwrap();
    let real_guid = unpacked.model_description().guid.clone();
    let rewritten: Vec<(String, Vec<u8>)> = entries
        .into_iter()
        .map(|(name, bytes)| {
            if name == "modelDescription.xml" {
                let xml = String::from_utf8(bytes).unwrap();
                let needle = format!("guid=\"{real_guid}\"");
                assert!(xml.contains(&needle), "cannot find {needle} in the XML");
                (
                    name,
                    xml.replace(&needle, &format!("guid=\"{guid}\""))
                        .into_bytes(),
                )
            } else {
                (name, bytes)
            }
        })
        .collect();
    let borrowed: Vec<(&str, &[u8])> = rewritten
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    common::write_zip(&archive, &borrowed);
    archive
}

#[test]
fn guid_mismatch_fails_instantiate_with_the_fmus_messages() {
    let scratch = Scratch::new();
    let wrong = "{00000000-0000-0000-0000-000000000000}";
    let archive = first_order_with_guid(&scratch, wrong);
    let fmu = Fmu::open_with(&archive, &scratch.options()).unwrap();
    let (kind, message) = kind(fmu.instantiate("fo", false, true));
    match &kind {
        ImportErrorKind::Instantiate {
            instance,
            guid,
            messages,
        } => {
            assert_eq!(instance, "fo");
            assert_eq!(guid, wrong);
            assert!(
                !messages.is_empty(),
                "FirstOrder should say why it refused the GUID"
            );
        }
        other => panic!("expected Instantiate, got {other:?}"),
    }
    assert!(
        message.contains("fmi2Instantiate returned NULL"),
        "{message}"
    );
    assert!(message.contains(wrong), "{message}");
    assert!(message.contains("the FMU logged: "), "{message}");
    assert!(
        message.starts_with(&archive.display().to_string()),
        "{message}"
    );
}
