//! The importer against an FMU that misbehaves on purpose (tests/fixtures/misbehaving_fmu.c,
//! compiled here with the system C compiler): warnings, discards, fatal errors, statuses
//! outside the enum, NULL strings, long and printf-formatted log messages, a missing symbol
//! and a wrong types platform.
#![cfg(target_os = "linux")]

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{kind, minimal_xml, Scratch};
use fmi_master::{
    CallErrorKind, Fmu, ImportErrorKind, Instance, Status, StatusKind, LIBRARY_SUFFIX, PLATFORM,
};

const ID: &str = "Misbehaving";

fn compile(out: &Path, flags: &[&str]) {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/misbehaving_fmu.c");
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let status = Command::new(&compiler)
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(out)
        .arg(&source)
        .args(flags)
        .status()
        .unwrap_or_else(|e| panic!("cannot run the C compiler {compiler:?} (set CC): {e}"));
    assert!(
        status.success(),
        "{compiler} failed on {}",
        source.display()
    );
}

/// Packages the fixture, built with `flags`, under `xml`.
fn package(scratch: &Scratch, xml: &str, flags: &[&str]) -> PathBuf {
    let library = scratch.path("fixture.so");
    compile(&library, flags);
    let bytes = std::fs::read(&library).unwrap();
    let archive = scratch.path("misbehaving.fmu");
    let binary = format!("binaries/{PLATFORM}/{ID}.{LIBRARY_SUFFIX}");
    common::write_zip(
        &archive,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (binary.as_str(), &bytes),
        ],
    );
    archive
}

fn open(scratch: &Scratch) -> Fmu {
    let archive = package(scratch, &minimal_xml(ID, "{m}"), &[]);
    Fmu::open_with(&archive, &scratch.options()).unwrap()
}

fn quiet(fmu: &Fmu, name: &str) -> Instance {
    let inst = fmu.instantiate(name, false, true).unwrap();
    inst.log().set_echo(None);
    inst
}

/// How often the fixture's fmi2FreeInstance ran, read from the very library the FMU loaded
/// (dlopen of the same file hands back the same copy).
fn free_count(fmu: &Fmu) -> i32 {
    let path = fmu
        .dir()
        .join(format!("binaries/{PLATFORM}/{ID}.{LIBRARY_SUFFIX}"));
    // SAFETY: the fixture's library, already loaded by the FMU; the symbol is
    // `int misbehaving_free_count(void)`.
    unsafe {
        let lib = libloading::Library::new(&path).unwrap();
        let count: libloading::Symbol<'_, unsafe extern "C" fn() -> i32> =
            lib.get("misbehaving_free_count").unwrap();
        count()
    }
}

#[test]
fn log_messages_are_formatted_whole_and_carry_the_resource_uri() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let inst = quiet(&fmu, "talker");
    let records = inst.log().records();
    let expected = format!("resources={} int=42 real=2.50", fmu.resource_uri());
    assert_eq!(records[0].message, expected);
    assert_eq!(records[0].category, "test");
    assert_eq!(records[0].status, Status::Ok);
    assert!(records[0].from_fmu);
    assert_eq!(records[1].message, format!("big:{}", "z".repeat(5000)));
    assert!(!records[1].truncated);
    assert_eq!(records[2].message, "");
    assert_eq!(records[2].category, "");
    assert!(fmu.resource_uri().starts_with("file:///"));
    assert!(fmu.resource_uri().ends_with("/resources/"));
}

#[test]
fn warning_passes_and_is_noted_in_the_log() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let mut inst = quiet(&fmu, "warner");
    inst.set_real(&[1], &[3.0]).unwrap();
    let records = inst.log().records();
    assert!(records.iter().any(|r| r.from_fmu
        && r.status == Status::Warning
        && r.message == "value 3 is suspicious"));
    assert!(records
        .iter()
        .any(|r| !r.from_fmu && r.message == "fmi2SetReal returned fmi2Warning"));
}

