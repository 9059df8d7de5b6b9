"""Every sweep on Dask distributed: a LocalCluster by default, or an existing cluster.

`connect(scheduler=None, workers=N)` gives a `distributed.Client`: with no scheduler, a
LocalCluster of N single-threaded worker *processes* on this machine (the master's
stepping loop is Python, so threads would share one GIL); with
``scheduler="tcp://HOST:PORT"``, the scheduler of a cluster started elsewhere
(``dask scheduler`` and ``dask worker tcp://HOST:PORT --nthreads 1`` on each machine).

How the FMUs reach the workers: *shipped with the tasks*. The client reads each
controller's SSP (``target/ssp/stewart_<C>.ssp``, the FMUs inside, ≈ 5.5 MB) and
scatters its bytes to every worker once (`Shipment`); a task carries the scattered
data's key and the SSP's SHA-256, and the worker unpacks it once into its own temporary
folder (`local_ssp`). So a worker needs no shared file system and no FMU of its own,
only this Python package and the pinned packages of ``requirements.txt`` (start it from
the ``.venv`` of a checkout of the same commit, e.g. ``.venv/bin/dask worker ...``).
The FMUs' binaries must suit the workers' platform (the FMUs are built for this one).
A user's controller (``--controller-fmu``) travels the same way: its SSP, packed from
its path, and the task's controller parameters; a worker looks nothing up by name.

Nothing lost: `map_tasks` hands each result to a callback as soon as it completes (the
study writes it to disk there) and forgets it; a worker that dies mid-task has its task
rescheduled by the scheduler on another worker (Dask's `allowed-failures`, default 3),
so no result is lost and none is computed twice into the results.
"""

from __future__ import annotations

import atexit
import contextlib
import hashlib
import os
import pathlib
import shutil
import sys
import tempfile
import time

# --------------------------------------------------------------------- connecting


@contextlib.contextmanager
def connect(scheduler: str | None = None, workers: int | None = None):
    """A Client on `scheduler` (tcp://HOST:PORT), or on a LocalCluster of `workers`
    single-threaded processes (default: the machine's cores), closed on exit."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler, timeout="30s")
        try:
            yield client
        finally:
            client.close()
        return
    # The workers are processes of this interpreter: they import this package where
    # it is installed (scripts/setup.sh installs it into .venv).
    n = workers or os.cpu_count() or 1
    with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=":0", scheduler_kwargs={"dashboard": False},
                      memory_limit=0, silence_logs=40) as cluster, Client(cluster) as client:
        try:
            yield client
        finally:
            # The nanny ends its worker without atexit: remove the unpacked SSPs now.
            with contextlib.suppress(Exception):
                client.run(_cleanup_worker)


# ------------------------------------------------------------------ shipping FMUs


class Shipment:
    """Each controller's SSP (FMUs inside), scattered once to every worker."""

    def __init__(self, client, controllers, ssp_dir):
        self.items = {}
        from ..experiments.protocol import ssp_file

        for c in dict.fromkeys(controllers):
            data = ssp_file(c, ssp_dir).read_bytes()
            digest = hashlib.sha256(data).hexdigest()
            [future] = client.scatter([data], broadcast=True, hash=False)
            self.items[c] = (future, digest)

    def __getitem__(self, controller):
        return self.items[controller]


_LOCAL: dict = {}
_LOCAL_ROOT: list = []


def local_ssp(controller: str, data: bytes, digest: str) -> pathlib.Path:
    """The folder (on this worker) that holds stewart_<controller>.ssp of that digest."""
    key = (controller, digest)
    if key not in _LOCAL:
        if not _LOCAL_ROOT:
            _LOCAL_ROOT.append(tempfile.mkdtemp(prefix="stewart_worker_"))
            atexit.register(_cleanup_worker)
        d = pathlib.Path(_LOCAL_ROOT[0]) / digest[:16]
        d.mkdir(exist_ok=True)
        path = d / f"stewart_{controller}.ssp"
        if hashlib.sha256(data).hexdigest() != digest:
            raise RuntimeError(f"stewart_{controller}.ssp arrived corrupted (SHA-256 differs)")
        path.write_bytes(data)
        _LOCAL[key] = d
    return _LOCAL[key]


def _cleanup_worker():
    from ..cosim import master, ssp

    master.cleanup()
    ssp.cleanup()
    for d in _LOCAL_ROOT:
        shutil.rmtree(d, ignore_errors=True)


# ------------------------------------------------------------------------ running


def worker_rss(client) -> dict:
    """Resident set size of every worker process now, in bytes."""
    def rss():
        import psutil

        return psutil.Process().memory_info().rss

    return client.run(rss)


