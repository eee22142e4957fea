//! # orchestrator: FMI 2.0 and FMI 3.0 co-simulation master for the exoskeleton gait FMUs
//!
//! Rooms by concern:
//!
//! * Import: [`fmu`] (FMI 2.0 and 3.0 Co-Simulation FMUs: safe extraction, model description
//!   checks, [`fmu::load`]), [`ssp`] (SSP 1.0 packages, read as systems and written by
//!   `export-ssp`), [`system`] (TOML system descriptions and the checks every system passes).
//! * [`master`]: the lockstep master and its coupling schemes, over the [`master::slave::Slave`]
//!   trait; [`master::simulate`] runs a system, [`master::record`] writes its CSV.
//! * [`walking`]: the walking evaluation the optimiser calls, over FMUs or in-process cores
//!   ([`walking::monolithic`]), or with the cores called directly ([`walking::direct`], the
//!   benchmark's baseline); its stop rules and fitness ([`walking::scoring`]) and the
//!   optimiser's objective ([`walking::objective`]).
//! * [`gait`]: heel strikes, a steady gait cycle and its correlation with Winter's, the
//!   ground force, and the drives' torque-speed envelopes ([`gait::torque_speed`]);
//!   [`plots`] and [`scenarios`]: the figures and SPEC 5's validation runs; [`report`]: what
//!   an optimisation leaves to read (`fitness.png`, the best gait's replay and summary);
//!   [`viewer`]: the gait viewer, one self-contained HTML page of a run or two.
//! * [`commands`]: the CLI, one module per subcommand (`simulate`, `check`, `export-ssp`,
//!   `inspect`, `scenario`, `optimize`, `robustness`, `torque-speed`, `bench-optimize`, `view`), each a
//!   thin layer over these; [`subject`]: who walks, in which exoskeleton (`--subject`).

// Errors carry the file, instance and variable they are about; they are returned once per
// run (never per communication step, where `SlaveError` is small), so their size is no cost.
#![allow(clippy::result_large_err)]

pub mod commands;
pub mod error;
pub mod fmu;
pub mod gait;
pub mod locate;
pub mod master;
pub mod plots;
pub mod report;
pub mod robustness;
pub mod scenarios;
pub mod ssp;
pub mod study;
pub mod subject;
pub mod system;
pub mod viewer;
pub mod walking;

pub use error::{Error, ImportError, SlaveError, SspError, SystemError};
