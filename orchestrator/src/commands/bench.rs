//! `orchestrator bench-optimize`: the optimiser's benchmark (the full default run, its peak
//! memory, the speed-up from 1 thread to several, the machine's parallel ceiling), and the
//! comparison of the swarm with CMA-ES on the gait problem (`--compare-optimizers`); not run
//! in CI.

use std::path::PathBuf;

use clap::Args;

use super::optimize::{
    load_average, peak_resident_mib, pso_error, CheckArgs, CmaesArgs, SwarmArgs,
    DEFAULT_EVALUATIONS, DEFAULT_ITERATIONS, STOP,
};
use crate::error::Error;
use crate::locate;
use crate::report::{add_summary_to_best_json, best_gait, step_check, BestSummary};

/// `orchestrator bench-optimize`: the optimiser's benchmark (not run in CI).
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Swarm size of the full run and of the speed-up runs.
    #[arg(long, default_value_t = 60)]
    pub particles: usize,
    /// Iterations of the full run (0: skip it).
    #[arg(long, default_value_t = DEFAULT_ITERATIONS)]
    pub iterations: usize,
    /// Worker threads of the full run; the speed-up is measured from 1 to this many.
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
    /// Iterations of each speed-up run (0: skip the speed-up measurement). Default: as many
    /// as the full run (300 when it is skipped), so that the speed-up measured is that of the
    /// optimisation itself; a short run weights the first iterations, whose batches are mostly
    /// falls of a few milliseconds.
    #[arg(long)]
    pub speedup_iterations: Option<usize>,
    /// Iterations of the interleaved speed-up measurement, made last (0: skip it; default: as
    /// many as the full run, 300 when it is skipped): one swarm whose every batch is evaluated
    /// on 1 thread and then on `--threads`, so that the machine's drift, which spreads whole
    /// runs timed minutes apart by several percent, hits both timings of each batch alike.
    #[arg(long)]
    pub interleaved_iterations: Option<usize>,
    /// Positions per thread of the parallel-ceiling measurement, made before the speed-up
    /// runs (0: skip it). A random position is a gait that falls almost at once (a few ms
    /// of computing), so a few hundred are needed for seconds of work.
    #[arg(long, default_value_t = CEILING_POSITIONS)]
    pub ceiling_positions: usize,
    /// Repeats of the speed-up measurement: the 1-thread and the many-thread runs alternate
    /// this many times, and the ceiling's positions are split into as many rounds of 1 then
    /// many threads. The speed-ups are ratios of summed times, which evens out the drifting
    /// speed of a virtual machine's cores (a 1-thread run alone varies by ±10 % here).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    pub repeats: u32,
    /// Fitness function: eq10, torque-power, speed-target, effort.
    #[arg(long, default_value = "eq10")]
    pub fitness: crate::walking::scoring::FitnessKind,
    #[command(flatten)]
    pub request: super::optimize::GaitRequestArgs,
    /// Random seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[command(flatten)]
    pub swarm: SwarmArgs,
    #[command(flatten)]
    pub check: CheckArgs,
    /// Evaluate through the FMUs (the product) instead of in process (the default here).
    #[arg(long)]
    pub fmi: bool,
    /// Directory with body.fmu and controller.fmu (default: <workspace>/target/fmu).
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Directory with another winter2009_gait_cycle.csv for the best gait's analysis (default:
    /// the built-in copy of Winter's cycle).
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
    /// Keep the runs and `bench.json` here (must not exist; default: a temporary directory).
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Instead of the timings: the swarm (`--particles`, `--pso`) against CMA-ES (`--population`,
    /// `--sigma0`, `--restarts`) on `--seeds` seeds at `--evaluations` evaluations each; writes
    /// `compare.json` and `compare.md` (best score, walkers at h, h/2 and h/4, the evaluation of
    /// the first 10-s walker).
    #[arg(long)]
    pub compare_optimizers: bool,
    /// `--compare-optimizers`: seeds 1..=N of each optimiser.
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u64).range(1..))]
    pub seeds: u64,
    #[command(flatten)]
    pub cmaes: CmaesArgs,
}

