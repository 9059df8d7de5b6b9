"""The paper's protocol (MODEL.md section 6) and the frequency sweep, run through the master.

A `Run` is one simulation: a controller and the six sinusoids of the Trajectory (and, for
the uncertainty study, parameters of the plant or the controller). It is run by
`run_one` in this process or on a Dask worker (`study.cluster.run_many`: a LocalCluster
over the machine's cores or an existing cluster); the SSP of each controller is read
once per process.
"""

from __future__ import annotations

import math
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

from . import health
from . import metrics
from ..cosim.master import Master
from ..cosim.ssp import load_system
from ..system.paths import SSP_DIR

DOFS = metrics.DOF_NAMES
# MODEL.md section 6: (amplitude in m or rad, frequency in Hz) per DOF.
PAPER = {
    "surge": (0.010, 2.5),
    "sway": (0.010, 1.0),
    "heave": (0.010, 3.0),
    "roll": (math.radians(5.0), 1.5),
    "pitch": (math.radians(2.0), 1.0),
    "yaw": (math.radians(5.0), 2.0),
}
# The paper's reported maxima (Fig. 4 text): lag linear/angular (deg), fading (dB).
PAPER_MAXIMA = {
    "PDFC": {"lag_lin": 44.0, "lag_ang": 28.8, "fade_lin": 1.7, "fade_ang": 1.08},
    "AFLC": {"lag_lin": 15.0, "lag_ang": 12.0, "fade_lin": 0.88, "fade_ang": 0.80},
}
SWEEP_FREQUENCIES = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0)

RAMP_TIME = 0.5  # s, the Trajectory's fade-in
SETTLE = 0.5  # s after the fade-in before the analysis window opens
PAPER_DURATION = RAMP_TIME + SETTLE + 2.0  # a 2 s window: whole periods of all six

# What the master records besides the connected signals.
RECORD = {"platform": [f"{s}[{i}]" for s in ("pose", "spool", "force") for i in range(1, 7)],
          "controller": [f"length_ref[{i}]" for i in range(1, 7)]}


@dataclass
class Run:
    controller: str
    test: str  # "surge".."yaw", "all", or "sweep"
    amplitude: tuple  # six values, m or rad
    frequency: tuple  # six values, Hz (0 where not driven)
    duration: float
    ramp_time: float = RAMP_TIME
    settle: float = SETTLE
    kind: str = "paper"  # "paper" or "sweep"
    keep: bool = True  # return the signals (paper runs: CSV and figures)
    order: str = "gauss-seidel"
    # {component: {name: value}} set after the SSP's bindings (e.g. a drawn plant).
    parameters: dict | None = None
    # "master": the three FMUs of the SSP through stewart_cosim.cosim.master; "loop": the
    # controller's one-FMU loop StewartLoop_<CTRL>.fmu through the same master (one
    # doStep and one read per 1 ms; Gauss-Seidel inside, bit for bit the same run).
    engine: str = "master"

    @property
    def driven(self) -> list[int]:
        return [j for j in range(6) if self.amplitude[j] != 0 and self.frequency[j] > 0]

    @property
    def name(self) -> str:
        if self.kind == "sweep":
            j = self.driven[0]
            return f"{self.controller}_sweep_{DOFS[j]}_{self.frequency[j]:g}Hz"
        return f"{self.controller}_{self.test}"

    @property
    def steps(self) -> int:
        return int(round(self.duration / 1e-3))

    def trajectory_parameters(self) -> dict:
        p = {"ramp_time": self.ramp_time}
        for j in range(6):
            p[f"amplitude[{j + 1}]"] = float(self.amplitude[j])
            p[f"frequency[{j + 1}]"] = float(self.frequency[j]) if self.frequency[j] > 0 else 1.0
            p[f"phase[{j + 1}]"] = 0.0
            p[f"offset[{j + 1}]"] = 0.0
        return p


def single(controller: str, dof: str, amplitude=None, frequency=None, duration=None, **kw) -> Run:
    a0, f0 = PAPER[dof]
    a = [0.0] * 6
    f = [0.0] * 6
    j = DOFS.index(dof)
    a[j] = a0 if amplitude is None else amplitude
    f[j] = f0 if frequency is None else frequency
    return Run(controller, dof, tuple(a), tuple(f), duration or PAPER_DURATION, **kw)


def all_six(controller: str, duration=None, **kw) -> Run:
    return Run(controller, "all", tuple(PAPER[d][0] for d in DOFS), tuple(PAPER[d][1] for d in DOFS),
               duration or PAPER_DURATION, **kw)


