"""The SSP system descriptions: schema, wiring, validation messages, the master on Trajectory.

Tests that need packaged FMUs fail without them, naming the missing files and the setup
command (as the generic suite does, see conftest.py)."""

import math
import zipfile

import numpy as np
import pytest
from lxml import etree


from stewart_cosim.cosim import ssp  # noqa: E402
from stewart_cosim.system import controllers, ssp_writer  # noqa: E402
from stewart_cosim.cosim.master import Master  # noqa: E402

import fmu_harness as h  # noqa: E402

FMU_DIR = ssp_writer.FMU_DIR
LOOP_FMUS = ["Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"]


def need(*names):
    h.require_fmus(*names)


def _edit(ssd_text: str, fn) -> str:
    root = etree.fromstring(ssd_text.encode())
    fn(root)
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8").decode()


def trajectory_only(ssd_text: str) -> str:
    def keep_trajectory(root):
        els = root.find(".//ssd:Elements", ssp.NS)
        for c in list(els):
            if c.get("name") != "trajectory":
                els.remove(c)
        conns = root.find(".//ssd:Connections", ssp.NS)
        conns.getparent().remove(conns)

    return _edit(ssd_text, keep_trajectory)


def add_connection(ssd_text, a, va, b, vb):
    def add(root):
        conns = root.find(".//ssd:Connections", ssp.NS)
        if conns is None:  # where the schema wants it: after Elements, before Annotations
            system = root.find("ssd:System", ssp.NS)
            conns = etree.Element(f"{{{ssp.NS['ssd']}}}Connections")
            system.insert(list(system).index(system.find("ssd:Elements", ssp.NS)) + 1, conns)
        etree.SubElement(conns, f"{{{ssp.NS['ssd']}}}Connection", startElement=a, startConnector=va,
                         endElement=b, endConnector=vb)

    return _edit(ssd_text, add)


def pack(tmp_path, ssd_text, name="system.ssp"):
    return ssp_writer.build_ssp("X", out_dir=tmp_path, ssd_text=ssd_text, filename=name)


# ---------------------------------------------------------------------- no FMU needed


