//! What rank 0 spends per candidate it hands to another MPI rank and per evaluation it gets
//! back (docs/mpi.md): a swarm on the 72-D sphere whose evaluations sleep (no CPU), so that the
//! other ranks get their share of every batch.
//!
//! ```text
//! cargo build --release -p optim --features mpi --example mpi_overhead
//! mpirun --oversubscribe -n 3 target/release/examples/mpi_overhead
//! ```

use std::time::Duration;

use optim::mpi::Cluster;
use optim::testfns::{TestFunction, TestObjective};
use optim::{PsoConfig, Runner};

fn main() -> Result<(), optim::OptimError> {
    let cluster = Cluster::init(optim::mpi::DEFAULT_TIMEOUT)?;
    let objective = TestObjective {
        delay: Duration::from_micros(500),
        ..TestObjective::new(TestFunction::Sphere, 72)
    };
    if cluster.rank() != 0 {
        return cluster.serve(&objective, 1);
    }
    let outcome = Runner::new(&objective, PsoConfig::new(60, 100, 1))?.threads(1).mpi(&cluster).run();
    cluster.finish()?;
    let outcome = outcome?;
    let stats = cluster.master_stats();
    let per = |time: Duration, count: u64| time.as_secs_f64() * 1e6 / count.max(1) as f64;
    println!(
        "{} ranks: {} evaluations in {:.2} s; {} hand-outs, {:.1} µs each; {} results, {:.1} µs each",
        cluster.size(),
        outcome.timing.evaluations,
        outcome.timing.wall.as_secs_f64(),
        stats.hand_outs,
        per(stats.hand_out_time, stats.hand_outs),
        stats.results,
        per(stats.result_time, stats.results),
    );
    Ok(())
}
