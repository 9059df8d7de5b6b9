"""An FMI 3.0 Co-Simulation FMU in the FMI 2.0 master (master.py, instance.py), e.g. a user's controller.

The master and the SSP files address every signal by its FMI 2.0 structured name
(``u[3]``) and one value reference per scalar. An FMI 3.0 FMU has arrays instead
(``u`` with ``<Dimension start="6"/>``, docs/INTERFACE.md "FMI 3.0"), so:

- `element_variables(model)`: its variables as the master sees them: every scalar as
  it is (Float64 read as Real), every element of a 1-D array as ``name[k]`` with a
  value reference of its own (`Element3`, numbered past the FMU's largest);
- `Instance3`: the master's `Instance` for it, on fmpy's ``FMU3Slave``: the same
  attributes and calls (get_real / set_real / do_step with the master's arguments),
  translating the element references into whole-array fmi3GetFloat64 / fmi3SetFloat64
  calls. Each call goes through Python here, slower than the FMI 2.0 path's bare
  ctypes calls, and exact.
"""

from __future__ import annotations

import ctypes
from ctypes import byref, c_double, c_uint
from dataclasses import dataclass

import numpy as np

from .errors import SimulationError, SSPError
from .unzip import unzipped

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal"]


def _status(f, *args) -> int:
    """The FMI status of a call through fmpy (which raises on an error status)."""
    from fmpy.fmi1 import FMICallException

    try:
        st = f(*args)
    except FMICallException as e:
        return int(getattr(e, "status", 3))
    return int(st or 0)


@dataclass
class Element3:
    """A scalar of an FMI 3.0 FMU under its FMI 2.0 name: a scalar variable, or element
    `index` of the array with value reference `array_vr` and `size` elements."""

    name: str
    valueReference: int
    causality: str
    variability: str
    type: str
    unit: str | None
    declaredType: object
    start: object
    min: object
    max: object
    description: str
    array_vr: int
    index: int = 0
    size: int = 1


def _start(v, k):
    if v.start is None:
        return None
    parts = str(v.start).split()
    return parts[k] if k < len(parts) else parts[-1]


def element_variables(model) -> dict:
    """{FMI 2.0 name: Element3} of an FMI 3.0 model description."""
    by_vr = {v.valueReference: v for v in model.modelVariables}
    next_vr = max(by_vr, default=0) + 1
    out = {}
    for v in model.modelVariables:
        typ = "Real" if v.type in ("Float64", "Float32") else v.type
        dims = getattr(v, "dimensions", None) or []
        if not dims:
            out[v.name] = Element3(v.name, v.valueReference, v.causality, v.variability, typ, v.unit,
                                   v.declaredType, v.start, v.min, v.max, v.description or "", v.valueReference)
            continue
        if len(dims) != 1:
            continue  # not addressable by x[k]
        d = dims[0]
        size = int(d.start) if d.start is not None else int(by_vr[d.valueReference].start)
        for k in range(size):
            name = f"{v.name}[{k + 1}]"
            out[name] = Element3(name, next_vr, v.causality, v.variability, typ, v.unit, v.declaredType,
                                 _start(v, k), v.min, v.max, v.description or "", v.valueReference, k, size)
            next_vr += 1
    return out


