"""Uncertainty study: how each controller holds up when the plant differs from its model.

A *plant* is the StewartPlatform FMU with some of its parameters drawn at random around
their nominal values (the FMU's start values); the controllers keep their nominal
parameters. Plant number `seed` is drawn by ``numpy.random.default_rng(seed)``, one draw
per entry of `UNCERTAIN` in its order (always all of them), so a seed alone gives the
plant back: `draw(seed)`. Seed -1 is the nominal plant.

Each case (plant seed, controller variant, test) is one 3 s closed-loop run of the
paper's protocol (each DOF alone, and all six at once). Its rows (one per analysed DOF:
lag, gain, RMS and peak error, saturation time, steady state, and the plant's drawn
values) are written, as soon as the run completes, to ``DIR/runs/<variant>__<test>__<seed>.parquet``
(written to a temporary name, then renamed: a file there is a whole result). The folder
is the results table, keyed by seed, controller and test: a study started again skips
every case whose file is there (`Store.done`), so an interrupted study resumes where it
stopped.
"""

from __future__ import annotations

import contextlib
import math
import os
import pathlib
import time
from dataclasses import dataclass

import numpy as np

from ..experiments import health, protocol
from ..system import controllers

NOMINAL_SEED = -1

# Controller variants: (FMU, parameters set on it): every controller as packaged
# (controllers.py finds them), each followed by its variants (controllers.VARIANTS:
# AFLC_TD, AFLC with the time-delay estimate of H instead of eq (25)).
# A user's controller (user_controllers.py) is a variant of its own for the run that
# registers it (`variant`, `variants`), never one of these defaults. On a Dask worker or
# scheduler started outside a checkout this is empty: tasks carry their FMU and
# parameters (`run_case`), nothing is looked up by name there.
VARIANTS = controllers.variants(strict=False)
# The colour of each variant in the study's figures: a controller's own, a variant's its table's.
VARIANT_COLORS = controllers.variant_colors(strict=False)


def variants() -> dict:
    """The project's variants and, after them, the user's controllers of this run."""
    from ..system import user_controllers

    return {**VARIANTS, **{n: (n, {}) for n in user_controllers.registered() if n not in VARIANTS}}


def variant(name: str) -> tuple:
    """(FMU name, fixed parameters) of a variant; a clear error for an unknown one."""
    known = variants()
    if name not in known:
        raise SystemExit(f"no controller variant {name!r} (known: {', '.join(known)}; a controller FMU of "
                         "your own: --controller-fmu PATH)")
    return known[name]


def variant_colors(names) -> dict:
    """{variant: colour}: the project's own, then the user's from the palette."""
    free = iter(controllers.colors([n for n in names if n not in VARIANT_COLORS]).values())
    return {n: VARIANT_COLORS[n] if n in VARIANT_COLORS else next(free) for n in names}


def fmu_file(fmu: str) -> pathlib.Path:
    """The FMU file behind a controller name: a registered user's, or target/fmu/<fmu>.fmu."""
    from ..system import user_controllers
    from ..system.paths import FMU_DIR

    user = user_controllers.get(fmu)
    return user.path if user is not None else pathlib.Path(FMU_DIR) / f"{fmu}.fmu"


