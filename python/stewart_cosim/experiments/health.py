"""The health verdict of one run: is its gain and lag a figure of a healthy loop?

A run's amplitude ratio and phase lag at the drive frequency say nothing of what else the
loop does. A run is *healthy* only when each of these figures is inside its bound
(`BOUNDS`); every table of the protocol, the sweep, the study and the tuning, and the 3D
view, takes its verdict from `verdict` here:

- growth: the joint-space error's RMS over the last period of the analysis window over
  that of its first period (`metrics.growth`): > 1.5 while an oscillation still grows;
- oscillation: a sustained *narrow* oscillation of the chamber pressures (bar) and of the
  valve command (V) above `max(15 Hz, 5 × the drive frequency)`: the RMS within ±2 Hz of
  the largest spectral peak above that floor, worst over the six legs and both chambers,
  with its frequency. A limit cycle puts its power into one line; the pressure transients
  of friction reversals (twice a period, every controller) are short and spread their
  power over the whole band, so their narrow RMS stays small although their broad RMS
  (everything above the floor, also reported) does not. The floor stays above the drive's
  low harmonics (the load pressure follows the drive and its distortion). The drive's
  harmonics up to the `FORCED_HARMONICS`th are fitted out (least squares) first: a run is
  periodic with its drive, and where a harmonic meets a lightly damped oil-column mode
  (roll's ≈ 16–22 Hz: the 7th harmonic of a 3 Hz roll) the friction reversals ring it
  into one narrow harmonic line, the forced response of every law, not a limit cycle of
  one. Their largest line is reported beside (`osc_harmonic_bar`, `osc_harmonic_hz`), not
  bounded; a limit cycle is not locked to a low harmonic and stays;
- saturation: the fraction of the analysis window with any valve saturated (`|spool| ≥
  0.99` or `|u| ≥ u_max`, as `metrics.saturation_time` counts it);
- end stop: the fraction of the analysis window with any piston in an end stop (`x = l −
  (l0 − S/2)` outside `[0, S]`, where the plant's cushion acts);
- peak error: the driven DOF's peak tracking error over its amplitude.

The spectrum: over the analysis window, a cubic trend removed, a Hann window, one-sided,
scaled so that the sum over all bins is the mean square (Parseval).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

FLOOR_HZ = 15.0  # the oscillation band starts at max(FLOOR_HZ, DRIVE_MULTIPLE × drive)
DRIVE_MULTIPLE = 5.0
HALF_BAND_HZ = 2.0  # the narrow band: ± this around the largest peak
# The drive's harmonics up to this order are its forced response, not an oscillation of the
# loop: they are fitted out before the narrow line is sought (and reported on their own).
FORCED_HARMONICS = 10
BAR = 1e5  # Pa

# The bounds of a healthy run, and why (the report prints them with `bounds_text`).
BOUNDS = {
    # The error still grows by half over the window: not a steady state.
    "growth": 1.5,
    # 1 bar RMS in one line: ≈ 1 % of the supply pressure as a sustained ripple; every
    # friction-reversal transient of the three laws on the nominal plant stays below it,
    # a limit cycle of the pressure loop (TFL's was 11 bar) does not.
    "oscillation_bar": 1.0,
    # 0.5 V RMS in one line: 5 % of the valve's full command, a spool that buzzes.
    "oscillation_V": 0.5,
    # A valve saturated for more than 5 % of the window: the law no longer sets the flow.
    "saturation": 0.05,
    # Any piston in its end stop in the window: the cushion, not the law, stops the leg.
    "end_stop": 0.0,
    # The peak error exceeds the motion itself; or, where the phase lag alone makes the
    # first-harmonic error larger than the motion (a sweep beyond the bandwidth), exceeds
    # 1.25 × that harmonic error (something beyond the lag: a spike, a slip).
    "peak_error": 1.0,
    "peak_over_harmonic": 1.25,
}


@dataclass
class Line:
    """A narrow oscillation: RMS in the band around the peak, its frequency, the broad RMS
    above the floor, and which channel (leg index 0..5, chamber or command) it is."""

    rms: float
    frequency: float
    broad: float
    channel: str


def floor_frequency(drive: float) -> float:
    return max(FLOOR_HZ, DRIVE_MULTIPLE * drive)


def spectrum(x: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """(frequencies, mean-square per bin) of x after a cubic trend is removed (Hann window)."""
    x = np.asarray(x, float)
    n = len(x)
    t = np.arange(n) * h
    s = (t - t.mean()) / (t.std() or 1.0)
    x = x - np.polyval(np.polyfit(s, x, 3), s)
    w = np.hanning(n)
    X = np.fft.rfft(x * w)
    p = np.abs(X) ** 2 / (n * np.sum(w**2))
    p[1:] *= 2.0  # one-sided
    if n % 2 == 0:
        p[-1] /= 2.0
    return np.fft.rfftfreq(n, h), p


def forced_part(x: np.ndarray, h: float, drive: float, orders: int = FORCED_HARMONICS) -> np.ndarray:
    """The least-squares fit to x of the drive's harmonics 1..`orders` (and a constant):
    the run's periodic, forced response at those harmonics."""
    x = np.asarray(x, float)
    if not drive > 0 or len(x) < 2 * orders + 2:
        return np.zeros_like(x)
    w = 2 * math.pi * drive * np.arange(len(x)) * h
    k = np.arange(1, orders + 1)
    basis = np.column_stack([np.ones_like(w), np.cos(np.outer(w, k)), np.sin(np.outer(w, k))])
    coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
    return basis @ coef - coef[0]


