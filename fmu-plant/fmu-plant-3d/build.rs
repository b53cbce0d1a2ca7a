//! The A1Plant3D variable table is generated from modelDescription/A1Plant3D.xml, the FMU's
//! single source of truth; the guarded MuJoCo calls (csrc/guard.c) are compiled against the
//! headers `cargo xtask mujoco` unpacked beside the library; and the binaries find libmujoco:
//! the FMU's cdylib beside itself (`$ORIGIN`, where the FMU archive carries
//! `libmujoco.so.<version>`), this crate's tests, benches and examples in the unpacked
//! directory itself.

use std::path::PathBuf;

fn main() {
    model_description::codegen::build_script("../../modelDescription/A1Plant3D.xml");

    println!("cargo:rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    println!("cargo:rerun-if-changed=csrc/guard.c");
    let lib_dir = std::env::var_os("MUJOCO_DYNAMIC_LINK_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            panic!(
                "MUJOCO_DYNAMIC_LINK_DIR is not set: build inside the workspace (its \
                 .cargo/config.toml sets it) after `cargo xtask mujoco`"
            )
        });
    let include = lib_dir
        .parent()
        .map(|p| p.join("include"))
        .filter(|p| p.join("mujoco/mujoco.h").is_file())
        .unwrap_or_else(|| {
            panic!(
                "no MuJoCo headers beside {} (expected ../include/mujoco/mujoco.h): run \
                 `cargo xtask mujoco`",
                lib_dir.display()
            )
        });
    cc::Build::new()
        .file("csrc/guard.c")
        .include(&include)
        .flag_if_supported("-std=c11")
        .warnings(true)
        .compile("a1p3d_guard");

    // RUNPATH (new dtags): the FMU's own directory first, so the packaged copy is found
    // without LD_LIBRARY_PATH.
    println!("cargo:rustc-link-arg-cdylib=-Wl,--enable-new-dtags,-rpath,$ORIGIN");
    let abs = lib_dir.canonicalize().unwrap_or(lib_dir);
    for kind in ["tests", "benches", "examples"] {
        println!(
            "cargo:rustc-link-arg-{kind}=-Wl,--enable-new-dtags,-rpath,{}",
            abs.display()
        );
    }
}
