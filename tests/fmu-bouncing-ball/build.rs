//! The variable table is generated from modelDescription.xml, the FMU's single source of truth.

fn main() {
    model_description::codegen::build_script("modelDescription.xml");
}
