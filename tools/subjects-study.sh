#!/usr/bin/env bash
# The subjects-and-exoskeletons study of docs/subjects.md (#22): one CMA-ES run of the effort
# fitness at 1.33 m/s per condition, all from the same start and budget, then their drive
# requirements side by side (`orchestrator torque-speed`). About 80 s per condition on 2 cores.
#   bash tools/subjects-study.sh [OUT_DIR]   (default runs/subjects-study)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/subjects-study}
mkdir -p "$out"
cargo build --release -q -p orchestrator
orchestrator=target/release/orchestrator
conditions=(default small-1.55m-50kg tall-1.90m-100kg default-indego-12kg default-exo-25kg)
for condition in "${conditions[@]}"; do
    subject=()
    [ "$condition" = default ] || subject=(--subject "orchestrator/subjects/$condition.toml")
    if [ -f "$out/$condition/best/summary.json" ]; then
        echo "$condition: done before"
        continue
    fi
    echo "$condition: optimising"
    "$orchestrator" optimize --in-process --quiet --fitness effort --speed 1.33 \
        --init orchestrator/gaits/effort-1.33-seed7.json --sigma0 0.05 --evaluations 18000 \
        --seed 1 --threads 2 "${subject[@]}" --run-dir "$out/$condition" > "$out/$condition.log" 2>&1
done
"$orchestrator" torque-speed "${conditions[@]/#/$out/}" -o "$out/torque_speed.png"
