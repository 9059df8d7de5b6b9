"""Robust tuning: each controller's gains that minimize the worst lag over a sample of plants.

Objective of a gain vector, over the training plants (the nominal plant and seeds
`TRAIN_SEED`…) and the paper's six single-DOF tests:

    J = max lag + GAIN_PENALTY · max(0, max |gain| − 0.5 dB) + UNSTABLE_PENALTY · (cases not steady)
          + PEAK_PENALTY · max(0, peak − PEAK_LIMIT)

where `peak` is the largest gain of the frequency response at `PEAK_FREQUENCIES` (the
sweep's runs, every DOF) of two plants: the nominal one and the softest training plant
(least bulk modulus, so the lowest hydraulic natural frequency and the largest peak). The
paper's tests are all below 2.5 Hz, so without this term the search trades the loop's
damping above them for lag at them: the gains it found peaked at +5 dB at 10 Hz, and with
the peak bounded on the nominal plant alone, a soft held-out plant still oscillated. So the |gain| ≤ 0.5 dB, resonance and
stability constraints are penalties (a constrained optimizer
would need gradients the simulations do not give). The search is scipy.optimize's
bounded Nelder–Mead in normalized coordinates (each gain mapped onto [0, 1], on a log
scale where its range spans decades or the FMU says so), started at the FMU's defaults: derivative-free,
it needs no smooth objective (J is a maximum over cases), and a budget of a few dozen
evaluations of dozens of runs each is what a 2-core machine affords; started at the
defaults, it cannot end worse than them on the training sample. Each evaluation sends its
runs to the Dask cluster at once. The gains found are then checked on a held-out sample
of plants (other seeds) against the defaults, and on the nominal plant's seven tests.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np

from ..experiments import health, protocol
from ..system import search_space
from . import cluster, uncertainty

TRAIN_SEED = 1  # training plants are seeds 1, 2, …; the study's (held-out) plants start at 1000
GAIN_LIMIT = 0.5  # dB
GAIN_PENALTY = 20.0  # deg of J per dB beyond the limit
UNSTABLE_PENALTY = 100.0  # deg of J per case not steady
# A resonance peak of at most 3 dB (M_r ≤ 1.4, a damping ratio of about 0.4 or more): the
# usual bound of a servo design, since a peak is what a plant further from the model turns
# into an oscillation. AFLC's defaults peak at +2.0 dB (surge, 10 Hz).
PEAK_LIMIT = 3.0  # dB
PEAK_PENALTY = 20.0  # deg of J per dB beyond the limit
PEAK_FREQUENCIES = (4.0, 6.0, 8.0, 10.0)  # Hz; `check` then looks at the whole sweep


@dataclass(frozen=True)
class Gain:
    name: str  # a controller parameter, or a coordinate that sets some (TFL's omega_n)
    low: float
    high: float
    default: float
    log: bool = True
    # A coordinate's parameters, ((name, factor, power), ...): each = factor · value^power.
    sets: tuple = ()


# Every controller's space comes from its FMU (`fmu_space`): the search space it declares
# (search_space.py; the project's FMUs declare theirs with their variables, since their
# gains' declared ranges are open), else its tunable Real parameters with a finite min and
# max; or it is given as --gain NAME=LO:HI[:log] (`parse_gain`).
# A range spanning this ratio or more (and above 0) is searched on a log scale, unless
# the FMU says which scale.
LOG_RATIO = 10.0
# The space of each variant searched in this process (Evaluator, tune): `space_for`.
_SPACES: dict = {}


class SpaceError(ValueError):
    """No search space, or a --gain the FMU would refuse: the message says why."""


def _settable(interface, name: str, where: str):
    """The FMU's Real parameter `name` that a tuning may set, or SpaceError."""
    p = interface.parameters.get(name)
    if p is None or p.type != "Real" or p.causality != "parameter" or p.variability not in ("tunable", "fixed"):
        raise SpaceError(f"{where}: {name!r} is not a Real parameter of the FMU that can be set")
    return p


