"""The uncertainty study on Dask: reproducible plants, results bitwise equal on a
LocalCluster and on a real `dask scheduler` + two `dask worker` processes (127.0.0.1),
a killed worker loses no result, an interrupted study resumes. Tiny studies: 2 s runs
of the heave test."""

from __future__ import annotations

import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from stewart_cosim.system.paths import ROOT as REPO  # the repository (conftest.py: pytest's rootdir)


from stewart_cosim.system import ssp_writer  # noqa: E402
from stewart_cosim.study import uncertainty  # noqa: E402
from stewart_cosim.cli import run as main  # noqa: E402

DASK = pathlib.Path(sys.executable).parent / "dask"
SEEDS = [uncertainty.NOMINAL_SEED, 1000, 1001, 1002]
VARIANTS = ["AFLC", "PDFC"]
TESTS = ["heave"]
DURATION = 2.0
# What must be bitwise equal (the timing columns cpu_s, wall_s, pid are not).
COMPARED = ["seed", "variant", "test", "dof", "duration", *uncertainty.METRICS, "steady", "error"] + \
    [f"x_{u.key}" for u in uncertainty.UNCERTAIN]


def _need_fmus():
    missing = [n for n in ("Trajectory", "StewartPlatform", "AFLC", "PDFC") if not (ssp_writer.FMU_DIR / f"{n}.fmu").is_file()]
    if missing:
        pytest.fail(f"{', '.join(missing)} not packaged: run `bash scripts/setup.sh`")


def _bits(table) -> dict:
    out = {}
    for c in COMPARED:
        col = table.column(c).to_pylist()
        out[c] = np.array(col).tobytes() if isinstance(col[0], float) else col
    return out


