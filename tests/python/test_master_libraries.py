"""The master keeps each FMU's library loaded across runs (a sweep does not reload it)."""


import numpy as np
import pytest


from stewart_cosim import master as M  # noqa: E402
from stewart_cosim import ssp  # noqa: E402


@pytest.fixture
def system():
    import fmu_harness

    fmu_harness.require_fmus("Trajectory", "StewartPlatform", "PDFC")  # fails with the setup hint
    return ssp.load_system(ssp.build_ssp("PDFC"))


def test_runs_reuse_the_loaded_libraries_and_give_the_same_results(system):
    M.release_libraries()
    master = M.Master(system, step=1e-3, record={"platform": ["pose[3]", "pA[1]"]})
    first = master.run(0.2)
    handles = {k: [s.dll._handle for s in v] for k, v in M._POOL.items()}
    assert M.loaded_libraries() == 3, "one library per FMU stays loaded after the run"
    second = master.run(0.2)
    assert {k: [s.dll._handle for s in v] for k, v in M._POOL.items()} == handles, "a library was reloaded"
    assert M.loaded_libraries() == 3
    # A fresh instance on a library that already ran starts from scratch: same numbers.
    np.testing.assert_array_equal(second.data, first.data)
    M.release_libraries()
    assert M.loaded_libraries() == 0
    third = master.run(0.2)  # loads anew
    np.testing.assert_array_equal(third.data, first.data)


def test_reloading_per_run_when_asked_gives_the_same_results(system, monkeypatch):
    M.release_libraries()
    kept = M.Master(system, step=1e-3, record={"platform": ["pose[3]"]}).run(0.1)
    monkeypatch.setattr(M, "KEEP_LIBRARIES_LOADED", False)
    M.release_libraries()
    reloaded = M.Master(system, step=1e-3, record={"platform": ["pose[3]"]}).run(0.1)
    assert M.loaded_libraries() == 0
    np.testing.assert_array_equal(reloaded.data, kept.data)
