"""fmusim, the FMI standard's own importer (the Reference FMUs'; ``../shared/tools/fmusim``),
on every FMU of the project: FMI 2.0 and 3.0, Co-Simulation, and Model Exchange (CVode)
where the FMU offers it; the loops ``StewartLoop_<CTRL>`` with start values, which fmusim
sets after instantiation and *before* ``fmi2SetupExperiment`` (FMI 3.0: before
``fmi3EnterInitializationMode``). Each run: rc 0, no warning or error line with logging on
at level warning, finite output, and every output equal to fmpy's run of the same FMU with
the same start values (which fmpy sets after SetupExperiment): to 1e-12 (relative, and
absolute below 1) in Co-Simulation, where both run the FMU's own code on the same grid. In
Model Exchange each importer integrates with its own CVode settings: the heave to 1e-9 m,
every output to 1e-3 (the plant at rest: pressures part by ≈ 8 Pa of 2.7e5, the leg forces
by 0.1 N of 430).

Also, through fmpy's FMI API, the loops' start values in each window the standard allows
(after instantiation, after SetupExperiment, in Initialization Mode) and a tunable
parameter in Step Mode.

Skipped, saying so, where ``../shared/tools/fmusim`` is absent. ``python
tests/python/interop/test_fmusim.py`` (from the repository) prints the table of these runs.
"""

from __future__ import annotations

import csv
import pathlib
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

if __name__ == "__main__":  # run as a script: the suite's helpers are one folder up
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import fmu_harness  # noqa: E402

REPO = fmu_harness.REPO
FMUSIM = REPO.parent / "shared" / "tools" / "fmusim" / "fmusim"
STOP, STEP = 1.0, 1e-3
# Both differ from the loops' defaults (10 mm, 0.5 s): lost start values show.
LOOP_START = {"trajectory.amplitude[3]": 0.02, "trajectory.ramp_time": 0.25}
CS_TOLERANCE, ME_TOLERANCE, ME_HEAVE = 1e-12, 1e-3, 1e-9


def cases():
    """(FMI version, FMU name, interface type) of every FMU the packager describes."""
    out = []
    for version, folder in (("2.0", REPO / "modelDescription"), ("3.0", REPO / "modelDescription" / "fmi3")):
        for xml in sorted(folder.glob("*.xml")):
            root = ET.parse(xml).getroot()
            out.append((version, xml.stem, "cs"))
            if root.find("ModelExchange") is not None:
                out.append((version, xml.stem, "me"))
    return out


def fmu_path(version, name):
    return REPO / "target" / ("fmu" if version == "2.0" else "fmu3") / f"{name}.fmu"


def start_values(name):
    return dict(LOOP_START) if name.startswith("StewartLoop_") else {}


