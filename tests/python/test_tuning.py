"""Robust tuning: the search space's defaults are the FMUs' own, the objective's
penalties, and a tiny search on a LocalCluster that cannot end worse than the defaults."""

from __future__ import annotations

import math

import pytest


import pathlib

from stewart_cosim import ssp  # noqa: E402
from stewart_cosim import tuning as T  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]


def _starts(name):
    from fmpy import read_model_description

    path = ssp.FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `bash scripts/setup.sh`")
    return {v.name: float(v.start) for v in read_model_description(str(path)).modelVariables if v.start is not None
            and v.type == "Real"}


@pytest.mark.parametrize("variant", ["AFLC", "PDFC", "TFL"])
def test_the_search_starts_at_the_fmus_defaults(variant):
    starts = _starts(variant)
    params = T.controller_params(variant, T.defaults(variant))
    for name, value in params.items():
        assert starts[name] == pytest.approx(value, rel=1e-12), name
    for g in T.space_for(variant):
        assert g.low <= g.default <= g.high
        for z in (0.0, 0.3, 1.0):
            assert T.to_unit(g, T.from_unit(g, z)) == pytest.approx(z, abs=1e-12)


# The ranges docs/CONTROLLERS.md documents for the project's controllers (the ranges the
# published tuning searched): (gain, low, high, default, log, parameters it sets).
BUILT_IN_SPACES = {
    "AFLC": [("K_p1", 5.0, 80.0, 20.0, True, ()), ("h_filter", 5.0, 80.0, 20.0, True, ()),
             ("K_pf", 2e-8, 5e-7, 1e-7, True, ()), ("damping_filter", 1.0, 30.0, 5.0, True, ())],
    "PDFC": [("K_p", 5.0, 40.0, 20.0, True, ()), ("K_d", 0.0, 0.2, 0.0, False, ())],
    "TFL": [("omega_n", 40.0, 200.0, 120.0, True, (("K_p", 1.0, 2), ("K_d", 2.0, 1))),
            ("K_f", 80.0, 600.0, 250.0, True, ())],
}


@pytest.mark.parametrize("fmi", ["fmu", "fmu3"])
@pytest.mark.parametrize("variant", sorted(BUILT_IN_SPACES))
def test_each_built_in_space_is_the_one_its_fmu_declares(variant, fmi):
    from stewart_cosim import interface_check

    path = ssp.FMU_DIR.parent / fmi / f"{variant}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `bash scripts/setup.sh`")
    space = T.fmu_space(interface_check.check(path))
    assert [(g.name, g.low, g.high, g.default, g.log, g.sets) for g in space] == BUILT_IN_SPACES[variant]
    assert T.space_for(variant) == space


def test_tuning_py_holds_no_per_controller_space_list():
    import ast

    tree = ast.parse(pathlib.Path(T.__file__).read_text())
    names = {"AFLC", "AFLC_TD", "PDFC", "TFL"}
    literals = [n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and n.value in names]
    assert literals == [], f"tuning.py names controllers: {literals}"
    assert not hasattr(T, "SPACES")


def test_a_search_space_annotation_is_read_from_the_description_and_wins_over_a_validity_range(tmp_path):
    from stewart_cosim import interface_check

    text = (REPO / "modelDescription" / "PDFC.xml").read_text()
    assert 'name="velocity_feedforward"' in text  # declared 0..1: a validity range, not searched
    moved = text.replace('<SearchRange min="5" max="40" log="true"/>', '<SearchRange min="7" max="70"/>')
    assert moved != text
    (tmp_path / "PDFC.xml").write_text(moved)
    k_p, k_d = T.fmu_space(interface_check.check(tmp_path / "PDFC.xml"))
    assert (k_p.name, k_p.low, k_p.high, k_p.log) == ("K_p", 7.0, 70.0, True)  # no log attribute: by LOG_RATIO
    assert k_d.name == "K_d"
    # Without any annotation, the tunable Reals with a finite declared range are the space.
    import re as _re

    bare = _re.sub(r"\s*<Annotations>.*?</Annotations>", "", text, flags=_re.S)
    (tmp_path / "PDFC.xml").write_text(bare)
    [ff] = T.fmu_space(interface_check.check(tmp_path / "PDFC.xml"))
    assert (ff.name, ff.low, ff.high, ff.log) == ("velocity_feedforward", 0.0, 1.0, False)


def test_a_space_coordinate_sets_each_of_its_parameters():
    T.space_for("TFL")
    assert T.controller_params("TFL", {"omega_n": 100.0, "K_f": 300.0}) == {"K_p": 10000.0, "K_d": 200.0,
                                                                             "K_f": 300.0}
    w = 94.26180362781174
    assert T.controller_params("TFL", {"omega_n": w, "K_f": 300.0})["K_p"] == w * w


def _row(test, seed, lag, gain, steady=True):
    return {"test": test, "seed": seed, "dof": test, "lag_deg": lag, "gain_db": gain, "steady": steady}


def test_the_objective_is_the_worst_lag_with_penalties():
    ok = [_row("heave", 1, 4.0, -0.2), _row("roll", 1, 6.0, 0.4), _row("heave", 2, 5.0, -0.3)]
    assert T.score(ok)["J"] == pytest.approx(6.0)
    loud = ok + [_row("yaw", 2, 1.0, -0.8)]
    assert T.score(loud)["J"] == pytest.approx(6.0 + T.GAIN_PENALTY * 0.3)
    bad = ok + [_row("yaw", 3, math.nan, math.nan, steady=False)]
    s = T.score(bad)
    assert s["unsteady"] == 1 and s["J"] == pytest.approx(6.0 + T.UNSTABLE_PENALTY)


def _sweep(gain, steady=True):
    return {"seed": -1, "dof": "surge", "frequency": 10.0, "gain_db": gain, "lag_deg": 30.0, "steady": steady}


def test_a_resonance_peak_beyond_the_limit_is_penalized_and_an_unsteady_sweep_run_counts():
    ok = [_row("heave", 1, 4.0, -0.2), _row("roll", 1, 6.0, 0.4)]
    below = T.score(ok, [_sweep(-3.0), _sweep(T.PEAK_LIMIT - 0.1)])
    assert below["J"] == pytest.approx(6.0) and below["peak"] == pytest.approx(T.PEAK_LIMIT - 0.1)
    above = T.score(ok, [_sweep(-3.0), _sweep(T.PEAK_LIMIT + 1.5)])
    assert above["J"] == pytest.approx(6.0 + T.PEAK_PENALTY * 1.5)
    lost = T.score(ok, [_sweep(math.nan, steady=False)])
    assert lost["unsteady"] == 1 and lost["J"] >= T.UNSTABLE_PENALTY


def test_a_tiny_search_ends_no_worse_than_the_defaults():
    from stewart_cosim import cluster

    ssp.build_ssp("PDFC")
    with cluster.connect(workers=2) as client:
        r = T.tune(client, "PDFC", n_train=1, max_evaluations=3, tests=["heave"], progress=False, log=lambda s: None,
                   peak_frequencies=(10.0,))
    assert 2 <= r["evaluations"] <= 4
    assert r["best_score"]["J"] <= r["default_score"]["J"]
    assert r["default_score"]["cases"] == 2  # nominal + one training plant, heave
    assert {h["J"] for h in r["history"]} != {r["default_score"]["J"]}, "the search never moved"
    assert math.isfinite(r["default_score"]["peak"]), "the sweep run at 10 Hz gave no gain"
