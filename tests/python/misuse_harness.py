"""A raw ctypes importer of the FMI 3.0 FMUs (Co-Simulation and Model Exchange) and of the
FMI 2.0 Model Exchange interface, for the misuse suites (test_misuse_fmi3.py,
test_misuse_model_exchange.py): every call returns its status instead of raising, the
messages land in the instance's own list, and `isolated` runs a case in a forked child so a
crash or a hang fails that case alone (with the signal named) instead of the whole run.

Every call goes through `Raw.call`, which fails the case when a status worse than OK comes
without a message at that status, as `fmu_harness.Slave.call` does for FMI 2.0 CS.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import pathlib
import traceback
from ctypes import CFUNCTYPE, POINTER, byref, c_bool, c_char_p, c_double, c_int, c_int32, c_size_t, c_uint, c_uint8, c_void_p

import fmpy
from fmpy import extract, read_model_description

import fmu_harness as h

FMU3_DIR = h.REPO / "target" / "fmu3"
OK, WARNING, DISCARD, ERROR, FATAL = range(5)
NAMES = ["Trajectory", "StewartPlatform", "AFLC", "PDFC", "TFL"]
# FMI 3.0: (FMU, interface) for every interface each FMU offers.
TARGETS3 = [(n, "cs") for n in NAMES] + [("StewartPlatform", "me")]

LOG3 = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
P = POINTER
VRS = P(c_uint)

PROTOTYPES3 = {
    "fmi3InstantiateCoSimulation": (c_void_p, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, VRS, c_size_t,
                                               c_void_p, LOG3, c_void_p]),
    "fmi3InstantiateModelExchange": (c_void_p, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, LOG3]),
    "fmi3InstantiateScheduledExecution": (c_void_p, [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, LOG3,
                                                     c_void_p, c_void_p, c_void_p]),
    "fmi3FreeInstance": (None, [c_void_p]),
    "fmi3SetDebugLogging": (c_int, [c_void_p, c_bool, c_size_t, P(c_char_p)]),
    "fmi3EnterInitializationMode": (c_int, [c_void_p, c_bool, c_double, c_double, c_bool, c_double]),
    "fmi3ExitInitializationMode": (c_int, [c_void_p]),
    "fmi3EnterEventMode": (c_int, [c_void_p]),
    "fmi3Terminate": (c_int, [c_void_p]),
    "fmi3Reset": (c_int, [c_void_p]),
    "fmi3GetFloat64": (c_int, [c_void_p, VRS, c_size_t, P(c_double), c_size_t]),
    "fmi3SetFloat64": (c_int, [c_void_p, VRS, c_size_t, P(c_double), c_size_t]),
    "fmi3GetInt32": (c_int, [c_void_p, VRS, c_size_t, P(c_int32), c_size_t]),
    "fmi3SetInt32": (c_int, [c_void_p, VRS, c_size_t, P(c_int32), c_size_t]),
    "fmi3GetBoolean": (c_int, [c_void_p, VRS, c_size_t, P(c_bool), c_size_t]),
    "fmi3SetBoolean": (c_int, [c_void_p, VRS, c_size_t, P(c_bool), c_size_t]),
    "fmi3GetString": (c_int, [c_void_p, VRS, c_size_t, P(c_char_p), c_size_t]),
    "fmi3SetString": (c_int, [c_void_p, VRS, c_size_t, P(c_char_p), c_size_t]),
    "fmi3GetFloat32": (c_int, [c_void_p, VRS, c_size_t, P(ctypes.c_float), c_size_t]),
    "fmi3GetUInt64": (c_int, [c_void_p, VRS, c_size_t, P(ctypes.c_uint64), c_size_t]),
    "fmi3GetFMUState": (c_int, [c_void_p, P(c_void_p)]),
    "fmi3SetFMUState": (c_int, [c_void_p, c_void_p]),
    "fmi3FreeFMUState": (c_int, [c_void_p, P(c_void_p)]),
    "fmi3SerializedFMUStateSize": (c_int, [c_void_p, c_void_p, P(c_size_t)]),
    "fmi3SerializeFMUState": (c_int, [c_void_p, c_void_p, P(c_uint8), c_size_t]),
    "fmi3DeserializeFMUState": (c_int, [c_void_p, P(c_uint8), c_size_t, P(c_void_p)]),
    "fmi3GetDirectionalDerivative": (c_int, [c_void_p, VRS, c_size_t, VRS, c_size_t, P(c_double), c_size_t, P(c_double), c_size_t]),
    "fmi3EnterConfigurationMode": (c_int, [c_void_p]),
    "fmi3DoStep": (c_int, [c_void_p, c_double, c_double, c_bool, P(c_bool), P(c_bool), P(c_bool), P(c_double)]),
    "fmi3EnterStepMode": (c_int, [c_void_p]),
    "fmi3EnterContinuousTimeMode": (c_int, [c_void_p]),
    "fmi3CompletedIntegratorStep": (c_int, [c_void_p, c_bool, P(c_bool), P(c_bool)]),
    "fmi3SetTime": (c_int, [c_void_p, c_double]),
    "fmi3SetContinuousStates": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi3GetContinuousStateDerivatives": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi3GetEventIndicators": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi3GetContinuousStates": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi3GetNominalsOfContinuousStates": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi3GetNumberOfEventIndicators": (c_int, [c_void_p, P(c_size_t)]),
    "fmi3GetNumberOfContinuousStates": (c_int, [c_void_p, P(c_size_t)]),
    "fmi3UpdateDiscreteStates": (c_int, [c_void_p, P(c_bool), P(c_bool), P(c_bool), P(c_bool), P(c_bool), P(c_double)]),
}


class EventInfo2(ctypes.Structure):
    _fields_ = [("newDiscreteStatesNeeded", c_int), ("terminateSimulation", c_int),
                ("nominalsOfContinuousStatesChanged", c_int), ("valuesOfContinuousStatesChanged", c_int),
                ("nextEventTimeDefined", c_int), ("nextEventTime", c_double)]


PROTOTYPES2_ME = {
    "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p, c_void_p, c_int, c_int]),
    "fmi2FreeInstance": (None, [c_void_p]),
    "fmi2SetDebugLogging": (c_int, [c_void_p, c_int, c_size_t, P(c_char_p)]),
    "fmi2SetupExperiment": (c_int, [c_void_p, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [c_void_p]),
    "fmi2ExitInitializationMode": (c_int, [c_void_p]),
    "fmi2Terminate": (c_int, [c_void_p]),
    "fmi2Reset": (c_int, [c_void_p]),
    "fmi2GetReal": (c_int, [c_void_p, VRS, c_size_t, P(c_double)]),
    "fmi2SetReal": (c_int, [c_void_p, VRS, c_size_t, P(c_double)]),
    "fmi2GetInteger": (c_int, [c_void_p, VRS, c_size_t, P(c_int)]),
    "fmi2SetInteger": (c_int, [c_void_p, VRS, c_size_t, P(c_int)]),
    "fmi2GetFMUstate": (c_int, [c_void_p, P(c_void_p)]),
    "fmi2SetFMUstate": (c_int, [c_void_p, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [c_void_p, P(c_void_p)]),
    "fmi2SerializedFMUstateSize": (c_int, [c_void_p, c_void_p, P(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [c_void_p, c_void_p, P(c_uint8), c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [c_void_p, P(c_uint8), c_size_t, P(c_void_p)]),
    "fmi2DoStep": (c_int, [c_void_p, c_double, c_double, c_int]),
    "fmi2GetRealStatus": (c_int, [c_void_p, c_int, P(c_double)]),
    "fmi2EnterEventMode": (c_int, [c_void_p]),
    "fmi2NewDiscreteStates": (c_int, [c_void_p, P(EventInfo2)]),
    "fmi2EnterContinuousTimeMode": (c_int, [c_void_p]),
    "fmi2CompletedIntegratorStep": (c_int, [c_void_p, c_int, P(c_int), P(c_int)]),
    "fmi2SetTime": (c_int, [c_void_p, c_double]),
    "fmi2SetContinuousStates": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi2GetDerivatives": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi2GetEventIndicators": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi2GetContinuousStates": (c_int, [c_void_p, P(c_double), c_size_t]),
    "fmi2GetNominalsOfContinuousStates": (c_int, [c_void_p, P(c_double), c_size_t]),
}


def doubles(values):
    values = list(values)
    return (c_double * max(len(values), 1))(*values)


def vrs(values):
    values = list(values)
    return (c_uint * max(len(values), 1))(*values)


class Library:
    """One FMU's shared library, extracted and loaded, with the prototypes of `table`."""

    def __init__(self, fmu: pathlib.Path, workdir: pathlib.Path, table: dict):
        self.unzipdir = extract(str(fmu), unzipdir=str(workdir / f"{fmu.parent.name}-{fmu.stem}"))
        self.md = read_model_description(str(fmu))
        identifier = (self.md.coSimulation or self.md.modelExchange).modelIdentifier
        so = pathlib.Path(self.unzipdir, "binaries", fmpy.platform_tuple if self.md.fmiVersion == "3.0" else fmpy.platform,
                          identifier + fmpy.sharedLibraryExtension)
        self.dll = ctypes.CDLL(str(so))
        self.fn = {}
        for name, (restype, argtypes) in table.items():
            address = ctypes.cast(getattr(self.dll, name), c_void_p).value
            self.fn[name] = CFUNCTYPE(restype, *argtypes)(address)
        self.variables = {v.name: v for v in self.md.modelVariables}

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def size(self, name: str) -> int:
        v = self.variables[name]
        return int(v.dimensions[0].start) if v.dimensions else 1


