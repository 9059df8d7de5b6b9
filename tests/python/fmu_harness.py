"""A small hand-written FMI 2.0 Co-Simulation master for the tests.

It drives an FMU through `fmpy.fmi2.FMU2Slave` (loading, instantiation with our own
callbacks) but makes every FMI call through its own ctypes prototypes, so a call that
fails returns its status instead of raising, and the test can look at the status,
the log and the instance afterwards.

Logging: the FMU calls the logger with a printf format and variadic arguments,
which ctypes cannot receive. fmpy's native logger proxy (`fmpy.logging.addLoggerProxy`)
formats the message and forwards it to ONE global Python callback. So there is one
process-wide dispatcher here; every instance gets its own `fmi2CallbackFunctions`
whose `componentEnvironment` is a unique integer, and the dispatcher files each
message under that integer. The structs and the callback are kept alive for the
whole process (the FMU may keep the pointers until it is freed).

Nothing here imports project code: the analytic reference of the Trajectory FMU is
re-derived in numpy from its documented equation.
"""

from __future__ import annotations

import ctypes
import itertools
import math
import os
import pathlib
from ctypes import (
    CFUNCTYPE,
    POINTER,
    byref,
    c_char,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

# The repository, as the package finds it (stewart_cosim/paths.py; conftest.py sets
# STEWART_ROOT to pytest's rootdir before this module is imported).
REPO = pathlib.Path(os.environ.get("STEWART_ROOT") or pathlib.Path.cwd()).resolve()
FMU_DIR = pathlib.Path(os.environ.get("STEWART_FMU_DIR") or REPO / "target" / "fmu").resolve()
RUN_SETUP = "run `bash scripts/setup.sh` (it builds and packages the FMUs into target/fmu/*.fmu)"
SETUP_HINT = f"no FMU found in {FMU_DIR}: {RUN_SETUP}"

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAME = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
fmi2CoSimulation = 1
fmi2ModelExchange = 0
fmi2DoStepStatus = 0
fmi2PendingStatus = 1
fmi2LastSuccessfulTime = 2
fmi2Terminated = 3


def fmu_paths() -> list[pathlib.Path]:
    """The project's model FMUs (the StewartLoop_* loops of them have their own tests: test_fmusim.py, test_third_party_masters.py)."""
    return sorted(p for p in FMU_DIR.glob("*.fmu") if not p.name.startswith("StewartLoop_"))


# --------------------------------------------------------------------------- logging


class LogRecord(NamedTuple):
    instance: str | None
    status: int
    category: str | None
    message: str

    def __str__(self) -> str:
        status = STATUS_NAME[self.status] if 0 <= self.status < 6 else str(self.status)
        return f"[{status}] {self.category} {self.instance}: {self.message}"


_LOGS: dict[int, list[LogRecord]] = {}
UNROUTED: list[LogRecord] = []  # messages of instances not made here (simulate_fmu)
_env_ids = itertools.count(1)


def _text(b: bytes | None) -> str | None:
    return None if b is None else b.decode("utf-8", "replace")


def _dispatch(env, instance_name, status, category, message):
    record = LogRecord(_text(instance_name), int(status), _text(category), _text(message) or "")
    _LOGS.get(env, UNROUTED).append(record)


# Kept alive for the process: the native proxy holds this function pointer.
_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)
_CALLBACKS_ALIVE: list[fmi2CallbackFunctions] = []


def make_callbacks() -> tuple[fmi2CallbackFunctions, int, list[LogRecord]]:
    """A fresh callbacks struct whose messages land in their own list."""
    env = next(_env_ids)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.allocateMemory = _ALLOCATE
    callbacks.freeMemory = _FREE
    callbacks.componentEnvironment = env
    # Replaces callbacks.logger by the native formatting proxy and makes our
    # dispatcher the proxy's (single, global) target again, in case someone else
    # (e.g. simulate_fmu with a logger) registered another one meanwhile.
    addLoggerProxy(byref(callbacks))
    _CALLBACKS_ALIVE.append(callbacks)
    log: list[LogRecord] = []
    _LOGS[env] = log
    return callbacks, env, log


# ---------------------------------------------------------------- model description


