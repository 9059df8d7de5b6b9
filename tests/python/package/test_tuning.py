"""Robust tuning: the search space each FMU declares (the project's as a user's), the
search's defaults are the FMUs' own, the objective's penalties, and a tiny search on a
LocalCluster that cannot end worse than the defaults."""

from __future__ import annotations

import math
import re
import zipfile

import pytest

from stewart_cosim.study import tuning  # noqa: E402
from stewart_cosim.system import interface_check, search_space, ssp_writer, user_controllers  # noqa: E402
from stewart_cosim.system.paths import MODEL_DESCRIPTIONS, ROOT  # noqa: E402

# The ranges the project's tuning searched when they were a table in tuning.py (name, low,
# high, start, log scale): the spaces the FMUs declare must be these, so that a tuning
# gives the results it gave. TFL's omega_n sets K_p = omega_n² and K_d = 1.5 omega_n.
FORMER_SPACES = {
    "AFLC": [("K_p1", 5.0, 80.0, 20.0, True), ("h_filter", 5.0, 80.0, 20.0, True), ("K_pf", 2e-8, 5e-7, 1e-7, True),
             ("damping_filter", 1.0, 30.0, 5.0, True)],
    "PDFC": [("K_p", 5.0, 40.0, 20.0, True), ("K_d", 0.0, 0.2, 0.0, False)],
    "TFL": [("omega_n", 40.0, 200.0, 120.0, True), ("K_f", 80.0, 600.0, 200.0, True)],
}


def _starts(name):
    from fmpy import read_model_description

    path = ssp_writer.FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `bash scripts/setup.sh`")
    return {v.name: float(v.start) for v in read_model_description(str(path)).modelVariables if v.start is not None
            and v.type == "Real"}


@pytest.mark.parametrize("variant", ["AFLC", "PDFC", "TFL"])
def test_the_search_starts_at_the_fmus_defaults(variant):
    starts = _starts(variant)
    params = tuning.controller_params(variant, tuning.defaults(variant))
    for name, value in params.items():
        assert starts[name] == pytest.approx(value, rel=1e-12), name
    for g in tuning.space_for(variant):
        assert g.low <= g.default <= g.high
        for z in (0.0, 0.3, 1.0):
            assert tuning.to_unit(g, tuning.from_unit(g, z)) == pytest.approx(z, abs=1e-12)


def _fmu(folder, name):
    path = ROOT / "target" / folder / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `bash scripts/setup.sh`")
    return path


@pytest.mark.parametrize("variant", ["AFLC", "PDFC", "TFL"])
def test_the_project_controllers_declare_their_search_space_in_the_fmu_as_the_former_table(variant):
    """FMI 2.0, FMI 3.0 and the checked-in description: the same space, the former one."""
    for where in (_fmu("fmu", variant), _fmu("fmu3", variant), MODEL_DESCRIPTIONS / f"{variant}.xml",
                  MODEL_DESCRIPTIONS / "fmi3" / f"{variant}.xml"):
        space = tuning.fmu_space(interface_check.check(where))
        assert [(g.name, g.low, g.high, g.default, g.log) for g in space] == FORMER_SPACES[variant], where
    # The annotation is what gives the space: the gains' own declared ranges are open.
    itf = interface_check.check(_fmu("fmu", variant))
    assert all(itf.parameters[n].max is None for n, *_ in FORMER_SPACES[variant] if n in itf.parameters)
    assert [(g.name, g.low, g.high, g.default, g.log) for g in tuning.space_for(variant)] == FORMER_SPACES[variant]
    user_controllers.unregister_all()
    # AFLC_TD is the AFLC FMU: its space too.
    if variant == "AFLC":
        assert tuning.space_for("AFLC_TD") == tuning.space_for("AFLC")


def test_tfl_is_searched_by_its_natural_frequency_with_the_former_mapping():
    space = tuning.space_for("TFL")
    assert space[0].sets == (("K_p", 1.0, 2), ("K_d", 1.5, 1))
    for w in (40.0, 120.0, 137.31, 200.0):
        # Bit for bit the former K_p = w * w, K_d = 1.5 * w.
        assert tuning.controller_params("TFL", {"omega_n": w, "K_f": 300.0}) == {"K_p": w * w, "K_d": 1.5 * w,
                                                                                 "K_f": 300.0}


def _without_search_space(source, target):
    """A copy of the FMU `source` whose description declares no search space and no
    parameter with a finite max, as many a tool's FMU does."""
    with zipfile.ZipFile(source) as z, zipfile.ZipFile(target, "w", zipfile.ZIP_DEFLATED) as out:
        for info in z.infolist():
            data = z.read(info.filename)
            if info.filename == "modelDescription.xml":
                text = data.decode()
                start, end = text.index("  <VendorAnnotations>"), text.index("</VendorAnnotations>\n")
                text = text[:start] + text[end + len("</VendorAnnotations>\n"):]
                blocks = text.split("<ScalarVariable ")
                data = "<ScalarVariable ".join(
                    [blocks[0]] + [re.sub(r' max="[^"]*"', "", b) if 'causality="parameter"' in b.split(">")[0]
                                   else b for b in blocks[1:]]).encode()
            out.writestr(info, data)
    return target


