"""fmi2SetReal / fmi2GetReal checks: non-finite and out-of-range values, unknown
value references and wrong types are refused with fmi2Error and a message, and a
refused call stores nothing (not even the good values of the same batch).

The generic tests run on every packaged FMU; the named ones on Trajectory."""

import math

import numpy as np
import pytest

import fmu_harness as h
from fmu_harness import OK, WARNING, expect_rejected, survives

NON_FINITE = [math.nan, math.inf, -math.inf]
NON_FINITE_WORDS = {
    "nan": ("nan", "finite", "not a number"),
    "inf": ("inf", "finite"),
    "-inf": ("inf", "finite"),
}


def _word(x):
    return NON_FINITE_WORDS["nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")]


def _perturbed(fmu, v):
    """A value 1e-6 (relative) away from the start value, inside the declared range."""
    start = fmu.start(v)
    for candidate in (start * (1 + 1e-6), start * (1 - 1e-6), start + 1e-6, start - 1e-6):
        if candidate != start and (v.min is None or candidate >= float(v.min)) and (v.max is None or candidate <= float(v.max)):
            return candidate
    raise AssertionError(f"no valid perturbation of {v.name}")


# --- generic: every Real parameter and input ------------------------------------------


def test_non_finite_parameters_are_refused(fmu, slaves):
    params = fmu.real_parameters
    if not params:
        pytest.skip(f"{fmu.id} has no Real parameter")
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    for phase in ("Instantiated", "InitializationMode"):
        if phase == "InitializationMode":
            assert s.enter_init() == OK
        for v in params:
            for x in NON_FINITE:
                m = s.mark()
                expect_rejected(s, s.set_real([v.valueReference], [x]), m, v.name, _word(x))
    assert s.exit_init() <= WARNING
    names = [v.name for v in params]
    h.assert_bitwise_equal(s.reals(names), [fmu.start(v) for v in params], "parameters after refused non-finite sets")
    for v in [p for p in params if p.variability == "tunable"]:
        for x in NON_FINITE:
            m = s.mark()
            expect_rejected(s, s.set_real([v.valueReference], [x]), m, v.name, _word(x))
    h.assert_bitwise_equal(s.reals(names), [fmu.start(v) for v in params], "parameters after refused sets while stepping")
    s.step(fmu.step)
    survives(s)


def test_non_finite_inputs_are_refused(fmu, slaves):
    inputs = fmu.real_inputs
    if not inputs:
        pytest.skip(f"{fmu.id} has no Real input")
    s = slaves(fmu)
    names = [v.name for v in inputs]
    good = [_perturbed(fmu, v) for v in inputs]
    assert s.setup(0.0) == OK
    assert s.set_real(fmu.vrs(names), good) == OK
    for phase in h.input_phases(s, fmu.step):
        for v in inputs:
            for x in NON_FINITE:
                m = s.mark()
                expect_rejected(s, s.set_real([v.valueReference], [x]), m, v.name, _word(x))
        if phase != "Instantiated":
            h.assert_bitwise_equal(s.reals(names), good, f"inputs after refused sets in {phase}")
    s.step(fmu.step)
    h.assert_bitwise_equal(s.reals(names), good, "inputs after a step")
    survives(s)


def test_out_of_range_parameters_are_refused(fmu, slaves):
    ranged = [v for v in fmu.real_parameters if v.min is not None or v.max is not None]
    if not ranged:
        pytest.skip(f"{fmu.id} declares no min/max on a Real parameter")
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    for v in ranged:
        if v.min is not None:
            lo = float(v.min)
            bad = lo - max(abs(lo), 1.0)
            m = s.mark()
            expect_rejected(s, s.set_real([v.valueReference], [bad]), m, v.name, ("min", "below", "range"))
            bad = np.nextafter(lo, -np.inf)  # one ulp below the minimum
            m = s.mark()
            expect_rejected(s, s.set_real([v.valueReference], [bad]), m, v.name, ("min", "below", "range"))
            assert s.set_real([v.valueReference], [lo]) == OK, f"{v.name} = its minimum {lo} refused: {s.log[-1:]}"
        if v.max is not None:
            hi = float(v.max)
            bad = hi + max(abs(hi), 1.0)
            m = s.mark()
            expect_rejected(s, s.set_real([v.valueReference], [bad]), m, v.name, ("max", "above", "range"))
            assert s.set_real([v.valueReference], [hi]) == OK, f"{v.name} = its maximum {hi} refused: {s.log[-1:]}"
        assert s.set_real([v.valueReference], [fmu.start(v)]) == OK
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    h.assert_bitwise_equal(s.reals([v.name for v in ranged]), [fmu.start(v) for v in ranged], "after range checks")
    survives(s)


