"""The whole closed loop as one FMU, for tools that import a single FMU.

``build_loop_fmu("AFLC")`` writes ``target/fmu/StewartLoop_AFLC.fmu``: Trajectory →
controller → StewartPlatform packed by fmu-manipulation-toolbox's ``fmucontainer`` (an
FMI 2.0 Co-Simulation FMU that embeds the three FMUs and steps them itself) from a
container description written here, not from the SSP: fmucontainer's SSD reader drops
ParameterBindings and exposes nothing without system-level connectors (which the SSP
readers here refuse).

The container:
- steps at 1 ms inside (a master calls ``fmi2DoStep`` with multiples of it) in
  *sequential* order controller → platform → trajectory, each FMU taking its inputs
  from the container's buffer, stepping, and writing its outputs: the controller
  samples the reference and the measurements at t_k, the plant then steps with
  ``u(t_k)``: the Gauss–Seidel order of ``stewart_cosim.master`` (its default);
- outputs ``pose[1..6]``, ``length[1..6]``, ``pA[1..6]``, ``pB[1..6]`` (the plant's),
  ``u[1..6]`` (the controller's), ``pose_ref[1..6]`` (the reference);
- exposes every parameter of the three FMUs as its own, named ``<fmu>.<name>`` with the
  FMU file's lower-cased stem: ``trajectory.amplitude[3]``, ``stewartplatform.V_0A``,
  ``aflc.K_p1``; the trajectory's defaults are the SSP's (the paper's heave test).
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
from .ssp import DEFAULT_TRAJECTORY, FMU_DIR, _arr, loop_connections

STEP_SIZE = 1e-3
OUTPUTS = {"platform": ("pose", "length", "pA", "pB"), "controller": ("u",), "trajectory": ("pose_ref",)}


def description(controller: str, trajectory: dict | None = None, step_size: float = STEP_SIZE) -> dict:
    """fmucontainer's JSON description of the loop with `controller`."""
    files = {"controller": f"{controller}.fmu", "platform": "StewartPlatform.fmu", "trajectory": "Trajectory.fmu"}
    links = [[files[a], va, files[b], vb] for a, va, b, vb in loop_connections()]
    outputs = [[files[comp], v, v] for comp, signals in OUTPUTS.items() for s in signals for v in _arr(s)]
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


def build_loop_fmu(controller: str, out_dir: pathlib.Path = FMU_DIR, fmu_dir: pathlib.Path = FMU_DIR,
                   trajectory: dict | None = None) -> pathlib.Path:
    """Pack ``StewartLoop_<controller>.fmu`` into `out_dir`; returns its path.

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


def build_all(out_dir: pathlib.Path = FMU_DIR, fmu_dir: pathlib.Path = FMU_DIR,
              controllers=None) -> dict[str, pathlib.Path]:
    """The loop FMU of each of `controllers` (default: every controller, controllers.py)."""
    return {c: build_loop_fmu(c, out_dir, fmu_dir) for c in (controllers or controller_names())}
