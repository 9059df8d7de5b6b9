"""The controller registry (stewart_cosim/controllers.py): the controllers are the FMUs
of modelDescription/ with the controllers' interface, not a list of names."""

import re
import shutil

import pytest

from stewart_cosim.report import tables
from stewart_cosim.study import uncertainty
from stewart_cosim.system import controllers, ssp_writer


def test_the_controllers_are_the_model_descriptions_with_the_controller_interface(repo):
    assert controllers.names() == ("PDFC", "AFLC", "TFL")  # the report's order
    folder = repo / "modelDescription"
    assert not controllers.is_controller(folder / "Trajectory.xml")  # outputs pose_ref, reads nothing
    assert not controllers.is_controller(folder / "StewartPlatform.xml")  # reads u, outputs lengths


def test_the_repositorys_own_fmus_are_read_without_a_warning(repo, tmp_path, capsys):
    """The loop FMUs output `u` and `length` but read nothing: they are not controllers
    that failed the check, and a scan of modelDescription/ says nothing about them. A
    controller that does fail (a `length` it outputs) is still named with its reasons."""
    for xml in (repo / "modelDescription").glob("*.xml"):
        shutil.copy(xml, tmp_path)
    assert any(tmp_path.glob("StewartLoop_*.xml"))
    assert controllers.names(tmp_path) == ("PDFC", "AFLC", "TFL")
    assert capsys.readouterr().err == ""
    text = (repo / "modelDescription" / "PDFC.xml").read_text()
    wrong = text.replace('modelIdentifier="PDFC"', 'modelIdentifier="Wrong"')
    wrong = re.sub(r'(name="length\[1\]"[^>]*)causality="input"', r'\1causality="output"', wrong)
    (tmp_path / "Wrong.xml").write_text(wrong)
    controllers._names.cache_clear()
    assert controllers.names(tmp_path) == ("PDFC", "AFLC", "TFL")
    assert "skipped as a controller" in capsys.readouterr().err


def test_a_new_fmu_with_the_interface_is_a_controller_with_a_colour_of_its_own(repo, tmp_path):
    """A fourth law needs no entry here: its modelDescription.xml is enough. Renaming
    PDFC's stands in for one; a copy without `u[6]` is no controller."""
    for name in ("Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"):
        shutil.copy(repo / "modelDescription" / f"{name}.xml", tmp_path)
    text = (repo / "modelDescription" / "PDFC.xml").read_text()
    (tmp_path / "SMC.xml").write_text(text.replace('modelIdentifier="PDFC"', 'modelIdentifier="SMC"'))
    broken = text.replace('modelIdentifier="PDFC"', 'modelIdentifier="Broken"').replace('name="u[6]"', 'name="v[6]"')
    (tmp_path / "Broken.xml").write_text(broken)
    names = controllers.names(tmp_path)
    assert names == ("PDFC", "AFLC", "TFL", "SMC")
    colors = controllers.colors(names)
    assert colors["SMC"] == controllers.PALETTE[0]
    assert len(set(colors.values())) == len(names)


def test_the_figures_keep_their_colours_and_everything_reads_the_one_list():
    assert controllers.colors() == {"PDFC": "tab:red", "AFLC": "tab:blue", "TFL": "tab:green"}
    assert list(tables.COLORS) == list(controllers.names())
    # The study's variants: every controller as packaged, and AFLC_TD (AFLC with H_form = 1).
    assert list(uncertainty.VARIANTS.items()) == [("PDFC", ("PDFC", {})), ("AFLC", ("AFLC", {})),
                                            ("AFLC_TD", ("AFLC", {"H_form": 1})), ("TFL", ("TFL", {}))]
    assert uncertainty.VARIANT_COLORS["AFLC_TD"] == "tab:purple"


@pytest.mark.needs_fmus("Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL")
def test_an_ssp_is_built_for_each_controller(tmp_path):
    assert list(ssp_writer.build_all(out_dir=tmp_path)) == list(controllers.names())


def test_no_model_descriptions_is_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="set STEWART_ROOT"):
        controllers.names(tmp_path)
