"""The closed loop Trajectory → controller → StewartPlatform under two real masters.

Without the packaged FMUs every test fails, naming the missing files and the setup
command (as the generic suite does, see conftest.py).

Tolerance of the libcosimpy comparison: libcosim steps Jacobi (every FMU steps from the
values exchanged at the previous communication point), our fmpy master Gauss–Seidel by
default (the controller sees the t_k measurement and reference before it commands
u(t_k)), so libcosim's loop carries one extra communication step (1 ms) of delay.
- The fmpy master in Jacobi order, on the same integer-nanosecond time grid, makes the
  same FMI calls with the same values as libcosim: the leg lengths agree to 1e-12 m
  (they are bit-identical on this machine).
- In Gauss–Seidel order they differ by the effect of that 1 ms: about one step of leg
  motion, 2π·3 Hz · 8.9 mm · 1 ms ≈ 0.17 mm for the 10 mm heave test; the bound is three
  times the largest one-step change of libcosim's own leg lengths.
"""

import math

import numpy as np
import pytest


from stewart_cosim.experiments import protocol  # noqa: E402
from stewart_cosim.cosim import ssp  # noqa: E402
from stewart_cosim.system import controllers, ssp_writer  # noqa: E402
from stewart_cosim.cosim.master import Master  # noqa: E402

FMU_DIR = ssp_writer.FMU_DIR
NEEDED = ["Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"]
pytestmark = pytest.mark.needs_fmus(*NEEDED)  # fails with the setup hint without them (conftest.py)

DURATION = 2.0  # 0.5 s fade-in, 0.5 s settling, 1 s window = 3 periods of 3 Hz


@pytest.fixture(scope="module")
def ssp_dir(tmp_path_factory):
    if not all((FMU_DIR / f"{n}.fmu").is_file() for n in NEEDED):
        return None  # each test fails with the setup hint (needs_fmus)
    d = tmp_path_factory.mktemp("ssp")
    for c in controllers.names():
        ssp_writer.build_ssp(c, out_dir=d)
    return d


def heave(system, order="gauss-seidel"):
    run = protocol.single(system.components["controller"].model.coSimulation.modelIdentifier, "heave", duration=DURATION)
    res = Master(system, 1e-3, order=order, record=protocol.RECORD,
                 parameters={"trajectory": run.trajectory_parameters()}).run(run.duration)
    (row,) = protocol.analyse(run, res, 10.0)
    return res, row


def test_aflc_lags_less_than_pdfc_in_heave_at_3_hz(ssp_dir):
    rows = {}
    for c in ("AFLC", "PDFC"):
        _, rows[c] = heave(ssp.load_system(ssp_dir / f"stewart_{c}.ssp"))
    print({c: (round(r["lag_deg"], 2), round(r["gain_db"], 3)) for c, r in rows.items()})
    for r in rows.values():
        assert math.isfinite(r["lag_deg"]) and math.isfinite(r["gain_db"])
    assert rows["AFLC"]["lag_deg"] < rows["PDFC"]["lag_deg"]


def slowest_loop_bound(f, k_p=20.0, n=0.0015 / 0.0031, omega_v=2 * math.pi * 80.0, zeta_v=0.7, dt=1e-3):
    """Tracking bound of the slowest velocity loop any of the three laws closes at `f` Hz.

    Each law has a P part K_p e (K_p = K_p1 = 20 /s) through the nominal A1/k_q; the plant's
    retracting flow gain is only √n of that nominal (extending) k_q, so the loop gain can be
    as low as K = K_p √n ≈ 13.9 /s. A first-order loop G = K/(s + K), behind the valve's
    phase (2 ζ_v ω/ω_v at ω << ω_v) and the zero-order hold's half sample, has the
    first-harmonic error |1 − G e^{−jδ}| and the lag atan(ω/K) + δ; feed-forward (AFLC, TFL)
    only reduces both. The RMS error of a sinusoid is amplitude · |1 − G| / √2 (10 %
    allowed for the harmonics of the asymmetric valve). Returns (error, lag in deg)."""
    w = 2 * math.pi * f
    k = k_p * math.sqrt(n)
    delta = 2 * zeta_v * w / omega_v + 0.5 * w * dt
    g = k / complex(k, w) * complex(math.cos(delta), -math.sin(delta))
    return abs(1 - g), math.degrees(math.atan2(w, k) + delta)


