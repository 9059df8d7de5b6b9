"""The FMUs and the generated SSP files under masters and checkers other than our own.

- the FMU Compliance Checker on every FMU: 0 warnings, 0 errors;
- OMSimulator's command line on every SSP file: no warning, no initialization loop,
  the platform's pose equal to the project's master (Gauss–Seidel: OMSimulator steps
  every FMU, then passes values in dependency order);
- ecos (``ecos simulate`` and its Python API) on every SSP file: parameters applied,
  equal to the project's master in Jacobi order (ecos is a Jacobi master);
- the one-FMU loops ``StewartLoop_<CTRL>.fmu`` (native, FMI 2.0 and 3.0) through fmpy, equal to the
  project's master in its Gauss–Seidel order, parameters settable;
- the project's Jacobi order against a plain FMU2Slave Jacobi loop.

The Compliance Checker and OMSimulator come prebuilt beside the repository, in
``../shared/tools`` (they are in no package registry); where a file is absent the test
skips, naming it. ecos and fmucontainer come from requirements.txt.

TFL under Jacobi stepping is ill-conditioned: its loop with the extra step of delay runs
the valves into saturation, and a 1e-12 relative change of the reference grows to
≈ 0.7 mm within 2 s (under Gauss–Seidel: 2e-13 mm). Masters whose time grids differ by
an ulp (ecos accumulates t += h; the project's master keeps t_k = k·h in integer
nanoseconds; a plain loop computes k·h) therefore agree on TFL only over its first
0.2 s; AFLC and PDFC agree over the whole run.
"""

import csv
import ctypes
import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

from stewart_cosim.system.paths import ROOT as REPO  # the repository (conftest.py: pytest's rootdir)

from stewart_cosim.cosim import ssp  # noqa: E402
from stewart_cosim.system import controllers, loop_fmu, ssp_writer  # noqa: E402
from stewart_cosim.cosim.master import Master  # noqa: E402

TOOLS = REPO.parent / "shared" / "tools"
FMUCHECK = TOOLS / "fmucheck" / "fmuCheck.linux64"
OMSIMULATOR = TOOLS / "omsimulator" / "bin" / "OMSimulator"
VENV = pathlib.Path(sys.prefix)
ECOS_DIR = next(iter(VENV.glob("lib/python3*/site-packages/ecospy/binaries")), None)
CONTROLLERS = controllers.names()
LOOP_FMUS = ("Trajectory", "StewartPlatform")
STOP = 1.0
# Where TFL under Jacobi still agrees between time grids (see the module's doc).
TFL_JACOBI_HORIZON = 0.2


def tool(path: pathlib.Path) -> pathlib.Path:
    if not path.is_file():
        pytest.skip(f"{path} is absent: this check runs where ../shared/tools is beside the repository")
    return path


def need(*names):
    """Missing FMUs fail the test with the setup hint, as everywhere in the suite."""
    import fmu_harness

    fmu_harness.require_fmus(*names)


@pytest.fixture(scope="module")
def ssps():
    need(*LOOP_FMUS, *CONTROLLERS)
    return ssp_writer.build_all()


@pytest.fixture(scope="module")
def masters(ssps):
    """The project's master on each SSP: {(controller, order): heave at t_k, k = 0..STOP/h}."""
    out = {}
    for ctrl, path in ssps.items():
        system = ssp.load_system(path)
        for order in ("gauss-seidel", "jacobi"):
            r = Master(system, step=1e-3, order=order, record={"platform": ["pose[3]"]}).run(STOP)
            out[(ctrl, order)] = r["platform.pose[3]"]
    return out


