//! Shared helpers of the gait tests.
#![allow(dead_code)]

pub mod plant;

use gait_optimizer::model::GaitModel;
use gaits::gait::{Gait, GaitKind};
use gaits::library::Library;

/// Every gait file of the checked-in library, loaded against the current model.
pub fn stored_gaits() -> Vec<(String, Gait)> {
    let model = GaitModel::nominal();
    let dir = Library::default_dir();
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("library folder exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let g = Gait::load(&p, &model.params).unwrap_or_else(|e| panic!("{e}"));
            (p.display().to_string(), g)
        })
        .collect()
}

/// The stored gait of `kind` and distance `d`.
pub fn stored(kind: GaitKind, d: f64) -> Gait {
    let path = Library::default_dir().join(Gait::file_name(kind, d));
    Gait::load(&path, &GaitModel::nominal().params).unwrap_or_else(|e| panic!("{e}"))
}
