"""Does an FMU have the controllers' interface (docs/INTERFACE.md)? Every reason why not.

`check(path)` reads a controller FMU (FMI 2.0 or 3.0, any exporting tool) or a bare
modelDescription.xml and returns an `Interface`: its problems, one clear message each
(``errors``: the loop cannot run it; ``warnings``: it runs, but the user should know),
and what the master needs to wire it: each element of each signal (``u[3]``) with its
value reference, its index in an FMI 3.0 array, and the factor/offset that turns the
FMU's value into the plant's SI value when the FMU declares a unit of the same base
unit with a factor (``mm`` = 0.001 ``m``).

Checked: the file can be read; FMI 2.0 or 3.0; a Co-Simulation interface; each vector
of the contract present with exactly six elements; causality (the six inputs are
inputs, ``u`` and ``length_ref`` outputs); variability (continuous or discrete); type
(Real / Float64); units against the plant's and the trajectory's side of each
connection; and whether ``u`` declares a dependence on the inputs (direct feedthrough:
without it the Gauss-Seidel master reads ``u`` before this step's measurements are set,
a one-step delay like a Jacobi master's).

Nothing here imports the rest of the package: the registry (controllers.py), the
user-controller option (user_controllers.py) and the SSP writer all call it.
"""

from __future__ import annotations

import pathlib
import re
import zipfile
from dataclasses import dataclass, field

DOF_COUNT = 6
REF_SIGNALS = ("pose_ref", "pose_ref_dot", "pose_ref_ddot")
FEEDBACK_SIGNALS = ("length", "pA", "pB")
COMMAND_SIGNALS = ("u", "length_ref")
INPUT_SIGNALS = REF_SIGNALS + FEEDBACK_SIGNALS

# SI base-unit exponents (FMI's BaseUnit attributes) of the other side of each connection.
_M = {"m": 1}
_RAD = {"rad": 1}
_PA = {"kg": 1, "m": -1, "s": -2}
_V = {"kg": 1, "m": 2, "s": -3, "A": -1}


def _per_s(base: dict, n: int) -> dict:
    return {**base, "s": base.get("s", 0) - n}


def expected_unit(signal: str, k: int) -> tuple[str, dict]:
    """(unit name, base-unit exponents) of element k (1-based) of `signal` on the
    plant's or the trajectory's side: poses are m for 1..3 and rad for 4..6."""
    if signal in REF_SIGNALS:
        n = REF_SIGNALS.index(signal)
        lin = k <= 3
        base = _per_s(_M if lin else _RAD, n)
        return ("m" if lin else "rad") + ("", "/s", "/s2")[n], base
    return {"length": ("m", _M), "length_ref": ("m", _M), "pA": ("Pa", _PA), "pB": ("Pa", _PA),
            "u": ("V", _V)}[signal]


_BASE_KEYS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


@dataclass
class Element:
    """One element of a signal as this FMU has it."""

    name: str  # FMI 2.0 structured name: u[3]
    value_reference: int
    index: int = 0  # element index in an FMI 3.0 array variable (0 for a scalar)
    size: int = 1  # elements of that array (1 for a scalar)
    factor: float = 1.0  # SI value = factor * FMU value + offset
    offset: float = 0.0


@dataclass
class Parameter:
    name: str
    type: str  # Real, Integer, Boolean, String, Enumeration (FMI 3.0 Float64 -> Real)
    causality: str
    variability: str
    start: object
    min: float | None
    max: float | None
    unit: str | None
    description: str = ""


@dataclass
class Interface:
    path: pathlib.Path
    model_identifier: str | None = None
    fmi_version: str | None = None
    errors: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    elements: dict = field(default_factory=dict)  # "u[3]" -> Element
    parameters: dict = field(default_factory=dict)  # name -> Parameter
    feedthrough: bool = True
    model: object = None  # fmpy's ModelDescription

    @property
    def ok(self) -> bool:
        return not self.errors

    @property
    def conversions(self) -> dict:
        """{element: (factor, offset)} of every element not in the plant's unit."""
        return {n: (e.factor, e.offset) for n, e in self.elements.items() if (e.factor, e.offset) != (1.0, 0.0)}

    def report(self) -> str:
        lines = [f"{self.path}: " + ("the controllers' interface" if self.ok else "not usable as a controller")]
        lines += [f"  error: {m}" for m in self.errors] + [f"  warning: {m}" for m in self.warnings]
        return "\n".join(lines)


def _read(path: pathlib.Path):
    from fmpy import read_model_description

    if path.suffix.lower() == ".xml":
        return read_model_description(str(path), validate=False)
    if not zipfile.is_zipfile(path):
        raise ValueError("not an FMU (not a zip file)")
    with zipfile.ZipFile(path) as z:
        if "modelDescription.xml" not in z.namelist():
            raise ValueError("not an FMU (no modelDescription.xml in the archive)")
    return read_model_description(str(path), validate=False)


