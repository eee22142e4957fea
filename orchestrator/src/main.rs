//! `orchestrator`: command-line front end of the co-simulation master.
//!
//! Every failure is printed as `error: ...` (with its causes) and exits with status 1;
//! command-line mistakes exit with status 2 (clap's convention); an optimisation stopped by
//! Ctrl-C exits with 130 after checkpointing.

// See lib.rs: errors are returned once per command.
#![allow(clippy::result_large_err)]

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use orchestrator::commands::{bench, check, export_ssp, inspect, optimize, robustness, scenario, simulate, study, torque_speed, view};

#[derive(Parser)]
#[command(name = "orchestrator", version, about = "FMI 2.0 and FMI 3.0 co-simulation master for the exoskeleton gait FMUs")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a system (default: the body + controller walking system) and write a CSV.
    Simulate(simulate::SimulateArgs),
    /// Check a system file against its FMUs without running it.
    Check(check::CheckArgs),
    /// Write the walking system (body + controller, their wiring, start posture and gait) as
    /// an SSP 1.0 package that other masters (libcosim) run.
    ExportSsp(export_ssp::ExportSspArgs),
    /// Print an FMU's variables (after the same checks as a simulation).
    Inspect(inspect::InspectArgs),
    /// Run one of the validation scenarios of SPEC 5 and plot it.
    Scenario(scenario::ScenarioArgs),
    /// Tune the controller's parameters by a particle swarm (the default) or CMA-ES.
    Optimize(optimize::OptimizeArgs),
    /// How large a push, step, slope, payload or slippery patch a gait survives: the
    /// disturbance battery, a table, robustness.json and a survival map.
    Robustness(robustness::RobustnessArgs),
    /// A grid of optimisations (seeds, options, subjects, body parameters) from one file, each
    /// a run directory; a finished run is skipped and an unfinished one resumed on a restart.
    Study(study::StudyArgs),
    /// The drive requirements of walks side by side: per joint peak and RMS torque, speed,
    /// power and the torque-speed envelopes (from optimize and scenario walk summaries).
    TorqueSpeed(torque_speed::TorqueSpeedArgs),
    /// Benchmark the optimiser: the full default run, its peak memory, and the speed-up
    /// from 1 thread to several (in process unless --fmi).
    BenchOptimize(bench::BenchArgs),
    /// The gait viewer: one self-contained HTML page of a run (figure, forces, plots,
    /// summary), or of two runs side by side, to open in a browser.
    View(view::ViewArgs),
}

fn main() -> ExitCode {
    // Rust ignores SIGPIPE, so `orchestrator inspect x.fmu | head` would panic in println! once
    // head exits; with the default action the process ends quietly, as other command-line tools do.
    #[cfg(unix)]
    // SAFETY: called first thing, before any other thread exists; SIG_DFL is a valid action.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let success = |()| ExitCode::SUCCESS;
    let result = match cli.command {
        Command::Simulate(args) => simulate::run(args).map(success),
        Command::Check(args) => check::run(args).map(success),
        Command::ExportSsp(args) => export_ssp::run(args).map(success),
        Command::Inspect(args) => inspect::run(args).map(success),
        Command::Scenario(args) => scenario::run(args).map(success),
        Command::Optimize(args) => optimize::run(args).map(optimize::RunEnd::exit_code),
        Command::Robustness(args) => robustness::run(args).map(success),
        Command::Study(args) => study::run(args).map(optimize::RunEnd::exit_code),
        Command::TorqueSpeed(args) => torque_speed::run(args).map(success),
        Command::BenchOptimize(args) => bench::run(args).map(success),
        Command::View(args) => view::run(args).map(success),
    };
    match result {
        Ok(code) => code,
        Err(error) => {
            eprintln!("error: {error}");
            let mut source = std::error::Error::source(&error);
            while let Some(cause) = source {
                eprintln!("  caused by: {cause}");
                source = cause.source();
            }
            ExitCode::FAILURE
        }
    }
}
