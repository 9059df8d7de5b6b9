"""The uncertainty study's report section: distributions, stable fraction, worst cases."""

from __future__ import annotations

import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..experiments.protocol import DOFS  # noqa: E402
from ..system import controllers  # noqa: E402
from . import uncertainty  # noqa: E402

# Every variant of the study, in its order, with its colour.
COLORS = uncertainty.VARIANT_COLORS


def _colors(rows) -> dict:
    """{variant: colour} of the variants in `rows`: the project's in their order, then a user's."""
    present = list(dict.fromkeys(r["variant"] for r in rows))
    ordered = [v for v in COLORS if v in present] + [v for v in present if v not in COLORS]
    return uncertainty.variant_colors(ordered)


def _why(bad: list[dict]) -> str:
    """The failures of the rows not steady, by kind (the figure's name), most common first."""
    counts: dict = {}
    for r in bad:
        for f in (r.get("failures") or ("failed" if r.get("error") else "")).split("; "):
            if f:
                kind = f.split(" ")[0] if not f.startswith("valve command") else "valve command"
                kind = {"end": "end stop", "peak": "peak error", "RMS": "RMS error"}.get(kind, kind)
                counts[kind] = counts.get(kind, 0) + 1
    return ", ".join(f"{k} {n}" for k, n in sorted(counts.items(), key=lambda kv: -kv[1])) or "–"


def _cases(rows):
    """{(variant, test, seed): [rows]}: a case is steady when all its DOFs are."""
    out = {}
    for r in rows:
        out.setdefault((r["variant"], r["test"], r["seed"]), []).append(r)
    return out


def distributions_table() -> str:
    lines = ["| quantity | FMI parameters | law | range | why |", "|---|---|---|---|---|"]
    for u in uncertainty.UNCERTAIN:
        rng = (f"{u.low:g} … {u.high:g} (value)" if u.law == "absolute" else
               "on with probability ½" if u.law == "bernoulli" else f"× {u.low:g} … {u.high:g}")
        lines.append(f"| {u.name} | {', '.join(f'`{t}`' for t in u.targets)} | {u.law} | {rng} | {u.text} |")
    return "\n".join(lines)


def figure(rows, out: pathlib.Path, test_kind: str = "single") -> pathlib.Path:
    """Box plots of lag and gain per DOF (columns) and controller (boxes), plants as dots."""
    fig, axes = plt.subplots(2, 6, figsize=(18, 7))
    colors = _colors(rows)
    variants = list(colors)
    for j, dof in enumerate(DOFS):
        for row, (key, label) in enumerate((("lag_deg", "phase lag [deg]"), ("gain_db", "amplitude ratio [dB]"))):
            ax = axes[row, j]
            data, pos = [], []
            for k, v in enumerate(variants):
                sel = [r[key] for r in rows if r["variant"] == v and r["dof"] == dof and r["seed"] != uncertainty.NOMINAL_SEED
                       and ((r["test"] == dof) if test_kind == "single" else (r["test"] == "all"))
                       and r["steady"] and math.isfinite(r[key])]
                if sel:
                    data.append(sel)
                    pos.append(k)
                    x = k + 0.12 * (np.random.default_rng(k).uniform(size=len(sel)) - 0.5)
                    ax.plot(x, sel, ".", color=colors[v], ms=3, alpha=0.6)
                nom = [r[key] for r in rows if r["variant"] == v and r["dof"] == dof and r["seed"] == uncertainty.NOMINAL_SEED
                       and ((r["test"] == dof) if test_kind == "single" else (r["test"] == "all"))]
                if nom:
                    ax.plot([k], nom, "k_", ms=14, mew=2)
            if data:
                ax.boxplot(data, positions=pos, widths=0.5, showfliers=False)
            ax.set_xticks(range(len(variants)), variants, rotation=45, fontsize=8)
            ax.grid(True, axis="y", alpha=0.4)
            if row == 0:
                ax.set_title(dof)
            if j == 0:
                ax.set_ylabel(label)
    what = "each DOF driven alone" if test_kind == "single" else "all six DOFs at once"
    fig.suptitle(f"Uncertainty study, {what}: steady runs over the drawn plants (box: quartiles, orange line: median, "
                 "whiskers: the furthest plant within 1.5 IQR of the box; black bar: nominal plant)")
    fig.tight_layout()
    path = out / f"study_{test_kind}.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def _worst(rows, key, sign=1.0):
    ok = [r for r in rows if r["steady"] and math.isfinite(r[key])]
    return max(ok, key=lambda r: sign * r[key]) if ok else None


def _factors(r) -> str:
    parts = []
    for u in uncertainty.UNCERTAIN:
        x = r.get(f"x_{u.key}")
        if x is None or (isinstance(x, float) and math.isnan(x)):
            continue
        if u.law == "absolute":
            parts.append(f"{u.key} {x:.2g}")
        elif u.law == "bernoulli":
            parts.append("noise" if x else "no noise")
        else:
            parts.append(f"{u.key}×{x:.2f}")
    return ", ".join(parts)


