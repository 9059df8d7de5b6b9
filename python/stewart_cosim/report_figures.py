"""The report's figures beyond the tables: captions, the paper's maxima beside the
measured ones with a discussion of each gap, the header and the Bode plot's axes.

Kept apart from report.py (its tables) so that the two grow independently.
"""

from __future__ import annotations

import datetime
import math
import os
import pathlib
import platform
import shlex
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator  # noqa: E402

from .experiments import DOFS, PAPER_MAXIMA  # noqa: E402
from .metrics import LINEAR  # noqa: E402

METRICS = (("lag_lin", "phase lag, linear DOFs", "deg"), ("lag_ang", "phase lag, angular DOFs", "deg"),
           ("fade_lin", "fading, linear DOFs", "dB"), ("fade_ang", "fading, angular DOFs", "dB"))


class Figures:
    """Numbers the figures of one report in the order they are placed."""

    def __init__(self):
        self.n = 0

    def __call__(self, path: pathlib.Path, caption: str, folder: str = "") -> str:
        """The markdown of one figure: the image (its alt text the caption's first
        sentence) and its numbered caption under it."""
        self.n += 1
        alt = caption.split(". ")[0].rstrip(".")
        return f"![{alt}]({folder}{pathlib.Path(path).name})\n\n*Figure {self.n}. {caption}*\n"


# ------------------------------------------------------------------------- header


def _git(*args) -> str | None:
    try:
        return subprocess.run(["git", *args], capture_output=True, text=True, check=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None


def _cpu() -> str:
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def header(argv: list[str]) -> str:
    """Exact command, UTC date, commit (with "+ changes" when the work tree differs) and machine."""
    cmd = " ".join(shlex.quote(a) for a in ["stewart-cosim", *argv])
    defaults = "" if argv else " (no options: every controller, the seven tests, the sweep, the study's defaults)"
    commit = _git("rev-parse", "--short=12", "HEAD")
    dirty = _git("status", "--porcelain", "--untracked-files=no")
    rev = f"`{commit}`{' + uncommitted changes' if dirty else ''}" if commit else "not a git checkout"
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    machine = (f"{platform.node() or 'this machine'}: {_cpu()}, {os.cpu_count()} cores, "
               f"{platform.system()} {platform.release()}, Python {platform.python_version()}")
    return "\n".join([f"Command: `{cmd}`{defaults}  ", f"Date: {now}  ", f"Commit: {rev}  ", f"Machine: {machine}"])


# ----------------------------------------------------------------- paper vs measured


def paper_vs_measured(maxima: dict, colors: dict, out: pathlib.Path) -> pathlib.Path | None:
    """Bars of the measured maxima of each controller beside the paper's (hatched), one
    panel per metric (lag and fading, linear and angular)."""
    ctrls = [c for c in maxima if c in PAPER_MAXIMA] + [c for c in maxima if c not in PAPER_MAXIMA]
    if not ctrls:
        return None
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.6))
    for ax, (key, title, unit) in zip(axes, METRICS):
        for i, c in enumerate(ctrls):
            m = maxima[c][key]
            ax.bar(i - 0.19, m, 0.38, color=colors.get(c, "gray"), label="measured" if i == 0 else None)
            ax.text(i - 0.19, m, f"{m:.3g}", ha="center", va="bottom", fontsize=7)
            p = PAPER_MAXIMA.get(c, {}).get(key)
            if p is not None:
                ax.bar(i + 0.19, p, 0.38, color="white", edgecolor=colors.get(c, "gray"), hatch="///",
                       label="paper" if i == 0 else None)
                ax.text(i + 0.19, p, f"{p:.3g}", ha="center", va="bottom", fontsize=7)
        ax.set_xticks(range(len(ctrls)), ctrls)
        ax.set_title(title, fontsize=10)
        ax.set_ylabel(f"largest over the tests [{unit}]")
        ax.grid(True, axis="y", alpha=0.4)
        ax.margins(y=0.15)
    axes[0].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    path = out / "paper_vs_measured.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


