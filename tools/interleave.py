#!/usr/bin/env python3
"""Times two commands in interleaved pairs, so that a drift of the machine's speed (this
project's shared virtual machine drifts by tens of percent within minutes) hits both alike.

    python3 tools/interleave.py PAIRS LABEL_A "COMMAND_A" LABEL_B "COMMAND_B"

Prints the fastest and median wall time of each and B/A as the median of the per-pair
ratios and as fastest against fastest. Example (two builds of the profiling loop):

    python3 tools/interleave.py 10 old "old/target/release/examples/body_step_loop 400000" \\
        new "target/release/examples/body_step_loop 400000"
"""
import statistics
import subprocess
import sys
import time


def timed(command: str) -> float:
    start = time.perf_counter()
    subprocess.run(command, shell=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start


def main() -> None:
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    pairs = int(sys.argv[1])
    (label_a, command_a), (label_b, command_b) = (sys.argv[2], sys.argv[3]), (sys.argv[4], sys.argv[5])
    times_a, times_b = [], []
    for _ in range(pairs):
        times_a.append(timed(command_a))
        times_b.append(timed(command_b))
    for label, times in ((label_a, times_a), (label_b, times_b)):
        print(f"{label}: fastest {min(times):.3f} s, median {statistics.median(times):.3f} s")
    ratios = [b / a for a, b in zip(times_a, times_b)]
    print(f"{label_b}/{label_a}: {statistics.median(ratios):.3f} (median of pair ratios), "
          f"{min(times_b) / min(times_a):.3f} (fastest against fastest)")


if __name__ == "__main__":
    main()
