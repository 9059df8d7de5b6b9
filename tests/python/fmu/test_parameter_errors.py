"""A parameter combination a model refuses is refused in one place and one form in all
five FMUs: `fmi2ExitInitializationMode` returns fmi2Error with

    fmi2ExitInitializationMode: <FMU>: invalid parameters: <name> = <value> is invalid: <why>; ...

whether or not the master read an output in Initialization Mode before (such a read
answers fmi2Warning, saying the exit will refuse them). Nothing changes: the master
may correct the parameter and call fmi2ExitInitializationMode again. (A single value
outside its declared range is refused earlier, by fmi2SetReal, in every FMU.)
A tunable parameter refused while stepping gets the same form from fmi2SetReal."""

import re

import pytest

import fmu_harness as h
from fmu_harness import ERROR, OK, WARNING

# Per FMU: a combination each value of which is inside its declared range, but which
# the model refuses, with the parameter its message must name.
BAD = {
    "StewartPlatform": [({"A2": 1.0}, "A2"), ({"l0": 1e-3}, "stroke")],
    "AFLC": [({"A2": 1.0}, "A2"), ({"l0": 1e-3}, "stroke"), ({"k_q": 0.0}, "k_q")],
    "PDFC": [({"A2": 1.0}, "A2"), ({"l0": 1e-3}, "stroke"), ({"k_q": 0.0}, "k_q")],
    "TFL": [({"A2": 1.0}, "A2"), ({"l0": 1e-3}, "stroke"), ({"k_q": 0.0}, "k_q")],
    "Trajectory": [({"amplitude[3]": 150.0}, "amplitude[3] + |offset[3]|")],
}


def _form(model: str, name: str) -> re.Pattern:
    return re.compile(
        rf"^fmi2ExitInitializationMode: {model}: invalid parameters: {re.escape(name)} = \S+ is invalid: .+; "
        r"nothing changed: correct them and call fmi2ExitInitializationMode again$"
    )


@pytest.mark.parametrize("read_first", [False, True], ids=["exit at once", "read an output first"])
def test_a_refused_combination_is_refused_at_exit_initialization_in_one_form(fmu, slaves, read_first):
    for params, name in BAD[fmu.model_identifier]:
        s = slaves(fmu)
        assert s.setup(0.0) == OK
        assert s.set_real(fmu.vrs(params), list(params.values())) == OK, "each value is inside its range"
        assert s.enter_init() == OK
        if read_first:
            mark = s.mark()
            status, _ = s.get_real([fmu.real_outputs[0].valueReference])
            assert status == WARNING, (params, s.since(mark))
            assert any("fmi2ExitInitializationMode will refuse them" in r.message for r in s.since(mark))
        mark = s.mark()
        assert s.exit_init() == ERROR, (params, s.since(mark))
        errors = [r.message for r in s.since(mark) if r.status == ERROR]
        assert len(errors) == 1 and _form(fmu.model_identifier, name).match(errors[0]), errors
        # Nothing changed: with the defaults back, the same instance initializes and steps.
        defaults = [fmu.start(fmu.variables[n]) for n in params]
        assert s.set_real(fmu.vrs(params), defaults) == OK
        assert s.exit_init() <= WARNING, s.log[-2:]
        s.time = 0.0
        s.step(fmu.step)
        s.free()


def test_a_refused_tunable_parameter_gets_the_same_form_from_set_real(all_fmus, slaves):
    for fmu in (f for f in all_fmus if f.model_identifier in ("AFLC", "PDFC", "TFL")):
        s = slaves(fmu)
        s.initialize()
        s.step(fmu.step)
        mark = s.mark()
        assert s.set_real(fmu.vrs(["k_q"]), [0.0]) == ERROR
        errors = [r.message for r in s.since(mark) if r.status == ERROR]
        assert errors == [f"fmi2SetReal: {fmu.model_identifier}: invalid parameters: k_q = 0 is invalid: it must be > 0; nothing was set"], errors
        s.step(fmu.step)