def sweep_amplitude(dof: str, f: float, scale: float = 1.0) -> float:
    """The paper's amplitude up to its frequency, then falling as 1/f: the peak
    velocity never exceeds that of the paper's test of that DOF."""
    a0, f0 = PAPER[dof]
    return scale * a0 * min(1.0, f0 / f)


def sweep_run(controller: str, dof: str, f: float, scale: float = 1.0) -> Run:
    # The analysis window: the shortest of 1, 2, 4 s that holds whole periods.
    window = next(w for w in (1.0, 2.0, 4.0) if w * f >= 1 and abs(w * f - round(w * f)) < 1e-9)
    ramp = min(RAMP_TIME, 2.0 / f)
    settle = 0.3
    return single(controller, dof, sweep_amplitude(dof, f, scale), f, duration=round(ramp + settle + window, 3),
                  ramp_time=ramp, settle=settle, kind="sweep", keep=False)


def paper_protocol(controllers, dofs=DOFS, duration=None, include_all=True) -> list[Run]:
    runs = []
    for c in controllers:
        runs += [single(c, d, duration=duration) for d in dofs]
        if include_all:
            runs.append(all_six(c, duration=duration))
    return runs


def sweep(controllers, dofs=DOFS, frequencies=SWEEP_FREQUENCIES, scale: float = 1.0) -> list[Run]:
    return [sweep_run(c, d, f, scale) for c in controllers for d in dofs for f in frequencies]


# ------------------------------------------------------------------------- running

_SYSTEMS: dict = {}


def ssp_file(controller: str, ssp_dir=SSP_DIR) -> pathlib.Path:
    """The SSP of `controller`: a user's registered controller (user_controllers.py)
    has its own, packed from its FMU's path; else ssp_dir/stewart_<controller>.ssp."""
    from ..system import user_controllers

    if pathlib.Path(ssp_dir) == pathlib.Path(SSP_DIR) and user_controllers.get(controller) is not None:
        return user_controllers.ssp_path(controller)
    return pathlib.Path(ssp_dir) / f"stewart_{controller}.ssp"


def system_for(controller: str, ssp_dir=SSP_DIR):
    path = ssp_file(controller, ssp_dir)
    key = (controller, str(path), path.stat().st_mtime_ns if path.is_file() else 0)
    if key not in _SYSTEMS:
        _SYSTEMS[key] = load_system(path)
    return _SYSTEMS[key]


def forget_systems():
    """Drop the systems read so far (after `ssp.cleanup()` removed their folders)."""
    _SYSTEMS.clear()


def analyse(run: Run, res, u_max: float, l0: float | None = None, stroke: float | None = None) -> list[dict]:
    """One row per analysed DOF (the driven one, or all six for the all-six run), with the
    health figures and verdict of `health` (over the analysis window of the slowest drive)."""
    t = res.time
    ref = res.block("trajectory", "pose_ref")
    pose = res.block("platform", "pose")
    spool = res.block("platform", "spool")
    u = res.block("controller", "u")
    lref = res.block("controller", "length_ref")
    length = res.block("platform", "length")
    h = float(t[1] - t[0])
    sat_total, sat_legs = metrics.saturation_time(spool, u, h, u_max)
    rows = []
    t_start = run.ramp_time + run.settle
    slowest = min(run.frequency[j] for j in run.driven)
    w_all = metrics.whole_period_window(t, slowest, t_start)
    p_a = res.block("platform", "pA") if "platform.pA[1]" in res.index else None
    p_b = res.block("platform", "pB") if "platform.pB[1]" in res.index else None
    fig = health.figures(
        h=h, drive=max(run.frequency[j] for j in run.driven),
        p_a=None if p_a is None else p_a[w_all], p_b=None if p_b is None else p_b[w_all],
        u=u[w_all], spool=spool[w_all], u_max=u_max, length=length[w_all], l0=l0, stroke=stroke)
    for j in run.driven:
        f = run.frequency[j]
        w = metrics.whole_period_window(t, f, t_start)
        db, lag = metrics.gain_phase(ref[:, j], pose[:, j], t, f, w)
        rms, peak = metrics.tracking_error(ref[:, j], pose[:, j], w)
        leg_rms = float(np.sqrt(np.mean((lref[w] - length[w]) ** 2, axis=0)).max())
        # Growth of the joint-space error over the window (all six legs, one scale).
        grow = metrics.growth(lref - length, t, f, w)
        row = dict(
            controller=run.controller, test=run.test, kind=run.kind, dof=DOFS[j], frequency=f,
            amplitude=run.amplitude[j], gain_db=db, lag_deg=lag, err_rms=rms, err_peak=peak,
            leg_err_rms=leg_rms, saturation_s=sat_total, saturation_frac=sat_total / (t[-1] - t[0]),
            window_s=(w.stop - w.start) * h, duration=run.duration, growth=grow, **fig,
        )
        if len(run.driven) == 1:
            c = metrics.coupling(pose, j, run.amplitude[j], w)
            k = int(np.nanargmax(c))
            row.update(coupling_max=float(c[k]), coupling_dof=DOFS[k])
            rms_all = metrics.rms_coupling(pose, w)
            for i in range(6):
                row[f"rms_{DOFS[i]}"] = float(rms_all[i])
        else:
            row.update(coupling_max=math.nan, coupling_dof="")
        v = health.verdict(row)
        row.update(healthy=v["healthy"], failures="; ".join(v["failures"]))
        rows.append(row)
    return rows


