//! Writes the compiled MuJoCo scene of the default 3D plant as MJB (`mj_saveModel`), for
//! MuJoCo's own tools (`python -m mujoco.viewer --mjcf`, `simulate`, the Python bindings):
//!
//! ```text
//! cargo run -p fmu-plant-3d --example scene_mjb -- scene.mjb [--sagittal-lock]
//! ```

use fmu_plant_3d::{menagerie_a1_xml, Plant3d, Plant3dConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: scene_mjb <out.mjb>")?;
    let config = Plant3dConfig {
        sagittal_lock: std::env::args()
            .nth(2)
            .is_some_and(|a| a == "--sagittal-lock"),
        ..Plant3dConfig::default()
    };
    let plant = Plant3d::new(config, menagerie_a1_xml())?;
    plant.model().save_to_file(&path)?;
    println!(
        "{path}: {} bodies, {} geoms, {} actuators, timestep {} s",
        plant.model().ffi().nbody,
        plant.model().ffi().ngeom,
        plant.model().ffi().nu,
        plant.config().internal_step_s
    );
    Ok(())
}
