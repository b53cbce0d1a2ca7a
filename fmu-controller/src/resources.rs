//! What the controller FMUs load from their `resources/` folder: the gait library, checked
//! against the A1 parameters every part of the workspace shares.

use std::path::Path;

use a1_model::A1Params;
use gaits::library::Library;

/// Loads the gait library from `dir` (an FMU's `resources/`); a library made for other robot
/// parameters is refused with a message that says how to regenerate it.
pub fn load_library(dir: &Path) -> Result<Library, String> {
    Library::load_dir(dir, &A1Params::nominal())
        .map_err(|e| format!("cannot load the gait library from {}: {e}", dir.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_library_made_for_another_robot_is_refused_with_the_fix() {
        let src = Library::default_dir();
        let dir = tempfile::tempdir().expect("temp dir");
        let mut tampered = false;
        for e in std::fs::read_dir(&src).expect("library dir") {
            let p = e.expect("entry").path();
            let Some(name) = p.file_name() else { continue };
            let mut text = std::fs::read_to_string(&p).expect("readable");
            // One file of another robot is enough to refuse the whole library.
            if !tampered && p.extension().is_some_and(|x| x == "json") {
                let fp = A1Params::nominal().fingerprint_hex();
                text = text.replacen(&fp, "0123456789abcdef", 1);
                tampered = true;
            }
            std::fs::write(dir.path().join(name), text).expect("writable");
        }
        assert!(tampered);
        let e = load_library(dir.path()).expect_err("refused");
        assert!(e.contains("regenerate the library with"), "{e}");
        assert!(load_library(&src).is_ok());
    }
}
