"""What the master's FMI calls cost, for the report's runtime section: the bare cost of
one call through ctypes (`call_floor`) and the same Gauss–Seidel loop written with
fmpy's own ``FMU2Slave`` methods (`fmpy_api_loop`)."""

from __future__ import annotations

import ctypes
import time as _time
from ctypes import c_size_t, c_uint, c_void_p

import numpy as np

from .instance import Instance
from .ssp import System

def call_floor(system: System, component: str | None = None, n: int = 100_000) -> dict:
    """The bare cost of one FMI call through ctypes from Python, on the cheapest calls an
    FMU has: fmi2GetReal of zero values and fmi2DoStep of a trivial FMU (the first
    component without inputs, e.g. Trajectory). Returns seconds per call."""
    name = component or next(n_ for n_, c in system.components.items()
                             if not any(v.causality == "input" for v in c.model.modelVariables))
    inst = Instance(system.components[name], name)
    try:
        inst.slave.setupExperiment(startTime=0.0)
        inst.slave.enterInitializationMode()
        inst.slave.exitInitializationMode()
        vr = (c_uint * 1)(0)
        buf = np.zeros(1)
        addr = buf.ctypes.data
        f, c = inst.get_real, inst.c
        t0 = _time.perf_counter()
        for _ in range(n):
            f(c, vr, 0, addr)
        get0 = (_time.perf_counter() - t0) / n
        f = inst.do_step
        h = 1e-3
        t0 = _time.perf_counter()
        for k in range(n):
            f(c, k * h, h, 1)
        step = (_time.perf_counter() - t0) / n
        # Bare ctypes: a C function that does nothing useful (memcpy of 0 bytes), called
        # with the same kind of arguments: the cost of the Python -> C transition alone.
        libc = ctypes.CDLL(None)
        noop = libc.memcpy
        noop.argtypes = [c_void_p, c_void_p, c_size_t]
        noop.restype = c_void_p
        t0 = _time.perf_counter()
        for _ in range(n):
            noop(addr, addr, 0)
        bare = (_time.perf_counter() - t0) / n
        return {"component": name, "get_real_0": get0, "do_step": step, "ctypes_noop": bare}
    finally:
        inst.free()


def fmpy_api_loop(system: System, stop_time: float, parameters: dict | None = None, step: float = 1e-3) -> float:
    """The same Gauss–Seidel loop written with fmpy's own ``FMU2Slave`` methods
    (getReal / setReal / doStep with Python lists), for comparison: seconds per step.
    Nothing is recorded; it only answers what fmpy's convenience layer would cost."""
    comps = system.components
    insts = {n: Instance(c, n) for n, c in comps.items()}
    try:
        for n, inst in insts.items():
            values = {k: v for k, (typ, v) in inst.comp.parameters.items()}
            values.update((parameters or {}).get(n, {}))
            for name, value in values.items():
                inst.set_value(name, value)
            inst.slave.setupExperiment(startTime=0.0)
            inst.slave.enterInitializationMode()
            inst.slave.exitInitializationMode()
        non_ft = [n for n in comps if not insts[n].feedthrough]
        ft = [n for n in comps if insts[n].feedthrough]
        outs = {n: [] for n in comps}
        ins = {n: [] for n in comps}
        for k in system.connections:
            outs[k.start_element].append(comps[k.start_element].variables[k.start_connector].valueReference)
            ins[k.end_element].append((comps[k.end_element].variables[k.end_connector].valueReference,
                                       k.start_element, len(outs[k.start_element]) - 1))
        values = {}
        n_steps = int(round(stop_time / step))
        t0 = _time.perf_counter()
        for k in range(n_steps):
            t = k * step
            for n in non_ft:
                values[n] = insts[n].slave.getReal(outs[n])
            for n in ft + non_ft:
                if ins[n]:
                    insts[n].slave.setReal([vr for vr, _, _ in ins[n]], [values[s][i] for _, s, i in ins[n]])
                if n in ft:
                    values[n] = insts[n].slave.getReal(outs[n])
            for inst in insts.values():
                inst.slave.doStep(t, step)
        return (_time.perf_counter() - t0) / n_steps
    finally:
        for inst in insts.values():
            inst.free()

