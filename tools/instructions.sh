#!/usr/bin/env bash
# Instructions per repetition of a profiling loop, by callgrind (repeatable to the instruction,
# unlike timings on a shared machine): runs COMMAND with N1 and with N2 as its last argument and
# divides the difference of the totals by N2 - N1, which removes the set-up cost.
#
#   tools/instructions.sh N1 N2 COMMAND [ARGS...]     e.g.
#   FMU_BODY_BASELINE=1 tools/instructions.sh 20000 40000 target/release/examples/body_step_loop
#   tools/instructions.sh 20000 40000 target/release/examples/controller_step_loop
#   FMU_BODY_BASELINE=1 tools/instructions.sh 4 8 target/release/examples/evaluation_loop fmi
#
# The count is appended as the last argument; body_step_loop takes it first and its scenario
# after it, from BODY_SCENARIO (standing by default, or swing). An evaluation of the default
# parameters is 2161 communication steps (they fall at 2.161 s). FMU_BODY_BASELINE=1 keeps the
# body on its baseline x86-64 path (valgrind 3.19 cannot decode some AVX instructions).
set -euo pipefail
n1=$1; n2=$2; shift 2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
total() {
    local out="$dir/callgrind.$1"
    if [[ $(basename "$2") == body_step_loop ]]; then
        valgrind --tool=callgrind --callgrind-out-file="$out" "$2" "$1" "${BODY_SCENARIO:-standing}" >/dev/null 2>&1
    else
        valgrind --tool=callgrind --callgrind-out-file="$out" "${@:2}" "$1" >/dev/null 2>&1
    fi
    callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'
}
a=$(total "$n1" "$@")
b=$(total "$n2" "$@")
echo "$(( (b - a) / (n2 - n1) )) instructions per repetition ($a at $n1, $b at $n2)"
