//! The A1JumpMPC variable table is generated from modelDescription/A1JumpMPC.xml, the FMU's
//! single source of truth.

fn main() {
    model_description::codegen::build_script("../../modelDescription/A1JumpMPC.xml");
}
