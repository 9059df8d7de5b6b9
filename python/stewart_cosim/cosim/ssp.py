"""A generic SSP 1.0 reader: a system description's components, their FMUs and parameter
bindings, and its connections, checked before any run.

``load_system`` reads an ``.ssp`` (zip), an unpacked directory (``SystemStructure.ssd`` plus
the ``resources/`` it names) or a bare ``.ssd`` file (sources resolved relative to its
folder, or to ``fmu_dir`` when given). ``replace={"controller": "resources/PDFC.fmu"}``
swaps a component's source: a path to an FMU file (relative: to the working directory),
or else a path inside the SSP. `validate` checks that every name resolves, causalities
fit, each input is fed once and wired or bound, and converts units of one base unit
on the connections (mm into m). Nothing here knows the project's system.
"""

from __future__ import annotations

import atexit
import pathlib
import shutil
import tempfile
import zipfile
from dataclasses import dataclass, field

from lxml import etree

from .errors import SSPError

NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
FMU_TYPE = "application/x-fmu-sharedlibrary"

# ----------------------------------------------------------------------- reading


@dataclass
class Component:
    name: str
    source: str
    fmu: pathlib.Path
    parameters: dict = field(default_factory=dict)  # name -> (type, value)
    connectors: dict = field(default_factory=dict)  # name -> kind
    model: object = None  # fmpy ModelDescription
    variables: dict = field(default_factory=dict)  # name -> fmpy ScalarVariable


@dataclass
class Connection:
    start_element: str
    start_connector: str
    end_element: str
    end_connector: str
    # end value = factor * start value + offset: the two FMUs' units of one base unit
    # (mm against m), from their UnitDefinitions (`validate`).
    factor: float = 1.0
    offset: float = 0.0

    def __str__(self) -> str:
        return f"{self.start_element}.{self.start_connector} -> {self.end_element}.{self.end_connector}"


@dataclass
class System:
    name: str
    path: pathlib.Path
    components: dict  # name -> Component, in file order
    connections: list
    start_time: float = 0.0
    stop_time: float | None = None


_EXTRACTED: dict = {}


def _unpack(path: pathlib.Path) -> pathlib.Path:
    key = (str(path.resolve()), path.stat().st_mtime_ns)
    if key not in _EXTRACTED:
        d = pathlib.Path(tempfile.mkdtemp(prefix=f"ssp_{path.stem}_"))
        with zipfile.ZipFile(path) as z:
            z.extractall(d)
        _EXTRACTED[key] = d
    return _EXTRACTED[key]


def cleanup():
    for d in _EXTRACTED.values():
        shutil.rmtree(d, ignore_errors=True)
    _EXTRACTED.clear()


# Each read unpacks into a temporary folder; without this every process that read an SSP
# (a test run, a study's workers) left its folders behind.
atexit.register(cleanup)


def _schema_check(root) -> None:
    import fmpy.ssp.ssd as fssd

    schema_file = pathlib.Path(fssd.__file__).parent / "schema" / "SystemStructureDescription.xsd"
    schema = etree.XMLSchema(file=str(schema_file))
    if not schema.validate(root):
        errors = "; ".join(f"line {e.line}: {e.message}" for e in schema.error_log)
        raise SSPError(f"SystemStructure.ssd does not follow the SSP 1.0 schema: {errors}")


def _value(p) -> tuple[str, object]:
    for typ, conv in (
        ("Real", float),
        ("Integer", int),
        ("Boolean", lambda s: s.strip().lower() in ("true", "1")),
        ("String", str),
    ):
        e = p.find(f"ssv:{typ}", NS)
        if e is not None:
            return typ, conv(e.get("value"))
    raise SSPError(f"parameter {p.get('name')!r} has no Real/Integer/Boolean/String value")


