#!/usr/bin/env bash
# The subjects-and-exoskeletons study of docs/subjects.md (#22): `orchestrator study` of
# orchestrator/studies/subjects.toml (five subjects × three seeds, about 80 s a run on 2 idle
# cores), then the drives of each subject's best seed side by side (`orchestrator torque-speed`).
#   bash tools/subjects-study.sh [OUT_DIR]   (default runs/subjects-study; a restart skips
#   finished runs and resumes an unfinished one)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/subjects-study}
cargo build --release -q -p orchestrator
orchestrator=target/release/orchestrator
"$orchestrator" study orchestrator/studies/subjects.toml --threads 2 --out-dir "$out"
# Per subject the seed with the best fitness (study.csv: run, seed, subject, state, best_fitness, …).
mapfile -t best < <(python3 - "$out/study.csv" <<'PY'
import csv, sys
best = {}
for row in csv.DictReader(open(sys.argv[1])):
    if row["state"] == "finished" and (row["subject"] not in best or float(row["best_fitness"]) > best[row["subject"]][0]):
        best[row["subject"]] = (float(row["best_fitness"]), row["run"])
for subject, (_, run) in best.items():
    print(f"{subject}\t{run}")
PY
)
runs=() labels=()
for line in "${best[@]}"; do
    labels+=(--label "$(basename "${line%%$'\t'*}" .toml)")
    runs+=("$out/runs/${line#*$'\t'}")
done
"$orchestrator" torque-speed "${runs[@]}" "${labels[@]}" -o "$out/torque_speed.png"