class Raw:
    """One instance and its messages; `call` checks that each non-OK status is explained."""

    def __init__(self, lib: Library, c, log: list):
        self.lib, self.c, self.log = lib, c, log

    def call(self, name: str, *args) -> int:
        mark = len(self.log)
        status = self.lib.fn[name](self.c, *args)
        if status != OK:
            assert any(s == status for s, _ in self.log[mark:]), (
                f"{name} returned status {status} with no message at that status: {self.log[mark:]}"
            )
        return status

    def since(self, mark: int) -> list[str]:
        return [m for _, m in self.log[mark:]]

    def last(self) -> str:
        assert self.log, "no message"
        return self.log[-1][1]

    def refused(self, status: int, mark: int, *words: str, expected: int = ERROR):
        """`status` is `expected`, with a message at it naming every word."""
        assert status == expected, f"expected status {expected}, got {status}: {self.since(mark)}"
        messages = [m for s, m in self.log[mark:] if s == expected]
        assert any(all(w.lower() in m.lower() for w in words) for m in messages), (words, messages)


# ------------------------------------------------------------------------- FMI 3.0

_KEEP = []  # callbacks stay alive for the process


class Fmu3(Raw):
    """An FMI 3.0 instance of `kind` ("cs" or "me")."""

    def __init__(self, lib: Library, kind: str, name: bytes = b"misuse", token: bytes | None = None, logging_on=True,
                 with_logger=True, resource: bytes | None = b"file:///nonexistent/resources/"):
        log: list = []

        def record(env, status, category, message):
            log.append((int(status), (message or b"").decode("utf-8", "replace")))

        callback = LOG3(record) if with_logger else LOG3()
        _KEEP.append(callback)
        token = lib.md.instantiationToken.encode() if token is None else token
        if kind == "cs":
            c = lib.fn["fmi3InstantiateCoSimulation"](name, token, resource, False, logging_on, False, False, None, 0, None,
                                                      callback, None)
        else:
            c = lib.fn["fmi3InstantiateModelExchange"](name, token, resource, False, logging_on, None, callback)
        super().__init__(lib, c, log)
        self.kind = kind
        self.time = 0.0

    def free(self):
        if self.c:
            self.lib.fn["fmi3FreeInstance"](self.c)
            self.c = None

    # -- life cycle
    def enter_init(self, start=0.0, stop=None, tolerance=None) -> int:
        self.time = start
        return self.call("fmi3EnterInitializationMode", tolerance is not None, tolerance or 0.0, start, stop is not None,
                         0.0 if stop is None else stop)

    def exit_init(self) -> int:
        return self.call("fmi3ExitInitializationMode")

    def initialize(self, stop=None):
        assert self.enter_init(stop=stop) == OK, self.log
        assert self.exit_init() <= WARNING, self.log
        if self.kind == "me":
            assert self.call("fmi3EnterContinuousTimeMode") == OK, self.log

    def reset(self) -> int:
        return self.call("fmi3Reset")

    # -- values
    def get64(self, refs, n=None):
        refs = list(refs)
        n = sum(self._count(r) for r in refs) if n is None else n
        out = (c_double * max(n, 1))()
        status = self.call("fmi3GetFloat64", vrs(refs), len(refs), out, n)
        return status, list(out[:n])

    def set64(self, refs, values, n=None):
        refs, values = list(refs), list(values)
        return self.call("fmi3SetFloat64", vrs(refs), len(refs), doubles(values), len(values) if n is None else n)

    def _count(self, vr: int) -> int:
        v = next(v for v in self.lib.md.modelVariables if v.valueReference == vr)
        return int(v.dimensions[0].start) if v.dimensions else 1

    # -- stepping
    def do_step(self, t, step) -> int:
        flags = [c_bool() for _ in range(3)]
        last = c_double()
        return self.call("fmi3DoStep", t, step, True, byref(flags[0]), byref(flags[1]), byref(flags[2]), byref(last))

    def advance(self):
        """One good step of the interface: a CS step, or an ME evaluation at a later time."""
        if self.kind == "cs":
            step = float(self.lib.md.defaultExperiment.stepSize or 1e-3)
            assert self.do_step(self.time, step) <= WARNING, self.log[-3:]
            self.time += step
        else:
            self.time += 1e-3
            assert self.call("fmi3SetTime", self.time) == OK, self.log[-3:]
            nx = self.nx()
            out = (c_double * nx)()
            assert self.call("fmi3GetContinuousStateDerivatives", out, nx) <= WARNING, self.log[-3:]

    def nx(self) -> int:
        return self.lib.md.numberOfContinuousStates or 0

    # -- FMU state
    def get_state(self):
        state = c_void_p()
        status = self.call("fmi3GetFMUState", byref(state))
        return status, state

    def serialize(self, state) -> tuple[int, bytes]:
        size = c_size_t()
        status = self.call("fmi3SerializedFMUStateSize", state, byref(size))
        if status != OK:
            return status, b""
        buffer = (c_uint8 * size.value)()
        status = self.call("fmi3SerializeFMUState", state, buffer, size.value)
        return status, bytes(buffer)

    def deserialize(self, data: bytes):
        buffer = (c_uint8 * max(len(data), 1)).from_buffer_copy(data.ljust(1, b"\0"))
        state = c_void_p()
        status = self.call("fmi3DeserializeFMUState", buffer, len(data), byref(state))
        return status, state


