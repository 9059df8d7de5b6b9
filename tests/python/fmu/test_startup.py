"""Start-up without loop values: each controller gives the same closed-loop trajectory
whether the master propagates the loop on the controller's inputs during
Initialization Mode, leaves their start values, or sets them to zero.

The controllers take their memory (previous lengths, pressures, filter states,
command) at rest from the inputs of the first sample after initialization, not from
what they saw in Initialization Mode (see `Controller` in src/models/controller.rs).
Before, AFLC and PDFC started with a master-dependent transient of 0.2-1 mm of heave.

Until that first sample the command is u = 0, so a Jacobi master, which reads u at
t_0 before it sets the controller's inputs, does not feed the plant a command computed
from its zeros either (before: a full-open valve for the first step).

Both orders are tested at 1 ms on the paper's heave test for 1 s, the transient's span:
Gauss-Seidel as the project's master (read plant -> set controller inputs -> read u ->
set plant -> step all) and plain Jacobi (all outputs at t_k, then all inputs, then all
steps). `python tests/python/fmu/test_startup.py [FMU dir]` prints the figures (before the
change, from the FMUs of the parent commit: AFLC 173 µm Gauss-Seidel / 969 µm Jacobi with
zeros, PDFC 0 / 1165 µm, TFL refused the zeros with fmi2Error).
"""

from __future__ import annotations

import pathlib
import sys
import tempfile

import numpy as np
import pytest

import fmu_harness as h  # noqa: E402
from fmu_harness import OK  # noqa: E402

CONTROLLERS = ("AFLC", "PDFC", "TFL")
VARIANTS = ("propagate", "start values", "zeros")
TOLERANCE = 10e-6  # m, the requirement
STEP = 1e-3
STEPS = 1000
AXES = range(1, 7)
REFERENCE = [f"{n}[{k}]" for n in ("pose_ref", "pose_ref_dot", "pose_ref_ddot") for k in AXES]
MEASURED = [f"{n}[{k}]" for n in ("length", "pA", "pB") for k in AXES]
U = [f"u[{k}]" for k in AXES]


def closed_loop(infos: dict, controller: str, variant: str, order: str = "gauss-seidel") -> np.ndarray:
    """Heave (pose[3]) after each step of the heave test, for one way of initializing."""
    traj, ctrl, plant = (h.Slave(infos[n]) for n in ("Trajectory", controller, "StewartPlatform"))
    try:
        for s in (traj, ctrl, plant):
            assert s.setup(0.0) == OK
        assert traj.set_real(traj.info.vrs(["amplitude[3]"]), [0.010]) == OK  # the paper's heave test
        for s in (traj, ctrl, plant):
            assert s.enter_init() == OK
        controller_inputs = ctrl.info.vrs(REFERENCE + MEASURED)
        if variant == "propagate":
            values = np.concatenate([traj.reals(REFERENCE), plant.reals(MEASURED)])
            assert ctrl.set_real(controller_inputs, values) == OK
            assert plant.set_real(plant.info.vrs(U), ctrl.reals(U)) == OK
        elif variant == "zeros":
            assert ctrl.set_real(controller_inputs, [0.0] * len(controller_inputs)) == OK
            status, u = ctrl.get_real(ctrl.info.vrs(U))  # a master may read, or not
            assert status == OK, ctrl.log[-2:]  # zeros are no fault: masters that stop at a warning must start
        for s in (traj, ctrl, plant):
            assert s.exit_init() == OK, s.log[-2:]
            s.time = 0.0
        heave = []
        for _ in range(STEPS):
            if order == "gauss-seidel":
                values = np.concatenate([traj.reals(REFERENCE), plant.reals(MEASURED)])
                assert ctrl.set_real(controller_inputs, values) == OK
                assert plant.set_real(plant.info.vrs(U), ctrl.reals(U)) == OK
            else:  # Jacobi: every output at t_k first, then every input
                values = np.concatenate([traj.reals(REFERENCE), plant.reals(MEASURED)])
                u = ctrl.reals(U)
                assert ctrl.set_real(controller_inputs, values) == OK
                assert plant.set_real(plant.info.vrs(U), u) == OK
            for s in (traj, ctrl, plant):
                s.step(STEP)
            heave.append(plant.reals(["pose[3]"])[0])
        return np.array(heave)
    finally:
        for s in (plant, ctrl, traj):
            s.free()


@pytest.fixture(scope="module")
def infos(workdir):
    paths = {p.stem: p for p in h.fmu_paths()}
    missing = [n for n in ("Trajectory", "StewartPlatform", *CONTROLLERS) if n not in paths]
    if missing:
        pytest.fail(f"{missing} not packaged: {h.RUN_SETUP}", pytrace=False)
    return {n: h.load_info(p, workdir) for n, p in paths.items()}


@pytest.mark.parametrize("order", ["gauss-seidel", "jacobi"])
@pytest.mark.parametrize("controller", CONTROLLERS)
def test_the_trajectory_does_not_depend_on_what_the_master_set_at_initialization(infos, controller, order):
    runs = {v: closed_loop(infos, controller, v, order) for v in VARIANTS}
    reference = runs["propagate"]
    # The run must track the heave reference (10 mm at 3 Hz), or equality would prove nothing.
    assert np.ptp(reference) > 5e-3, f"{controller}: heave range {np.ptp(reference)} m: not tracking"
    for variant in VARIANTS[1:]:
        deviation = np.max(np.abs(runs[variant] - reference))
        assert deviation <= TOLERANCE, f"{controller}, {order}, {variant}: {deviation * 1e6:.2f} µm from the propagated run"


def main() -> int:
    fmu_dir = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else h.FMU_DIR
    with tempfile.TemporaryDirectory() as tmp:
        infos = {p.stem: h.load_info(p, pathlib.Path(tmp)) for p in sorted(fmu_dir.glob("*.fmu"))}
        for order in ("gauss-seidel", "jacobi"):
            for controller in CONTROLLERS:
                runs = {}
                for v in VARIANTS:
                    try:
                        runs[v] = closed_loop(infos, controller, v, order)
                    except AssertionError as e:
                        runs[v] = f"failed ({(str(e) or type(e).__name__)[:80]})"
                figures = ", ".join(
                    f"{v}: {1e6 * np.max(np.abs(runs[v] - runs['propagate'])):.3g} µm"
                    if isinstance(runs[v], np.ndarray)
                    else f"{v}: {runs[v]}"
                    for v in VARIANTS[1:]
                )
                print(f"startup {order:12s} {controller}: max |heave - propagated| over 1 s: {figures}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
