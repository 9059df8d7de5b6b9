"""CasADi's FMU import (pip `casadi`, the optional `linear` extra, pinned in requirements.txt)
loads the plant's FMI 2.0 Model Exchange interface as a new user would: a DaeBuilder on the
unzipped FMU, `f(x, u) -> ode`, evaluated where fmpy evaluates it. CasADi sets the states
through fmi2SetReal, so this is also the importer's view of the states being settable that
way (tests/model_exchange.rs checks that bitwise through the engine).

Its Jacobian is compared with the FMU's own directional derivatives where the FMU declares
them (providesDirectionalDerivative="true"); without them CasADi differences the FMU
itself, which says nothing about the FMU, so the comparison is skipped and says why.
"""

from __future__ import annotations

import zipfile

import casadi
import numpy as np
import pytest

import fmu_harness as h
from stewart_cosim.cosim import linear

PLANT = h.FMU_DIR / "StewartPlatform.fmu"


@pytest.fixture(scope="module")
def plant(tmp_path_factory):
    if not PLANT.is_file():
        pytest.fail(f"{PLANT} is missing: {h.RUN_SETUP}", pytrace=False)
    folder = tmp_path_factory.mktemp("casadi_plant")
    with zipfile.ZipFile(PLANT) as z:
        z.extractall(folder)
    dae = casadi.DaeBuilder("plant", str(folder))
    with linear.ModelExchange(PLANT, instance_name="fmpy") as me:
        x0, u0, dx0 = me.states(), me.inputs(), me.derivatives()
        states = [v.name for v in me.state_vars]
        inputs = [v.name for v in me.input_vars]
        provides = me.provides_directional
    return dict(dae=dae, f=dae.create("f", ["x", "u"], ["ode"]), x0=x0, u0=u0, dx0=dx0,
                states=states, inputs=inputs, provides=provides)


def fmpy_derivatives(x, u) -> np.ndarray:
    with linear.ModelExchange(PLANT, instance_name="fmpy") as me:
        me.set_inputs(u)
        me.set_states(x)
        return me.derivatives()


def test_casadi_reads_the_plants_states_and_inputs_in_the_descriptions_order(plant):
    dae = plant["dae"]
    assert dae.x() == plant["states"], "CasADi's states are not the modelDescription's derivatives' states"
    assert dae.u() == plant["inputs"]
    assert (dae.nx(), dae.nu()) == (37, 18)


def test_casadi_evaluates_the_ode_at_rest_as_fmpy_does(plant):
    ode = np.array(plant["f"](plant["x0"], plant["u0"])).ravel()
    # At rest the derivatives vanish to rounding; CasADi's call must give the same numbers.
    scale = np.max(np.abs(plant["dx0"])) + 1e-300
    assert np.max(np.abs(ode - plant["dx0"])) <= 1e-12 * max(scale, 1.0), (ode, plant["dx0"])
    assert np.array_equal(ode, plant["dx0"]), "the same FMU at the same point gave other bits"


def test_casadi_follows_the_states_it_sets(plant):
    """Away from rest (a heave velocity, a cap-side pressure, a spool opening, a valve command):
    the derivatives CasADi gets through fmi2SetReal on the states are fmpy's through
    fmi2SetContinuousStates, and they are not the rest point's."""
    x = plant["x0"].copy()
    names = plant["states"]
    x[names.index("state.velocity[3]")] = 0.02
    x[names.index("state.leg[2].pA")] += 4e5
    x[names.index("state.leg[4].x_v")] = 2e-4
    u = plant["u0"].copy()
    u[plant["inputs"].index("u[5]")] = 0.5
    ode = np.array(plant["f"](x, u)).ravel()
    expected = fmpy_derivatives(x, u)
    assert np.array_equal(ode, expected), np.max(np.abs(ode - expected))
    assert ode[names.index("state.position[3]")] == 0.02
    assert np.max(np.abs(ode - plant["dx0"])) > 1e3, "the states set did not reach the model"


def test_casadis_jacobian_is_the_fmus_directional_derivatives(plant):
    if not plant["provides"]:
        pytest.skip("StewartPlatform.fmu declares providesDirectionalDerivative=\"false\": CasADi would difference "
                    "the FMU itself, which compares nothing of the FMU's")
    xs, us = casadi.MX.sym("x", len(plant["states"])), casadi.MX.sym("u", len(plant["inputs"]))
    ode = plant["f"](xs, us)
    jac = casadi.Function("jac", [xs, us], [casadi.jacobian(ode, xs), casadi.jacobian(ode, us)])
    a, b = (np.array(m) for m in jac(plant["x0"], plant["u0"]))
    with linear.ModelExchange(PLANT, instance_name="fmpy") as me:
        lm = linear.linearize(me, method="exact")
    for name, ours, theirs in (("A", lm.A, a), ("B", lm.B, b)):
        scale = np.max(np.abs(ours))
        assert np.max(np.abs(theirs - ours)) <= 1e-12 * scale, f"{name}: {np.max(np.abs(theirs - ours)) / scale:.2e}"
