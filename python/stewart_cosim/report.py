"""The report: markdown page, PNG figures (Fig. 4-like, Bode), CSV tables."""

from __future__ import annotations

import csv
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import controllers  # noqa: E402
from . import report_figures as F  # noqa: E402
from .experiments import DOFS, PAPER, PAPER_MAXIMA  # noqa: E402
from .metrics import ANGULAR, LINEAR  # noqa: E402

# Every controller (controllers.py: the FMUs with the controllers' interface), in its
# order, with its colour.
COLORS = controllers.colors(controllers.names(strict=False))


def colors_of(names) -> dict:
    """{controller: colour} of the controllers in `names` (a run's, with a user's own
    controllers after the project's, each with the next free colour), in that order."""
    names = set(names)
    known = controllers.run_names()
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
        F.minus_3db(axes[0, j])
        for row in (0, 1):
            F.log_axis(axes[row, j])
        axes[0, j].grid(True, which="both", alpha=0.4)
        axes[1, j].grid(True, which="both", alpha=0.4)
        axes[1, j].set_xlabel("frequency [Hz]")
    axes[0, 0].set_ylabel("amplitude ratio [dB]")
    axes[1, 0].set_ylabel("phase [deg]")
    _legend(axes, fontsize=8)
    fig.suptitle("Frequency response of each DOF (pose / reference), driven alone; "
                 "x = a valve saturated, open circle = no steady state; dashed: −3 dB")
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
    g = r.get("growth", math.nan)
    return bool(g < 1.5 and r["err_rms"] <= abs(r["amplitude"])) if not math.isnan(g) else True


def _steady(r) -> str:
    g = r.get("growth", math.nan)
    if isinstance(g, float) and math.isnan(g):
        return " –"
    lost = r["err_rms"] > abs(r["amplitude"])  # the error exceeds the motion: tracking is lost
    return f" {'yes' if g < 1.5 and not lost else '**no**'} ({g:.2f}{', error > amplitude' if lost else ''})"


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
                  "Amplitude ratio and phase lag of the driven DOF at the drive frequency; steady? = whether the "
                  "joint-space error's RMS over the last period of the window stays below 1.5 × that over its first "
                  "period (in brackets: the ratio; **no** = the oscillation still grows, the loop is unstable "
                  "or limit-cycling, and its gain and lag are not meaningful); coupling = the "
                  "largest RMS motion of another DOF over the driven reference amplitude (angles × R_u = "
                  "0.56 m); tracking error of the driven DOF over the analysis window; time with a valve "
                  "saturated (|spool| ≥ 0.99 or |u| ≥ u_max) over the whole run.", "",
                  "| controller | DOF | ratio [dB] | lag [deg] | coupling [%] (into) | RMS error | peak error | "
                  "leg error RMS [mm] | saturated [s] | steady? |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in single:
            j = DOFS.index(r["dof"])
            s, u = unit(j)
            lines.append(
                f"| {r['controller']} | {r['dof']} | {r['gain_db']:+.2f} | {r['lag_deg']:.1f} | "
                f"{_fmt(100 * r['coupling_max'], '.2f')} ({r['coupling_dof']}) | {s * r['err_rms']:.3f} {u} | "
                f"{s * r['err_peak']:.3f} {u} | {1e3 * r['leg_err_rms']:.3f} | {r['saturation_s']:.3f} |"
                f"{_steady(r)} |")
        lines.append("")
    if both:
        lines += ["### All six DOFs at once", "",
                  "| controller | DOF | ratio [dB] | lag [deg] | RMS error | peak error | steady? |",
                  "|---|---|---|---|---|---|---|"]
        for r in both:
            j = DOFS.index(r["dof"])
            s, u = unit(j)
            lines.append(f"| {r['controller']} | {r['dof']} | {r['gain_db']:+.2f} | {r['lag_deg']:.1f} | "
                         f"{s * r['err_rms']:.3f} {u} | {s * r['err_peak']:.3f} {u} |{_steady(r)} |")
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
    lines = ["| controller | DOF | −3 dB at [Hz] | " + " | ".join(f"{f:g} Hz: dB / lag" for f in pick)
             + " | saturated at [Hz] |", "|---|---|---|" + "---|" * len(pick) + "---|"]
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
            lines.append(f"| {ctrl} | {dof} | {'> %g' % freqs[-1] if bw is None else '%.2g' % bw} | "
                         + " | ".join(cells) + f" | {', '.join(sat) or 'none'} |")
    return "\n".join(lines)
