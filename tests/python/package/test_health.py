"""The health verdict on synthetic signals: each failure it must catch is caught, a clean
run and friction-reversal transients pass."""

import math

import numpy as np
import pytest

from stewart_cosim.experiments import health

DT = 1e-3
T = np.arange(0.0, 2.0, DT)
F_DRIVE = 2.5
AMP = 0.010


def clean_pressures(f=F_DRIVE):
    """Chamber pressures of a leg following a sinusoid: 40 bar ± 15 bar at the drive
    frequency and a 2nd harmonic (Pa), the same shape on six legs with phase offsets."""
    cols = [40e5 + 15e5 * np.sin(2 * math.pi * f * T + k) + 1e5 * np.sin(4 * math.pi * f * T) for k in range(6)]
    p_a = np.column_stack(cols)
    return p_a, 70e5 - 0.5 * p_a


def friction_transients(f=F_DRIVE, amplitude=10e5):
    """Two short, broad pressure transients per period (at each velocity reversal): a
    decaying burst of a few ms, like the friction reversals of every law."""
    x = np.zeros_like(T)
    for t0 in np.arange(0.25 / f, T[-1], 0.5 / f):
        s = T - t0
        on = s >= 0
        x[on] += amplitude * np.exp(-s[on] / 0.004) * np.cos(2 * math.pi * 60 * s[on]) * np.sign(np.sin(2 * math.pi * f * t0) + 1e-9)
    return x


def row(**kw):
    """A row of the analysis for the clean run, figures from `health.figures`."""
    p_a, p_b = kw.pop("pressures", clean_pressures())
    u = kw.pop("u", np.column_stack([2.0 * np.cos(2 * math.pi * F_DRIVE * T + k) for k in range(6)]))
    spool = kw.pop("spool", u / 10.0)
    length = kw.pop("length", np.full((len(T), 6), 1.83))
    r = dict(amplitude=AMP, err_rms=0.1 * AMP, err_peak=0.15 * AMP, growth=1.0, gain_db=-0.1, lag_deg=5.0)
    r.update(health.figures(h=DT, drive=F_DRIVE, p_a=p_a, p_b=p_b, u=u, spool=spool, u_max=10.0, length=length,
                       l0=1.83, stroke=0.74))
    r.update(kw)
    return r


def test_a_clean_run_is_healthy():
    r = row()
    assert health.failures(r) == []
    assert health.verdict(r) == {"healthy": True, "failures": []}
    assert r["osc_bar"] < 0.05


def test_friction_reversal_transients_pass_although_their_broad_rms_is_large():
    p_a, p_b = clean_pressures()
    burst = friction_transients()
    p_a = p_a + burst[:, None]
    r = row(pressures=(p_a, p_b))
    assert r["osc_broad_bar"] > 0.5, r  # broad: a bound on it would fail every law
    assert r["osc_bar"] < health.BOUNDS["oscillation_bar"], r
    assert health.verdict(r)["healthy"], health.failures(r)


def test_a_43_hz_ripple_of_2_bar_is_caught_with_its_size_and_frequency():
    p_a, p_b = clean_pressures()
    p_a = p_a.copy()
    p_a[:, 3] += 2e5 * np.sin(2 * math.pi * 43.0 * T)  # leg 4 only
    r = row(pressures=(p_a, p_b))
    assert r["osc_hz"] == pytest.approx(43.0, abs=0.6)
    assert r["osc_bar"] == pytest.approx(2.0 / math.sqrt(2), rel=0.05)
    assert r["osc_channel"] == "pA[4]"
    f = health.failures(r)
    assert len(f) == 1 and f[0].startswith("oscillation 1.4 bar RMS at 43 Hz"), f


def test_a_ripple_below_the_floor_is_the_drive_not_an_oscillation():
    # At 10 Hz drive the floor is 50 Hz: a 40 Hz component is the drive's distortion.
    p_a, p_b = clean_pressures(10.0)
    p_a = p_a + 2e5 * np.sin(2 * math.pi * 40.0 * T)[:, None]
    r = health.figures(h=DT, drive=10.0, p_a=p_a, p_b=p_b)
    assert r["osc_floor_hz"] == 50.0 and r["osc_bar"] < 0.1


def test_a_drive_harmonic_on_a_resonance_is_the_forced_response_not_an_oscillation():
    # A 3 Hz roll rings the ≈ 21 Hz oil-column mode at its 7th harmonic: a narrow line,
    # locked to the drive; it is reported as the forced ripple, and the run stays healthy.
    p_a, p_b = clean_pressures(3.0)
    p_a = p_a + 1.5e5 * np.sin(2 * math.pi * 21.0 * T + 0.3)[:, None]
    r = health.figures(h=DT, drive=3.0, p_a=p_a, p_b=p_b)
    assert r["osc_bar"] < 0.05, r
    assert r["osc_harmonic_hz"] == pytest.approx(21.0, abs=0.6)
    assert r["osc_harmonic_bar"] == pytest.approx(1.5 / math.sqrt(2), rel=0.05)
    assert r["osc_broad_bar"] > 1.0  # still in the broad figure