def test_the_same_wiring_drives_each_controller(ssp_dir):
    """One SSP, one wiring: only the controller component's source is swapped."""
    base = ssp_dir / "stewart_AFLC.ssp"
    for c in controllers.names():
        system = ssp.load_system(base, replace={"controller": str(FMU_DIR / f"{c}.fmu")})
        assert system.components["controller"].model.coSimulation.modelIdentifier == c
        res, row = heave(system)
        assert np.all(np.isfinite(res.data)), c
        # It tracks at least as well as the slowest loop any of the three closes (derived
        # in slowest_loop_bound): first-harmonic error (amplitude and phase in one number),
        # lag and RMS error within it. (The gain alone is not bounded above: TFL's is
        # +0.4 dB in this short 1 s window, the start transient's; 0.02 dB over 2 s.)
        err, lag = slowest_loop_bound(3.0)
        g = 10.0 ** (row["gain_db"] / 20.0)
        phi = math.radians(row["lag_deg"])
        assert abs(1.0 - g * complex(math.cos(phi), -math.sin(phi))) < err, (c, row, err)
        assert row["lag_deg"] < lag, (c, row, lag)
        print(c, f"harmonic error bound {err:.3f}, lag bound {lag:.1f} deg:",
              {k: round(row[k], 4) for k in ("gain_db", "lag_deg", "err_rms")})
        assert row["err_rms"] < 0.010 * err / math.sqrt(2.0) * 1.1, (c, row)
        lengths = res.block("platform", "length")
        assert np.ptp(lengths[-1000:], axis=0).min() > 5e-3, c  # every leg moves (~2·8.9 mm)


def _libcosim_lengths(path, n_steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(path), step_size=1_000_000)  # 1 ms in ns
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    plant = ex.slave_index_from_instance_name("platform")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(plant)}
    vrs = [refs[f"length[{i}]"] for i in range(1, 7)]
    out = np.empty((n_steps, 6))
    for k in range(n_steps):
        assert ex.step(), "libcosim step failed"
        out[k] = obs.last_real_values(plant, vrs)
    return out


@pytest.mark.parametrize("controller", ["PDFC", "AFLC", "TFL"])
def test_libcosimpy_runs_the_same_ssp_and_agrees_with_fmpy(tmp_path, controller):
    run = protocol.single(controller, "heave", duration=DURATION)
    path = ssp_writer.build_ssp(controller, out_dir=tmp_path, trajectory=run.trajectory_parameters())
    n = run.steps
    lc = _libcosim_lengths(path, n)  # row k-1: lengths at t_k
    system = ssp.load_system(path)  # the SSP's bindings already hold the heave test
    jac = Master(system, order="jacobi").run(DURATION).block("platform", "length")[1:]
    assert np.ptp(lc[-1000:, 0]) > 5e-3  # libcosim really moved the platform
    d_jac = np.max(np.abs(jac - lc))
    print(f"{controller}: max |fmpy Jacobi - libcosim| = {d_jac:.3g} m")
    # Same stepping order, same time grid (integer ns), same FMU calls: same numbers.
    assert d_jac < 1e-12
    if controller == "PDFC":
        # Gauss-Seidel removes libcosim's one step of delay: the legs differ by about
        # what one step of motion is (the well-damped baseline; a loop near its
        # stability limit is more sensitive to that delay, see the report).
        gs = Master(system, order="gauss-seidel").run(DURATION).block("platform", "length")[1:]
        one_step = np.max(np.abs(np.diff(lc, axis=0)))
        d_gs = np.max(np.abs(gs - lc))
        print(f"max |fmpy Gauss-Seidel - libcosim| = {d_gs:.3g} m, one step of motion {one_step:.3g} m")
        assert d_gs < 3 * one_step
