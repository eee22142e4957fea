#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: installs what the tests need (through
# `cargo xtask deps --tests`: libclang for the `fmi` crate's bindgen, the cross linkers and Rust
# targets, wine64, qemu-user, chromium for the gait viewer's test; then a Python venv with fmpy
# and fmu-manipulation-toolbox), builds the FMUs for every platform, runs their Windows and
# aarch64 binaries against the Linux one bit for bit, runs the Rust test suites (and, with
# OpenMPI, the MPI build's tests), lints the code (clippy, warnings fail), checks the FMUs with
# fmpy and fmutool, and runs the Python cross-checks. Exits non-zero when any check fails.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

step() { printf '\n=== %s ===\n' "$*"; }

step "system packages (cargo xtask deps --tests)"
# libclang, the cross linkers and Rust targets, wine64, qemu-user and chromium (headless, for
# tests/python/test_viewer.py): found, or installed with apt-get / rustup when this user may,
# else one line naming the packages (xtask/src/deps.rs).
cargo xtask deps --tests

step "python venv"
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c 'import fmpy, fmu_manipulation_toolbox, libcosimpy, numpy, pytest' 2>/dev/null; then
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r tests/python/requirements.txt
fi
.venv/bin/python -c 'import fmpy; print("fmpy", fmpy.__version__)'

step "build FMUs (cargo xtask fmu)"
cargo xtask fmu
cargo xtask check-model-descriptions

step "cross-platform runs (tests/cross/run.sh: Windows under wine64, aarch64 under qemu-user)"
bash tests/cross/run.sh

step "Rust tests (cargo test --workspace --release)"
cargo test --workspace --release

step "MPI: optimize --mpi on 1, 2 and 3 ranks (cargo test -p orchestrator --features mpi --test mpi)"
# OpenMPI (openmpi-bin, libopenmpi-dev): found, or installed with apt-get when this user may,
# else one line naming the packages (xtask/src/deps.rs). The build with the feature reuses the
# dependencies above and leaves target/release/orchestrator built with MPI (the same program
# without --mpi). The tests run mpirun --oversubscribe --allow-run-as-root (docs/mpi.md).
cargo xtask deps --host-only --mpi
cargo build --release -p orchestrator --features mpi
cargo test --release -p orchestrator --features mpi --test mpi

step "lints (cargo clippy --workspace --all-targets, with MPI, -D warnings)"
# The toolchain's clippy (rustup adds it where the toolchain came without); any warning fails.
cargo clippy --version > /dev/null 2>&1 || rustup component add clippy
cargo clippy --release --workspace --all-targets --features orchestrator/mpi -- -D warnings

step "fmpy validate / fmutool -check (FMI 2.0 and 3.0)"
for fmu in target/fmu/body.fmu target/fmu/controller.fmu target/fmu/fmi3/body.fmu target/fmu/fmi3/controller.fmu; do
    .venv/bin/fmpy validate "$fmu"
    out=$(.venv/bin/fmutool -input "$fmu" -check 2>&1) || { echo "$out"; echo "fmutool -check failed on $fmu" >&2; exit 1; }
    echo "$out" | tail -n 3
    if echo "$out" | grep -qE '^(ERROR|FATAL)'; then echo "$out"; echo "fmutool reported errors on $fmu" >&2; exit 1; fi
done

step "fmpy simulate (the README's command: the body's default experiment, the passive swing)"
swing_csv=$(mktemp --suffix=.csv)
trap 'rm -f "$swing_csv"' EXIT
.venv/bin/fmpy simulate target/fmu/body.fmu --output-file "$swing_csv"
# It must reach the default experiment's stop time, 10 s, with finite values throughout.
last_time=$(tail -n 1 "$swing_csv" | cut -d, -f1)
rows=$(($(wc -l < "$swing_csv") - 1))
if grep -qiE 'nan|inf' "$swing_csv" || [ "$last_time" != "10.0" ]; then
    echo "fmpy simulate: $rows rows ending at t = $last_time, or non-finite values" >&2; exit 1
fi
rm -f "$swing_csv"
echo "fmpy simulate: $rows rows up to t = $last_time s"

step "Python cross-checks (pytest tests/python)"
PATH="$root/.venv/bin:$PATH" .venv/bin/python -m pytest -q tests/python
