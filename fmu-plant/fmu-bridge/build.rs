//! The A1Bridge variable table is generated from modelDescription/A1Bridge.xml, the FMU's single
//! source of truth.

fn main() {
    model_description::codegen::build_script("../../modelDescription/A1Bridge.xml");
}
