//! Cross-crate tests of the packaged FMUs (`target/fmu/*.fmu`, made by `cargo xtask fmus`).
//! This library holds only what the tests share: where the workspace, the FMUs and the
//! project's Python environment are, and how to read an entry of an FMU archive.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use std::io::Read;
use std::path::{Path, PathBuf};

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

/// Where the packaged FMUs are: `$A1_FMU_DIR`, else `target/fmu`.
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("A1_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target/fmu"))
}

/// Every packaged FMU, sorted. Panics (failing the test) if there are none: a test of the
/// packaged FMUs that finds nothing to test must not pass.
pub fn packaged_fmus() -> Vec<PathBuf> {
    let dir = fmu_dir();
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask fmus` first", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    assert!(
        !fmus.is_empty(),
        "no .fmu in {}: run `cargo xtask fmus` first",
        dir.display()
    );
    fmus
}

/// The path of one packaged FMU, failing clearly if it is missing.
pub fn fmu(name: &str) -> PathBuf {
    let p = fmu_dir().join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

/// `--replace` entries putting the freshly packaged jumping FMUs into the scenarios' system
/// (components Plant, Tracker and MPC), so a test runs what `cargo xtask fmus` just built.
pub fn jumping_fmus() -> Vec<(String, PathBuf)> {
    [
        ("Plant", "A1Plant"),
        ("Tracker", "A1JumpTracker"),
        ("MPC", "A1JumpMPC"),
    ]
    .iter()
    .map(|(component, model)| (component.to_string(), fmu(model)))
    .collect()
}

/// The Python with the oracles (FMPy, Pinocchio): `$A1_PYTHON`, else `target/venv/bin/python`.
pub fn python() -> PathBuf {
    let p = std::env::var_os("A1_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target/venv/bin/python"));
    assert!(
        p.exists(),
        "{} is missing: run `cargo xtask test` (or `cargo xtask venv`) to create the Python environment",
        p.display()
    );
    p
}

/// The bytes of one entry of a zip archive.
pub fn zip_entry(archive: &Path, name: &str) -> Vec<u8> {
    let file =
        std::fs::File::open(archive).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    let mut zip =
        zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    let mut entry = zip
        .by_name(name)
        .unwrap_or_else(|e| panic!("{}: no entry {name}: {e}", archive.display()));
    let mut data = Vec::new();
    entry
        .read_to_end(&mut data)
        .unwrap_or_else(|e| panic!("{}: {name}: {e}", archive.display()));
    data
}

/// The parsed modelDescription.xml of a packaged FMU.
pub fn model_description(archive: &Path) -> model_description::ModelDescription {
    let xml = zip_entry(archive, "modelDescription.xml");
    let text = String::from_utf8(xml).unwrap_or_else(|e| panic!("{}: {e}", archive.display()));
    model_description::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", archive.display()))
}