# Why each kind of gap likely arises; a sentence per (metric family, sign of the gap).
_CAUSES = {
    ("fade", +1): "more fading than the paper: the modelled servo valve's second-order spool (ω_v = 2π·80 rad/s, "
                  "ζ_v = 0.7) adds amplitude loss the paper's linear valve law (eq 21, no spool dynamics) has not",
    ("fade", -1): "less fading than the paper: the simulated loop has no measurement filter or transport delay, and "
                  "the controller's model of the plant matches the plant it drives",
    ("lag", +1): "more lag than the paper: the spool's lag at the drive frequency adds to the loop's, and the "
                 "friction of the model's cylinders (Stribeck, 150–250 N) is met without compensation",
    ("lag", -1): "less lag than the paper: no sensor delay or noise filter in the loop, a 1 ms Gauss–Seidel step with "
                 "no extra delay, and a plant identical to the controller's model (the paper ran a test rig)",
}


def _worst(rows: list[dict], ctrl: str, key: str) -> dict | None:
    lin = key.endswith("lin")
    single = [r for r in rows if r["controller"] == ctrl and r["kind"] == "paper" and r["test"] != "all"
              and (DOFS.index(r["dof"]) in LINEAR) == lin]
    if not single:
        return None
    metric = (lambda r: -r["gain_db"]) if key.startswith("fade") else (lambda r: r["lag_deg"])
    return max(single, key=metric)


def gap_discussion(rows: list[dict], maxima: dict, checks: dict | None = None) -> str:
    """A line per gap to the paper: measured, paper, which test sets the maximum, the
    likely cause and, where a check run was made, what it found."""
    lines = []
    for ctrl, m in maxima.items():
        p = PAPER_MAXIMA.get(ctrl)
        if not p:
            continue
        for key, title, unit in METRICS:
            d = m[key] - p[key]
            r = _worst(rows, ctrl, key)
            where = f" (set by {r['dof']})" if r else ""
            close = abs(d) <= 0.15 * max(abs(p[key]), 1e-9)
            cause = "within 15 % of the paper" if close else _CAUSES[(key[:4] if key.startswith("fade") else "lag",
                                                                       1 if d > 0 else -1)]
            line = (f"- **{ctrl}, {title}**: {m[key]:.3g} {unit}{where} against the paper's {p[key]:g} {unit} "
                    f"({d:+.3g} {unit}): {cause}.")
            check = (checks or {}).get((ctrl, key))
            if check:
                line += " " + check
            lines.append(line)
    return "\n".join(lines)


def valve_checks(rows: list[dict], maxima: dict, factor: float = 5.0) -> dict:
    """The check of the valve-bandwidth explanation: each paper controller's worst
    fading test run again with ω_v × `factor` (a spool nearly as fast as eq 21's ideal
    valve). {(controller, metric): sentence}."""
    from . import experiments as X
    from .ssp import build_ssp

    out = {}
    for ctrl in maxima:
        if ctrl not in PAPER_MAXIMA:
            continue
        for key in ("fade_lin", "fade_ang"):
            r = _worst(rows, ctrl, key)
            if r is None:
                continue
            build_ssp(ctrl)
            omega = 2 * math.pi * 80 * factor
            run = X.single(ctrl, r["dof"], duration=r["duration"], keep=False,
                           parameters={"platform": {"omega_v": omega}})
            fast = X.run_one(run)["rows"][0]
            out[(ctrl, key)] = (f"Check: {r['dof']} again with a {factor:g}× faster valve (ω_v = 2π·{80 * factor:g} "
                                f"rad/s): fading {-fast['gain_db']:.2f} dB (was {-r['gain_db']:.2f}), lag "
                                f"{fast['lag_deg']:.1f}° (was {r['lag_deg']:.1f}°).")
            lag_key = "lag_lin" if key == "fade_lin" else "lag_ang"
            if _worst(rows, ctrl, lag_key) is not None and _worst(rows, ctrl, lag_key)["dof"] == r["dof"]:
                out[(ctrl, lag_key)] = f"Check: the same run with the faster valve lags {fast['lag_deg']:.1f}°."
    return out


# ---------------------------------------------------------------------- Bode axes


def log_axis(ax):
    """Frequency ticks at 1, 2, 5 × 10^k, each labelled (not only the decades)."""
    ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_minor_locator(LogLocator(base=10, subs=(3.0, 4.0, 6.0, 7.0, 8.0, 9.0)))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: ""))


def minus_3db(ax):
    ax.axhline(-3.0, color="0.3", ls="--", lw=0.9)
    ax.text(1.0, -3.0, "−3 dB", transform=ax.get_yaxis_transform(), ha="right", va="bottom", fontsize=7, color="0.3")