@pytest.mark.parametrize("drive, line", [(1.0, 43.0), (1.0, 43.5), (2.5, 43.0), (3.0, 22.5)])
def test_a_limit_cycle_off_the_low_harmonics_is_still_caught(drive, line):
    # TFL's old limit cycle: 43 Hz on a 1 Hz pitch (the 43rd harmonic: above the orders
    # fitted out), 43.5 Hz on a 1 Hz sway, 43 Hz on a 2.5 Hz surge; and a line between
    # two low harmonics (22.5 Hz on a 3 Hz drive).
    p_a, p_b = clean_pressures(drive)
    p_a = p_a + 2e5 * np.sin(2 * math.pi * line * T)[:, None]
    r = health.figures(h=DT, drive=drive, p_a=p_a, p_b=p_b)
    assert r["osc_hz"] == pytest.approx(line, abs=0.6)
    assert r["osc_bar"] == pytest.approx(2.0 / math.sqrt(2), rel=0.1)
    assert health.failures(r)[0].startswith(f"oscillation 1.4 bar RMS at {line:.0f} Hz"), health.failures(r)


def test_a_buzzing_valve_command_is_caught():
    u = np.column_stack([2.0 * np.cos(2 * math.pi * F_DRIVE * T) + (1.0 if k == 0 else 0.0) * np.sin(2 * math.pi * 43 * T)
                         for k in range(6)])
    f = health.failures(row(u=u))
    assert any(s.startswith("valve command 0.71 V RMS at 43 Hz") for s in f), f


def test_a_saturated_valve_is_caught():
    u = np.column_stack([2.0 * np.cos(2 * math.pi * F_DRIVE * T) for _ in range(6)])
    spool = u / 10.0
    spool[: len(T) // 5, 2] = 1.0  # 20 % of the window
    r = row(u=u, spool=spool)
    assert r["sat_frac_window"] == pytest.approx(0.2)
    f = health.failures(r)
    assert f == ["saturated 20 % of the window > 5 %"], f


def test_a_piston_in_its_end_stop_is_caught():
    length = np.full((len(T), 6), 1.83)
    length[100:150, 5] = 1.83 + 0.38  # beyond the stroke's upper end (x > S)
    f = health.failures(row(length=length))
    assert f == ["end stop 2.5 % of the window > 0"], f


def test_a_growing_envelope_is_caught():
    from stewart_cosim.experiments import metrics

    e = (0.001 * np.exp(T / 0.5) * np.sin(2 * math.pi * 7 * T))[:, None]
    g = metrics.growth(e, T, F_DRIVE, slice(0, len(T)))
    assert g > health.BOUNDS["growth"]
    f = health.failures(row(growth=g))
    assert len(f) == 1 and f[0].startswith("growth"), f


def test_a_peak_error_beyond_the_amplitude_is_caught_unless_the_lag_explains_it():
    assert health.failures(row(err_peak=1.04 * AMP)) == ["peak error 1.04 × amplitude > 1.00"]
    # 90° of lag at 0 dB: the first harmonic's error alone is √2 × the amplitude.
    assert health.failures(row(err_peak=1.5 * AMP, lag_deg=90.0, gain_db=0.0)) == []
    assert health.failures(row(err_peak=2.0 * AMP, lag_deg=90.0, gain_db=0.0))


def _sweep_rows():
    """A first-order-like response with a delay of 10 ms and a resonance at 7 Hz, surge."""
    rows = []
    for f in (0.5, 1.0, 2.0, 3.0, 5.0, 7.0, 8.0, 10.0):
        gain = 2.0 if f == 7.0 else (1.0 if f == 8.0 else (-4.0 if f == 10.0 else -0.01 * f))
        rows.append(dict(controller="AFLC", dof="surge", frequency=f, amplitude=AMP, gain_db=gain, lag_deg=360 * f * 0.010,
                         err_rms=0.1 * AMP, err_peak=0.2 * AMP, growth=1.0, saturation_s=0.0, osc_bar=0.1, osc_hz=30.0,
                         osc_V=0.01, osc_V_hz=30.0, sat_frac_window=0.0, stop_frac_window=0.0))
    rows[3].update(osc_bar=11.3, osc_hz=43.0)  # 3 Hz: a limit cycle
    return rows


def test_the_tables_mark_an_unhealthy_row_with_what_failed():
    from stewart_cosim.report import tables

    rows = _sweep_rows()
    text = tables.sweep_summary(rows)
    assert "Unhealthy sweep points (1 of 8" in text
    assert "| AFLC | surge | 3 | " in text and "oscillation 11.3 bar RMS at 43 Hz > 1 bar" in text
    assert "+2.00 at 7" in text  # the peak gain and its frequency
    paper = [dict(rows[3], kind="paper", test="surge", leg_err_rms=0.0, coupling_max=0.01, coupling_dof="sway")]
    table = tables.protocol_tables(paper)
    assert "**no**: oscillation 11.3 bar RMS at 43 Hz > 1 bar" in table
    assert "11.30 @ 43 Hz" in table


def test_motion_figures_leave_out_unhealthy_points_and_read_the_delay_below_the_resonance():
    from stewart_cosim.report import tables

    [m] = tables.motion_figures(_sweep_rows())
    assert m["unhealthy"] == 1 and m["points"] == 7
    assert m["delay_ms"] == pytest.approx(10.0, rel=1e-6)  # lag = 360° f τ below 7 Hz
    assert m["peak_db"] == 2.0 and m["peak_hz"] == 7.0
    assert 8.0 < m["bandwidth_hz"] < 10.0  # between +1 dB at 8 Hz and −4 dB at 10 Hz
    assert m["f90_hz"] is None  # 36° at 10 Hz: never 90° in the range
