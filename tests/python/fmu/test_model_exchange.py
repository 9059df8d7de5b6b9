"""StewartPlatform as FMI 2.0 Model Exchange: fmpy's CVode against the FMU's own integrator.

The same FMU, once through its Co-Simulation interface (the FMU's Dormand-Prince 5(4)
inside fmi2DoStep, 1 ms steps) and once through its Model Exchange interface (fmpy's
CVode, BDF with a dense Newton solver, relative tolerance 1e-9, absolute tolerance
1e-9 x each state's nominal): two independent integrators of the same 37 states.
Required: leg lengths within 1 um and chamber pressures within 0.1 % over 1 s,

- with constant valve commands (fmpy's simulate_fmu, both interface types), and
- on the roll test (5 deg, 1.5 Hz, faded in) under a proportional loop in leg space,
  u = K (l_ref - l) sampled every 1 ms, l_ref from the PDFC FMU's inverse kinematics
  of the Trajectory FMU's pose: the CS run steps the plant, the ME run restarts CVode
  at each sample (the command is piecewise constant, a discontinuity CVode must not
  step across).

Then ``fmpy validate`` on the packaged FMU (the Compliance Checker's ``-k me`` run is in
test_third_party_masters.py, with its other runs).
The figures are printed (``pytest -s``) for the report.
"""

from __future__ import annotations

import numpy as np
import pytest

import fmu_harness as h

PLANT = h.FMU_DIR / "StewartPlatform.fmu"
LEGS = range(1, 7)
LENGTHS = [f"length[{k}]" for k in LEGS]
PRESSURES = [f"{p}[{k}]" for p in ("pA", "pB") for k in LEGS]
DT = 1e-3
STOP = 1.0
ROLL_GAIN = 100.0  # V/m, as the plant's own roll test (src/physics/plant/tests.rs)
TOLERANCE = 1e-9


def worst(cs: dict, me: dict) -> tuple[float, float]:
    """Worst leg-length difference (m) and worst relative chamber-pressure difference."""
    dl = max(np.max(np.abs(np.asarray(cs[n]) - np.asarray(me[n]))) for n in LENGTHS)
    dp = max(np.max(np.abs(np.asarray(cs[n]) - np.asarray(me[n])) / np.abs(np.asarray(cs[n]))) for n in PRESSURES)
    return float(dl), float(dp)


@pytest.fixture(scope="module")
def plant():
    h.require_fmus("StewartPlatform")
    return PLANT


def test_model_exchange_equals_co_simulation_under_constant_valve_commands(plant):
    from fmpy import simulate_fmu

    commands = dict(zip((f"u[{k}]" for k in LEGS), [1.0, -0.5, 0.3, 0.8, -1.0, 0.2]))
    common = dict(stop_time=STOP, output_interval=DT, start_values=commands, output=LENGTHS + PRESSURES)
    cs = simulate_fmu(str(plant), step_size=DT, **common)
    me = simulate_fmu(str(plant), fmi_type="ModelExchange", solver="CVode", relative_tolerance=TOLERANCE, **common)
    assert len(cs) == len(me) == round(STOP / DT) + 1
    assert np.allclose(cs["time"], me["time"], rtol=0, atol=1e-12)
    # The valves moved the legs: a comparison of two resting plants would prove nothing.
    travel = max(abs(cs[n][-1] - cs[n][0]) for n in LENGTHS)
    assert travel > 1e-2, travel
    dl, dp = worst(cs, me)
    print(f"\nconstant valve commands, 1 s: max |dl| = {dl:.3e} m, max |dp|/p = {dp:.3e} (travel {travel:.4f} m)")
    assert dl <= 1e-6
    assert dp <= 1e-3


