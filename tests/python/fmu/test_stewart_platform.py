"""The packaged StewartPlatform FMU through fmpy's simulate_fmu: uncommanded it stays at
home (only the cross-piston leakage moves it, ≈ 0.2 mm/s of heave at the defaults), and
in force mode the static leg forces hold it."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import fmu_harness as h

FMU = h.FMU_DIR / "StewartPlatform.fmu"
L0 = 1.830
OUTPUTS = [f"{n}[{k}]" for n in ("length", "length_dot", "pA", "pB", "force", "spool", "pose", "pose_dot") for k in range(1, 7)]


pytestmark = pytest.mark.needs_fmus("StewartPlatform")  # fails with the setup hint without it


@pytest.fixture(scope="module")
def plant_fmu():
    if not FMU.is_file():
        return None  # the test fails with the setup hint (needs_fmus, conftest.py)
    return str(FMU)


def _finite(result):
    for name in OUTPUTS:
        assert np.isfinite(result[name]).all(), name


def test_uncommanded_plant_stays_at_home(plant_fmu):
    r = simulate_fmu(plant_fmu, stop_time=0.5, step_size=1e-3, output=OUTPUTS)
    _finite(r)
    for k in range(1, 7):
        # Leakage-driven creep only: < 0.1 mm of leg length, nothing else moves.
        assert np.abs(r[f"length[{k}]"] - L0).max() < 1e-4
        assert np.abs(r[f"length_dot[{k}]"]).max() < 1e-3
        assert np.abs(r[f"spool[{k}]"]).max() == 0.0
    for k in (1, 2, 4, 5, 6):
        assert np.abs(r[f"pose[{k}]"]).max() < 1e-8
    assert np.abs(r["pose[3]"]).max() < 1e-4
    # Chamber pressures hold the weight: A1 pA - A2 pB = force ≈ static share per leg.
    force = 0.0031 * r["pA[1]"][0] - 0.0015 * r["pB[1]"][0]
    assert 200.0 < force < 1500.0  # ≈ 430 N: platform + the rods' share, the barrels hang on the base


def test_force_mode_with_static_forces_stays_put(plant_fmu):
    # The static forces: what the hydraulic plant's initial chambers push with.
    r0 = simulate_fmu(plant_fmu, stop_time=1e-3, step_size=1e-3, output=[f"force[{k}]" for k in range(1, 7)])
    forces = {f"force_cmd[{k}]": float(r0[f"force[{k}]"][0]) for k in range(1, 7)}
    r = simulate_fmu(plant_fmu, stop_time=0.5, step_size=1e-3, start_values={"actuation": 1, **forces}, output=OUTPUTS)
    _finite(r)
    for k in range(1, 7):
        assert np.abs(r[f"pose[{k}]"]).max() < 1e-8
        assert np.abs(r[f"length[{k}]"] - L0).max() < 1e-8