def _unit_of(v):
    return v.unit or (v.declaredType.unit if getattr(v, "declaredType", None) is not None else None)


def _real(v) -> bool:
    return v.type in ("Real", "Float64")


def _float(x):
    try:
        return None if x is None else float(x)
    except (TypeError, ValueError):
        return None


def _ranges(text: list[int]) -> str:
    return "[" + ",".join(map(str, text)) + "]" if text else "[]"


def check(path, model=None) -> Interface:
    """The controllers' interface of the FMU (or modelDescription.xml) at `path`, with
    every problem found. Never raises on a bad file: the reason is in ``errors``."""
    path = pathlib.Path(path)
    itf = Interface(path)
    if model is None:
        try:
            model = _read(path)
        except Exception as e:  # a zip that is not an FMU, a malformed XML, a missing file
            itf.errors.append(f"cannot be read: {type(e).__name__}: {e}")
            return itf
    itf.model = model
    itf.fmi_version = model.fmiVersion
    if path.suffix.lower() != ".xml":
        itf.errors += _file_problems(path)
    if model.fmiVersion not in ("2.0",) and not str(model.fmiVersion).startswith("3."):
        itf.errors.append(f"FMI version {model.fmiVersion}: FMI 2.0 and 3.0 are supported")
        return itf
    if model.coSimulation is None:
        kinds = [k for k in ("modelExchange", "scheduledExecution") if getattr(model, k, None) is not None]
        itf.errors.append("has no Co-Simulation interface" + (f" (only {', '.join(kinds)})" if kinds else "")
                          + ": the master steps controllers as Co-Simulation FMUs")
        itf.model_identifier = next((getattr(model, k).modelIdentifier for k in ("modelExchange",)
                                     if getattr(model, k, None) is not None), None)
    else:
        itf.model_identifier = model.coSimulation.modelIdentifier
    fmi3 = str(model.fmiVersion).startswith("3.")
    units = {u.name: u for u in (model.unitDefinitions or [])}
    by_name = {v.name: v for v in model.modelVariables}
    by_vr = {}
    for v in model.modelVariables:
        by_vr.setdefault(v.valueReference, v)

    # Each signal: its elements, by FMI 2.0 scalar names or as an FMI 3.0 array.
    for signal in INPUT_SIGNALS + COMMAND_SIGNALS:
        causality = "input" if signal in INPUT_SIGNALS else "output"
        pattern = re.compile(rf"^{re.escape(signal)}\[(\d+)\]$")
        scalars = {int(m.group(1)): v for v in model.modelVariables if (m := pattern.match(v.name))}
        array = by_name.get(signal)
        elements: dict[int, tuple] = {}  # k -> (variable, index, size)
        if array is not None and getattr(array, "dimensions", None):
            dims = array.dimensions
            size = None
            if len(dims) == 1:
                d = dims[0]
                size = _float(d.start) if d.start is not None else None
                if size is None and d.valueReference is not None and d.valueReference in by_vr:
                    size = _float(by_vr[d.valueReference].start)
            if size is None or len(dims) != 1:
                itf.errors.append(f"`{signal}` is an array of {len(dims)} dimension(s) whose size is not fixed: "
                                  f"it must be one vector of {DOF_COUNT}")
                continue
            size = int(size)
            for k in range(1, size + 1):
                elements[k] = (array, k - 1, size)
        elif array is not None:
            if not scalars:
                itf.errors.append(f"`{signal}` is a scalar: the interface needs the vector "
                                  f"{signal}[1..{DOF_COUNT}]")
                continue
        for k, v in scalars.items():
            elements.setdefault(k, (v, 0, 1))
        if not elements:
            itf.errors.append(f"missing {signal}[1..{DOF_COUNT}] ({causality}s)")
            continue
        ks = sorted(elements)
        if ks != list(range(1, DOF_COUNT + 1)):
            missing = [k for k in range(1, DOF_COUNT + 1) if k not in elements]
            extra = [k for k in ks if k > DOF_COUNT or k < 1]
            what = [f"has {len(ks)} element(s) {signal}{_ranges(ks)}"]
            if missing:
                what.append(f"missing {', '.join(f'{signal}[{k}]' for k in missing)}")
            if extra:
                what.append(f"extra {', '.join(f'{signal}[{k}]' for k in extra)}")
            itf.errors.append(f"`{signal}` {'; '.join(what)}: the interface needs exactly {DOF_COUNT} "
                              f"({signal}[1..{DOF_COUNT}])")
            continue
        # Causality, variability, type, units: one message per problem and signal.
        variables = {id(v): v for v, _, _ in elements.values()}.values()
        bad_causality = sorted({v.causality for v in variables if v.causality != causality})
        if bad_causality:
            itf.errors.append(f"`{signal}` is declared {'/'.join(bad_causality)}: it must be an {causality}")
        bad_var = sorted({v.variability for v in variables if v.variability not in ("continuous", "discrete")})
        if bad_var:
            itf.errors.append(f"`{signal}` has variability {'/'.join(bad_var)}: a connected {causality} must be "
                              "continuous or discrete")
        bad_type = sorted({v.type for v in variables if not _real(v)})
        if bad_type:
            itf.errors.append(f"`{signal}` is {'/'.join(bad_type)}: the connections carry "
                              f"{'Float64' if fmi3 else 'Real'} values")
        unit_problems = []
        for k in ks:
            v, index, size = elements[k]
            e = Element(f"{signal}[{k}]", v.valueReference, index, size)
            want_name, want_base = expected_unit(signal, k)
            uname = _unit_of(v)
            if uname and uname != want_name:
                u = units.get(uname)
                base = getattr(u, "baseUnit", None) if u is not None else None
                if base is None:
                    unit_problems.append(f"{e.name} is in `{uname}`, which declares no base unit: the plant's side "
                                         f"is `{want_name}`; declare `{uname}` with its BaseUnit and factor "
                                         f"(the value is converted), or use `{want_name}`")
                else:
                    exps = {key: int(getattr(base, key, 0) or 0) for key in _BASE_KEYS}
                    want = {key: want_base.get(key, 0) for key in _BASE_KEYS}
                    if exps != want:
                        unit_problems.append(f"{e.name} is in `{uname}`, whose base unit is not that of "
                                             f"`{want_name}` on the plant's side: they cannot be connected")
                    else:
                        e.factor = float(getattr(base, "factor", 1.0) or 1.0)
                        e.offset = float(getattr(base, "offset", 0.0) or 0.0)
            itf.elements[e.name] = e
        if unit_problems:
            itf.errors.extend(unit_problems[:1] if len({p.split(' is in ')[1] for p in unit_problems}) == 1
                              else unit_problems)
        converted = {(e.factor, e.offset) for n, e in itf.elements.items()
                     if n.startswith(signal + "[") and (e.factor, e.offset) != (1.0, 0.0)}
        if converted and not unit_problems:
            uname = _unit_of(elements[1][0])
            itf.warnings.append(f"`{signal}` is in `{uname}` (factor {sorted(converted)[0][0]:g} to "
                                f"`{expected_unit(signal, 1)[0]}`): the master converts it on the connection")
    # Direct feedthrough of u: a declared dependence of u on an input.
    inputs = {v.name for v in model.modelVariables if v.causality == "input"}
    has_u = any(n.startswith("u[") for n in itf.elements)
    u_outs = [o for o in (model.outputs or []) if o.variable.name == "u" or o.variable.name.startswith("u[")]
    if has_u and u_outs:
        # No `dependencies` attribute: FMI's "depends on every input".
        itf.feedthrough = any(o.dependencies is None or any(d.name in inputs for d in o.dependencies)
                              for o in u_outs)
        if not itf.feedthrough:
            itf.warnings.append(
                "`u` declares no dependence on the inputs (ModelStructure/Outputs): without direct feedthrough "
                "the master reads u before this step's reference and measurements are set, so the command lags "
                "one communication step (1 ms), as under a Jacobi master; declare the dependencies if u is "
                "computed from the inputs of the same step")
    # Parameters: what --set and the tuning can change.
    for v in model.modelVariables:
        if v.causality in ("parameter", "structuralParameter") and not getattr(v, "dimensions", None):
            typ = "Real" if _real(v) else ("Integer" if v.type.startswith(("Int", "UInt")) else v.type)
            itf.parameters[v.name] = Parameter(v.name, typ, v.causality, v.variability, v.start, _float(v.min),
                                               _float(v.max), _unit_of(v), v.description or "")
    return itf


