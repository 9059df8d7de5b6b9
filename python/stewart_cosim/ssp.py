"""SSP 1.0 system descriptions of the closed loop: writing, packing, reading, checking.

The system (component names are part of the file, the master relies on none of them
except through the connections):

    trajectory (Trajectory.fmu) --pose_ref, pose_ref_dot, pose_ref_ddot--> controller
    platform (StewartPlatform.fmu) --length, pA, pB--> controller
    controller (AFLC.fmu | PDFC.fmu | TFL.fmu) --u--> platform

The form is the one that both fmpy (``fmpy.ssp``) and libcosimpy read (MASTERS.md):
``version="1.0"``, ``<ssc:Real/>`` connectors, ParameterBindings on the components (with
inline ``ssv:ParameterSet``), no system-level connectors, ParameterBindings before
Elements. The plant's inputs ``force_cmd`` and ``wrench_ext`` are not connected: they
are bound to 0 in the platform's ParameterBindings, so that every input of every
component is either connected or bound (the check below).

``ssp/stewart.ssd`` in the repository is the rendered default (controller AFLC, the
paper's heave test); ``build_ssp`` writes ``target/ssp/stewart_<CONTROLLER>.ssp``, a zip
with ``SystemStructure.ssd`` and the FMUs under ``resources/``.

``load_system`` reads an ``.ssp`` (zip), an unpacked directory (``SystemStructure.ssd`` plus
the ``resources/`` it names) or a bare ``.ssd`` file (sources resolved relative to its
folder, or to ``fmu_dir`` when given). ``replace={"controller": "resources/PDFC.fmu"}``
swaps a component's source: a path to an FMU file (relative: to the working directory),
or else a path inside the SSP.
"""

from __future__ import annotations

import atexit
import os
import pathlib
import shutil
import tempfile
import zipfile
from dataclasses import dataclass, field

from lxml import etree

from . import controllers
from .controllers import FEEDBACK_SIGNALS, REF_SIGNALS
# Where the packaged FMUs are read and the SSPs written: paths.py (STEWART_ROOT,
# STEWART_FMU_DIR, STEWART_SSP_DIR).
from .paths import FMU_DIR, ROOT, SSP_DIR  # noqa: F401 (ROOT: for callers)
from .paths import SSD_TEMPLATE as TEMPLATE

NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
FMU_TYPE = "application/x-fmu-sharedlibrary"
# OpenModelica's annotation namespace (its schema, oms.xsd, names it so).
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
# Every component's inline ParameterSet carries this one name: ecos applies the sets
# of one name per run (`ecos simulate --parameterSet default`).
PARAMETER_SET = "default"
STEP_SIZE = 1e-3


class SSPError(Exception):
    """An SSP that cannot be run: the message names the component / variable at fault."""


def _arr(name: str, n: int = 6) -> list[str]:
    return [f"{name}[{i}]" for i in range(1, n + 1)]


# INTERFACE.md, the contract (controllers.py): the connections of the closed loop.
def loop_connections(traj="trajectory", ctrl="controller", plant="platform"):
    conns = []
    for s in REF_SIGNALS:
        conns += [(traj, v, ctrl, v) for v in _arr(s)]
    for s in FEEDBACK_SIGNALS:
        conns += [(plant, v, ctrl, v) for v in _arr(s)]
    conns += [(ctrl, v, plant, v) for v in _arr("u")]
    return conns


# The paper's heave test (MODEL.md section 6), the default experiment of the SSD.
DEFAULT_TRAJECTORY = {"amplitude[3]": 0.010, "frequency[3]": 3.0, "ramp_time": 0.5}


