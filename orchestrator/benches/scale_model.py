#!/usr/bin/env python3
"""The scaling model of docs/cluster.md: efficiency of optimisations and studies on R MPI ranks
of T threads, from measured batch shapes and costs. Not a test.

    python3 orchestrator/benches/scale_model.py runs/compare-eq10/pso-seed-*/history.csv

Each history.csv (a default 60 x 300 swarm run, eq10) gives, per iteration, the mean and the
longest simulated walk of its batch (time_s_mean, time_s_max); an evaluation costs C_MS ms per
simulated second (measured, docs/cluster.md). A synchronous batch on W workers takes between
  optimistic: max(n*mean/W, max)              (the work divides freely)
  pessimistic: ceil(k/W)*max, k = n*mean/max  (the batch as k full walks and instant falls)
plus what is serial per iteration: the optimiser's update and recording (U_MS) and rank 0's
MPI work on the candidates (n*(HAND+RESULT) us) and its polling latency (POLL_MS).
"""
import csv
import math
import sys

C_MS = float(__import__("os").environ.get("C_MS", "0.75"))  # ms per simulated second (FMUs, unloaded)
U_MS = float(__import__("os").environ.get("U_MS", "0.8"))  # update + recording per iteration
HAND_US, RESULT_US = 5.8, 4.5  # rank 0 per candidate to another rank (docs/mpi.md)
POLL_MS = 0.5  # rank 0's mean polling latency at a batch's end (sleeps up to 1 ms)
REPLAY_S = float(__import__("os").environ.get("REPLAY_S", "1.3"))  # best gait's replay + plots, serial


def batches(path):
    rows = list(csv.DictReader(open(path)))
    return [(60, float(r["time_s_mean"]), float(r["time_s_max"])) for r in rows]


def run_time(history, workers, walks=1, pessimistic=False, mpi=True):
    """Wall seconds of one run on `workers` workers; and its work (worker-seconds)."""
    wall = work = 0.0
    for n, mean, longest in history:
        cost_mean, cost_max = walks * mean * C_MS / 1e3, walks * longest * C_MS / 1e3
        if pessimistic:
            k = n * mean / longest
            span = max(math.ceil(k / workers) * cost_max, n * cost_mean / workers)
        else:
            span = max(n * cost_mean / workers, cost_max)
        serial = U_MS / 1e3 + (n * (HAND_US + RESULT_US) / 1e6 + POLL_MS / 1e3 if mpi else 0)
        wall += span + serial
        work += n * cost_mean
    return wall, work


def efficiency(histories, workers, walks=1, pessimistic=False):
    wall = work = 0.0
    for h in histories:
        w, k = run_time(h, workers, walks, pessimistic, mpi=workers > 1)
        wall, work = wall + w, work + k
    return work / (workers * wall)


def study(histories, runs, ranks, threads, group, pessimistic=False):
    """`runs` default runs (cycling through the measured histories), whole runs handed to
    groups of `group` ranks (group 1: what `study --mpi` does), greedily as groups free up,
    the longest first; each run's replay is serial on its group."""
    groups = ranks // group
    durations, work = [], 0.0
    for i in range(runs):
        w, k = run_time(histories[i % len(histories)], group * threads, 1, pessimistic, mpi=group > 1)
        durations.append(w + REPLAY_S)
        work += k
    free = [0.0] * groups
    for d in sorted(durations, reverse=True):
        j = min(range(groups), key=free.__getitem__)
        free[j] += d
    return work / (ranks * threads * max(free))


def main(paths):
    histories = [batches(p) for p in paths]
    print(f"{len(histories)} runs; C = {C_MS} ms per simulated second, U = {U_MS} ms, replay {REPLAY_S} s")
    shape = [m / x for h in histories for (_, m, x) in h]
    print(f"batch mean/max of the walk's length: {sum(shape) / len(shape):.3f} (a batch of 60 is worth {60 * sum(shape) / len(shape):.1f} workers busy for its whole length)")
    one = sum(run_time(h, 1, mpi=False)[0] for h in histories) / len(histories)
    print(f"one default run on 1 worker: {one:.0f} s of evaluation")
    for threads in (1, 8):
        print(f"\n-- {threads} thread(s) per rank --")
        print("ranks | workers | (a) default run | (b) robust, 6 walks | (c) 576-run study, whole runs per rank | (c) best group of ranks per run")
        for ranks in (8, 64, 512):
            w = ranks * threads
            a = [efficiency(histories, w, 1, p) for p in (True, False)]
            b = [efficiency(histories, w, 6, p) for p in (True, False)]
            c = [study(histories, 576, ranks, threads, 1, p) for p in (True, False)]
            best = max(((study(histories, 576, ranks, threads, g, True), study(histories, 576, ranks, threads, g, False), g)
                        for g in (1, 2, 4, 8, 16, 32, 64) if g <= ranks), key=lambda t: t[0] + t[1])
            print(f"{ranks:5d} | {w:7d} | {a[0]:.0%}-{a[1]:.0%} | {b[0]:.0%}-{b[1]:.0%} | {c[0]:.0%}-{c[1]:.0%} | {best[0]:.0%}-{best[1]:.0%} (groups of {best[2]})")


if __name__ == "__main__":
    main(sys.argv[1:] or sys.exit(__doc__))
