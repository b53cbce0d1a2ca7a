//! What the controller FMUs load from their `resources/` folder: the gait library, checked
//! against the A1 parameters every part of the workspace shares.

use std::path::Path;

use a1_model::A1Params;
use gaits::library::Library;

/// The folder, inside the gait library's (and an FMU's `resources/`), of the library planned
/// for low friction that the slip detector switches to (`gaitgen all --mu 0.5 --out
/// gaits/library/low_friction`; [`crate::slip`]).
pub const LOW_FRICTION_DIR: &str = "low_friction";

/// Loads the low-friction library from `dir/low_friction`, if that folder exists (without
/// it the controller plays the main library only).
pub fn load_low_friction_library(dir: &Path) -> Result<Option<Library>, String> {
    let low = dir.join(LOW_FRICTION_DIR);
    if !low.is_dir() {
        return Ok(None);
    }
    load_library(&low).map(Some)
}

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
            // The files of the main library (not its low_friction/ folder).
            if p.is_dir() {
                continue;
            }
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

    #[test]
    fn the_low_friction_library_is_shipped_and_planned_for_its_cone() {
        let lib = load_low_friction_library(&Library::default_dir())
            .expect("loads")
            .expect("gaits/library/low_friction exists");
        let main = load_library(&Library::default_dir()).expect("loads");
        for kind in [
            gaits::gait::GaitKind::Start,
            gaits::gait::GaitKind::Periodic,
            gaits::gait::GaitKind::Stop,
        ] {
            assert_eq!(lib.range(kind), main.range(kind), "{kind:?}");
            for g in lib.gaits(kind) {
                assert_eq!(g.settings.mu, crate::gait_mpc::LOW_FRICTION_MU, "{kind:?}");
            }
        }
        // A folder without one is no error: there is no low-friction library.
        let empty = tempfile::tempdir().expect("temp dir");
        assert!(load_low_friction_library(empty.path())
            .expect("no error")
            .is_none());
    }
}