@dataclass
class FmuInfo:
    path: pathlib.Path
    unzipdir: str
    md: object
    model_identifier: str = ""
    guid: str = ""
    variables: dict = field(default_factory=dict)

    def __post_init__(self):
        self.model_identifier = self.md.coSimulation.modelIdentifier
        self.guid = self.md.guid
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.by_vr = {v.valueReference: v for v in self.md.modelVariables}

    @property
    def id(self) -> str:
        return self.path.stem

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def vrs(self, names) -> list[int]:
        return [self.vr(n) for n in names]

    def select(self, type_="Real", causality=None, variability=None) -> list:
        return [
            v
            for v in self.md.modelVariables
            if (type_ is None or v.type == type_)
            and (causality is None or v.causality == causality)
            and (variability is None or v.variability == variability)
        ]

    @property
    def reals(self):
        return self.select("Real")

    @property
    def real_outputs(self):
        return self.select("Real", "output")

    @property
    def real_inputs(self):
        return self.select("Real", "input")

    @property
    def real_parameters(self):
        return self.select("Real", "parameter")

    @property
    def log_categories(self) -> list[str]:
        return [c.name for c in self.md.logCategories]

    @property
    def step(self) -> float:
        de = self.md.defaultExperiment
        return float(de.stepSize) if de is not None and de.stepSize else 1e-3

    def start(self, var) -> float:
        return float(var.start)

    def max_vr(self) -> int:
        return max(v.valueReference for v in self.md.modelVariables)


_INFO_CACHE: dict[pathlib.Path, FmuInfo] = {}


def load_info(path: pathlib.Path, workdir: pathlib.Path) -> FmuInfo:
    path = pathlib.Path(path)
    if path not in _INFO_CACHE:
        unzipdir = workdir / path.stem
        extract(str(path), unzipdir=str(unzipdir))
        _INFO_CACHE[path] = FmuInfo(path, str(unzipdir), read_model_description(str(path)))
    return _INFO_CACHE[path]


# ----------------------------------------------------------------------- the master

_PROTOTYPES = {
    "fmi2SetDebugLogging": [c_void_p, c_int, c_size_t, POINTER(c_char_p)],
    "fmi2SetupExperiment": [c_void_p, c_int, c_double, c_double, c_int, c_double],
    "fmi2EnterInitializationMode": [c_void_p],
    "fmi2ExitInitializationMode": [c_void_p],
    "fmi2Terminate": [c_void_p],
    "fmi2Reset": [c_void_p],
    "fmi2GetReal": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)],
    "fmi2GetInteger": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)],
    "fmi2GetBoolean": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)],
    "fmi2SetReal": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)],
    "fmi2SetInteger": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)],
    "fmi2SetBoolean": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)],
    "fmi2GetFMUstate": [c_void_p, POINTER(c_void_p)],
    "fmi2SetFMUstate": [c_void_p, c_void_p],
    "fmi2FreeFMUstate": [c_void_p, POINTER(c_void_p)],
    "fmi2SerializedFMUstateSize": [c_void_p, c_void_p, POINTER(c_size_t)],
    "fmi2SerializeFMUstate": [c_void_p, c_void_p, POINTER(c_char), c_size_t],
    "fmi2DeSerializeFMUstate": [c_void_p, POINTER(c_char), c_size_t, POINTER(c_void_p)],
    "fmi2DoStep": [c_void_p, c_double, c_double, c_int],
    "fmi2GetStatus": [c_void_p, c_int, POINTER(c_int)],
    "fmi2GetRealStatus": [c_void_p, c_int, POINTER(c_double)],
    "fmi2GetIntegerStatus": [c_void_p, c_int, POINTER(c_int)],
    "fmi2GetBooleanStatus": [c_void_p, c_int, POINTER(c_int)],
    "fmi2GetStringStatus": [c_void_p, c_int, POINTER(c_char_p)],
    "fmi2CancelStep": [c_void_p],
    "fmi2GetDirectionalDerivative": [
        c_void_p, POINTER(c_uint), c_size_t, POINTER(c_uint), c_size_t, POINTER(c_double), POINTER(c_double),
    ],
    "fmi2SetRealInputDerivatives": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)],
    "fmi2GetRealOutputDerivatives": [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int), POINTER(c_double)],
}


def _vr_array(vrs):
    vrs = list(vrs)
    return (c_uint * len(vrs))(*vrs), len(vrs)