def render_ssd(
    controller: str = "AFLC",
    trajectory: dict | None = None,
    platform: dict | None = None,
    controller_params: dict | None = None,
    stop_time: float = 4.0,
    name: str | None = None,
    step_size: float = STEP_SIZE,
) -> str:
    """The SystemStructure.ssd text of the closed loop with `controller`."""
    traj_params = dict(DEFAULT_TRAJECTORY if trajectory is None else trajectory)
    plant_params = {v: 0.0 for v in _arr("force_cmd") + _arr("wrench_ext")}
    plant_params.update(platform or {})
    components = {
        "trajectory": ("Trajectory", {"output": [v for s in REF_SIGNALS for v in _arr(s)]}, traj_params),
        "controller": (
            controller,
            {
                "input": [v for s in REF_SIGNALS + FEEDBACK_SIGNALS for v in _arr(s)],
                "output": _arr("u") + _arr("length_ref"),
            },
            dict(controller_params or {}),
        ),
        "platform": (
            "StewartPlatform",
            {
                "input": _arr("u") + _arr("force_cmd") + _arr("wrench_ext"),
                "output": [
                    v
                    for s in ("length", "length_dot", "pA", "pB", "force", "spool", "pose", "pose_dot")
                    for v in _arr(s)
                ],
            },
            plant_params,
        ),
    }
    E = etree.Element
    root = E(
        f"{{{NS['ssd']}}}SystemStructureDescription",
        nsmap={"ssc": NS["ssc"], "ssd": NS["ssd"], "ssv": NS["ssv"]},
        version="1.0",
        name=name or f"stewart_{controller}",
        generationTool="stewart_cosim",
    )
    system = etree.SubElement(root, f"{{{NS['ssd']}}}System", name="stewart")
    elements = etree.SubElement(system, f"{{{NS['ssd']}}}Elements")
    for comp, (model, connectors, params) in components.items():
        c = etree.SubElement(
            elements, f"{{{NS['ssd']}}}Component", name=comp, type=FMU_TYPE, source=f"resources/{model}.fmu"
        )
        cons = etree.SubElement(c, f"{{{NS['ssd']}}}Connectors")
        for kind in ("input", "output"):
            for var in connectors.get(kind, []):
                k = etree.SubElement(cons, f"{{{NS['ssd']}}}Connector", name=var, kind=kind)
                etree.SubElement(k, f"{{{NS['ssc']}}}Real")
        if params:
            pbs = etree.SubElement(c, f"{{{NS['ssd']}}}ParameterBindings")
            pb = etree.SubElement(pbs, f"{{{NS['ssd']}}}ParameterBinding")
            pv = etree.SubElement(pb, f"{{{NS['ssd']}}}ParameterValues")
            ps = etree.SubElement(pv, f"{{{NS['ssv']}}}ParameterSet", version="1.0", name=PARAMETER_SET)
            plist = etree.SubElement(ps, f"{{{NS['ssv']}}}Parameters")
            for pname, value in params.items():
                p = etree.SubElement(plist, f"{{{NS['ssv']}}}Parameter", name=pname)
                if isinstance(value, bool):
                    etree.SubElement(p, f"{{{NS['ssv']}}}Boolean", value="true" if value else "false")
                elif isinstance(value, int):
                    etree.SubElement(p, f"{{{NS['ssv']}}}Integer", value=str(value))
                else:
                    etree.SubElement(p, f"{{{NS['ssv']}}}Real", value=repr(float(value)))
    conns = etree.SubElement(system, f"{{{NS['ssd']}}}Connections")
    for a, va, b, vb in loop_connections():
        etree.SubElement(
            conns, f"{{{NS['ssd']}}}Connection", startElement=a, startConnector=va, endElement=b, endConnector=vb
        )
    # OMSimulator's command line runs a system only with its master named in a tool
    # annotation (SSP allows them; other tools skip them): fixed steps, "oms-ma", the
    # stepping it also uses from its Python API.
    oms = lambda parent, tag, **attrs: etree.SubElement(parent, f"{{{OMS_NS}}}{tag}", **attrs)

    def oms_annotation(parent):
        anns = etree.SubElement(parent, f"{{{NS['ssd']}}}Annotations")
        ann = etree.SubElement(anns, f"{{{NS['ssc']}}}Annotation", type="org.openmodelica")
        return oms(ann, "Annotations", nsmap={"oms": OMS_NS})

    info = oms(oms_annotation(system), "SimulationInformation")
    oms(info, "FixedStepMaster", description="oms-ma", stepSize=repr(float(step_size)), relativeTolerance="1e-06")
    de = etree.SubElement(root, f"{{{NS['ssd']}}}DefaultExperiment", startTime="0", stopTime=repr(float(stop_time)))
    # Its result settings, where OMSimulator looks for them (a plain DefaultExperiment
    # draws "Wrong/deprecated content detected").
    oms(oms_annotation(de), "SimulationInformation", resultFile=f"{name or f'stewart_{controller}'}_res.csv",
        loggingInterval="0", bufferSize="10")
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True).decode()


