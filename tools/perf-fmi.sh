#!/usr/bin/env bash
# A time profile of the walking evaluation through the FMUs, by function, FMU code included.
#
#   tools/perf-fmi.sh [EVALUATIONS]      (default 3000; needs `cargo xtask fmu`, the example
#                                         evaluation_loop built in release, and linux-perf)
#
# The orchestrator extracts each FMU into a private temporary directory and removes it at the
# end, so `perf report` would find no file behind body.so and controller.so and print bare
# addresses. This script reads the directories from perf's mmap records and extracts the same
# FMUs there again before reporting (the FMUs' libraries keep their symbols, not their debug
# information). `perf record -e cpu-clock` samples by timer: this virtual machine has no
# hardware counters.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
evaluations=${1:-3000}
data=$(mktemp)
extracted=()
cleanup() { rm -f "$data"; for dir in ${extracted[@]+"${extracted[@]}"}; do rm -rf "$dir"; done; }
trap cleanup EXIT
perf record -F 10000 -e cpu-clock -o "$data" \
    "$root/target/release/examples/evaluation_loop" fmi "$evaluations" >/dev/null
for fmu in body controller; do
    # (grep stops at the first match; the pipe's SIGPIPE is not an error here)
    library=$( (perf script -i "$data" --show-mmap-events 2>/dev/null || true) \
        | grep -m1 -o "${TMPDIR:-/tmp}/orchestrator-fmu-[A-Za-z0-9]*/binaries/linux64/$fmu.so" || true)
    if [[ -n $library ]]; then
        dir=${library%/binaries/*}
        # Only a directory made here is filled and removed again (the run removed its own).
        if ! mkdir "$dir" 2>/dev/null; then
            echo "perf-fmi: $dir exists; its $fmu.so is left unnamed" >&2
            continue
        fi
        extracted+=("$dir")
        unzip -o -q "$root/target/fmu/$fmu.fmu" -d "$dir"
    fi
done
perf report -i "$data" --no-children --sort dso,symbol 2>/dev/null | grep -v -e '^#' -e '^$' | head -40 || true