# Two masters whose communication points differ by an ulp (integer nanoseconds, k·h in
# double, t += h) perturb the reference, and the step lengths, by ~1e-16 relative. The
# loops carry that to a blip where a leg's velocity crosses the steep friction zero, and
# its height depends on the last bits of the trajectory: issue 14's rounding changes of
# the plant (lanes, its own exp/tanh, closed-form 13-body terms, an L D Lᵀ of M) moved
# AFLC's from 4e-11 m to 9e-9 m, PDFC's from 1e-16 to 4e-12 m, the loop FMU's to 5e-9 m,
# and TFL under Jacobi (ill-conditioned, see the module's doc) reaches 4e-8 m within its
# 0.2 s horizon. A bound of a few times one trajectory's blip only records that
# trajectory; 1e-7 m, 1e-5 of the 10 mm motion, is what agreement between the masters
# means here.
ULP_GRID_AGREEMENT = 1e-7


def horizon(ctrl: str, order: str) -> int:
    """Rows to compare: all, except TFL under Jacobi (ill-conditioned, see above)."""
    return int(round(TFL_JACOBI_HORIZON / 1e-3)) + 1 if (ctrl, order) == ("TFL", "jacobi") else None



def test_each_ssp_is_named_after_its_controller_and_has_one_parameter_set_name(ssps):
    import zipfile

    from lxml import etree

    for ctrl, path in ssps.items():
        root = etree.fromstring(zipfile.ZipFile(path).read("SystemStructure.ssd"))
        assert root.get("name") == f"stewart_{ctrl}"
        assert path.name == f"stewart_{ctrl}.ssp"
        assert root.find(".//ssd:Component[@name='controller']", ssp.NS).get("source") == f"resources/{ctrl}.fmu"
        names = {ps.get("name") for ps in root.iterfind(".//ssv:ParameterSet", ssp.NS)}
        assert names == {ssp_writer.PARAMETER_SET}


# ------------------------------------------------------------ FMU Compliance Checker


def project_fmus():
    return [ssp_writer.FMU_DIR / f"{n}.fmu" for n in (*LOOP_FMUS, *CONTROLLERS)]


def fmucheck_clean(fmu, tmp_path, *options, stop):
    """fmuCheck runs `fmu` to `stop` with `options` and neither it nor the FMU reports a
    warning or an error."""
    checker = tool(FMUCHECK)
    done = subprocess.run([str(checker), *options, "-s", f"{stop:g}", "-l", "4", "-o", str(tmp_path / "out.csv"),
                           str(fmu)], capture_output=True, text=True, cwd=tmp_path, timeout=600)
    log = done.stdout + done.stderr
    problems = [ln.strip() for ln in log.splitlines() if re.search(r"\[(WARNING|ERROR|FATAL)\]|status:(Warning|Error)", ln)]
    assert done.returncode == 0, f"fmuCheck exit {done.returncode}: {problems}"
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", log), problems
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", log), problems
    # It ran the FMU to the end (results at its default 500 output points).
    last = (tmp_path / "out.csv").read_text().splitlines()[-1]
    assert float(last.split(",")[0]) == pytest.approx(stop)


@pytest.mark.parametrize("fmu", project_fmus(), ids=lambda p: p.stem)
def test_compliance_checker_reports_nothing(fmu, tmp_path):
    need(fmu.stem)
    fmucheck_clean(fmu, tmp_path, "-h", "1e-3", stop=3.0)


def test_compliance_checker_runs_the_plant_as_model_exchange_clean(tmp_path):
    need("StewartPlatform")
    fmucheck_clean(ssp_writer.FMU_DIR / "StewartPlatform.fmu", tmp_path, "-k", "me", "-h", "1e-4", stop=1.0)


# ---------------------------------------------------------------------- OMSimulator