def test_a_user_fmu_without_ranges_needs_gain_and_says_so(tmp_path):
    from stewart_cosim.cli import run

    user = _without_search_space(_fmu("fmu", "PDFC"), tmp_path / "MyPD.fmu")
    assert search_space.read(user) is None
    user_controllers.register(user_controllers.load(user, "MyPD"))
    try:
        with pytest.raises(tuning.SpaceError) as failed:
            tuning.space_for("MyPD")
        message = str(failed.value)
        assert "MyPD (MyPD.fmu) declares no search space" in message and "--gain NAME=LO:HI[:log]" in message
        [g] = tuning.space_for("MyPD", ["K_p=5:40"])
        assert (g.name, g.low, g.high, g.default, g.log) == ("K_p", 5.0, 40.0, 20.0, False)
        assert tuning.controller_params("MyPD", {"K_p": 7.0}) == {"K_p": 7.0}
    finally:
        user_controllers.unregister_all()
    # The command says it in one line, no traceback.
    with pytest.raises(SystemExit) as stopped:
        run(["tune", "--controller-fmu", str(user), "--name", "MyPD", "--out", str(tmp_path / "tune")])
    user_controllers.unregister_all()
    assert "declares no search space" in str(stopped.value) and "--gain" in str(stopped.value)


def test_a_malformed_search_space_is_refused_with_where(tmp_path):
    text = (MODEL_DESCRIPTIONS / "PDFC.xml").read_text()
    bad = tmp_path / "PDFC.xml"
    bad.write_text(text.replace('<Gain variable="K_p" min="5" max="40" scale="log"/>',
                                '<Gain variable="K_p" min="5" max="40" scale="decades"/>'))
    with pytest.raises(search_space.SearchSpaceError, match="Gain 'K_p': scale='decades'"):
        search_space.read(bad)
    outside = tmp_path / "outside.xml"
    outside.write_text(text.replace('<Gain variable="K_d" min="0" max="0.2" scale="linear"/>',
                                    '<Gain variable="K_d" min="-1" max="0.2" scale="linear"/>'))
    with pytest.raises(tuning.SpaceError, match="K_d -1..0.2 leaves its declared range"):
        tuning.fmu_space(interface_check.check(outside))


def _row(test, seed, lag, gain, steady=True):
    return {"test": test, "seed": seed, "dof": test, "lag_deg": lag, "gain_db": gain, "steady": steady}


def test_the_objective_is_the_worst_lag_with_penalties():
    ok = [_row("heave", 1, 4.0, -0.2), _row("roll", 1, 6.0, 0.4), _row("heave", 2, 5.0, -0.3)]
    assert tuning.score(ok)["J"] == pytest.approx(6.0)
    loud = ok + [_row("yaw", 2, 1.0, -0.8)]
    assert tuning.score(loud)["J"] == pytest.approx(6.0 + tuning.GAIN_PENALTY * 0.3)
    bad = ok + [_row("yaw", 3, math.nan, math.nan, steady=False)]
    s = tuning.score(bad)
    assert s["unsteady"] == 1 and s["J"] == pytest.approx(6.0 + tuning.UNSTABLE_PENALTY)


def _sweep(gain, steady=True):
    return {"seed": -1, "dof": "surge", "frequency": 10.0, "gain_db": gain, "lag_deg": 30.0, "steady": steady}


def test_a_resonance_peak_beyond_the_limit_is_penalized_and_an_unsteady_sweep_run_counts():
    ok = [_row("heave", 1, 4.0, -0.2), _row("roll", 1, 6.0, 0.4)]
    below = tuning.score(ok, [_sweep(-3.0), _sweep(tuning.PEAK_LIMIT - 0.1)])
    assert below["J"] == pytest.approx(6.0) and below["peak"] == pytest.approx(tuning.PEAK_LIMIT - 0.1)
    above = tuning.score(ok, [_sweep(-3.0), _sweep(tuning.PEAK_LIMIT + 1.5)])
    assert above["J"] == pytest.approx(6.0 + tuning.PEAK_PENALTY * 1.5)
    lost = tuning.score(ok, [_sweep(math.nan, steady=False)])
    assert lost["unsteady"] == 1 and lost["J"] >= tuning.UNSTABLE_PENALTY


def test_a_tiny_search_ends_no_worse_than_the_defaults():
    from stewart_cosim.study import cluster

    ssp_writer.build_ssp("PDFC")
    with cluster.connect(workers=2) as client:
        r = tuning.tune(client, "PDFC", n_train=1, max_evaluations=3, tests=["heave"], progress=False, log=lambda s: None,
                   peak_frequencies=(10.0,))
    assert 2 <= r["evaluations"] <= 4
    assert r["best_score"]["J"] <= r["default_score"]["J"]
    assert r["default_score"]["cases"] == 2  # nominal + one training plant, heave
    assert {h["J"] for h in r["history"]} != {r["default_score"]["J"]}, "the search never moved"
    assert math.isfinite(r["default_score"]["peak"]), "the sweep run at 10 Hz gave no gain"


def test_the_tuning_table_says_none_steady_rather_than_an_infinite_lag():
    """A check with no steady case has no worst lag: the table says so, not "inf°"."""
    from stewart_cosim.study import commands

    steady = {"lag": 6.17, "gain": 0.47}
    none = {"lag": math.inf, "gain": math.inf}
    check = {"held_out": {"cases": 140, "unsteady": 40}, "held_out_single": steady, "held_out_all": none,
             "nominal_single": steady, "nominal_all": none}
    score = {"lag": 5.05, "gain": 0.65, "unsteady": 12}
    results = {"TFL": {"default": {"K_f": 200.0}, "best": {"K_f": 227.0}, "default_score": score, "best_score": score,
                       "check_default": check, "check_best": check, "evaluations": 3}}
    table = commands.tune_section(results, [1000, 1019], 1.0)
    assert "inf" not in table
    assert table.count("– (none steady)") == 4 and "6.17° / 0.47 dB" in table
