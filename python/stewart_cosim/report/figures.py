"""The report's figures beyond the tables: captions, the paper's maxima beside the
measured ones with a discussion of each gap, the header and the Bode plot's axes.

Kept apart from tables.py so that the two grow independently.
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

from ..experiments.metrics import LINEAR  # noqa: E402
from ..experiments.protocol import DOFS, PAPER_MAXIMA  # noqa: E402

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
    axes[-1].legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    path = out / "paper_vs_measured.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


# Why each kind of gap likely arises, and the run that tests it: (metric family, sign of
# the gap) -> (cause, check). A check is a change to the worst test's run.
_CAUSES = {
    ("fade", +1): "more fading than the paper; candidates: the modelled servo valve's second-order spool "
                  "(ω_v = 2π·80 rad/s, ζ_v = 0.7; the paper's valve law, eq 21, has no spool dynamics), or the "
                  "proportional loop's bandwidth (the valve–cylinder is a velocity source, so a P loop's bandwidth "
                  "is about K_p·k_q/A1, and the drive frequency nears it)",
    ("lag", +1): "more lag than the paper; candidates: the spool's own lag, or the P loop's bandwidth as for the "
                 "fading (a first-order loop lags atan(f/f_bw))",
    ("fade", -1): "less fading than the paper: the simulated loop has no sensor filter or transport delay, and the "
                  "controller's model of the plant is the plant it drives (the paper ran a test rig)",
    ("lag", -1): "less lag than the paper: no sensor filter or transport delay in the loop (a 1 ms Gauss–Seidel "
                 "step), and the controller's model of the plant is the plant it drives (the paper ran a test rig)",
}
VALVE_FACTOR = 5.0  # the valve check's ω_v multiplier


def _family(key: str) -> str:
    return "fade" if key.startswith("fade") else "lag"


def _value(row: dict, key: str) -> float:
    return -row["gain_db"] if key.startswith("fade") else row["lag_deg"]


def _worst(rows: list[dict], ctrl: str, key: str) -> dict | None:
    lin = key.endswith("lin")
    single = [r for r in rows if r["controller"] == ctrl and r["kind"] == "paper" and r["test"] != "all"
              and (DOFS.index(r["dof"]) in LINEAR) == lin]
    return max(single, key=lambda r: _value(r, key)) if single else None


def gap_checks(rows: list[dict], maxima: dict) -> dict:
    """The runs that test the causes above, on the test that sets each maximum: where the
    model lags or fades more than the paper, the same run with a valve VALVE_FACTOR×
    faster (nearly eq 21's ideal valve); where it does less, the same run through a
    Jacobi master (one more step, 1 ms, of delay on the controller's path).
    {(controller, metric): the check's row}."""
    from ..experiments import protocol
    from ..system.ssp_writer import build_ssp

    done, out = {}, {}
    for ctrl, m in maxima.items():
        p = PAPER_MAXIMA.get(ctrl)
        if not p:
            continue
        for key, _, _ in METRICS:
            r = _worst(rows, ctrl, key)
            if r is None or abs(m[key] - p[key]) <= 0.15 * abs(p[key]):
                continue
            kind = "valve" if m[key] > p[key] else "delay"
            if (ctrl, r["dof"], kind) not in done:
                build_ssp(ctrl)
                extra = ({"parameters": {"platform": {"omega_v": 2 * math.pi * 80 * VALVE_FACTOR}}} if kind == "valve"
                         else {"order": "jacobi"})
                run = protocol.single(ctrl, r["dof"], duration=r["duration"], keep=False, **extra)
                done[(ctrl, r["dof"], kind)] = protocol.run_one(run)["rows"][0]
            out[(ctrl, key)] = (kind, done[(ctrl, r["dof"], kind)])
    return out


def _check_sentence(key: str, kind: str, before: float, after: float, paper: float, unit: str) -> str:
    what = (f"with a {VALVE_FACTOR:g}× faster valve (ω_v = 2π·{80 * VALVE_FACTOR:g} rad/s)" if kind == "valve"
            else "with 1 ms more delay (Jacobi master)")
    moved = after - before
    if (paper - before) * moved > 0 and abs(moved) > 0.1 * abs(paper - before):
        verdict = "it moves toward the paper's, so this cause is in play"
    elif kind == "valve":
        verdict = "the valve is ruled out; the P loop's bandwidth (its gains) remains the likely cause"
    else:
        verdict = "it barely changes, so loop delay alone does not explain the gap"
    return f"Check, {what}: {after:.3g} {unit} (was {before:.3g}): {verdict}."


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
            close = abs(d) <= 0.15 * abs(p[key])
            cause = "within 15 % of the paper" if close else _CAUSES[(_family(key), 1 if d > 0 else -1)]
            line = (f"- **{ctrl}, {title}**: {m[key]:.3g} {unit}{where} against the paper's {p[key]:g} {unit} "
                    f"({d:+.3g} {unit}): {cause}.")
            if (ctrl, key) in (checks or {}):
                kind, row = checks[(ctrl, key)]
                line += " " + _check_sentence(key, kind, m[key], _value(row, key), p[key], unit)
            lines.append(line)
    return "\n".join(lines)


# ---------------------------------------------------------------------- Bode axes


def log_axis(ax):
    """Frequency ticks labelled at 1, 2, 3, 5 × 10^k (not only the decades), unlabelled between."""
    ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 5.0)))
    ax.xaxis.set_minor_locator(LogLocator(base=10, subs=(4.0, 6.0, 7.0, 8.0, 9.0)))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: ""))


def minus_3db(ax):
    ax.axhline(-3.0, color="0.3", ls="--", lw=0.9)
    ax.text(1.0, -3.0, "−3 dB", transform=ax.get_yaxis_transform(), ha="right", va="bottom", fontsize=7, color="0.3")
