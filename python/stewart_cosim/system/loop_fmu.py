"""The whole closed loop as one FMU, for tools that import a single FMU.

The project's own loops, ``target/fmu/StewartLoop_<CTRL>.fmu`` (FMI 2.0) and
``target/fmu3/StewartLoop_<CTRL>.fmu`` (FMI 3.0), are built by the Rust crate like every
other FMU (``src/models/stewart_loop.rs``: the three models composed natively, Gauss–Seidel
at ``h_inner``, bit for bit the master's run): `loop_fmu(controller)` finds them, and
`loop_system` makes one a system the master runs with the parameters of a `Run` (the study's and the
tuning's ``--engine loop``).

For a controller that exists only as an FMU (a user's own, not in this crate),
`build_container_fmu` packs Trajectory → that FMU → StewartPlatform with
fmu-manipulation-toolbox's ``fmucontainer`` (an FMI 2.0 Co-Simulation FMU that embeds the
three FMUs and steps them itself) from a container description written here, not from
the SSP: fmucontainer's SSD reader drops ParameterBindings and exposes nothing without
system-level connectors (which the SSP readers here refuse). Its known defects (start
values set before ``fmi2SetupExperiment`` lost, an Error-level message at every
instantiation, no ``documentation/index.html``, ≈ 3× the models' cost) are described in
docs/INTEROP.md. The container:
- steps at 1 ms inside in *sequential* order controller → platform → trajectory: the
  Gauss–Seidel order of ``stewart_cosim.cosim.master``;
- outputs ``pose[1..6]``, ``length[1..6]``, ``pA[1..6]``, ``pB[1..6]`` (the plant's),
  ``u[1..6]`` (the controller's), ``pose_ref[1..6]`` (the reference);
- exposes every parameter of the three FMUs as its own, named ``<fmu>.<name>`` with the
  FMU file's lower-cased stem: ``trajectory.amplitude[3]``, ``stewartplatform.V_0A``,
  ``aflc.K_p1`` (the native loops use the same names); the trajectory's defaults are the
  SSP's (the paper's heave test).
"""

from __future__ import annotations

import hashlib
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

from .controllers import names as controller_names
from .paths import ROOT
from .paths import FMU_DIR
from .ssp_writer import DEFAULT_TRAJECTORY, loop_connections, vector_names

STEP_SIZE = 1e-3
FMU3_DIR = ROOT / "target" / "fmu3"
CONTAINER_DIR = ROOT / "target" / "containers"
# The loop's own variables beside `<model>.<name>` parameters; where the master's run
# of the three FMUs has each of them.
LOOP_SIGNALS = {"pose": "platform", "length": "platform", "pA": "platform", "pB": "platform", "spool": "platform",
                "force": "platform", "u": "controller", "length_ref": "controller", "pose_ref": "trajectory"}


def loop_fmu(controller: str, fmi3: bool = False) -> pathlib.Path:
    """The packaged native loop FMU of `controller` (built by ``bash scripts/setup.sh``)."""
    path = (FMU3_DIR if fmi3 else FMU_DIR) / f"StewartLoop_{controller}.fmu"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is not packaged (run `bash scripts/setup.sh`)")
    return path


def loop_parameters(controller: str, parameters: dict) -> dict:
    """A master's {component: {name: value}} (trajectory, platform, controller) as the
    loop FMU's names (trajectory.x, stewartplatform.x, <controller lower-cased>.x)."""
    prefix = {"trajectory": "trajectory", "platform": "stewartplatform", "controller": controller.lower()}
    out = {}
    for comp, values in (parameters or {}).items():
        if comp not in prefix:
            raise KeyError(f"the loop FMU has no component {comp!r} (it has {', '.join(prefix)})")
        out.update({f"{prefix[comp]}.{k}": v for k, v in values.items()})
    return out


def loop_system(controller: str):
    """The loop FMU as a one-component system ("loop") for `stewart_cosim.cosim.master.Master`."""
    from fmpy import read_model_description

    from ..cosim.ssp import Component, System

    fmu = loop_fmu(controller)
    md = read_model_description(str(fmu))
    comp = Component("loop", str(fmu), fmu, {}, {}, md, {v.name: v for v in md.modelVariables})
    return System(f"StewartLoop_{controller}", fmu, {"loop": comp}, [], 0.0, None)


def loop_result(res):
    """The master's Result of the loop FMU with the columns named as in the run of the
    three FMUs (``loop.pose[3]`` -> ``platform.pose[3]``), so the analysis reads it alike."""
    from ..cosim.bus import Result

    def rename(c):
        name = c.split(".", 1)[1]
        return f"{LOOP_SIGNALS[name.split('[')[0]]}.{name}"

    out = Result(res.time, res.data, [rename(c) for c in res.columns], res.wall_time, res.order)
    out.loop_time = getattr(res, "loop_time", None)
    out.timing = None
    return out
