"""The report: markdown page, PNG figures (Fig. 4-like, Bode), CSV tables."""

from __future__ import annotations

import csv
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..experiments import health  # noqa: E402
from ..experiments.metrics import ANGULAR, LINEAR  # noqa: E402
from ..experiments.protocol import DOFS, PAPER, PAPER_MAXIMA  # noqa: E402
from ..system import controllers, user_controllers  # noqa: E402
from . import figures  # noqa: E402

# Every controller (controllers.py: the FMUs with the controllers' interface), in its
# order, with its colour.
COLORS = controllers.colors(controllers.names(strict=False))


def colors_of(names) -> dict:
    """{controller: colour} of the controllers in `names` (a run's, with a user's own
    controllers after the project's, each with the next free colour), in that order."""
    names = set(names)
    known = user_controllers.run_names()
    ordered = [c for c in known if c in names] + sorted(c for c in names if c not in known)
    return controllers.colors(ordered)



def _legend(axes, **kwargs):
    """Legend on the first panel that has labelled lines (a run may drive one DOF only)."""
    for ax in axes.flat:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(**kwargs)
            return

def unit(j):
    return (1e3, "mm") if j in LINEAR else (180 / math.pi, "deg")


def write_rows(path: pathlib.Path, rows: list[dict]):
    keys = []
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def fig4(results: list[dict], out: pathlib.Path, test: str = "single", last: float = 1.0) -> pathlib.Path:
    """Reference and each controller's response, one panel per DOF (like the paper's Fig. 4).

    test="single": panel j shows the run that drives DOF j alone; "all": the all-six run."""
    fig, axes = plt.subplots(3, 2, figsize=(11, 9))
    colors = colors_of(r["run"]["controller"] for r in results)
    for j, ax in enumerate(axes.T.flatten()):
        scale, u = unit(j)
        ref_drawn = False
        for r in results:
            run = r["run"]
            if "time" not in r:
                continue
            if (test == "single" and run["test"] != DOFS[j]) or (test == "all" and run["test"] != "all"):
                continue
            t = r["time"]
            sel = t >= t[-1] - last
            if not ref_drawn:
                ax.plot(t[sel], scale * r["ref"][sel, j], "k--", lw=1.5, label="reference")
                ref_drawn = True
            ax.plot(t[sel], scale * r["pose"][sel, j], color=colors.get(run["controller"]), lw=1.1,
                    label=run["controller"])
        a, f = PAPER[DOFS[j]]
        lim = 2.0 * a * scale
        lo, hi = ax.get_ylim()
        if lo < -lim or hi > lim:  # a run that lost tracking: keep the reference readable
            ax.set_ylim(-lim, lim)
            ax.text(0.01, 0.02, "some responses off scale", transform=ax.transAxes, fontsize=7, color="gray")
        ax.set_title(f"{DOFS[j]}: {a * scale:.3g} {u}, {f:g} Hz")
        ax.set_ylabel(f"{DOFS[j]} [{u}]")
        ax.grid(True, alpha=0.4)
        if j in (2, 5):
            ax.set_xlabel("time [s]")
    _legend(axes, loc="upper right", fontsize=8)
    what = "each DOF driven alone" if test == "single" else "all six DOFs driven at once"
    fig.suptitle(f"Reference and response, {what} (last {last:g} s of the run)")
    fig.tight_layout()
    path = out / f"fig4_{test}.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def bode(rows: list[dict], out: pathlib.Path) -> pathlib.Path:
    fig, axes = plt.subplots(2, 6, figsize=(18, 6.5), sharex=True)
    COLORS = colors_of(r["controller"] for r in rows)  # noqa: N806 (this figure's)
    for j, dof in enumerate(DOFS):
        for ctrl in COLORS:
            pts = sorted((r["frequency"], r["gain_db"], r["lag_deg"], r["saturation_s"], steady(r)) for r in rows
                         if r["controller"] == ctrl and r["dof"] == dof)
            if not pts:
                continue
            f, g, lag, sat, ok = map(np.array, zip(*pts))
            axes[0, j].semilogx(f, g, "o-", color=COLORS[ctrl], ms=3, label=ctrl)
            axes[1, j].semilogx(f, -lag, "o-", color=COLORS[ctrl], ms=3, label=ctrl)
            s = sat > 0
            if s.any():
                axes[0, j].plot(f[s], g[s], "x", color="k", ms=7)
            bad = ~ok.astype(bool)
            if bad.any():
                for row in (0, 1):
                    y = g if row == 0 else -lag
                    axes[row, j].plot(f[bad], y[bad], "o", mfc="white", mec=COLORS[ctrl], ms=7)
        axes[0, j].set_title(dof)
        figures.minus_3db(axes[0, j])
        for row in (0, 1):
            figures.log_axis(axes[row, j])
        axes[0, j].grid(True, which="both", alpha=0.4)
        axes[1, j].grid(True, which="both", alpha=0.4)
        axes[1, j].set_xlabel("frequency [Hz]")
    axes[0, 0].set_ylabel("amplitude ratio [dB]")
    axes[1, 0].set_ylabel("phase [deg]")
    _legend(axes, fontsize=8)
    fig.suptitle("Frequency response of each DOF (pose / reference), driven alone; "
                 "x = a valve saturated, open circle = not healthy (the report's verdict); dashed: −3 dB")
    fig.tight_layout()
    path = out / "bode.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def _fmt(v, spec=".2f"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return format(v, spec)