/// One timed optimisation of the benchmark.
#[derive(Debug, serde::Serialize)]
pub struct BenchRun {
    pub particles: usize,
    pub iterations: usize,
    pub threads: usize,
    pub wall_s: f64,
    /// Of `wall_s`: waiting for the batches of evaluations (the parallel part).
    pub evaluation_s: f64,
    /// Of `wall_s`: the serial swarm update (moves and best updates).
    pub swarm_update_s: f64,
    /// Of `wall_s`: waiting for the writes of history, best record and checkpoints (the last
    /// two are written with their fsyncs by a thread of their own while the next batch runs).
    pub recording_s: f64,
    pub evaluations: u64,
    pub evaluations_per_second: f64,
    pub best_fitness: f64,
    /// Load averages (1, 5, 15 min) before and after.
    pub load_before: Option<String>,
    pub load_after: Option<String>,
}

/// What `bench-optimize` measured (written to `<out_dir>/bench.json`).
#[derive(Debug, serde::Serialize)]
pub struct BenchReport {
    pub in_process: bool,
    pub fitness: crate::walking::scoring::FitnessKind,
    pub seed: u64,
    pub cores: usize,
    pub full: Option<BenchRun>,
    /// Peak resident memory (MiB), read after the full run and before the speed-up runs.
    pub peak_resident_mib: Option<f64>,
    /// The full run's best gait.
    pub best: Option<BestSummary>,
    /// 1 thread, then `threads` threads, same seed and sizes.
    pub speedup_runs: Vec<BenchRun>,
    /// Every batch of one run timed on 1 thread and then on `threads` (`--interleaved-iterations`).
    pub interleaved: Option<InterleavedRun>,
    pub speedup: Option<f64>,
    /// The speed-up of each 1-thread / many-thread pair of runs: their spread shows how much
    /// the machine's speed drifted.
    pub speedup_per_repeat: Vec<f64>,
    /// The speed-up of the evaluation time alone (without the serial update and recording).
    pub evaluation_speedup: Option<f64>,
    /// The speed-up runs gave identical histories (determinism across thread counts).
    pub speedup_runs_identical: Option<bool>,
    /// What the machine itself allows for `threads` threads.
    pub parallel_ceiling: Option<ParallelCeiling>,
    /// `speedup / parallel_ceiling.ceiling`: the share of the machine's speed-up that the
    /// optimiser achieves; what is missing is lost to the synchronous iterations (idle
    /// cores at the end of each batch, the serial swarm update), not to the hardware.
    pub speedup_efficiency: Option<f64>,
}

/// The interleaved speed-up measurement of `bench-optimize` ([`optim::interleaved_speedup`]).
#[derive(Debug, serde::Serialize)]
pub struct InterleavedRun {
    pub particles: usize,
    pub iterations: usize,
    pub threads: usize,
    /// Summed wall time of the batches on 1 thread (s).
    pub one_thread_s: f64,
    /// Summed wall time of the same batches on `threads` threads (s).
    pub many_threads_s: f64,
    pub speedup: f64,
    /// Of the workers' time on `threads` threads, the share spent evaluating (the rest they
    /// waited at the end of batches).
    pub utilisation: f64,
    /// The evaluations' summed time on `threads` threads against on 1: how much each one was
    /// slowed by the other cores being busy (the machine's part).
    pub slowdown: f64,
    pub best_fitness: Option<f64>,
}

/// Default of `--ceiling-positions`.
pub const CEILING_POSITIONS: usize = 250;

/// The speed-up the machine gives with no synchronisation at all: the same evaluations,
/// once on 1 thread and once split over `threads` threads that never wait for one another.
///
/// Two independent CPU-bound processes on a (virtual) 2-core machine need not run twice as
/// fast as one (shared caches and memory bandwidth, frequency scaling, hypervisor
/// scheduling), so this ceiling, rather than `threads`, is what the optimiser's speed-up
/// should be compared with.
#[derive(Debug, serde::Serialize)]
pub struct ParallelCeiling {
    pub threads: usize,
    /// Rounds of 1 thread then `threads` threads, each over its part of the positions.
    pub rounds: usize,
    /// Distinct positions; every thread evaluates all of them, so that the threads' shares
    /// are identical and the split itself cannot be unbalanced.
    pub positions_per_thread: usize,
    /// Wall time (s) of one thread evaluating every thread's share in turn (all rounds).
    pub one_thread_s: f64,
    /// Wall time (s) of `threads` threads each evaluating its share, from a common start
    /// to the end of the last one (all rounds).
    pub threads_s: f64,
    /// `one_thread_s / threads_s`.
    pub ceiling: f64,
    /// Load averages (1, 5, 15 min) before and after.
    pub load_before: Option<String>,
    pub load_after: Option<String>,
}