def works_again(fmu: Fmu3):
    """After the refusals: fmi3Reset, a fresh initialization and a step of the interface."""
    assert fmu.reset() == OK, fmu.log[-3:]
    fmu.initialize()
    fmu.advance()


# ------------------------------------------------------------------ FMI 2.0 ME

class Me2(Raw):
    """An FMI 2.0 Model Exchange instance of the plant."""

    def __init__(self, lib: Library, name: bytes = b"misuse", guid: bytes | None = None, fmu_type: int = 0,
                 resource: bytes | None = b"file:///nonexistent/resources/"):
        callbacks, _, records = h.make_callbacks()
        log: list = _Records(records)
        guid = lib.md.guid.encode() if guid is None else guid
        c = lib.fn["fmi2Instantiate"](name, fmu_type, guid, resource, ctypes.addressof(callbacks), 0, 1)
        super().__init__(lib, c, log)
        self.time = 0.0

    def free(self):
        if self.c:
            self.lib.fn["fmi2FreeInstance"](self.c)
            self.c = None

    def setup(self, start=0.0, stop=None) -> int:
        self.time = start
        return self.call("fmi2SetupExperiment", 0, 0.0, start, stop is not None, 0.0 if stop is None else stop)

    def initialize(self, stop=None):
        assert self.setup(stop=stop) == OK, self.log
        assert self.call("fmi2EnterInitializationMode") == OK, self.log
        assert self.call("fmi2ExitInitializationMode") <= WARNING, self.log
        info = EventInfo2()
        assert self.call("fmi2NewDiscreteStates", byref(info)) == OK, self.log
        assert self.call("fmi2EnterContinuousTimeMode") == OK, self.log

    def nx(self) -> int:
        return self.lib.md.numberOfContinuousStates

    def advance(self):
        self.time += 1e-3
        assert self.call("fmi2SetTime", self.time) == OK, self.log[-3:]
        out = (c_double * self.nx())()
        assert self.call("fmi2GetDerivatives", out, self.nx()) <= WARNING, self.log[-3:]