def roll_reference() -> np.ndarray:
    """l_ref(t_k), k = 0..STOP/DT: PDFC's inverse kinematics of Trajectory's roll pose."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    def slave(name, **reals):
        path = h.FMU_DIR / f"{name}.fmu"
        md = read_model_description(str(path))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=name, instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setReal([vr[n] for n in reals], list(reals.values()))
        s.enterInitializationMode()
        s.exitInitializationMode()
        return s, vr

    trajectory, tvr = slave("Trajectory", **{"amplitude[4]": np.radians(5.0), "frequency[4]": 1.5})
    pdfc, pvr = slave("PDFC")
    pose = [tvr[f"pose_ref[{k}]"] for k in LEGS]
    out = []
    n = round(STOP / DT)
    for k in range(n + 1):
        pdfc.setReal([pvr[f"pose_ref[{j}]"] for j in LEGS], trajectory.getReal(pose))
        out.append(pdfc.getReal([pvr[f"length_ref[{j}]"] for j in LEGS]))
        if k < n:
            trajectory.doStep(k * DT, DT)
            pdfc.doStep(k * DT, DT)
    for s in (trajectory, pdfc):
        s.terminate()
        s.freeInstance()
    return np.array(out)


def roll_cs(plant, l_ref) -> dict:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(plant))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(plant)), modelIdentifier="StewartPlatform", instanceName="cs")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    rec = {n: [] for n in LENGTHS + PRESSURES}
    u_vr = [vr[f"u[{k}]"] for k in LEGS]
    for k in range(len(l_ref)):
        values = s.getReal([vr[n] for n in LENGTHS + PRESSURES])
        for n, x in zip(LENGTHS + PRESSURES, values):
            rec[n].append(x)
        if k == len(l_ref) - 1:
            break
        s.setReal(u_vr, list(ROLL_GAIN * (l_ref[k] - np.array(values[:6]))))
        s.doStep(k * DT, DT)  # fmpy raises on a status worse than Warning
    s.terminate()
    s.freeInstance()
    return rec


def roll_me(plant, l_ref) -> tuple[dict, int]:
    """The same loop through Model Exchange: fmpy's CVode between the samples."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model
    from fmpy.sundials import CVodeSolver

    md = read_model_description(str(plant))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    m = FMU2Model(guid=md.guid, unzipDirectory=extract(str(plant)), modelIdentifier="StewartPlatform", instanceName="me")
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    info = m.newDiscreteStates()
    assert not info[0], "the plant has no discrete states to iterate"
    m.enterContinuousTimeMode()
    nx = md.numberOfContinuousStates
    solver = CVodeSolver(nx=nx, nz=0, get_x=m.getContinuousStates, set_x=m.setContinuousStates,
                         get_dx=m.getDerivatives, get_z=m.getEventIndicators,
                         get_nominals=m.getNominalsOfContinuousStates, set_time=m.setTime, input=None,
                         startTime=0.0, maxStep=DT, relativeTolerance=TOLERANCE, maxNumSteps=100_000)
    rec = {n: [] for n in LENGTHS + PRESSURES}
    u_vr = [vr[f"u[{k}]"] for k in LEGS]
    time = 0.0
    for k in range(len(l_ref)):
        values = m.getReal([vr[n] for n in LENGTHS + PRESSURES])
        for n, x in zip(LENGTHS + PRESSURES, values):
            rec[n].append(x)
        if k == len(l_ref) - 1:
            break
        m.setReal(u_vr, list(ROLL_GAIN * (l_ref[k] - np.array(values[:6]))))
        solver.reset(time)  # the command jumped: restart the multistep method
        _, _, time = solver.step(time, (k + 1) * DT)
        m.setTime(time)
        enter_event, terminate = m.completedIntegratorStep()
        assert not enter_event and not terminate
    m.terminate()
    m.freeInstance()
    return rec, nx


def test_model_exchange_equals_co_simulation_on_the_roll_test_under_a_p_loop(plant):
    h.require_fmus("Trajectory", "PDFC")
    l_ref = roll_reference()
    # The reference rolls: the legs' commanded lengths move by millimetres.
    assert np.ptp(l_ref[:, 0]) > 1e-3
    cs = roll_cs(plant, l_ref)
    me, nx = roll_me(plant, l_ref)
    assert nx == 37
    # The loop drove the legs (a slow P loop: K k_q/A1 = 7.4 1/s against the 9.4 rad/s
    # drive, so it lags, which does not matter here: both runs close the same loop).
    travel = max(np.ptp(cs[f"length[{k}]"]) for k in LEGS)
    assert travel > 1e-2, travel
    dl, dp = worst(cs, me)
    print(f"\nroll test under a P loop, 1 s: max |dl| = {dl:.3e} m, max |dp|/p = {dp:.3e} (leg travel {travel:.4f} m)")
    assert dl <= 1e-6
    assert dp <= 1e-3


def test_fmpy_validates_the_description_with_both_interfaces(plant):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(plant)) == []
    md = read_model_description(str(plant))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "StewartPlatform"
    assert md.numberOfContinuousStates == 37 and md.numberOfEventIndicators == 0
    assert len(md.derivatives) == 37
    states = [d.variable.derivative for d in md.derivatives]
    assert all(s is not None and s.nominal is not None for s in states)
    assert {s.name for s in states} >= {"state.quaternion[1]", "state.leg[6].pB"}


def test_a_co_simulation_only_fmu_refuses_model_exchange_with_a_message(tmp_path):
    h.require_fmus("AFLC")
    from fmpy.fmi2 import FMU2Model

    info = h.load_info(h.FMU_DIR / "AFLC.fmu", tmp_path)
    info.model_identifier, info.guid = "AFLC", info.md.guid
    assert info.md.modelExchange is None
    callbacks, _, log = h.make_callbacks()
    m = FMU2Model(guid=info.guid, unzipDirectory=info.unzipdir, modelIdentifier="AFLC", instanceName="me")
    with pytest.raises(Exception):
        m.instantiate(callbacks=callbacks)  # fmpy raises on a NULL component
    assert any(r.status == h.ERROR and "Model Exchange is not provided" in r.message for r in log), log
