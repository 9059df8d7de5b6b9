"""The FMI 2.0 CS state machine: illegal calls are refused with fmi2Error and a
logged reason, the instance is left as it was, and fmi2Reset gives a fresh run.
Run for every packaged FMU."""

import ctypes

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import fmu_harness as h
from fmu_harness import ERROR, OK, WARNING, expect_rejected, survives


def _all_real_names(fmu):
    return [v.name for v in fmu.reals]


def _run(slave, steps):
    """`steps` default-size steps, recording every Real variable after each."""
    names = _all_real_names(slave.info)
    rows = []
    for k in range(steps):
        h.drive(slave, k)
        slave.step(slave.info.step)
        rows.append(slave.reals(names))
    return np.array(rows)


def _another_valid_value(fmu, v):
    """A value within v's declared range that differs from its start value."""
    start = fmu.start(v)
    for candidate in (start + 1.0, start - 1.0, start * 0.5):
        if (v.min is None or candidate >= float(v.min)) and (v.max is None or candidate <= float(v.max)):
            if candidate != start:
                return candidate
    return float(v.max) if v.max is not None and float(v.max) != start else float(v.min)


def test_do_step_before_initialization(fmu, slaves):
    s = slaves(fmu)
    m = s.mark()
    expect_rejected(s, s.do_step(0.0, fmu.step), m, "fmi2DoStep", ("Instantiated", "initializ", "illegal"))
    assert s.setup(0.0) == OK
    params = h.excitation(fmu)
    assert s.set_real(fmu.vrs(params), list(params.values())) == OK
    assert s.enter_init() == OK
    m = s.mark()
    expect_rejected(s, s.do_step(0.0, fmu.step), m, "fmi2DoStep", ("InitializationMode", "initializ", "illegal"))
    # The refused calls changed nothing: a normal run works and equals a fresh one.
    assert s.exit_init() <= WARNING
    got = _run(s, 3)
    fresh = slaves(fmu)
    fresh.initialize(params)
    h.assert_bitwise_equal(got, _run(fresh, 3), "run after refused doSteps vs fresh run")
    survives(s)


def test_fmpy_api_surfaces_the_status(fmu, slaves):
    """Through FMU2Slave's own methods a refused call raises fmpy.fmi1.FMICallException
    carrying the FMU's status; the message still reaches our logger."""
    s = slaves(fmu)
    m = s.mark()
    with pytest.raises(FMICallException) as raised:
        s.fmu.doStep(0.0, fmu.step)
    assert raised.value.status == ERROR and raised.value.function == "fmi2DoStep"
    expect_rejected(s, raised.value.status, m, "fmi2DoStep")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.fmu.doStep(0.0, fmu.step)
    assert np.isfinite(s.fmu.getReal([fmu.real_outputs[0].valueReference])).all()
    survives(s)


def test_exit_initialization_mode_twice(fmu, slaves):
    s = slaves(fmu)
    s.initialize()
    m = s.mark()
    expect_rejected(s, s.exit_init(), m, "fmi2ExitInitializationMode", ("illegal", "state", "StepComplete"))
    m = s.mark()
    expect_rejected(s, s.enter_init(), m, "fmi2EnterInitializationMode", ("illegal", "state"))
    m = s.mark()
    _run(s, 2)  # still steps
    assert not s.errors(m)
    survives(s)


def test_setup_experiment_arguments(fmu, slaves):
    s = slaves(fmu)
    m = s.mark()
    expect_rejected(s, s.setup(float("nan")), m, "fmi2SetupExperiment", ("start", "finite", "nan"))
    m = s.mark()
    expect_rejected(s, s.setup(1.0, stop=0.5), m, "fmi2SetupExperiment", "stop")
    assert s.setup(0.0, stop=1.0) == OK  # the valid call still works, and may repeat
    s.initialize(stop=1.0)
    s.step(fmu.step)
    survives(s)


def test_null_pointers_are_refused(fmu, slaves):
    s = slaves(fmu)
    s.initialize()
    m = s.mark()
    expect_rejected(s, s.call("fmi2GetReal", None, 1, None), m, "null")
    m = s.mark()
    expect_rejected(s, s.call("fmi2SetReal", None, 1, None), m, "null")
    m = s.mark()
    expect_rejected(s, s.set_state(ctypes.c_void_p()), m, "fmi2SetFMUstate", "null")
    m = s.mark()
    expect_rejected(s, s.call("fmi2SetDebugLogging", 1, 2, None), m, "fmi2SetDebugLogging", "null")
    # Zero-length arrays may be NULL; freeing a NULL state is a no-op.
    assert s.call("fmi2GetReal", None, 0, None) == OK
    assert s.call("fmi2SetReal", None, 0, None) == OK
    assert s.free_state(ctypes.c_void_p()) == OK
    s.step(fmu.step)
    survives(s)


