"""One FMI 2.0 Co-Simulation instance as the master drives it: fmpy's ``FMU2Slave`` loads
and instantiates the FMU, and the stepping calls (fmi2GetReal / fmi2SetReal / fmi2DoStep)
are ctypes prototypes of the FMU's own functions, made once per instance (fmpy's
wrappers cost about twice as much per call). The FMU's log messages are collected per
instance, so an error names what the FMU said. An FMI 3.0 FMU gets its instance from
fmi3.py (`make_instance`)."""

from __future__ import annotations

import ctypes
import itertools
from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p

from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

from .errors import SimulationError, SSPError
from .unzip import unzipped

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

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
    """The instance of one component: FMI 2.0 here, FMI 3.0 through fmi3.py."""
    if str(comp.model.fmiVersion).startswith("3."):
        from .fmi3 import Instance3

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