@pytest.mark.parametrize("bad_at", ["first", "middle", "last"])
def test_a_batch_with_one_bad_value_stores_none(fmu, slaves, bad_at):
    params = [v for v in fmu.real_parameters if v.variability in ("fixed", "tunable")]
    if len(params) < 2:
        pytest.skip(f"{fmu.id} has fewer than two Real parameters")
    names = [v.name for v in params]
    values = [_perturbed(fmu, v) for v in params]
    k = {"first": 0, "middle": len(params) // 2, "last": len(params) - 1}[bad_at]
    values[k] = math.nan
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    m = s.mark()
    expect_rejected(s, s.set_real(fmu.vrs(names), values), m, params[k].name)
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    h.assert_bitwise_equal(s.reals(names), [fmu.start(v) for v in params], "batch partly stored")
    survives(s)


@pytest.mark.parametrize("vr", [999999, "max+1", 2**32 - 1])
def test_unknown_value_reference(fmu, slaves, vr):
    vr = fmu.max_vr() + 1 if vr == "max+1" else vr
    assert vr not in fmu.by_vr
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    m = s.mark()
    expect_rejected(s, s.set_real([vr], [0.0]), m, "fmi2Set", str(vr))
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    m = s.mark()
    status, _ = s.get_real([vr])
    expect_rejected(s, status, m, "fmi2Get", str(vr))
    m = s.mark()
    expect_rejected(s, s.set_real([vr], [0.0]), m, "fmi2Set", str(vr))
    # A batch with a good and an unknown reference fails as a whole.
    good = fmu.real_outputs[0]
    m = s.mark()
    status, _ = s.get_real([good.valueReference, vr])
    expect_rejected(s, status, m, str(vr))
    s.step(fmu.step)
    survives(s)


def test_unknown_value_reference_in_a_set_batch_stores_nothing(fmu, slaves):
    params = fmu.real_parameters
    if not params:
        pytest.skip(f"{fmu.id} has no Real parameter")
    v = params[0]
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    m = s.mark()
    expect_rejected(s, s.set_real([v.valueReference, 999999], [_perturbed(fmu, v), 0.0]), m, "999999")
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    h.assert_bitwise_equal(s.reals([v.name]), [fmu.start(v)], f"{v.name} after a refused batch")
    survives(s)


def test_value_reference_of_the_wrong_type(fmu, slaves):
    s = slaves(fmu)
    s.initialize()
    real = fmu.real_outputs[0]
    for getter in (s.get_integer, s.get_boolean):
        m = s.mark()
        status, _ = getter([real.valueReference])
        expect_rejected(s, status, m, str(real.valueReference), ("Real", "type", real.name))
    param = (fmu.select("Real", "parameter", "tunable") or fmu.real_inputs or fmu.real_parameters)[0]
    s2 = slaves(fmu)
    assert s2.setup(0.0) == OK
    for setter in (s2.set_integer, s2.set_boolean):
        m = s2.mark()
        expect_rejected(s2, setter([param.valueReference], [1]), m, str(param.valueReference), ("Real", "type", param.name))
    for other_type in ("Integer", "Boolean"):
        for v in fmu.select(other_type):
            m = s.mark()
            status, _ = s.get_real([v.valueReference])
            expect_rejected(s, status, m, str(v.valueReference), (other_type, "type", v.name))
    assert s2.enter_init() == OK and s2.exit_init() <= WARNING
    h.assert_bitwise_equal(s2.reals([param.name]), [fmu.start(param)], "after refused wrong-type sets")
    s.step(fmu.step)
    survives(s2)
    survives(s)


# --- Trajectory: the named parameters --------------------------------------------------


def _traj_init_and_read(trajectory, slaves, names, params=None):
    s = slaves(trajectory)
    s.initialize(params)
    return s, s.reals(names)


@pytest.mark.parametrize("x", NON_FINITE, ids=["nan", "+inf", "-inf"])
def test_trajectory_non_finite_amplitude_keeps_the_old_value(trajectory, slaves, x):
    s = slaves(trajectory)
    vr = trajectory.vr("amplitude[1]")
    assert s.setup(0.0) == OK
    assert s.set_real([vr], [0.025]) == OK
    m = s.mark()
    expect_rejected(s, s.set_real([vr], [x]), m, "amplitude[1]", _word(x))
    assert s.enter_init() == OK
    m = s.mark()
    expect_rejected(s, s.set_real([vr], [x]), m, "amplitude[1]", _word(x))
    assert s.exit_init() <= WARNING
    assert s.reals(["amplitude[1]"])[0] == 0.025
    # ... and the outputs use it.
    sig = h.Sinusoids.from_start_values(trajectory, amplitude={1: 0.025})
    for _ in range(300):
        s.step(1e-3)
    out = s.reals(h.TRAJ_OUTPUTS).reshape(3, 1, 6)
    h.assert_matches_analytic(sig, [s.time], *out, what="after refused non-finite amplitude")
    survives(s)


@pytest.mark.parametrize(
    "name, bad, words",
    [
        ("amplitude[1]", -0.01, ("min", "below")),
        ("amplitude[1]", -5e-324, ("min", "below")),
        ("frequency[1]", "max+1ulp", ("max", "above")),
        ("frequency[1]", "2max", ("max", "above")),
        ("frequency[1]", -1.0, ("min", "below")),
        ("ramp_time", -0.1, ("min", "below")),
    ],
)
def test_trajectory_out_of_range_parameter(trajectory, slaves, name, bad, words):
    v = trajectory.variables[name]
    if isinstance(bad, str):
        assert v.max is not None, f"{name} declares no max"
        bad = float(np.nextafter(float(v.max), np.inf)) if bad == "max+1ulp" else 2 * float(v.max)
    good = {"amplitude[1]": 0.03, "frequency[1]": 1.7, "ramp_time": 0.2}[name]
    s = slaves(trajectory)
    assert s.setup(0.0) == OK
    assert s.set_real([v.valueReference], [good]) == OK
    m = s.mark()
    expect_rejected(s, s.set_real([v.valueReference], [bad]), m, name, words)
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    assert s.reals([name])[0] == good, f"{name} was changed by a refused set"
    survives(s)


def test_trajectory_batch_with_one_bad_value_stores_none(trajectory, slaves):
    batch = {"amplitude[1]": 0.02, "frequency[1]": 1.1, "phase[1]": 0.4, "offset[1]": 0.01, "ramp_time": 0.3, "amplitude[2]": -0.5}
    s = slaves(trajectory)
    assert s.setup(0.0) == OK
    m = s.mark()
    expect_rejected(s, s.set_real(trajectory.vrs(batch), list(batch.values())), m, "amplitude[2]", ("min", "below"))
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    starts = [trajectory.start(trajectory.variables[n]) for n in batch]
    h.assert_bitwise_equal(s.reals(list(batch)), starts, "a refused batch stored some values")
    # Without the bad value the same batch is accepted and used.
    del batch["amplitude[2]"]
    s2 = slaves(trajectory)
    s2.initialize(batch)
    h.assert_bitwise_equal(s2.reals(list(batch)), list(batch.values()), "accepted batch")
    survives(s)


def test_trajectory_parameter_set_in_initialization_mode_after_a_get(trajectory, slaves):
    """Outputs read in initialization mode are initial values; a parameter set after
    that read must still take effect at fmi2ExitInitializationMode."""
    s = slaves(trajectory)
    assert s.setup(0.0) == OK and s.enter_init() == OK
    before = s.reals(["pose_ref[1]"])
    assert before[0] == trajectory.start(trajectory.variables["offset[1]"])
    assert s.set_real(trajectory.vrs(["offset[1]", "amplitude[1]", "ramp_time"]), [0.05, 0.01, 0.0]) == OK
    assert s.exit_init() <= WARNING
    sig = h.Sinusoids.from_start_values(trajectory, offset={1: 0.05}, amplitude={1: 0.01}, ramp_time=0.0)
    h.assert_matches_analytic(sig, [0.0], *s.reals(h.TRAJ_OUTPUTS).reshape(3, 1, 6), what="initial outputs")
    s.step(0.01)
    h.assert_matches_analytic(sig, [0.01], *s.reals(h.TRAJ_OUTPUTS).reshape(3, 1, 6), what="after one step")
