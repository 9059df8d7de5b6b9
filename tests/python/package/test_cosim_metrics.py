"""The report's metric functions on synthetic signals with a known answer."""

import math

import numpy as np
import pytest

from stewart_cosim.experiments import metrics  # noqa: E402

H = 1e-3


def _t(duration):
    return np.arange(int(round(duration / H)) + 1) * H


def faded(t, ramp):
    """A fade-in like the Trajectory's: 0 at t=0, 1 after `ramp`."""
    s = np.clip(t / ramp, 0, 1)
    return s * s * (3 - 2 * s)


@pytest.mark.parametrize("f", [2.5, 1.0, 3.0, 1.5, 2.0, 7.0, 0.5])
def test_window_is_whole_periods_and_samples(f):
    t = _t(3.0)
    w = metrics.whole_period_window(t, f, 1.0)
    n = w.stop - w.start
    assert w.stop == len(t)
    periods = n * H * f
    assert abs(periods - round(periods)) < 1e-9 and round(periods) >= 1
    assert t[w.start] >= 1.0 - 1e-12


@pytest.mark.parametrize("f, gain, lag_deg", [(3.0, 0.9, 15.0), (1.5, 1.1, 44.0), (2.5, 0.5, 120.0), (1.0, 1.0, -10.0)])
def test_gain_and_lag_of_a_known_sinusoid(f, gain, lag_deg):
    t = _t(3.0)
    a = 0.01
    ref = 0.002 + a * faded(t, 0.5) * np.sin(2 * math.pi * f * t)
    # Response: gain, lag, an offset, a harmonic and a start transient that dies out.
    y = (gain * a * faded(t, 0.5) * np.sin(2 * math.pi * f * t - math.radians(lag_deg))
         + 0.003 + 0.1 * a * np.sin(2 * math.pi * 3 * f * t) + 0.005 * np.exp(-t / 0.05))
    w = metrics.whole_period_window(t, f, 1.0)
    db, lag = metrics.gain_phase(ref, y, t, f, w)
    assert db == pytest.approx(20 * math.log10(gain), abs=1e-6)
    assert lag == pytest.approx(lag_deg, abs=1e-6)


def test_the_window_is_the_last_whole_periods_as_in_rust():
    """The DFT's window convention (docs/MODEL.md §6), checked on the very signal that
    src/analysis.rs checks (`the_window_is_the_last_whole_periods`): 2 Hz at 1 ms, 2300
    samples from 0.5 s; the output 0.8 times the reference, 27° behind, plus an offset and
    a bump over the first 0.25 s. The last 4 whole periods (2000 samples) exclude the bump."""
    f, t0, n = 2.0, 0.5, 2300
    t = t0 + np.arange(n) * H
    w = 2 * math.pi * f
    ref = 0.01 * np.sin(w * t)
    bump = np.where(t - t0 < 0.25, 0.002 * (1 - np.cos(2 * math.pi * (t - t0) / 0.25)), 0.0)
    y = 0.008 * np.sin(w * t - math.radians(27.0)) + 0.003 + bump
    window = metrics.whole_period_window(t, f, t0)
    assert (window.start, window.stop) == (300, 2300)
    db, lag = metrics.gain_phase(ref, y, t, f, window)
    assert lag == pytest.approx(27.0, abs=1e-9)
    assert db == pytest.approx(20 * math.log10(0.8), abs=1e-9)
    # The first 4 periods would not have given it: the bump is in them.
    db_first, lag_first = metrics.gain_phase(ref, y, t, f, slice(0, 2000))
    assert abs(lag_first - 27.0) > 0.1 or abs(db_first - 20 * math.log10(0.8)) > 0.01
    # 1.5 Hz is 666.7 samples a period: 3 periods (2000 samples) out of 2300.
    assert metrics.whole_period_window(t, 1.5, t0) == slice(300, 2300)


def test_lag_wraps_to_plus_minus_180():
    t = _t(2.0)
    f = 2.0
    ref = np.sin(2 * math.pi * f * t)
    y = np.sin(2 * math.pi * f * t - math.radians(200.0))  # 200° behind = 160° ahead
    db, lag = metrics.gain_phase(ref, y, t, f, metrics.whole_period_window(t, f, 0.5))
    assert lag == pytest.approx(-160.0, abs=1e-6)


def test_coupling_of_known_leaks():
    t = _t(3.0)
    f = 3.0
    amp = 0.010
    pose = np.zeros((len(t), 6))
    pose[:, 2] = amp * np.sin(2 * math.pi * f * t)  # heave, driven
    pose[:, 1] = 0.0005 * np.sin(2 * math.pi * f * t)  # sway leak: RMS 0.5 mm/√2
    pose[:, 3] = 0.001 * np.sin(2 * math.pi * f * t + 1.0)  # roll leak: 1 mrad peak
    w = metrics.whole_period_window(t, f, 1.0)
    c = metrics.coupling(pose, 2, amp, w, length_scale=0.56)
    assert math.isnan(c[2])
    assert c[1] == pytest.approx(0.0005 / math.sqrt(2) / amp, rel=1e-9)
    assert c[3] == pytest.approx(0.001 / math.sqrt(2) * 0.56 / amp, rel=1e-9)
    assert c[0] == c[4] == c[5] == 0.0
    # Driven angular DOF: a translation leak is divided by the length scale.
    c = metrics.coupling(pose, 3, 0.002, w, length_scale=0.5)
    assert c[1] == pytest.approx(0.0005 / math.sqrt(2) / 0.5 / 0.002, rel=1e-9)


def test_tracking_error_of_a_delayed_copy():
    t = _t(3.0)
    f, a, d = 2.0, 0.01, 0.004  # 4 ms delay
    ref = a * np.sin(2 * math.pi * f * t)
    y = a * np.sin(2 * math.pi * f * (t - d))
    w = metrics.whole_period_window(t, f, 1.0)
    rms, peak = metrics.tracking_error(ref, y, w)
    e_amp = 2 * a * math.sin(math.pi * f * d)  # |sin(x) − sin(x − δ)| peaks at 2 sin(δ/2)
    assert rms == pytest.approx(e_amp / math.sqrt(2), rel=1e-4)
    assert peak == pytest.approx(e_amp, rel=1e-4)


def test_saturation_time():
    n = 1000
    spool = np.zeros((n, 6))
    u = np.zeros((n, 6))
    spool[100:150, 0] = 1.0  # 50 ms at the spool limit
    spool[140:160, 1] = -0.995  # 20 ms, 10 of them overlapping leg 1
    u[500:530, 5] = -10.0  # 30 ms at -u_max
    u[600:700, 4] = 9.9  # below u_max: not saturated
    spool[800:900, 3] = 0.98  # below 0.99: not saturated
    total, legs = metrics.saturation_time(spool, u, H, u_max=10.0)
    assert total == pytest.approx(0.050 + 0.010 + 0.030)
    assert legs == pytest.approx([0.050, 0.020, 0, 0, 0, 0.030])