#[test]
fn discard_is_an_error_naming_instance_function_status_and_message() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let mut inst = quiet(&fmu, "stepper");
    let err = inst.do_step(0.0, 2.0, true).unwrap_err();
    assert_eq!(err.status(), Some(Status::Discard));
    assert_eq!(
        err.to_string(),
        "instance \"stepper\": fmi2DoStep: returned fmi2Discard; the FMU logged: \
         fmi2Discard [test]: step of 2 s is too long"
    );
    // Only what was logged during the failing call is attached.
    assert_eq!(err.messages().len(), 1);
    // The instance is still usable.
    inst.do_step(0.0, 0.5, true).unwrap();
    assert!(!fmu.is_fatal());
}

#[test]
fn status_outside_the_enum_is_an_error_with_the_number() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let inst = quiet(&fmu, "bogus");
    let mut v = [0];
    let err = inst.get_integer(&[99], &mut v).unwrap_err();
    assert!(
        matches!(err.kind(), CallErrorKind::InvalidStatus { raw: 7, .. }),
        "{err}"
    );
    assert!(
        err.to_string()
            .contains("returned 7, which is not an fmi2Status"),
        "{err}"
    );
    assert!(
        err.to_string().contains("returning a bogus status"),
        "{err}"
    );
    let err = inst.get_status(StatusKind::DoStep).unwrap_err();
    assert!(
        matches!(err.kind(), CallErrorKind::BadOutput { .. }),
        "{err}"
    );
}

#[test]
fn null_string_is_refused_naming_the_value_reference() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let inst = quiet(&fmu, "strings");
    assert_eq!(inst.get_string(&[0, 2]).unwrap(), vec!["text", "text"]);
    let err = inst.get_string(&[0, 1]).unwrap_err();
    assert!(
        err.to_string()
            .contains("NULL for String value reference 1"),
        "{err}"
    );
}

#[test]
fn status_queries_and_value_conversions() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let mut inst = quiet(&fmu, "status");
    assert_eq!(
        inst.get_real_status(StatusKind::LastSuccessfulTime)
            .unwrap(),
        0.5
    );
    assert!(inst.get_boolean_status(StatusKind::Terminated).unwrap());
    assert_eq!(
        inst.get_string_status(StatusKind::Pending).unwrap(),
        "status text"
    );
    let err = inst.get_integer_status(StatusKind::DoStep).unwrap_err();
    assert_eq!(err.status(), Some(Status::Discard));
    let mut b = [false; 3];
    inst.get_boolean(&[1, 2, 3], &mut b).unwrap();
    assert_eq!(b, [true, false, true]);
    inst.set_debug_logging(true, &["logAll", "test"]).unwrap();
    let records = inst.log().records();
    assert!(records.iter().any(|r| r.message == "category logAll"));
    assert!(records.iter().any(|r| r.message == "category test"));
}

#[test]
fn capabilities_the_xml_does_not_declare_are_not_called() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let mut inst = quiet(&fmu, "plain");
    let before = inst.log().records().len();
    let err = inst.get_fmu_state().unwrap_err();
    assert!(
        matches!(
            err.kind(),
            CallErrorKind::Unsupported {
                capability: "canGetAndSetFMUstate"
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string().contains("canGetAndSetFMUstate=\"false\""),
        "{err}"
    );
    let err = inst.deserialize_fmu_state(&[1, 2, 3]).unwrap_err();
    assert!(
        matches!(err.kind(), CallErrorKind::Unsupported { .. }),
        "{err}"
    );
    let mut out = [0.0];
    let err = inst
        .get_directional_derivative(&[0], &[1], &[1.0], &mut out)
        .unwrap_err();
    assert!(
        matches!(err.kind(), CallErrorKind::Unsupported { .. }),
        "{err}"
    );
    assert_eq!(
        inst.log().records().len(),
        before,
        "the FMU was called anyway"
    );
}

#[test]
fn drop_frees_each_instance_once() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let a = quiet(&fmu, "a");
    let b = quiet(&fmu, "b");
    assert_eq!(free_count(&fmu), 0);
    drop(a);
    assert_eq!(free_count(&fmu), 1);
    drop(b);
    assert_eq!(free_count(&fmu), 2);
}