def _file_problems(path: pathlib.Path) -> list[str]:
    """What fmpy, which loads the FMU for the master, would refuse: a description it
    finds invalid, or no binary for this platform."""
    import fmpy
    from fmpy import read_model_description

    problems = []
    try:
        read_model_description(str(path), validate=True)
    except Exception as e:  # fmpy's ValidationError lists every problem
        text = " ".join(str(e).split())
        problems.append(f"fmpy, which loads it, finds its modelDescription.xml invalid: {text[:1500]}")
    try:
        platforms = fmpy.supported_platforms(str(path))
    except Exception:
        platforms = []
    if fmpy.platform not in platforms:
        problems.append(f"has no binary for this platform ({fmpy.platform}; it has: {', '.join(platforms) or 'none'})"
                        ": the master loads the FMU's shared library")
    return problems


def looks_like_controller(model) -> bool:
    """Whether a description tries to be a controller (so a failed check deserves a
    warning): it outputs a `u` or a `length_ref`, or has one as a parameter/local. A model
    without inputs (the one-FMU loops, a source) reads nothing from a plant: it is not one."""
    if not any(v.causality == "input" for v in model.modelVariables):
        return False
    for v in model.modelVariables:
        base = v.name.split("[")[0]
        if base == "length_ref" or (base == "u" and v.causality != "input"):
            return True
    return False
