#!/bin/sh
# A benchmark, not a test (docs/cluster.md, "A study on 1 and 2 ranks"): one study of 16 short
# runs, in process, timed five ways on this machine: without MPI on 1 and on 2 threads, and
# under MPI on 1 rank × 2 threads and 2 ranks × 1 thread (whole runs on each rank). Checks that
# every way gives the same files as the first. The 1-rank run is timed twice: as mpirun binds
# it by default (to one core) and with its two cores. Needs a build with the feature:
#   cargo build --release -p orchestrator --features mpi
# Usage: orchestrator/benches/study_mpi.sh [orchestrator binary] [work directory]
set -eu
exe=$(realpath "${1:-target/release/orchestrator}")
. "$(dirname "$(realpath "$0")")/timed.sh"
work=${2:-$(mktemp -d)}
mkdir -p "$work"
cd "$work"
cat > study.toml <<'TOML'
[base]
particles = 8
iterations = 40
in-process = true
stop-time = 3

[grid]
seed = [1, 2, 3, 4, 5, 6, 7, 8]
"body.exo.thigh.mass" = [0, 2.5]
TOML
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
timed plain-threads-1 "$exe" study study.toml --threads 1
timed plain-threads-2 "$exe" study study.toml --threads 2
timed mpi-1-rank-x-2-threads-bound mpirun --oversubscribe -n 1 "$exe" study study.toml --threads 2 --mpi
# OpenMPI binds each rank to one core when it starts 2 or fewer: a rank of 2 threads needs
# its cores (--map-by slot:PE=2) or no binding.
timed mpi-1-rank-x-2-threads mpirun --oversubscribe --map-by slot:PE=2 -n 1 "$exe" study study.toml --threads 2 --mpi
timed mpi-2-ranks-x-1-thread mpirun --oversubscribe -n 2 "$exe" study study.toml --threads 1 --mpi
for out in plain-threads-2 mpi-1-rank-x-2-threads-bound mpi-1-rank-x-2-threads mpi-2-ranks-x-1-thread; do
    for run in plain-threads-1/runs/*; do
        name=$(basename "$run")
        for file in best.json history.csv checkpoint.json best/params.json; do
            cmp -s "$run/$file" "$out/runs/$name/$file" || { echo "$out/runs/$name/$file differs"; exit 1; }
        done
    done
done
echo "the same files every way ($work)"