/// `count` positions uniform in the objective's box, from a ChaCha8 stream of `seed` (the
/// same positions on every run with that seed).
fn ceiling_positions(objective: &crate::walking::objective::WalkingObjective, count: usize, seed: u64) -> Vec<Vec<f64>> {
    use optim::Objective;
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let bounds = objective.bounds();
    (0..count)
        .map(|_| {
            bounds
                .iter()
                .map(|&(lower, upper)| {
                    // 53 random bits: uniform in [0, 1).
                    let unit = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
                    lower + (upper - lower) * unit
                })
                .collect()
        })
        .collect()
}

/// Measures [`ParallelCeiling`] in `rounds` rounds over consecutive parts of `positions`.
fn measure_parallel_ceiling(
    objective: &crate::walking::objective::WalkingObjective,
    positions: &[Vec<f64>],
    threads: usize,
    rounds: usize,
) -> Result<ParallelCeiling, Error> {
    let load_before = load_average();
    let rounds = rounds.clamp(1, positions.len().max(1));
    let (mut one_thread, mut parallel) = (std::time::Duration::ZERO, std::time::Duration::ZERO);
    for part in positions.chunks(positions.len().div_ceil(rounds).max(1)) {
        let (one, many) = ceiling_round(objective, part, threads)?;
        one_thread += one;
        parallel += many;
    }
    let ceiling = ParallelCeiling {
        threads,
        rounds,
        positions_per_thread: positions.len(),
        one_thread_s: one_thread.as_secs_f64(),
        threads_s: parallel.as_secs_f64(),
        ceiling: one_thread.as_secs_f64() / parallel.as_secs_f64().max(1e-9),
        load_before,
        load_after: load_average(),
    };
    println!(
        "parallel ceiling, {} thread(s) x {} positions without synchronisation ({} round(s)): 1 thread {:.2} s, {} threads {:.2} s: {:.2}x; load {} -> {}",
        ceiling.threads,
        ceiling.positions_per_thread,
        ceiling.rounds,
        ceiling.one_thread_s,
        ceiling.threads,
        ceiling.threads_s,
        ceiling.ceiling,
        ceiling.load_before.as_deref().unwrap_or("?"),
        ceiling.load_after.as_deref().unwrap_or("?"),
    );
    Ok(ceiling)
}

/// One round of the ceiling: the wall times of 1 thread evaluating `positions` `threads`
/// times, then of `threads` threads evaluating them once each. Each thread builds its own
/// worker (as the optimiser's threads do); all start together at a barrier and run without
/// any further synchronisation until the last one ends.
fn ceiling_round(
    objective: &crate::walking::objective::WalkingObjective,
    positions: &[Vec<f64>],
    threads: usize,
) -> Result<(std::time::Duration, std::time::Duration), Error> {
    use optim::Objective;
    let worker_error = |e: crate::walking::objective::WorkerError| Error::Optimize(e.to_string());

    let mut worker = objective.new_worker().map_err(worker_error)?;
    let started = std::time::Instant::now();
    for _ in 0..threads {
        for x in positions {
            std::hint::black_box(objective.evaluate(&mut worker, x));
        }
    }
    let one_thread = started.elapsed();

    let barrier = std::sync::Barrier::new(threads + 1);
    let (parallel, shares) = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| -> Result<(), Error> {
                    let worker = objective.new_worker();
                    // Every thread reaches the barrier, even one whose worker failed.
                    barrier.wait();
                    let mut worker = worker.map_err(worker_error)?;
                    for x in positions {
                        std::hint::black_box(objective.evaluate(&mut worker, x));
                    }
                    Ok(())
                })
            })
            .collect();
        barrier.wait();
        let started = std::time::Instant::now();
        let shares: Vec<_> = handles.into_iter().map(|h| h.join()).collect();
        (started.elapsed(), shares)
    });
    for share in shares {
        share.map_err(|_| Error::Optimize("an evaluation of the parallel-ceiling measurement panicked".into()))??;
    }
    Ok((one_thread, parallel))
}