class Instance3:
    """instance.Instance for an FMI 3.0 Co-Simulation FMU (see the module's doc)."""

    def __init__(self, comp, instance_name: str):
        from fmpy.fmi3 import FMU3Slave


        self.comp = comp
        self.name = instance_name
        md = comp.model
        self.log: list = []

        def log_message(env, status, category, message):
            if len(self.log) < 1000:
                self.log.append((int(status), (category or b"").decode("utf-8", "replace"),
                                 (message or b"").decode("utf-8", "replace")))

        token = getattr(md, "instantiationToken", None) or md.guid
        self.slave = FMU3Slave(guid=token, unzipDirectory=unzipped(comp.fmu),
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance_name)
        self.slave.instantiate(loggingOn=False, logMessage=log_message)
        self.c = 0  # the master passes it back; the calls below use the slave's own handle
        self._v = comp.variables
        by_vr = {e.valueReference: e for e in comp.variables.values()}
        self._by_vr = by_vr
        # The current value of every Float64 array element, so that an array is always set whole.
        self._shadow = {}
        for e in comp.variables.values():
            if e.type == "Real" and e.size > 1:
                self._shadow.setdefault(e.array_vr, np.zeros(e.size))[e.index] = float(e.start or 0.0)
        self._plans: dict = {}
        self._t0 = 0.0
        self._t_end = None
        self.alive = True
        inputs = {x.name for x in md.modelVariables if x.causality == "input"}
        self.feedthrough = False
        for u in md.outputs:
            if u.dependencies is None:
                self.feedthrough = self.feedthrough or bool(inputs)
            elif any(d.name in inputs for d in u.dependencies):
                self.feedthrough = True

    # -- the master's calls ---------------------------------------------------------

    def _plan(self, vrs, n):
        key = (ctypes.addressof(vrs), n)
        plan = self._plans.get(key)
        if plan is None:
            elements = [self._by_vr[vrs[i]] for i in range(n)]
            arrays = list(dict.fromkeys(e.array_vr for e in elements))
            sizes = {a: next(e.size for e in elements if e.array_vr == a) for a in arrays}
            offsets, total = {}, 0
            for a in arrays:
                offsets[a] = total
                total += sizes[a]
            pick = np.array([offsets[e.array_vr] + e.index for e in elements], dtype=np.intp)
            plan = ((c_uint * len(arrays))(*arrays), len(arrays), total, pick, arrays, offsets, sizes)
            self._plans[key] = plan
        return plan

    def get_real(self, _c, vrs, n, address) -> int:
        avrs, na, total, pick, *_ = self._plan(vrs, n)
        buf = np.empty(total)
        st = _status(self.slave.fmi3GetFloat64, self.slave.component, avrs, na,
                     buf.ctypes.data_as(ctypes.POINTER(c_double)), total)
        out = np.ctypeslib.as_array((c_double * n).from_address(int(address)))
        out[:] = buf[pick]
        return st

    def set_real(self, _c, vrs, n, address) -> int:
        avrs, na, total, pick, arrays, offsets, sizes = self._plan(vrs, n)
        values = np.ctypeslib.as_array((c_double * n).from_address(int(address)))
        buf = np.concatenate([self._shadow.get(a, np.zeros(sizes[a])) for a in arrays])
        buf[pick] = values
        for a in arrays:
            if a in self._shadow:
                self._shadow[a][:] = buf[offsets[a]:offsets[a] + sizes[a]]
        return _status(self.slave.fmi3SetFloat64, self.slave.component, avrs, na,
                       buf.ctypes.data_as(ctypes.POINTER(c_double)), total)

    def do_step(self, _c, t, h, _no_set_prior) -> int:
        from fmpy.fmi3 import fmi3Boolean, fmi3Float64

        event, terminate, early, last = fmi3Boolean(), fmi3Boolean(), fmi3Boolean(), fmi3Float64()
        st = _status(self.slave.fmi3DoStep, self.slave.component, t, h, fmi3Boolean(True), byref(event),
                     byref(terminate), byref(early), byref(last))
        return st if not terminate.value else max(st, 3)

    def setup_experiment(self, _c, _tol_defined, _tol, t0, stop_defined, t_end) -> int:
        self._t0, self._t_end = t0, (t_end if stop_defined else None)
        return 0

    def enter_initialization_mode(self, _c) -> int:
        from fmpy.fmi3 import fmi3Boolean

        return _status(self.slave.fmi3EnterInitializationMode, self.slave.component, fmi3Boolean(False), 0.0,
                       self._t0, fmi3Boolean(self._t_end is not None), self._t_end or 0.0)

    def exit_initialization_mode(self, _c) -> int:
        return _status(self.slave.fmi3ExitInitializationMode, self.slave.component)

    def set_value(self, name: str, value):
        if name not in self._v:
            raise SSPError(f"component {self.comp.name!r} ({self.comp.fmu.name}) has no variable {name!r}")
        e = self._v[name]
        s, c = self.slave, self.slave.component
        if e.type == "Real":
            if e.size > 1:
                self._shadow[e.array_vr][e.index] = float(value)
                arr = self._shadow[e.array_vr]
                st = _status(s.fmi3SetFloat64, c, (c_uint * 1)(e.array_vr), 1, arr.ctypes.data_as(ctypes.POINTER(c_double)),
                                      e.size)
            else:
                st = _status(s.fmi3SetFloat64, c, (c_uint * 1)(e.array_vr), 1, (c_double * 1)(float(value)), 1)
        elif e.type in ("Int32", "Enumeration"):
            st = _status(s.fmi3SetInt32, c, (c_uint * 1)(e.array_vr), 1, (ctypes.c_int32 * 1)(int(value)), 1)
        elif e.type == "Int64":
            st = _status(s.fmi3SetInt64, c, (c_uint * 1)(e.array_vr), 1, (ctypes.c_int64 * 1)(int(value)), 1)
        elif e.type == "Boolean":
            st = _status(s.fmi3SetBoolean, c, (c_uint * 1)(e.array_vr), 1, (ctypes.c_bool * 1)(bool(value)), 1)
        else:
            raise SSPError(f"{self.comp.name}.{name}: cannot set an FMI 3.0 {e.type}")
        if st > 1:
            self.fail(f"setting {name} = {value!r}", st)

    def messages(self, min_status=1) -> str:
        return "; ".join(f"[{STATUS[s] if s < 5 else s}] {m}" for s, c, m in self.log if s >= min_status)

    def fail(self, what: str, status: int | None = None):
        st = f" returned {STATUS[status] if status is not None and status < 5 else status}" if status is not None else ""
        msgs = self.messages()
        raise SimulationError(f"{self.comp.name} ({self.comp.fmu.name}): {what}{st}" + (f": {msgs}" if msgs else ""))

    def call(self, what: str, st: int):
        if st > 1:
            self.fail(what, st)

    def terminate(self):
        self.slave.fmi3Terminate(self.slave.component)

    def free(self):
        if self.alive:
            self.alive = False
            try:
                self.slave.fmi3FreeInstance(self.slave.component)
                self.slave.freeLibrary()
            except Exception:
                pass
