"""fmi2DoStep arguments: the step size must be positive and finite, the
communication point must be the FMU's current time (rounding drift of an ulp is
accepted), and no step may go past a declared stop time. Run for every FMU."""

import math

import numpy as np
import pytest

import fmu_harness as h
from fmu_harness import OK, WARNING, expect_rejected, survives


def _outputs(s):
    return s.reals([v.name for v in s.info.real_outputs])


def _check_state_unchanged(s, fresh_slave):
    """After a refused step the instance is where it was: its next normal step gives
    the same outputs as a fresh instance that never saw the refused call."""
    s.step(s.info.step)
    fresh_slave.initialize(h.excitation(s.info))
    n = round(s.time / s.info.step)
    for _ in range(n):
        fresh_slave.step(s.info.step)
    h.assert_bitwise_equal(_outputs(s), _outputs(fresh_slave), "after the refused step")


@pytest.mark.parametrize(
    "bad_step, words",
    [
        (lambda h: 0.0, ("step", "positive")),
        (lambda h: -0.0, ("step", "positive")),
        (lambda h: -h, ("step", "positive")),
        (lambda h: -5e-324, ("step", "positive")),
        (lambda h: math.nan, ("step", "positive", "finite")),
        (lambda h: math.inf, ("step", "finite")),
    ],
    ids=["zero", "minus-zero", "negative", "smallest-negative", "nan", "inf"],
)
def test_bad_communication_step_size(fmu, slaves, bad_step, words):
    s = slaves(fmu)
    s.initialize(h.excitation(fmu))
    s.step(fmu.step)
    step = bad_step(fmu.step)
    m = s.mark()
    expect_rejected(s, s.do_step(s.time, step), m, "fmi2DoStep", words)
    status, t_last = s.last_successful_time()
    assert status == OK and t_last == s.time, (status, t_last, s.time)
    _check_state_unchanged(s, slaves(fmu))
    survives(s)


@pytest.mark.parametrize("where", ["ahead-half-step", "ahead-1e-6", "behind-one-step", "nan"])
def test_communication_point_not_matching_the_fmu_time(fmu, slaves, where):
    s = slaves(fmu)
    s.initialize(h.excitation(fmu))
    for _ in range(3):
        s.step(fmu.step)
    t = s.time
    cp = {
        "ahead-half-step": t + 0.5 * fmu.step,
        "ahead-1e-6": t + 1e-6,
        "behind-one-step": t - fmu.step,
        "nan": math.nan,
    }[where]
    m = s.mark()
    expect_rejected(s, s.do_step(cp, fmu.step), m, "fmi2DoStep", ("communication point", "time"))
    _check_state_unchanged(s, slaves(fmu))
    survives(s)


def test_step_past_the_stop_time(fmu, slaves):
    hstep = fmu.step
    n = 5
    stop = n * hstep
    s = slaves(fmu)
    s.initialize(stop=stop)
    m = s.mark()
    expect_rejected(s, s.do_step(0.0, stop + hstep), m, "fmi2DoStep", "stop")
    for _ in range(n):  # accumulated clock: lands on `stop` up to rounding
        s.step(hstep)
    assert math.isclose(s.time, stop, rel_tol=1e-12)
    m = s.mark()
    expect_rejected(s, s.do_step(s.time, hstep), m, "fmi2DoStep", "stop")
    m = s.mark()
    expect_rejected(s, s.do_step(s.time, 1e-3 * hstep), m, "fmi2DoStep", "stop")
    status, t_last = s.last_successful_time()
    assert status == OK and t_last == s.time
    assert s.terminate() == OK
    survives(s)


def test_stop_time_not_declared_means_no_limit(fmu, slaves):
    s = slaves(fmu)
    s.initialize()  # stopTimeDefined = false
    s.step(10 * fmu.step)
    s.step(100 * fmu.step)
    assert not s.errors()


def test_one_ulp_drift_of_the_communication_point_is_accepted(fmu, slaves):
    """A master that computes its communication points as k·h, while the FMU's time
    is the previous point plus h, disagrees with the FMU by an ulp now and then;
    that must be accepted."""
    hstep = fmu.step
    s = slaves(fmu)
    s.initialize()
    t = 0.0
    drifted = 0
    for k in range(1, 60):
        assert s.do_step(t, hstep) <= WARNING, (k, t, s.log[-2:])
        fmu_time = t + hstep  # the FMU's time now
        t = k * hstep  # the master's next communication point, computed
        drifted += fmu_time != t
        assert abs(fmu_time - t) <= 4 * np.spacing(t), "the test itself drifted too far"
    assert drifted, "the two clocks never differed: this test did not test the drift"
    # Explicit offsets of one ulp either way from the FMU's time.
    fmu_time = t
    for direction in (np.inf, -np.inf, np.inf, -np.inf):
        cp = float(np.nextafter(fmu_time, direction))
        assert cp != fmu_time
        assert s.do_step(cp, hstep) <= WARNING, (cp, fmu_time, s.log[-2:])
        fmu_time = cp + hstep
    assert not s.errors(), s.errors()


def test_accumulated_clock_example_is_accepted(fmu, slaves):
    """The brief's example: the FMU is at t = 0.01 and the master, having summed its
    steps, calls with 0.009999999999999998 (one ulp below)."""
    cp = 0.009999999999999998
    assert cp == float(np.nextafter(0.01, 0.0))
    s = slaves(fmu)
    s.initialize()
    assert s.do_step(0.0, 0.01) <= WARNING  # FMU time 0.0 + 0.01 == 0.01 exactly
    assert s.do_step(cp, fmu.step) <= WARNING, s.log[-2:]
    assert s.do_step(cp + fmu.step, fmu.step) <= WARNING, s.log[-2:]
    assert not s.errors()