def test_exit_initialization_mode_without_enter(fmu, slaves):
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    m = s.mark()
    expect_rejected(s, s.exit_init(), m, "fmi2ExitInitializationMode", ("illegal", "Instantiated"))
    assert s.enter_init() == OK and s.exit_init() <= WARNING
    _run(s, 1)
    survives(s)


def test_setup_experiment_after_initialization(fmu, slaves):
    s = slaves(fmu)
    assert s.setup(0.0) == OK
    assert s.enter_init() == OK
    m = s.mark()
    expect_rejected(s, s.setup(5.0), m, "fmi2SetupExperiment", ("illegal", "InitializationMode", "state"))
    assert s.exit_init() <= WARNING
    m = s.mark()
    expect_rejected(s, s.setup(5.0), m, "fmi2SetupExperiment", ("illegal", "StepComplete", "state"))
    # The start time stayed 0: a step from 0 is accepted, one from 5 is not.
    m = s.mark()
    expect_rejected(s, s.do_step(5.0, fmu.step), m, "fmi2DoStep", ("communication point", "time"))
    s.time = 0.0
    _run(s, 2)
    survives(s)


def test_set_fixed_parameter_after_initialization(fmu, slaves):
    fixed = fmu.select("Real", "parameter", "fixed")
    if not fixed:
        pytest.skip(f"{fmu.id} has no fixed Real parameter")
    s = slaves(fmu)
    s.initialize()
    names = [v.name for v in fixed]
    before = s.reals(names)
    for v in fixed:
        m = s.mark()
        value = _another_valid_value(fmu, v)
        expect_rejected(s, s.set_real([v.valueReference], [value]), m, v.name, ("fixed", "cannot be set", "state"))
    h.assert_bitwise_equal(s.reals(names), before, "fixed parameters after refused sets")
    _run(s, 1)
    survives(s)


def test_set_an_output(fmu, slaves):
    outputs = fmu.real_outputs
    assert outputs, f"{fmu.id} has no Real output"
    out = outputs[0]
    s = slaves(fmu)
    m = s.mark()
    expect_rejected(s, s.set_real([out.valueReference], [1.0]), m, out.name, ("output", "cannot be set"))
    assert s.setup(0.0) == OK and s.enter_init() == OK
    m = s.mark()
    expect_rejected(s, s.set_real([out.valueReference], [1.0]), m, out.name, ("output", "cannot be set"))
    assert s.exit_init() <= WARNING
    before = s.reals([out.name])
    m = s.mark()
    expect_rejected(s, s.set_real([out.valueReference], [before[0] + 1.0]), m, out.name, ("output", "cannot be set"))
    h.assert_bitwise_equal(s.reals([out.name]), before, "output after a refused set")
    survives(s)


def test_get_real_in_instantiated_state(fmu, slaves):
    s = slaves(fmu)
    vr = fmu.real_outputs[0].valueReference
    m = s.mark()
    status, _ = s.get_real([vr])
    expect_rejected(s, status, m, "fmi2Get", ("Instantiated", "illegal"))
    assert s.setup(0.0) == OK
    m = s.mark()
    status, _ = s.get_real([vr])
    expect_rejected(s, status, m, "fmi2Get", ("Instantiated", "illegal"))
    assert s.enter_init() == OK
    status, values = s.get_real([vr])
    assert status == OK and np.isfinite(values).all(), s.log
    survives(s)


def test_terminate_then_do_step(fmu, slaves):
    s = slaves(fmu)
    s.initialize()
    _run(s, 2)
    outputs = [v.name for v in fmu.real_outputs]
    last = s.reals(outputs)
    assert s.terminate() == OK
    m = s.mark()
    expect_rejected(s, s.do_step(s.time, fmu.step), m, "fmi2DoStep", ("Terminated", "illegal"))
    m = s.mark()
    expect_rejected(s, s.terminate(), m, "fmi2Terminate", ("Terminated", "illegal"))
    # Values stay readable after termination and are the last ones.
    h.assert_bitwise_equal(s.reals(outputs), last, "outputs after terminate")
    # fmi2Reset brings the instance back to a fresh run.
    assert s.reset() == OK
    s.initialize()
    _run(s, 1)
    survives(s)


def test_terminate_before_initialization(fmu, slaves):
    s = slaves(fmu)
    m = s.mark()
    expect_rejected(s, s.terminate(), m, "fmi2Terminate", ("Instantiated", "illegal"))
    s.initialize()
    _run(s, 1)
    survives(s)


