//! Prints the controller FMU's `modelDescription.xml` (generated from its variable table,
//! so it always matches the binary's GUID) to standard output.

fn main() {
    print!(
        "{}",
        fmi_export::model_description::<controller::ControllerFmu>()
    );
}
