//! The A1JumpTracker variable table is generated from modelDescription/A1JumpTracker.xml, the FMU's
//! single source of truth.

fn main() {
    model_description::codegen::build_script("../../modelDescription/A1JumpTracker.xml");
}
