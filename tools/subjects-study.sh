#!/usr/bin/env bash
# The subjects-and-exoskeletons study of docs/subjects.md (#22): CMA-ES runs of the effort
# fitness at 1.33 m/s, three seeds per condition, all from the same start and budget; per
# condition the best seed's gait, and their drive requirements side by side
# (`orchestrator torque-speed`). About 80 s per run on 2 idle cores, 15 runs.
#   bash tools/subjects-study.sh [OUT_DIR]   (default runs/subjects-study; finished runs are kept)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/subjects-study}
mkdir -p "$out"
cargo build --release -q -p orchestrator
orchestrator=target/release/orchestrator
conditions=(default small-1.55m-50kg tall-1.90m-100kg default-indego-12kg default-exo-25kg)
seeds=(1 2 3)
for condition in "${conditions[@]}"; do
    subject=()
    [ "$condition" = default ] || subject=(--subject "orchestrator/subjects/$condition.toml")
    for seed in "${seeds[@]}"; do
        run="$out/$condition/seed$seed"
        if [ -f "$run/best/summary.json" ]; then
            continue
        fi
        rm -rf "$run"   # an unfinished run from an interrupted study starts again
        mkdir -p "$out/$condition"
        echo "$condition, seed $seed: optimising"
        "$orchestrator" optimize --in-process --quiet --fitness effort --speed 1.33 \
            --init orchestrator/gaits/effort-1.33-seed7.json --sigma0 0.05 --evaluations 18000 \
            --seed "$seed" --threads 2 "${subject[@]}" --run-dir "$run" > "$run.log" 2>&1
    done
done
# Per condition the seed with the best fitness: the optimiser's answer; every seed's effort
# and speed go to seeds.csv.
best=()
echo "condition,seed,fitness,effort_Nms,speed_after_startup_mps" > "$out/seeds.csv"
for condition in "${conditions[@]}"; do
    # The script prints the best seed's directory and writes its rows to standard error.
    best+=("$(python3 - "$out/$condition" "${seeds[@]}" 2>> "$out/seeds.csv" <<'PY'
import json, os, sys
base, seeds = sys.argv[1], sys.argv[2:]
rows = []
for seed in seeds:
    s = json.load(open(f"{base}/seed{seed}/best/summary.json"))
    m = s["metrics"]
    effort = m["torque_squared"] / (m["body_weight"] * max(m["distance"], 1.0))
    rows.append((s["fitness"], seed, effort, s["gait"]["speed_after_startup_mps"]))
    print(f"{os.path.basename(base)},{seed},{s['fitness']},{effort},{s['gait']['speed_after_startup_mps']}", file=sys.stderr)
print(f"{base}/seed{max(rows)[1]}")
PY
)")
done
"$orchestrator" torque-speed "${best[@]}" --label "${conditions[0]}" --label "${conditions[1]}" \
    --label "${conditions[2]}" --label "${conditions[3]}" --label "${conditions[4]}" -o "$out/torque_speed.png"
