//! Prints the body FMU's `modelDescription.xml` to stdout (used by `cargo xtask fmu`).

fn main() {
    print!("{}", fmi_export::model_description::<body::BodyFmu>());
}
