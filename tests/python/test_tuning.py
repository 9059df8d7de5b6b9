"""Robust tuning: the search space's defaults are the FMUs' own, the objective's
penalties, and a tiny search on a LocalCluster that cannot end worse than the defaults."""

from __future__ import annotations

import math

import pytest




from stewart_cosim.system import ssp_writer  # noqa: E402
from stewart_cosim.study import tuning  # noqa: E402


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
    for g in tuning.SPACES[variant]:
        assert g.low <= g.default <= g.high
        for z in (0.0, 0.3, 1.0):
            assert tuning.to_unit(g, tuning.from_unit(g, z)) == pytest.approx(z, abs=1e-12)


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