OUTPUTS = {"platform": ("pose", "length", "pA", "pB"), "controller": ("u",), "trajectory": ("pose_ref",)}


def description(controller: str, trajectory: dict | None = None, step_size: float = STEP_SIZE) -> dict:
    """fmucontainer's JSON description of the loop with `controller`."""
    files = {"controller": f"{controller}.fmu", "platform": "StewartPlatform.fmu", "trajectory": "Trajectory.fmu"}
    links = [[files[a], va, files[b], vb] for a, va, b, vb in loop_connections()]
    outputs = [[files[comp], v, v] for comp, signals in OUTPUTS.items() for s in signals for v in vector_names(s)]
    starts = [[files["trajectory"], name, repr(float(value))]
              for name, value in (DEFAULT_TRAJECTORY if trajectory is None else trajectory).items()]
    return {
        "name": f"StewartLoop_{controller}.fmu",
        "step_size": step_size,
        "sequential": True,
        "mt": False,
        "auto_link": False,
        "auto_input": False,
        "auto_output": False,
        "auto_parameter": True,
        "auto_local": False,
        # Sequential mode steps the FMUs in this order.
        "fmu": [files["controller"], files["platform"], files["trajectory"]],
        "link": links,
        "output": outputs,
        "start": starts,
    }


def _fmucontainer() -> str:
    exe = pathlib.Path(sys.executable).with_name("fmucontainer")
    if exe.is_file():
        return str(exe)
    found = shutil.which("fmucontainer")
    if found is None:
        raise FileNotFoundError("fmucontainer (pip fmu-manipulation-toolbox) is not installed: run `bash scripts/setup.sh`")
    return found


def build_loop_fmu(controller: str) -> pathlib.Path:
    """The loop FMU of `controller`: the native one (kept for callers of the container era)."""
    return loop_fmu(controller)


def build_container_fmu(controller: str, out_dir: pathlib.Path = CONTAINER_DIR, fmu_dir: pathlib.Path = FMU_DIR,
                        trajectory: dict | None = None) -> pathlib.Path:
    """Pack ``StewartLoop_<controller>.fmu`` with fmucontainer into `out_dir` (not beside
    the native loops) from ``<fmu_dir>/<controller>.fmu``; returns its path.

    Raises FileNotFoundError naming a missing FMU, RuntimeError with fmucontainer's
    messages when it fails."""
    desc = description(controller, trajectory)
    missing = [f for f in desc["fmu"] if not (pathlib.Path(fmu_dir) / f).is_file()]
    if missing:
        raise FileNotFoundError(f"{', '.join(missing)} not in {fmu_dir} (run `bash scripts/setup.sh`)")
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / desc["name"]
    # Packing takes seconds: skip it when the description and the three FMUs (packaged
    # byte for byte reproducibly) are those of the container already there.
    inputs = hashlib.sha256(json.dumps(desc, sort_keys=True).encode())
    for f in desc["fmu"]:
        inputs.update((pathlib.Path(fmu_dir) / f).read_bytes())
    stamp = out_dir / f".{desc['name']}.inputs"
    if target.is_file() and stamp.is_file() and stamp.read_text() == inputs.hexdigest():
        return target
    with tempfile.TemporaryDirectory(prefix="stewart_loop_") as tmp:
        tmp = pathlib.Path(tmp)
        for f in desc["fmu"]:
            shutil.copy2(pathlib.Path(fmu_dir) / f, tmp / f)
        spec = tmp / f"StewartLoop_{controller}.json"
        spec.write_text(json.dumps(desc, indent=1))
        done = subprocess.run([_fmucontainer(), "-container", spec.name, "-fmu-directory", "."],
                              cwd=tmp, capture_output=True, text=True)
        built = tmp / desc["name"]
        if done.returncode != 0 or not built.is_file():
            errors = [ln for ln in (done.stdout + done.stderr).splitlines() if "ERROR" in ln or "CRITICAL" in ln]
            raise RuntimeError(f"fmucontainer failed for {controller} (exit {done.returncode}): "
                               + ("; ".join(errors) or (done.stdout + done.stderr)[-2000:]))
        shutil.move(str(built), target)
    stamp.write_text(inputs.hexdigest())
    return target


def build_all(controllers=None) -> dict[str, pathlib.Path]:
    """The native loop FMU of each of `controllers` (default: every controller, controllers.py)."""
    return {c: loop_fmu(c) for c in (controllers or controller_names())}
