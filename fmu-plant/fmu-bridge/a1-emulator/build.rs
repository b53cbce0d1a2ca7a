//! The emulator links libmujoco (through fmu-plant-3d): its binary and its tests find the
//! library `cargo xtask mujoco` unpacked through RUNPATH, as fmu-plant-3d's own tests do, so
//! no LD_LIBRARY_PATH is needed.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    let Some(dir) = std::env::var_os("MUJOCO_DYNAMIC_LINK_DIR").map(PathBuf::from) else {
        panic!(
            "MUJOCO_DYNAMIC_LINK_DIR is not set: build inside the workspace (its \
             .cargo/config.toml sets it) after `cargo xtask mujoco`"
        );
    };
    let abs = dir.canonicalize().unwrap_or(dir);
    // Every linked target: the binary, its unit tests and the integration tests.
    println!(
        "cargo:rustc-link-arg=-Wl,--enable-new-dtags,-rpath,{}",
        abs.display()
    );
}
