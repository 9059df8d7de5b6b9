"""A fixed-step FMI 2.0 co-simulation master on ``fmpy.fmi2.FMU2Slave``.

fmpy loads each FMU and instantiates it (``FMU2Slave``); the stepping loop then calls the
FMU's own ``fmi2GetReal`` / ``fmi2SetReal`` / ``fmi2DoStep`` through ctypes prototypes made
once per instance, with value-reference arrays made once and the values read and
written in place, in one preallocated numpy matrix (the *bus*: row k holds every
recorded or connected output at t_k). fmpy's Python wrappers cost ~4 µs per
set+step+get; the bare calls ~2 µs (MASTERS.md).

Stepping order (``order="gauss-seidel"``, the default). At each communication point t_k:

1. read the outputs of the components without direct feedthrough (Trajectory: the
   reference at t_k; StewartPlatform: lengths and pressures at t_k);
2. for each component with direct feedthrough (the controller), in the order of their
   connections: set its inputs, read its outputs (``u(t_k)`` from the t_k measurements);
3. set the inputs of the components without feedthrough (the plant's ``u``);
4. ``fmi2DoStep(t_k, h)`` on every component.

So the controller's command at t_k uses the measurement at t_k: no delay beyond the
zero-order hold of ``u`` over [t_k, t_k + h] (an ideal sampled controller with no
computation time). The plant's outputs do not depend on its inputs, so reading them
first is exact.

``order="jacobi"`` is what fmpy's ``simulate_ssp`` and libcosim do: every component
steps from values exchanged at the previous communication point; outputs are read
after the step, before the new inputs are set. The controller's output read at t_k
then still reflects its inputs of t_{k-1}, so the command that reaches the plant over
[t_k, t_k+h] comes from the measurement and reference at t_{k-1}: one step (1 ms) of
extra delay on the loop. Component order does not matter in Jacobi. On the same time
grid this is bit for bit the plain loop (read every output at t_k, set every input, step
every FMU; tests/python/test_third_party_masters.py). TFL under Jacobi stepping is
ill-conditioned (the extra delay drives its loop into valve saturation): masters whose
time grids differ by an ulp (k·h in double, t += h) part by tenths of a millimetre on
TFL; PDFC by 1e-16 m; AFLC by a blip of 4e-11 m (0.145 s into the heave test) that decays
to 1e-16 m.

Initialization: parameters (the SSP's ParameterBindings, then the caller's overrides)
are set in the Instantiated state; in Initialization Mode the values are propagated
along the connections (one Gauss–Seidel pass; for Jacobi the three Jacobi
iterations libcosim makes); then every component leaves Initialization Mode at t0.
"""

from __future__ import annotations

import atexit
import ctypes
import itertools
import pathlib
import shutil
import tempfile
import time as _time
from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p
from dataclasses import dataclass

import numpy as np
from fmpy import calloc, extract, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

from .ssp import SSPError, System

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


class SimulationError(RuntimeError):
    pass


# ------------------------------------------------------------------ logging callbacks

_LOGS: dict[int, list] = {}
_env_ids = itertools.count(1000001)


def _dispatch(env, instance_name, status, category, message):
    log = _LOGS.get(env)
    if log is not None and len(log) < 1000:
        log.append(
            (
                int(status),
                (category or b"").decode("utf-8", "replace"),
                (message or b"").decode("utf-8", "replace"),
            )
        )


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)
_ALIVE: list = []  # the FMU may keep the callbacks' address until it is freed


def _callbacks():
    env = next(_env_ids)
    cb = fmi2CallbackFunctions()
    cb.logger = _LOGGER
    cb.allocateMemory = _ALLOCATE
    cb.freeMemory = _FREE
    cb.componentEnvironment = env
    addLoggerProxy(byref(cb))
    _ALIVE.append(cb)
    log: list = []
    _LOGS[env] = log
    return cb, log


# --------------------------------------------------------------------- FMU extraction

_UNZIPPED: dict = {}
_UNZIP_ROOT: list = []