class Slave:
    """One FMU instance with its own log; every method returns the FMI status."""

    def __init__(self, info: FmuInfo, name: str | None = None, logging_on: bool = False):
        self.info = info
        self.callbacks, self.env, self.log = make_callbacks()
        self.name = name or f"{info.model_identifier}_{self.env}"
        self.fmu = FMU2Slave(
            guid=info.guid,
            unzipDirectory=info.unzipdir,
            modelIdentifier=info.model_identifier,
            instanceName=self.name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.c = self.fmu.component
        assert self.c, f"fmi2Instantiate of {info.id} returned NULL: {self.log}"
        self._fn = {}
        for fname, argtypes in _PROTOTYPES.items():
            address = ctypes.cast(getattr(self.fmu.dll, fname), c_void_p).value
            self._fn[fname] = CFUNCTYPE(c_int, *argtypes)(address)
        self.freed = False
        self.time = None  # the master's clock

    # -- raw calls
    def call(self, fname: str, *args) -> int:
        """Every call of the suite goes through here, so every test also checks
        that a status worse than fmi2OK comes with a message at that status
        through the logger, whatever the debug logging settings."""
        assert not self.freed, "call on a freed instance"
        mark = len(self.log)
        status = self._fn[fname](self.c, *args)
        if status != OK:
            explained = [r for r in self.log[mark:] if r.status == status]
            assert explained, (
                f"{fname} returned fmi2{STATUS_NAME[status] if 0 <= status < 6 else status} with no message at that"
                f" status; log since the call: {[str(r) for r in self.log[mark:]]}"
            )
        return status

    def free(self):
        if not self.freed:
            self.fmu.freeInstance()  # fmi2FreeInstance + unloading this reference
            self.freed = True

    # -- log helpers
    def mark(self) -> int:
        return len(self.log)

    def since(self, mark: int) -> list[LogRecord]:
        return self.log[mark:]

    def errors(self, mark: int = 0) -> list[LogRecord]:
        return [r for r in self.log[mark:] if r.status >= ERROR]

    # -- life cycle
    def setup(self, start=0.0, stop=None, tolerance=None) -> int:
        self.time = start
        return self.call(
            "fmi2SetupExperiment",
            tolerance is not None,
            0.0 if tolerance is None else tolerance,
            start,
            stop is not None,
            0.0 if stop is None else stop,
        )

    def enter_init(self) -> int:
        return self.call("fmi2EnterInitializationMode")

    def exit_init(self) -> int:
        return self.call("fmi2ExitInitializationMode")

    def terminate(self) -> int:
        return self.call("fmi2Terminate")

    def reset(self) -> int:
        return self.call("fmi2Reset")

    def initialize(self, params: dict | None = None, start=0.0, stop=None, init_params: dict | None = None):
        """setupExperiment, set `params` (Instantiated), enter, set `init_params`, exit; all must be OK."""
        assert self.setup(start, stop) == OK, self.log
        if params:
            assert self.set_real(self.info.vrs(params), list(params.values())) == OK, self.log
        assert self.enter_init() == OK, self.log
        if init_params:
            assert self.set_real(self.info.vrs(init_params), list(init_params.values())) == OK, self.log
        assert self.exit_init() <= WARNING, self.log
        self.time = start

    # -- values
    def get_real(self, vrs):
        vr, n = _vr_array(vrs)
        out = (c_double * n)()
        status = self.call("fmi2GetReal", vr, n, out)
        return status, np.array(out[:], dtype=float)

    def get_integer(self, vrs):
        vr, n = _vr_array(vrs)
        out = (c_int * n)()
        status = self.call("fmi2GetInteger", vr, n, out)
        return status, list(out)

    def get_boolean(self, vrs):
        vr, n = _vr_array(vrs)
        out = (c_int * n)()
        status = self.call("fmi2GetBoolean", vr, n, out)
        return status, list(out)

    def set_real(self, vrs, values) -> int:
        vr, n = _vr_array(vrs)
        values = list(values)
        assert len(values) == n
        return self.call("fmi2SetReal", vr, n, (c_double * n)(*values))

    def set_integer(self, vrs, values) -> int:
        vr, n = _vr_array(vrs)
        return self.call("fmi2SetInteger", vr, n, (c_int * n)(*values))

    def set_boolean(self, vrs, values) -> int:
        vr, n = _vr_array(vrs)
        return self.call("fmi2SetBoolean", vr, n, (c_int * n)(*values))

    def reals(self, names) -> np.ndarray:
        status, values = self.get_real(self.info.vrs(names))
        assert status == OK, (status, self.log)
        return values

    # -- stepping
    def do_step(self, t, h) -> int:
        return self.call("fmi2DoStep", t, h, 1)

    def step(self, h):
        """One step on the master's (accumulating) clock; it must succeed."""
        status = self.do_step(self.time, h)
        assert status <= WARNING, (STATUS_NAME[status], self.time, h, self.log[-3:])
        self.time = self.time + h

    def last_successful_time(self):
        value = c_double()
        status = self.call("fmi2GetRealStatus", fmi2LastSuccessfulTime, byref(value))
        return status, value.value

    # -- FMU state
    def get_state(self, into: c_void_p | None = None):
        state = c_void_p() if into is None else into
        status = self.call("fmi2GetFMUstate", byref(state))
        return status, state

    def set_state(self, state) -> int:
        return self.call("fmi2SetFMUstate", state)

    def free_state(self, state) -> int:
        return self.call("fmi2FreeFMUstate", byref(state))

    def state_size(self, state):
        size = c_size_t()
        status = self.call("fmi2SerializedFMUstateSize", state, byref(size))
        return status, size.value

    def serialize(self, state, size=None):
        status, needed = self.state_size(state)
        if status != OK:
            return status, b""
        n = needed if size is None else size
        buffer = ctypes.create_string_buffer(max(n, 1))
        status = self.call("fmi2SerializeFMUstate", state, buffer, n)
        return status, buffer.raw[:n]

    def deserialize(self, data: bytes, into: c_void_p | None = None):
        state = c_void_p() if into is None else into
        if len(data) == 0:
            buffer = ctypes.cast(ctypes.create_string_buffer(1), POINTER(c_char))
        else:
            buffer = ctypes.create_string_buffer(data, len(data))
        status = self.call("fmi2DeSerializeFMUstate", buffer, len(data), byref(state))
        return status, state

    # -- logging
    def set_debug_logging(self, on: bool, categories) -> int:
        categories = list(categories)
        array = (c_char_p * max(len(categories), 1))(*[c.encode() for c in categories])
        return self.call("fmi2SetDebugLogging", int(bool(on)), len(categories), array if categories else None)


# ------------------------------------------------------------------------ assertions


def _matches(message: str, group) -> bool:
    if isinstance(group, str):
        group = (group,)
    low = message.lower()
    return any(word.lower() in low for word in group)


def expect_rejected(slave: Slave, status: int, mark: int, *words, expected: int = ERROR) -> LogRecord:
    """The call returned `expected`, and since `mark` the instance logged a message
    with that status and a declared category that contains every word group (a
    group is a string or a tuple of alternatives, case-insensitive)."""
    new = slave.since(mark)
    shown = "\n  ".join(map(str, new)) or "(nothing logged)"
    assert status == expected, (
        f"expected fmi2{STATUS_NAME[expected]} ({expected}), got {STATUS_NAME[status] if 0 <= status < 6 else status};"
        f" log since the call:\n  {shown}"
    )
    # A refusal is logged with its own status; a discard may be explained at any severity.
    log_statuses = (WARNING, DISCARD, ERROR) if expected == DISCARD else (expected,)
    hits = [r for r in new if r.status in log_statuses and all(_matches(r.message, g) for g in words)]
    assert hits, f"no fmi2{STATUS_NAME[expected]} message naming {words}; log since the call:\n  {shown}"
    record = hits[0]
    assert record.instance == slave.name, f"message logged for instance {record.instance!r}, not {slave.name!r}"
    assert record.category in slave.info.log_categories, (
        f"message category {record.category!r} is not declared in <LogCategories> {slave.info.log_categories}"
    )
    return record


# Parameters that make a model's outputs move, for the generic replay comparisons
# (bitwise equality of two runs proves nothing if both are constant). Models not
# listed are driven through their inputs (see test_fmu_state._inputs) or move by
# themselves; `assert_moves` checks that the compared runs are not trivial.
_EXCITATION = {
    "Trajectory": {
        **{f"amplitude[{k}]": 0.01 * k for k in range(1, 7)},
        **{f"frequency[{k}]": 2.0 + 3.0 * k for k in range(1, 7)},
        **{f"phase[{k}]": 0.3 * k for k in range(1, 7)},
        "ramp_time": 0.004,
    },
}


def excitation(info: FmuInfo) -> dict:
    return dict(_EXCITATION.get(info.model_identifier, {}))


# The controllers are sampled static maps of their inputs plus a short memory (filtered
# rates, previous command): held at constant inputs their outputs settle at once, so a
# run that records them must move an input. `drive(slave, k)` sets, before step k of a
# recorded run, inputs that depend only on k (so a re-run from the same k repeats them):
# leg 2 extending at 20 mm/s and its cap-side pressure rising, from the plant's home.
_CONTROLLERS = ("AFLC", "PDFC", "TFL")


def drive(slave: "Slave", k: int):
    if slave.info.model_identifier not in _CONTROLLERS:
        return
    names = ["length[2]", "pA[2]"]
    home = [slave.info.start(slave.info.variables[n]) for n in names]
    values = [home[0] + 2e-5 * (k + 1), home[1] + 1e4 * (k + 1)]
    assert slave.set_real(slave.info.vrs(names), values) == OK, slave.log[-1:]


def assert_moves(rows, what=""):
    """Recorded outputs (steps × values) change from step to step somewhere."""
    rows = np.asarray(rows)
    assert rows.shape[0] >= 2 and (rows[1:] != rows[:-1]).any(), f"{what}: the outputs never change; the comparison would be vacuous"


def smoke_run(info: FmuInfo, steps: int = 3) -> np.ndarray:
    """A fresh instance with default values initializes and steps normally."""
    s = Slave(info)
    try:
        s.initialize()
        for _ in range(steps):
            s.step(info.step)
        values = s.reals([v.name for v in info.real_outputs])
        assert np.all(np.isfinite(values)), values
        assert not s.errors(), s.errors()
        return values
    finally:
        s.free()


INPUT_PHASES = ("Instantiated", "InitializationMode", "StepComplete")


def input_phases(slave: Slave, step: float):
    """Bring `slave` (set up, not yet initialized) through the phases where inputs may
    be set, yielding each one's name once it is there: Instantiated, Initialization
    Mode, and Step Complete after one step of `step` s."""
    for phase in INPUT_PHASES:
        if phase == "InitializationMode":
            assert slave.enter_init() == OK
        if phase == "StepComplete":
            assert slave.exit_init() <= WARNING
            slave.step(step)
        yield phase


def survives(slave: Slave):
    """After the rejected calls the process lives on: the instance can be freed and
    a fresh instance of the same FMU still works."""
    slave.free()
    smoke_run(slave.info)


def bits(a) -> bytes:
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).tobytes()


