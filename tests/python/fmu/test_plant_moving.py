"""The packaged StewartPlatform FMU while it moves (issue 10, item 2).

The plant is driven through fmi2SetReal/fmi2DoStep with constant and sinusoidal valve
commands (zero-order hold per communication step), and its outputs are checked against
each other by physics that does not come from the FMU:
- `pose_dot` and `length_dot` are the time derivatives of `pose` and `length`: central
  differences over a 0.1 ms grid agree to the difference's own O(h²) error;
- `force` is eq (18) on the FMU's own chamber pressures and leg rate,
  `A1 pA − A2 pB − F_f(length_dot) + F_stop(x, length_dot)`, with MODEL.md's defaults
  (sensors are ideal by default, so `pA`, `pB` are the states);
- the end-stop term is exercised by driving every leg into its extended stop.
(That the FMU's trajectory equals the Rust physics run directly is `tests/plant_fmu.rs`.)
"""

import math

import numpy as np
import pytest

import fmu_harness as h

FMU = h.FMU_DIR / "StewartPlatform.fmu"

# MODEL.md section 5 defaults (and the end-stop cushion of the plant's parameters).
A1, A2 = 0.0031, 0.0015
L0, STROKE = 1.830, 0.74
F_C, F_S, V_S, V_EPS, B = 150.0, 250.0, 0.01, 1e-3, 800.0
K_STOP, C_STOP, STOP_DEPTH = 1e8, 2e5, 1e-4

LEGS = range(1, 7)
OUT = {name: [f"{name}[{k}]" for k in LEGS] for name in ("length", "length_dot", "pA", "pB", "force", "pose", "pose_dot")}


pytestmark = pytest.mark.needs_fmus("StewartPlatform")  # fails with the setup hint without it


@pytest.fixture(scope="module")
def plant(tmp_path_factory):
    if not FMU.is_file():
        return None  # the test fails with the setup hint (needs_fmus, conftest.py)
    return h.load_info(FMU, tmp_path_factory.mktemp("plant"))


def run(info, command, duration, step):
    """Drive the plant with u = command(t) held over each step; outputs at every t_k."""
    s = h.Slave(info)
    try:
        s.initialize()
        u_vrs = info.vrs([f"u[{k}]" for k in LEGS])
        names = [n for group in OUT.values() for n in group]
        vrs = info.vrs(names)
        n = int(round(duration / step))
        rows = np.empty((n + 1, len(names)))
        for k in range(n + 1):
            status, rows[k] = s.get_real(vrs)
            assert status == h.OK, s.log
            if k == n:
                break
            t = k * step
            assert s.set_real(u_vrs, command(t)) == h.OK, s.log
            assert s.do_step(t, step) <= h.WARNING, s.log[-3:]
        assert not s.errors(), s.errors()
        out, col = {}, 0
        for name, group in OUT.items():
            out[name] = rows[:, col:col + len(group)]
            col += len(group)
        return out
    finally:
        s.free()


def stribeck(v):
    return (F_C + (F_S - F_C) * np.exp(-(v / V_S) ** 2)) * np.tanh(v / V_EPS) + B * v


def end_stop(x, v):
    """Cushion outside [0, S]: `k δ + c δ̇ min(δ/depth, 1)`, never pulling."""
    def cushion(depth, rate):
        f = K_STOP * depth + C_STOP * rate * np.minimum(depth / STOP_DEPTH, 1.0)
        return np.where(depth > 0.0, np.maximum(f, 0.0), 0.0)

    return np.where(x < 0.0, cushion(-x, -v), np.where(x > STROKE, -cushion(x - STROKE, v), 0.0))


def check_rates(r, step):
    """Central differences of pose and length against pose_dot and length_dot."""
    for value, rate in (("pose", "pose_dot"), ("length", "length_dot")):
        fd = (r[value][2:] - r[value][:-2]) / (2.0 * step)
        got = r[rate][1:-1]
        scale = np.abs(got).max(axis=0)
        # A real motion in every component, else the comparison proves nothing.
        assert (scale > 1e-3).all(), (rate, scale)
        err = np.abs(fd - got).max(axis=0)
        # Truncation of the central difference, h²/6 |x'''|, with x''' estimated from the
        # data itself; plus rounding of the difference.
        third = np.abs(np.diff(r[value], 3, axis=0)).max(axis=0) / step**3
        bound = step**2 / 6.0 * third * 1.5 + 1e-12 / step
        assert (err <= bound + 1e-4 * scale).all(), (rate, err, bound, scale)


def check_force(r, expect_stop=False):
    x = r["length"] - (L0 - STROKE / 2)
    v = r["length_dot"]
    stop = end_stop(x, v)
    expected = A1 * r["pA"] - A2 * r["pB"] - stribeck(v) + stop
    err = np.abs(r["force"] - expected)
    # Forces of kN from pressures of MPa: relative rounding only.
    assert err.max() <= 1e-9 * np.abs(A1 * r["pA"]).max(), err.max()
    # The friction term is exercised (the leg moves), and so is the stop where expected.
    assert np.abs(stribeck(v)).max() > 100.0
    if expect_stop:
        assert np.abs(stop).max() > 1e3, np.abs(stop).max()


U_CONST = [0.6, -0.4, 0.8, -0.2, 0.5, -0.7]


def test_constant_command_rates_and_forces(plant):
    step = 1e-4
    r = run(plant, lambda t: U_CONST, 0.1, step)
    # It moves: the legs follow their command's sign.
    dl = r["length"][-1] - r["length"][0]
    assert (np.sign(dl) == np.sign(U_CONST)).all(), dl
    check_rates(r, step)
    check_force(r)


def test_sinusoidal_command_rates_and_forces(plant):
    step = 1e-4
    amp = [1.5, 1.0, 2.0, 1.2, 0.8, 1.8]

    def command(t):
        return [a * math.sin(2 * math.pi * 8.0 * t + 0.9 * k) for k, a in enumerate(amp)]

    r = run(plant, command, 0.2, step)
    check_rates(r, step)
    check_force(r)
    # Both directions of motion on every leg.
    assert (r["length_dot"].max(axis=0) > 0).all() and (r["length_dot"].min(axis=0) < 0).all()


def test_driven_into_the_end_stops_the_cushion_term_is_in_the_force(plant):
    # +8 V on every leg: pure heave until the pistons hit their extended end (≈ 0.4 m/s,
    # 0.37 m to go); the cushion then holds them a fraction of a mm beyond S.
    r = run(plant, lambda t: [8.0] * 6, 1.3, 1e-3)
    x = r["length"] - (L0 - STROKE / 2)
    assert (x.max(axis=0) > STROKE).all(), x.max(axis=0)
    assert (x.max(axis=0) < STROKE + 5e-3).all(), x.max(axis=0)
    check_force(r, expect_stop=True)