def read_fmusim_csv(path):
    """fmusim's CSV as {column: (rows, n) array}: FMI 3.0 arrays are space-separated cells."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {h: np.array([[float(x) for x in r[j].split()] for r in body]) for j, h in enumerate(header)}


def run_fmusim(version, name, interface, tmp):
    fmu = fmu_path(version, name)
    out = pathlib.Path(tmp) / f"{name}_{version}_{interface}.csv"
    cmd = [str(FMUSIM), "--interface-type", interface, "--stop-time", repr(STOP), "--output-interval", repr(STEP),
           "--logging-on", "--log-level", "warning", "--output-file", str(out)]
    if interface == "me":
        cmd += ["--solver", "cvode"]
    for k, v in start_values(name).items():
        cmd += ["--start-value", k, repr(v)]
    done = subprocess.run(cmd + [str(fmu)], capture_output=True, text=True, timeout=300, cwd=tmp)
    return done, (read_fmusim_csv(out) if out.is_file() else None)


def run_fmpy(version, name, interface):
    from fmpy import simulate_fmu

    kind = "CoSimulation" if interface == "cs" else "ModelExchange"
    extra = {"solver": "CVode"} if interface == "me" else {}
    r = simulate_fmu(str(fmu_path(version, name)), stop_time=STOP, output_interval=STEP, fmi_type=kind,
                     start_values=start_values(name), **extra)
    return {n: np.asarray(r[n], dtype=float).reshape(len(r), -1) for n in r.dtype.names}


def compare(version, name, interface, tmp):
    """fmusim's run and fmpy's: (fmusim's process, worst difference, heave difference, rows)."""
    done, sim = run_fmusim(version, name, interface, tmp)
    ref = run_fmpy(version, name, interface)
    worst, heave = 0.0, None
    if sim is not None:
        for column, values in sim.items():
            if column == "time" or column not in ref or values.shape != ref[column].shape:
                continue
            d = np.abs(values - ref[column]) / np.maximum(1.0, np.abs(ref[column]))
            worst = max(worst, float(d.max()))
        for key, j in (("pose[3]", 0), ("pose", 2)):
            if key in sim and key in ref:
                heave = float(np.abs(sim[key][:, j] - ref[key][:, j]).max())
                break
    return done, sim, ref, worst, heave


def problems(done):
    return [ln for ln in (done.stdout + done.stderr).splitlines() if re.search(r"warning|error|fatal", ln, re.I)]


@pytest.fixture(scope="module")
def fmusim():
    if not FMUSIM.is_file():
        pytest.skip(f"{FMUSIM} is absent: the fmusim runs need ../shared/tools/fmusim beside the repository")
    return FMUSIM


@pytest.mark.parametrize("version,name,interface", cases(), ids=lambda x: str(x))
def test_fmusim_runs_the_fmu_clean_and_equal_to_fmpy(fmusim, version, name, interface, tmp_path):
    if not fmu_path(version, name).is_file():
        pytest.fail(f"{fmu_path(version, name)} is not packaged: run `bash scripts/setup.sh`")
    done, sim, ref, worst, heave = compare(version, name, interface, tmp_path)
    assert done.returncode == 0, (done.stdout + done.stderr)[-2000:]
    assert not problems(done), problems(done)[:10]
    assert sim is not None and len(sim["time"]) == round(STOP / STEP) + 1
    outputs = [c for c in sim if c != "time"]
    assert outputs and all(np.isfinite(sim[c]).all() for c in outputs)
    compared = [c for c in outputs if c in ref and sim[c].shape == ref[c].shape]
    assert compared == outputs, f"fmusim and fmpy record different outputs: {outputs} / {list(ref)}"
    assert worst <= (CS_TOLERANCE if interface == "cs" else ME_TOLERANCE), worst
    if interface == "me":
        assert heave is not None and heave <= ME_HEAVE
    if name.startswith("StewartLoop_"):
        assert heave is not None and heave <= 1e-12
        # The start values took effect: the heave reaches the larger amplitude.
        z = sim["pose[3]"][:, 0]
        assert np.ptp(z[int(0.6 / STEP):]) > 1.4 * 0.01, "the start value amplitude[3] = 20 mm was lost"


# ------------------------------------------- start values in every window, through fmpy


def loop_heave(version, ctrl, window, starts=LOOP_START, tune_at=None):
    """Heave of the loop FMU with `starts` set in `window` ("instantiated", "setup" (FMI 2.0),
    "initialization"); `tune_at`: (time, name, value) of a tunable parameter set in Step Mode."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    fmu = fmu_path(version, f"StewartLoop_{ctrl}")
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(fmu))
    slave = (FMU2Slave if version == "2.0" else FMU3Slave)(
        guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="loop")
    set_real = slave.setReal if version == "2.0" else slave.setFloat64
    get_real = slave.getReal if version == "2.0" else slave.getFloat64

    def put():
        set_real([vr[k] for k in starts], list(starts.values()))

    slave.instantiate()
    try:
        if window == "instantiated":
            put()
        if version == "2.0":
            slave.setupExperiment(startTime=0.0)
            if window == "setup":
                put()
            slave.enterInitializationMode()
        else:
            slave.enterInitializationMode(startTime=0.0)
        if window == "initialization":
            put()
        slave.exitInitializationMode()
        z = [get_real([vr["pose[3]"]])[0]]
        n = round(STOP / STEP)
        for k in range(n):
            if tune_at is not None and k == round(tune_at[0] / STEP):
                set_real([vr[tune_at[1]]], [tune_at[2]])
            slave.doStep(k * STEP, STEP)
            z.append(get_real([vr["pose[3]"]])[0])
        slave.terminate()
    finally:
        slave.freeInstance()
    return np.array(z)


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_loop_reads_start_values_in_every_window_alike_and_as_fmusim(fmusim, version, tmp_path):
    windows = ["instantiated", "setup", "initialization"] if version == "2.0" else ["instantiated", "initialization"]
    runs = {w: loop_heave(version, "PDFC", w) for w in windows}
    first = runs[windows[0]]
    for w in windows[1:]:
        assert np.array_equal(runs[w], first), f"{w}: {np.abs(runs[w] - first).max()}"
    defaults = loop_heave(version, "PDFC", "instantiated", starts={})
    assert np.ptp(first[600:]) > 1.4 * np.ptp(defaults[600:])
    done, sim = run_fmusim(version, "StewartLoop_PDFC", "cs", tmp_path)
    assert done.returncode == 0
    assert np.abs(sim["pose[3]"][:, 0] - first).max() <= 1e-12


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_a_tunable_loop_parameter_set_in_step_mode_acts_from_then_on(version):
    plain = loop_heave(version, "AFLC", "instantiated")
    tuned = loop_heave(version, "AFLC", "instantiated", tune_at=(0.5, "aflc.K_p1", 40.0))
    k = round(0.5 / STEP)
    assert np.array_equal(tuned[:k + 1], plain[:k + 1])
    assert np.abs(tuned[k + 50:] - plain[k + 50:]).max() > 1e-6


if __name__ == "__main__":
    import tempfile

    print("| FMI | FMU | type | rc | warning/error lines | outputs finite | max diff vs fmpy (rel.) | heave diff [m] |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(dir=REPO / "target") as tmp:
        for version, name, interface in cases():
            done, sim, ref, worst, heave = compare(version, name, interface, tmp)
            finite = sim is not None and all(np.isfinite(v).all() for v in sim.values())
            print(f"| {version} | {name} | {interface} | {done.returncode} | {len(problems(done))} | {finite} | "
                  f"{worst:.1e} | {'' if heave is None else f'{heave:.1e}'} |")
    sys.exit(0)