def assert_bitwise_equal(a, b, what=""):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    diff = np.argwhere(~(a == b))
    assert (a == b).all() and bits(a) == bits(b), (
        f"{what}: not bitwise identical at {len(diff)} places, first {diff[:5].tolist()}:"
        f" {a[tuple(diff[0])] if len(diff) else ''} vs {b[tuple(diff[0])] if len(diff) else ''}"
    )


# --------------------------------------------------- the Trajectory analytic reference

TRAJ_OUTPUTS = (
    [f"pose_ref[{k}]" for k in range(1, 7)]
    + [f"pose_ref_dot[{k}]" for k in range(1, 7)]
    + [f"pose_ref_ddot[{k}]" for k in range(1, 7)]
)


def fade_in(t, ramp_time):
    """Quintic smoothstep r(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (τ = t/ramp_time, clamped to
    [0, 1]) and its first two time derivatives, written out term by term."""
    t = np.asarray(t, dtype=float)
    if ramp_time <= 0.0:
        return np.ones_like(t), np.zeros_like(t), np.zeros_like(t)
    tau = np.clip(t / ramp_time, 0.0, 1.0)
    r = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
    dr = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / ramp_time
    ddr = (60 * tau - 180 * tau**2 + 120 * tau**3) / ramp_time**2
    return r, dr, ddr


