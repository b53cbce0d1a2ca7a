//! What every packaged FMU must be, whatever its model: the FMI 2.0 archive layout, and a
//! shared object that exports the 34 `fmi2*` functions and nothing else of ours.

use std::collections::BTreeSet;

use object::{Object, ObjectSymbol};
use tests::{model_description, packaged_fmus, zip_entry};

#[test]
fn every_fmu_has_the_standard_layout() {
    for fmu in packaged_fmus() {
        let md = model_description(&fmu);
        let cs = md.co_simulation.as_ref().expect("a co-simulation FMU");
        let stem = fmu.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
        assert_eq!(
            cs.model_identifier,
            stem,
            "{}: file name is not the model identifier",
            fmu.display()
        );
        assert!(
            cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state,
            "{}",
            fmu.display()
        );
        assert!(
            !cs.provides_directional_derivative,
            "{}: declared but not supported",
            fmu.display()
        );
        let doc = zip_entry(&fmu, "documentation/index.html");
        let doc = String::from_utf8_lossy(&doc);
        for v in &md.model_variables {
            assert!(
                doc.contains(&v.name.replace('&', "&amp;").replace('<', "&lt;")),
                "{}: documentation lacks {}",
                fmu.display(),
                v.name
            );
        }
    }
}

#[test]
fn shared_objects_export_exactly_the_fmi2_functions() {
    let expected: BTreeSet<&str> = fmi2::abi::CS_FUNCTION_NAMES.iter().copied().collect();
    assert_eq!(expected.len(), 34);
    for fmu in packaged_fmus() {
        let md = model_description(&fmu);
        let id = &md.co_simulation.as_ref().expect("cs").model_identifier;
        let so = zip_entry(&fmu, &format!("binaries/linux64/{id}.so"));
        let file = object::File::parse(&*so).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
        let exported: BTreeSet<String> = file
            .dynamic_symbols()
            .filter(|s| s.is_definition() && s.is_global())
            .filter_map(|s| s.name().ok().map(str::to_string))
            .collect();
        let exported: BTreeSet<&str> = exported.iter().map(String::as_str).collect();
        let missing: Vec<_> = expected.difference(&exported).collect();
        let extra: Vec<_> = exported.difference(&expected).collect();
        assert!(missing.is_empty(), "{}: missing {missing:?}", fmu.display());
        assert!(
            extra.is_empty(),
            "{}: exports more than fmi2*: {extra:?}",
            fmu.display()
        );
    }
}
