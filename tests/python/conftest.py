"""Fixtures of the FMI 2.0 CS test suite.

Generic tests take the `fmu` fixture and run once per `target/fmu/*.fmu`; the
Trajectory tests take `trajectory`. With no FMU packaged, every test FAILS (in its
call phase, so it is reported as failed, not as a setup error or a skip) and says to
run scripts/setup.sh. An empty parametrization would only have skipped.

Modules that need particular FMUs mark their tests `@pytest.mark.needs_fmus("Name", …)`
and fail the same way (their fixtures return None while an FMU is missing), so a bare
`pytest` before setup fails in every module instead of skipping some.

Where the repository is: pytest's rootdir, the folder of pyproject.toml (which holds
this suite's settings). `pytest_configure` gives it to the package and to the harness as
STEWART_ROOT (stewart_cosim/paths.py) before any test module is imported, and the
`repo` fixture hands it to a test. `fmu_harness` (beside this file) is imported from
this folder, which pytest puts on the import path of a test folder without __init__.py.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import tempfile

import pytest

h = None  # fmu_harness: imported in pytest_configure, once STEWART_ROOT is set


def pytest_generate_tests(metafunc):
    if "fmu_path" in metafunc.fixturenames:
        paths = h.fmu_paths()
        if paths:
            metafunc.parametrize("fmu_path", paths, ids=[p.stem for p in paths])
        else:
            metafunc.parametrize("fmu_path", [None], ids=["no-FMU-packaged"])


_NEEDS_ANY_FMU = {"fmu", "all_fmus"}
_NEEDS_TRAJECTORY = {"trajectory", "simulated"}


_SESSION_TMP: str | None = None


def pytest_configure(config):
    global h, _SESSION_TMP
    os.environ.setdefault("STEWART_ROOT", str(config.rootpath))
    # What the suite and the tools it starts put in the temporary folder (fmpy's
    # extracted FMUs, the masters' SSP folders) goes into one folder of this session,
    # removed at its end, so a run leaves nothing in /tmp.
    _SESSION_TMP = tempfile.mkdtemp(prefix="stewart-pytest-")
    os.environ["TMPDIR"] = _SESSION_TMP
    tempfile.tempdir = _SESSION_TMP
    import fmu_harness

    h = fmu_harness
    config.addinivalue_line(
        "markers", "needs_fmus(*names): fails with the setup hint while one of these target/fmu/<name>.fmu is missing"
    )


def _missing(item) -> str | None:
    for mark in item.iter_markers("needs_fmus"):
        absent = [n for n in mark.args if not (h.FMU_DIR / f"{n}.fmu").is_file()]
        if absent:
            return f"{', '.join(a + '.fmu' for a in absent)} missing from {h.FMU_DIR}: {h.RUN_SETUP}"
    names = set(getattr(item, "fixturenames", ()))
    if names & _NEEDS_ANY_FMU and not h.fmu_paths():
        return h.SETUP_HINT
    if names & _NEEDS_TRAJECTORY and not (h.FMU_DIR / "Trajectory.fmu").is_file():
        return f"{h.FMU_DIR / 'Trajectory.fmu'} is missing: {h.RUN_SETUP}"
    return None


@pytest.hookimpl(tryfirst=True)
def pytest_pyfunc_call(pyfuncitem):
    why = _missing(pyfuncitem)
    if why:
        pytest.fail(why, pytrace=False)


@pytest.fixture(scope="session")
def repo() -> pathlib.Path:
    """The repository: pytest's rootdir (or STEWART_ROOT when it was set)."""
    return pathlib.Path(os.environ["STEWART_ROOT"])


@pytest.fixture(scope="session")
def workdir(tmp_path_factory) -> pathlib.Path:
    return tmp_path_factory.mktemp("fmus")


@pytest.fixture
def fmu(fmu_path, workdir) -> h.FmuInfo:
    if fmu_path is None:
        return None  # the test fails in pytest_pyfunc_call
    return h.load_info(fmu_path, workdir)


@pytest.fixture
def all_fmus(workdir) -> list[h.FmuInfo]:
    paths = h.fmu_paths()
    return [h.load_info(p, workdir) for p in paths]


@pytest.fixture
def trajectory(workdir) -> h.FmuInfo:
    path = h.FMU_DIR / "Trajectory.fmu"
    if not path.is_file():
        return None  # the test fails in pytest_pyfunc_call
    return h.load_info(path, workdir)


@pytest.fixture
def slaves():
    """Factory of instances; whatever a test leaves alive is freed afterwards."""
    created: list[h.Slave] = []

    def make(info: h.FmuInfo, **kwargs) -> h.Slave:
        slave = h.Slave(info, **kwargs)
        created.append(slave)
        return slave

    yield make
    for slave in reversed(created):
        slave.free()


def pytest_unconfigure(config):
    if _SESSION_TMP is not None:
        shutil.rmtree(_SESSION_TMP, ignore_errors=True)
