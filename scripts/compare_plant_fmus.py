"""Are two builds of StewartPlatform.fmu the same model, bit for bit?

Runs both FMUs through fmpy in the same scenarios and compares every Real variable
(outputs, continuous states and their derivatives) after every step as IEEE bit
patterns, for a change meant to leave the results alone (a faster output path, a
leaner FMI layer). Scenarios, 1 ms Co-Simulation steps: a closed leg-space loop
(u = 100 V/m (l_ref - l), l_ref a 5 mm sine per leg), with and without sensor noise;
open-loop sines 2-5 Hz; every valve at +u_max into the end stops (warnings); force mode;
an FMU state taken mid-run, serialized, restored and run again (must repeat itself),
and the old FMU's state loaded into the new one (must go on as the old one did); and
Model Exchange: derivatives and outputs at the states of an explicit Euler run.

    .venv/bin/python scripts/compare_plant_fmus.py OLD.fmu NEW.fmu

Prints one line per scenario and exits 1 on the first difference in any of them.
"""

from __future__ import annotations

import math
import shutil
import struct
import sys
import tempfile

import ctypes

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

DT = 1e-3
LEGS = range(1, 7)


class Plant:
    """One instance of one FMU, with every Real variable read per step."""

    def __init__(self, path: str, kind: str = "cs", reals: dict | None = None, integers: dict | None = None):
        self.md = read_model_description(path)
        self.dir = tempfile.mkdtemp(prefix="plant-")
        extract(path, self.dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.real_names = [v.name for v in self.md.modelVariables if v.type == "Real"]
        self.real_refs = [self.vr[n] for n in self.real_names]
        cls = FMU2Slave if kind == "cs" else FMU2Model
        ident = (self.md.coSimulation if kind == "cs" else self.md.modelExchange).modelIdentifier
        self.fmu = cls(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=ident, instanceName="p")
        # Every message the FMU logs, (status, text), to compare as well.
        self.log = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, category, message: self.log.append((status, message)))
        self.callbacks.allocateMemory = defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = defaultCallbacks.freeMemory
        self.fmu.instantiate(callbacks=self.callbacks)
        self.fmu.setupExperiment(startTime=0.0)
        for name, value in (reals or {}).items():
            self.fmu.setReal([self.vr[name]], [value])
        for name, value in (integers or {}).items():
            self.fmu.setInteger([self.vr[name]], [value])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        # What a driver remembers from its first step (the lengths at home, the static forces).
        self.memo = {}

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def all_bits(self):
        return [struct.pack("<d", x) for x in self.fmu.getReal(self.real_refs)]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


U = [f"u[{k}]" for k in LEGS]
LENGTH = [f"length[{k}]" for k in LEGS]
FORCE_CMD = [f"force_cmd[{k}]" for k in LEGS]


def closed_loop(plant: Plant, k: int):
    lengths = plant.get(LENGTH)
    if k == 0:
        plant.memo["home"] = lengths
    ref = [plant.memo["home"][i] + 5e-3 * math.sin(2 * math.pi * 1.5 * k * DT + i) for i in range(6)]
    plant.set(U, [100.0 * (r - l) for r, l in zip(ref, lengths)])


def sines(plant: Plant, k: int):
    plant.set(U, [2.0 * math.sin(2 * math.pi * (2.0 + 0.6 * i) * k * DT + i) for i in range(6)])


def slam(plant: Plant, k: int):
    plant.set(U, [10.0] * 6)


def force(plant: Plant, k: int):
    if k == 0:
        plant.memo["static"] = plant.get([f"force[{j}]" for j in LEGS])
    plant.set(FORCE_CMD, [f + 50.0 * math.cos(2 * math.pi * 5.0 * k * DT + i) for i, f in enumerate(plant.memo["static"])])


SCENARIOS = [
    ("closed loop", closed_loop, {}, {}, 1500),
    ("closed loop, sensor noise", closed_loop, {"sigma_length": 1e-5, "sigma_pressure": 1e4}, {"noise_seed": 7}, 1500),
    ("open-loop sines", sines, {}, {}, 1500),
    ("valves into the end stops", slam, {}, {}, 1000),
    ("force mode", force, {}, {"actuation": 1}, 1500),
]


