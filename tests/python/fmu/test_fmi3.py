"""The FMI 3.0 Co-Simulation FMUs (target/fmu3/*.fmu) through fmpy.

- ``fmpy validate`` finds nothing in any of the five;
- the description is the FMI 2.0 one's table: the same value references, arrays with a
  ``<Dimension>`` where a group x[1..n] shares one unit and range, scalars where it does
  not (the pose: m and rad);
- the closed loop Trajectory -> controller -> StewartPlatform (roll, 5 deg at 1.5 Hz,
  1 s, Gauss-Seidel at 1 ms) through the FMI 3.0 FMUs equals the same loop through the
  FMI 2.0 FMUs to relative 1e-12, for each controller: every FMU takes part;
- FMU states: serialized and deserialized, the second half repeats bit for bit; a
  corrupted state and a wrong instantiation token are refused with a message.
"""

from __future__ import annotations

import numpy as np
import pytest

import fmu_harness as h

FMU3_DIR = h.REPO / "target" / "fmu3"
NAMES = ["Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"]
CONTROLLERS = ["AFLC", "PDFC", "TFL"]
DT = 1e-3
STEPS = 1000
SIGNALS = {  # controller input <- source output, by FMI 2.0 name
    **{f"{b}[{k}]": ("trajectory", f"{b}[{k}]") for b in ("pose_ref", "pose_ref_dot", "pose_ref_ddot") for k in range(1, 7)},
    **{f"{b}[{k}]": ("plant", f"{b}[{k}]") for b in ("length", "pA", "pB") for k in range(1, 7)},
}
RECORDED = [f"{b}[{k}]" for b in ("length", "pA", "pB", "pose") for k in range(1, 7)]


def need3(*names):
    missing = [n for n in names if not (FMU3_DIR / f"{n}.fmu").is_file()]
    if missing:
        pytest.fail(f"{', '.join(missing)} missing from {FMU3_DIR}: {h.RUN_SETUP}")


class Side:
    """One FMU instance of either version, addressed by FMI 2.0 names (`u[3]`)."""

    def __init__(self, name: str, version: int, reals: dict[str, float] | None = None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        from fmpy.fmi3 import FMU3Slave

        path = (FMU3_DIR if version == 3 else h.FMU_DIR) / f"{name}.fmu"
        self.md = read_model_description(str(path))
        self.version = version
        self.ready = False  # FMI 3.0 allows no get before Initialization Mode
        self.starts = {v.valueReference: [float(x) for x in str(v.start).split()] for v in self.md.modelVariables
                       if v.start is not None and v.type == "Float64"}
        # name -> (value reference, element index, element count)
        self.where = {}
        for v in self.md.modelVariables:
            n = int(v.dimensions[0].start) if version == 3 and v.dimensions else 0
            if n:
                for k in range(n):
                    self.where[f"{v.name}[{k + 1}]"] = (v.valueReference, k, n)
            else:
                self.where[v.name] = (v.valueReference, 0, 1)
        cls = FMU3Slave if version == 3 else FMU2Slave
        token = self.md.instantiationToken if version == 3 else self.md.guid
        self.fmu = cls(guid=token, unzipDirectory=extract(str(path)), modelIdentifier=name, instanceName=name)
        self.fmu.instantiate()
        if version == 2:
            self.fmu.setupExperiment(startTime=0.0)
        if reals:
            self.set(list(reals), list(reals.values()))
        if version == 3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.ready = True

    def _refs(self, names):
        """The value references to pass (each array once) and where each name's value is."""
        refs, count, at = [], 0, {}
        for name in names:
            vr, k, n = self.where[name]
            if vr not in at:
                at[vr] = count
                refs.append(vr)
                count += n
        return refs, count, [at[self.where[name][0]] + self.where[name][1] for name in names]

    def get(self, names) -> list[float]:
        if self.version == 2:
            return self.fmu.getReal([self.where[n][0] for n in names])
        refs, count, index = self._refs(names)
        values = self.fmu.getFloat64(refs, nValues=count)
        return [values[i] for i in index]

    def set(self, names, values):
        if self.version == 2:
            return self.fmu.setReal([self.where[n][0] for n in names], list(values))
        refs, count, index = self._refs(names)
        # Whole arrays: read them (before initialization: their start values), replace
        # the elements named, write them back.
        if self.ready:
            full = list(self.fmu.getFloat64(refs, nValues=count))
        else:
            full = [x for vr in refs for x in self.starts[vr]]
        for i, x in zip(index, values):
            full[i] = x
        self.fmu.setFloat64(refs, full)

    def step(self, t: float):
        self.fmu.doStep(t, DT)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def closed_loop(controller: str, version: int) -> np.ndarray:
    trajectory = Side("Trajectory", version, {"amplitude[4]": np.radians(5.0), "frequency[4]": 1.5})
    ctrl = Side(controller, version)
    plant = Side("StewartPlatform", version)
    sources = {"trajectory": trajectory, "plant": plant}
    inputs = list(SIGNALS)
    commands = [f"u[{k}]" for k in range(1, 7)]
    rows = []
    for k in range(STEPS):
        values = []
        for side_name in ("trajectory", "plant"):
            names = [SIGNALS[n][1] for n in inputs if SIGNALS[n][0] == side_name]
            values += sources[side_name].get(names)
        ctrl.set(inputs, values)
        u = ctrl.get(commands)
        plant.set(commands, u)
        rows.append(plant.get(RECORDED) + list(u))
        for side in (trajectory, ctrl, plant):
            side.step(k * DT)
    for side in (trajectory, ctrl, plant):
        side.free()
    return np.array(rows)


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validates_each_fmi3_fmu(name):
    need3(name)
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(FMU3_DIR / f"{name}.fmu")) == []