def unzipped(fmu: pathlib.Path) -> str:
    fmu = pathlib.Path(fmu).resolve()
    key = (str(fmu), fmu.stat().st_mtime_ns)
    if key not in _UNZIPPED:
        if not _UNZIP_ROOT:
            _UNZIP_ROOT.append(tempfile.mkdtemp(prefix="stewart_fmus_"))
        d = pathlib.Path(_UNZIP_ROOT[0]) / f"{fmu.stem}_{len(_UNZIPPED)}"
        extract(str(fmu), unzipdir=str(d))
        _UNZIPPED[key] = str(d)
    return _UNZIPPED[key]


def _remove_unzip_root():
    for d in _UNZIP_ROOT:
        shutil.rmtree(d, ignore_errors=True)
    _UNZIP_ROOT.clear()
    _UNZIPPED.clear()


def cleanup():
    release_libraries()
    _remove_unzip_root()


# Removed at exit even where nobody calls cleanup() (a test run, a script).
atexit.register(_remove_unzip_root)


# ------------------------------------------------------------ libraries kept loaded
#
# fmpy's FMU2Slave loads the FMU's shared library when it is made and unloads it in
# freeInstance, so a sweep of N runs would load and unload every library N times (and
# pay, each time, the library's start-up, fmpy's ~40 ctypes prototypes and whatever
# the FMU keeps per loaded library). Instead a freed slave goes back to a pool, its
# library still loaded; the next run of the same FMU instantiates on it again
# (fmi2FreeInstance, then fmi2Instantiate: FMI 2.0 allows any number of instances of a
# loaded library over its life). `release_libraries()` unloads them (cleanup() does).

KEEP_LIBRARIES_LOADED = True
_POOL: dict[tuple, list] = {}


def _slave(unzip_dir: str, guid: str, model_identifier: str, instance_name: str) -> FMU2Slave:
    key = (unzip_dir, guid, model_identifier)
    free = _POOL.get(key)
    if KEEP_LIBRARIES_LOADED and free:
        slave = free.pop()
        slave.instanceName = instance_name
        return slave
    return FMU2Slave(guid=guid, unzipDirectory=unzip_dir, modelIdentifier=model_identifier, instanceName=instance_name)


def _release(slave: FMU2Slave):
    """Free the instance; keep its library loaded for the next run (or unload it)."""
    slave.fmi2FreeInstance(slave.component)
    slave.component = None
    if KEEP_LIBRARIES_LOADED:
        _POOL.setdefault((slave.unzipDirectory, slave.guid, slave.modelIdentifier), []).append(slave)
    else:
        slave.freeLibrary()


def release_libraries():
    """Unload every library kept loaded between runs."""
    for slaves in _POOL.values():
        for slave in slaves:
            slave.freeLibrary()
    _POOL.clear()


def loaded_libraries() -> int:
    """How many FMU libraries the pool holds loaded now (one per FMU and concurrent use)."""
    return sum(len(v) for v in _POOL.values())


# ------------------------------------------------------------------------- instances


def _raw(dll, name, argtypes):
    """A private ctypes prototype of one FMI function (fmpy's own keeps its checks)."""
    f = type(dll.fmi2DoStep)((name, dll))
    f.argtypes = argtypes
    f.restype = c_int
    return f


def make_instance(comp, instance_name: str):
    """The instance of one component: FMI 2.0 here, FMI 3.0 through fmi3_adapter.py."""
    if str(comp.model.fmiVersion).startswith("3."):
        from .fmi3_adapter import Instance3

        return Instance3(comp, instance_name)
    return Instance(comp, instance_name)


