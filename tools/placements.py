#!/usr/bin/env python3
"""Runs the walking benchmark's summary in several processes, each from a fresh copy of the
benchmark executable, and reports the spread over processes.

    python3 tools/placements.py PROCESSES [BENCH_EXECUTABLE]

Why: on the project's machine of 2026-12-18 (a 2-vCPU AMD EPYC virtual machine) the speed of
a code path depended, by up to 30 %, on where in physical memory the pages of the file that
holds its code lay. A given copy of a file ran at one speed in every process; another copy
of the same bytes could run at another. The benchmark executable holds the direct and the
in-process paths (one draw for all its runs), and each process extracts the FMUs afresh
(a new draw of the FMI path's libraries). One process's ratios are therefore one draw of
three placements. Here each process runs a new copy of the executable (new pages) and
extracts new copies of the FMUs, and the median over processes is reported.

The executable defaults to the newest `target/release/deps/walking-*` (build it with
`cargo bench -p orchestrator --bench walking --no-run` after `cargo xtask fmu`); run it from
the repository root. The copies (about 60 MB each) stay on disk until the last process ends.
"""
import glob
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

# "  direct     : fastest 1.358 ms (1591x real time), median 1.374 ms (1573x)"
TIME = re.compile(r"^\s+(direct|in process|through FMI)\s*: fastest [\d.]+ ms .*median ([\d.]+) ms")
# "  FMI overhead over in process: +17.0 % (median of round ratios), ..."
OVERHEAD = re.compile(r"^\s+(.+ over .+): ([+-][\d.]+) % \(median of round ratios\)")
CASE = re.compile(r"^summary .*\): (.+?), [\d.]+ s of")


def newest_bench() -> str:
    candidates = [p for p in glob.glob("target/release/deps/walking-*") if os.access(p, os.X_OK) and not p.endswith(".d")]
    if not candidates:
        sys.exit("no benchmark executable: run `cargo bench -p orchestrator --bench walking --no-run`")
    return max(candidates, key=os.path.getmtime)


def one_process(executable: str, scratch: str, index: int) -> dict:
    """The summary of one process run from a fresh copy: {case: {what: value}}."""
    # Each copy is kept until the end: a file written where the previous copy was just deleted
    # gets much of the same memory back (processes then alternated between two speeds).
    copy = os.path.join(scratch, f"walking-copy-{index}")
    shutil.copy2(executable, copy)
    run = subprocess.run([copy, "--bench", "no-criterion-case"], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"{executable} failed (exit {run.returncode}):\n{run.stderr[-2000:]}")
    output = run.stdout
    cases, case = {}, None
    for line in output.splitlines():
        if m := CASE.match(line):
            case = cases.setdefault(m.group(1), {})
        elif case is not None and (m := TIME.match(line)):
            case[f"{m.group(1)} median (ms)"] = float(m.group(2))
        elif case is not None and (m := OVERHEAD.match(line)):
            case[f"{m.group(1)} (%)"] = float(m.group(2))
    if not cases:
        sys.exit(f"no summary in the benchmark's output:\n{output}")
    return cases


def main() -> None:
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    if not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        sys.exit(f"PROCESSES must be a positive whole number, not {sys.argv[1]!r}\n\n{__doc__}")
    processes = int(sys.argv[1])
    executable = sys.argv[2] if len(sys.argv) == 3 else newest_bench()
    if not (os.path.isfile(executable) and os.access(executable, os.X_OK)):
        sys.exit(f"{executable} is not an executable file")
    runs = []
    # The copies go next to the original: the same file system, and /tmp may be a RAM disk.
    with tempfile.TemporaryDirectory(dir=os.path.dirname(os.path.abspath(executable))) as scratch:
        for index in range(processes):
            runs.append(one_process(executable, scratch, index))
            print(f"process {index + 1}/{processes} done", file=sys.stderr)
    for case in runs[0]:
        print(f"\n{case}: {processes} processes, each from a fresh copy of {os.path.basename(executable)}")
        for what in runs[0][case]:
            values = [run[case][what] for run in runs]
            listed = ", ".join(f"{v:g}" for v in values)
            print(f"  {what}: median {statistics.median(values):g}, range {min(values):g} to {max(values):g} ({listed})")


if __name__ == "__main__":
    main()
