"""The project's SSP 1.0 system description of the closed loop: writing and packing.

The system (component names are part of the file; the master relies on none of them
except through the connections):

    trajectory (Trajectory.fmu) --pose_ref, pose_ref_dot, pose_ref_ddot--> controller
    platform (StewartPlatform.fmu) --length, pA, pB--> controller
    controller (AFLC.fmu | PDFC.fmu | TFL.fmu) --u--> platform

The form is one that both fmpy (``fmpy.ssp``) and libcosimpy read: ``version="1.0"``,
``<ssc:Real/>`` connectors, ParameterBindings on the components (with inline
``ssv:ParameterSet``), no system-level connectors, ParameterBindings before Elements. The
plant's inputs ``force_cmd`` and ``wrench_ext`` are not connected: they are bound to 0
in the platform's ParameterBindings, so that every input of every component is either
connected or bound (what the reader, cosim/ssp.py, checks).

``ssp/stewart.ssd`` in the repository is the rendered default (controller AFLC, the
paper's heave test); ``build_ssp`` writes ``target/ssp/stewart_<CONTROLLER>.ssp``, a zip
with ``SystemStructure.ssd`` and the FMUs under ``resources/``.
"""

from __future__ import annotations

import os
import pathlib
import zipfile

from lxml import etree

from ..cosim.errors import SSPError
from ..cosim.ssp import FMU_TYPE, NS
from . import controllers
from .interface_check import DOF_COUNT, FEEDBACK_SIGNALS, REF_SIGNALS
# Where the packaged FMUs are read and the SSPs written: paths.py (STEWART_ROOT,
# STEWART_FMU_DIR, STEWART_SSP_DIR).
from .paths import FMU_DIR, SSP_DIR
from .paths import SSD_TEMPLATE as TEMPLATE

# OpenModelica's annotation namespace (its schema, oms.xsd, names it so).
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
# Every component's inline ParameterSet carries this one name: ecos applies the sets
# of one name per run (`ecos simulate --parameterSet default`).
PARAMETER_SET = "default"
STEP_SIZE = 1e-3


def vector_names(signal: str, n: int = DOF_COUNT) -> list[str]:
    """The FMI 2.0 names of a vector signal's elements: ``u[1]`` … ``u[6]``."""
    return [f"{signal}[{i}]" for i in range(1, n + 1)]


# INTERFACE.md, the contract (controllers.py): the connections of the closed loop.
def loop_connections(traj="trajectory", ctrl="controller", plant="platform"):
    conns = []
    for s in REF_SIGNALS:
        conns += [(traj, v, ctrl, v) for v in vector_names(s)]
    for s in FEEDBACK_SIGNALS:
        conns += [(plant, v, ctrl, v) for v in vector_names(s)]
    conns += [(ctrl, v, plant, v) for v in vector_names("u")]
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
    plant_params = {v: 0.0 for v in vector_names("force_cmd") + vector_names("wrench_ext")}
    plant_params.update(platform or {})
    components = {
        "trajectory": ("Trajectory", {"output": [v for s in REF_SIGNALS for v in vector_names(s)]}, traj_params),
        "controller": (
            controller,
            {
                "input": [v for s in REF_SIGNALS + FEEDBACK_SIGNALS for v in vector_names(s)],
                "output": vector_names("u") + vector_names("length_ref"),
            },
            dict(controller_params or {}),
        ),
        "platform": (
            "StewartPlatform",
            {
                "input": vector_names("u") + vector_names("force_cmd") + vector_names("wrench_ext"),
                "output": [
                    v
                    for s in ("length", "length_dot", "pA", "pB", "force", "spool", "pose", "pose_dot")
                    for v in vector_names(s)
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