@pytest.mark.parametrize("name", NAMES)
def test_the_fmi3_description_is_the_fmi2_table(name):
    need3(name)
    h.require_fmus(name)
    from fmpy import read_model_description

    md3 = read_model_description(str(FMU3_DIR / f"{name}.fmu"))
    md2 = read_model_description(str(h.FMU_DIR / f"{name}.fmu"))
    assert md3.fmiVersion == "3.0" and md3.coSimulation.modelIdentifier == name
    assert md3.instantiationToken != md2.guid
    vr2 = {v.name: v for v in md2.modelVariables}
    time = [v for v in md3.modelVariables if v.causality == "independent"]
    assert [v.name for v in time] == ["time"] and time[0].valueReference not in {v.valueReference for v in md2.modelVariables}
    arrays = 0
    for v in md3.modelVariables:
        if v.causality == "independent":
            continue
        if v.dimensions:
            n = int(v.dimensions[0].start)
            elements = [vr2[f"{v.name}[{k}]"] for k in range(1, n + 1)]
            # One value reference, the first element's; one unit and range for all.
            assert v.valueReference == elements[0].valueReference
            assert {e.unit for e in elements} == {v.unit}
            assert {(e.min, e.max) for e in elements} == {(v.min, v.max)}
            arrays += 1
        else:
            assert vr2[v.name].valueReference == v.valueReference and vr2[v.name].unit == v.unit
    names = {v.name for v in md3.modelVariables}
    if name == "StewartPlatform":
        assert {"u", "length", "pA", "pB", "force", "spool"} <= names
        assert "pose[4]" in names and "pose" not in names, "m and rad cannot share one array's unit"
        # Continuous states stay scalars: each derivative names its state's value reference.
        assert {"state.position[1]", "der(state.position[1])", "state.leg[6].pB"} <= names
        states = {v.valueReference for v in md3.modelVariables if v.name.startswith("state.")}
        derivatives = [v for v in md3.modelVariables if v.name.startswith("der(")]
        assert len(derivatives) == 37 and all(d.derivative.valueReference in states for d in derivatives)
    assert arrays > 0


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_the_fmi3_closed_loop_equals_the_fmi2_one(controller):
    need3("Trajectory", "StewartPlatform", controller)
    h.require_fmus("Trajectory", "StewartPlatform", controller)
    three = closed_loop(controller, 3)
    two = closed_loop(controller, 2)
    # The loop rolled the platform: a comparison of two plants at rest would prove nothing.
    roll = three[:, RECORDED.index("pose[4]")]
    assert np.ptp(roll) > np.radians(2.0)
    scale = np.maximum(np.abs(two), 1e-300)
    worst = float(np.max(np.abs(three - two) / scale))
    print(f"\n{controller}: FMI 3.0 vs 2.0 closed loop, 1 s: worst relative difference {worst:.1e}, roll range {np.degrees(np.ptp(roll)):.2f} deg")
    assert worst <= 1e-12


