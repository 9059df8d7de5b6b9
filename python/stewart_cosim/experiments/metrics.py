"""Metrics of one run: gain and phase at the drive frequency, coupling, errors, saturation.

All functions take plain numpy arrays (time in s, signals in SI units), so they are
tested on synthetic sinusoids with a known lag and gain.

Conventions:
- phase lag is positive when the response is behind the reference, in degrees, wrapped
  to (-180, 180];
- amplitude ratio in dB is 20·log10(|Y| / |R|) at the drive frequency (negative =
  fading; the paper's "amplitude fading" is its negative);
- the DFT is evaluated at the drive frequency over the largest whole number of periods
  that fits in the analysis window and is a whole number of samples (2 s is a common
  period of all six of the paper's frequencies); the window ends at the end of the run,
  so the start transient and the Trajectory's fade-in (`ramp_time`) stay outside it.
  src/analysis.rs uses the same window (docs/MODEL.md §6); both test suites check it on
  one signal.
"""

from __future__ import annotations

import math

import numpy as np

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
LINEAR = (0, 1, 2)
ANGULAR = (3, 4, 5)


def whole_period_window(t: np.ndarray, frequency: float, t_start: float, max_periods: int | None = None) -> slice:
    """The sample slice of the last whole number of periods of `frequency` in [t_start, t_end].

    The window is [t_end - p/f, t_end) with the largest p periods that fit; p/f must be a
    whole number of samples (within 1e-6 of a sample), else p is lowered until it is."""
    h = float(t[1] - t[0])
    n_total = len(t)
    avail = t[-1] - t_start + h  # samples in [t_start, t_end]
    p = int(math.floor(avail * frequency + 1e-9))
    if max_periods:
        p = min(p, max_periods)
    while p >= 1:
        n = p / frequency / h
        if abs(n - round(n)) < 1e-6:
            n = int(round(n))
            return slice(n_total - n, n_total)
        p -= 1
    raise ValueError(
        f"no whole number of periods of {frequency} Hz is a whole number of {h} s samples in the last {avail:.3f} s"
    )


def phasor(x: np.ndarray, t: np.ndarray, frequency: float) -> complex:
    """Complex amplitude of x at `frequency` (DFT over the given samples, whole periods):
    x ≈ Re(X·e^{i2πft}) = |X| cos(2πft + arg X)."""
    return complex(2.0 / len(x) * np.sum(x * np.exp(-2j * math.pi * frequency * t)))


def gain_phase(reference: np.ndarray, response: np.ndarray, t: np.ndarray, frequency: float, window: slice):
    """(amplitude ratio in dB, phase lag in degrees) of `response` against `reference`."""
    r = phasor(reference[window], t[window], frequency)
    y = phasor(response[window], t[window], frequency)
    if abs(r) == 0:
        raise ValueError("the reference has no component at the drive frequency")
    ratio = y / r
    lag = -math.degrees(math.atan2(ratio.imag, ratio.real))
    if lag <= -180.0:
        lag += 360.0
    return 20.0 * math.log10(abs(ratio)) if abs(ratio) > 0 else -math.inf, lag


def coupling(pose: np.ndarray, driven: int, reference_amplitude: float, window: slice, home=None,
             length_scale: float = 0.56) -> np.ndarray:
    """Motion leaking into the other DOFs: RMS (about the home pose) of each DOF over the
    window, relative to the driven DOF's reference amplitude.

    Angles and lengths are put on one scale by `length_scale` (m per rad; default the
    upper joint radius R_u = 0.56 m, so 1 mrad of roll reads as 0.56 mm at the joints):
    a rotation leak is converted to length when the driven DOF is linear, a translation
    leak to angle when it is angular. Returns six ratios; the driven one is NaN."""
    pose = np.asarray(pose)
    home = np.zeros(pose.shape[1]) if home is None else np.asarray(home)
    rms = np.sqrt(np.mean((pose[window] - home) ** 2, axis=0))
    out = np.full(pose.shape[1], np.nan)
    for j in range(pose.shape[1]):
        if j == driven:
            continue
        value = rms[j]
        if (driven in LINEAR) and (j in ANGULAR):
            value = value * length_scale
        elif (driven in ANGULAR) and (j in LINEAR):
            value = value / length_scale
        out[j] = value / abs(reference_amplitude)
    return out


def rms_coupling(pose: np.ndarray, window: slice, home=None) -> np.ndarray:
    """RMS of each DOF about home over the window (m or rad)."""
    home = np.zeros(pose.shape[1]) if home is None else np.asarray(home)
    return np.sqrt(np.mean((np.asarray(pose)[window] - home) ** 2, axis=0))


def tracking_error(reference: np.ndarray, response: np.ndarray, window: slice) -> tuple[float, float]:
    """(RMS, peak |error|) of reference − response over the window."""
    e = np.asarray(reference)[window] - np.asarray(response)[window]
    return float(np.sqrt(np.mean(e**2))), float(np.max(np.abs(e)))


def saturation_time(spool: np.ndarray, u: np.ndarray, h: float, u_max: float = 10.0,
                    spool_limit: float = 0.99) -> tuple[float, np.ndarray]:
    """Time any valve is saturated (|spool| ≥ 0.99 or |u| ≥ u_max), and the time of each.

    `spool` and `u` are (n, 6); sample k counts for h seconds (the hold interval)."""
    sat = (np.abs(np.asarray(spool)) >= spool_limit) | (np.abs(np.asarray(u)) >= u_max * (1 - 1e-12))
    return float(np.count_nonzero(sat.any(axis=1)) * h), sat.sum(axis=0) * h


def growth(error: np.ndarray, t: np.ndarray, frequency: float, window: slice) -> float:
    """RMS of `error` (n, k) over the last period of the window over its RMS over the
    first period: ≈ 1 in a periodic steady state, > 1 while an oscillation grows (an
    unstable loop), < 1 while a transient still decays."""
    h = float(t[1] - t[0])
    n = int(round(1.0 / (frequency * h)))
    e = np.asarray(error)[window]
    if e.ndim == 1:
        e = e[:, None]
    if len(e) < 2 * n:
        return math.nan
    first = np.sqrt(np.mean(e[:n] ** 2))
    last = np.sqrt(np.mean(e[-n:] ** 2))
    return float(last / first) if first > 0 else (math.inf if last > 0 else 1.0)
