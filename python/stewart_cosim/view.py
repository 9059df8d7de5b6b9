"""The 3D view of recorded runs: one self-contained HTML page (``out/view.html``).

The page replays runs recorded as CSV by the master (``runs/*.csv``: time, then one
column per signal, ``platform.length[1]`` ...): base, platform and the six legs drawn
from the plant's own geometry parameters (the StewartPlatform FMU's start values),
moving with the recorded pose; the reference pose as an outline; legs coloured by their
load pressure, with markers where a valve saturates or a piston is in an end stop. Runs
of one test by up to three controllers are overlaid, each in its controller's colour.

What is computed here, once, on the full-rate data, so that the page only draws:
- the joints ``a_i`` (platform, frame U) and ``b_i`` (base, frame L) and the base depth
  ``H`` from MODEL.md section 1, so the page needs no kinematics of its own;
- the flags: valve saturated (``|spool| ≥ 0.99`` or ``|u| ≥ u_max``, as the report
  counts it) and piston in an end stop (``x = l − (l0 − S/2)`` outside ``[0, S]``,
  where the plant's cushion acts); they are OR-ed over each display interval, so a
  contact shorter than the display step is not lost;
- each run's controller and test from its name (one spelling: the registry's), its
  colour (the report's), and its reference as the legend states it (amplitude and
  frequency of each driven DOF, from the recorded reference);
- the signals decimated to the display step and quantized to int16 per channel
  (``value = offset + scale·q``), base64 in one JSON block.

The page's script (``viewer/main.js`` with three.js and uPlot, bundled by esbuild into
``target/viewer/viewer.js`` by ``scripts/setup-view.sh``) is inlined: the page loads
nothing from anywhere.

    stewart-cosim view RUN.csv [RUN.csv ...] [--out PAGE.html] [--open]
"""

from __future__ import annotations

import argparse
import base64
import html
import json
import math
import pathlib
import sys

import numpy as np

from .system.paths import FMU_DIR, OUT_DIR, VIEWER_BUNDLE

BUNDLE = VIEWER_BUNDLE
PLANT_FMU = FMU_DIR / "StewartPlatform.fmu"
# The plant parameters the page needs (INTERFACE.md names).
GEOMETRY_PARAMETERS = ("R_u", "R_d", "alpha_u", "alpha_d", "z_a", "l0", "stroke", "A1", "A2", "p_s", "u_max")
SPOOL_SATURATED = 0.99  # |spool| at which a valve counts as saturated (metrics.saturation_time)
DISPLAY_STEP = 0.004  # s between displayed samples
DOF_LABELS = ("x", "y", "z", "roll", "pitch", "yaw")


class ViewError(Exception):
    """A run or a parameter set the page cannot show; the message says which and why."""


# ------------------------------------------------------------------- plant parameters


def plant_parameters(fmu: pathlib.Path | None = None, overrides: dict | None = None) -> dict:
    """The start values of the geometry and hydraulic parameters the page needs, read
    from the packaged plant's modelDescription.xml; `overrides` (e.g. an SSP's bindings)
    replace them."""
    from fmpy import read_model_description

    fmu = pathlib.Path(fmu or PLANT_FMU)
    if not fmu.is_file():
        raise ViewError(f"{fmu} is not packaged yet (bash scripts/setup.sh packages it)")
    variables = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
    missing = [n for n in GEOMETRY_PARAMETERS if n not in variables]
    if missing:
        raise ViewError(f"{fmu.name} has no parameter {', '.join(missing)}")
    params = {n: float(variables[n].start) for n in GEOMETRY_PARAMETERS}
    params.update({k: float(v) for k, v in (overrides or {}).items() if k in GEOMETRY_PARAMETERS})
    return params


def joints(p: dict) -> tuple[np.ndarray, np.ndarray, float]:
    """Upper joints a_i (platform frame U), lower joints b_i (frame L) and the base depth
    H that makes every leg l0 long at home (MODEL.md section 1). Legs 1..6 in the order
    k = 0, 1, 2 of the pairs (β = 120°k − α_d ↔ α = 120°k − 60° + α_u) and
    (β = 120°k + α_d ↔ α = 120°k + 60° − α_u)."""
    upper, lower = [], []
    for k in range(3):
        c = math.radians(120.0 * k)
        for beta, alpha in ((c - p["alpha_d"], c - math.radians(60) + p["alpha_u"]),
                            (c + p["alpha_d"], c + math.radians(60) - p["alpha_u"])):
            lower.append((p["R_d"] * math.cos(beta), p["R_d"] * math.sin(beta)))
            upper.append((p["R_u"] * math.cos(alpha), p["R_u"] * math.sin(alpha)))
    upper, lower = np.array(upper), np.array(lower)
    horizontal = np.hypot(*(upper - lower).T)
    if p["l0"] <= horizontal.max():
        raise ViewError(f"l0 = {p['l0']} m is shorter than a leg's horizontal span {horizontal.max():.4g} m")
    height = np.sqrt(p["l0"] ** 2 - horizontal ** 2)
    if np.ptp(height) > 1e-9 * p["l0"]:
        raise ViewError("the joint layout is not symmetric: legs would differ at home")
    H = float(height[0] - p["z_a"])
    a = np.column_stack([upper, np.full(6, p["z_a"])])
    b = np.column_stack([lower, np.full(6, -H)])
    return a, b, H


