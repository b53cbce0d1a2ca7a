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
    // The emulator links two FMU crates as libraries, fmu-bridge (the robot side of the wire)
    // and fmu-plant-3d (the 3D physics), and each defines the fmi2* C entry points of its own
    // FMU (`fmi2::export_fmu!`). The emulator never calls or exports any of them, but a
    // release build's larger codegen units pull both definitions in with code it does use, and
    // the link fails on the duplicates. Either definition is as good as the other for a symbol
    // nobody calls.
    println!("cargo:rustc-link-arg=-Wl,--allow-multiple-definition");
}
