//! Print the modelDescription.xml of the test oscillator (see `oscillator_fmu.rs`).

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    print!("{}", fmi_export::model_description::<common::Oscillator>());
}