def _declared(entry, interface) -> Gain:
    """The Gain of one entry of an FMU's declared search space (search_space.py)."""
    where = f"{interface.path.name}: search space"
    if isinstance(entry, search_space.Coordinate):
        for name, _, _ in entry.sets:
            _settable(interface, name, where)
        name, start = entry.name, entry.start
    else:
        p = _settable(interface, entry.variable, where)
        if (p.min is not None and entry.min < p.min) or (p.max is not None and entry.max > p.max):
            raise SpaceError(f"{where}: {entry.variable} {entry.min:g}..{entry.max:g} leaves its declared range")
        name, start = entry.variable, float(p.start) if p.start is not None else entry.min
    if not (math.isfinite(entry.min) and math.isfinite(entry.max) and entry.max > entry.min):
        raise SpaceError(f"{where}: {name} needs finite min < max")
    log = entry.scale == "log" if entry.scale else (entry.min > 0 and entry.max / entry.min >= LOG_RATIO)
    if log and entry.min <= 0:
        raise SpaceError(f"{where}: {name}: a log scale needs min > 0")
    sets = getattr(entry, "sets", ())
    return Gain(name, entry.min, entry.max, min(max(start, entry.min), entry.max), log, sets)


def fmu_space(interface) -> tuple:
    """The search space of an FMU: the one it declares (search_space.py), else each
    tunable Real parameter with a finite min and max (log scale where max/min >=
    LOG_RATIO and min > 0); each gain started at its start value."""
    try:
        declared = search_space.read(interface.path)
    except search_space.SearchSpaceError as e:
        raise SpaceError(str(e)) from None
    if declared is not None:
        return tuple(_declared(entry, interface) for entry in declared)
    out = []
    for p in interface.parameters.values():
        if p.type != "Real" or p.variability != "tunable" or p.min is None or p.max is None:
            continue
        if not (math.isfinite(p.min) and math.isfinite(p.max) and p.max > p.min):
            continue
        start = float(p.start) if p.start is not None else p.min
        log = p.min > 0 and p.max / p.min >= LOG_RATIO
        out.append(Gain(p.name, p.min, p.max, min(max(start, p.min), p.max), log))
    return tuple(out)


def parse_gain(text: str, interface=None) -> Gain:
    """`NAME=LO:HI[:log]` (or `:lin`); checked against the FMU's declared parameter when
    `interface` is given (a tunable or fixed Real whose declared range holds LO..HI)."""
    name, eq, rng = text.partition("=")
    parts = rng.split(":")
    if not eq or len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] not in ("log", "lin")):
        raise SpaceError(f"--gain {text!r}: write NAME=LO:HI or NAME=LO:HI:log")
    try:
        lo, hi = float(parts[0]), float(parts[1])
    except ValueError:
        raise SpaceError(f"--gain {text!r}: LO and HI must be numbers") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and hi > lo):
        raise SpaceError(f"--gain {text!r}: needs finite LO < HI")
    log = parts[2] == "log" if len(parts) == 3 else (lo > 0 and hi / lo >= LOG_RATIO)
    if log and lo <= 0:
        raise SpaceError(f"--gain {text!r}: a log scale needs LO > 0")
    default = None
    if interface is not None:
        p = interface.parameters.get(name)
        if p is None:
            import difflib

            close = difflib.get_close_matches(name, list(interface.parameters), n=3)
            raise SpaceError(f"--gain {name}: the FMU has no parameter {name!r}"
                             + (f" (did you mean {', '.join(close)}?)" if close else ""))
        if p.type != "Real" or p.variability not in ("tunable", "fixed") or p.causality != "parameter":
            raise SpaceError(f"--gain {name}: {name} is a {p.type} {p.causality}/{p.variability}, not a Real "
                             "parameter that can be set")
        if (p.min is not None and lo < p.min) or (p.max is not None and hi > p.max):
            raise SpaceError(f"--gain {name}={lo:g}:{hi:g} leaves the declared range "
                             f"[{'-inf' if p.min is None else format(p.min, 'g')}, "
                             f"{'inf' if p.max is None else format(p.max, 'g')}]")
        if p.start is not None:
            default = min(max(float(p.start), lo), hi)
    return Gain(name, lo, hi, lo if default is None else default, log)