/// The swarm of the benchmark's runs: `--particles`, `--seed`, the chosen update rule.
fn bench_config(args: &BenchArgs, variant: &optim::Variant, iterations: usize) -> optim::PsoConfig {
    optim::PsoConfig::new(args.particles, iterations, args.seed).with_variant(variant.clone())
}

fn timed_run(
    objective: &crate::walking::objective::WalkingObjective,
    args: &BenchArgs,
    variant: &optim::Variant,
    iterations: usize,
    threads: usize,
    dir: &std::path::Path,
) -> Result<(BenchRun, optim::RunOutcome), Error> {
    let config = bench_config(args, variant, iterations);
    let info = serde_json::to_value(&objective.settings).map_err(|e| Error::Optimize(e.to_string()))?;
    let run_dir = optim::RunDir::create(dir).map_err(pso_error)?;
    let load_before = load_average();
    let outcome = optim::Runner::new(objective, config)
        .map_err(pso_error)?
        .run_dir(run_dir, info)
        .threads(threads)
        .stop_flag(&STOP)
        .parameters(|position| objective.named_parameters(position))
        .run()
        .map_err(pso_error)?;
    let wall = outcome.timing.wall.as_secs_f64();
    let run = BenchRun {
        particles: args.particles,
        iterations,
        threads,
        wall_s: wall,
        evaluation_s: outcome.timing.evaluation.as_secs_f64(),
        swarm_update_s: outcome.timing.optimizer_update.as_secs_f64(),
        recording_s: outcome.timing.recording.as_secs_f64(),
        evaluations: outcome.timing.evaluations,
        evaluations_per_second: outcome.timing.evaluations as f64 / wall.max(1e-9),
        best_fitness: outcome.best().map_or(f64::NAN, |b| b.fitness),
        load_before,
        load_after: load_average(),
    };
    println!(
        "{} particles x {} iterations, {} thread(s): {:.2} s wall (evaluating {:.2} s, swarm update {:.3} s, recording {:.3} s), {} evaluations ({:.1} eval/s), best fitness {:.6}; load {} -> {}",
        run.particles,
        run.iterations,
        run.threads,
        run.wall_s,
        run.evaluation_s,
        run.swarm_update_s,
        run.recording_s,
        run.evaluations,
        run.evaluations_per_second,
        run.best_fitness,
        run.load_before.as_deref().unwrap_or("?"),
        run.load_after.as_deref().unwrap_or("?"),
    );
    Ok((run, outcome))
}

