#!/bin/sh
# A benchmark, not a test (docs/cluster.md, "Groups of ranks, measured"): a study with fewer
# runs than a round of ranks can take evenly (3 runs on 2 workers), timed as whole runs on 2
# ranks (the third run alone at the end, one rank idle) and as runs on a group of 2 ranks
# (`--ranks-per-run 2` on 3 ranks: rank 0 only hands out the runs and sleeps between
# requests; each run's batches over the 2 ranks). Checks that both give the same files.
# Needs a build with the feature:
#   cargo build --release -p orchestrator --features mpi
# Usage: orchestrator/benches/study_groups.sh [orchestrator binary] [work directory] [repeats]
set -eu
exe=$(realpath "${1:-target/release/orchestrator}")
. "$(dirname "$(realpath "$0")")/timed.sh"
work=${2:-$(mktemp -d)}
repeats=${3:-3}
mkdir -p "$work"
cd "$work"
cat > study.toml <<'TOML'
[base]
particles = 60
iterations = 15
in-process = true
stop-time = 10

[grid]
seed = [1, 2, 3]
TOML
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for i in $(seq "$repeats"); do
    timed whole-runs-2-ranks mpirun --oversubscribe -n 2 "$exe" study study.toml --threads 1 --mpi
    timed group-of-2-ranks mpirun --oversubscribe -n 3 "$exe" study study.toml --threads 1 --mpi --ranks-per-run 2
done
for run in whole-runs-2-ranks/runs/*; do
    name=$(basename "$run")
    for file in best.json history.csv checkpoint.json best/params.json; do
        cmp -s "$run/$file" "group-of-2-ranks/runs/$name/$file" || { echo "group-of-2-ranks/runs/$name/$file differs"; exit 1; }
    done
done
echo "the same files both ways ($work)"
