"""Every Real input declares its physical range (min and max), and an input outside
it is refused with fmi2Error and a message in every phase where inputs may be set,
storing nothing of the call (the all-or-nothing rule of fmi2SetReal).

E.g. the plant's valve command `u` is bounded by the largest `u_max` the model
accepts (±100 V): `u = 1e6 V` used to be accepted without a word."""

import numpy as np
import pytest

import fmu_harness as h
from fmu_harness import OK, expect_rejected, survives


def test_every_real_input_declares_min_and_max(fmu):
    if not fmu.real_inputs:
        pytest.skip(f"{fmu.id} has no Real input")
    missing = [v.name for v in fmu.real_inputs if v.min is None or v.max is None]
    assert not missing, f"{fmu.id}: inputs without a declared range: {missing}"
    for v in fmu.real_inputs:
        assert float(v.min) <= fmu.start(v) <= float(v.max), f"{v.name}: start outside its range"


def test_out_of_range_inputs_are_refused_in_every_phase(fmu, slaves):
    inputs = fmu.real_inputs
    if not inputs:
        pytest.skip(f"{fmu.id} has no Real input")
    s = slaves(fmu)
    names = [v.name for v in inputs]
    start = [fmu.start(v) for v in inputs]
    assert s.setup(0.0) == OK
    for phase in h.input_phases(s, fmu.step):
        for v in inputs:
            lo, hi = float(v.min), float(v.max)
            for bad, words in ((np.nextafter(lo, -np.inf), ("min", "below")), (hi + max(abs(hi), 1.0), ("max", "above"))):
                # The bad value last in a batch with every other input: nothing is stored.
                others = [n for n in names if n != v.name]
                values = [x for n, x in zip(names, start) if n != v.name]
                m = s.mark()
                status = s.set_real(fmu.vrs(others + [v.name]), [x + 0.0 for x in values] + [bad])
                expect_rejected(s, status, m, v.name, words)
        if phase != "Instantiated":
            h.assert_bitwise_equal(s.reals(names), start, f"inputs after refused sets in {phase}")
    survives(s)


def test_a_valve_command_of_a_megavolt_is_refused_and_the_limit_accepted(all_fmus, slaves):
    plant = next(f for f in all_fmus if f.model_identifier == "StewartPlatform")
    u1 = plant.variables["u[1]"]
    assert (float(u1.min), float(u1.max)) == (-100.0, 100.0), "u's range is u_max's largest value"
    s = slaves(plant)
    s.initialize()
    m = s.mark()
    record = expect_rejected(s, s.set_real(plant.vrs(["u[1]"]), [1e6]), m, "u[1]", "above", "100")
    assert "V" in record.message, record.message  # the unit is named
    assert s.set_real(plant.vrs(["u[1]"]), [100.0]) == OK  # saturated at u_max inside the model
    s.step(1e-3)
    survives(s)
