//! Compiles the C half of the FMI logger callback. `fmi2CallbackLogger` is C-variadic, and
//! stable Rust can call such a function but not define one, so the variadic entry point and
//! its `vsnprintf` live in C and hand a finished string to Rust.

fn main() {
    println!("cargo:rerun-if-changed=csrc/fmi2_logger.c");
    cc::Build::new()
        .file("csrc/fmi2_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .compile("fmi_master_logger");
}
