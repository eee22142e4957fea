#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: installs what the tests need (libclang for
# the `fmi` crate's bindgen, a Python venv with fmpy and fmu-manipulation-toolbox), builds the
# FMUs, runs the Rust test suites, checks the FMUs with fmpy and fmutool, and runs the Python
# cross-checks. Exits non-zero when any check fails.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

step() { printf '\n=== %s ===\n' "$*"; }

step "system packages"
if ! ldconfig -p | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
    else
        echo "libclang is missing (needed by the fmi crate's bindgen): install libclang-dev" >&2
        exit 1
    fi
fi
echo "libclang: ok"

step "python venv"
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c 'import fmpy, fmu_manipulation_toolbox, numpy, pytest' 2>/dev/null; then
    python3 -m venv .venv
    .venv/bin/pip install -q --disable-pip-version-check -r tests/python/requirements.txt
fi
.venv/bin/python -c 'import fmpy; print("fmpy", fmpy.__version__)'

step "build FMUs (cargo xtask fmu)"
cargo xtask fmu
cargo xtask check-model-descriptions

step "Rust tests (cargo test --workspace --release)"
cargo test --workspace --release

step "fmpy validate / fmutool -check"
for fmu in target/fmu/body.fmu target/fmu/controller.fmu; do
    .venv/bin/fmpy validate "$fmu"
    out=$(.venv/bin/fmutool -input "$fmu" -check 2>&1) || { echo "$out"; echo "fmutool -check failed on $fmu" >&2; exit 1; }
    echo "$out" | tail -n 3
    if echo "$out" | grep -qE '^(ERROR|FATAL)'; then echo "$out"; echo "fmutool reported errors on $fmu" >&2; exit 1; fi
done

step "Python cross-checks (pytest tests/python)"
PATH="$root/.venv/bin:$PATH" .venv/bin/python -m pytest -q tests/python