def test_after_an_error_reset_and_set_fmu_state_recover(fmu, slaves):
    """FMI 2.0 §2.1.3: after fmi2Error the master may go back to a state got before,
    or reset. Both must work."""
    s = slaves(fmu)
    s.initialize(h.excitation(fmu))
    _run(s, 2)
    status, state = s.get_state()
    assert status == OK
    t_saved = s.time
    reference = _run(s, 3)
    h.assert_moves(reference, "reference run")
    m = s.mark()
    expect_rejected(s, s.do_step(s.time, -fmu.step), m, "fmi2DoStep")
    assert s.set_state(state) == OK
    s.time = t_saved
    h.assert_bitwise_equal(_run(s, 3), reference, "after error + setFMUstate")
    assert s.free_state(state) == OK
    m = s.mark()
    expect_rejected(s, s.exit_init(), m, "fmi2ExitInitializationMode")
    assert s.reset() == OK
    s.initialize()
    _run(s, 1)
    survives(s)


# --- status queries and functions without capability -------------------------------


def test_status_queries(fmu, slaves):
    """fmi2GetXXXStatus. FMI 2.0 §4.2.3: "If a status is required which cannot be
    retrieved by the slave it returns fmi2Discard." This slave runs synchronously,
    so only fmi2LastSuccessfulTime and fmi2Terminated have values."""
    s = slaves(fmu)
    m = s.mark()
    expect_rejected(s, s.last_successful_time()[0], m, ("illegal", "Instantiated"))
    s.initialize()
    for _ in range(3):
        s.step(fmu.step)
    status, t = s.last_successful_time()
    assert status == OK and t == s.time
    flag = ctypes.c_int(-1)
    assert s.call("fmi2GetBooleanStatus", h.fmi2Terminated, ctypes.byref(flag)) == OK and flag.value == 0
    unavailable = [
        ("fmi2GetStatus", h.fmi2DoStepStatus, ctypes.c_int()),
        ("fmi2GetStatus", h.fmi2PendingStatus, ctypes.c_int()),
        ("fmi2GetRealStatus", h.fmi2DoStepStatus, ctypes.c_double()),
        ("fmi2GetIntegerStatus", h.fmi2LastSuccessfulTime, ctypes.c_int()),
        ("fmi2GetBooleanStatus", h.fmi2PendingStatus, ctypes.c_int()),
        ("fmi2GetStringStatus", h.fmi2PendingStatus, ctypes.c_char_p()),
    ]
    wrong = []
    for fname, kind, out in unavailable:
        m = s.mark()
        status = s.call(fname, kind, ctypes.byref(out))
        try:
            expect_rejected(s, status, m, "status", str(kind), expected=h.DISCARD)
        except AssertionError:
            wrong.append(f"{fname}(kind {kind}) -> {h.STATUS_NAME[status]}, logged {[str(r) for r in s.since(m)]}")
    s.step(fmu.step)  # the instance goes on either way
    assert not wrong, "unavailable status kinds must return fmi2Discard (FMI 2.0 §4.2.3): " + "; ".join(wrong)


def test_functions_without_capability_are_refused(fmu, slaves):
    cs = fmu.md.coSimulation
    assert not cs.canInterpolateInputs
    assert not cs.maxOutputDerivativeOrder and not cs.canRunAsynchronuously
    s = slaves(fmu)
    s.initialize()
    vr = (ctypes.c_uint * 1)(fmu.real_outputs[0].valueReference)
    order = (ctypes.c_int * 1)(1)
    value = (ctypes.c_double * 1)(0.0)
    calls = {
        "fmi2SetRealInputDerivatives": (vr, 1, order, value),
        "fmi2GetRealOutputDerivatives": (vr, 1, order, value),
        "fmi2CancelStep": (),
    }
    # The directional derivatives where the FMU does not declare them (AFLC and PDFC do:
    # tests/python/fmu/test_directional_derivatives.py, tests/controller_derivatives.rs).
    if not cs.providesDirectionalDerivative:
        calls["fmi2GetDirectionalDerivative"] = (vr, 1, vr, 1, value, value)
    for fname, args in calls.items():
        m = s.mark()
        expect_rejected(s, s.call(fname, *args), m, fname)
    s.step(fmu.step)
    survives(s)


# --- fmi2SetDebugLogging -------------------------------------------------------------


def test_set_debug_logging_unknown_category(fmu, slaves):
    s = slaves(fmu)
    m = s.mark()
    expect_rejected(s, s.set_debug_logging(True, ["noSuchCategory"]), m, "fmi2SetDebugLogging", "noSuchCategory")
    # One unknown name refuses the whole call: the known ones are not switched either.
    both = fmu.log_categories[-1:] + ["alsoNotACategory"]
    m = s.mark()
    expect_rejected(s, s.set_debug_logging(True, both), m, "fmi2SetDebugLogging", "alsoNotACategory")
    if "logCalls" in fmu.log_categories:
        s.initialize()
        m = s.mark()
        s.step(fmu.step)
        assert not [r for r in s.since(m) if r.category == "logCalls"], (
            "logCalls was switched on by a refused fmi2SetDebugLogging"
        )
    survives(s)