/// Runs the benchmark and writes `bench.json`.
pub fn run(args: BenchArgs) -> Result<(), Error> {
    use crate::walking::objective::{ObjectiveSettings, WalkingObjective};
    let (speed, frequency_bounds, grf_limit) = args.request.resolve(args.fitness)?;
    let settings = ObjectiveSettings {
        fitness: args.fitness,
        in_process: !args.fmi,
        fmu_dir: args.fmu_dir.clone().unwrap_or_else(locate::default_fmu_dir),
        step: 1e-3,
        stop_time: crate::walking::scoring::MAX_RUN_TIME,
        check_step_ratio: args.check.ratio(),
        speed,
        frequency_bounds,
        grf_limit,
        robust: None,
        closed_loop: false,
        fixed: Default::default(),
        subject: None,
    };
    // Refused options fail before any output directory exists.
    if !args.compare_optimizers {
        if let Some(flag) = args.cmaes.given() {
            return Err(Error::Usage(format!("{flag} applies to --compare-optimizers only (the timings run the swarm)")));
        }
    }
    let variant = args.swarm.variant()?;
    let objective = WalkingObjective::new(settings)?;
    let normative = crate::plots::NormativeCycle::from_dir_or_builtin(args.data_dir.as_deref())?;
    // A temporary directory lives (and is removed) with `temporary`.
    let (out_dir, temporary) = match &args.out_dir {
        Some(dir) => {
            if dir.exists() {
                return Err(Error::Usage(format!("{} exists: give a new directory", dir.display())));
            }
            std::fs::create_dir_all(dir).map_err(|e| Error::io(format!("creating {}", dir.display()), e))?;
            (dir.clone(), None)
        }
        None => {
            let tmp = tempfile::tempdir().map_err(|e| Error::io("creating a temporary directory", e))?;
            (tmp.path().to_owned(), Some(tmp))
        }
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if args.compare_optimizers {
        return compare_optimizers(&args, &objective, &variant, &out_dir, temporary.is_none());
    }
    println!(
        "bench-optimize: {}, fitness {}, seed {}, {} cores; load average {}",
        if args.fmi { "through the FMUs" } else { "in process" },
        args.fitness,
        args.seed,
        cores,
        load_average().unwrap_or_else(|| "unknown".into())
    );
    let mut report = BenchReport {
        in_process: !args.fmi,
        fitness: args.fitness,
        seed: args.seed,
        cores,
        full: None,
        peak_resident_mib: None,
        best: None,
        speedup_runs: Vec::new(),
        interleaved: None,
        speedup: None,
        speedup_per_repeat: Vec::new(),
        evaluation_speedup: None,
        speedup_runs_identical: None,
        parallel_ceiling: None,
        speedup_efficiency: None,
    };
    if args.iterations > 0 {
        let dir = out_dir.join("full");
        let (run, outcome) = timed_run(&objective, &args, &variant, args.iterations, args.threads, &dir)?;
        report.full = Some(run);
        report.peak_resident_mib = peak_resident_mib();
        println!(
            "peak resident memory {}",
            report.peak_resident_mib.map_or("unknown".to_owned(), |m| format!("{m:.1} MiB"))
        );
        if let Some(best) = outcome.best() {
            let summary = best_gait(&objective, &best.position, &dir.join("best"), &normative)?;
            add_summary_to_best_json(&dir, &summary)?;
            report.best = Some(summary);
        }
    }
    if args.ceiling_positions > 0 && args.threads > 1 {
        let positions = ceiling_positions(&objective, args.ceiling_positions, args.seed);
        report.parallel_ceiling =
            Some(measure_parallel_ceiling(&objective, &positions, args.threads, args.repeats as usize)?);
    }
    let full_length = if args.iterations > 0 { args.iterations } else { DEFAULT_ITERATIONS };
    let speedup_iterations = args.speedup_iterations.unwrap_or(full_length);
    if speedup_iterations > 0 {
        let mut histories = Vec::new();
        for repeat in 1..=args.repeats {
            for threads in [1, args.threads] {
                let dir = out_dir.join(format!("speedup-{threads}-threads-{repeat}"));
                let (run, _) = timed_run(&objective, &args, &variant, speedup_iterations, threads, &dir)?;
                report.speedup_runs.push(run);
                let history = dir.join(optim::RunDir::HISTORY);
                histories.push(std::fs::read_to_string(&history).map_err(|e| Error::io(format!("reading {}", history.display()), e))?);
            }
        }
        // Summed over the repeats: (wall, evaluation) of the 1-thread runs (even places) and
        // of the many-thread runs (odd places).
        let sum = |one: bool| {
            report
                .speedup_runs
                .iter()
                .enumerate()
                .filter(|(place, _)| (place % 2 == 0) == one)
                .map(|(_, run)| run)
                .fold((0.0, 0.0), |(wall, evaluation), run| (wall + run.wall_s, evaluation + run.evaluation_s))
        };
        let ((one_wall, one_evaluation), (many_wall, many_evaluation)) = (sum(true), sum(false));
        let speedup = one_wall / f64::max(many_wall, 1e-9);
        let evaluation_speedup = one_evaluation / f64::max(many_evaluation, 1e-9);
        let identical = histories.iter().all(|h| *h == histories[0]);
        let per_repeat: Vec<f64> =
            report.speedup_runs.chunks(2).map(|pair| pair[0].wall_s / pair[1].wall_s.max(1e-9)).collect();
        let spread: Vec<String> = per_repeat.iter().map(|s| format!("{s:.2}x")).collect();
        println!(
            "speed-up 1 -> {} threads: {speedup:.2}x (evaluation alone {evaluation_speedup:.2}x; per repeat {}); histories {}",
            args.threads,
            spread.join(", "),
            if identical { "identical" } else { "DIFFER" }
        );
        report.speedup_per_repeat = per_repeat;
        report.evaluation_speedup = Some(evaluation_speedup);
        report.speedup = Some(speedup);
        report.speedup_runs_identical = Some(identical);
        if let Some(ceiling) = &report.parallel_ceiling {
            let efficiency = speedup / ceiling.ceiling;
            println!(
                "speed-up / parallel ceiling: {speedup:.2} / {:.2} = {:.0} %{}",
                ceiling.ceiling,
                100.0 * efficiency,
                if efficiency > 1.0 {
                    " (over 100 %: the machine's speed drifted between the measurements; more --repeats)"
                } else {
                    " (the rest is lost to the synchronous iterations)"
                }
            );
            report.speedup_efficiency = Some(efficiency);
        }
    }
    let interleaved_iterations = args.interleaved_iterations.unwrap_or(full_length);
    if interleaved_iterations > 0 && args.threads > 1 {
        let config = bench_config(&args, &variant, interleaved_iterations);
        let measured = optim::interleaved_speedup(&objective, config, args.threads, Some(&STOP)).map_err(pso_error)?;
        if measured.iterations < interleaved_iterations {
            println!("interleaved measurement stopped after {} of {interleaved_iterations} iterations", measured.iterations);
        }
        let run = InterleavedRun {
            particles: args.particles,
            iterations: measured.iterations,
            threads: measured.threads,
            one_thread_s: measured.one_thread.as_secs_f64(),
            many_threads_s: measured.many_threads.as_secs_f64(),
            speedup: measured.speedup(),
            utilisation: measured.utilisation(),
            slowdown: measured.slowdown(),
            best_fitness: measured.best_fitness,
        };
        println!(
            "interleaved: {} particles x {} iterations, every batch on 1 then {} threads: {:.2} s against {:.2} s, speed-up {:.2}x (workers evaluating {:.1} % of their time; each evaluation {:.1} % slower than alone); best fitness {}",
            run.particles,
            run.iterations,
            run.threads,
            run.one_thread_s,
            run.many_threads_s,
            run.speedup,
            100.0 * run.utilisation,
            100.0 * (run.slowdown - 1.0),
            run.best_fitness.map_or("none".into(), |f| format!("{f:.6}"))
        );
        report.interleaved = Some(run);
    }
    let path = out_dir.join("bench.json");
    let text = serde_json::to_string_pretty(&report).map_err(|e| Error::Optimize(e.to_string()))?;
    std::fs::write(&path, text).map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
    if temporary.is_none() {
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// One run of `--compare-optimizers`.
#[derive(Debug, serde::Serialize)]
pub struct ComparedRun {
    pub optimizer: &'static str,
    pub seed: u64,
    pub evaluations: u64,
    pub best_fitness: f64,
    /// The evaluation (1-based) that found the best.
    pub best_evaluation: u64,
    /// The best re-run at h, h/2 and h/4: did it walk the whole run?
    pub walks_at_h: bool,
    pub walks_at_half_h: bool,
    pub walks_at_quarter_h: bool,
    /// Evaluations done by the end of the first iteration (generation) in which an evaluation
    /// walked the whole run (`completed` metric; `None`: none did).
    pub first_walker_evaluation: Option<u64>,
    /// CMA-ES: how its runs ended (population, evaluations, criterion).
    pub cmaes_runs: Vec<optim::RunEnd>,
    pub wall_s: f64,
}

/// One optimiser's line of the comparison.
#[derive(Debug, serde::Serialize)]
pub struct ComparedOptimizer {
    pub optimizer: &'static str,
    pub runs: usize,
    pub best_median: f64,
    pub best_min: f64,
    pub best_max: f64,
    pub walkers_at_h: usize,
    pub walkers_at_half_h: usize,
    pub walkers_at_quarter_h: usize,
    /// Median over the runs that had one, and how many had one.
    pub first_walker_median_evaluation: Option<f64>,
    pub runs_with_a_walker: usize,
}

/// What `--compare-optimizers` measured (`compare.json`).
#[derive(Debug, serde::Serialize)]
pub struct ComparisonReport {
    pub in_process: bool,
    pub fitness: crate::walking::scoring::FitnessKind,
    pub evaluations: u64,
    pub seeds: u64,
    pub step_s: f64,
    pub optimizers: Vec<ComparedOptimizer>,
    pub runs: Vec<ComparedRun>,
}

/// `--compare-optimizers`: every seed with each optimiser, the best of each re-run at h, h/2
/// and h/4, a JSON and a markdown table in `out_dir`.
fn compare_optimizers(
    args: &BenchArgs,
    objective: &crate::walking::objective::WalkingObjective,
    variant: &optim::Variant,
    out_dir: &std::path::Path,
    keep: bool,
) -> Result<(), Error> {
    let evaluations = args.cmaes.evaluations.unwrap_or(DEFAULT_EVALUATIONS);
    if args.particles == 0 || !evaluations.is_multiple_of(args.particles as u64) {
        return Err(Error::Usage(format!(
            "--evaluations {evaluations} is not a whole number of swarm iterations of --particles {}",
            args.particles
        )));
    }
    let iterations = (evaluations / args.particles as u64) as usize;
    let h = objective.settings.step;
    let info = serde_json::to_value(&objective.settings).map_err(|e| Error::Optimize(e.to_string()))?;
    println!(
        "bench-optimize --compare-optimizers: {}, fitness {}, {} evaluations, seeds 1-{}, {} threads; load average {}",
        if objective.settings.in_process { "in process" } else { "through the FMUs" },
        objective.settings.fitness,
        evaluations,
        args.seeds,
        args.threads,
        load_average().unwrap_or_else(|| "unknown".into())
    );
    let mut runs = Vec::new();
    for seed in 1..=args.seeds {
        let configs: [(&'static str, optim::OptimizerConfig); 2] = [
            ("pso", optim::PsoConfig::new(args.particles, iterations, seed).with_variant(variant.clone()).into()),
            ("cmaes", args.cmaes.config(evaluations, seed).into()),
        ];
        for (name, config) in configs {
            let dir = out_dir.join(format!("{name}-seed-{seed}"));
            let run_dir = optim::RunDir::create(&dir).map_err(pso_error)?;
            let outcome = optim::Runner::new(objective, config)
                .map_err(pso_error)?
                .run_dir(run_dir, info.clone())
                .threads(args.threads)
                .stop_flag(&STOP)
                .parameters(|position| objective.named_parameters(position))
                .run()
                .map_err(pso_error)?;
            if outcome.status == optim::RunStatus::Interrupted {
                return Err(Error::Optimize(format!("interrupted; the runs so far are in {}", out_dir.display())));
            }
            let best = outcome.best().ok_or_else(|| Error::Optimize(format!("{}: no evaluation", dir.display())))?;
            let at_h = step_check(objective, &best.position, h, true)?;
            let at_half = step_check(objective, &best.position, h / 2.0, at_h.completed)?;
            let at_quarter = step_check(objective, &best.position, h / 4.0, at_h.completed)?;
            let completed = outcome.checkpoint.problem.metric_names.iter().position(|m| m == "completed");
            let first_walker_evaluation = completed.and_then(|m| {
                outcome.history().iter().find(|r| r.metric_max.get(m).is_some_and(|&v| v >= 1.0)).map(|r| r.evaluations)
            });
            let run = ComparedRun {
                optimizer: name,
                seed,
                evaluations: outcome.checkpoint.state.evaluations(),
                best_fitness: best.fitness,
                best_evaluation: best.evaluation,
                walks_at_h: at_h.completed,
                walks_at_half_h: at_half.completed,
                walks_at_quarter_h: at_quarter.completed,
                first_walker_evaluation,
                cmaes_runs: match &outcome.checkpoint.state {
                    optim::OptimizerState::Cmaes(state) => state.ends.clone(),
                    optim::OptimizerState::Pso(_) => Vec::new(),
                },
                wall_s: outcome.timing.wall.as_secs_f64(),
            };
            println!(
                "{name} seed {seed}: best {:.6} at evaluation {}; walks at h {}, h/2 {}, h/4 {}; first 10-s walker by evaluation {}; {:.1} s",
                run.best_fitness,
                run.best_evaluation,
                run.walks_at_h,
                run.walks_at_half_h,
                run.walks_at_quarter_h,
                run.first_walker_evaluation.map_or("none".into(), |e| e.to_string()),
                run.wall_s
            );
            runs.push(run);
        }
    }
    let optimizers: Vec<ComparedOptimizer> = ["pso", "cmaes"]
        .into_iter()
        .map(|name| {
            let mine: Vec<&ComparedRun> = runs.iter().filter(|r| r.optimizer == name).collect();
            let mut best: Vec<f64> = mine.iter().map(|r| r.best_fitness).collect();
            best.sort_by(f64::total_cmp);
            let mut first: Vec<f64> = mine.iter().filter_map(|r| r.first_walker_evaluation.map(|e| e as f64)).collect();
            first.sort_by(f64::total_cmp);
            ComparedOptimizer {
                optimizer: name,
                runs: mine.len(),
                best_median: median_sorted(&best).unwrap_or(f64::NAN),
                best_min: best.first().copied().unwrap_or(f64::NAN),
                best_max: best.last().copied().unwrap_or(f64::NAN),
                walkers_at_h: mine.iter().filter(|r| r.walks_at_h).count(),
                walkers_at_half_h: mine.iter().filter(|r| r.walks_at_half_h).count(),
                walkers_at_quarter_h: mine.iter().filter(|r| r.walks_at_quarter_h).count(),
                first_walker_median_evaluation: median_sorted(&first),
                runs_with_a_walker: first.len(),
            }
        })
        .collect();
    let report = ComparisonReport {
        in_process: objective.settings.in_process,
        fitness: objective.settings.fitness,
        evaluations,
        seeds: args.seeds,
        step_s: h,
        optimizers,
        runs,
    };
    let table = comparison_table(&report);
    println!("\n{table}");
    let json = serde_json::to_string_pretty(&report).map_err(|e| Error::Optimize(e.to_string()))?;
    for (name, text) in [("compare.json", json), ("compare.md", table)] {
        let path = out_dir.join(name);
        std::fs::write(&path, text).map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
        if keep {
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}

/// The median of sorted values (`None`: none).
fn median_sorted(sorted: &[f64]) -> Option<f64> {
    let n = sorted.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(sorted[n / 2]),
        _ => Some((sorted[n / 2 - 1] + sorted[n / 2]) / 2.0),
    }
}

/// The comparison as a markdown table.
fn comparison_table(report: &ComparisonReport) -> String {
    let mut text = format!(
        "fitness {}, {} evaluations per run, seeds 1-{}, {}; walkers: bests that walk the whole run when re-run at h = {} s, h/2 and h/4\n\n",
        report.fitness,
        report.evaluations,
        report.seeds,
        if report.in_process { "in process" } else { "through the FMUs" },
        report.step_s
    );
    text.push_str("| optimiser | best score, median [min, max] | walkers at h | at h/2 | at h/4 | first 10-s walker by evaluation, median (runs with one) |\n");
    text.push_str("|---|---|---|---|---|---|\n");
    for o in &report.optimizers {
        text.push_str(&format!(
            "| {} | {:.4} [{:.4}, {:.4}] | {}/{} | {}/{} | {}/{} | {} ({}/{}) |\n",
            o.optimizer,
            o.best_median,
            o.best_min,
            o.best_max,
            o.walkers_at_h,
            o.runs,
            o.walkers_at_half_h,
            o.runs,
            o.walkers_at_quarter_h,
            o.runs,
            o.first_walker_median_evaluation.map_or("none".into(), |e| format!("{e:.0}")),
            o.runs_with_a_walker,
            o.runs
        ));
    }
    text
}