@dataclass
class Sinusoids:
    """Trajectory parameters, six DOFs, as numpy arrays."""

    amplitude: np.ndarray
    frequency: np.ndarray
    phase: np.ndarray
    offset: np.ndarray
    ramp_time: float

    @classmethod
    def from_start_values(cls, info: FmuInfo, **overrides) -> "Sinusoids":
        """The declared start values (from modelDescription.xml) with `overrides`:
        `amplitude={1: 0.02}` sets amplitude[1], `ramp_time=0.3` the ramp time."""
        arrays = {}
        for name in ("amplitude", "frequency", "phase", "offset"):
            values = np.array([info.start(info.variables[f"{name}[{k}]"]) for k in range(1, 7)])
            for k, x in overrides.get(name, {}).items():
                values[k - 1] = x
            arrays[name] = values
        ramp = overrides.get("ramp_time", info.start(info.variables["ramp_time"]))
        return cls(ramp_time=float(ramp), **arrays)

    def start_values(self) -> dict:
        out = {"ramp_time": self.ramp_time}
        for name in ("amplitude", "frequency", "phase", "offset"):
            for k in range(6):
                out[f"{name}[{k + 1}]"] = float(getattr(self, name)[k])
        return out

    def evaluate(self, t):
        """(value, rate, acceleration), each of shape (len(t), 6)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))[:, None]
        r, dr, ddr = fade_in(t, self.ramp_time)
        omega = 2 * np.pi * self.frequency
        theta = omega * t + self.phase
        s, c = np.sin(theta), np.cos(theta)
        a = self.amplitude
        value = self.offset + a * r * s
        rate = a * (dr * s + r * omega * c)
        acceleration = a * (ddr * s + 2 * dr * omega * c - r * omega**2 * s)
        return value, rate, acceleration

    def scales(self):
        """Magnitude bounds of value, rate and acceleration per DOF, for tolerances."""
        omega = 2 * np.pi * self.frequency
        inv_t = 0.0 if self.ramp_time <= 0 else 1.0 / self.ramp_time
        a = self.amplitude
        return (
            np.abs(self.offset) + a,
            a * (omega + 2 * inv_t),
            a * (omega**2 + 4 * omega * inv_t + 6 * inv_t**2),
        )

    def third_derivative_bound(self):
        """max |x'''| over all t (bounds of |r'|, |r''|, |r'''| of the smoothstep:
        1.875/T, (10/√3)/T², 60/T³)."""
        omega = 2 * np.pi * self.frequency
        if self.ramp_time <= 0:
            return self.amplitude * omega**3
        T = self.ramp_time
        return self.amplitude * (60 / T**3 + 3 * (10 / math.sqrt(3)) / T**2 * omega + 3 * 1.875 / T * omega**2 + omega**3)

    def fourth_derivative_bound(self):
        """max |x''''| (|r''''| ≤ 360/T⁴) away from the ramp ends, where r is smooth."""
        omega = 2 * np.pi * self.frequency
        if self.ramp_time <= 0:
            return self.amplitude * omega**4
        T = self.ramp_time
        return self.amplitude * (
            360 / T**4 + 4 * 60 / T**3 * omega + 6 * (10 / math.sqrt(3)) / T**2 * omega**2 + 4 * 1.875 / T * omega**3 + omega**4
        )


