//! Runs the body model natively (no C ABI), printing a CSV: the reference for the fmpy
//! cross-checks. See `fmi_export::native` for the flags.

fn main() -> std::process::ExitCode {
    fmi_export::native::cli_main::<body::BodyFmu>()
}