def load_system(
    path, replace: dict | None = None, fmu_dir=None, check: bool = True
) -> System:
    """Read and check an SSP (zip), an unpacked SSP directory or a bare .ssd file.

    `replace` maps component names to a new source (inside the SSP, or an FMU file).
    Raises SSPError with a message naming the component / variable at fault."""
    from fmpy import read_model_description

    path = pathlib.Path(path)
    if not path.exists():
        raise SSPError(f"{path} does not exist")
    if path.is_dir():
        base, ssd = path, path / "SystemStructure.ssd"
    elif zipfile.is_zipfile(path):
        base = _unpack(path)
        ssd = base / "SystemStructure.ssd"
    else:
        base, ssd = path.parent, path
    if not ssd.is_file():
        raise SSPError(f"{path}: no SystemStructure.ssd")
    root = etree.parse(str(ssd)).getroot()
    if check:
        _schema_check(root)
    if root.get("version") != "1.0":
        raise SSPError(f"{path}: SSP version {root.get('version')!r}, this master reads 1.0")
    sysel = root.find("ssd:System", NS)
    if sysel.find("ssd:Elements/ssd:System", NS) is not None:
        raise SSPError(f"{path}: nested systems are not supported")
    if sysel.find("ssd:Connectors", NS) is not None and len(sysel.find("ssd:Connectors", NS)):
        raise SSPError(f"{path}: system-level connectors are not supported (libcosim does not read them)")

    replace = dict(replace or {})
    components: dict[str, Component] = {}
    for c in sysel.iterfind("ssd:Elements/ssd:Component", NS):
        name = c.get("name")
        if name in components:
            raise SSPError(f"{path}: two components named {name!r}")
        replaced = name in replace
        source = str(replace.pop(name)) if replaced else c.get("source")
        if c.get("type", FMU_TYPE) != FMU_TYPE:
            raise SSPError(f"component {name!r}: type {c.get('type')!r} is not an FMU")
        candidates = [pathlib.Path(source)] if pathlib.Path(source).is_absolute() else []
        if replaced and not pathlib.Path(source).is_absolute():
            # A path the caller gives is the caller's: the working directory's, then the SSP's.
            candidates.append(pathlib.Path.cwd() / source)
        candidates.append(base / source)
        if fmu_dir is not None:
            candidates.append(pathlib.Path(fmu_dir) / pathlib.Path(source).name)
        fmu = next((p for p in candidates if p.is_file()), None)
        if fmu is None:
            raise SSPError(f"component {name!r}: its FMU {source!r} is not found (looked in {', '.join(map(str, candidates))})")
        params = {}
        for p in c.iterfind("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
            params[p.get("name")] = _value(p)
        for b in c.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            if b.get("source"):
                raise SSPError(f"component {name!r}: external parameter files ({b.get('source')}) are not supported")
        connectors = {k.get("name"): k.get("kind") for k in c.iterfind("ssd:Connectors/ssd:Connector", NS)}
        md = read_model_description(str(fmu))
        if md.coSimulation is None:
            raise SSPError(f"component {name!r}: {fmu.name} is not a co-simulation FMU")
        if str(md.fmiVersion).startswith("3."):  # arrays addressed as x[k] (fmi3.py)
            from .fmi3 import element_variables

            variables = element_variables(md)
        else:
            variables = {v.name: v for v in md.modelVariables}
        components[name] = Component(name, source, fmu, params, connectors, md, variables)
    if replace:
        raise SSPError(f"cannot replace {', '.join(map(repr, replace))}: no such component (components: {', '.join(components)})")

    connections = [
        Connection(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
        for k in sysel.iterfind("ssd:Connections/ssd:Connection", NS)
    ]
    start, stop = 0.0, None
    de = root.find("ssd:DefaultExperiment", NS)
    if de is not None:
        start = float(de.get("startTime", 0.0))
        stop = float(de.get("stopTime")) if de.get("stopTime") else None
    system = System(sysel.get("name") or root.get("name"), path, components, connections, start, stop)
    validate(system)
    return system


def validate(system: System) -> None:
    """Every name resolves, causalities fit, each input is fed once, every input is wired."""
    comps = system.components
    fed: dict[tuple[str, str], str] = {}
    for conn in system.connections:
        for role, elem, var, causality in (
            ("start", conn.start_element, conn.start_connector, "output"),
            ("end", conn.end_element, conn.end_connector, "input"),
        ):
            if elem is None:
                raise SSPError(f"connection {conn}: system-level connectors are not supported, name a component")
            if elem not in comps:
                raise SSPError(
                    f"connection {conn}: no component named {elem!r} (components: {', '.join(comps)})"
                )
            c = comps[elem]
            if var not in c.variables:
                raise SSPError(
                    f"connection {conn}: component {elem!r} ({c.fmu.name}) has no variable {var!r}"
                )
            v = c.variables[var]
            if v.causality != causality:
                raise SSPError(
                    f"connection {conn}: {elem}.{var} is {v.causality!r}, a connection's {role} must be {causality!r}"
                )
            if v.type != "Real":
                raise SSPError(f"connection {conn}: {elem}.{var} is {v.type}, only Real connections are supported")
            if c.connectors and var not in c.connectors:
                raise SSPError(f"connection {conn}: component {elem!r} declares no connector {var!r}")
        conn.factor, conn.offset = _conversion(conn, comps[conn.start_element], comps[conn.end_element])
        key = (conn.end_element, conn.end_connector)
        if key in fed:
            raise SSPError(f"input {key[0]}.{key[1]} is fed twice: by {fed[key]} and by {conn}")
        fed[key] = str(conn)
    for c in comps.values():
        for pname in c.parameters:
            if pname not in c.variables:
                raise SSPError(f"component {c.name!r} ({c.fmu.name}): parameter binding names no variable {pname!r}")
            v = c.variables[pname]
            if v.causality not in ("parameter", "input", "structuralParameter") or v.variability == "constant":
                raise SSPError(f"component {c.name!r}: {pname!r} is {v.causality}/{v.variability}, not settable")
        for v in c.variables.values():
            if v.causality == "input" and (c.name, v.name) not in fed and v.name not in c.parameters:
                raise SSPError(
                    f"input {c.name}.{v.name} ({c.fmu.name}) is neither connected nor bound to a value"
                )


_BASE_KEYS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def unit(comp: Component, var: str):
    """(unit name, base-unit exponents or None, factor, offset) of comp.var."""
    v = comp.variables[var]
    name = v.unit or (v.declaredType.unit if getattr(v, "declaredType", None) is not None else None)
    if not name:
        return None
    u = next((u for u in (comp.model.unitDefinitions or []) if u.name == name), None)
    base = getattr(u, "baseUnit", None) if u is not None else None
    if base is None:
        return name, None, 1.0, 0.0
    return (name, tuple(int(getattr(base, k, 0) or 0) for k in _BASE_KEYS),
            float(getattr(base, "factor", 1.0) or 1.0), float(getattr(base, "offset", 0.0) or 0.0))


def _conversion(conn: Connection, start: Component, end: Component) -> tuple[float, float]:
    """(factor, offset) from the start's unit to the end's: 1, 0 when either declares no
    unit or both the same; a unit of the same base unit is converted (mm -> m); units
    of different base units, or a differing unit without a definition, are refused."""
    a, b = unit(start, conn.start_connector), unit(end, conn.end_connector)
    if a is None or b is None or a[0] == b[0]:
        return 1.0, 0.0
    if a[1] is None or b[1] is None:
        undefined = a[0] if a[1] is None else b[0]
        raise SSPError(f"connection {conn}: `{a[0]}` into `{b[0]}`, and `{undefined}` declares no base unit: "
                       "declare it with its BaseUnit (and factor), or use the other side's unit")
    if a[1] != b[1]:
        raise SSPError(f"connection {conn}: `{a[0]}` into `{b[0]}`: not the same base unit, they cannot be connected")
    (_, _, fa, oa), (_, _, fb, ob) = a, b
    return fa / fb, (oa - ob) / fb