class _Records:
    """fmu_harness's LogRecords seen as (status, message) pairs."""

    def __init__(self, records):
        self.records = records

    def __len__(self):
        return len(self.records)

    def __getitem__(self, k):
        picked = self.records[k]
        if isinstance(k, slice):
            return [(r.status, r.message) for r in picked]
        return (picked.status, picked.message)

    def __iter__(self):
        return iter([(r.status, r.message) for r in self.records])

    def __bool__(self):
        return bool(self.records)


# ----------------------------------------------------------------- isolation

def _child(conn, case, args):
    try:
        case(*args)
        conn.send(None)
    except BaseException:  # noqa: BLE001 - everything goes back to the parent
        conn.send(traceback.format_exc())
    finally:
        conn.close()


def isolated(case, *args, timeout: float = 120.0):
    """Run `case(*args)` in a forked child: its assertion failures come back as this test's,
    a crash (a signal) or a hang fails the test naming it, and the parent stays untouched."""
    ctx = multiprocessing.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    p = ctx.Process(target=_child, args=(child, case, args))
    p.start()
    child.close()
    if parent.poll(timeout):
        try:
            result = parent.recv()
        except EOFError:  # the child died before it could answer
            result = "the process ended without an answer"
    else:
        result = "hang: no answer within the timeout"
    p.join(timeout=10)
    if p.is_alive():
        p.kill()
        p.join()
    if p.exitcode is not None and p.exitcode < 0:
        raise AssertionError(f"{getattr(case, '__name__', case)}: the process died of signal {-p.exitcode}")
    if result is not None:
        raise AssertionError(result)