def section(rows: list[dict], out: pathlib.Path, heading: str = "##") -> str:
    """Markdown of the study from its rows (Store.rows()); figures written to `out`."""
    out.mkdir(parents=True, exist_ok=True)
    drawn = sorted({r["seed"] for r in rows if r["seed"] != uncertainty.NOMINAL_SEED})
    variants = list(_colors(rows))
    tests = [t for t in uncertainty.TESTS if any(r["test"] == t for r in rows)]
    cases = _cases(rows)
    lines = [f"{heading} Uncertainty study", "",
             f"{len(drawn)} plants drawn" + (f" (seeds {drawn[0]}…{drawn[-1]})" if drawn else "") + " and the nominal plant (seed −1); the "
             "controllers keep their nominal parameters. Plant `seed` is `numpy.random.default_rng(seed)`, one "
             "uniform draw per row below in its order. Each case is one closed-loop run of the paper's test "
             f"({rows[0]['duration']:g} s, the analysis window from 1 s on); "
             "*steady* is the report's health verdict (`health.py`: error growth, narrow pressure and valve-command "
             "oscillation, valve saturation over 5 % of the window, an end stop, peak error; the report states the "
             "bounds), and a run the FMUs could not finish counts as not steady. "
             + " ".join(f"{v.name} is {v.text}." for v in controllers.VARIANTS), "", distributions_table(), "" if drawn else ""]
    if not drawn:
        return "\n".join(lines + ["No drawn plant in the results.", ""])
    lines += [f"{heading}# Stable fraction and worst values over the drawn plants", "",
              "Per controller and test, over the drawn plants (nominal excluded): fraction of steady cases; worst "
              "lag, worst |amplitude ratio|, worst RMS and peak error of the driven DOF(s) (m or rad → mm or deg), "
              "longest time with a valve saturated, over the steady cases.", "",
              "| controller | test | steady | worst lag [deg] | worst \\|gain\\| [dB] | worst RMS error | "
              "worst peak error | saturated [s] | not steady: what failed (most common) |", "|---|---|---|---|---|---|---|---|---|"]
    for v in variants:
        for t in tests:
            cs = [c for (vv, tt, s), c in cases.items() if vv == v and tt == t and s != uncertainty.NOMINAL_SEED]
            if not cs:
                continue
            steady = sum(all(r["steady"] for r in c) for c in cs)
            rs = [r for c in cs for r in c if r["steady"]]
            why = _why([r for c in cs for r in c if not r["steady"]])
            if rs:
                lin = [r for r in rs if DOFS.index(r["dof"]) < 3]
                ang = [r for r in rs if DOFS.index(r["dof"]) >= 3]
                err = lambda key: " / ".join(s for s in (  # noqa: E731
                    f"{1e3 * max(r[key] for r in lin):.2f} mm" if lin else "",
                    f"{math.degrees(max(r[key] for r in ang)):.2f}°" if ang else "") if s)
                lines.append(f"| {v} | {t} | {steady}/{len(cs)} | {max(r['lag_deg'] for r in rs):.1f} | "
                             f"{max(abs(r['gain_db']) for r in rs):.2f} | {err('err_rms')} | {err('err_peak')} | "
                             f"{max(r['saturation_s'] for r in rs):.3f} | {why} |")
            else:
                lines.append(f"| {v} | {t} | 0/{len(cs)} | – | – | – | – | – | {why} |")
    lines.append("")
    figs = [figure(rows, out, "single")]
    if "all" in tests:
        figs.append(figure(rows, out, "all"))
    for f, what in zip(figs, ("each DOF driven alone", "all six DOFs at once")):
        lines += [f"![Uncertainty study, {what}]({f.name})", "",
                  f"*Uncertainty study, {what}: phase lag (top) and amplitude ratio (bottom) of each controller over "
                  "the drawn plants (steady runs). Dots: one plant each; box: the middle half of the plants (quartiles), "
                  "orange line: their median; whiskers: the furthest plant within 1.5 box heights; black bar: the "
                  "nominal plant.*", ""]
    lines += [f"{heading}# Worst cases", "",
              "Per controller: the case of the largest lag, of the largest |amplitude ratio| (steady cases) and every "
              "case that was not steady (at most 5 listed); the drawn factors, and the command that reruns exactly "
              "that case (and writes its signals).", "",
              "| controller | worst | test | DOF | seed | lag [deg] | gain [dB] | steady | drawn plant | rerun |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for v in variants:
        rs = [r for r in rows if r["variant"] == v and r["seed"] != uncertainty.NOMINAL_SEED]
        picks = [("lag", _worst(rs, "lag_deg")), ("\\|gain\\|", _worst([dict(r, abs_gain=abs(r["gain_db"]))
                                                                   for r in rs], "abs_gain"))]
        bad = sorted({(r["test"], r["seed"]) for r in rs if not r["steady"]})[:5]
        for t, s in bad:
            c = cases[(v, t, s)]
            picks.append(("not steady", next((r for r in c if not r["steady"]), c[0])))
        for what, r in picks:
            if r is None:
                continue
            lines.append(f"| {v} | {what} | {r['test']} | {r['dof']} | {r['seed']} | {r['lag_deg']:.1f} | "
                         f"{r['gain_db']:+.2f} | {'yes' if r['steady'] else '**no**: ' + (r.get('failures') or ('failed' if r['error'] else ''))} "
                         f"| {_factors(r)} | `{uncertainty.rerun_command(r['seed'], v, r['test'], duration=r['duration'])}` |")
    lines.append("")
    cpu = [r["cpu_s"] for r in rows]
    n_cases = len(cases)
    lines += [f"{n_cases} cases; CPU time per 3 s run on a worker: median {1e3 * float(np.median(cpu)):.0f} ms. "
              "Data: `runs/*.parquet` (one file per case).", ""]
    return "\n".join(lines)
