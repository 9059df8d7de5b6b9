"""What keeping the FMUs' libraries loaded across the runs of a sweep saves.

    .venv/bin/python -m stewart_cosim.experiments.bench_libraries [--runs 200]

Runs the closed loop (Trajectory + PDFC + StewartPlatform, 20 steps of 1 ms each run)
`--runs` times in this process, once with the master's library pool (the default:
a freed instance's library stays loaded for the next run) and once reloading every
library per run (fmpy's own behaviour), and prints per mode the wall time per run and
the growth of the resident set size (RSS) over the runs. The RSS figure does not depend
on the machine's load; the times do (medians over the runs)."""

from __future__ import annotations

import argparse
import statistics
import time

from ..cosim import instance, master
from ..cosim.ssp import load_system
from ..system.ssp_writer import build_ssp


def rss_kb() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def measure(system, runs: int, keep: bool, steps: int = 20) -> dict:
    instance.KEEP_LIBRARIES_LOADED = keep
    instance.release_libraries()
    runner = master.Master(system, step=1e-3, record={})
    runner.run(steps * 1e-3)  # warm-up: first load, unzip, page-in
    rss0 = rss_kb()
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        runner.run(steps * 1e-3)
        times.append(time.perf_counter() - t0)
    grown = rss_kb() - rss0
    held = instance.loaded_libraries()
    instance.release_libraries()
    instance.KEEP_LIBRARIES_LOADED = True
    return {"median_ms": statistics.median(times) * 1e3, "rss_growth_kb": grown, "libraries_held": held}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=200)
    args = ap.parse_args(argv)
    system = load_system(build_ssp("PDFC"))
    for keep in (True, False):
        r = measure(system, args.runs, keep)
        mode = "libraries kept loaded" if keep else "reloaded every run  "
        print(f"{mode}: {r['median_ms']:.2f} ms per run (median), RSS +{r['rss_growth_kb'] / 1024:.1f} MB "
              f"over {args.runs} runs, {r['libraries_held']} libraries held after the runs")
    master.cleanup()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
