"""A slam run: the plant alone, its valves held at a constant command until legs run
into their end stops, recorded like a protocol run (``runs/*.csv``) so the 3D view can
show the end-stop markers on real data.

The system is the StewartPlatform FMU by itself: no controller, ``u[1..6]`` bound to
constants (an input bound to a value, as the SSP binds ``force_cmd``), so the valves
open fully and stay open."""

from __future__ import annotations

import pathlib

from fmpy import read_model_description

from ..cosim.master import Master
from ..cosim.ssp import Component, System
from ..system.paths import FMU_DIR

# Legs 1 and 2 (one pair) extend at the full command, legs 4 and 5 retract: the
# platform tilts and heaves until those legs reach their stops; legs 3 and 6 are
# held (command 0), so the view must show markers on some legs and not on others.
SLAM_COMMAND = (1.0, 1.0, 0.0, -1.0, -1.0, 0.0)  # × u_max
SLAM_DURATION = 1.0  # s
RECORD = [f"{s}[{i}]" for s in ("length", "length_dot", "pA", "pB", "force", "spool", "pose", "pose_dot", "u")
          for i in range(1, 7)]


def plant_system(fmu: pathlib.Path | None = None, inputs: dict | None = None) -> System:
    """The plant alone as a one-component System; `inputs` binds its inputs by name."""
    fmu = pathlib.Path(fmu or FMU_DIR / "StewartPlatform.fmu")
    if not fmu.is_file():
        raise FileNotFoundError(f"{fmu} is not packaged yet (bash scripts/setup.sh packages it)")
    md = read_model_description(str(fmu))
    variables = {v.name: v for v in md.modelVariables}
    bound = {v: 0.0 for v in variables if v.startswith(("u[", "force_cmd[", "wrench_ext["))}
    bound.update(inputs or {})
    comp = Component("platform", fmu.name, fmu, {k: ("Real", float(v)) for k, v in bound.items()}, {}, md, variables)
    return System("plant_alone", fmu, {"platform": comp}, [])


def slam(csv: pathlib.Path, command=SLAM_COMMAND, duration: float = SLAM_DURATION, fmu=None) -> pathlib.Path:
    """Run the plant with `command` (fractions of u_max on each valve) and write its CSV."""
    system = plant_system(fmu)
    u_max = float(system.components["platform"].variables["u_max"].start)
    u = {f"u[{i + 1}]": c * u_max for i, c in enumerate(command)}
    system.components["platform"].parameters.update({k: ("Real", v) for k, v in u.items()})
    res = Master(system, 1e-3, record={"platform": RECORD}).run(duration)
    csv = pathlib.Path(csv)
    csv.parent.mkdir(parents=True, exist_ok=True)
    res.to_csv(csv)
    return csv
