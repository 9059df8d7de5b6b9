"""Resident memory across fmpy's load/instantiate/initialize/5 steps/free cycles.

fmpy loads the FMU's shared library for each `FMU2Slave` and unloads it in
`freeInstance`, so anything the library keeps past `fmi2FreeInstance` (a static
never dropped, an FMU state never freed) is lost at every unload. This script runs
CYCLES such cycles per FMU in one process, with one FMU state per cycle left to
`fmi2FreeInstance`, and prints the growth of the resident set size (VmRSS), which
must stay within LIMIT_MB. Each FMU is unpacked once and reused: unpacking is not
what is measured, and repeating it would dominate the run time.

    .venv/bin/python tests/memory/rss_cycles.py [--cycles 1000] [--limit-mb 2] [--fmu-dir DIR] [FMU ...]

With no FMU named, every FMU of --fmu-dir (default: target/fmu of the working directory,
the repository's top folder, where tests/memory/run.sh runs it).

Exits 1 if any FMU grows by more than the limit. The first WARMUP cycles are not
counted: Python's and fmpy's own first-use allocations (ctypes prototypes, the
allocator's arenas) are not the FMU's.
"""

from __future__ import annotations

import argparse
import ctypes
import pathlib
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

WARMUP = 20


def rss_mb() -> float:
    for line in pathlib.Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS in /proc/self/status")


def one_cycle(md, unzipdir: str, k: int) -> None:
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=f"cycle{k}",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    for n in range(5):
        fmu.doStep(currentCommunicationPoint=n * 1e-3, communicationStepSize=1e-3)
    # A state the master never frees: fmi2FreeInstance must release it.
    state = ctypes.c_void_p()
    status = fmu.fmi2GetFMUstate(fmu.component, ctypes.byref(state))
    assert status == 0 and state.value, f"fmi2GetFMUstate returned {status}"
    fmu.terminate()
    fmu.freeInstance()  # fmi2FreeInstance, then the library is unloaded


def measure(path: pathlib.Path, workdir: pathlib.Path, cycles: int, warmup: int) -> tuple[float, float, float]:
    md = read_model_description(str(path))
    unzipdir = extract(str(path), unzipdir=str(workdir / path.stem))
    for k in range(warmup):
        one_cycle(md, unzipdir, k)
    before = rss_mb()
    start = time.perf_counter()
    for k in range(cycles):
        one_cycle(md, unzipdir, k)
    seconds = time.perf_counter() - start
    return before, rss_mb() - before, seconds


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cycles", type=int, default=1000)
    parser.add_argument("--limit-mb", type=float, default=2.0)
    parser.add_argument("--warmup", type=int, default=WARMUP, help="cycles run before the first RSS reading")
    parser.add_argument("--fmu-dir", type=pathlib.Path, default=pathlib.Path("target/fmu"),
                        help="where the FMUs are when none is named (default: target/fmu)")
    parser.add_argument("fmus", nargs="*", type=pathlib.Path)
    args = parser.parse_args()
    # The model FMUs; the StewartLoop_* loops compose the same models (CI time).
    fmus = args.fmus or sorted(p for p in args.fmu_dir.glob("*.fmu") if not p.name.startswith("StewartLoop_"))
    if not fmus:
        print(f"rss_cycles: no FMU in {args.fmu_dir}: run `bash scripts/setup.sh`", file=sys.stderr)
        return 1
    failed = []
    with tempfile.TemporaryDirectory(prefix="rss_cycles_") as tmp:
        for path in fmus:
            before, growth, seconds = measure(path, pathlib.Path(tmp), args.cycles, args.warmup)
            verdict = "ok" if growth <= args.limit_mb else f"FAIL (limit {args.limit_mb} MB)"
            print(
                f"rss_cycles: {path.stem:16s} RSS growth over {args.cycles} cycles: {growth:7.2f} MB "
                f"(from {before:.1f} MB after {args.warmup} cycles; {1e3 * seconds / args.cycles:.2f} ms/cycle) {verdict}"
            )
            if growth > args.limit_mb:
                failed.append(path.stem)
    if failed:
        print(f"rss_cycles: RSS grew beyond {args.limit_mb} MB for {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