def run_cs(path, drive, reals, integers, steps, state_at=None):
    """Every Real after every step and the FMU's log; with `state_at`, an FMU state
    taken there is serialized, restored at the end and the steps after it repeated."""
    p = Plant(path, "cs", reals, integers)
    rows, saved = [], None
    for k in range(steps):
        if k == state_at:
            saved = (p.fmu.serializeFMUstate(p.fmu.getFMUstate()), dict(p.memo))
        drive(p, k)
        p.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        rows.append(p.all_bits())
    repeat = resume(p, saved, drive, state_at, steps) if saved is not None else []
    names, log = p.real_names, p.log
    p.close()
    return names, rows, log, repeat, saved


def resume(p: Plant, saved, drive, start, steps):
    """Every Real after each step from `start` on, from the serialized FMU state `saved`."""
    p.fmu.setFMUstate(p.fmu.deSerializeFMUstate(saved[0]))
    p.memo = dict(saved[1])
    rows = []
    for k in range(start, steps):
        drive(p, k)
        p.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        rows.append(p.all_bits())
    return rows


def run_me(path, steps=300, h=2e-5):
    """Explicit Euler through the ME interface under constant valve commands."""
    p = Plant(path, "me", {f"u[{k}]": 0.5 * (-1) ** k for k in LEGS})
    p.fmu.enterEventMode()
    p.fmu.newDiscreteStates()
    p.fmu.enterContinuousTimeMode()
    n = len(p.md.derivatives)
    rows = []
    x, dx = (ctypes.c_double * n)(), (ctypes.c_double * n)()
    p.fmu.getContinuousStates(x, n)
    for k in range(steps):
        p.fmu.setTime(k * h)
        p.fmu.setContinuousStates(x, n)
        p.fmu.getDerivatives(dx, n)
        rows.append(p.all_bits())
        for i in range(n):
            x[i] += h * dx[i]
        p.fmu.completedIntegratorStep()
    names = p.real_names
    p.close()
    return names, rows


def first_difference(names, a, b):
    for k, (ra, rb) in enumerate(zip(a, b)):
        for name, x, y in zip(names, ra, rb):
            if x != y:
                return f"step {k + 1}: {name} {struct.unpack('<d', x)[0]!r} vs {struct.unpack('<d', y)[0]!r}"
    return None if len(a) == len(b) else f"{len(a)} vs {len(b)} steps"


def main(old: str, new: str) -> int:
    failed = False
    for title, drive, reals, integers, steps in SCENARIOS:
        state_at = steps // 2
        names, a, sa, _, old_state = run_cs(old, drive, reals, integers, steps, state_at)
        names_b, b, sb, repeat, _ = run_cs(new, drive, reals, integers, steps, state_at)
        assert names == names_b, "the two FMUs declare different variables"
        # Both logs include the repeated steps after the restored state.
        diff = first_difference(names, a, b) or (None if sa == sb else f"logs differ: {sa} vs {sb}")
        again = first_difference(names, b[state_at:], repeat)
        # The old FMU's state, loaded into the new one, goes on as the old one did.
        p = Plant(new, "cs", reals, integers)
        crossed = first_difference(names, a[state_at:], resume(p, old_state, drive, state_at, steps))
        p.close()
        print(f"{title}: {steps} steps x {len(names)} Reals: {'identical' if diff is None else 'DIFFERENT: ' + diff}"
              f" ({len(sb)} log messages); own FMU state restored at step {state_at}: "
              f"{'repeats bit for bit' if again is None else 'DIFFERENT: ' + again}; the old FMU's state in the new: "
              f"{'goes on bit for bit' if crossed is None else 'DIFFERENT: ' + crossed}")
        failed |= diff is not None or again is not None or crossed is not None
    names, a = run_me(old)
    _, b = run_me(new)
    diff = first_difference(names, a, b)
    print(f"Model Exchange, explicit Euler: {len(a)} evaluations x {len(names)} Reals: "
          f"{'identical' if diff is None else 'DIFFERENT: ' + diff}")
    failed |= diff is not None
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