def _cli(folder, *extra):
    args = ["study", "--plants", str(len(SEEDS) - 1), "--duration", str(DURATION), "--out", str(folder),
            "--no-progress"]
    for v in VARIANTS:
        args += ["--variant", v]
    for t in TESTS:
        args += ["--test", t]
    return args + list(extra)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The tiny study on a LocalCluster of two workers, through the CLI."""
    _need_fmus()
    folder = tmp_path_factory.mktemp("local")
    assert main(_cli(folder, "--workers", "2")) == 0
    table = uncertainty.Store(folder).table()
    assert table.num_rows == len(SEEDS) * len(VARIANTS) * len(TESTS)
    return folder, table


@pytest.fixture(scope="module")
def dask_cluster(tmp_path_factory):
    """A real `dask scheduler` and two `dask worker` processes (no nanny, so a worker
    can be killed outright) on 127.0.0.1."""
    if not DASK.is_file():
        pytest.fail(f"{DASK} is missing: run `bash scripts/setup.sh` (distributed in requirements.txt)")
    d = tmp_path_factory.mktemp("dask")
    file = d / "scheduler.json"
    env = dict(os.environ)
    procs = [subprocess.Popen([str(DASK), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(file)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        for _ in range(300):
            if file.is_file() and file.stat().st_size:
                break
            time.sleep(0.1)
        address = json.loads(file.read_text())["address"]
        for i in range(2):
            # Each worker's temporary files (the unpacked SSPs) under pytest's folder: the
            # worker killed below cannot remove its own.
            tmp = d / f"worker{i}"
            tmp.mkdir()
            procs.append(subprocess.Popen([str(DASK), "worker", address, "--nthreads", "1", "--no-nanny",
                                           "--host", "127.0.0.1", "--no-dashboard"], env=dict(env, TMPDIR=str(tmp)),
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client

        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
        yield address, procs[1:]
    finally:
        for p in procs:
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_plants_are_drawn_reproducibly_within_the_documented_ranges():
    nominal = uncertainty.nominal()
    a, da = uncertainty.draw(1234, nominal)
    b, db = uncertainty.draw(1234, nominal)
    assert a == b and da == db
    assert uncertainty.draw(1235, nominal)[0] != a
    assert uncertainty.draw(uncertainty.NOMINAL_SEED, nominal) == ({}, {})
    noisy = 0
    for seed in range(200):
        params, drawn = uncertainty.draw(seed, nominal)
        for u in uncertainty.UNCERTAIN:
            x = drawn[u.key]
            if u.law == "bernoulli":
                noisy += x == 1.0
                assert (params["sigma_length"] > 0) == (x == 1.0)
                continue
            assert u.low <= x <= u.high, (u.name, x)
            for t in u.targets:
                expect = x if u.law == "absolute" else nominal[t] * x
                assert params[t] == pytest.approx(expect, rel=1e-12)
    assert 70 < noisy < 130, noisy  # about half of the plants have sensor noise


def test_drawn_plants_differ_from_nominal_in_the_simulation(reference):
    """The drawn parameters reach the plant: seeds give different responses, and the
    nominal plant's case is the protocol's own run of that test, to the bit."""
    from stewart_cosim.experiments import protocol

    _, table = reference
    rows = [r for r in table.to_pylist() if r["variant"] == "AFLC"]
    lags = {r["seed"]: r["lag_deg"] for r in rows}
    assert len(set(lags.values())) == len(SEEDS), lags
    [protocol] = protocol.run_one(protocol.single("AFLC", "heave", duration=DURATION, keep=False))["rows"]
    assert lags[uncertainty.NOMINAL_SEED] == protocol["lag_deg"] and 0.0 < protocol["lag_deg"] < 15.0
    assert all(r["steady"] and not r["error"] for r in rows)


def test_a_study_through_a_dask_scheduler_equals_the_local_cluster_run(reference, dask_cluster, tmp_path):
    address, _ = dask_cluster
    assert main(_cli(tmp_path, "--scheduler", address)) == 0
    remote = uncertainty.Store(tmp_path).table()
    assert _bits(remote) == _bits(reference[1])
    assert (tmp_path / "study.md").is_file() and "Worst cases" in (tmp_path / "study.md").read_text()


def test_a_worker_killed_mid_study_loses_no_result(reference, dask_cluster, tmp_path):
    address, workers = dask_cluster
    total = len(SEEDS) * len(VARIANTS) * len(TESTS)
    store = uncertainty.Store(tmp_path)
    done_at_kill = []

    def kill_when_first_lands():
        for _ in range(1200):
            if len(store.done()) >= 1:
                done_at_kill.append(len(store.done()))
                workers[0].send_signal(signal.SIGKILL)
                return
            time.sleep(0.05)

    killer = threading.Thread(target=kill_when_first_lands)
    killer.start()
    summary = uncertainty.run_study(tmp_path, SEEDS, VARIANTS, TESTS, scheduler=address, progress=False, duration=DURATION)
    killer.join()
    assert done_at_kill and done_at_kill[0] < total, "the worker was not killed while the study ran"
    assert workers[0].wait(timeout=10) == -signal.SIGKILL
    assert summary["ran"] == total
    assert _bits(store.table()) == _bits(reference[1])


def test_an_interrupted_study_resumes_where_it_stopped(reference, tmp_path):
    """The CLI killed (SIGKILL, with its LocalCluster) after two results; run again, it
    runs only the rest, and the table equals the uninterrupted one."""
    total = len(SEEDS) * len(VARIANTS) * len(TESTS)
    (tmp_path / "tmp").mkdir()
    env = dict(os.environ, TMPDIR=str(tmp_path / "tmp"))
    proc = subprocess.Popen([sys.executable, "-m", "stewart_cosim", *_cli(tmp_path, "--workers", "1")], cwd=REPO,
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    store = uncertainty.Store(tmp_path)
    try:
        for _ in range(2400):
            if len(store.done()) >= 2 or proc.poll() is not None:
                break
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    stored = len(store.done())
    assert 2 <= stored < total, f"{stored} of {total} stored when the study was stopped"
    summary = uncertainty.run_study(tmp_path, SEEDS, VARIANTS, TESTS, workers=2, progress=False, duration=DURATION)
    assert summary["skipped"] == stored and summary["ran"] == total - stored
    assert _bits(store.table()) == _bits(reference[1])


def test_the_rerun_command_reproduces_a_stored_case(reference, capsys):
    folder, table = reference
    row = next(r for r in table.to_pylist() if r["seed"] == 1001 and r["variant"] == "PDFC")
    assert main(["study", "--rerun", "1001", "--variant", "PDFC", "--test", "heave", "--duration", str(DURATION),
                 "--out", str(folder)]) == 0
    out = capsys.readouterr().out
    assert f"lag {row['lag_deg']:.2f} deg, gain {row['gain_db']:+.3f} dB" in out
    assert (folder / "rerun_PDFC_heave_1001.csv").is_file()
    assert not math.isnan(row["lag_deg"])