def space_for(variant: str, gains=None) -> tuple:
    """The search space of `variant`: the --gain texts given, else the FMU's (`fmu_space`),
    the same for the project's controllers as for a user's. Remembered for `tune`."""
    from ..system import user_controllers

    fmu, _ = uncertainty.variant(variant)
    user = user_controllers.get(fmu)
    itf = user.interface if user is not None else _interface(fmu)
    if gains:
        space = tuple(parse_gain(g, itf) for g in gains)
    else:
        space = fmu_space(itf)
        if not space:
            raise SpaceError(f"{variant} ({itf.path.name}) declares no search space (no {search_space.TOOL} "
                             "annotation) and no tunable Real parameter with a finite min and max: give the search "
                             "space with --gain NAME=LO:HI[:log]")
    _SPACES[variant] = space
    return space


def _interface(fmu: str):
    """The interface of the project's controller `fmu`: its packaged FMU, or where it is
    not packaged yet, its checked-in description."""
    from ..system import interface_check
    from ..system.paths import MODEL_DESCRIPTIONS

    path = uncertainty.fmu_file(fmu)
    return interface_check.check(path if path.is_file() else MODEL_DESCRIPTIONS / f"{fmu}.xml")


def _space(variant: str) -> tuple:
    if variant not in _SPACES:
        space_for(variant)
    return _SPACES[variant]


def _power(x: float, n: int) -> float:
    """x^n by repeated products (x·x: pow() need not round alike)."""
    if n < 0:
        return 1.0 / _power(x, -n)
    out = 1.0
    for _ in range(n):
        out *= x
    return out


def to_unit(g: Gain, v: float) -> float:
    return (math.log(v / g.low) / math.log(g.high / g.low)) if g.log else (v - g.low) / (g.high - g.low)


def from_unit(g: Gain, z: float) -> float:
    z = min(max(float(z), 0.0), 1.0)
    return g.low * (g.high / g.low) ** z if g.log else g.low + (g.high - g.low) * z


def controller_params(variant: str, values: dict) -> dict:
    """The FMU parameters of a point of the search space: a coordinate sets the parameters
    it declares (factor · value^power), any other value is a parameter itself."""
    gains = {g.name: g for g in _space(variant)}
    out = {}
    for name, value in values.items():
        g = gains.get(name)
        if g is None or not g.sets:
            out[name] = value
            continue
        for parameter, factor, power in g.sets:
            out[parameter] = factor * _power(value, power)
    return out


def defaults(variant: str) -> dict:
    return {g.name: g.default for g in _space(variant)}


def score(rows: list[dict], sweep_rows=()) -> dict:
    """Worst lag, worst |gain|, resonance peak, cases not steady, and J of a set of rows
    (and of the nominal plant's sweep rows, when given)."""
    cases = {}
    for r in rows:
        cases.setdefault((r["test"], r["seed"]), []).append(r)
    unsteady = sum(not all(r["steady"] for r in c) for c in cases.values())
    unsteady += sum(not r["steady"] for r in sweep_rows)
    ok = [r for r in rows if r["steady"] and math.isfinite(r["lag_deg"])]
    lag = max((r["lag_deg"] for r in ok), default=math.inf)
    gain = max((abs(r["gain_db"]) for r in ok), default=math.inf)
    peaks = [r["gain_db"] for r in sweep_rows if r["steady"] and math.isfinite(r["gain_db"])]
    peak = max(peaks, default=-math.inf if not sweep_rows else math.inf)
    j = (lag + GAIN_PENALTY * max(0.0, gain - GAIN_LIMIT) + UNSTABLE_PENALTY * unsteady
         + PEAK_PENALTY * max(0.0, peak - PEAK_LIMIT))
    return {"J": j if math.isfinite(j) else 1e6, "lag": lag, "gain": gain, "peak": peak, "unsteady": unsteady,
            "cases": len(cases)}