def steady(r) -> bool:
    """The run's health verdict (health.py): growth, oscillation, saturation, end stop, peak error."""
    return health.healthy(r)


def _steady(r) -> str:
    return " " + health.cell(r)


def _osc(r) -> str:
    """Narrow oscillation of the pressures (bar RMS at Hz) and of the command (V RMS)."""
    b, v = r.get("osc_bar", math.nan), r.get("osc_V", math.nan)
    if isinstance(b, float) and math.isnan(b):
        return "– | –"
    return f"{b:.2f} @ {r['osc_hz']:.0f} Hz | {v:.2f}"


def maxima(rows: list[dict]) -> dict:
    out = {}
    for ctrl in colors_of(r["controller"] for r in rows):
        single = [r for r in rows if r["controller"] == ctrl and r["kind"] == "paper" and r["test"] != "all"]
        lin = [r for r in single if DOFS.index(r["dof"]) in LINEAR]
        ang = [r for r in single if DOFS.index(r["dof"]) in ANGULAR]
        if not lin or not ang:
            continue
        out[ctrl] = {
            "lag_lin": max(r["lag_deg"] for r in lin), "lag_ang": max(r["lag_deg"] for r in ang),
            "fade_lin": max(-r["gain_db"] for r in lin), "fade_ang": max(-r["gain_db"] for r in ang),
        }
    return out