def test_rendered_ssd_follows_the_ssp_1_0_schema_and_the_common_form():
    text = ssp_writer.render_ssd("PDFC")
    root = etree.fromstring(text.encode())
    ssp._schema_check(root)
    assert root.get("version") == "1.0"
    system = root.find("ssd:System", ssp.NS)
    assert system.find("ssd:Connectors", ssp.NS) is None  # no system boundary connectors
    assert system.find("ssd:ParameterBindings", ssp.NS) is None
    for k in root.iterfind(".//ssd:Connector", ssp.NS):
        assert [c.tag for c in k] == [f"{{{ssp.NS['ssc']}}}Real"]
    for c in root.iterfind(".//ssd:Component", ssp.NS):
        tags = [etree.QName(e).localname for e in c]
        assert tags[0] == "Connectors" and tags[1:] in ([], ["ParameterBindings"])
    comps = {c.get("name"): c.get("source") for c in root.iterfind(".//ssd:Component", ssp.NS)}
    assert comps == {"trajectory": "resources/Trajectory.fmu", "controller": "resources/PDFC.fmu",
                     "platform": "resources/StewartPlatform.fmu"}
    conns = [(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
             for k in root.iterfind(".//ssd:Connection", ssp.NS)]
    assert len(conns) == 42 == len(set(conns))
    # every controller input is fed, and the plant's u.
    ends = {(b, vb) for a, va, b, vb in conns}
    for s in ("pose_ref", "pose_ref_dot", "pose_ref_ddot", "length", "pA", "pB"):
        for i in range(1, 7):
            assert ("controller", f"{s}[{i}]") in ends
    assert {("platform", f"u[{i}]") for i in range(1, 7)} <= ends


def test_checked_in_template_is_current():
    assert ssp_writer.TEMPLATE.read_text() == ssp_writer.render_ssd(), (
        "ssp/stewart.ssd is stale: regenerate it with "
        "`.venv/bin/python -c 'from stewart_cosim.system import ssp_writer; "
        "open(\"ssp/stewart.ssd\",\"w\").write(ssp_writer.render_ssd())'`")


def test_controller_swap_changes_only_the_source():
    a = ssp_writer.TEMPLATE.read_text()
    b = ssp_writer.set_source(a, "controller", "resources/TFL.fmu")
    assert b.replace("resources/TFL.fmu", "resources/AFLC.fmu") == etree.tostring(
        etree.fromstring(a.encode()), xml_declaration=True, encoding="UTF-8", pretty_print=True).decode()
    with pytest.raises(ssp.SSPError, match="no component 'plant'"):
        ssp_writer.set_source(a, "plant", "x.fmu")


def test_build_names_every_missing_fmu(tmp_path):
    with pytest.raises(FileNotFoundError, match="AFLC.fmu"):
        ssp_writer.build_ssp("AFLC", out_dir=tmp_path, fmu_dir=tmp_path)


# ------------------------------------------------------------ Trajectory alone (now)


@pytest.fixture
def traj_ssd():
    if not (FMU_DIR / "Trajectory.fmu").is_file():
        return None  # the test fails with the setup hint (needs_fmus)
    return trajectory_only(ssp_writer.render_ssd("AFLC", trajectory={"amplitude[3]": 0.01, "frequency[3]": 3.0,
                                                                "amplitude[4]": 0.05, "frequency[4]": 1.5,
                                                                "ramp_time": 0.5}))


@pytest.mark.needs_fmus("Trajectory")
def test_master_runs_the_trajectory_with_the_ssp_parameter_bindings(tmp_path, traj_ssd):
    system = ssp.load_system(pack(tmp_path, traj_ssd))
    assert list(system.components) == ["trajectory"]
    res = Master(system).run(2.0)
    t = res.time
    assert len(t) == 2001 and t[-1] == pytest.approx(2.0)
    late = t >= 0.5
    z = res["trajectory.pose_ref[3]"]
    roll = res["trajectory.pose_ref[4]"]
    np.testing.assert_allclose(z[late], 0.01 * np.sin(2 * math.pi * 3 * t[late]), atol=1e-12)
    np.testing.assert_allclose(roll[late], 0.05 * np.sin(2 * math.pi * 1.5 * t[late]), atol=1e-12)
    assert np.all(res["trajectory.pose_ref[1]"] == 0)
    # the caller's parameters override the SSP's bindings
    res = Master(system, parameters={"trajectory": {"amplitude[3]": 0.02}}).run(1.0)
    assert np.max(np.abs(res["trajectory.pose_ref[3]"][-300:])) == pytest.approx(0.02, rel=1e-3)


@pytest.mark.needs_fmus("Trajectory")
def test_unpacked_directory_and_bare_ssd_load_too(tmp_path, traj_ssd):
    path = pack(tmp_path, traj_ssd)
    d = tmp_path / "unpacked"
    with zipfile.ZipFile(path) as z:
        z.extractall(d)
    assert list(ssp.load_system(d).components) == ["trajectory"]
    bare = tmp_path / "bare.ssd"
    bare.write_text(traj_ssd)
    system = ssp.load_system(bare, fmu_dir=FMU_DIR)
    assert system.components["trajectory"].fmu == FMU_DIR / "Trajectory.fmu"


@pytest.mark.needs_fmus("Trajectory")
def test_a_missing_variable_is_named(tmp_path, traj_ssd):
    bad = add_connection(traj_ssd, "trajectory", "pose_ref[7]", "trajectory", "amplitude[1]")
    with pytest.raises(ssp.SSPError, match=r"component 'trajectory' \(Trajectory.fmu\) has no variable 'pose_ref\[7\]'"):
        ssp.load_system(pack(tmp_path, bad))


@pytest.mark.needs_fmus("Trajectory")
def test_a_missing_component_is_named(tmp_path, traj_ssd):
    bad = add_connection(traj_ssd, "trajectroy", "pose_ref[1]", "trajectory", "amplitude[1]")
    with pytest.raises(ssp.SSPError, match="no component named 'trajectroy' \\(components: trajectory\\)"):
        ssp.load_system(pack(tmp_path, bad))


@pytest.mark.needs_fmus("Trajectory")
def test_wrong_causality_and_unknown_binding_are_named(tmp_path, traj_ssd):
    bad = add_connection(traj_ssd, "trajectory", "pose_ref[1]", "trajectory", "amplitude[1]")
    with pytest.raises(ssp.SSPError, match=r"trajectory.amplitude\[1\] is 'parameter'.*must be 'input'"):
        ssp.load_system(pack(tmp_path, bad))

    def bind(root):
        p = root.find(".//ssv:Parameter", ssp.NS)
        p.set("name", "amplitud[3]")

    with pytest.raises(ssp.SSPError, match="parameter binding names no variable 'amplitud\\[3\\]'"):
        ssp.load_system(pack(tmp_path, _edit(traj_ssd, bind)))


@pytest.mark.needs_fmus("Trajectory")
def test_a_missing_fmu_is_named(tmp_path, traj_ssd):
    bare = tmp_path / "bare.ssd"
    bare.write_text(ssp_writer.set_source(traj_ssd, "trajectory", "resources/Nope.fmu"))
    with pytest.raises(ssp.SSPError, match="component 'trajectory': its FMU 'resources/Nope.fmu' is not found"):
        ssp.load_system(bare)


# ----------------------------------------------------------- the closed loop's SSPs


@pytest.mark.parametrize("controller", controllers.names())
def test_each_controller_ssp_loads_and_wires_every_input(tmp_path, controller):
    need("Trajectory", "StewartPlatform", controller)
    path = ssp_writer.build_ssp(controller, out_dir=tmp_path)
    system = ssp.load_system(path)
    assert [c.fmu.name for c in system.components.values()] == ["Trajectory.fmu", f"{controller}.fmu",
                                                                "StewartPlatform.fmu"]
    fed = {(k.end_element, k.end_connector) for k in system.connections}
    for comp in system.components.values():
        for v in comp.model.modelVariables:
            if v.causality == "input":
                assert (comp.name, v.name) in fed or v.name in comp.parameters, f"{comp.name}.{v.name}"
    # fmpy's own SSP reader (with its schema check) reads the same file
    from fmpy.ssp.ssd import read_ssd

    assert len(read_ssd(str(path)).system.connections) == 42


def test_an_unwired_input_is_named(tmp_path):
    need("Trajectory", "StewartPlatform", "AFLC")

    def drop(root):
        for k in root.iterfind(".//ssd:Connection", ssp.NS):
            if k.get("endElement") == "controller" and k.get("endConnector") == "pA[3]":
                k.getparent().remove(k)

    path = ssp_writer.build_ssp("AFLC", out_dir=tmp_path, ssd_text=_edit(ssp_writer.render_ssd("AFLC"), drop))
    with pytest.raises(ssp.SSPError, match=r"input controller.pA\[3\] \(AFLC.fmu\) is neither connected nor bound"):
        ssp.load_system(path)


def test_a_misspelt_controller_variable_is_named(tmp_path):
    need("Trajectory", "StewartPlatform", "AFLC")

    def misspell(root):
        for k in root.iterfind(".//ssd:Connection", ssp.NS):
            if k.get("endConnector") == "length[2]":
                k.set("endConnector", "lenght[2]")
        for k in root.iterfind(".//ssd:Connector", ssp.NS):
            if k.get("name") == "length[2]" and k.get("kind") == "input":
                k.set("name", "lenght[2]")

    path = ssp_writer.build_ssp("AFLC", out_dir=tmp_path, ssd_text=_edit(ssp_writer.render_ssd("AFLC"), misspell))
    with pytest.raises(ssp.SSPError, match=r"component 'controller' \(AFLC.fmu\) has no variable 'lenght\[2\]'"):
        ssp.load_system(path)
