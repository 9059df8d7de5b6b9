"""The Trajectory FMU against its documented signal, computed here in numpy:

    pose_ref[k](t) = offset[k] + r(t)·amplitude[k]·sin(2π·frequency[k]·t + phase[k])
    r = 10τ³ − 15τ⁴ + 6τ⁵, τ = t/ramp_time (clamped to [0, 1]), t from the start time

with pose_ref_dot / pose_ref_ddot its exact first and second derivatives."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import fmu_harness as h
from fmu_harness import WARNING

# Four DOFs driven, two left at their declared start values (amplitude 0).
PARAMS = dict(
    amplitude={1: 0.02, 3: 0.015, 4: 0.05, 6: 0.03},
    frequency={1: 1.3, 3: 2.1, 4: 0.8, 6: 3.3},
    phase={1: 0.3, 3: -0.7, 4: 1.1, 6: 0.0},
    offset={1: 0.01, 3: -0.005, 4: 0.02, 6: 0.0},
    ramp_time=0.4,
)
STOP = 1.5
DT = 1e-3


def _start_values(params):
    out = {"ramp_time": params["ramp_time"]}
    for name in ("amplitude", "frequency", "phase", "offset"):
        for k, x in params[name].items():
            out[f"{name}[{k}]"] = x
    return out


def _outputs(s):
    return s.reals(h.TRAJ_OUTPUTS).reshape(3, 6)


def test_interface_names(trajectory):
    """INTERFACE.md: the names are a contract."""
    v = trajectory.variables
    for k in range(1, 7):
        for name in ("pose_ref", "pose_ref_dot", "pose_ref_ddot"):
            assert v[f"{name}[{k}]"].causality == "output" and v[f"{name}[{k}]"].type == "Real"
        for name in ("amplitude", "frequency", "phase", "offset"):
            assert v[f"{name}[{k}]"].causality == "parameter"
    assert v["ramp_time"].causality == "parameter" and v["ramp_time"].unit == "s"
    assert v["frequency[1]"].unit == "Hz"
    assert [v[f"pose_ref[{k}]"].unit for k in range(1, 7)] == ["m"] * 3 + ["rad"] * 3


@pytest.fixture(scope="module")
def simulated():
    path = h.FMU_DIR / "Trajectory.fmu"
    if not path.is_file():
        return None  # the test fails in conftest's pytest_pyfunc_call
    result = simulate_fmu(
        str(path),
        fmi_type="CoSimulation",
        stop_time=STOP,
        output_interval=DT,
        start_values=_start_values(PARAMS),
        output=h.TRAJ_OUTPUTS,
    )
    return result


def _columns(result, prefix):
    return np.column_stack([result[f"{prefix}[{k}]"] for k in range(1, 7)])


def test_simulate_fmu_matches_the_analytic_signal(trajectory, simulated):
    sig = h.Sinusoids.from_start_values(trajectory, **PARAMS)
    t = simulated["time"]
    assert len(t) == round(STOP / DT) + 1 and np.isclose(t[-1], STOP)
    assert np.allclose(np.diff(t), DT, rtol=0, atol=1e-12)
    value, rate, acc = (_columns(simulated, p) for p in ("pose_ref", "pose_ref_dot", "pose_ref_ddot"))
    h.assert_matches_analytic(sig, t, value, rate, acc, what="simulate_fmu")
    # Sanity of the reference itself: the fade-in starts at rest, and the run covers
    # both the ramp and the plain sinusoid after it.
    assert np.all(value[0] == sig.offset) and np.all(rate[0] == 0) and np.all(acc[0] == 0)
    after = t >= sig.ramp_time
    assert after.any() and (~after).any()
    driven = sig.amplitude > 0
    assert np.allclose(
        value[after][:, driven],
        sig.offset[driven] + sig.amplitude[driven] * np.sin(2 * np.pi * sig.frequency[driven] * t[after, None] + sig.phase[driven]),
        rtol=0,
        atol=1e-12,
    )
    # Undriven DOFs sit exactly at their offset.
    assert np.all(value[:, ~driven] == sig.offset[~driven]) and np.all(rate[:, ~driven] == 0)


def test_derivatives_agree_with_finite_differences(trajectory, simulated):
    """Central differences of the simulated pose_ref approximate pose_ref_dot with an
    error ≤ h²/6·max|x'''| and pose_ref_ddot with ≤ h²/12·max|x''''| (Taylor). r(t)
    is only C² at t = 0 and t = ramp_time (r''' jumps there), so samples within 2h of
    those points are left out. Rounding adds ~ε·|x|/h and ~4ε·|x|/h², tiny here; a
    factor 1.5 covers the rest."""
    sig = h.Sinusoids.from_start_values(trajectory, **PARAMS)
    t = simulated["time"]
    x, xd, xdd = (_columns(simulated, p) for p in ("pose_ref", "pose_ref_dot", "pose_ref_ddot"))
    step = DT
    fd1 = (x[2:] - x[:-2]) / (2 * step)
    fd2 = (x[2:] - 2 * x[1:-1] + x[:-2]) / step**2
    fd_of_rate = (xd[2:] - xd[:-2]) / (2 * step)
    tc = t[1:-1]
    smooth = (np.abs(tc) > 2 * step) & (np.abs(tc - sig.ramp_time) > 2 * step)
    eps = np.finfo(float).eps
    xmax = np.abs(sig.offset) + sig.amplitude
    tol1 = 1.5 * (step**2 / 6 * sig.third_derivative_bound() + eps * xmax / step) + 1e-15
    tol2 = 1.5 * (step**2 / 12 * sig.fourth_derivative_bound() + 4 * eps * xmax / step**2) + 1e-15
    tol3 = 1.5 * (step**2 / 6 * sig.fourth_derivative_bound() + eps * sig.scales()[1] / step) + 1e-15
    err1 = np.abs(fd1 - xd[1:-1])[smooth]
    err2 = np.abs(fd2 - xdd[1:-1])[smooth]
    err3 = np.abs(fd_of_rate - xdd[1:-1])[smooth]
    assert (err1 <= tol1).all(), f"rate vs FD: max err {err1.max(0)}, tol {tol1}"
    assert (err2 <= tol2).all(), f"acceleration vs 2nd FD: max err {err2.max(0)}, tol {tol2}"
    assert (err3 <= tol3).all(), f"acceleration vs FD of rate: max err {err3.max(0)}, tol {tol3}"
    # The check has teeth: the tolerances are far below the signals they check.
    driven = sig.amplitude > 0
    assert (tol1[driven] < 1e-3 * np.abs(xd).max(0)[driven]).all()
    assert (tol2[driven] < 1e-2 * np.abs(xdd).max(0)[driven]).all()
    # Across the ramp ends the derivatives stay continuous too (no jump at ramp_time).
    k = int(np.argmin(np.abs(t - sig.ramp_time)))
    assert (np.abs(xd[k + 1] - xd[k - 1]) <= 2 * step * sig.scales()[2]).all()


def test_declared_start_values_are_used(trajectory, slaves):
    """Only the amplitudes are set: frequency, phase, offset and ramp_time are the
    start values declared in modelDescription.xml."""
    amplitudes = {k: 0.004 * k for k in range(1, 7)}
    sig = h.Sinusoids.from_start_values(trajectory, amplitude=amplitudes)
    assert sig.ramp_time > 0 and (sig.frequency > 0).all()
    s = slaves(trajectory)
    s.initialize({f"amplitude[{k}]": a for k, a in amplitudes.items()})
    times, rows = [], []
    for _ in range(int(1.5 * sig.ramp_time / DT)):
        s.step(DT)
        times.append(s.time)
        rows.append(_outputs(s))
    rows = np.array(rows)
    h.assert_matches_analytic(sig, times, rows[:, 0], rows[:, 1], rows[:, 2], what="declared start values")


def test_nonzero_start_time(trajectory, slaves):
    """t in the equation is measured from the experiment's start time."""
    t0 = 12.25
    sig = h.Sinusoids.from_start_values(trajectory, **PARAMS)
    s = slaves(trajectory)
    s.initialize(_start_values(PARAMS), start=t0)
    h.assert_matches_analytic(sig, [0.0], *_outputs(s).reshape(3, 1, 6), what="at the start time")
    times, rows = [], []
    for _ in range(600):
        s.step(DT)
        times.append(s.time - t0)
        rows.append(_outputs(s))
    rows = np.array(rows)
    # (t0 + k·h) − t0 differs from k·h by rounding of t0's ulp (~2e-15 s): loose by that.
    h.assert_matches_analytic(sig, times, rows[:, 0], rows[:, 1], rows[:, 2], rtol=1e-11, what="after t0")


def test_fifty_instances_interleaved_have_no_cross_talk(trajectory, slaves):
    rng = np.random.default_rng(20261213)
    n_instances, n_steps = 50, 200
    signals, instances = [], []
    for i in range(n_instances):
        params = dict(
            amplitude={k: float(rng.uniform(0.001, 0.05)) for k in range(1, 7)},
            frequency={k: float(rng.uniform(0.2, 5.0)) for k in range(1, 7)},
            phase={k: float(rng.uniform(-np.pi, np.pi)) for k in range(1, 7)},
            offset={k: float(rng.uniform(-0.02, 0.02)) for k in range(1, 7)},
            ramp_time=float(rng.uniform(0.02, 0.3)),
        )
        signals.append(h.Sinusoids.from_start_values(trajectory, **params))
        s = slaves(trajectory, name=f"traj{i:02d}")
        s.initialize(_start_values(params))
        instances.append(s)
    results = np.empty((n_instances, n_steps, 3, 6))
    order = np.arange(n_instances)
    for k in range(n_steps):
        rng.shuffle(order)  # a different interleaving at every step
        for i in order:
            s = instances[i]
            s.step(DT)
            results[i, k] = _outputs(s)
    ts, acc_t = [], 0.0  # the master's clock, the same for every instance
    for _ in range(n_steps):
        acc_t += DT
        ts.append(acc_t)
    for i, (s, sig) in enumerate(zip(instances, signals)):
        assert s.time == ts[-1]
        h.assert_matches_analytic(sig, ts, results[i, :, 0], results[i, :, 1], results[i, :, 2], what=f"instance {i}")
        assert not s.errors(), (i, s.errors())
    assert sum(sig.ramp_time < ts[-1] for sig in signals) > n_instances // 2  # most ramps finished
    # The instances really differ (else cross-talk could not show).
    assert len({results[i, -1, 0, 0] for i in range(n_instances)}) == n_instances


def test_variable_communication_step_sizes(trajectory, slaves):
    assert trajectory.md.coSimulation.canHandleVariableCommunicationStepSize
    sig = h.Sinusoids.from_start_values(trajectory, **PARAMS)
    s = slaves(trajectory)
    s.initialize(_start_values(PARAMS))
    steps = [1e-3, 3.7e-3] * 200
    times, rows = [], []
    for step in steps:
        s.step(step)
        times.append(s.time)
        rows.append(_outputs(s))
    rows = np.array(rows)
    assert times[-1] > 2 * sig.ramp_time and any(t < sig.ramp_time for t in times)
    h.assert_matches_analytic(sig, times, rows[:, 0], rows[:, 1], rows[:, 2], what="variable steps")


def test_drifting_communication_points_give_the_signal_at_the_fmu_time(trajectory, slaves):
    """With the master's points at k·h while the FMU adds h to its previous point,
    the outputs are the signal at the FMU's time (which equals the master's to an ulp)."""
    sig = h.Sinusoids.from_start_values(trajectory, **PARAMS)
    s = slaves(trajectory)
    s.initialize(_start_values(PARAMS))
    cp, rows, fmu_times, master_times = 0.0, [], [], []
    for k in range(1, 700):
        assert s.do_step(cp, DT) <= WARNING, (k, cp, s.log[-2:])
        fmu_times.append(cp + DT)
        cp = k * DT
        master_times.append(cp)
        rows.append(_outputs(s))
    rows = np.array(rows)
    assert any(a != b for a, b in zip(fmu_times, master_times)), "no drift happened"
    h.assert_matches_analytic(sig, fmu_times, rows[:, 0], rows[:, 1], rows[:, 2], what="drifting clock")
    h.assert_matches_analytic(sig, master_times, rows[:, 0], rows[:, 1], rows[:, 2], rtol=1e-11, what="vs master clock")


def test_zero_ramp_time_starts_at_full_amplitude(trajectory, slaves):
    params = dict(PARAMS, ramp_time=0.0)
    sig = h.Sinusoids.from_start_values(trajectory, **params)
    s = slaves(trajectory)
    s.initialize(_start_values(params))
    out = _outputs(s)
    h.assert_matches_analytic(sig, [0.0], *out.reshape(3, 1, 6), what="t = 0 without ramp")
    assert out[0, 0] != sig.offset[0]  # full amplitude at once