def protocol_tables(rows: list[dict]) -> str:
    lines = []
    single = [r for r in rows if r["kind"] == "paper" and r["test"] != "all"]
    both = [r for r in rows if r["kind"] == "paper" and r["test"] == "all"]
    m = maxima(rows)
    if m:
        lines += ["### Maxima over the six single-DOF runs, beside the paper's", "",
                  "| controller | lag linear [deg] | lag angular [deg] | fading linear [dB] | fading angular [dB] |",
                  "|---|---|---|---|---|"]
        for ctrl, v in m.items():
            p = PAPER_MAXIMA.get(ctrl)
            cell = lambda k, s=".1f": (f"{v[k]:{s}}" + (f" (paper {p[k]:g})" if p else ""))  # noqa: E731
            lines.append(f"| {ctrl} | {cell('lag_lin')} | {cell('lag_ang')} | {cell('fade_lin', '.2f')} | "
                         f"{cell('fade_ang', '.2f')} |")
        lines.append("")
    if single:
        lines += ["### Each DOF driven alone (MODEL.md section 6)", "",
                  "Amplitude ratio and phase lag of the driven DOF at the drive frequency; healthy? = the verdict "
                  "below (**no**: which figure failed and by how much; its gain and lag are then not the figures "
                  "of a healthy loop); oscillation = the narrow RMS of the chamber pressures above max(15 Hz, 5 × "
                  "drive), worst leg and chamber, at its frequency, and of the valve command (V RMS); coupling = the "
                  "largest RMS motion of another DOF over the driven reference amplitude (angles × R_u = "
                  "0.56 m); tracking error of the driven DOF over the analysis window; time with a valve "
                  "saturated (|spool| ≥ 0.99 or |u| ≥ u_max) over the whole run.", "",
                  health.bounds_text(), "",
                  "| controller | DOF | ratio [dB] | lag [deg] | coupling [%] (into) | RMS error | peak error | "
                  "leg error RMS [mm] | oscillation [bar] | command osc. [V] | saturated [s] | healthy? |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in single:
            j = DOFS.index(r["dof"])
            s, u = unit(j)
            lines.append(
                f"| {r['controller']} | {r['dof']} | {r['gain_db']:+.2f} | {r['lag_deg']:.1f} | "
                f"{_fmt(100 * r['coupling_max'], '.2f')} ({r['coupling_dof']}) | {s * r['err_rms']:.3f} {u} | "
                f"{s * r['err_peak']:.3f} {u} | {1e3 * r['leg_err_rms']:.3f} | {_osc(r)} | {r['saturation_s']:.3f} |"
                f"{_steady(r)} |")
        lines.append("")
    if both:
        lines += ["### All six DOFs at once", "",
                  "| controller | DOF | ratio [dB] | lag [deg] | RMS error | peak error | oscillation [bar] | "
                  "command osc. [V] | healthy? |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in both:
            j = DOFS.index(r["dof"])
            s, u = unit(j)
            lines.append(f"| {r['controller']} | {r['dof']} | {r['gain_db']:+.2f} | {r['lag_deg']:.1f} | "
                         f"{s * r['err_rms']:.3f} {u} | {s * r['err_peak']:.3f} {u} | {_osc(r)} |{_steady(r)} |")
        # One run per controller, so one saturation time each (any valve, the whole run).
        sat = {}
        for r in both:
            sat.setdefault(r["controller"], (r["saturation_s"], r["duration"]))
        lines += ["", "Time with a valve saturated in the all-six run: " + ", ".join(
            f"{c} {v:.3f} s of {d:g} s" for c, (v, d) in sat.items()) + ".", ""]
    return "\n".join(lines)


def _crossing(f, g, level):
    """First frequency where g falls to `level`, interpolated linearly in log f."""
    for i in range(1, len(f)):
        if g[i] <= level < g[i - 1]:
            a = (level - g[i - 1]) / (g[i] - g[i - 1])
            return math.exp(math.log(f[i - 1]) + a * (math.log(f[i]) - math.log(f[i - 1])))
    return f[0] if g and g[0] <= level else None


def sweep_summary(rows: list[dict]) -> str:
    if not rows:
        return ""
    freqs = sorted({r["frequency"] for r in rows})
    pick = [f for f in (1.0, 3.0, 5.0, 10.0) if f in freqs]
    lines = ["| controller | DOF | −3 dB at [Hz] | peak [dB] at [Hz] | " + " | ".join(f"{f:g} Hz: dB / lag" for f in pick)
             + " | saturated at [Hz] |", "|---|---|---|---|" + "---|" * len(pick) + "---|"]
    unhealthy = []
    for ctrl in colors_of(r["controller"] for r in rows):
        for dof in DOFS:
            rs = sorted((r for r in rows if r["controller"] == ctrl and r["dof"] == dof), key=lambda r: r["frequency"])
            if not rs:
                continue
            bw = _crossing([r["frequency"] for r in rs], [r["gain_db"] for r in rs], -3.0)
            cells = []
            for f in pick:
                r = next(r for r in rs if r["frequency"] == f)
                cells.append(f"{r['gain_db']:+.2f} / {r['lag_deg']:.0f}°")
            sat = [f"{r['frequency']:g}" for r in rs if r["saturation_s"] > 0]
            pk = max(rs, key=lambda r: r["gain_db"])
            lines.append(f"| {ctrl} | {dof} | {'> %g' % freqs[-1] if bw is None else '%.2g' % bw} | "
                         f"{pk['gain_db']:+.2f} at {pk['frequency']:g} | "
                         + " | ".join(cells) + f" | {', '.join(sat) or 'none'} |")
            unhealthy += [r for r in rs if not steady(r)]
    lines += ["", f"Unhealthy sweep points ({len(unhealthy)} of {len(rows)}; the verdict of the protocol's tables):", ""]
    if unhealthy:
        lines += ["| controller | DOF | frequency [Hz] | dB / lag | what failed |", "|---|---|---|---|---|"]
        for r in unhealthy:
            lines.append(f"| {r['controller']} | {r['dof']} | {r['frequency']:g} | {r['gain_db']:+.2f} / "
                         f"{r['lag_deg']:.0f}° | {'; '.join(health.failures(r))} |")
    else:
        lines.append("none.")
    return "\n".join(lines)


def motion_figures(rows: list[dict]) -> list[dict]:
    """The figures a motion-platform engineer reads off a DOF's frequency response (as in
    ICAO 9625's objective motion cueing test, FAA Part 60's motion frequency response), from
    the healthy sweep points of each controller and DOF: the −3 dB bandwidth (the first
    frequency where the amplitude ratio falls to −3 dB, pose over reference), the
    frequency where the phase lag reaches 90°, the equivalent transport delay (least-squares
    slope of lag = 360° f τ over the points below the first resonance: below the peak's
    frequency when the gain peaks above the lowest point, else below the −3 dB bandwidth or
    all points), the peak gain and its frequency. Crossings are interpolated in log f; None
    = beyond the swept range."""
    out = []
    for ctrl in colors_of(r["controller"] for r in rows):
        for dof in DOFS:
            rs = sorted((r for r in rows if r["controller"] == ctrl and r["dof"] == dof and steady(r)),
                        key=lambda r: r["frequency"])
            if len(rs) < 2:
                continue
            f = [r["frequency"] for r in rs]
            g = [r["gain_db"] for r in rs]
            lag = [r["lag_deg"] for r in rs]
            bw = _crossing(f, g, -3.0)
            f90 = _crossing(f, [-x for x in lag], -90.0)
            k = int(np.argmax(g))
            if k > 0 and g[k] > g[0] + 0.1:
                below = [i for i in range(len(f)) if f[i] < f[k]]
            else:
                below = [i for i in range(len(f)) if bw is None or f[i] <= bw]
            below = below if len(below) >= 2 else list(range(min(2, len(f))))
            fs = np.array([f[i] for i in below])
            ls = np.array([lag[i] for i in below])
            tau = float(np.sum(ls * fs) / (360.0 * np.sum(fs**2)))
            out.append(dict(controller=ctrl, dof=dof, bandwidth_hz=bw, f90_hz=f90, delay_ms=1e3 * tau,
                            peak_db=g[k], peak_hz=f[k], f_max=f[-1], points=len(rs),
                            unhealthy=sum(1 for r in rows if r["controller"] == ctrl and r["dof"] == dof) - len(rs)))
    return out


def motion_table(rows: list[dict]) -> str:
    figs = motion_figures(rows)
    if not figs:
        return ""
    lines = ["| controller | DOF | −3 dB bandwidth [Hz] | 90° lag at [Hz] | equivalent delay [ms] | peak gain [dB] at [Hz] "
             "| unhealthy points left out |", "|---|---|---|---|---|---|---|"]
    for m in figs:
        beyond = f"> {m['f_max']:g}"
        lines.append(f"| {m['controller']} | {m['dof']} | {beyond if m['bandwidth_hz'] is None else '%.2f' % m['bandwidth_hz']} | "
                     f"{beyond if m['f90_hz'] is None else '%.2f' % m['f90_hz']} | {m['delay_ms']:.1f} | "
                     f"{m['peak_db']:+.2f} at {m['peak_hz']:g} | {m['unhealthy']} |")
    return "\n".join(lines)