def _to_si(res, system):
    """The recorded signals in SI units: a controller's declared in another unit of the
    same base unit (mm) are converted, as on its connections (cosim/ssp.py, Connection)."""
    from ..cosim.ssp import unit

    for column, i in res.index.items():
        comp, _, var = column.partition(".")
        c = system.components.get(comp)
        u = unit(c, var) if c is not None and var in c.variables else None
        if u is not None and u[1] is not None and (u[2], u[3]) != (1.0, 0.0):
            res.data[:, i] = u[2] * res.data[:, i] + u[3]


def plant_limits(system, run: Run, component: str = "platform", prefix: str = "") -> tuple:
    """(u_max, l0, stroke) of the run's plant: the SSP's start values, or the run's own.
    The plant is `component`, its variables named `prefix` + name (the loop FMU's
    "stewartplatform.")."""
    platform = system.components[component]
    variables = platform.variables
    own = (run.parameters or {}).get("platform", {})

    def value(name, default=None):
        if name in own:
            return float(own[name])
        name = prefix + name
        if name in platform.parameters:
            return float(platform.parameters[name][1])
        return float(variables[name].start) if name in variables and variables[name].start is not None else default

    return value("u_max", 10.0), value("l0"), value("stroke")


def run_one(run: Run, ssp_dir=SSP_DIR, csv_dir=None, timing: bool = False, table: bool = False) -> dict:
    """Simulate and analyse `run`; `table`: also return the CSV's columns (for a client
    that writes the CSV files of runs made elsewhere)."""
    params = {"trajectory": run.trajectory_parameters()}
    for comp, values in (run.parameters or {}).items():
        params.setdefault(comp, {}).update(values)
    if run.engine == "loop":
        from ..system import loop_fmu

        if run.order != "gauss-seidel":
            raise ValueError(f"the loop FMU steps Gauss-Seidel inside, not {run.order!r}")
        system = loop_fmu.loop_system(run.controller)
        record = {"loop": [f"{s}[{i}]" for s in loop_fmu.LOOP_SIGNALS for i in range(1, 7)]}
        master = Master(system, 1e-3, record=record, parameters={"loop": loop_fmu.loop_parameters(run.controller, params)})
        res = loop_fmu.loop_result(master.run(run.duration))
        limits = plant_limits(system, run, "loop", "stewartplatform.")
    elif run.engine == "master":
        system = system_for(run.controller, ssp_dir)
        master = Master(system, 1e-3, order=run.order, record=RECORD, parameters=params)
        res = master.run(run.duration, timing=timing)
        _to_si(res, system)
        limits = plant_limits(system, run)
    else:
        raise ValueError(f"engine must be 'master' or 'loop', not {run.engine!r}")
    out = {"run": asdict(run), "name": run.name, "rows": analyse(run, res, *limits),
           "wall_time": res.wall_time, "steps": run.steps, "timing": getattr(res, "timing", None)}
    if run.kind == "paper" and (csv_dir is not None or table):
        # The CSV's columns: every recorded signal but the reference's derivatives.
        cols = [c for c in res.columns if not c.startswith("trajectory.pose_ref_")]
        if csv_dir is not None:
            res.to_csv(pathlib.Path(csv_dir) / f"{run.name}.csv", cols)
        if table:
            out["table"] = {"time": res.time, "data": res.data[:, [res.index[c] for c in cols]], "columns": cols}
    if run.keep:
        out["time"] = res.time
        out["ref"] = res.block("trajectory", "pose_ref")
        out["pose"] = res.block("platform", "pose")
        out["u"] = res.block("controller", "u")
    return out


def write_table(table: dict, csv: pathlib.Path) -> pathlib.Path:
    """Write the CSV of a run from the `table` that `run_one(..., table=True)` returned
    (a run made on a worker, written where the client is)."""
    from ..cosim.bus import Result

    Result(table["time"], table["data"], table["columns"]).to_csv(csv)
    return csv