def set_source(ssd_text: str, component: str, source: str, name: str | None = None) -> str:
    """The SSD with the `source` of one component replaced (the controller swap), and
    the description renamed to `name` when given (with its result file)."""
    root = etree.fromstring(ssd_text.encode())
    for c in root.iterfind(".//ssd:Component", NS):
        if c.get("name") == component:
            c.set("source", source)
            if name is not None:
                root.set("name", name)
                for info in root.iterfind(f"ssd:DefaultExperiment//{{{OMS_NS}}}SimulationInformation", NS):
                    info.set("resultFile", f"{name}_res.csv")
            return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True).decode()
    raise SSPError(f"no component {component!r} in the SSD")


def build_ssp(
    controller: str = "AFLC",
    out_dir: pathlib.Path = SSP_DIR,
    fmu_dir: pathlib.Path = FMU_DIR,
    ssd_text: str | None = None,
    filename: str | None = None,
    controller_fmu: pathlib.Path | None = None,
    **render_kwargs,
) -> pathlib.Path:
    """Pack target/ssp/stewart_<controller>.ssp: SystemStructure.ssd + resources/*.fmu.

    The SSD is the checked-in template ``ssp/stewart.ssd`` with the controller's source
    swapped, unless `ssd_text` or render arguments are given. `controller_fmu`: the
    controller's FMU file, wherever it is (a user's: packed from that path as
    ``resources/<controller>.fmu``); else ``fmu_dir/<controller>.fmu``. Raises
    FileNotFoundError naming the FMU when one is not packaged yet. An SSP already there
    with the same SSD and the same FMU contents is left as it is; one whose FMUs
    changed is packed again."""
    out_dir = pathlib.Path(out_dir)
    if ssd_text is None:
        if render_kwargs or not TEMPLATE.is_file():
            ssd_text = render_ssd(controller, **render_kwargs)
        else:
            ssd_text = set_source(TEMPLATE.read_text(), "controller", f"resources/{controller}.fmu",
                                  name=f"stewart_{controller}")
    root = etree.fromstring(ssd_text.encode())
    sources = {}
    for c in root.iterfind(".//ssd:Component", NS):
        src = c.get("source")
        if c.get("name") == "controller" and controller_fmu is not None:
            sources[src] = pathlib.Path(controller_fmu)
        else:
            sources.setdefault(src, pathlib.Path(fmu_dir) / pathlib.Path(src).name)
    missing = [str(f) if f.parent != pathlib.Path(fmu_dir) else f.name for f in sources.values() if not f.is_file()]
    if missing:
        raise FileNotFoundError(
            f"{', '.join(missing)} not in {fmu_dir}" if controller_fmu is None else f"{', '.join(missing)}: no such file")
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / (filename or f"stewart_{controller}.ssp")
    if _same_content(path, ssd_text, sources):
        return path
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_text)
        for src in sorted(sources):
            z.write(sources[src], src, compress_type=zipfile.ZIP_STORED)
    os.replace(tmp, path)
    return path


def _crc32(path: pathlib.Path) -> int:
    import zlib

    crc = 0
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            crc = zlib.crc32(block, crc)
    return crc


def _same_content(ssp: pathlib.Path, ssd_text: str, sources: dict) -> bool:
    """Whether the SSP at `ssp` holds this SSD and these FMUs, byte for byte (CRC-32 and
    size of each member: a rebuilt FMU, even with an old mtime, is noticed)."""
    if not ssp.is_file():
        return False
    try:
        with zipfile.ZipFile(ssp) as z:
            members = {i.filename: i for i in z.infolist()}
            if set(members) != {"SystemStructure.ssd", *sources}:
                return False
            if z.read("SystemStructure.ssd").decode() != ssd_text:
                return False
            for src, f in sources.items():
                info = members[src]
                if info.file_size != f.stat().st_size or info.CRC != _crc32(f):
                    return False
    except (zipfile.BadZipFile, OSError, KeyError):
        return False
    return True


def build_all(out_dir: pathlib.Path = SSP_DIR, fmu_dir: pathlib.Path = FMU_DIR) -> dict[str, pathlib.Path]:
    """Every controller's SSP whose FMUs exist; {controller: path}."""
    built = {}
    for ctrl in controllers.names():
        try:
            built[ctrl] = build_ssp(ctrl, out_dir, fmu_dir)
        except FileNotFoundError:
            pass
    return built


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
        if str(md.fmiVersion).startswith("3."):  # arrays addressed as x[k] (fmi3_adapter.py)
            from .fmi3_adapter import element_variables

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


def _unit(comp: Component, var: str):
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
    a, b = _unit(start, conn.start_connector), _unit(end, conn.end_connector)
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