def run_sweep_case(seed, variant, dof, frequency, controller_params, base, ssp, digest, spec=None):
    """One run of plant `seed`'s frequency sweep (on a Dask worker): its gain. The task
    carries the SSP and `spec` (FMU name, fixed parameters): no lookup by name here."""
    from ..cosim.errors import SimulationError

    fmu, fixed = spec if spec is not None else uncertainty.variant(variant)
    run = protocol.sweep_run(fmu, dof, frequency)
    plant, _ = uncertainty.draw(seed, base)
    run.parameters = {"platform": plant, "controller": dict(fixed, **controller_params)}
    folder = cluster.local_ssp(run.controller, ssp, digest)
    try:
        [row] = protocol.run_one(run, folder)["rows"]
        return {"seed": seed, "dof": dof, "frequency": frequency, "gain_db": float(row["gain_db"]), "lag_deg": float(row["lag_deg"]),
                "steady": health.healthy(row), "failures": row.get("failures", "")}
    except SimulationError:
        return {"seed": seed, "dof": dof, "frequency": frequency, "gain_db": math.nan, "lag_deg": math.nan,
                "steady": False, "failures": "failed"}


class Evaluator:
    """Runs a controller's gains over plants × tests on the cluster, memoized."""

    def __init__(self, client, variant, seeds, tests, duration=protocol.PAPER_DURATION, progress=False,
                 peak_frequencies=PEAK_FREQUENCIES, engine="master"):
        # engine "loop": the time-domain cases on StewartLoop_<CTRL>.fmu (the same rows, bit
        # for bit; the frequency sweeps stay on the master).
        self.engine = engine
        self.client, self.variant, self.seeds, self.tests = client, variant, list(seeds), list(tests)
        self.peak_frequencies = tuple(peak_frequencies)
        # The plants whose resonance is bounded: the nominal one and the softest of the others.
        others = [s for s in self.seeds if s != uncertainty.NOMINAL_SEED]
        self.peak_seeds = [uncertainty.NOMINAL_SEED] + ([min(others, key=lambda s: uncertainty.draw(s)[1]["E"])] if others else [])
        self.duration, self.progress = duration, progress
        self.base = uncertainty.nominal()
        self.spec = uncertainty.variant(variant)
        self.shipment = cluster.Shipment(client, [self.spec[0]], protocol.SSP_DIR)
        self.memo: dict = {}
        self.history: list = []

    def rows(self, params: dict, seeds=None, tests=None) -> list[dict]:
        seeds = self.seeds if seeds is None else list(seeds)
        tests = self.tests if tests is None else list(tests)
        items = [(s, self.variant, t, params, self.duration, self.base, *self.shipment[self.spec[0]], self.spec, "",
                  self.engine) for s in seeds for t in tests]
        out = []
        cluster.map_tasks(self.client, uncertainty.run_case, items, lambda i, rows: out.extend(rows), progress=self.progress,
                          desc=f"{self.variant} {len(items)} runs")
        return sorted(out, key=lambda r: (r["test"], r["seed"], r["dof"]))

    def sweep_rows(self, params: dict, frequencies=PEAK_FREQUENCIES, seeds=None) -> list[dict]:
        """The frequency response of plants `seeds` (default: the peak plants) at `frequencies`, every DOF."""
        fmu = self.spec[0]
        seeds = self.peak_seeds if seeds is None else list(seeds)
        items = [(s, self.variant, d, f, params, self.base, *self.shipment[fmu], self.spec) for s in seeds
                 for d in protocol.DOFS for f in frequencies]
        out = []
        cluster.map_tasks(self.client, run_sweep_case, items, lambda i, row: out.append(row), progress=self.progress,
                          desc=f"{self.variant} sweep {len(items)} runs")
        return sorted(out, key=lambda r: (r["seed"], protocol.DOFS.index(r["dof"]), r["frequency"]))

    def __call__(self, values: dict) -> dict:
        key = tuple(round(values[g.name], 12) for g in _space(self.variant))
        if key not in self.memo:
            params = controller_params(self.variant, values)
            sc = score(self.rows(params), self.sweep_rows(params, self.peak_frequencies))
            self.memo[key] = sc
            self.history.append({"values": dict(values), **sc})
        return self.memo[key]


