//! Helpers shared by the importer's integration tests: finding the packaged test FMUs and
//! building hostile or broken archives on the fly.
#![allow(dead_code)] // each test binary uses its own subset

pub mod probe;
pub mod sim;

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use fmi_master::{ImportError, ImportErrorKind, OpenOptions};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipArchive, ZipWriter};

/// `$A1_FMU_DIR`, else `<workspace>/target/fmu`.
pub fn fmu_dir() -> PathBuf {
    match std::env::var_os("A1_FMU_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => workspace_root().join("target/fmu"),
    }
}

/// The workspace root: the nearest folder above this package holding `Cargo.lock` (the CLI's
/// tests share this module from another package).
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .unwrap_or(here)
        .to_path_buf()
}

/// A packaged test FMU, e.g. `fmu("FirstOrder")`. Fails the test (not skips it) when the
/// package is absent, since these tests are the importer's proof of work.
pub fn fmu(name: &str) -> PathBuf {
    let path = fmu_dir().join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} not found: run `cargo xtask fmus` first (or point A1_FMU_DIR at a folder holding it)",
        path.display()
    );
    path
}

/// The entries of an archive, in order, as (name, bytes).
pub fn read_entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut archive = ZipArchive::new(fs::File::open(path).unwrap()).unwrap();
    (0..archive.len())
        .map(|i| {
            let mut f = archive.by_index(i).unwrap();
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).unwrap();
            (f.name().unwrap().to_string(), bytes)
        })
        .collect()
}

/// Writes a deflated archive of the given entries.
pub fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let mut zip = ZipWriter::new(fs::File::create(path).unwrap());
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(*name, options).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
}

/// A scratch folder for one test: the archive goes in `dir`, and extraction happens under
/// `temp_root`, which the test can check is left empty.
pub struct Scratch {
    pub dir: tempfile::TempDir,
    pub temp_root: PathBuf,
}

impl Scratch {
    pub fn new() -> Scratch {
        let dir = tempfile::tempdir().unwrap();
        let temp_root = dir.path().join("extract");
        fs::create_dir(&temp_root).unwrap();
        Scratch { dir, temp_root }
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    pub fn options(&self) -> OpenOptions {
        OpenOptions {
            temp_root: Some(self.temp_root.clone()),
            ..OpenOptions::default()
        }
    }

    /// Nothing may be left behind by a failed (or finished) open.
    pub fn assert_extraction_root_empty(&self) {
        let left: Vec<_> = fs::read_dir(&self.temp_root)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert!(left.is_empty(), "left behind: {left:?}");
    }

    /// Nothing may have been written next to the archive except the archive itself and the
    /// extraction root.
    pub fn assert_nothing_escaped(&self, archive: &str) {
        let mut names: Vec<String> = fs::read_dir(self.dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, vec![archive.to_string(), "extract".to_string()]);
    }
}

/// A minimal valid co-simulation modelDescription.xml for model identifier `id`.
pub fn minimal_xml(id: &str, guid: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{guid}">
  <CoSimulation modelIdentifier="{id}"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#
    )
}

pub fn kind(result: Result<impl std::fmt::Debug, ImportError>) -> (ImportErrorKind, String) {
    let err = result.expect_err("the FMU was accepted");
    let message = err.to_string();
    (err.into_kind(), message)
}
