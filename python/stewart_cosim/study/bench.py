"""Throughput of the uncertainty study on Dask: 3 s closed-loop runs per second, the CPU
cost of one run, and the resident memory of every worker over the study.

    .venv/bin/python -m stewart_cosim.study.bench [--runs 1000] [--workers 2] [--engine master|loop|both]

Runs a fresh study (plants drawn from seed 5000 on, every controller variant, the paper's
seven tests; each result written to Parquet as it completes, as the real study does) on a
LocalCluster (or --scheduler), and prints: runs, wall time, runs/s; CPU seconds per run
(inside the task, and the workers' whole CPU time over the study, Dask's own share
included); each worker's RSS at the start, after the first tenth of the runs, at its
largest and at the end, and its growth per 100 runs over the last half (a leak shows as a
steady climb); the machine's load average (wall figures scale with it, CPU ones do not).
`--engine both` runs the same study twice, through the SSP's three
FMUs (the master) and through the one-FMU loops (StewartLoop_<CTRL>.fmu), and ends with
the two side by side. On a shared machine the load drifts over minutes, so `--rounds R`
(default 4 with both engines) cuts the plants into R slices and runs each slice on both
engines, alternating which goes first (ABBA): the drift then falls on both alike.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import tempfile
import time

import numpy as np

from . import cluster
from . import uncertainty


def _cpu():
    import psutil

    t = psutil.Process().cpu_times()
    return t.user + t.system


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m stewart_cosim.study.bench", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=1000, help="closed-loop runs (default 1000, rounded up to whole plants)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster workers (default: cores)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="an existing Dask scheduler instead")
    p.add_argument("--duration", type=float, default=3.0, help="simulated seconds per run (default 3)")
    p.add_argument("--keep", metavar="DIR", help="keep the results in DIR (default: a temporary folder)")
    p.add_argument("--engine", choices=("master", "loop", "both"), default="master",
                   help="the master on the SSP's three FMUs, the one-FMU loops, or both in turn (default master)")
    p.add_argument("--rounds", type=int, help="slices of the plants run on both engines in turn, ABBA "
                   "(default 4 with --engine both, else 1)")
    args = p.parse_args(argv)
    engines = ("master", "loop") if args.engine == "both" else (args.engine,)
    per_plant = len(uncertainty.VARIANTS) * len(uncertainty.TESTS)
    seeds = list(range(5000, 5000 + math.ceil(args.runs / per_plant)))
    rounds = max(1, min(len(seeds), args.rounds or (4 if len(engines) > 1 else 1)))
    slices = [list(a) for a in np.array_split(seeds, rounds)]
    totals = {e: [0, 0.0, 0.0] for e in engines}  # runs, wall, task CPU summed
    for k, part in enumerate(slices):
        for e in (engines if k % 2 == 0 else engines[::-1]):
            n, wall, cpu_run = bench(args, e, part, f"{e}-{k}")
            totals[e][0] += n
            totals[e][1] += wall
            totals[e][2] += n * cpu_run
    if len(engines) > 1 or rounds > 1:
        print(f"side by side ({rounds} slices of the plants, each on a fresh LocalCluster, {'ABBA' if len(engines) > 1 else 'in turn'}):")
        for e, (n, wall, cpu) in totals.items():
            print(f"  {e:>6}: {n} runs in {wall:.1f} s = {n / wall:.2f} runs/s, CPU {1e3 * cpu / n:.1f} ms per run")
    return 0


def bench(args, engine, seeds, name):
    print(f"engine: {engine}, plants {seeds[0]}..{seeds[-1]}")
    per_plant = len(uncertainty.VARIANTS) * len(uncertainty.TESTS)
    plants = len(seeds)
    folder = os.path.join(args.keep, name) if args.keep else tempfile.mkdtemp(prefix="stewart_bench_")
    load0 = os.getloadavg()
    try:
        with cluster.connect(args.scheduler, args.workers) as client:
            cpu0 = client.run(_cpu)
            t0 = time.perf_counter()
            every = max(1, (plants * per_plant) // 20)
            summary = uncertainty.run_study(folder, seeds, client=client, progress=True, duration=args.duration,
                                  sample_rss_every=every, engine=engine)
            wall = time.perf_counter() - t0
            cpu1 = client.run(_cpu)
        rows = uncertainty.Store(folder).rows()
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    load1 = os.getloadavg()
    n = summary["ran"]
    per_case = {}
    for r in rows:
        per_case[(r["variant"], r["test"], r["seed"])] = r["cpu_s"]
    task_cpu = np.array(list(per_case.values()))
    worker_cpu = sum(cpu1[w] - cpu0.get(w, 0.0) for w in cpu1)
    steps = n * round(args.duration / 1e-3)
    print(f"runs: {n} closed-loop runs of {args.duration:g} s ({plants} plants x {len(uncertainty.VARIANTS)} controllers x "
          f"{len(uncertainty.TESTS)} tests), {len(cpu1)} workers")
    print(f"wall: {wall:.1f} s  ->  {n / wall:.2f} runs/s, {steps / wall / 1e3:.1f} k steps/s "
          f"(1000 runs would take {1000 / (n / wall):.0f} s)")
    print(f"CPU per run inside the task: median {1e3 * np.median(task_cpu):.1f} ms, mean {1e3 * task_cpu.mean():.1f} ms "
          f"({1e6 * task_cpu.mean() / round(args.duration / 1e-3):.1f} us per 1 ms step)")
    print(f"workers' CPU over the study: {worker_cpu:.1f} s = {1e3 * worker_cpu / n:.1f} ms per run (Dask included); "
          f"on {len(cpu1)} free cores: {len(cpu1) / (worker_cpu / n):.1f} runs/s")
    print(f"load average (1 min) before/after: {load0[0]:.1f} / {load1[0]:.1f} on {os.cpu_count()} cores")
    rss = summary["rss"]
    print("worker RSS [MiB]: start, after 10 %, max, end, growth per 100 runs over the last half")
    for w in sorted(rss[0][1]):
        series = [(done, v[w]) for done, v in rss if w in v]
        tenth = next((m for d, m in series if d >= n / 10), series[-1][1])
        half = [(d, m) for d, m in series if d >= n / 2]
        slope = np.polyfit([d for d, _ in half], [m for _, m in half], 1)[0] * 100 if len(half) >= 2 else float("nan")
        mib = 1 / 2**20
        print(f"  {w}: {series[0][1] * mib:.0f}, {tenth * mib:.0f}, {max(m for _, m in series) * mib:.0f}, "
              f"{series[-1][1] * mib:.0f}, {slope * mib:+.2f}")
    return n, wall, float(task_cpu.mean())


if __name__ == "__main__":
    raise SystemExit(main())