def assert_matches_analytic(sinusoids: Sinusoids, t, value, rate, acceleration, rtol=1e-12, what=""):
    """FMU outputs (each (len(t), 6)) equal the analytic signal to rounding: the
    tolerance is `rtol` times each channel's magnitude bound (sin/cos of numpy and of
    the FMU may differ by an ulp or two)."""
    ref = sinusoids.evaluate(t)
    for label, got, want, scale in zip(("pose_ref", "pose_ref_dot", "pose_ref_ddot"), (value, rate, acceleration), ref, sinusoids.scales()):
        got = np.asarray(got).reshape(want.shape)
        tol = rtol * np.maximum(scale, 1e-300) + 1e-300
        err = np.abs(got - want)
        bad = np.argwhere(err > tol)
        assert bad.size == 0, (
            f"{what} {label}: {len(bad)} samples off the analytic signal; first at t = {np.atleast_1d(t)[bad[0][0]]!r},"
            f" DOF {bad[0][1] + 1}: FMU {got[tuple(bad[0])]!r}, analytic {want[tuple(bad[0])]!r},"
            f" tolerance {tol[bad[0][1]]:.3g}"
        )


def require_fmus(*names: str) -> None:
    """Fail (not skip) a test whose FMUs are not packaged, with the setup hint: a bare
    `pytest` before `scripts/setup.sh` then fails the same way in every module, as the
    generic suite does (conftest.py), instead of passing by skipping."""
    missing = [n for n in names if not (FMU_DIR / f"{n}.fmu").is_file()]
    if missing:
        import pytest

        pytest.fail(f"{', '.join(m + '.fmu' for m in missing)} missing from {FMU_DIR}: {RUN_SETUP}", pytrace=False)