def tune(client, variant: str, n_train: int = 6, max_evaluations: int = 40, tests=protocol.DOFS, progress=True,
         log=print, peak_frequencies=PEAK_FREQUENCIES, duration=protocol.PAPER_DURATION, engine="master") -> dict:
    """Search `variant`'s gains; returns {"default", "best", their scores, "history"}.
    `engine`: "master" or "loop" (the time-domain cases on the loop FMU, see Evaluator)."""
    from scipy.optimize import minimize

    space = _space(variant)
    seeds = [uncertainty.NOMINAL_SEED] + list(range(TRAIN_SEED, TRAIN_SEED + n_train))
    ev = Evaluator(client, variant, seeds, tests, duration=duration, progress=False,
                   peak_frequencies=peak_frequencies, engine=engine)
    values = lambda z: {g.name: from_unit(g, zi) for g, zi in zip(space, z)}  # noqa: E731

    def objective(z):
        sc = ev(values(z))
        log(f"  {variant} {fmt(values(z))}: J = {sc['J']:.2f} (lag {sc['lag']:.2f}°, |gain| {sc['gain']:.2f} dB, "
            f"peak {sc['peak']:+.2f} dB, {sc['unsteady']} not steady)")
        return sc["J"]

    z0 = np.array([to_unit(g, g.default) for g in space])
    # First simplex: each gain moved by a fifth of its (normalized) range, toward the middle.
    simplex = [z0] + [z0 + np.eye(len(space))[k] * (0.2 if z0[k] < 0.5 else -0.2) for k in range(len(space))]
    res = minimize(objective, z0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(space),
                   options={"maxfev": max_evaluations, "initial_simplex": np.array(simplex), "xatol": 0.01,
                            "fatol": 0.05})
    best = min(ev.history, key=lambda h: h["J"])
    default = ev(defaults(variant))
    return {"variant": variant, "train_seeds": seeds, "peak_seeds": ev.peak_seeds, "tests": list(tests), "default": defaults(variant),
            "default_score": default, "best": best["values"], "best_score": {k: best[k] for k in default},
            "evaluations": len(ev.history), "scipy_message": str(res.message), "history": ev.history}


def check(client, variant: str, values: dict, seeds, tests=uncertainty.TESTS, engine="master") -> dict:
    """Score of gains `values` on plants `seeds` (e.g. held out) and on the nominal plant."""
    ev = Evaluator(client, variant, seeds, tests, engine=engine)
    rows = ev.rows(controller_params(variant, values))
    nominal = ev.rows(controller_params(variant, values), seeds=[uncertainty.NOMINAL_SEED])
    single = lambda rs: [r for r in rs if r["test"] != "all"]  # noqa: E731
    both = lambda rs: [r for r in rs if r["test"] == "all"]  # noqa: E731
    keep = ("seed", "test", "dof", "lag_deg", "gain_db", "steady")
    sweep = ev.sweep_rows(controller_params(variant, values), protocol.SWEEP_FREQUENCIES, seeds=[uncertainty.NOMINAL_SEED])
    finite = [r for r in sweep if math.isfinite(r["gain_db"])]
    top = max(finite, key=lambda r: r["gain_db"], default=None)
    return {"sweep_peak": None if top is None else {k: top[k] for k in ("dof", "frequency", "gain_db")},
            "sweep_steady": sum(r["steady"] for r in sweep), "sweep_runs": len(sweep), "sweep": sweep,
            "held_out": score(rows), "held_out_single": score(single(rows)),
            "held_out_all": score(both(rows)) if both(rows) else None,
            "nominal": score(nominal), "nominal_single": score(single(nominal)),
            "nominal_all": score(both(nominal)) if both(nominal) else None,
            "stable_fraction": 1.0 - score(rows)["unsteady"] / max(score(rows)["cases"], 1),
            "rows": [{k: r[k] for k in keep} for r in rows + nominal]}


def fmt(values: dict) -> str:
    return ", ".join(f"{k} = {v:.3g}" for k, v in values.items())


def save(path, result):
    with open(path, "w") as f:
        json.dump(result, f, indent=1, default=float)
