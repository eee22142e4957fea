# Sourced by the study benchmarks: `timed NAME COMMAND…` runs COMMAND --out-dir NAME (its
# output in NAME.log) and prints its wall time and the load average after it.
timed() {
    name=$1
    shift
    rm -rf "$name"
    start=$(date +%s.%N)
    "$@" --out-dir "$name" > "$name.log" 2>&1
    end=$(date +%s.%N)
    printf '%-32s %6.2f s   load %s\n' "$name" "$(echo "$end - $start" | bc)" "$(cut -d' ' -f1-3 /proc/loadavg)"
}
