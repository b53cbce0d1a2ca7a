//! The A1Bridge variable table is generated from modelDescription/A1Bridge.xml, the FMU's single
//! source of truth.

fn main() {
    model_description::codegen::build_script("../../modelDescription/A1Bridge.xml");
    // The integration tests link two FMU crates as libraries, this one and fmu-plant (the
    // plant the bridge is checked against), and each defines the fmi2* C entry points of its
    // own FMU (`fmi2::export_fmu!`). The tests call neither set through the C names, but
    // whether the linker pulls both definitions in depends on how codegen units happen to be
    // cut (a clean non-incremental build did, an incremental one did not); either definition
    // is as good as the other for a symbol nobody calls. Only the test targets get this.
    println!("cargo:rustc-link-arg-tests=-Wl,--allow-multiple-definition");
}
