"""Directional derivatives through fmpy, as an importer calls them.

What each packaged FMU's description declares (`providesDirectionalDerivative`, the
FMI 3.0 pair, `dependenciesKind` beside every `dependencies`) is what its binary does:
one that declares them answers `fmi2GetDirectionalDerivative` and
`fmi3GetDirectionalDerivative`/`fmi3GetAdjointDerivative` through fmpy's
`getDirectionalDerivative`/`getAdjointDerivative`; one that declares none refuses with
an error fmpy raises, and the instance goes on.
"""

from __future__ import annotations

import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.fmi1 import FMICallException

import fmu_harness as h

pytestmark = pytest.mark.needs_fmus("Trajectory", "PDFC", "AFLC", "TFL")

# What each FMU declares: the controllers whose laws are differentiated exactly (AFLC,
# PDFC) do; TFL (its law runs through the 13-body dynamics, not yet differentiated) and
# Trajectory (no inputs, so no Jacobian a master could use) do not.
DECLARED = [("Trajectory", False), ("TFL", False), ("AFLC", True), ("PDFC", True)]


def _open(name: str, version: int):
    folder = h.FMU_DIR if version == 2 else h.FMU_DIR.parent / "fmu3"
    path = folder / f"{name}.fmu"
    md = read_model_description(str(path))
    unzipped = extract(str(path))
    cls = FMU2Slave if version == 2 else FMU3Slave
    fmu = cls(guid=md.guid if version == 2 else md.instantiationToken, unzipDirectory=unzipped,
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="dd")
    fmu.instantiate()
    if version == 2:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    else:
        fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    return md, fmu, unzipped


def _close(fmu, unzipped):
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)


def _vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def _richardson(f, x, h):
    def central(h):
        return (f(x + h) - f(x - h)) / (2 * h)
    return (4 * central(h / 2) - central(h)) / 3


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("name,declared", DECLARED)
def test_the_declared_flag_is_what_the_binary_does(name, declared, version):
    md, fmu, unzipped = _open(name, version)
    try:
        if version == 2:
            assert md.coSimulation.providesDirectionalDerivative is declared, name
        else:
            # fmpy reads FMI 3.0's attribute under FMI 2.0's singular name (and so finds
            # it absent): read the description itself.
            text = (pathlib.Path(unzipped) / "modelDescription.xml").read_text()
            assert f'providesDirectionalDerivatives="{str(declared).lower()}"' in text, name
            assert md.coSimulation.providesAdjointDerivatives is declared, name
        outputs = [u.variable.valueReference for u in md.outputs]
        inputs = [v.valueReference for v in md.modelVariables if v.causality == "input"]
        if declared:
            # u[1] along pose_ref[3] (heave; an FMI 3.0 scalar) against a Richardson
            # difference of what fmpy reads, after a step (the memory of a sample).
            fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
            heave = _vr(md, "pose_ref[3]")
            if version == 2:
                u1 = _vr(md, "u[1]")
                fmu.setReal([heave], [0.001])
                exact = fmu.getDirectionalDerivative([u1], [heave], [1.0])[0]
                read = lambda: fmu.getReal([u1])[0]  # noqa: E731
                set_heave = lambda z: fmu.setReal([heave], [z])  # noqa: E731
            else:
                u = _vr(md, "u")
                fmu.setFloat64([heave], [0.001])
                exact = fmu.getDirectionalDerivative([u], [heave], [1.0], nSensitivity=6)[0]
                # The adjoint of e_1 is row 1 of the same Jacobian.
                row = fmu.getAdjointDerivative([u], [heave], [1.0, 0, 0, 0, 0, 0], nSensitivity=1)
                assert abs(row[0] - exact) <= 1e-12 * abs(exact)
                read = lambda: fmu.getFloat64([u], nValues=6)[0]  # noqa: E731
                set_heave = lambda z: fmu.setFloat64([heave], [z])  # noqa: E731

            def at(z):
                set_heave(z)
                return read()
            fd = _richardson(at, 0.001, 1e-5)
            # K_p1 (or K_p) × A1/k_q × ∂l_1/∂z: about 20 × 13.6 × 0.9 V/m.
            assert 50 < abs(exact) < 1000, exact
            assert abs(exact - fd) <= 1e-6 * abs(exact), (exact, fd)
        else:
            with pytest.raises(FMICallException):
                fmu.getDirectionalDerivative(outputs[:1], inputs[:1], [1.0] * len(inputs[:1]))
            # The instance goes on (FMI 2.0; FMI 3.0's error ends the simulation).
            if version == 2:
                fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    finally:
        if version == 2 or declared:
            _close(fmu, unzipped)
        else:
            fmu.freeInstance()
            shutil.rmtree(unzipped, ignore_errors=True)


def test_the_controllers_dependencies_are_per_leg():
    # u[i] on the whole reference pose and its rate and on leg i's own length and
    # pressures: what the directional derivatives are (tests/controller_derivatives.rs).
    for name in ("AFLC", "PDFC"):
        md = read_model_description(str(h.FMU_DIR / f"{name}.fmu"))
        by_name = {v.name: v for v in md.modelVariables}
        u2 = next(u for u in md.outputs if u.variable.name == "u[2]")
        names = sorted(d.name for d in u2.dependencies)
        expected = sorted([f"pose_ref[{k}]" for k in range(1, 7)] + [f"pose_ref_dot[{k}]" for k in range(1, 7)]
                          + ["length[2]", "pA[2]", "pB[2]"])
        assert names == expected, (name, names)
        assert all(by_name[n].causality == "input" for n in names)


def test_every_dependency_list_has_its_kinds():
    for version, folder in [(2, h.FMU_DIR), (3, h.FMU_DIR.parent / "fmu3")]:
        for path in sorted(folder.glob("*.fmu")):
            md = read_model_description(str(path))
            unknowns = md.outputs + md.derivatives + md.initialUnknowns
            for u in unknowns:
                if u.dependencies is None:
                    continue
                assert u.dependenciesKind is not None, f"{path.name}: {u.variable.name}"
                assert len(u.dependenciesKind) == len(u.dependencies), f"{path.name}: {u.variable.name}"
                assert set(u.dependenciesKind) <= {"dependent"}, f"{path.name}: {u.variable.name}"
