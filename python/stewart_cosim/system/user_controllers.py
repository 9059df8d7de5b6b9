"""A user's own controller FMU, run beside the project's: ``--controller-fmu PATH``.

Any tool's FMI 2.0 or 3.0 Co-Simulation FMU with the controllers' interface
(docs/INTERFACE.md, docs/CONTROLLERS.md) is run from where it is: its interface is read
from the FMU itself (interface_check.py, every problem reported before any run), its
SSP is packed straight from that path into a temporary folder of this process, and
nothing is written into ``modelDescription/`` or ``target/``. The project's registry
(controllers.py) stays its own three; a user controller is added to one run of one
command (`register`), never to the defaults.

Where the user's controllers come from, per command: every ``--controller-fmu PATH``
(repeatable; ``--name NAME`` after it names it, default its modelIdentifier), and every
``*.fmu`` of a team's folder, ``--controllers-dir DIR`` or the environment variable
``STEWART_CONTROLLERS`` (a file there that is not a usable controller is skipped with
its reasons; a bad file given by ``--controller-fmu`` stops the command with them).

A controller is known by its content: `ControllerFMU.sha256` keys the study's stored
results, and the Dask tasks carry the SSP's bytes, so workers and the scheduler need
no registry and no checkout.
"""

from __future__ import annotations

import argparse
import atexit
import difflib
import hashlib
import math
import os
import pathlib
import re
import shutil
import sys
import tempfile
from dataclasses import dataclass

from . import interface_check

ENV_FOLDER = "STEWART_CONTROLLERS"
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_-]*$")


class ControllerError(ValueError):
    """A controller FMU, a name or a parameter that cannot be used: the message says why."""


@dataclass
class ControllerFMU:
    name: str
    path: pathlib.Path
    sha256: str
    interface: interface_check.Interface

    @property
    def parameters(self) -> dict:
        return self.interface.parameters


_REGISTERED: dict[str, ControllerFMU] = {}
_SHA: dict = {}


def sha256(path) -> str:
    """SHA-256 of a file, cached by (path, size, mtime)."""
    path = pathlib.Path(path).resolve()
    st = path.stat()
    key = (str(path), st.st_size, st.st_mtime_ns)
    if key not in _SHA:
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _SHA[key] = h.hexdigest()
    return _SHA[key]


def warn(message: str):
    print(f"stewart-cosim: warning: {message}", file=sys.stderr)


def load(path, name: str | None = None) -> ControllerFMU:
    """Read and check the controller FMU at `path` (relative to the working directory).
    Raises ControllerError with every problem, one per line; warnings are printed."""
    path = pathlib.Path(path).expanduser()
    path = path if path.is_absolute() else pathlib.Path.cwd() / path
    if not path.is_file():
        raise ControllerError(f"{path}: no such file")
    itf = interface_check.check(path)
    if not itf.ok:
        raise ControllerError(itf.report())
    for w in itf.warnings:
        warn(f"{path.name}: {w}")
    name = name or itf.model_identifier
    if not name or not _NAME.match(name) or "__" in name:
        raise ControllerError(f"{path}: {name!r} cannot name a controller (letters, digits, '_' and '-', starting "
                              "with a letter, no '__'): give --name")
    return ControllerFMU(name, path.resolve(), sha256(path), itf)


def register(ctrl: ControllerFMU) -> ControllerFMU:
    """Add `ctrl` to this process's run (not to the project's registry)."""
    from . import controllers

    if ctrl.name in controllers.names(strict=False) or ctrl.name in {v.name for v in controllers.VARIANTS}:
        raise ControllerError(f"{ctrl.path}: the name {ctrl.name!r} is one of the project's controllers: "
                              "give another with --name")
    old = _REGISTERED.get(ctrl.name)
    if old is not None and old.sha256 != ctrl.sha256:
        raise ControllerError(f"two controllers named {ctrl.name!r} ({old.path}, {ctrl.path}): name one with --name")
    _REGISTERED[ctrl.name] = ctrl
    return ctrl


def unregister_all():
    _REGISTERED.clear()


def registered() -> dict[str, ControllerFMU]:
    return dict(_REGISTERED)


def get(name: str) -> ControllerFMU | None:
    return _REGISTERED.get(name)


def run_names() -> tuple[str, ...]:
    """The project's controllers (controllers.py) and, after them, the user's registered for this run."""
    from . import controllers

    own = controllers.names(strict=False)
    return own + tuple(n for n in _REGISTERED if n not in own)


def folder_controllers(folder) -> list[ControllerFMU]:
    """Every usable controller FMU in `folder` (*.fmu); the others skipped with a warning."""
    found = []
    for p in sorted(pathlib.Path(folder).glob("*.fmu")):
        try:
            found.append(load(p))
        except ControllerError as e:
            warn(f"skipped, not a usable controller:\n{e}")
    return found


# --------------------------------------------------------------------- options


class _FMUAction(argparse.Action):
    def __call__(self, parser, namespace, value, option_string=None):
        items = list(getattr(namespace, self.dest, None) or [])
        items.append([value, None])
        setattr(namespace, self.dest, items)


class _NameAction(argparse.Action):
    def __call__(self, parser, namespace, value, option_string=None):
        items = getattr(namespace, "controller_fmu", None)
        if not items or items[-1][1] is not None:
            parser.error("--name names the --controller-fmu before it")
        items[-1][1] = value