def test_fmi3_fmu_states_repeat_bit_for_bit_and_a_corrupted_one_is_refused():
    need3("StewartPlatform")
    plant = Side("StewartPlatform", 3)
    commands = [f"u[{k}]" for k in range(1, 7)]
    plant.set(commands, [1.0, -1.0, 0.5, 0, 0, 0.2])
    for k in range(100):
        plant.step(k * DT)
    state = plant.fmu.getFMUState()
    data = plant.fmu.serializeFMUState(state)
    plant.fmu.freeFMUState(state)
    first = []
    for k in range(100, 200):
        plant.step(k * DT)
        first.append(plant.get(RECORDED))
    restored = plant.fmu.deserializeFMUState(data)
    plant.fmu.setFMUState(restored)
    again = []
    for k in range(100, 200):
        plant.step(k * DT)
        again.append(plant.get(RECORDED))
    assert first == again
    corrupted = bytearray(data)
    corrupted[len(corrupted) // 2] ^= 0xFF
    with pytest.raises(Exception):
        plant.fmu.deserializeFMUState(bytes(corrupted))
    # After the fmi3Error only a restore, a reset or freeing goes on (FMI 3.0, 2.2.3).
    with pytest.raises(Exception):
        plant.step(200 * DT)
    plant.fmu.setFMUState(restored)
    plant.step(100 * DT)
    plant.free()


def test_a_wrong_instantiation_token_is_refused_with_a_message():
    need3("AFLC")
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

    messages = []
    callback = fmi3LogMessageCallback(lambda env, status, category, message: messages.append((status, message.decode())))
    wrong = b"{00000000-0000-0000-0000-000000000000}"
    fmu = FMU3Slave(guid=wrong.decode(), unzipDirectory=extract(str(FMU3_DIR / "AFLC.fmu")), modelIdentifier="AFLC",
                    instanceName="wrong")
    instance = fmu.fmi3InstantiateCoSimulation(b"wrong", wrong, b"", False, False, False, False, None, 0, None, callback,
                                               fmi3IntermediateUpdateCallback())
    assert not instance
    assert any(status == h.ERROR and "instantiationToken" in m for status, m in messages), messages


def test_fmi3_model_exchange_of_the_plant_equals_its_fmi2_model_exchange_and_co_simulation():
    """FMI 3.0 Model Exchange: fmpy's CVode on the plant's 37 states, as for FMI 2.0
    (tests/python/fmu/test_model_exchange.py): equal to the FMI 2.0 ME run to 1e-12, and
    within 1 um / 0.1 % of the FMU's own integrator (FMI 3.0 CS)."""
    need3("StewartPlatform")
    h.require_fmus("StewartPlatform")
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(str(FMU3_DIR / "StewartPlatform.fmu"))
    assert md.modelExchange is not None and md.modelExchange.modelIdentifier == "StewartPlatform"
    assert md.numberOfContinuousStates == 37 and md.numberOfEventIndicators == 0
    commands = [1.0, -0.5, 0.3, 0.8, -1.0, 0.2]
    common = dict(stop_time=1.0, output_interval=DT)
    # fmpy's CVode integrates past the last output point and interpolates back; with a
    # stop time defined the FMU refuses a time past it (FMI 3.0, fmi3SetTime), so the
    # ME runs define none.
    me3 = simulate_fmu(str(FMU3_DIR / "StewartPlatform.fmu"), fmi_type="ModelExchange", solver="CVode", set_stop_time=False,
                       relative_tolerance=1e-9, start_values={"u": np.array(commands)}, output=["length", "pA", "pB"], **common)
    cs3 = simulate_fmu(str(FMU3_DIR / "StewartPlatform.fmu"), step_size=DT, start_values={"u": np.array(commands)},
                       output=["length", "pA", "pB"], **common)
    names2 = [f"{b}[{k}]" for b in ("length", "pA", "pB") for k in range(1, 7)]
    me2 = simulate_fmu(str(h.FMU_DIR / "StewartPlatform.fmu"), fmi_type="ModelExchange", solver="CVode", set_stop_time=False,
                       relative_tolerance=1e-9, start_values={f"u[{k}]": x for k, x in enumerate(commands, 1)},
                       output=names2, **common)
    three = np.hstack([me3[b] for b in ("length", "pA", "pB")])
    two = np.column_stack([me2[n] for n in names2])
    assert np.ptp(three[:, 0]) > 1e-2, "the valves moved the legs"
    assert np.max(np.abs(three - two) / np.abs(two)) <= 1e-12
    dl = np.max(np.abs(me3["length"] - cs3["length"]))
    dp = np.max(np.abs(np.hstack([me3["pA"] - cs3["pA"], me3["pB"] - cs3["pB"]])) / np.abs(np.hstack([cs3["pA"], cs3["pB"]])))
    print(f"\nFMI 3.0 ME vs CS, constant valves, 1 s: max |dl| = {dl:.2e} m, max |dp|/p = {dp:.2e}")
    assert dl <= 1e-6 and dp <= 1e-3


def test_fmi3_model_exchange_is_refused_by_a_controller_with_a_message():
    need3("AFLC")
    from fmpy import extract
    from fmpy.fmi3 import FMU3Model, fmi3LogMessageCallback

    messages = []
    callback = fmi3LogMessageCallback(lambda env, status, category, message: messages.append((status, message.decode())))
    from fmpy import read_model_description

    md = read_model_description(str(FMU3_DIR / "AFLC.fmu"))
    assert md.modelExchange is None
    fmu = FMU3Model(guid=md.instantiationToken, unzipDirectory=extract(str(FMU3_DIR / "AFLC.fmu")), modelIdentifier="AFLC",
                    instanceName="me")
    instance = fmu.fmi3InstantiateModelExchange(b"me", md.instantiationToken.encode(), b"", False, False, None, callback)
    assert not instance
    assert any(status == h.ERROR and "Co-Simulation only" in m for status, m in messages), messages