def narrow_line(x: np.ndarray, h: float, floor: float, half_band: float = HALF_BAND_HZ) -> tuple[float, float, float]:
    """(narrow RMS, its peak's frequency, broad RMS) of x above `floor` Hz."""
    f, p = spectrum(x, h)
    # Strictly above the floor: beyond the Hann window's main lobe (±2 bins) around it, so a
    # drive harmonic at the floor itself (the 5th) does not count.
    above = f > floor + 2.0 / (len(x) * h)
    if not above.any() or len(x) < 8:
        return 0.0, math.nan, 0.0
    broad = math.sqrt(float(p[above].sum()))
    k = int(np.flatnonzero(above)[np.argmax(p[above])])
    band = above & (np.abs(f - f[k]) <= half_band)
    return math.sqrt(float(p[band].sum())), float(f[k]), broad


def worst_line(channels: dict[str, np.ndarray], h: float, floor: float, drive: float = 0.0) -> tuple[Line, Line]:
    """The worst narrow line over named channels (each (n, 6): one column per leg) once the
    drive's low harmonics are fitted out, and the worst narrow line of those harmonics;
    the broad RMS of both is the worst channel's, of the whole signal above the floor."""
    best, forced = Line(0.0, math.nan, 0.0, ""), Line(0.0, math.nan, 0.0, "")
    broadest = 0.0
    for name, block in channels.items():
        block = np.asarray(block)
        for i in range(block.shape[1]):
            harmonic = forced_part(block[:, i], h, drive)
            rms, fk, _ = narrow_line(block[:, i] - harmonic, h, floor)
            broadest = max(broadest, narrow_line(block[:, i], h, floor)[2])
            if rms > best.rms:
                best = Line(rms, fk, 0.0, f"{name}[{i + 1}]")
            rms, fk, _ = narrow_line(harmonic, h, floor)
            if rms > forced.rms:
                forced = Line(rms, fk, 0.0, f"{name}[{i + 1}]")
    best.broad = forced.broad = broadest
    return best, forced


def in_end_stop(length: np.ndarray, l0: float, stroke: float) -> np.ndarray:
    """(n,) any piston outside [0, S] (x = l − (l0 − S/2))."""
    x = np.asarray(length) - (l0 - 0.5 * stroke)
    return ((x < 0.0) | (x > stroke)).any(axis=1)


def saturated(spool: np.ndarray, u: np.ndarray, u_max: float, spool_limit: float = 0.99) -> np.ndarray:
    """(n,) any valve saturated, as `metrics.saturation_time` counts it."""
    return ((np.abs(np.asarray(spool)) >= spool_limit) | (np.abs(np.asarray(u)) >= u_max * (1 - 1e-12))).any(axis=1)


def harmonic_error(gain_db: float, lag_deg: float) -> float:
    """|1 − G e^{−jφ}|: the first harmonic's error over the amplitude."""
    g = 10.0 ** (gain_db / 20.0)
    phi = math.radians(lag_deg)
    return math.hypot(1.0 - g * math.cos(phi), g * math.sin(phi))


def figures(*, h: float, drive: float, p_a=None, p_b=None, u=None, spool=None, u_max: float = 10.0,
            length=None, l0: float | None = None, stroke: float | None = None) -> dict:
    """The signal figures of one run over its analysis window (every array already cut to
    it, (n, 6)): oscillation of the pressures and of the command, saturation and end-stop
    fractions. Missing signals give NaN figures (not judged)."""
    floor = floor_frequency(drive)
    out = {"osc_floor_hz": floor}
    if p_a is not None and p_b is not None:
        line, forced = worst_line({"pA": np.asarray(p_a) / BAR, "pB": np.asarray(p_b) / BAR}, h, floor, drive)
        out.update(osc_bar=line.rms, osc_hz=line.frequency, osc_broad_bar=line.broad,
                   osc_channel=line.channel, osc_harmonic_bar=forced.rms, osc_harmonic_hz=forced.frequency)
    else:
        out.update(osc_bar=math.nan, osc_hz=math.nan, osc_broad_bar=math.nan, osc_channel="",
                   osc_harmonic_bar=math.nan, osc_harmonic_hz=math.nan)
    if u is not None:
        line, _ = worst_line({"u": u}, h, floor, drive)
        out.update(osc_V=line.rms, osc_V_hz=line.frequency, osc_broad_V=line.broad)
    else:
        out.update(osc_V=math.nan, osc_V_hz=math.nan, osc_broad_V=math.nan)
    if u is not None:
        sp = spool if spool is not None else np.zeros_like(np.asarray(u))
        out["sat_frac_window"] = float(np.mean(saturated(sp, u, u_max)))
    else:
        out["sat_frac_window"] = math.nan
    if length is not None and l0 is not None and stroke is not None:
        out["stop_frac_window"] = float(np.mean(in_end_stop(length, l0, stroke)))
    else:
        out["stop_frac_window"] = math.nan
    return out


