"""The closed loop Trajectory → controller → StewartPlatform under two real masters.

Skipped, with the missing file named, only while StewartPlatform.fmu or a controller's
FMU is absent from target/fmu/ (they are merged from other branches).

Tolerance of the libcosimpy comparison: libcosim steps Jacobi (every FMU steps from the
values exchanged at the previous communication point), our fmpy master Gauss–Seidel
(the controller sees the t_k measurement and reference before it commands u(t_k)). So
libcosim's loop carries one extra communication step (1 ms) of delay. The fmpy master in
Jacobi order must give libcosim's leg lengths to rounding (same calls, same order of
arithmetic in the FMUs); in Gauss–Seidel order they differ by about what 1 ms of shift
makes on a 3 Hz, ~9 mm leg motion: |Δl| ≲ 2π·3 Hz · 8.9 mm · 1 ms ≈ 0.17 mm, bounded
here by 0.5 mm, and far less than the motion itself.
"""

import math
import pathlib
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from stewart_cosim import experiments as X  # noqa: E402
from stewart_cosim import ssp  # noqa: E402
from stewart_cosim.master import Master  # noqa: E402

FMU_DIR = REPO / "target" / "fmu"
NEEDED = ["Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"]
_missing = [n for n in NEEDED if not (FMU_DIR / f"{n}.fmu").is_file()]
pytestmark = pytest.mark.skipif(
    bool(_missing), reason=f"waiting for {', '.join(m + '.fmu' for m in _missing)} (not in target/fmu yet)"
)

DURATION = 2.0  # 0.5 s fade-in, 0.5 s settling, 1 s window = 3 periods of 3 Hz


@pytest.fixture(scope="module")
def ssp_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    for c in ssp.CONTROLLERS:
        ssp.build_ssp(c, out_dir=d)
    return d


def heave(system, order="gauss-seidel", replace_note=""):
    run = X.single("AFLC", "heave", duration=DURATION)
    res = Master(system, 1e-3, order=order, record=X.RECORD,
                 parameters={"trajectory": run.trajectory_parameters()}).run(run.duration)
    (row,) = X.analyse(run, res, 10.0)
    return res, row


def test_aflc_lags_less_than_pdfc_in_heave_at_3_hz(ssp_dir):
    rows = {}
    for c in ("AFLC", "PDFC"):
        _, rows[c] = heave(ssp.load_system(ssp_dir / f"stewart_{c}.ssp"))
    print({c: (round(r["lag_deg"], 2), round(r["gain_db"], 3)) for c, r in rows.items()})
    for r in rows.values():
        assert math.isfinite(r["lag_deg"]) and math.isfinite(r["gain_db"])
    assert rows["AFLC"]["lag_deg"] < rows["PDFC"]["lag_deg"]


def test_the_same_wiring_drives_each_controller(ssp_dir):
    """One SSP, one wiring: only the controller component's source is swapped."""
    base = ssp_dir / "stewart_AFLC.ssp"
    for c in ssp.CONTROLLERS:
        system = ssp.load_system(base, replace={"controller": str(FMU_DIR / f"{c}.fmu")})
        assert system.components["controller"].model.coSimulation.modelIdentifier == c
        res, row = heave(system)
        assert np.all(np.isfinite(res.data)), c
        assert -3.0 < row["gain_db"] < 3.0, (c, row)
        assert -10.0 < row["lag_deg"] < 90.0, (c, row)
        lengths = res.block("platform", "length")
        assert np.ptp(lengths[-1000:], axis=0).min() > 5e-3, c  # every leg moves (~2·8.9 mm)


def _libcosim_lengths(path, n_steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(path), step_size=1_000_000)  # 1 ms in ns
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    plant = ex.slave_index_from_instance_name("platform")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(plant)}
    vrs = [refs[f"length[{i}]"] for i in range(1, 7)]
    out = np.empty((n_steps, 6))
    for k in range(n_steps):
        assert ex.step(), "libcosim step failed"
        out[k] = obs.last_real_values(plant, vrs)
    return out


def test_libcosimpy_runs_the_same_ssp_and_agrees_with_fmpy(tmp_path):
    run = X.single("AFLC", "heave", duration=DURATION)
    path = ssp.build_ssp("AFLC", out_dir=tmp_path, trajectory=run.trajectory_parameters())
    n = run.steps
    lc = _libcosim_lengths(path, n)  # row k-1: lengths at t_k
    system = ssp.load_system(path)  # the SSP's bindings already hold the heave test
    gs = Master(system, order="gauss-seidel").run(DURATION).block("platform", "length")[1:]
    jac = Master(system, order="jacobi").run(DURATION).block("platform", "length")[1:]
    assert np.ptp(lc[-1000:, 0]) > 5e-3  # libcosim really moved the platform
    d_jac = np.max(np.abs(jac - lc))
    d_gs = np.max(np.abs(gs - lc))
    print(f"max |fmpy Jacobi - libcosim| = {d_jac:.3g} m, max |fmpy Gauss-Seidel - libcosim| = {d_gs:.3g} m")
    assert d_jac < 1e-9
    assert d_gs < 0.5e-3