def case_key(spec: tuple, controller_params: dict | None, duration: float) -> str:
    """What a stored case's result depends on besides plant and test: the controller
    FMU's SHA-256 (a rebuilt FMU never reuses old results), its fixed and set
    parameters and the run length. 16 hex digits of their SHA-256."""
    import hashlib
    import json

    from ..system.user_controllers import sha256

    fmu, fixed = spec
    path = fmu_file(fmu)
    digest = sha256(path) if path.is_file() else "missing"
    text = json.dumps({"fmu": digest, "fixed": fixed, "set": controller_params or {}, "duration": float(duration)},
                      sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
TESTS = tuple(protocol.DOFS) + ("all",)

# Sensor noise of a noisy plant (half of them): LVDT and pressure transducers.
SIGMA_LENGTH = 5e-6  # m
SIGMA_PRESSURE = 2e4  # Pa (0.2 bar)


@dataclass(frozen=True)
class Uncertain:
    """One drawn quantity: `targets` (FMI names of the plant) are multiplied by one factor
    drawn from `law` on [low, high] ("uniform", or "log-uniform": uniform in log), or,
    with law "absolute", set to a value drawn uniformly on [low, high] (a parameter
    whose nominal value is 0)."""

    name: str
    key: str  # short name: the results' column x_<key>
    targets: tuple
    law: str
    low: float
    high: float
    text: str


UNCERTAIN = (
    Uncertain("bulk modulus", "E", ("E",), "uniform", 0.6, 1.2, "entrained air lowers it; cold oil raises it"),
    Uncertain("discharge coefficient", "C_d", ("C_d",), "uniform", 0.85, 1.15, "orifice shape, wear, Reynolds number"),
    Uncertain("payload mass", "m_p", ("m_p",), "uniform", 1.0, 2.0, "up to twice the nominal platform + payload mass"),
    Uncertain("payload inertia", "I_p", ("I_p[1]", "I_p[2]", "I_p[3]"), "uniform", 1.0, 2.0, "one factor on all three axes"),
    Uncertain("friction", "friction", ("F_c", "F_s", "b"), "log-uniform", 0.5, 2.0, "seals: Coulomb, breakaway and viscous together"),
    Uncertain("Stribeck velocity", "v_s", ("v_s",), "log-uniform", 0.5, 2.0, "lubrication regime of the seals"),
    Uncertain("internal leakage", "C_ip", ("C_ip",), "log-uniform", 0.5, 3.0, "piston seal wear"),
    Uncertain("external leakage", "C_ep", ("C_ep",), "absolute", 0.0, 1e-13, "rod seal, m³/(s·Pa); nominal 0"),
    Uncertain("valve bandwidth", "omega_v", ("omega_v",), "uniform", 0.7, 1.1, "spool natural frequency"),
    Uncertain("valve damping", "zeta_v", ("zeta_v",), "uniform", 0.7, 1.3, "spool damping ratio"),
    Uncertain("supply pressure", "p_s", ("p_s",), "uniform", 0.9, 1.05, "pump and accumulator"),
    Uncertain("dead volume A", "V_0A", ("V_0A",), "uniform", 0.8, 1.2, "cap-side line and chamber"),
    Uncertain("dead volume B", "V_0B", ("V_0B",), "uniform", 0.8, 1.2, "rod-side line and chamber"),
    Uncertain("sensor noise", "noise", ("sigma_length", "sigma_pressure"), "bernoulli", 0.0, 1.0,
              f"on half of the plants: σ = {SIGMA_LENGTH * 1e6:g} µm on the lengths, "
              f"{SIGMA_PRESSURE * 1e-5:g} bar on the pressures (noise_seed = the plant's seed)"),
)

_NOMINAL: dict = {}


def nominal(fmu_dir=None) -> dict:
    """The plant's nominal values of every drawn parameter (the FMU's start values)."""
    from fmpy import read_model_description

    from ..system.paths import FMU_DIR

    path = pathlib.Path(fmu_dir or FMU_DIR) / "StewartPlatform.fmu"
    key = (str(path), path.stat().st_mtime_ns)
    if key not in _NOMINAL:
        md = read_model_description(str(path))
        starts = {v.name: v.start for v in md.modelVariables}
        _NOMINAL[key] = {t: float(starts[t]) for u in UNCERTAIN for t in u.targets}
    return _NOMINAL[key]


def draw(seed: int, base: dict | None = None) -> tuple[dict, dict]:
    """(parameters of plant `seed` for the StewartPlatform, {key: factor or value drawn}
    per entry of UNCERTAIN). Seed -1: the nominal plant, nothing set."""
    base = base or nominal()
    if seed == NOMINAL_SEED:
        return {}, {}
    if seed < 0:
        raise ValueError(f"plant seed {seed}: seeds are >= 0 (-1 = the nominal plant)")
    rng = np.random.default_rng(seed)
    params, drawn = {}, {}
    for u in UNCERTAIN:
        x = float(rng.uniform())  # one draw per entry, whatever its law
        if u.law == "uniform":
            f = u.low + (u.high - u.low) * x
        elif u.law == "log-uniform":
            f = math.exp(math.log(u.low) + (math.log(u.high) - math.log(u.low)) * x)
        elif u.law == "absolute":
            f = u.low + (u.high - u.low) * x
        else:  # bernoulli
            f = 1.0 if x < 0.5 else 0.0
        drawn[u.key] = f
        for t in u.targets:
            if u.law == "absolute":
                params[t] = f
            elif u.law == "bernoulli":
                params[t] = f * (SIGMA_LENGTH if t == "sigma_length" else SIGMA_PRESSURE)
            else:
                params[t] = base[t] * f
    if drawn["noise"]:
        params["noise_seed"] = int(seed % 2**31)
    return params, drawn


def case_run(seed: int, variant: str, test: str, controller_params: dict | None = None,
             duration: float = protocol.PAPER_DURATION, base: dict | None = None, spec: tuple | None = None,
             engine: str = "master") -> protocol.Run:
    """The run of one case: plant `seed`, controller `variant` (plus `controller_params`);
    `spec` = (FMU name, fixed parameters) of the variant, looked up here when not given;
    `engine`: "master" (the SSP's three FMUs) or "loop" (StewartLoop_<CTRL>.fmu)."""
    fmu, fixed = spec if spec is not None else globals()["variant"](variant)
    plant, _ = draw(seed, base)
    ctrl = dict(fixed, **(controller_params or {}))
    run = protocol.all_six(fmu, duration=duration) if test == "all" else protocol.single(fmu, test, duration=duration)
    run.keep = False
    run.engine = engine
    run.parameters = {"platform": plant, "controller": ctrl}
    return run


def rerun_command(seed: int, variant: str, test: str, controller_params: dict | None = None,
                  duration: float = protocol.PAPER_DURATION) -> str:
    from ..system import user_controllers

    extra = "".join(f" --set {k}={v!r}" for k, v in sorted((controller_params or {}).items()))
    user = user_controllers.get(globals()["variant"](variant)[0]) if variant not in VARIANTS else None
    if user is not None:
        extra += f" --controller-fmu {user.path}" + (f" --name {user.name}"
                                                     if user.name != user.interface.model_identifier else "")
    if duration != protocol.PAPER_DURATION:
        extra += f" --duration {duration:g}"
    return f"bash scripts/main.sh study --rerun {seed} --variant {variant} --test {test}{extra}"


# --------------------------------------------------------------------- one case

METRICS = ("gain_db", "lag_deg", "err_rms", "err_peak", "saturation_s", "growth",
           "osc_bar", "osc_hz", "osc_V", "sat_frac_window", "stop_frac_window")


def run_case(seed, variant, test, controller_params, duration, base, ssp, digest, spec=None, key="",
             engine="master"):
    """One case on a Dask worker (or here): its rows, one per analysed DOF. A run the
    FMUs refuse to finish (the plant ran away) gives rows marked unstable with the
    message, not an exception. The task carries everything: the SSP's bytes, `spec`
    (FMU name, fixed parameters) and the store `key`."""
    from . import cluster
    from ..cosim.errors import SimulationError

    run = case_run(seed, variant, test, controller_params, duration, base, spec, engine)
    folder = cluster.local_ssp(run.controller, ssp, digest) if ssp is not None else protocol.SSP_DIR
    cpu0, wall0 = time.process_time(), time.perf_counter()
    try:
        rows = protocol.run_one(run, folder)["rows"]
        error = ""
    except SimulationError as e:
        rows = [dict(dof=protocol.DOFS[j], **{k: math.nan for k in METRICS}) for j in run.driven]
        error = str(e)[:500]
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    _, drawn = draw(seed, base)
    out = []
    for r in rows:
        row = {"seed": int(seed), "variant": variant, "test": test, "dof": r["dof"], "duration": run.duration,
               "key": key}
        row.update({k: float(r.get(k, math.nan)) for k in METRICS})
        # Steady = healthy (health.py: growth, oscillation, saturation, end stop, peak error).
        row["steady"] = bool(not error and health.healthy(r))
        row["failures"] = f"failed: {error[:120]}" if error else r.get("failures", "")
        row["error"] = error
        row.update({f"x_{k}": float(v) for k, v in drawn.items()})
        row.update(cpu_s=cpu, wall_s=wall, pid=os.getpid())
        out.append(row)
    return out


# ------------------------------------------------------------------ the results


class Store:
    """The results table: one Parquet file per finished case under DIR/runs/."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder) / "runs"
        self.folder.mkdir(parents=True, exist_ok=True)

    def check_settings(self, settings: dict):
        """Results of other settings (e.g. run length) are not resumed into this study."""
        import json

        path = self.folder.parent / "settings.json"
        if path.is_file() and any(self.folder.glob("*.parquet")):
            old = json.loads(path.read_text())
            if old != settings:
                raise SystemExit(f"{self.folder} holds results of other settings ({old}, now {settings}): "
                                 "use another folder or --fresh")
        path.write_text(json.dumps(settings))

    @staticmethod
    def name(seed, variant, test, key="") -> str:
        return f"{variant}__{test}__{seed}" + (f"__{key}" if key else "") + ".parquet"

    def done(self) -> set:
        return {p.name for p in self.folder.glob("*.parquet")}

    def write(self, rows: list[dict]):
        import pyarrow as pa
        import pyarrow.parquet as pq

        r = rows[0]
        path = self.folder / self.name(r["seed"], r["variant"], r["test"], r.get("key", ""))
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        pq.write_table(pa.Table.from_pylist(rows), tmp)
        os.replace(tmp, path)

    def table(self):
        """Every stored row, sorted by variant, test, seed, DOF (a pyarrow Table)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        files = sorted(self.folder.glob("*.parquet"))
        if not files:
            return None
        t = pa.concat_tables([pq.read_table(f) for f in files], promote_options="default")
        return t.sort_by([("variant", "ascending"), ("test", "ascending"), ("seed", "ascending"),
                          ("dof", "ascending")])

    def rows(self) -> list[dict]:
        t = self.table()
        return [] if t is None else t.to_pylist()


# ------------------------------------------------------------------- the study


def cases(seeds, variants, tests) -> list[tuple]:
    return [(s, v, t) for v in variants for t in tests for s in seeds]


def keys(variant_names, duration=protocol.PAPER_DURATION, controller_params=None) -> dict:
    """{variant: store key} (`case_key`) of each variant as its FMU is now, with the
    parameters set on it ({variant: {name: value}})."""
    params = controller_params or {}
    return {v: case_key(variant(v), params.get(v), duration) for v in variant_names}


def run_study(folder, seeds, variants=tuple(VARIANTS), tests=TESTS, scheduler=None, workers=None,
              progress=True, duration=protocol.PAPER_DURATION, limit=None, client=None, sample_rss_every=0,
              controller_params=None, engine="master"):
    """Run every case not yet in the store at `folder`; returns a summary dict.
    A case is stored under its key (`case_key`): an FMU rebuilt since, or other
    parameters, is a case not yet stored. `limit`: stop submitting after that many new
    cases (used to test resuming). `engine`: "master" (the SSP's three FMUs) or "loop"
    (each controller's StewartLoop_<CTRL>.fmu, read from target/fmu/ on the workers: a
    local cluster)."""
    from . import cluster
    from ..system.paths import SSP_DIR
    from ..system.ssp_writer import build_ssp

    store = Store(folder)
    # The verdict's bounds are a setting: results judged by other bounds are not resumed.
    BOUNDS = health.BOUNDS

    store.check_settings({"duration": float(duration), "verdict": BOUNDS})
    done = store.done()
    params = controller_params or {}
    key = keys(variants, duration, params)
    todo = [c for c in cases(seeds, variants, tests) if Store.name(*c, key[c[1]]) not in done]
    if limit is not None:
        todo = todo[:limit]
    summary = {"cases": len(cases(seeds, variants, tests)), "skipped": len(cases(seeds, variants, tests)) - len(todo),
               "ran": 0, "wall_s": 0.0, "rss": []}
    if not todo:
        return summary
    base = nominal()
    fmus = sorted({variant(v)[0] for v in variants})
    from ..system import user_controllers

    for f in fmus:  # packed again when an FMU changed (a user's: from its own path)
        if user_controllers.get(f) is None:
            build_ssp(f)
    ctx = cluster.connect(scheduler, workers) if client is None else contextlib.nullcontext(client)
    with ctx as cl:
        shipment = cluster.Shipment(cl, fmus, SSP_DIR)
        items = [(s, v, t, params.get(v), duration, base, *shipment[variant(v)[0]], variant(v), key[v], engine)
                 for s, v, t in todo]

        def keep(i, rows):
            store.write(rows)
            summary["ran"] += 1

        stats = cluster.map_tasks(cl, run_case, items, keep, progress=progress, desc=f"study: {len(todo)} runs",
                                  sample_rss_every=sample_rss_every)
    summary.update(wall_s=stats["wall_s"], rss=stats["rss"])
    return summary