def add_options(p: argparse.ArgumentParser):
    g = p.add_argument_group("your own controllers (docs/CONTROLLERS.md)")
    g.add_argument("--controller-fmu", action=_FMUAction, metavar="PATH", dest="controller_fmu",
                   help="a controller FMU of any tool (FMI 2.0 or 3.0 Co-Simulation, the interface of "
                        "docs/INTERFACE.md), run from where it is besides or instead of the project's (repeatable)")
    g.add_argument("--name", action=_NameAction, metavar="NAME",
                   help="the name of the --controller-fmu just before (default: its modelIdentifier)")
    g.add_argument("--controllers-dir", type=pathlib.Path, metavar="DIR",
                   help=f"every controller FMU of this folder too (default: ${ENV_FOLDER}, if set)")


def apply_options(args) -> list[str]:
    """Register the controllers the options name; returns their names (in order).
    A problem: SystemExit with every reason."""
    loaded, errors = [], []
    for path, name in getattr(args, "controller_fmu", None) or []:
        try:
            loaded.append(load(path, name))
        except ControllerError as e:
            errors.append(str(e))
    folder = getattr(args, "controllers_dir", None) or os.environ.get(ENV_FOLDER)
    if folder:
        if not pathlib.Path(folder).is_dir():
            errors.append(f"controllers folder {folder}: not a folder")
        else:
            loaded += folder_controllers(folder)
    names = []
    for c in loaded:
        try:
            register(c)
            names.append(c.name)
        except ControllerError as e:
            errors.append(str(e))
    if errors:
        raise SystemExit("stewart-cosim: " + "\n".join(errors))
    return list(dict.fromkeys(names))


# ------------------------------------------------------------------ parameters


def parse_sets(items) -> dict:
    """{name: value} of `--set NAME=VALUE` items (int, float, or true/false)."""
    out = {}
    for item in items or []:
        name, eq, value = item.partition("=")
        name, value = name.strip(), value.strip()
        if not eq or not name or not value:
            raise ControllerError(f"--set {item!r}: write NAME=VALUE")
        low = value.lower()
        if low in ("true", "false"):
            out[name] = low == "true"
            continue
        try:
            out[name] = int(value) if re.fullmatch(r"[+-]?\d+", value) else float(value)
        except ValueError:
            raise ControllerError(f"--set {item}: {value!r} is not a number") from None
    return out


def parameter_problems(values: dict, interface: interface_check.Interface, what: str) -> list[str]:
    """Every reason the FMU of `interface` would refuse `values` (one message each)."""
    problems = []
    params = interface.parameters
    for name, value in values.items():
        p = params.get(name)
        if p is None:
            close = difflib.get_close_matches(name, list(params), n=3)
            problems.append(f"{what} has no parameter {name!r}" + (f" (did you mean {', '.join(close)}?)" if close
                                                                    else ""))
            continue
        if p.variability == "constant" or p.causality not in ("parameter", "structuralParameter"):
            problems.append(f"{what}: {name} is {p.causality}/{p.variability}, it cannot be set")
            continue
        if p.type == "Real":
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                problems.append(f"{what}: {name} = {value!r}: a finite number is needed")
                continue
        elif p.type in ("Integer", "Enumeration"):
            if isinstance(value, bool) or not isinstance(value, int):
                problems.append(f"{what}: {name} = {value!r}: {name} is an {p.type}, an integer is needed")
                continue
        elif p.type == "Boolean" and not isinstance(value, bool):
            problems.append(f"{what}: {name} = {value!r}: {name} is a Boolean (true/false)")
            continue
        unit = f" {p.unit}" if p.unit else ""
        if p.min is not None and value < p.min:
            problems.append(f"{what}: {name} = {value:g}{unit} is below its declared min {p.min:g}{unit}")
        elif p.max is not None and value > p.max:
            problems.append(f"{what}: {name} = {value:g}{unit} is above its declared max {p.max:g}{unit}")
    return problems


# ------------------------------------------------------------------------- SSPs

_SSP_ROOT: list = []


def _ssp_root() -> pathlib.Path:
    if not _SSP_ROOT:
        _SSP_ROOT.append(pathlib.Path(tempfile.mkdtemp(prefix="stewart_user_ssp_")))
        atexit.register(lambda: [shutil.rmtree(d, ignore_errors=True) for d in _SSP_ROOT])
    return _SSP_ROOT[0]


def ssp_path(name: str) -> pathlib.Path:
    """The SSP of the registered controller `name`, packed (again if its FMU changed)
    from its path into this process's temporary folder."""
    from .ssp_writer import build_ssp

    ctrl = _REGISTERED[name]
    ctrl.sha256 = sha256(ctrl.path)
    return build_ssp(name, out_dir=_ssp_root(), controller_fmu=ctrl.path)


def loop_fmu(name: str, out_dir) -> pathlib.Path:
    """The one-FMU loop (loop_fmu.py) of the registered controller `name`, written into
    `out_dir` (the report's folder), from links to the FMUs where they are."""
    from .loop_fmu import build_container_fmu
    from .paths import FMU_DIR

    ctrl = _REGISTERED[name]
    if not str(ctrl.interface.fmi_version).startswith("2."):
        raise RuntimeError("the one-FMU loop (fmucontainer) embeds FMI 2.0 FMUs only; the SSP and the runs are "
                           "FMI 3.0 as given")
    with tempfile.TemporaryDirectory(prefix="stewart_user_loop_") as tmp:
        tmp = pathlib.Path(tmp)
        for src, dst in ((ctrl.path, f"{name}.fmu"), (pathlib.Path(FMU_DIR) / "StewartPlatform.fmu", None),
                         (pathlib.Path(FMU_DIR) / "Trajectory.fmu", None)):
            if not src.is_file():
                raise FileNotFoundError(f"{src} is missing")
            (tmp / (dst or src.name)).symlink_to(src.resolve())
        return build_container_fmu(name, out_dir, fmu_dir=tmp)
