"""`stewart-cosim linearize`: the plant's (A, B, C, D) at rest, its files and its modes, against
the hydraulics. The Jacobians are the FMU's directional derivatives where it declares them,
else a Richardson-extrapolated central difference; the files say which."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.io
from fmpy import read_model_description

import fmu_harness as h
from stewart_cosim import cli
from stewart_cosim.cosim import linear
from stewart_cosim.experiments import linear_plant as lp

PLANT = h.FMU_DIR / "StewartPlatform.fmu"


@pytest.fixture(scope="module")
def md():
    if not PLANT.is_file():
        pytest.fail(f"{PLANT} is missing: {h.RUN_SETUP}", pytrace=False)
    return read_model_description(str(PLANT))


@pytest.fixture(scope="module")
def frictionless(md):
    return lp.plant_linear(lp.OperatingPoint(parameters=dict(lp.FRICTIONLESS)))


def starts(md) -> dict:
    return {v.name: v.start for v in md.modelVariables}


def test_the_command_writes_npz_and_mat_with_the_descriptions_names(md, tmp_path, capsys):
    out = tmp_path / "rest"
    assert cli.main(["linearize", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    saved = linear.LinearModel.load_npz(out.with_suffix(".npz"))
    states = [d.variable.derivative.name for d in md.derivatives]
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [o.variable.name for o in md.outputs]
    assert (saved.states, saved.inputs, saved.outputs) == (states, inputs, outputs)
    nx, nu, ny = len(states), len(inputs), len(outputs)
    assert (saved.A.shape, saved.B.shape, saved.C.shape, saved.D.shape) == ((nx, nx), (nx, nu), (ny, nx), (ny, nu))
    declared = bool(md.modelExchange.providesDirectionalDerivative)
    assert saved.exact == declared and saved.method == (linear.EXACT if declared else linear.FALLBACK)
    assert ("FALLBACK" in printed) != declared, printed
    mat = scipy.io.loadmat(out.with_suffix(".mat"))
    assert np.array_equal(mat["A"], saved.A) and np.array_equal(mat["D"], saved.D)
    assert [str(n[0]) for n in mat["state_names"].ravel()] == states
    assert str(mat["method"][0]) == saved.method
    # At the operating point the plant is at rest: its derivatives vanish.
    assert float(saved.meta["derivatives_at_point_max_abs"]) < 1e-9
    # The position's rate is the velocity, exactly: A's kinematic block is the identity.
    z, vz = states.index("state.position[3]"), states.index("state.velocity[3]")
    assert saved.A[z, vz] == pytest.approx(1.0, rel=1e-9) and abs(saved.A[z, z]) < 1e-9


def test_the_state_space_of_python_control_carries_the_names(frictionless):
    ss = frictionless.state_space()
    assert ss.nstates == 37 and ss.ninputs == 18 and ss.noutputs == 48
    assert list(ss.state_labels) == frictionless.states and list(ss.input_labels) == frictionless.inputs
    assert np.array_equal(ss.A, frictionless.A)


def test_the_frictionless_heave_mode_is_the_closed_valve_prediction(md, frictionless):
    """Friction off, valves centred: heave is the platform on the six oil columns, at
    √(K/M) (K from the parameters and the legs' n_z, M from the external heave force)."""
    prediction = lp.heave_prediction(frictionless, starts(md))
    oil = lp.modes_table(frictionless)
    heave = [m for m in oil if m["dof"] == "heave"]
    assert len(heave) == 1, [(m["dof"], m["frequency_hz"]) for m in oil]
    f = heave[0]["frequency_hz"]
    print(f"heave: linear {f:.4f} Hz, sqrt(K/M) {prediction['frequency_hz']:.4f} Hz (K {prediction['K']:.4e} N/m, "
          f"M {prediction['M']:.2f} kg)")
    assert f == pytest.approx(prediction["frequency_hz"], rel=2e-3)
    assert 60.0 < f < 70.0, "MODEL.md: the heave natural frequency is 60-65 Hz"
    # Only the cross-piston leakage damps it.
    assert 0 < heave[0]["damping"] < 0.01
    # A payload is mass on the same springs: the mode falls as 1/sqrt(M).
    heavy = lp.plant_linear(lp.OperatingPoint(payload=50.0, parameters=dict(lp.FRICTIONLESS)))
    heavy_prediction = lp.heave_prediction(heavy, {**starts(md), "m_p": float(starts(md)["m_p"]) + 50.0})
    assert heavy_prediction["M"] == pytest.approx(prediction["M"] + 50.0, rel=1e-6)
    f_heavy = next(m["frequency_hz"] for m in lp.modes_table(heavy) if m["dof"] == "heave")
    assert f_heavy == pytest.approx(f * np.sqrt(prediction["M"] / (prediction["M"] + 50.0)), rel=2e-3)


def test_every_eigenvalue_is_stable_or_a_closed_valves_integrator(frictionless):
    """With the valves centred each chamber's oil only changes by leakage: per leg the oil of
    the two chambers is conserved but for the cross-piston leakage between them, so six
    eigenvalues are zero (one per leg) and six are the leakage's slow real modes; a seventh
    zero is the quaternion's norm. Everything else lies in the left half-plane. Without the
    leakage the six slow modes become integrators too."""
    values = np.linalg.eigvals(frictionless.A)
    scale = np.max(np.abs(values))
    zero = np.abs(values) < lp.INTEGRATOR
    assert zero.sum() == 7, np.sort_complex(values)[-10:]
    assert np.all(values[~zero].real < 0), values[~zero][values[~zero].real >= 0]
    assert np.max(values[zero].real) < 1e-12 * scale
    sealed = lp.plant_linear(lp.OperatingPoint(parameters={**lp.FRICTIONLESS, "C_ip": 0.0}))
    assert (np.abs(np.linalg.eigvals(sealed.A)) < lp.INTEGRATOR).sum() == 13


def test_friction_at_rest_overdamps_the_oil_columns(md):
    """At rest the smoothed Coulomb sign is a damper of slope ≈ F_s / v_eps: every oil-column
    mode of the plant as it is becomes real (ζ = 1); friction off they ring (ζ < 0.01)."""
    rest = lp.plant_linear()
    oil = lp.modes_table(rest)
    assert oil and all(m["damping"] > 0.999 for m in oil), [(m["dof"], m["damping"]) for m in oil]
    free = lp.modes_table(lp.plant_linear(lp.OperatingPoint(parameters=dict(lp.FRICTIONLESS))))
    assert len(free) == 6 and all(m["damping"] < 0.01 for m in free)
    assert {m["dof"] for m in free} == set(lp.DOF_NAMES)


def test_exact_and_finite_difference_jacobians_agree(md):
    """Away from the valves' kink (every spool open, at its static opening k_0 u): there the
    central difference and the derivative of the branch in force are the same derivative."""
    if not md.modelExchange.providesDirectionalDerivative:
        pytest.skip("StewartPlatform.fmu declares no directional derivatives: only the finite differences exist")
    valves = (0.5, -0.3, 0.2, 0.1, -0.4, 0.6)
    k_0 = float(starts(md)["k_0"])
    with linear.ModelExchange(PLANT, inputs={f"u[{i + 1}]": u for i, u in enumerate(valves)}) as me:
        x = me.states()
        names = [v.name for v in me.state_vars]
        for i, u in enumerate(valves):
            x[names.index(f"state.leg[{i + 1}].x_v")] = k_0 * u
        me.set_states(x)
        exact, fd = linear.linearize(me, method="exact"), linear.linearize(me, method="fd")
    for name in "ABCD":
        a, b = getattr(exact, name), getattr(fd, name)
        assert np.max(np.abs(a - b)) <= 1e-6 * max(np.max(np.abs(a)), 1e-300), name


def test_the_nonlinear_plant_follows_the_linear_one_at_small_amplitude_and_parts_at_large():
    """Open loop, heave's valve pattern as a 10 Hz sinusoid: at 2 mV (leg speeds far below
    the friction's v_eps) the first harmonic is the linear model's; at 200 mV the friction's
    Coulomb sign saturates and the plant moves more than the linearized damper lets it."""
    from stewart_cosim.report import linear_plant as report

    rest = lp.plant_linear()
    heave = lp.DOF_NAMES.index("heave")
    pattern = report.dof_input(rest, heave)[[rest.inputs.index(f"u[{i}]") for i in range(1, 7)]]
    linear_gain = report.dof_response(rest, heave, [10.0])[0]
    small = lp.nonlinear_response(pattern, heave, 10.0, 0.002)
    large = lp.nonlinear_response(pattern, heave, 10.0, 0.2)
    ratio = small / linear_gain
    assert abs(20 * np.log10(abs(ratio))) < 0.5, f"{20 * np.log10(abs(ratio)):.2f} dB"
    assert abs(np.degrees(np.angle(ratio))) < 2.0
    assert 20 * np.log10(abs(large / linear_gain)) > 3.0


def test_the_richardson_difference_is_fourth_order_on_a_smooth_function():
    """The fallback's difference on f(z) = (sin z0 · z1², exp(z0 / 2)) against its analytic
    Jacobian: with the error O(h⁴), halving the step cuts it ≈ 16×."""
    def f(z):
        return np.array([np.sin(z[0]) * z[1] ** 2, np.exp(z[0] / 2)])

    z0 = np.array([0.7, -1.3])
    exact = np.array([[np.cos(0.7) * 1.69, 2 * np.sin(0.7) * -1.3], [0.5 * np.exp(0.35), 0.0]])
    errors = [np.max(np.abs(linear.richardson_jacobian(f, z0, np.array([h, h])) - exact)) for h in (0.08, 0.04)]
    assert errors[1] < 1e-6 and 10 < errors[0] / errors[1] < 24, errors
