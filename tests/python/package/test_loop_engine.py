"""The study's cases on the one-FMU loop (``engine="loop"``: StewartLoop_<CTRL>.fmu through
the master, one doStep and one read per 1 ms) give the rows of the master on the SSP's
three FMUs, bit for bit: a drawn plant with sensor noise, a controller parameter of the
variant (AFLC_TD: H_form = 1), all six DOFs driven."""

from __future__ import annotations

import math

import pytest

from stewart_cosim.experiments import protocol
from stewart_cosim.study import uncertainty

pytestmark = pytest.mark.needs_fmus("Trajectory", "StewartPlatform", "AFLC", "StewartLoop_AFLC")


def test_a_study_case_on_the_loop_fmu_is_the_masters_bit_for_bit():
    seed = next(s for s in range(1000, 1010) if uncertainty.draw(s)[1]["noise"])
    rows = {}
    for engine in ("master", "loop"):
        run = uncertainty.case_run(seed, "AFLC_TD", "all", engine=engine)
        run.keep = True
        rows[engine] = protocol.run_one(run)
    a, b = rows["master"], rows["loop"]
    assert (a["pose"] == b["pose"]).all() and (a["u"] == b["u"]).all()
    assert a["pose"][:, 2].max() - a["pose"][:, 2].min() > 1e-3
    for ra, rb in zip(a["rows"], b["rows"], strict=True):
        for k, v in ra.items():
            same = v == rb[k] or (isinstance(v, float) and math.isnan(v) and math.isnan(rb[k]))
            assert same, (k, v, rb[k])


def test_the_loop_engine_refuses_jacobi():
    run = uncertainty.case_run(1000, "AFLC", "heave", engine="loop")
    run.order = "jacobi"
    with pytest.raises(ValueError, match="Gauss-Seidel"):
        protocol.run_one(run)
