//! Importing FMI 2.0 Co-Simulation FMUs: safe extraction ([`archive`]), model description
//! checks ([`description`]), one instance called through the library the `fmi` crate loads
//! (`instance`), and the [`FmiSlave`] that drives it as a [`crate::slave::Slave`].

pub mod archive;
pub mod description;
mod instance;
mod slave;

pub use archive::{extract, extract_with_limits, ExtractLimits, ExtractedFmu};
pub use description::{Causality, Dependencies, ModelInterface, VarType, VariableInfo};
pub use slave::FmiSlave;

use std::path::Path;

use crate::error::ImportError;

/// Extracts an FMU and checks its model description, without loading its binary.
/// Used to validate a system before anything runs.
pub fn inspect(path: &Path) -> Result<(ExtractedFmu, ModelInterface), ImportError> {
    let extracted = extract(path)?;
    let interface = ModelInterface::parse(path, &extracted.model_description_xml)?;
    Ok((extracted, interface))
}

/// The platform folder under `binaries/` where FMI 2.0 puts this platform's library.
pub fn platform_folder() -> Option<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") | ("linux", "aarch64") => Some("linux64"),
        ("linux", "x86") => Some("linux32"),
        ("windows", "x86_64") => Some("win64"),
        ("windows", "x86") => Some("win32"),
        ("macos", "x86_64") | ("macos", "aarch64") => Some("darwin64"),
        _ => None,
    }
}