class Instance:
    def __init__(self, comp, instance_name: str):
        self.comp = comp
        self.name = instance_name
        md = comp.model
        self.slave = _slave(unzipped(comp.fmu), md.guid, md.coSimulation.modelIdentifier, instance_name)
        self.callbacks, self.log = _callbacks()
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=False)
        self.c = self.slave.component if isinstance(self.slave.component, int) else self.slave.component.value
        dll = self.slave.dll
        vp = c_void_p
        self.get_real = _raw(dll, "fmi2GetReal", [vp, vp, c_size_t, vp])
        self.set_real = _raw(dll, "fmi2SetReal", [vp, vp, c_size_t, vp])
        self.do_step = _raw(dll, "fmi2DoStep", [vp, c_double, c_double, c_int])
        # Return the status (fmpy's methods raise without the FMU's message): `call` names both.
        self.setup_experiment = _raw(dll, "fmi2SetupExperiment", [vp, c_int, c_double, c_double, c_int, c_double])
        self.enter_initialization_mode = _raw(dll, "fmi2EnterInitializationMode", [vp])
        self.exit_initialization_mode = _raw(dll, "fmi2ExitInitializationMode", [vp])
        self.alive = True
        v = comp.variables
        self.feedthrough = False
        inputs = {x.name for x in md.modelVariables if x.causality == "input"}
        for u in md.outputs:
            if u.dependencies is None:
                self.feedthrough = self.feedthrough or bool(inputs)
            elif any(d.name in inputs for d in u.dependencies):
                self.feedthrough = True
        self._v = v

    def messages(self, min_status=1) -> str:
        return "; ".join(f"[{STATUS[s] if s < 6 else s}] {m}" for s, c, m in self.log if s >= min_status)

    def fail(self, what: str, status: int | None = None):
        st = f" returned {STATUS[status] if status is not None and status < 6 else status}" if status is not None else ""
        msgs = self.messages()
        raise SimulationError(f"{self.comp.name} ({self.comp.fmu.name}): {what}{st}" + (f": {msgs}" if msgs else ""))

    def set_value(self, name: str, value):
        if name not in self._v:
            raise SSPError(f"component {self.comp.name!r} ({self.comp.fmu.name}) has no variable {name!r}")
        var = self._v[name]
        vr = (c_uint * 1)(var.valueReference)
        s = self.slave
        if var.type == "Real":
            st = s.dll.fmi2SetReal(c_void_p(self.c), vr, c_size_t(1), (c_double * 1)(float(value)))
        elif var.type in ("Integer", "Enumeration"):
            st = s.dll.fmi2SetInteger(c_void_p(self.c), vr, c_size_t(1), (c_int * 1)(int(value)))
        elif var.type == "Boolean":
            st = s.dll.fmi2SetBoolean(c_void_p(self.c), vr, c_size_t(1), (c_int * 1)(1 if value else 0))
        elif var.type == "String":
            st = s.dll.fmi2SetString(c_void_p(self.c), vr, c_size_t(1), (ctypes.c_char_p * 1)(str(value).encode()))
        else:
            raise SSPError(f"{self.comp.name}.{name}: cannot set a {var.type}")
        if st > 1:
            self.fail(f"setting {name} = {value!r}", st)

    def call(self, what: str, st: int):
        if st > 1:
            self.fail(what, st)

    def terminate(self):
        self.slave.fmi2Terminate(self.slave.component)

    def free(self):
        if self.alive:
            self.alive = False
            try:
                _release(self.slave)
            except Exception:
                pass


# ---------------------------------------------------------------------------- result


@dataclass
class Result:
    time: np.ndarray
    data: np.ndarray  # (n+1, ncols): row k = values at time[k]
    columns: list
    wall_time: float = 0.0
    order: str = "gauss-seidel"

    def __post_init__(self):
        self.index = {c: i for i, c in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.index[name]]
        except KeyError:
            raise KeyError(f"{name!r} was not recorded (recorded: {', '.join(self.columns[:8])}, ...)") from None

    def __contains__(self, name):
        return name in self.index

    def block(self, comp: str, signal: str, n: int = 6) -> np.ndarray:
        """The (rows, n) matrix of comp.signal[1..n]."""
        return np.column_stack([self[f"{comp}.{signal}[{i}]"] for i in range(1, n + 1)])

    def to_csv(self, path, columns=None):
        cols = columns or self.columns
        idx = [self.index[c] for c in cols]
        arr = np.column_stack([self.time, self.data[:, idx]])
        np.savetxt(path, arr, delimiter=",", header=",".join(["time"] + list(cols)), comments="", fmt="%.9g")


# ------------------------------------------------------------------------------ bus
#
# The bus: one preallocated matrix, row k = every recorded or connected output at t_k,
# each component's outputs one contiguous block of columns in stepping order. FMI calls
# read outputs into a row and set inputs from it in place, by address: no copies, no
# Python floats in the loop.