def rotation(roll, pitch, yaw) -> np.ndarray:
    """R = Rz(ψ)·Ry(θ)·Rx(φ) for arrays of angles: shape (n, 3, 3)."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    return np.stack([
        np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
        np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
        np.stack([-sp, cp * sr, cp * cr], -1),
    ], -2)


def leg_lengths(pose: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Inverse kinematics l_i = |c + R a_i − b_i| of poses (n, 6): the lengths (n, 6)
    the page's drawing implies."""
    pose = np.atleast_2d(pose)
    R = rotation(pose[:, 3], pose[:, 4], pose[:, 5])
    legs = pose[:, None, :3] + np.einsum("nij,kj->nki", R, a) - b[None]
    return np.linalg.norm(legs, axis=-1)


# -------------------------------------------------------------------------- one run


def read_csv(path: pathlib.Path) -> tuple[np.ndarray, dict]:
    """A recorded run: its time column and {column name: values}."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise ViewError(f"{path}: no such file")
    with open(path) as f:
        header = f.readline().strip().split(",")
    if not header or header[0] != "time":
        raise ViewError(f"{path}: not a recorded run (its first column is {header[0]!r}, not 'time')")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] < 2 or data.shape[1] != len(header):
        raise ViewError(f"{path}: {data.shape[0]} rows of {data.shape[1]} values for {len(header)} columns")
    if not np.all(np.isfinite(data)):
        raise ViewError(f"{path}: holds NaN or infinite values")
    return data[:, 0], {name: data[:, i] for i, name in enumerate(header) if i}


def _block(cols: dict, signal: str, components: tuple, path) -> np.ndarray | None:
    """The (n, 6) block of the first of `components` that recorded signal[1..6]."""
    for comp in components:
        names = [f"{comp}.{signal}[{i}]" for i in range(1, 7)]
        if all(n in cols for n in names):
            return np.column_stack([cols[n] for n in names])
    return None


def _quantize(x: np.ndarray) -> dict:
    """int16 codes of one channel: value = offset + scale·q, q in −32767..32767."""
    lo, hi = float(x.min()), float(x.max())
    offset = 0.5 * (lo + hi)
    scale = (hi - lo) / 65534.0 or 1.0
    q = np.clip(np.round((x - offset) / scale), -32767, 32767).astype("<i2")
    return {"offset": offset, "scale": scale, "q": base64.b64encode(q.tobytes()).decode("ascii")}


def _bits(flags: np.ndarray) -> str:
    """(n, 6) booleans as one byte per sample, bit i for leg i+1."""
    packed = (flags.astype(np.uint8) << np.arange(6, dtype=np.uint8)).sum(axis=1).astype(np.uint8)
    return base64.b64encode(packed.tobytes()).decode("ascii")


def known_controllers() -> dict[str, str]:
    """{controller or study variant: its colour as the report draws it (hex)}: the
    registry's controllers, the study's variants (AFLC_TD) and the plant alone."""
    from matplotlib.colors import to_hex

    from .system import controllers

    colors = dict(controllers.colors())
    colors.update(controllers.variant_colors(strict=False))
    return {name: to_hex(c) for name, c in colors.items()} | {"plant": "#2fa84f"}


def split_name(name: str, known) -> tuple[str, str]:
    """(controller, test) of a run's file name `<controller>_<test>`: the longest known
    controller name that prefixes it, so `AFLC_TD_roll` is AFLC_TD's roll. The study's
    older file names spelled the variant `AFLC-TD`; they read as AFLC_TD too."""
    for c in sorted(known, key=len, reverse=True):
        for spelling in (c, c.replace("_", "-")):
            if name.startswith(spelling + "_"):
                return c, name[len(spelling) + 1:]
    head, _, rest = name.partition("_")
    return head, rest or name


def _label(controller: str, test: str) -> str:
    return f"{controller} · {test}"


def describe_reference(t: np.ndarray, ref: np.ndarray | None) -> dict | None:
    """The reference of a run as its legend states it: for each driven DOF (one that
    moves) its amplitude (the largest |value|) and frequency (from its zero crossings)."""
    if ref is None:
        return None
    driven, amplitude, frequency, parts = [], [], [], []
    for j in range(6):
        r = ref[:, j]
        a = float(np.abs(r).max())
        if a < 1e-9:
            continue
        # Zero crossings, interpolated between samples, after the fade-in (the first third).
        late = t >= t[0] + (t[-1] - t[0]) / 3
        tl, rl = t[late], r[late] - r[late].mean()
        i = np.flatnonzero(np.signbit(rl[1:]) != np.signbit(rl[:-1]))
        cross = tl[i] - rl[i] * (tl[i + 1] - tl[i]) / (rl[i + 1] - rl[i])
        f = (len(cross) - 1) / (2 * (cross[-1] - cross[0])) if len(cross) > 2 else float("nan")
        driven.append(j)
        amplitude.append(a)
        frequency.append(float(f))
        scale, unit = (1e3, "mm") if j < 3 else (180 / math.pi, "°")
        parts.append(f"{DOF_LABELS[j]} {a * scale:.3g} {unit} at {f:.3g} Hz")
    return {"driven": driven, "amplitude": amplitude, "frequency": frequency, "text": ", ".join(parts)}


def encode_run(path: pathlib.Path, params: dict, display_step: float = DISPLAY_STEP, name: str | None = None,
               colors: dict | None = None, verdict: dict | None = None) -> dict:
    """One run as the page reads it: decimated int16 channels and per-leg flag bytes; with
    `verdict` ({"healthy": bool, "failures": [str]}, health.run_verdict) when it is known."""
    path = pathlib.Path(path)
    colors = colors if colors is not None else known_controllers()
    t, cols = read_csv(path)
    pose = _block(cols, "pose", ("platform",), path)
    length = _block(cols, "length", ("platform",), path)
    if pose is None or length is None:
        raise ViewError(f"{path}: the view needs platform.pose[1..6] and platform.length[1..6]")
    pA = _block(cols, "pA", ("platform",), path)
    pB = _block(cols, "pB", ("platform",), path)
    if pA is None or pB is None:
        raise ViewError(f"{path}: the view needs platform.pA[1..6] and platform.pB[1..6] (the legs' colour)")
    spool = _block(cols, "spool", ("platform",), path)
    u = _block(cols, "u", ("controller", "platform"), path)
    ref = _block(cols, "pose_ref", ("trajectory",), path)

    h = float(np.median(np.diff(t)))
    stride = max(1, int(round(display_step / h)))
    n = (len(t) - 1) // stride + 1
    keep = np.arange(n) * stride

    def any_in_interval(flags):  # OR over the samples each displayed sample stands for
        out = np.zeros((n, 6), bool)
        for j in range(stride):
            idx = np.minimum(keep + j, len(t) - 1)
            out |= flags[idx]
        return out

    saturated = np.zeros_like(length, dtype=bool)
    if spool is not None:
        saturated |= np.abs(spool) >= SPOOL_SATURATED
    if u is not None:
        saturated |= np.abs(u) >= params["u_max"] * (1 - 1e-12)
    x = length - (params["l0"] - 0.5 * params["stroke"])  # piston position, 0..S
    stop_low, stop_high = x < 0.0, x > params["stroke"]

    channels = {}
    for signal, block in (("pose", pose), ("length", length), ("pA", pA), ("pB", pB), ("spool", spool),
                          ("u", u), ("pose_ref", ref)):
        if block is not None:
            channels[signal] = [_quantize(block[keep, i]) for i in range(6)]
    n_ratio = params["A2"] / params["A1"]
    load = pA - n_ratio * pB
    name = name or path.stem
    controller, test = split_name(name, colors)
    extra = {"verdict": {"healthy": bool(verdict["healthy"]), "failures": list(verdict["failures"])}} if verdict else {}
    return {
        **extra,
        "name": name,
        "controller": controller,
        "test": test,
        "color": colors.get(controller, "#7f7f7f"),
        "label": _label(controller, test),
        "reference": describe_reference(t, ref),
        "source": path.name,
        "t0": float(t[0]),
        "dt": h * stride,
        "n": int(n),
        "duration": float(t[-1] - t[0]),
        "recorded_step": h,
        "p_load_max": float(np.abs(load).max()),
        "channels": channels,
        "saturated": _bits(any_in_interval(saturated)),
        "stop_low": _bits(any_in_interval(stop_low)),
        "stop_high": _bits(any_in_interval(stop_high)),
        # Whole-run summary, from the full-rate data (the legend and the tests read it).
        "legs_saturated": [int(i + 1) for i in np.flatnonzero(saturated.any(axis=0))],
        "legs_in_stop": [int(i + 1) for i in np.flatnonzero((stop_low | stop_high).any(axis=0))],
    }


# --------------------------------------------------------------------------- page


def page_data(paths, params: dict, display_step: float = DISPLAY_STEP, verdicts: dict | None = None) -> dict:
    """`verdicts`: {run name (the CSV's stem): verdict} of the runs whose health is known."""
    a, b, H = joints(params)
    colors = known_controllers()
    verdicts = verdicts or {}
    runs = [encode_run(p, params, display_step, colors=colors, verdict=verdicts.get(pathlib.Path(p).stem))
            for p in paths]
    if not runs:
        raise ViewError("no run to show")
    names = [r["name"] for r in runs]
    if len(set(names)) != len(names):
        raise ViewError(f"two runs share a name: {', '.join(sorted({n for n in names if names.count(n) > 1}))}")
    return {
        "geometry": {"a": a.tolist(), "b": b.tolist(), "H": H, **params},
        "dof_labels": list(DOF_LABELS),
        "runs": runs,
    }


def write_page(paths, out: pathlib.Path, params: dict | None = None, title: str = "Stewart platform: recorded runs",
               display_step: float = DISPLAY_STEP, bundle: pathlib.Path = BUNDLE, verdicts: dict | None = None) -> pathlib.Path:
    """Write the self-contained page replaying the runs recorded in `paths` (CSV);
    `verdicts` as in `page_data`."""
    bundle = pathlib.Path(bundle)
    if not bundle.is_file():
        raise ViewError(f"{bundle} is missing: bash scripts/setup.sh bundles viewer/ with three.js")
    css = bundle.with_suffix(".css")
    data = page_data(paths, params or plant_parameters(), display_step, verdicts)
    # No "<" inside the data's script element ("</script", "<!--"): JSON spells it \u003c.
    blob = json.dumps(data, separators=(",", ":")).replace("<", "\\u003c")
    script = bundle.read_text().replace("</script", "<\\/script")
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)}</title>
<style>{css.read_text() if css.is_file() else ""}</style>
</head><body>
<script type="application/json" id="view-data">{blob}</script>
<script>{script}</script>
</body></html>
"""
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="stewart-cosim view",
                                description="Write (and optionally open) the 3D view of recorded runs.")
    p.add_argument("runs", nargs="*", type=pathlib.Path, metavar="RUN.csv", help="recorded run(s), e.g. out/runs/AFLC_roll.csv")
    p.add_argument("--test", default="all", help="with --controller-fmu: the paper's test it runs and shows "
                                                "(surge … yaw, or all: the six at once; default all)")
    from .system import user_controllers

    user_controllers.add_options(p)
    p.add_argument("--out", type=pathlib.Path, help="the page to write (default: out/view_<first run>.html)")
    p.add_argument("--display-step", type=float, default=DISPLAY_STEP,
                   help=f"time between displayed samples in s (default {DISPLAY_STEP:g})")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    args = p.parse_args(argv)
    # A user's controller: one run of the paper's test recorded here, then shown.
    for name in user_controllers.apply_options(args):
        from .experiments import protocol

        if args.test != "all" and args.test not in protocol.DOFS:
            p.error(f"--test {args.test}: one of {', '.join(protocol.DOFS)}, all")
        run = protocol.all_six(name) if args.test == "all" else protocol.single(name, args.test)
        csv_dir = (args.out.parent if args.out else OUT_DIR) / "runs"
        csv_dir.mkdir(parents=True, exist_ok=True)
        protocol.run_one(run, csv_dir=csv_dir)
        args.runs.append(csv_dir / f"{run.name}.csv")
    if not args.runs:
        p.error("give recorded runs (RUN.csv) or a --controller-fmu to run")
    out = args.out or OUT_DIR / f"view_{args.runs[0].stem}.html"
    try:
        page = write_page(args.runs, out, display_step=args.display_step)
    except ViewError as e:
        print(f"view: {e}", file=sys.stderr)
        return 2
    print(f"view: {page} ({page.stat().st_size / 1024:.0f} KiB, {len(args.runs)} run(s))")
    if args.open:
        import webbrowser

        webbrowser.open(page.resolve().as_uri())
    return 0