def test_set_debug_logging_declared_categories(fmu, slaves):
    s = slaves(fmu)
    for category in fmu.log_categories:
        assert s.set_debug_logging(True, [category]) == OK, (category, s.log)
        assert s.set_debug_logging(False, [category]) == OK, (category, s.log)
    assert s.set_debug_logging(True, fmu.log_categories) == OK, s.log
    assert s.set_debug_logging(False, []) == OK, s.log
    assert s.set_debug_logging(True, []) == OK, s.log
    assert not s.errors()
    s.initialize()
    for category in fmu.log_categories:
        assert s.set_debug_logging(True, [category]) == OK, (category, s.log)
    assert not s.errors()


def test_log_calls_category_switches_the_call_trace(fmu, slaves):
    if "logCalls" not in fmu.log_categories:
        pytest.skip("no logCalls category")
    s = slaves(fmu)
    s.initialize()
    assert s.set_debug_logging(True, ["logCalls"]) == OK
    m = s.mark()
    s.step(fmu.step)
    trace = [r for r in s.since(m) if r.category == "logCalls"]
    assert trace and any("fmi2DoStep" in r.message for r in trace), s.since(m)
    assert s.set_debug_logging(False, ["logCalls"]) == OK
    m = s.mark()
    s.step(fmu.step)
    assert not [r for r in s.since(m) if r.category == "logCalls"], s.since(m)


def _logged_run(fmu, slaves, categories):
    s = slaves(fmu)
    assert s.set_debug_logging(True, categories) == OK
    s.initialize()
    for _ in range(3):
        s.step(fmu.step)
    s.reals([v.name for v in fmu.real_outputs])
    assert s.terminate() == OK
    return [(r.status, r.category, r.message) for r in s.log]


def test_debug_logging_on_with_no_categories_means_all(fmu, slaves):
    """FMI 2.0 §2.1.5, fmi2SetDebugLogging: "If loggingOn = fmi2True and
    nCategories = 0, then all debug messages shall be output." So the same run must
    log exactly what it logs with every declared category switched on."""
    with_all_named = _logged_run(fmu, slaves, fmu.log_categories)
    with_none_named = _logged_run(fmu, slaves, [])
    missing = [m for m in with_all_named if m not in with_none_named]
    assert with_none_named == with_all_named, (
        f"fmi2SetDebugLogging(fmi2True, 0, NULL) did not enable all categories: {len(missing)} messages missing,"
        f" e.g. {missing[:3]}"
    )


# --- fmi2Reset ----------------------------------------------------------------------


@pytest.mark.parametrize("phase", ["Instantiated", "InitializationMode", "StepComplete", "Terminated", "after-error"])
def test_reset_then_run_equals_a_fresh_instance(fmu, slaves, phase):
    """fmi2Reset: "The FMU goes into the same state as if fmi2Instantiate would have
    been called. All variables have their default values." Before the reset every
    Real parameter is set away from its start value (by 1e-6 relative), so a value
    that survived the reset would show in the bitwise comparison."""
    n = 6
    params = h.excitation(fmu)
    fresh = slaves(fmu)
    fresh.initialize(params)
    reference = _run(fresh, n)
    h.assert_moves(reference, "fresh run")

    s = slaves(fmu)
    assert s.setup(0.0) == OK
    others = fmu.real_parameters
    assert s.set_real([v.valueReference for v in others], [_nudged(fmu, v) for v in others]) == OK, s.log[-1:]
    if phase != "Instantiated":
        assert s.enter_init() == OK
    if phase in ("StepComplete", "Terminated", "after-error"):
        assert s.exit_init() <= WARNING
        _run(s, n // 2)  # mid-run
    if phase == "Terminated":
        assert s.terminate() == OK
    if phase == "after-error":
        assert s.do_step(s.time + 1.0, fmu.step) == ERROR
    assert s.reset() == OK, s.log
    # Back to Instantiated: getReal is illegal again.
    status, _ = s.get_real([fmu.real_outputs[0].valueReference])
    assert status == ERROR
    s.initialize(params)
    h.assert_bitwise_equal(_run(s, n), reference, f"run after fmi2Reset in {phase} vs fresh instance")
    untouched = [v for v in others if v.name not in params]
    h.assert_bitwise_equal(s.reals([v.name for v in untouched]), [fmu.start(v) for v in untouched], "parameters after reset")


def _nudged(fmu, v):
    start = fmu.start(v)
    for candidate in (start * (1 + 1e-6), start * (1 - 1e-6), start + 1e-6, start - 1e-6):
        if candidate != start and (v.min is None or candidate >= float(v.min)) and (v.max is None or candidate <= float(v.max)):
            return candidate
    return start