def map_tasks(client, func, items, on_result, progress=True, total=None, unit="run", weight=None,
              desc=None, sample_rss_every: int = 0):
    """Submit func(*item) for every item (a tuple), call on_result(index, result) as each
    completes, in completion order. `weight(i)`: progress units of item i (default 1).
    Returns {"wall_s", "rss": [(done, {worker: rss})]} when sample_rss_every > 0."""
    from concurrent.futures import CancelledError  # distributed's FutureCancelledError is one

    from distributed import as_completed
    from tqdm import tqdm

    items = list(items)
    weight = weight or (lambda i: 1)
    bar = tqdm(total=total if total is not None else sum(weight(i) for i in range(len(items))), unit=unit,
               unit_scale=True, desc=desc or f"{len(items)} runs", disable=not progress, smoothing=0.05,
               mininterval=0.2 if sys.stderr.isatty() else 5.0)
    t0 = time.perf_counter()
    futures = [client.submit(func, *item, pure=False) for item in items]
    index = {f.key: i for i, f in enumerate(futures)}
    pending = as_completed(futures)
    futures = None  # as_completed holds them; each is dropped once its result is kept
    rss = []
    if sample_rss_every:
        rss.append((0, worker_rss(client)))
    done = 0
    try:
        for fut in pending:
            i = index.pop(fut.key)
            try:
                result = fut.result()
            except CancelledError:
                # Its worker died as the result was fetched (the scheduler reschedules
                # only what is still running): run it again, so that no result is lost.
                again = client.submit(func, *items[i], pure=False)
                index[again.key] = i
                pending.add(again)
                continue
            on_result(i, result)
            bar.update(weight(i))
            done += 1
            del fut, result
            if sample_rss_every and done % sample_rss_every == 0:
                rss.append((done, worker_rss(client)))
    finally:
        bar.close()
    if sample_rss_every and (not rss or rss[-1][0] != done):
        rss.append((done, worker_rss(client)))
    return {"wall_s": time.perf_counter() - t0, "rss": rss}


def run_paper_task(run, ssp, digest, want_table: bool):
    """One `experiments.Run` on a worker; the CSV table comes back to the client."""
    from ..experiments import protocol

    folder = local_ssp(run.controller, ssp, digest)
    return protocol.run_one(run, folder, csv_dir=None, table=want_table)


def run_runs(client, runs, ssp_dir, csv_dir=None, progress=True):
    """`run_many` on Dask: results in run order, CSV files written here."""
    shipment = Shipment(client, [r.controller for r in runs], ssp_dir)
    results = [None] * len(runs)
    # Longest first: the workers stay busy to the end.
    order = sorted(range(len(runs)), key=lambda i: -runs[i].steps)
    items = [(runs[i], *shipment[runs[i].controller], csv_dir is not None and runs[i].kind == "paper")
             for i in order]

    def keep(k, res):
        i = order[k]
        table = res.pop("table", None)
        if table is not None:
            from ..experiments import protocol

            protocol.write_table(table, pathlib.Path(csv_dir) / f"{res['name']}.csv")
        results[i] = res

    map_tasks(client, run_paper_task, items, keep, progress=progress, total=sum(r.steps for r in runs),
              unit="step", weight=lambda k: runs[order[k]].steps, desc=f"{len(runs)} runs")
    return results


def run_many(runs, ssp_dir=None, csv_dir=None, processes=None, progress=True, scheduler=None):
    """Run every `experiments.protocol.Run`; returns the results in run order. On Dask: a
    LocalCluster of `processes` workers (default: the cores), or the cluster at
    `scheduler` (tcp://HOST:PORT); `processes=1` without a scheduler runs here, in this
    process (default `ssp_dir`: the packaged SSPs, paths.SSP_DIR)."""
    from tqdm import tqdm

    from ..experiments import protocol
    from ..system.paths import SSP_DIR

    ssp_dir = SSP_DIR if ssp_dir is None else ssp_dir
    if scheduler is None and (processes or os.cpu_count() or 1) <= 1:
        bar = tqdm(total=sum(r.steps for r in runs), unit="step", unit_scale=True, desc=f"{len(runs)} runs",
                   disable=not progress, mininterval=5.0)
        results = []
        for r in runs:
            results.append(protocol.run_one(r, ssp_dir, csv_dir))
            bar.update(r.steps)
        bar.close()
        return results
    with connect(scheduler, min(processes or os.cpu_count() or 1, len(runs))) as client:
        return run_runs(client, runs, ssp_dir, csv_dir, progress)
