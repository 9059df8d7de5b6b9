"""The plant's continuous-time states set through fmi2SetReal / fmi3SetFloat64, through the C
functions of both FMI versions (fmpy): in Model Exchange's Continuous-Time Mode (FMI 3.0.2,
section 3.2.1; FMI 2.0's mathematical description, section 3.1) and Event Mode (FMI 3.0.2,
section 2.3.5, states with reinit = false), the same as SetContinuousStates, bit for bit,
derivatives read after; every other local is still refused, with a logged message."""

from __future__ import annotations

from ctypes import c_double

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from fmpy.fmi3 import FMU3Model, fmi3LogMessageCallback
from fmpy.fmi1 import FMICallException

import fmu_harness as h

PLANTS = {2: h.FMU_DIR / "StewartPlatform.fmu", 3: h.REPO / "target" / "fmu3" / "StewartPlatform.fmu"}
# A displaced state: a pressure, the heave velocity, a spool opening, a rate of roll.
DISPLACED = {"state.leg[3].pA": 1.5e6, "state.velocity[3]": 0.02, "state.leg[5].x_v": 1e-4, "state.omega[1]": -0.05}


class Plant:
    """One ME instance of the plant through one FMI version, its messages kept."""

    def __init__(self, version: int, tmp_path):
        path = PLANTS[version]
        if not path.is_file():
            pytest.fail(f"{path} is missing: {h.RUN_SETUP}", pytrace=False)
        self.version = version
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.nx = len(self.md.derivatives)
        folder = extract(str(path), unzipdir=str(tmp_path / f"fmi{version}_{id(self)}"))
        self.log: list[str] = []
        if version == 2:
            callbacks, _, self._records = h.make_callbacks()
            self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=folder,
                                 modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName="states")
            self.fmu.instantiate(callbacks=callbacks, loggingOn=True)
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self._records = []

            def log(env, status, category, message):
                self._records.append(message.decode())

            self._log_callback = fmi3LogMessageCallback(log)
            self.fmu = FMU3Model(guid=self.md.guid, unzipDirectory=folder,
                                 modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName="states")
            self.fmu.instantiate(loggingOn=True, logMessage=lambda *a: log(*a))
            self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def messages(self) -> list[str]:
        return [r.message if hasattr(r, "message") else r for r in self._records]

    def to_continuous_time(self):
        if self.version == 2:
            self.fmu.newDiscreteStates()
        else:
            self.fmu.updateDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        return self

    def set_real(self, names, values):
        vrs = [self.vr[n] for n in names]
        if self.version == 2:
            self.fmu.setReal(vrs, list(values))
        else:
            self.fmu.setFloat64(vrs, list(values))

    def states(self) -> np.ndarray:
        x = (c_double * self.nx)()
        self.fmu.getContinuousStates(x, self.nx)
        return np.array(x)

    def set_states(self, x):
        self.fmu.setContinuousStates((c_double * self.nx)(*x), self.nx)

    def derivatives(self) -> np.ndarray:
        dx = (c_double * self.nx)()
        if self.version == 2:
            self.fmu.getDerivatives(dx, self.nx)
        else:
            self.fmu.getContinuousStateDerivatives(dx, self.nx)
        return np.array(dx)

    def state_names(self) -> list[str]:
        return [d.variable.derivative.name for d in self.md.derivatives]

    def free(self):
        self.fmu.freeInstance()


def displaced(plant: Plant) -> np.ndarray:
    x = plant.states()
    names = plant.state_names()
    for name, change in DISPLACED.items():
        x[names.index(name)] += change
    return x


def bits(a: np.ndarray) -> bytes:
    return np.asarray(a, dtype=np.float64).tobytes()


@pytest.mark.parametrize("version", [2, 3], ids=["fmi2", "fmi3"])
def test_a_state_set_by_value_reference_is_a_state_set_continuously(version, tmp_path):
    by_name, by_vector = Plant(version, tmp_path).to_continuous_time(), Plant(version, tmp_path).to_continuous_time()
    rest = by_name.derivatives()  # cached: the set must invalidate it
    x = displaced(by_vector)
    names = by_name.state_names()
    by_name.set_real(list(DISPLACED), [x[names.index(n)] for n in DISPLACED])
    by_vector.set_states(x)
    assert bits(by_name.states()) == bits(x)
    moved = by_name.derivatives()
    assert bits(moved) == bits(by_vector.derivatives()), np.max(np.abs(moved - by_vector.derivatives()))
    assert bits(moved) != bits(rest), "the rest point's cached derivatives were read back"
    assert moved[names.index("state.position[3]")] == x[names.index("state.velocity[3]")]
    by_name.free()
    by_vector.free()


@pytest.mark.parametrize("version", [2, 3], ids=["fmi2", "fmi3"])
def test_a_state_set_in_event_mode_holds_into_continuous_time_mode(version, tmp_path):
    in_event = Plant(version, tmp_path)  # Event Mode after initialization
    x = displaced(in_event)
    names = in_event.state_names()
    in_event.set_real(list(DISPLACED), [x[names.index(n)] for n in DISPLACED])
    in_event.to_continuous_time()
    reference = Plant(version, tmp_path).to_continuous_time()
    reference.set_states(x)
    assert bits(in_event.states()) == bits(x)
    assert bits(in_event.derivatives()) == bits(reference.derivatives())
    in_event.free()
    reference.free()


@pytest.mark.parametrize("version", [2, 3], ids=["fmi2", "fmi3"])
def test_other_locals_are_refused_with_a_message(version, tmp_path):
    """FMI 2.0 goes on after a refused call (and stored nothing); FMI 3.0 ends the
    simulation with an fmi3Error (section 2.2.3), so each refusal is a fresh instance's."""
    setter = "fmi2SetReal" if version == 2 else "fmi3SetFloat64"
    plant = Plant(version, tmp_path).to_continuous_time()
    before = plant.derivatives()
    for name in ("der(state.position[3])", "der(state.leg[1].pA)"):
        if version == 3:
            plant.free()
            plant = Plant(version, tmp_path).to_continuous_time()
        with pytest.raises(FMICallException):
            plant.set_real([name], [1.0])
        message = plant.messages()[-1]
        assert setter in message and name in message and "cannot be set" in message, message
    if version == 2:
        # A call mixing a state with a refused local stores neither.
        with pytest.raises(FMICallException):
            plant.set_real(["state.velocity[3]", "der(state.velocity[3])"], [0.5, 0.0])
        assert bits(plant.derivatives()) == bits(before)
    plant.free()