#[test]
fn fatal_stops_every_further_call_into_the_fmu() {
    let scratch = Scratch::new();
    let fmu = open(&scratch);
    let mut inst = quiet(&fmu, "doomed");
    let mut sibling = quiet(&fmu, "sibling");
    let err = inst.do_step(0.0, 1000.0, true).unwrap_err();
    assert_eq!(err.status(), Some(Status::Fatal));
    assert!(err.to_string().contains("broke everything"), "{err}");
    assert!(fmu.is_fatal());

    // No function of any instance may be called after fmi2Fatal.
    let err = sibling.do_step(0.0, 0.1, true).unwrap_err();
    assert!(matches!(err.kind(), CallErrorKind::AfterFatal), "{err}");
    let mut x = [0.0];
    assert!(matches!(
        inst.get_real(&[0], &mut x).unwrap_err().kind(),
        CallErrorKind::AfterFatal
    ));
    let (kind, _) = kind(fmu.instantiate("late", false, false));
    assert!(
        matches!(kind, ImportErrorKind::AfterFatal { .. }),
        "{kind:?}"
    );

    // Not even fmi2FreeInstance.
    drop(inst);
    drop(sibling);
    assert_eq!(free_count(&fmu), 0);
}

#[test]
fn library_missing_one_function_names_exactly_that_one() {
    let scratch = Scratch::new();
    let archive = package(&scratch, &minimal_xml(ID, "{m}"), &["-DOMIT_CANCEL_STEP"]);
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    match kind {
        ImportErrorKind::MissingSymbols { library, missing } => {
            assert_eq!(library, format!("{ID}.{LIBRARY_SUFFIX}"));
            assert_eq!(missing, vec!["fmi2CancelStep"]);
        }
        other => panic!("expected MissingSymbols, got {other:?}"),
    }
    assert!(
        message.ends_with("Misbehaving.so does not export fmi2CancelStep"),
        "{message}"
    );
}

#[test]
fn wrong_types_platform_is_refused() {
    let scratch = Scratch::new();
    let archive = package(&scratch, &minimal_xml(ID, "{m}"), &["-DBAD_PLATFORM"]);
    let (kind, message) = kind(Fmu::open_with(&archive, &scratch.options()));
    assert!(
        matches!(
            kind,
            ImportErrorKind::Abi {
                function: "fmi2GetTypesPlatform",
                ..
            }
        ),
        "{kind:?}"
    );
    assert!(
        message.contains(
            "fmi2GetTypesPlatform returned \"wrongplatform\" where FMI 2.0 requires \"default\""
        ),
        "{message}"
    );
}

#[test]
fn once_per_process_fmu_refuses_a_second_live_instance() {
    let scratch = Scratch::new();
    let xml = minimal_xml(ID, "{m}").replace(
        &format!("<CoSimulation modelIdentifier=\"{ID}\"/>"),
        &format!(
            "<CoSimulation modelIdentifier=\"{ID}\" canBeInstantiatedOnlyOncePerProcess=\"true\"/>"
        ),
    );
    let archive = package(&scratch, &xml, &[]);
    let fmu = Fmu::open_with(&archive, &scratch.options()).unwrap();
    let first = quiet(&fmu, "first");
    let (kind, _) = kind(fmu.instantiate("second", false, false));
    assert!(
        matches!(kind, ImportErrorKind::AlreadyInstantiated { .. }),
        "{kind:?}"
    );
    drop(first);
    let _third = quiet(&fmu, "third");
}
