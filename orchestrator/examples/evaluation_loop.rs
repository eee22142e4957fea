//! Profiling aid: the walking evaluation of `benches/walking.rs` run a fixed number of times,
//! so that an instruction counter gives a repeatable cost per evaluation:
//!
//! `valgrind --tool=callgrind target/release/examples/evaluation_loop [in-process|fmi] [RUNS]`
//!
//! (the `fmi` case needs `cargo xtask fmu` first). Compare two run counts and divide the
//! difference to remove the set-up cost.

use std::path::Path;

use orchestrator::system::{load_and_resolve, resolve, SystemDescription};
use orchestrator::walking::WalkingEvaluator;
use orchestrator::{locate, monolithic};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "in-process".into());
    let runs: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(10);
    let mut evaluator = match path.as_str() {
        "in-process" => {
            let description = SystemDescription::default_walking(Path::new("unused"));
            let system = resolve(&description, monolithic::walking_interfaces())?;
            WalkingEvaluator::new(&system, monolithic::walking_slaves(), monolithic::controller_parameter_names())?
        }
        "fmi" => {
            let system = load_and_resolve(&SystemDescription::default_walking(&locate::default_fmu_dir()))?;
            WalkingEvaluator::from_fmus(&system, monolithic::controller_parameter_names())?
        }
        other => return Err(format!("unknown path {other:?}: use in-process or fmi").into()),
    };
    let params = monolithic::default_controller_parameters();
    let mut simulated = 0.0;
    for _ in 0..runs {
        simulated += evaluator.evaluate(&params)?.metrics.time;
    }
    println!("{path}: {runs} evaluations, {simulated:.3} s simulated");
    Ok(())
}