def read_csv(path: pathlib.Path):
    with open(path) as f:
        rows = csv.reader(f)
        head = [h.strip().strip('"') for h in next(rows)]
        data = np.array([[float(x) for x in row] for row in rows])
    return head, data


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_omsimulator_command_line_runs_the_ssp_clean_and_equal_to_the_master(ctrl, ssps, masters, tmp_path):
    oms = tool(OMSIMULATOR)
    done = subprocess.run([str(oms), f"--stopTime={STOP}", "--stepSize=0.001", "--resultFile=result.csv",
                           str(ssps[ctrl])], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    log = done.stdout + done.stderr
    assert done.returncode == 0, log[-3000:]
    noise = [ln for ln in log.splitlines() if not ln.startswith("info:")]
    assert not noise, f"OMSimulator said more than info: {noise}"
    assert "Alg. loop" not in log and "loop" not in log.lower(), log
    head, data = read_csv(tmp_path / "result.csv")
    assert head[0] == "time"
    heave = data[:, head.index(f"stewart_{ctrl}.stewart.platform.pose[3]")]
    # The result file has a row before and after each step's exchange: keep the last per time.
    times, last = np.unique(data[::-1, 0], return_index=True)
    heave = heave[::-1][last]
    k = np.rint(times / 1e-3).astype(int)
    ref = masters[(ctrl, "gauss-seidel")]
    assert k[-1] == len(ref) - 1
    assert np.ptp(ref) > 5e-3, "the trajectory's amplitude did not reach the run"
    # OMSimulator accumulates its time too: an ulp off the master's grid.
    assert np.abs(heave - ref[k]).max() <= ULP_GRID_AGREEMENT


# ---------------------------------------------------------------------------- ecos


def ecos_env() -> dict:
    if ECOS_DIR is None:
        pytest.fail("ecospy is not installed in this environment (requirements.txt pins it)")
    return dict(os.environ, LD_LIBRARY_PATH=f"{VENV / 'lib'}:{os.environ.get('LD_LIBRARY_PATH', '')}")


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_ecos_command_line_applies_the_parameters_and_equals_jacobi_stepping(ctrl, ssps, masters, tmp_path):
    env = ecos_env()
    done = subprocess.run([str(ECOS_DIR / "ecos"), "simulate", "--path", str(ssps[ctrl]), "--stopTime", str(STOP),
                           "--stepSize", "0.001", "--parameterSet", ssp_writer.PARAMETER_SET],
                          capture_output=True, text=True, cwd=tmp_path, env=env, timeout=300)
    log = done.stdout + done.stderr
    assert done.returncode == 0, log[-3000:]
    noise = [ln for ln in log.splitlines() if re.search(r"\[(warning|warn|error|critical)\]", ln)]
    assert not noise, noise
    path = tmp_path / f"stewart_{ctrl}.csv"
    head = [h.strip() for h in path.read_text().splitlines()[0].split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    # The SSP's ParameterSet reached every component (amplitude 0 was the old failure).
    assert data[0, head.index("trajectory::amplitude[3][REAL]")] == pytest.approx(0.01)
    assert data[0, head.index("trajectory::ramp_time[REAL]")] == pytest.approx(0.5)
    heave = data[:, head.index("platform::pose[3][REAL]")]
    k = np.rint(data[:, head.index("time")] / 1e-3).astype(int)
    assert k[0] == 0 and k[-1] >= len(k) - 1 >= 999
    ref = masters[(ctrl, "jacobi")][k]
    n = horizon(ctrl, "jacobi")
    # ecos writes 6 decimals (µm on metres): the full precision is the API's test below.
    np.testing.assert_allclose(heave[:n], ref[:n], rtol=0, atol=0.5e-6 * (1 + 1e-9) + ULP_GRID_AGREEMENT)


@pytest.fixture(scope="module")
def ecospy():
    ecos_env()
    # libecosc.so needs libtbb.so.12 from the venv: loaded first, it satisfies the need.
    ctypes.CDLL(str(VENV / "lib" / "libtbb.so.12"), mode=ctypes.RTLD_GLOBAL)
    from ecospy.EcosSimulation import EcosSimulation

    return EcosSimulation


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_ecos_api_equals_jacobi_stepping_to_full_precision(ctrl, ssps, masters, ecospy):
    sim = ecospy(step_size=1e-3, ssp_path=str(ssps[ctrl]))
    try:
        sim.init(parameter_set=ssp_writer.PARAMETER_SET)
        heave = [sim.get_real("platform::pose[3]")]
        for _ in range(int(round(STOP / 1e-3))):
            sim.step()
            heave.append(sim.get_real("platform::pose[3]"))
        sim.terminate()
    finally:
        sim.free()
    ref = masters[(ctrl, "jacobi")]
    n = horizon(ctrl, "jacobi")
    assert np.ptp(ref) > 5e-3
    # ecos keeps time as t += h, one ulp off the master's grid; see ULP_GRID_AGREEMENT.
    assert np.abs(np.array(heave)[:n] - ref[:n]).max() <= ULP_GRID_AGREEMENT


# ------------------------------------------------------------- one FMU for the loop


# The loop FMUs are the project's own (src/models/stewart_loop.rs): the three models stepped
# Gauss–Seidel inside on the master's time grid, so they equal the master bit for bit.
SETTLED = 1.5


@pytest.fixture(scope="module")
def loop_fmus():
    """target/fmu/StewartLoop_<CTRL>.fmu, packaged by scripts/setup.sh."""
    need(*LOOP_FMUS, *CONTROLLERS)
    return {c: loop_fmu.loop_fmu(c) for c in CONTROLLERS}


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_compliance_checker_runs_the_loop_fmu(ctrl, loop_fmus, tmp_path):
    checker = tool(FMUCHECK)
    done = subprocess.run([str(checker), "-h", "1e-3", "-s", "3", "-l", "4", "-o", str(tmp_path / "out.csv"),
                           str(loop_fmus[ctrl])], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    log = done.stdout + done.stderr
    assert done.returncode == 0, log[-3000:]
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", log), log[-3000:]
    reported = [ln for ln in log.splitlines() if "[FMU]" in ln and re.search(r"status:(Warning|Error|Fatal)", ln)]
    assert not reported, reported


_RUNS: dict = {}  # the same run is asked for by several tests: made once


def run_loop(path, start_values=None, stop=2.0, output=("pose[3]", "length[1]", "pA[1]", "pB[1]", "u[1]")):
    from fmpy import simulate_fmu

    key = ("loop", str(path), tuple(sorted((start_values or {}).items())), stop, output)
    if key not in _RUNS:
        _RUNS[key] = simulate_fmu(str(path), stop_time=stop, output_interval=1e-3, start_values=start_values or {},
                                  output=list(output))
    return _RUNS[key]


def gauss_seidel(ctrl, parameters=None, stop=2.0):
    key = ("master", ctrl, repr(parameters), stop)
    if key not in _RUNS:
        system = ssp.load_system(ssp_writer.build_ssp(ctrl))
        _RUNS[key] = Master(system, step=1e-3, record={"platform": ["pose[3]"]},
                            parameters=parameters).run(stop)["platform.pose[3]"]
    return _RUNS[key]




@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_loop_fmu_equals_the_gauss_seidel_master_from_the_start(ctrl, loop_fmus):
    r = run_loop(loop_fmus[ctrl])
    ref = gauss_seidel(ctrl)
    assert len(r) == len(ref)
    assert np.ptp(ref) > 5e-3
    assert np.abs(r["pose[3]"] - ref).max() <= 1e-9
    # FMI 3.0: the same loop from target/fmu3.
    r3 = run_loop(loop_fmu.loop_fmu(ctrl, fmi3=True), output=("pose[3]",))
    assert np.abs(r3["pose[3]"] - ref).max() <= 1e-9
    # lengths and pressures come out as the plant's
    assert 1.0 < r["length[1]"].min() < r["length[1]"].max() < 3.0
    assert r["pA[1]"].min() > 0 and r["pB[1]"].min() > 0


HEAVY_PLATFORM = 1.3 * 137.0  # kg: 30 % above the plant's default m_p, unknown to the controller


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_loop_fmu_takes_trajectory_and_plant_parameters(ctrl, loop_fmus):
    half = run_loop(loop_fmus[ctrl], {"trajectory.amplitude[3]": 0.005})
    full = run_loop(loop_fmus[ctrl])
    k = int(SETTLED / 1e-3)
    ratio = np.ptp(half["pose[3]"][k:]) / np.ptp(full["pose[3]"][k:])
    assert 0.4 < ratio < 0.6, ratio
    heavy = run_loop(loop_fmus[ctrl], {"stewartplatform.m_p": HEAVY_PLATFORM})
    ref = gauss_seidel(ctrl, parameters={"platform": {"m_p": HEAVY_PLATFORM}})
    assert np.abs(heavy["pose[3]"] - ref).max() <= 1e-9
    assert np.abs(heavy["pose[3]"][k:] - full["pose[3]"][k:]).max() > 1e-7, "the plant parameter changed nothing"


# ------------------------------------------------- the project's Jacobi order itself


def plain_loop(system, grid, order="jacobi"):
    """The textbook loop, fmpy's FMU2Slave API only, one value per call. Jacobi: read
    every connected output at t_k, set every input, step every FMU. Gauss–Seidel (written
    for this loop, not derived from the connections' structure as the master does): set
    what feeds the controller, then read its command and set it on the plant, step every
    FMU."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    slaves = {}
    try:
        for n, c in system.components.items():
            s = FMU2Slave(guid=c.model.guid, unzipDirectory=extract(str(c.fmu)),
                          modelIdentifier=c.model.coSimulation.modelIdentifier, instanceName=n)
            s.instantiate()
            slaves[n] = s
            for name, (_, value) in c.parameters.items():
                s.setReal([c.variables[name].valueReference], [value])
            s.setupExperiment(startTime=grid[0])
            s.enterInitializationMode()
        vr = lambda comp, name: system.components[comp].variables[name].valueReference  # noqa: E731
        links = [(k.start_element, vr(k.start_element, k.start_connector), k.end_element, vr(k.end_element, k.end_connector))
                 for k in system.connections]

        def exchange():
            if order == "jacobi":
                values = [slaves[a].getReal([va])[0] for a, va, _, _ in links]
                for (_, _, b, vb), v in zip(links, values):
                    slaves[b].setReal([vb], [v])
                return
            for a, va, b, vb in sorted(links, key=lambda link: link[0] == "controller"):
                slaves[b].setReal([vb], slaves[a].getReal([va]))

        exchange()
        for s in slaves.values():
            s.exitInitializationMode()
        heave = []
        for k in range(len(grid) - 1):
            heave.append(slaves["platform"].getReal([vr("platform", "pose[3]")])[0])
            exchange()
            for s in slaves.values():
                s.doStep(grid[k], grid[k + 1] - grid[k])
        heave.append(slaves["platform"].getReal([vr("platform", "pose[3]")])[0])
        return np.array(heave)
    finally:
        for s in slaves.values():
            s.terminate()
            s.freeInstance()


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_jacobi_order_is_the_plain_jacobi_loop(ctrl, ssps, masters):
    """On the same time grid, the master's Jacobi order is bit for bit the textbook loop;
    on a grid one ulp off (k·h in double), the well-conditioned loops still agree."""
    system = ssp.load_system(ssps[ctrl])
    n = 500  # 0.5 s
    ref = masters[(ctrl, "jacobi")][: n + 1]
    same_grid = plain_loop(system, [k * 1_000_000 / 1e9 for k in range(n + 1)])
    np.testing.assert_array_equal(same_grid, ref)
    other_grid = plain_loop(system, [k * 1e-3 for k in range(n + 1)])
    m = horizon(ctrl, "jacobi")
    assert np.abs(other_grid[:m] - ref[:m]).max() <= ULP_GRID_AGREEMENT


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_gauss_seidel_order_is_the_plain_gauss_seidel_loop(ctrl, ssps, masters):
    """The master's Gauss–Seidel stepping (its bus, its call plan, ctypes on the FMUs' own
    functions) is bit for bit the textbook loop written with fmpy's API on the same time
    grid: two code paths that must agree, for every controller."""
    system = ssp.load_system(ssps[ctrl])
    n = 500  # 0.5 s
    ref = masters[(ctrl, "gauss-seidel")][: n + 1]
    np.testing.assert_array_equal(plain_loop(system, [k * 1_000_000 / 1e9 for k in range(n + 1)], "gauss-seidel"), ref)