def _bad(value, bound) -> bool:
    return isinstance(value, (int, float)) and not math.isnan(value) and value > bound


def failures(r: dict) -> list[str]:
    """What failed in a row with the figures above (and growth, err_rms, err_peak, amplitude,
    gain_db, lag_deg), each as a short human string naming the figure and its bound."""
    b = BOUNDS
    out = []
    g = r.get("growth", math.nan)
    if _bad(g, b["growth"]):
        out.append(f"growth {g:.2f} > {b['growth']:g}")
    amp = abs(r.get("amplitude", 0.0) or 0.0)
    if amp > 0 and _bad(r.get("err_rms", math.nan), amp):
        out.append(f"RMS error {r['err_rms'] / amp:.2f} × amplitude > 1")
    if _bad(r.get("osc_bar", math.nan), b["oscillation_bar"]):
        out.append(f"oscillation {r['osc_bar']:.1f} bar RMS at {r['osc_hz']:.0f} Hz > {b['oscillation_bar']:g} bar")
    if _bad(r.get("osc_V", math.nan), b["oscillation_V"]):
        out.append(f"valve command {r['osc_V']:.2f} V RMS at {r['osc_V_hz']:.0f} Hz > {b['oscillation_V']:g} V")
    if _bad(r.get("sat_frac_window", math.nan), b["saturation"]):
        out.append(f"saturated {100 * r['sat_frac_window']:.0f} % of the window > {100 * b['saturation']:g} %")
    if _bad(r.get("stop_frac_window", math.nan), b["end_stop"]):
        out.append(f"end stop {100 * r['stop_frac_window']:.1f} % of the window > 0")
    if amp > 0 and not math.isnan(r.get("err_peak", math.nan)):
        peak = r["err_peak"] / amp
        limit = b["peak_error"]
        if "gain_db" in r and "lag_deg" in r and not math.isnan(r["gain_db"]):
            limit = max(limit, b["peak_over_harmonic"] * harmonic_error(r["gain_db"], r["lag_deg"]))
        if peak > limit:
            out.append(f"peak error {peak:.2f} × amplitude > {limit:.2f}")
    return out


def verdict(r: dict) -> dict:
    """{"healthy": bool, "failures": [...]} of a row (the view's payload, the tables' cell)."""
    f = failures(r)
    return {"healthy": not f, "failures": f}


def run_verdict(rows: list[dict]) -> dict:
    """The verdict of a run from its rows (one per analysed DOF; the all-six run has six):
    healthy when every row is; the failures of all rows, each once, in order."""
    out: list[str] = []
    for r in rows:
        for f in failures(r):
            tagged = f if len(rows) == 1 else f"{r.get('dof', '')}: {f}"
            # A run-wide figure (oscillation, saturation, end stop) fails on every row: once.
            if any(f.startswith(w) for w in ("oscillation", "valve command", "saturated", "end stop")):
                tagged = f
            if tagged not in out:
                out.append(tagged)
    return {"healthy": not out, "failures": out}


def healthy(r: dict) -> bool:
    """A row's verdict; rows without the figures (older files) fall back to growth alone."""
    if "healthy" in r and isinstance(r["healthy"], (bool, np.bool_)):
        return bool(r["healthy"])
    return not failures(r)


def cell(r: dict) -> str:
    """The verdict as a table cell: "yes", or "**no**: what failed"."""
    f = failures(r)
    return "yes" if not f else "**no**: " + "; ".join(f)


def bounds_text() -> str:
    b = BOUNDS
    return (
        f"A run is *healthy* when: the joint-space error's growth over the window is ≤ {b['growth']:g} and its "
        f"RMS ≤ the amplitude; the narrow oscillation of the chamber pressures (RMS within ±{HALF_BAND_HZ:g} Hz "
        f"of the largest spectral peak above max({FLOOR_HZ:g} Hz, {DRIVE_MULTIPLE:g} × the drive frequency), "
        f"worst leg and chamber, cubic trend removed, the drive's harmonics up to the {FORCED_HARMONICS}th fitted "
        f"out first as its forced response, Hann window) is ≤ {b['oscillation_bar']:g} bar RMS "
        f"(≈ 1 % of the supply pressure; the friction-reversal transients every law has spread over the band "
        f"and stay below it) and that of the valve command ≤ {b['oscillation_V']:g} V RMS (5 % of full "
        f"command); a valve is saturated ≤ {100 * b['saturation']:g} % of the analysis window (beyond, the "
        f"valve and not the law sets the flow); no piston touches an end stop in the window; the peak error "
        f"is ≤ the amplitude (or ≤ {b['peak_over_harmonic']:g} × the first-harmonic error |1 − G e^(−jφ)| "
        f"where the lag alone makes that larger, beyond the bandwidth)."
    )
