"""The master keeps each FMU's library loaded across runs (a sweep does not reload it)."""


import numpy as np
import pytest


from stewart_cosim.cosim import instance  # noqa: E402
from stewart_cosim.cosim.master import Master  # noqa: E402
from stewart_cosim.cosim import ssp  # noqa: E402
from stewart_cosim.system import ssp_writer  # noqa: E402


@pytest.fixture
def system():
    import fmu_harness

    fmu_harness.require_fmus("Trajectory", "StewartPlatform", "PDFC")  # fails with the setup hint
    return ssp.load_system(ssp_writer.build_ssp("PDFC"))


def test_runs_reuse_the_loaded_libraries_and_give_the_same_results(system):
    instance.release_libraries()
    master = Master(system, step=1e-3, record={"platform": ["pose[3]", "pA[1]"]})
    first = master.run(0.2)
    handles = {k: [s.dll._handle for s in v] for k, v in instance._POOL.items()}
    assert instance.loaded_libraries() == 3, "one library per FMU stays loaded after the run"
    second = master.run(0.2)
    assert {k: [s.dll._handle for s in v] for k, v in instance._POOL.items()} == handles, "a library was reloaded"
    assert instance.loaded_libraries() == 3
    # A fresh instance on a library that already ran starts from scratch: same numbers.
    np.testing.assert_array_equal(second.data, first.data)
    instance.release_libraries()
    assert instance.loaded_libraries() == 0
    third = master.run(0.2)  # loads anew
    np.testing.assert_array_equal(third.data, first.data)


def test_reloading_per_run_when_asked_gives_the_same_results(system, monkeypatch):
    instance.release_libraries()
    kept = Master(system, step=1e-3, record={"platform": ["pose[3]"]}).run(0.1)
    monkeypatch.setattr(instance, "KEEP_LIBRARIES_LOADED", False)
    instance.release_libraries()
    reloaded = Master(system, step=1e-3, record={"platform": ["pose[3]"]}).run(0.1)
    assert instance.loaded_libraries() == 0
    np.testing.assert_array_equal(reloaded.data, kept.data)


def test_a_process_that_ran_a_system_leaves_no_unpacked_files_behind(tmp_path, repo):
    """Reading an SSP and running it unpacks the SSP and its FMUs into temporary folders;
    they go when the process ends, whether or not it called cleanup() (a test session, a
    script, a study's worker): left behind, a day of tests filled the disk."""
    import subprocess
    import sys

    import fmu_harness

    fmu_harness.require_fmus("Trajectory", "StewartPlatform", "PDFC")
    script = (
        "from stewart_cosim.cosim import ssp; from stewart_cosim.cosim.master import Master\n"
        "from stewart_cosim.system import ssp_writer\n"
        "s = ssp.load_system(ssp_writer.build_ssp('PDFC'))\n"
        "Master(s, step=1e-3).run(0.01)\n"
        "import os, sys; print(len(os.listdir(sys.argv[1])))\n"
    )
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = {**__import__("os").environ, "TMPDIR": str(tmp), "STEWART_SSP_DIR": str(tmp_path / "ssp")}
    run = subprocess.run([sys.executable, "-c", script, str(tmp)], env=env, cwd=repo,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert int(run.stdout.split()[-1]) >= 2, "the run unpacked nothing into TMPDIR: the test does not test"
    assert sorted(p.name for p in tmp.iterdir()) == [], "left behind in the temporary folder"
