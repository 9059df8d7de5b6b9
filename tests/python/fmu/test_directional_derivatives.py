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

pytestmark = pytest.mark.needs_fmus("Trajectory", "PDFC")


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


@pytest.mark.parametrize("version", [2, 3])
def test_the_declared_flag_is_what_the_binary_does(version):
    # None of the shipped FMUs declares them yet (the engine and both boundaries do, tested
    # in tests/directional_derivatives.rs): each one's refusal matches its description.
    for name, declared in [("Trajectory", False), ("PDFC", False)]:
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
                # Trajectory has no inputs: the Jacobian is empty, every sensitivity zero.
                assert inputs == []
                sensitivity = fmu.getDirectionalDerivative(outputs[:3], [], [])
                assert list(sensitivity) == [0.0, 0.0, 0.0]
                if version == 3:
                    # One sensitivity per known (fmpy's default, one per unknown, is not the
                    # standard's), so the size is given.
                    assert list(fmu.getAdjointDerivative(outputs[:3], [], [1.0, 2.0, 3.0], nSensitivity=0)) == []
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