_DOUBLE = 8  # bytes per bus entry (float64)


@dataclass(frozen=True)
class Link:
    """One connection on the bus: the output in bus column `column` feeds the input with
    value reference `value_reference` of the component that owns the link."""

    column: int
    value_reference: int
    factor: float = 1.0  # the input = factor * the output + offset (units: ssp.Connection)
    offset: float = 0.0


class Slot:
    """One component in the loop: its instance, its outputs' block on the bus, its inputs'
    links, and the three FMI calls of a communication point: `read_outputs(k)` (into bus
    row k), `set_inputs(k)` (from bus row k), `do_step(t, h)`. Each returns the FMI status.

    Inputs whose source columns form one contiguous run are set straight from the row;
    otherwise (Jacobi order) they are gathered into a small buffer first."""

    # Slots: the loop reads these attributes several times per step.
    __slots__ = ("name", "instance", "feedthrough", "outputs", "first_column", "links", "c", "get_real",
                 "set_real", "step", "bus", "row_bytes", "n_outputs", "output_vrs", "output_base", "n_inputs",
                 "input_vrs", "input_base", "gather", "buffer", "buffer_address", "scale", "shift")

    def __init__(self, name: str, instance: Instance, outputs: list[str]):
        self.name = name
        self.instance = instance
        self.feedthrough = instance.feedthrough
        self.outputs = outputs
        self.first_column = 0
        self.links: list[Link] = []
        self.c = instance.c
        self.get_real, self.set_real, self.step = instance.get_real, instance.set_real, instance.do_step

    def bind(self, bus: np.ndarray):
        """Make the calls' arguments once: value-reference arrays and byte offsets into `bus`."""
        variables = self.instance.comp.variables
        self.bus = bus
        self.row_bytes = bus.strides[0]
        self.n_outputs = len(self.outputs)
        self.output_vrs = (c_uint * self.n_outputs)(*[variables[x].valueReference for x in self.outputs])
        self.output_base = bus.ctypes.data + self.first_column * _DOUBLE  # its block in row 0
        self.links.sort(key=lambda link: link.column)
        columns = [link.column for link in self.links]
        self.n_inputs = len(columns)
        self.input_vrs = (c_uint * self.n_inputs)(*[link.value_reference for link in self.links])
        self.gather = None
        self.scale = self.shift = None
        self.input_base = bus.ctypes.data + (columns[0] * _DOUBLE if columns else 0)
        contiguous = not columns or columns == list(range(columns[0], columns[0] + len(columns)))
        converted = any((link.factor, link.offset) != (1.0, 0.0) for link in self.links)
        if converted:  # units converted on the way in: gathered, scaled, shifted
            self.scale = np.array([link.factor for link in self.links])
            self.shift = np.array([link.offset for link in self.links])
        if not contiguous or converted:
            self.gather = np.array(columns, dtype=np.intp)
            self.buffer = np.zeros(len(columns))
            self.buffer_address = self.buffer.ctypes.data

    def read_outputs(self, k: int) -> int:
        """fmi2GetReal of every output into bus row k."""
        return self.get_real(self.c, self.output_vrs, self.n_outputs, self.output_base + k * self.row_bytes)

    def set_inputs(self, k: int) -> int:
        """fmi2SetReal of every input from its source column in bus row k."""
        if self.gather is None:
            return self.set_real(self.c, self.input_vrs, self.n_inputs, self.input_base + k * self.row_bytes)
        np.take(self.bus[k], self.gather, out=self.buffer)
        if self.scale is not None:
            self.buffer *= self.scale
            self.buffer += self.shift
        return self.set_real(self.c, self.input_vrs, self.n_inputs, self.buffer_address)

    def do_step(self, t: float, h: float) -> int:
        """fmi2DoStep(t, h), no new step (the step is accepted)."""
        return self.step(self.c, t, h, 1)

    def use_null_calls(self):
        """Every FMI call of the slot replaced by a C function that returns fmi2OK at once."""
        self.get_real, self.set_real, self.step = _null(self.get_real), _null(self.set_real), _null(self.step)
        self.c = 0


# ---------------------------------------------------------------------------- master


class Master:
    """Instantiates, wires and steps the components of an SSP system.

    `record`: {component: [variable names]} of outputs (or other readable Real
    variables) to record besides the connected outputs; ``"all_outputs"`` records
    every Real output of every component.
    `parameters`: {component: {name: value}} set after the SSP's ParameterBindings."""

    PROGRESS_EVERY = 250  # steps between progress() calls

    def __init__(
        self,
        system: System,
        step: float = 1e-3,
        order: str = "gauss-seidel",
        record: dict | str | None = "all_outputs",
        parameters: dict | None = None,
    ):
        if order not in ("gauss-seidel", "jacobi"):
            raise ValueError(f"order must be 'gauss-seidel' or 'jacobi', not {order!r}")
        self.system = system
        self.step = float(step)
        self.order = order
        self.parameters = parameters or {}
        for comp in self.parameters:
            if comp not in system.components:
                raise SSPError(f"parameters given for {comp!r}: no such component (components: {', '.join(system.components)})")
        comps = system.components
        # Every output to read: connected ones, then the recorded ones.
        outs: dict[str, list[str]] = {n: [] for n in comps}
        for k in system.connections:
            if k.start_connector not in outs[k.start_element]:
                outs[k.start_element].append(k.start_connector)
        if record == "all_outputs":
            record = {
                n: [v.name for v in c.variables.values() if v.causality == "output" and v.type == "Real"]
                for n, c in comps.items()
            }
        for n, names in (record or {}).items():
            if n not in comps:
                raise SSPError(f"record: no component {n!r}")
            for name in names:
                v = comps[n].variables.get(name)
                if v is None:
                    raise SSPError(f"record: component {n!r} ({comps[n].fmu.name}) has no variable {name!r}")
                if v.type != "Real":
                    raise SSPError(f"record: {n}.{name} is not Real")
                if name not in outs[n]:
                    outs[n].append(name)
        self.outputs = outs

    # -- wiring -----------------------------------------------------------------------

    def _feedthrough_order(self, slots: dict) -> list[str]:
        """The components with direct feedthrough, sources before the components they feed."""
        deps = {n: set() for n, s in slots.items() if s.feedthrough}
        for k in self.system.connections:
            if k.start_element == k.end_element and k.start_element in deps:
                raise SimulationError(f"algebraic loop: {k} feeds a direct-feedthrough component back into itself")
            if k.start_element in deps and k.end_element in deps:
                deps[k.end_element].add(k.start_element)
        ordered = []
        while deps:
            ready = [n for n, d in deps.items() if not d]
            if not ready:
                raise SimulationError(f"algebraic loop among the direct-feedthrough components {', '.join(deps)}")
            for n in ready:
                ordered.append(n)
                del deps[n]
            for d in deps.values():
                d.difference_update(ready)
        return ordered

    def _stepping_order(self, slots: dict) -> list[Slot]:
        """Gauss–Seidel: the components without feedthrough, then those with it in the
        order of their connections. Jacobi: file order."""
        if self.order == "gauss-seidel":
            plain = [s for s in slots.values() if not s.feedthrough]
            return plain + [slots[n] for n in self._feedthrough_order(slots)]
        return list(slots.values())

    def _exchange_calls(self, sequence: list[Slot]) -> list[tuple]:
        """The FMI calls of one exchange, as (call, slot, FMI function name).

        Gauss–Seidel: read the outputs of the components without feedthrough; then each
        feedthrough component in its order: set its inputs, read its outputs; then set
        the inputs of the components without feedthrough. Jacobi: read every output,
        then set every input."""
        if self.order == "gauss-seidel":
            plain = [s for s in sequence if not s.feedthrough]
            through = [s for s in sequence if s.feedthrough]
            calls = [(s.read_outputs, s, "fmi2GetReal") for s in plain if s.outputs]
            for s in through:
                if s.links:
                    calls.append((s.set_inputs, s, "fmi2SetReal"))
                if s.outputs:
                    calls.append((s.read_outputs, s, "fmi2GetReal"))
            calls += [(s.set_inputs, s, "fmi2SetReal") for s in plain if s.links]
        else:
            calls = [(s.read_outputs, s, "fmi2GetReal") for s in sequence if s.outputs]
            calls += [(s.set_inputs, s, "fmi2SetReal") for s in sequence if s.links]
        return calls

    def _lay_out_bus(self, slots: dict, sequence: list[Slot]) -> list[str]:
        """Give each slot its block of columns (in stepping order) and its inputs' links;
        returns the bus's column names, ``component.variable``."""
        columns, column_of = [], {}
        for s in sequence:
            s.first_column = len(columns)
            for name in s.outputs:
                column_of[(s.name, name)] = len(columns)
                columns.append(f"{s.name}.{name}")
        for k in self.system.connections:
            end = slots[k.end_element]
            end.links.append(Link(column_of[(k.start_element, k.start_connector)],
                                  end.instance.comp.variables[k.end_connector].valueReference,
                                  getattr(k, "factor", 1.0), getattr(k, "offset", 0.0)))
        return columns

    # -- running ----------------------------------------------------------------------

    def _time_grid(self, t0: float, t_end: float) -> tuple[list[float], list[float]]:
        """The communication points and step sizes from t0 to t_end.

        In integer nanoseconds, as libcosim keeps it: t_k = (t0 + k·h) ns / 1e9, each step
        h_k = t_{k+1} − t_k in double. (k·0.001 in double drifts by an ulp from the
        correctly rounded k/1000, which an error-controlled integrator or the reference's
        sin(2πft) turns into visible differences between masters.)"""
        h = self.step
        n_steps = int(round((t_end - t0) / h))
        if n_steps < 1 or abs(n_steps * h - (t_end - t0)) > 1e-9 * max(1.0, abs(t_end)):
            raise ValueError(f"the run {t0}..{t_end} s is not a whole number of {h} s steps")
        t0_ns, h_ns = int(round(t0 * 1e9)), int(round(h * 1e9))
        grid = [(t0_ns + k * h_ns) / 1e9 for k in range(n_steps + 1)]
        return grid, [grid[k + 1] - grid[k] for k in range(n_steps)]

    def _set_up(self, slots: dict, t0: float, t_end: float):
        """Parameters (the SSP's bindings, then the caller's), fmi2SetupExperiment, then
        every component into Initialization Mode."""
        for n, s in slots.items():
            inst = s.instance
            values = {k: v for k, (typ, v) in inst.comp.parameters.items()}
            values.update(self.parameters.get(n, {}))
            for name, value in values.items():
                inst.set_value(name, value)
            inst.call("fmi2SetupExperiment", inst.setup_experiment(inst.c, 0, 0.0, t0, 1, t_end))
        for s in slots.values():
            s.instance.call("fmi2EnterInitializationMode", s.instance.enter_initialization_mode(s.instance.c))

    @staticmethod
    def _exchange(calls: list[tuple], k: int):
        """The exchange at communication point k: read outputs and set inputs through bus row k."""
        for call, slot, name in calls:
            status = call(k)
            if status > 1:
                slot.instance.fail(name, status)

    @staticmethod
    def _step_all(sequence: list[Slot], t: float, h: float):
        for slot in sequence:
            if slot.do_step(t, h) > 1:
                slot.instance.fail(f"fmi2DoStep at t = {t:.6g} s")

    def run(self, stop_time: float | None = None, progress=None, start_time: float | None = None,
            timing: bool = False, null_calls: bool = False) -> Result:
        """Simulate from start_time to stop_time; `progress(n_steps_done)` is called every 250 steps.

        `timing`: also measure the time spent inside each component's FMI calls
        (``Result.timing``: seconds per component for get/set and for doStep, and the
        loop's total), at the price of a slower loop.
        `null_calls`: run the very same loop with every FMI call replaced by a C function
        that returns 0 at once (libc ``abs(0)``, same ctypes argument types): what is
        left is the master's own cost per step (Python loop, ctypes marshalling);
        the FMUs are instantiated and initialized but never stepped."""
        system = self.system
        t0 = system.start_time if start_time is None else float(start_time)
        t_end = stop_time if stop_time is not None else system.stop_time
        if t_end is None:
            raise ValueError("no stop time: give one (the SSP has no DefaultExperiment stopTime)")
        grid, steps = self._time_grid(t0, t_end)
        n_steps = len(steps)
        wall0 = _time.perf_counter()
        slots: dict[str, Slot] = {}
        try:
            for n, comp in system.components.items():
                slots[n] = Slot(n, make_instance(comp, n), self.outputs[n])
            sequence = self._stepping_order(slots)
            columns = self._lay_out_bus(slots, sequence)
            calls = self._exchange_calls(sequence)
            bus = np.zeros((n_steps + 1, max(len(columns), 1)))
            for s in slots.values():
                s.bind(bus)
            self._set_up(slots, t0, t_end)
            # Initialization Mode: values propagated along the connections, one
            # Gauss–Seidel pass, or the three Jacobi iterations libcosim makes.
            for _ in range(1 if self.order == "gauss-seidel" else 3):
                self._exchange(calls, 0)
            for s in sequence:
                s.instance.call("fmi2ExitInitializationMode", s.instance.exit_initialization_mode(s.instance.c))

            if null_calls:
                for s in slots.values():
                    s.use_null_calls()
            loop0 = _time.perf_counter()
            if timing:
                self._timing = self._timed_loop(grid, steps, sequence, calls)
            else:
                # The loop: the master's whole per-step overhead.
                every = self.PROGRESS_EVERY
                for k in range(n_steps):
                    self._exchange(calls, k)
                    self._step_all(sequence, grid[k], steps[k])
                    if progress is not None and (k + 1) % every == 0:
                        progress(every)
            loop_time = _time.perf_counter() - loop0
            # The last row: the values at t_end (in Jacobi order, the outputs only).
            self._exchange(calls if self.order == "gauss-seidel" else
                           [c for c in calls if c[2] == "fmi2GetReal"], n_steps)
            if progress is not None and n_steps % self.PROGRESS_EVERY:
                progress(n_steps % self.PROGRESS_EVERY)
            for s in slots.values():
                s.instance.terminate()
            self.logs = {n: list(s.instance.log) for n, s in slots.items()}
        finally:
            for s in slots.values():
                s.instance.free()
        res = Result(np.array(grid), bus[:, :len(columns)], columns, _time.perf_counter() - wall0, self.order)
        res.loop_time = loop_time
        res.timing = self._timing if timing else None
        return res

    def _timed_loop(self, grid, steps, sequence, calls) -> dict:
        """The same loop with a clock around every FMI call (perf_counter_ns costs ~50 ns,
        measured and subtracted); returns the seconds per component."""
        clock = _time.perf_counter_ns
        calib0 = clock()
        for _ in range(10000):
            clock()
        tick = (clock() - calib0) / 10001  # one clock() call
        io = {s.name: 0 for s in sequence}
        step = {s.name: 0 for s in sequence}
        for k in range(len(steps)):
            t, h = grid[k], steps[k]
            for call, slot, name in calls:
                a = clock()
                status = call(k)
                io[slot.name] += clock() - a
                if status > 1:
                    slot.instance.fail(name, status)
            for slot in sequence:
                a = clock()
                status = slot.do_step(t, h)
                step[slot.name] += clock() - a
                if status > 1:
                    slot.instance.fail(f"fmi2DoStep at t = {t:.6g} s")
        corr = tick * len(steps)
        return {
            "io_s": {n: max(v - corr * sum(1 for c in calls if c[1].name == n), 0) * 1e-9 for n, v in io.items()},
            "step_s": {n: max(v - corr, 0) * 1e-9 for n, v in step.items()},
            "calls_per_step": len(calls) + len(sequence),
            "steps": len(steps),
        }


_NULLS: dict = {}


def _null(f):
    """A prototype of libc's abs with the argument types of FMI function `f`: called with
    a component pointer of 0 it returns 0 (fmi2OK) without touching anything."""
    key = tuple(f.argtypes)
    if key not in _NULLS:
        libc = ctypes.CDLL(None)
        g = type(libc.abs)(("abs", libc))
        g.argtypes = list(f.argtypes)
        g.restype = c_int
        _NULLS[key] = g
    return _NULLS[key]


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
